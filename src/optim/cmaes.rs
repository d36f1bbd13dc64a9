//! CMA-ES proper: one full covariance over all joints' weights together,
//! with a step size and the two evolution paths, as in Hansen's tutorial
//! ("The CMA Evolution Strategy: A Tutorial", 2016, its default
//! parameters with positive weights only).
//!
//! PI^BB is CMA-ES without evolution paths and with one covariance per
//! joint; this is the strategy the paper's title sets it beside.
//! A joint's exploration magnitude is the trace of its block of `σ² C`:
//! the variance its weights get, whatever their correlation with other
//! joints'.
//!
//! ```
//! use pdff::optim::{AskTell, CmaEs};
//! use rand::SeedableRng;
//!
//! // Minimise the sphere in 4 dimensions (2 "joints" of 2 weights).
//! let mut es = CmaEs::new(10, 0.25, 2, 2).unwrap();
//! let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(1);
//! let mut samples = pdff::optim::Samples::default();
//! let mut weights = Vec::new();
//! es.set_mean(&[1.0, -2.0, 0.5, 3.0]).unwrap();
//! for _ in 0..200 {
//!     es.ask_into(&mut rng, &mut samples);
//!     let costs: Vec<f64> = samples.rows().map(|x| x.iter().map(|v| v * v).sum()).collect();
//!     es.weigh(&costs, &mut weights).unwrap();
//!     es.update_samples(&samples, &weights).unwrap();
//! }
//! assert!(es.mean().iter().all(|x| x.abs() < 1e-6));
//! ```

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rand::Rng;

use crate::error::{OptimizerError, ParameterError, positive};
use crate::optim::distribution::{Bounds, JointDistribution, bound_all};
use crate::optim::eigen::EigenSolver;
use crate::optim::normal::fill_standard_normal;
use crate::optim::pibb::{check_dimensions, check_mean, check_samples, check_update};
use crate::optim::run::AskTell;
use crate::optim::samples::Samples;
use crate::optim::weighting::{Weighting, rank_weight, weigh_into};

/// The most weights (joints x basis functions) [`CmaEs::new`] accepts: its
/// covariance and eigenvectors are dense `n x n` matrices.
pub const MAX_DIMENSION: usize = 2_000;

/// CMA-ES's rank-μ learning rate `c_μ` for `dimension` weights and `K =
/// samples` (Hansen's default, with the rank weights of the `K / 2` best);
/// e.g. 0.0080 for the paper's 6 joints x 5 basis functions and `K = 20`.
pub fn rank_mu_rate(dimension: usize, samples: usize) -> f64 {
    Constants::new(dimension, samples).c_mu
}

/// How CMA-ES departs from its defaults: the variants that separate what
/// it shares with PI^BB from what it does not. The default is CMA-ES
/// proper.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct CmaEsOptions {
    /// One covariance per joint, as PI^BB's: the entries between two
    /// joints' weights are set to 0 after every update.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub blocks: bool,
    /// The rank-μ learning rate `c_μ` instead of the default (in (0, 1]);
    /// the rank-one rate `c_1` is lowered to `1 − c_μ` when it would
    /// exceed it (at 1: no rank-one update, the covariance is the weighted
    /// spread of the samples around the old mean, as in PI^BB).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rank_mu_rate: Option<f64>,
    /// Keep the step size `σ` at its start (no cumulative step-size
    /// adaptation).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub fixed_step_size: bool,
}

impl CmaEsOptions {
    /// `true` for CMA-ES proper (left out of serialised configurations).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// Checks the rank-μ rate.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if let Some(r) = self.rank_mu_rate
            && !(r.is_finite() && r > 0.0 && r <= 1.0)
        {
            return Err(ParameterError::new("rank_mu_rate", r, "must be in (0, 1]"));
        }
        Ok(())
    }
}

