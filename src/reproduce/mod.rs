//! The top of the library: the paper's optimisation study (E1) and the
//! whole paper into a folder, as one call ([`reproduce`]), what the
//! `reproduce` and `paper` commands run.
//!
//! * `run.rs`: [`Reproduction`] (what to run and where), [`reproduce`].
//! * `folder.rs`: [`prepare_folder`], what a run may do with a folder that
//!   holds a study already; [`prepare_shard_folder`], the same for one of
//!   several shards sharing the folder.
//! * `replicate.rs`: [`reproduce_seeds`], the study over several seeds.
//! * `ablate.rs`: [`ablate`], the factorial ablation of SPEC §7's switches.
//! * `sweep.rs`: [`sweep`], the morphology sweep.
//!
//! Imports every layer below it (study, analysis, output); nothing below
//! imports it.

mod ablate;
mod folder;
mod replicate;
mod run;
mod sweep;

pub use ablate::{Ablated, Ablation, ablate, ablate_shard};
pub use folder::{prepare_folder, prepare_shard_folder};
pub use replicate::{MAX_SEEDS, REPLICATION_DRAWS, Replicated, reproduce_seeds, reproduce_seeds_shard};
pub use run::{
    Extent, ILLUSTRATION_LAMBDA_INIT, ILLUSTRATION_UPDATES, PlannedRun, Reproduced, Reproduction, reproduce,
    reproduce_shard, run_label,
};
pub use sweep::{LINKS, Sweep, Swept, family_arm, sweep, sweep_shard};
