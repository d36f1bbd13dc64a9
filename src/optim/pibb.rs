//! PI^BB: a covariance-adapting evolution strategy with one Gaussian per
//! joint (see [the model](crate::guide::presets#the-model-as-the-paper-states-it)), in the ask/tell style of evolution strategies.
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
//! covariance to the weighted covariance *around the old mean* (or, as
//! [`CovarianceUpdate`] says, around the new one, or not at all). The
//! covariance's eigenvalues are then bounded from below (`lambda_min`, the
//! exploration floor), optionally relative to the largest and from above.
//! A joint's exploration magnitude `lambda_m` is its covariance's largest
//! eigenvalue.
//!
//! [`run`] drives ask/tell on a [`Problem`] and tells [`Observer`]s what
//! happens; the optimizer itself knows nothing of files or screens.
//!
//! [`PiBB::ask`] and [`PiBB::tell`] take and give one `Vec` per sample, as
//! in pycma. The allocation-free twins, what [`run`] uses, are
//! [`PiBB::ask_into`] (the `K` samples in one contiguous [`Samples`]
//! buffer that the caller reuses) and [`PiBB::tell_samples`]: after the
//! first update neither allocates. A diagonal covariance is bounded without
//! any eigen-decomposition (its eigenvalues are its diagonal); a full one is
//! decomposed (Householder reduction and implicit QR steps) in buffers the
//! optimizer owns.

use rand::Rng;

use crate::error::{OptimizerError, ParameterError, positive};
use crate::optim::distribution::{Bounds, JointDistribution, bound_all};
use crate::optim::eigen::EigenSolver;
use crate::optim::kernels::{accumulate, accumulate_any_size, draw, draw_any_size, recentre_covariances};
use crate::optim::normal::fill_standard_normal;
use crate::optim::samples::Samples;
use crate::optim::weighting::{Weighting, weigh_into};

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
#[non_exhaustive]
pub enum CovarianceForm {
    /// Full `B x B` covariance per joint (paper).
    Full,
    /// Diagonal covariance per joint (2013 code).
    Diagonal,
}

/// How an update sets each joint's covariance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum CovarianceUpdate {
    /// The weighted covariance of the samples around the *old* mean
    /// (PI^BB as the paper states it; the default).
    #[default]
    AboutOldMean,
    /// The weighted covariance around the *new* mean: the cross-entropy
    /// method's fit of a Gaussian to its elites.
    AboutNewMean,
    /// No adaptation: every covariance stays `lambda_init I` (within the
    /// bounds) and only the means move: a control without covariance
    /// adaptation.
    Fixed,
}

impl CovarianceUpdate {
    /// `true` for the default, so that configurations that keep it
    /// serialise as before this option existed.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Configuration of [`PiBB`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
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
    /// Around which mean the covariance is re-estimated, or not at all.
    /// Left out of the serialised form when it is the default, so that the
    /// fingerprints of PI^BB studies do not change.
    #[serde(default, skip_serializing_if = "CovarianceUpdate::is_default")]
    pub covariance_update: CovarianceUpdate,
    /// How much of the re-estimated covariance an update takes, `α` in
    /// `C ← (1 − α) C + α Ĉ` (in (0, 1]; PI^BB's 1: the estimate replaces
    /// the covariance). Below 1 it is CMA-ES's rank-μ learning rate on
    /// PI^BB's per-joint covariances; with [`CovarianceUpdate::Fixed`] it
    /// has no effect. Left out of the serialised form at 1, so that the
    /// fingerprints of PI^BB studies do not change.
    #[serde(default = "full_rate", skip_serializing_if = "is_full_rate")]
    pub covariance_rate: f64,
}

/// PI^BB's covariance learning rate: the estimate replaces the covariance.
fn full_rate() -> f64 {
    1.0
}

fn is_full_rate(rate: &f64) -> bool {
    *rate == 1.0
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
            covariance_update: CovarianceUpdate::AboutOldMean,
            covariance_rate: 1.0,
        }
    }
}

impl PiBBConfig {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_samples(self.samples)?;
        positive("lambda_init", self.lambda_init)?;
        positive("lambda_min", self.bounds.floor)?;
        if let Some(r) = self.bounds.relative_floor
            && !(r.is_finite() && (0.0..=1.0).contains(&r))
        {
            return Err(ParameterError::new("relative_floor", r, "must be in [0, 1]"));
        }
        if let Some(c) = self.bounds.ceiling {
            positive("lambda_max", c)?;
            if c < self.bounds.floor {
                return Err(ParameterError::new(
                    "lambda_max",
                    c,
                    "the ceiling must be >= the floor `lambda_min`",
                ));
            }
        }
        let rate = self.covariance_rate;
        if !(rate.is_finite() && rate > 0.0 && rate <= 1.0) {
            return Err(ParameterError::new(
                "covariance_rate",
                rate,
                "must be in (0, 1]: the share of the new estimate an update takes",
            ));
        }
        match self.weighting {
            Weighting::PiBB { h } => positive("h", h)?,
            Weighting::CrossEntropy { elites } => {
                if elites == 0 || elites > self.samples {
                    return Err(ParameterError::new("elites", elites, "must be between 1 and K"));
                }
            }
            Weighting::CmaRanks => {}
        }
        Ok(())
    }
}

