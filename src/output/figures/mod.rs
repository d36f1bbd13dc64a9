//! Figures as SVG text, drawn with plotters (no system fonts needed).
//!
//! Every function renders plain data (numbers, names, points) and returns
//! the SVG; it computes nothing and imports nothing from the study or
//! analysis layers. Joints are coloured by
//! [`joint_colour`](crate::output::palette::joint_colour), the palette the
//! rerun stream shares.
//!
//! * `curves.rs`: the study's curves, [`results_figure`] and
//!   [`variance_figure`].
//! * `analyses.rs`: E2's [`sensitivity_figure`] and E3's
//!   [`interactions_figure`].
//! * `illustrations.rs`: the paper's [`task_figure`] and [`pibb_figure`].
//! * `effects.rs`: the ablation's heat map, [`effects_figure`].
//! * `sweep.rs`: [`sweep_figure`]; `map.rs`: [`map_figure`] and its
//!   [`MapCell`]s.
//! * `mechanism.rs`: [`mechanism_figure`], joints freed against the
//!   covariance learning rate.
//! * `robots.rs`: [`robots_figure`], when each joint is freed per robot
//!   and mode.
//! * `style.rs`: what they share: the error of a failed drawing, the top
//!   of an axis, the palette as plotters colours.

mod analyses;
mod curves;
mod effects;
mod illustrations;
mod map;
mod mechanism;
mod robots;
mod style;
mod sweep;

pub use analyses::{interactions_figure, sensitivity_figure};
pub use curves::{ExplorationCurves, results_figure, variance_figure};
pub use effects::effects_figure;
pub use illustrations::{ArmPoses, PibbUpdate, pibb_figure, task_figure};
pub(crate) use map::map_axes;
pub use map::{MapCell, map_figure};
pub use mechanism::{LineStyle, RateLine, mechanism_figure};
pub use robots::robots_figure;
pub use sweep::sweep_figure;

#[cfg(test)]
mod tests;
