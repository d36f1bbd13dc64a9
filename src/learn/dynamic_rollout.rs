//! Executing a policy on the simulated arm ([`DynamicArm`]).
//!
//! The policy's accelerations, integrated as in kinematic mode, are the
//! desired movement; the arm's [`Controller`] drives the joints towards it,
//! `substeps` physics steps per policy step; the cost is computed from the
//! *simulated* movement: the angles reached, the end effector of the
//! simulated arm, and the joint accelerations actually realised,
//! `(q̇_t − q̇_{t−1}) / dt` (at step 0, where nothing has been integrated yet
//! in either mode, the commanded one), plus an optional collision cost:
//! `collision_weight` × seconds during which a link touches an obstacle, up
//! to the terminal step.

use crate::error::{Error, ParameterError};
use crate::learn::cost::{Cost, joint_weights};
use crate::learn::policy::Policy;
use crate::learn::task::Task;
use crate::learn::trajectory::Trajectory;
use crate::sim::{Controller, DynamicArm};

/// A simulated movement: the trajectory the arm actually made, the torques
/// the controller commanded, and contacts.
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct SimulatedMovement {
    /// Angles, velocities and realised accelerations at every policy step.
    pub trajectory: Trajectory,
    /// The desired movement (the policy's integrated accelerations).
    pub desired: Trajectory,
    /// Torques per step (`step * dofs + joint`, N m): for computed torque the
    /// torque of the step's last physics step; for PD the PD law evaluated at
    /// the step's start (rapier's motors solve it implicitly, so this is an
    /// estimate), clamped to the effort limit.
    pub torques: Vec<f64>,
    /// Policy steps (up to the simulated horizon) ending with a link in contact.
    pub contact_steps: usize,
    /// Torque saturation: (policy step, joint) pairs, up to the simulated
    /// horizon, whose torque is at the joint's effort limit.
    pub saturated: usize,
    /// The end effector at the terminal step.
    pub terminal_tip: [f64; 2],
}

impl SimulatedMovement {
    /// Largest `|q_sim − q_desired|` over all joints and steps up to `last`
    /// (rad); steps past the movement's end are not there to compare.
    pub fn tracking_error(&self, last: usize) -> f64 {
        let n = self.trajectory.dofs;
        let end = last
            .saturating_add(1)
            .saturating_mul(n)
            .min(self.trajectory.q.len());
        self.trajectory.q[..end]
            .iter()
            .zip(&self.desired.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
}

/// Evaluates parameter vectors on a simulated arm for one (policy, task).
#[derive(Debug)]
pub struct DynamicRollout<'a> {
    arm: DynamicArm,
    policy: &'a Policy,
    task: &'a Task,
    terminal: usize,
    joint_weights: Vec<f64>,
    movement: SimulatedMovement,
    buffers: Vec<f64>,
}

impl<'a> DynamicRollout<'a> {
    /// Binds a simulated arm (built for the same number of joints) to a policy and a task.
    pub fn new(mut arm: DynamicArm, policy: &'a Policy, task: &'a Task) -> Result<Self, Error> {
        if arm.dofs() != policy.dofs() {
            return Err(
                ParameterError::new("policy", policy.dofs(), "must have as many joints as the arm").into(),
            );
        }
        let dt = policy.config().timing.dt;
        arm.set_timestep(dt / arm.config().substeps as f64)?;
        let n = arm.dofs();
        Ok(Self {
            terminal: task.cost.terminal.step(&policy.config().timing),
            joint_weights: joint_weights(n),
            movement: SimulatedMovement::default(),
            buffers: vec![0.0; 6 * n],
            arm,
            policy,
            task,
        })
    }

    /// The simulated arm.
    pub fn arm(&self) -> &DynamicArm {
        &self.arm
    }

    /// The index of the terminal step `t_N`.
    pub fn terminal_step(&self) -> usize {
        self.terminal
    }

