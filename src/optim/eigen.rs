//! The symmetric eigen-decomposition the covariance bounds need, without
//! allocating: cyclic Jacobi rotations on [`LANES`] matrices at once
//! ([`EigenSolver`]).
//!
//! The covariances here are tiny (`B x B`, `B = 5` in the paper), and one
//! update decomposes one per joint, every update: 600 per session. One
//! matrix alone leaves the processor waiting: every rotation's angle needs
//! a division and two square roots, and the next rotation needs the
//! angle. So the joints' matrices are decomposed in lockstep, four at a
//! time, each number of the working matrices an array of four lanes: every
//! step does the same arithmetic on four independent matrices, which the
//! compiler turns into vector instructions and the processor overlaps. A
//! lane whose pair is already negligible rotates by the identity (an exact
//! no-op); the sweeps go on until no lane has a pair left to rotate (five
//! to seven sweeps on a paper session's covariances), each sweep in the
//! rounds of a round-robin tournament, whose disjoint pairs' angles are
//! computed together. Padding lanes hold the identity, which needs no
//! rotation.
//!
//! Before this, pdff decomposed one matrix at a time, first by cyclic
//! Jacobi and then by Householder reduction and implicit QR steps (a third
//! of Jacobi's instructions, but as slow per matrix because its rotations
//! form one chain); the guide's *Speed and memory* chapter has the numbers.
//! Each lane is scaled by a power of two to a largest entry near 1
//! first, so no square overflows; eigenvalues are accurate to a few ulps of the matrix's norm
//! and the eigenvectors orthonormal to about `1e-15` (tested).

use crate::error::ParameterError;

/// How many matrices [`EigenSolver`] decomposes together.
pub const LANES: usize = 4;

/// An off-diagonal entry is rotated away unless it is at most this times
/// the geometric mean of its two diagonal entries, or this in absolute
/// terms (after the lane is scaled to a largest entry in `[1, 2)`): far
/// below what the bounds and the sampling resolve.
const NEGLIGIBLE: f64 = 1e-16;

/// Eigen-decomposition of symmetric `n x n` matrices, [`LANES`] at a time,
/// in buffers allocated once by [`EigenSolver::new`] (`decompose` of the
/// column-major `[2, 1, 1, 2]` gives the eigenvalues 1 and 3: a unit test).
#[derive(Debug, Clone, PartialEq)]
pub struct EigenSolver {
    n: usize,
    /// The eigenvalues of each lane's last matrix, lane after lane.
    values: Vec<f64>,
    /// The eigenvectors of each lane's last matrix (the columns of a
    /// column-major matrix), lane after lane.
    vectors: Vec<f64>,
    /// Working matrices of sizes above 8 (entry `i + j n`, four lanes each).
    m: Vec<[f64; LANES]>,
    v: Vec<[f64; LANES]>,
}

impl EigenSolver {
    /// A solver for `n x n` matrices.
    pub fn new(n: usize) -> Self {
        let large = if n > 8 { n * n } else { 0 };
        Self {
            n,
            values: vec![0.0; LANES * n],
            vectors: vec![0.0; LANES * n * n],
            m: vec![[0.0; LANES]; large],
            v: vec![[0.0; LANES]; large],
        }
    }

    /// The size of the matrices it decomposes.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// The eigenvalues of the last matrix given to [`EigenSolver::decompose`],
    /// in the order of the columns of [`EigenSolver::eigenvectors`] (not
    /// sorted).
    pub fn eigenvalues(&self) -> &[f64] {
        self.values_of(0)
    }

    /// The eigenvectors of the last matrix given to
    /// [`EigenSolver::decompose`]: the columns of a column-major `n x n`
    /// matrix `V`, with `a = V diag(values) V'`.
    pub fn eigenvectors(&self) -> &[f64] {
        self.vectors_of(0)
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
        self.decompose_batch_sized(&[a]);
        Ok(())
    }

    /// The eigenvalues of matrix `lane` of the last
    /// [`EigenSolver::decompose_batch`] (empty for a lane beyond [`LANES`]).
    pub fn values_of(&self, lane: usize) -> &[f64] {
        self.values.get(lane * self.n..(lane + 1) * self.n).unwrap_or(&[])
    }

    /// The eigenvectors of matrix `lane` of the last
    /// [`EigenSolver::decompose_batch`], column-major (empty for a lane
    /// beyond [`LANES`]).
    pub fn vectors_of(&self, lane: usize) -> &[f64] {
        let nn = self.n * self.n;
        self.vectors.get(lane * nn..(lane + 1) * nn).unwrap_or(&[])
    }

