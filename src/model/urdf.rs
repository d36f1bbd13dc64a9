//! Loading a [`Morphology`] from a URDF file with urdf-rs.
//!
//! The loader works in phases, each a function of its own:
//!
//! 1. [`structure`]: every joint of a supported type, every link known, one
//!    tree with a single root;
//! 2. [`main_path`]: the one path from the root that carries the movable
//!    joints, every link's frame on it, and the tip link;
//! 3. [`axes`]: all movable axes parallel to one normal (either sign);
//! 4. [`PlaneFrame`]: the arm's plane, its origin at the first joint and its
//!    +x towards the tip; the joints and the tip projected into it;
//! 5. [`joint_specs`]: limits, effort, velocity, damping and friction;
//! 6. [`link_specs`]: lengths, rest angles and the mass properties of every
//!    URDF link merged into the body of the movable joint before it.
//!
//! The result passes [`Morphology::validate`] last.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::error::MorphologyError;
use crate::model::morphology::{JointSpec, LENGTH_EPS, LinkSpec, Morphology, PARALLEL_EPS, finite};
use crate::model::shapes::{LinkShape, ShapeGeometry, material_colours, resolve_mesh, shapes_of};

impl Morphology {
    /// Reads and validates a URDF file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, MorphologyError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| MorphologyError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut morphology = Self::from_urdf_str(&text)?;
        morphology.resolve_meshes(path.parent().unwrap_or(Path::new("")));
        Ok(morphology)
    }

    /// Finds the files of the mesh shapes, relative to `folder` (the URDF
    /// file's folder; [`Morphology::from_file`] does this): see
    /// [`ShapeGeometry::Mesh`].
    pub fn resolve_meshes(&mut self, folder: &Path) {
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

    /// Parses and validates URDF text. Documents whose elements nest more
    /// than [`MAX_NESTING`] levels deep are refused before parsing (the XML
    /// parser's time grows with the square of the depth).
    pub fn from_urdf_str(text: &str) -> Result<Self, MorphologyError> {
        let depth = nesting_depth(text);
        if depth > MAX_NESTING {
            return Err(MorphologyError::TooDeep {
                depth,
                limit: MAX_NESTING,
            });
        }
        let robot = urdf_rs::read_from_string(text).map_err(|e| MorphologyError::Xml {
            message: e.to_string(),
        })?;
        Self::from_robot(&robot)
    }

    /// Validates an already parsed urdf-rs robot.
    pub fn from_robot(robot: &urdf_rs::Robot) -> Result<Self, MorphologyError> {
        build(robot)
    }
}

/// The deepest nesting of elements a URDF document may have (a URDF needs 5).
pub const MAX_NESTING: usize = 100;

/// A cheap estimate of the nesting depth of XML `text`'s elements: every
/// start tag `<name` opens a level, every end tag `</` and empty-element end
/// `/>` closes one; comments, processing instructions and declarations
/// (`<!`, `<?`) open none. Exact for documents without `<` or `/>` in
/// their comments.
fn nesting_depth(text: &str) -> usize {
    let b = text.as_bytes();
    let (mut depth, mut deepest) = (0usize, 0usize);
    for i in 0..b.len() {
        match (b[i], b.get(i + 1)) {
            (b'<', Some(b'/')) => depth = depth.saturating_sub(1),
            (b'<', Some(b'!' | b'?')) => {}
            (b'<', Some(_)) => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            (b'/', Some(b'>')) => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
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
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    ))
}

fn joint_kind(t: &urdf_rs::JointType) -> &'static str {
    use urdf_rs::JointType::*;
    match t {
        Revolute => "revolute",
        Continuous => "continuous",
        Prismatic => "prismatic",
        Fixed => "fixed",
        Floating => "floating",
        Planar => "planar",
        Spherical => "spherical",
    }
}

