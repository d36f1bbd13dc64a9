//! The reaching task ([the model](crate::guide::presets#the-model-as-the-paper-states-it)): the targets and one target with its cost
//! function ([`crate::learn::cost`]).

use crate::error::ParameterError;
use crate::learn::cost::{Cost, CostConfig};
use crate::learn::trajectory::Trajectory;
use crate::model::Morphology;

/// The 20 targets of the paper for an arm of reach 1 resting along +x (an
/// arm's own are [`TaskFrame::paper_targets`](crate::learn::TaskFrame::paper_targets)): the grid
/// `x ∈ {0, 0.2, …, 1}`, `y ∈ {0.2, …, 1}` where `‖(x, y)‖ ≤ 1`.
pub fn paper_targets() -> Vec<[f64; 2]> {
    let mut out = Vec::with_capacity(20);
    for i in 0..=5 {
        for j in 1..=5 {
            let (x, y) = (i as f64 * 0.2, j as f64 * 0.2);
            if (x * x + y * y).sqrt() <= 1.0 + 1e-9 {
                out.push([x, y]);
            }
        }
    }
    out
}

/// `n` of the paper's 20 targets (1 to 20), spread evenly over
/// [`paper_targets`]' order: target `i` is the `(i * 20 / n)`-th. All 20
/// for `n = 20`; what a study of fewer targets uses, whichever door asks.
pub fn spread_targets(n: usize) -> Result<Vec<[f64; 2]>, ParameterError> {
    let all = paper_targets();
    if n == 0 || n > all.len() {
        return Err(ParameterError::new("targets", n, "must be between 1 and 20"));
    }
    Ok((0..n).map(|i| all[i * all.len() / n]).collect())
}

/// Reaching for one target.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Task {
    /// The target in the arm's plane frame.
    pub target: [f64; 2],
    /// The cost function.
    pub cost: CostConfig,
    /// The unit of distances in the reach cost: the arm's length scale
    /// ([`Morphology::length_scale`](crate::model::Morphology::length_scale)), 1 for the paper's arms.
    pub length_scale: f64,
}

impl Task {
    /// A task with the paper's cost function, for an arm of length scale 1.
    pub fn new(target: [f64; 2]) -> Self {
        Self {
            target,
            cost: CostConfig::default(),
            length_scale: 1.0,
        }
    }

    /// A task for `morphology`: distances relative to its length scale.
    pub fn for_arm(morphology: &Morphology, target: [f64; 2], cost: CostConfig) -> Self {
        Self {
            target,
            cost,
            length_scale: morphology.length_scale(),
        }
    }

    /// Checks the target is finite (at most 1e100 in magnitude, so that the
    /// reach cost cannot overflow) and the cost weights valid.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if !self.target.iter().all(|v| v.is_finite()) {
            return Err(ParameterError::new(
                "target",
                format!("{:?}", self.target),
                "both coordinates must be finite numbers",
            ));
        }
        if self.target.iter().any(|v| v.abs() > 1e100) {
            return Err(ParameterError::new(
                "target",
                format!("{:?}", self.target),
                "both coordinates must be at most 1e100 in magnitude: the squared reach error would overflow",
            ));
        }
        if !(self.length_scale.is_finite() && self.length_scale > 0.0) {
            return Err(ParameterError::new(
                "length_scale",
                self.length_scale,
                "must be a finite number > 0 (the arm's reach)",
            ));
        }
        self.cost.validate()
    }

    /// The cost of a trajectory whose terminal end effector is at `tip`
    /// (the caller computes forward kinematics of the terminal angles), with
    /// the acceleration cost's per-joint weights `joint_weights`
    /// ([`joint_weights`](crate::learn::joint_weights)). The terminal step
    /// must be one of the trajectory's and the weights one per joint, or an
    /// error.
    pub fn cost(
        &self,
        trajectory: &Trajectory,
        terminal: usize,
        tip: [f64; 2],
        joint_weights: &[f64],
    ) -> Result<Cost, ParameterError> {
        if terminal >= trajectory.n_steps() {
            return Err(ParameterError::new(
                "terminal",
                terminal,
                "must be a step of the trajectory (below its number of steps)",
            ));
        }
        if joint_weights.len() != trajectory.dofs {
            return Err(ParameterError::new(
                "joint_weights",
                format!("{} weights for {} joints", joint_weights.len(), trajectory.dofs),
                "give one per joint (see learn::joint_weights)",
            ));
        }
        Ok(self.cost_of(trajectory, terminal, tip, joint_weights))
    }

    /// [`Task::cost`] of a terminal step and weights the caller has checked.
    pub(crate) fn cost_of(
        &self,
        trajectory: &Trajectory,
        terminal: usize,
        tip: [f64; 2],
        joint_weights: &[f64],
    ) -> Cost {
        self.cost.of_trajectory(
            trajectory,
            terminal,
            tip,
            self.target,
            self.length_scale,
            joint_weights,
        )
    }
}
