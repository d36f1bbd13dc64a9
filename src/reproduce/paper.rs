//! Everything a [`Reproduction`] asks for, as one call ([`reproduce`]):
//! every seed's study, then the ablation, the sweep and "Where PDFF
//! emerges", each with its section in `REPORT.md`, or one shard's share of
//! all of it. Each part runs through the one engine (`engine.rs`).

use crate::analysis::{Analyses, ArmCurves, SeedRun, replicate};
use crate::error::Error;
use crate::output::robustness::replication_markdown;
use crate::output::write_result;
use crate::reproduce::emergence::emergence_after_map;
use crate::reproduce::engine::{self, RunOptions};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::reproduce::run::{Extent, Reproduced, Reproduction, check_seeds};
use crate::reproduce::seed_study::SeedStudy;
use crate::study::StudyObserver;

/// Runs `r` on the current rayon pool.
///
/// The whole study ([`Reproduction::shard`] `None`), seed by seed: records
/// the study in its folder (refusing a folder of another study unless
/// forced), runs every run's study of every arm, storing each session as it
/// finishes (so an interrupted run can be resumed), and writes the curves,
/// sessions, figures, `summary.json` and `REPORT.md` (with the paper: E2,
/// E3 and the remaining figures); the other seeds' studies into
/// `replication/seed_S/`, the replication's section into `REPORT.md` and
/// `replication.json`; then the ablation, the sweep and "Where PDFF
/// emerges", if asked for, each into its folder with its section added to
/// `REPORT.md`.
///
/// A shard computes (or, resuming, reads) only its share of every seed's
/// sessions and of the ablation's, sweep's and map's pieces, into the
/// folders the whole run uses, and writes no report: see [`Outcome`].
///
/// `observer` sees every session; when it stops the study
/// ([`StudyObserver::proceed`]), `reproduce` returns
/// [`Error::Interrupted`] and what is stored stays for a resumed run.
pub fn reproduce(r: &Reproduction, observer: &dyn StudyObserver) -> Result<Outcome<Reproduced>, Error> {
    r.validate()?;
    let options = RunOptions {
        resume: r.resume,
        force: r.force,
        shard: r.shard,
    };
    let mut report = ShardReport::new(r.shard);
    let (first, rest) = check_seeds(&r.seeds)?;
    let draws = match r.extent {
        Extent::Paper { draws, .. } => draws,
        Extent::Study => REPLICATION_DRAWS,
    };
    let main_study = r.with_seed(first, &r.out);
    let main = report.take(
        SESSIONS,
        engine::run(&SeedStudy { r: &main_study }, &options, observer)?,
    );
    let mut seed_runs = Vec::with_capacity(r.seeds.len());
    if let Some(done) = &main {
        seed_runs.push(seed_run(done, &main_study, draws)?);
    }
    for &seed in rest {
        let mut other = r.with_seed(seed, r.out.join("replication").join(format!("seed_{seed}")));
        other.extent = Extent::Study;
        let ran = engine::run(&SeedStudy { r: &other }, &options, observer)?;
        if let Some(done) = report.take(SESSIONS, ran) {
            seed_runs.push(seed_run(&done, &other, draws)?);
        }
    }
    let ablated = match &r.ablation {
        Some(a) => report.take("ablation variants", engine::run(a, &options, observer)?),
        None => None,
    };
    let swept = match &r.sweep {
        Some(s) => report.take("sweep arms", engine::run(s, &options, observer)?),
        None => None,
    };
    let mapped = match &r.emergence {
        Some(e) => report.take("map arms", engine::run(&e.map, &options, observer)?),
        None => None,
    };
    let Some(mut done) = main else {
        return Ok(Outcome::Shard(report));
    };
    let replication = replicate(&seed_runs)?;
    if r.seeds.len() > 1 {
        done.report_text.push('\n');
        done.report_text.push_str(&replication_markdown(&replication));
        write_result(&done.report, &done.report_text)?;
    }
    let json = serde_json::to_string_pretty(&replication).map_err(crate::error::OutputError::from)? + "\n";
    write_result(&r.out.join("replication.json"), &json)?;
    done.replication = replication;
    let mut extra = String::new();
    if let Some(ablated) = ablated {
        extra.push('\n');
        extra.push_str(&ablated.markdown);
        done.ablation = Some(ablated);
    }
    if let Some(swept) = swept {
        extra.push('\n');
        extra.push_str(&swept.markdown);
        done.sweep = Some(swept);
    }
    if let (Some(e), Some(map)) = (&r.emergence, mapped) {
        let emerged = emergence_after_map(e, map, done.sweep.as_ref(), observer)?;
        extra.push('\n');
        extra.push_str(&emerged.markdown);
        done.emergence = Some(emerged);
    }
    if matches!(r.extent, Extent::Paper { .. }) {
        extra.push('\n');
        extra.push_str(&later_studies(&r.out));
    }
    if !extra.is_empty() {
        done.report_text.push_str(&extra);
        write_result(&done.report, &done.report_text)?;
    }
    Ok(Outcome::Complete(done))
}

/// The sections of the studies `pdff paper` leaves to their own commands
/// (the mechanism study, the robots study): each one's text when it was
/// run into the same folder, else the command that adds it.
fn later_studies(out: &std::path::Path) -> String {
    let mut s = String::new();
    for (folder, file, command, what) in [
        (
            "mechanism",
            "MECHANISM.md",
            "pdff mechanism",
            "why PDFF emerges (the covariance update's centre and learning rate)",
        ),
        (
            "robots",
            "ROBOTS.md",
            "pdff robots",
            "real physics on real robots (each robot kinematic and dynamic under gravity)",
        ),
    ] {
        match std::fs::read_to_string(out.join(folder).join(file)) {
            Ok(text) => {
                s.push_str(&text);
                s.push('\n');
            }
            Err(_) => s.push_str(&format!(
                "The study of {what} is not in this folder: run `{command}` into it, and a later `pdff paper` into the same folder includes its section here.\n\n"
            )),
        }
    }
    s
}

/// What the optimisation study's pieces are, in a shard's report.
const SESSIONS: &str = "sessions";

/// E3 draws per target of each seed's interaction analysis when the
/// reproduction does not run E3 itself (the paper's 100).
const REPLICATION_DRAWS: usize = 100;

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
