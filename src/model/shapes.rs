//! The shapes a URDF draws on its links, kept for viewers.
//!
//! Each movable link of a [`Morphology`](crate::model::Morphology) carries
//! the `<visual>` geometry of every URDF link merged into it (or, for a URDF
//! link without a `<visual>`, its `<collision>` geometry), expressed in the
//! link's frame: origin at the link's joint, +x along the link in the arm's
//! plane, +y in the plane, +z along the plane's normal. Nothing in learning
//! or physics reads these shapes (the physics uses the capsule radius of
//! [`LinkSpec::collision_radius`](crate::model::LinkSpec::collision_radius)),
//! so they are left out of the morphology's fingerprint, and a shape with a
//! non-finite or non-positive size is skipped rather than refused.

use std::collections::HashMap;
use std::path::PathBuf;

use nalgebra::{Isometry3, Translation3, UnitQuaternion};

/// The geometry of one URDF `<visual>` or `<collision>` element, in its
/// own frame (URDF conventions: cylinders and capsules along +z, centred).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ShapeGeometry {
    /// A box of full side lengths `size` (x, y, z).
    Box {
        /// Side lengths (m).
        size: [f64; 3],
    },
    /// A cylinder along +z, centred on the origin.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length along z (m).
        length: f64,
    },
    /// A capsule along +z, centred: `length` between the centres of its caps.
    Capsule {
        /// Radius (m).
        radius: f64,
        /// Distance between the centres of the two caps (m).
        length: f64,
    },
    /// A sphere centred on the origin.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A mesh file.
    Mesh {
        /// The file name as the URDF writes it (`package://...`, `file://...`, a path).
        filename: String,
        /// Scale per axis.
        scale: [f64; 3],
        /// The file on this machine, when the name could be resolved and the
        /// file is within the size bound: a path (relative to the URDF
        /// file's folder), a `file://` URI, or a `package://NAME/...` URI
        /// resolved without ROS (see [`Loader::package_path`](crate::model::Loader::package_path)).
        file: Option<PathBuf>,
    },
}

/// Which URDF element a shape comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ShapeSource {
    /// A `<visual>` element.
    Visual,
    /// A `<collision>` element (used for URDF links that have no visual).
    Collision,
}

/// One shape, placed in the frame of the link that carries it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct LinkShape {
    /// The URDF link whose element this is (a fixed child merged into the
    /// movable link, or the link itself).
    pub urdf_link: String,
    /// Visual or collision element.
    pub source: ShapeSource,
    /// The geometry.
    pub geometry: ShapeGeometry,
    /// The geometry's origin in the link frame (m).
    pub position: [f64; 3],
    /// The geometry's orientation in the link frame, a unit quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
    /// The material's colour (RGBA in 0..1), when the URDF gives one.
    pub rgba: Option<[f64; 4]>,
}

/// The colours of the robot's named materials (`<robot><material name>`),
/// which `<visual>` elements may refer to by name only.
pub(crate) fn material_colours(robot: &urdf_rs::Robot) -> HashMap<&str, [f64; 4]> {
    robot
        .materials
        .iter()
        .filter_map(|m| m.color.as_ref().map(|c| (m.name.as_str(), c.rgba.0)))
        .collect()
}

/// The shapes of URDF link `link`, whose frame in the root frame is
/// `frame`, expressed in `body`, the frame (in the root frame) of the link
/// that carries them: its visuals, or its collision elements when it has no
/// visual. Elements with non-finite numbers or non-positive sizes are
/// skipped.
pub(crate) fn shapes_of(
    link: &urdf_rs::Link,
    frame: &Isometry3<f64>,
    body: &Isometry3<f64>,
    materials: &HashMap<&str, [f64; 4]>,
) -> Vec<LinkShape> {
    let to_body = body.inverse() * frame;
    let place = |origin: &urdf_rs::Pose| -> Option<([f64; 3], [f64; 4])> {
        let [x, y, z] = origin.xyz.0;
        let [r, p, yaw] = origin.rpy.0;
        if ![x, y, z, r, p, yaw].iter().all(|v| v.is_finite()) {
            return None;
        }
        let local = Isometry3::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_euler_angles(r, p, yaw),
        );
        let pose = to_body * local;
        let t = pose.translation.vector;
        let q = pose.rotation.coords;
        Some(([t.x, t.y, t.z], [q.x, q.y, q.z, q.w]))
    };
    let mut shapes = Vec::new();
    if link.visual.is_empty() {
        for c in &link.collision {
            if let (Some((position, rotation)), Some(geometry)) = (place(&c.origin), geometry(&c.geometry)) {
                shapes.push(LinkShape {
                    urdf_link: link.name.clone(),
                    source: ShapeSource::Collision,
                    geometry,
                    position,
                    rotation,
                    rgba: None,
                });
            }
        }
    } else {
        for v in &link.visual {
            if let (Some((position, rotation)), Some(geometry)) = (place(&v.origin), geometry(&v.geometry)) {
                let rgba = v.material.as_ref().and_then(|m| {
                    m.color
                        .as_ref()
                        .map(|c| c.rgba.0)
                        .or_else(|| materials.get(m.name.as_str()).copied())
                });
                shapes.push(LinkShape {
                    urdf_link: link.name.clone(),
                    source: ShapeSource::Visual,
                    geometry,
                    position,
                    rotation,
                    rgba: rgba.filter(|c| c.iter().all(|v| v.is_finite())),
                });
            }
        }
    }
    shapes
}

fn positive(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite() && *v > 0.0)
}

fn geometry(g: &urdf_rs::Geometry) -> Option<ShapeGeometry> {
    use urdf_rs::Geometry;
    match g {
        Geometry::Box { size } => positive(&size.0).then_some(ShapeGeometry::Box { size: size.0 }),
        Geometry::Cylinder { radius, length } => {
            positive(&[*radius, *length]).then_some(ShapeGeometry::Cylinder {
                radius: *radius,
                length: *length,
            })
        }
        Geometry::Capsule { radius, length } => {
            (positive(&[*radius]) && length.is_finite() && *length >= 0.0).then_some(ShapeGeometry::Capsule {
                radius: *radius,
                length: *length,
            })
        }
        Geometry::Sphere { radius } => {
            positive(&[*radius]).then_some(ShapeGeometry::Sphere { radius: *radius })
        }
        Geometry::Mesh { filename, scale } => {
            let scale = scale.map_or([1.0; 3], |s| s.0);
            scale.iter().all(|s| s.is_finite()).then(|| ShapeGeometry::Mesh {
                filename: filename.clone(),
                scale,
                file: None,
            })
        }
    }
}

impl ShapeGeometry {
    /// A short description, for notes: `box 0.1 x 0.02 x 0.02`, `mesh 'package://...'`.
    pub fn describe(&self) -> String {
        match self {
            ShapeGeometry::Box { size } => format!("box {} x {} x {}", size[0], size[1], size[2]),
            ShapeGeometry::Cylinder { radius, length } => format!("cylinder r {radius} l {length}"),
            ShapeGeometry::Capsule { radius, length } => format!("capsule r {radius} l {length}"),
            ShapeGeometry::Sphere { radius } => format!("sphere r {radius}"),
            ShapeGeometry::Mesh { filename, .. } => format!("mesh '{filename}'"),
        }
    }
}
