//! PI^BB: a covariance-adapting evolution strategy with one Gaussian per
//! joint (SPEC §5), in the ask/tell style of evolution strategies.
//!
//! ```
//! use pdff::optim::{PiBB, PiBBConfig};
//! use rand::SeedableRng;
//!
//! // Minimise ||theta|| over two "joints" of one parameter each.
//! let mut es = PiBB::new(PiBBConfig::default(), 2, 1).unwrap();
//! let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(1);
//! es.set_mean(&[3.0, -2.0]).unwrap();
//! for _ in 0..50 {
//!     let samples = es.ask(&mut rng);
//!     let costs: Vec<f64> = samples.iter().map(|s| s.iter().map(|x| x * x).sum::<f64>().sqrt()).collect();
//!     es.tell(&samples, &costs).unwrap();
//! }
//! assert!(es.mean().iter().all(|x| x.abs() < 0.5));
//! ```
//!
//! One update draws `K` samples (all joints together form one sample),
//! weighs them by cost (PI^BB's exponentiated normalised costs, or the
//! cross-entropy method's elites, or CMA-ES's rank weights), and sets each
//! joint's new mean to the weighted mean of the samples and its new
//! covariance to the weighted covariance *around the old mean*. The
//! covariance's eigenvalues are then bounded from below (`lambda_min`, the
//! exploration floor), optionally relative to the largest and from above.
//! A joint's exploration magnitude `lambda_m` is its covariance's largest
//! eigenvalue.
//!
//! [`run`] drives ask/tell on a [`Problem`] and tells [`Observer`]s what
//! happens; the optimizer itself knows nothing of files or screens.

use nalgebra::{DMatrix, DVector};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::error::{OptimizerError, ParameterError, positive};
use crate::optim::distribution::{Bounds, JointDistribution};
use crate::optim::weighting::{Weighting, weights};

/// The most samples per update [`PiBBConfig::validate`] accepts.
pub const MAX_SAMPLES: usize = 100_000;
/// Samples per update, `K`, in the paper.
pub const DEFAULT_SAMPLES: usize = 20;
/// The initial covariance `lambda_init` in the paper.
pub const DEFAULT_LAMBDA_INIT: f64 = 0.05;
/// The eliteness `h` of PI^BB's weighting in the paper.
pub const DEFAULT_H: f64 = 10.0;

/// Whether joints' covariances are full matrices or diagonal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum CovarianceForm {
    /// Full `B x B` covariance per joint (paper).
    Full,
    /// Diagonal covariance per joint (2013 code).
    Diagonal,
}

/// Configuration of [`PiBB`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PiBBConfig {
    /// Samples per update, `K` (paper: 20).
    pub samples: usize,
    /// Initial covariance `lambda_init * I` (paper: 0.05).
    pub lambda_init: f64,
    /// How costs become weights.
    pub weighting: Weighting,
    /// Full or diagonal covariance.
    pub covariance: CovarianceForm,
    /// Eigenvalue bounds.
    pub bounds: Bounds,
    /// The first of the `K` samples is the mean itself (2013 code).
    pub mean_as_first_sample: bool,
}

impl Default for PiBBConfig {
    fn default() -> Self {
        Self {
            samples: DEFAULT_SAMPLES,
            lambda_init: DEFAULT_LAMBDA_INIT,
            weighting: Weighting::PiBB { h: DEFAULT_H },
            covariance: CovarianceForm::Full,
            bounds: Bounds::default(),
            mean_as_first_sample: false,
        }
    }
}

impl PiBBConfig {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if self.samples < 2 {
            return Err(ParameterError::new(
                "samples (K)",
                self.samples,
                "needs at least 2 samples per update to compare costs",
            ));
        }
        if self.samples > MAX_SAMPLES {
            return Err(ParameterError::new(
                "samples (K)",
                self.samples,
                "at most 100000 samples per update",
            ));
        }
        positive("lambda_init", self.lambda_init)?;
        positive("lambda_min (floor)", self.bounds.floor)?;
        if let Some(r) = self.bounds.relative_floor
            && !(r.is_finite() && (0.0..=1.0).contains(&r))
        {
            return Err(ParameterError::new("relative floor", r, "must be in [0, 1]"));
        }
        if let Some(c) = self.bounds.ceiling {
            positive("ceiling", c)?;
            if c < self.bounds.floor {
                return Err(ParameterError::new(
                    "ceiling",
                    c,
                    "must be >= the floor lambda_min",
                ));
            }
        }
        match self.weighting {
            Weighting::PiBB { h } => positive("h", h)?,
            Weighting::CrossEntropy { elites } => {
                if elites == 0 || elites > self.samples {
                    return Err(ParameterError::new("elites", elites, "must be between 1 and K"));
                }
            }
            Weighting::CmaEs => {}
        }
        Ok(())
    }
}

/// What one call of [`PiBB::tell`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct UpdateInfo {
    /// The weight given to each sample.
    pub weights: Vec<f64>,
    /// How many samples had a NaN or infinite cost (and got weight 0).
    pub non_finite: usize,
}

/// The PI^BB optimizer: one Gaussian per joint, ask/tell.
#[derive(Debug, Clone)]
pub struct PiBB {
    config: PiBBConfig,
    n_basis: usize,
    joints: Vec<JointDistribution>,
    updates: usize,
}

