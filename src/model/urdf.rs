//! Loading a [`Morphology`] from a URDF file with urdf-rs.
//!
//! A first pass over the text ([`crate::model::urdf_xml`]) refuses what is
//! not a URDF and completes what urdf-rs requires; then the loader works in
//! phases, each a function of its own, and reports every problem it can find
//! at once, the most fundamental first:
//!
//! 1. [`structure`]: every child link declared, one tree with a single root
//!    (an undeclared parent such as `world` is the fixed base);
//! 2. [`frames`]: every link's frame in the root frame, locked joints at
//!    their angles, every number finite and not too large;
//! 3. [`select`]: the joints of the arm ([`Selection`]), the one path from
//!    the root that carries them, the locked joints on it, no other joint
//!    type between the base and the tip;
//! 4. [`axes`]: the arm's axes parallel to one normal (either sign);
//! 5. [`find_tip`]: the tip by the rule of [`Loader`](crate::model::Loader);
//! 6. [`PlaneFrame`]: the arm's plane, its origin at the first joint and its
//!    +x towards the tip; the joints and the tip projected into it;
//! 7. [`joint_specs`]: limits, effort, velocity, damping and friction;
//! 8. [`link_specs`]: lengths, rest angles and the mass properties of every
//!    URDF link rigidly attached to the body of each joint.
//!
//! The result passes [`Morphology::validate`] last.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use urdf_rs::{Geometry, JointType};

use crate::error::MorphologyError;
use crate::model::morphology::{JointSpec, LENGTH_EPS, LinkSpec, Morphology, PARALLEL_EPS, finite};
use crate::model::selection::{LoadInfo, Note, Selection, capped_list};
use crate::model::shapes::{LinkShape, ShapeGeometry, material_colours, resolve_mesh, shapes_of};
use crate::model::urdf_xml::{Prepared, prepare};

/// The largest coordinate (metres) a URDF `<origin>` may have: 1000 km.
/// Larger ones are refused as too large (they would overflow on the way).
pub(crate) const MAX_COORDINATE: f64 = 1e6;

impl Morphology {
    /// Finds the files of the mesh shapes, relative to `folder` (the URDF
    /// file's folder; [`Loader::file`](crate::model::Loader::file) does
    /// this): see [`ShapeGeometry::Mesh`].
    pub(crate) fn resolve_meshes(&mut self, folder: &Path) {
        let shapes = self
            .base_shapes
            .iter_mut()
            .chain(self.links.iter_mut().flat_map(|l| &mut l.shapes));
        for shape in shapes {
            if let ShapeGeometry::Mesh { filename, file, .. } = &mut shape.geometry {
                *file = resolve_mesh(filename, folder);
            }
        }
    }
}

/// Parses URDF text and carves the planar chain `selection` asks for out of
/// it (the rules are [`Loader`](crate::model::Loader)'s).
pub(crate) fn from_text(text: &str, selection: &Selection) -> Result<Morphology, MorphologyError> {
    let prepared = prepare(text)?;
    let robot = urdf_rs::read_from_string(prepared.text.as_deref().unwrap_or(text)).map_err(|e| {
        let mut message = e.to_string();
        if message.contains("missing field") {
            message.push_str(
                " (urdf-rs names no element: check that every link and joint has a name, every joint a type and <parent>/<child> links, every <mesh> a filename and every box, cylinder and sphere its size)",
            );
        }
        MorphologyError::Xml { message }
    })?;
    build(&robot, &prepared, selection)
}

/// Validates an already parsed urdf-rs robot (which cannot tell a missing
/// `lower`/`upper` from a written 0: 0/0 is unlimited either way).
pub(crate) fn from_robot(
    robot: &urdf_rs::Robot,
    selection: &Selection,
) -> Result<Morphology, MorphologyError> {
    build(robot, &Prepared::default(), selection)
}

/// The problems found so far, in the order of the phases.
#[derive(Default)]
struct Problems {
    list: Vec<MorphologyError>,
    hint: String,
}

impl Problems {
    fn push(&mut self, e: MorphologyError) {
        self.list.push(e);
    }

