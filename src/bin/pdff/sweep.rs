//! `pdff sweep`: the morphology sweep, from the inverted human arm through
//! the equidistant one to the human one, with a proximodistal index per arm.

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;

use pdff::learn::paper_targets;
use pdff::model::Morphology;
use pdff::reproduce::{Sweep, sweep, sweep_shard};
use pdff::sim::Kinematics;
use pdff::study::{Mode, Preset, StudyConfig};

use crate::args::{LearningOptions, Notices, PresetArg, UrdfOptions, check_threads, load_arms, pick_targets};

/// The family and the study of each arm; the defaults are what `pdff paper` runs.
#[derive(Args, Debug, Clone)]
pub struct SweepOptions {
    /// The smallest link ratio r (lengths proportional to r^i; < 1: proximal links long).
    #[arg(long, default_value_t = 0.5)]
    pub from: f64,
    /// The largest link ratio r.
    #[arg(long, default_value_t = 2.0)]
    pub to: f64,
    /// How many ratios, evenly spaced in log r.
    #[arg(long, default_value_t = 9)]
    pub steps: usize,
    /// How many of the paper's 20 targets each arm's study uses.
    #[arg(id = "sweep_targets", long = "sweep-targets", default_value_t = 20)]
    pub targets: usize,
    /// Sessions per target of each arm's study.
    #[arg(id = "sweep_sessions", long = "sweep-sessions", default_value_t = 10)]
    pub sessions: usize,
    /// The preset of every study (matlab2013: the choices that reproduce the paper's figures).
    #[arg(id = "sweep_preset", long = "sweep-preset", value_enum, default_value_t = PresetArg::Matlab2013)]
    pub preset: PresetArg,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            from: 0.5,
            to: 2.0,
            steps: 9,
            targets: 20,
            sessions: 10,
            preset: PresetArg::Matlab2013,
        }
    }
}

/// `pdff sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub sweep: SweepOptions,
    /// Arms studied beside the family and marked in the figure (default: the paper's).
    #[arg(long, num_args = 0.., default_values = crate::args::PAPER_URDFS)]
    pub urdf: Vec<PathBuf>,
    /// Master seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder: the sweep writes OUT/sweep/ (URDFs, table, figure, SWEEP.md).
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Reuse the arms already stored in OUT/sweep/arms/ (same configuration only).
    #[arg(long)]
    pub resume: bool,
    /// Study only shard I of N of the arms (1-based: those whose index, the family then the
    /// marks, is I-1 modulo N) into OUT/sweep/arms/, which all shards share; no table. When
    /// every shard is done, the same command with --resume instead of --shard writes it.
    #[arg(long, value_parser = crate::args::parse_shard, value_name = "I/N")]
    pub shard: Option<pdff::study::Shard>,
    #[command(flatten)]
    pub learning: LearningOptions,
}

/// Numeric options that override a preset's.
trait Overrides {
    fn config(&self, preset: Preset) -> pdff::study::SessionConfig;
}

impl Overrides for LearningOptions {
    fn config(&self, preset: Preset) -> pdff::study::SessionConfig {
        LearningOptions::config(self, preset, Kinematics::Analytic, &Mode::Kinematic)
    }
}

/// The sweep of `o` beside `marks`, each study with `learning`'s numeric
/// options over the sweep's preset.
pub fn plan(
    o: &SweepOptions,
    marks: Vec<(String, Morphology)>,
    learning: &LearningOptions,
    seed: u64,
    out: &Path,
    resume: bool,
) -> Result<Sweep> {
    plan_with(o, marks, seed, out, resume, learning)
}

fn plan_with(
    o: &SweepOptions,
    marks: Vec<(String, Morphology)>,
    seed: u64,
    out: &Path,
    resume: bool,
    overrides: &dyn Overrides,
) -> Result<Sweep> {
    let all = paper_targets();
    let targets = if o.targets == all.len() {
        all
    } else {
        pick_targets(o.targets)?
    };
    Ok(Sweep {
        ratios: pdff::analysis::sweep::ratios(o.from, o.to, o.steps)?,
        marks,
        config: StudyConfig {
            session: overrides.config(o.preset.into()),
            targets,
            sessions_per_target: o.sessions,
            seed,
        },
        out: out.to_path_buf(),
        resume,
    })
}

/// Runs `pdff sweep`.
pub fn run(args: &SweepArgs) -> Result<()> {
    check_threads(args.threads)?;
    let marks = load_arms(&args.urdf, &UrdfOptions::default())?;
    let s = plan_with(
        &args.sweep,
        marks,
        args.seed,
        &args.out,
        args.resume,
        &args.learning,
    )?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let started = std::time::Instant::now();
    if let Some(shard) = args.shard {
        let work = pool.install(|| sweep_shard(&s, shard, &Notices))?;
        println!(
            "shard {shard}: {} of {} arms ({} read from the folder) stored in '{}' in {:.1} s; when every \
             shard is done, run the same command with --resume instead of --shard to write the table",
            work.owned,
            s.ratios.len() + s.marks.len(),
            work.resumed,
            args.out.join("sweep/arms").display(),
            started.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let done = pool.install(|| sweep(&s, &Notices))?;
    println!(
        "{:<16} {:>6} {:>7} {:>6} {:>9}  order",
        "arm", "r", "index", "freed", "shoulder"
    );
    for r in &done.rows {
        let order: Vec<String> = r.order.iter().map(usize::to_string).collect();
        println!(
            "{:<16} {:>6.2} {:>+7.2} {:>6} {:>9.2}  {}",
            r.arm,
            r.ratio,
            r.rank_correlation,
            r.freed,
            r.shoulder_peak,
            order.join(",")
        );
    }
    println!(
        "{} arms ({} read from the folder) in {:.1} s; wrote {}",
        done.rows.len(),
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.out.join("sweep/SWEEP.md").display()
    );
    Ok(())
}
