//! The cost of one rollout ([the model](crate::guide::presets#the-model-as-the-paper-states-it)), written once.
//!
//! ```text
//! J = 100 ||x_tN - x_goal||² / L²                             reach
//!   + max_m |q_tN,m|                                          comfort
//!   + Σ_t 1e-5 Σ_m (M+1-m) qdd[m,t]² / Σ_m (M+1-m)            acceleration
//! ```
//! `L` is the arm's length scale ([`Morphology::length_scale`](crate::model::Morphology::length_scale),
//! its reach): distances count relative to the arm's size, so that the same
//! arm at 0.2 m, 2 m or 20 m learns the same movement. For the paper's
//! arms `L = 1` exactly and the formula is the paper's, bit for bit.
//!
//! The three parts are kept apart in [`Cost`]. The sum over `t` runs over
//! the steps `t = 0 .. t_N`, up to and including the terminal step (see
//! [`Terminal`]); steps executed after `t_N` cost nothing.
//!
//! [`CostConfig::assemble`] is the formula; every path computes its inputs
//! (the terminal tip, the comfort angle, the weighted squared
//! accelerations) its own way and calls it: the kinematic rollout's
//! closed form ([`crate::learn::Rollout::cost`]), the step-by-step
//! trajectory ([`CostConfig::of_trajectory`], also the dynamic rollout's) and
//! the static analyses (E2, through [`CostConfig::reach`]).

use serde::{Deserialize, Serialize};

use crate::error::{ParameterError, non_negative};
use crate::learn::policy::Timing;
use crate::learn::trajectory::Trajectory;

/// The factor of the squared reach error in the paper, also the
/// factor of the sensitivity analysis (E2).
pub(crate) const REACH_WEIGHT: f64 = 100.0;
/// The factor of the acceleration cost in the paper.
pub(crate) const ACCELERATION_WEIGHT: f64 = 1e-5;

/// The squared distance between two points of the plane.
pub(crate) fn squared_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    dx * dx + dy * dy
}

/// The distance between two points of the plane (e.g. the reach error).
pub(crate) fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    squared_distance(a, b).sqrt()
}

/// Joint weights `(M + 1 - m) / Σ (M + 1 - m)` of the acceleration
/// cost, proximal joints weighing most.
pub fn joint_weights(dofs: usize) -> Vec<f64> {
    let sum = (dofs * (dofs + 1) / 2) as f64;
    (0..dofs).map(|m| (dofs - m) as f64 / sum).collect()
}

/// The largest absolute value of `angles` (0 for none): the paper's comfort.
pub(crate) fn largest_angle(angles: &[f64]) -> f64 {
    angles.iter().fold(0.0f64, |a, q| a.max(q.abs()))
}

/// Which angles the comfort cost looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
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
/// execution, which come from the authors' code; [the switches](crate::guide::presets#the-switches) list the terminal
/// time among the differences between the two. So the paper preset reads
/// `t_N` as the end of the movement, and the 2013 preset as the last
/// executed step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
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
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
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
            reach_weight: REACH_WEIGHT,
            acceleration_weight: ACCELERATION_WEIGHT,
            comfort_weight: 1.0,
            comfort: Comfort::FinalMaxAngle,
            terminal: Terminal::MovementEnd,
        }
    }
}

impl CostConfig {
    /// Checks that every weight is finite and not negative.
    pub fn validate(&self) -> Result<(), ParameterError> {
        non_negative("reach_weight", self.reach_weight)?;
        non_negative("acceleration_weight", self.acceleration_weight)?;
        non_negative("comfort_weight", self.comfort_weight)
    }

    /// The reach cost of an end effector at `tip` for `target`, with
    /// distances relative to the arm's length scale `scale` (metres; 1 for
    /// the paper's arms, for which this is exactly `100 d²`).
    pub fn reach(&self, tip: [f64; 2], target: [f64; 2], scale: f64) -> f64 {
        self.reach_weight * squared_distance(tip, target) / (scale * scale)
    }

    /// The cost formula: the reach cost of `tip` for `target` (relative to
    /// the length scale `scale`, see [`CostConfig::reach`]), the comfort
    /// term from the angle `comfort` measures (see [`Comfort`]), and the
    /// acceleration term from `Σ_t Σ_m w_m qdd[m,t]²` (with
    /// [`joint_weights`] `w_m`) over `t = 0 .. t_N`.
    pub(crate) fn assemble(
        &self,
        tip: [f64; 2],
        target: [f64; 2],
        scale: f64,
        comfort: f64,
        weighted_squared_accelerations: f64,
    ) -> Cost {
        Cost {
            reach: self.reach(tip, target, scale),
            comfort: self.comfort_weight * comfort,
            acceleration: self.acceleration_weight * weighted_squared_accelerations,
            collision: 0.0,
            saturated: 0,
        }
    }

    /// The cost of a whole trajectory whose end effector at the terminal
    /// step `terminal` is at `tip` (the caller computes the forward
    /// kinematics), with acceleration `joint_weights` ([`joint_weights`])
    /// and the arm's length scale `scale`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn of_trajectory(
        &self,
        trajectory: &Trajectory,
        terminal: usize,
        tip: [f64; 2],
        target: [f64; 2],
        scale: f64,
        joint_weights: &[f64],
    ) -> Cost {
        let m = trajectory.dofs;
        let comfort = match self.comfort {
            Comfort::FinalMaxAngle => largest_angle(trajectory.angles(terminal)),
            Comfort::LastJointOverMovement => (0..=terminal)
                .filter_map(|s| trajectory.angles(s).get(m.wrapping_sub(1)))
                .fold(0.0, |a: f64, q| a.max(q.abs())),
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
        self.assemble(tip, target, scale, comfort, acc)
    }
}

/// The cost of one rollout, its three parts apart.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
#[non_exhaustive]
pub struct Cost {
    /// `100 ‖x_tN - x_goal‖² / L²` (`L` the arm's length scale).
    pub reach: f64,
    /// The comfort term (see [`Comfort`]).
    pub comfort: f64,
    /// The summed, weighted squared accelerations.
    pub acceleration: f64,
    /// Dynamic mode only: `collision_weight` x seconds of contact with an
    /// obstacle (always 0 in kinematic mode, and then left out of JSON).
    #[serde(skip_serializing_if = "is_zero")]
    pub collision: f64,
    /// Dynamic mode only: torque saturation, the (step, joint) pairs of the
    /// movement whose torque is at the joint's effort limit. Not a cost (it
    /// is not in [`Cost::total`]); always 0 in kinematic mode, and then left
    /// out of JSON.
    #[serde(skip_serializing_if = "is_zero_count")]
    pub saturated: usize,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

fn is_zero_count(x: &usize) -> bool {
    *x == 0
}

impl Cost {
    /// The total cost `J`, what the optimizer minimises.
    pub fn total(&self) -> f64 {
        self.reach + self.comfort + self.acceleration + self.collision
    }
}
