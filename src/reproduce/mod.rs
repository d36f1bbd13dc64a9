//! The top of the library: the paper's optimisation study (E1) and the
//! whole paper into a folder, as one call ([`reproduce`](fn@reproduce)), what the
//! `reproduce` and `paper` commands run; the factorial ablation
//! ([`ablate`](fn@ablate), `pdff ablate`) and the morphology sweep
//! ([`sweep`](fn@sweep), `pdff sweep`).
//!
//! * `run.rs`: [`Reproduction`] (what to run and where) and one seed's
//!   study; `paper.rs`: [`reproduce`](fn@reproduce), everything it asks for.
//! * `outcome.rs`: [`Outcome`], a whole study's result or one shard's work.
//! * `folder.rs`: what a run may do with a folder that holds a study
//!   already, alone or as one of several shards sharing the folder.
//! * `replicate.rs`: the study over several seeds.
//! * `ablate.rs`: [`Ablation`], the factorial ablation of SPEC §7's switches.
//! * `sweep.rs`: [`Sweep`], the morphology sweep; `map.rs`: [`Map`], the
//!   morphology map over link ratio and number of joints; `family.rs`: how
//!   both study and store their generated arms; `emergence.rs`:
//!   [`Emergence`], "Where PDFF emerges" (the map, the sensitivity
//!   correlation, the optimizer comparison) in `pdff paper`.
//!
//! Imports every layer below it (study, analysis, output); nothing below
//! imports it.

mod ablate;
mod emergence;
mod family;
mod folder;
mod map;
mod outcome;
mod paper;
mod replicate;
mod run;
mod sweep;

pub use ablate::{Ablated, Ablation, ablate};
pub use emergence::{Emerged, Emergence};
pub use map::{MAX_JOINTS, Map, Mapped, map};
pub use outcome::{Outcome, ShardReport};
pub use paper::reproduce;
pub use run::{Extent, MAX_SEEDS, PAPER_DRAWS, PAPER_SEEDS, PlannedRun, Reproduced, Reproduction};
pub use sweep::{Sweep, Swept, sweep};
