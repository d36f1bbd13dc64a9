//! Everything a [`Reproduction`] asks for, as one call ([`reproduce`]):
//! every seed's study, then the ablation and the sweep, each with its
//! section in `REPORT.md`, or one shard's share of all of it; and what
//! `pdff paper` runs beside the study ([`Reproduction::paper`],
//! [`Ablation::beside`], [`Sweep::beside`], [`Emergence::beside`]).

use std::path::PathBuf;

use crate::error::Error;
use crate::learn::paper_targets;
use crate::model::Morphology;
use crate::output::write_result;
use crate::reproduce::ablate::{Ablation, PAPER_ARMS, ablate_all, ablate_shard};
use crate::reproduce::emergence::{Emergence, emergence_all, emergence_shard};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::reproduce::replicate::{seeds_all, seeds_shard};
use crate::reproduce::run::{Extent, PAPER_SEEDS, Reproduced, Reproduction};
use crate::reproduce::sweep::{Sweep, sweep_all, sweep_shard};
use crate::sim::Kinematics;
use crate::study::{DEFAULT_SESSIONS_PER_TARGET, Mode, Preset, SessionConfig, StudyConfig, StudyObserver};

impl Reproduction {
    /// Everything `pdff paper` runs with its defaults, into `out`: the
    /// whole paper ([`Extent::paper`]) for both presets, replicated over
    /// seeds 1 to 10, then the factorial ablation (when `arms` holds the
    /// paper's three, by name) and the morphology sweep beside the paper's
    /// arms (the 2013 preset, the paper's study size per arm).
    pub fn paper(arms: Vec<(String, Morphology)>, out: impl Into<PathBuf>) -> Self {
        let mut r = Self::new(Extent::paper(), arms, out);
        r.seeds = (1..=PAPER_SEEDS).collect();
        let analytic = |preset: Preset| {
            let mut c = preset.config();
            c.kinematics = Kinematics::Analytic;
            c
        };
        r.ablation = Ablation::beside(&r, analytic(Preset::Paper), 1).ok();
        let family = StudyConfig::new(
            analytic(Preset::Matlab2013),
            paper_targets(),
            DEFAULT_SESSIONS_PER_TARGET,
            1,
        );
        r.sweep = Some(Sweep::beside(&r, family.clone()));
        r.emergence = Emergence::beside(&r, family).ok();
        r
    }
}

/// `r`'s arms that are the paper's (by name), as many as it has.
fn paper_marks(r: &Reproduction) -> Vec<(String, Morphology)> {
    r.arms
        .iter()
        .filter(|(n, _)| PAPER_ARMS.contains(&n.as_str()))
        .cloned()
        .collect()
}

/// `r`'s arms that are the paper's (by name), if it has all three.
fn paper_arms(r: &Reproduction) -> Option<Vec<(String, Morphology)>> {
    let arms = paper_marks(r);
    (arms.len() == PAPER_ARMS.len()).then_some(arms)
}

impl Ablation {
    /// The ablation `pdff paper` runs beside the reproduction `r`: the
    /// paper's three arms of `r`, its first run's targets and sessions per
    /// target, sessions configured as `session` (its switches are set per
    /// variant), master seed `seed`, `r`'s folder, resumption and force. `Err`
    /// says why there is none: `r` lacks one of the paper's arms, or its
    /// study is dynamic (the ablation is kinematic).
    pub fn beside(r: &Reproduction, session: SessionConfig, seed: u64) -> Result<Self, &'static str> {
        let arms = paper_arms(r)
            .ok_or("the ablation needs the paper's three arms (human, equidistant, inverted_human)")?;
        if r.runs
            .iter()
            .any(|run| matches!(run.config.session.mode, Mode::Dynamic(_)))
        {
            return Err("the ablation runs kinematic studies only (this study is dynamic)");
        }
        let study = r
            .runs
            .first()
            .map_or_else(StudyConfig::default, |run| run.config.clone());
        let (targets, sessions) = (study.targets, study.sessions_per_target);
        let mut a = Self::new(arms, StudyConfig::new(session, targets, sessions, seed), &r.out);
        a.resume = r.resume;
        a.force = r.force;
        Ok(a)
    }
}

