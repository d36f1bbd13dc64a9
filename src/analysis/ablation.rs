//! The factorial ablation of the seven differences between the paper's text
//! and the authors' 2013 code ([the switches](crate::guide::presets#the-switches)): the design, the statistics each
//! variant is judged by, a score against the published numbers, and the
//! main effects and two-way interactions of the switches.
//!
//! A variant is the paper preset with a subset of the switches set to the
//! 2013 code's choice: bit `i` of its index is [`Difference::ALL`]`[i]`. All
//! `2^7 = 128` variants form a full factorial design, in which every switch
//! is on in exactly half the variants and every pair of switches takes each
//! of its four combinations equally often.
//!
//! Effects use the usual ±1 coding: the main effect of switch `a` on a
//! statistic `y` is `mean(y | a on) - mean(y | a off)`; the interaction of
//! `a` and `b` is `mean(y | a and b equal) - mean(y | a and b differ)`,
//! half the difference between `a`'s effect with `b` on and with `b` off.

use serde::Serialize;

use crate::error::ParameterError;
use crate::study::published;
use crate::study::{CurveStats, Difference, Preset, SessionConfig};

/// The number of switches, seven (the presets' switches).
pub const SWITCHES: usize = Difference::ALL.len();
/// The number of variants, `2^7`.
pub const VARIANTS: usize = 1 << SWITCHES;

/// The switches of variant `index` (bit `i`: [`Difference::ALL`]`[i]` as the 2013 code has it).
pub fn switches(index: usize) -> [bool; SWITCHES] {
    std::array::from_fn(|i| index >> i & 1 == 1)
}

/// The full factorial design: every variant's switches, variant 0 (the
/// paper) first, variant 127 (the 2013 code) last.
pub fn design() -> Vec<[bool; SWITCHES]> {
    (0..VARIANTS).map(switches).collect()
}

/// A variant's short name: one letter per switch set to the 2013 code (`b`
/// basis, `c` comfort, `a` acceleration factor, `v` covariance, `n`
/// bounds, `f` first sample, `t` terminal time), `paper` for none.
pub fn variant_name(index: usize) -> String {
    const LETTERS: [char; SWITCHES] = ['b', 'c', 'a', 'v', 'n', 'f', 't'];
    let s: String = switches(index)
        .iter()
        .zip(LETTERS)
        .filter(|(on, _)| **on)
        .map(|(_, l)| l)
        .collect();
    if s.is_empty() { "paper".into() } else { s }
}

/// The session configuration of variant `index`, from `base` (the paper
/// preset with the study's numeric options) with its switches applied.
pub fn variant_config(index: usize, base: &SessionConfig) -> SessionConfig {
    let mut c = base.clone();
    for (d, on) in Difference::ALL.iter().zip(switches(index)) {
        d.apply(&mut c, if on { Preset::Matlab2013 } else { Preset::Paper });
    }
    c
}

/// The statistics every variant is judged by, from the three paper arms'
/// mean curves.
pub const STATISTICS: [&str; 11] = [
    "human j1 value",
    "human j1 update",
    "human j2 value",
    "human j2 update",
    "human j3 value",
    "human j3 update",
    "equidistant largest peak",
    "inverted j6 value",
    "inverted j6 update",
    "inverted largest other",
    "human total peak update",
];

/// [`STATISTICS`] of one variant; `None` when an arm is missing.
pub(crate) fn statistics(arms: &dyn Fn(&str) -> Option<CurveStats>) -> Option<[f64; 11]> {
    let (h, e, i) = (arms("human")?, arms("equidistant")?, arms("inverted_human")?);
    let peak = |s: &CurveStats, j: usize| s.peaks.get(j - 1).copied();
    let (h1, h2, h3) = (peak(&h, 1)?, peak(&h, 2)?, peak(&h, 3)?);
    let i6 = peak(&i, 6)?;
    let largest = |p: &[crate::study::Peak]| p.iter().map(|p| p.value).fold(0.0, f64::max);
    Some([
        h1.value,
        h1.update as f64,
        h2.value,
        h2.update as f64,
        h3.value,
        h3.update as f64,
        largest(&e.peaks),
        i6.value,
        i6.update as f64,
        largest(&i.peaks[..i.peaks.len() - 1]),
        h.total_peak.0 as f64,
    ])
}

