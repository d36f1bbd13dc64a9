//! PI^BB: a covariance-adapting evolution strategy with one Gaussian per
//! joint (SPEC §5), in the ask/tell style of evolution strategies.
//!
//! ```
//! use pdff::optimizer::{PiBB, PiBBConfig};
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
use crate::linalg::symmetric_eigen;

/// The most samples per update [`PiBBConfig::validate`] accepts.
pub const MAX_SAMPLES: usize = 100_000;

/// How sample costs become weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Weighting {
    /// `P_k ∝ exp(-h (J_k - min J) / (max J - min J))` (PI^BB, PI², paper: h = 10).
    PiBB {
        /// Eliteness parameter `h`; larger is greedier.
        h: f64,
    },
    /// The `elites` cheapest samples get equal weight (cross-entropy method).
    CrossEntropy {
        /// How many samples are kept.
        elites: usize,
    },
    /// CMA-ES rank weights: `w_i ∝ ln(μ + 1/2) - ln i` for the `μ = K/2` best.
    CmaEs,
}

/// Whether joints' covariances are full matrices or diagonal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CovarianceForm {
    /// Full `B x B` covariance per joint (paper).
    Full,
    /// Diagonal covariance per joint (2013 code).
    Diagonal,
}

/// Bounds on the eigenvalues of each joint's covariance.
#[derive(Debug, Clone, Copy, PartialEq)]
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
            floor: 0.05,
            relative_floor: None,
            ceiling: None,
        }
    }
}

/// Configuration of [`PiBB`].
#[derive(Debug, Clone, Copy, PartialEq)]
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
            samples: 20,
            lambda_init: 0.05,
            weighting: Weighting::PiBB { h: 10.0 },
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

/// The weights of `costs` under `weighting`, summing to 1. Costs that are NaN
/// or infinite get weight 0; if all finite costs are equal, they share the
/// weight uniformly. Returns `None` when no cost is finite.
pub fn weights(weighting: Weighting, costs: &[f64]) -> Option<Vec<f64>> {
    let finite: Vec<usize> = (0..costs.len()).filter(|&k| costs[k].is_finite()).collect();
    if finite.is_empty() {
        return None;
    }
    let mut w = vec![0.0; costs.len()];
    match weighting {
        Weighting::PiBB { h } => {
            let (lo, hi) = finite
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
                    (lo.min(costs[k]), hi.max(costs[k]))
                });
            let range = hi - lo;
            for &k in &finite {
                w[k] = if range > 0.0 {
                    (-h * (costs[k] - lo) / range).exp()
                } else {
                    1.0
                };
            }
        }
        Weighting::CrossEntropy { .. } | Weighting::CmaEs => {
            let mut order = finite;
            order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
            match weighting {
                Weighting::CrossEntropy { elites } => {
                    for &k in order.iter().take(elites) {
                        w[k] = 1.0;
                    }
                }
                _ => {
                    let mu = (costs.len() / 2).max(1).min(order.len());
                    for (rank, &k) in order.iter().take(mu).enumerate() {
                        w[k] = (mu as f64 + 0.5).ln() - ((rank + 1) as f64).ln();
                    }
                }
            }
            // Equal costs carry equal information: give tied samples the
            // mean of their weights, so that all-equal costs are uniform.
            let mut i = 0;
            while i < order.len() {
                let mut j = i;
                while j + 1 < order.len() && costs[order[j + 1]] == costs[order[i]] {
                    j += 1;
                }
                if j > i {
                    let mean = order[i..=j].iter().map(|&k| w[k]).sum::<f64>() / (j - i + 1) as f64;
                    for &k in &order[i..=j] {
                        w[k] = mean;
                    }
                }
                i = j + 1;
            }
        }
    }
    let sum: f64 = w.iter().sum();
    for x in &mut w {
        *x /= sum;
    }
    Some(w)
}

/// One joint's search distribution `N(mean, covariance)` over its basis weights.
#[derive(Debug, Clone, PartialEq)]
pub struct JointDistribution {
    mean: DVector<f64>,
    covariance: DMatrix<f64>,
    eigenvalues: DVector<f64>,
    /// `V diag(sqrt(eigenvalues))` row-major: maps a standard normal vector
    /// to a sample offset.
    factor_rows: Vec<f64>,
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

