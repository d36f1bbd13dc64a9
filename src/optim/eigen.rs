//! The symmetric eigen-decomposition the covariance bounds need, without
//! allocating: Householder reduction to tridiagonal form, then implicit QR
//! steps with Wilkinson shifts ([`EigenSolver`]).
//!
//! The covariances here are tiny (`B x B`, `B = 5` in the paper), and one
//! update decomposes one per joint, every update: 600 per session. The
//! reduction takes `B - 2` reflections; the QR steps then converge
//! cubically, about two per eigenvalue, each a chain of `B` plane
//! rotations: about 5.8 k instructions per matrix against the 7.6 k of
//! the cyclic Jacobi it replaced, which needs five to six sweeps of ten
//! rotations on these matrices (callgrind, on a paper session's
//! covariances; in time per matrix the two are about equal, since every
//! rotation of a QR step waits for the one before; the guide's *Speed and
//! memory* chapter has the numbers). One algorithm serves every size: sizes 2 to
//! 8 run it on stack arrays of their size, so that the compiler sees the
//! size as a constant, and other sizes on the solver's own buffers. The
//! optimizer hands the solver two joints' covariances at a time
//! (`decompose_many_sized`), whose QR steps then alternate: the same
//! numbers as one at a time, and about a tenth less time, because one
//! matrix's rotations run while the other's wait.
//! Eigenvalues are accurate to a few ulps of the matrix's norm and the
//! eigenvectors orthonormal to about `1e-15` (tested).

use crate::error::ParameterError;

/// How many matrices [`EigenSolver::decompose_many_sized`] takes: the QR
/// steps of that many run interleaved (two: `two_on_stack`).
pub(crate) const INTERLEAVED: usize = 2;

/// Eigen-decomposition of symmetric `n x n` matrices, in buffers allocated
/// once by [`EigenSolver::new`] (`decompose` of the column-major `[2, 1, 1,
/// 2]` gives the eigenvalues 1 and 3: a unit test).
#[derive(Debug, Clone, PartialEq)]
pub struct EigenSolver {
    n: usize,
    /// The eigenvalues of the last matrix (in the order of the columns of
    /// `q`); after [`EigenSolver::decompose_many_sized`], of each of its
    /// [`INTERLEAVED`] matrices in turn.
    d: Vec<f64>,
    /// The eigenvectors, in the columns of a column-major matrix (as `d`,
    /// one matrix after another).
    q: Vec<f64>,
    /// Scratch of sizes above 8: the working matrix, the off-diagonal and
    /// two vectors of the reduction.
    a: Vec<f64>,
    e: Vec<f64>,
    v: Vec<f64>,
    p: Vec<f64>,
}

impl EigenSolver {
    /// A solver for `n x n` matrices.
    pub fn new(n: usize) -> Self {
        let large = if n > 8 { n } else { 0 };
        Self {
            n,
            d: vec![0.0; INTERLEAVED * n],
            q: vec![0.0; INTERLEAVED * n * n],
            a: vec![0.0; large * large],
            e: vec![0.0; large],
            v: vec![0.0; large],
            p: vec![0.0; large],
        }
    }

    /// The size of the matrices it decomposes.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// The eigenvalues of the last decomposed matrix, in the order of
    /// the columns of [`EigenSolver::eigenvectors`] (not sorted).
    pub fn eigenvalues(&self) -> &[f64] {
        &self.d[..self.n]
    }

    /// The eigenvectors of the last decomposed matrix: the columns of a
    /// column-major `n x n` matrix `V`, with `a = V diag(values) V'`.
    pub fn eigenvectors(&self) -> &[f64] {
        &self.q[..self.n * self.n]
    }

