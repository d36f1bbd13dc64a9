//! The flags that change a preset's sessions, in groups (a command takes
//! the groups it accepts, and its `--help` lists only those), and their
//! translation into the library's [`SessionOptions`]. Every numeric flag is
//! an `Option`: one left out never overwrites the preset's value, and the
//! defaults shown in `--help` are the library's constants.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use pdff::learn::{DEFAULT_DT, DEFAULT_DURATION, DEFAULT_HORIZON, DEFAULT_N_BASIS, DEFAULT_WIDTH};
use pdff::optim::{DEFAULT_ELITES, DEFAULT_FLOOR, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES};
use pdff::sim::{
    CT_FEEDBACK, DEFAULT_KD, DEFAULT_KP, DEFAULT_SOLVER_ITERATIONS, DEFAULT_SUBSTEPS, Gravity, Kinematics,
    Obstacle,
};
use pdff::study::{
    ControllerKind, DEFAULT_UPDATES, Difference, DynamicsOptions, Optimizer, Preset, SessionOptions,
    WeightingKind,
};

/// `--preset` and the single-difference switches.
#[derive(Args, Debug, Clone, Default)]
pub struct PresetArgs {
    /// Settings of the paper's text, or of the authors' 2013 Matlab code (the guide's
    /// presets chapter). Default: the command's (see its description).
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
}

/// `--optimizer`.
#[derive(Args, Debug, Clone, Default)]
pub struct OptimizerArgs {
    /// The optimizer (applied after the preset, --samples and the bounds; --weighting still
    /// overrides its weighting): pibb (the paper's), cmaes (CMA-ES, one covariance over all
    /// joints' weights with evolution paths; uses only K and lambda_init), cem (the
    /// cross-entropy method: the K/2 best weighted equally, --elites to change, the covariance
    /// around the new mean), fixed (the covariances never adapt: a control), pibb-new-mean
    /// (PI^BB with its covariance around the new mean). Default: pibb.
    #[arg(long, value_enum)]
    pub optimizer: Option<OptimizerArg>,
}

/// The numbers of the policy, the cost and the optimizer.
#[derive(Args, Debug, Clone, Default)]
pub struct NumericArgs {
    /// Forward kinematics of the rollouts: rapier (the multibody) or analytic (the closed
    /// form of the same chain, equal to 1e-12, 5x faster). Default: rapier for learn,
    /// analytic for the studies.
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
}

/// Dynamic mode: the arm simulated by rapier2d (the guide, chapter "Dynamic mode").
#[derive(Args, Debug, Clone, Default)]
pub struct DynamicsArgs {
    /// kinematic (the paper: accelerations integrated exactly) or dynamic (a rapier2d
    /// multibody with the URDF's inertias, driven by --controller).
    #[arg(long, value_enum, default_value_t = ModeArg::Kinematic)]
    pub mode: ModeArg,
    /// Dynamic mode: computed-torque (inverse dynamics, exact tracking without limits or
    /// contacts) or pd (rapier joint motors with --kp, --kd) [default: computed-torque].
    #[arg(long, value_enum)]
    pub controller: Option<ControllerArg>,
    #[arg(long, allow_negative_numbers = true, help = format!("PD stiffness (N m/rad) [default: {DEFAULT_KP}]"))]
    pub kp: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!("PD damping (N m s/rad) [default: {DEFAULT_KD}]"))]
    pub kd: Option<f64>,
    #[arg(
        long,
        allow_negative_numbers = true,
        help = format!("Computed torque's error-feedback bandwidth (omega x physics step, 0..1; 0: feed-forward only) [default: {CT_FEEDBACK}]")
    )]
    pub ct_feedback: Option<f64>,
    /// Dynamic mode's gravity: world (the URDF's (0, 0, -9.81) m/s², z up, projected into the
    /// arm's plane: none for an arm on a table, all of it in a vertical plane), off, or plane
    /// (-9.81 m/s² along the plane's -y whatever the plane; also `--gravity` alone)
    /// [default: world].
    #[arg(long, value_enum, num_args = 0..=1, default_missing_value = "plane")]
    pub gravity: Option<GravityArg>,
    /// Computed torque compensates gravity (default: gravity is a disturbance).
    #[arg(long)]
    pub gravity_compensation: bool,
    #[arg(long, help = format!("Physics steps per policy step [default: {DEFAULT_SUBSTEPS}]"))]
    pub substeps: Option<usize>,
    #[arg(long, help = format!("rapier solver iterations per physics step [default: {DEFAULT_SOLVER_ITERATIONS}]"))]
    pub solver_iterations: Option<usize>,
    /// Obstacles from a TOML file ([[obstacle]] tables: shape = "ball" | "box", center, radius | half_extents, angle).
    #[arg(long)]
    pub obstacles: Option<PathBuf>,
    /// An obstacle: ball:x,y,r or box:x,y,hx,hy[,angle] (repeatable).
    #[arg(long, value_parser = parse_obstacle, allow_negative_numbers = true)]
    pub obstacle: Vec<Obstacle>,
    /// Cost per second of contact between a link and an obstacle [default: 0].
    #[arg(long, allow_negative_numbers = true)]
    pub collision_weight: Option<f64>,
}

