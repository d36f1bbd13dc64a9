//! Phases 7 and 8, the specifications: the joints' limits and dynamics,
//! the links' lengths, rest angles and mass properties, and the URDF shapes
//! of every body.

use std::collections::{HashMap, HashSet};

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use urdf_rs::{Geometry, JointType};

use crate::error::MorphologyError;
use crate::model::morphology::{JointSpec, LinkSpec, finite};
use crate::model::shapes::{LinkShape, material_colours, shapes_of};
use crate::model::urdf::common::{Problems, is_movable, isometry, positive_size, written_limits};
use crate::model::urdf::frames::Frames;
use crate::model::urdf::plane::PlaneFrame;
use crate::model::urdf::select::Chain;
use crate::model::urdf::structure::Tree;
use crate::model::urdf_xml::Prepared;

/// Phase 7: the joints' limits and dynamics parameters; also the revolute
/// joints without limits (treated as unlimited).
pub(super) fn joint_specs<'a>(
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
pub(super) fn bodies<'a>(
    tree: &Tree<'a>,
    driven: &HashSet<&str>,
    chain: &Chain<'a>,
) -> HashMap<&'a str, usize> {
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
pub(super) fn link_specs(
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

/// The URDF's shapes (see [`LinkShape`](crate::model::LinkShape)) of every link of a body
/// (the links whose mass the body carries, [`bodies`]), each in the frame of
/// its link of the arm (origin at its joint in the plane, +x along the
/// link, +z the normal); returns those of the fixed base (the links reached
/// from the root before the first joint of the arm), in the plane frame.
pub(super) fn attach_shapes(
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