    /// Simulates `theta` for policy steps `0..=last` into `self.movement`.
    fn simulate(&mut self, theta: &[f64], last: usize) {
        let policy = self.policy;
        let n = self.arm.dofs();
        let dt = policy.config().timing.dt;
        let substeps = self.arm.config().substeps;
        let h = dt / substeps as f64;
        policy.integrate_into(theta, &mut self.movement.desired);
        let steps = policy.n_steps();
        let m = &mut self.movement;
        if m.trajectory.q.len() != steps * n {
            m.trajectory = Trajectory::zeros(steps, n, dt);
            m.torques = vec![0.0; steps * n];
        } else {
            for v in [
                &mut m.trajectory.q,
                &mut m.trajectory.qd,
                &mut m.trajectory.qdd,
                &mut m.torques,
            ] {
                v.fill(0.0);
            }
        }
        m.contact_steps = 0;
        self.arm.reset();
        let desired = &m.desired;
        let (q, rest) = self.buffers.split_at_mut(n);
        let (qd, rest) = rest.split_at_mut(n);
        let (tau, rest) = rest.split_at_mut(n);
        let (target_q, rest) = rest.split_at_mut(n);
        let (target_qd, _) = rest.split_at_mut(n);
        m.trajectory.qdd[..n].copy_from_slice(&desired.qdd[..n]);
        let pd = match self.arm.config().controller {
            Controller::Pd { kp, kd } => Some((kp, kd)),
            Controller::ComputedTorque { .. } => None,
        };
        for step in 1..=last {
            let acc = &desired.qdd[step * n..(step + 1) * n];
            for sub in 0..substeps {
                self.arm.read_angles(q);
                self.arm.read_velocities(qd);
                // The reference inside the policy step, interpolated linearly:
                // PD motors aim at its value at the end of the physics step,
                // computed torque corrects towards its value at the start.
                let f = (sub + usize::from(pd.is_some())) as f64 / substeps as f64;
                let (p0, p1) = (
                    &desired.q[(step - 1) * n..step * n],
                    &desired.q[step * n..(step + 1) * n],
                );
                let (v0, v1) = (
                    &desired.qd[(step - 1) * n..step * n],
                    &desired.qd[step * n..(step + 1) * n],
                );
                for i in 0..n {
                    target_q[i] = p0[i] + f * (p1[i] - p0[i]);
                    target_qd[i] = v0[i] + f * (v1[i] - v0[i]);
                }
                if let Some((kp, kd)) = pd {
                    self.arm.aim_motors(target_q, target_qd);
                    if sub == 0 {
                        for i in 0..n {
                            let e = self.arm.effort_limits()[i];
                            tau[i] = (kp * (target_q[i] - q[i]) + kd * (target_qd[i] - qd[i])).clamp(-e, e);
                        }
                    }
                } else {
                    self.arm
                        .computed_torques_into(q, qd, target_q, target_qd, acc, h, tau);
                    self.arm.apply_torques(tau);
                }
                self.arm.step();
            }
            let k = step * n;
            self.arm.read_angles(&mut m.trajectory.q[k..k + n]);
            self.arm.read_velocities(&mut m.trajectory.qd[k..k + n]);
            for i in 0..n {
                m.trajectory.qdd[k + i] = (m.trajectory.qd[k + i] - m.trajectory.qd[k - n + i]) / dt;
            }
            m.torques[k..k + n].copy_from_slice(tau);
            if self.arm.in_contact() {
                m.contact_steps += 1;
            }
            if step == self.terminal {
                m.terminal_tip = self.arm.tip();
            }
        }
        if self.terminal == 0 {
            m.terminal_tip = self.arm.tip();
        }
        let effort = self.arm.effort_limits();
        m.saturated = m.torques[n..(last + 1) * n]
            .chunks_exact(n)
            .map(|t| {
                t.iter()
                    .zip(effort)
                    .filter(|(t, e)| e.is_finite() && t.abs() >= **e)
                    .count()
            })
            .sum();
    }

    fn cost_of_movement(&self) -> Cost {
        let m = &self.movement;
        let mut cost = self
            .task
            .cost_of(&m.trajectory, self.terminal, m.terminal_tip, &self.joint_weights);
        cost.collision =
            self.arm.config().collision_weight * m.contact_steps as f64 * self.policy.config().timing.dt;
        cost.saturated = m.saturated;
        cost
    }

    /// Simulates `theta` up to the terminal step (later steps cost nothing)
    /// and returns its cost.
    pub fn cost(&mut self, theta: &[f64]) -> Result<Cost, ParameterError> {
        self.policy.check(theta)?;
        Ok(self.cost_of(theta))
    }

    /// [`DynamicRollout::cost`] without checking `theta`: what the optimizer
    /// calls for every sample (its samples have the policy's size).
    pub(crate) fn cost_of(&mut self, theta: &[f64]) -> Cost {
        self.simulate(theta, self.terminal);
        self.cost_of_movement()
    }

    /// Simulates `theta` over the whole horizon; returns the movement and
    /// the cost (the same cost as [`DynamicRollout::cost`]: steps after the
    /// terminal one do not count, contacts included).
    pub fn run(&mut self, theta: &[f64]) -> Result<(SimulatedMovement, Cost), ParameterError> {
        self.policy.check(theta)?;
        let last = self.policy.n_steps() - 1;
        self.simulate(theta, self.terminal);
        let cost = self.cost_of_movement();
        if last > self.terminal {
            self.simulate(theta, last);
        }
        Ok((self.movement.clone(), cost))
    }

    /// Simulates `theta` over the whole horizon, once: the movement of
    /// [`DynamicRollout::run`] without its cost (for viewers).
    ///
    /// With obstacles, each call starts from a world built afresh (as the
    /// first rollout of a session does): after a whole movement pressed
    /// against an obstacle, [`DynamicArm::reset`] leaves rapier's persistent
    /// islands inconsistent with the new narrow phase, and rapier's debug
    /// check ("touching pair not linked in the persistent islands") stops the
    /// next step. The optimizer's rollouts stop at t_N and are not affected.
    pub fn movement(&mut self, theta: &[f64]) -> Result<&SimulatedMovement, ParameterError> {
        self.policy.check(theta)?;
        if !self.arm.config().obstacles.is_empty() {
            // Built from this arm's own morphology and configuration, so it
            // cannot fail where this one was built.
            if let Ok(mut fresh) = DynamicArm::new(self.arm.morphology(), self.arm.config()) {
                let dt = self.policy.config().timing.dt;
                fresh.set_timestep(dt / fresh.config().substeps as f64)?;
                self.arm = fresh;
            }
        }
        self.simulate(theta, self.policy.n_steps() - 1);
        Ok(&self.movement)
    }

    /// The simulated end effector at the terminal step of `theta`'s movement.
    pub fn terminal_tip(&mut self, theta: &[f64]) -> Result<[f64; 2], ParameterError> {
        self.policy.check(theta)?;
        self.simulate(theta, self.terminal);
        Ok(self.movement.terminal_tip)
    }
}