    /// `Err` with everything found, if anything was.
    fn check(&mut self) -> Result<(), MorphologyError> {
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

fn isometry(pose: &urdf_rs::Pose, element: impl Fn() -> String) -> Result<Isometry3<f64>, MorphologyError> {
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

fn joint_kind(t: &JointType) -> &'static str {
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

fn is_movable(t: &JointType) -> bool {
    matches!(t, JointType::Revolute | JointType::Continuous)
}

/// A joint's axis as a unit vector of its own frame, if it is usable.
fn unit_axis(j: &urdf_rs::Joint) -> Option<Vector3<f64>> {
    let a = j.axis.xyz.0;
    // Scaled by its largest component first, so that neither a huge nor a
    // tiny axis over- or underflows on the way to unit length.
    let largest = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !a.iter().all(|x| x.is_finite()) || largest == 0.0 {
        return None;
    }
    Some((Vector3::from(a) / largest).normalize())
}

/// Mass properties of one URDF link expressed in the root frame.
struct WorldMass {
    mass: f64,
    com: Point3<f64>,
    /// Inertia about the plane normal through `com`.
    inertia_n: f64,
}

fn link_mass(
    link: &urdf_rs::Link,
    frame: &Isometry3<f64>,
    normal: &Vector3<f64>,
) -> Result<WorldMass, MorphologyError> {
    let inertial = &link.inertial;
    let el = || format!("link '{}' <inertial>", link.name);
    let mass = finite(inertial.mass.value, || format!("{} <mass>", el()))?;
    if mass < 0.0 {
        return Err(MorphologyError::InvalidNumber {
            element: format!("{} <mass>", el()),
            value: mass,
            why: "a mass must be >= 0",
        });
    }
    let origin = isometry(&inertial.origin, el)?;
    let i = &inertial.inertia;
    for (v, name) in [
        (i.ixx, "ixx"),
        (i.ixy, "ixy"),
        (i.ixz, "ixz"),
        (i.iyy, "iyy"),
        (i.iyz, "iyz"),
        (i.izz, "izz"),
    ] {
        finite(v, || format!("{} <inertia {name}>", el()))?;
    }
    let tensor = nalgebra::Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    // Inertia about the normal: n' I n with n expressed in the inertial frame.
    let world = frame * origin;
    let n_local = world.rotation.inverse() * normal;
    let inertia_n = (n_local.transpose() * tensor * n_local)[0];
    if inertia_n < -1e-12 {
        return Err(MorphologyError::InvalidNumber {
            element: format!("{} <inertia>", el()),
            value: inertia_n,
            why: "the moment of inertia about the joint axis must be >= 0",
        });
    }
    Ok(WorldMass {
        mass,
        com: world * Point3::origin(),
        inertia_n: inertia_n.max(0.0),
    })
}

/// A primitive shape's size, checked: positive and finite.
fn positive_size(v: f64, link: &str, element: &str) -> Result<f64, MorphologyError> {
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

fn collision_radius(link: &urdf_rs::Link) -> Result<Option<f64>, MorphologyError> {
    let Some(c) = link.collision.first() else {
        return Ok(None);
    };
    let r = match &c.geometry {
        Geometry::Cylinder { radius, .. }
        | Geometry::Capsule { radius, .. }
        | Geometry::Sphere { radius } => *radius,
        Geometry::Box { size } => {
            let mut s = size.0;
            s.sort_by(f64::total_cmp);
            // The link runs along the box's longest side; the capsule's radius
            // is half of the middle side, the box's width in the plane.
            s[1] / 2.0
        }
        Geometry::Mesh { .. } => return Ok(None),
    };
    positive_size(r, &link.name, "collision").map(Some)
}

/// The largest of `p · d` over the points `p` of a primitive shape centred
/// at its origin (`d` a unit vector of the shape's frame), and the shape's name.
fn support(
    g: &Geometry,
    d: &Vector3<f64>,
    link: &str,
    element: &str,
) -> Result<Option<(f64, &'static str)>, MorphologyError> {
    let size = |v: f64| positive_size(v, link, element);
    Ok(Some(match g {
        Geometry::Box { size: s } => {
            let [x, y, z] = s.0;
            (
                (size(x)? * d.x.abs() + size(y)? * d.y.abs() + size(z)? * d.z.abs()) / 2.0,
                "box",
            )
        }
        Geometry::Cylinder { radius, length } => {
            let (r, h) = (size(*radius)?, size(*length)? / 2.0);
            (h * d.z.abs() + r * (1.0 - d.z * d.z).max(0.0).sqrt(), "cylinder")
        }
        Geometry::Capsule { radius, length } => {
            (size(*length)? / 2.0 * d.z.abs() + size(*radius)?, "capsule")
        }
        Geometry::Sphere { radius } => (size(*radius)?, "sphere"),
        Geometry::Mesh { .. } => return Ok(None),
    }))
}

/// The robot as a tree: links by name (None: an undeclared parent), each
/// link's child joints in file order, the root.
struct Tree<'a> {
    links: HashMap<&'a str, Option<&'a urdf_rs::Link>>,
    children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    parent: HashMap<&'a str, &'a urdf_rs::Joint>,
    joints: HashMap<&'a str, &'a urdf_rs::Joint>,
    root: &'a str,
}

impl<'a> Tree<'a> {
    fn kids(&self, link: &str) -> &[&'a urdf_rs::Joint] {
        self.children.get(link).map_or(&[], Vec::as_slice)
    }
}

/// Phase 1: every child link declared, every link the child of at most one
/// joint, a single root. An undeclared link that is only a parent is the
/// fixed base (a note).
fn structure<'a>(robot: &'a urdf_rs::Robot, notes: &mut Vec<Note>) -> Result<Tree<'a>, MorphologyError> {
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
                    joints: capped_list(js.iter().map(|j| j.name.as_str()), "'"),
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
            roots: if roots.is_empty() {
                "none (the joints form a cycle)".into()
            } else {
                capped_list(roots.iter().copied(), "'")
            },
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

/// The angle a joint is held at while the frames are computed: its lock
/// angle, else 0.
fn lock_angle(selection: &Selection, joint: &str) -> f64 {
    selection
        .locks
        .iter()
        .find(|(n, _)| n == joint)
        .map_or(0.0, |(_, a)| *a)
}

/// Every link's frame in the root frame, and the links in depth-first order.
struct Frames<'a> {
    of: HashMap<&'a str, Isometry3<f64>>,
    /// Each joint's own frame (parent frame x origin), before its motion.
    joint: HashMap<&'a str, Isometry3<f64>>,
    depth: HashMap<&'a str, usize>,
    order: Vec<&'a str>,
}

/// Phase 2: every link's frame, with revolute and continuous joints at their
/// lock angle (0 for the joints of the arm), other joints at 0. Iterative,
/// so a chain of any length is fine.
fn frames<'a>(tree: &Tree<'a>, selection: &Selection) -> Result<Frames<'a>, MorphologyError> {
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
            links: capped_list(unreached, "'"),
        });
    }
    problems.check()?;
    Ok(f)
}

