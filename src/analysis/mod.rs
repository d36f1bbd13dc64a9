//! The analysis layer: what the paper computes from arms and studies
//! besides learning (data only; rendering is the output layer's).
//!
//! * [`sensitivity`] (E2, `sensitivity.rs`) and [`interactions`] (E3,
//!   `interactions.rs`), both as [`Analyses`] of a list of arms
//!   (`analyses.rs`).
//! * [`dtw`] and [`aligned_mean_std`] (`dtw.rs`), and the variance figure's
//!   data, [`joint_variance`] (`variance.rs`).
//! * [`learned_movements`] (`movements.rs`): the task figure's data.
//! * [`pibb_illustration`] (`illustration.rs`): the PI^BB figure's data.
//! * [`claims`] (`claims.rs`): the published claims checked in words.
//!
//! Imports the study layer and below.

mod analyses;
mod claims;
mod dtw;
mod illustration;
mod interactions;
mod movements;
mod sensitivity;
mod variance;

pub use analyses::{Analyses, MAX_DRAWS, PERTURBATION, check_draws};
pub use claims::{claims, order_string, peaks_string, yes};
pub use dtw::{aligned_mean_std, dtw};
pub use illustration::{IllustratedUpdate, pibb_illustration};
pub use interactions::{Interactions, interactions};
pub use movements::{LearnedMovement, TASK_FIGURE_TARGET, learned_movements};
pub use sensitivity::sensitivity;
pub use variance::{Variance, joint_variance};
