//! The output layer: a study's results as files people read and plot.
//!
//! * `csv.rs`: tables ([`curves_csv`], [`sessions_csv`], [`session_csv`],
//!   E2 and E3), written with the `csv` crate.
//! * `json.rs`: [`summary_json`].
//! * `markdown.rs`: `REPORT.md` and its sections; `robustness.rs`: the
//!   sections beyond the paper (the authors' code, seeds, ablation, sweep).
//! * `figures.rs`: SVG figures of plain data; `palette.rs`: the colours the
//!   figures and the rerun viewer share.
//! * `numbers.rs`: [`rounded`], numbers as shown in figures and text.
//! * `write.rs`: a run's files in its folder, each through
//!   [`write_atomic`](crate::files::write_atomic).
//!
//! Renders and writes; computes nothing. Imports the study and analysis
//! layers (the figures import neither).

mod csv;
pub mod figures;
mod json;
pub mod markdown;
mod numbers;
pub mod palette;
pub mod robustness;
mod write;

pub use csv::{
    ablation_effects_csv, ablation_variants_csv, curves_csv, interactions_csv, sensitivity_csv, session_csv,
    sessions_csv, sweep_csv,
};
pub use json::summary_json;
pub use markdown::{analyses_markdown, dynamic_comparison_markdown, report_markdown};
pub use numbers::rounded;
pub use palette::joint_colour;
pub use write::{write_analyses, write_pibb, write_result, write_run, write_task, write_variance};