/// The strategy's constants, fixed by the dimension and `K`.
#[derive(Debug, Clone, Copy)]
struct Constants {
    /// The variance-effective selection mass of the rank weights.
    mu_eff: f64,
    /// Learning rate and damping of the step-size path.
    c_sigma: f64,
    d_sigma: f64,
    /// Learning rate of the covariance path.
    c_c: f64,
    /// Rank-one and rank-mu learning rates of the covariance.
    c_1: f64,
    c_mu: f64,
    /// `E ||N(0, I)||` in `n` dimensions.
    chi_n: f64,
}

impl Constants {
    fn new(n: usize, k: usize) -> Self {
        let n = n as f64;
        let raw: Vec<f64> = (1..=k / 2).map(|i| rank_weight(k, i)).collect();
        let total: f64 = raw.iter().sum();
        let mu_eff = 1.0 / raw.iter().map(|w| (w / total).powi(2)).sum::<f64>();
        let c_sigma = (mu_eff + 2.0) / (n + mu_eff + 5.0);
        let d_sigma = 1.0 + 2.0 * (((mu_eff - 1.0) / (n + 1.0)).sqrt() - 1.0).max(0.0) + c_sigma;
        let c_c = (4.0 + mu_eff / n) / (n + 4.0 + 2.0 * mu_eff / n);
        let c_1 = 2.0 / ((n + 1.3).powi(2) + mu_eff);
        let c_mu = (1.0 - c_1).min(2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((n + 2.0).powi(2) + mu_eff));
        let chi_n = n.sqrt() * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
        Self {
            mu_eff,
            c_sigma,
            d_sigma,
            c_c,
            c_1,
            c_mu,
            chi_n,
        }
    }
}

/// CMA-ES over `joints x basis` weights (see the module documentation),
/// in the same ask/tell form as [`PiBB`](crate::optim::PiBB).
#[derive(Debug, Clone)]
pub struct CmaEs {
    samples: usize,
    n_basis: usize,
    options: CmaEsOptions,
    constants: Constants,
    mean: Vec<f64>,
    sigma: f64,
    /// `C`, and its decomposition `B diag(D²) B'` (`d` holds `D`).
    c: DMatrix<f64>,
    b: DMatrix<f64>,
    d: DVector<f64>,
    p_sigma: DVector<f64>,
    p_c: DVector<f64>,
    generation: usize,
    /// Per joint, the trace of its block of `σ² C`.
    lambdas: Vec<f64>,
    /// Per joint, the marginal Gaussian of its weights.
    joints: Vec<JointDistribution>,
    block_eigen: EigenSolver,
    z: Vec<f64>,
    order: Vec<usize>,
    /// An update's scratch: allocation-free once made.
    work: Work,
}

/// The buffers of one update, sized by the dimension `n`.
#[derive(Debug, Clone)]
struct Work {
    /// The mean before the update.
    old: DVector<f64>,
    /// One sample's step `(x - old) / σ`, and their weighted sum.
    y: DVector<f64>,
    y_w: DVector<f64>,
    /// `sum_k w_k y_k y_k'`.
    rank_mu: DMatrix<f64>,
    /// `B' y_w / D`, then `B` times it: `C^(-1/2) y_w`.
    coordinates: DVector<f64>,
    whitened: DVector<f64>,
    /// The matrix the decomposition consumes (the previous `B`).
    decomposed: DMatrix<f64>,
}

impl Work {
    fn new(n: usize) -> Self {
        Self {
            old: DVector::zeros(n),
            y: DVector::zeros(n),
            y_w: DVector::zeros(n),
            rank_mu: DMatrix::zeros(n, n),
            coordinates: DVector::zeros(n),
            whitened: DVector::zeros(n),
            decomposed: DMatrix::zeros(n, n),
        }
    }
}