/// Checks a number of samples per update, `K`: 2 to [`MAX_SAMPLES`].
pub(crate) fn check_samples(samples: usize) -> Result<(), ParameterError> {
    if samples < 2 {
        return Err(ParameterError::new(
            "samples",
            samples,
            "needs at least 2 samples per update to compare costs",
        ));
    }
    if samples > MAX_SAMPLES {
        return Err(ParameterError::new(
            "samples",
            samples,
            "at most 100000 samples per update",
        ));
    }
    Ok(())
}

/// The most weights (joints x basis functions) [`PiBB::new`] accepts.
pub const MAX_WEIGHTS: usize = 1_000_000;

/// The most numbers one update's samples may hold (`K` x weights: 400 MB).
const MAX_SAMPLE_VALUES: usize = 50_000_000;

/// Checks an optimizer's dimensions: at least one joint and one basis
/// function, at most `max_weights` weights in all, and `samples` samples
/// of them that fit in memory.
pub(crate) fn check_dimensions(
    n_joints: usize,
    n_basis: usize,
    samples: usize,
    max_weights: usize,
) -> Result<(), ParameterError> {
    if n_joints == 0 || n_basis == 0 {
        return Err(ParameterError::new(
            "dimensions",
            format!("{n_joints} joints x {n_basis} basis functions"),
            "need at least one joint and one basis function",
        ));
    }
    if n_joints.checked_mul(n_basis).is_none_or(|n| n > max_weights) {
        return Err(ParameterError::new(
            "dimensions",
            format!("{n_joints} joints x {n_basis} basis functions (at most {max_weights} weights)"),
            "too many weights for one optimizer: use fewer joints or basis functions",
        ));
    }
    if samples.saturating_mul(n_joints * n_basis) > MAX_SAMPLE_VALUES {
        return Err(ParameterError::new(
            "samples",
            format!("{samples} samples of {} weights", n_joints * n_basis),
            "an update's samples may hold at most 50 million numbers: use fewer samples",
        ));
    }
    Ok(())
}

/// Checks that an update's samples and costs (or weights) fit an
/// optimizer of `dim` weights: one cost per sample, `dim` weights each.
pub(crate) fn check_update<'s>(
    dim: usize,
    samples: impl ExactSizeIterator<Item = &'s [f64]>,
    costs: usize,
) -> Result<(), OptimizerError> {
    if samples.len() != costs {
        return Err(OptimizerError::LengthMismatch {
            samples: samples.len(),
            costs,
        });
    }
    for (index, s) in samples.enumerate() {
        if s.len() != dim {
            return Err(OptimizerError::DimensionMismatch {
                index,
                got: s.len(),
                expected: dim,
            });
        }
    }
    Ok(())
}

/// Checks that a mean has the `dim` weights of its optimizer.
pub(crate) fn check_mean(dim: usize, mean: &[f64]) -> Result<(), OptimizerError> {
    if mean.len() != dim {
        return Err(OptimizerError::DimensionMismatch {
            index: 0,
            got: mean.len(),
            expected: dim,
        });
    }
    Ok(())
}

/// What one call of [`PiBB::tell`] did.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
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
    /// Every joint's mean, concatenated (kept equal to the joints' means).
    mean: Vec<f64>,
    /// `lambda_m` per joint (kept equal to the joints' largest eigenvalues).
    lambdas: Vec<f64>,
    /// The buffers an update works in, allocated once.
    work: Workspace,
}

/// The scratch space of [`PiBB`]'s updates.
#[derive(Debug, Clone)]
struct Workspace {
    /// The standard normal draws of one update, sample after sample.
    z: Vec<f64>,
    /// One sample's deviation from a joint's old mean.
    d: Vec<f64>,
    /// The deviation times the sample's weight.
    wd: Vec<f64>,
    /// A joint's new mean while it is accumulated.
    mean: Vec<f64>,
    /// The eigen-decomposition of full covariances.
    eigen: EigenSolver,
    /// The samples in cost order (rank-based weightings).
    order: Vec<usize>,
    /// The weights of [`PiBB::tell_samples`].
    weights: Vec<f64>,
    /// The means before an update that re-centres the covariance.
    old_mean: Vec<f64>,
    /// The covariances before an update that blends them with the
    /// estimate (a covariance rate below 1), joint after joint.
    old_covariance: Vec<f64>,
}