fn parse_obstacle(text: &str) -> Result<Obstacle, String> {
    Obstacle::parse(text).map_err(|e| e.to_string())
}

/// The library's session options from the groups a command takes.
pub fn session_options(
    preset: Option<&PresetArgs>,
    optimizer: Option<&OptimizerArgs>,
    numeric: &NumericArgs,
    dynamics: Option<&DynamicsArgs>,
) -> SessionOptions {
    let mut o = SessionOptions::default();
    if let Some(p) = preset {
        o.preset = p.preset.map(Preset::from);
        o.switches = [
            (Difference::Basis, p.basis_form),
            (Difference::Comfort, p.comfort),
            (Difference::AccelerationFactor, p.accel_factor),
            (Difference::Covariance, p.covariance),
            (Difference::Bounds, p.bounds),
            (Difference::FirstSample, p.first_sample),
            (Difference::Terminal, p.terminal),
        ]
        .into_iter()
        .filter_map(|(d, p)| p.map(|p| (d, Preset::from(p))))
        .collect();
    }
    o.optimizer = optimizer.and_then(|o| o.optimizer).map(Optimizer::from);
    let n = numeric;
    o.kinematics = n.fk.map(|f| match f {
        FkArg::Rapier => Kinematics::Rapier,
        FkArg::Analytic => Kinematics::Analytic,
    });
    o.updates = n.updates;
    o.samples = n.samples;
    o.weighting = n.weighting.map(|w| match w {
        WeightingArg::Pibb => WeightingKind::PiBB,
        WeightingArg::Cem => WeightingKind::CrossEntropy,
        WeightingArg::Cma => WeightingKind::CmaRanks,
    });
    o.h = n.h;
    o.elites = n.elites;
    o.lambda_init = n.lambda_init;
    o.lambda_min = n.lambda_min;
    o.lambda_max = n.lambda_max;
    o.relative_floor = n.relative_floor;
    o.n_basis = n.n_basis;
    o.width = n.width;
    o.duration = n.duration;
    o.horizon = n.horizon;
    o.dt = n.dt;
    if let Some(d) = dynamics {
        o.dynamics = dynamics_options(d);
    }
    o
}

fn dynamics_options(d: &DynamicsArgs) -> DynamicsOptions {
    let mut o = DynamicsOptions::default();
    o.dynamic = d.mode == ModeArg::Dynamic;
    o.controller = d.controller.map(|c| match c {
        ControllerArg::ComputedTorque => ControllerKind::ComputedTorque,
        ControllerArg::Pd => ControllerKind::Pd,
    });
    o.kp = d.kp;
    o.kd = d.kd;
    o.ct_feedback = d.ct_feedback;
    o.gravity = d.gravity.map(Gravity::from);
    o.gravity_compensation = d.gravity_compensation.then_some(true);
    o.substeps = d.substeps;
    o.solver_iterations = d.solver_iterations;
    o.obstacle_file = d.obstacles.clone();
    o.obstacles = d.obstacle.clone();
    o.collision_weight = d.collision_weight;
    o
}

/// `--mode`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum ModeArg {
    #[default]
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

impl From<OptimizerArg> for Optimizer {
    fn from(o: OptimizerArg) -> Self {
        match o {
            OptimizerArg::Pibb => Optimizer::PiBB,
            OptimizerArg::Cmaes => Optimizer::CmaEs,
            OptimizerArg::Cem => Optimizer::CrossEntropy,
            OptimizerArg::Fixed => Optimizer::FixedSigma,
            OptimizerArg::PibbNewMean => Optimizer::PiBBNewMean,
        }
    }
}
