//! Arm morphologies: URDF files validated into planar serial chains.
//!
//! A [`Morphology`] is what the rest of the crate needs to know about an arm:
//! the movable joints from shoulder to tip, each link's length in the arm's
//! plane, its mass properties and the joint limits. It is read from a URDF
//! file with urdf-rs and validated:
//!
//! * the links form one tree with a single root; the movable joints lie on
//!   one path from the root to the tip (side branches of fixed links are
//!   ignored);
//! * movable joints are `revolute` (limited) or `continuous` (unlimited);
//!   `fixed` joints are merged into their parent link; `prismatic`,
//!   `floating`, `planar` and `spherical` joints are refused;
//! * all movable axes are parallel to one direction `n` (either sign): the
//!   plane of the arm is the plane through the first joint orthogonal to `n`;
//!   a joint whose axis is `-n` turns the other way, which is taken care of;
//! * the arm's plane frame has its origin at the first joint, its +x axis
//!   from the first joint to the tip in the zero posture, and +y = n × x;
//! * the link driven by joint `i` reaches from joint `i` to joint `i + 1`,
//!   and the last one from the last joint to the tip: the origin of the last
//!   fixed link after the last movable joint (so a URDF must end in a fixed
//!   end-effector link). Lengths are measured in the plane; offsets along
//!   `n` are allowed and ignored.
//!
//! # Limitations
//! Visual elements, materials, meshes, `<mimic>`, `<calibration>` and
//! `<safety_controller>` are ignored. `package://` URIs and xacro are never
//! resolved (no ROS tools are called). The collision geometry of a link only
//! gives the radius of the capsule the physics uses along the link.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::error::MorphologyError;

pub use urdf_rs;

/// Tolerance, relative to the arm's size, below which a length counts as zero.
const LENGTH_EPS: f64 = 1e-9;
/// Tolerance on |a × n| for two unit axes to count as parallel.
const PARALLEL_EPS: f64 = 1e-6;

/// One movable joint of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// The joint's URDF name.
    pub name: String,
    /// `true` for a `continuous` joint (no position limits).
    pub continuous: bool,
    /// Lower position limit in radians (`-inf` for a continuous joint).
    pub lower: f64,
    /// Upper position limit in radians (`+inf` for a continuous joint).
    pub upper: f64,
    /// Maximum effort (torque, N m) from `<limit effort>`; 0 when not given.
    pub effort: f64,
    /// Maximum velocity (rad/s) from `<limit velocity>`; 0 when not given.
    pub velocity: f64,
    /// Viscous damping from `<dynamics damping>`; 0 when not given.
    pub damping: f64,
    /// Coulomb friction from `<dynamics friction>`; 0 when not given.
    pub friction: f64,
    /// +1 when the URDF axis is the plane normal, -1 when it is its opposite:
    /// a positive URDF angle turns the arm by `sign * q` in the plane.
    pub sign: f64,
}

/// One link of the chain: the rigid segment driven by one movable joint,
/// with every fixed child merged into it.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkSpec {
    /// The URDF name of the link the joint drives.
    pub name: String,
    /// Length in the plane, from this link's joint to the next joint or the tip.
    pub length: f64,
    /// Angle of the link in the plane relative to the previous link in the
    /// zero posture (for the first link: relative to the plane's +x).
    /// Zero for a straight arm.
    pub rest_angle: f64,
    /// Total mass (kg) of the link and its merged fixed children.
    pub mass: f64,
    /// Centre of mass in the link frame (origin at the joint, +x along the link).
    pub com: [f64; 2],
    /// Moment of inertia about the plane normal through the centre of mass.
    pub inertia: f64,
    /// Radius of the collision capsule along the link, from the URDF's
    /// `<collision>` geometry, if any.
    pub collision_radius: Option<f64>,
}

/// A planar serial chain of revolute joints, validated from a URDF.
#[derive(Debug, Clone, PartialEq)]
pub struct Morphology {
    /// The robot's name from `<robot name>`.
    pub name: String,
    /// Movable joints, proximal (shoulder) first.
    pub joints: Vec<JointSpec>,
    /// Links, `links[i]` driven by `joints[i]`.
    pub links: Vec<LinkSpec>,
    /// The URDF link whose origin is the end effector.
    pub tip_link: String,
    /// The plane normal in the URDF root frame (unit vector).
    pub normal: [f64; 3],
}

