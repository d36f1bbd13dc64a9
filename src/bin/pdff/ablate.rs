//! `pdff ablate`: the factorial ablation of the seven paper-vs-code
//! switches (SPEC §7), 128 studies of the paper's three arms.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Result, bail};
use clap::Args;

use pdff::reproduce::{Ablation, Outcome, ablate};
use pdff::sim::Kinematics;
use pdff::study::{
    DEFAULT_SESSIONS_PER_TARGET, Mode, Preset, SessionResult, Shard, StudyConfig, StudyObserver,
};

use crate::args::{
    LearningOptions, Notices, UrdfOptions, check_threads, load_arms, pick_targets, print_shard_stored,
};

/// The variants, as the library counts them.
const VARIANTS: usize = Ablation::VARIANTS;

/// `pdff ablate`.
#[derive(Args, Debug)]
pub struct AblateArgs {
    /// The three paper arms' URDF files (named by their stems: human, equidistant,
    /// inverted_human; default: the paper's, built into pdff).
    #[arg(long, num_args = 3)]
    pub urdf: Vec<PathBuf>,
    /// Sessions per target of every variant's study.
    #[arg(long, default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// How many of the paper's 20 targets every variant's study uses.
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Master seed (the same for every variant).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder: the ablation writes OUT/ablation/ (variants, tables, figure, ABLATION.md).
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Worker threads (0: one per core). The results do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Reuse the variants already stored in OUT/ablation/variants/ (same configuration only).
    #[arg(long)]
    pub resume: bool,
    /// Write into (or resume) a folder whose OUT/ablation/study.json records another ablation; its
    /// stored variants of another configuration are recomputed, never reused.
    #[arg(long)]
    pub force: bool,
    /// How many of the best variants the ranking in ABLATION.md shows (the paper and the 2013
    /// code are always shown).
    #[arg(long, default_value_t = 10)]
    pub shown: usize,
    /// No progress, only the summary.
    #[arg(long, short)]
    pub quiet: bool,
    /// Compute only shard I of N of the variants (1-based: those whose index is I-1 modulo N)
    /// into OUT/ablation/variants/, which all shards share; no tables. When every shard is
    /// done, the same command with --resume instead of --shard writes them.
    #[arg(long, value_parser = crate::args::parse_shard, value_name = "I/N")]
    pub shard: Option<pdff::study::Shard>,
    #[command(flatten)]
    pub learning: LearningOptions,
}

/// Counts computed sessions for a progress line.
struct Count(AtomicUsize, usize, bool);

impl StudyObserver for Count {
    fn session_done(&self, _arm: &str, _r: &SessionResult) {
        let n = self.0.fetch_add(1, Ordering::Relaxed) + 1;
        if !self.2 && n.is_multiple_of((self.1 / 20).max(1)) {
            eprintln!("ablation: {n} of {} sessions", self.1);
        }
    }

    fn notice(&self, message: &str) {
        Notices.notice(message);
    }
}

/// Runs `pdff ablate`.
pub fn run(args: &AblateArgs) -> Result<()> {
    check_threads(args.threads)?;
    if args.learning.preset.is_some() || !args.learning.switches().is_empty() {
        bail!(crate::UsageError(
            "the ablation sets every switch (and so the preset) itself: leave out --preset and the switches"
                .into()
        ));
    }
    if args.learning.optimizer.is_some() {
        bail!(crate::UsageError(
            "the ablation's switches are PI^BB's (SPEC §7): leave out --optimizer".into()
        ));
    }
    if !matches!(args.learning.dynamics.mode()?, Mode::Kinematic) {
        bail!(crate::UsageError(
            "the ablation runs kinematic studies only: leave out --mode dynamic".into()
        ));
    }
    let targets = pick_targets(args.targets)?;
    let arms = load_arms(&args.urdf, &UrdfOptions::default())?;
    let session = args
        .learning
        .config(Preset::Paper, Kinematics::Analytic, &Mode::Kinematic);
    let mut a = Ablation::new(
        arms,
        StudyConfig::new(session, targets, args.sessions, args.seed),
        &args.out,
    );
    a.resume = args.resume;
    a.force = args.force;
    a.shown = args.shown;
    a.shard = args.shard;
    let count = Count(
        AtomicUsize::new(0),
        a.sessions(args.shard.unwrap_or_else(Shard::whole)),
        args.quiet,
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let started = std::time::Instant::now();
    let done = match pool.install(|| ablate(&a, &count))? {
        Outcome::Complete(done) => done,
        Outcome::Shard(report) => {
            let folder = args.out.join("ablation/variants");
            let total = (VARIANTS, "variants");
            print_shard_stored(
                report.shard,
                report.variants,
                total,
                &folder,
                started,
                "the tables",
            );
            return Ok(());
        }
    };
    let mut ranked = done.analysis.variants.clone();
    ranked.sort_by(|x, y| x.score.total_cmp(&y.score));
    println!("best variants (score: mean normalised error against the published numbers):");
    for v in ranked.iter().take(5) {
        println!(
            "  {:<10} score {:.3}  human j1 {:.2}@{} j2 {:.2}@{} j3 {:.2}@{}",
            v.name,
            v.score,
            v.statistics[0],
            v.statistics[1],
            v.statistics[2],
            v.statistics[3],
            v.statistics[4],
            v.statistics[5]
        );
    }
    let reproducing: Vec<&str> = done
        .analysis
        .variants
        .iter()
        .filter(|v| v.reproduces_human_j2())
        .map(|v| v.name.as_str())
        .collect();
    println!(
        "variants giving the published human j2 peak (0.42 @ 18, within 0.05 and 4 updates): {}",
        if reproducing.is_empty() {
            "none".to_string()
        } else {
            reproducing.join(", ")
        }
    );
    println!(
        "{} variants ({} read from the folder) in {:.1} s; wrote {}",
        done.analysis.variants.len(),
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.out.join("ablation/ABLATION.md").display()
    );
    Ok(())
}
