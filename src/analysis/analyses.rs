//! The paper's two analyses of a list of arms (E2, E3), as one value the
//! reports and tables render.

use crate::error::{Error, ParameterError};
use crate::learn::TaskFrame;
use crate::model::Morphology;
use crate::sim::{Arm, Kinematics};
use crate::study::interactions_seed;

use crate::analysis::interactions::{Interactions, check_draws, interactions};
use crate::analysis::sensitivity::sensitivity;

/// The perturbation of both analyses, π/10.
pub(crate) const PERTURBATION: f64 = std::f64::consts::PI / 10.0;

/// E2 of one arm: per joint, the sensitivity of the reach cost at the
/// straight start posture to a turn of π/10, over the paper's 20 targets
/// in the arm's task frame.
pub fn arm_sensitivity(arm: &Arm) -> Result<Vec<f64>, ParameterError> {
    sensitivity(
        arm,
        &TaskFrame::of(arm.morphology()).paper_targets(),
        PERTURBATION,
    )
}

/// The paper's analyses of the arms, E2 and E3; either may be left empty.
#[derive(Debug, Clone, Default)]
#[non_exhaustive]
pub struct Analyses {
    /// Per arm: name, joint positions along the arm (0..1), E2 sensitivities.
    pub sensitivity: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Per arm: name and E3 interactions.
    pub interactions: Vec<(String, Interactions)>,
    /// Draws per target behind `interactions`.
    pub draws: usize,
    /// The forward kinematics of E3 (default: rapier's, as the kinematic
    /// arm; the studies pass theirs, by default the closed form).
    pub kinematics: Kinematics,
}

impl Analyses {
    /// E2 on every arm: perturbation π/10, the 20 targets in each arm's
    /// task frame.
    pub fn with_sensitivity(mut self, arms: &[(String, Morphology)]) -> Result<Self, Error> {
        for (name, morphology) in arms {
            let arm = Arm::new(morphology)?;
            let reach = morphology.total_length();
            let mut along = 0.0;
            let positions = morphology
                .lengths()
                .iter()
                .map(|l| {
                    let p = along / reach;
                    along += l;
                    p
                })
                .collect();
            self.sensitivity
                .push((name.clone(), positions, arm_sensitivity(&arm)?));
        }
        Ok(self)
    }

    /// The forward kinematics that [`Analyses::with_interactions`] poses
    /// the arms with.
    pub fn with_kinematics(mut self, kinematics: Kinematics) -> Self {
        self.kinematics = kinematics;
        self
    }

    /// E3 on every arm: `draws` draws per target, sigma π/10, each arm's
    /// stream derived from `seed` and its name, the arms posed by
    /// `self.kinematics`.
    pub fn with_interactions(
        mut self,
        arms: &[(String, Morphology)],
        draws: usize,
        seed: u64,
    ) -> Result<Self, Error> {
        check_draws(draws)?;
        for (name, morphology) in arms {
            let arm = Arm::new(morphology)?;
            let targets = TaskFrame::of(morphology).paper_targets();
            let stream = interactions_seed(seed, name);
            let i = interactions(&arm, self.kinematics, &targets, draws, PERTURBATION, stream)?;
            self.interactions.push((name.clone(), i));
        }
        self.draws = draws;
        Ok(self)
    }
}