    /// Decomposes up to [`LANES`] matrices together (each as in
    /// [`EigenSolver::decompose`]): matrix `l`'s eigenvalues and
    /// eigenvectors are then [`EigenSolver::values_of`]`(l)` and
    /// [`EigenSolver::vectors_of`]`(l)`. Refuses more than [`LANES`]
    /// matrices or one of another size.
    pub fn decompose_batch(&mut self, matrices: &[&[f64]]) -> Result<(), ParameterError> {
        if matrices.len() > LANES {
            return Err(ParameterError::new(
                "matrices",
                matrices.len(),
                "at most 4 (LANES) matrices at once",
            ));
        }
        if let Some(a) = matrices.iter().find(|a| a.len() != self.n * self.n) {
            return Err(ParameterError::new(
                "matrix",
                format!("{} entries for a solver of {} x {}", a.len(), self.n, self.n),
                "must have n x n entries (column-major)",
            ));
        }
        self.decompose_batch_sized(matrices);
        Ok(())
    }

    /// [`EigenSolver::decompose_batch`] without the checks: the optimizer's
    /// inner loop.
    ///
    /// # Panics
    /// If there are more than [`LANES`] matrices or one does not have
    /// `n x n` entries.
    pub(crate) fn decompose_batch_sized(&mut self, matrices: &[&[f64]]) {
        let out = Out {
            values: &mut self.values,
            vectors: &mut self.vectors,
        };
        match self.n {
            0 => {}
            1 => {
                for (l, a) in matrices.iter().enumerate() {
                    out.values[l] = a[0];
                    out.vectors[l] = 1.0;
                }
            }
            2 => on_stack::<2, 4>(matrices, out),
            3 => on_stack::<3, 9>(matrices, out),
            4 => on_stack::<4, 16>(matrices, out),
            5 => on_stack::<5, 25>(matrices, out),
            6 => on_stack::<6, 36>(matrices, out),
            7 => on_stack::<7, 49>(matrices, out),
            8 => on_stack::<8, 64>(matrices, out),
            n => lockstep(n, matrices, &mut self.m, &mut self.v, out),
        }
    }
}

/// Where a batch's eigenvalues and eigenvectors go, lane after lane.
struct Out<'o> {
    values: &'o mut [f64],
    vectors: &'o mut [f64],
}

/// [`lockstep`] for a size `N` (`NN = N * N`) known at compile time, on
/// stack arrays.
fn on_stack<const N: usize, const NN: usize>(matrices: &[&[f64]], out: Out<'_>) {
    let (mut m, mut v) = ([[0.0; LANES]; NN], [[0.0; LANES]; NN]);
    lockstep(N, matrices, &mut m, &mut v, out);
}