/// The joints of the arm and the path that carries them.
struct Chain<'a> {
    /// The joints of the arm, proximal first.
    driven: Vec<&'a urdf_rs::Joint>,
    /// The links from the root to the last joint's child, in order.
    links: Vec<&'a str>,
    /// Revolute and continuous joints on the path that are locked, with
    /// their angles.
    locked: Vec<(&'a urdf_rs::Joint, f64)>,
}

/// A joint's limits when it has usable ones: `None` for continuous joints
/// and for revolute joints whose `lower`/`upper` are both missing or 0/0.
fn written_limits(j: &urdf_rs::Joint, prepared: &Prepared) -> Option<(f64, f64)> {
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
fn check_lock(j: &urdf_rs::Joint, angle: f64, prepared: &Prepared) -> Result<(), MorphologyError> {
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

/// Phase 3: the selection checked, the joints of the arm on one path from
/// the root, the joints locked on it, no other joint type on it.
fn select<'a>(
    tree: &Tree<'a>,
    robot: &'a urdf_rs::Robot,
    frames: &Frames<'a>,
    selection: &Selection,
    prepared: &Prepared,
    problems: &mut Problems,
) -> Result<Chain<'a>, MorphologyError> {
    let movable_names = || {
        capped_list(
            robot
                .joints
                .iter()
                .filter(|j| is_movable(&j.joint_type))
                .map(|j| j.name.as_str()),
            "'",
        )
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
        if check_name(name, "--lock", problems)
            && let Err(e) = check_lock(tree.joints[name.as_str()], *angle, prepared)
        {
            problems.push(e);
        }
    }
    let driven_names: HashSet<&str> = match &selection.joints {
        Some(names) => {
            for n in names {
                if check_name(n, "--joints", problems) && locked_names.contains(n.as_str()) {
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
        return Err(MorphologyError::NoMovableJoint);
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
            joints: capped_list(joints, "'"),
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

/// Phase 4: every axis of the arm parallel to the first one. Returns the
/// plane normal (the first joint's axis in the root frame) and each joint's
/// sign. `others` are the other revolute joints near the chain, to suggest a
/// planar sub-chain when the axes are not parallel.
fn axes(
    chain: &Chain<'_>,
    frames: &Frames<'_>,
    others: &[&urdf_rs::Joint],
    problems: &mut Problems,
) -> (Vector3<f64>, Vec<f64>) {
    let world_axis = |j: &urdf_rs::Joint| unit_axis(j).map(|a| frames.joint[j.name.as_str()].rotation * a);
    let mut axes = Vec::with_capacity(chain.driven.len());
    for j in &chain.driven {
        match world_axis(j) {
            Some(a) => axes.push(a),
            None => {
                problems.push(MorphologyError::InvalidAxis {
                    joint: j.name.clone(),
                    axis: j.axis.xyz.0,
                });
                axes.push(Vector3::z());
            }
        }
    }
    let normal = axes[0];
    let mut signs = Vec::with_capacity(axes.len());
    let r = |v: &Vector3<f64>| [v.x, v.y, v.z].map(|c| (c * 1e9).round() / 1e9 + 0.0);
    let mut skew = false;
    for (j, a) in chain.driven.iter().zip(&axes) {
        if a.cross(&normal).norm() > PARALLEL_EPS {
            skew = true;
            problems.push(MorphologyError::NonParallelAxes {
                joint: j.name.clone(),
                axis: r(a),
                first: chain.driven[0].name.clone(),
                first_axis: r(&normal),
            });
        }
        signs.push(if a.dot(&normal) < 0.0 { -1.0 } else { 1.0 });
    }
    if skew {
        // The largest group of parallel axes among the revolute joints.
        let candidates: Vec<(&urdf_rs::Joint, Vector3<f64>)> = others
            .iter()
            .filter_map(|j| world_axis(j).map(|a| (*j, a)))
            .collect();
        let mut groups: Vec<Vec<&str>> = Vec::new();
        let mut grouped: HashSet<&str> = HashSet::new();
        for (j, a) in &candidates {
            if grouped.contains(j.name.as_str()) {
                continue;
            }
            let group: Vec<&str> = candidates
                .iter()
                .filter(|(_, b)| b.cross(a).norm() <= PARALLEL_EPS)
                .map(|(k, _)| k.name.as_str())
                .collect();
            grouped.extend(group.iter().copied());
            if group.len() >= 2 {
                groups.push(group);
            }
        }
        if !groups.is_empty() {
            let listed: Vec<String> = groups
                .iter()
                .map(|g| capped_list(g.iter().copied(), ""))
                .collect();
            problems.hint = format!(
                "\n  an arm needs parallel axes: carve a planar sub-chain out of it with --joints (Selection::joints); joints with parallel axes here: {}",
                listed.join("; ")
            );
        }
    }
    (normal, signs)
}

/// The tip: a link, and the point in the root frame.
struct Tip<'a> {
    link: &'a str,
    point: Vector3<f64>,
    /// The links from the last joint's child to the tip link.
    path: Vec<&'a str>,
}

/// The far end of `link`'s first collision (else visual) primitive along
/// the link in the plane, from the joint at `joint` (root frame).
fn geometry_tip(
    link: &urdf_rs::Link,
    frame: &Isometry3<f64>,
    joint: &Vector3<f64>,
    normal: &Vector3<f64>,
    scale: f64,
) -> Result<Option<(Vector3<f64>, Note)>, MorphologyError> {
    let shapes = link
        .collision
        .iter()
        .map(|c| ("collision", &c.origin, &c.geometry))
        .chain(link.visual.iter().map(|v| ("visual", &v.origin, &v.geometry)));
    for (element, origin, geometry) in shapes {
        if matches!(geometry, Geometry::Mesh { .. }) {
            continue;
        }
        let pose = frame * isometry(origin, || format!("link '{}' <{element}>", link.name))?;
        let centre = pose.translation.vector;
        let along = {
            let d = centre - joint;
            d - normal * d.dot(normal)
        };
        if along.norm() <= LENGTH_EPS * scale {
            continue;
        }
        let d = along.normalize();
        let Some((reach, shape)) = support(geometry, &(pose.rotation.inverse() * d), &link.name, element)?
        else {
            continue;
        };
        let far = (centre - joint).dot(&d) + reach;
        let point = joint + d * far + normal * (centre - joint).dot(normal);
        return Ok(Some((
            point,
            Note::TipFromGeometry {
                link: link.name.clone(),
                element,
                shape,
            },
        )));
    }
    Ok(None)
}

/// Phase 5: the tip (see [`Loader`](crate::model::Loader)).
#[allow(clippy::too_many_arguments)]
fn find_tip<'a>(
    tree: &Tree<'a>,
    frames: &Frames<'a>,
    chain: &Chain<'a>,
    driven: &HashSet<&str>,
    selection: &Selection,
    prepared: &Prepared,
    normal: &Vector3<f64>,
    notes: &mut Vec<Note>,
    problems: &mut Problems,
) -> Option<Tip<'a>> {
    let last = *chain.links.last().expect("a path");
    let joint = frames.joint[chain.driven.last().expect("a joint").name.as_str()]
        .translation
        .vector;
    // The end group: what hangs on the last link through fixed and locked joints.
    let mut group: Vec<&str> = Vec::new();
    let mut leaves: Vec<&str> = Vec::new();
    let mut stack = vec![last];
    while let Some(link) = stack.pop() {
        let mut has_child = false;
        for j in tree.kids(link).iter().rev() {
            let through = matches!(j.joint_type, JointType::Fixed)
                || (is_movable(&j.joint_type) && !driven.contains(j.name.as_str()));
            if through {
                has_child = true;
                if is_movable(&j.joint_type) {
                    let angle = lock_angle(selection, &j.name);
                    if let Err(e) = check_lock(j, angle, prepared)
                        && !selection.locks.iter().any(|(n, _)| *n == j.name)
                    {
                        problems.push(e);
                    }
                }
                stack.push(j.child.link.as_str());
            }
        }
        if link != last {
            group.push(link);
            if !has_child {
                leaves.push(link);
            }
        }
    }
    let path_to = |tip: &'a str| {
        let mut path = vec![tip];
        let mut cursor = tip;
        while cursor != last {
            cursor = tree.parent[cursor].parent.link.as_str();
            path.push(cursor);
        }
        path.reverse();
        path
    };
    let origin_of = |l: &str| frames.of[l].translation.vector;
    let scale = chain
        .links
        .iter()
        .chain(&group)
        .map(|l| origin_of(l).norm())
        .fold(1.0, f64::max);
    let from_geometry = |notes: &mut Vec<Note>, problems: &mut Problems| -> Option<Vector3<f64>> {
        let link = tree.links.get(last).copied().flatten()?;
        match geometry_tip(link, &frames.of[last], &joint, normal, scale) {
            Ok(Some((point, note))) => {
                notes.push(note);
                Some(point)
            }
            Ok(None) => None,
            Err(e) => {
                problems.push(e);
                None
            }
        }
    };
    if let Some(asked) = &selection.tip {
        let asked = asked.as_str();
        if asked == last {
            return match from_geometry(notes, problems) {
                Some(point) => Some(Tip {
                    link: last,
                    point,
                    path: vec![last],
                }),
                None => {
                    problems.push(MorphologyError::MissingTip { link: last.into() });
                    None
                }
            };
        }
        return match group.iter().find(|l| **l == asked) {
            Some(&link) => Some(Tip {
                link,
                point: origin_of(link),
                path: path_to(link),
            }),
            None => {
                problems.push(MorphologyError::UnknownTip {
                    link: asked.into(),
                    candidates: capped_list(std::iter::once(last).chain(group.iter().copied()), "'"),
                });
                None
            }
        };
    }
    // Leaves in file order (the depth-first order of the document).
    let position: HashMap<&str, usize> = frames.order.iter().enumerate().map(|(i, l)| (*l, i)).collect();
    leaves.sort_by_key(|l| position[l]);
    if let [only] = leaves.as_slice() {
        return Some(Tip {
            link: only,
            point: origin_of(only),
            path: path_to(only),
        });
    }
    if let Some((&first, rest)) = leaves.split_first() {
        let in_plane = |l: &str| {
            let d = origin_of(l) - origin_of(first);
            (d - normal * d.dot(normal)).norm()
        };
        if rest.iter().all(|l| in_plane(l) <= LENGTH_EPS * scale) {
            notes.push(Note::CoincidentTips {
                tip: first.into(),
                others: capped_list(rest.iter().copied(), "'"),
            });
            return Some(Tip {
                link: first,
                point: origin_of(first),
                path: path_to(first),
            });
        }
    }
    if let Some(point) = from_geometry(notes, problems) {
        return Some(Tip {
            link: last,
            point,
            path: vec![last],
        });
    }
    problems.push(if leaves.is_empty() {
        MorphologyError::MissingTip { link: last.into() }
    } else {
        MorphologyError::AmbiguousTip {
            link: last.into(),
            candidates: capped_list(leaves.iter().copied(), "'"),
        }
    });
    None
}

fn build(
    robot: &urdf_rs::Robot,
    prepared: &Prepared,
    selection: &Selection,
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
        &mut notes,
        &mut problems,
    );
    problems.check()?;
    let tip = tip.expect("no problem, so a tip");
    let plane = PlaneFrame::new(&chain, &frames, &tip, normal)?;
    let (joints, unlimited) = joint_specs(&chain.driven, &signs, prepared)?;
    let body = bodies(&tree, &driven, &chain);
    let mut links = link_specs(&tree, &frames, &chain, &body, &plane)?;
    let base_shapes = attach_shapes(robot, &tree, &frames, &driven, &body, &plane, &mut links);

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

/// Phase 6: the arm's plane, with its origin at the first joint and its +x
/// towards the tip in the zero posture, and the joints and the tip in it.
struct PlaneFrame {
    normal: Vector3<f64>,
    origin: Vector3<f64>,
    x_axis: Vector3<f64>,
    y_axis: Vector3<f64>,
    /// Every joint of the arm and the tip, projected on the plane (root-frame
    /// coordinates relative to the first joint).
    points: Vec<Vector3<f64>>,
}

impl PlaneFrame {
    fn new(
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
    fn project(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let d = p - self.origin;
        d - self.normal * d.dot(&self.normal)
    }

    /// A root-frame vector in plane coordinates.
    fn to_plane(&self, v: &Vector3<f64>) -> [f64; 2] {
        [v.dot(&self.x_axis), v.dot(&self.y_axis)]
    }
}

/// Phase 7: the joints' limits and dynamics parameters; also the revolute
/// joints without limits (treated as unlimited).
fn joint_specs<'a>(
    driven: &[&'a urdf_rs::Joint],
    signs: &[f64],
    prepared: &Prepared,
) -> Result<(Vec<JointSpec>, Vec<&'a str>), MorphologyError> {
    let mut problems = Problems::default();
    let mut joints = Vec::with_capacity(driven.len());
    let mut unlimited = Vec::new();
    for (j, &sign) in driven.iter().zip(signs) {
        let el = |what: &str| format!("joint '{}' <{what}>", j.name);
        let lim = &j.limit;
        let limits = written_limits(j, prepared);
        if matches!(j.joint_type, JointType::Revolute) && limits.is_none() {
            unlimited.push(j.name.as_str());
        }
        let (lower, upper) = match limits {
            None => (f64::NEG_INFINITY, f64::INFINITY),
            Some((lower, upper)) => {
                let checked = finite(lower, || el("limit lower")).and_then(|l| {
                    let u = finite(upper, || el("limit upper"))?;
                    if l >= u {
                        return Err(MorphologyError::InvalidLimits {
                            joint: j.name.to_string(),
                            lower: l,
                            upper: u,
                        });
                    }
                    Ok((l, u))
                });
                match checked {
                    Ok(v) => v,
                    Err(e) => {
                        problems.push(e);
                        (-1.0, 1.0)
                    }
                }
            }
        };
        let nonneg = |v: f64, what: &str| -> Result<f64, MorphologyError> {
            let v = finite(v, || el(what))?;
            if v < 0.0 {
                return Err(MorphologyError::InvalidNumber {
                    element: el(what),
                    value: v,
                    why: "must be >= 0",
                });
            }
            Ok(v)
        };
        let (effort, velocity, damping, friction) = match (|| {
            let (d, f) = match &j.dynamics {
                Some(d) => (
                    nonneg(d.damping, "dynamics damping")?,
                    nonneg(d.friction, "dynamics friction")?,
                ),
                None => (0.0, 0.0),
            };
            Ok::<_, MorphologyError>((
                nonneg(lim.effort, "limit effort")?,
                nonneg(lim.velocity, "limit velocity")?,
                d,
                f,
            ))
        })() {
            Ok(v) => v,
            Err(e) => {
                problems.push(e);
                (0.0, 0.0, 0.0, 0.0)
            }
        };
        joints.push(JointSpec {
            name: j.name.clone(),
            continuous: limits.is_none(),
            lower,
            upper,
            effort,
            velocity,
            damping,
            friction,
            sign,
        });
    }
    problems.check()?;
    Ok((joints, unlimited))
}

/// Which joint's body every link belongs to: links reached from the root
/// through fixed and locked joints belong to the body of the last joint of
/// the arm before them (none: the fixed base); links beyond a prismatic (or
/// other unsupported) joint belong to no body.
fn bodies<'a>(tree: &Tree<'a>, driven: &HashSet<&str>, chain: &Chain<'a>) -> HashMap<&'a str, usize> {
    let index: HashMap<&str, usize> = chain
        .driven
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    let mut body = HashMap::new();
    let mut stack: Vec<(&str, Option<usize>)> = vec![(tree.root, None)];
    while let Some((link, b)) = stack.pop() {
        if let Some(b) = b {
            body.insert(link, b);
        }
        for j in tree.kids(link).iter().rev() {
            let next = if driven.contains(j.name.as_str()) {
                Some(index[j.name.as_str()])
            } else if matches!(j.joint_type, JointType::Fixed) || is_movable(&j.joint_type) {
                b
            } else {
                continue;
            };
            stack.push((j.child.link.as_str(), next));
        }
    }
    body
}

/// Phase 8: per joint of the arm, its link's length and rest angle in the
/// plane, and the mass properties of every URDF link of its body (merged
/// in the link frame).
fn link_specs(
    tree: &Tree<'_>,
    frames: &Frames<'_>,
    chain: &Chain<'_>,
    body: &HashMap<&str, usize>,
    plane: &PlaneFrame,
) -> Result<Vec<LinkSpec>, MorphologyError> {
    let points = &plane.points;
    let mut links = Vec::with_capacity(chain.driven.len());
    let mut previous_angle = 0.0;
    for (i, joint) in chain.driven.iter().enumerate() {
        let seg = points[i + 1] - points[i];
        let [sx, sy] = plane.to_plane(&seg);
        let absolute = sy.atan2(sx);
        let (length, rest_angle) = (seg.norm(), absolute - previous_angle);
        previous_angle = absolute;
        let (sin, cos) = absolute.sin_cos();
        let to_link = |p: &Point3<f64>| {
            let [x, y] = plane.to_plane(&(plane.project(&p.coords) - points[i]));
            [x * cos + y * sin, -x * sin + y * cos]
        };
        let mut mass = 0.0;
        let mut first_moment = [0.0, 0.0];
        let mut parts = Vec::new();
        let mut radius = None;
        let own = joint.child.link.as_str();
        // The joint's own link first (its collision shape is the capsule's),
        // then the rest of the body in document order.
        let members = std::iter::once(own).chain(
            frames
                .order
                .iter()
                .copied()
                .filter(|l| *l != own && body.get(l) == Some(&i)),
        );
        for name in members {
            let Some(link) = tree.links.get(name).copied().flatten() else {
                continue;
            };
            let m = link_mass(link, &frames.of[name], &plane.normal)?;
            let c = to_link(&m.com);
            mass += m.mass;
            first_moment[0] += m.mass * c[0];
            first_moment[1] += m.mass * c[1];
            parts.push((m, c));
            if radius.is_none() {
                radius = collision_radius(link)?;
            }
        }
        let com = if mass > 0.0 {
            [first_moment[0] / mass, first_moment[1] / mass]
        } else {
            [length / 2.0, 0.0]
        };
        let inertia = parts
            .iter()
            .map(|(m, c)| m.inertia_n + m.mass * ((c[0] - com[0]).powi(2) + (c[1] - com[1]).powi(2)))
            .sum();
        links.push(LinkSpec {
            name: own.to_string(),
            length,
            rest_angle,
            mass,
            com,
            inertia,
            collision_radius: radius,
            shapes: Vec::new(),
        });
    }
    Ok(links)
}

/// The URDF's shapes (see [`LinkShape`](crate::model::LinkShape)) of every link of a body
/// (the links whose mass the body carries, [`bodies`]), each in the frame of
/// its link of the arm (origin at its joint in the plane, +x along the
/// link, +z the normal); returns those of the fixed base (the links reached
/// from the root before the first joint of the arm), in the plane frame.
fn attach_shapes(
    robot: &urdf_rs::Robot,
    tree: &Tree<'_>,
    frames: &Frames<'_>,
    driven: &HashSet<&str>,
    body: &HashMap<&str, usize>,
    plane: &PlaneFrame,
    links: &mut [LinkSpec],
) -> Vec<LinkShape> {
    let materials = material_colours(robot);
    let rotation = nalgebra::Rotation3::from_basis_unchecked(&[plane.x_axis, plane.y_axis, plane.normal]);
    let plane_frame = Isometry3::from_parts(
        Translation3::from(plane.origin),
        UnitQuaternion::from_rotation_matrix(&rotation),
    );
    let mut absolute = 0.0;
    let frames_of_bodies: Vec<Isometry3<f64>> = links
        .iter()
        .enumerate()
        .map(|(i, l)| {
            absolute += l.rest_angle;
            let [x, y] = plane.to_plane(&plane.points[i]);
            plane_frame
                * Isometry3::from_parts(
                    Translation3::new(x, y, 0.0),
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), absolute),
                )
        })
        .collect();
    // The fixed base: from the root through fixed and locked joints.
    let mut base_links = HashSet::new();
    let mut stack = vec![tree.root];
    while let Some(link) = stack.pop() {
        base_links.insert(link);
        for j in tree.kids(link) {
            let fixed = matches!(j.joint_type, JointType::Fixed) || is_movable(&j.joint_type);
            if fixed && !driven.contains(j.name.as_str()) {
                stack.push(j.child.link.as_str());
            }
        }
    }
    let mut base = Vec::new();
    for &name in &frames.order {
        let Some(link) = tree.links.get(name).copied().flatten() else {
            continue;
        };
        let frame = &frames.of[name];
        if let Some(&i) = body.get(name) {
            links[i]
                .shapes
                .extend(shapes_of(link, frame, &frames_of_bodies[i], &materials));
        } else if base_links.contains(name) {
            base.extend(shapes_of(link, frame, &plane_frame, &materials));
        }
    }
    base
}
