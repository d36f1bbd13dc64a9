//! The `pdff` command line: one module per command; this file dispatches
//! and turns errors into messages and exit codes (0 success, 2 usage
//! errors, 1 runtime failures).

mod ablate;
mod analyses;
mod args;
mod errors;
mod inspect;
mod learn;
mod live;
mod map;
mod mechanism;
mod robots;
mod simulate;
mod study;
mod sweep;
mod urdf;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use pdff::error::{Error, ParameterError, StoreError};
use pdff::model::PaperArm;

use crate::urdf::PaperArmArg;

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
    Learn(learn::LearnArgs),
    /// Reproduce the paper's optimisation study (E1): for every arm, the 20
    /// targets x 10 sessions of 100 updates, aggregated as in the paper.
    ///
    /// Writes under --out: per-update curves (curves_ARM.csv), every
    /// session's lambda curves (sessions_ARM.csv), the results figure per arm
    /// (figure_ARM.svg), summary.json and REPORT.md with the published
    /// numbers beside the measured ones. By default both presets run (in
    /// dynamic mode, the paper's alone).
    Reproduce(study::ReproduceArgs),
    /// The whole paper in one folder: the E1 study of reproduce (both presets),
    /// replicated over 10 seeds, the sensitivity (E2) and interaction (E3)
    /// analyses, the DTW variance figure, the task figure and the PI^BB
    /// illustration, then the factorial ablation, the morphology sweep and
    /// "Where PDFF emerges", with REPORT.md embedding every figure and the
    /// published numbers beside ours.
    Paper(study::PaperArgs),
    /// Sensitivity analysis (E2): per arm and joint, the mean over the 20
    /// targets of the reach cost of the straight arm minus that with the
    /// joint at π/10. Writes sensitivity.csv, sensitivity.svg, analyses.md.
    Sensitivity(analyses::AnalysisArgs),
    /// Joint-interaction analysis (E3): per arm, the ratio of unchanged cost
    /// rankings for every (proximal, distal) pair. Writes interactions.csv,
    /// interactions.svg, analyses.md.
    Interactions(analyses::AnalysisArgs),
    /// Factorial ablation: all 128 combinations of the seven switches between the paper's text
    /// and the authors' 2013 code (the guide's presets chapter), each an E1 study of the three paper arms with the
    /// same seeds, scored against the published numbers; main effects, interactions, a heat map.
    ///
    /// Writes OUT/ablation/: variants.csv, effects.csv, effects.svg, ABLATION.md; every finished
    /// variant under variants/ (--resume continues an interrupted ablation).
    Ablate(ablate::AblateArgs),
    /// Morphology sweep: six-link arms with lengths proportional to r^i, from the human-like
    /// (r < 1) through the equidistant (r = 1) to the inverted (r > 1), each an E1 study, with a
    /// proximodistal index per arm and the paper's arms marked.
    ///
    /// Writes OUT/sweep/: the generated URDFs, sweep.csv, sweep.svg, SWEEP.md.
    Sweep(sweep::SweepArgs),
    /// Morphology map: planar arms over two parameters, the link ratio r (lengths proportional
    /// to r^i, 0.5 to 2) and the number of joints (3 to 10), each an E1 study (the 2013 preset,
    /// 200 sessions); per cell the freeing index with its 90 % interval, the shoulder's share,
    /// and the rank correlation of sensitivity and freeing.
    ///
    /// Writes OUT/map/: the generated URDFs, map.csv, map.svg (a heat map), MAP.md; every
    /// finished arm under arms/ (--resume continues an interrupted map, --shard splits it).
    Map(map::MapArgs),
    /// Why PDFF emerges: on the paper's three arms with both presets, the covariance update's
    /// centre (old or new mean) crossed with its learning rate (1, 0.5, 0.2, 0.1, 0.05, 0.02 and
    /// CMA-ES's c_mu), everything else PI^BB's; beside them CMA-ES with per-joint blocks and its
    /// rank-mu rate at 1 (step size fixed, then adapted) and a fixed-sigma control. Every cell runs the same
    /// targets and session seeds; per cell and arm the freeing index with its 90 % interval,
    /// the largest share and the success rate, and a conclusion written from them.
    ///
    /// Writes OUT/mechanism/: mechanism.csv, mechanism.svg, MECHANISM.md; every finished study
    /// under arms/ (--resume continues, --shard splits).
    Mechanism(mechanism::MechanismArgs),
    /// Real physics on real robots: the six example robots (UR-like, Panda-like and iiwa-like
    /// sub-chains, acrobot, rrbot, double pendulum, built into pdff) and the paper's arms, each an
    /// E1 study kinematically and in dynamic mode under its world's gravity, with the same
    /// targets and session seeds; per robot and mode the freeing index with its 90 % interval,
    /// the freeing order, the sensitivity-vs-freeing correlation and the final error.
    ///
    /// Writes OUT/robots/: robots.csv, robots.svg, ROBOTS.md; every finished study under arms/
    /// (--resume continues, --shard splits).
    Robots(robots::RobotsArgs),
    /// A free motion of the simulated arm: released from --angles (and --velocities) under
    /// constant --torques and gravity, no controller, for --seconds; prints the energy at
    /// release and at the end, and writes the motion as a CSV with --out (and a recording with
    /// --rerun). How to check a URDF's physics before learning on it.
    Simulate(simulate::SimulateArgs),
    /// Check URDF files and print each morphology: joints, link lengths, masses,
    /// the plane, axis signs, base and tip links, locked joints, out-of-plane offsets
    /// and every assumption the loader made (notes).
    Inspect(inspect::InspectArgs),
    /// Write the URDF of a straight planar arm with the given link lengths, or one of the
    /// paper's arms as built into pdff (the files in urdf/ were written by this command).
    Urdf {
        /// The robot's name.
        #[arg(long, required_unless_present = "paper", conflicts_with = "paper")]
        name: Option<String>,
        /// Link lengths, proximal first, comma separated (e.g. 0.5,0.3,0.2).
        #[arg(
            long,
            value_delimiter = ',',
            required_unless_present = "paper",
            conflicts_with = "paper"
        )]
        lengths: Vec<f64>,
        /// One of the paper's arms, written as built into pdff (to edit it, or to see what
        /// the default arms are), instead of --name and --lengths.
        #[arg(long, value_enum)]
        paper: Option<PaperArmArg>,
        /// Output file (default: standard output). An existing file is replaced only when complete.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// An error and its causes, each once (a library error's message often
