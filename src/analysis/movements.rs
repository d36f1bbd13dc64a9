//! The data of the paper's task figure: the movement each arm learns to a
//! target, as stroboscopic poses.

use crate::error::Error;
use crate::learn::{Policy, Rollout, Task, TaskFrame};
use crate::model::Morphology;
use crate::sim::Arm;
use crate::study::task_figure_seed;
use crate::study::{Session, SessionConfig};

/// The target of the task figure, in the arm's task frame: `learn`'s
/// default, (0, 0.85).
pub(crate) const TASK_FIGURE_TARGET: [f64; 2] = crate::learn::DEFAULT_TARGET;

/// One arm's learned movement.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct LearnedMovement {
    /// The arm's name.
    pub arm: String,
    /// The target (scaled to the arm's reach).
    pub target: [f64; 2],
    /// The final reach error of the session.
    pub error: f64,
    /// The arm's joint positions (base, joints, tip) at every second step
    /// up to the terminal one, and at the terminal step.
    pub poses: Vec<Vec<[f64; 2]>>,
}

/// A mean's movement as the policy asks for it: its accelerations
/// integrated and posed by the kinematic arm (in dynamic mode, what the
/// controller is asked to track).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Movement {
    /// The time of every step (s).
    pub time: Vec<f64>,
    /// The joint angles at every step.
    pub angles: Vec<Vec<f64>>,
    /// The arm's joint positions (base, joints, tip) at every step.
    pub poses: Vec<Vec<[f64; 2]>>,
    /// The terminal step t_N of the task's cost.
    pub terminal: usize,
}

impl Movement {
    /// The joint angles at the terminal step.
    pub fn terminal_angles(&self) -> &[f64] {
        self.angles.get(self.terminal).map_or(&[], Vec::as_slice)
    }

    /// The end effector at every step.
    pub fn tips(&self) -> Vec<[f64; 2]> {
        self.poses.iter().filter_map(|p| p.last().copied()).collect()
    }
}

/// The movement of the policy weights `theta` of a session of `config` on
/// `morphology` reaching for `target`.
pub fn movement(
    morphology: &Morphology,
    target: [f64; 2],
    config: &SessionConfig,
    theta: &[f64],
) -> Result<Movement, Error> {
    let arm = Arm::new(morphology)?;
    let policy = Policy::new(config.policy, arm.dofs())?;
    let task = Task::for_arm(morphology, target, config.cost);
    let mut rollout = Rollout::new(&arm, &policy, &task)?;
    let (trajectory, _) = rollout.run(theta)?;
    let steps = trajectory.n_steps();
    let angles: Vec<Vec<f64>> = (0..steps).map(|t| trajectory.angles(t).to_vec()).collect();
    let poses = angles
        .iter()
        .map(|q| arm.joint_positions(q))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Movement {
        time: (0..steps).map(|t| policy.time(t)).collect(),
        terminal: rollout.terminal_step().min(steps.saturating_sub(1)),
        angles,
        poses,
    })
}

/// For every arm, one session to the task figure's target (0, 0.85) scaled to its
/// reach, with its own seed derived from `seed`, and its final mean
/// movement executed kinematically.
pub fn learned_movements(
    arms: &[(String, Morphology)],
    config: &SessionConfig,
    seed: u64,
) -> Result<Vec<LearnedMovement>, Error> {
    let mut out = Vec::with_capacity(arms.len());
    for (name, morphology) in arms {
        let target = TaskFrame::of(morphology).place(TASK_FIGURE_TARGET);
        let record =
            Session::new(morphology, target, config.clone(), task_figure_seed(seed, name))?.run(&mut [])?;
        let m = movement(morphology, target, config, &record.final_mean)?;
        let last = m.terminal;
        let poses = (0..=last)
            .step_by(2)
            .chain(std::iter::once(last))
            .filter_map(|t| m.poses.get(t).cloned())
            .collect();
        out.push(LearnedMovement {
            arm: name.clone(),
            target,
            error: record.final_error,
            poses,
        });
    }
    Ok(out)
}
