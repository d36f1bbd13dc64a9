//! One joint's search distribution: a Gaussian over its basis weights.

use nalgebra::{DMatrix, DVector};

use crate::optim::eigen::{EigenSolver, INTERLEAVED};

/// The exploration floor `lambda_min` in the paper.
pub const DEFAULT_FLOOR: f64 = 0.05;

/// Bounds on the eigenvalues of each joint's covariance.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct Bounds {
    /// No eigenvalue below this (`lambda_min`; paper: 0.05).
    pub floor: f64,
    /// No eigenvalue below this fraction of the largest (2013 code: 0.05).
    pub relative_floor: Option<f64>,
    /// No eigenvalue above this (2013 code: 10).
    pub ceiling: Option<f64>,
}

impl Default for Bounds {
    /// The paper's: the floor [`DEFAULT_FLOOR`] alone.
    fn default() -> Self {
        Self::new(DEFAULT_FLOOR, None, None)
    }
}

impl Bounds {
    /// Eigenvalues at least `floor`, at least `relative_floor` times the
    /// largest (when given), and at most `ceiling` (when given). The 2013
    /// code's: `Bounds::new(0.05, Some(0.05), Some(10.0))`.
    pub fn new(floor: f64, relative_floor: Option<f64>, ceiling: Option<f64>) -> Self {
        Self {
            floor,
            relative_floor,
            ceiling,
        }
    }
}

/// One joint's search distribution `N(mean, covariance)` over its basis weights.
#[derive(Debug, Clone, PartialEq)]
pub struct JointDistribution {
    pub(crate) mean: DVector<f64>,
    pub(crate) covariance: DMatrix<f64>,
    pub(crate) eigenvalues: DVector<f64>,
    /// `F = V diag(sqrt(eigenvalues))`, column-major: maps a standard normal
    /// vector to a sample offset.
    pub(crate) factor: Vec<f64>,
    /// The factor is diagonal with finite entries: a sample offset is its
    /// diagonal times the normal vector (the same numbers as the full
    /// product, whose other terms are exact zeros).
    pub(crate) diagonal_factor: bool,
}

impl JointDistribution {
    /// `N(0, lambda I)` in `dim` dimensions.
    pub fn isotropic(dim: usize, lambda: f64) -> Self {
        let mut d = Self {
            mean: DVector::zeros(dim),
            covariance: DMatrix::zeros(dim, dim),
            eigenvalues: DVector::from_element(dim, lambda),
            factor: vec![0.0; dim * dim],
            diagonal_factor: false,
        };
        d.set_from_eigen(None);
        d
    }

    /// The mean weights `theta_m`.
    pub fn mean(&self) -> &DVector<f64> {
        &self.mean
    }

    /// The covariance `Sigma_m` (symmetric positive definite).
    pub fn covariance(&self) -> &DMatrix<f64> {
        &self.covariance
    }

    /// The exploration magnitude `lambda_m`: the largest eigenvalue.
    pub fn lambda(&self) -> f64 {
        self.eigenvalues.max()
    }

    /// The covariance's eigenvalues.
    pub fn eigenvalues(&self) -> &DVector<f64> {
        &self.eigenvalues
    }

    /// Rebuilds the factor and the covariance from `self.eigenvalues` and
    /// the eigenvectors `vectors` (the columns of a column-major matrix;
    /// `None`: the identity), in place.
    fn set_from_eigen(&mut self, vectors: Option<&[f64]>) {
        let n = self.eigenvalues.len();
        let f = &mut self.factor;
        let cov = self.covariance.as_mut_slice();
        let roots = self.eigenvalues.iter().map(|v| v.max(0.0).sqrt());
        // F = V diag(sqrt(values)), column-major: F(i, j) at i + j n.
        self.diagonal_factor = vectors.is_none() && roots.clone().all(f64::is_finite);
        if self.diagonal_factor {
            // The identity's factor and covariance: every other entry of
            // the general computation below is an exact zero.
            f.fill(0.0);
            cov.fill(0.0);
            for (i, root) in roots.enumerate() {
                f[i + i * n] = root;
                cov[i + i * n] = root * root;
            }
            return;
        }
        match vectors {
            Some(v) => f.copy_from_slice(v),
            None => {
                f.fill(0.0);
                for i in 0..n {
                    f[i + i * n] = 1.0;
                }
            }
        }
        for (column, root) in f.chunks_exact_mut(n).zip(roots) {
            for x in column.iter_mut() {
                *x *= root;
            }
        }
        match n {
            2 => covariance_of::<2>(f, cov),
            3 => covariance_of::<3>(f, cov),
            4 => covariance_of::<4>(f, cov),
            5 => covariance_of::<5>(f, cov),
            6 => covariance_of::<6>(f, cov),
            7 => covariance_of::<7>(f, cov),
            8 => covariance_of::<8>(f, cov),
            _ => covariance_of_any(n, f, cov),
        }
    }

