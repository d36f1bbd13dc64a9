//! The options shared by several commands, and turning them into library
//! configurations. Numeric options are `Option`s: an option left unset never
//! overwrites the preset's value, and the defaults shown in `--help` are the
//! library's constants.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};

use pdff::analysis::optimizers::Contender;
use pdff::error::ParameterError;
use pdff::learn::{
    DEFAULT_DT, DEFAULT_DURATION, DEFAULT_HORIZON, DEFAULT_N_BASIS, DEFAULT_WIDTH, paper_targets,
};
use pdff::model::{Loader, MAX_MESH_BYTES, MAX_URDF_BYTES, Morphology, PaperArm, Selection};
use pdff::optim::{
    DEFAULT_ELITES, DEFAULT_FLOOR, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES, Weighting,
};
use pdff::sim::{
    CT_FEEDBACK, Controller, DEFAULT_KD, DEFAULT_KP, DEFAULT_SOLVER_ITERATIONS, DEFAULT_SUBSTEPS,
    DynamicsConfig, Gravity, Kinematics, Obstacle,
};
use pdff::study::{DEFAULT_UPDATES, Difference, Mode, Preset, SessionConfig, StudyObserver};

/// The optimizer, policy and cost options shared by every learning command.
///
/// They are applied in this order: the preset, then the single-difference
/// switches, then any numeric option given.
#[derive(Args, Debug, Clone)]
pub struct LearningOptions {
    /// Settings of the paper's text, or of the authors' 2013 Matlab code (SPEC §7).
    /// Default: paper for learn, both (one after the other) for reproduce.
    #[arg(long, value_enum)]
    pub preset: Option<PresetArg>,
    /// Basis functions: paper (normalised, w 0.05, centres over [0, 0.5]) or matlab2013
    /// (not normalised, exp(-0.5 (t-c)²/w²), w 0.04, centres 0.16..0.34). Default: the preset's.
    #[arg(long, value_enum)]
    pub basis_form: Option<PresetArg>,
    /// Comfort cost: paper (max |final angle|) or matlab2013 (max over time of |last joint|).
    #[arg(long, value_enum)]
    pub comfort: Option<PresetArg>,
    /// Acceleration cost factor: paper (1e-5) or matlab2013 (0.5e-5).
    #[arg(long, value_enum)]
    pub accel_factor: Option<PresetArg>,
    /// Covariance: paper (full) or matlab2013 (diagonal).
    #[arg(long, value_enum)]
    pub covariance: Option<PresetArg>,
    /// Eigenvalue bounds: paper (>= 0.05) or matlab2013 (in [max(0.05, 0.05 x largest), 10]).
    #[arg(long, value_enum)]
    pub bounds: Option<PresetArg>,
    /// Samples: paper (K drawn) or matlab2013 (the first of the K is the mean).
    #[arg(long, value_enum)]
    pub first_sample: Option<PresetArg>,
    /// Terminal time t_N: paper (end of the movement, 0.5 s) or matlab2013 (last step, 0.6 s).
    #[arg(long, value_enum)]
    pub terminal: Option<PresetArg>,
    /// Forward kinematics of the rollouts: rapier (the multibody) or analytic (the closed
    /// form of the same chain, equal to 1e-12, 5x faster). Default: rapier for learn,
    /// analytic for reproduce.
    #[arg(long, value_enum)]
    pub fk: Option<FkArg>,
    #[arg(long, help = format!("Number of updates [default: {DEFAULT_UPDATES}]"))]
    pub updates: Option<usize>,
    #[arg(long, short = 'k', help = format!("Samples (rollouts) per update, K [default: {DEFAULT_SAMPLES}]"))]
    pub samples: Option<usize>,
    /// How costs become weights: pibb (exp(-h (J - min)/(max - min))), cem (elites), cma
    /// (rank weights). Default: the preset's, pibb.
    #[arg(long, value_enum)]
    pub weighting: Option<WeightingArg>,
    /// The optimizer (applied after the preset, --samples and the bounds; --weighting still
    /// overrides its weighting): pibb (the paper's), cmaes (CMA-ES, one covariance over all
    /// joints' weights with evolution paths; uses only K and lambda_init), cem (the
    /// cross-entropy method: the K/2 best weighted equally, --elites to change, the covariance
    /// around the new mean), fixed (the covariances never adapt: a control), pibb-new-mean
    /// (PI^BB with its covariance around the new mean). Default: pibb.
    #[arg(long, value_enum)]
    pub optimizer: Option<OptimizerArg>,
    #[arg(long, allow_negative_numbers = true, help = format!("Eliteness h of the PI^BB weighting [default: {DEFAULT_H}]"))]
    pub h: Option<f64>,
    #[arg(long, help = format!("Number of elites of the cem weighting [default: {DEFAULT_ELITES}]"))]
    pub elites: Option<usize>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("Initial covariance lambda_init * I of every joint [default: {DEFAULT_LAMBDA_INIT}]")
    )]
    pub lambda_init: Option<f64>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("Eigenvalue floor lambda_min of every joint's covariance [default: {DEFAULT_FLOOR}]")
    )]
    pub lambda_min: Option<f64>,
    /// Eigenvalue ceiling (default: the preset's: none for paper, 10 for matlab2013).
    #[arg(long, allow_negative_numbers = true)]
    pub lambda_max: Option<f64>,
    /// Eigenvalue floor relative to the largest eigenvalue (default: the preset's: none for
    /// paper, 0.05 for matlab2013).
    #[arg(long, allow_negative_numbers = true)]
    pub relative_floor: Option<f64>,
    #[arg(long, help = format!("Basis functions per joint, B [default: {DEFAULT_N_BASIS}]"))]
    pub n_basis: Option<usize>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("Width w of the basis functions in seconds [default: the basis form's, {DEFAULT_WIDTH} or 0.04]")
    )]
    pub width: Option<f64>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("Movement duration T (s): the paper's basis centres span [0, T] [default: {DEFAULT_DURATION}]")
    )]
    pub duration: Option<f64>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("How long the movement is executed (s) [default: {DEFAULT_HORIZON}]")
    )]
    pub horizon: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!("Integration time step (s) [default: {DEFAULT_DT}]"))]
    pub dt: Option<f64>,
    #[command(flatten)]
    pub dynamics: DynamicsOptions,
}

