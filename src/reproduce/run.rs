//! The optimisation study (E1) as resolved, [`Reproduction`]: the arms, the
//! runs (one per preset), the seeds, and for `pdff paper` the rest of the
//! paper, the ablation, the sweep and "Where PDFF emerges";
//! [`reproduce`](crate::reproduce::reproduce) runs it. Plans
//! ([`crate::reproduce::plan`]) make it from a request.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::analysis::{Analyses, Replication, check_draws};
use crate::error::{Error, ParameterError, StoreError};
use crate::learn::paper_targets;
use crate::model::Morphology;
use crate::reproduce::ablate::{Ablated, Ablation};
use crate::reproduce::emergence::{Emerged, Emergence};
use crate::reproduce::sweep::{Sweep, Swept};
use crate::sim::Kinematics;
use crate::study::{
    ArmRecord, DEFAULT_SESSIONS_PER_TARGET, Difference, Mode, Preset, PresetRecord, PresetRun, SessionConfig,
    Shard, StudyConfig, StudyRecord,
};

/// The most seeds one replication may run.
pub const MAX_SEEDS: usize = 1000;
/// The E3 draws per target of the paper (and of `pdff paper`'s default).
pub const PAPER_DRAWS: usize = 100;
/// How many master seeds `pdff paper` replicates over by default.
pub const PAPER_SEEDS: u64 = 10;

/// What is run besides the E1 study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Extent {
    /// The optimisation study (E1) only: `pdff reproduce`.
    #[default]
    Study,
    /// The whole paper: E1, the analyses E2 and E3 with `draws` draws per
    /// target, the variance figure (DTW with Sakoe-Chiba `dtw_band`), the
    /// task figure and the PI^BB illustration: `pdff paper`.
    Paper {
        /// E3 draws per target.
        draws: usize,
        /// The DTW band of the variance figure (None: unconstrained).
        dtw_band: Option<usize>,
    },
}

impl Extent {
    /// The whole paper with its defaults: E3 with the paper's 100 draws per
    /// target, the variance figure's DTW unconstrained.
    pub fn paper() -> Self {
        Extent::Paper {
            draws: PAPER_DRAWS,
            dtw_band: None,
        }
    }

    /// Checks the E3 draws (between 1 and 100000), before any file is read.
    pub fn validate(&self) -> Result<(), ParameterError> {
        match *self {
            Extent::Study => Ok(()),
            Extent::Paper { draws, .. } => check_draws(draws),
        }
    }
}

/// One run of the study: a preset's configuration over all arms.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PlannedRun {
    /// Its label, which is also its folder: the preset, the switches, `dynamic`.
    pub label: String,
    /// The switches applied on top of the preset, as `name=preset`.
    pub switches: Vec<String>,
    /// The study configuration.
    pub config: StudyConfig,
    /// For a dynamic run, the index of the same study run kinematically.
    pub kinematic_twin: Option<usize>,
}

/// Everything `pdff reproduce` and `pdff paper` do: the arms, the runs,
/// the seeds, what runs beside the study, the folder and what may be done
/// with it. [`reproduce`](crate::reproduce::reproduce) runs it.
///
/// A plan makes it from a request ([`StudyPlan::resolve`],
/// [`PaperPlan::resolve`]: what the commands and Python run); for full
/// control, start from [`Reproduction::new`] and change the fields: every
/// field is public, and new ones come with defaults.
///
/// [`StudyPlan::resolve`]: crate::reproduce::plan::StudyPlan::resolve
/// [`PaperPlan::resolve`]: crate::reproduce::plan::PaperPlan::resolve
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Reproduction {
    /// The study alone, or the whole paper.
    pub extent: Extent,
    /// The arms, each with its name (file names and seeds derive from it).
    pub arms: Vec<(String, Morphology)>,
    /// The runs, in order.
    pub runs: Vec<PlannedRun>,
    /// The master seeds (at least one, each once, at most [`MAX_SEEDS`]):
    /// the first seed's study is the folder's own (also the seed of the
    /// analyses and the figures), every other seed's goes to
    /// `replication/seed_S/`, and `REPORT.md` says how often each published
    /// claim holds over them.
    ///
    /// [`MAX_SEEDS`]: crate::reproduce::MAX_SEEDS
    pub seeds: Vec<u64>,
    /// The output folder.
    pub out: PathBuf,
    /// Read sessions already stored in `out` instead of computing them.
    pub resume: bool,
    /// Replace a study of another configuration in `out`.
    pub force: bool,
    /// Put run times in `summary.json` and `REPORT.md` (off: byte-comparable outputs).
    pub timings: bool,
    /// Compute only this shard's sessions (and variants and arms) into
    /// `out`, which the shards share, and write no report; `None`: the
    /// whole study.
    pub shard: Option<Shard>,
    /// The factorial ablation to run after the study, its section added to
    /// `REPORT.md` (`pdff paper`).
    pub ablation: Option<Ablation>,
    /// The morphology sweep to run after the study, its section added to
    /// `REPORT.md` (`pdff paper`).
    pub sweep: Option<Sweep>,
    /// "Where PDFF emerges" to run after the sweep, its section added to
    /// `REPORT.md` (`pdff paper`; `--no-map` leaves it out).
    pub emergence: Option<Emergence>,
}