    /// Clamps the eigenvalues of a diagonal covariance (its diagonal: no
    /// decomposition) into `bounds` and rebuilds it, in place.
    pub(crate) fn bound_diagonal(&mut self, bounds: &Bounds) {
        for i in 0..self.eigenvalues.len() {
            self.eigenvalues[i] = self.covariance[(i, i)];
        }
        self.clamp(bounds, None);
    }

    /// Clamps the eigenvalues of the covariance into `bounds` and rebuilds
    /// it, in place, from its eigen-decomposition: `values` and `vectors`
    /// (the columns of a column-major matrix).
    pub(crate) fn bound_decomposed(
        &mut self,
        bounds: &Bounds,
        values: impl Iterator<Item = f64>,
        vectors: &[f64],
    ) {
        for (e, v) in self.eigenvalues.iter_mut().zip(values) {
            *e = v;
        }
        self.clamp(bounds, Some(vectors));
    }

    /// Clamps `self.eigenvalues` into `bounds`, then rebuilds the factor
    /// and the covariance with the eigenvectors `vectors` (`None`: the
    /// identity).
    fn clamp(&mut self, bounds: &Bounds, vectors: Option<&[f64]>) {
        let values = &mut self.eigenvalues;
        if let Some(c) = bounds.ceiling {
            values.apply(|v| *v = v.min(c));
        }
        let largest = values.max();
        let floor = bounds
            .relative_floor
            .map_or(bounds.floor, |r| bounds.floor.max(r * largest));
        values.apply(|v| *v = v.max(floor));
        self.set_from_eigen(vectors);
    }
}

/// Writes `F F'` of the factor `f` (column-major `N x N`) into `cov`
/// (exactly symmetric: each entry is computed once), with `N` known at
/// compile time.
fn covariance_of<const N: usize>(f: &[f64], cov: &mut [f64]) {
    let (columns, _) = f.as_chunks::<N>();
    let mut out = [[0.0f64; N]; N];
    for column in columns {
        for (j, out_j) in out.iter_mut().enumerate() {
            for (o, &fi) in out_j.iter_mut().zip(column.iter()) {
                *o += fi * column[j];
            }
        }
    }
    for (j, out_j) in out.iter().enumerate() {
        for i in 0..=j {
            cov[i + j * N] = out_j[i];
            cov[j + i * N] = out_j[i];
        }
    }
}

/// [`covariance_of`] for any size `n`.
fn covariance_of_any(n: usize, f: &[f64], cov: &mut [f64]) {
    for j in 0..n {
        for i in 0..=j {
            let s: f64 = (0..n).map(|k| f[i + k * n] * f[j + k * n]).sum();
            cov[i + j * n] = s;
            cov[j + i * n] = s;
        }
    }
}

/// Clamps every joint's eigenvalues into `bounds` and rebuilds its
/// covariance: a `diagonal` covariance's eigenvalues are its diagonal (no
/// decomposition); full ones are decomposed by `eigen` (a solver of their
/// size).
pub(crate) fn bound_all(
    joints: &mut [JointDistribution],
    bounds: &Bounds,
    diagonal: bool,
    eigen: &mut EigenSolver,
) {
    if diagonal {
        for j in joints {
            j.bound_diagonal(bounds);
        }
        return;
    }
    // INTERLEAVED at a time, their decompositions interleaved (the same
    // numbers as one by one, in less time: see
    // `EigenSolver::decompose_many_sized`).
    let mut groups = joints.chunks_exact_mut(INTERLEAVED);
    for group in &mut groups {
        let covariances: [&[f64]; INTERLEAVED] = std::array::from_fn(|i| group[i].covariance.as_slice());
        eigen.decompose_many_sized(covariances);
        for (i, j) in group.iter_mut().enumerate() {
            let (values, vectors) = eigen.result(i);
            j.bound_decomposed(bounds, values.iter().copied(), vectors);
        }
    }
    for j in groups.into_remainder() {
        eigen.decompose_sized(j.covariance.as_slice());
        j.bound_decomposed(bounds, eigen.eigenvalues().iter().copied(), eigen.eigenvectors());
    }
}
