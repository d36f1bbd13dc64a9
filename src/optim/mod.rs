//! The optimisation layer: PI^BB, an evolution strategy with one
//! covariance-adapting Gaussian per joint ([the model](crate::guide::presets#the-model-as-the-paper-states-it)), in the ask/tell style.
//!
//! * [`PiBB`] and its configuration (`pibb.rs`): ask, tell, update, bounds;
//!   its inner loops per joint, unrolled for each number of basis
//!   functions (`kernels.rs`).
//! * [`JointDistribution`] (`distribution.rs`): one joint's Gaussian.
//! * [`Weighting`] and [`weights`] (`weighting.rs`): costs into weights.
//! * [`CmaEs`] (`cmaes.rs`): CMA-ES proper, one covariance over all joints
//!   with evolution paths, the strategy PI^BB is compared with.
//! * [`run`], [`AskTell`], [`Problem`], [`Observer`] (`run.rs`): the loop,
//!   what it drives, and its hooks.
//! * [`Samples`] (`samples.rs`): the `K` samples of an update in one buffer;
//!   [`Search`] (`search.rs`): PI^BB asked and told in turn.
//! * `normal.rs`: the batch ziggurat of the standard normal draws.
//! * `eigen.rs`: the symmetric eigen-decomposition (Householder and QR) the
//!   bounds of full covariances need, in buffers allocated once.
//!
//! Knows nothing of arms: it imports only the foundation.

mod cmaes;
mod distribution;
pub(crate) mod eigen;
mod kernels;
mod normal;
mod pibb;
mod run;
mod samples;
mod search;
mod weighting;

pub use cmaes::{CmaEs, CmaEsOptions, MAX_DIMENSION, rank_mu_rate};
pub use distribution::{Bounds, DEFAULT_FLOOR, JointDistribution};
pub use pibb::{
    CovarianceForm, CovarianceUpdate, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES, MAX_SAMPLES,
    MAX_WEIGHTS, PiBB, PiBBConfig, UpdateInfo,
};
pub use run::{AskTell, Evaluation, Flow, Observer, Problem, UpdateState, run};
pub use samples::Samples;
pub use search::Search;
pub use weighting::{DEFAULT_ELITES, Weighting, weights};