/// Dynamic mode: the arm simulated by rapier2d (the guide, chapter "Dynamic mode").
#[derive(Args, Debug, Clone)]
pub struct DynamicsOptions {
    /// kinematic (the paper: accelerations integrated exactly) or dynamic (a rapier2d
    /// multibody with the URDF's inertias, driven by --controller).
    #[arg(long, value_enum, default_value_t = ModeArg::Kinematic)]
    pub mode: ModeArg,
    /// Dynamic mode: computed-torque (inverse dynamics, exact tracking without limits or
    /// contacts) or pd (rapier joint motors with --kp, --kd).
    #[arg(long, value_enum, default_value_t = ControllerArg::ComputedTorque)]
    pub controller: ControllerArg,
    /// PD stiffness (N m/rad).
    #[arg(long, allow_negative_numbers = true, default_value_t = DEFAULT_KP)]
    pub kp: f64,
    /// PD damping (N m s/rad).
    #[arg(long, allow_negative_numbers = true, default_value_t = DEFAULT_KD)]
    pub kd: f64,
    /// Computed torque's error-feedback bandwidth (omega x physics step, 0..1; 0: feed-forward only).
    #[arg(long, allow_negative_numbers = true, default_value_t = CT_FEEDBACK)]
    pub ct_feedback: f64,
    /// Dynamic mode's gravity: world (the URDF's (0, 0, -9.81) m/s², z up, projected into the
    /// arm's plane: none for an arm on a table, all of it in a vertical plane), off, or plane
    /// (-9.81 m/s² along the plane's -y whatever the plane; also `--gravity` alone).
    #[arg(long, value_enum, num_args = 0..=1, default_value_t = GravityArg::World, default_missing_value = "plane")]
    pub gravity: GravityArg,
    /// Computed torque compensates gravity (default: gravity is a disturbance).
    #[arg(long)]
    pub gravity_compensation: bool,
    /// Physics steps per policy step.
    #[arg(long, default_value_t = DEFAULT_SUBSTEPS)]
    pub substeps: usize,
    /// rapier solver iterations per physics step.
    #[arg(long, default_value_t = DEFAULT_SOLVER_ITERATIONS)]
    pub solver_iterations: usize,
    /// Obstacles from a TOML file ([[obstacle]] tables: shape = "ball" | "box", center, radius | half_extents, angle).
    #[arg(long)]
    pub obstacles: Option<PathBuf>,
    /// An obstacle: ball:x,y,r or box:x,y,hx,hy[,angle] (repeatable).
    #[arg(long, value_parser = parse_obstacle, allow_negative_numbers = true)]
    pub obstacle: Vec<Obstacle>,
    /// Cost per second of contact between a link and an obstacle.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    pub collision_weight: f64,
}