/// Cyclic Jacobi on the symmetric parts of `matrices` (each `n x n`,
/// column-major), one per lane, in the working matrices `m` and `v`
/// (entry `i + j n`, all lanes); unused lanes hold the identity.
#[inline(always)]
fn lockstep(n: usize, matrices: &[&[f64]], m: &mut [[f64; LANES]], v: &mut [[f64; LANES]], out: Out<'_>) {
    let (m, v) = (&mut m[..n * n], &mut v[..n * n]);
    let mut scale = [0.0f64; LANES];
    let mut finite = [true; LANES];
    for j in 0..n {
        for i in 0..n {
            for l in 0..LANES {
                let x = match matrices.get(l) {
                    Some(a) if i == j => a[i + j * n],
                    Some(a) => 0.5 * (a[i + j * n] + a[j + i * n]),
                    None => f64::from(u8::from(i == j)),
                };
                m[i + j * n][l] = x;
                scale[l] = scale[l].max(x.abs());
                finite[l] &= x.is_finite();
                v[i + j * n][l] = f64::from(u8::from(i == j));
            }
        }
    }
    // A lane that is zero or not finite is left as it is (and rotates by
    // the identity); the others are divided by the power of two at or
    // below their largest entry (exactly, so that a diagonal matrix keeps
    // its numbers).
    let mut live = [false; LANES];
    let (mut inverse, mut back) = ([1.0f64; LANES], [1.0f64; LANES]);
    for l in 0..LANES {
        live[l] = scale[l] != 0.0 && finite[l];
        if live[l] {
            let exponent = scale[l].log2().floor() as i32;
            inverse[l] = 2f64.powi(-exponent);
            back[l] = 2f64.powi(exponent);
        }
    }
    for x in m.iter_mut() {
        for l in 0..LANES {
            x[l] *= inverse[l];
        }
    }
    // Each sweep visits every pair once, in the rounds of a round-robin
    // tournament (Brent and Luk): the pairs of a round are disjoint, so
    // their rotations commute and their angles, computed from the same
    // matrix, do not wait for one another.
    let players = n + n % 2;
    for _sweep in 0..64 {
        let mut rotated = false;
        for round in 0..players - 1 {
            let seat = |i: usize| {
                if i == 0 {
                    0
                } else {
                    (i - 1 + (players - 1) - round) % (players - 1) + 1
                }
            };
            let mut group = [(0, 0, Rotation::IDENTITY); GROUP];
            let mut len = 0;
            for i in 0..players / 2 {
                let (a, b) = (seat(i), seat(players - 1 - i));
                if a >= n || b >= n {
                    continue; // the bye of an odd size
                }
                let (p, q) = (a.min(b), a.max(b));
                let r = angle(n, m, p, q, &live);
                rotated |= r.any;
                group[len] = (p, q, r);
                len += 1;
                if len == GROUP {
                    for &(p, q, r) in &group {
                        apply(n, m, v, p, q, &r);
                    }
                    len = 0;
                }
            }
            for &(p, q, r) in &group[..len] {
                apply(n, m, v, p, q, &r);
            }
        }
        if !rotated {
            break;
        }
    }
    let nn = n * n;
    for l in 0..matrices.len() {
        for i in 0..n {
            out.values[l * n + i] = m[i + i * n][l] * back[l];
        }
        for (o, x) in out.vectors[l * nn..(l + 1) * nn].iter_mut().zip(v.iter()) {
            *o = x[l];
        }
    }
}

/// How many rotations of a round have their angles computed together.
const GROUP: usize = 4;

/// One rotation per lane: `t = tan`, `c = cos`, `s = sin` of its angle;
/// `any`: whether some lane rotates by more than the identity.
#[derive(Clone, Copy)]
struct Rotation {
    t: [f64; LANES],
    c: [f64; LANES],
    s: [f64; LANES],
    any: bool,
}

impl Rotation {
    const IDENTITY: Rotation = Rotation {
        t: [0.0; LANES],
        c: [1.0; LANES],
        s: [0.0; LANES],
        any: false,
    };
}

/// The rotation of pair `(p, q)` in every lane that zeroes entry `(p, q)`
/// (Golub and Van Loan, section 8.5); a lane whose entry is negligible (or
/// that is not live) gets the identity, which only sets the entry to zero.
#[inline(always)]
fn angle(n: usize, m: &[[f64; LANES]], p: usize, q: usize, live: &[bool; LANES]) -> Rotation {
    let mut r = Rotation::IDENTITY;
    let (app, aqq, apq) = (m[p + p * n], m[q + q * n], m[p + q * n]);
    for l in 0..LANES {
        // Branch-free, so that the lanes become vector instructions.
        let square = apq[l] * apq[l];
        let small = (square <= NEGLIGIBLE * NEGLIGIBLE * (app[l] * aqq[l]).abs())
            | (apq[l].abs() <= NEGLIGIBLE)
            | !live[l];
        let theta = (aqq[l] - app[l]) / (2.0 * apq[l]);
        // t = sign(theta) / (|theta| + sqrt(theta^2 + 1)), which is 1 for
        // theta = 0; theta^2 may overflow, which gives t = 0 (the entry is
        // negligible then).
        let t = 1f64.copysign(theta) / (theta.abs() + (theta * theta + 1.0).sqrt());
        r.t[l] = if small { 0.0 } else { t };
        r.any |= !small;
    }
    for l in 0..LANES {
        r.c[l] = 1.0 / (r.t[l] * r.t[l] + 1.0).sqrt();
        r.s[l] = r.t[l] * r.c[l];
    }
    r
}

