//! What the URDF loader is asked for ([`Selection`]), what it assumed
//! ([`Note`]) and what it found besides the chain ([`LoadInfo`]), and the
//! bounded reading of a URDF file (`read_urdf`).

use std::io::Read;
use std::path::Path;

use crate::error::{IoError, MorphologyError};

/// The largest URDF file read by default (16 MiB): the largest published
/// robot descriptions without meshes are a few hundred kB.
pub const MAX_URDF_BYTES: u64 = 16 << 20;

pub(crate) use crate::error::{LISTED_NAMES, capped_list, capped_list_of};

/// Which planar chain to carve out of a URDF (`pdff --joints/--lock/--tip`).
///
/// The default takes every `revolute` and `continuous` joint as a joint of
/// the arm and picks the tip by the rule of [`Loader`](crate::model::Loader);
/// [`Selection::joints`], [`Selection::lock`] and [`Selection::tip`] say
/// otherwise.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct Selection {
    /// The joints of the arm (any order; they must lie on one path from the
    /// root). `None`: every revolute and continuous joint not in `locks`.
    /// Every other revolute or continuous joint between the base and the tip
    /// is locked: at its angle in `locks`, else at 0.
    pub joints: Option<Vec<String>>,
    /// Angles (radians, URDF convention) of locked joints. A locked angle
    /// must lie within the joint's limits.
    pub locks: Vec<(String, f64)>,
    /// The end-effector link; `None`: the documented rule.
    pub tip: Option<String>,
}

impl Selection {
    /// Every revolute and continuous joint, the tip by the rule.
    pub fn all() -> Self {
        Self::default()
    }

    /// Just these joints (every other movable joint locked at 0).
    pub fn joints<S: Into<String>>(names: impl IntoIterator<Item = S>) -> Self {
        Self {
            joints: Some(names.into_iter().map(Into::into).collect()),
            ..Self::default()
        }
    }

    /// Locks `joint` at `angle` (radians).
    pub fn lock(mut self, joint: impl Into<String>, angle: f64) -> Self {
        self.locks.push((joint.into(), angle));
        self
    }

    /// Takes `link` as the tip.
    pub fn tip(mut self, link: impl Into<String>) -> Self {
        self.tip = Some(link.into());
        self
    }
}