/// `--mode`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModeArg {
    Kinematic,
    Dynamic,
}

/// `--gravity`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum GravityArg {
    World,
    Off,
    Plane,
}

impl GravityArg {
    /// `world`, `off` or `plane`.
    pub fn name(self) -> &'static str {
        Gravity::from(self).name()
    }
}

impl From<GravityArg> for Gravity {
    fn from(g: GravityArg) -> Self {
        match g {
            GravityArg::World => Gravity::World,
            GravityArg::Off => Gravity::Off,
            GravityArg::Plane => Gravity::Plane,
        }
    }
}

/// `--controller`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ControllerArg {
    ComputedTorque,
    Pd,
}

fn parse_obstacle(text: &str) -> Result<Obstacle, String> {
    Obstacle::parse(text).map_err(|e| e.to_string())
}

impl DynamicsOptions {
    /// The dynamic-only options given away from their defaults (a NaN
    /// counts as given), by their flags.
    fn dynamic_only_given(&self) -> Vec<&'static str> {
        let moved = |v: f64, default: f64| v.to_bits() != default.to_bits();
        [
            ("--controller", self.controller != ControllerArg::ComputedTorque),
            ("--kp", moved(self.kp, DEFAULT_KP)),
            ("--kd", moved(self.kd, DEFAULT_KD)),
            ("--ct-feedback", moved(self.ct_feedback, CT_FEEDBACK)),
            ("--gravity", self.gravity != GravityArg::World),
            ("--gravity-compensation", self.gravity_compensation),
            ("--substeps", self.substeps != DEFAULT_SUBSTEPS),
            (
                "--solver-iterations",
                self.solver_iterations != DEFAULT_SOLVER_ITERATIONS,
            ),
            ("--obstacles", self.obstacles.is_some()),
            ("--obstacle", !self.obstacle.is_empty()),
            ("--collision-weight", moved(self.collision_weight, 0.0)),
        ]
        .into_iter()
        .filter_map(|(flag, given)| given.then_some(flag))
        .collect()
    }

    /// The session mode these options describe (obstacle files are read
    /// here). Dynamic-only options without `--mode dynamic` are a usage
    /// error, not silently ignored.
    pub fn mode(&self) -> Result<Mode> {
        if self.mode == ModeArg::Kinematic {
            let given = self.dynamic_only_given();
            if !given.is_empty() {
                bail!(crate::UsageError(format!(
                    "{} {} dynamic mode only (the kinematic arm has no physics): add --mode dynamic, or leave {} out",
                    given.join(", "),
                    if given.len() == 1 {
                        "applies to"
                    } else {
                        "apply to"
                    },
                    if given.len() == 1 { "it" } else { "them" },
                )));
            }
            return Ok(Mode::Kinematic);
        }
        let mut obstacles = match &self.obstacles {
            Some(path) => Obstacle::from_file(path).map_err(|e| match e {
                pdff::error::ObstacleError::Parameter(p) => anyhow::Error::new(p),
                other => anyhow::Error::new(other),
            })?,
            None => Vec::new(),
        };
        obstacles.extend(self.obstacle.iter().copied());
        let mut config = DynamicsConfig::default();
        config.controller = match self.controller {
            ControllerArg::ComputedTorque => Controller::ComputedTorque {
                gravity_compensation: self.gravity_compensation,
                feedback: self.ct_feedback,
            },
            ControllerArg::Pd => Controller::Pd {
                kp: self.kp,
                kd: self.kd,
            },
        };
        config.gravity = self.gravity.into();
        config.substeps = self.substeps;
        config.solver_iterations = self.solver_iterations;
        config.obstacles = obstacles;
        config.collision_weight = self.collision_weight;
        config.validate()?;
        Ok(Mode::Dynamic(config))
    }
}

/// Live streaming to the rerun viewer, shared by the learning commands.
#[derive(Args, Debug, Clone)]
pub struct RerunArgs {
    /// Stream to the rerun viewer (learning, or the simulated motion): off, spawn
    /// (start a viewer; without a viewer of the same version on PATH, save an .rrd file
    /// instead), connect[=URL] (a running viewer), or save=PATH.rrd.
    #[arg(long, default_value = "off", value_name = "SINK")]
    pub rerun: pdff::observer::RerunSink,
    /// Seconds a viewer (spawn, connect) gets at the end to connect and take the whole
    /// recording; after that it is saved to an .rrd file instead, with a warning.
    #[arg(long, default_value_t = 5.0, value_name = "SECONDS")]
    pub rerun_timeout: f64,
}

