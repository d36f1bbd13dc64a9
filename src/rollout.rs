//! Rollouts: a policy executed on an arm for a task, giving a cost.
//!
//! [`Rollout`] is the reference path: integrate the policy's accelerations
//! into a [`Trajectory`], pose the rapier arm at the terminal angles, and
//! evaluate the task's cost. It keeps its buffers between calls, so
//! evaluating many parameter vectors allocates nothing.

use crate::arm::{Arm, PoseScratch};
use crate::policy::{Policy, Trajectory};
use crate::task::{Cost, Task};

/// Evaluates parameter vectors on one (arm, policy, task).
#[derive(Debug, Clone)]
pub struct Rollout<'a> {
    arm: &'a Arm,
    policy: &'a Policy,
    task: &'a Task,
    terminal: usize,
    joint_weights: Vec<f64>,
    trajectory: Trajectory,
    scratch: PoseScratch,
}

impl<'a> Rollout<'a> {
    /// Binds an arm, a policy and a task.
    ///
    /// # Panics
    /// If the policy was built for another number of joints than the arm has.
    pub fn new(arm: &'a Arm, policy: &'a Policy, task: &'a Task) -> Self {
        assert_eq!(
            arm.dofs(),
            policy.dofs(),
            "policy and arm must have the same joints"
        );
        Self {
            arm,
            policy,
            task,
            terminal: task.cost.terminal.step(&policy.config().timing),
            joint_weights: Task::joint_weights(arm.dofs()),
            trajectory: Trajectory::zeros(policy.n_steps(), arm.dofs(), policy.config().timing.dt),
            scratch: PoseScratch::default(),
        }
    }

    /// The index of the terminal step `t_N`.
    pub fn terminal_step(&self) -> usize {
        self.terminal
    }

    /// Executes `theta` and returns its cost.
    pub fn cost(&mut self, theta: &[f64]) -> Cost {
        self.policy.rollout_into(theta, &mut self.trajectory);
        let tip = self
            .arm
            .end_effector_with(self.trajectory.angles(self.terminal), &mut self.scratch);
        self.task
            .cost(&self.trajectory, self.terminal, tip, &self.joint_weights)
    }

    /// Executes `theta` and returns the trajectory and the cost.
    pub fn run(&mut self, theta: &[f64]) -> (Trajectory, Cost) {
        let cost = self.cost(theta);
        (self.trajectory.clone(), cost)
    }

    /// The end effector at the terminal step of the last executed rollout.
    pub fn last_tip(&mut self) -> [f64; 2] {
        self.arm
            .end_effector_with(self.trajectory.angles(self.terminal), &mut self.scratch)
    }
}