/// The score of a variant's [`statistics`] against the published numbers:
/// the mean of eleven normalised errors, 0 for a variant that gives every
/// published number, larger the further it is. The errors, in the order of
/// [`STATISTICS`]:
///
/// * human joints 1, 2, 3: `|value - published| / published` and
///   `|update - published| / published` (0.56 @ 7, 0.42 @ 18, 0.26 @ 27);
/// * equidistant: `max(0, largest peak - 0.3) / 0.3` ("no peak above 0.3");
/// * inverted: `max(0, 0.42 - j6 value) / 0.42`, `|j6 update - 50| / 50`
///   ("above 0.42 around update 50"), `max(0, largest other - 0.3) / 0.3`;
/// * human total: the distance of its peak update to the interval 20-25,
///   over 22.5.
pub(crate) fn score(s: &[f64; 11]) -> f64 {
    let rel = |x: f64, p: f64| (x - p).abs() / p;
    let above = |x: f64, limit: f64| (x - limit).max(0.0) / limit;
    let human = published::e1("human").map_or(&[][..], |p| p.peaks);
    let (p1, p2, p3) = match human {
        [a, b, c, ..] => (*a, *b, *c),
        _ => return f64::NAN,
    };
    let (lo, hi) = published::E1_TOTAL_PEAK_UPDATES;
    let total = if s[10] < lo as f64 {
        lo as f64 - s[10]
    } else {
        (s[10] - hi as f64).max(0.0)
    };
    let errors = [
        rel(s[0], p1.value),
        rel(s[1], p1.update as f64),
        rel(s[2], p2.value),
        rel(s[3], p2.update as f64),
        rel(s[4], p3.value),
        rel(s[5], p3.update as f64),
        above(s[6], published::LOW_PEAK),
        (published::INVERTED_J6_ABOVE - s[7]).max(0.0) / published::INVERTED_J6_ABOVE,
        rel(s[8], 50.0),
        above(s[9], published::LOW_PEAK),
        total / (0.5 * (lo + hi) as f64),
    ];
    errors.iter().sum::<f64>() / errors.len() as f64
}

/// Main effects of every switch on `values` (one per variant of `design`).
pub(crate) fn main_effects(
    design: &[[bool; SWITCHES]],
    values: &[f64],
) -> Result<[f64; SWITCHES], ParameterError> {
    check(design, values)?;
    Ok(std::array::from_fn(|a| contrast(design, values, |s| s[a])))
}

/// A pair of switches `(a, b)`, `a < b`, and its interaction.
pub(crate) type Interaction = ((usize, usize), f64);

/// The two-way interaction of every pair of switches `(a, b)`, `a < b`, on
/// `values`.
pub(crate) fn interactions(
    design: &[[bool; SWITCHES]],
    values: &[f64],
) -> Result<Vec<Interaction>, ParameterError> {
    check(design, values)?;
    let mut out = Vec::new();
    for a in 0..SWITCHES {
        for b in a + 1..SWITCHES {
            out.push(((a, b), contrast(design, values, |s| s[a] == s[b])));
        }
    }
    Ok(out)
}

/// `mean(values | high) - mean(values | !high)`.
fn contrast(design: &[[bool; SWITCHES]], values: &[f64], high: impl Fn(&[bool; SWITCHES]) -> bool) -> f64 {
    let (mut sum, mut n) = ([0.0; 2], [0usize; 2]);
    for (s, v) in design.iter().zip(values) {
        let k = usize::from(high(s));
        sum[k] += v;
        n[k] += 1;
    }
    sum[1] / n[1] as f64 - sum[0] / n[0] as f64
}

fn check(design: &[[bool; SWITCHES]], values: &[f64]) -> Result<(), ParameterError> {
    if design.is_empty() || design.len() != values.len() {
        return Err(ParameterError::new(
            "values",
            format!("{} values for {} variants", values.len(), design.len()),
            "need one value per variant",
        ));
    }
    Ok(())
}

/// One variant's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct VariantResult {
    /// Its index (its switches, bit by bit).
    pub index: usize,
    /// Its short name ([`variant_name`]).
    pub name: String,
    /// Its [`STATISTICS`].
    pub statistics: [f64; 11],
    /// Its score: the mean of its eleven normalised errors against the
    /// published numbers (0: all of them).
    pub score: f64,
    /// The human arm's joint 2: its 90% bootstrap intervals of the peak's
    /// value and update.
    pub human_j2_interval: ([f64; 2], [usize; 2]),
}

/// How close a variant's human joint-2 peak must come to the published
/// 0.42 @ 18 to count as reproducing it: 0.05 in value (the published
/// numbers are read off a figure; 0.05 is about the half-width of the 2013
/// preset's own 90% bootstrap interval of that peak) and 4 updates.
pub(crate) const J2_TOLERANCE: (f64, usize) = (0.05, 4);

impl VariantResult {
    /// Whether the variant reproduces the published human joint-2 peak
    /// (0.42 @ 18) within 0.05 in value and 4 updates.
    pub fn reproduces_human_j2(&self) -> bool {
        let (dv, du) = J2_TOLERANCE;
        (self.statistics[2] - 0.42).abs() <= dv && (self.statistics[3] - 18.0).abs() <= du as f64
    }

