//! Experiments: many sessions in parallel, aggregated as in the paper.
//!
//! The optimisation study (SPEC §6 E1) runs, for one arm, every target of
//! the grid scaled to the arm's reach, several sessions per target, and
//! averages `lambda_m` over all sessions at each update. From the averages
//! come the total exploration `Σ_m lambda_m`, the relative exploration
//! `lambda_m / Σ lambda`, and for every joint the update at which its
//! relative exploration peaks.
//!
//! Sessions run in parallel with rayon. Each session's random stream is
//! derived from `(seed, arm name, target index, session index)` by
//! [`session_seed`], and results are stored in job order, so the numbers
//! are the same for any number of threads.

use rayon::prelude::*;
use serde::Serialize;

use crate::arm::Arm;
use crate::error::{Error, StoreError};
use crate::session::{Session, SessionConfig};
use crate::store::{Expected, SessionFiles};
use crate::task::Cost;

/// What a study runs, for every arm.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// The configuration of every session.
    pub session: SessionConfig,
    /// Targets for an arm of reach 1; scaled by each arm's total length.
    /// Default: the paper's 20.
    pub targets: Vec<[f64; 2]>,
    /// Sessions per target (paper: 10).
    pub sessions_per_target: usize,
    /// The master seed.
    pub seed: u64,
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            session: SessionConfig::default(),
            targets: crate::task::paper_targets(),
            sessions_per_target: 10,
            seed: 1,
        }
    }
}

impl StudyConfig {
    /// Checks the session configuration, that the targets are finite, that
    /// there is at least one target and one session per target, and that the
    /// study holds at most [`MAX_SESSION_UPDATES`] session-updates.
    pub fn validate(&self) -> Result<(), crate::error::ParameterError> {
        if self.targets.is_empty() || self.sessions_per_target == 0 {
            return Err(crate::error::ParameterError::new(
                "sessions",
                format!(
                    "{} targets x {} sessions",
                    self.targets.len(),
                    self.sessions_per_target
                ),
                "a study needs at least one target and one session per target",
            ));
        }
        let size = self
            .targets
            .len()
            .saturating_mul(self.sessions_per_target)
            .saturating_mul(self.session.updates);
        if size > MAX_SESSION_UPDATES {
            return Err(crate::error::ParameterError::new(
                "sessions",
                format!(
                    "{} targets x {} sessions x {} updates",
                    self.targets.len(),
                    self.sessions_per_target,
                    self.session.updates
                ),
                "a study may hold at most 10 million session-updates per arm (targets x sessions x updates): it keeps every lambda curve in memory",
            ));
        }
        if let Some(t) = self.targets.iter().find(|t| !t.iter().all(|v| v.is_finite())) {
            return Err(crate::error::ParameterError::new(
                "target",
                format!("{t:?}"),
                "both coordinates must be finite numbers",
            ));
        }
        self.session.validate()
    }
}

/// The most session-updates (targets x sessions x updates) one arm's study may hold.
pub const MAX_SESSION_UPDATES: usize = 10_000_000;

/// Target indices no study uses, reserved for the other random streams
/// derived with [`session_seed`]: the bootstrap, E3, the task figure.
pub(crate) const STREAM_BOOTSTRAP: usize = usize::MAX;
/// See [`STREAM_BOOTSTRAP`].
pub(crate) const STREAM_INTERACTIONS: usize = usize::MAX - 1;
/// See [`STREAM_BOOTSTRAP`].
pub(crate) const STREAM_TASK_FIGURE: usize = usize::MAX - 2;

/// The random seed of one session: a SplitMix64 hash of the master seed,
/// the arm's name (FNV-1a), the target's index and the session's index.
/// Independent of the order in which sessions run and of which other arms
/// or targets are in the study.
pub fn session_seed(seed: u64, arm: &str, target: usize, session: usize) -> u64 {
    fn mix(mut z: u64) -> u64 {
        z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    let name = arm.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    });
    mix(mix(mix(mix(seed) ^ name) ^ target as u64) ^ session as u64)
}

/// One finished session of a study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SessionResult {
    /// Index of the target in [`StudyConfig::targets`].
    pub target_index: usize,
    /// Index of the session for that target.
    pub session: usize,
    /// The (scaled) target.
    pub target: [f64; 2],
    /// The seed the session ran with.
    pub seed: u64,
    /// `lambdas[u][m]` before update `u + 1`.
    pub lambdas: Vec<Vec<f64>>,
    /// Distance of the final mean movement's end effector to the target.
    pub final_error: f64,
    /// Cost of the final mean.
    pub final_cost: Cost,
    /// Rollouts with a non-finite cost.
    pub non_finite: usize,
}

