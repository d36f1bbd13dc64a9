//! One joint's search distribution: a Gaussian over its basis weights.

use nalgebra::{DMatrix, DVector};

use crate::optim::eigen::symmetric_eigen;

/// The exploration floor `lambda_min` in the paper.
pub const DEFAULT_FLOOR: f64 = 0.05;

/// Bounds on the eigenvalues of each joint's covariance.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bounds {
    /// No eigenvalue below this (`lambda_min`; paper: 0.05).
    pub floor: f64,
    /// No eigenvalue below this fraction of the largest (2013 code: 0.05).
    pub relative_floor: Option<f64>,
    /// No eigenvalue above this (2013 code: 10).
    pub ceiling: Option<f64>,
}

impl Default for Bounds {
    fn default() -> Self {
        Self {
            floor: DEFAULT_FLOOR,
            relative_floor: None,
            ceiling: None,
        }
    }
}

/// One joint's search distribution `N(mean, covariance)` over its basis weights.
#[derive(Debug, Clone, PartialEq)]
pub struct JointDistribution {
    pub(crate) mean: DVector<f64>,
    pub(crate) covariance: DMatrix<f64>,
    pub(crate) eigenvalues: DVector<f64>,
    /// `V diag(sqrt(eigenvalues))` row-major: maps a standard normal vector
    /// to a sample offset.
    pub(crate) factor_rows: Vec<f64>,
}

impl JointDistribution {
    /// `N(0, lambda I)` in `dim` dimensions.
    pub fn isotropic(dim: usize, lambda: f64) -> Self {
        let mut d = Self {
            mean: DVector::zeros(dim),
            covariance: DMatrix::zeros(dim, dim),
            eigenvalues: DVector::zeros(dim),
            factor_rows: Vec::new(),
        };
        d.set_from_eigen(DVector::from_element(dim, lambda), DMatrix::identity(dim, dim));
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

    pub(crate) fn set_from_eigen(&mut self, values: DVector<f64>, vectors: DMatrix<f64>) {
        let mut factor = vectors;
        for (j, v) in values.iter().enumerate() {
            factor.column_mut(j).scale_mut(v.max(0.0).sqrt());
        }
        let mut cov = &factor * factor.transpose();
        // Rebuilt covariance, symmetric to the last bit.
        for i in 0..cov.nrows() {
            for j in 0..i {
                let m = 0.5 * (cov[(i, j)] + cov[(j, i)]);
                cov[(i, j)] = m;
                cov[(j, i)] = m;
            }
        }
        self.covariance = cov;
        self.eigenvalues = values;
        self.factor_rows = factor.transpose().as_slice().to_vec();
    }

    /// Clamps the eigenvalues into `bounds` and rebuilds the covariance.
    pub(crate) fn bound(&mut self, bounds: &Bounds) {
        let (mut values, vectors) = symmetric_eigen(&self.covariance);
        if let Some(c) = bounds.ceiling {
            values.apply(|v| *v = v.min(c));
        }
        let largest = values.max();
        let floor = bounds
            .relative_floor
            .map_or(bounds.floor, |r| bounds.floor.max(r * largest));
        values.apply(|v| *v = v.max(floor));
        self.set_from_eigen(values, vectors);
    }
}
