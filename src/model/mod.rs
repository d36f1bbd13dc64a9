//! The model layer: arm morphologies, loaded from URDF files (urdf-rs)
//! and validated as planar serial chains, and URDF generation.
//!
//! * [`Morphology`] (`morphology.rs`): joints, link lengths in the arm's
//!   plane, mass properties, limits; the closed-form planar kinematics.
//! * `urdf.rs`: [`Morphology::from_file`], [`Morphology::from_urdf_str`],
//!   [`Morphology::from_robot`] and their `_with` twins taking a
//!   [`Selection`], the loader's phases; `urdf_xml.rs`: the first pass over
//!   the text (quick-xml) that refuses what is no URDF and completes what
//!   urdf-rs requires.
//! * `selection.rs`: [`Selection`] (which sub-chain), [`Note`] (what was
//!   assumed), [`LoadInfo`], [`read_urdf`] (bounded reading).
//! * [`planar_arm_urdf`] (`generate.rs`) and [`PaperArm`] (`paper_arm.rs`).
//!
//! The lowest layer above the foundation: it imports only `crate::error`.

mod generate;
mod morphology;
mod paper_arm;
mod selection;
mod urdf;
mod urdf_xml;

pub use generate::planar_arm_urdf;
pub use morphology::{JointSpec, LinkSpec, Morphology};
pub use paper_arm::PaperArm;
pub use selection::{LISTED_NAMES, LoadInfo, MAX_URDF_BYTES, Note, Selection, capped_list, read_urdf};
pub use urdf::MAX_COORDINATE;
pub use urdf_rs;
pub use urdf_xml::{MAX_ELEMENTS, MAX_NESTING};