/// The peak of one joint's relative exploration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Joint number, from 1 (the shoulder).
    pub joint: usize,
    /// Update at which the peak occurs, from 1.
    pub update: usize,
    /// The peak value of `lambda_m / Σ lambda`.
    pub value: f64,
}

/// Quartiles of a sample: first, median, third (linear interpolation).
pub fn quartiles(values: &mut [f64]) -> [f64; 3] {
    values.sort_by(f64::total_cmp);
    let at = |p: f64| {
        let x = p * (values.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x - x.floor());
        if i + 1 < values.len() {
            values[i] * (1.0 - f) + values[i + 1] * f
        } else {
            values[i]
        }
    };
    [at(0.25), at(0.5), at(0.75)]
}

/// A 90% bootstrap interval of one joint's peak (sessions resampled with
/// replacement, the aggregate and its peak recomputed each time).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakInterval {
    /// Joint number, from 1.
    pub joint: usize,
    /// 5th and 95th percentile of the peak value.
    pub value: [f64; 2],
    /// 5th and 95th percentile of the peak update.
    pub update: [usize; 2],
}

/// Number of bootstrap resamples behind [`PeakInterval`]s.
pub const BOOTSTRAP_RESAMPLES: usize = 200;

/// Per joint, the update and value of the first maximum of the relative
/// exploration `lambda_m / Σ lambda` of the averaged curves `mean`.
fn relative_peaks(mean: &[Vec<f64>]) -> Vec<Peak> {
    let dofs = mean[0].len();
    let mut best = vec![(0usize, f64::MIN); dofs];
    for (u, l) in mean.iter().enumerate() {
        let total: f64 = l.iter().sum();
        for (m, b) in best.iter_mut().enumerate() {
            let r = l[m] / total;
            if r > b.1 {
                *b = (u, r);
            }
        }
    }
    best.iter()
        .enumerate()
        .map(|(m, &(u, v))| Peak {
            joint: m + 1,
            update: u + 1,
            value: v,
        })
        .collect()
}

/// Bootstrap intervals of every joint's peak, from `resamples` resamples of
/// the sessions drawn with a generator seeded by `seed`.
pub fn bootstrap_peaks(sessions: &[SessionResult], resamples: usize, seed: u64) -> Vec<PeakInterval> {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(seed);
    let (n, updates, dofs) = (
        sessions.len(),
        sessions[0].lambdas.len(),
        sessions[0].lambdas[0].len(),
    );
    let mut mean = vec![vec![0.0; dofs]; updates];
    let mut values = vec![Vec::with_capacity(resamples); dofs];
    let mut at = vec![Vec::with_capacity(resamples); dofs];
    for _ in 0..resamples {
        mean.iter_mut().for_each(|l| l.fill(0.0));
        for _ in 0..n {
            let s = &sessions[rng.random_range(0..n)];
            for (acc, l) in mean.iter_mut().zip(&s.lambdas) {
                for (a, x) in acc.iter_mut().zip(l) {
                    *a += x;
                }
            }
        }
        for p in relative_peaks(&mean) {
            values[p.joint - 1].push(p.value);
            at[p.joint - 1].push(p.update as f64);
        }
    }
    let interval = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let pick = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        [pick(0.05), pick(0.95)]
    };
    (0..dofs)
        .map(|m| {
            let u = interval(&mut at[m]);
            PeakInterval {
                joint: m + 1,
                value: interval(&mut values[m]),
                update: [u[0] as usize, u[1] as usize],
            }
        })
        .collect()
}