fn is_movable(t: &urdf_rs::JointType) -> bool {
    matches!(t, urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous)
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

fn collision_radius(link: &urdf_rs::Link) -> Result<Option<f64>, MorphologyError> {
    use urdf_rs::Geometry;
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
    let r = finite(r, || format!("link '{}' <collision> size", link.name))?;
    if r <= 0.0 {
        return Err(MorphologyError::InvalidNumber {
            element: format!("link '{}' <collision> size", link.name),
            value: r,
            why: "a collision shape must have a positive size",
        });
    }
    Ok(Some(r))
}

fn join_names<'a>(names: impl IntoIterator<Item = &'a str>) -> String {
    names
        .into_iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn build(robot: &urdf_rs::Robot) -> Result<Morphology, MorphologyError> {
    let tree = structure(robot)?;
    let path = main_path(&tree)?;
    let (normal, signs) = axes(&path.movable)?;
    let plane = PlaneFrame::new(&path, normal)?;
    let joints = joint_specs(&path.movable, &signs)?;
    let mut links = link_specs(&tree, &path, &plane)?;
    let base_shapes = attach_shapes(robot, &tree, &path, &plane, &mut links);
    let morphology = Morphology {
        name: robot.name.clone(),
        joints,
        links,
        tip_link: path.tip.to_string(),
        normal: [normal.x, normal.y, normal.z],
        base_shapes,
    };
    // Huge but finite numbers can still overflow on the way (a length of
    // 1e300 + 1e300): the last word belongs to the invariants.
    morphology.validate()?;
    Ok(morphology)
}

/// The robot as a tree: links by name, each link's child joints, the root.
struct Tree<'a> {
    by_name: HashMap<&'a str, &'a urdf_rs::Link>,
    children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    root: &'a str,
    /// Memo of [`Tree::has_movable`].
    movable_below: std::cell::RefCell<HashMap<&'a str, bool>>,
}

impl<'a> Tree<'a> {
    /// Does the subtree below `link` contain a movable joint? (Memoised; the
    /// structure is a tree, so the recursion terminates.)
    fn has_movable(&self, link: &'a str) -> bool {
        if let Some(&m) = self.movable_below.borrow().get(link) {
            return m;
        }
        let m = self.children.get(link).is_some_and(|js| {
            js.iter()
                .any(|j| is_movable(&j.joint_type) || self.has_movable(j.child.link.as_str()))
        });
        self.movable_below.borrow_mut().insert(link, m);
        m
    }
}

/// Phase 1: every joint type supported, every link known, one tree with a
/// single root.
fn structure(robot: &urdf_rs::Robot) -> Result<Tree<'_>, MorphologyError> {
    let by_name: HashMap<&str, &urdf_rs::Link> = robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    let mut parent_of: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    for j in &robot.joints {
        if !matches!(j.joint_type, urdf_rs::JointType::Fixed) && !is_movable(&j.joint_type) {
            return Err(MorphologyError::UnsupportedJoint {
                joint: j.name.clone(),
                kind: joint_kind(&j.joint_type).into(),
            });
        }
        for l in [&j.parent.link, &j.child.link] {
            if !by_name.contains_key(l.as_str()) {
                return Err(MorphologyError::UnknownLink {
                    joint: j.name.clone(),
                    link: l.clone(),
                });
            }
        }
        parent_of.entry(j.child.link.as_str()).or_default().push(j);
        children.entry(j.parent.link.as_str()).or_default().push(j);
    }
    for l in &robot.links {
        if let Some(js) = parent_of.get(l.name.as_str())
            && js.len() > 1
        {
            return Err(MorphologyError::LinkWithTwoParents {
                link: l.name.clone(),
                joints: join_names(js.iter().map(|j| j.name.as_str())),
            });
        }
    }
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|l| !parent_of.contains_key(l))
        .collect();
    if roots.len() != 1 {
        return Err(MorphologyError::RootNotUnique {
            roots: if roots.is_empty() {
                "none (the joints form a cycle)".into()
            } else {
                join_names(roots.iter().copied())
            },
        });
    }
    Ok(Tree {
        by_name,
        children,
        root: roots[0],
        movable_below: Default::default(),
    })
}