    fn set_from_eigen(&mut self, values: DVector<f64>, vectors: DMatrix<f64>) {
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
    fn bound(&mut self, bounds: &Bounds) {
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

/// What [`run`] optimises: evaluates a parameter vector.
pub trait Problem {
    /// The result of one evaluation (a plain `f64`, or a cost with parts).
    type Evaluation: Evaluation;
    /// Evaluates `theta`.
    fn evaluate(&mut self, theta: &[f64]) -> Self::Evaluation;
}

/// An evaluation the optimizer can rank: it reduces to one number.
pub trait Evaluation: Clone {
    /// The scalar the optimizer minimises.
    fn total(&self) -> f64;
}

impl Evaluation for f64 {
    fn total(&self) -> f64 {
        *self
    }
}

impl<F: FnMut(&[f64]) -> f64> Problem for F {
    type Evaluation = f64;
    fn evaluate(&mut self, theta: &[f64]) -> f64 {
        self(theta)
    }
}

/// What observers see at one update of [`run`]. `update` counts from 1;
/// the distribution and the mean's evaluation are those *before* the
/// update (so update 1 shows the initial distribution).
#[derive(Debug)]
pub struct UpdateState<'a, E> {
    /// The update's number, from 1; in `observe_final`, one past the last.
    pub update: usize,
    /// Per-joint distributions before this update.
    pub distributions: &'a [JointDistribution],
    /// `lambda_m` per joint before this update.
    pub lambdas: &'a [f64],
    /// The mean before this update.
    pub mean: &'a [f64],
    /// The evaluation of that mean.
    pub mean_evaluation: &'a E,
    /// The samples drawn at this update (empty in init and final).
    pub samples: &'a [Vec<f64>],
    /// Their evaluations.
    pub sample_evaluations: &'a [E],
    /// Their weights.
    pub weights: &'a [f64],
    /// How many samples had a non-finite cost.
    pub non_finite: usize,
}

/// Watches [`run`]: all methods default to doing nothing.
pub trait Observer<E> {
    /// Before the first update.
    fn observe_init(&mut self, _state: &UpdateState<'_, E>) {}
    /// At every update, once its samples are evaluated and weighed, just
    /// before the distributions are updated.
    fn observe_update(&mut self, _state: &UpdateState<'_, E>) {}
    /// After the last update, with the final distribution and mean.
    fn observe_final(&mut self, _state: &UpdateState<'_, E>) {}
}

/// Runs `updates` ask/evaluate/tell cycles of `optimizer` on `problem`,
/// telling every observer. Returns the evaluation of the final mean.
pub fn run<P: Problem, R: Rng + ?Sized>(
    optimizer: &mut PiBB,
    problem: &mut P,
    updates: usize,
    rng: &mut R,
    observers: &mut [&mut dyn Observer<P::Evaluation>],
) -> Result<P::Evaluation, OptimizerError> {
    let mut mean = optimizer.mean();
    let mut mean_eval = problem.evaluate(&mean);
    let mut lambdas = optimizer.lambdas();
    {
        let state = UpdateState {
            update: 1,
            distributions: optimizer.distributions(),
            lambdas: &lambdas,
            mean: &mean,
            mean_evaluation: &mean_eval,
            samples: &[],
            sample_evaluations: &[],
            weights: &[],
            non_finite: 0,
        };
        for o in observers.iter_mut() {
            o.observe_init(&state);
        }
    }
    for update in 1..=updates {
        let samples = optimizer.ask(rng);
        let evals: Vec<P::Evaluation> = samples.iter().map(|s| problem.evaluate(s)).collect();
        let costs: Vec<f64> = evals.iter().map(Evaluation::total).collect();
        let w = weights(optimizer.config.weighting, &costs).ok_or(OptimizerError::NoFiniteCost {
            samples: samples.len(),
        })?;
        let state = UpdateState {
            update,
            distributions: optimizer.distributions(),
            lambdas: &lambdas,
            mean: &mean,
            mean_evaluation: &mean_eval,
            samples: &samples,
            sample_evaluations: &evals,
            weights: &w,
            non_finite: costs.iter().filter(|c| !c.is_finite()).count(),
        };
        for o in observers.iter_mut() {
            o.observe_update(&state);
        }
        optimizer.update(&samples, &w)?;
        mean = optimizer.mean();
        mean_eval = problem.evaluate(&mean);
        lambdas = optimizer.lambdas();
    }
    let state = UpdateState {
        update: updates + 1,
        distributions: optimizer.distributions(),
        lambdas: &lambdas,
        mean: &mean,
        mean_evaluation: &mean_eval,
        samples: &[],
        sample_evaluations: &[],
        weights: &[],
        non_finite: 0,
    };
    for o in observers.iter_mut() {
        o.observe_final(&state);
    }
    Ok(mean_eval)
}