    /// Whether 0.42 and update 18 both lie inside the variant's 90%
    /// bootstrap intervals of the human joint-2 peak (a weaker test: a
    /// noisy variant's wide intervals pass it with a point estimate far off).
    pub(crate) fn human_j2_interval_contains_published(&self) -> bool {
        let ([v0, v1], [u0, u1]) = self.human_j2_interval;
        (v0..=v1).contains(&0.42) && (u0..=u1).contains(&18)
    }
}

/// The ablation's analysis: every variant, the main effects and the
/// strongest interactions.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct AblationAnalysis {
    /// Every variant, by index.
    pub variants: Vec<VariantResult>,
    /// `main_effects[k][a]`: switch `a`'s effect on [`STATISTICS`]`[k]`,
    /// and (k = 11) on the score.
    pub main_effects: Vec<[f64; SWITCHES]>,
    /// The two-way interactions on the score, strongest (by magnitude) first.
    pub score_interactions: Vec<Interaction>,
    /// The two-way interactions on the human j2 value, strongest first.
    pub j2_interactions: Vec<Interaction>,
}

/// Analyses the variants' results (all 128, by index).
pub(crate) fn analyse(variants: Vec<VariantResult>) -> Result<AblationAnalysis, ParameterError> {
    let design: Vec<[bool; SWITCHES]> = variants.iter().map(|v| switches(v.index)).collect();
    let column = |k: usize| -> Vec<f64> {
        variants
            .iter()
            .map(|v| if k < 11 { v.statistics[k] } else { v.score })
            .collect()
    };
    let main_effects = (0..=11)
        .map(|k| main_effects(&design, &column(k)))
        .collect::<Result<Vec<_>, _>>()?;
    let strongest = |mut v: Vec<Interaction>| {
        v.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        v
    };
    Ok(AblationAnalysis {
        score_interactions: strongest(interactions(&design, &column(11))?),
        j2_interactions: strongest(interactions(&design, &column(2))?),
        main_effects,
        variants,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_design_is_full_factorial_and_balanced() {
        let d = design();
        assert_eq!(d.len(), 128);
        let distinct: std::collections::BTreeSet<[bool; 7]> = d.iter().copied().collect();
        assert_eq!(distinct.len(), 128);
        for a in 0..SWITCHES {
            assert_eq!(d.iter().filter(|s| s[a]).count(), 64, "switch {a}");
            for b in a + 1..SWITCHES {
                for (x, y) in [(false, false), (false, true), (true, false), (true, true)] {
                    assert_eq!(d.iter().filter(|s| s[a] == x && s[b] == y).count(), 32);
                }
            }
        }
        assert_eq!(variant_name(0), "paper");
        assert_eq!(variant_name(127), "bcavnft");
        let base = Preset::Paper.config();
        assert_eq!(variant_config(0, &base), Preset::Paper.config());
        assert_eq!(variant_config(127, &base), Preset::Matlab2013.config());
    }

    #[test]
    fn effects_of_a_synthetic_table_with_known_effects() {
        // y = 10 + 3 x_0 - 2 x_4 + 1.5 x_1 x_2 (x = ±1): main effects 6 and
        // -4 (twice the coefficient), interaction (1, 2) 3, nothing else.
        let d = design();
        let x = |s: &[bool; 7], i: usize| if s[i] { 1.0 } else { -1.0 };
        let y: Vec<f64> = d
            .iter()
            .map(|s| 10.0 + 3.0 * x(s, 0) - 2.0 * x(s, 4) + 1.5 * x(s, 1) * x(s, 2))
            .collect();
        let m = main_effects(&d, &y).unwrap();
        let want = [6.0, 0.0, 0.0, 0.0, -4.0, 0.0, 0.0];
        for (a, (got, w)) in m.iter().zip(want).enumerate() {
            assert!((got - w).abs() < 1e-12, "switch {a}: {got}");
        }
        for ((a, b), v) in interactions(&d, &y).unwrap() {
            let w = if (a, b) == (1, 2) { 3.0 } else { 0.0 };
            assert!((v - w).abs() < 1e-12, "({a}, {b}): {v}");
        }
        assert!(main_effects(&d, &y[..10]).is_err());
    }

    #[test]
    fn the_score_is_zero_for_the_published_numbers() {
        let paper = [0.56, 7.0, 0.42, 18.0, 0.26, 27.0, 0.25, 0.5, 50.0, 0.2, 22.0];
        assert_eq!(score(&paper), 0.0);
        let mut off = paper;
        off[2] = 0.21; // j2 at half its published value: error 0.5, mean 0.5 / 11
        assert!((score(&off) - 0.5 / 11.0).abs() < 1e-12);
    }
}
