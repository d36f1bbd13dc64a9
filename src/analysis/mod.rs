//! The analysis layer: what the paper computes from arms and studies
//! besides learning (data only; rendering is the output layer's).
//!
//! * [`sensitivity`] (E2, `sensitivity.rs`) and [`interactions`] (E3,
//!   `interactions.rs`), both as [`Analyses`] of a list of arms
//!   (`analyses.rs`).
//! * [`dtw`] and [`aligned_mean_std`] (`dtw.rs`), and the variance figure's
//!   data, [`joint_variance`] (`variance.rs`).
//! * [`movement`] and [`learned_movements`] (`movements.rs`): a mean's movement, and the task figure's data.
//! * [`pibb_illustration`] (`illustration.rs`): the PI^BB figure's data.
//! * [`claims`] (`claims.rs`): the published claims checked in words, and
//!   as [`Claim`]s that hold or not.
//! * [`curve_distance`] (`compare.rs`): how far two sets of mean curves are.
//! * [`replicate`] (`replication.rs`): a study over several seeds.
//! * `ablation.rs`: the factorial ablation of the presets' seven switches.
//! * `sweep.rs`: the morphology family and the proximodistal index.
//! * `freeing.rs`: when each joint is freed, a measure of the freeing order
//!   that small bumps above the uniform share cannot fool.
//! * `mechanism.rs`: sensitivity as the explanation, the rank correlation
//!   of E2's sensitivity and the freeing order, per arm and pooled.
//! * `covariance.rs`: the covariance update as the variable (`pdff
//!   mechanism`), its centre crossed with its learning rate.
//! * `robots.rs`: real physics on real robots (`pdff robots`), each robot
//!   kinematic and dynamic under gravity.
//! * `optimizers.rs`: the optimizer as a variable, PI^BB beside CMA-ES, the
//!   cross-entropy method and a fixed-σ control.
//!
//! Imports the study layer and below.

pub mod ablation;
mod analyses;
mod claims;
mod compare;
pub mod covariance;
mod dtw;
pub mod freeing;
mod illustration;
mod interactions;
pub mod mechanism;
mod movements;
pub mod optimizers;
mod replication;
pub mod robots;
mod sensitivity;
pub mod sweep;
mod variance;

pub use analyses::{Analyses, arm_sensitivity};
pub use claims::{Claim, claims};
pub(crate) use claims::{order_string, peaks_string, yes};
pub(crate) use compare::{AuthorsArm, against_authors};
pub use compare::{CurveDistance, curve_distance};
pub use dtw::{aligned_mean_std, dtw};
pub use illustration::{IllustratedUpdate, MAX_ILLUSTRATED_UPDATES, pibb_illustration};
pub(crate) use interactions::check_draws;
pub use interactions::{Interactions, interactions};
pub use movements::{LearnedMovement, Movement, learned_movements, movement};
pub use replication::{
    ArmCurves, ArmSpread, AuthorsComparison, ClaimFraction, Replication, SeedRun, Spread, replicate,
};
pub use sensitivity::sensitivity;
pub use variance::{Variance, joint_variance};
