//! A learning session: PI^BB on one (arm, target, seed).
//!
//! ```no_run
//! use pdff::prelude::*;
//!
//! let morphology = Morphology::from_file("urdf/human.urdf")?;
//! let record = Session::new(&morphology, [0.0, 0.85], SessionConfig::default(), 1)?.run(&mut [])?;
//! println!("final reach error {:.3}", record.final_error);
//! println!("lambda of the shoulder per update: {:?}", record.lambda_of(0)?);
//! # Ok::<(), pdff::error::Error>(())
//! ```

use crate::error::{Error, ObserverError, ParameterError};
use crate::learn::distance;
use crate::learn::{Cost, CostConfig, DynamicRollout, Policy, PolicyConfig, Rollout, Task};
use crate::model::Morphology;
use crate::optim::{
    AskTell, CmaEs, CmaEsOptions, Evaluation, Flow, Observer, PiBB, PiBBConfig, Problem, UpdateState, run,
};
use crate::sim::{Arm, DynamicArm, DynamicsConfig, Kinematics, check_inertia};
use crate::study::exploration::relative_exploration;
use crate::study::seeds::rng_from_seed;

/// Updates per session in the paper.
pub const DEFAULT_UPDATES: usize = 100;

/// The most rollouts (updates x samples) one session may have.
pub(crate) const MAX_ROLLOUTS: usize = 10_000_000;
/// How rollouts execute the policy.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// The paper's arm: the policy's accelerations are integrated exactly
    /// and the terminal posture goes through forward kinematics.
    #[default]
    Kinematic,
    /// A rapier2d multibody simulation driven by a controller
    /// ([`DynamicArm`]); the cost is that of the simulated movement.
    Dynamic(DynamicsConfig),
}

impl Mode {
    /// `kinematic` or `dynamic`.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Kinematic => "kinematic",
            Mode::Dynamic(_) => "dynamic",
        }
    }
}

/// Which optimizer a session runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum Algorithm {
    /// PI^BB, configured by [`SessionConfig::optimizer`] (the paper's; the
    /// cross-entropy method and the fixed-σ control are PI^BB
    /// configurations: [`Weighting::CrossEntropy`](crate::optim::Weighting)
    /// and [`CovarianceUpdate`](crate::optim::CovarianceUpdate)).
    #[default]
    PiBB,
    /// [`CmaEs`]: one covariance over all weights, with evolution paths.
    /// Of [`SessionConfig::optimizer`] it uses `samples` and `lambda_init`
    /// (`σ² C = lambda_init I` at the start) only: no floor, no bounds, no
    /// mean as first sample.
    CmaEs,
}

impl Algorithm {
    /// `true` for PI^BB, the default (left out of serialised configurations,
    /// so that their fingerprints stay those of before this choice existed).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Everything a session needs besides the arm, the target and the seed.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct SessionConfig {
    /// The policy class (timing and basis).
    pub policy: PolicyConfig,
    /// The cost function.
    pub cost: CostConfig,
    /// The optimizer.
    pub optimizer: PiBBConfig,
    /// Number of updates (paper: 100).
    pub updates: usize,
    /// Forward kinematics of the rollouts' terminal posture (kinematic mode).
    pub kinematics: Kinematics,
    /// Kinematic (default) or dynamic rollouts.
    pub mode: Mode,
    /// PI^BB (default) or CMA-ES.
    #[serde(default, skip_serializing_if = "Algorithm::is_default")]
    pub algorithm: Algorithm,
    /// How CMA-ES departs from CMA-ES proper (with [`Algorithm::CmaEs`]
    /// only; left out of serialised configurations at its default).
    #[serde(default, skip_serializing_if = "CmaEsOptions::is_default")]
    pub cmaes: CmaEsOptions,
}

impl Default for SessionConfig {
    fn default() -> Self {
        Self {
            policy: PolicyConfig::default(),
            cost: CostConfig::default(),
            optimizer: PiBBConfig::default(),
            updates: DEFAULT_UPDATES,
            kinematics: Kinematics::Rapier,
            mode: Mode::Kinematic,
            algorithm: Algorithm::PiBB,
            cmaes: CmaEsOptions::default(),
        }
    }
}

impl SessionConfig {
    /// Checks every parameter, and that the session has at most
    /// 10 million rollouts (updates x samples).
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.policy.timing.validate()?;
        self.cost.validate()?;
        self.optimizer.validate()?;
        self.cmaes.validate()?;
        if self.updates == 0 {
            return Err(ParameterError::new("updates", 0, "need at least one update"));
        }
        if self.updates.saturating_mul(self.optimizer.samples) > MAX_ROLLOUTS {
            return Err(ParameterError::new(
                "updates",
                format!("{} (x {} samples)", self.updates, self.optimizer.samples),
                "a session may have at most 10 million rollouts (updates x samples): its record keeps every cost",
            ));
        }
        if let Mode::Dynamic(d) = &self.mode {
            d.validate()?;
        }
        Ok(())
    }
}

