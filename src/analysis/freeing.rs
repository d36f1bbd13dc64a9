//! When each joint is freed: a measure of the freeing order that a small
//! bump above the uniform share cannot fool, reported beside the paper's
//! peak order (never replacing it).
//!
//! The paper orders joints by the update at which each joint's relative
//! exploration `lambda_m / Σ lambda` (of the mean curves over sessions)
//! peaks. A proximal joint's peak can be a bump at update 7 that barely
//! rises above the uniform share `1/n`, and then it still ranks first.
//! Here a joint is *freed* at the first update from which its relative
//! exploration stays above `margin / n` for `hold` updates in a row; a
//! joint that never does is *never freed*. Its *excess centroid* is the
//! update-weighted mean of its exploration above `1/n`: where in the run
//! its share above uniform lies. The [`FreeingIndex`] is Spearman's rank
//! correlation of joint number and freeing update over the freed joints
//! (+1: strictly shoulder first), and [`bootstrap_freeing`] gives 90 %
//! intervals over sessions for all of them; [`ArmFreeing`] holds both
//! measures of one arm's study.

use serde::Serialize;

use crate::analysis::compare::spearman;
use crate::error::{Error, ParameterError};
use crate::study::{
    ArmStudy, BOOTSTRAP_RESAMPLES, Peak, SessionResult, bootstrap_curves, bootstrap_seed,
    percentile_interval, relative_exploration, same_shape,
};

/// When a joint counts as freed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct FreeingRule {
    /// The threshold as a multiple of the uniform share `1/n` (above 1).
    pub margin: f64,
    /// How many updates in a row the share must stay above the threshold.
    pub hold: usize,
}

impl Default for FreeingRule {
    /// 1.5 x the uniform share, for 5 updates in a row.
    fn default() -> Self {
        Self { margin: 1.5, hold: 5 }
    }
}

impl FreeingRule {
    /// A rule with this margin and hold.
    pub fn new(margin: f64, hold: usize) -> Result<Self, ParameterError> {
        let rule = Self { margin, hold };
        rule.validate()?;
        Ok(rule)
    }

    /// Checks the margin (finite, > 1) and the hold (at least 1).
    pub fn validate(&self) -> Result<(), ParameterError> {
        if !(self.margin.is_finite() && self.margin > 1.0) {
            return Err(ParameterError::new(
                "margin",
                self.margin,
                "must be a finite multiple of the uniform share above 1",
            ));
        }
        if self.hold == 0 {
            return Err(ParameterError::new("hold", 0, "needs at least one update"));
        }
        Ok(())
    }
}

/// How one joint is freed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct JointFreeing {
    /// Joint number, from 1 (the shoulder).
    pub joint: usize,
    /// The update (from 1) at which it is freed; `None`: never freed.
    pub freed_at: Option<usize>,
    /// The update-weighted mean of its relative exploration above `1/n`;
    /// `None` when it never rises above `1/n`.
    pub excess_centroid: Option<f64>,
}

/// The freeing order of a set of mean curves: Spearman's rank correlation
/// of joint number and freeing update over the freed joints.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct FreeingIndex {
    /// The rank correlation (+1: freed strictly shoulder first; NaN with
    /// fewer than two freed joints, or all freed at the same update).
    pub rank_correlation: f64,
    /// How many joints are freed.
    pub freed: usize,
}

