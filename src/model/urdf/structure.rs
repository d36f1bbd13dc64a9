//! Phase 1, the structure: the robot as a tree with a single root.

use std::collections::{HashMap, HashSet};

use crate::error::MorphologyError;
use crate::model::selection::Note;
use crate::model::urdf::common::Problems;

/// The robot as a tree: links by name (None: an undeclared parent), each
/// link's child joints in file order, the root.
pub(super) struct Tree<'a> {
    pub(super) links: HashMap<&'a str, Option<&'a urdf_rs::Link>>,
    pub(super) children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    pub(super) parent: HashMap<&'a str, &'a urdf_rs::Joint>,
    pub(super) joints: HashMap<&'a str, &'a urdf_rs::Joint>,
    pub(super) root: &'a str,
}

impl<'a> Tree<'a> {
    pub(super) fn kids(&self, link: &str) -> &[&'a urdf_rs::Joint] {
        self.children.get(link).map_or(&[], Vec::as_slice)
    }
}

/// Phase 1: every child link declared, every link the child of at most one
/// joint, a single root. An undeclared link that is only a parent is the
/// fixed base (a note).
pub(super) fn structure<'a>(
    robot: &'a urdf_rs::Robot,
    notes: &mut Vec<Note>,
) -> Result<Tree<'a>, MorphologyError> {
    let mut problems = Problems::default();
    let mut links: HashMap<&str, Option<&urdf_rs::Link>> =
        robot.links.iter().map(|l| (l.name.as_str(), Some(l))).collect();
    let mut order: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
    let mut parents_of: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    let mut joints = HashMap::new();
    let mut unknown = 0usize;
    if links.len() < robot.links.len() {
        let mut seen = HashSet::new();
        if let Some(l) = robot.links.iter().find(|l| !seen.insert(l.name.as_str())) {
            problems.push(MorphologyError::DuplicateName {
                kind: "link",
                name: l.name.clone(),
            });
        }
    }
    for j in &robot.joints {
        if joints.insert(j.name.as_str(), j).is_some()
            && !problems
                .list
                .iter()
                .any(|p| matches!(p, MorphologyError::DuplicateName { kind: "joint", .. }))
        {
            problems.push(MorphologyError::DuplicateName {
                kind: "joint",
                name: j.name.clone(),
            });
        }
        if !links.contains_key(j.child.link.as_str()) {
            unknown += 1;
            if unknown <= crate::model::selection::LISTED_NAMES {
                problems.push(MorphologyError::UnknownLink {
                    joint: j.name.clone(),
                    link: j.child.link.clone(),
                });
            }
        }
        parents_of.entry(j.child.link.as_str()).or_default().push(j);
        children.entry(j.parent.link.as_str()).or_default().push(j);
    }
    for j in &robot.joints {
        let p = j.parent.link.as_str();
        if !links.contains_key(p) {
            links.insert(p, None);
            order.push(p);
        }
    }
    let mut two_parents = 0usize;
    for l in &order {
        if let Some(js) = parents_of.get(l)
            && js.len() > 1
        {
            two_parents += 1;
            if two_parents <= crate::model::selection::LISTED_NAMES {
                problems.push(MorphologyError::LinkWithTwoParents {
                    link: l.to_string(),
                    joints: js.iter().map(|j| j.name.clone()).collect(),
                });
            }
        }
    }
    let roots: Vec<&str> = order
        .iter()
        .copied()
        .filter(|l| !parents_of.contains_key(l))
        .collect();
    if roots.len() != 1 && unknown == 0 {
        problems.push(MorphologyError::RootNotUnique {
            roots: roots.iter().map(|r| r.to_string()).collect(),
        });
    }
    problems.check()?;
    let root = roots[0];
    if links[root].is_none() {
        notes.push(Note::UndeclaredBase { link: root.into() });
    }
    let parent = parents_of.into_iter().map(|(l, js)| (l, js[0])).collect();
    Ok(Tree {
        links,
        children,
        parent,
        joints,
        root,
    })
}
