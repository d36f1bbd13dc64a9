//! The learning layer: what is learned and what it costs.
//!
//! * [`Policy`] (`policy.rs`): Gaussian-basis joint accelerations, integrated
//!   into a [`Trajectory`] (`trajectory.rs`).
//! * [`Task`] (`task.rs`): a target, and the paper's targets;
//!   [`TaskFrame`] (`frame.rs`): where an arm's targets lie.
//! * [`Cost`] and [`CostConfig`] (`cost.rs`): the one cost formula.
//! * [`Rollout`] (`rollout.rs`): a policy on the kinematic arm;
//!   [`DynamicRollout`] (`dynamic_rollout.rs`): on the simulated one.
//!
//! Imports the model and sim layers.

mod cost;
mod dynamic_rollout;
mod frame;
mod policy;
mod rollout;
mod task;
mod trajectory;

pub(crate) use cost::distance;
pub use cost::{Comfort, Cost, CostConfig, Terminal, joint_weights};
pub use dynamic_rollout::{DynamicRollout, SimulatedMovement};
pub use frame::{DEFAULT_TARGET, REST_LINE_MARGIN_DEGREES, Target, TargetFrame, TaskFrame};
pub use policy::{
    BasisConfig, BasisShape, DEFAULT_DT, DEFAULT_DURATION, DEFAULT_HORIZON, DEFAULT_N_BASIS, DEFAULT_WIDTH,
    Policy, PolicyConfig, Timing,
};
pub use rollout::Rollout;
pub use task::{Task, paper_targets, spread_targets};
pub use trajectory::Trajectory;
