//! The `pdff` command line: learn, reproduce, inspect.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};

use pdff::morphology::{Morphology, planar_arm_urdf};
use pdff::optimizer::{CovarianceForm, Observer, UpdateState, Weighting};
use pdff::prelude::*;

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
#[derive(Args, Debug, Clone)]
struct LearningOptions {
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
    /// Optional eigenvalue ceiling.
    #[arg(long, allow_negative_numbers = true)]
    lambda_max: Option<f64>,
    /// Optional floor relative to the largest eigenvalue (e.g. 0.05).
    #[arg(long, allow_negative_numbers = true)]
    relative_floor: Option<f64>,
    /// Diagonal covariances instead of full ones.
    #[arg(long)]
    diagonal: bool,
    /// Basis functions per joint, B.
    #[arg(long, default_value_t = 5)]
    basis: usize,
    /// Width w of the basis functions (s).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.05)]
    width: f64,
    /// Movement duration T (s): the basis centres span [0, T].
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.5)]
    duration: f64,
    /// How long the movement is executed (s).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.6)]
    horizon: f64,
    /// Integration time step (s).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.02)]
    dt: f64,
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
}

impl LearningOptions {
    fn config(&self) -> SessionConfig {
        let mut c = SessionConfig {
            updates: self.updates,
            ..SessionConfig::default()
        };
        c.optimizer.samples = self.samples;
        c.optimizer.lambda_init = self.lambda_init;
        c.optimizer.bounds.floor = self.lambda_min;
        c.optimizer.bounds.ceiling = self.lambda_max;
        c.optimizer.bounds.relative_floor = self.relative_floor;
        c.optimizer.weighting = match self.weighting {
            WeightingArg::Pibb => Weighting::PiBB { h: self.h },
            WeightingArg::Cem => Weighting::CrossEntropy { elites: self.elites },
            WeightingArg::Cma => Weighting::CmaEs,
        };
        if self.diagonal {
            c.optimizer.covariance = CovarianceForm::Diagonal;
        }
        c.policy.basis.n_basis = self.basis;
        c.policy.basis.width = self.width;
        c.policy.timing.duration = self.duration;
        c.policy.timing.horizon = self.horizon;
        c.policy.timing.dt = self.dt;
        c
    }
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

/// Prints one line every `every` updates.
struct Progress {
    every: usize,
    total: usize,
}

impl Observer<Cost> for Progress {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) {
        if s.update == 1 || s.update % self.every == 0 || s.update == self.total {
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

/// Writes `contents` to `path` through a temporary file and a rename, so an
/// interrupted write never leaves a half file or destroys an earlier one.
fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create folder '{}'", dir.display()))?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    let mut f = std::fs::File::create(&tmp).with_context(|| format!("cannot write '{}'", tmp.display()))?;
    f.write_all(contents)
        .and_then(|_| f.sync_all())
        .with_context(|| format!("cannot write '{}'", tmp.display()))?;
    std::fs::rename(&tmp, path)
        .with_context(|| format!("cannot move '{}' to '{}'", tmp.display(), path.display()))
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

fn load(path: &Path) -> Result<Morphology> {
    Morphology::from_file(path).with_context(|| format!("'{}' is not a usable arm", path.display()))
}

fn learn(args: &LearnArgs) -> Result<()> {
    let morphology = load(&args.urdf)?;
    let arm = Arm::new(&morphology);
    let target = args.target;
    let config = args.learning.config();
    let distance = (target[0].powi(2) + target[1].powi(2)).sqrt();
    if distance > morphology.total_length() * (1.0 + 1e-9) {
        eprintln!(
            "warning: target ({}, {}) is {distance:.3} from the base, beyond the arm's reach {:.3}; learning runs anyway",
            target[0],
            target[1],
            morphology.total_length()
        );
    }
    let session = Session::new(&arm, target, config, args.seed)?;
    if !args.quiet {
        eprintln!(
            "learning: arm '{}' ({} joints, reach {:.3}) from {}, target ({}, {}), {} updates x {} rollouts, seed {}",
            morphology.name,
            morphology.dofs(),
            morphology.total_length(),
            args.urdf.display(),
            target[0],
            target[1],
            config.updates,
            config.optimizer.samples,
            args.seed
        );
    }
    let mut progress = Progress {
        every: (config.updates / 10).max(1),
        total: config.updates,
    };
    let mut observers: Vec<&mut dyn Observer<Cost>> = Vec::new();
    if !args.quiet {
        observers.push(&mut progress);
    }
    let record = session.run(&mut observers)?;
    let total = record.total_exploration();
    let (peak_at, peak) =
        total.iter().enumerate().fold(
            (0, f64::MIN),
            |best, (i, &v)| if v > best.1 { (i, v) } else { best },
        );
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
                eprintln!("error: {e:#}");
            }
        }
    }
    if failed > 0 {
        bail!("{failed} of {} files failed", paths.len());
    }
    Ok(())
}

fn write_urdf(name: &str, lengths: &[f64], out: Option<&Path>) -> Result<()> {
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Learn(args) => learn(args),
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
            eprintln!("error: {e:#}");
            // A parameter out of range is a usage error, like a bad flag.
            let usage = e.chain().any(|c| {
                c.downcast_ref::<pdff::error::ParameterError>().is_some()
                    || matches!(
                        c.downcast_ref::<pdff::error::Error>(),
                        Some(pdff::error::Error::Parameter(_))
                    )
            });
            ExitCode::from(if usage { 2 } else { 1 })
        }
    }
}
