//! `pdff map`: the morphology map over link ratio and number of joints,
//! with the freeing index, its interval and the shoulder's share per cell,
//! through the library's [`MapPlan`].

use anyhow::Result;
use clap::Args;

use pdff::output::index_text;
use pdff::reproduce::plan::MapPlan;
use pdff::reproduce::{Map, map};
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, Shard};

use crate::args::{NumericArgs, OptimizerArgs, PresetArgs, StudyArgs, session_options};

/// `pdff map`.
#[derive(Args, Debug)]
pub struct MapArgs {
    /// The smallest link ratio r (lengths proportional to r^i; < 1: proximal links long).
    #[arg(long, allow_negative_numbers = true, default_value_t = Map::FROM)]
    pub from: f64,
    /// The largest link ratio r.
    #[arg(long, allow_negative_numbers = true, default_value_t = Map::TO)]
    pub to: f64,
    /// How many ratios, evenly spaced in log r.
    #[arg(long, default_value_t = Map::STEPS)]
    pub steps: usize,
    /// The fewest joints.
    #[arg(long, default_value_t = *Map::JOINTS.start())]
    pub min_joints: usize,
    /// The most joints (at most 20).
    #[arg(long, default_value_t = *Map::JOINTS.end())]
    pub max_joints: usize,
    /// How many of the paper's 20 targets each arm's study uses.
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Sessions per target of each arm's study.
    #[arg(long, default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// A joint is freed when its share of the exploration stays above MARGIN x 1/n ...
    #[arg(long, allow_negative_numbers = true, default_value_t = 1.5)]
    pub margin: f64,
    /// ... for HOLD updates in a row.
    #[arg(long, default_value_t = 5)]
    pub hold: usize,
    /// Master seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The map writes OUT/map/ (URDFs, map.csv, map.svg, MAP.md); its pieces are the arms,
    /// row by row.
    #[command(flatten)]
    pub study: StudyArgs,
    /// The study of every arm (default preset: matlab2013, the choices that reproduce the
    /// paper's figures).
    #[command(flatten)]
    pub preset: PresetArgs,
    #[command(flatten)]
    pub optimizer: OptimizerArgs,
    #[command(flatten)]
    pub numeric: NumericArgs,
}

impl MapArgs {
    /// The library's plan.
    pub fn plan(&self) -> MapPlan {
        let mut p = MapPlan::default();
        p.from = self.from;
        p.to = self.to;
        p.steps = self.steps;
        p.min_joints = self.min_joints;
        p.max_joints = self.max_joints;
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.margin = self.margin;
        p.hold = self.hold;
        p.seed = self.seed;
        p.session = session_options(Some(&self.preset), Some(&self.optimizer), &self.numeric, None);
        p.folder = self.study.folder();
        p.threads = self.study.threads;
        p
    }
}

/// Runs `pdff map`.
pub fn run(args: &MapArgs) -> Result<()> {
    let m = args.plan().resolve()?;
    if !args.study.quiet {
        eprintln!(
            "mapping {} arms ({} ratios x {} joint counts), {} sessions each",
            m.arms(),
            m.ratios.len(),
            m.joints.len(),
            m.config.targets.len() * m.config.sessions_per_target
        );
    }
    let started = std::time::Instant::now();
    let sessions = m.sessions(m.shard.unwrap_or_else(Shard::whole));
    let Some(done) = args.study.run(sessions, |progress| map(&m, progress))? else {
        return Ok(());
    };
    println!(
        "{:<12} {:>6} {:>6} {:>30} {:>9} {:>12}",
        "arm", "r", "joints", "freeing index [90 %]", "shoulder", "sens. corr."
    );
    for r in &done.rows {
        println!(
            "{:<12} {:>6.2} {:>6} {:>30} {:>9.2} {:>12}",
            r.arm,
            r.ratio,
            r.joints,
            index_text(&r.freeing),
            r.shoulder_peak,
            if r.sensitivity_correlation.is_finite() {
                format!("{:+.2}", r.sensitivity_correlation)
            } else {
                "undefined".to_string()
            }
        );
    }
    let p = &done.pooled;
    println!(
        "sensitivity vs freeing, pooled over {} arms: {:+.2}{}",
        p.arms,
        p.mean,
        p.interval
            .map_or(String::new(), |[a, b]| format!(" [{a:+.2}, {b:+.2}]"))
    );
    println!(
        "{} arms ({} read from the folder) in {:.1} s; wrote {}",
        done.rows.len(),
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.study.out.join("map/MAP.md").display()
    );
    Ok(())
}
