//! The aggregate of a study's sessions of one arm, as in the paper.

use serde::Serialize;

use crate::error::ParameterError;
use crate::study::exploration::relative_exploration;
use crate::study::job::SessionResult;
use crate::study::statistics::{
    BOOTSTRAP_RESAMPLES, Peak, PeakInterval, argmax, bootstrap_peaks, peak_order, quartiles, relative_peaks,
    same_shape,
};

/// The fraction of an arm's reach within which a session counts as having
/// reached its target (in [`ArmSummary::reached`]).
pub const REACHED_FRACTION: f64 = 0.05;

/// The aggregate of all sessions of one arm, as in the paper's figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct ArmSummary {
    /// Number of sessions aggregated.
    pub sessions: usize,
    /// `mean_lambda[u][m]`: `lambda_m` averaged over sessions, at update `u + 1`.
    pub mean_lambda: Vec<Vec<f64>>,
    /// `Σ_m mean_lambda[u][m]`.
    pub total: Vec<f64>,
    /// `mean_lambda[u][m] / total[u]`.
    pub relative: Vec<Vec<f64>>,
    /// Standard deviation of `lambda_m` over sessions.
    pub std_lambda: Vec<Vec<f64>>,
    /// Quartiles of `lambda_m` over sessions.
    pub quartiles: Vec<Vec<[f64; 3]>>,
    /// Per joint, the peak of its relative exploration.
    pub peaks: Vec<Peak>,
    /// Per joint, 90% bootstrap intervals of its peak's value and update.
    pub peak_intervals: Vec<PeakInterval>,
    /// Joints (from 1) in the order of their peaks' updates, leaving out
    /// joints that peak at update 1 (the paper's convention: those are
    /// frozen throughout and peak where all joints start equal).
    pub order: Vec<usize>,
    /// Update (from 1) and value of the total exploration's peak.
    pub total_peak: (usize, f64),
    /// Mean final reach error over sessions.
    pub final_error_mean: f64,
    /// Largest final reach error.
    pub final_error_max: f64,
    /// Fraction of sessions whose final reach error is below 0.05 x reach.
    pub reached: f64,
    /// Mean final cost over sessions.
    pub final_cost_mean: f64,
    /// Rollouts with a non-finite cost, over all sessions.
    pub non_finite: usize,
    /// Dynamic mode: the mean over sessions of the final movement's torque
    /// saturation ((step, joint) pairs at the effort limit; 0 in kinematic mode).
    pub saturated_mean: f64,
    /// Dynamic mode: the fraction of sessions whose final movement saturates.
    pub saturated_sessions: f64,
}

impl ArmSummary {
    /// Aggregates sessions (all with the same number of updates and joints)
    /// of an arm of reach `reach`; `seed` drives the bootstrap. Refuses no
    /// sessions, sessions without updates, and sessions of different sizes.
    pub fn new(sessions: &[SessionResult], reach: f64, seed: u64) -> Result<Self, ParameterError> {
        let peak_intervals = bootstrap_peaks(sessions, BOOTSTRAP_RESAMPLES, seed)?;
        let n = sessions.len() as f64;
        let updates = sessions[0].lambdas.len();
        let dofs = sessions[0].lambdas[0].len();
        same_shape(sessions, updates, dofs)?;
        let mut mean_lambda = vec![vec![0.0; dofs]; updates];
        let mut std_lambda = vec![vec![0.0; dofs]; updates];
        let mut quart = vec![vec![[0.0; 3]; dofs]; updates];
        let mut column = vec![0.0; sessions.len()];
        for u in 0..updates {
            for m in 0..dofs {
                for (c, s) in column.iter_mut().zip(sessions) {
                    *c = s.lambdas[u][m];
                }
                let mean = column.iter().sum::<f64>() / n;
                let var = column.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
                mean_lambda[u][m] = mean;
                std_lambda[u][m] = var.sqrt();
                quart[u][m] = quartiles(&mut column)?;
            }
        }
        let total: Vec<f64> = mean_lambda.iter().map(|l| l.iter().sum()).collect();
        let relative: Vec<Vec<f64>> = mean_lambda.iter().map(|l| relative_exploration(l)).collect();
        let peaks = relative_peaks(&mean_lambda);

        let (at, top) = argmax(&total);
        let total_peak = (at + 1, top);
        let errors: Vec<f64> = sessions.iter().map(|s| s.final_error).collect();
        Ok(Self {
            sessions: sessions.len(),
            mean_lambda,
            total,
            relative,
            std_lambda,
            quartiles: quart,
            peak_intervals,
            order: peak_order(&peaks),
            peaks,
            total_peak,
            final_error_mean: errors.iter().sum::<f64>() / n,
            final_error_max: errors.iter().copied().fold(0.0, f64::max),
            reached: errors.iter().filter(|&&e| e < REACHED_FRACTION * reach).count() as f64 / n,
            final_cost_mean: sessions.iter().map(|s| s.final_cost.total()).sum::<f64>() / n,
            saturated_mean: sessions
                .iter()
                .map(|s| s.final_cost.saturated as f64)
                .sum::<f64>()
                / n,
            saturated_sessions: sessions.iter().filter(|s| s.final_cost.saturated > 0).count() as f64 / n,
            non_finite: sessions.iter().map(|s| s.non_finite).sum(),
        })
    }
}
