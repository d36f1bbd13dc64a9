//! The reaching task and its cost (SPEC §2, §4).
//!
//! ```text
//! J = 100 ||x_tN - x_goal||²                                  reach
//!   + max_m |q_tN,m|                                          comfort
//!   + Σ_t 1e-5 Σ_m (M+1-m) qdd[m,t]² / Σ_m (M+1-m)            acceleration
//! ```
//! The three parts are kept apart in [`Cost`]. The sum over `t` runs over
//! the steps `t = 0 .. t_N`, up to and including the terminal step (see
//! [`Terminal`]); steps executed after `t_N` cost nothing.

use crate::error::{ParameterError, non_negative};
use crate::policy::{Timing, Trajectory};

/// The 20 targets of the paper (SPEC §2) for an arm of reach 1: the grid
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

/// [`paper_targets`] scaled by an arm's total length.
pub fn scaled_targets(reach: f64) -> Vec<[f64; 2]> {
    paper_targets()
        .into_iter()
        .map(|[x, y]| [x * reach, y * reach])
        .collect()
}

/// Which angles the comfort cost looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Comfort {
    /// `max_m |q_tN,m|`: the largest final angle over all joints (paper).
    FinalMaxAngle,
    /// `max_t |q_t,M|`: the last joint, over the whole movement (2013 code).
    LastJointOverMovement,
}

/// Which step is the terminal one, `t_N`.
///
/// The paper defines the reach and comfort costs "at the end of the
/// movement at t_N" for "a 0.5 s movement" and never mentions the 0.6 s of
/// execution, which come from the authors' code; SPEC §7 lists the terminal
/// time among the differences between the two. So the paper preset reads
/// `t_N` as the end of the movement, and the 2013 preset as the last
/// executed step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Terminal {
    /// The end of the movement duration `T` (t = 0.5 s, step 25): the paper.
    MovementEnd,
    /// The last executed step (t = 0.6 s, step 30): the 2013 code.
    LastStep,
}

impl Terminal {
    /// The index of the terminal step for a timing.
    pub fn step(self, timing: &Timing) -> usize {
        match self {
            Terminal::LastStep => timing.n_steps() - 1,
            Terminal::MovementEnd => timing.step_at(timing.duration),
        }
    }
}

/// The weights and choices of the cost function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostConfig {
    /// Factor of the squared reach error. Paper: 100.
    pub reach_weight: f64,
    /// Factor of the acceleration cost. Paper: 1e-5; the 2013 code has an
    /// extra 0.5, i.e. 5e-6.
    pub acceleration_weight: f64,
    /// Factor of the comfort cost. Paper: 1.
    pub comfort_weight: f64,
    /// What the comfort cost measures.
    pub comfort: Comfort,
    /// The terminal step.
    pub terminal: Terminal,
}

impl Default for CostConfig {
    fn default() -> Self {
        Self {
            reach_weight: 100.0,
            acceleration_weight: 1e-5,
            comfort_weight: 1.0,
            comfort: Comfort::FinalMaxAngle,
            terminal: Terminal::MovementEnd,
        }
    }
}

impl CostConfig {
    /// Checks that every weight is finite and not negative.
    pub fn validate(&self) -> Result<(), ParameterError> {
        non_negative("reach weight", self.reach_weight)?;
        non_negative("acceleration weight", self.acceleration_weight)?;
        non_negative("comfort weight", self.comfort_weight)
    }
}

/// The cost of one rollout, its three parts apart.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Cost {
    /// `100 ‖x_tN - x_goal‖²`.
    pub reach: f64,
    /// The comfort term (see [`Comfort`]).
    pub comfort: f64,
    /// The summed, weighted squared accelerations.
    pub acceleration: f64,
    /// Dynamic mode only: `collision_weight` x seconds of contact with an
    /// obstacle (always 0 in kinematic mode, and then left out of JSON).
    #[serde(skip_serializing_if = "is_zero")]
    pub collision: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Cost {
    /// The total cost `J`, what the optimizer minimises.
    pub fn total(&self) -> f64 {
        self.reach + self.comfort + self.acceleration + self.collision
    }
}

/// Reaching for one target.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// The target in the arm's plane frame.
    pub target: [f64; 2],
    /// The cost function.
    pub cost: CostConfig,
}

impl Task {
    /// A task with the paper's cost function.
    pub fn new(target: [f64; 2]) -> Self {
        Self {
            target,
            cost: CostConfig::default(),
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
        self.cost.validate()
    }

    /// Joint weights `(M + 1 - m) / Σ (M + 1 - m)` of the acceleration
    /// cost, proximal joints weighing most.
    pub fn joint_weights(dofs: usize) -> Vec<f64> {
        let sum = (dofs * (dofs + 1) / 2) as f64;
        (0..dofs).map(|m| (dofs - m) as f64 / sum).collect()
    }

    /// The cost of a trajectory whose terminal end effector is at `tip`
    /// (the caller computes forward kinematics of the terminal angles).
    pub fn cost(
        &self,
        trajectory: &Trajectory,
        terminal: usize,
        tip: [f64; 2],
        joint_weights: &[f64],
    ) -> Cost {
        let c = &self.cost;
        let dx = tip[0] - self.target[0];
        let dy = tip[1] - self.target[1];
        let reach = c.reach_weight * (dx * dx + dy * dy);
        let m = trajectory.dofs;
        let comfort = c.comfort_weight
            * match c.comfort {
                Comfort::FinalMaxAngle => trajectory
                    .angles(terminal)
                    .iter()
                    .fold(0.0, |a: f64, q| a.max(q.abs())),
                Comfort::LastJointOverMovement => (0..=terminal)
                    .map(|s| trajectory.q[s * m + m - 1].abs())
                    .fold(0.0, f64::max),
            };
        let mut acc = 0.0;
        for s in 0..=terminal {
            acc += trajectory
                .accelerations(s)
                .iter()
                .zip(joint_weights)
                .map(|(a, w)| w * a * a)
                .sum::<f64>();
        }
        Cost {
            reach,
            comfort,
            acceleration: c.acceleration_weight * acc,
            collision: 0.0,
        }
    }
}
