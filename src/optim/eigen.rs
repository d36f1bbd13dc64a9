//! The symmetric eigen-decomposition the covariance bounds need, without
//! allocating: cyclic Jacobi rotations ([`Jacobi`]).
//!
//! The covariances here are tiny (`B x B`, `B = 5` in the paper), and one
//! update decomposes one per joint. A general Jacobi solver on small
//! buffers spends most of its instructions on index arithmetic, bounds
//! checks and the branch that skips the rotated pair; so sizes 2 to 8 have
//! their own solvers, generated with the rotation schedule as constants
//! (every pair's indices known at compile time, every loop unrolled, the
//! matrix in registers), which perform exactly the general solver's
//! operations in the same order and so give the same numbers to the last
//! bit (tested), about twice as fast. nalgebra's `SymmetricEigen`
//! (Householder tridiagonalisation, then implicit QL) is slower on these
//! matrices, dynamically or statically sized: `cargo bench -p pdff-benches
//! --bench rollout -- eigen` compares them (the guide, chapter *Speed and memory*).
//! Jacobi's zeros are exact and its eigenvalues accurate to a few ulps of
//! the matrix's norm.

use crate::error::ParameterError;

/// Eigen-decomposition of symmetric `n x n` matrices by cyclic Jacobi
/// rotations, in buffers allocated once by [`Jacobi::new`]
/// (`decompose` of the column-major `[2, 1, 1, 2]` gives the eigenvalues 1
/// and 3: a unit test).
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobi {
    n: usize,
    /// The working copy, column-major; its diagonal ends as the eigenvalues.
    m: Vec<f64>,
    /// The eigenvectors, in the columns of a column-major matrix.
    v: Vec<f64>,
    /// The round-robin schedule: every pair `(p, q)`, round after round.
    pairs: Vec<(usize, usize)>,
    /// Where each round of `pairs` ends.
    round_ends: Vec<usize>,
    /// The rotations of the current round: `(p, q, t, c, s)`.
    rotations: Vec<(usize, usize, f64, f64, f64)>,
}

impl Jacobi {
    /// A solver for `n x n` matrices.
    pub fn new(n: usize) -> Self {
        let mut pairs = Vec::with_capacity(n * n.saturating_sub(1) / 2);
        let mut round_ends = Vec::new();
        for round in round_robin(n) {
            pairs.extend(round);
            round_ends.push(pairs.len());
        }
        Self {
            n,
            m: vec![0.0; n * n],
            v: vec![0.0; n * n],
            pairs,
            round_ends,
            rotations: Vec::with_capacity(n / 2 + 1),
        }
    }

    /// The size of the matrices it decomposes.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// The eigenvalues of the last decomposed matrix, in the order of
    /// the columns of [`Jacobi::eigenvectors`] (not sorted).
    pub fn eigenvalues(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        (0..self.n).map(|i| self.m[i + i * self.n])
    }

    /// The eigenvectors of the last decomposed matrix: the columns of a
    /// column-major `n x n` matrix `V`, with `a = V diag(values) V'`.
    pub fn eigenvectors(&self) -> &[f64] {
        &self.v
    }

    /// Decomposes the symmetric part of `a` (column-major `n x n`; rounding
    /// can leave its two triangles a few ulps apart); refuses a matrix of
    /// another size. A matrix that is zero or not finite is left as it is:
    /// its diagonal are the "eigenvalues", the identity the eigenvectors.
    pub fn decompose(&mut self, a: &[f64]) -> Result<(), ParameterError> {
        if a.len() != self.n * self.n {
            return Err(ParameterError::new(
                "matrix",
                format!("{} entries for a solver of {} x {}", a.len(), self.n, self.n),
                "must have n x n entries (column-major)",
            ));
        }
        self.decompose_sized(a);
        Ok(())
    }

    /// [`Jacobi::decompose`] without checking the size: the optimizer's
    /// inner loop.
    ///
    /// # Panics
    /// If `a` does not have `n x n` entries.
    pub(crate) fn decompose_sized(&mut self, a: &[f64]) {
        let (m, v) = (&mut self.m[..], &mut self.v[..]);
        match self.n {
            2 => jacobi_2(a, m, v),
            3 => jacobi_3(a, m, v),
            4 => jacobi_4(a, m, v),
            5 => jacobi_5(a, m, v),
            6 => jacobi_6(a, m, v),
            7 => jacobi_7(a, m, v),
            8 => jacobi_8(a, m, v),
            _ => self.decompose_general(a),
        }
    }