impl CmaEs {
    /// `K` samples per update over `n_joints x n_basis` weights, starting
    /// from the mean 0 and `σ² C = lambda_init I` (`σ = √lambda_init`,
    /// `C = I`). `K` must be 2 to 100,000 (rank weights for the `K / 2`
    /// best).
    pub fn new(
        samples: usize,
        lambda_init: f64,
        n_joints: usize,
        n_basis: usize,
    ) -> Result<Self, ParameterError> {
        Self::with_options(samples, lambda_init, n_joints, n_basis, CmaEsOptions::default())
    }

    /// [`CmaEs::new`] departing from CMA-ES proper as `options` say.
    pub fn with_options(
        samples: usize,
        lambda_init: f64,
        n_joints: usize,
        n_basis: usize,
        options: CmaEsOptions,
    ) -> Result<Self, ParameterError> {
        check_samples(samples)?;
        positive("lambda_init", lambda_init)?;
        options.validate()?;
        check_dimensions(n_joints, n_basis, samples, MAX_DIMENSION)?;
        let n = n_joints * n_basis;
        let mut constants = Constants::new(n, samples);
        if let Some(rate) = options.rank_mu_rate {
            constants.c_mu = rate;
            constants.c_1 = constants.c_1.min(1.0 - rate);
        }
        let mut es = Self {
            samples,
            n_basis,
            options,
            constants,
            mean: vec![0.0; n],
            sigma: lambda_init.sqrt(),
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            p_sigma: DVector::zeros(n),
            p_c: DVector::zeros(n),
            generation: 0,
            lambdas: vec![0.0; n_joints],
            joints: vec![JointDistribution::isotropic(n_basis, lambda_init); n_joints],
            block_eigen: EigenSolver::new(n_basis),
            z: Vec::new(),
            order: Vec::with_capacity(samples),
            work: Work::new(n),
        };
        es.refresh_joints();
        Ok(es)
    }

    /// The step size `σ`.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The covariance `C` (the search distribution is `N(mean, σ² C)`).
    pub fn covariance(&self) -> &DMatrix<f64> {
        &self.c
    }

    /// Replaces the mean (e.g. to start from a known policy).
    pub fn set_mean(&mut self, mean: &[f64]) -> Result<(), OptimizerError> {
        check_mean(self.mean.len(), mean)?;
        self.mean.copy_from_slice(mean);
        self.refresh_joints();
        Ok(())
    }

    /// The per-joint traces and marginal distributions of `σ² C`.
    fn refresh_joints(&mut self) {
        let (b, s2) = (self.n_basis, self.sigma * self.sigma);
        for (m, joint) in self.joints.iter_mut().enumerate() {
            joint.covariance.copy_from(&self.c.view((m * b, m * b), (b, b)));
            joint.covariance *= s2;
            self.lambdas[m] = joint.covariance.trace();
            joint.mean.copy_from_slice(&self.mean[m * b..(m + 1) * b]);
        }
        // No bounds: the marginals' own eigenvalues, decomposed as PI^BB's.
        let none = Bounds::new(0.0, None, None);
        bound_all(&mut self.joints, &none, false, &mut self.block_eigen);
    }

    /// Decomposes `C` (made exactly symmetric) into `B` and `D`; negative
    /// round-off eigenvalues become 0.
    fn decompose(&mut self) {
        let n = self.c.nrows();
        for j in 0..n {
            for i in 0..j {
                let v = 0.5 * (self.c[(i, j)] + self.c[(j, i)]);
                self.c[(i, j)] = v;
                self.c[(j, i)] = v;
            }
        }
        let mut decomposed = std::mem::replace(&mut self.work.decomposed, DMatrix::zeros(0, 0));
        decomposed.copy_from(&self.c);
        let eigen = SymmetricEigen::new(decomposed);
        for (d, v) in self.d.iter_mut().zip(eigen.eigenvalues.iter()) {
            *d = v.max(0.0).sqrt();
        }
        self.work.decomposed = std::mem::replace(&mut self.b, eigen.eigenvectors);
    }
}

