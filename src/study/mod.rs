//! The study layer: learning sessions and many of them, as the paper runs
//! them.
//!
//! * [`Session`] (`session.rs`): PI^BB on one (arm, target, seed), kinematic
//!   or dynamic ([`Mode`]).
//! * [`Preset`] and [`Difference`] (`preset.rs`): the paper's settings and
//!   the authors' 2013 code's, switch by switch; `published.rs`: the
//!   numbers the paper publishes; `reference.rs`: the authors' code's own
//!   results.
//! * `seeds.rs`: every random stream, derived in one place
//!   ([`rng_from_seed`], [`session_seed`]).
//! * [`StudyConfig`] (`config.rs`), [`Job`] and [`SessionResult`]
//!   (`job.rs`), [`Experiment`] (`experiment.rs`): one arm's many sessions
//!   in parallel.
//! * [`ArmSummary`] (`summary.rs`) and `statistics.rs` ([`CurveStats`],
//!   [`Peak`]): aggregates, peaks, quartiles, bootstrap intervals.
//! * [`SessionFiles`] (`store.rs`) and the study record `study.json` (`record.rs`):
//!   resumable study folders; [`Shard`] (`shard.rs`): a study split over
//!   processes that share its folder.
//!
//! Imports the model, sim, learn and optim layers.

mod config;
mod experiment;
mod exploration;
mod job;
mod optimizer;
mod options;
mod preset;
pub mod published;
mod record;
pub mod reference;
mod seeds;
mod session;
mod shard;
mod statistics;
mod store;
mod summary;

pub use config::{DEFAULT_SESSIONS_PER_TARGET, StudyConfig};
pub(crate) use experiment::stored_or_computed;
pub use experiment::{ArmStudy, Experiment, PresetRun, Silent, StudyObserver};
pub use exploration::relative_exploration;
pub use job::{Job, SessionResult};
pub use optimizer::Optimizer;
pub use options::{ControllerKind, DynamicsOptions, SessionOptions, WeightingKind};
pub use preset::{Difference, Preset};
pub use record::STUDY_FORMAT;
pub(crate) use record::{ArmRecord, PresetRecord, StudyRecord};
pub use seeds::{SessionRng, rng_from_seed, session_seed};
pub(crate) use seeds::{bootstrap_seed, fnv1a, interactions_seed, pair_seed, task_figure_seed};
pub use session::{Algorithm, DEFAULT_UPDATES, Mode, Session, SessionConfig, SessionRecord};
pub use shard::{Shard, ShardWork};
pub(crate) use statistics::{
    BOOTSTRAP_RESAMPLES, argmax, bootstrap_curves, first_seen, median, percentile_interval, same_shape,
};
pub use statistics::{CurveStats, Peak, PeakInterval};
pub use store::SessionFiles;
pub(crate) use store::{canonical_json, study_fingerprint};
pub use summary::{ArmSummary, REACHED_FRACTION};

#[cfg(test)]
mod tests;
