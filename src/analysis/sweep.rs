//! The morphology sweep: a one-parameter family of planar arms from the
//! inverted human arm through the equidistant one to the human one, and a
//! proximodistal index that says how proximodistal each arm's freeing is.
//!
//! The family: six links with lengths proportional to `r^i` (i = 0 for the
//! shoulder), normalised to a total length of 1. `r < 1` makes the
//! proximal links longest (the human arm's lengths fall by about
//! `r = 0.58` per link, in the geometric mean), `r = 1` is the equidistant
//! arm, `r > 1` the inverted arms (the inverted human arm: `r = 1.72`).
//!
//! The index of one arm's study: the Spearman rank correlation between
//! joint number and the update of the joint's relative peak, over the joints
//! that are freed at all (whose relative peak is after update 1, as in the
//! paper's order); +1 when the joints are freed strictly from the shoulder
//! out, −1 from the hand in, NaN with fewer than two freed joints. Beside
//! it, the shoulder's share at its peak.

use serde::Serialize;

use crate::analysis::freeing::FreeingColumns;
use crate::error::ParameterError;
use crate::study::CurveStats;

/// The most links [`geometric_lengths`] generates.
pub const MAX_LINKS: usize = 1000;

/// The shortest link [`geometric_lengths`] makes, as a share of the arm.
const MIN_SHARE: f64 = 1e-9;

/// `links` link lengths proportional to `r^i`, summing to 1; refused when
/// the shortest would be below 1e-9 of the arm (or not finite).
pub fn geometric_lengths(r: f64, links: usize) -> Result<Vec<f64>, ParameterError> {
    if !(r.is_finite() && r > 0.0) {
        return Err(ParameterError::new("ratio", r, "must be a finite number > 0"));
    }
    if links == 0 || links > MAX_LINKS {
        return Err(ParameterError::new(
            "links",
            links,
            "a generated arm has between 1 and 1000 links",
        ));
    }
    let raw: Vec<f64> = (0..links).map(|i| r.powi(i as i32)).collect();
    let total: f64 = raw.iter().sum();
    let lengths: Vec<f64> = raw.iter().map(|l| l / total).collect();
    if lengths.iter().any(|&l| !l.is_finite() || l < MIN_SHARE) {
        return Err(ParameterError::new(
            "ratio",
            if (1e-4..1e6).contains(&r) {
                format!("{r} over {links} links")
            } else {
                format!("{r:e} over {links} links")
            },
            "makes a link shorter than 1e-9 of the arm: choose a ratio closer to 1 (or fewer links)",
        ));
    }
    Ok(lengths)
}

/// The geometric-mean ratio of consecutive link lengths,
/// `(l_last / l_first)^(1 / (links - 1))`: where an arm that is not exactly
/// geometric sits in the family.
pub fn effective_ratio(lengths: &[f64]) -> f64 {
    match lengths {
        [] | [_] => 1.0,
        [first, .., last] => (last / first).powf(1.0 / (lengths.len() - 1) as f64),
    }
}

/// `n` ratios spaced evenly in `log r` from `from` to `to`.
pub(crate) fn ratios(from: f64, to: f64, n: usize) -> Result<Vec<f64>, ParameterError> {
    if !(from.is_finite() && to.is_finite() && from > 0.0 && to >= from) || n == 0 || n > 1000 {
        return Err(ParameterError::new(
            "ratios",
            format!("{from}..{to} in {n} steps"),
            "need 0 < from <= to and 1 to 1000 steps",
        ));
    }
    if n == 1 {
        return Ok(vec![from]);
    }
    let (a, b) = (from.ln(), to.ln());
    Ok((0..n)
        .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
        .collect())
}

/// Where a link ratio sits in the family: proximal links longer, all
/// equal, or distal links longer (`r` within 1e-9 of 1 counts as equal).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum RatioClass {
    /// `r < 1`: the proximal links are longer.
    ProximalLong,
    /// `r = 1`: equal links.
    Equal,
    /// `r > 1`: the distal links are longer.
    DistalLong,
}

impl RatioClass {
    /// The three, proximal links long first.
    pub const ALL: [RatioClass; 3] = [Self::ProximalLong, Self::Equal, Self::DistalLong];

    /// The class of ratio `r`.
    pub fn of(r: f64) -> Self {
        if (r - 1.0).abs() <= 1e-9 {
            Self::Equal
        } else if r < 1.0 {
            Self::ProximalLong
        } else {
            Self::DistalLong
        }
    }

    /// `r < 1 (proximal links long)` and so on.
    pub fn label(self) -> &'static str {
        match self {
            Self::ProximalLong => "r < 1 (proximal links long)",
            Self::Equal => "r = 1 (equal links)",
            Self::DistalLong => "r > 1 (distal links long)",
        }
    }
}

