//! Loading a [`Morphology`] from a URDF file with urdf-rs.
//!
//! A first pass over the text ([`crate::model::urdf_xml`]) refuses what is
//! not a URDF and completes what urdf-rs requires; then the loader works in
//! phases, each a function of its own, and reports every problem it can find
//! at once, the most fundamental first:
//!
//! 1. [`structure`](fn@structure): every child link declared, one tree
//!    with a single root (an undeclared parent such as `world` is the fixed
//!    base);
//! 2. [`frames`](fn@frames): every link's frame in the root frame, locked
//!    joints at their angles, every number finite and not too large;
//! 3. [`select`](fn@select): the joints of the arm ([`Selection`]), the one
//!    path from the root that carries them, the locked joints on it, no
//!    other joint type between the base and the tip;
//! 4. [`axes`](fn@axes): the arm's axes parallel to one normal (either sign);
//! 5. [`find_tip`]: the tip by the rule of [`Loader`](crate::model::Loader);
//! 6. [`PlaneFrame`]: the arm's plane, its origin at the first joint and its
//!    +x towards the tip; the joints and the tip projected into it;
//! 7. [`joint_specs`]: limits, effort, velocity, damping and friction;
//! 8. [`link_specs`]: lengths, rest angles and the mass properties of every
//!    URDF link rigidly attached to the body of each joint.
//!
//! The result passes [`Morphology::validate`] last.
//!
//! Each phase is a file of this folder named after it (`structure.rs`,
//! `frames.rs`, `select.rs`, `axes.rs`, `tip.rs`, `plane.rs`; `specs.rs`
//! for phases 7 and 8 and the shapes of every body); `common.rs` holds what
//! they share ([`Problems`], checked poses, joint kinds, lock angles and
//! limits); this file the entry points and [`build`], which runs them.

mod axes;
mod common;
mod frames;
mod plane;
mod select;
mod specs;
mod structure;
mod tip;

use std::collections::HashSet;
use urdf_rs::JointType;

use crate::error::MorphologyError;
use crate::model::meshes::{MeshFinder, resolve_shapes};
use crate::model::morphology::Morphology;
use crate::model::selection::{LoadInfo, Note, Selection, capped_list};
use crate::model::urdf::axes::axes;
use crate::model::urdf::common::{Problems, is_movable, lock_angle};
use crate::model::urdf::frames::frames;
use crate::model::urdf::plane::PlaneFrame;
use crate::model::urdf::select::select;
use crate::model::urdf::specs::{attach_shapes, bodies, joint_specs, link_specs};
use crate::model::urdf::structure::structure;
use crate::model::urdf::tip::find_tip;
use crate::model::urdf_xml::{Prepared, prepare};

/// Parses URDF text and carves the planar chain `selection` asks for out of
/// it (the rules are [`Loader`](crate::model::Loader)'s).
pub(crate) fn from_text(
    text: &str,
    selection: &Selection,
    meshes: &MeshFinder,
) -> Result<Morphology, MorphologyError> {
    let prepared = prepare(text)?;
    let robot = urdf_rs::read_from_string(prepared.text.as_deref().unwrap_or(text)).map_err(|e| {
        let mut message = e.to_string();
        if message.contains("missing field") {
            message.push_str(
                " (urdf-rs names no element: check that every link and joint has a name, every joint a type and <parent>/<child> links, every <mesh> a filename and every box, cylinder and sphere its size)",
            );
        }
        MorphologyError::Xml {
            message,
            source: Some(Box::new(e)),
        }
    })?;
    build(&robot, &prepared, selection, meshes)
}

/// Validates an already parsed urdf-rs robot (which cannot tell a missing
/// `lower`/`upper` from a written 0: 0/0 is unlimited either way).
pub(crate) fn from_robot(
    robot: &urdf_rs::Robot,
    selection: &Selection,
    meshes: &MeshFinder,
) -> Result<Morphology, MorphologyError> {
    build(robot, &Prepared::default(), selection, meshes)
}

