//! The paper's two analyses of the arms (SPEC §6 E2, E3) and the dynamic
//! time warping behind its variance figure.
//!
//! * [`sensitivity`]: how much the reach cost improves when one joint of the
//!   straight arm turns by π/10, averaged over the targets.
//! * [`interactions`]: how often perturbing a distal joint leaves the cost
//!   ranking of two proximal perturbations unchanged.
//! * [`dtw`] and [`aligned_mean_std`]: align curves before averaging them.

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::arm::Arm;

/// The reach cost `100 ‖x - goal‖²` of a posture.
fn reach_cost(arm: &Arm, q: &[f64], goal: [f64; 2]) -> f64 {
    let x = arm.end_effector(q);
    100.0 * ((x[0] - goal[0]).powi(2) + (x[1] - goal[1]).powi(2))
}

/// E2: per joint, the mean over `targets` of the reach cost of the straight
/// arm minus that of the arm with only this joint at `angle` (paper: π/10).
/// Positive: turning the joint brings the hand closer.
pub fn sensitivity(arm: &Arm, targets: &[[f64; 2]], angle: f64) -> Vec<f64> {
    let m = arm.dofs();
    let zero = vec![0.0; m];
    (0..m)
        .map(|j| {
            let mut q = zero.clone();
            q[j] = angle;
            targets
                .iter()
                .map(|&t| reach_cost(arm, &zero, t) - reach_cost(arm, &q, t))
                .sum::<f64>()
                / targets.len() as f64
        })
        .collect()
}

/// E3 for one arm: `ratio[p][d]` (p < d, 0-based) is the fraction of
/// `draws x targets` trials in which the distal perturbation leaves the
/// ranking unchanged; entries with `p >= d` are NaN.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Interactions {
    /// The ratio matrix.
    pub ratio: Vec<Vec<f64>>,
    /// The median over all pairs `p < d`.
    pub median: f64,
}

/// E3: for every pair (proximal `p` < distal `d`), all other joints at 0,
/// draw `P1, P2 ~ N(0, sigma²)` for `p` and four independent `D_ij` for `d`;
/// with `r_ij` the hand's distance to the target in posture `(P_i, D_ij)`,
/// the ranking is unchanged when `sign(r_11 - r_21) == sign(r_12 - r_22)`
/// (ties count as changed). `sigma` is π/10 in the paper. Every pair has
/// its own random stream derived from `seed`.
pub fn interactions(arm: &Arm, targets: &[[f64; 2]], draws: usize, sigma: f64, seed: u64) -> Interactions {
    let m = arm.dofs();
    let normal = Normal::new(0.0, sigma).expect("sigma is finite and positive");
    let mut ratio = vec![vec![f64::NAN; m]; m];
    let mut all = Vec::new();
    for p in 0..m {
        for d in p + 1..m {
            let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(
                seed ^ ((p as u64) << 32 | d as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15),
            );
            let mut unchanged = 0usize;
            let mut q = vec![0.0; m];
            for _ in 0..draws {
                for &target in targets {
                    let prox = [normal.sample(&mut rng), normal.sample(&mut rng)];
                    let mut r = [[0.0; 2]; 2];
                    for (i, &pi) in prox.iter().enumerate() {
                        for rij in r[i].iter_mut() {
                            q[p] = pi;
                            q[d] = normal.sample(&mut rng);
                            let x = arm.end_effector(&q);
                            *rij = ((x[0] - target[0]).powi(2) + (x[1] - target[1]).powi(2)).sqrt();
                        }
                    }
                    let a = (r[0][0] - r[1][0]).partial_cmp(&0.0);
                    let b = (r[0][1] - r[1][1]).partial_cmp(&0.0);
                    if a == b && a != Some(std::cmp::Ordering::Equal) {
                        unchanged += 1;
                    }
                    q[p] = 0.0;
                    q[d] = 0.0;
                }
            }
            let v = unchanged as f64 / (draws * targets.len()) as f64;
            ratio[p][d] = v;
            all.push(v);
        }
    }
    Interactions {
        ratio,
        median: median(&mut all),
    }
}

