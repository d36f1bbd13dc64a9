//! What a user may change about a preset's sessions, as one value that the
//! command line and Python both fill: [`SessionOptions`] (and, for dynamic
//! mode, [`DynamicsOptions`]). Every option is `None` unless given, so that
//! an option left out never overwrites the preset's value; [`SessionOptions::config`]
//! is the one place where they are merged into a [`SessionConfig`].
//!
//! ```
//! use pdff::study::{Preset, SessionOptions};
//! use pdff::sim::Kinematics;
//!
//! let mut options = SessionOptions::default();
//! options.preset = Some(Preset::Matlab2013);
//! options.lambda_init = Some(0.1);
//! let config = options.config(Preset::Paper, Kinematics::Analytic)?;
//! assert_eq!(config.optimizer.lambda_init, 0.1);
//! assert!(config.optimizer.mean_as_first_sample); // the 2013 preset's
//! # Ok::<(), pdff::error::Error>(())
//! ```

use std::path::PathBuf;
use std::str::FromStr;

use crate::error::{Error, ParameterError, RequestError};
use crate::optim::{CovarianceForm, DEFAULT_ELITES, DEFAULT_H, Weighting};
use crate::sim::{
    CT_FEEDBACK, Controller, DEFAULT_KD, DEFAULT_KP, DynamicsConfig, Gravity, Kinematics, Obstacle,
};
use crate::study::optimizer::Optimizer;
use crate::study::preset::{Difference, Preset};
use crate::study::session::{Mode, SessionConfig};

/// How costs become weights, by name (`--weighting`, `weighting=`): the
/// numbers each takes (`h`, `elites`) are options of their own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum WeightingKind {
    /// PI^BB's `exp(-h (J - min) / (max - min))`.
    PiBB,
    /// The cross-entropy method's elites, weighted equally.
    CrossEntropy,
    /// CMA-ES's rank weights.
    CmaRanks,
}

impl FromStr for WeightingKind {
    type Err = ParameterError;

    /// Parses `pibb`, `cem`, or `cma` (also `cma-es`, `cmaes`).
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "pibb" => Ok(Self::PiBB),
            "cem" => Ok(Self::CrossEntropy),
            "cma" | "cma-es" | "cmaes" => Ok(Self::CmaRanks),
            other => Err(ParameterError::new("weighting", other, "use pibb, cem or cma")),
        }
    }
}

/// Changes to a preset's session configuration, each `None` (or empty)
/// unless given. [`SessionOptions::config`] applies them in this order: the
/// preset, the single-difference switches, the forward kinematics, then
/// every number given, the optimizer, and the weighting.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct SessionOptions {
    /// The preset (default: the study's own, [`SessionOptions::config`]'s argument).
    pub preset: Option<Preset>,
    /// Single differences set as a preset has them, on top of the preset.
    pub switches: Vec<(Difference, Preset)>,
    /// Forward kinematics of the rollouts.
    pub kinematics: Option<Kinematics>,
    /// Updates per session.
    pub updates: Option<usize>,
    /// Samples (rollouts) per update, K.
    pub samples: Option<usize>,
    /// The optimizer (applied after the numbers above; `weighting` still
    /// overrides its weighting).
    pub optimizer: Option<Optimizer>,
    /// How costs become weights.
    pub weighting: Option<WeightingKind>,
    /// Eliteness `h` of the PI^BB weighting.
    pub h: Option<f64>,
    /// Elites of the cross-entropy weighting.
    pub elites: Option<usize>,
    /// Initial covariance `lambda_init I` of every joint.
    pub lambda_init: Option<f64>,
    /// Eigenvalue floor of every joint's covariance.
    pub lambda_min: Option<f64>,
    /// Eigenvalue ceiling.
    pub lambda_max: Option<f64>,
    /// Eigenvalue floor relative to the largest eigenvalue.
    pub relative_floor: Option<f64>,
    /// Full or diagonal covariances (a form; the `covariance` switch sets
    /// it as a preset has it).
    pub covariance: Option<CovarianceForm>,
    /// Basis functions per joint, B.
    pub n_basis: Option<usize>,
    /// Width of the basis functions (s).
    pub width: Option<f64>,
    /// Movement duration T (s).
    pub duration: Option<f64>,
    /// How long the movement is executed (s).
    pub horizon: Option<f64>,
    /// Integration time step (s).
    pub dt: Option<f64>,
    /// Kinematic (the default) or dynamic mode, and dynamic mode's options.
    pub dynamics: DynamicsOptions,
}

impl SessionOptions {
    /// The session configuration: the preset given (else `default_preset`),
    /// the switches, the kinematics given (else `default_kinematics`), every
    /// number given, the optimizer, the weighting, and the mode; the others
    /// keep the preset's values. Checks the result
    /// ([`SessionConfig::validate`]); refuses options of dynamic mode in a
    /// kinematic session ([`RequestError::DynamicOnly`]).
    pub fn config(
        &self,
        default_preset: Preset,
        default_kinematics: Kinematics,
    ) -> Result<SessionConfig, Error> {
        let mode = self.dynamics.mode()?;
        let c = self.config_unchecked(self.preset_or(default_preset), default_kinematics, mode);
        c.validate()?;
        Ok(c)
    }

