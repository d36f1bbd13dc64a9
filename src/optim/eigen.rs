//! Small dense linear algebra the optimizer needs in its inner loop.
//!
//! nalgebra's general symmetric eigensolver allocates for every call; the
//! covariances here are tiny (B x B, B = 5), so a cyclic Jacobi sweep on a
//! flat column-major buffer is several times faster and as accurate.

use nalgebra::{DMatrix, DVector};

/// Eigen-decomposition of a symmetric matrix by cyclic Jacobi rotations:
/// returns `(eigenvalues, eigenvectors)` with `a = V diag(values) V'` and
/// the eigenvectors in the columns of `V`. Only the symmetric part of `a`
/// is used.
pub(crate) fn symmetric_eigen(a: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
    let n = a.nrows();
    assert_eq!(n, a.ncols(), "square matrix");
    // Column-major working copy, symmetrised: rounding can leave the two
    // triangles a few ulps apart.
    let mut m: Vec<f64> = a.as_slice().to_vec();
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (m[i + j * n] + m[j + i * n]);
            m[i + j * n] = s;
            m[j + i * n] = s;
        }
    }
    let mut v = DMatrix::<f64>::identity(n, n);
    let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let diagonal = |m: &[f64]| DVector::from_fn(n, |i, _| m[i + i * n]);
    if scale == 0.0 || !scale.is_finite() {
        return (diagonal(&m), v);
    }
    // Round-robin (Brent-Luk) ordering: each round rotates disjoint index
    // pairs, whose angles depend only on their own 2x2 blocks, so all angles
    // of a round are computed first and their square roots overlap.
    let schedule = round_robin(n);
    let mut rotations: Vec<(usize, usize, f64, f64, f64)> = Vec::with_capacity(n / 2 + 1);
    for _sweep in 0..64 {
        let mut rotated = false;
        for round in &schedule {
            rotations.clear();
            for &(p, q) in round {
                let apq = m[p + q * n];
                let (app, aqq) = (m[p + p * n], m[q + q * n]);
                // Negligible next to both diagonal entries (Numerical
                // Recipes' test) or to the matrix: set it to zero instead of
                // rotating, so that the sweeps end with exact zeros.
                let g = 100.0 * apq.abs();
                if (app.abs() + g == app.abs() && aqq.abs() + g == aqq.abs()) || apq.abs() <= 1e-300 * scale {
                    m[p + q * n] = 0.0;
                    m[q + p * n] = 0.0;
                    continue;
                }
                // The rotation that zeroes m[p, q] (Golub & Van Loan, 8.5).
                let theta = (aqq - app) / (2.0 * apq);
                let t = if theta == 0.0 {
                    1.0
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                rotations.push((p, q, t, c, t * c));
            }
            for &(p, q, t, c, s) in &rotations {
                rotated = true;
                let (app, aqq, apq) = (m[p + p * n], m[q + q * n], m[p + q * n]);
                // Columns p and q of M (and by symmetry rows p and q).
                for k in 0..n {
                    if k == p || k == q {
                        continue;
                    }
                    let (mkp, mkq) = (m[k + p * n], m[k + q * n]);
                    let (np, nq) = (c * mkp - s * mkq, s * mkp + c * mkq);
                    m[k + p * n] = np;
                    m[p + k * n] = np;
                    m[k + q * n] = nq;
                    m[q + k * n] = nq;
                }
                m[p + p * n] = app - t * apq;
                m[q + q * n] = aqq + t * apq;
                m[p + q * n] = 0.0;
                m[q + p * n] = 0.0;
                let (left, right) = v.as_mut_slice().split_at_mut(q * n);
                let vp = &mut left[p * n..(p + 1) * n];
                let vq = &mut right[..n];
                for (x, y) in vp.iter_mut().zip(vq.iter_mut()) {
                    let (a, b) = (*x, *y);
                    *x = c * a - s * b;
                    *y = s * a + c * b;
                }
            }
        }
        if !rotated {
            break;
        }
    }
    (diagonal(&m), v)
}

/// The rounds of a round-robin tournament over `0..n`: every pair `(p, q)`,
/// `p < q`, appears in exactly one round, and the pairs of a round are disjoint.
fn round_robin(n: usize) -> Vec<Vec<(usize, usize)>> {
    let players = n + n % 2; // an odd count gets a bye, index n
    let mut ring: Vec<usize> = (0..players).collect();
    let mut rounds = Vec::with_capacity(players.saturating_sub(1));
    for _ in 1..players {
        let round = (0..players / 2)
            .map(|i| (ring[i], ring[players - 1 - i]))
            .filter(|&(a, b)| a < n && b < n)
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        rounds.push(round);
        // Keep the first player fixed and rotate the others.
        ring[1..].rotate_right(1);
    }
    rounds
}

#[cfg(test)]
mod tests {
    #[test]
    fn round_robin_covers_every_pair_once_with_disjoint_rounds() {
        for n in 1..9 {
            let rounds = super::round_robin(n);
            let mut seen = std::collections::HashSet::new();
            for r in &rounds {
                let mut used = std::collections::HashSet::new();
                for &(p, q) in r {
                    assert!(p < q && q < n);
                    assert!(used.insert(p) && used.insert(q), "round {r:?} not disjoint");
                    assert!(seen.insert((p, q)), "pair {p},{q} twice");
                }
            }
            assert_eq!(seen.len(), n * (n - 1) / 2, "n = {n}");
        }
    }

    use super::*;

    #[test]
    fn jacobi_reconstructs_and_matches_nalgebra() {
        // A fixed, non-trivial symmetric matrix with distinct eigenvalues.
        let b = DMatrix::from_fn(5, 5, |i, j| ((i * 5 + j) as f64 * 0.37).sin());
        let a = &b * b.transpose() + DMatrix::identity(5, 5) * 0.1;
        let (values, vectors) = symmetric_eigen(&a);
        let rebuilt = &vectors * DMatrix::from_diagonal(&values) * vectors.transpose();
        assert!((rebuilt - &a).abs().max() < 1e-12);
        assert!(
            (vectors.transpose() * &vectors - DMatrix::identity(5, 5))
                .abs()
                .max()
                < 1e-12
        );
        let mut ours: Vec<f64> = values.iter().copied().collect();
        let mut theirs: Vec<f64> = nalgebra::SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .copied()
            .collect();
        ours.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        for (x, y) in ours.iter().zip(&theirs) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
    }

    #[test]
    fn jacobi_of_a_diagonal_matrix_is_the_diagonal() {
        let a = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 0.5, 2.0]));
        let (values, vectors) = symmetric_eigen(&a);
        assert_eq!(values.as_slice(), &[3.0, 0.5, 2.0]);
        assert_eq!(vectors, DMatrix::identity(3, 3));
    }
}
