//! The top of the library: the paper's optimisation study (E1) and the
//! whole paper into a folder, as one call ([`reproduce`]), what the
//! `reproduce` and `paper` commands run.
//!
//! * `run.rs`: [`Reproduction`] (what to run and where), [`reproduce`].
//! * `folder.rs`: [`prepare_folder`], what a run may do with a folder that
//!   holds a study already.
//!
//! Imports every layer below it (study, analysis, output); nothing below
//! imports it.

mod folder;
mod run;

pub use folder::prepare_folder;
pub use run::{
    Extent, ILLUSTRATION_LAMBDA_INIT, ILLUSTRATION_UPDATES, PlannedRun, Reproduced, Reproduction, reproduce,
    run_label,
};
