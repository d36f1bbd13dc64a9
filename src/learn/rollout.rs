//! Rollouts: a policy executed on an arm for a task, giving a cost.
//!
//! [`Rollout::run`] is the reference path: integrate the policy's
//! accelerations step by step into a whole [`Trajectory`], pose the rapier
//! arm at the terminal angles, and evaluate [`Task::cost`].
//!
//! [`Rollout::cost`], what the optimizer calls thousands of times, computes
//! the same numbers without integrating: semi-implicit Euler from rest is
//! linear in the parameters, so every angle is a fixed linear function of
//! its joint's weights, `q_t,m = a_t · theta_m` with
//! `a_t = dt² Σ_{r=1..t} (t - r + 1) g_r`, and the acceleration cost is a
//! quadratic form, `Σ_t (g_t · theta_m)² = theta_m' G theta_m` with
//! `G = Σ_t g_t g_t'`. Both are precomputed once per rollout object (and
//! their products unrolled for 2-8 basis functions); the terminal posture
//! goes through the chosen forward kinematics ([`Rollout::with_kinematics`],
//! rapier's by default). Tests check that both paths agree to 1e-12.

use crate::error::ParameterError;
use crate::learn::cost::{Comfort, Cost, joint_weights, largest_angle};
use crate::learn::policy::Policy;
use crate::learn::task::Task;
use crate::learn::trajectory::Trajectory;
use crate::sim::{Arm, Kinematics, PoseScratch};

/// Evaluates parameter vectors on one (arm, policy, task).
#[derive(Debug, Clone)]
pub struct Rollout<'a> {
    arm: &'a Arm,
    policy: &'a Policy,
    task: &'a Task,
    terminal: usize,
    joint_weights: Vec<f64>,
    trajectory: Trajectory,
    terminal_angles: Vec<f64>,
    /// `a_t` for t = 0..=terminal, basis by basis: `terminal + 1` values
    /// per basis function, so that neighbouring steps' angles are computed
    /// side by side in vector registers.
    gains_by_basis: Vec<f64>,
    /// `a_tN`, the terminal step's gains (`B` values).
    terminal_gain: Vec<f64>,
    /// `G = Σ_{t <= terminal} g_t g_t'`, row-major `B x B`.
    gram: Vec<f64>,
    scratch: PoseScratch,
    kinematics: Kinematics,
}

impl<'a> Rollout<'a> {
    /// Binds an arm, a policy and a task; refuses a policy built for
    /// another number of joints than the arm has.
    pub fn new(arm: &'a Arm, policy: &'a Policy, task: &'a Task) -> Result<Self, ParameterError> {
        if arm.dofs() != policy.dofs() {
            return Err(ParameterError::new(
                "policy",
                format!("{} joints", policy.dofs()),
                "must have as many joints as the arm",
            ));
        }
        let terminal = task.cost.terminal.step(&policy.config().timing);
        let nb = policy.n_basis();
        let dt = policy.config().timing.dt;
        let rows = policy.basis_rows();
        // Angle gains of the unit-weight responses, integrated with the same
        // semi-implicit Euler as the reference path (step 0: at rest).
        let steps = terminal + 1;
        let mut gains_by_basis = vec![0.0; steps * nb];
        let (mut vel, mut ang) = (vec![0.0; nb], vec![0.0; nb]);
        for step in 1..=terminal {
            for b in 0..nb {
                vel[b] += dt * rows[step * nb + b];
                ang[b] += dt * vel[b];
                gains_by_basis[b * steps + step] = ang[b];
            }
        }
        let mut gram = vec![0.0; nb * nb];
        for g in rows[..(terminal + 1) * nb].chunks_exact(nb) {
            for i in 0..nb {
                for j in 0..nb {
                    gram[i * nb + j] += g[i] * g[j];
                }
            }
        }
        Ok(Self {
            arm,
            policy,
            task,
            terminal,
            gains_by_basis,
            terminal_gain: ang,
            gram,
            joint_weights: joint_weights(arm.dofs()),
            trajectory: Trajectory::zeros(policy.n_steps(), arm.dofs(), policy.config().timing.dt),
            terminal_angles: vec![0.0; arm.dofs()],
            scratch: PoseScratch::default(),
            kinematics: Kinematics::Rapier,
        })
    }