impl Morphology {
    /// Reads and validates a URDF file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, MorphologyError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| MorphologyError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_urdf_str(&text)
    }

    /// Parses and validates URDF text. Documents whose elements nest more
    /// than [`MAX_NESTING`] levels deep are refused before parsing (the XML
    /// parser's time grows with the square of the depth).
    pub fn from_urdf_str(text: &str) -> Result<Self, MorphologyError> {
        let depth = nesting_depth(text);
        if depth > MAX_NESTING {
            return Err(MorphologyError::TooDeep { depth });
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

    /// A straight planar chain with the given link lengths, for tests and
    /// quick experiments without a file: unit mass per unit length, thin-rod
    /// inertia, joints limited to ±π.
    pub fn planar_chain(name: &str, lengths: &[f64]) -> Result<Self, MorphologyError> {
        if lengths.is_empty() {
            return Err(MorphologyError::NoMovableJoint);
        }
        let mut joints = Vec::new();
        let mut links = Vec::new();
        for (i, &l) in lengths.iter().enumerate() {
            let link = format!("link{}", i + 1);
            finite(l, || format!("link '{link}' length"))?;
            if l <= LENGTH_EPS {
                return Err(MorphologyError::ZeroLengthLink { link });
            }
            joints.push(JointSpec {
                name: format!("joint{}", i + 1),
                continuous: false,
                lower: -std::f64::consts::PI,
                upper: std::f64::consts::PI,
                effort: 100.0,
                velocity: 100.0,
                damping: 0.0,
                friction: 0.0,
                sign: 1.0,
            });
            links.push(LinkSpec {
                name: link,
                length: l,
                rest_angle: 0.0,
                mass: l,
                com: [l / 2.0, 0.0],
                inertia: l * l * l / 12.0,
                collision_radius: None,
            });
        }
        Ok(Self {
            name: name.to_string(),
            joints,
            links,
            tip_link: "tip".into(),
            normal: [0.0, 0.0, 1.0],
        })
    }

    /// Checks the invariants every morphology this crate builds obeys, for
    /// one assembled by hand (the fields are public): at least one joint,
    /// one link per joint, finite positive link lengths with a finite sum,
    /// finite rest angles, centres of mass and collision radii, non-negative
    /// masses and inertias, limits `lower < upper` (or a continuous joint),
    /// non-negative effort, velocity, damping and friction, joint signs of
    /// ±1 and a unit plane normal. The URDF loader ends with this check.
    pub fn validate(&self) -> Result<(), MorphologyError> {
        let bad = |element: String, value: f64, why: &'static str| {
            Err(MorphologyError::InvalidNumber { element, value, why })
        };
        if self.joints.is_empty() {
            return Err(MorphologyError::NoMovableJoint);
        }
        if self.links.len() != self.joints.len() {
            return bad(
                "the morphology's links".into(),
                self.links.len() as f64,
                "there must be exactly one link per joint",
            );
        }
        for l in &self.links {
            let el = |what: &str| format!("link '{}' {what}", l.name);
            if !l.length.is_finite() {
                return bad(
                    el("length"),
                    l.length,
                    "a link length must be finite (are the <origin> coordinates too large?)",
                );
            }
            if l.length <= 0.0 {
                return Err(MorphologyError::ZeroLengthLink { link: l.name.clone() });
            }
            for (v, what) in [
                (l.rest_angle, "rest angle"),
                (l.com[0], "centre of mass x"),
                (l.com[1], "centre of mass y"),
            ] {
                if !v.is_finite() {
                    return bad(
                        el(what),
                        v,
                        "must be a finite number (are the numbers too large?)",
                    );
                }
            }
            for (v, what) in [(l.mass, "mass"), (l.inertia, "inertia")] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(
                        el(what),
                        v,
                        "must be a finite number >= 0 (are the numbers too large?)",
                    );
                }
            }
            if let Some(r) = l.collision_radius
                && !(r.is_finite() && r > 0.0)
            {
                return bad(el("collision radius"), r, "must be a finite number > 0");
            }
        }
        let total = self.total_length();
        if !total.is_finite() {
            return bad(
                "the arm's total length".into(),
                total,
                "must be finite (are the <origin> coordinates too large?)",
            );
        }
        for j in &self.joints {
            let el = |what: &str| format!("joint '{}' {what}", j.name);
            if j.continuous {
                if j.lower != f64::NEG_INFINITY || j.upper != f64::INFINITY {
                    return bad(
                        el("limits"),
                        j.lower,
                        "a continuous joint has no limits (-inf, inf)",
                    );
                }
            } else if !(j.lower.is_finite() && j.upper.is_finite() && j.lower < j.upper) {
                return Err(MorphologyError::InvalidLimits {
                    joint: j.name.clone(),
                    lower: j.lower,
                    upper: j.upper,
                });
            }
            for (v, what) in [
                (j.effort, "effort"),
                (j.velocity, "velocity"),
                (j.damping, "damping"),
                (j.friction, "friction"),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(el(what), v, "must be a finite number >= 0");
                }
            }
            if j.sign != 1.0 && j.sign != -1.0 {
                return bad(el("sign"), j.sign, "must be +1 or -1");
            }
        }
        let n = self.normal;
        let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let off = (norm - 1.0).abs();
        if off.is_nan() || off >= 1e-9 {
            return bad("the plane normal".into(), norm, "must be a unit vector");
        }
        Ok(())
    }

    /// Number of movable joints (degrees of freedom).
    pub fn dofs(&self) -> usize {
        self.joints.len()
    }

    /// Link lengths in the plane, proximal first.
    pub fn lengths(&self) -> Vec<f64> {
        self.links.iter().map(|l| l.length).collect()
    }

    /// Sum of the link lengths: the reach of the straight arm.
    pub fn total_length(&self) -> f64 {
        self.links.iter().map(|l| l.length).sum()
    }

    /// `true` when every link rests straight along its predecessor (the
    /// paper's arms), so that the zero posture is a straight line along +x.
    pub fn is_straight(&self) -> bool {
        self.links.iter().all(|l| l.rest_angle.abs() < 1e-12)
    }

    /// Planar forward kinematics computed analytically (no physics engine):
    /// the positions of every joint and of the tip, in the plane frame.
    /// `q` holds one angle per joint in the URDF's sign convention.
    pub fn joint_positions(&self, q: &[f64]) -> Vec<[f64; 2]> {
        std::iter::once([0.0, 0.0]).chain(self.link_ends(q)).collect()
    }

    /// The end effector's position (analytic forward kinematics, no allocation).
    pub fn end_effector(&self, q: &[f64]) -> [f64; 2] {
        self.link_ends(q).last().unwrap_or([0.0, 0.0])
    }

    /// The far end of every link at angles `q`, proximal first.
    fn link_ends<'a>(&'a self, q: &'a [f64]) -> impl Iterator<Item = [f64; 2]> + 'a {
        self.links.iter().zip(&self.joints).zip(q).scan(
            (0.0, 0.0, 0.0),
            |(x, y, angle), ((link, joint), qi)| {
                *angle += link.rest_angle + joint.sign * qi;
                let (sin, cos) = angle.sin_cos();
                *x += link.length * cos;
                *y += link.length * sin;
                Some([*x, *y])
            },
        )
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

fn finite(value: f64, element: impl FnOnce() -> String) -> Result<f64, MorphologyError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MorphologyError::InvalidNumber {
            element: element(),
            value,
            why: "must be a finite number",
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
    // 1. Structure: every joint type supported, every link known, a tree.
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
    let root = roots[0];

    // Does the subtree below `link` contain a movable joint? (Memoised; the
    // structure is a tree, so the recursion terminates.)
    fn has_movable<'a>(
        link: &'a str,
        children: &HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
        memo: &mut HashMap<&'a str, bool>,
    ) -> bool {
        if let Some(&m) = memo.get(link) {
            return m;
        }
        let m = children.get(link).is_some_and(|js| {
            js.iter()
                .any(|j| is_movable(&j.joint_type) || has_movable(j.child.link.as_str(), children, memo))
        });
        memo.insert(link, m);
        m
    }
    let mut memo = HashMap::new();

    // 2. Walk from the root along the one path that carries the movable
    //    joints, recording every link's frame in the root frame.
    let mut frames: HashMap<&str, Isometry3<f64>> = HashMap::new();
    frames.insert(root, Isometry3::identity());
    let mut movable: Vec<(&urdf_rs::Joint, Isometry3<f64>)> = Vec::new();
    // Links on the main path, with the index of the movable joint whose body
    // they belong to (None: the fixed base, before the first joint).
    let mut path_links: Vec<(&str, Option<usize>)> = vec![(root, None)];
    let mut current = root;
    let mut tip = None;
    loop {
        let kids: &[&urdf_rs::Joint] = children.get(current).map(|v| v.as_slice()).unwrap_or(&[]);
        let next: Vec<&urdf_rs::Joint> = if movable.is_empty() || has_movable(current, &children, &mut memo) {
            kids.iter()
                .copied()
                .filter(|j| {
                    is_movable(&j.joint_type) || has_movable(j.child.link.as_str(), &children, &mut memo)
                })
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
                return Err(
                    if movable.is_empty() || has_movable(current, &children, &mut memo) {
                        MorphologyError::BranchingChain {
                            link: current.into(),
                            joints,
                        }
                    } else {
                        MorphologyError::AmbiguousTip {
                            link: current.into(),
                            joints,
                        }
                    },
                );
            }
        };
        let parent_frame = frames[current];
        let frame = parent_frame * isometry(&step.origin, || format!("joint '{}'", step.name))?;
        let child = step.child.link.as_str();
        frames.insert(child, frame);
        if is_movable(&step.joint_type) {
            movable.push((step, frame));
        } else if !movable.is_empty() && !has_movable(child, &children, &mut memo) {
            tip = Some(child);
        }
        path_links.push((child, movable.len().checked_sub(1)));
        current = child;
    }
    if movable.is_empty() {
        return Err(MorphologyError::NoMovableJoint);
    }
    let Some(tip) = tip else {
        return Err(MorphologyError::MissingTip { link: current.into() });
    };

    // 3. Axes: all parallel to the first one.
    let mut axes = Vec::with_capacity(movable.len());
    for (j, frame) in &movable {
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

    // 4. The plane frame: origin at the first joint, +x towards the tip.
    let origin = movable[0].1.translation.vector;
    let project = |p: &Vector3<f64>| {
        let d = p - origin;
        d - normal * d.dot(&normal)
    };
    let mut points: Vec<Vector3<f64>> = movable
        .iter()
        .map(|(_, f)| project(&f.translation.vector))
        .collect();
    points.push(project(&frames[tip].translation.vector));
    let scale = points.iter().map(|p| p.norm()).fold(1.0, f64::max);
    for (i, w) in points.windows(2).enumerate() {
        if (w[1] - w[0]).norm() <= LENGTH_EPS * scale {
            return Err(MorphologyError::ZeroLengthLink {
                link: movable[i].0.child.link.clone(),
            });
        }
    }
    let reach = points[points.len() - 1];
    let x_axis = if reach.norm() > LENGTH_EPS * scale {
        reach.normalize()
    } else {
        (points[1] - points[0]).normalize()
    };
    let y_axis = normal.cross(&x_axis);
    let to_plane = |v: &Vector3<f64>| [v.dot(&x_axis), v.dot(&y_axis)];

    // 5. Joints and links in plane coordinates.
    let mut joints = Vec::with_capacity(movable.len());
    let mut specs = Vec::with_capacity(movable.len());
    let mut previous_angle = 0.0;
    for (i, ((j, _), sign)) in movable.iter().zip(signs).enumerate() {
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
        let seg = points[i + 1] - points[i];
        let [sx, sy] = to_plane(&seg);
        let absolute = sy.atan2(sx);
        specs.push((seg.norm(), absolute - previous_angle, absolute));
        previous_angle = absolute;
    }

    // 6. Mass properties: every URDF link on the path belongs to the body of
    //    the last movable joint before it; merge them in the link frame.
    let mut links = Vec::with_capacity(movable.len());
    for (i, &(length, rest_angle, absolute)) in specs.iter().enumerate() {
        let (sin, cos) = absolute.sin_cos();
        let to_link = |p: &Point3<f64>| {
            let [x, y] = to_plane(&(project(&p.coords) - points[i]));
            [x * cos + y * sin, -x * sin + y * cos]
        };
        let mut mass = 0.0;
        let mut first_moment = [0.0, 0.0];
        let mut parts = Vec::new();
        let mut radius = None;
        for &(name, body) in &path_links {
            if body != Some(i) {
                continue;
            }
            let link = by_name[name];
            let m = link_mass(link, &frames[name], &normal)?;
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
            name: movable[i].0.child.link.clone(),
            length,
            rest_angle,
            mass,
            com,
            inertia,
            collision_radius: radius,
        });
    }

    let morphology = Morphology {
        name: robot.name.clone(),
        joints,
        links,
        tip_link: tip.to_string(),
        normal: [normal.x, normal.y, normal.z],
    };
    // Huge but finite numbers can still overflow on the way (a length of
    // 1e300 + 1e300): the last word belongs to the invariants.
    morphology.validate()?;
    Ok(morphology)
}

