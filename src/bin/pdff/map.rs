//! `pdff map`: the morphology map over link ratio and number of joints,
//! with the freeing index, its interval and the shoulder's share per cell.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::{Map, Outcome, map};
use pdff::study::Preset;

use crate::args::{LearningOptions, Notices, check_threads, print_shard_stored};
use crate::sweep::{family_study, refuse_dynamic};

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
    #[arg(long, default_value_t = 10)]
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
    /// Output folder: the map writes OUT/map/ (URDFs, map.csv, map.svg, MAP.md).
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Reuse the arms already stored in OUT/map/arms/ (same configuration only).
    #[arg(long)]
    pub resume: bool,
    /// Write into (or resume) a folder whose OUT/map/study.json records another map; its
    /// stored arms of another configuration are recomputed, never reused.
    #[arg(long)]
    pub force: bool,
    /// Study only shard I of N of the arms (1-based: those whose index, row by row, is I-1
    /// modulo N) into OUT/map/arms/, which all shards share; no table. When every shard is
    /// done, the same command with --resume instead of --shard writes it.
    #[arg(long, value_parser = crate::args::parse_shard, value_name = "I/N")]
    pub shard: Option<pdff::study::Shard>,
    /// The study of every arm (default preset: matlab2013, the choices that reproduce the
    /// paper's figures).
    #[command(flatten)]
    pub learning: LearningOptions,
}

/// Runs `pdff map`.
pub fn run(args: &MapArgs) -> Result<()> {
    check_threads(args.threads)?;
    refuse_dynamic(&args.learning)?;
    let preset = args.learning.preset.map_or(Preset::Matlab2013, Into::into);
    let study = family_study(args.targets, args.sessions, preset, &args.learning, args.seed)?;
    let mut m = Map::new(study, &args.out)
        .with_ratios(args.from, args.to, args.steps)?
        .with_joints(args.min_joints, args.max_joints)?;
    m.rule = pdff::analysis::freeing::FreeingRule::new(args.margin, args.hold)?;
    m.resume = args.resume;
    m.force = args.force;
    m.shard = args.shard;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let started = std::time::Instant::now();
    eprintln!(
        "mapping {} arms ({} ratios x {} joint counts), {} sessions each",
        m.arms(),
        m.ratios.len(),
        m.joints.len(),
        m.config.targets.len() * m.config.sessions_per_target
    );
    let done = match pool.install(|| map(&m, &Notices))? {
        Outcome::Complete(done) => done,
        Outcome::Shard(report) => {
            let folder = args.out.join("map/arms");
            print_shard_stored(
                report.shard,
                report.arms,
                (m.arms(), "arms"),
                &folder,
                started,
                "the map",
            );
            return Ok(());
        }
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
            r.freeing.index_text(),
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
        args.out.join("map/MAP.md").display()
    );
    Ok(())
}