/// The aggregate of all sessions of one arm, as in the paper's figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArmSummary {
    /// Number of sessions aggregated.
    pub sessions: usize,
    /// `mean_lambda[u][m]`: `lambda_m` averaged over sessions, at update `u + 1`.
    pub mean_lambda: Vec<Vec<f64>>,
    /// `Σ_m mean_lambda[u][m]`.
    pub total: Vec<f64>,
    /// `mean_lambda[u][m] / total[u]`.
    pub relative: Vec<Vec<f64>>,
    /// Standard deviation of `lambda_m` over sessions.
    pub std_lambda: Vec<Vec<f64>>,
    /// Quartiles of `lambda_m` over sessions.
    pub quartiles: Vec<Vec<[f64; 3]>>,
    /// Per joint, the peak of its relative exploration.
    pub peaks: Vec<Peak>,
    /// Per joint, 90% bootstrap intervals of its peak's value and update.
    pub peak_intervals: Vec<PeakInterval>,
    /// Joints (from 1) in the order of their peaks' updates, leaving out
    /// joints that peak at update 1 (the paper's convention: those are
    /// frozen throughout and peak where all joints start equal).
    pub order: Vec<usize>,
    /// Update (from 1) and value of the total exploration's peak.
    pub total_peak: (usize, f64),
    /// Mean final reach error over sessions.
    pub final_error_mean: f64,
    /// Largest final reach error.
    pub final_error_max: f64,
    /// Fraction of sessions whose final reach error is below 0.05 x reach.
    pub reached: f64,
    /// Mean final cost over sessions.
    pub final_cost_mean: f64,
    /// Rollouts with a non-finite cost, over all sessions.
    pub non_finite: usize,
}

impl ArmSummary {
    /// Aggregates sessions (all with the same number of updates and joints)
    /// of an arm of reach `reach`; `seed` drives the bootstrap.
    ///
    /// # Panics
    /// If `sessions` is empty.
    pub fn new(sessions: &[SessionResult], reach: f64, seed: u64) -> Self {
        assert!(!sessions.is_empty(), "nothing to aggregate");
        let n = sessions.len() as f64;
        let updates = sessions[0].lambdas.len();
        let dofs = sessions[0].lambdas[0].len();
        let mut mean_lambda = vec![vec![0.0; dofs]; updates];
        let mut std_lambda = vec![vec![0.0; dofs]; updates];
        let mut quart = vec![vec![[0.0; 3]; dofs]; updates];
        let mut column = vec![0.0; sessions.len()];
        for u in 0..updates {
            for m in 0..dofs {
                for (c, s) in column.iter_mut().zip(sessions) {
                    *c = s.lambdas[u][m];
                }
                let mean = column.iter().sum::<f64>() / n;
                let var = column.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
                mean_lambda[u][m] = mean;
                std_lambda[u][m] = var.sqrt();
                quart[u][m] = quartiles(&mut column);
            }
        }
        let total: Vec<f64> = mean_lambda.iter().map(|l| l.iter().sum()).collect();
        let relative: Vec<Vec<f64>> = mean_lambda
            .iter()
            .zip(&total)
            .map(|(l, t)| l.iter().map(|x| x / t).collect())
            .collect();
        let peaks = relative_peaks(&mean_lambda);
        let mut ordered: Vec<Peak> = peaks.iter().copied().filter(|p| p.update > 1).collect();
        ordered.sort_by_key(|p| (p.update, p.joint));
        let (at, top) = crate::analysis::argmax(&total);
        let total_peak = (at + 1, top);
        let errors: Vec<f64> = sessions.iter().map(|s| s.final_error).collect();
        Self {
            sessions: sessions.len(),
            mean_lambda,
            total,
            relative,
            std_lambda,
            quartiles: quart,
            peak_intervals: bootstrap_peaks(sessions, BOOTSTRAP_RESAMPLES, seed),
            peaks,
            order: ordered.iter().map(|p| p.joint).collect(),
            total_peak,
            final_error_mean: errors.iter().sum::<f64>() / n,
            final_error_max: errors.iter().copied().fold(0.0, f64::max),
            reached: errors.iter().filter(|&&e| e < 0.05 * reach).count() as f64 / n,
            final_cost_mean: sessions.iter().map(|s| s.final_cost.total()).sum::<f64>() / n,
            non_finite: sessions.iter().map(|s| s.non_finite).sum(),
        }
    }
}

/// Watches a study: called from worker threads as sessions finish.
pub trait StudyObserver: Sync {
    /// A session of arm `arm` has been computed.
    fn session_done(&self, _arm: &str, _result: &SessionResult) {}
    /// A session of arm `arm` was read from the study's [`SessionFiles`]
    /// instead of being computed.
    fn session_resumed(&self, _arm: &str, _result: &SessionResult) {}
    /// A stored session of arm `arm` could not be used (damaged, or made
    /// with another configuration) and is computed again; `why` says why.
    fn session_discarded(&self, _arm: &str, _why: &StoreError) {}
    /// Asked before every session that has to be computed: `false` stops
    /// the study, which then returns [`Error::Interrupted`]. The default
    /// always proceeds.
    fn proceed(&self) -> bool {
        true
    }
}

/// An observer that does nothing.
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl StudyObserver for Silent {}

