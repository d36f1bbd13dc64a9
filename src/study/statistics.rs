//! Statistics of a study: quartiles, medians, argmax, the peaks of relative
//! exploration and their bootstrap intervals.

use rand::RngExt;
use rayon::prelude::*;
use serde::Serialize;

use crate::error::ParameterError;
use crate::study::job::SessionResult;
use crate::study::seeds::rng_from_seed;
use crate::study::session::SessionRecord;

fn empty(what: &'static str) -> ParameterError {
    ParameterError::new(what, "none", "needs at least one value")
}

/// The peak of one joint's relative exploration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Peak {
    /// Joint number, from 1 (the shoulder).
    pub joint: usize,
    /// Update at which the peak occurs, from 1.
    pub update: usize,
    /// The peak value of `lambda_m / Σ lambda`.
    pub value: f64,
}

impl Peak {
    /// The joint with the highest peak among `peaks`, and that peak's
    /// value; `(0, NaN)` for none.
    pub fn largest(peaks: &[Peak]) -> (usize, f64) {
        peaks
            .iter()
            .max_by(|a, b| a.value.total_cmp(&b.value))
            .map_or((0, f64::NAN), |p| (p.joint, p.value))
    }
}

/// The distinct values of `items`, each once, in the order they first
/// appear (the presets, arms or cells of a table's rows).
pub(crate) fn first_seen<T: PartialEq>(items: impl IntoIterator<Item = T>) -> Vec<T> {
    let mut seen = Vec::new();
    for item in items {
        if !seen.contains(&item) {
            seen.push(item);
        }
    }
    seen
}

/// Quartiles of a sample: first, median, third (linear interpolation);
/// refuses an empty sample.
pub fn quartiles(values: &mut [f64]) -> Result<[f64; 3], ParameterError> {
    if values.is_empty() {
        return Err(empty("values"));
    }
    values.sort_by(f64::total_cmp);
    let at = |p: f64| {
        let x = p * (values.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x - x.floor());
        if i + 1 < values.len() {
            values[i] * (1.0 - f) + values[i + 1] * f
        } else {
            values[i]
        }
    };
    Ok([at(0.25), at(0.5), at(0.75)])
}

/// The index and value of the first largest element (`(0, -inf)` when empty).
pub fn argmax(values: &[f64]) -> (usize, f64) {
    values.iter().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |b, (i, &v)| if v > b.1 { (i, v) } else { b },
    )
}

impl SessionRecord {
    /// The update (1-based) at which the total exploration `Σ_m lambda_m`
    /// is largest (the first, on ties), and its value; `(1, -inf)` for a
    /// record without updates.
    pub fn total_peak(&self) -> (usize, f64) {
        let (index, value) = argmax(&self.total_exploration());
        (index + 1, value)
    }
}

/// The median (mean of the middle two for an even count); NaN when empty.
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

/// A 90% bootstrap interval of one joint's peak (sessions resampled with
/// replacement, the aggregate and its peak recomputed each time).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub struct PeakInterval {
    /// Joint number, from 1.
    pub joint: usize,
    /// 5th and 95th percentile of the peak value.
    pub value: [f64; 2],
    /// 5th and 95th percentile of the peak update.
    pub update: [usize; 2],
}

/// Number of bootstrap resamples behind [`PeakInterval`]s.
pub const BOOTSTRAP_RESAMPLES: usize = 200;

/// Per joint, the update and value of the first maximum of the relative
/// exploration `lambda_m / Σ lambda` of the averaged curves `mean` (as
/// many joints as the first update has; an update lacking a joint is no
/// peak of it).
pub fn relative_peaks<R: AsRef<[f64]>>(mean: &[R]) -> Vec<Peak> {
    let dofs = mean.first().map_or(0, |l| l.as_ref().len());
    let mut best = vec![(0usize, f64::MIN); dofs];
    for (u, l) in mean.iter().enumerate() {
        let l = l.as_ref();
        let total: f64 = l.iter().sum();
        for (m, b) in best.iter_mut().enumerate() {
            // A row shorter than the first lacks the joint: no peak there.
            let r = l.get(m).map_or(f64::NAN, |x| x / total);
            if r > b.1 {
                *b = (u, r);
            }
        }
    }
    best.iter()
        .enumerate()
        .map(|(m, &(u, v))| Peak {
            joint: m + 1,
            update: u + 1,
            value: v,
        })
        .collect()
}

/// The joints (from 1) in the order of their peaks' updates, leaving out
/// joints that peak at update 1 (the paper's convention: those are frozen
/// throughout and peak where all joints start equal).
pub fn peak_order(peaks: &[Peak]) -> Vec<usize> {
    let mut ordered: Vec<Peak> = peaks.iter().copied().filter(|p| p.update > 1).collect();
    ordered.sort_by_key(|p| (p.update, p.joint));
    ordered.iter().map(|p| p.joint).collect()
}

/// What the paper reads off mean exploration curves: every joint's
/// relative peak, the order of the peaks, and the total's peak.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct CurveStats {
    /// Per joint, the peak of `lambda_m / Σ lambda`.
    pub peaks: Vec<Peak>,
    /// The order of the peaks: the joints by the update of their peak,
    /// leaving out those that peak at update 1 (as the paper does).
    pub order: Vec<usize>,
    /// Update (from 1) and value of `Σ lambda`'s peak.
    pub total_peak: (usize, f64),
    /// `Σ lambda` at the first and the last update.
    pub total_ends: (f64, f64),
}

