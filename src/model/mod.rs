//! The model layer: arm morphologies, loaded from URDF files (urdf-rs)
//! and validated as planar serial chains, and URDF generation.
//!
//! * [`Morphology`] (`morphology.rs`): joints, link lengths in the arm's
//!   plane, mass properties, limits; the closed-form planar kinematics.
//! * [`Loader`] (`loader.rs`): a URDF file, text or parsed robot into a
//!   morphology, with a [`Selection`] and a size limit;
//!   [`Morphology::paper`]: the paper's arms, compiled in.
//! * `urdf/`: the loader's phases, a file each; `urdf_xml.rs`: the first
//!   pass over the text (quick-xml) that refuses what is no URDF and
//!   completes what urdf-rs requires.
//! * `selection.rs`: [`Selection`] (which sub-chain), [`Note`] (what was
//!   assumed), [`LoadInfo`], the bounded reading of files.
//! * [`planar_arm_urdf`] (`generate.rs`) and [`PaperArm`] (`paper_arm.rs`);
//!   [`ExampleRobot`] (`example_robot.rs`): the robots of `urdf/robots/`,
//!   compiled in.
//! * `shapes.rs`: the URDF's visual (or collision) shapes of every link,
//!   for viewers ([`LinkShape`]).
//! * `meshes.rs`: the mesh files those shapes name, found without ROS
//!   (`package://` URIs of robot description packages) and read
//!   (`mesh-loader`) for the tip, within [`MAX_MESH_BYTES`].
//!
//! The lowest layer above the foundation: it imports only `crate::error`.

mod example_robot;
mod generate;
mod loader;
mod meshes;
mod morphology;
mod paper_arm;
mod selection;
mod shapes;
mod urdf;
mod urdf_xml;

pub use example_robot::ExampleRobot;
pub use generate::{checked_planar_arm_urdf, planar_arm_urdf};
pub use loader::Loader;
pub use meshes::MAX_MESH_BYTES;
pub use morphology::{JointSpec, LinkSpec, Morphology};
pub use paper_arm::PaperArm;
pub use selection::{LoadInfo, MAX_URDF_BYTES, Note, PlaneRule, Selection};
pub use shapes::{LinkShape, ShapeGeometry, ShapeSource};
/// urdf-rs, whose [`Robot`](urdf_rs::Robot) [`Loader::robot`] takes.
pub use urdf_rs;
