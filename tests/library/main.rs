//! The library's tests, one module per layer or concept, in one test binary
//! (one link instead of ten).

mod analysis;
mod common;
mod dynamic_exact;
mod dynamics;
mod emergence;
mod experiment;
mod frame;
mod guide;
mod kinematics;
mod layers;
mod mechanics;
mod mechanism;
mod messages;
mod morphology;
mod optimizer;
mod packages;
mod plans;
#[cfg(feature = "rerun")]
mod rerun;
#[cfg(feature = "rerun")]
mod rerun_files;
#[cfg(feature = "rerun")]
mod rerun_look;
#[cfg(feature = "rerun")]
mod rerun_stream;
mod robots;
mod robustness;
mod session;
mod shapes;
mod urdf_property;
#[cfg(feature = "rerun")]
mod viewer_server;
mod world;