    /// The eigenvalues and eigenvectors of matrix `i` of the last
    /// [`EigenSolver::decompose_many_sized`] (`i = 0`: the same as
    /// [`EigenSolver::eigenvalues`] and [`EigenSolver::eigenvectors`]).
    ///
    /// # Panics
    /// If `i >= INTERLEAVED`.
    pub(crate) fn result(&self, i: usize) -> (&[f64], &[f64]) {
        let n = self.n;
        (&self.d[i * n..(i + 1) * n], &self.q[i * n * n..(i + 1) * n * n])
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

    /// [`EigenSolver::decompose`] without checking the size: the
    /// optimizer's inner loop.
    ///
    /// # Panics
    /// If `a` does not have `n x n` entries.
    pub(crate) fn decompose_sized(&mut self, a: &[f64]) {
        let n = self.n;
        let (d, q) = (&mut self.d[..n], &mut self.q[..n * n]);
        match n {
            0 => {}
            1 => {
                d[0] = a[0];
                q[0] = 1.0;
            }
            2 => on_stack::<2, 4>(a, d, q),
            3 => on_stack::<3, 9>(a, d, q),
            4 => on_stack::<4, 16>(a, d, q),
            5 => on_stack::<5, 25>(a, d, q),
            6 => on_stack::<6, 36>(a, d, q),
            7 => on_stack::<7, 49>(a, d, q),
            8 => on_stack::<8, 64>(a, d, q),
            n => {
                let work = Work {
                    a: &mut self.a,
                    e: &mut self.e,
                    v: &mut self.v,
                    p: &mut self.p,
                };
                decompose_into(n, a, work, d, q);
            }
        }
    }

    /// Decomposes [`INTERLEAVED`] matrices, each exactly as
    /// [`EigenSolver::decompose_sized`] would, but with their QR steps
    /// interleaved (sizes 2 to 8; other sizes one after the other): matrix
    /// `i`'s results are then [`EigenSolver::result`]`(i)`.
    ///
    /// # Panics
    /// If a matrix does not have `n x n` entries.
    pub(crate) fn decompose_many_sized(&mut self, a: [&[f64]; INTERLEAVED]) {
        let (d, q) = (&mut self.d[..], &mut self.q[..]);
        match self.n {
            2 => two_on_stack::<2, 4>(a, d, q),
            3 => two_on_stack::<3, 9>(a, d, q),
            4 => two_on_stack::<4, 16>(a, d, q),
            5 => two_on_stack::<5, 25>(a, d, q),
            6 => two_on_stack::<6, 36>(a, d, q),
            7 => two_on_stack::<7, 49>(a, d, q),
            8 => two_on_stack::<8, 64>(a, d, q),
            n => {
                // One after the other, the last first, each moved into
                // its slot.
                for (i, m) in a.iter().enumerate().rev() {
                    self.decompose_sized(m);
                    self.d.copy_within(..n, i * n);
                    self.q.copy_within(..n * n, i * n * n);
                }
            }
        }
    }
}

/// The scratch of one decomposition: the working matrix (column-major),
/// the off-diagonal and the reduction's two vectors.
struct Work<'w> {
    a: &'w mut [f64],
    e: &'w mut [f64],
    v: &'w mut [f64],
    p: &'w mut [f64],
}

/// [`decompose_into`] for a size `N` (`NN = N * N`) known at compile time,
/// on stack arrays.
fn on_stack<const N: usize, const NN: usize>(a: &[f64], d: &mut [f64], q: &mut [f64]) {
    let (mut m, mut e, mut v, mut p) = ([0.0; NN], [0.0; N], [0.0; N], [0.0; N]);
    let work = Work {
        a: &mut m,
        e: &mut e,
        v: &mut v,
        p: &mut p,
    };
    decompose_into(N, a, work, d, q);
}

/// [`on_stack`] for two matrices at once: both are reduced, then their QR
/// steps alternate, one sweep of each per round, so that the processor
/// works on one matrix's chain of rotations while the other's waits for
/// its divisions and square roots. Every number is the one [`on_stack`]
/// gives for each matrix alone. `d` and `q` hold the two results, one
/// after the other. (Three at a time were no faster; the two are kept in
/// locals rather than an array of `M`, which the compiler kept in memory:
/// 14 % more instructions.)
fn two_on_stack<const N: usize, const NN: usize>(a: [&[f64]; 2], d: &mut [f64], q: &mut [f64]) {
    let (d0, d1) = d.split_at_mut(N);
    let (q0, q1) = q.split_at_mut(NN);
    let (d0, d1, q0, q1) = (&mut d0[..N], &mut d1[..N], &mut q0[..NN], &mut q1[..NN]);
    let (mut m0, mut e0, mut m1, mut e1) = ([0.0; NN], [0.0; N], [0.0; NN], [0.0; N]);
    let (mut v, mut p) = ([0.0; N], [0.0; N]);
    let mut work = |m: &mut [f64], e: &mut [f64], a: &[f64], d: &mut [f64], q: &mut [f64]| {
        let work = Work {
            a: m,
            e,
            v: &mut v,
            p: &mut p,
        };
        reduce(N, a, work, d, q)
    };
    let scale0 = work(&mut m0, &mut e0, a[0], d0, q0);
    let scale1 = work(&mut m1, &mut e1, a[1], d1, q1);
    let mut first = Sweeps::new(N, d0, &mut e0, q0, scale0);
    let mut second = Sweeps::new(N, d1, &mut e1, q1, scale1);
    loop {
        let more0 = first.sweep();
        let more1 = second.sweep();
        if !(more0 || more1) {
            break;
        }
    }
    first.finish();
    second.finish();
}