/// Something the loader assumed or left out: each a documented leniency
/// (the guide, chapter *Bringing your own robot*), shown by `pdff inspect`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Note {
    /// Extension elements (`<gazebo>` blocks, `<transmission>`s, ...),
    /// children of `<robot>` that are no link, joint or material: ignored,
    /// with what they hold.
    ExtensionsIgnored {
        /// How many `<gazebo>` blocks.
        gazebo: usize,
        /// The others, counted by name: `1 <transmission>`.
        others: String,
    },
    /// `<material>` elements without `name` (urdf-rs requires one): read
    /// as unnamed; materials are not used.
    UnnamedMaterial {
        /// Their lines, capped.
        lines: String,
        /// How many.
        count: usize,
    },
    /// `<limit>` without `velocity` (urdf-rs requires it): read as 0, not given.
    LimitWithoutVelocity {
        /// The joints, capped.
        joints: String,
        /// How many.
        count: usize,
    },
    /// Joints of the arm without `<axis>`: the URDF default, x.
    DefaultAxis {
        /// The joints, capped.
        joints: String,
        /// How many.
        count: usize,
    },
    /// Revolute joints of the arm whose `<limit>` has no `lower`/`upper`, or
    /// 0/0: treated as unlimited (kinematic mode never uses limits; dynamic
    /// mode simulates them without limits).
    UnlimitedRevolute {
        /// The joints, capped.
        joints: String,
        /// How many.
        count: usize,
    },
    /// A joint's parent link is not declared (Drake's and Gazebo's `world`):
    /// it is the fixed base.
    UndeclaredBase {
        /// The link.
        link: String,
    },
    /// Links that are not part of the chain from the base to the tip (fixed
    /// side branches such as sensors and tool frames, links beyond the tip):
    /// ignored for the kinematics; links rigidly attached to a body of the
    /// arm still add their mass to it.
    IgnoredLinks {
        /// The links, capped.
        links: String,
        /// How many.
        count: usize,
    },
    /// Prismatic, floating, planar or spherical joints off the chain (a
    /// gripper's fingers): ignored with everything beyond them.
    IgnoredJoints {
        /// The joints, capped.
        joints: String,
        /// How many.
        count: usize,
    },
    /// Several end links after the last joint lie at the same point of the
    /// plane (a flange and a tool frame): the first in file order is the tip.
    CoincidentTips {
        /// The tip.
        tip: String,
        /// The others, capped.
        others: String,
    },
    /// No end-effector link marks the tip: it is the far end of the last
    /// link's collision (or visual) shape, along the link in the plane.
    TipFromGeometry {
        /// The last link.
        link: String,
        /// `collision` or `visual`.
        element: &'static str,
        /// The shape's kind (`box`, `cylinder`, `capsule`, `sphere`, `mesh`).
        shape: &'static str,
    },
    /// The one end link after the last joint lies on that joint in the
    /// plane, so it marks no tip (exporters that put the tool frame at the
    /// joint and the hand in the mesh): the tip is the last link's geometry
    /// instead ([`Note::TipFromGeometry`] follows).
    TipMarkerAtJoint {
        /// The end link that was set aside.
        marker: String,
        /// The last joint of the arm.
        joint: String,
    },
    /// `package://NAME/...` mesh URIs resolved without ROS: which package
    /// folders were found, and how.
    PackagesFound {
        /// `'NAME' in DIR (how)`, capped.
        packages: String,
        /// How many packages.
        count: usize,
    },
    /// Mesh files the URDF names that were not found: those shapes are not
    /// drawn (the tip never depended on them, or loading would have failed).
    MeshesNotFound {
        /// The file names, capped.
        meshes: String,
        /// How many.
        count: usize,
        /// Why the first was not found (and what to do).
        why: String,
    },
    /// Mesh files larger than the bound ([`Loader::max_mesh_bytes`](crate::model::Loader::max_mesh_bytes)):
    /// not read, so not drawn; their links are drawn by their other shapes.
    MeshesTooLarge {
        /// The file names, capped.
        meshes: String,
        /// How many.
        count: usize,
        /// The bound (bytes).
        max_bytes: u64,
    },
    /// Revolute or continuous joints between the base and the tip that are
    /// not joints of the arm: held at fixed angles.
    Locked {
        /// `name=angle` pairs, capped.
        joints: String,
        /// How many.
        count: usize,
    },
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Note::UnnamedMaterial { lines, count } => write!(
                f,
                "{count} <material> element(s) without a name (line {lines}): read as unnamed (materials are not used)"
            ),
            Note::LimitWithoutVelocity { joints, count } => write!(
                f,
                "{count} <limit> element(s) without velocity ({joints}): velocity not given (it is not simulated)"
            ),
            Note::DefaultAxis { joints, count } => write!(
                f,
                "{count} joint(s) without <axis> ({joints}): the URDF default axis x (1 0 0)"
            ),
            Note::UnlimitedRevolute { joints, count } => write!(
                f,
                "{count} revolute joint(s) without lower/upper limits, or with 0/0 ({joints}): treated as unlimited (kinematic mode never uses limits; dynamic mode simulates them unlimited)"
            ),
            Note::UndeclaredBase { link } => write!(
                f,
                "link '{link}' is a parent but not declared: it is the fixed base"
            ),
            Note::IgnoredLinks { links, count } => write!(
                f,
                "{count} link(s) off the chain from base to tip ignored ({links}); those rigidly attached to the arm still add their mass"
            ),
            Note::IgnoredJoints { joints, count } => write!(
                f,
                "{count} prismatic/floating/planar/spherical joint(s) off the chain ignored, with what hangs on them ({joints})"
            ),
            Note::CoincidentTips { tip, others } => write!(
                f,
                "the end links '{tip}' and {others} lie at the same point of the plane: '{tip}' (first in the file) is the tip"
            ),
            Note::TipFromGeometry { link, element, shape } => write!(
                f,
                "no end-effector link after '{link}': the tip is the far end of its <{element}> {shape}, along the link in the plane"
            ),
            Note::TipMarkerAtJoint { marker, joint } => write!(
                f,
                "the end link '{marker}' lies on the last joint '{joint}' in the plane, so it marks no tip: the tip comes from the geometry"
            ),
            Note::PackagesFound { packages, count } => {
                write!(
                    f,
                    "{count} ROS package(s) found for package:// meshes: {packages}"
                )
            }
            Note::MeshesNotFound { meshes, count, why } => {
                write!(f, "{count} mesh file(s) not found, not drawn ({meshes}): {why}")
            }
            Note::MeshesTooLarge {
                meshes,
                count,
                max_bytes,
            } => write!(
                f,
                "{count} mesh file(s) larger than {max_bytes} bytes not read, not drawn ({meshes}); raise the bound with `max_mesh_bytes`"
            ),
            Note::Locked { joints, count } => write!(f, "{count} joint(s) locked: {joints}"),
            Note::ExtensionsIgnored { gazebo, others } => {
                let mut parts = Vec::new();
                if *gazebo > 0 {
                    parts.push(format!("Gazebo extension elements ignored: {gazebo}"));
                }
                if !others.is_empty() {
                    parts.push(format!("other extension elements ignored: {others}"));
                }
                f.write_str(&parts.join("; "))
            }
        }
    }
}

