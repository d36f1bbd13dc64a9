//! `pdff mechanism`: why PDFF emerges, the covariance update's centre
//! crossed with its learning rate on the paper's three arms, through the
//! library's [`MechanismPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::mechanism;
use pdff::reproduce::plan::{Arms, MechanismPlan};
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, Shard};

use crate::args::{NumericArgs, PresetArgs, StudyArgs, session_options};

/// `pdff mechanism`.
#[derive(Args, Debug)]
pub struct MechanismArgs {
    /// The arms' URDF files (default: the paper's three, built into pdff).
    #[arg(long, num_args = 1..)]
    pub urdf: Vec<PathBuf>,
    /// How many of the paper's 20 targets every cell's study uses.
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Sessions per target of every cell's study.
    #[arg(long, default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// Master seed (the same for every cell, so every cell runs the same sessions' seeds).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The study writes OUT/mechanism/ (mechanism.csv, mechanism.svg, MECHANISM.md); its
    /// pieces are the (preset, cell, arm) studies, 102 of them by default.
    #[command(flatten)]
    pub study: StudyArgs,
    /// Both presets by default; --preset runs one.
    #[command(flatten)]
    pub preset: PresetArgs,
    /// The numbers every cell shares (each cell sets its optimizer and covariance update).
    #[command(flatten)]
    pub numeric: NumericArgs,
}

impl MechanismArgs {
    /// The library's plan.
    pub fn plan(&self) -> MechanismPlan {
        let mut p = MechanismPlan::default();
        p.arms = Arms::files_or_paper(&self.urdf);
        p.session = session_options(Some(&self.preset), None, &self.numeric, None);
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.seed = self.seed;
        p.folder = self.study.folder();
        p.threads = self.study.threads;
        p
    }
}

/// Runs `pdff mechanism`.
pub fn run(args: &MechanismArgs) -> Result<()> {
    let m = args.plan().resolve()?;
    let started = std::time::Instant::now();
    let sessions = m.sessions(m.shard.unwrap_or_else(Shard::whole));
    let Some(done) = args.study.run(sessions, |progress| mechanism(&m, progress))? else {
        return Ok(());
    };
    println!(
        "{:<11} {:<42} {:<15} {:>5} {:>7}  {:>7}",
        "preset", "cell", "arm", "freed", "index", "reached"
    );
    for r in &done.rows {
        println!(
            "{:<11} {:<42} {:<15} {:>5} {:>+7.2}  {:>6.0} %",
            r.preset,
            r.cell.name(),
            r.arm,
            r.freeing.freed,
            r.freeing.index,
            100.0 * r.reached
        );
    }
    for line in &done.conclusion {
        println!("\n{line}");
    }
    println!(
        "\n{} studies ({} read from the folder) in {:.1} s; wrote {}",
        done.rows.len(),
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.study.out.join("mechanism/MECHANISM.md").display()
    );
    Ok(())
}