/// A preset's run label: the preset, each switch as `name-preset`, and `dynamic`.
fn run_label(preset: Preset, switches: &[(Difference, Preset)], dynamic: bool) -> String {
    std::iter::once(preset.name().to_string())
        .chain(switches.iter().map(|(d, p)| format!("{}-{}", d.name(), p.name())))
        .chain(dynamic.then(|| "dynamic".to_string()))
        .collect::<Vec<_>>()
        .join("_")
}

impl Reproduction {
    /// What `pdff reproduce` (or, with [`Extent::Paper`], `pdff paper`)
    /// runs with its defaults: both presets, the paper's 20 targets x 10
    /// sessions, seed 1, the closed-form forward kinematics, into `out`
    /// (not resumed, not forced, with run times, not sharded, nothing beside
    /// the study).
    pub fn new(extent: Extent, arms: Vec<(String, Morphology)>, out: impl Into<PathBuf>) -> Self {
        let runs = Self::plan(
            &Preset::ALL,
            &[],
            |p| SessionConfig {
                kinematics: Kinematics::Analytic,
                ..p.config()
            },
            &paper_targets(),
            DEFAULT_SESSIONS_PER_TARGET,
            1,
        );
        Self {
            extent,
            arms,
            runs,
            seeds: vec![1],
            out: out.into(),
            resume: false,
            force: false,
            timings: true,
            shard: None,
            ablation: None,
            sweep: None,
            emergence: None,
        }
    }

    /// The first master seed: the main study's, the analyses' and the figures'.
    pub fn seed(&self) -> u64 {
        self.seeds.first().copied().unwrap_or(1)
    }

    /// The forward kinematics of the analyses (E3): the first run's
    /// (every run has the same `--fk`), the closed form when there is none.
    pub fn kinematics(&self) -> Kinematics {
        self.runs
            .first()
            .map_or(Kinematics::Analytic, |run| run.config.session.kinematics)
    }

    /// The runs of `presets` with `switches` applied, each built by
    /// `session` from its preset, over `targets` (for reach 1) x
    /// `sessions_per_target` with master seed `seed`. A dynamic run is
    /// preceded by its kinematic twin (the same study with kinematic
    /// rollouts) so that the report can compare the two.
    pub fn plan(
        presets: &[Preset],
        switches: &[(Difference, Preset)],
        session: impl Fn(Preset) -> SessionConfig,
        targets: &[[f64; 2]],
        sessions_per_target: usize,
        seed: u64,
    ) -> Vec<PlannedRun> {
        let labels: Vec<String> = switches
            .iter()
            .map(|(d, p)| format!("{}={}", d.name(), p.name()))
            .collect();
        let mut runs = Vec::new();
        for &preset in presets {
            let config = StudyConfig {
                session: session(preset),
                targets: targets.to_vec(),
                sessions_per_target,
                seed,
            };
            let dynamic = matches!(config.session.mode, Mode::Dynamic(_));
            let kinematic_twin = if dynamic {
                let mut kinematic = config.clone();
                kinematic.session.mode = Mode::Kinematic;
                runs.push(PlannedRun {
                    label: run_label(preset, switches, false),
                    switches: labels.clone(),
                    config: kinematic,
                    kinematic_twin: None,
                });
                Some(runs.len() - 1)
            } else {
                None
            };
            runs.push(PlannedRun {
                label: run_label(preset, switches, dynamic),
                switches: labels.clone(),
                config,
                kinematic_twin,
            });
        }
        runs
    }

