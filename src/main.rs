//! The `pdff` command line: learn, reproduce, inspect.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};

use pdff::arm::Kinematics;
use pdff::experiment::{SessionResult, StudyConfig, StudyObserver, run_arm_stored};
use pdff::morphology::{Morphology, planar_arm_urdf};
use pdff::observer::Live;
use pdff::optimizer::{Observer, UpdateState, Weighting};
use pdff::prelude::*;
use pdff::preset::{Difference, Preset};
use pdff::report::{Analyses, PresetRun};
use pdff::store::{ArmRecord, PresetRecord, SessionFiles, StudyRecord};

/// Proximodistal freezing and freeing of degrees of freedom (Stulp & Oudeyer):
/// planar URDF arms learning to reach with PI^BB.
#[derive(Parser, Debug)]
#[command(name = "pdff", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Learn to reach one target with one arm: one PI^BB session.
    ///
    /// Prints progress and the final reach error and cost, and writes a
    /// per-update CSV (update, lambda per joint, total lambda, cost parts)
    /// when --out is given.
    Learn(LearnArgs),
    /// Reproduce the paper's optimisation study (E1): for every arm, the 20
    /// targets x 10 sessions of 100 updates, aggregated as in the paper.
    ///
    /// Writes under --out: per-update curves (curves_ARM.csv), every
    /// session's lambda curves (sessions_ARM.csv), the results figure per arm
    /// (figure_ARM.svg), summary.json and REPORT.md with the published
    /// numbers beside the measured ones. By default both presets run.
    Reproduce(ReproduceArgs),
    /// The whole paper in one folder: the E1 study of reproduce (both presets),
    /// the sensitivity (E2) and interaction (E3) analyses, the DTW variance
    /// figure, the task figure and the PI^BB illustration, with REPORT.md
    /// embedding every figure and the published numbers beside ours.
    Paper(ReproduceArgs),
    /// Sensitivity analysis (E2): per arm and joint, the mean over the 20
    /// targets of the reach cost of the straight arm minus that with the
    /// joint at π/10. Writes sensitivity.csv, sensitivity.svg, analyses.md.
    Sensitivity(AnalysisArgs),
    /// Joint-interaction analysis (E3): per arm, the ratio of unchanged cost
    /// rankings for every (proximal, distal) pair. Writes interactions.csv,
    /// interactions.svg, analyses.md.
    Interactions(AnalysisArgs),
    /// Check URDF files and print each morphology (joints, link lengths, masses).
    Inspect {
        /// URDF files to check.
        #[arg(required = true)]
        urdf: Vec<PathBuf>,
    },
    /// Write the URDF of a straight planar arm with the given link lengths
    /// (the files in urdf/ were written by this command).
    Urdf {
        /// The robot's name (default: the paper arm's name).
        #[arg(long, required_unless_present = "paper")]
        name: Option<String>,
        /// Link lengths, proximal first, comma separated (e.g. 0.5,0.3,0.2).
        #[arg(
            long,
            value_delimiter = ',',
            required_unless_present = "paper",
            conflicts_with = "paper"
        )]
        lengths: Vec<f64>,
        /// One of the paper's arms instead of --lengths.
        #[arg(long, value_enum)]
        paper: Option<PaperArmArg>,
        /// Output file (default: standard output). An existing file is replaced only when complete.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// The optimizer, policy and cost options shared by every learning command.