/// The path from the root through every movable joint to the tip.
struct MainPath<'a> {
    /// Every link's frame in the root frame.
    frames: HashMap<&'a str, Isometry3<f64>>,
    /// The movable joints, proximal first, with their frames.
    movable: Vec<(&'a urdf_rs::Joint, Isometry3<f64>)>,
    /// Links on the path, with the index of the movable joint whose body
    /// they belong to (None: the fixed base, before the first joint).
    links: Vec<(&'a str, Option<usize>)>,
    /// The end-effector link.
    tip: &'a str,
}

/// Phase 2: walk from the root along the one path that carries the movable
/// joints (then along the fixed end-effector chain), recording every link's
/// frame in the root frame.
fn main_path<'a>(tree: &Tree<'a>) -> Result<MainPath<'a>, MorphologyError> {
    let mut frames: HashMap<&str, Isometry3<f64>> = HashMap::new();
    frames.insert(tree.root, Isometry3::identity());
    let mut movable: Vec<(&urdf_rs::Joint, Isometry3<f64>)> = Vec::new();
    let mut links: Vec<(&str, Option<usize>)> = vec![(tree.root, None)];
    let mut current = tree.root;
    let mut tip = None;
    loop {
        let kids: &[&urdf_rs::Joint] = tree.children.get(current).map(|v| v.as_slice()).unwrap_or(&[]);
        let on_movable_part = movable.is_empty() || tree.has_movable(current);
        let next: Vec<&urdf_rs::Joint> = if on_movable_part {
            kids.iter()
                .copied()
                .filter(|j| is_movable(&j.joint_type) || tree.has_movable(j.child.link.as_str()))
                .collect()
        } else {
            // Past the last movable joint: follow the fixed end-effector chain.
            kids.to_vec()
        };
        let step = match next.as_slice() {
            [] => break,
            [one] => *one,
            many => {
                let joints = join_names(many.iter().map(|j| j.name.as_str()));
                return Err(if on_movable_part {
                    MorphologyError::BranchingChain {
                        link: current.into(),
                        joints,
                    }
                } else {
                    MorphologyError::AmbiguousTip {
                        link: current.into(),
                        joints,
                    }
                });
            }
        };
        let frame = frames[current] * isometry(&step.origin, || format!("joint '{}'", step.name))?;
        let child = step.child.link.as_str();
        frames.insert(child, frame);
        if is_movable(&step.joint_type) {
            movable.push((step, frame));
        } else if !movable.is_empty() && !tree.has_movable(child) {
            tip = Some(child);
        }
        links.push((child, movable.len().checked_sub(1)));
        current = child;
    }
    if movable.is_empty() {
        return Err(MorphologyError::NoMovableJoint);
    }
    let Some(tip) = tip else {
        return Err(MorphologyError::MissingTip { link: current.into() });
    };
    Ok(MainPath {
        frames,
        movable,
        links,
        tip,
    })
}

/// Phase 3: every movable axis parallel to the first one. Returns the plane
/// normal (the first joint's axis in the root frame) and each joint's sign.
fn axes(movable: &[(&urdf_rs::Joint, Isometry3<f64>)]) -> Result<(Vector3<f64>, Vec<f64>), MorphologyError> {
    let mut axes = Vec::with_capacity(movable.len());
    for (j, frame) in movable {
        let a = j.axis.xyz.0;
        // Scaled by its largest component first, so that neither a huge
        // nor a tiny axis over- or underflows on the way to unit length.
        let largest = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if !a.iter().all(|x| x.is_finite()) || largest == 0.0 {
            return Err(MorphologyError::InvalidAxis {
                joint: j.name.clone(),
                axis: a,
            });
        }
        let local = Vector3::from(a) / largest;
        axes.push(frame.rotation * local.normalize());
    }
    let normal = axes[0];
    let mut signs = Vec::with_capacity(axes.len());
    for ((j, _), a) in movable.iter().zip(&axes) {
        if a.cross(&normal).norm() > PARALLEL_EPS {
            let r = |v: &Vector3<f64>| [v.x, v.y, v.z].map(|c| (c * 1e9).round() / 1e9);
            return Err(MorphologyError::NonParallelAxes {
                joint: j.name.clone(),
                axis: r(a),
                first: movable[0].0.name.clone(),
                first_axis: r(&normal),
            });
        }
        signs.push(a.dot(&normal).signum());
    }
    Ok((normal, signs))
}

/// Phase 4: the arm's plane, with its origin at the first joint and its +x
/// towards the tip in the zero posture, and the joints and the tip in it.
struct PlaneFrame {
    normal: Vector3<f64>,
    origin: Vector3<f64>,
    x_axis: Vector3<f64>,
    y_axis: Vector3<f64>,
    /// Every movable joint and the tip, projected on the plane (root-frame
    /// coordinates relative to the first joint).
    points: Vec<Vector3<f64>>,
}

