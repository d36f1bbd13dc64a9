//! The sensitivity analysis (E2 of [the model](crate::guide::presets#the-model-as-the-paper-states-it)): how much the reach cost improves
//! when one joint of the straight arm turns by π/10, averaged over targets.

use crate::error::ParameterError;
use crate::learn::CostConfig;
use crate::sim::{Arm, Kinematics, PoseScratch};

/// E2: per joint, the mean over `targets` of the reach cost of the straight
/// arm minus that of the arm with only this joint at `angle` (paper: π/10).
/// Positive: turning the joint brings the hand closer.
/// The reach cost is the paper's, `100 d²` ([`CostConfig::reach`]).
/// Refuses an empty list of targets and a non-finite angle.
pub fn sensitivity(arm: &Arm, targets: &[[f64; 2]], angle: f64) -> Result<Vec<f64>, ParameterError> {
    if targets.is_empty() {
        return Err(ParameterError::new(
            "targets",
            "none",
            "needs at least one target",
        ));
    }
    if !angle.is_finite() {
        return Err(ParameterError::new(
            "perturbation",
            angle,
            "must be a finite angle",
        ));
    }
    let cost = CostConfig::default();
    let mut scratch = PoseScratch::default();
    let scale = arm.morphology().length_scale();
    let mut reach_cost = |q: &[f64], t: [f64; 2]| {
        cost.reach(arm.end_effector_by(Kinematics::Rapier, q, &mut scratch), t, scale)
    };
    let m = arm.dofs();
    let zero = vec![0.0; m];
    Ok((0..m)
        .map(|j| {
            let mut q = zero.clone();
            q[j] = angle;
            targets
                .iter()
                .map(|&t| reach_cost(&zero, t) - reach_cost(&q, t))
                .sum::<f64>()
                / targets.len() as f64
        })
        .collect())
}