    /// Uses `kinematics` for the terminal posture in [`Rollout::cost`]
    /// (the reference path [`Rollout::run`] always uses rapier).
    pub fn with_kinematics(mut self, kinematics: Kinematics) -> Self {
        self.kinematics = kinematics;
        self
    }

    /// The index of the terminal step `t_N`.
    pub fn terminal_step(&self) -> usize {
        self.terminal
    }

    /// Executes `theta` and returns its cost: the same numbers as
    /// [`Rollout::run`], from the precomputed linear gains.
    pub fn cost(&mut self, theta: &[f64]) -> Result<Cost, ParameterError> {
        self.policy.check(theta)?;
        Ok(self.cost_of(theta))
    }

    /// [`Rollout::cost`] without checking `theta`'s length: what the
    /// optimizer calls for every sample (its samples have the policy's
    /// size). Panics if `theta` has fewer entries than the policy has
    /// parameters.
    pub(crate) fn cost_of(&mut self, theta: &[f64]) -> Cost {
        let policy = self.policy;
        let nb = policy.n_basis();
        let terms = (&self.gram[..], &self.terminal_gain[..], &self.joint_weights[..]);
        let angles = &mut self.terminal_angles[..];
        let acceleration = match nb {
            2 => joint_terms::<2>(terms, theta, angles),
            3 => joint_terms::<3>(terms, theta, angles),
            4 => joint_terms::<4>(terms, theta, angles),
            5 => joint_terms::<5>(terms, theta, angles),
            6 => joint_terms::<6>(terms, theta, angles),
            7 => joint_terms::<7>(terms, theta, angles),
            8 => joint_terms::<8>(terms, theta, angles),
            _ => joint_terms_any_size(terms, nb, theta, angles),
        };
        let last_joint_max = if self.task.cost.comfort == Comfort::LastJointOverMovement {
            let w = &theta[theta.len() - nb..];
            let gains = &self.gains_by_basis[..];
            match nb {
                2 => largest_step_angle::<2>(gains, w),
                3 => largest_step_angle::<3>(gains, w),
                4 => largest_step_angle::<4>(gains, w),
                5 => largest_step_angle::<5>(gains, w),
                6 => largest_step_angle::<6>(gains, w),
                7 => largest_step_angle::<7>(gains, w),
                8 => largest_step_angle::<8>(gains, w),
                _ => largest_step_angle_any_size(gains, w),
            }
        } else {
            0.0
        };
        let tip = self
            .arm
            .end_effector_by(self.kinematics, &self.terminal_angles, &mut self.scratch);
        let c = &self.task.cost;
        let comfort = match c.comfort {
            Comfort::FinalMaxAngle => largest_angle(&self.terminal_angles),
            Comfort::LastJointOverMovement => last_joint_max,
        };
        c.assemble(
            tip,
            self.task.target,
            self.task.length_scale,
            comfort,
            acceleration,
        )
    }

    /// Executes `theta` step by step into the full trajectory, poses the
    /// rapier arm at its terminal angles and evaluates [`Task::cost`].
    fn cost_of_trajectory(&mut self, theta: &[f64]) -> Cost {
        self.policy.integrate_into(theta, &mut self.trajectory);
        let tip = self.arm.end_effector_by(
            Kinematics::Rapier,
            self.trajectory.angles(self.terminal),
            &mut self.scratch,
        );
        self.task
            .cost_of(&self.trajectory, self.terminal, tip, &self.joint_weights)
    }

    /// Executes `theta` and returns the trajectory and the cost.
    pub fn run(&mut self, theta: &[f64]) -> Result<(Trajectory, Cost), ParameterError> {
        self.policy.check(theta)?;
        let cost = self.cost_of_trajectory(theta);
        Ok((self.trajectory.clone(), cost))
    }