/// The decomposition of the symmetric part of `a` (`n x n`, column-major)
/// into the eigenvalues `d` and the eigenvectors `q` (column-major).
#[inline(always)]
fn decompose_into(n: usize, a: &[f64], w: Work<'_>, d: &mut [f64], q: &mut [f64]) {
    let (d, q) = (&mut d[..n], &mut q[..n * n]);
    let Work { a: m, e, v, p } = w;
    let e = &mut e[..n];
    let scale = reduce(n, a, Work { a: m, e, v, p }, d, q);
    let mut sweeps = Sweeps::new(n, d, e, q, scale);
    while sweeps.sweep() {}
    sweeps.finish();
}

/// The first half of a decomposition: copies the symmetric part of `a`
/// into the working matrix, divides it by its largest entry (so that no
/// square overflows or underflows) and reduces it to tridiagonal form,
/// leaving the diagonal in `d`, the off-diagonal in the work's `e` and the
/// reflections in `q`. Returns the scale, or `None` for a matrix that is
/// zero or not finite: then `d` is its diagonal and `q` the identity.
#[inline(always)]
fn reduce(n: usize, a: &[f64], w: Work<'_>, d: &mut [f64], q: &mut [f64]) -> Option<f64> {
    let Work { a: m, e, v, p } = w;
    let (m, e, v, p) = (&mut m[..n * n], &mut e[..n], &mut v[..n], &mut p[..n]);
    let (a, d, q) = (&a[..n * n], &mut d[..n], &mut q[..n * n]);
    for j in 0..n {
        for i in 0..n {
            m[i + j * n] = if i == j {
                a[i + j * n]
            } else {
                0.5 * (a[i + j * n] + a[j + i * n])
            };
        }
    }
    q.fill(0.0);
    for i in 0..n {
        q[i + i * n] = 1.0;
    }
    let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        for i in 0..n {
            d[i] = m[i + i * n];
        }
        return None;
    }
    let inverse = 1.0 / scale;
    for x in m.iter_mut() {
        *x *= inverse;
    }
    tridiagonalise(n, m, q, e, v, p);
    for i in 0..n {
        d[i] = m[i + i * n];
    }
    Some(scale)
}

/// Householder reduction of the symmetric `m` (`n x n`, column-major) to
/// tridiagonal form `Q' m Q`: leaves the diagonal in `m`'s diagonal, the
/// off-diagonal in `e` (`e[k]` between `k` and `k + 1`; `e[n - 1] = 0`)
/// and multiplies `q` by `Q` from the right. For each column `k`, the
/// reflection `H = I - beta v v'` maps the part below the subdiagonal to
/// zero; `v` and `p` are scratch.
#[inline(always)]
fn tridiagonalise(n: usize, m: &mut [f64], q: &mut [f64], e: &mut [f64], v: &mut [f64], p: &mut [f64]) {
    e.fill(0.0);
    for k in 0..n.saturating_sub(2) {
        let x0 = m[(k + 1) + k * n];
        let mut below = 0.0;
        for i in k + 2..n {
            below += m[i + k * n] * m[i + k * n];
        }
        if below == 0.0 {
            e[k] = x0;
            continue;
        }
        let norm = (x0 * x0 + below).sqrt();
        let alpha = if x0 > 0.0 { -norm } else { norm };
        v[k + 1] = x0 - alpha;
        for i in k + 2..n {
            v[i] = m[i + k * n];
        }
        let beta = 2.0 / (v[k + 1] * v[k + 1] + below);
        e[k] = alpha;
        // p = beta M22 v, then q = p - (beta v'p / 2) v (into p), then
        // M22 -= v q' + q v'.
        let mut vp = 0.0;
        for i in k + 1..n {
            let mut s = 0.0;
            for j in k + 1..n {
                s += m[i + j * n] * v[j];
            }
            p[i] = beta * s;
            vp += v[i] * p[i];
        }
        let half = 0.5 * beta * vp;
        for i in k + 1..n {
            p[i] -= half * v[i];
        }
        for j in k + 1..n {
            for i in k + 1..n {
                m[i + j * n] -= v[i] * p[j] + p[i] * v[j];
            }
        }
        // Q <- Q H, row by row.
        for r in 0..n {
            let mut s = 0.0;
            for j in k + 1..n {
                s += q[r + j * n] * v[j];
            }
            let s = beta * s;
            for j in k + 1..n {
                q[r + j * n] -= s * v[j];
            }
        }
    }
    if n >= 2 {
        e[n - 2] = m[(n - 1) + (n - 2) * n];
    }
    e[n - 1] = 0.0;
}

