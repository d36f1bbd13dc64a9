//! The data of the paper's variance figure: one joint's exploration over a
//! study's sessions, mean and standard deviation per update, with and
//! without aligning the sessions' curves by dynamic time warping.

use crate::analysis::dtw::aligned_mean_std;
use crate::study::ArmStudy;
use crate::study::argmax;

/// Mean and standard deviation of one joint's `lambda` per update.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Variance {
    /// The joint, from 0 (the shoulder).
    pub joint: usize,
    /// How many sessions.
    pub sessions: usize,
    /// After DTW alignment onto the plain mean: (mean, standard deviation).
    pub aligned: (Vec<f64>, Vec<f64>),
    /// Without alignment: (mean, standard deviation).
    pub plain: (Vec<f64>, Vec<f64>),
    /// Update (from 0) and value of the aligned mean's peak.
    pub mean_peak: (usize, f64),
    /// Update (from 0) and value of the aligned standard deviation's peak.
    pub std_peak: (usize, f64),
}

/// [`Variance`] of joint `joint` (from 0) of a study; `band` is the
/// Sakoe-Chiba band of the alignment (None: unconstrained). `None` when the
/// arm has no such joint.
pub fn joint_variance(study: &ArmStudy, joint: usize, band: Option<usize>) -> Option<Variance> {
    if joint >= study.dofs {
        return None;
    }
    let curves: Vec<Vec<f64>> = study
        .sessions
        .iter()
        .map(|s| s.lambdas.iter().map(|l| l[joint]).collect())
        .collect();
    let plain_mean: Vec<f64> = study.summary.mean_lambda.iter().map(|l| l[joint]).collect();
    let plain_std: Vec<f64> = study.summary.std_lambda.iter().map(|l| l[joint]).collect();
    let (mean, std) = aligned_mean_std(&curves, &plain_mean, band);
    Some(Variance {
        joint,
        sessions: curves.len(),
        mean_peak: argmax(&mean),
        std_peak: argmax(&std),
        aligned: (mean, std),
        plain: (plain_mean, plain_std),
    })
}
