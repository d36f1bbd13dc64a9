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
//! `G = Σ_t g_t g_t'`. Both are precomputed once per rollout object; the
//! terminal posture still goes through rapier's forward kinematics. Tests
//! check that both paths agree to 1e-12.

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
    /// `a_t` for t = 0..=terminal, row-major (`B` values per step).
    angle_gains: Vec<f64>,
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
        // semi-implicit Euler as the reference path.
        let mut angle_gains = vec![0.0; (terminal + 1) * nb];
        let (mut vel, mut ang) = (vec![0.0; nb], vec![0.0; nb]);
        for step in 1..=terminal {
            for b in 0..nb {
                vel[b] += dt * rows[step * nb + b];
                ang[b] += dt * vel[b];
            }
            angle_gains[step * nb..(step + 1) * nb].copy_from_slice(&ang);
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
            angle_gains,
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
        Ok(self.cost_unchecked(theta))
    }

    /// [`Rollout::cost`] without checking `theta`'s length: what the
    /// optimizer calls for every sample.
    ///
    /// # Panics
    /// If `theta` has fewer entries than the policy has parameters.
    pub fn cost_unchecked(&mut self, theta: &[f64]) -> Cost {
        let policy = self.policy;
        let nb = policy.n_basis();
        let terminal_gain = &self.angle_gains[self.terminal * nb..];
        let mut acceleration = 0.0;
        for (joint, w) in theta.chunks_exact(nb).enumerate() {
            let mut quad = 0.0;
            for (i, row) in self.gram.chunks_exact(nb).enumerate() {
                quad += w[i] * row.iter().zip(w).map(|(g, x)| g * x).sum::<f64>();
            }
            acceleration += self.joint_weights[joint] * quad;
            self.terminal_angles[joint] = terminal_gain.iter().zip(w).map(|(a, x)| a * x).sum();
        }
        let last_joint_max = if self.task.cost.comfort == Comfort::LastJointOverMovement {
            let w = &theta[theta.len() - nb..];
            self.angle_gains
                .chunks_exact(nb)
                .map(|a| a.iter().zip(w).map(|(a, x)| a * x).sum::<f64>().abs())
                .fold(0.0, f64::max)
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
        self.policy.rollout_into_unchecked(theta, &mut self.trajectory);
        let tip = self
            .arm
            .end_effector_unchecked(self.trajectory.angles(self.terminal), &mut self.scratch);
        self.task
            .cost(&self.trajectory, self.terminal, tip, &self.joint_weights)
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