impl Sweep {
    /// The sweep `pdff paper` runs beside the reproduction `r`: the default
    /// family beside `r`'s arms that are the paper's (by name: `human`,
    /// `equidistant`, `inverted_human`), every arm studied with `config`,
    /// in `r`'s folder, resumed and forced as `r` is.
    pub fn beside(r: &Reproduction, config: StudyConfig) -> Self {
        let mut s = Self::new(paper_marks(r), config, &r.out);
        s.resume = r.resume;
        s.force = r.force;
        s
    }
}

impl Emergence {
    /// The section `pdff paper` runs beside the reproduction `r`: the
    /// default map and the five optimizers on `r`'s paper arms, every arm
    /// studied with `config`, in `r`'s folder, resumed and forced as `r` is. `Err`
    /// says why there is none: `r` lacks one of the paper's arms.
    pub fn beside(r: &Reproduction, config: StudyConfig) -> Result<Self, &'static str> {
        let arms = paper_arms(r).ok_or(
            "\"Where PDFF emerges\" compares optimizers on the paper's three arms (human, equidistant, inverted_human)",
        )?;
        let mut e = Self::new(arms, config, &r.out);
        e.map.resume = r.resume;
        e.map.force = r.force;
        Ok(e)
    }
}

/// Runs `r` on the current rayon pool.
///
/// The whole study ([`Reproduction::shard`] `None`), seed by seed: records
/// the study in its folder (refusing a folder of another study unless
/// forced), runs every run's study of every arm, storing each session as it
/// finishes (so an interrupted run can be resumed), and writes the curves,
/// sessions, figures, `summary.json` and `REPORT.md` (with the paper: E2,
/// E3 and the remaining figures); the other seeds' studies into
/// `replication/seed_S/`, the replication's section into `REPORT.md` and
/// `replication.json`; then the ablation and the sweep, if asked for, each
/// into its folder with its section added to `REPORT.md`.
///
/// A shard computes (or, resuming, reads) only its share of every seed's
/// sessions and of the ablation's and sweep's pieces, into the folders the
/// whole run uses, and writes no report: see [`Outcome`].
///
/// `observer` sees every session; when it stops the study
/// ([`StudyObserver::proceed`]), `reproduce` returns
/// [`Error::Interrupted`] and what is stored stays for a resumed run.
pub fn reproduce(r: &Reproduction, observer: &dyn StudyObserver) -> Result<Outcome<Reproduced>, Error> {
    r.validate()?;
    if let Some(shard) = r.shard {
        let mut report = ShardReport::new(shard);
        report.sessions = seeds_shard(r, shard, observer)?;
        if let Some(a) = &r.ablation {
            report.variants = Some(ablate_shard(a, shard, observer)?);
        }
        if let Some(s) = &r.sweep {
            report.arms = Some(sweep_shard(s, shard, observer)?);
        }
        if let Some(e) = &r.emergence {
            report.map_arms = Some(emergence_shard(e, shard, observer)?);
        }
        return Ok(Outcome::Shard(report));
    }
    let mut done = seeds_all(r, observer)?;
    let mut extra = String::new();
    if let Some(a) = &r.ablation {
        let ablated = ablate_all(a, observer)?;
        extra.push('\n');
        extra.push_str(&ablated.markdown);
        done.ablation = Some(ablated);
    }
    if let Some(s) = &r.sweep {
        let swept = sweep_all(s, observer)?;
        extra.push('\n');
        extra.push_str(&swept.markdown);
        done.sweep = Some(swept);
    }
    if let Some(e) = &r.emergence {
        let emerged = emergence_all(e, done.sweep.as_ref(), observer)?;
        extra.push('\n');
        extra.push_str(&emerged.markdown);
        done.emergence = Some(emerged);
    }
    if !extra.is_empty() {
        done.report_text.push_str(&extra);
        write_result(&done.report, &done.report_text)?;
    }
    Ok(Outcome::Complete(done))
}