    /// Decomposes `a` on the solver's buffers, for any size: the reference
    /// the unrolled solvers are tested against.
    fn decompose_general(&mut self, a: &[f64]) {
        let n = self.n;
        let m = &mut self.m;
        m.copy_from_slice(a);
        for j in 0..n {
            for i in 0..j {
                let s = 0.5 * (m[i + j * n] + m[j + i * n]);
                m[i + j * n] = s;
                m[j + i * n] = s;
            }
        }
        let v = &mut self.v;
        v.fill(0.0);
        for i in 0..n {
            v[i + i * n] = 1.0;
        }
        let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        if scale == 0.0 || !scale.is_finite() {
            return;
        }
        // Round-robin (Brent-Luk) ordering: each round rotates disjoint index
        // pairs, whose angles depend only on their own 2x2 blocks, so all angles
        // of a round are computed first and their square roots overlap.
        for _sweep in 0..64 {
            let mut rotated = false;
            let mut start = 0;
            for &end in &self.round_ends {
                let rotations = &mut self.rotations;
                rotations.clear();
                for &(p, q) in &self.pairs[start..end] {
                    let apq = m[p + q * n];
                    let (app, aqq) = (m[p + p * n], m[q + q * n]);
                    // Negligible next to both diagonal entries (Numerical
                    // Recipes' test) or to the matrix: set it to zero instead of
                    // rotating, so that the sweeps end with exact zeros.
                    let g = 100.0 * apq.abs();
                    if (app.abs() + g == app.abs() && aqq.abs() + g == aqq.abs())
                        || apq.abs() <= 1e-300 * scale
                    {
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
                start = end;
                for &(p, q, t, c, s) in rotations.iter() {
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
                    let (left, right) = v.split_at_mut(q * n);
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
    }
}

/// The rotation of pair `(P, Q)` in one round of a sweep, as
/// [`Jacobi::decompose_general`] computes it: `Some((t, c, s))`, or `None`
/// with the entry set to zero when it is negligible. `m[j][i]` is row `i`
/// of column `j`.
#[inline(always)]
fn angle<const N: usize, const P: usize, const Q: usize>(
    m: &mut [[f64; N]; N],
    scale: f64,
) -> Option<(f64, f64, f64)> {
    let apq = m[Q][P];
    let (app, aqq) = (m[P][P], m[Q][Q]);
    let g = 100.0 * apq.abs();
    if (app.abs() + g == app.abs() && aqq.abs() + g == aqq.abs()) || apq.abs() <= 1e-300 * scale {
        m[Q][P] = 0.0;
        m[P][Q] = 0.0;
        return None;
    }
    let theta = (aqq - app) / (2.0 * apq);
    let t = if theta == 0.0 {
        1.0
    } else {
        theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
    };
    let c = 1.0 / (t * t + 1.0).sqrt();
    Some((t, c, t * c))
}

/// Applies the rotation `(t, c, s)` of pair `(P, Q)` to the matrix and the
/// eigenvectors, as [`Jacobi::decompose_general`] does.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // rows and columns of `m` are both indexed by `k`
fn rotate<const N: usize, const P: usize, const Q: usize>(
    m: &mut [[f64; N]; N],
    v: &mut [[f64; N]; N],
    (t, c, s): (f64, f64, f64),
) {
    let (app, aqq, apq) = (m[P][P], m[Q][Q], m[Q][P]);
    for k in 0..N {
        if k == P || k == Q {
            continue;
        }
        let (mkp, mkq) = (m[P][k], m[Q][k]);
        let (np, nq) = (c * mkp - s * mkq, s * mkp + c * mkq);
        m[P][k] = np;
        m[k][P] = np;
        m[Q][k] = nq;
        m[k][Q] = nq;
    }
    m[P][P] = app - t * apq;
    m[Q][Q] = aqq + t * apq;
    m[Q][P] = 0.0;
    m[P][Q] = 0.0;
    for i in 0..N {
        let (a, b) = (v[P][i], v[Q][i]);
        v[P][i] = c * a - s * b;
        v[Q][i] = s * a + c * b;
    }
}

/// A solver for one size `n`, with the round-robin schedule of that size
/// (`[(p, q), ...]` per round, the rounds in order) written out, so that
/// every pair's indices are constants: [`Jacobi::decompose_general`]'s
/// operations, unrolled. Also defines the schedule as a constant, which
/// a test compares with [`round_robin`].
macro_rules! unrolled {
    ($name:ident, $schedule:ident, $n:literal, $([$(($p:literal, $q:literal)),*]),*) => {
        #[cfg(test)]
        const $schedule: &[&[(usize, usize)]] = &[$(&[$(($p, $q)),*]),*];

        /// [`Jacobi::decompose_general`] for this size, unrolled; writes the
        /// working matrix and the eigenvectors, column-major.
        fn $name(a: &[f64], m_out: &mut [f64], v_out: &mut [f64]) {
            const N: usize = $n;
            let mut m = [[0.0f64; N]; N];
            for (j, column) in m.iter_mut().enumerate() {
                column.copy_from_slice(&a[j * N..(j + 1) * N]);
            }
            for j in 0..N {
                for i in 0..j {
                    let s = 0.5 * (m[j][i] + m[i][j]);
                    m[j][i] = s;
                    m[i][j] = s;
                }
            }
            let mut v = [[0.0f64; N]; N];
            for (i, column) in v.iter_mut().enumerate() {
                column[i] = 1.0;
            }
            let scale = m.iter().flatten().fold(0.0f64, |s, x| s.max(x.abs()));
            if scale != 0.0 && scale.is_finite() {
                for _sweep in 0..64 {
                    let mut rotated = false;
                    $(
                        // One round: every angle first, then every rotation.
                        let angles = [$(angle::<N, $p, $q>(&mut m, scale)),*];
                        let mut next = angles.into_iter();
                        $(
                            if let Some(r) = next.next().flatten() {
                                rotate::<N, $p, $q>(&mut m, &mut v, r);
                                rotated = true;
                            }
                        )*
                    )*
                    if !rotated {
                        break;
                    }
                }
            }
            for j in 0..N {
                m_out[j * N..(j + 1) * N].copy_from_slice(&m[j]);
                v_out[j * N..(j + 1) * N].copy_from_slice(&v[j]);
            }
        }
    };
}

unrolled!(jacobi_2, SCHEDULE_2, 2, [(0, 1)]);
unrolled!(jacobi_3, SCHEDULE_3, 3, [(1, 2)], [(0, 2)], [(0, 1)]);
unrolled!(
    jacobi_4,
    SCHEDULE_4,
    4,
    [(0, 3), (1, 2)],
    [(0, 2), (1, 3)],
    [(0, 1), (2, 3)]
);
unrolled!(
    jacobi_5,
    SCHEDULE_5,
    5,
    [(1, 4), (2, 3)],
    [(0, 4), (1, 2)],
    [(0, 3), (2, 4)],
    [(0, 2), (1, 3)],
    [(0, 1), (3, 4)]
);
unrolled!(
    jacobi_6,
    SCHEDULE_6,
    6,
    [(0, 5), (1, 4), (2, 3)],
    [(0, 4), (3, 5), (1, 2)],
    [(0, 3), (2, 4), (1, 5)],
    [(0, 2), (1, 3), (4, 5)],
    [(0, 1), (2, 5), (3, 4)]
);
unrolled!(
    jacobi_7,
    SCHEDULE_7,
    7,
    [(1, 6), (2, 5), (3, 4)],
    [(0, 6), (1, 4), (2, 3)],
    [(0, 5), (4, 6), (1, 2)],
    [(0, 4), (3, 5), (2, 6)],
    [(0, 3), (2, 4), (1, 5)],
    [(0, 2), (1, 3), (5, 6)],
    [(0, 1), (3, 6), (4, 5)]
);
unrolled!(
    jacobi_8,
    SCHEDULE_8,
    8,
    [(0, 7), (1, 6), (2, 5), (3, 4)],
    [(0, 6), (5, 7), (1, 4), (2, 3)],
    [(0, 5), (4, 6), (3, 7), (1, 2)],
    [(0, 4), (3, 5), (2, 6), (1, 7)],
    [(0, 3), (2, 4), (1, 5), (6, 7)],
    [(0, 2), (1, 3), (4, 7), (5, 6)],
    [(0, 1), (2, 7), (3, 6), (4, 5)]
);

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
    fn a_two_by_two_matrix_has_its_eigenvalues() {
        let mut jacobi = super::Jacobi::new(2);
        jacobi.decompose(&[2.0, 1.0, 1.0, 2.0]).unwrap(); // column-major [[2, 1], [1, 2]]
        let mut values: Vec<f64> = jacobi.eigenvalues().collect();
        values.sort_by(f64::total_cmp);
        assert!((values[0] - 1.0).abs() < 1e-15 && (values[1] - 3.0).abs() < 1e-15);
    }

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
    use nalgebra::{DMatrix, DVector};

    fn symmetric_eigen(a: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let mut j = Jacobi::new(a.nrows());
        j.decompose(a.as_slice()).unwrap();
        (
            DVector::from_iterator(a.nrows(), j.eigenvalues()),
            DMatrix::from_column_slice(a.nrows(), a.nrows(), j.eigenvectors()),
        )
    }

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
    fn the_unrolled_schedules_are_the_round_robin_ones() {
        let schedules = [
            SCHEDULE_2, SCHEDULE_3, SCHEDULE_4, SCHEDULE_5, SCHEDULE_6, SCHEDULE_7, SCHEDULE_8,
        ];
        for (n, s) in (2..).zip(schedules) {
            let s: Vec<Vec<(usize, usize)>> = s.iter().map(|r| r.to_vec()).collect();
            assert_eq!(s, round_robin(n), "n = {n}");
        }
    }

    /// Symmetric matrices of size `n`: covariance-like (full rank and rank
    /// deficient), indefinite, with a repeated eigenvalue and tiny entries,
    /// a few ulps asymmetric, zero, diagonal, with an infinity and with a NaN.
    fn cases(n: usize, next: &mut impl FnMut() -> f64) -> Vec<DMatrix<f64>> {
        let mut out = Vec::new();
        for case in 0..40 {
            let b = DMatrix::from_fn(n, n, |_, _| next());
            out.push(match case % 8 {
                0 => &b * b.transpose(),
                1 => {
                    let c = b.columns(0, n.div_ceil(2)).into_owned();
                    &c * c.transpose()
                }
                2 => &b + b.transpose(),
                3 => DMatrix::identity(n, n) * 0.05 + &b * b.transpose() * 1e-9,
                4 => {
                    let mut a = &b * b.transpose();
                    a[(0, n - 1)] *= 1.0 + f64::EPSILON;
                    a
                }
                5 => DMatrix::zeros(n, n),
                6 => DMatrix::from_diagonal(&b.column(0).into_owned()),
                _ => {
                    let mut a = &b * b.transpose();
                    a[(n - 1, 0)] = if case % 16 == 7 { f64::INFINITY } else { f64::NAN };
                    a
                }
            });
        }
        out
    }

    #[test]
    fn the_unrolled_solvers_give_the_general_solvers_numbers_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        for n in 1..=10 {
            for (case, a) in cases(n, &mut next).iter().enumerate() {
                let mut general = Jacobi::new(n);
                general.decompose_general(a.as_slice());
                let mut jacobi = Jacobi::new(n);
                jacobi.decompose(a.as_slice()).unwrap();
                assert_eq!(bits(&jacobi.m), bits(&general.m), "n = {n}, case {case}: values");
                assert_eq!(bits(&jacobi.v), bits(&general.v), "n = {n}, case {case}: vectors");
            }
        }
    }

    #[test]
    fn a_matrix_of_another_size_is_refused() {
        let mut jacobi = Jacobi::new(3);
        let e = jacobi.decompose(&[1.0; 4]).unwrap_err();
        assert!(e.to_string().contains("4 entries for a solver of 3 x 3"), "{e}");
    }

    #[test]
    fn jacobi_of_a_diagonal_matrix_is_the_diagonal() {
        let a = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 0.5, 2.0]));
        let (values, vectors) = symmetric_eigen(&a);
        assert_eq!(values.as_slice(), &[3.0, 0.5, 2.0]);
        assert_eq!(vectors, DMatrix::identity(3, 3));
    }
}