/// Per joint, when the mean curves `mean_lambda[u][m]` free it under `rule`
/// (as many joints as the first update has; an update lacking a joint does
/// not free it).
pub fn freeing<R: AsRef<[f64]>>(mean_lambda: &[R], rule: FreeingRule) -> Vec<JointFreeing> {
    let dofs = mean_lambda.first().map_or(0, |l| l.as_ref().len());
    if dofs == 0 {
        return Vec::new();
    }
    let uniform = 1.0 / dofs as f64;
    let threshold = rule.margin * uniform;
    let relative: Vec<Vec<f64>> = mean_lambda
        .iter()
        .map(|l| relative_exploration(l.as_ref()))
        .collect();
    (0..dofs)
        .map(|m| {
            // A row shorter than the first lacks the joint: NaN, never above the threshold.
            let share: Vec<f64> = relative
                .iter()
                .map(|r| r.get(m).copied().unwrap_or(f64::NAN))
                .collect();
            let hold = rule.hold.max(1);
            let freed_at = (0..share.len().saturating_sub(hold - 1))
                .find(|&u| share[u..u + hold].iter().all(|&r| r > threshold))
                .map(|u| u + 1);
            let (mut weighted, mut mass) = (0.0, 0.0);
            for (u, &r) in share.iter().enumerate() {
                let excess = r - uniform;
                if excess > 0.0 {
                    weighted += (u + 1) as f64 * excess;
                    mass += excess;
                }
            }
            JointFreeing {
                joint: m + 1,
                freed_at,
                excess_centroid: (mass > 0.0).then(|| weighted / mass),
            }
        })
        .collect()
}

/// The [`FreeingIndex`] of per-joint freeings.
pub fn freeing_index(joints: &[JointFreeing]) -> FreeingIndex {
    let freed: Vec<(f64, f64)> = joints
        .iter()
        .filter_map(|j| j.freed_at.map(|u| (j.joint as f64, u as f64)))
        .collect();
    let rank_correlation = if freed.len() < 2 {
        f64::NAN
    } else {
        let (x, y): (Vec<f64>, Vec<f64>) = freed.iter().copied().unzip();
        spearman(&x, &y)
    };
    FreeingIndex {
        rank_correlation,
        freed: freed.len(),
    }
}

/// 90 % bootstrap intervals of one joint's freeing over sessions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct FreeingInterval {
    /// Joint number, from 1.
    pub joint: usize,
    /// The fraction of resamples in which the joint is freed.
    pub freed_fraction: f64,
    /// 5th and 95th percentile of the freeing update over the resamples
    /// that free it (`None` when none does).
    pub freed_at: Option<[usize; 2]>,
    /// 5th and 95th percentile of the excess centroid (`None` when no
    /// resample has one).
    pub excess_centroid: Option<[f64; 2]>,
}

/// The bootstrap of a study's freeing: per joint a [`FreeingInterval`], and
/// the 5th and 95th percentile of the [`FreeingIndex`]'s rank correlation
/// (over the resamples where it is defined; `None` if none is).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct FreeingBootstrap {
    /// Per joint.
    pub joints: Vec<FreeingInterval>,
    /// The index's interval, over the resamples where it is defined.
    pub index: Option<[f64; 2]>,
    /// The fraction of resamples where the index is defined (at least two
    /// joints freed, not all at one update).
    pub index_defined: f64,
}