impl AskTell for CmaEs {
    fn samples(&self) -> usize {
        self.samples
    }

    fn dim(&self) -> usize {
        self.mean.len()
    }

    fn mean(&self) -> &[f64] {
        &self.mean
    }

    fn lambdas(&self) -> &[f64] {
        &self.lambdas
    }

    fn distributions(&self) -> &[JointDistribution] {
        &self.joints
    }

    fn first_sample_is_mean(&self) -> bool {
        false
    }

    /// `x_k = mean + σ B (D z_k)` for standard normal `z_k`.
    fn ask_into<R: Rng + ?Sized>(&mut self, rng: &mut R, samples: &mut Samples) {
        let (k, n) = (self.samples, self.mean.len());
        samples.resize(k, n);
        self.z.resize(k * n, 0.0);
        fill_standard_normal(rng, &mut self.z);
        for (z, row) in self.z.chunks_exact_mut(n).zip(samples.rows_mut()) {
            for (zj, dj) in z.iter_mut().zip(self.d.iter()) {
                *zj *= dj;
            }
            row.copy_from_slice(&self.mean);
            for (j, &dz) in z.iter().enumerate() {
                let column = self.b.column(j);
                for (x, bij) in row.iter_mut().zip(column.iter()) {
                    *x += self.sigma * bij * dz;
                }
            }
        }
    }

    /// Rank weights `ln((K + 1) / 2) - ln i` for the `K / 2` cheapest,
    /// normalised (non-finite costs get 0).
    fn weigh(&mut self, costs: &[f64], weights: &mut Vec<f64>) -> Result<(), OptimizerError> {
        weigh_into(Weighting::CmaRanks, costs, weights, &mut self.order)
    }

    /// One generation: the mean, both paths, `C` (rank one and rank mu)
    /// and `σ` (cumulative step-size adaptation), then `C`'s decomposition.
    fn update_samples(&mut self, samples: &Samples, weights: &[f64]) -> Result<(), OptimizerError> {
        let n = self.mean.len();
        check_update(n, samples.rows(), weights.len())?;
        let Constants {
            mu_eff,
            c_sigma,
            d_sigma,
            c_c,
            c_1,
            c_mu,
            chi_n,
        } = self.constants;
        let Work {
            old,
            y,
            y_w,
            rank_mu,
            coordinates,
            whitened,
            ..
        } = &mut self.work;
        old.copy_from_slice(&self.mean);
        y_w.fill(0.0);
        rank_mu.fill(0.0);
        for (x, &w) in samples.rows().zip(weights) {
            if w == 0.0 {
                continue;
            }
            for ((yi, &xi), &oi) in y.iter_mut().zip(x).zip(old.iter()) {
                *yi = (xi - oi) / self.sigma;
            }
            y_w.axpy(w, y, 1.0);
            rank_mu.ger(w, y, y, 1.0);
        }
        for (m, dy) in self.mean.iter_mut().zip(y_w.iter()) {
            *m += self.sigma * dy;
        }
        // C^(-1/2) y_w = B D^-1 B' y_w (a zero D gives no step along it).
        self.b.tr_mul_to(y_w, coordinates);
        for (c, d) in coordinates.iter_mut().zip(self.d.iter()) {
            *c = if *d > 0.0 { *c / d } else { 0.0 };
        }
        self.b.mul_to(coordinates, whitened);
        self.p_sigma *= 1.0 - c_sigma;
        self.p_sigma
            .axpy((c_sigma * (2.0 - c_sigma) * mu_eff).sqrt(), whitened, 1.0);
        self.generation += 1;
        let norm = self.p_sigma.norm();
        let unbiased = (1.0 - (1.0 - c_sigma).powi(2 * self.generation as i32)).sqrt();
        let h_sigma = norm / unbiased < (1.4 + 2.0 / (n as f64 + 1.0)) * chi_n;
        self.p_c *= 1.0 - c_c;
        if h_sigma {
            self.p_c.axpy((c_c * (2.0 - c_c) * mu_eff).sqrt(), y_w, 1.0);
        }
        let delta = if h_sigma { 0.0 } else { c_c * (2.0 - c_c) };
        self.c *= 1.0 - c_1 - c_mu + c_1 * delta;
        self.c.ger(c_1, &self.p_c, &self.p_c, 1.0);
        *rank_mu *= c_mu;
        self.c += &*rank_mu;
        if self.options.blocks {
            let b = self.n_basis;
            for j in 0..n {
                for i in 0..n {
                    if i / b != j / b {
                        self.c[(i, j)] = 0.0;
                    }
                }
            }
        }
        if !self.options.fixed_step_size {
            self.sigma *= ((c_sigma / d_sigma) * (norm / chi_n - 1.0)).exp();
        }
        self.decompose();
        self.refresh_joints();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn rng_from_seed(seed: u64) -> rand::rngs::Xoshiro256PlusPlus {
        rand::rngs::Xoshiro256PlusPlus::seed_from_u64(seed)
    }

    /// Generations until the best cost of a generation is below `target`
    /// (`None`: not within `max`).
    fn solve(
        f: impl Fn(&[f64]) -> f64,
        start: &[f64],
        k: usize,
        sigma: f64,
        target: f64,
        max: usize,
        seed: u64,
    ) -> Option<usize> {
        let mut es = CmaEs::new(k, sigma * sigma, 1, start.len()).unwrap();
        es.set_mean(start).unwrap();
        let mut rng = rng_from_seed(seed);
        let (mut samples, mut w) = (Samples::default(), Vec::new());
        for g in 1..=max {
            es.ask_into(&mut rng, &mut samples);
            let costs: Vec<f64> = samples.rows().map(&f).collect();
            if costs.iter().copied().fold(f64::INFINITY, f64::min) < target {
                return Some(g);
            }
            es.weigh(&costs, &mut w).unwrap();
            es.update_samples(&samples, &w).unwrap();
        }
        None
    }

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }

