//! The paper's settings and the authors' 2013 code's ([the switches](crate::guide::presets#the-switches)), as presets,
//! and each single difference between them as a switch.
//!
//! ```
//! use pdff::study::{Difference, Preset};
//!
//! // The paper's study, but with the 2013 code's basis functions only.
//! let mut config = Preset::Paper.config();
//! Difference::Basis.apply(&mut config, Preset::Matlab2013);
//! assert!(!config.policy.basis.normalised);
//! ```

use crate::learn::{BasisConfig, BasisShape, Comfort, Terminal};
use crate::optim::{Bounds, CovarianceForm};
use crate::study::session::SessionConfig;

/// A complete set of choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Preset {
    /// The paper's text ([the model](crate::guide::presets#the-model-as-the-paper-states-it)).
    Paper,
    /// The authors' 2013 Matlab code ([the switches](crate::guide::presets#the-switches)).
    Matlab2013,
}

impl Preset {
    /// Both presets, paper first.
    pub const ALL: [Preset; 2] = [Preset::Paper, Preset::Matlab2013];

    /// The session configuration of this preset (100 updates, K = 20).
    pub fn config(self) -> SessionConfig {
        let mut c = SessionConfig::default();
        for d in Difference::ALL {
            d.apply(&mut c, self);
        }
        c
    }

    /// `paper` or `matlab2013`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::Matlab2013 => "matlab2013",
        }
    }
}

/// One point where the 2013 code differs from the paper's text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Difference {
    /// Basis functions: normalised `exp(-(t-c)²/w²)`, w = 0.05, centres over
    /// [0, 0.5] vs. unnormalised `exp(-0.5 (t-c)²/w²)`, w = 0.04, centres
    /// `linspace(0.16, 0.34, 5)`.
    Basis,
    /// Comfort cost: `max_m |q_tN,m|` vs. `max_t |q_t,6|`.
    Comfort,
    /// Acceleration cost factor: 1e-5 vs. 0.5 x 1e-5.
    AccelerationFactor,
    /// Covariance: full vs. diagonal.
    Covariance,
    /// Eigenvalue bounds: floor 0.05 vs. `[max(0.05, 0.05 x largest), 10]`.
    Bounds,
    /// Samples: K drawn vs. K of which the first is the mean.
    FirstSample,
    /// Terminal time: end of the movement (0.5 s) vs. last step (0.6 s).
    Terminal,
}

impl Difference {
    /// All seven, in the order of the presets chapter's table.
    pub const ALL: [Difference; 7] = [
        Difference::Basis,
        Difference::Comfort,
        Difference::AccelerationFactor,
        Difference::Covariance,
        Difference::Bounds,
        Difference::FirstSample,
        Difference::Terminal,
    ];

    /// The switch's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Difference::Basis => "basis",
            Difference::Comfort => "comfort",
            Difference::AccelerationFactor => "accel-factor",
            Difference::Covariance => "covariance",
            Difference::Bounds => "bounds",
            Difference::FirstSample => "first-sample",
            Difference::Terminal => "terminal",
        }
    }

    /// What the paper and the 2013 code do, in words.
    pub fn describe(self) -> (&'static str, &'static str) {
        match self {
            Difference::Basis => (
                "normalised exp(-(t-c)^2/w^2), w = 0.05, centres over [0, 0.5]",
                "not normalised, exp(-0.5 (t-c)^2/w^2), w = 0.04, centres linspace(0.16, 0.34, 5)",
            ),
            Difference::Comfort => (
                "max over joints of |final angle|",
                "max over time of |angle of the last joint|",
            ),
            Difference::AccelerationFactor => ("1e-5", "0.5 x 1e-5"),
            Difference::Covariance => ("full", "diagonal"),
            Difference::Bounds => (
                "eigenvalues >= 0.05",
                "eigenvalues in [max(0.05, 0.05 x largest), 10]",
            ),
            Difference::FirstSample => ("K samples drawn", "K samples, the first is the mean"),
            Difference::Terminal => ("end of the movement, t = 0.5 s", "last executed step, t = 0.6 s"),
        }
    }

    /// Sets this point of `config` as `preset` has it.
    pub fn apply(self, config: &mut SessionConfig, preset: Preset) {
        let code = preset == Preset::Matlab2013;
        match self {
            Difference::Basis => {
                let n_basis = config.policy.basis.n_basis;
                config.policy.basis = if code {
                    BasisConfig {
                        n_basis,
                        width: 0.04,
                        centres: Some((0.16, 0.34)),
                        normalised: false,
                        shape: BasisShape::Gaussian,
                    }
                } else {
                    BasisConfig {
                        n_basis,
                        ..BasisConfig::default()
                    }
                };
            }
            Difference::Comfort => {
                config.cost.comfort = if code {
                    Comfort::LastJointOverMovement
                } else {
                    Comfort::FinalMaxAngle
                };
            }
            Difference::AccelerationFactor => {
                config.cost.acceleration_weight = if code { 0.5e-5 } else { 1e-5 };
            }
            Difference::Covariance => {
                config.optimizer.covariance = if code {
                    CovarianceForm::Diagonal
                } else {
                    CovarianceForm::Full
                };
            }
            Difference::Bounds => {
                config.optimizer.bounds = if code {
                    Bounds {
                        floor: 0.05,
                        relative_floor: Some(0.05),
                        ceiling: Some(10.0),
                    }
                } else {
                    Bounds::default()
                };
            }
            Difference::FirstSample => config.optimizer.mean_as_first_sample = code,
            Difference::Terminal => {
                config.cost.terminal = if code {
                    Terminal::LastStep
                } else {
                    Terminal::MovementEnd
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_preset_is_the_default_configuration() {
        assert_eq!(Preset::Paper.config(), SessionConfig::default());
    }

    #[test]
    fn every_difference_changes_the_configuration_and_only_one_point() {
        let paper = Preset::Paper.config();
        for d in Difference::ALL {
            let mut c = paper.clone();
            d.apply(&mut c, Preset::Matlab2013);
            assert_ne!(c, paper, "{d:?}");
            d.apply(&mut c, Preset::Paper);
            assert_eq!(c, paper, "{d:?} round trip");
        }
        let code = Preset::Matlab2013.config();
        assert_eq!(code.cost.acceleration_weight, 0.5e-5);
        assert_eq!(code.optimizer.covariance, CovarianceForm::Diagonal);
        assert!(code.optimizer.mean_as_first_sample);
        assert_eq!(code.updates, 100);
        assert_eq!(code.optimizer.samples, 20);
    }
}