/// The index and value of the first largest element (`(0, -inf)` when empty).
pub fn argmax(values: &[f64]) -> (usize, f64) {
    values.iter().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |b, (i, &v)| if v > b.1 { (i, v) } else { b },
    )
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

/// Dynamic time warping of `a` onto `b` with absolute differences as local
/// cost. With `band = Some(w)`, only cells with `|i - j| <= w` are allowed
/// (Sakoe-Chiba); the band is widened to the length difference if needed.
/// Returns the total cost and the warping path as `(i, j)` index pairs from
/// `(0, 0)` to `(a.len() - 1, b.len() - 1)`. Empty input gives cost 0 and
/// an empty path.
pub fn dtw(a: &[f64], b: &[f64], band: Option<usize>) -> (f64, Vec<(usize, usize)>) {
    let (n, m) = (a.len(), b.len());
    if n == 0 || m == 0 {
        return (0.0, Vec::new());
    }
    let w = band.map_or(usize::MAX, |w| w.max(n.abs_diff(m)));
    let inside = |i: usize, j: usize| i.abs_diff(j) <= w;
    let mut cost = vec![f64::INFINITY; n * m];
    for i in 0..n {
        for j in 0..m {
            if !inside(i, j) {
                continue;
            }
            let local = (a[i] - b[j]).abs();
            let best = if i == 0 && j == 0 {
                0.0
            } else {
                let up = if i > 0 {
                    cost[(i - 1) * m + j]
                } else {
                    f64::INFINITY
                };
                let left = if j > 0 { cost[i * m + j - 1] } else { f64::INFINITY };
                let diag = if i > 0 && j > 0 {
                    cost[(i - 1) * m + j - 1]
                } else {
                    f64::INFINITY
                };
                up.min(left).min(diag)
            };
            cost[i * m + j] = local + best;
        }
    }
    let mut path = vec![(n - 1, m - 1)];
    let (mut i, mut j) = (n - 1, m - 1);
    while i > 0 || j > 0 {
        let candidates = [
            (i > 0 && j > 0).then(|| (i - 1, j - 1)),
            (i > 0).then(|| (i - 1, j)),
            (j > 0).then(|| (i, j - 1)),
        ];
        let (ni, nj) = candidates
            .into_iter()
            .flatten()
            .min_by(|x, y| cost[x.0 * m + x.1].total_cmp(&cost[y.0 * m + y.1]))
            .expect("a predecessor exists while not at the origin");
        i = ni;
        j = nj;
        path.push((i, j));
    }
    path.reverse();
    (cost[n * m - 1], path)
}

