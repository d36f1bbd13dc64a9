//! Reading URDF into a [`Morphology`]: one [`Loader`] with options, and
//! the paper's three arms compiled into the library.

use std::path::{Path, PathBuf};

use crate::error::MorphologyError;
use crate::model::meshes::{MAX_MESH_BYTES, MeshFinder};
use crate::model::morphology::Morphology;
use crate::model::paper_arm::PaperArm;
use crate::model::selection::{MAX_URDF_BYTES, Selection, read_urdf};
use crate::model::urdf::{from_robot, from_text};

/// Reads URDF (a file, text, or a robot parsed by urdf-rs) into a validated
/// [`Morphology`], with options: which planar chain to carve out
/// ([`Selection`]) and how large a file may be.
///
/// * The joints of the arm are the selection's joints (default: every
///   revolute and continuous joint not locked); they must lie on one path
///   from the root. Every other revolute or continuous joint between the
///   base and the tip is locked at its [`Selection::lock`] angle, else 0.
///   Joints of other types between the base and the tip are refused;
///   elsewhere they are ignored with what hangs on them.
/// * **The tip** (unless [`Selection::tip`] names it): after the last joint
///   of the arm, follow the fixed and locked joints; if they end in one
///   link, that link's origin is the tip; if they end in several that
///   coincide in the plane, the first in file order, unless it lies on the
///   last joint in the plane (a tool frame at the joint marks nothing: the
///   geometry below, if any); otherwise (none, or several apart) the far
///   end of the last link's first collision (else visual) box, cylinder,
///   capsule or sphere along the link (from the joint towards the shape's
///   centre) in the plane; with no such shape, of its first collision
///   (else visual) mesh (from the joint towards its vertices' centroid, to
///   the farthest vertex), found as [`Loader::package_path`] says; with
///   none the tip is refused as missing or ambiguous, and with a mesh that
///   cannot be found or read, saying why.
/// * Every assumption is a [`Note`](crate::model::Note) in
///   [`Morphology::info`].
///
/// ```
/// use pdff::model::{Morphology, Selection};
///
/// let urdf = r#"<robot name="two">
///   <link name="base"/> <link name="upper"/> <link name="fore"/> <link name="hand"/>
///   <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
///     <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="5"/></joint>
///   <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/>
///     <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>
///   <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/>
///     <origin xyz="0.25 0 0"/></joint>
/// </robot>"#;
/// // Every movable joint:
/// let arm = Morphology::loader().text(urdf)?;
/// assert_eq!(arm.lengths(), vec![0.5, 0.25]);
/// // The shoulder alone, the elbow locked at 0.2 rad, files up to 1 MiB:
/// let shoulder = Morphology::loader()
///     .selection(Selection::joints(["shoulder"]).lock("elbow", 0.2))
///     .max_bytes(1 << 20)
///     .text(urdf)?;
/// assert_eq!(shoulder.dofs(), 1);
/// # Ok::<(), pdff::error::MorphologyError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Loader {
    selection: Selection,
    max_bytes: u64,
    packages: Vec<(String, PathBuf)>,
    ros_package_path: Option<String>,
    max_mesh_bytes: u64,
}

impl Default for Loader {
    /// Every revolute and continuous joint, the tip by the rule, files up
    /// to [`MAX_URDF_BYTES`], meshes up to [`MAX_MESH_BYTES`], no package
    /// folder given, and `ROS_PACKAGE_PATH` as the environment has it.
    fn default() -> Self {
        Self {
            selection: Selection::all(),
            max_bytes: MAX_URDF_BYTES,
            packages: Vec::new(),
            ros_package_path: std::env::var("ROS_PACKAGE_PATH").ok(),
            max_mesh_bytes: MAX_MESH_BYTES,
        }
    }
}

impl Loader {
    /// Which planar chain to carve out (default: [`Selection::all`]).
    pub fn selection(mut self, selection: Selection) -> Self {
        self.selection = selection;
        self
    }

    /// The largest file [`Loader::file`] reads, in bytes (default
    /// [`MAX_URDF_BYTES`]); a larger regular file is refused before it is
    /// read, anything else (a pipe) once it is read past the limit.
    pub fn max_bytes(mut self, max_bytes: u64) -> Self {
        self.max_bytes = max_bytes;
        self
    }

