//! Dynamic time warping (Sakoe & Chiba 1978), behind the paper's variance
//! figure: align curves before averaging them.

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
        // While not at the origin, at least one predecessor exists.
        let Some((ni, nj)) = candidates
            .into_iter()
            .flatten()
            .min_by(|x, y| cost[x.0 * m + x.1].total_cmp(&cost[y.0 * m + y.1]))
        else {
            break;
        };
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::median;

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
