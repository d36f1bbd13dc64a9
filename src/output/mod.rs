//! The output layer: a study's results as files people read and plot.
//!
//! * `csv.rs`: tables ([`curves_csv`], [`sessions_csv`], [`session_csv`],
//!   E2 and E3), written with the `csv` crate.
//! * `json.rs`: [`summary_json`].
//! * `markdown.rs`: `REPORT.md` and its sections; `robustness.rs`: the
//!   sections beyond the paper (the authors' code, seeds, ablation, sweep).
//! * `emergence.rs`: "Where PDFF emerges", the morphology map's table and
//!   the optimizer comparison's.
//! * `mechanism.rs`, `robots.rs`: the mechanism and robots studies'
//!   figure data and text (their CSV tables are in `csv.rs`).
//! * `figures/`: SVG figures of plain data, a module per topic;
//!   `palette.rs`: the colours the figures and the rerun viewer share.
//! * `numbers.rs`: [`rounded`], numbers as shown in figures and text.
//! * `write.rs`: a run's files in its folder, each through
//!   `files::write_atomic` (a temporary file, then a rename).
//!
//! Renders and writes; computes nothing. Imports the study and analysis
//! layers (the figures import neither).

mod csv;
pub(crate) mod emergence;
pub(crate) mod figures;
mod json;
pub(crate) mod markdown;
pub(crate) mod mechanism;
mod numbers;
pub mod palette;
pub(crate) mod robots;
pub(crate) mod robustness;
mod write;

pub(crate) use csv::{
    ablation_effects_csv, ablation_variants_csv, map_csv, mechanism_csv, optimizers_csv, robots_csv,
    sweep_csv,
};
pub use csv::{curves_csv, interactions_csv, motion_csv, sensitivity_csv, session_csv, sessions_csv};
pub use json::summary_json;
pub(crate) use markdown::{dynamic_comparison_markdown, report_markdown};
pub(crate) use mechanism::{mechanism_markdown, mechanism_svg};
pub use numbers::rounded;
pub(crate) use robots::{robots_markdown, robots_svg};
pub use robustness::index_text;
pub(crate) use write::write_result;
pub use write::{write_analyses, write_motion_csv, write_session_csv, write_urdf};
pub(crate) use write::{write_pibb, write_run, write_task, write_variance};
