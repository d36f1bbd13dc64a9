//! The optimizer as a variable: does PDFF belong to PI^BB, or to
//! optimisation in general? E1 on the same arms, targets and session seeds
//! with four optimizers ([`Contender`]), each judged by the freeing measure
//! ([`crate::analysis::freeing`]) beside the paper's peak order.
//!
//! * PI^BB, as the study's configuration says (the paper's);
//! * CMA-ES proper ([`CmaEs`](crate::optim::CmaEs)): one covariance over
//!   all joints' weights, evolution paths, step size; a joint's
//!   exploration is the trace of its block;
//! * the cross-entropy method: PI^BB's per-joint Gaussians, the
//!   `K / 2` cheapest samples weighted equally, the covariance fitted
//!   around the *new* mean;
//! * a fixed-σ control: PI^BB's mean update, no covariance adaptation.
//!   Its exploration never changes, so a measure that finds "freeing" in it
//!   is wrong;
//! * and, as a diagnostic, PI^BB with its covariance fitted around the new
//!   mean: CEM differs from PI^BB in its weights *and* in its centre, and
//!   this variant tells the two apart.
//!
//! Every contender runs the sessions of the same seeds: the arm's name,
//! target and session index fix them ([`crate::study::session_seed`]).

use crate::analysis::freeing::{ArmFreeing, FreeingRule};
use crate::error::Error;
use crate::model::Morphology;
use crate::optim::{CovarianceUpdate, Weighting};
use crate::study::{Algorithm, Experiment, SessionConfig, StudyConfig, StudyObserver, median};

/// One of the compared optimizers (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Contender {
    /// PI^BB as configured.
    PiBB,
    /// CMA-ES with a full covariance over all weights.
    CmaEs,
    /// The cross-entropy method on PI^BB's per-joint Gaussians.
    CrossEntropy,
    /// PI^BB's mean update with the covariances fixed at `lambda_init I`.
    FixedSigma,
    /// PI^BB with its covariance fitted around the *new* mean, as the
    /// cross-entropy method fits it: which of CEM's two differences
    /// (weights, centre) matters.
    PiBBNewMean,
}

impl Contender {
    /// The four the comparison names, PI^BB first.
    pub const ALL: [Contender; 4] = [Self::PiBB, Self::CmaEs, Self::CrossEntropy, Self::FixedSigma];
    /// The four and PI^BB around the new mean, which separates CEM's two
    /// differences from PI^BB (what `pdff paper` runs).
    pub const WITH_DIAGNOSTIC: [Contender; 5] = [
        Self::PiBB,
        Self::CmaEs,
        Self::CrossEntropy,
        Self::FixedSigma,
        Self::PiBBNewMean,
    ];

    /// Its name in tables: `PI^BB`, `CMA-ES`, `CEM`, `fixed sigma`,
    /// `PI^BB, new-mean covariance`.
    pub fn name(self) -> &'static str {
        match self {
            Self::PiBB => "PI^BB",
            Self::CmaEs => "CMA-ES",
            Self::CrossEntropy => "CEM",
            Self::FixedSigma => "fixed sigma",
            Self::PiBBNewMean => "PI^BB, new-mean covariance",
        }
    }

    /// Its name in files and on the command line: `pibb`, `cmaes`, `cem`,
    /// `fixed`, `pibb-new-mean`.
    pub fn key(self) -> &'static str {
        match self {
            Self::PiBB => "pibb",
            Self::CmaEs => "cmaes",
            Self::CrossEntropy => "cem",
            Self::FixedSigma => "fixed",
            Self::PiBBNewMean => "pibb-new-mean",
        }
    }

    /// `base` with this optimizer: PI^BB leaves it as it is; CMA-ES takes
    /// its `K` and `lambda_init`; the cross-entropy method and the control
    /// keep everything of PI^BB's but the weighting (`K / 2` elites, at
    /// least 1) and the covariance update.
    pub fn session(self, base: &SessionConfig) -> SessionConfig {
        let mut c = base.clone();
        match self {
            Self::PiBB => {}
            Self::CmaEs => c.algorithm = Algorithm::CmaEs,
            Self::CrossEntropy => {
                let elites = (c.optimizer.samples / 2).max(1);
                c.optimizer.weighting = Weighting::CrossEntropy { elites };
                c.optimizer.covariance_update = CovarianceUpdate::AboutNewMean;
            }
            Self::FixedSigma => c.optimizer.covariance_update = CovarianceUpdate::Fixed,
            Self::PiBBNewMean => c.optimizer.covariance_update = CovarianceUpdate::AboutNewMean,
        }
        c
    }
}

/// One arm under one optimizer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct ContenderRun {
    /// The arm's name.
    pub arm: String,
    /// The optimizer.
    pub contender: Contender,
    /// How it frees the joints.
    pub freeing: ArmFreeing,
    /// The fraction of sessions whose final mean reaches the target
    /// (within the study's tolerance).
    pub reached: f64,
    /// The median final distance to the target, relative to the arm's reach.
    pub median_error: f64,
    /// The peak of the mean total exploration: update and value.
    pub total_peak: (usize, f64),
}

/// E1 of every arm with every contender (the study's sessions, targets and
/// seeds; its session configuration set per contender by
/// [`Contender::session`]), judged under `rule`.
pub fn compare_optimizers(
    arms: &[(String, Morphology)],
    study: &StudyConfig,
    contenders: &[Contender],
    rule: FreeingRule,
    observer: &dyn StudyObserver,
) -> Result<Vec<ContenderRun>, Error> {
    rule.validate()?;
    let mut runs = Vec::with_capacity(arms.len() * contenders.len());
    for (name, morphology) in arms {
        for &contender in contenders {
            let mut config = study.clone();
            config.session = contender.session(&study.session);
            observer.starting(contender.key(), name);
            let result = Experiment::new(morphology, name, &config)
                .observer(observer)
                .run()?;
            let mut errors: Vec<f64> = result
                .sessions
                .iter()
                .map(|s| s.final_error / result.reach)
                .collect();
            runs.push(ContenderRun {
                arm: name.clone(),
                contender,
                freeing: ArmFreeing::of(&result, rule, study.seed)?,
                reached: result.summary.reached,
                median_error: median(&mut errors),
                total_peak: result.summary.total_peak,
            });
        }
    }
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::Preset;

    #[test]
    fn each_contender_changes_only_what_it_names() {
        for preset in [Preset::Paper, Preset::Matlab2013] {
            let base = preset.config();
            assert_eq!(Contender::PiBB.session(&base), base);
            let cma = Contender::CmaEs.session(&base);
            assert_eq!(cma.algorithm, Algorithm::CmaEs);
            assert_eq!(cma.optimizer, base.optimizer);
            let cem = Contender::CrossEntropy.session(&base);
            assert_eq!(cem.optimizer.weighting, Weighting::CrossEntropy { elites: 10 });
            assert_eq!(cem.optimizer.covariance_update, CovarianceUpdate::AboutNewMean);
            assert_eq!(cem.optimizer.bounds, base.optimizer.bounds);
            let fixed = Contender::FixedSigma.session(&base);
            assert_eq!(fixed.optimizer.weighting, base.optimizer.weighting);
            assert_eq!(fixed.optimizer.covariance_update, CovarianceUpdate::Fixed);
            let recentred = Contender::PiBBNewMean.session(&base);
            assert_eq!(recentred.optimizer.weighting, base.optimizer.weighting);
            assert_eq!(
                recentred.optimizer.covariance_update,
                CovarianceUpdate::AboutNewMean
            );
        }
    }
}
