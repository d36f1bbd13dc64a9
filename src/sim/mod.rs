//! The simulation layer: an arm's morphology as a rapier2d multibody chain.
//!
//! * [`Chain`] (`chain.rs`): the one builder of the rapier chain, inserting
//!   into sets the caller owns.
//! * [`Arm`] (`arm.rs`): the kinematic arm, posed by rapier's forward
//!   kinematics (the paper's mode).
//! * [`DynamicsConfig`] and [`Gravity`] (`config.rs`): what defines the
//!   simulated arm besides its morphology.
//! * [`DynamicArm`] (`world.rs`): a whole rapier world stepping the chain
//!   under gravity, limits, effort limits and contacts with [`Obstacle`]s
//!   (`obstacle.rs`), driven by a [`Controller`] (`controller.rs`: every
//!   control law, including computed torque and its observer), whose model
//!   is the chain's [`inverse_dynamics`] (`inverse_dynamics.rs`).
//! * [`simulate`] (`simulate.rs`): a free motion of the simulated arm,
//!   released from a state under constant torques, with its energies.
//!
//! Imports only the model layer (and the foundation).

mod arm;
mod chain;
mod config;
mod controller;
mod inverse_dynamics;
mod obstacle;
mod simulate;
mod world;

pub(crate) use arm::PoseScratch;
pub use arm::{Arm, Kinematics};
pub use chain::{Chain, ChainOptions, DEFAULT_LINK_RADIUS};
pub use config::{DEFAULT_SOLVER_ITERATIONS, DEFAULT_SUBSTEPS, DynamicsConfig, Gravity, STANDARD_GRAVITY};
pub use controller::{CT_FEEDBACK, ComputedTorque, Controller, DEFAULT_KD, DEFAULT_KP, Reference};
pub use inverse_dynamics::{inverse_dynamics, mass_matrix};
pub use obstacle::{Obstacle, Shape};
pub use simulate::{Motion, Release, pendulum_period, simulate};
pub(crate) use world::check_inertia;
pub use world::{DynamicArm, effort_limit};