impl PlaneFrame {
    fn new(path: &MainPath<'_>, normal: Vector3<f64>) -> Result<Self, MorphologyError> {
        let origin = path.movable[0].1.translation.vector;
        let mut plane = PlaneFrame {
            normal,
            origin,
            x_axis: Vector3::x(),
            y_axis: Vector3::y(),
            points: Vec::new(),
        };
        let mut points: Vec<Vector3<f64>> = path
            .movable
            .iter()
            .map(|(_, f)| plane.project(&f.translation.vector))
            .collect();
        points.push(plane.project(&path.frames[path.tip].translation.vector));
        let scale = points.iter().map(|p| p.norm()).fold(1.0, f64::max);
        for (i, w) in points.windows(2).enumerate() {
            if (w[1] - w[0]).norm() <= LENGTH_EPS * scale {
                return Err(MorphologyError::ZeroLengthLink {
                    link: path.movable[i].0.child.link.clone(),
                });
            }
        }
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

/// Phase 5: the movable joints' limits and dynamics parameters.
fn joint_specs(
    movable: &[(&urdf_rs::Joint, Isometry3<f64>)],
    signs: &[f64],
) -> Result<Vec<JointSpec>, MorphologyError> {
    let mut joints = Vec::with_capacity(movable.len());
    for ((j, _), &sign) in movable.iter().zip(signs) {
        let el = |what: &str| format!("joint '{}' <{what}>", j.name);
        let continuous = matches!(j.joint_type, urdf_rs::JointType::Continuous);
        let lim = &j.limit;
        let (lower, upper) = if continuous {
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            let lower = finite(lim.lower, || el("limit lower"))?;
            let upper = finite(lim.upper, || el("limit upper"))?;
            if lower >= upper {
                return Err(MorphologyError::InvalidLimits {
                    joint: j.name.clone(),
                    lower,
                    upper,
                });
            }
            (lower, upper)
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
        let effort = nonneg(lim.effort, "limit effort")?;
        let velocity = nonneg(lim.velocity, "limit velocity")?;
        let (damping, friction) = match &j.dynamics {
            Some(d) => (
                nonneg(d.damping, "dynamics damping")?,
                nonneg(d.friction, "dynamics friction")?,
            ),
            None => (0.0, 0.0),
        };
        joints.push(JointSpec {
            name: j.name.clone(),
            continuous,
            lower,
            upper,
            effort,
            velocity,
            damping,
            friction,
            sign,
        });
    }
    Ok(joints)
}

/// Phase 6: per movable joint, its link's length and rest angle in the
/// plane, and the mass properties of every URDF link on the path that
/// belongs to its body (merged in the link frame).
fn link_specs(
    tree: &Tree<'_>,
    path: &MainPath<'_>,
    plane: &PlaneFrame,
) -> Result<Vec<LinkSpec>, MorphologyError> {
    let points = &plane.points;
    let mut links = Vec::with_capacity(path.movable.len());
    let mut previous_angle = 0.0;
    for i in 0..path.movable.len() {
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
        for &(name, body) in &path.links {
            if body != Some(i) {
                continue;
            }
            let link = tree.by_name[name];
            let m = link_mass(link, &path.frames[name], &plane.normal)?;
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
            name: path.movable[i].0.child.link.clone(),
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

/// The URDF's shapes (see [`crate::model::shapes`]) of every link on the
/// main path, each in the frame of the movable link it is merged into
/// (origin at its joint in the plane, +x along the link, +z the normal);
/// returns those of the fixed base, in the plane frame.
fn attach_shapes(
    robot: &urdf_rs::Robot,
    tree: &Tree<'_>,
    path: &MainPath<'_>,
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
    let bodies: Vec<Isometry3<f64>> = links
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
    let mut base = Vec::new();
    for &(name, body) in &path.links {
        let link = tree.by_name[name];
        let frame = &path.frames[name];
        match body {
            Some(i) => links[i]
                .shapes
                .extend(shapes_of(link, frame, &bodies[i], &materials)),
            None => base.extend(shapes_of(link, frame, &plane_frame, &materials)),
        }
    }
    base
}