impl CurveStats {
    /// The statistics of mean curves `mean_lambda[u][m]`; refuses empty
    /// curves and updates with another number of joints than the first.
    pub fn of(mean_lambda: &[Vec<f64>]) -> Result<Self, ParameterError> {
        let Some(dofs) = mean_lambda.first().map(Vec::len).filter(|&d| d > 0) else {
            return Err(empty("mean_lambda"));
        };
        if let Some(u) = mean_lambda.iter().position(|l| l.len() != dofs) {
            return Err(ParameterError::new(
                "mean_lambda",
                format!(
                    "update {} has {} joints, update 1 has {dofs}",
                    u + 1,
                    mean_lambda[u].len()
                ),
                "every update needs a value for every joint",
            ));
        }
        let peaks = relative_peaks(mean_lambda);
        let total: Vec<f64> = mean_lambda.iter().map(|l| l.iter().sum()).collect();
        let (at, top) = argmax(&total);
        Ok(Self {
            order: peak_order(&peaks),
            peaks,
            total_peak: (at + 1, top),
            total_ends: (total[0], total[total.len() - 1]),
        })
    }
}

/// Refuses sessions whose curves differ in their number of updates or
/// joints from `updates` x `dofs`.
pub(crate) fn same_shape(
    sessions: &[SessionResult],
    updates: usize,
    dofs: usize,
) -> Result<(), ParameterError> {
    if sessions
        .iter()
        .any(|s| s.lambdas.len() != updates || s.lambdas.iter().any(|l| l.len() != dofs))
    {
        return Err(ParameterError::new(
            "sessions",
            format!("{} sessions", sessions.len()),
            "all sessions must have the same number of updates and joints",
        ));
    }
    Ok(())
}

/// The 5th and 95th percentile of `values` (sorted in place; the nearest
/// rank, rounded); `None` for no values.
pub(crate) fn percentile_interval(values: &mut [f64]) -> Option<[f64; 2]> {
    if values.is_empty() {
        return None;
    }
    values.sort_by(f64::total_cmp);
    let pick = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
    Some([pick(0.05), pick(0.95)])
}

/// The bootstrap of sessions' `lambda` curves: `resamples` resamples of the
/// sessions drawn with replacement by a generator seeded by `seed`, each
/// summed into one set of curves (rows of `dofs` numbers, one per update;
/// the sum, not the mean: every statistic of relative exploration is the
/// same for both) and given to `statistic`, in parallel, in resample order.
/// Refuses no sessions, no resamples, or sessions with no update; entries a
/// shorter session lacks count as 0.
pub(crate) fn bootstrap_curves<T: Send>(
    sessions: &[SessionResult],
    resamples: usize,
    seed: u64,
    statistic: impl Fn(&[&[f64]]) -> T + Sync,
) -> Result<Vec<T>, ParameterError> {
    let first = sessions.first().ok_or_else(|| empty("sessions"))?;
    let dofs = first.lambdas.first().ok_or_else(|| empty("updates"))?.len();
    if resamples == 0 {
        return Err(empty("resamples"));
    }
    let mut rng = rng_from_seed(seed);
    let (n, updates) = (sessions.len(), first.lambdas.len());
    // The draws in one sequence, as one loop over resamples would make
    // them; then each resample's sum on its own, in parallel (the same
    // additions in the same order as serially, so the same bits).
    let draws: Vec<usize> = (0..resamples * n).map(|_| rng.random_range(0..n)).collect();
    if dofs == 0 {
        return Ok(draws.chunks(n).map(|_| statistic(&[])).collect());
    }
    // Every session's curves in one row of `updates x dofs` numbers, so
    // that a resample's sum is one long addition of rows (which the
    // compiler vectorises: each entry still sums its sessions in the order
    // drawn). Entries a shorter session lacks are 0.0, which leaves a sum
    // that starts at 0.0 the same number, as leaving them out did.
    let width = updates * dofs;
    let mut flat = vec![0.0; n * width];
    for (row, s) in flat.chunks_exact_mut(width).zip(sessions) {
        for (to, l) in row.chunks_exact_mut(dofs).zip(&s.lambdas) {
            for (t, x) in to.iter_mut().zip(l) {
                *t = *x;
            }
        }
    }
    Ok(draws
        .par_chunks(n)
        .map(|picks| {
            let mut sum = vec![0.0; width];
            for &k in picks {
                for (a, x) in sum.iter_mut().zip(&flat[k * width..(k + 1) * width]) {
                    *a += x;
                }
            }
            let rows: Vec<&[f64]> = sum.chunks_exact(dofs).collect();
            statistic(&rows)
        })
        .collect())
}

/// Bootstrap intervals of every joint's peak, from `resamples` resamples of
/// the sessions drawn with a generator seeded by `seed`; refuses no
/// sessions, no resamples, or sessions with no update.
pub fn bootstrap_peaks(
    sessions: &[SessionResult],
    resamples: usize,
    seed: u64,
) -> Result<Vec<PeakInterval>, ParameterError> {
    let peaks = bootstrap_curves(sessions, resamples, seed, |rows| relative_peaks(rows))?;
    let dofs = sessions
        .first()
        .and_then(|s| s.lambdas.first())
        .map_or(0, Vec::len);
    let mut values = vec![Vec::with_capacity(resamples); dofs];
    let mut at = vec![Vec::with_capacity(resamples); dofs];
    for p in peaks.iter().flatten() {
        values[p.joint - 1].push(p.value);
        at[p.joint - 1].push(p.update as f64);
    }
    // Every joint has one peak per resample, so neither list is empty.
    let interval = |v: &mut Vec<f64>| percentile_interval(v).unwrap_or([f64::NAN; 2]);
    Ok((0..dofs)
        .map(|m| {
            let u = interval(&mut at[m]);
            PeakInterval {
                joint: m + 1,
                value: interval(&mut values[m]),
                update: [u[0] as usize, u[1] as usize],
            }
        })
        .collect())
}