impl Evaluation for Cost {
    fn total(&self) -> f64 {
        Cost::total(self)
    }
}

/// The optimizer only asks with samples of the policy's size.
impl Problem for Rollout<'_> {
    type Evaluation = Cost;
    fn evaluate(&mut self, theta: &[f64]) -> Cost {
        self.cost_of(theta)
    }
    /// A kinematic rollout's cost is a function of `theta` alone: its
    /// buffers are overwritten by every evaluation.
    fn is_deterministic(&self) -> bool {
        true
    }
}

/// The optimizer only asks with samples of the policy's size.
impl Problem for DynamicRollout<'_> {
    type Evaluation = Cost;
    fn evaluate(&mut self, theta: &[f64]) -> Cost {
        self.cost_of(theta)
    }
    /// Every simulated rollout starts from the same reset state (tested:
    /// `the_same_theta_gives_the_same_cost_whatever_ran_before`).
    fn is_deterministic(&self) -> bool {
        true
    }
}

/// What a session records, per update (index 0 is update 1).
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct SessionRecord {
    /// `lambdas[u][m]`: exploration magnitude of joint `m` before update `u + 1`.
    pub lambdas: Vec<Vec<f64>>,
    /// The mean (all joints' weights) before update `u + 1`.
    pub means: Vec<Vec<f64>>,
    /// Cost of the mean before update `u + 1`, with its parts.
    pub mean_costs: Vec<Cost>,
    /// The total costs of the `K` samples of update `u + 1`.
    pub sample_costs: Vec<Vec<f64>>,
    /// Samples with NaN or infinite costs, over the whole session.
    pub non_finite: usize,
    /// `lambda_m` after the last update.
    pub final_lambdas: Vec<f64>,
    /// The mean after the last update.
    pub final_mean: Vec<f64>,
    /// Its cost.
    pub final_cost: Cost,
    /// The end effector at the terminal step of the final mean movement.
    pub final_tip: [f64; 2],
    /// Distance from `final_tip` to the target.
    pub final_error: f64,
    /// `true` for a dynamic-mode session (its costs count torque saturation).
    pub dynamic: bool,
}

impl SessionRecord {
    /// `lambda_m` of joint `joint` (0 is the shoulder) at every update; an
    /// error for a joint the session's arm lacks.
    pub fn lambda_of(&self, joint: usize) -> Result<Vec<f64>, ParameterError> {
        self.lambdas
            .iter()
            .map(|l| l.get(joint).copied())
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| {
                let dofs = self.lambdas.first().map_or(0, Vec::len);
                ParameterError::new(
                    "joint",
                    format!("{joint} of {dofs}"),
                    "give a joint from 0 (the shoulder) to the arm's joints less one",
                )
            })
    }

    /// `lambda_m / Σ lambda` of every joint at every update: each joint's
    /// share of the exploration.
    pub fn relative_exploration(&self) -> Vec<Vec<f64>> {
        self.lambdas.iter().map(|l| relative_exploration(l)).collect()
    }

    /// `Σ_m lambda_m` at every update.
    pub fn total_exploration(&self) -> Vec<f64> {
        self.lambdas.iter().map(|l| l.iter().sum()).collect()
    }
}

/// The observer that fills a [`SessionRecord`].
#[derive(Debug, Default)]
pub(crate) struct Recorder {
    /// What has been recorded so far.
    pub record: SessionRecord,
}

impl Observer<Cost> for Recorder {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.record.lambdas.push(s.lambdas.to_vec());
        self.record.means.push(s.mean.to_vec());
        self.record.mean_costs.push(*s.mean_evaluation);
        self.record
            .sample_costs
            .push(s.sample_evaluations.iter().map(Cost::total).collect());
        self.record.non_finite += s.non_finite;
        Ok(Flow::Continue)
    }

    fn observe_final(&mut self, s: &UpdateState<'_, Cost>) -> Result<(), ObserverError> {
        self.record.final_lambdas = s.lambdas.to_vec();
        self.record.final_mean = s.mean.to_vec();
        self.record.final_cost = *s.mean_evaluation;
        Ok(())
    }
}

/// PI^BB learning to reach one target with one arm, from one seed.
#[derive(Debug)]
pub struct Session<'a> {
    morphology: &'a Morphology,
    policy: Policy,
    task: Task,
    config: SessionConfig,
    seed: u64,
}