impl PiBB {
    /// `n_joints` Gaussians of `n_basis` dimensions, `N(0, lambda_init I)`.
    pub fn new(config: PiBBConfig, n_joints: usize, n_basis: usize) -> Result<Self, ParameterError> {
        config.validate()?;
        check_dimensions(n_joints, n_basis, config.samples, MAX_WEIGHTS)?;
        let mut work = Workspace {
            z: Vec::with_capacity(config.samples * n_joints * n_basis),
            d: vec![0.0; n_basis],
            wd: vec![0.0; n_basis],
            mean: vec![0.0; n_basis],
            eigen: EigenSolver::new(n_basis),
            order: Vec::with_capacity(config.samples),
            weights: Vec::with_capacity(config.samples),
            old_mean: Vec::new(),
            old_covariance: Vec::new(),
        };
        let diagonal = config.covariance == CovarianceForm::Diagonal;
        let mut joints = vec![JointDistribution::isotropic(n_basis, config.lambda_init); n_joints];
        // The initial covariance obeys the same bounds as every later one.
        bound_all(&mut joints, &config.bounds, diagonal, &mut work.eigen);
        Ok(Self {
            config,
            n_basis,
            mean: joints.iter().flat_map(|j| j.mean.iter().copied()).collect(),
            lambdas: joints.iter().map(JointDistribution::lambda).collect(),
            joints,
            updates: 0,
            work,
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
    pub fn lambdas(&self) -> &[f64] {
        &self.lambdas
    }

    /// The current mean, all joints concatenated.
    pub fn mean(&self) -> &[f64] {
        &self.mean
    }

    /// Replaces the mean (e.g. to start from a known policy).
    pub fn set_mean(&mut self, mean: &[f64]) -> Result<(), OptimizerError> {
        check_mean(self.dim(), mean)?;
        for (j, chunk) in self.joints.iter_mut().zip(mean.chunks(self.n_basis)) {
            j.mean.copy_from_slice(chunk);
        }
        self.mean.copy_from_slice(mean);
        Ok(())
    }

    /// Draws `K` samples from the current distributions, one `Vec` each
    /// (see [`PiBB::ask_into`] for the allocation-free form).
    pub fn ask<R: Rng + ?Sized>(&mut self, rng: &mut R) -> Vec<Vec<f64>> {
        let mut samples = Samples::default();
        self.ask_into(rng, &mut samples);
        samples.to_rows()
    }

    /// Draws `K` samples from the current distributions into `samples`
    /// (resized to `K x dim`; it allocates only when it grows). The same
    /// random numbers, in the same order, as [`PiBB::ask`]: the standard
    /// normal draws of all samples at once (the batch ziggurat of `optim/normal.rs`),
    /// then, per sample and joint, the mean plus the joint's factor times
    /// its `B` draws.
    pub fn ask_into<R: Rng + ?Sized>(&mut self, rng: &mut R, samples: &mut Samples) {
        let (k, dim) = (self.config.samples, self.dim());
        samples.resize(k, dim);
        let first = self.config.mean_as_first_sample;
        let z = &mut self.work.z;
        z.resize((k - usize::from(first)) * dim, 0.0);
        fill_standard_normal(rng, z);
        let (joints, mean, z) = (&self.joints[..], &self.mean[..], &z[..]);
        match self.n_basis {
            2 => draw::<2>(joints, mean, first, z, samples),
            3 => draw::<3>(joints, mean, first, z, samples),
            4 => draw::<4>(joints, mean, first, z, samples),
            5 => draw::<5>(joints, mean, first, z, samples),
            6 => draw::<6>(joints, mean, first, z, samples),
            7 => draw::<7>(joints, mean, first, z, samples),
            8 => draw::<8>(joints, mean, first, z, samples),
            _ => draw_any_size(joints, mean, first, z, samples),
        }
    }

    /// Weighs `costs` with the configured weighting into `weights`
    /// (allocation-free once `weights` has room for them): see
    /// [`weights`](crate::optim::weights).
    pub(crate) fn weigh(&mut self, costs: &[f64], weights: &mut Vec<f64>) -> Result<(), OptimizerError> {
        weigh_into(self.config.weighting, costs, weights, &mut self.work.order)
    }

    /// Updates the distributions from samples and their costs: weighs the
    /// costs, then [`PiBB::update`].
    pub fn tell(&mut self, samples: &[Vec<f64>], costs: &[f64]) -> Result<UpdateInfo, OptimizerError> {
        check_update(self.dim(), samples.iter().map(Vec::as_slice), costs.len())?;
        let mut w = Vec::with_capacity(costs.len());
        self.weigh(costs, &mut w)?;
        self.update(samples, &w)?;
        Ok(UpdateInfo {
            non_finite: costs.iter().filter(|c| !c.is_finite()).count(),
            weights: w,
        })
    }

    /// [`PiBB::tell`] for samples in one buffer, without allocating:
    /// returns the weights it gave them.
    pub fn tell_samples(&mut self, samples: &Samples, costs: &[f64]) -> Result<&[f64], OptimizerError> {
        check_update(self.dim(), samples.rows(), costs.len())?;
        let mut w = std::mem::take(&mut self.work.weights);
        let result = self
            .weigh(costs, &mut w)
            .and_then(|()| self.update_samples(samples, &w));
        self.work.weights = w;
        result.map(|()| self.work.weights.as_slice())
    }

    /// Updates the distributions from samples and their weights (summing
    /// to 1): new mean `Σ P_k theta_k`, new covariance
    /// `Σ P_k (theta_k - theta)(theta_k - theta)'` around the old mean
    /// (unless [`PiBBConfig::covariance_update`] says otherwise), then the
    /// eigenvalue bounds.
    pub fn update(&mut self, samples: &[Vec<f64>], weights: &[f64]) -> Result<(), OptimizerError> {
        check_update(self.dim(), samples.iter().map(Vec::as_slice), weights.len())?;
        self.apply(samples.iter().map(Vec::as_slice), weights);
        Ok(())
    }

    /// [`PiBB::update`] for samples in one buffer, without allocating.
    pub fn update_samples(&mut self, samples: &Samples, weights: &[f64]) -> Result<(), OptimizerError> {
        check_update(self.dim(), samples.rows(), weights.len())?;
        self.apply(samples.rows(), weights);
        Ok(())
    }

    /// The update of checked samples (see [`PiBB::update`]).
    fn apply<'s>(&mut self, samples: impl Iterator<Item = &'s [f64]> + Clone, weights: &[f64]) {
        let diagonal = self.config.covariance == CovarianceForm::Diagonal;
        let recentre = self.config.covariance_update == CovarianceUpdate::AboutNewMean;
        if recentre {
            self.work.old_mean.clone_from(&self.mean);
        }
        let rate = self.config.covariance_rate;
        let blend = rate < 1.0 && self.config.covariance_update != CovarianceUpdate::Fixed;
        if blend {
            let old = &mut self.work.old_covariance;
            old.clear();
            for joint in &self.joints {
                old.extend_from_slice(joint.covariance.as_slice());
            }
        }
        let (joints, means) = (&mut self.joints[..], &mut self.mean[..]);
        match self.n_basis {
            2 => accumulate::<2, _>(joints, means, samples, weights, diagonal),
            3 => accumulate::<3, _>(joints, means, samples, weights, diagonal),
            4 => accumulate::<4, _>(joints, means, samples, weights, diagonal),
            5 => accumulate::<5, _>(joints, means, samples, weights, diagonal),
            6 => accumulate::<6, _>(joints, means, samples, weights, diagonal),
            7 => accumulate::<7, _>(joints, means, samples, weights, diagonal),
            8 => accumulate::<8, _>(joints, means, samples, weights, diagonal),
            _ => {
                let Workspace { d, wd, mean, .. } = &mut self.work;
                accumulate_any_size(joints, means, samples, weights, diagonal, (d, wd, mean))
            }
        }
        match self.config.covariance_update {
            CovarianceUpdate::AboutOldMean => {}
            CovarianceUpdate::AboutNewMean => {
                let work = &mut self.work;
                recentre_covariances(&mut self.joints, &work.old_mean, weights, diagonal, &mut work.d);
            }
            CovarianceUpdate::Fixed => {
                for joint in &mut self.joints {
                    joint.covariance.fill_with_identity();
                    joint.covariance *= self.config.lambda_init;
                }
            }
        }
        if blend {
            let size = self.n_basis * self.n_basis;
            for (joint, old) in self
                .joints
                .iter_mut()
                .zip(self.work.old_covariance.chunks_exact(size))
            {
                for (c, &o) in joint.covariance.as_mut_slice().iter_mut().zip(old) {
                    *c = (1.0 - rate) * o + rate * *c;
                }
            }
        }
        let eigen = &mut self.work.eigen;
        bound_all(&mut self.joints, &self.config.bounds, diagonal, eigen);
        for (l, joint) in self.lambdas.iter_mut().zip(&self.joints) {
            *l = joint.lambda();
        }
        self.updates += 1;
    }
}
