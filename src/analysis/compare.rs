//! How far two sets of mean exploration curves are apart: the measure that
//! compares pdff with the authors' code, and with itself under another seed.

use serde::Serialize;

use crate::error::ParameterError;
use crate::study::reference::authors_code;
use crate::study::{CurveStats, PresetRun};

/// The distance between two sets of mean curves `mean_lambda[u][m]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct CurveDistance {
    /// The mean over updates and joints of `|r_a - r_b|`, with
    /// `r = lambda_m / Σ lambda` the relative exploration: 0 for the same
    /// shares, 2/M at most.
    pub mean_abs_relative: f64,
    /// The Pearson correlation over updates of the two totals `Σ lambda`:
    /// 1 when one rises and falls exactly when the other does.
    pub total_correlation: f64,
}

/// [`CurveDistance`] of `a` and `b` over the updates both have; refuses
/// curves with no common update or different numbers of joints.
pub fn curve_distance(a: &[Vec<f64>], b: &[Vec<f64>]) -> Result<CurveDistance, ParameterError> {
    let n = a.len().min(b.len());
    let dofs = a.first().map_or(0, Vec::len);
    if n == 0 || dofs == 0 || a.iter().chain(b).any(|l| l.len() != dofs) {
        return Err(ParameterError::new(
            "curves",
            format!("{} and {} updates", a.len(), b.len()),
            "need at least one update, and the same joints in both",
        ));
    }
    let total = |l: &Vec<f64>| l.iter().sum::<f64>();
    let mut abs = 0.0;
    for (la, lb) in a[..n].iter().zip(&b[..n]) {
        let (ta, tb) = (total(la), total(lb));
        abs += la
            .iter()
            .zip(lb)
            .map(|(x, y)| (x / ta - y / tb).abs())
            .sum::<f64>();
    }
    let ta: Vec<f64> = a[..n].iter().map(total).collect();
    let tb: Vec<f64> = b[..n].iter().map(total).collect();
    Ok(CurveDistance {
        mean_abs_relative: abs / (n * dofs) as f64,
        total_correlation: pearson(&ta, &tb),
    })
}

/// The Pearson correlation of two equally long series (NaN when either is constant).
pub(crate) fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len()) as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    sxy / (sxx * syy).sqrt()
}

/// Spearman's rank correlation of two equally long series: the Pearson
/// correlation of their ranks (NaN when either is constant).
pub(crate) fn spearman(x: &[f64], y: &[f64]) -> f64 {
    pearson(&ranks(x), &ranks(y))
}

/// Ranks from 1, ties sharing their mean rank.
fn ranks(values: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut out = vec![0.0; values.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && values[order[j + 1]] == values[order[i]] {
            j += 1;
        }
        let rank = (i + j) as f64 / 2.0 + 1.0;
        for &k in &order[i..=j] {
            out[k] = rank;
        }
        i = j + 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_by_hand() {
        let a = vec![vec![1.0, 1.0], vec![3.0, 1.0], vec![1.0, 1.0]];
        let b = vec![vec![1.0, 1.0], vec![1.0, 3.0], vec![2.0, 2.0]];
        let d = curve_distance(&a, &b).unwrap();
        // Update 2: shares (3/4, 1/4) against (1/4, 3/4): |Δ| = 1/2 per joint.
        assert!((d.mean_abs_relative - 1.0 / 6.0).abs() < 1e-15);
        // Totals (2, 4, 2) and (2, 4, 4).
        assert!((d.total_correlation - pearson(&[2.0, 4.0, 2.0], &[2.0, 4.0, 4.0])).abs() < 1e-15);
        assert_eq!(curve_distance(&a, &a).unwrap().mean_abs_relative, 0.0);
        assert!((curve_distance(&a, &a).unwrap().total_correlation - 1.0).abs() < 1e-12);
        assert!(curve_distance(&a, &[]).is_err());
        assert!(curve_distance(&a, &[vec![1.0, 2.0, 3.0]]).is_err());
    }
}

/// One paper arm: the authors' code's statistics beside every run's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct AuthorsArm {
    /// The arm's short name.
    pub arm: String,
    /// The authors' code's statistics (mean over its 200 sessions).
    pub authors: CurveStats,
    /// Per run: its label, its statistics and its distance to the authors' curves.
    pub runs: Vec<(String, CurveStats, CurveDistance)>,
}

/// For every paper arm in `runs` (the authors' run has the three), the
/// authors' code's statistics beside each run's, and the distances.
pub(crate) fn against_authors(runs: &[PresetRun]) -> Result<Vec<AuthorsArm>, ParameterError> {
    let mut out = Vec::new();
    let arms: Vec<&str> = runs
        .first()
        .map(|r| r.studies.iter().map(|s| s.name.as_str()).collect())
        .unwrap_or_default();
    for arm in arms {
        let Some(reference) = authors_code(arm) else {
            continue;
        };
        let mut rows = Vec::new();
        for run in runs {
            if let Some(study) = run.studies.iter().find(|s| s.name == arm) {
                let m = &study.summary.mean_lambda;
                rows.push((
                    run.label.clone(),
                    CurveStats::of(m)?,
                    curve_distance(m, &reference.mean_lambda)?,
                ));
            }
        }
        out.push(AuthorsArm {
            arm: arm.to_string(),
            authors: CurveStats::of(&reference.mean_lambda)?,
            runs: rows,
        });
    }
    Ok(out)
}
