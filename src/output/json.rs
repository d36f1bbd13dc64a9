//! The machine-readable summary of a study, `summary.json`.

use serde::Serialize;

use crate::error::OutputError;
use crate::study::{Mode, Peak, PresetRun, published};

#[derive(Serialize)]
struct JsonArm<'a> {
    arm: &'a str,
    reach: f64,
    dofs: usize,
    sessions: usize,
    peaks: &'a [Peak],
    order: &'a [usize],
    total_peak_update: usize,
    total_peak_value: f64,
    final_error_mean: f64,
    final_error_max: f64,
    reached_fraction: f64,
    final_cost_mean: f64,
    non_finite_rollouts: usize,
    /// Dynamic mode only: mean torque saturation of the final movements
    /// ((step, joint) pairs at the effort limit).
    #[serde(skip_serializing_if = "Option::is_none")]
    saturated_mean: Option<f64>,
    /// Dynamic mode only: the fraction of sessions whose final movement saturates.
    #[serde(skip_serializing_if = "Option::is_none")]
    saturated_sessions: Option<f64>,
    /// Dynamic mode only: the gravity the arm felt in its plane (m/s²).
    #[serde(skip_serializing_if = "Option::is_none")]
    gravity: Option<[f64; 2]>,
    published_order: Option<&'a [usize]>,
    published: Option<&'a str>,
}

#[derive(Serialize)]
struct JsonRun<'a> {
    preset: &'a str,
    switches: &'a [String],
    seed: u64,
    targets: usize,
    sessions_per_target: usize,
    updates: usize,
    samples: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    seconds: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    resumed_sessions: Option<usize>,
    /// Dynamic mode only (absent from kinematic runs' JSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    dynamics: Option<JsonDynamics>,
    arms: Vec<JsonArm<'a>>,
}

#[derive(Serialize)]
struct JsonDynamics {
    controller: String,
    /// `world`, `off`, `plane` or `vector` (each arm's vector is its own `gravity`).
    gravity: &'static str,
    substeps: usize,
    solver_iterations: usize,
    obstacles: usize,
    collision_weight: f64,
}

/// The machine-readable summary of several preset runs.
pub fn summary_json(runs: &[PresetRun]) -> Result<String, OutputError> {
    let runs: Vec<JsonRun> = runs
        .iter()
        .map(|r| (r, matches!(r.config.session.mode, Mode::Dynamic(_))))
        .map(|(r, dynamic)| JsonRun {
            preset: &r.label,
            switches: &r.switches,
            seed: r.config.seed,
            targets: r.config.targets.len(),
            sessions_per_target: r.config.sessions_per_target,
            updates: r.config.session.updates,
            samples: r.config.session.optimizer.samples,
            seconds: r.seconds,
            resumed_sessions: r.seconds.and(Some(r.resumed).filter(|&n| n > 0)),
            dynamics: match &r.config.session.mode {
                Mode::Kinematic => None,
                Mode::Dynamic(d) => Some(JsonDynamics {
                    controller: d.controller.label(),
                    gravity: d.gravity.name(),
                    substeps: d.substeps,
                    solver_iterations: d.solver_iterations,
                    obstacles: d.obstacles.len(),
                    collision_weight: d.collision_weight,
                }),
            },
            arms: r
                .studies
                .iter()
                .map(|s| {
                    let p = published::e1(&s.name);
                    JsonArm {
                        arm: &s.name,
                        reach: s.reach,
                        dofs: s.dofs,
                        sessions: s.summary.sessions,
                        peaks: &s.summary.peaks,
                        order: &s.summary.order,
                        total_peak_update: s.summary.total_peak.0,
                        total_peak_value: s.summary.total_peak.1,
                        final_error_mean: s.summary.final_error_mean,
                        final_error_max: s.summary.final_error_max,
                        reached_fraction: s.summary.reached,
                        final_cost_mean: s.summary.final_cost_mean,
                        non_finite_rollouts: s.summary.non_finite,
                        saturated_mean: dynamic.then_some(s.summary.saturated_mean),
                        saturated_sessions: dynamic.then_some(s.summary.saturated_sessions),
                        gravity: dynamic.then_some(s.gravity),
                        published_order: p.map(|p| p.order),
                        published: p.map(|p| p.statement),
                    }
                })
                .collect(),
        })
        .collect();
    Ok(serde_json::to_string_pretty(&runs)? + "\n")
}
