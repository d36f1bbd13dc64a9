//! `pdff sweep`: the morphology sweep, from the inverted human arm through
//! the equidistant one to the human one, with a proximodistal index per arm.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use clap::Args;

use pdff::learn::paper_targets;
use pdff::model::Morphology;
use pdff::reproduce::{Outcome, Sweep, sweep};
use pdff::sim::Kinematics;
use pdff::study::{Mode, Preset, StudyConfig};

use crate::args::{
    LearningOptions, Notices, PresetArg, UrdfOptions, check_threads, load_arms, pick_targets,
    print_shard_stored,
};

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
            from: Sweep::FROM,
            to: Sweep::TO,
            steps: Sweep::STEPS,
            targets: 20,
            sessions: 10,
            preset: PresetArg::Matlab2013,
        }
    }
}

/// The study every arm of a family (the sweep's or the map's) gets:
/// `targets` of the paper's targets, `sessions` sessions per target of
/// `preset` as `learning` adjusts it (kinematic, closed-form kinematics
/// unless `--fk` says otherwise), master seed `seed`.
pub fn family_study(
    targets: usize,
    sessions: usize,
    preset: Preset,
    learning: &LearningOptions,
    seed: u64,
) -> Result<StudyConfig> {
    let all = paper_targets();
    let targets = if targets == all.len() {
        all
    } else {
        pick_targets(targets)?
    };
    let session = learning.config(preset, Kinematics::Analytic, &Mode::Kinematic);
    Ok(StudyConfig::new(session, targets, sessions, seed))
}

/// Refuses `--mode dynamic` (and dynamic-only options) for `pdff sweep`
/// and `pdff map`, whose families are studied kinematically; `pdff paper`
/// studies its sweep and map kinematically beside a dynamic reproduction.
pub fn refuse_dynamic(learning: &LearningOptions) -> Result<()> {
    if !matches!(learning.dynamics.mode()?, Mode::Kinematic) {
        bail!(crate::UsageError(
            "the sweep and the map run kinematic studies only: leave out --mode dynamic".into()
        ));
    }
    Ok(())
}

/// `pdff sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub sweep: SweepOptions,
    /// Arms studied beside the family and marked in the figure (default: the paper's three,
    /// built into pdff; `--urdf` alone: none).
    #[arg(long, num_args = 0..)]
    pub urdf: Option<Vec<PathBuf>>,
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
    /// Write into (or resume) a folder whose OUT/sweep/study.json records another sweep; its
    /// stored arms of another configuration are recomputed, never reused.
    #[arg(long)]
    pub force: bool,
    /// Study only shard I of N of the arms (1-based: those whose index, the family then the
    /// marks, is I-1 modulo N) into OUT/sweep/arms/, which all shards share; no table. When
    /// every shard is done, the same command with --resume instead of --shard writes it.
    #[arg(long, value_parser = crate::args::parse_shard, value_name = "I/N")]
    pub shard: Option<pdff::study::Shard>,
    #[command(flatten)]
    pub learning: LearningOptions,
}

impl SweepOptions {
    /// Every arm's study: `learning`'s switches and numeric options over the
    /// sweep's preset (kinematic, closed-form kinematics unless `--fk`
    /// says otherwise), the sweep's targets and sessions, master seed `seed`.
    pub fn study(&self, learning: &LearningOptions, seed: u64) -> Result<StudyConfig> {
        family_study(self.targets, self.sessions, self.preset.into(), learning, seed)
    }

    /// The sweep of this family beside `marks`, every arm studied with `study`.
    pub fn sweep(&self, marks: Vec<(String, Morphology)>, study: StudyConfig, out: &Path) -> Result<Sweep> {
        Ok(Sweep::new(marks, study, out).with_ratios(self.from, self.to, self.steps)?)
    }
}

/// Runs `pdff sweep`.
pub fn run(args: &SweepArgs) -> Result<()> {
    check_threads(args.threads)?;
    refuse_dynamic(&args.learning)?;
    let marks = match &args.urdf {
        None => load_arms(&[], &UrdfOptions::default())?,
        Some(paths) if paths.is_empty() => Vec::new(),
        Some(paths) => load_arms(paths, &UrdfOptions::default())?,
    };
    let mut s = args
        .sweep
        .sweep(marks, args.sweep.study(&args.learning, args.seed)?, &args.out)?;
    s.resume = args.resume;
    s.force = args.force;
    s.shard = args.shard;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let started = std::time::Instant::now();
    let done = match pool.install(|| sweep(&s, &Notices))? {
        Outcome::Complete(done) => done,
        Outcome::Shard(report) => {
            let folder = args.out.join("sweep/arms");
            print_shard_stored(
                report.shard,
                report.arms,
                (s.arms(), "arms"),
                &folder,
                started,
                "the table",
            );
            return Ok(());
        }
    };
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
