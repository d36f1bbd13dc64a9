//! Sensitivity as the explanation: does a joint that moves the hand more
//! (E2's sensitivity at the start posture) get freed earlier (E1's
//! freeing update)? The paper's mechanism, tested directly.
//!
//! Per arm, [`sensitivity_freeing_correlation`] is Spearman's rank
//! correlation between the joints' sensitivities and how early each is
//! freed: the negated freeing update, a never-freed joint counting as freed
//! after the last update (so never-freed joints tie last). +1: the more
//! sensitive a joint, the earlier it is freed, as the paper argues; 0: no
//! relation. [`pooled_correlation`] averages the per-arm values over arms,
//! with a 90 % bootstrap interval over the arms.

use serde::Serialize;

use crate::analysis::compare::spearman;
use crate::analysis::freeing::JointFreeing;
use crate::error::ParameterError;
use crate::study::{percentile_interval, rng_from_seed};

/// Spearman's rank correlation between `sensitivity[m]` and how early
/// joint `m + 1` is freed in `joints` (see the module documentation); a
/// run of `updates` updates. NaN when the lengths differ, with fewer than
/// two joints, or when either side has no spread (all joints never freed,
/// or all at one update).
pub fn sensitivity_freeing_correlation(sensitivity: &[f64], joints: &[JointFreeing], updates: usize) -> f64 {
    if sensitivity.len() != joints.len() || joints.len() < 2 {
        return f64::NAN;
    }
    let earliness: Vec<f64> = joints
        .iter()
        .map(|j| -(j.freed_at.unwrap_or(updates + 1) as f64))
        .collect();
    let spread = |v: &[f64]| v.iter().any(|x| *x != v[0]);
    if !spread(&earliness) || !spread(sensitivity) {
        return f64::NAN;
    }
    spearman(sensitivity, &earliness)
}

/// The per-arm correlations pooled: their mean and its interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct PooledCorrelation {
    /// The mean of the per-arm correlations that are defined.
    pub mean: f64,
    /// 5th and 95th percentile of that mean over resamples of the arms
    /// (with replacement); `None` with fewer than two arms.
    pub interval: Option<[f64; 2]>,
    /// How many arms have a defined correlation.
    pub arms: usize,
    /// How many of them are positive.
    pub positive: usize,
}

/// Pools per-arm correlations (NaN ones are left out): their mean, and
/// the 90 % interval of the mean over `resamples` bootstrap resamples of
/// the arms drawn with the generator of `seed`. Refuses no resamples.
pub fn pooled_correlation(
    per_arm: &[f64],
    resamples: usize,
    seed: u64,
) -> Result<PooledCorrelation, ParameterError> {
    use rand::RngExt;
    if resamples == 0 {
        return Err(ParameterError::new("resamples", 0, "needs at least one resample"));
    }
    let defined: Vec<f64> = per_arm.iter().copied().filter(|c| c.is_finite()).collect();
    let n = defined.len();
    let mean = |v: &mut dyn Iterator<Item = f64>| v.sum::<f64>() / n as f64;
    let interval = (n >= 2)
        .then(|| {
            let mut rng = rng_from_seed(seed);
            let mut means: Vec<f64> = (0..resamples)
                .map(|_| mean(&mut (0..n).map(|_| defined[rng.random_range(0..n)])))
                .collect();
            percentile_interval(&mut means)
        })
        .flatten();
    Ok(PooledCorrelation {
        mean: if n == 0 {
            f64::NAN
        } else {
            mean(&mut defined.iter().copied())
        },
        interval,
        arms: n,
        positive: defined.iter().filter(|c| **c > 0.0).count(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn joints(freed: &[Option<usize>]) -> Vec<JointFreeing> {
        freed
            .iter()
            .enumerate()
            .map(|(m, &freed_at)| JointFreeing {
                joint: m + 1,
                freed_at,
                excess_centroid: None,
            })
            .collect()
    }

    #[test]
    fn the_most_sensitive_joint_freed_first_gives_plus_one() {
        let s = [0.9, 0.5, 0.2, 0.1];
        let c = sensitivity_freeing_correlation(&s, &joints(&[Some(3), Some(10), Some(20), Some(40)]), 100);
        assert!((c - 1.0).abs() < 1e-12, "{c}");
        let c = sensitivity_freeing_correlation(&s, &joints(&[Some(40), Some(20), Some(10), Some(3)]), 100);
        assert!((c + 1.0).abs() < 1e-12, "{c}");
        // Never-freed joints tie last: the two least sensitive.
        let c = sensitivity_freeing_correlation(&s, &joints(&[Some(3), Some(10), None, None]), 100);
        assert!(c > 0.9 && c < 1.0, "{c}");
        // No spread, no correlation.
        assert!(sensitivity_freeing_correlation(&s, &joints(&[None; 4]), 100).is_nan());
        assert!(
            sensitivity_freeing_correlation(&[0.1; 4], &joints(&[Some(1), Some(2), None, None]), 100)
                .is_nan()
        );
        assert!(sensitivity_freeing_correlation(&s[..3], &joints(&[Some(1); 4]), 100).is_nan());
    }

    #[test]
    fn pooling_averages_the_defined_arms_with_an_interval() {
        let p = pooled_correlation(&[1.0, 0.5, f64::NAN, 0.0, 0.5], 500, 3).unwrap();
        assert_eq!((p.arms, p.positive), (4, 3));
        assert!((p.mean - 0.5).abs() < 1e-12);
        let [lo, hi] = p.interval.unwrap();
        assert!(lo < 0.5 && hi > 0.5 && lo >= 0.0 && hi <= 1.0, "{lo} {hi}");
        assert_eq!(
            p,
            pooled_correlation(&[1.0, 0.5, f64::NAN, 0.0, 0.5], 500, 3).unwrap()
        );
        let one = pooled_correlation(&[0.3], 10, 1).unwrap();
        assert!(one.interval.is_none() && one.mean == 0.3);
        assert!(pooled_correlation(&[], 10, 1).unwrap().mean.is_nan());
        assert!(pooled_correlation(&[0.3], 0, 1).is_err());
    }
}