/// Resamples `sessions` with replacement `resamples` times (a generator
/// seeded by `seed`), averages each resample's `lambda` curves and applies
/// [`freeing`] and [`freeing_index`] to it. Refuses no sessions, no
/// resamples, sessions with no update or of different lengths.
pub fn bootstrap_freeing(
    sessions: &[SessionResult],
    rule: FreeingRule,
    resamples: usize,
    seed: u64,
) -> Result<FreeingBootstrap, ParameterError> {
    rule.validate()?;
    let first = sessions
        .first()
        .ok_or_else(|| ParameterError::new("sessions", "none", "needs at least one session"))?;
    let (updates, dofs) = (first.lambdas.len(), first.lambdas.first().map_or(0, Vec::len));
    if updates == 0 || dofs == 0 {
        return Err(ParameterError::new(
            "updates",
            "none",
            "needs at least one update of one joint",
        ));
    }
    same_shape(sessions, updates, dofs)?;
    // Per resample, each joint's freeing and the index.
    let resampled = bootstrap_curves(sessions, resamples, seed, |curves| {
        let joints = freeing(curves, rule);
        let index = freeing_index(&joints).rank_correlation;
        (joints, index)
    })?;
    let mut per_joint: Vec<(usize, Vec<f64>, Vec<f64>)> = vec![(0, Vec::new(), Vec::new()); dofs];
    let mut indices = Vec::with_capacity(resamples);
    for (joints, index) in &resampled {
        for j in joints {
            let entry = &mut per_joint[j.joint - 1];
            if let Some(u) = j.freed_at {
                entry.0 += 1;
                entry.1.push(u as f64);
            }
            if let Some(c) = j.excess_centroid {
                entry.2.push(c);
            }
        }
        if index.is_finite() {
            indices.push(*index);
        }
    }
    let joints = per_joint
        .iter_mut()
        .enumerate()
        .map(|(m, (freed, at, centroid))| FreeingInterval {
            joint: m + 1,
            freed_fraction: *freed as f64 / resamples as f64,
            freed_at: percentile_interval(at).map(|[a, b]| [a as usize, b as usize]),
            excess_centroid: percentile_interval(centroid),
        })
        .collect();
    let index_defined = indices.len() as f64 / resamples as f64;
    Ok(FreeingBootstrap {
        joints,
        index: percentile_interval(&mut indices),
        index_defined,
    })
}

/// How one arm's study frees its joints, by both measures.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct ArmFreeing {
    /// The paper's order of the relative peaks (joints peaking at update 1
    /// left out).
    pub peak_order: Vec<usize>,
    /// The shoulder's relative exploration at its peak.
    pub shoulder_peak: f64,
    /// The joint (from 1) with the highest relative peak, and that peak.
    pub largest_peak: (usize, f64),
    /// Per joint, its freeing under the rule.
    pub joints: Vec<JointFreeing>,
    /// The freeing index of the mean curves.
    pub index: FreeingIndex,
    /// Its bootstrap over sessions.
    pub bootstrap: FreeingBootstrap,
}

