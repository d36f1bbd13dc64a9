//! Phase 6, the plane: the arm's plane frame, the joints and the tip in it.
//!
//! The plane's axes follow the URDF's world (root frames are z-up, ROS REP
//! 103): in a plane that is not horizontal, +y is world up projected into
//! the plane, +x is horizontal, towards the tip (or, when the tip is right
//! above or below the first joint, towards world +x), and the normal makes
//! (x, y, normal) right-handed, flipped from the first joint's axis if need
//! be; a horizontal plane (an arm on a table, the paper's) keeps +x from the
//! first joint towards the tip and +y = normal × x.

use nalgebra::Vector3;

use crate::error::MorphologyError;
use crate::model::morphology::LENGTH_EPS;
use crate::model::selection::PlaneRule;
use crate::model::urdf::common::Problems;
use crate::model::urdf::frames::Frames;
use crate::model::urdf::select::Chain;
use crate::model::urdf::tip::Tip;

/// The largest angle (rad) between the plane's normal and the vertical for
/// the plane to count as horizontal, and between the normal and the
/// horizontal for it to count as vertical.
pub(crate) const PLANE_TOLERANCE: f64 = 1e-4;

/// Phase 6: the arm's plane, with its origin at the first joint and its axes
/// from the world (see the module documentation), and the joints and the
/// tip in it.
pub(super) struct PlaneFrame {
    /// The plane normal: the first joint's axis, or its opposite when
    /// `flipped`.
    pub(super) normal: Vector3<f64>,
    /// Whether `normal` is the opposite of the first joint's axis (every
    /// joint's sign flips with it).
    pub(super) flipped: bool,
    /// Which rule chose the axes.
    pub(super) rule: PlaneRule,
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
            flipped: false,
            rule: PlaneRule::Horizontal,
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
        let up = Vector3::z();
        let tilt = normal.dot(&up);
        if tilt.abs() >= PLANE_TOLERANCE.cos() {
            // Horizontal: +x towards the tip, as the paper draws its arms.
            plane.x_axis = if reach.norm() > LENGTH_EPS * scale {
                reach.normalize()
            } else {
                (points[1] - points[0]).normalize()
            };
            plane.y_axis = normal.cross(&plane.x_axis);
        } else {
            plane.rule = if tilt.abs() <= PLANE_TOLERANCE.sin() {
                PlaneRule::Vertical
            } else {
                PlaneRule::Tilted
            };
            plane.y_axis = (up - normal * tilt).normalize();
            let mut x = plane.y_axis.cross(&normal);
            let towards_tip = x.dot(&reach);
            let backwards = if towards_tip.abs() > LENGTH_EPS * scale {
                towards_tip < 0.0
            } else {
                // The tip right above or below the first joint.
                x.x < -1e-12 || (x.x.abs() <= 1e-12 && x.y < 0.0)
            };
            if backwards {
                x = -x;
            }
            plane.x_axis = x;
            let right_handed = x.cross(&plane.y_axis);
            plane.flipped = right_handed.dot(&normal) < 0.0;
            plane.normal = right_handed;
        }
        plane.points = points;
        Ok(plane)
    }

    /// World up (root frame +z) in plane coordinates: along +x, +y and the
    /// normal.
    pub(super) fn world_up(&self) -> [f64; 3] {
        let up = Vector3::z();
        [
            up.dot(&self.x_axis) + 0.0,
            up.dot(&self.y_axis) + 0.0,
            up.dot(&self.normal) + 0.0,
        ]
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
