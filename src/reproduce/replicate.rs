//! The study over several master seeds: the first seed's run is the main
//! study (its folder, its `REPORT.md`), every other seed's goes to
//! `OUT/replication/seed_S/` (each a resumable study folder of its own);
//! then `REPORT.md` gets the replication's section and `replication.json`
//! its numbers.

use crate::analysis::{Analyses, ArmCurves, Replication, SeedRun, replicate};
use crate::error::{Error, ParameterError};
use crate::output::robustness::replication_markdown;
use crate::output::write_result;
use crate::reproduce::run::{Extent, Reproduced, Reproduction, reproduce, reproduce_shard};
use crate::study::StudyObserver;
use crate::study::{Shard, ShardWork};

/// The most seeds one replication may run.
pub const MAX_SEEDS: usize = 1000;

/// E3 draws per target of each seed's interaction analysis when the
/// reproduction does not run E3 itself (the paper's 100).
pub const REPLICATION_DRAWS: usize = 100;

/// What [`reproduce_seeds`] did.
#[derive(Debug, Clone)]
pub struct Replicated {
    /// The main (first) seed's study.
    pub main: Reproduced,
    /// The replication over all seeds.
    pub replication: Replication,
}

/// Runs `r` once per seed of `seeds` (see the module documentation).
/// With one seed this is [`reproduce`] and a replication of one.
pub fn reproduce_seeds(
    r: &Reproduction,
    seeds: &[u64],
    observer: &dyn StudyObserver,
) -> Result<Replicated, Error> {
    let (first, rest) = check_seeds(seeds)?;
    let draws = match r.extent {
        Extent::Paper { draws, .. } => draws,
        Extent::Study => REPLICATION_DRAWS,
    };
    let main_study = r.with_seed(first, &r.out);
    let main = reproduce(&main_study, observer)?;
    let mut runs = vec![seed_run(&main, &main_study, draws)?];
    for &seed in rest {
        let mut other = r.with_seed(seed, r.out.join("replication").join(format!("seed_{seed}")));
        other.extent = Extent::Study;
        let done = reproduce(&other, observer)?;
        runs.push(seed_run(&done, &other, draws)?);
    }
    let replication = replicate(&runs)?;
    let mut report = main.report_text.clone();
    if seeds.len() > 1 {
        report.push('\n');
        report.push_str(&replication_markdown(&replication));
        write_result(&main.report, &report)?;
    }
    let json = serde_json::to_string_pretty(&replication).map_err(crate::error::OutputError::from)? + "\n";
    write_result(&r.out.join("replication.json"), &json)?;
    let mut main = main;
    main.report_text = report;
    Ok(Replicated { main, replication })
}

/// Shard `shard` of [`reproduce_seeds`]: the shard's share of every seed's
/// study (see [`reproduce_shard`]), into the folders the unsharded run
/// uses; no report.
pub fn reproduce_seeds_shard(
    r: &Reproduction,
    seeds: &[u64],
    shard: Shard,
    observer: &dyn StudyObserver,
) -> Result<ShardWork, Error> {
    let (first, rest) = check_seeds(seeds)?;
    let mut work = reproduce_shard(&r.with_seed(first, &r.out), shard, observer)?;
    for &seed in rest {
        let mut other = r.with_seed(seed, r.out.join("replication").join(format!("seed_{seed}")));
        other.extent = Extent::Study;
        work += reproduce_shard(&other, shard, observer)?;
    }
    Ok(work)
}

/// Checks a replication's seeds: at least one, at most [`MAX_SEEDS`], each
/// once; the first and the others.
fn check_seeds(seeds: &[u64]) -> Result<(u64, &[u64]), Error> {
    let (&first, rest) = seeds
        .split_first()
        .ok_or_else(|| ParameterError::new("seeds", "none", "need at least one seed"))?;
    if seeds.len() > MAX_SEEDS {
        return Err(ParameterError::new("seeds", seeds.len(), "at most 1000 seeds").into());
    }
    let mut distinct = seeds.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    if distinct.len() != seeds.len() {
        return Err(ParameterError::new("seeds", format!("{seeds:?}"), "every seed at most once").into());
    }
    Ok((first, rest))
}

/// One seed's curves and E3 medians.
fn seed_run(done: &Reproduced, r: &Reproduction, draws: usize) -> Result<SeedRun, Error> {
    let e3 = match &done.analyses {
        Some(a) if !a.interactions.is_empty() => a.interactions.clone(),
        _ => {
            Analyses::default()
                .with_kinematics(r.kinematics())
                .with_interactions(&r.arms, draws, r.seed)?
                .interactions
        }
    };
    Ok(SeedRun {
        seed: r.seed,
        presets: done
            .runs
            .iter()
            .map(|run| {
                let arms = run
                    .studies
                    .iter()
                    .map(|s| ArmCurves {
                        arm: s.name.clone(),
                        mean_lambda: s.summary.mean_lambda.clone(),
                    })
                    .collect();
                (run.label.clone(), arms)
            })
            .collect(),
        e3: e3.into_iter().map(|(n, i)| (n, i.median)).collect(),
    })
}