/// Writes the URDF of a straight planar arm with the given link lengths:
/// joints `joint1..jointM` about +z, links `link1..linkM` of uniform density
/// (1 kg per metre, thin-rod inertia) each with a cylinder collision shape of
/// radius `0.01` along the link, revolute limits ±π, and a fixed `tip` link
/// at the end. The arms in `urdf/` were written by this function
/// (`pdff urdf --lengths ...` calls it).
pub fn planar_arm_urdf(name: &str, lengths: &[f64]) -> String {
    const RADIUS: f64 = 0.01;
    const EFFORT: f64 = 50.0;
    const VELOCITY: f64 = 20.0;
    let mut s = String::new();
    let total: f64 = lengths.iter().sum();
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str(&format!(
        "<!-- {name}: planar arm, {} revolute joints about z, total length {total}. \
         Written by pdff::morphology::planar_arm_urdf. -->\n",
        lengths.len()
    ));
    s.push_str(&format!("<robot name=\"{name}\">\n"));
    s.push_str("  <link name=\"base\"/>\n");
    let mut parent = "base".to_string();
    let mut offset = 0.0;
    for (i, &l) in lengths.iter().enumerate() {
        let n = i + 1;
        let m = l; // 1 kg per metre
        let izz = m * l * l / 12.0;
        let ixx = m * RADIUS * RADIUS / 2.0;
        s.push_str(&format!(
            r#"  <link name="link{n}">
    <inertial>
      <origin xyz="{half} 0 0" rpy="0 0 0"/>
      <mass value="{m}"/>
      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{izz}" iyz="0" izz="{izz}"/>
    </inertial>
    <visual>
      <origin xyz="{half} 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="{RADIUS}" length="{l}"/></geometry>
    </visual>
    <collision>
      <origin xyz="{half} 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="{RADIUS}" length="{l}"/></geometry>
    </collision>
  </link>
  <joint name="joint{n}" type="revolute">
    <parent link="{parent}"/>
    <child link="link{n}"/>
    <origin xyz="{offset} 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="{EFFORT}" velocity="{VELOCITY}"/>
    <dynamics damping="0" friction="0"/>
  </joint>
"#,
            half = l / 2.0,
        ));
        parent = format!("link{n}");
        offset = l;
    }
    s.push_str(&format!(
        r#"  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="{parent}"/>
    <child link="tip"/>
    <origin xyz="{offset} 0 0" rpy="0 0 0"/>
  </joint>
</robot>
"#
    ));
    s
}

