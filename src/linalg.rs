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
pub fn symmetric_eigen(a: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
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
    for _sweep in 0..64 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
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
                rotated = true;
                // The rotation that zeroes m[p, q] (Golub & Van Loan, 8.5).
                let theta = (aqq - app) / (2.0 * apq);
                let t = if theta == 0.0 {
                    1.0
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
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

#[cfg(test)]
mod tests {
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
