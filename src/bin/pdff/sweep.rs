//! `pdff sweep`: the morphology sweep, from the inverted human arm through
//! the equidistant one to the human one, with a proximodistal index per
//! arm, through the library's [`SweepPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::plan::{Arms, SweepPlan};
use pdff::reproduce::{Sweep, sweep};
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, Shard};

use crate::args::{NumericArgs, OptimizerArgs, PresetArgs, StudyArgs, session_options};

/// `pdff sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The smallest link ratio r (lengths proportional to r^i; < 1: proximal links long).
    #[arg(long, allow_negative_numbers = true, default_value_t = Sweep::FROM)]
    pub from: f64,
    /// The largest link ratio r.
    #[arg(long, allow_negative_numbers = true, default_value_t = Sweep::TO)]
    pub to: f64,
    /// How many ratios, evenly spaced in log r.
    #[arg(long, default_value_t = Sweep::STEPS)]
    pub steps: usize,
    /// How many of the paper's 20 targets each arm's study uses.
    #[arg(long, alias = "sweep-targets", default_value_t = 20)]
    pub targets: usize,
    /// Sessions per target of each arm's study.
    #[arg(long, alias = "sweep-sessions", default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// Arms studied beside the family and marked in the figure (default: the paper's three,
    /// built into pdff; `--urdf` alone: none).
    #[arg(long, num_args = 0..)]
    pub urdf: Option<Vec<PathBuf>>,
    /// Master seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The sweep writes OUT/sweep/ (URDFs, table, figure, SWEEP.md); its pieces are the
    /// arms, the family then the marks.
    #[command(flatten)]
    pub study: StudyArgs,
    /// Every arm's study (default preset: matlab2013, the choices that reproduce the
    /// paper's figures).
    #[command(flatten)]
    pub preset: PresetArgs,
    #[command(flatten)]
    pub optimizer: OptimizerArgs,
    #[command(flatten)]
    pub numeric: NumericArgs,
}

impl SweepArgs {
    /// The library's plan.
    pub fn plan(&self) -> SweepPlan {
        let mut p = SweepPlan::default();
        p.from = self.from;
        p.to = self.to;
        p.steps = self.steps;
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.marks = match &self.urdf {
            None => Arms::Paper,
            Some(paths) => Arms::Files(paths.clone()),
        };
        p.session = session_options(Some(&self.preset), Some(&self.optimizer), &self.numeric, None);
        p.seed = self.seed;
        p.folder = self.study.folder();
        p.threads = self.study.threads;
        p
    }
}

/// Runs `pdff sweep`.
pub fn run(args: &SweepArgs) -> Result<()> {
    let s = args.plan().resolve()?;
    let started = std::time::Instant::now();
    let sessions = s.sessions(s.shard.unwrap_or_else(Shard::whole));
    let Some(done) = args.study.run(sessions, |progress| sweep(&s, progress))? else {
        return Ok(());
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
        args.study.out.join("sweep/SWEEP.md").display()
    );
    Ok(())
}