    /// The end effector at the terminal step of `theta`'s movement.
    pub fn terminal_tip(&mut self, theta: &[f64]) -> Result<[f64; 2], ParameterError> {
        self.cost(theta)?;
        Ok(self
            .arm
            .end_effector_by(self.kinematics, &self.terminal_angles, &mut self.scratch))
    }
}

/// The largest `|a_t · w|` over the steps `t` of the gains `gains` (basis
/// by basis, as `Rollout::gains_by_basis`) and the last joint's weights
/// `w` (`B` of them), each `a_t · w` summed over the basis functions in
/// order from -0.0 (as `Iterator::sum`); a NaN angle is skipped, as
/// `f64::max` skips it, and no angle gives 0. Two steps at a time, each
/// with its own running largest value, so that the compiler keeps both in
/// one vector register.
fn largest_step_angle<const B: usize>(gains: &[f64], w: &[f64]) -> f64 {
    let Some(w) = w.first_chunk::<B>() else {
        return largest_step_angle_any_size(gains, w);
    };
    let steps = gains.len() / B;
    let columns: [&[f64]; B] = std::array::from_fn(|b| &gains[b * steps..(b + 1) * steps]);
    let angle = |t: usize| {
        let mut q = -0.0;
        for (column, x) in columns.iter().zip(w) {
            q += column[t] * x;
        }
        q.abs()
    };
    let mut largest = [0.0f64; 2];
    let pairs = steps / 2;
    for t in 0..pairs {
        for (lane, l) in largest.iter_mut().enumerate() {
            let a = angle(2 * t + lane);
            *l = if a > *l { a } else { *l };
        }
    }
    if steps % 2 == 1 {
        let a = angle(steps - 1);
        largest[0] = if a > largest[0] { a } else { largest[0] };
    }
    largest[0].max(largest[1])
}

/// [`largest_step_angle`] for any number of basis functions.
fn largest_step_angle_any_size(gains: &[f64], w: &[f64]) -> f64 {
    let steps = gains.len() / w.len().max(1);
    (0..steps)
        .map(|t| {
            let q: f64 = w.iter().enumerate().map(|(b, x)| gains[b * steps + t] * x).sum();
            q.abs()
        })
        .fold(0.0, f64::max)
}

/// The gram matrix `G` (row-major), the terminal step's gains `a_tN` and
/// the joints' acceleration weights, as `Rollout::cost_of` uses
/// them.
type JointTerms<'r> = (&'r [f64], &'r [f64], &'r [f64]);

/// The acceleration cost `Σ_m w_m theta_m' G theta_m` of `theta` (`B`
/// weights per joint) and every joint's terminal angle `a_tN · theta_m`
/// into `angles`, for `B` basis functions with every loop unrolled. Each
/// product `G_i · theta_m` and `a_tN · theta_m` is summed over the basis
/// functions in order from -0.0 (as `Iterator::sum`), `theta_m' G theta_m`
/// over `i` in order from 0.0, as [`joint_terms_any_size`] does.
fn joint_terms<const B: usize>((gram, gain, weights): JointTerms, theta: &[f64], angles: &mut [f64]) -> f64 {
    let (rows, _) = gram.as_chunks::<B>();
    let (joints, _) = theta.as_chunks::<B>();
    let Some(gain) = gain.first_chunk::<B>() else {
        return joint_terms_any_size((gram, gain, weights), B, theta, angles);
    };
    let mut acceleration = 0.0;
    for ((w, weight), angle) in joints.iter().zip(weights).zip(angles) {
        let mut quad = 0.0;
        for (row, wi) in rows.iter().zip(w) {
            let mut dot = -0.0;
            for (g, x) in row.iter().zip(w) {
                dot += g * x;
            }
            quad += wi * dot;
        }
        acceleration += weight * quad;
        let mut q = -0.0;
        for (a, x) in gain.iter().zip(w) {
            q += a * x;
        }
        *angle = q;
    }
    acceleration
}