/// Which rule chose an arm's plane frame ([`LoadInfo::plane_rule`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum PlaneRule {
    /// The plane is horizontal (its normal within 0.0001 rad of vertical:
    /// an arm on a table, the paper's): +x from the first joint towards the
    /// tip in the zero posture, +y = normal × x.
    #[default]
    Horizontal,
    /// The plane contains the vertical (its normal within 0.0001 rad of
    /// horizontal): +y is world up, +x horizontal (towards the tip), and
    /// (x, y, normal) right-handed.
    Vertical,
    /// Neither: +y is world up projected into the plane, +x horizontal
    /// (towards the tip), (x, y, normal) right-handed.
    Tilted,
}

impl std::fmt::Display for PlaneRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PlaneRule::Horizontal => {
                "horizontal plane (normal within 0.0001 rad of vertical): +x from the first joint towards the tip"
            }
            PlaneRule::Vertical => {
                "vertical plane (normal within 0.0001 rad of horizontal): +y is world up, +x horizontal towards the tip"
            }
            PlaneRule::Tilted => "tilted plane: +y is world up projected into the plane, +x horizontal towards the tip",
        })
    }
}

/// What the loader found besides the chain, for `pdff inspect` and users
/// ([`Morphology::info`](crate::model::Morphology::info)). Not part of the
/// arm's identity (the study fingerprint leaves it out).
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct LoadInfo {
    /// The fixed base: the URDF's root link.
    pub base_link: String,
    /// The plane's +x axis in the root frame (unit vector): by
    /// [`LoadInfo::plane_rule`].
    pub plane_x: [f64; 3],
    /// Which rule chose the plane's axes.
    pub plane_rule: PlaneRule,
    /// World up (the root frame's +z) in plane coordinates: along +x, +y
    /// and the normal. `(0, 1, 0)` for an arm in a vertical plane, `(0, 0,
    /// ±1)` for one on a table.
    pub world_up: [f64; 3],
    /// The locked joints and their angles (radians), proximal first.
    pub locked: Vec<(String, f64)>,
    /// Offsets along the plane normal, relative to the first joint, of every
    /// joint of the arm and of the tip (the last entry), in metres.
    pub out_of_plane: Vec<f64>,
    /// Every assumption the loader made.
    pub notes: Vec<Note>,
}

/// Reads a URDF file of at most `max_bytes` bytes. A regular file above the
/// limit is refused from its size without reading; anything else (a pipe,
/// `/dev/zero`) is read up to one byte past the limit.
pub(crate) fn read_urdf(path: &Path, max_bytes: u64) -> Result<String, MorphologyError> {
    let io = |source| MorphologyError::Io(IoError::new("read URDF file", path, source));
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if meta.is_dir() {
        return Err(io(std::io::Error::other("it is a directory, not a file")));
    }
    if meta.is_file() && meta.len() > max_bytes {
        return Err(MorphologyError::TooLarge {
            path: path.to_path_buf(),
            size: format!("{} bytes", meta.len()),
            limit: max_bytes,
        });
    }
    let hint = if meta.is_file() {
        meta.len().min(max_bytes)
    } else {
        0
    };
    let mut bytes = Vec::with_capacity(hint as usize + 1);
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > max_bytes {
        return Err(MorphologyError::TooLarge {
            path: path.to_path_buf(),
            size: "not a regular file; read until the limit".into(),
            limit: max_bytes,
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("it is not UTF-8 text ({e})"),
        ))
    })
}