/// Implicit QR steps with Wilkinson's shift (Golub and Van Loan, algorithm
/// 8.3.2) on the symmetric tridiagonal matrix with diagonal `d` and
/// off-diagonal `e`, leaving its eigenvalues in `d`: each
/// [`Sweeps::sweep`] deflates the off-diagonal entries that have become
/// negligible next to their two diagonal neighbours at the bottom, then
/// chases one bulge through the trailing unreduced block, applying every
/// rotation to the columns of `q`. At most `30 n` steps (the bound is never
/// reached on finite input: each eigenvalue takes two or three).
struct Sweeps<'s> {
    n: usize,
    d: &'s mut [f64],
    e: &'s mut [f64],
    q: &'s mut [f64],
    /// The last row of the block not yet diagonal (0: done).
    hi: usize,
    steps: usize,
    /// What [`reduce`] divided the matrix by (`None`: left as it was).
    scale: Option<f64>,
}

impl<'s> Sweeps<'s> {
    /// The QR steps of one matrix that [`reduce`] divided by `scale`; a
    /// matrix it left as it was (`None`) has none.
    #[inline(always)]
    fn new(n: usize, d: &'s mut [f64], e: &'s mut [f64], q: &'s mut [f64], scale: Option<f64>) -> Self {
        let hi = if scale.is_some() { n.saturating_sub(1) } else { 0 };
        Self {
            n,
            d,
            e,
            q,
            hi,
            steps: 0,
            scale,
        }
    }

    /// Multiplies the eigenvalues by the scale [`reduce`] divided by.
    #[inline(always)]
    fn finish(self) {
        if let Some(scale) = self.scale {
            for x in self.d.iter_mut() {
                *x *= scale;
            }
        }
    }

    /// Deflates what it can, then does one QR step; `false` once the
    /// matrix is diagonal (and then does nothing).
    #[inline(always)]
    fn sweep(&mut self) -> bool {
        let Self {
            n,
            d,
            e,
            q,
            hi,
            steps,
            ..
        } = self;
        let n = *n;
        while *hi > 0 && negligible(e[*hi - 1], d[*hi - 1], d[*hi]) {
            e[*hi - 1] = 0.0;
            *hi -= 1;
        }
        if *hi == 0 || *steps >= 30 * n {
            return false;
        }
        let hi = *hi;
        // The unreduced block [lo, hi] at the bottom.
        let mut lo = hi - 1;
        while lo > 0 && !negligible(e[lo - 1], d[lo - 1], d[lo]) {
            lo -= 1;
        }
        if lo > 0 {
            e[lo - 1] = 0.0;
        }
        *steps += 1;
        // Wilkinson's shift: the eigenvalue of the trailing 2 x 2 block
        // nearer its last diagonal entry.
        let delta = 0.5 * (d[hi - 1] - d[hi]);
        let b = e[hi - 1];
        let sign = if delta < 0.0 { -1.0 } else { 1.0 };
        let mu = d[hi] - b * b / (delta + sign * (delta * delta + b * b).sqrt());
        // Chase the bulge from lo down to hi.
        let (mut x, mut z) = (d[lo] - mu, e[lo]);
        for k in lo..hi {
            let r = (x * x + z * z).sqrt();
            let (c, s) = if r == 0.0 {
                (1.0, 0.0)
            } else {
                let inverse = 1.0 / r;
                (x * inverse, -z * inverse)
            };
            if k > lo {
                e[k - 1] = r;
            }
            // T <- G' T G on rows and columns k, k + 1, G = [c s; -s c].
            let (a, bb, cc) = (d[k], e[k], d[k + 1]);
            let cs = c * s;
            d[k] = c * c * a - 2.0 * cs * bb + s * s * cc;
            d[k + 1] = s * s * a + 2.0 * cs * bb + c * c * cc;
            e[k] = cs * (a - cc) + (c * c - s * s) * bb;
            if k + 1 < hi {
                z = -s * e[k + 1];
                e[k + 1] *= c;
                x = e[k];
            }
            let (left, right) = q.split_at_mut((k + 1) * n);
            let (qk, qk1) = (&mut left[k * n..(k + 1) * n], &mut right[..n]);
            for (u, w) in qk.iter_mut().zip(qk1.iter_mut()) {
                let (a, b) = (*u, *w);
                *u = c * a - s * b;
                *w = s * a + c * b;
            }
        }
        true
    }
}

