//! Phase 2, the frames: every link's frame in the root frame.

use std::collections::HashMap;

use nalgebra::{Isometry3, Unit, UnitQuaternion};

use crate::error::MorphologyError;
use crate::model::selection::Selection;
use crate::model::urdf::common::{Problems, is_movable, isometry, lock_angle, unit_axis};
use crate::model::urdf::structure::Tree;

/// Every link's frame in the root frame, and the links in depth-first order.
pub(super) struct Frames<'a> {
    pub(super) of: HashMap<&'a str, Isometry3<f64>>,
    /// Each joint's own frame (parent frame x origin), before its motion.
    pub(super) joint: HashMap<&'a str, Isometry3<f64>>,
    pub(super) depth: HashMap<&'a str, usize>,
    pub(super) order: Vec<&'a str>,
}

/// Phase 2: every link's frame, with revolute and continuous joints at their
/// lock angle (0 for the joints of the arm), other joints at 0. Iterative,
/// so a chain of any length is fine.
pub(super) fn frames<'a>(tree: &Tree<'a>, selection: &Selection) -> Result<Frames<'a>, MorphologyError> {
    let mut problems = Problems::default();
    let mut f = Frames {
        of: HashMap::new(),
        joint: HashMap::new(),
        depth: HashMap::new(),
        order: Vec::new(),
    };
    let mut stack = vec![(tree.root, Isometry3::identity(), 0usize)];
    while let Some((link, frame, depth)) = stack.pop() {
        f.of.insert(link, frame);
        f.depth.insert(link, depth);
        f.order.push(link);
        for j in tree.kids(link).iter().rev() {
            let origin = match isometry(&j.origin, || format!("joint '{}'", j.name)) {
                Ok(o) => o,
                Err(e) => {
                    if problems.list.len() < crate::model::selection::LISTED_NAMES {
                        problems.push(e);
                    }
                    Isometry3::identity()
                }
            };
            let at = frame * origin;
            f.joint.insert(j.name.as_str(), at);
            let angle = lock_angle(selection, &j.name);
            let child = match (&j.joint_type, unit_axis(j)) {
                (t, Some(axis)) if is_movable(t) && angle != 0.0 => {
                    at * UnitQuaternion::from_axis_angle(&Unit::new_unchecked(axis), angle)
                }
                _ => at,
            };
            stack.push((j.child.link.as_str(), child, depth + 1));
        }
    }
    if f.of.len() < tree.links.len() {
        let unreached = tree.links.keys().filter(|l| !f.of.contains_key(*l)).copied();
        let mut unreached: Vec<&str> = unreached.collect();
        unreached.sort_unstable();
        problems.push(MorphologyError::Cycle {
            links: unreached.iter().map(|l| l.to_string()).collect(),
        });
    }
    problems.check()?;
    Ok(f)
}
