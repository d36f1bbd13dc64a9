//! What the phases share: the [`Problems`] collector, checked numbers and
//! poses, the joint kinds, the lock angles and the written limits.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use urdf_rs::JointType;

use crate::error::MorphologyError;
use crate::model::morphology::finite;
use crate::model::selection::Selection;
use crate::model::urdf_xml::Prepared;

/// The largest coordinate (metres) a URDF `<origin>` may have: 1000 km.
/// Larger ones are refused as too large (they would overflow on the way).
pub(crate) const MAX_COORDINATE: f64 = 1e6;

/// The problems found so far, in the order of the phases.
#[derive(Default)]
pub(super) struct Problems {
    pub(super) list: Vec<MorphologyError>,
    pub(super) hint: String,
}

impl Problems {
    pub(super) fn push(&mut self, e: MorphologyError) {
        self.list.push(e);
    }

    /// `Err` with everything found, if anything was.
    pub(super) fn check(&mut self) -> Result<(), MorphologyError> {
        if self.list.is_empty() {
            return Ok(());
        }
        let list = std::mem::take(&mut self.list);
        let hint = std::mem::take(&mut self.hint);
        Err(if list.len() == 1 && hint.is_empty() {
            list.into_iter().next().expect("one problem")
        } else {
            MorphologyError::Several { problems: list, hint }
        })
    }
}

fn finite3(v: &[f64; 3], element: impl Fn() -> String) -> Result<(), MorphologyError> {
    for &x in v {
        finite(x, &element)?;
    }
    Ok(())
}

pub(super) fn isometry(
    pose: &urdf_rs::Pose,
    element: impl Fn() -> String,
) -> Result<Isometry3<f64>, MorphologyError> {
    finite3(&pose.xyz.0, || format!("{} <origin xyz>", element()))?;
    finite3(&pose.rpy.0, || format!("{} <origin rpy>", element()))?;
    if let Some(&big) = pose.xyz.0.iter().find(|x| x.abs() > MAX_COORDINATE) {
        return Err(MorphologyError::InvalidNumber {
            element: format!("{} <origin xyz>", element()),
            value: big,
            why: "is too large: coordinates must be at most 1e6 m in magnitude",
        });
    }
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    ))
}

pub(super) fn joint_kind(t: &JointType) -> &'static str {
    match t {
        JointType::Revolute => "revolute",
        JointType::Continuous => "continuous",
        JointType::Prismatic => "prismatic",
        JointType::Fixed => "fixed",
        JointType::Floating => "floating",
        JointType::Planar => "planar",
        JointType::Spherical => "spherical",
    }
}

pub(super) fn is_movable(t: &JointType) -> bool {
    matches!(t, JointType::Revolute | JointType::Continuous)
}

/// A joint's axis as a unit vector of its own frame, if it is usable.
pub(super) fn unit_axis(j: &urdf_rs::Joint) -> Option<Vector3<f64>> {
    let a = j.axis.xyz.0;
    // Scaled by its largest component first, so that neither a huge nor a
    // tiny axis over- or underflows on the way to unit length.
    let largest = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !a.iter().all(|x| x.is_finite()) || largest == 0.0 {
        return None;
    }
    Some((Vector3::from(a) / largest).normalize())
}

/// A primitive shape's size, checked: positive and finite.
pub(super) fn positive_size(v: f64, link: &str, element: &str) -> Result<f64, MorphologyError> {
    let v = finite(v, || format!("link '{link}' <{element}> size"))?;
    if v <= 0.0 {
        return Err(MorphologyError::InvalidNumber {
            element: format!("link '{link}' <{element}> size"),
            value: v,
            why: "a shape must have a positive size",
        });
    }
    Ok(v)
}

/// The angle a joint is held at while the frames are computed: its lock
/// angle, else 0.
pub(super) fn lock_angle(selection: &Selection, joint: &str) -> f64 {
    selection
        .locks
        .iter()
        .find(|(n, _)| n == joint)
        .map_or(0.0, |(_, a)| *a)
}

/// A joint's limits when it has usable ones: `None` for continuous joints
/// and for revolute joints whose `lower`/`upper` are both missing or 0/0.
pub(super) fn written_limits(j: &urdf_rs::Joint, prepared: &Prepared) -> Option<(f64, f64)> {
    if !matches!(j.joint_type, JointType::Revolute) {
        return None;
    }
    let (lower, upper) = (j.limit.lower, j.limit.upper);
    let missing = match prepared.joints.get(&j.name) {
        Some(t) => !t.lower && !t.upper,
        None => false,
    };
    if missing || (lower == 0.0 && upper == 0.0) {
        None
    } else {
        Some((lower, upper))
    }
}

/// Checks one locked joint's angle against its limits.
pub(super) fn check_lock(j: &urdf_rs::Joint, angle: f64, prepared: &Prepared) -> Result<(), MorphologyError> {
    let (lower, upper) = written_limits(j, prepared).unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    if angle.is_finite() && lower <= angle && angle <= upper {
        Ok(())
    } else {
        Err(MorphologyError::BadLockAngle {
            joint: j.name.clone(),
            angle,
            lower,
            upper,
        })
    }
}
