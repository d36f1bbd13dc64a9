//! Which optimizer a session runs, by the one name users give it
//! (`--optimizer`, Python's `optimizer=`): [`Optimizer`] sets the session
//! configuration that makes it ([`Optimizer::session`]).

use std::str::FromStr;

use crate::error::ParameterError;
use crate::optim::{CovarianceUpdate, Weighting};
use crate::study::session::{Algorithm, SessionConfig};

/// Which optimizer a study runs: the paper's PI^BB, CMA-ES proper, the
/// cross-entropy method, and two controls (see
/// [`crate::analysis::optimizers`], which compares them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[non_exhaustive]
pub enum Optimizer {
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

impl Optimizer {
    /// The four the comparison names, PI^BB first.
    pub const ALL: [Optimizer; 4] = [Self::PiBB, Self::CmaEs, Self::CrossEntropy, Self::FixedSigma];
    /// The four and PI^BB around the new mean, which separates CEM's two
    /// differences from PI^BB (what `pdff paper` runs).
    pub const WITH_DIAGNOSTIC: [Optimizer; 5] = [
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

impl FromStr for Optimizer {
    type Err = ParameterError;

    /// Parses [`Optimizer::key`]: `pibb`, `cmaes` (also `cma-es`), `cem`,
    /// `fixed`, `pibb-new-mean`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let text = text.trim();
        Self::WITH_DIAGNOSTIC
            .into_iter()
            .find(|o| o.key() == text)
            .or((text == "cma-es").then_some(Self::CmaEs))
            .ok_or_else(|| {
                ParameterError::new("optimizer", text, "use pibb, cmaes, cem, fixed or pibb-new-mean")
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::{CovarianceUpdate, Weighting};
    use crate::study::{Algorithm, Preset};

    #[test]
    fn each_optimizer_changes_only_what_it_names() {
        for preset in [Preset::Paper, Preset::Matlab2013] {
            let base = preset.config();
            assert_eq!(Optimizer::PiBB.session(&base), base);
            let cma = Optimizer::CmaEs.session(&base);
            assert_eq!(cma.algorithm, Algorithm::CmaEs);
            assert_eq!(cma.optimizer, base.optimizer);
            let cem = Optimizer::CrossEntropy.session(&base);
            assert_eq!(cem.optimizer.weighting, Weighting::CrossEntropy { elites: 10 });
            assert_eq!(cem.optimizer.covariance_update, CovarianceUpdate::AboutNewMean);
            assert_eq!(cem.optimizer.bounds, base.optimizer.bounds);
            let fixed = Optimizer::FixedSigma.session(&base);
            assert_eq!(fixed.optimizer.weighting, base.optimizer.weighting);
            assert_eq!(fixed.optimizer.covariance_update, CovarianceUpdate::Fixed);
            let recentred = Optimizer::PiBBNewMean.session(&base);
            assert_eq!(recentred.optimizer.weighting, base.optimizer.weighting);
            assert_eq!(
                recentred.optimizer.covariance_update,
                CovarianceUpdate::AboutNewMean
            );
        }
    }
}