    /// The folder of ROS package `name`, for mesh URIs
    /// `package://NAME/...`: looked in first (see below). Repeatable; the
    /// first folder given for a name wins.
    ///
    /// Without ROS, a `package://NAME/rest` URI is looked for
    /// 1. in the folder given here for NAME;
    /// 2. in the nearest ancestor folder of the URDF file whose
    ///    `package.xml` has `<name>NAME</name>` (the folder's own name may
    ///    differ);
    /// 3. in a folder named NAME among the URDF file's ancestors and their
    ///    children;
    /// 4. in `ROS_PACKAGE_PATH`'s folders ([`Loader::ros_package_path`]).
    ///
    /// A mesh found is drawn by viewers, and a last link whose only geometry
    /// is a mesh gets its tip from it; what was found, and what not, is a
    /// [`Note`](crate::model::Note).
    pub fn package_path(mut self, name: impl Into<String>, folder: impl Into<PathBuf>) -> Self {
        self.packages.push((name.into(), folder.into()));
        self
    }

    /// The value of `ROS_PACKAGE_PATH` to use (folders separated as in
    /// `PATH`), or `None` for none; the default is the environment's.
    pub fn ros_package_path(mut self, value: Option<&str>) -> Self {
        self.ros_package_path = value.map(str::to_string);
        self
    }

    /// The largest mesh file read, in bytes (default [`MAX_MESH_BYTES`]):
    /// a larger one is not read (a note), and its link is drawn by its
    /// other shapes; a tip that would come from it is refused.
    pub fn max_mesh_bytes(mut self, max_bytes: u64) -> Self {
        self.max_mesh_bytes = max_bytes;
        self
    }

    fn meshes(&self, folder: Option<&Path>) -> MeshFinder {
        MeshFinder::new(
            folder,
            &self.packages,
            self.ros_package_path.as_deref(),
            self.max_mesh_bytes,
        )
    }

    /// Reads and validates a URDF file. Mesh files it names are looked for
    /// relative to the file's folder, and `package://` URIs as
    /// [`Loader::package_path`] says.
    pub fn file(&self, path: impl AsRef<Path>) -> Result<Morphology, MorphologyError> {
        let path = path.as_ref();
        let text = read_urdf(path, self.max_bytes)?;
        from_text(&text, &self.selection, &self.meshes(path.parent()))
    }

    /// Parses and validates URDF text. Without a folder, meshes named by
    /// relative paths are not found; `package://` URIs are looked for in
    /// the folders [`Loader::package_path`] gives and in `ROS_PACKAGE_PATH`.
    pub fn text(&self, text: &str) -> Result<Morphology, MorphologyError> {
        from_text(text, &self.selection, &self.meshes(None))
    }

    /// Validates a robot already parsed by urdf-rs. urdf-rs cannot tell a
    /// missing `lower`/`upper` from a written 0, so 0/0 is unlimited either
    /// way (see [`Note::UnlimitedRevolute`](crate::model::Note::UnlimitedRevolute)).
    pub fn robot(&self, robot: &urdf_rs::Robot) -> Result<Morphology, MorphologyError> {
        from_robot(robot, &self.selection, &self.meshes(None))
    }
}

impl Morphology {
    /// A [`Loader`] with the default options, to set some and read a URDF.
    pub fn loader() -> Loader {
        Loader::default()
    }

    /// Reads and validates a URDF file with the default options:
    /// `Morphology::loader().file(path)`.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, MorphologyError> {
        Self::loader().file(path)
    }

    /// Parses and validates URDF text with the default options:
    /// `Morphology::loader().text(text)`.
    pub fn from_urdf_str(text: &str) -> Result<Self, MorphologyError> {
        Self::loader().text(text)
    }

    /// One of the paper's three arms, from its URDF file compiled into the
    /// library ([`PaperArm::urdf`]): no file is read, so this works in any
    /// folder.
    ///
    /// ```
    /// use pdff::model::{Morphology, PaperArm};
    ///
    /// let human = Morphology::paper(PaperArm::Human)?;
    /// assert_eq!(human.name(), "human");
    /// assert_eq!(human.dofs(), 6);
    /// assert!((human.total_length() - 1.0).abs() < 1e-12);
    /// # Ok::<(), pdff::error::MorphologyError>(())
    /// ```
    pub fn paper(arm: PaperArm) -> Result<Self, MorphologyError> {
        Self::loader().text(arm.urdf())
    }
}