///
/// They are applied in this order: the preset, then the single-difference
/// switches, then any explicit numeric option.
#[derive(Args, Debug, Clone)]
struct LearningOptions {
    /// Settings of the paper's text, or of the authors' 2013 Matlab code (SPEC §7).
    /// Default: paper for learn, both (one after the other) for reproduce.
    #[arg(long, value_enum)]
    preset: Option<PresetArg>,
    /// Basis functions: paper (normalised, w 0.05, centres over [0, 0.5]) or matlab2013
    /// (not normalised, exp(-0.5 (t-c)²/w²), w 0.04, centres 0.16..0.34). Default: the preset's.
    #[arg(long, value_enum)]
    basis_form: Option<PresetArg>,
    /// Comfort cost: paper (max |final angle|) or matlab2013 (max over time of |last joint|).
    #[arg(long, value_enum)]
    comfort: Option<PresetArg>,
    /// Acceleration cost factor: paper (1e-5) or matlab2013 (0.5e-5).
    #[arg(long, value_enum)]
    accel_factor: Option<PresetArg>,
    /// Covariance: paper (full) or matlab2013 (diagonal).
    #[arg(long, value_enum)]
    covariance: Option<PresetArg>,
    /// Eigenvalue bounds: paper (>= 0.05) or matlab2013 (in [max(0.05, 0.05 x largest), 10]).
    #[arg(long, value_enum)]
    bounds: Option<PresetArg>,
    /// Samples: paper (K drawn) or matlab2013 (the first of the K is the mean).
    #[arg(long, value_enum)]
    first_sample: Option<PresetArg>,
    /// Terminal time t_N: paper (end of the movement, 0.5 s) or matlab2013 (last step, 0.6 s).
    #[arg(long, value_enum)]
    terminal: Option<PresetArg>,
    /// Forward kinematics of the rollouts: rapier (the multibody) or analytic (the closed
    /// form of the same chain, equal to 1e-12, 5x faster). Default: rapier for learn,
    /// analytic for reproduce.
    #[arg(long, value_enum)]
    fk: Option<FkArg>,
    /// Number of updates.
    #[arg(long, default_value_t = 100)]
    updates: usize,
    /// Samples (rollouts) per update, K.
    #[arg(long, short = 'k', default_value_t = 20)]
    samples: usize,
    /// How costs become weights: pibb (exp(-h (J - min)/(max - min))), cem (elites), cma (rank weights).
    #[arg(long, value_enum, default_value_t = WeightingArg::Pibb)]
    weighting: WeightingArg,
    /// Eliteness h of the PI^BB weighting.
    #[arg(long, allow_negative_numbers = true, default_value_t = 10.0)]
    h: f64,
    /// Number of elites of the cem weighting.
    #[arg(long, default_value_t = 10)]
    elites: usize,
    /// Initial covariance lambda_init * I of every joint.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.05)]
    lambda_init: f64,
    /// Eigenvalue floor lambda_min of every joint's covariance.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.05)]
    lambda_min: f64,
    /// Eigenvalue ceiling (default: none; matlab2013 bounds: 10).
    #[arg(long, allow_negative_numbers = true)]
    lambda_max: Option<f64>,
    /// Eigenvalue floor relative to the largest eigenvalue (default: none; matlab2013 bounds: 0.05).
    #[arg(long, allow_negative_numbers = true)]
    relative_floor: Option<f64>,
    /// Basis functions per joint, B.
    #[arg(long, default_value_t = 5)]
    n_basis: usize,
    /// Width w of the basis functions in seconds (default: the basis form's, 0.05 or 0.04).
    #[arg(long, allow_negative_numbers = true)]
    width: Option<f64>,
    /// Movement duration T (s): the paper's basis centres span [0, T].
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.5)]
    duration: f64,
    /// How long the movement is executed (s).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.6)]
    horizon: f64,
    /// Integration time step (s).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.02)]
    dt: f64,
    #[command(flatten)]
    dynamics: DynamicsOptions,
}