impl<'a> Session<'a> {
    /// Prepares a session; checks the configuration and the target, and in
    /// dynamic mode that the arm has the inertial data dynamics needs.
    pub fn new(
        morphology: &'a Morphology,
        target: [f64; 2],
        config: SessionConfig,
        seed: u64,
    ) -> Result<Self, Error> {
        config.validate()?;
        if let Mode::Dynamic(_) = &config.mode {
            check_inertia(morphology)?;
        }
        let policy = Policy::new(config.policy, morphology.dofs())?;
        let task = Task::for_arm(morphology, target, config.cost);
        task.validate()?;
        Ok(Self {
            morphology,
            policy,
            task,
            config,
            seed,
        })
    }

    /// The arm's morphology.
    pub fn morphology(&self) -> &Morphology {
        self.morphology
    }

    /// The policy class.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// The task.
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// The configuration.
    pub fn config(&self) -> &SessionConfig {
        &self.config
    }

    /// The seed of its random numbers.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Runs all updates; `observers` see every update besides the recorder.
    /// In kinematic mode the arm is built here (a rapier chain; many
    /// sessions of one arm can share one with [`Session::run_on`]); in
    /// dynamic mode a rapier world is.
    pub fn run(&self, observers: &mut [&mut dyn Observer<Cost>]) -> Result<SessionRecord, Error> {
        match &self.config.mode {
            Mode::Kinematic => self.run_on(&Arm::new(self.morphology)?, observers),
            Mode::Dynamic(d) => self.run_dynamic(d, observers),
        }
    }

    /// [`Session::run`] on `arm`, a kinematic arm built once (with
    /// [`Arm::new`]) from this session's morphology and shared by many
    /// sessions, as a study's sessions of one arm share it. In dynamic mode
    /// `arm` is not used: a rapier world is built as by [`Session::run`].
    /// An arm of another morphology is refused.
    pub fn run_on(
        &self,
        arm: &Arm,
        observers: &mut [&mut dyn Observer<Cost>],
    ) -> Result<SessionRecord, Error> {
        if arm.morphology() != self.morphology {
            return Err(ParameterError::new(
                "arm",
                format!(
                    "{} (the session's: {})",
                    arm.morphology().name,
                    self.morphology.name
                ),
                "must be built from the session's own morphology",
            )
            .into());
        }
        match &self.config.mode {
            Mode::Kinematic => {
                let rollout =
                    Rollout::new(arm, &self.policy, &self.task)?.with_kinematics(self.config.kinematics);
                self.run_with(rollout, observers, |r, theta| r.terminal_tip(theta))
            }
            Mode::Dynamic(d) => self.run_dynamic(d, observers),
        }
    }

    /// The session in dynamic mode `d`, in a rapier world built for it.
    fn run_dynamic(
        &self,
        d: &DynamicsConfig,
        observers: &mut [&mut dyn Observer<Cost>],
    ) -> Result<SessionRecord, Error> {
        let arm = DynamicArm::new(self.morphology, d)?;
        let rollout = DynamicRollout::new(arm, &self.policy, &self.task)?;
        self.run_with(rollout, observers, |r, theta| r.terminal_tip(theta))
    }

    fn run_with<P: Problem<Evaluation = Cost>>(
        &self,
        rollout: P,
        observers: &mut [&mut dyn Observer<Cost>],
        terminal_tip: impl Fn(&mut P, &[f64]) -> Result<[f64; 2], ParameterError>,
    ) -> Result<SessionRecord, Error> {
        let (joints, basis) = (self.morphology.dofs(), self.policy.n_basis());
        let o = &self.config.optimizer;
        match self.config.algorithm {
            Algorithm::PiBB => {
                let optimizer = PiBB::new(*o, joints, basis)?;
                self.run_optimizer(optimizer, rollout, observers, terminal_tip)
            }
            Algorithm::CmaEs => {
                let optimizer =
                    CmaEs::with_options(o.samples, o.lambda_init, joints, basis, self.config.cmaes)?;
                self.run_optimizer(optimizer, rollout, observers, terminal_tip)
            }
        }
    }

    fn run_optimizer<O: AskTell, P: Problem<Evaluation = Cost>>(
        &self,
        mut optimizer: O,
        mut rollout: P,
        observers: &mut [&mut dyn Observer<Cost>],
        terminal_tip: impl Fn(&mut P, &[f64]) -> Result<[f64; 2], ParameterError>,
    ) -> Result<SessionRecord, Error> {
        let mut rng = rng_from_seed(self.seed);
        let mut recorder = Recorder::default();
        let mut all: Vec<&mut dyn Observer<Cost>> = Vec::with_capacity(observers.len() + 1);
        all.push(&mut recorder);
        for o in observers.iter_mut() {
            all.push(&mut **o);
        }
        run(
            &mut optimizer,
            &mut rollout,
            self.config.updates,
            &mut rng,
            &mut all,
        )?;
        let mut record = recorder.record;
        record.final_tip = terminal_tip(&mut rollout, &record.final_mean)?;
        record.final_error = distance(record.final_tip, self.task.target);
        record.dynamic = matches!(self.config.mode, Mode::Dynamic(_));
        Ok(record)
    }
}
