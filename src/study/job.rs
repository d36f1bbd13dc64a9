//! One session of a study: which it is, and what it gave.

use serde::Serialize;

use crate::error::{Error, ParameterError};
use crate::learn::{Cost, TaskFrame};
use crate::model::Morphology;
use crate::sim::Arm;
use crate::study::config::StudyConfig;
use crate::study::seeds::session_seed;
use crate::study::session::Session;

/// One finished session of a study.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct SessionResult {
    /// Index of the target in [`StudyConfig::targets`].
    pub target_index: usize,
    /// Index of the session for that target.
    pub session: usize,
    /// The (scaled) target.
    pub target: [f64; 2],
    /// The seed the session ran with.
    pub seed: u64,
    /// `lambdas[u][m]` before update `u + 1`.
    pub lambdas: Vec<Vec<f64>>,
    /// Distance of the final mean movement's end effector to the target.
    pub final_error: f64,
    /// Cost of the final mean.
    pub final_cost: Cost,
    /// Rollouts with a non-finite cost.
    pub non_finite: usize,
}

/// One session of a study: which target, which session for it
/// ([`StudyConfig::jobs`] lists them, [`StudyConfig::session`] makes one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct Job {
    /// Index into the targets.
    pub target_index: usize,
    /// Session index for that target.
    pub session: usize,
}

impl StudyConfig {
    /// Every session of the study of one arm, target by target, in the
    /// order results are stored.
    pub fn jobs(&self) -> Vec<Job> {
        (0..self.targets.len())
            .flat_map(|t| {
                (0..self.sessions_per_target).map(move |s| Job {
                    target_index: t,
                    session: s,
                })
            })
            .collect()
    }

    /// The session `job` of this study of `morphology` named `name`: its
    /// target placed in the arm's task frame and its own seed. Running it gives
    /// the study's numbers for that session. A job whose target index is
    /// not one of the study's is refused.
    pub fn session<'a>(
        &self,
        morphology: &'a Morphology,
        name: &str,
        job: Job,
    ) -> Result<Session<'a>, Error> {
        let target = job.target(self, &TaskFrame::of(morphology)).ok_or_else(|| {
            ParameterError::new(
                "job",
                format!("target {}", job.target_index + 1),
                "is not one of the study's targets",
            )
        })?;
        Session::new(morphology, target, self.session.clone(), job.seed(self, name))
    }
}

impl Job {
    /// The job's target in the plane of the arm whose task frame is
    /// `frame`; `None` when its index is not one of the study's targets.
    pub(crate) fn target(&self, config: &StudyConfig, frame: &TaskFrame) -> Option<[f64; 2]> {
        let unit = config.targets.get(self.target_index)?;
        Some(frame.place(*unit))
    }

    /// The job's seed in the study of arm `arm`.
    pub(crate) fn seed(&self, config: &StudyConfig, arm: &str) -> u64 {
        session_seed(config.seed, arm, self.target_index, self.session)
    }
}

/// Runs one session of a study on the kinematic arm of the study's
/// morphology, built once for all its sessions (see [`Session::run_on`]).
pub(crate) fn run_job_on(
    arm: &Arm,
    name: &str,
    config: &StudyConfig,
    job: Job,
) -> Result<SessionResult, Error> {
    let session = config.session(arm.morphology(), name, job)?;
    let record = session.run_on(arm, &mut [])?;
    Ok(SessionResult {
        target_index: job.target_index,
        session: job.session,
        target: session.task().target,
        seed: session.seed(),
        lambdas: record.lambdas,
        final_error: record.final_error,
        final_cost: record.final_cost,
        non_finite: record.non_finite,
    })
}