impl RerunArgs {
    /// `--rerun-timeout` as a duration (a finite number of seconds > 0, at most a day).
    pub fn timeout(&self) -> Result<std::time::Duration, ParameterError> {
        let t = self.rerun_timeout;
        if t.is_finite() && t > 0.0 && t <= 86_400.0 {
            Ok(std::time::Duration::from_secs_f64(t))
        } else {
            Err(ParameterError::new(
                "--rerun-timeout",
                t,
                "must be a number of seconds > 0 and at most 86400",
            ))
        }
    }
}

/// `--fk`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum FkArg {
    Rapier,
    Analytic,
}

/// `--preset` and the single-difference switches.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    Paper,
    Matlab2013,
}

impl From<PresetArg> for Preset {
    fn from(p: PresetArg) -> Self {
        match p {
            PresetArg::Paper => Preset::Paper,
            PresetArg::Matlab2013 => Preset::Matlab2013,
        }
    }
}

/// `--weighting`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum WeightingArg {
    Pibb,
    Cem,
    Cma,
}

/// `--optimizer`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum OptimizerArg {
    Pibb,
    Cmaes,
    Cem,
    Fixed,
    PibbNewMean,
}

impl From<OptimizerArg> for Contender {
    fn from(o: OptimizerArg) -> Self {
        match o {
            OptimizerArg::Pibb => Contender::PiBB,
            OptimizerArg::Cmaes => Contender::CmaEs,
            OptimizerArg::Cem => Contender::CrossEntropy,
            OptimizerArg::Fixed => Contender::FixedSigma,
            OptimizerArg::PibbNewMean => Contender::PiBBNewMean,
        }
    }
}

/// `pdff urdf --paper`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum PaperArmArg {
    Human,
    Equidistant,
    /// Also `inverted_human`, the arm's name in files and reports.
    #[value(alias = "inverted_human")]
    InvertedHuman,
}

impl From<PaperArmArg> for PaperArm {
    fn from(a: PaperArmArg) -> Self {
        match a {
            PaperArmArg::Human => PaperArm::Human,
            PaperArmArg::Equidistant => PaperArm::Equidistant,
            PaperArmArg::InvertedHuman => PaperArm::InvertedHuman,
        }
    }
}

impl LearningOptions {
    /// The single-difference switches the user set, as (difference, preset).
    pub fn switches(&self) -> Vec<(Difference, Preset)> {
        [
            (Difference::Basis, self.basis_form),
            (Difference::Comfort, self.comfort),
            (Difference::AccelerationFactor, self.accel_factor),
            (Difference::Covariance, self.covariance),
            (Difference::Bounds, self.bounds),
            (Difference::FirstSample, self.first_sample),
            (Difference::Terminal, self.terminal),
        ]
        .into_iter()
        .filter_map(|(d, p)| p.map(|p| (d, Preset::from(p))))
        .collect()
    }