    /// Checks every run's configuration, the seeds, the E3 draws of the
    /// paper and the ablation's and sweep's studies before anything is
    /// computed.
    pub fn validate(&self) -> Result<(), Error> {
        self.extent.validate()?;
        check_seeds(&self.seeds)?;
        for r in &self.runs {
            r.config.validate()?;
        }
        if let Some(a) = &self.ablation {
            a.base.validate()?;
        }
        if let Some(s) = &self.sweep {
            s.config.validate()?;
        }
        Ok(())
    }

    /// The `study.json` this reproduction writes.
    pub(crate) fn record(&self) -> Result<StudyRecord, StoreError> {
        let command = match self.extent {
            Extent::Study => "reproduce",
            Extent::Paper { .. } => "paper",
        };
        let mut options = BTreeMap::new();
        if let Some(first) = self.runs.first() {
            options.insert("targets".to_string(), first.config.targets.len().to_string());
            options.insert(
                "sessions".to_string(),
                first.config.sessions_per_target.to_string(),
            );
        }
        if let Extent::Paper { draws, dtw_band } = self.extent {
            options.insert("draws".to_string(), draws.to_string());
            options.insert("dtw-band".to_string(), format!("{dtw_band:?}"));
        }
        Ok(StudyRecord::new(
            command,
            self.seed(),
            options,
            self.runs
                .iter()
                .map(|r| PresetRecord::new(&r.label, &r.config))
                .collect::<Result<_, _>>()?,
            self.arms
                .iter()
                .map(|(n, m)| ArmRecord::new(n, m))
                .collect::<Result<_, _>>()?,
        ))
    }

    /// The same reproduction with master seed `seed` alone (every run's
    /// too) into `out`.
    pub(crate) fn with_seed(&self, seed: u64, out: impl Into<PathBuf>) -> Self {
        let mut r = self.clone();
        r.seeds = vec![seed];
        r.out = out.into();
        for run in &mut r.runs {
            run.config.seed = seed;
        }
        r
    }

    /// Total number of sessions over all runs and arms, of one seed.
    pub fn sessions(&self) -> usize {
        self.runs
            .iter()
            .map(|r| r.config.targets.len() * r.config.sessions_per_target * self.arms.len())
            .sum()
    }

    /// Every session [`reproduce`](crate::reproduce::reproduce) will go
    /// through, computed or read: every
    /// seed's study, the ablation's and the sweep's, this shard's share of
    /// them (for progress bars).
    pub fn planned_sessions(&self) -> usize {
        let shard = self.shard.unwrap_or_else(Shard::whole);
        let study: usize = self
            .runs
            .iter()
            .map(|run| {
                self.arms.len() * shard.share(run.config.targets.len() * run.config.sessions_per_target)
            })
            .sum();
        self.seeds.len() * study
            + self.ablation.as_ref().map_or(0, |a| a.sessions(shard))
            + self.sweep.as_ref().map_or(0, |s| s.sessions(shard))
            + self.emergence.as_ref().map_or(0, |e| e.sessions(shard))
    }
}

/// What [`reproduce`](crate::reproduce::reproduce) did with a whole study.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Reproduced {
    /// Every run, with its studies.
    pub runs: Vec<PresetRun>,
    /// E2 and E3 (the paper only).
    pub analyses: Option<Analyses>,
    /// Sessions of the main seed read from the folder instead of computed.
    pub resumed: usize,
    /// Stored sessions that could not be used and were computed again, and
    /// why the first one could not.
    pub discarded: (usize, Option<String>),
    /// Wall time of the main seed's studies (s).
    pub seconds: f64,
    /// The report written.
    pub report: PathBuf,
    /// Its text.
    pub report_text: String,
    /// The replication over [`Reproduction::seeds`] (of one seed when
    /// there is one).
    pub replication: Replication,
    /// The ablation, when [`Reproduction::ablation`] asked for one.
    pub ablation: Option<Ablated>,
    /// The sweep, when [`Reproduction::sweep`] asked for one.
    pub sweep: Option<Swept>,
    /// "Where PDFF emerges", when [`Reproduction::emergence`] asked for it.
    pub emergence: Option<Emerged>,
}

/// Checks a replication's seeds: at least one, at most [`MAX_SEEDS`], each
/// once; the first and the others.
pub(crate) fn check_seeds(seeds: &[u64]) -> Result<(u64, &[u64]), Error> {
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