/// The study of one arm: every session and their aggregate.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmStudy {
    /// The arm's name (used in file names and seeds).
    pub name: String,
    /// Its total length.
    pub reach: f64,
    /// Its number of joints.
    pub dofs: usize,
    /// Every session, ordered by target then session.
    pub sessions: Vec<SessionResult>,
    /// The aggregate.
    pub summary: ArmSummary,
}

/// One job of a study: which target, which session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Job {
    /// Index into the targets.
    pub target_index: usize,
    /// Session index for that target.
    pub session: usize,
}

/// All jobs of a study for one arm, in the order results are stored.
pub fn jobs(config: &StudyConfig) -> Vec<Job> {
    (0..config.targets.len())
        .flat_map(|t| {
            (0..config.sessions_per_target).map(move |s| Job {
                target_index: t,
                session: s,
            })
        })
        .collect()
}

/// The session of `job` in the study of arm `name`: its target scaled to
/// the arm's reach and its own seed. Running it gives the study's numbers.
///
/// # Panics
/// If `job.target_index` is not an index of `config.targets`.
pub fn job_session<'a>(
    arm: &'a Arm,
    name: &str,
    config: &StudyConfig,
    job: Job,
) -> Result<Session<'a>, Error> {
    let reach = arm.morphology().total_length();
    let unit = config.targets[job.target_index];
    let target = [unit[0] * reach, unit[1] * reach];
    let seed = session_seed(config.seed, name, job.target_index, job.session);
    Session::new(arm, target, config.session.clone(), seed)
}

/// Runs one session of a study.
pub fn run_job(arm: &Arm, name: &str, config: &StudyConfig, job: Job) -> Result<SessionResult, Error> {
    let session = job_session(arm, name, config, job)?;
    let record = session.run(&mut [])?;
    Ok(SessionResult {
        target_index: job.target_index,
        session: job.session,
        target: session.task().target,
        seed: session.seed(),
        lambdas: record.lambdas,
        final_error: record.final_error,
        final_cost: record.final_cost,
        non_finite: record.non_finite,
    })
}

/// Runs the study of one arm on the current rayon pool.
pub fn run_arm(
    arm: &Arm,
    name: &str,
    config: &StudyConfig,
    observer: &dyn StudyObserver,
) -> Result<ArmStudy, Error> {
    run_arm_stored(arm, name, config, observer, None)
}

/// Runs the study of one arm on the current rayon pool, writing every
/// session to `files` as soon as it is computed (when given). When `files`
/// resumes, the sessions stored there under the same
/// [`study_fingerprint`](crate::store::study_fingerprint) are read instead
/// of computed; the result is bit for bit that of an uninterrupted run.
pub fn run_arm_stored(
    arm: &Arm,
    name: &str,
    config: &StudyConfig,
    observer: &dyn StudyObserver,
    files: Option<&SessionFiles>,
) -> Result<ArmStudy, Error> {
    config.validate()?;
    let reach = arm.morphology().total_length();
    let fingerprint = files.map(|_| crate::store::study_fingerprint(config, name, arm.morphology()));
    let sessions = jobs(config)
        .into_par_iter()
        .map(|job| {
            if let (Some(files), Some(fingerprint)) = (files, fingerprint)
                && files.resumes()
            {
                let unit = config.targets[job.target_index];
                let expected = Expected {
                    fingerprint,
                    job,
                    seed: session_seed(config.seed, name, job.target_index, job.session),
                    target: [unit[0] * reach, unit[1] * reach],
                    updates: config.session.updates,
                    dofs: arm.dofs(),
                };
                match files.load(name, &expected) {
                    Ok(Some(r)) => {
                        observer.session_resumed(name, &r);
                        return Ok(r);
                    }
                    Ok(None) => {}
                    Err(e @ StoreError::Unusable { .. }) => observer.session_discarded(name, &e),
                    Err(e) => return Err(e.into()),
                }
            }
            if !observer.proceed() {
                return Err(Error::Interrupted);
            }
            let r = run_job(arm, name, config, job)?;
            if let (Some(files), Some(fingerprint)) = (files, fingerprint) {
                files.save(name, fingerprint, &r)?;
            }
            observer.session_done(name, &r);
            Ok(r)
        })
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(ArmStudy {
        name: name.to_string(),
        reach,
        dofs: arm.dofs(),
        summary: ArmSummary::new(
            &sessions,
            reach,
            session_seed(config.seed, name, STREAM_BOOTSTRAP, usize::MAX),
        ),
        sessions,
    })
}