    fn ellipsoid(x: &[f64]) -> f64 {
        let n = x.len() as f64 - 1.0;
        x.iter()
            .enumerate()
            .map(|(i, v)| 1e6f64.powf(i as f64 / n) * v * v)
            .sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum()
    }

    #[test]
    fn it_solves_the_standard_functions() {
        // Hansen's reference runs (n = 10, default K = 10) need about 1,500
        // evaluations on the sphere to 1e-10 and about 6,000 on the
        // ellipsoid of condition 1e6; without covariance adaptation the
        // ellipsoid needs orders of magnitude more.
        let start = [1.0; 10];
        for seed in 1..=3 {
            let g = solve(sphere, &start, 10, 0.5, 1e-10, 1000, seed).expect("sphere");
            assert!((100..250).contains(&g), "sphere in {g} generations");
            let g = solve(ellipsoid, &start, 10, 0.5, 1e-10, 3000, seed).expect("ellipsoid");
            assert!((300..1200).contains(&g), "ellipsoid in {g} generations");
            let g = solve(rosenbrock, &[0.0; 8], 10, 0.5, 1e-10, 4000, seed).expect("rosenbrock");
            assert!(g < 2000, "rosenbrock in {g} generations");
        }
    }

    #[test]
    fn the_constants_are_the_tutorials() {
        // n = 30, K = 20: mu = 10, mu_eff = 5.9 (Hansen's formulas).
        let c = Constants::new(30, 20);
        assert!((c.mu_eff - 5.9).abs() < 0.05, "{}", c.mu_eff);
        assert!((c.c_1 - 2.0 / (31.3f64.powi(2) + c.mu_eff)).abs() < 1e-15);
        assert!(c.c_1 + c.c_mu < 1.0 && c.c_sigma < 1.0 && c.c_c < 1.0);
        assert!((c.chi_n - 30f64.sqrt() * (1.0 - 1.0 / 120.0 + 1.0 / 18900.0)).abs() < 1e-12);
    }

