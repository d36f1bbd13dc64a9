//! Replication over seeds: how much of the study's outcome is the seed's.
//!
//! The same study run with several master seeds gives, per preset and arm,
//! every peak's value and update as a mean and a range, the orders of the
//! peaks with how often each occurs, and for every published claim the
//! fraction of seeds in which it holds. The curves of each seed are also
//! compared with the authors' code's ([`crate::study::reference`]) and with
//! each other (the noise floor of a 200-session mean).

use serde::Serialize;

use crate::analysis::claims::Claim;
use crate::analysis::compare::curve_distance;
use crate::error::ParameterError;
use crate::study::CurveStats;
use crate::study::reference::authors_code;

/// One arm's mean curves in one run.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ArmCurves {
    /// The arm's name.
    pub arm: String,
    /// `mean_lambda[u][m]` over the run's sessions.
    pub mean_lambda: Vec<Vec<f64>>,
}

impl ArmCurves {
    /// One arm's mean curves, `mean_lambda[u][m]`.
    pub fn new(arm: impl Into<String>, mean_lambda: Vec<Vec<f64>>) -> Self {
        ArmCurves {
            arm: arm.into(),
            mean_lambda,
        }
    }
}

/// One seed's run: per preset (label), every arm's mean curves, and the E3
/// medians per arm (empty when E3 was not run).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SeedRun {
    /// The master seed.
    pub seed: u64,
    /// `(preset label, arms)`, in the run's order.
    pub presets: Vec<(String, Vec<ArmCurves>)>,
    /// `(arm, median ratio of unchanged rankings)`.
    pub e3: Vec<(String, f64)>,
}

impl SeedRun {
    /// One seed's run: `(preset label, arms)` and the E3 medians per arm
    /// (empty when E3 was not run).
    pub fn new(seed: u64, presets: Vec<(String, Vec<ArmCurves>)>, e3: Vec<(String, f64)>) -> Self {
        SeedRun { seed, presets, e3 }
    }
}

/// Mean and range of a quantity over seeds (or pairs of seeds).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Spread {
    /// The mean.
    pub mean: f64,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
}

impl Spread {
    /// The spread of `values` (NaN for none).
    pub fn of(values: &[f64]) -> Self {
        let n = values.len() as f64;
        Self {
            mean: values.iter().sum::<f64>() / n,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// One preset's arm over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct ArmSpread {
    /// The preset's label.
    pub preset: String,
    /// The arm.
    pub arm: String,
    /// Per joint, its relative peak's value.
    pub peak_values: Vec<Spread>,
    /// Per joint, its relative peak's update.
    pub peak_updates: Vec<Spread>,
    /// The total's peak update.
    pub total_peak_update: Spread,
    /// Every order of the peaks that occurred, with how many seeds gave it,
    /// the most frequent first.
    pub orders: Vec<(Vec<usize>, usize)>,
}

/// How often a claim holds over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct ClaimFraction {
    /// The claim.
    pub claim: Claim,
    /// The preset it was checked on (`None` for E3, which has no preset).
    pub preset: Option<String>,
    /// Seeds in which it holds.
    pub holds: usize,
    /// Seeds in which it could be checked.
    pub seeds: usize,
}

impl ClaimFraction {
    /// `holds / seeds`.
    pub fn fraction(&self) -> f64 {
        self.holds as f64 / self.seeds as f64
    }

    /// In words: `robust` (holds in at least 90% of seeds), `fails` (in at
    /// most 10%), else `seed-dependent`.
    pub fn verdict(&self) -> &'static str {
        let f = self.fraction();
        if f >= 0.9 {
            "robust"
        } else if f <= 0.1 {
            "fails"
        } else {
            "seed-dependent"
        }
    }
}

/// A preset's curves against the authors' code, beside the noise floor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct AuthorsComparison {
    /// The preset's label.
    pub preset: String,
    /// The arm.
    pub arm: String,
    /// Mean |Δ| of the relative curves, pdff (each seed) against the authors' code.
    pub to_authors: Spread,
    /// The correlation of the totals, pdff (each seed) against the authors' code.
    pub total_correlation: Spread,
    /// Mean |Δ| of the relative curves between two pdff seeds (every pair):
    /// the noise floor.
    pub seed_to_seed: Spread,
}

/// The replication of a study over seeds.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
#[non_exhaustive]
pub struct Replication {
    /// The seeds, in order.
    pub seeds: Vec<u64>,
    /// Per preset and arm, the spread of every statistic.
    pub arms: Vec<ArmSpread>,
    /// Per claim (and preset), how often it holds.
    pub claims: Vec<ClaimFraction>,
    /// Per preset and paper arm, the distance to the authors' code.
    pub authors: Vec<AuthorsComparison>,
}