/// How proximodistal one arm's freeing is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct ProximodistalIndex {
    /// Spearman's rank correlation of joint number and peak update over the
    /// freed joints (NaN with fewer than two).
    pub rank_correlation: f64,
    /// How many joints are freed (peak after update 1).
    pub freed: usize,
    /// The shoulder's relative exploration at its peak.
    pub shoulder_peak: f64,
}

/// The [`ProximodistalIndex`] of a study's curves.
pub fn proximodistal_index(stats: &CurveStats) -> ProximodistalIndex {
    let freed: Vec<(f64, f64)> = stats
        .peaks
        .iter()
        .filter(|p| p.update > 1)
        .map(|p| (p.joint as f64, p.update as f64))
        .collect();
    let rank_correlation = if freed.len() < 2 {
        f64::NAN
    } else {
        let (x, y): (Vec<f64>, Vec<f64>) = freed.iter().copied().unzip();
        crate::analysis::compare::spearman(&x, &y)
    };
    ProximodistalIndex {
        rank_correlation,
        freed: freed.len(),
        shoulder_peak: stats.peaks.first().map_or(f64::NAN, |p| p.value),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::Peak;

    fn stats(updates: &[usize]) -> CurveStats {
        CurveStats {
            peaks: updates
                .iter()
                .enumerate()
                .map(|(m, &u)| Peak {
                    joint: m + 1,
                    update: u,
                    value: 0.5 / (m + 1) as f64,
                })
                .collect(),
            order: vec![],
            total_peak: (10, 1.0),
            total_ends: (0.3, 0.5),
        }
    }

    #[test]
    fn the_index_by_hand() {
        assert!((proximodistal_index(&stats(&[5, 10, 20, 30, 40, 50])).rank_correlation - 1.0).abs() < 1e-12);
        assert!((proximodistal_index(&stats(&[50, 40, 30, 20, 10, 5])).rank_correlation + 1.0).abs() < 1e-12);
        // Joint 6 frozen (peak at update 1) is left out; ties share ranks.
        let i = proximodistal_index(&stats(&[7, 20, 20, 30, 40, 1]));
        assert_eq!(i.freed, 5);
        assert!(i.rank_correlation > 0.9 && i.rank_correlation < 1.0, "{i:?}");
        assert!(
            proximodistal_index(&stats(&[1, 1, 1, 1, 1, 9]))
                .rank_correlation
                .is_nan()
        );
        assert_eq!(i.shoulder_peak, 0.5);
    }

    #[test]
    fn the_family_meets_the_paper_arms() {
        let e = geometric_lengths(1.0, 6).unwrap();
        assert!(e.iter().all(|l| (l - 1.0 / 6.0).abs() < 1e-15));
        let h = [1.5, 1.25, 0.4, 0.15, 0.15, 0.1];
        let r = effective_ratio(&h);
        assert!((r - (0.1f64 / 1.5).powf(0.2)).abs() < 1e-15 && r < 0.6);
        let mut inv = h;
        inv.reverse();
        assert!((effective_ratio(&inv) * r - 1.0).abs() < 1e-12);
        let rs = ratios(0.5, 2.0, 9).unwrap();
        assert_eq!(rs.len(), 9);
        assert!((rs[4] - 1.0).abs() < 1e-12 && (rs[0] - 0.5).abs() < 1e-12 && (rs[8] - 2.0).abs() < 1e-12);
        assert!(geometric_lengths(0.0, 6).is_err() && ratios(2.0, 1.0, 3).is_err());
    }
}

/// One arm of the sweep, as the report shows it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SweepRow {
    /// Its name (`r_0.71` or a paper arm's).
    pub arm: String,
    /// Its ratio `r` (effective for the paper arms).
    pub ratio: f64,
    /// Its link lengths.
    pub lengths: Vec<f64>,
    /// The rank correlation of joint number and peak update over freed joints.
    pub rank_correlation: f64,
    /// How many joints are freed.
    pub freed: usize,
    /// The shoulder's peak share.
    pub shoulder_peak: f64,
    /// The order of the peaks.
    pub order: Vec<usize>,
    /// Whether it is one of the paper's arms.
    pub paper_arm: bool,
    /// The freeing measure beside the peak order.
    pub freeing: FreeingColumns,
    /// Spearman's rank correlation of E2's sensitivity and how early each
    /// joint is freed (NaN: undefined).
    pub sensitivity_correlation: f64,
}

/// One cell of the morphology map.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct MapRow {
    /// The arm's name (`r_0.71_j6`).
    pub arm: String,
    /// Its link ratio `r`.
    pub ratio: f64,
    /// Its number of joints.
    pub joints: usize,
    /// The shoulder's relative exploration at its peak.
    pub shoulder_peak: f64,
    /// The paper's order of the relative peaks.
    pub order: Vec<usize>,
    /// The freeing measure.
    pub freeing: FreeingColumns,
    /// The fraction of bootstrap resamples in which the index is defined.
    pub index_defined: f64,
    /// Spearman's rank correlation of E2's sensitivity and how early each
    /// joint is freed (NaN: undefined).
    pub sensitivity_correlation: f64,
}