    #[test]
    fn mu_eff_describes_the_weights_the_updates_use() {
        // Odd and even K: the selection mass of the constants is that of
        // the weights `weigh` gives distinct costs.
        for k in 2..=41 {
            let costs: Vec<f64> = (0..k).rev().map(|i| i as f64).collect();
            let mut es = CmaEs::new(k, 0.05, 1, 3).unwrap();
            let mut w = Vec::new();
            es.weigh(&costs, &mut w).unwrap();
            let mu_eff = 1.0 / w.iter().map(|x| x * x).sum::<f64>();
            let expected = Constants::new(3, k).mu_eff;
            assert!(
                (mu_eff - expected).abs() < 1e-12 * expected,
                "K = {k}: {mu_eff} {expected}"
            );
            assert_eq!(w.iter().filter(|&&x| x > 0.0).count(), k / 2, "K = {k}");
        }
    }

    #[test]
    fn exploration_is_the_trace_of_each_joints_block() {
        let mut es = CmaEs::new(20, 0.05, 3, 5).unwrap();
        assert!(es.lambdas().iter().all(|l| (l - 0.25).abs() < 1e-12));
        let mut rng = rng_from_seed(4);
        let (mut samples, mut w) = (Samples::default(), Vec::new());
        for _ in 0..20 {
            es.ask_into(&mut rng, &mut samples);
            // Only the second joint's weights matter.
            let costs: Vec<f64> = samples
                .rows()
                .map(|x| sphere(&x[5..10]) + 1e-3 * sphere(x))
                .collect();
            es.weigh(&costs, &mut w).unwrap();
            es.update_samples(&samples, &w).unwrap();
        }
        let s2 = es.sigma().powi(2);
        for m in 0..3 {
            let trace: f64 = (5 * m..5 * m + 5).map(|i| s2 * es.covariance()[(i, i)]).sum();
            assert!((es.lambdas()[m] - trace).abs() < 1e-12 * trace.max(1.0));
            let marginal: f64 = es.distributions()[m].eigenvalues().iter().sum();
            assert!(
                (marginal - trace).abs() < 1e-9 * trace.max(1.0),
                "{marginal} {trace}"
            );
        }
        // The joint the cost depends on shrinks fastest.
        assert!(
            es.lambdas()[1] < es.lambdas()[0] && es.lambdas()[1] < es.lambdas()[2],
            "{:?}",
            es.lambdas()
        );
    }

    #[test]
    fn bad_input_is_refused_not_panicked_on() {
        assert!(CmaEs::new(1, 0.05, 2, 2).is_err());
        assert!(CmaEs::new(10, f64::NAN, 2, 2).is_err());
        assert!(CmaEs::new(10, 0.05, 0, 2).is_err());
        let mut es = CmaEs::new(4, 0.05, 1, 2).unwrap();
        assert!(es.set_mean(&[1.0]).is_err());
        let mut w = Vec::new();
        assert!(matches!(
            es.weigh(&[f64::NAN; 4], &mut w),
            Err(OptimizerError::NoFiniteCost { .. })
        ));
        let samples = Samples::zeros(3, 2);
        assert!(es.update_samples(&samples, &[0.5, 0.5]).is_err());
        // NaN costs get no weight and the update stays finite.
        let mut rng = rng_from_seed(1);
        let mut samples = Samples::default();
        es.ask_into(&mut rng, &mut samples);
        es.weigh(&[1.0, f64::NAN, 2.0, f64::INFINITY], &mut w).unwrap();
        es.update_samples(&samples, &w).unwrap();
        assert!(es.mean().iter().all(|x| x.is_finite()) && es.sigma().is_finite());
    }
}