/// The replication of `runs` (one per seed, all of the same presets and
/// arms). Refuses no runs and runs that differ in their presets or arms.
pub fn replicate(runs: &[SeedRun]) -> Result<Replication, ParameterError> {
    let first = runs
        .first()
        .ok_or_else(|| ParameterError::new("seeds", "none", "need at least one seed"))?;
    let shape = |r: &SeedRun| -> Vec<(String, Vec<String>)> {
        r.presets
            .iter()
            .map(|(p, arms)| (p.clone(), arms.iter().map(|a| a.arm.clone()).collect()))
            .collect()
    };
    if runs.iter().any(|r| shape(r) != shape(first)) {
        return Err(ParameterError::new(
            "seeds",
            runs.len(),
            "every seed's run must have the same presets and arms",
        ));
    }
    let stats =
        |r: &SeedRun, preset: usize, arm: usize| CurveStats::of(&r.presets[preset].1[arm].mean_lambda);
    let mut arms = Vec::new();
    let mut authors = Vec::new();
    for (pi, (preset, preset_arms)) in first.presets.iter().enumerate() {
        for (ai, a) in preset_arms.iter().enumerate() {
            let per_seed: Vec<CurveStats> =
                runs.iter().map(|r| stats(r, pi, ai)).collect::<Result<_, _>>()?;
            let dofs = per_seed[0].peaks.len();
            let joint = |f: &dyn Fn(&CurveStats, usize) -> f64| -> Vec<Spread> {
                (0..dofs)
                    .map(|m| Spread::of(&per_seed.iter().map(|s| f(s, m)).collect::<Vec<_>>()))
                    .collect()
            };
            let mut orders: Vec<(Vec<usize>, usize)> = Vec::new();
            for s in &per_seed {
                match orders.iter_mut().find(|(o, _)| *o == s.order) {
                    Some((_, n)) => *n += 1,
                    None => orders.push((s.order.clone(), 1)),
                }
            }
            orders.sort_by_key(|o| std::cmp::Reverse(o.1));
            arms.push(ArmSpread {
                preset: preset.clone(),
                arm: a.arm.clone(),
                peak_values: joint(&|s, m| s.peaks.get(m).map_or(f64::NAN, |p| p.value)),
                peak_updates: joint(&|s, m| s.peaks.get(m).map_or(f64::NAN, |p| p.update as f64)),
                total_peak_update: Spread::of(
                    &per_seed.iter().map(|s| s.total_peak.0 as f64).collect::<Vec<_>>(),
                ),
                orders,
            });
            if let Some(reference) = authors_code(&a.arm) {
                fn curves(r: &SeedRun, pi: usize, ai: usize) -> &[Vec<f64>] {
                    &r.presets[pi].1[ai].mean_lambda
                }
                let to: Vec<_> = runs
                    .iter()
                    .map(|r| curve_distance(curves(r, pi, ai), &reference.mean_lambda))
                    .collect::<Result<_, _>>()?;
                let mut pairs = Vec::new();
                for i in 0..runs.len() {
                    for j in i + 1..runs.len() {
                        pairs.push(
                            curve_distance(curves(&runs[i], pi, ai), curves(&runs[j], pi, ai))?
                                .mean_abs_relative,
                        );
                    }
                }
                authors.push(AuthorsComparison {
                    preset: preset.clone(),
                    arm: a.arm.clone(),
                    to_authors: Spread::of(&to.iter().map(|d| d.mean_abs_relative).collect::<Vec<_>>()),
                    total_correlation: Spread::of(
                        &to.iter().map(|d| d.total_correlation).collect::<Vec<_>>(),
                    ),
                    seed_to_seed: Spread::of(&pairs),
                });
            }
        }
    }
    let mut claims = Vec::new();
    for claim in Claim::ALL {
        let presets: Vec<Option<usize>> = if claim.is_e3() {
            vec![None]
        } else {
            (0..first.presets.len()).map(Some).collect()
        };
        for preset in presets {
            let mut checked = 0;
            let mut holds = 0;
            for r in runs {
                let arm_stats = |arm: &str| {
                    let p = &r.presets[preset?].1;
                    p.iter()
                        .find(|a| a.arm == arm)
                        .and_then(|a| CurveStats::of(&a.mean_lambda).ok())
                };
                let e3 = |arm: &str| r.e3.iter().find(|(n, _)| n == arm).map(|(_, m)| *m);
                if let Some(h) = claim.holds(&arm_stats, &e3) {
                    checked += 1;
                    holds += usize::from(h);
                }
            }
            if checked > 0 {
                claims.push(ClaimFraction {
                    claim,
                    preset: preset.map(|p| first.presets[p].0.clone()),
                    holds,
                    seeds: checked,
                });
            }
        }
    }
    Ok(Replication {
        seeds: runs.iter().map(|r| r.seed).collect(),
        arms,
        claims,
        authors,
    })
}