/// Whether the off-diagonal entry `e` is negligible next to its diagonal
/// neighbours `a` and `b` (or is exactly zero).
#[inline(always)]
fn negligible(e: f64, a: f64, b: f64) -> bool {
    e.abs() <= f64::EPSILON * 0.5 * (a.abs() + b.abs()) || e == 0.0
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
    /// a few ulps asymmetric, diagonal, already tridiagonal, and with
    /// entries of very different sizes.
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

    /// Uniforms in `[-0.5, 0.5)` from a xorshift stream seeded by `state`.
    fn uniforms(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    #[test]
    fn every_size_reconstructs_its_matrix_with_orthonormal_vectors_and_nalgebras_eigenvalues() {
        let mut next = uniforms(0x9e37_79b9_7f4a_7c15u64);
        for n in 1..=11 {
            for (case, a) in cases(n, &mut next).iter().enumerate() {
                let sym = (a + a.transpose()) * 0.5;
                let (values, vectors) = decomposed(a);
                let norm = sym.abs().max().max(f64::MIN_POSITIVE);
                let rebuilt = &vectors * DMatrix::from_diagonal(&values) * vectors.transpose();
                let err = (rebuilt - &sym).abs().max() / norm;
                assert!(err < 1e-14, "n = {n}, case {case}: reconstruction {err:e}");
                let ortho = (vectors.transpose() * &vectors - DMatrix::identity(n, n))
                    .abs()
                    .max();
                assert!(ortho < 1e-14, "n = {n}, case {case}: orthogonality {ortho:e}");
                let mut ours = values.as_slice().to_vec();
                let mut theirs = nalgebra::SymmetricEigen::new(sym.clone())
                    .eigenvalues
                    .as_slice()
                    .to_vec();
                ours.sort_by(f64::total_cmp);
                theirs.sort_by(f64::total_cmp);
                for (x, y) in ours.iter().zip(&theirs) {
                    assert!((x - y).abs() <= 1e-14 * norm, "n = {n}, case {case}: {x} vs {y}");
                }
            }
        }
    }

    #[test]
    fn interleaved_decompositions_give_each_matrixs_own_bits() {
        let mut next = uniforms(0x2545_f491_4f6c_dd1du64);
        for n in 1..=11 {
            let mut matrices = cases(n, &mut next);
            // Pairs that converge at different speeds: each case beside
            // every other kind, and a zero and a non-finite matrix.
            matrices.push(DMatrix::zeros(n, n));
            matrices.push(DMatrix::from_element(n, n, f64::NAN));
            let mut one = EigenSolver::new(n);
            let mut two = EigenSolver::new(n);
            let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            for i in 0..matrices.len() {
                let group: [&DMatrix<f64>; INTERLEAVED] =
                    std::array::from_fn(|k| &matrices[(i + k * (i * 5 + 3)) % matrices.len()]);
                two.decompose_many_sized(group.map(|m| m.as_slice()));
                assert_eq!(bits(two.result(0).0), bits(two.eigenvalues()));
                assert_eq!(bits(two.result(0).1), bits(two.eigenvectors()));
                for (which, m) in group.into_iter().enumerate() {
                    one.decompose_sized(m.as_slice());
                    let (values, vectors) = two.result(which);
                    assert_eq!(
                        bits(values),
                        bits(one.eigenvalues()),
                        "n = {n}, group {i}, {which}"
                    );
                    assert_eq!(
                        bits(vectors),
                        bits(one.eigenvectors()),
                        "n = {n}, group {i}, {which}"
                    );
                }
            }
        }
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
        let mut a = [1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, f64::NAN];
        s.decompose(&a).unwrap();
        assert_eq!(&s.eigenvalues()[..2], &[1.0, 2.0]);
        assert!(s.eigenvalues()[2].is_nan());
        assert_eq!(s.eigenvectors(), &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        a[8] = f64::INFINITY;
        s.decompose(&a).unwrap();
        assert_eq!(s.eigenvalues()[2], f64::INFINITY);
    }

    #[test]
    fn a_matrix_of_another_size_is_refused() {
        let mut s = EigenSolver::new(3);
        let e = s.decompose(&[1.0; 4]).unwrap_err();
        assert!(e.to_string().contains("4 entries for a solver of 3 x 3"), "{e}");
    }

    #[test]
    fn a_diagonal_matrix_is_its_own_decomposition() {
        let a = DMatrix::from_diagonal(&DVector::from_vec(vec![3.0, 0.5, 2.0]));
        let (values, vectors) = decomposed(&a);
        assert_eq!(values.as_slice(), &[3.0, 0.5, 2.0]);
        assert_eq!(vectors, DMatrix::identity(3, 3));
    }
}