/// [`joint_terms`] for any number `nb` of basis functions.
fn joint_terms_any_size(
    (gram, gain, weights): JointTerms,
    nb: usize,
    theta: &[f64],
    angles: &mut [f64],
) -> f64 {
    let mut acceleration = 0.0;
    for ((w, weight), angle) in theta.chunks_exact(nb).zip(weights).zip(angles) {
        let mut quad = 0.0;
        for (row, wi) in gram.chunks_exact(nb).zip(w) {
            quad += wi * row.iter().zip(w).map(|(g, x)| g * x).sum::<f64>();
        }
        acceleration += weight * quad;
        *angle = gain.iter().zip(w).map(|(a, x)| a * x).sum();
    }
    acceleration
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};

    use super::*;

    #[test]
    fn the_unrolled_terms_are_the_any_size_terms_bit_for_bit() {
        // Numbers of every magnitude and sign, zeros of both signs among them.
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(11);
        let mut next = || {
            let x = rng.random_range(-0.5..0.5);
            match rng.random_range(0..11) {
                0 => 0.0,
                1 => -0.0,
                2 => x * 1e-9,
                3 => x * 1e9,
                _ => x,
            }
        };
        fn check<const B: usize>(next: &mut impl FnMut() -> f64) {
            let dofs = 6;
            for _ in 0..200 {
                let gram: Vec<f64> = (0..B * B).map(|_| next()).collect();
                let gain: Vec<f64> = (0..B).map(|_| next()).collect();
                let weights: Vec<f64> = (0..dofs).map(|_| next()).collect();
                let theta: Vec<f64> = (0..dofs * B).map(|_| next()).collect();
                let terms = (&gram[..], &gain[..], &weights[..]);
                let (mut fast, mut slow) = (vec![0.0; dofs], vec![0.0; dofs]);
                let a = joint_terms::<B>(terms, &theta, &mut fast);
                let b = joint_terms_any_size(terms, B, &theta, &mut slow);
                assert_eq!(a.to_bits(), b.to_bits(), "B = {B}");
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&fast), bits(&slow), "B = {B}");
            }
        }
        check::<2>(&mut next);
        check::<3>(&mut next);
        check::<4>(&mut next);
        check::<5>(&mut next);
        check::<6>(&mut next);
        check::<7>(&mut next);
        check::<8>(&mut next);
    }

    #[test]
    fn the_largest_step_angle_is_the_old_passes_bit_for_bit() {
        // The computation it replaced: all steps' angles at once, one pass
        // per weight from -0.0, then the largest absolute value.
        fn passes(gains: &[f64], w: &[f64]) -> f64 {
            let steps = gains.len() / w.len();
            let mut angles = vec![-0.0; steps];
            for (column, &x) in gains.chunks_exact(steps).zip(w) {
                for (q, g) in angles.iter_mut().zip(column) {
                    *q += g * x;
                }
            }
            angles.iter().map(|q| q.abs()).fold(0.0, f64::max)
        }
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(12);
        let mut next = || match rng.random_range(0..13) {
            0 => 0.0,
            1 => -0.0,
            2 => f64::NAN,
            3 => rng.random_range(-1e9..1e9),
            _ => rng.random_range(-0.5..0.5),
        };
        fn check<const B: usize>(next: &mut impl FnMut() -> f64) {
            for steps in [1, 2, 3, 30, 31, 32] {
                for _ in 0..50 {
                    let gains: Vec<f64> = (0..B * steps).map(|_| next()).collect();
                    let w: Vec<f64> = (0..B).map(|_| next()).collect();
                    let want = passes(&gains, &w).to_bits();
                    assert_eq!(largest_step_angle::<B>(&gains, &w).to_bits(), want, "B = {B}");
                    assert_eq!(largest_step_angle_any_size(&gains, &w).to_bits(), want, "B = {B}");
                }
            }
        }
        check::<2>(&mut next);
        check::<3>(&mut next);
        check::<5>(&mut next);
        check::<8>(&mut next);
    }
}
