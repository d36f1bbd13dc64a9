//! The data of the paper's task figure: the movement each arm learns to a
//! target, as stroboscopic poses.

use crate::error::Error;
use crate::learn::{Policy, Rollout, Task};
use crate::model::Morphology;
use crate::sim::Arm;
use crate::study::task_figure_seed;
use crate::study::{Session, SessionConfig};

/// The target of the task figure for an arm of reach 1: (0, 0.85).
pub(crate) const TASK_FIGURE_TARGET: [f64; 2] = [0.0, 0.85];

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
        let reach = morphology.total_length();
        let target = TASK_FIGURE_TARGET.map(|c| c * reach);
        let record =
            Session::new(morphology, target, config.clone(), task_figure_seed(seed, name))?.run(&mut [])?;
        let arm = Arm::new(morphology)?;
        let policy = Policy::new(config.policy, arm.dofs())?;
        let task = Task::for_arm(morphology, target, config.cost);
        let mut rollout = Rollout::new(&arm, &policy, &task)?;
        let (trajectory, _) = rollout.run(&record.final_mean)?;
        let last = rollout.terminal_step();
        let poses = (0..=last)
            .step_by(2)
            .chain(std::iter::once(last))
            .map(|t| arm.joint_positions(trajectory.angles(t)))
            .collect::<Result<Vec<_>, _>>()?;
        out.push(LearnedMovement {
            arm: name.clone(),
            target,
            error: record.final_error,
            poses,
        });
    }
    Ok(out)
}
