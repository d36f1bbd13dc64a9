//! The study layer: learning sessions and many of them, as the paper runs
//! them.
//!
//! * [`Session`] (`session.rs`): PI^BB on one (arm, target, seed), kinematic
//!   or dynamic ([`Mode`]).
//! * [`Preset`] and [`Difference`] (`preset.rs`): the paper's settings and
//!   the authors' 2013 code's, switch by switch; `published.rs`: the
//!   numbers the paper publishes; `reference.rs`: the authors' code's own
//!   results.
//! * `seeds.rs`: every random stream, derived in one place.
//! * [`StudyConfig`] (`config.rs`), [`Job`] and [`SessionResult`]
//!   (`job.rs`), [`run_arm`] (`experiment.rs`): many sessions in parallel.
//! * [`ArmSummary`] (`summary.rs`) and `statistics.rs`: aggregates, peaks,
//!   quartiles, bootstrap intervals.
//! * [`SessionFiles`] (`store.rs`) and [`StudyRecord`] (`record.rs`):
//!   resumable study folders; [`Shard`] (`shard.rs`): a study split over
//!   processes that share its folder.
//!
//! Imports the model, sim, learn and optim layers.

mod config;
mod experiment;
mod job;
mod preset;
pub mod published;
mod record;
pub mod reference;
pub mod seeds;
mod session;
mod shard;
pub mod statistics;
mod store;
mod summary;

pub use config::{DEFAULT_SESSIONS_PER_TARGET, MAX_SESSION_UPDATES, StudyConfig};
pub use experiment::{ArmStudy, PresetRun, Silent, StudyObserver, run_arm, run_arm_shard, run_arm_stored};
pub use job::{Job, SessionResult, job_session, jobs, run_job, run_job_on};
pub use preset::{Difference, Preset};
pub use record::{ArmRecord, PresetRecord, STUDY_FORMAT, StudyRecord};
pub use seeds::{SessionRng, rng_from_seed, session_seed};
pub use session::{DEFAULT_UPDATES, MAX_ROLLOUTS, Mode, Recorder, Session, SessionConfig, SessionRecord};
pub use shard::{MAX_SHARDS, Shard, ShardWork};
pub use statistics::{BOOTSTRAP_RESAMPLES, CurveStats, Peak, PeakInterval};
pub use store::{Expected, SessionFiles, canonical_json, decode_session, encode_session, study_fingerprint};
pub use summary::{ArmSummary, REACHED_FRACTION};