    /// The preset these options ask for, else `default`.
    pub fn preset_or(&self, default: Preset) -> Preset {
        self.preset.unwrap_or(default)
    }

    /// Whether the options ask for dynamic mode.
    pub fn is_dynamic(&self) -> bool {
        self.dynamics.dynamic
    }

    /// [`SessionOptions::config`] of `preset` (whatever `self.preset`
    /// says) in `mode`, unchecked: what a study builds its run of each
    /// preset from.
    pub(crate) fn config_unchecked(
        &self,
        preset: Preset,
        default_kinematics: Kinematics,
        mode: Mode,
    ) -> SessionConfig {
        let mut c = preset.config();
        c.mode = mode;
        c.kinematics = self.kinematics.unwrap_or(default_kinematics);
        for &(d, p) in &self.switches {
            d.apply(&mut c, p);
        }
        let set = |slot: &mut f64, value: Option<f64>| {
            if let Some(v) = value {
                *slot = v;
            }
        };
        if let Some(u) = self.updates {
            c.updates = u;
        }
        if let Some(k) = self.samples {
            c.optimizer.samples = k;
        }
        set(&mut c.optimizer.lambda_init, self.lambda_init);
        set(&mut c.optimizer.bounds.floor, self.lambda_min);
        if self.lambda_max.is_some() {
            c.optimizer.bounds.ceiling = self.lambda_max;
        }
        if self.relative_floor.is_some() {
            c.optimizer.bounds.relative_floor = self.relative_floor;
        }
        if let Some(form) = self.covariance {
            c.optimizer.covariance = form;
        }
        if let Some(o) = self.optimizer {
            c = o.session(&c);
            if let (Weighting::CrossEntropy { elites }, Some(e)) = (&mut c.optimizer.weighting, self.elites) {
                *elites = e;
            }
        }
        let h = match c.optimizer.weighting {
            Weighting::PiBB { h } => h,
            _ => DEFAULT_H,
        };
        match self.weighting {
            Some(WeightingKind::PiBB) => {
                c.optimizer.weighting = Weighting::PiBB {
                    h: self.h.unwrap_or(h),
                }
            }
            Some(WeightingKind::CrossEntropy) => {
                c.optimizer.weighting = Weighting::CrossEntropy {
                    elites: self.elites.unwrap_or(DEFAULT_ELITES),
                }
            }
            Some(WeightingKind::CmaRanks) => c.optimizer.weighting = Weighting::CmaRanks,
            None => {
                if let (Weighting::PiBB { h }, Some(given)) = (&mut c.optimizer.weighting, self.h) {
                    *h = given;
                }
            }
        }
        if let Some(b) = self.n_basis {
            c.policy.basis.n_basis = b;
        }
        set(&mut c.policy.basis.width, self.width);
        set(&mut c.policy.timing.duration, self.duration);
        set(&mut c.policy.timing.horizon, self.horizon);
        set(&mut c.policy.timing.dt, self.dt);
        c
    }
}

/// The joint controller of dynamic mode, by name (`--controller`,
/// `controller=`); its gains are options of their own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum ControllerKind {
    /// Computed torque (inverse dynamics with error feedback): the default.
    #[default]
    ComputedTorque,
    /// PD joint motors.
    Pd,
}

impl FromStr for ControllerKind {
    type Err = ParameterError;

    /// Parses `computed-torque` (also `computed_torque`) or `pd`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "computed-torque" | "computed_torque" => Ok(Self::ComputedTorque),
            "pd" => Ok(Self::Pd),
            other => Err(ParameterError::new(
                "controller",
                other,
                "use computed-torque or pd",
            )),
        }
    }
}

/// Dynamic mode and its options, each `None` (or empty) unless given.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct DynamicsOptions {
    /// Dynamic mode (the arm simulated by rapier2d) instead of the paper's
    /// kinematic arm.
    pub dynamic: bool,
    /// The joint controller.
    pub controller: Option<ControllerKind>,
    /// PD stiffness (N m/rad).
    pub kp: Option<f64>,
    /// PD damping (N m s/rad).
    pub kd: Option<f64>,
    /// Computed torque's error-feedback bandwidth.
    pub ct_feedback: Option<f64>,
    /// Gravity.
    pub gravity: Option<Gravity>,
    /// Computed torque compensates gravity.
    pub gravity_compensation: Option<bool>,
    /// Physics steps per policy step.
    pub substeps: Option<usize>,
    /// rapier solver iterations per physics step.
    pub solver_iterations: Option<usize>,
    /// A TOML file of obstacles, read by [`DynamicsOptions::mode`].
    pub obstacle_file: Option<PathBuf>,
    /// Obstacles (after the file's).
    pub obstacles: Vec<Obstacle>,
    /// Cost per second of contact between a link and an obstacle.
    pub collision_weight: Option<f64>,
}