impl ArmFreeing {
    /// Both measures of `study` (the bootstrap with the study's
    /// bootstrap stream for the arm and 200 resamples).
    pub fn of(study: &ArmStudy, rule: FreeingRule, seed: u64) -> Result<Self, Error> {
        let s = &study.summary;
        let joints = freeing(&s.mean_lambda, rule);
        let bootstrap = bootstrap_freeing(
            &study.sessions,
            rule,
            BOOTSTRAP_RESAMPLES,
            bootstrap_seed(seed, &study.name),
        )?;
        Ok(Self {
            peak_order: s.order.clone(),
            shoulder_peak: s.peaks.first().map_or(f64::NAN, |p| p.value),
            largest_peak: Peak::largest(&s.peaks),
            index: freeing_index(&joints),
            joints,
            bootstrap,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean curves of `n` joints over `updates` updates whose relative
    /// exploration is `share(m, u)` (u from 1), scaled by a total that
    /// varies, as real curves' does.
    fn curves(n: usize, updates: usize, share: impl Fn(usize, usize) -> f64) -> Vec<Vec<f64>> {
        (1..=updates)
            .map(|u| {
                let raw: Vec<f64> = (0..n).map(|m| share(m, u)).collect();
                let sum: f64 = raw.iter().sum();
                let total = 1.0 + (u as f64 / 10.0).sin().abs();
                raw.iter().map(|r| total * r / sum).collect()
            })
            .collect()
    }

    /// Joint m rises to a plateau well above uniform at updates
    /// 10 (m + 1) to 10 (m + 1) + 7, one joint after the other.
    fn staggered(m: usize, u: usize) -> f64 {
        if u >= 10 * (m + 1) && u < 10 * (m + 1) + 8 {
            3.0
        } else {
            1.0
        }
    }

    #[test]
    fn known_freeing_updates_are_found_in_order() {
        let mean = curves(3, 60, staggered);
        let f = freeing(&mean, FreeingRule::default());
        let at: Vec<Option<usize>> = f.iter().map(|j| j.freed_at).collect();
        assert_eq!(at, vec![Some(10), Some(20), Some(30)]);
        let index = freeing_index(&f);
        assert_eq!(index.freed, 3);
        assert!((index.rank_correlation - 1.0).abs() < 1e-12);
        // The excess centroid sits in the middle of each joint's plateau.
        for (m, j) in f.iter().enumerate() {
            let c = j.excess_centroid.unwrap();
            let middle = 10.0 * (m + 1) as f64 + 3.5;
            assert!((c - middle).abs() < 0.6, "joint {}: centroid {c}", m + 1);
        }
    }

    #[test]
    fn a_bump_of_five_hundredths_above_the_uniform_share_is_not_freeing() {
        // Six joints. The shoulder's share has a bump to 1/6 + 0.05 at
        // updates 5-9 (what fools the peak order); the wrist is freed for
        // real at update 30. The peak order puts the shoulder first.
        let n = 6;
        let mean = curves(n, 80, |m, u| match (m, u) {
            (0, 5..=9) => 1.0 + 0.05 * 6.0 * 1.2,
            (5, 30..=50) => 4.0,
            _ => 1.0,
        });
        let relative0: Vec<f64> = mean.iter().map(|l| l[0] / l.iter().sum::<f64>()).collect();
        let bump = relative0.iter().copied().fold(0.0, f64::max);
        assert!(bump > 1.0 / 6.0 + 0.04 && bump < 1.0 / 6.0 + 0.06, "bump {bump}");
        let f = freeing(&mean, FreeingRule::default());
        assert_eq!(f[0].freed_at, None, "the bump does not free the shoulder");
        assert_eq!(f[5].freed_at, Some(30));
        assert!(f[1..5].iter().all(|j| j.freed_at.is_none()));
        // One freed joint: no order to speak of.
        assert!(freeing_index(&f).rank_correlation.is_nan());
        // The bump still has an excess centroid, early in the run.
        assert!(f[0].excess_centroid.unwrap() < 10.0);
    }

    #[test]
    fn a_short_excursion_above_the_threshold_is_not_freeing() {
        // Above 1.5/n for 4 updates only, with hold 5: not freed; hold 4: freed.
        let mean = curves(
            3,
            40,
            |m, u| if m == 0 && (12..16).contains(&u) { 4.0 } else { 1.0 },
        );
        assert_eq!(freeing(&mean, FreeingRule::default())[0].freed_at, None);
        assert_eq!(
            freeing(&mean, FreeingRule::new(1.5, 4).unwrap())[0].freed_at,
            Some(12)
        );
        // A joint that never rises above 1/n has no excess centroid.
        let flat = curves(3, 40, |m, _| if m == 2 { 0.5 } else { 1.0 });
        assert_eq!(freeing(&flat, FreeingRule::default())[2].excess_centroid, None);
    }

    #[test]
    fn a_reversed_order_gives_minus_one() {
        let mean = curves(3, 60, |m, u| staggered(2 - m, u));
        let index = freeing_index(&freeing(&mean, FreeingRule::default()));
        assert!((index.rank_correlation + 1.0).abs() < 1e-12);
    }

    #[test]
    fn rules_outside_their_range_are_refused() {
        assert!(FreeingRule::new(1.0, 5).is_err());
        assert!(FreeingRule::new(f64::NAN, 5).is_err());
        assert!(FreeingRule::new(1.5, 0).is_err());
        assert!(FreeingRule::new(2.0, 3).is_ok());
    }

    fn session(lambdas: Vec<Vec<f64>>) -> SessionResult {
        SessionResult {
            target_index: 0,
            session: 0,
            target: [0.0, 1.0],
            seed: 0,
            lambdas,
            final_error: 0.0,
            final_cost: crate::learn::Cost::default(),
            non_finite: 0,
        }
    }

    #[test]
    fn the_bootstrap_brackets_the_freeing_of_identical_sessions_exactly() {
        let sessions: Vec<SessionResult> = (0..8).map(|_| session(curves(3, 60, staggered))).collect();
        let b = bootstrap_freeing(&sessions, FreeingRule::default(), 50, 1).unwrap();
        for (m, j) in b.joints.iter().enumerate() {
            assert_eq!(j.freed_fraction, 1.0);
            let u = 10 * (m + 1);
            assert_eq!(j.freed_at, Some([u, u]));
        }
        let index = b.index.unwrap();
        assert!((index[0] - 1.0).abs() < 1e-12 && (index[1] - 1.0).abs() < 1e-12);
        assert_eq!(b.index_defined, 1.0);
        // Refusals.
        assert!(bootstrap_freeing(&[], FreeingRule::default(), 50, 1).is_err());
        assert!(bootstrap_freeing(&sessions, FreeingRule::default(), 0, 1).is_err());
        let mut uneven = sessions.clone();
        uneven[3].lambdas.pop();
        assert!(bootstrap_freeing(&uneven, FreeingRule::default(), 10, 1).is_err());
    }

    #[test]
    fn the_bootstrap_spreads_when_sessions_disagree() {
        // Half the sessions free joint 1 at update 10, half at 30. A
        // resample's mean share passes 1.5/2 on the early plateau when more
        // than about half its sessions are early ones, on the late one when
        // fewer are: the interval spans 10 to 30, and a few balanced
        // resamples free it at neither.
        let plateau = |from: usize| {
            move |m: usize, u: usize| {
                if m == 0 && (from..from + 20).contains(&u) {
                    100.0
                } else {
                    1.0
                }
            }
        };
        let (early, late) = (curves(2, 60, plateau(10)), curves(2, 60, plateau(30)));
        let sessions: Vec<SessionResult> = (0..20)
            .map(|k| session(if k % 2 == 0 { early.clone() } else { late.clone() }))
            .collect();
        let a = bootstrap_freeing(&sessions, FreeingRule::default(), 200, 7).unwrap();
        let b = bootstrap_freeing(&sessions, FreeingRule::default(), 200, 7).unwrap();
        assert_eq!(a, b, "a seed fixes the bootstrap");
        assert_eq!(a.joints[0].freed_at, Some([10, 30]));
        let fraction = a.joints[0].freed_fraction;
        assert!(
            fraction > 0.6 && fraction < 1.0,
            "freed in {fraction} of the resamples"
        );
    }
}

/// The freeing measure of one arm, as its table rows show it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct FreeingColumns {
    /// Per joint, the update at which it is freed (`None`: never).
    pub freed_at: Vec<Option<usize>>,
    /// The freeing index (NaN: undefined).
    pub index: f64,
    /// How many joints are freed.
    pub freed: usize,
    /// The index's 90 % bootstrap interval.
    pub interval: Option<[f64; 2]>,
}

impl FreeingColumns {
    /// Robustly shoulder first: the index is defined and its 90 % interval
    /// lies above 0.
    pub fn shoulder_first(&self) -> bool {
        self.index.is_finite() && self.interval.is_some_and(|[lo, _]| lo > 0.0)
    }

    /// The columns of per-joint freeings and the index's interval.
    pub fn of(joints: &[JointFreeing], interval: Option<[f64; 2]>) -> Self {
        let index = freeing_index(joints);
        Self {
            freed_at: joints.iter().map(|j| j.freed_at).collect(),
            index: index.rank_correlation,
            freed: index.freed,
            interval,
        }
    }
}

impl ArmFreeing {
    /// Its per-joint freeings, index and the index's bootstrap interval,
    /// as table rows show them.
    pub fn columns(&self) -> FreeingColumns {
        FreeingColumns {
            freed_at: self.joints.iter().map(|j| j.freed_at).collect(),
            index: self.index.rank_correlation,
            freed: self.index.freed,
            interval: self.bootstrap.index,
        }
    }
}
