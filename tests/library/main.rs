//! The library's tests, one module per layer or concept, in one test binary
//! (one link instead of ten).

mod analysis;
mod common;
mod dynamic_exact;
mod dynamics;
mod experiment;
mod kinematics;
mod layers;
mod morphology;
mod optimizer;
#[cfg(feature = "rerun")]
mod rerun;
mod session;
mod urdf_property;
