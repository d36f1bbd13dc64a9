//! The library's tests, one module per layer or concept, in one test binary
//! (one link instead of ten).

mod analysis;
mod common;
mod dynamics;
mod experiment;
mod kinematics;
mod layers;
mod morphology;
mod optimizer;
#[cfg(feature = "rerun")]
mod rerun;
mod robots;
mod robustness;
mod session;
mod urdf_property;
