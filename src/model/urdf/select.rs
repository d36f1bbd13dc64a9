//! Phase 3, the selection: the joints of the arm and the one path from the
//! root that carries them.

use std::collections::HashSet;

use urdf_rs::JointType;

use crate::error::MorphologyError;
use crate::model::selection::Selection;
use crate::model::urdf::common::{Problems, check_lock, is_movable, joint_kind, lock_angle};
use crate::model::urdf::frames::Frames;
use crate::model::urdf::structure::Tree;
use crate::model::urdf_xml::Prepared;

/// The joints of the arm and the path that carries them.
pub(super) struct Chain<'a> {
    /// The joints of the arm, proximal first.
    pub(super) driven: Vec<&'a urdf_rs::Joint>,
    /// The links from the root to the last joint's child, in order.
    pub(super) links: Vec<&'a str>,
    /// Revolute and continuous joints on the path that are locked, with
    /// their angles.
    pub(super) locked: Vec<(&'a urdf_rs::Joint, f64)>,
}

/// Phase 3: the selection checked, the joints of the arm on one path from
/// the root, the joints locked on it, no other joint type on it.
pub(super) fn select<'a>(
    tree: &Tree<'a>,
    robot: &'a urdf_rs::Robot,
    frames: &Frames<'a>,
    selection: &Selection,
    prepared: &Prepared,
    problems: &mut Problems,
) -> Result<Chain<'a>, MorphologyError> {
    let movable_names = || {
        robot
            .joints
            .iter()
            .filter(|j| is_movable(&j.joint_type))
            .map(|j| j.name.clone())
            .collect()
    };
    let check_name = |name: &str, role: &'static str, problems: &mut Problems| -> bool {
        match tree.joints.get(name) {
            None => problems.push(MorphologyError::UnknownJoint {
                joint: name.into(),
                role,
                candidates: movable_names(),
            }),
            Some(j) if !is_movable(&j.joint_type) => problems.push(MorphologyError::NotRevolute {
                joint: name.into(),
                kind: joint_kind(&j.joint_type).into(),
                role,
            }),
            Some(_) => return true,
        }
        false
    };
    let locked_names: HashSet<&str> = selection.locks.iter().map(|(n, _)| n.as_str()).collect();
    for (name, angle) in &selection.locks {
        if check_name(name, "lock", problems)
            && let Err(e) = check_lock(tree.joints[name.as_str()], *angle, prepared)
        {
            problems.push(e);
        }
    }
    let driven_names: HashSet<&str> = match &selection.joints {
        Some(names) => {
            for n in names {
                if check_name(n, "joints", problems) && locked_names.contains(n.as_str()) {
                    problems.push(MorphologyError::LockedAndSelected { joint: n.clone() });
                }
            }
            names.iter().map(String::as_str).collect()
        }
        None => robot
            .joints
            .iter()
            .filter(|j| is_movable(&j.joint_type) && !locked_names.contains(j.name.as_str()))
            .map(|j| j.name.as_str())
            .collect(),
    };
    problems.check()?;
    if driven_names.is_empty() {
        let mut kinds: Vec<(String, Vec<&str>)> = Vec::new();
        for j in robot
            .joints
            .iter()
            .filter(|j| !matches!(j.joint_type, JointType::Fixed))
        {
            let kind = if locked_names.contains(j.name.as_str()) {
                "locked".to_string()
            } else {
                joint_kind(&j.joint_type).to_string()
            };
            match kinds.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, names)) => names.push(j.name.as_str()),
                None => kinds.push((kind, vec![j.name.as_str()])),
            }
        }
        if kinds.is_empty() {
            return Err(MorphologyError::NoMovableJoint);
        }
        let set_aside = kinds
            .into_iter()
            .map(|(kind, names)| (kind, names.into_iter().map(String::from).collect()))
            .collect();
        return Err(MorphologyError::NothingToMove { set_aside });
    }
    // The path: from the root to the child of the deepest joint of the arm.
    let deepest = driven_names
        .iter()
        .map(|n| tree.joints[n].child.link.as_str())
        .max_by_key(|l| (frames.depth.get(l).copied().unwrap_or(0), std::cmp::Reverse(*l)))
        .expect("not empty");
    let mut links = vec![deepest];
    let mut cursor = deepest;
    while let Some(j) = tree.parent.get(cursor) {
        cursor = j.parent.link.as_str();
        links.push(cursor);
    }
    links.reverse();
    let on_path: HashSet<&str> = links.iter().copied().collect();
    let path_joints: Vec<&urdf_rs::Joint> = links[1..].iter().map(|l| tree.parent[l]).collect();
    for j in &path_joints {
        if !matches!(j.joint_type, JointType::Fixed) && !is_movable(&j.joint_type) {
            problems.push(MorphologyError::UnsupportedJoint {
                joint: j.name.clone(),
                kind: joint_kind(&j.joint_type).into(),
            });
        }
    }
    // Joints of the arm off the path: the chain branches.
    let mut branches: Vec<(&str, Vec<&str>)> = Vec::new();
    let mut off: Vec<&&str> = driven_names
        .iter()
        .filter(|n| !on_path.contains(tree.joints[**n].child.link.as_str()))
        .collect();
    off.sort_by_key(|n| frames.depth.get(tree.joints[**n].child.link.as_str()).copied());
    for name in off.into_iter().take(crate::model::selection::LISTED_NAMES) {
        // Walk up to the path: the link where the branch leaves it.
        let mut first = tree.joints[*name];
        while !on_path.contains(first.parent.link.as_str()) {
            first = tree.parent[first.parent.link.as_str()];
        }
        let at = first.parent.link.as_str();
        let main = path_joints
            .iter()
            .find(|j| j.parent.link == at)
            .map(|j| j.name.as_str());
        match branches.iter_mut().find(|(l, _)| *l == at) {
            Some((_, js)) => {
                if !js.contains(&first.name.as_str()) {
                    js.push(first.name.as_str());
                }
            }
            None => branches.push((at, main.into_iter().chain([first.name.as_str()]).collect())),
        }
    }
    for (link, joints) in branches {
        problems.push(MorphologyError::BranchingChain {
            link: link.into(),
            joints: joints.into_iter().map(String::from).collect(),
        });
    }
    if problems
        .list
        .iter()
        .any(|p| matches!(p, MorphologyError::BranchingChain { .. }))
    {
        // Without one path there are no axes or tip to check.
        problems.check()?;
    }
    let mut driven = Vec::new();
    let mut locked = Vec::new();
    for j in path_joints {
        if !is_movable(&j.joint_type) {
            continue;
        }
        if driven_names.contains(j.name.as_str()) {
            driven.push(j);
        } else {
            let angle = lock_angle(selection, &j.name);
            if let Err(e) = check_lock(j, angle, prepared)
                && !locked_names.contains(j.name.as_str())
            {
                problems.push(e);
            }
            locked.push((j, angle));
        }
    }
    Ok(Chain {
        driven,
        links,
        locked,
    })
}