impl DynamicsOptions {
    /// The options of dynamic mode that were given, by their library names.
    pub fn given(&self) -> Vec<&'static str> {
        [
            ("controller", self.controller.is_some()),
            ("kp", self.kp.is_some()),
            ("kd", self.kd.is_some()),
            ("ct_feedback", self.ct_feedback.is_some()),
            ("gravity", self.gravity.is_some()),
            ("gravity_compensation", self.gravity_compensation.is_some()),
            ("substeps", self.substeps.is_some()),
            ("solver_iterations", self.solver_iterations.is_some()),
            ("obstacle_file", self.obstacle_file.is_some()),
            ("obstacles", !self.obstacles.is_empty()),
            ("collision_weight", self.collision_weight.is_some()),
        ]
        .into_iter()
        .filter_map(|(name, given)| given.then_some(name))
        .collect()
    }

    /// The session mode these options describe (the obstacle file is read
    /// here). Options of dynamic mode without `dynamic` are refused
    /// ([`RequestError::DynamicOnly`]), not silently ignored.
    pub fn mode(&self) -> Result<Mode, Error> {
        if !self.dynamic {
            let given = self.given();
            if !given.is_empty() {
                return Err(RequestError::DynamicOnly { parameters: given }.into());
            }
            return Ok(Mode::Kinematic);
        }
        let mut obstacles = match &self.obstacle_file {
            Some(path) => Obstacle::from_file(path)?,
            None => Vec::new(),
        };
        obstacles.extend(self.obstacles.iter().copied());
        let defaults = DynamicsConfig::default();
        let config = DynamicsConfig {
            controller: match self.controller.unwrap_or_default() {
                ControllerKind::ComputedTorque => Controller::ComputedTorque {
                    gravity_compensation: self.gravity_compensation.unwrap_or(false),
                    feedback: self.ct_feedback.unwrap_or(CT_FEEDBACK),
                },
                ControllerKind::Pd => Controller::Pd {
                    kp: self.kp.unwrap_or(DEFAULT_KP),
                    kd: self.kd.unwrap_or(DEFAULT_KD),
                },
            },
            gravity: self.gravity.unwrap_or(defaults.gravity),
            substeps: self.substeps.unwrap_or(defaults.substeps),
            solver_iterations: self.solver_iterations.unwrap_or(defaults.solver_iterations),
            obstacles,
            collision_weight: self.collision_weight.unwrap_or(defaults.collision_weight),
        };
        config.validate()?;
        Ok(Mode::Dynamic(config))
    }
}

impl FromStr for Preset {
    type Err = ParameterError;

    /// Parses [`Preset::name`]: `paper` or `matlab2013`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == text.trim())
            .ok_or_else(|| ParameterError::new("preset", text, "use paper or matlab2013"))
    }
}

impl FromStr for Difference {
    type Err = ParameterError;

    /// Parses [`Difference::name`] (`basis`, `comfort`, `accel-factor`,
    /// `covariance`, `bounds`, `first-sample`, `terminal`; `_` for `-` too).
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let text = text.trim().replace('_', "-");
        Difference::ALL
            .into_iter()
            .find(|d| d.name() == text)
            .ok_or_else(|| {
                ParameterError::new(
                    "switch",
                    text,
                    "use basis, comfort, accel-factor, covariance, bounds, first-sample or terminal",
                )
            })
    }
}

impl FromStr for Gravity {
    type Err = ParameterError;

    /// Parses [`Gravity::name`]: `world`, `off` or `plane`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        [Gravity::World, Gravity::Off, Gravity::Plane]
            .into_iter()
            .find(|g| g.name() == text.trim())
            .ok_or_else(|| ParameterError::new("gravity", text, "use world, off or plane"))
    }
}

impl FromStr for Kinematics {
    type Err = ParameterError;

    /// Parses `rapier` or `analytic`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "rapier" => Ok(Kinematics::Rapier),
            "analytic" => Ok(Kinematics::Analytic),
            other => Err(ParameterError::new("kinematics", other, "use rapier or analytic")),
        }
    }
}

impl FromStr for CovarianceForm {
    type Err = ParameterError;

    /// Parses `full` or `diagonal`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "full" => Ok(CovarianceForm::Full),
            "diagonal" => Ok(CovarianceForm::Diagonal),
            other => Err(ParameterError::new("covariance", other, "use full or diagonal")),
        }
    }
}

impl FromStr for Mode {
    type Err = ParameterError;

    /// Parses [`Mode::name`]: `kinematic`, or `dynamic` (with the default
    /// dynamics; [`DynamicsOptions`] changes them).
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "kinematic" => Ok(Mode::Kinematic),
            "dynamic" => Ok(Mode::Dynamic(DynamicsConfig::default())),
            other => Err(ParameterError::new("mode", other, "use kinematic or dynamic")),
        }
    }
}
