//! # pdff: proximodistal freezing and freeing of degrees of freedom
//!
//! A reference implementation of Stulp & Oudeyer, *Proximodistal
//! Exploration in Motor Learning as an Emergent Property of Optimization*:
//! planar arms described as URDF files, simulated as rapier2d multibody
//! chains, learning to reach with PI^BB, a covariance-adapting evolution
//! strategy whose per-joint exploration freezes and frees degrees of
//! freedom in a proximodistal order.
//!
//! The data flows through one module per concept:
//!
//! ```text
//! URDF ─> morphology::Morphology ─> arm::Arm (rapier2d multibody)
//! policy::Policy (Gaussian-basis accelerations) ─> rollout::Rollout ─> task::Cost
//! optimizer::PiBB (ask/tell) <─ costs        session::Session = optimizer loop on one target
//! dynamic mode: dynamics::DynamicArm (rapier world) + controller::Controller + obstacle::Obstacle
//!               ─> dynamics::DynamicRollout (the cost of the simulated movement)
//! ```
//!
//! See the README for a tutorial; [`prelude`] imports the usual names.
#![warn(missing_docs)]

pub mod analysis;
pub mod arm;
pub mod controller;
pub mod dynamics;
pub mod error;
pub mod experiment;
pub mod figures;
mod linalg;
pub mod morphology;
pub mod observer;
pub mod obstacle;
pub mod optimizer;
pub mod paper;
pub mod policy;
pub mod preset;
pub mod report;
pub mod rollout;
pub mod session;
pub mod store;
pub mod task;

/// The names most programs need.
pub mod prelude {
    pub use crate::arm::Arm;
    pub use crate::controller::Controller;
    pub use crate::dynamics::{DynamicArm, DynamicRollout, DynamicsConfig};
    pub use crate::error::Error;
    pub use crate::morphology::{Morphology, PaperArm};
    pub use crate::obstacle::Obstacle;
    pub use crate::optimizer::{Observer, PiBB, PiBBConfig, UpdateState, Weighting};
    pub use crate::policy::{Policy, PolicyConfig};
    pub use crate::rollout::Rollout;
    pub use crate::session::{Mode, Session, SessionConfig, SessionRecord};
    pub use crate::task::{Cost, CostConfig, Task, paper_targets, scaled_targets};
}

/// The README's code examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