fn build(
    robot: &urdf_rs::Robot,
    prepared: &Prepared,
    selection: &Selection,
    meshes: &MeshFinder,
) -> Result<Morphology, MorphologyError> {
    let mut notes = prepared.notes.clone();
    let tree = structure(robot, &mut notes)?;
    let frames = frames(&tree, selection)?;
    let mut problems = Problems::default();
    let chain = select(&tree, robot, &frames, selection, prepared, &mut problems)?;
    let driven: HashSet<&str> = chain.driven.iter().map(|j| j.name.as_str()).collect();
    let others: Vec<&urdf_rs::Joint> = chain.links[1..]
        .iter()
        .map(|l| tree.parent[l])
        .filter(|j| is_movable(&j.joint_type))
        .collect();
    let (normal, signs) = axes(&chain, &frames, &others, &mut problems);
    let tip = find_tip(
        &tree,
        &frames,
        &chain,
        &driven,
        selection,
        prepared,
        &normal,
        meshes,
        &mut notes,
        &mut problems,
    );
    problems.check()?;
    let tip = tip.expect("no problem, so a tip");
    let plane = PlaneFrame::new(&chain, &frames, &tip, normal)?;
    // A normal flipped to make the plane's frame right-handed turns every
    // joint's sign with it.
    let signs: Vec<f64> = signs
        .iter()
        .map(|s| if plane.flipped { -s } else { *s })
        .collect();
    let normal = plane.normal;
    let (joints, unlimited) = joint_specs(&chain.driven, &signs, prepared)?;
    let body = bodies(&tree, &driven, &chain);
    let mut links = link_specs(&tree, &frames, &chain, &body, &plane)?;
    let mut base_shapes = attach_shapes(robot, &tree, &frames, &driven, &body, &plane, &mut links);
    resolve_shapes(
        base_shapes
            .iter_mut()
            .chain(links.iter_mut().flat_map(|l| &mut l.shapes)),
        meshes,
        &mut notes,
    );

    // What was assumed, for inspect.
    let default_axis: Vec<&str> = chain
        .driven
        .iter()
        .filter(|j| prepared.joints.get(&j.name).is_some_and(|t| !t.axis))
        .map(|j| j.name.as_str())
        .collect();
    if !default_axis.is_empty() {
        notes.push(Note::DefaultAxis {
            joints: capped_list(default_axis.iter().copied(), "'"),
            count: default_axis.len(),
        });
    }
    if !unlimited.is_empty() {
        notes.push(Note::UnlimitedRevolute {
            joints: capped_list(unlimited.iter().copied(), "'"),
            count: unlimited.len(),
        });
    }
    let mut locked: Vec<(String, f64)> = chain.locked.iter().map(|(j, a)| (j.name.clone(), *a)).collect();
    for l in &tip.path[1..] {
        let j = tree.parent[l];
        if is_movable(&j.joint_type) {
            locked.push((j.name.clone(), lock_angle(selection, &j.name)));
        }
    }
    if !locked.is_empty() {
        notes.push(Note::Locked {
            joints: capped_list(locked.iter().map(|(n, a)| format!("{n}={a}")), ""),
            count: locked.len(),
        });
    }
    let kept: HashSet<&str> = chain.links.iter().chain(&tip.path).copied().collect();
    let ignored: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|l| !kept.contains(l))
        .collect();
    if !ignored.is_empty() {
        notes.push(Note::IgnoredLinks {
            links: capped_list(ignored.iter().copied(), "'"),
            count: ignored.len(),
        });
    }
    let off_chain: Vec<&str> = robot
        .joints
        .iter()
        .filter(|j| !matches!(j.joint_type, JointType::Fixed) && !is_movable(&j.joint_type))
        .map(|j| j.name.as_str())
        .collect();
    if !off_chain.is_empty() {
        notes.push(Note::IgnoredJoints {
            joints: capped_list(off_chain.iter().copied(), "'"),
            count: off_chain.len(),
        });
    }
    let out_of_plane = chain
        .driven
        .iter()
        .map(|j| frames.joint[j.name.as_str()].translation.vector)
        .chain([tip.point])
        .map(|p| (p - plane.origin).dot(&normal) + 0.0)
        .collect();
    let morphology = Morphology {
        name: robot.name.clone(),
        joints,
        links,
        tip_link: tip.link.to_string(),
        normal: [normal.x, normal.y, normal.z],
        base_shapes,
        info: LoadInfo {
            base_link: tree.root.to_string(),
            plane_x: [plane.x_axis.x, plane.x_axis.y, plane.x_axis.z],
            plane_rule: plane.rule,
            world_up: plane.world_up(),
            locked,
            out_of_plane,
            notes,
        },
    };
    // Huge but finite numbers can still overflow on the way (a length of
    // 1e300 + 1e300): the last word belongs to the invariants.
    morphology.validate()?;
    Ok(morphology)
}