/// The three morphologies of the paper (SPEC §1), each with 6 joints and
/// total length 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperArm {
    /// Relative lengths 1.5, 1.25, 0.4, 0.15, 0.15, 0.1 (upper arm, forearm,
    /// hand, finger phalanges), normalised to sum 1.
    Human,
    /// Six links of 1/6.
    Equidistant,
    /// The human lengths reversed: the longest link is the most distal.
    InvertedHuman,
}

impl PaperArm {
    /// All three, in the paper's order.
    pub const ALL: [PaperArm; 3] = [PaperArm::Human, PaperArm::Equidistant, PaperArm::InvertedHuman];

    /// Link lengths, proximal first, summing to 1.
    pub fn lengths(self) -> Vec<f64> {
        const HUMAN: [f64; 6] = [1.5, 1.25, 0.4, 0.15, 0.15, 0.1];
        let total: f64 = HUMAN.iter().sum();
        let human = HUMAN.map(|l| l / total);
        match self {
            PaperArm::Human => human.to_vec(),
            PaperArm::Equidistant => vec![1.0 / 6.0; 6],
            PaperArm::InvertedHuman => human.iter().rev().copied().collect(),
        }
    }

    /// The short name used for files and reports: `human`, `equidistant`,
    /// `inverted_human`.
    pub fn name(self) -> &'static str {
        match self {
            PaperArm::Human => "human",
            PaperArm::Equidistant => "equidistant",
            PaperArm::InvertedHuman => "inverted_human",
        }
    }
}
