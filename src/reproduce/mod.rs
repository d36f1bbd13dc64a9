//! The top of the library: every kind of study, planned and run.
//!
//! * [`plan`]: the front door. One plan per kind of work ([`StudyPlan`],
//!   [`PaperPlan`], [`AblationPlan`], [`SweepPlan`], [`MapPlan`],
//!   [`LearnPlan`], [`SimulatePlan`], [`AnalysisPlan`]), what the command
//!   line and Python fill from their arguments; each resolves into the
//!   study it asks for and runs it.
//! * `engine.rs`: the one engine every study goes through: its folder, its
//!   pieces (computed, or read back when resuming), one shard's share of
//!   them, and their assembly into tables and reports.
//! * `run.rs`: [`Reproduction`], the optimisation study (E1) as resolved;
//!   `seed_study.rs`: one seed's study as the engine runs it; `paper.rs`:
//!   [`reproduce`](fn@reproduce), every seed, then the ablation, the sweep
//!   and "Where PDFF emerges".
//! * `ablate.rs`: [`Ablation`], the factorial ablation of the seven
//!   paper-vs-code switches; `family.rs`: a family of generated arms, the
//!   core that `sweep.rs` ([`Sweep`]) and `map.rs` ([`Map`]) share;
//!   `emergence.rs`: [`Emergence`], "Where PDFF emerges" in `pdff paper`.
//! * `cells.rs`: a study of arm studies under several configurations, the
//!   core of `mechanism.rs` ([`Mechanism`], the covariance update's centre
//!   crossed with its learning rate) and `robots.rs` ([`Robots`], each robot
//!   kinematic and dynamic under gravity).
//! * `outcome.rs`: [`Outcome`], a whole study's result or one shard's work;
//!   `folder.rs`: what a run may do with a folder that holds a study
//!   already, alone or as one of several shards sharing the folder.
//!
//! Imports every layer below it (study, analysis, output, observer);
//! nothing below imports it.

mod ablate;
mod cells;
mod emergence;
mod engine;
mod family;
mod folder;
mod map;
mod mechanism;
mod outcome;
mod paper;
pub mod plan;
mod robots;
mod run;
mod seed_study;
mod sweep;

pub use ablate::{Ablated, Ablation, ablate};
pub use emergence::{Emerged, Emergence};
pub use map::{MAX_JOINTS, Map, Mapped, map};
pub use mechanism::{Mechanised, Mechanism, mechanism};
pub use outcome::{Outcome, ShardPart, ShardReport};
pub use paper::reproduce;
pub use plan::{
    AblationPlan, AnalysisPlan, ArmChoice, Arms, Folder, LearnPlan, MapPlan, MechanismPlan, PaperPlan,
    RobotsPlan, SimulatePlan, StudyPlan, SweepPlan,
};
pub use robots::{Robots, RobotsStudied, StudiedRobot, robots};
pub use run::{Extent, MAX_SEEDS, PAPER_DRAWS, PAPER_SEEDS, PlannedRun, Reproduced, Reproduction};
pub use sweep::{Sweep, Swept, sweep};