impl PiBB {
    /// `n_joints` Gaussians of `n_basis` dimensions, `N(0, lambda_init I)`.
    pub fn new(config: PiBBConfig, n_joints: usize, n_basis: usize) -> Result<Self, ParameterError> {
        config.validate()?;
        if n_joints == 0 || n_basis == 0 {
            return Err(ParameterError::new(
                "dimensions",
                format!("{n_joints} joints x {n_basis} basis functions"),
                "need at least one joint and one basis function",
            ));
        }
        let mut joints = vec![JointDistribution::isotropic(n_basis, config.lambda_init); n_joints];
        // The initial covariance obeys the same bounds as every later one.
        for j in &mut joints {
            j.bound(&config.bounds);
        }
        Ok(Self {
            config,
            n_basis,
            joints,
            updates: 0,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PiBBConfig {
        &self.config
    }

    /// Total dimension, joints x basis functions.
    pub fn dim(&self) -> usize {
        self.joints.len() * self.n_basis
    }

    /// Number of updates done so far.
    pub fn updates(&self) -> usize {
        self.updates
    }

    /// The per-joint distributions.
    pub fn distributions(&self) -> &[JointDistribution] {
        &self.joints
    }

    /// The exploration magnitudes `lambda_m`, one per joint.
    pub fn lambdas(&self) -> Vec<f64> {
        self.joints.iter().map(JointDistribution::lambda).collect()
    }

    /// The current mean, all joints concatenated.
    pub fn mean(&self) -> Vec<f64> {
        self.joints.iter().flat_map(|j| j.mean.iter().copied()).collect()
    }

    /// Replaces the mean (e.g. to start from a known policy).
    pub fn set_mean(&mut self, mean: &[f64]) -> Result<(), OptimizerError> {
        if mean.len() != self.dim() {
            return Err(OptimizerError::DimensionMismatch {
                index: 0,
                got: mean.len(),
                expected: self.dim(),
            });
        }
        for (j, chunk) in self.joints.iter_mut().zip(mean.chunks(self.n_basis)) {
            j.mean.copy_from_slice(chunk);
        }
        Ok(())
    }

    /// Draws `K` samples from the current distributions.
    pub fn ask<R: Rng + ?Sized>(&mut self, rng: &mut R) -> Vec<Vec<f64>> {
        let b = self.n_basis;
        let mean = self.mean();
        let mut z = vec![0.0; b];
        (0..self.config.samples)
            .map(|k| {
                let mut sample = mean.clone();
                if k == 0 && self.config.mean_as_first_sample {
                    return sample;
                }
                for (joint, block) in self.joints.iter().zip(sample.chunks_exact_mut(b)) {
                    for zi in z.iter_mut() {
                        *zi = StandardNormal.sample(rng);
                    }
                    // block += V sqrt(D) z.
                    for (s, row) in block.iter_mut().zip(joint.factor_rows.chunks_exact(b)) {
                        *s += row.iter().zip(&z).map(|(f, zj)| f * zj).sum::<f64>();
                    }
                }
                sample
            })
            .collect()
    }

    /// Checks that samples and costs fit this optimizer.
    fn check(&self, samples: &[Vec<f64>], costs: usize) -> Result<(), OptimizerError> {
        if samples.len() != costs {
            return Err(OptimizerError::LengthMismatch {
                samples: samples.len(),
                costs,
            });
        }
        match samples.iter().position(|s| s.len() != self.dim()) {
            Some(index) => Err(OptimizerError::DimensionMismatch {
                index,
                got: samples[index].len(),
                expected: self.dim(),
            }),
            None => Ok(()),
        }
    }

    /// Updates the distributions from samples and their costs: weighs the
    /// costs, then [`PiBB::update`].
    pub fn tell(&mut self, samples: &[Vec<f64>], costs: &[f64]) -> Result<UpdateInfo, OptimizerError> {
        self.check(samples, costs.len())?;
        let w = weights(self.config.weighting, costs).ok_or(OptimizerError::NoFiniteCost {
            samples: samples.len(),
        })?;
        self.update(samples, &w)?;
        Ok(UpdateInfo {
            non_finite: costs.iter().filter(|c| !c.is_finite()).count(),
            weights: w,
        })
    }

    /// Updates the distributions from samples and their weights (summing
    /// to 1): new mean `Σ P_k theta_k`, new covariance
    /// `Σ P_k (theta_k - theta)(theta_k - theta)'` around the old mean,
    /// then the eigenvalue bounds.
    pub fn update(&mut self, samples: &[Vec<f64>], weights: &[f64]) -> Result<(), OptimizerError> {
        self.check(samples, weights.len())?;
        let b = self.n_basis;
        let diagonal = self.config.covariance == CovarianceForm::Diagonal;
        let mut d = vec![0.0; b];
        for (m, joint) in self.joints.iter_mut().enumerate() {
            let mut mean = DVector::zeros(b);
            let mut cov = DMatrix::zeros(b, b);
            for (s, &wk) in samples.iter().zip(weights) {
                if wk == 0.0 {
                    continue;
                }
                let x = &s[m * b..(m + 1) * b];
                for i in 0..b {
                    d[i] = x[i] - joint.mean[i];
                    mean[i] += wk * x[i];
                }
                for j in 0..b {
                    if diagonal {
                        cov[(j, j)] += wk * d[j] * d[j];
                    } else {
                        for i in 0..b {
                            cov[(i, j)] += wk * d[i] * d[j];
                        }
                    }
                }
            }
            joint.mean = mean;
            joint.covariance = cov;
            joint.bound(&self.config.bounds);
        }
        self.updates += 1;
        Ok(())
    }
}
