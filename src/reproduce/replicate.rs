//! The study over several master seeds: the first seed's run is the main
//! study (its folder, its `REPORT.md`), every other seed's goes to
//! `OUT/replication/seed_S/` (each a resumable study folder of its own);
//! then `REPORT.md` gets the replication's section and `replication.json`
//! its numbers.

use crate::analysis::{Analyses, ArmCurves, SeedRun, replicate};
use crate::error::Error;
use crate::output::robustness::replication_markdown;
use crate::output::write_result;
use crate::reproduce::run::{Extent, Reproduced, Reproduction, check_seeds, study_into, study_shard};
use crate::study::StudyObserver;
use crate::study::{Shard, ShardWork};

/// E3 draws per target of each seed's interaction analysis when the
/// reproduction does not run E3 itself (the paper's 100).
const REPLICATION_DRAWS: usize = 100;

/// Runs `r` once per seed of `r.seeds` (see the module documentation):
/// the first seed's study, with the replication's section added to its
/// report when there are several seeds.
pub(crate) fn seeds_all(r: &Reproduction, observer: &dyn StudyObserver) -> Result<Reproduced, Error> {
    let (first, rest) = check_seeds(&r.seeds)?;
    let draws = match r.extent {
        Extent::Paper { draws, .. } => draws,
        Extent::Study => REPLICATION_DRAWS,
    };
    let main_study = r.with_seed(first, &r.out);
    let mut main = study_into(&main_study, observer)?;
    let mut runs = vec![seed_run(&main, &main_study, draws)?];
    for &seed in rest {
        let mut other = r.with_seed(seed, r.out.join("replication").join(format!("seed_{seed}")));
        other.extent = Extent::Study;
        let done = study_into(&other, observer)?;
        runs.push(seed_run(&done, &other, draws)?);
    }
    let replication = replicate(&runs)?;
    if r.seeds.len() > 1 {
        main.report_text.push('\n');
        main.report_text.push_str(&replication_markdown(&replication));
        write_result(&main.report, &main.report_text)?;
    }
    let json = serde_json::to_string_pretty(&replication).map_err(crate::error::OutputError::from)? + "\n";
    write_result(&r.out.join("replication.json"), &json)?;
    main.replication = replication;
    Ok(main)
}

/// Shard `shard` of [`seeds_all`]: the shard's share of every seed's
/// study (see [`study_shard`]), into the folders the unsharded run uses;
/// no report.
pub(crate) fn seeds_shard(
    r: &Reproduction,
    shard: Shard,
    observer: &dyn StudyObserver,
) -> Result<ShardWork, Error> {
    let (first, rest) = check_seeds(&r.seeds)?;
    let mut work = study_shard(&r.with_seed(first, &r.out), shard, observer)?;
    for &seed in rest {
        let mut other = r.with_seed(seed, r.out.join("replication").join(format!("seed_{seed}")));
        other.extent = Extent::Study;
        work += study_shard(&other, shard, observer)?;
    }
    Ok(work)
}

/// One seed's curves and E3 medians.
fn seed_run(done: &Reproduced, r: &Reproduction, draws: usize) -> Result<SeedRun, Error> {
    let e3 = match &done.analyses {
        Some(a) if !a.interactions.is_empty() => a.interactions.clone(),
        _ => {
            Analyses::default()
                .with_kinematics(r.kinematics())
                .with_interactions(&r.arms, draws, r.seed())?
                .interactions
        }
    };
    Ok(SeedRun {
        seed: r.seed(),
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