    /// The session configuration: `preset`, then the switches, then every
    /// option given (the others keep the preset's values).
    pub fn config(&self, preset: Preset, default_fk: Kinematics, mode: &Mode) -> SessionConfig {
        let mut c = preset.config();
        c.mode = mode.clone();
        c.kinematics = match self.fk {
            Some(FkArg::Rapier) => Kinematics::Rapier,
            Some(FkArg::Analytic) => Kinematics::Analytic,
            None => default_fk,
        };
        for (d, p) in self.switches() {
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
        if let Some(o) = self.optimizer {
            c = Contender::from(o).session(&c);
            if let (Weighting::CrossEntropy { elites }, Some(e)) = (&mut c.optimizer.weighting, self.elites) {
                *elites = e;
            }
        }
        let h = match c.optimizer.weighting {
            Weighting::PiBB { h } => h,
            _ => DEFAULT_H,
        };
        match self.weighting {
            Some(WeightingArg::Pibb) => {
                c.optimizer.weighting = Weighting::PiBB {
                    h: self.h.unwrap_or(h),
                }
            }
            Some(WeightingArg::Cem) => {
                c.optimizer.weighting = Weighting::CrossEntropy {
                    elites: self.elites.unwrap_or(DEFAULT_ELITES),
                }
            }
            Some(WeightingArg::Cma) => c.optimizer.weighting = Weighting::CmaEs,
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

/// Parses `x,y` into a point of two finite numbers.
pub fn parse_point(text: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [x, y] = parts.as_slice() else {
        return Err(format!("expected two numbers x,y (e.g. 0,0.85), got '{text}'"));
    };
    let parse = |v: &str| -> Result<f64, String> {
        let n: f64 = v.parse().map_err(|_| format!("'{v}' is not a number"))?;
        if n.is_finite() {
            Ok(n)
        } else {
            Err(format!("'{v}' is not a finite number"))
        }
    };
    Ok([parse(x)?, parse(y)?])
}

/// Parses `--shard I/N` (shard I of N, 1-based).
pub fn parse_shard(text: &str) -> Result<pdff::study::Shard, String> {
    text.parse().map_err(|e: ParameterError| e.to_string())
}

/// Parses `a,b` into two positive integers.
pub fn parse_pair(text: &str) -> Result<[usize; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let parse = |v: &str| match v.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("'{v}' is not a whole number >= 1")),
    };
    match parts.as_slice() {
        [a, b] => Ok([parse(a)?, parse(b)?]),
        _ => Err(format!(
            "expected two numbers TARGET,SESSION (e.g. 1,1), got '{text}'"
        )),
    }
}

/// Which planar chain to carve out of each URDF file, and how large a file
/// may be (every command that reads URDF files).
#[derive(Args, Debug, Clone)]
pub struct UrdfOptions {
    /// The joints of the arm, comma separated (default: every revolute and continuous
    /// joint). Every other revolute or continuous joint between the base and the tip is
    /// locked (see --lock); prismatic joints and branches beyond the tip are ignored.
    #[arg(long, value_delimiter = ',')]
    pub joints: Option<Vec<String>>,
    /// Angles of locked joints in radians, NAME=ANGLE, comma separated (default: 0; an
    /// angle must lie within the joint's limits).
    #[arg(long, value_delimiter = ',', value_parser = parse_lock, allow_negative_numbers = true)]
    pub lock: Vec<(String, f64)>,
    /// The end-effector link (default: the rule of the guide's chapter "Bringing your own robot").
    #[arg(long)]
    pub tip: Option<String>,
    /// The largest URDF file read, in bytes (16 MiB); larger ones are refused unread.
    #[arg(long, default_value_t = MAX_URDF_BYTES)]
    pub max_urdf_bytes: u64,
    /// The folder of ROS package NAME, for meshes named package://NAME/...; repeatable.
    /// Without it, the package is looked for without ROS: the nearest folder above the
    /// URDF whose package.xml names it, a folder named NAME above or beside one, then
    /// ROS_PACKAGE_PATH.
    #[arg(long, value_name = "NAME=DIR", value_parser = parse_package)]
    pub package_path: Vec<(String, PathBuf)>,
    /// The largest mesh file read, in bytes (64 MiB); a larger one is not drawn, and is
    /// refused as the source of the tip.
    #[arg(long, default_value_t = MAX_MESH_BYTES)]
    pub max_mesh_bytes: u64,
}

impl Default for UrdfOptions {
    /// Every revolute and continuous joint, the tip by the rule, the 16 MiB limit.
    fn default() -> Self {
        Self {
            joints: None,
            lock: Vec::new(),
            tip: None,
            max_urdf_bytes: MAX_URDF_BYTES,
            package_path: Vec::new(),
            max_mesh_bytes: MAX_MESH_BYTES,
        }
    }
}

impl UrdfOptions {
    /// The library's selection.
    pub fn selection(&self) -> Selection {
        let mut selection = match &self.joints {
            Some(joints) => Selection::joints(joints.iter().cloned()),
            None => Selection::all(),
        };
        for (joint, angle) in &self.lock {
            selection = selection.lock(joint.clone(), *angle);
        }
        match &self.tip {
            Some(tip) => selection.tip(tip.clone()),
            None => selection,
        }
    }

    /// The library's loader with these options.
    pub fn loader(&self) -> Loader {
        let mut loader = Morphology::loader()
            .selection(self.selection())
            .max_bytes(self.max_urdf_bytes)
            .max_mesh_bytes(self.max_mesh_bytes);
        for (name, dir) in &self.package_path {
            loader = loader.package_path(name.clone(), dir.clone());
        }
        loader
    }
}

/// Parses `NAME=DIR` (a ROS package's folder).
pub fn parse_package(text: &str) -> std::result::Result<(String, PathBuf), String> {
    match text.split_once('=') {
        Some((name, dir)) if !name.trim().is_empty() && !dir.is_empty() => {
            Ok((name.trim().to_string(), PathBuf::from(dir)))
        }
        _ => Err(format!(
            "expected NAME=DIR (a package name and its folder), got '{text}'"
        )),
    }
}

/// Parses `NAME=ANGLE` (radians).
pub fn parse_lock(text: &str) -> std::result::Result<(String, f64), String> {
    let Some((name, angle)) = text.split_once('=') else {
        return Err(format!("expected NAME=ANGLE (radians), got '{text}'"));
    };
    let angle: f64 = angle
        .trim()
        .parse()
        .map_err(|_| format!("'{angle}' is not a number of radians"))?;
    if !angle.is_finite() {
        return Err(format!("'{angle}' is not a finite angle"));
    }
    Ok((name.trim().to_string(), angle))
}

/// Loads one arm, saying which file is not usable.
pub fn load(path: &Path, urdf: &UrdfOptions) -> Result<Morphology> {
    urdf.loader()
        .file(path)
        .with_context(|| format!("'{}' is not a usable arm", path.display()))
}

/// Loads one of the paper's arms from the URDF compiled into pdff, with the
/// same options as a file.
pub fn load_paper(arm: PaperArm, urdf: &UrdfOptions) -> Result<Morphology> {
    urdf.loader().text(arm.urdf()).with_context(|| {
        format!(
            "the built-in arm '{}' is not usable with these options",
            arm.name()
        )
    })
}

/// Loads `--urdf`'s arm, or without one the paper's human arm built into
/// pdff; with where it came from, for the commands' first line.
pub fn load_or_human(urdf: Option<&Path>, options: &UrdfOptions) -> Result<(Morphology, String)> {
    match urdf {
        Some(path) => Ok((load(path, options)?, path.display().to_string())),
        None => Ok((
            load_paper(PaperArm::Human, options)?,
            "the built-in paper arm".to_string(),
        )),
    }
}

fn arm_name(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "arm".into(), |s| s.to_string_lossy().into_owned())
}

/// Loads every arm, naming each by its file stem; refuses two equal names.
/// The same selection applies to every file. No files: the paper's three
/// arms, compiled into pdff (named human, equidistant, inverted_human).
pub fn load_arms(paths: &[PathBuf], urdf: &UrdfOptions) -> Result<Vec<(String, Morphology)>> {
    if paths.is_empty() {
        return PaperArm::ALL
            .into_iter()
            .map(|arm| Ok((arm.name().to_string(), load_paper(arm, urdf)?)))
            .collect();
    }
    let mut arms: Vec<(String, Morphology)> = Vec::new();
    for path in paths {
        let name = arm_name(path);
        if arms.iter().any(|(n, _)| *n == name) {
            bail!("two arms are named '{name}' (from their file names); rename one file");
        }
        arms.push((name, load(path, urdf)?));
    }
    Ok(arms)
}

/// The most worker threads a study may ask for.
pub const MAX_THREADS: usize = 1024;

/// An observer that only prints the study's notices, as warnings.
pub struct Notices;

impl StudyObserver for Notices {
    fn notice(&self, message: &str) {
        eprintln!("warning: {message}");
    }
}

/// Checks `--threads`.
pub fn check_threads(threads: usize) -> Result<()> {
    if threads > MAX_THREADS {
        return Err(ParameterError::new(
            "threads",
            threads,
            "at most 1024 worker threads (0: one per core)",
        )
        .into());
    }
    Ok(())
}

/// Prints what one shard of a resumable command stored: `work` of `total`
/// `pieces` (arms, variants) into `folder`, since `started`, and that the
/// same command with `--resume` instead of `--shard` then writes `result`.
pub fn print_shard_stored(
    shard: pdff::study::Shard,
    work: Option<pdff::study::ShardWork>,
    (total, pieces): (usize, &str),
    folder: &Path,
    started: std::time::Instant,
    result: &str,
) {
    let work = work.unwrap_or_default();
    println!(
        "shard {shard}: {} of {total} {pieces} ({} read from the folder) stored in '{}' in {:.1} s; when \
         every shard is done, run the same command with --resume instead of --shard to write {result}",
        work.owned,
        work.resumed,
        folder.display(),
        started.elapsed().as_secs_f64()
    );
}

/// `n` of the paper's targets, spread evenly over its list.
pub fn pick_targets(n: usize) -> Result<Vec<[f64; 2]>> {
    let all = paper_targets();
    if n == 0 || n > all.len() {
        return Err(ParameterError::new("targets", n, "must be between 1 and 20").into());
    }
    Ok((0..n).map(|i| all[i * all.len() / n]).collect())
}