/// Dynamic mode: the arm simulated by rapier2d (README, "Dynamic mode").
#[derive(Args, Debug, Clone)]
struct DynamicsOptions {
    /// kinematic (the paper: accelerations integrated exactly) or dynamic (a rapier2d
    /// multibody with the URDF's inertias, driven by --controller).
    #[arg(long, value_enum, default_value_t = ModeArg::Kinematic)]
    mode: ModeArg,
    /// Dynamic mode: computed-torque (inverse dynamics, exact tracking without limits or
    /// contacts) or pd (rapier joint motors with --kp, --kd).
    #[arg(long, value_enum, default_value_t = ControllerArg::ComputedTorque)]
    controller: ControllerArg,
    /// PD stiffness (N m/rad).
    #[arg(long, allow_negative_numbers = true, default_value_t = pdff::controller::DEFAULT_KP)]
    kp: f64,
    /// PD damping (N m s/rad).
    #[arg(long, allow_negative_numbers = true, default_value_t = pdff::controller::DEFAULT_KD)]
    kd: f64,
    /// Computed torque's error-feedback bandwidth (omega x physics step, 0..1; 0: feed-forward only).
    #[arg(long, allow_negative_numbers = true, default_value_t = pdff::controller::CT_FEEDBACK)]
    ct_feedback: f64,
    /// Gravity -9.81 m/s² along the plane's -y (a vertical plane); default: off (the arm on a table).
    #[arg(long)]
    gravity: bool,
    /// Computed torque compensates gravity (default: gravity is a disturbance).
    #[arg(long)]
    gravity_compensation: bool,
    /// Physics steps per policy step.
    #[arg(long, default_value_t = pdff::dynamics::DEFAULT_SUBSTEPS)]
    substeps: usize,
    /// rapier solver iterations per physics step.
    #[arg(long, default_value_t = pdff::dynamics::DEFAULT_SOLVER_ITERATIONS)]
    solver_iterations: usize,
    /// Obstacles from a TOML file ([[obstacle]] tables: shape = "ball" | "box", center, radius | half_extents, angle).
    #[arg(long)]
    obstacles: Option<PathBuf>,
    /// An obstacle: ball:x,y,r or box:x,y,hx,hy[,angle] (repeatable).
    #[arg(long, value_parser = parse_obstacle, allow_negative_numbers = true)]
    obstacle: Vec<Obstacle>,
    /// Cost per second of contact between a link and an obstacle.
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    collision_weight: f64,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum ModeArg {
    Kinematic,
    Dynamic,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum ControllerArg {
    ComputedTorque,
    Pd,
}

fn parse_obstacle(text: &str) -> Result<Obstacle, String> {
    Obstacle::parse(text).map_err(|e| e.to_string())
}

impl DynamicsOptions {
    /// The session mode these options describe (obstacle files are read here).
    fn mode(&self) -> Result<Mode> {
        if self.mode == ModeArg::Kinematic {
            return Ok(Mode::Kinematic);
        }
        let mut obstacles = match &self.obstacles {
            Some(path) => Obstacle::from_file(path).map_err(|e| match e {
                pdff::obstacle::ObstacleError::Parameter(p) => anyhow::Error::new(p),
                other => anyhow::Error::new(other),
            })?,
            None => Vec::new(),
        };
        obstacles.extend(self.obstacle.iter().copied());
        let config = DynamicsConfig {
            controller: match self.controller {
                ControllerArg::ComputedTorque => Controller::ComputedTorque {
                    gravity_compensation: self.gravity_compensation,
                    feedback: self.ct_feedback,
                },
                ControllerArg::Pd => Controller::Pd {
                    kp: self.kp,
                    kd: self.kd,
                },
            },
            gravity: if self.gravity {
                [0.0, -pdff::dynamics::STANDARD_GRAVITY]
            } else {
                [0.0, 0.0]
            },
            substeps: self.substeps,
            solver_iterations: self.solver_iterations,
            obstacles,
            collision_weight: self.collision_weight,
        };
        config.validate()?;
        Ok(Mode::Dynamic(config))
    }
}

/// Live streaming to the rerun viewer, shared by the learning commands.
#[derive(Args, Debug, Clone)]
struct RerunArgs {
    /// Stream learning to the rerun viewer: off, spawn (start a viewer; without a
    /// viewer of the same version on PATH, save an .rrd file instead), connect[=URL]
    /// (a running viewer), or save=PATH.rrd.
    #[arg(long, default_value = "off", value_name = "SINK")]
    rerun: pdff::observer::RerunSink,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum FkArg {
    Rapier,
    Analytic,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum PresetArg {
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

/// The paper's three arms, the default of every study.
const PAPER_URDFS: [&str; 3] = [
    "urdf/human.urdf",
    "urdf/equidistant.urdf",
    "urdf/inverted_human.urdf",
];

#[derive(Args, Debug)]
struct AnalysisArgs {
    /// The arms' URDF files (each file's stem names the arm).
    #[arg(long, num_args = 1.., default_values = PAPER_URDFS)]
    urdf: Vec<PathBuf>,
    /// Draws per target of the interaction analysis.
    #[arg(long, default_value_t = 100)]
    draws: usize,
    /// Master seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output folder.
    #[arg(long, default_value = "results")]
    out: PathBuf,
}

#[derive(Args, Debug)]
struct ReproduceArgs {
    /// Draws per target of the interaction analysis (pdff paper only).
    #[arg(long, default_value_t = 100)]
    draws: usize,
    /// Sakoe-Chiba band (in updates) of the DTW alignment of the variance figure
    /// (pdff paper only; default: no band).
    #[arg(long)]
    dtw_band: Option<usize>,
    /// The arms' URDF files (each file's stem names the arm).
    #[arg(long, num_args = 1.., default_values = PAPER_URDFS)]
    urdf: Vec<PathBuf>,
    /// Sessions per target.
    #[arg(long, default_value_t = 10)]
    sessions: usize,
    /// How many of the paper's 20 targets to use (spread evenly over the list).
    #[arg(long, default_value_t = 20)]
    targets: usize,
    /// Master seed: every session's seed derives from it, the arm, the target and the session.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output folder.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Worker threads (0: one per core). The results do not depend on it.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// No progress bar, only the summary.
    #[arg(long, short)]
    quiet: bool,
    /// With --rerun: the session streamed for every arm and preset, as
    /// TARGET,SESSION (1-based, TARGET among those used) beside the aggregated curves.
    #[arg(long, value_parser = parse_pair, default_value = "1,1")]
    rerun_session: [usize; 2],
    /// Continue an interrupted study in --out: read the sessions already stored under
    /// PRESET/sessions/ and compute only the missing ones. The results are the same, bit
    /// for bit, as those of an uninterrupted run.
    #[arg(long)]
    resume: bool,
    /// Write into (or resume) a folder whose study.json records another configuration;
    /// its stored sessions of another configuration are recomputed, never reused.
    #[arg(long)]
    force: bool,
    /// Leave run times out of summary.json and REPORT.md, so that two runs' outputs can be
    /// compared byte for byte.
    #[arg(long)]
    no_timings: bool,
    /// Stop (exit 1) once this many sessions have been computed, as an interruption would;
    /// for testing --resume.
    #[arg(long, hide = true)]
    stop_after: Option<usize>,
    #[command(flatten)]
    learning: LearningOptions,
    #[command(flatten)]
    rerun: RerunArgs,
}

impl LearningOptions {
    /// The single-difference switches the user set, as (difference, preset).
    fn switches(&self) -> Vec<(Difference, Preset)> {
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

    /// The switches as `name=preset` strings, for reports.
    fn switch_labels(&self) -> Vec<String> {
        self.switches()
            .iter()
            .map(|(d, p)| format!("{}={}", d.name(), p.name()))
            .collect()
    }

    fn config(&self, preset: Preset, default_fk: Kinematics, mode: &Mode) -> SessionConfig {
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
        c.updates = self.updates;
        c.optimizer.samples = self.samples;
        c.optimizer.lambda_init = self.lambda_init;
        c.optimizer.bounds.floor = self.lambda_min;
        if self.lambda_max.is_some() {
            c.optimizer.bounds.ceiling = self.lambda_max;
        }
        if self.relative_floor.is_some() {
            c.optimizer.bounds.relative_floor = self.relative_floor;
        }
        c.optimizer.weighting = match self.weighting {
            WeightingArg::Pibb => Weighting::PiBB { h: self.h },
            WeightingArg::Cem => Weighting::CrossEntropy { elites: self.elites },
            WeightingArg::Cma => Weighting::CmaEs,
        };
        c.policy.basis.n_basis = self.n_basis;
        if let Some(w) = self.width {
            c.policy.basis.width = w;
        }
        c.policy.timing.duration = self.duration;
        c.policy.timing.horizon = self.horizon;
        c.policy.timing.dt = self.dt;
        c
    }
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum PaperArmArg {
    Human,
    Equidistant,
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

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
enum WeightingArg {
    Pibb,
    Cem,
    Cma,
}

#[derive(Args, Debug)]
struct LearnArgs {
    /// The arm's URDF file.
    #[arg(long, default_value = "urdf/human.urdf")]
    urdf: PathBuf,
    /// The target x,y in the arm's plane (metres; the paper's arms have reach 1).
    #[arg(long, value_parser = parse_point, default_value = "0,0.85", allow_negative_numbers = true)]
    target: [f64; 2],
    /// Random seed: the same seed gives the same numbers.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Per-update CSV file to write.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print only the final result.
    #[arg(long, short)]
    quiet: bool,
    #[command(flatten)]
    learning: LearningOptions,
    #[command(flatten)]
    rerun: RerunArgs,
}

/// Parses `x,y` into a point of two finite numbers.
fn parse_point(text: &str) -> Result<[f64; 2], String> {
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

/// Parses `a,b` into two positive integers.
fn parse_pair(text: &str) -> Result<[usize; 2], String> {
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

/// Prints one line every `every` updates.
struct Progress {
    every: usize,
    total: usize,
}

impl Observer<Cost> for Progress {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) {
        if s.update == 1 || s.update.is_multiple_of(self.every) || s.update == self.total {
            let total: f64 = s.lambdas.iter().sum();
            let c = s.mean_evaluation;
            eprintln!(
                "update {:>4}/{}  sum lambda {:7.4}  cost of mean {:9.5} (reach {:.5}, comfort {:.5}, accel {:.5})",
                s.update,
                self.total,
                total,
                c.total(),
                c.reach,
                c.comfort,
                c.acceleration
            );
        }
    }
}

fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    Ok(pdff::report::write_atomic(path, contents)?)
}

fn session_csv(record: &SessionRecord) -> String {
    let dofs = record.final_lambdas.len();
    let mut s = String::from("update");
    for m in 1..=dofs {
        s.push_str(&format!(",lambda_{m}"));
    }
    s.push_str(
        ",lambda_total,cost_total,cost_reach,cost_comfort,cost_acceleration,samples_min,samples_mean\n",
    );
    for (u, (lambdas, cost)) in record.lambdas.iter().zip(&record.mean_costs).enumerate() {
        s.push_str(&(u + 1).to_string());
        for l in lambdas {
            s.push_str(&format!(",{l}"));
        }
        let samples = &record.sample_costs[u];
        let min = samples.iter().copied().fold(f64::INFINITY, f64::min);
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        s.push_str(&format!(
            ",{},{},{},{},{},{},{}\n",
            lambdas.iter().sum::<f64>(),
            cost.total(),
            cost.reach,
            cost.comfort,
            cost.acceleration,
            min,
            mean
        ));
    }
    s
}

/// Opens the live stream asked for, telling the user where it goes.
fn open_live(sink: &pdff::observer::RerunSink, name: &str, fallback: &Path) -> Result<Option<Live>> {
    let live = Live::open(sink, name, fallback)?;
    if let Some(live) = &live {
        match (live.notice(), live.file()) {
            (Some(notice), _) => eprintln!("rerun: {notice}"),
            (None, Some(file)) => eprintln!("rerun: recording to {}", file.display()),
            (None, None) => eprintln!("rerun: streaming ({sink})"),
        }
    }
    Ok(live)
}

/// Flushes the live stream before exit.
fn finish_live(live: Option<Live>) -> Result<()> {
    if let Some(live) = live {
        let file = live.file().map(Path::to_path_buf);
        live.finish()?;
        if let Some(file) = file {
            eprintln!(
                "rerun: wrote {} (open it with: rerun {})",
                file.display(),
                file.display()
            );
        }
    }
    Ok(())
}

/// Streams a finished study: per preset and arm, the aggregated curves and
/// one session (`[target, session]`, 1-based) learning live.
fn stream_study(live: &Live, runs: &[PresetRun], arms: &[(String, Arm)], pick: [usize; 2]) -> Result<()> {
    let mut tabs = Vec::new();
    let [t, s] = pick;
    for run in runs {
        for ((name, arm), study) in arms.iter().zip(&run.studies) {
            let prefix = format!("{}/{name}", run.label);
            let study_prefix = format!("{prefix}/study");
            let session_prefix = format!("{prefix}/session");
            live.log_summary(&study_prefix, &study.summary)?;
            let job = pdff::experiment::Job {
                target_index: t - 1,
                session: s - 1,
            };
            let session = pdff::experiment::job_session(arm, name, &run.config, job)?;
            let mut observer =
                live.session_observer(arm, session.policy(), session.task().target, &session_prefix);
            session.run(&mut [&mut *observer])?;
            tabs.push((study_prefix, session_prefix));
        }
    }
    live.show_study(&tabs)?;
    Ok(())
}

fn load(path: &Path) -> Result<Morphology> {
    Morphology::from_file(path).with_context(|| format!("'{}' is not a usable arm", path.display()))
}

fn learn(args: &LearnArgs) -> Result<()> {
    let morphology = load(&args.urdf)?;
    let arm = Arm::new(&morphology);
    let target = args.target;
    let mode = args.learning.dynamics.mode()?;
    let config = args.learning.config(
        args.learning.preset.map_or(Preset::Paper, Preset::from),
        Kinematics::Rapier,
        &mode,
    );
    let session = Session::new(&arm, target, config.clone(), args.seed)?;
    let distance = target[0].hypot(target[1]);
    if distance > morphology.total_length() * (1.0 + 1e-9) {
        eprintln!(
            "warning: target ({}, {}) is {distance:.3} from the base, beyond the arm's reach {:.3}; learning runs anyway",
            target[0],
            target[1],
            morphology.total_length()
        );
    }
    if !args.quiet {
        eprintln!(
            "learning: arm '{}' ({} joints, reach {:.3}) from {}, target ({}, {}), {} updates x {} rollouts, seed {}, {}",
            morphology.name,
            morphology.dofs(),
            morphology.total_length(),
            args.urdf.display(),
            target[0],
            target[1],
            config.updates,
            config.optimizer.samples,
            args.seed,
            match &config.mode {
                Mode::Kinematic => "kinematic".to_string(),
                Mode::Dynamic(d) => format!(
                    "dynamic ({}, gravity {:?}, {} substep(s), {} obstacle(s))",
                    d.controller.label(),
                    d.gravity,
                    d.substeps,
                    d.obstacles.len()
                ),
            }
        );
    }
    let mut progress = Progress {
        every: (config.updates / 10).max(1),
        total: config.updates,
    };
    let live = open_live(
        &args.rerun.rerun,
        &format!(
            "learn {} ({}, {}) seed {}",
            morphology.name, target[0], target[1], args.seed
        ),
        &PathBuf::from(format!("learn_{}.rrd", morphology.name)),
    )?;
    let mut viewer = match &live {
        Some(live) => {
            live.show_sessions(&[String::new()])?;
            Some(live.session_observer(&arm, session.policy(), target, ""))
        }
        None => None,
    };
    let mut observers: Vec<&mut dyn Observer<Cost>> = Vec::new();
    if !args.quiet {
        observers.push(&mut progress);
    }
    if let Some(v) = viewer.as_mut() {
        observers.push(&mut **v);
    }
    let record = session.run(&mut observers)?;
    drop(observers);
    drop(viewer);
    finish_live(live)?;
    let total = record.total_exploration();
    let (peak_at, peak) = pdff::analysis::argmax(&total);
    println!(
        "final: end effector ({:.4}, {:.4}), reach error {:.4}, cost {:.5} (reach {:.5}, comfort {:.5}, accel {:.5})",
        record.final_tip[0],
        record.final_tip[1],
        record.final_error,
        record.final_cost.total(),
        record.final_cost.reach,
        record.final_cost.comfort,
        record.final_cost.acceleration
    );
    println!(
        "exploration: sum lambda {:.4} at update 1, peak {:.4} at update {}, {:.4} at update {}",
        total[0],
        peak,
        peak_at + 1,
        total[total.len() - 1],
        total.len()
    );
    if record.non_finite > 0 {
        println!(
            "warning: {} rollouts had a NaN or infinite cost and got weight 0",
            record.non_finite
        );
    }
    if let Some(out) = &args.out {
        write_atomic(out, session_csv(&record).as_bytes())?;
        println!("wrote {}", out.display());
    }
    Ok(())
}

/// A progress bar over all sessions of a study, fed from worker threads;
/// sessions read from the study folder count as done. It also counts the
/// sessions computed, resumed and discarded, and stops the study after
/// `stop_after` computed sessions.
struct Bar {
    bar: indicatif::ProgressBar,
    computed: AtomicUsize,
    resumed: AtomicUsize,
    discarded: AtomicUsize,
    first_discarded: Mutex<Option<String>>,
    stop_after: Option<usize>,
}

impl StudyObserver for Bar {
    fn session_done(&self, _arm: &str, _result: &SessionResult) {
        self.bar.inc(1);
    }

    fn session_resumed(&self, _arm: &str, _result: &SessionResult) {
        self.resumed.fetch_add(1, Ordering::Relaxed);
        self.bar.inc(1);
    }

    fn session_discarded(&self, _arm: &str, why: &pdff::error::StoreError) {
        self.discarded.fetch_add(1, Ordering::Relaxed);
        let mut first = self.first_discarded.lock().unwrap_or_else(|p| p.into_inner());
        first.get_or_insert_with(|| why.to_string());
    }

    fn proceed(&self) -> bool {
        let n = self.computed.fetch_add(1, Ordering::Relaxed);
        self.stop_after.is_none_or(|limit| n < limit)
    }
}

/// A usage error found by the binary itself (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
struct UsageError(String);

/// Checks `out` against the study about to run and records it there:
/// refuses a folder whose `study.json` records another configuration
/// unless `force`. Writing the record first also fails early, before any
/// computation, when `out` cannot be written.
fn prepare_folder(out: &Path, record: &StudyRecord, resume: bool, force: bool) -> Result<()> {
    let earlier = match StudyRecord::load(out) {
        Ok(r) => r,
        Err(e @ pdff::error::StoreError::Unusable { .. }) if !force => {
            return Err(UsageError(format!(
                "{e}; choose another --out, or pass --force to replace the study in it"
            ))
            .into());
        }
        Err(pdff::error::StoreError::Unusable { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    match &earlier {
        Some(old) => {
            let differences = record.differences(old);
            if !differences.is_empty() && !force {
                return Err(UsageError(format!(
                    "'{}' holds a study made with another configuration ({}); {} the same options, \
                     choose another --out, or pass --force to replace it",
                    out.display(),
                    differences.join("; "),
                    if resume { "resume it with" } else { "rerun it with" }
                ))
                .into());
            }
        }
        None if resume => eprintln!(
            "warning: '{}' has no {} to resume from; running the whole study",
            out.display(),
            StudyRecord::FILE
        ),
        None => {}
    }
    record
        .save(out)
        .with_context(|| format!("cannot record the study in '{}'", out.display()))
}

/// The most worker threads a study may ask for.
const MAX_THREADS: usize = 1024;

fn check_threads(threads: usize) -> Result<()> {
    if threads > MAX_THREADS {
        return Err(pdff::error::ParameterError::new(
            "threads",
            threads,
            "at most 1024 worker threads (0: one per core)",
        )
        .into());
    }
    Ok(())
}

/// `n` of the paper's targets, spread evenly over its list.
fn pick_targets(n: usize) -> Result<Vec<[f64; 2]>> {
    let all = paper_targets();
    if n == 0 || n > all.len() {
        return Err(pdff::error::ParameterError::new("targets", n, "must be between 1 and 20").into());
    }
    Ok((0..n).map(|i| all[i * all.len() / n]).collect())
}

fn arm_name(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "arm".into(), |s| s.to_string_lossy().into_owned())
}

/// Loads every arm, naming each by its file stem; refuses two equal names.
fn load_arms(paths: &[PathBuf]) -> Result<Vec<(String, Arm)>> {
    let mut arms: Vec<(String, Arm)> = Vec::new();
    for path in paths {
        let name = arm_name(path);
        if arms.iter().any(|(n, _)| *n == name) {
            bail!("two arms are named '{name}' (from their file names); rename one file");
        }
        arms.push((name, Arm::new(&load(path)?)));
    }
    Ok(arms)
}

fn analyses_command(args: &AnalysisArgs, interactions: bool) -> Result<()> {
    let arms = load_arms(&args.urdf)?;
    let a = if interactions {
        Analyses::default().with_interactions(&arms, args.draws, args.seed)?
    } else {
        Analyses::default().with_sensitivity(&arms)
    };
    pdff::report::write_analyses(&args.out, &a)?;
    if interactions {
        for (name, i) in &a.interactions {
            println!("{name:<16} median {:.3}", i.median);
            for (p, row) in i.ratio.iter().enumerate() {
                let cells: Vec<String> = row
                    .iter()
                    .map(|v| {
                        if v.is_finite() {
                            format!("{v:.2}")
                        } else {
                            "  - ".into()
                        }
                    })
                    .collect();
                println!("  j{}: {}", p + 1, cells.join(" "));
            }
        }
        println!("wrote {}", args.out.join("interactions.csv").display());
    } else {
        for (name, _, v) in &a.sensitivity {
            let cells: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
            println!("{name:<16} {}", cells.join(" "));
        }
        println!("wrote {}", args.out.join("sensitivity.csv").display());
    }
    Ok(())
}

fn reproduce(args: &ReproduceArgs, all: bool) -> Result<()> {
    let targets = pick_targets(args.targets)?;
    // Checked before the study runs, so that `pdff paper` fails at once.
    if all {
        pdff::report::check_draws(args.draws)?;
    }
    check_threads(args.threads)?;
    let arms = load_arms(&args.urdf)?;
    let mode = args.learning.dynamics.mode()?;
    let dynamic = matches!(mode, Mode::Dynamic(_));
    // Dynamic mode runs the paper preset unless told otherwise (one
    // preset is the 1.2 million rollouts of the study).
    let presets: Vec<Preset> = match args.learning.preset {
        Some(p) => vec![p.into()],
        None if dynamic => vec![Preset::Paper],
        None => Preset::ALL.to_vec(),
    };
    let switches = args.learning.switch_labels();
    let configs: Vec<(String, StudyConfig)> = presets
        .iter()
        .map(|&p| {
            let label = std::iter::once(p.name().to_string())
                .chain(switches.iter().map(|s| s.replace('=', "-")))
                .chain(dynamic.then(|| "dynamic".to_string()))
                .collect::<Vec<_>>()
                .join("_");
            let config = StudyConfig {
                session: args.learning.config(p, Kinematics::Analytic, &mode),
                targets: targets.clone(),
                sessions_per_target: args.sessions,
                seed: args.seed,
            };
            (label, config)
        })
        .collect();
    // In dynamic mode the same study also runs kinematically (seconds), so
    // that REPORT.md can compare the peaks.
    let configs: Vec<(String, StudyConfig)> = if dynamic {
        configs
            .into_iter()
            .flat_map(|(label, config)| {
                let mut kinematic = config.clone();
                kinematic.session.mode = Mode::Kinematic;
                [(label.replace("_dynamic", ""), kinematic), (label, config)]
            })
            .collect()
    } else {
        configs
    };
    for (_, c) in &configs {
        c.validate()?;
    }
    let [t, s] = args.rerun_session;
    if t > targets.len() || s > args.sessions {
        return Err(pdff::error::ParameterError::new(
            "--rerun-session",
            format!("{t},{s}"),
            "TARGET must be at most --targets and SESSION at most --sessions",
        )
        .into());
    }
    let mut options = std::collections::BTreeMap::new();
    options.insert("targets".to_string(), args.targets.to_string());
    options.insert("sessions".to_string(), args.sessions.to_string());
    if all {
        options.insert("draws".to_string(), args.draws.to_string());
        options.insert("dtw-band".to_string(), format!("{:?}", args.dtw_band));
    }
    let record = StudyRecord::new(
        if all { "paper" } else { "reproduce" },
        args.seed,
        options,
        configs.iter().map(|(l, c)| PresetRecord::new(l, c)).collect(),
        arms.iter()
            .map(|(n, a)| ArmRecord::new(n, a.morphology()))
            .collect(),
    );
    prepare_folder(&args.out, &record, args.resume, args.force)?;
    let live = open_live(&args.rerun.rerun, "study", &args.out.join("study.rrd"))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("cannot start the worker threads")?;
    let total = (configs.len() * arms.len() * targets.len() * args.sessions) as u64;
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total).with_style(
            indicatif::ProgressStyle::with_template(
                "{msg:28} [{bar:40}] {pos}/{len} sessions, {elapsed_precise} elapsed, ETA {eta}",
            )
            .expect("the template is valid")
            .progress_chars("=> "),
        )
    };
    let observer = Bar {
        bar: bar.clone(),
        computed: AtomicUsize::new(0),
        resumed: AtomicUsize::new(0),
        discarded: AtomicUsize::new(0),
        first_discarded: Mutex::new(None),
        stop_after: args.stop_after,
    };
    let started = std::time::Instant::now();
    let mut runs = Vec::new();
    for (label, config) in configs {
        let t0 = std::time::Instant::now();
        let resumed_before = observer.resumed.load(Ordering::Relaxed);
        let files = SessionFiles::new(args.out.join(&label).join("sessions"), args.resume);
        let mut studies = Vec::new();
        for (name, arm) in &arms {
            bar.set_message(format!("{label}: {name}"));
            match pool.install(|| run_arm_stored(arm, name, &config, &observer, Some(&files))) {
                Ok(study) => studies.push(study),
                Err(pdff::error::Error::Interrupted) => {
                    bar.finish_and_clear();
                    bail!(
                        "stopped after {} computed sessions, as --stop-after asked; the finished sessions \
                         are in '{}': run the same command with --resume to finish",
                        args.stop_after.unwrap_or(0),
                        args.out.display()
                    );
                }
                Err(e) => {
                    bar.finish_and_clear();
                    if matches!(config.session.mode, Mode::Dynamic(_)) {
                        return Err(anyhow::Error::from(e).context(format!(
                            "dynamic study of '{name}' failed (if every cost is NaN the simulation diverged: \
                             try --substeps 4 or --gravity-compensation)"
                        )));
                    }
                    return Err(e.into());
                }
            }
        }
        runs.push(PresetRun {
            label,
            switches: switches.clone(),
            config,
            studies,
            seconds: (!args.no_timings).then(|| t0.elapsed().as_secs_f64()),
            resumed: observer.resumed.load(Ordering::Relaxed) - resumed_before,
        });
    }
    bar.finish_and_clear();
    let discarded = observer.discarded.load(Ordering::Relaxed);
    if discarded > 0 {
        let first = observer.first_discarded.lock().unwrap_or_else(|p| p.into_inner());
        eprintln!(
            "warning: {discarded} stored sessions could not be used and were computed again (the first: {})",
            first.as_deref().unwrap_or("?")
        );
    }
    let resumed = observer.resumed.load(Ordering::Relaxed);
    if resumed > 0 {
        println!(
            "{resumed} of {total} sessions were read from '{}'",
            args.out.display()
        );
    }
    let elapsed = started.elapsed().as_secs_f64();
    let mut figures = Vec::new();
    for run in &runs {
        figures.push(pdff::report::write_run(&args.out.join(&run.label), run)?);
    }
    write_atomic(
        &args.out.join("summary.json"),
        pdff::report::summary_json(&runs)?.as_bytes(),
    )?;
    let mut report = pdff::report::report_markdown(&runs, &figures);
    if dynamic {
        report.push('\n');
        report.push_str(&pdff::report::dynamic_comparison_markdown(&runs));
    }
    if all {
        let a = Analyses::default()
            .with_sensitivity(&arms)
            .with_interactions(&arms, args.draws, args.seed)?;
        report.push('\n');
        report.push_str(&pdff::report::write_analyses(&args.out, &a)?);
        report.push_str(&pdff::report::write_paper_figures(
            &args.out,
            &arms,
            &runs,
            args.seed,
            args.dtw_band,
        )?);
        for (name, i) in &a.interactions {
            println!("E3 {name:<16} median {:.3}", i.median);
        }
    }
    write_atomic(&args.out.join("REPORT.md"), report.as_bytes())?;
    if let Some(live) = &live {
        stream_study(live, &runs, &arms, args.rerun_session)?;
    }
    finish_live(live)?;
    for run in &runs {
        match run.seconds {
            Some(t) => println!("preset {} ({t:.2} s):", run.label),
            None => println!("preset {}:", run.label),
        }
        for st in &run.studies {
            let s = &st.summary;
            let peaks: Vec<String> = s
                .peaks
                .iter()
                .map(|p| format!("j{} {:.2}@{}", p.joint, p.value, p.update))
                .collect();
            let published = pdff::paper::e1(&st.name)
                .map(|p| format!(" (published {:?})", p.order))
                .unwrap_or_default();
            println!(
                "  {:<16} peaks {}  order {:?}{published}  total peak {:.2}@{}  mean error {:.4}",
                st.name,
                peaks.join(" "),
                s.order,
                s.total_peak.1,
                s.total_peak.0,
                s.final_error_mean
            );
            if s.non_finite > 0 {
                println!(
                    "  warning: {} rollouts of {} had a NaN or infinite cost and got weight 0",
                    s.non_finite, st.name
                );
            }
        }
    }
    println!(
        "{} sessions ({} rollouts computed) in {elapsed:.2} s; wrote {}",
        total,
        (total as usize - resumed)
            * runs[0].config.session.updates
            * (runs[0].config.session.optimizer.samples + 1),
        args.out.join("REPORT.md").display()
    );
    Ok(())
}

fn inspect(paths: &[PathBuf]) -> Result<()> {
    let mut failed = 0;
    for path in paths {
        match load(path) {
            Ok(m) => {
                println!(
                    "{}: '{}', {} joints, reach {:.6}, tip link '{}'",
                    path.display(),
                    m.name,
                    m.dofs(),
                    m.total_length(),
                    m.tip_link
                );
                for (j, l) in m.joints.iter().zip(&m.links) {
                    let limits = if j.continuous {
                        "continuous".to_string()
                    } else {
                        format!("[{:.3}, {:.3}]", j.lower, j.upper)
                    };
                    println!(
                        "  {:<12} -> {:<12} length {:.6}  mass {:.4}  inertia {:.3e}  limits {}",
                        j.name, l.name, l.length, l.mass, l.inertia, limits
                    );
                }
            }
            Err(e) => {
                failed += 1;
                eprintln!("error: {}", error_chain(&e));
            }
        }
    }
    if failed > 0 {
        bail!("{failed} of {} files failed", paths.len());
    }
    Ok(())
}

fn write_urdf(name: &str, lengths: &[f64], out: Option<&Path>) -> Result<()> {
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(pdff::error::ParameterError::new(
            "name",
            format!("'{name}'"),
            "use letters, digits, '_', '-' and '.' only",
        )
        .into());
    }
    if let Some(l) = lengths.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
        return Err(pdff::error::ParameterError::new(
            "lengths",
            l,
            "every link length must be a finite number > 0",
        )
        .into());
    }
    // Validate through the loader: the written file must load.
    let text = planar_arm_urdf(name, lengths);
    Morphology::from_urdf_str(&text).context("these lengths do not make a valid arm")?;
    match out {
        Some(path) => write_atomic(path, text.as_bytes()),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

/// An error and its causes, each once: a library error's message often
/// quotes its source already.
fn error_chain(e: &anyhow::Error) -> String {
    let mut message = String::new();
    for cause in e.chain().map(|c| c.to_string()) {
        if !message.contains(&cause) {
            if !message.is_empty() {
                message.push_str(": ");
            }
            message.push_str(&cause);
        }
    }
    message
}

/// Output piped into a program that stops reading (`pdff learn | head`)
/// ends pdff quietly, as it does other command-line tools, instead of
/// making `println!` panic on the closed pipe.
fn quiet_on_closed_pipe() {
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE, before any
    // thread is started, has no other effect on the process.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    quiet_on_closed_pipe();
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Learn(args) => learn(args),
        Command::Reproduce(args) => reproduce(args, false),
        Command::Paper(args) => reproduce(args, true),
        Command::Sensitivity(args) => analyses_command(args, false),
        Command::Interactions(args) => analyses_command(args, true),
        Command::Inspect { urdf } => inspect(urdf),
        Command::Urdf {
            name,
            lengths,
            paper,
            out,
        } => {
            let (default_name, lengths) = match paper.map(PaperArm::from) {
                Some(arm) => (arm.name(), arm.lengths()),
                None => ("arm", lengths.clone()),
            };
            write_urdf(name.as_deref().unwrap_or(default_name), &lengths, out.as_deref())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            // A parameter out of range is a usage error, like a bad flag.
            let usage = e.chain().any(|c| {
                c.downcast_ref::<pdff::error::ParameterError>().is_some()
                    || c.downcast_ref::<UsageError>().is_some()
                    || matches!(
                        c.downcast_ref::<pdff::error::Error>(),
                        Some(pdff::error::Error::Parameter(_))
                    )
            });
            ExitCode::from(if usage { 2 } else { 1 })
        }
    }
}