/// Aligns every curve onto `reference` with [`dtw`] and returns, per index
/// of the reference, the mean and standard deviation over curves of the
/// values warped onto it (a curve contributes the mean of its samples
/// matched to that index).
pub fn aligned_mean_std(curves: &[Vec<f64>], reference: &[f64], band: Option<usize>) -> (Vec<f64>, Vec<f64>) {
    let m = reference.len();
    let mut aligned = Vec::with_capacity(curves.len());
    for c in curves {
        let (_, path) = dtw(c, reference, band);
        let mut sum = vec![0.0; m];
        let mut count = vec![0usize; m];
        for (i, j) in path {
            sum[j] += c[i];
            count[j] += 1;
        }
        aligned.push(
            sum.iter()
                .zip(&count)
                .map(|(s, &k)| s / k.max(1) as f64)
                .collect::<Vec<f64>>(),
        );
    }
    let n = aligned.len().max(1) as f64;
    let mean: Vec<f64> = (0..m)
        .map(|j| aligned.iter().map(|a| a[j]).sum::<f64>() / n)
        .collect();
    let std = (0..m)
        .map(|j| (aligned.iter().map(|a| (a[j] - mean[j]).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt())
        .collect();
    (mean, std)
}

/// The data of the paper's PI^BB illustration (its Fig. 2): PI^BB with
/// K = 15 and h = 10 on `J(θ) = ‖θ‖` in 2-D from `θ = (10, 10)` and
/// `Σ = lambda_init I`; returns the first update and `updates` updates.
pub fn pibb_illustration(
    lambda_init: f64,
    updates: usize,
    seed: u64,
) -> Result<
    (
        crate::figures::IllustratedUpdate,
        Vec<crate::figures::IllustratedUpdate>,
    ),
    crate::error::Error,
> {
    use crate::figures::IllustratedUpdate;
    use crate::optimizer::{Bounds, PiBB, PiBBConfig, Weighting};
    let config = PiBBConfig {
        samples: 15,
        lambda_init,
        weighting: Weighting::PiBB { h: 10.0 },
        bounds: Bounds {
            floor: 1e-6,
            ..Bounds::default()
        },
        ..PiBBConfig::default()
    };
    let mut es = PiBB::new(config, 1, 2)?;
    es.set_mean(&[10.0, 10.0])?;
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(seed);
    let state = |es: &PiBB| {
        let d = &es.distributions()[0];
        let (m, c) = (d.mean(), d.covariance());
        ([m[0], m[1]], [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]])
    };
    let mut history = Vec::with_capacity(updates);
    for _ in 0..updates.max(1) {
        let before = state(&es);
        let samples = es.ask(&mut rng);
        let costs: Vec<f64> = samples
            .iter()
            .map(|s| (s[0] * s[0] + s[1] * s[1]).sqrt())
            .collect();
        let info = es.tell(&samples, &costs)?;
        history.push(IllustratedUpdate {
            samples: samples.iter().map(|s| [s[0], s[1]]).collect(),
            weights: info.weights,
            before,
            after: state(&es),
        });
    }
    Ok((history[0].clone(), history))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_sequences_cost_zero_on_the_diagonal() {
        let a = [1.0, 3.0, 2.0, 5.0];
        let (c, path) = dtw(&a, &a, None);
        assert_eq!(c, 0.0);
        assert_eq!(path, vec![(0, 0), (1, 1), (2, 2), (3, 3)]);
    }

    #[test]
    fn a_shifted_copy_aligns_onto_the_original() {
        let original: Vec<f64> = (0..40)
            .map(|i| (-((i as f64 - 15.0) / 4.0).powi(2)).exp())
            .collect();
        let shifted: Vec<f64> = (0..40)
            .map(|i| (-((i as f64 - 20.0) / 4.0).powi(2)).exp())
            .collect();
        let (cost, path) = dtw(&shifted, &original, None);
        let euclid: f64 = shifted.iter().zip(&original).map(|(a, b)| (a - b).abs()).sum();
        assert!(
            cost < 0.05 * euclid,
            "warping removes the shift: {cost} vs {euclid}"
        );
        // The peak of the shifted copy (index 20) is matched to the original's (15).
        assert!(path.contains(&(20, 15)), "{path:?}");
        let (mean, _) = aligned_mean_std(std::slice::from_ref(&shifted), &original, None);
        assert!((mean[15] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_band_is_respected() {
        let a: Vec<f64> = (0..30).map(|i| if i == 25 { 1.0 } else { 0.0 }).collect();
        let b: Vec<f64> = (0..30).map(|i| if i == 5 { 1.0 } else { 0.0 }).collect();
        let (_, free) = dtw(&a, &b, None);
        assert!(free.iter().any(|&(i, j)| i.abs_diff(j) > 3));
        let (banded_cost, banded) = dtw(&a, &b, Some(3));
        assert!(banded.iter().all(|&(i, j)| i.abs_diff(j) <= 3), "{banded:?}");
        assert!(banded_cost >= dtw(&a, &b, None).0);
        assert_eq!(banded.first(), Some(&(0, 0)));
        assert_eq!(banded.last(), Some(&(29, 29)));
    }

    #[test]
    fn median_of_odd_and_even() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&mut []).is_nan());
    }
}
