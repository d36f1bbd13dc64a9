//! The model layer: arm morphologies, loaded from URDF files (urdf-rs)
//! and validated as planar serial chains, and URDF generation.
//!
//! * [`Morphology`] (`morphology.rs`): joints, link lengths in the arm's
//!   plane, mass properties, limits; the closed-form planar kinematics.
//! * `urdf.rs`: [`Morphology::from_file`], [`Morphology::from_urdf_str`],
//!   [`Morphology::from_robot`], the loader's phases.
//! * [`planar_arm_urdf`] (`generate.rs`) and [`PaperArm`] (`paper_arm.rs`).
//! * [`shapes`]: the URDF's visual (or collision) shapes of every link, for viewers.
//!
//! The lowest layer above the foundation: it imports only `crate::error`.

mod generate;
mod morphology;
mod paper_arm;
pub mod shapes;
mod urdf;

pub use generate::planar_arm_urdf;
pub use morphology::{JointSpec, LinkSpec, Morphology};
pub use paper_arm::PaperArm;
pub use shapes::{LinkShape, ShapeGeometry, ShapeSource};
pub use urdf::MAX_NESTING;
pub use urdf_rs;
