//! `pdff robots`: the example robots and the paper's arms, each studied
//! kinematically and in dynamic mode under its world's gravity, through the
//! library's [`RobotsPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::plan::{Arms, RobotsPlan};
use pdff::reproduce::robots;
use pdff::study::Shard;

use crate::args::{NumericArgs, PresetArgs, StudyArgs, session_options};

/// `pdff robots`.
#[derive(Args, Debug)]
pub struct RobotsArgs {
    /// Arms studied after the six example robots (default: the paper's three, built into
    /// pdff; `--urdf` alone: none).
    #[arg(long, num_args = 0..)]
    pub urdf: Option<Vec<PathBuf>>,
    /// How many of the paper's 20 targets every study uses (placed in each robot's task frame).
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Sessions per target of every study (100 sessions per robot and mode by default).
    #[arg(long, default_value_t = RobotsPlan::SESSIONS)]
    pub sessions: usize,
    /// Master seed (the same for both modes, so both run the same sessions' seeds).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// In the dynamic studies, computed torque compensates gravity (default: gravity is a
    /// disturbance the controller's feedback fights).
    #[arg(long)]
    pub gravity_compensation: bool,
    /// The study writes OUT/robots/ (robots.csv, robots.svg, ROBOTS.md); its pieces are the
    /// (robot, mode) studies, 18 of them by default.
    #[command(flatten)]
    pub study: StudyArgs,
    /// Both modes' sessions (default preset: paper).
    #[command(flatten)]
    pub preset: PresetArgs,
    #[command(flatten)]
    pub numeric: NumericArgs,
}

impl RobotsArgs {
    /// The library's plan.
    pub fn plan(&self) -> RobotsPlan {
        let mut p = RobotsPlan::default();
        p.arms = match &self.urdf {
            None => Arms::Paper,
            Some(paths) => Arms::Files(paths.clone()),
        };
        p.session = session_options(Some(&self.preset), None, &self.numeric, None);
        if self.gravity_compensation {
            p.session.dynamics.gravity_compensation = Some(true);
        }
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.seed = self.seed;
        p.folder = self.study.folder();
        p.threads = self.study.threads;
        p
    }
}

/// Runs `pdff robots`.
pub fn run(args: &RobotsArgs) -> Result<()> {
    let r = args.plan().resolve()?;
    let started = std::time::Instant::now();
    let sessions = r.sessions(r.shard.unwrap_or_else(Shard::whole));
    let Some(done) = args.study.run(sessions, |progress| robots(&r, progress))? else {
        return Ok(());
    };
    println!(
        "{:<40} {:<9} {:>7} {:>5} {:>7}  {:<10} {:>7} {:>7}",
        "robot", "mode", "gravity", "freed", "index", "order", "reached", "error"
    );
    for row in &done.rows {
        let order: Vec<String> = row.freeing_order().iter().map(usize::to_string).collect();
        println!(
            "{:<40} {:<9} {:>7.2} {:>5} {:>+7.2}  {:<10} {:>5.0} % {:>7.3}",
            row.title,
            row.mode.name(),
            row.gravity,
            row.freeing.freed,
            row.freeing.index,
            order.join(","),
            100.0 * row.reached,
            row.median_error
        );
    }
    println!("\n{}", done.conclusion);
    println!(
        "\n{} studies ({} read from the folder) in {:.1} s; wrote {}",
        done.rows.len(),
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.study.out.join("robots/ROBOTS.md").display()
    );
    Ok(())
}