/// quotes its source already), with the library's parameters spelled as
/// flags ([`errors::render`]).
pub(crate) fn error_chain(e: &anyhow::Error) -> String {
    let mut message = String::new();
    for cause in e.chain().map(|c| c.to_string()) {
        if !message.contains(&cause) {
            if !message.is_empty() {
                message.push_str(": ");
            }
            message.push_str(&cause);
        }
    }
    errors::render(message)
}

/// A usage error found by the binary itself (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub(crate) struct UsageError(pub String);

/// Whether `e` is the user's to fix on the command line (exit code 2): a
/// parameter out of range, or a study folder that holds another study.
fn is_usage_error(e: &anyhow::Error) -> bool {
    let store = |s: &StoreError| {
        matches!(
            s,
            StoreError::OtherStudy { .. } | StoreError::UnusableRecord { .. }
        )
    };
    e.chain().any(|c| {
        c.downcast_ref::<ParameterError>().is_some()
            || c.downcast_ref::<UsageError>().is_some()
            || c.downcast_ref::<StoreError>().is_some_and(store)
            || match c.downcast_ref::<Error>() {
                Some(Error::Parameter(_) | Error::Request(_)) => true,
                Some(Error::Obstacle(pdff::error::ObstacleError::Parameter(_))) => true,
                Some(Error::Store(s)) => store(s),
                _ => false,
            }
    })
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
    if matches!(cli.command, Command::Sweep(_) | Command::Map(_)) {
        errors::spell_family_flags(matches!(cli.command, Command::Map(_)));
    }
    let result = match &cli.command {
        Command::Learn(args) => learn::learn(args),
        Command::Reproduce(args) => study::run_reproduce(args),
        Command::Paper(args) => study::run_paper(args),
        Command::Sensitivity(args) => analyses::run(args, false),
        Command::Interactions(args) => analyses::run(args, true),
        Command::Ablate(args) => ablate::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Map(args) => map::run(args),
        Command::Mechanism(args) => mechanism::run(args),
        Command::Robots(args) => robots::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Inspect(args) => inspect::run(args),
        Command::Urdf {
            name,
            lengths,
            paper,
            out,
        } => match paper.map(PaperArm::from) {
            Some(arm) => urdf::paper(arm, out.as_deref()),
            None => urdf::run(name.as_deref().unwrap_or("arm"), lengths, out.as_deref()),
        },
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", error_chain(&e));
            ExitCode::from(if is_usage_error(&e) { 2 } else { 1 })
        }
    }
}
