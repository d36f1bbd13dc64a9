//! Phase 6, the plane: the arm's plane frame, the joints and the tip in it.

use nalgebra::Vector3;

use crate::error::MorphologyError;
use crate::model::morphology::LENGTH_EPS;
use crate::model::urdf::common::Problems;
use crate::model::urdf::frames::Frames;
use crate::model::urdf::select::Chain;
use crate::model::urdf::tip::Tip;

/// Phase 6: the arm's plane, with its origin at the first joint and its +x
/// towards the tip in the zero posture, and the joints and the tip in it.
pub(super) struct PlaneFrame {
    pub(super) normal: Vector3<f64>,
    pub(super) origin: Vector3<f64>,
    pub(super) x_axis: Vector3<f64>,
    pub(super) y_axis: Vector3<f64>,
    /// Every joint of the arm and the tip, projected on the plane (root-frame
    /// coordinates relative to the first joint).
    pub(super) points: Vec<Vector3<f64>>,
}

impl PlaneFrame {
    pub(super) fn new(
        chain: &Chain<'_>,
        frames: &Frames<'_>,
        tip: &Tip<'_>,
        normal: Vector3<f64>,
    ) -> Result<Self, MorphologyError> {
        let at = |j: &urdf_rs::Joint| frames.joint[j.name.as_str()].translation.vector;
        let origin = at(chain.driven[0]);
        let mut plane = PlaneFrame {
            normal,
            origin,
            x_axis: Vector3::x(),
            y_axis: Vector3::y(),
            points: Vec::new(),
        };
        let mut points: Vec<Vector3<f64>> = chain.driven.iter().map(|j| plane.project(&at(j))).collect();
        points.push(plane.project(&tip.point));
        let scale = points.iter().map(|p| p.norm()).fold(1.0, f64::max);
        let mut problems = Problems::default();
        for (i, w) in points.windows(2).enumerate() {
            if (w[1] - w[0]).norm() <= LENGTH_EPS * scale {
                problems.push(MorphologyError::ZeroLengthLink {
                    link: chain.driven[i].child.link.clone(),
                });
            }
        }
        problems.check()?;
        let reach = points[points.len() - 1];
        plane.x_axis = if reach.norm() > LENGTH_EPS * scale {
            reach.normalize()
        } else {
            (points[1] - points[0]).normalize()
        };
        plane.y_axis = normal.cross(&plane.x_axis);
        plane.points = points;
        Ok(plane)
    }

    /// A root-frame point projected on the plane, relative to the first joint.
    pub(super) fn project(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let d = p - self.origin;
        d - self.normal * d.dot(&self.normal)
    }

    /// A root-frame vector in plane coordinates.
    pub(super) fn to_plane(&self, v: &Vector3<f64>) -> [f64; 2] {
        [v.dot(&self.x_axis), v.dot(&self.y_axis)]
    }
}