/// Applies the rotation `r` of pair `(p, q)` to the matrices (both
/// triangles) and the eigenvectors, in every lane.
#[inline(always)]
fn apply(n: usize, m: &mut [[f64; LANES]], v: &mut [[f64; LANES]], p: usize, q: usize, r: &Rotation) {
    let Rotation { t, c, s, .. } = r;
    let (app, aqq, apq) = (m[p + p * n], m[q + q * n], m[p + q * n]);
    for k in 0..n {
        if k == p || k == q {
            continue;
        }
        let (mkp, mkq) = (m[k + p * n], m[k + q * n]);
        let (mut np, mut nq) = ([0.0; LANES], [0.0; LANES]);
        for l in 0..LANES {
            np[l] = c[l] * mkp[l] - s[l] * mkq[l];
            nq[l] = s[l] * mkp[l] + c[l] * mkq[l];
        }
        m[k + p * n] = np;
        m[p + k * n] = np;
        m[k + q * n] = nq;
        m[q + k * n] = nq;
    }
    let (mut new_p, mut new_q) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        new_p[l] = app[l] - t[l] * apq[l];
        new_q[l] = aqq[l] + t[l] * apq[l];
    }
    m[p + p * n] = new_p;
    m[q + q * n] = new_q;
    m[p + q * n] = [0.0; LANES];
    m[q + p * n] = [0.0; LANES];
    for i in 0..n {
        let (a, b) = (v[i + p * n], v[i + q * n]);
        let (mut x, mut y) = ([0.0; LANES], [0.0; LANES]);
        for l in 0..LANES {
            x[l] = c[l] * a[l] - s[l] * b[l];
            y[l] = s[l] * a[l] + c[l] * b[l];
        }
        v[i + p * n] = x;
        v[i + q * n] = y;
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector};

    use super::*;

    fn decomposed(a: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let n = a.nrows();
        let mut s = EigenSolver::new(n);
        s.decompose(a.as_slice()).unwrap();
        (
            DVector::from_column_slice(s.eigenvalues()),
            DMatrix::from_column_slice(n, n, s.eigenvectors()),
        )
    }

    #[test]
    fn a_two_by_two_matrix_has_its_eigenvalues() {
        let mut s = EigenSolver::new(2);
        s.decompose(&[2.0, 1.0, 1.0, 2.0]).unwrap(); // column-major [[2, 1], [1, 2]]
        let mut values = s.eigenvalues().to_vec();
        values.sort_by(f64::total_cmp);
        assert!((values[0] - 1.0).abs() < 1e-15 && (values[1] - 3.0).abs() < 1e-15);
    }

    /// Symmetric matrices of size `n`: covariance-like (full rank and rank
    /// deficient), indefinite, with a repeated eigenvalue and tiny entries,
    /// a few ulps asymmetric, diagonal, tridiagonal, and with entries of
    /// very different sizes.
    fn cases(n: usize, next: &mut impl FnMut() -> f64) -> Vec<DMatrix<f64>> {
        let mut out = Vec::new();
        for case in 0..48 {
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
                5 => DMatrix::from_diagonal(&b.column(0).into_owned()),
                6 => DMatrix::from_fn(n, n, |i, j| {
                    if i.abs_diff(j) <= 1 {
                        b[(i.min(j), i.max(j))]
                    } else {
                        0.0
                    }
                }),
                _ => {
                    let s = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 10f64.powi(i as i32 - 3)));
                    &s * (&b * b.transpose()) * &s
                }
            });
        }
        out
    }

    /// `a` rebuilt from its decomposition, against its symmetric part; the
    /// vectors' orthonormality; the eigenvalues against nalgebra's.
    fn check(a: &DMatrix<f64>, values: &[f64], vectors: &[f64], what: &str) {
        let n = a.nrows();
        let sym = (a + a.transpose()) * 0.5;
        let (values, vectors) = (
            DVector::from_column_slice(values),
            DMatrix::from_column_slice(n, n, vectors),
        );
        let norm = sym.abs().max().max(f64::MIN_POSITIVE);
        let rebuilt = &vectors * DMatrix::from_diagonal(&values) * vectors.transpose();
        let err = (rebuilt - &sym).abs().max() / norm;
        assert!(err < 1e-14, "{what}: reconstruction {err:e}");
        let ortho = (vectors.transpose() * &vectors - DMatrix::identity(n, n))
            .abs()
            .max();
        assert!(ortho < 1e-14, "{what}: orthogonality {ortho:e}");
        let mut ours = values.as_slice().to_vec();
        let mut theirs = nalgebra::SymmetricEigen::new(sym.clone())
            .eigenvalues
            .as_slice()
            .to_vec();
        ours.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        for (x, y) in ours.iter().zip(&theirs) {
            assert!((x - y).abs() <= 1e-14 * norm, "{what}: {x} vs {y}");
        }
    }

    #[test]
    fn every_size_reconstructs_its_matrix_with_orthonormal_vectors_and_nalgebras_eigenvalues() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in 1..=11 {
            let all = cases(n, &mut next);
            // One at a time, and in batches of every size up to LANES.
            for (case, a) in all.iter().enumerate() {
                let (values, vectors) = decomposed(a);
                check(
                    a,
                    values.as_slice(),
                    vectors.as_slice(),
                    &format!("n = {n}, case {case}"),
                );
            }
            let mut solver = EigenSolver::new(n);
            for (b, batch) in all.chunks(3).chain(all.chunks(LANES)).enumerate() {
                let slices: Vec<&[f64]> = batch.iter().map(|a| a.as_slice()).collect();
                solver.decompose_batch(&slices).unwrap();
                for (l, a) in batch.iter().enumerate() {
                    let what = format!("n = {n}, batch {b}, lane {l}");
                    check(a, solver.values_of(l), solver.vectors_of(l), &what);
                }
            }
        }
    }

    #[test]
    fn a_lane_gives_the_same_numbers_whatever_its_neighbours() {
        let b = DMatrix::from_fn(5, 5, |i, j| ((i * 5 + j) as f64 * 0.37).sin());
        let a = &b * b.transpose();
        let other = DMatrix::from_fn(5, 5, |i, j| (i + j) as f64);
        let mut alone = EigenSolver::new(5);
        alone.decompose(a.as_slice()).unwrap();
        let mut together = EigenSolver::new(5);
        together
            .decompose_batch(&[other.as_slice(), a.as_slice(), other.as_slice()])
            .unwrap();
        // More sweeps for the neighbours' sake only rotate by the identity.
        assert_eq!(alone.eigenvalues(), together.values_of(1));
        assert_eq!(alone.eigenvectors(), together.vectors_of(1));
    }

    #[test]
    fn huge_and_tiny_matrices_are_decomposed_without_overflow() {
        for scale in [1e300, 1e-300] {
            let a = [2.0 * scale, scale, scale, 2.0 * scale];
            let mut s = EigenSolver::new(2);
            s.decompose(&a).unwrap();
            let mut values = s.eigenvalues().to_vec();
            values.sort_by(f64::total_cmp);
            assert!((values[0] / scale - 1.0).abs() < 1e-14, "{values:?}");
            assert!((values[1] / scale - 3.0).abs() < 1e-14, "{values:?}");
        }
    }

    #[test]
    fn zero_and_non_finite_matrices_are_left_as_they_are() {
        let mut s = EigenSolver::new(3);
        s.decompose(&[0.0; 9]).unwrap();
        assert_eq!(s.eigenvalues(), &[0.0; 3]);
        let mut a = [1.0, 0.5, 0.0, 0.5, 2.0, 0.0, 0.0, 0.0, f64::NAN];
        s.decompose(&a).unwrap();
        assert_eq!(&s.eigenvalues()[..2], &[1.0, 2.0]);
        assert!(s.eigenvalues()[2].is_nan());
        assert_eq!(s.eigenvectors(), &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        a[8] = f64::INFINITY;
        s.decompose(&a).unwrap();
        assert_eq!(s.eigenvalues()[2], f64::INFINITY);
    }

    #[test]
    fn a_matrix_of_another_size_or_too_many_matrices_are_refused() {
        let mut s = EigenSolver::new(3);
        let e = s.decompose(&[1.0; 4]).unwrap_err();
        assert!(e.to_string().contains("4 entries for a solver of 3 x 3"), "{e}");
        let (nine, four): (&[f64], &[f64]) = (&[1.0; 9], &[1.0; 4]);
        let e = s.decompose_batch(&[nine, four]).unwrap_err();
        assert!(e.to_string().contains("4 entries for a solver of 3 x 3"), "{e}");
        let e = s.decompose_batch(&[nine; LANES + 1]).unwrap_err();
        assert!(e.to_string().contains("at most 4"), "{e}");
        assert!(s.values_of(LANES).is_empty() && s.vectors_of(LANES).is_empty());
    }

    #[test]
    fn a_diagonal_matrix_is_its_own_decomposition() {
        let a = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 0.5, 2.0]));
        let (values, vectors) = decomposed(&a);
        assert_eq!(values.as_slice(), &[3.0, 0.5, 2.0]);
        assert_eq!(vectors, DMatrix::identity(3, 3));
    }
}
