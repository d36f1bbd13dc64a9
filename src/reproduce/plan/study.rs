//! The optimisation study over one or several seeds ([`StudyPlan`]) and
//! everything the paper runs ([`PaperPlan`]): what `pdff reproduce` and
//! `pdff paper` (and `pdff.reproduce`, `pdff.paper`) ask for.

use std::path::Path;
use std::time::Duration;

use crate::error::{Error, ParameterError, RequestError};
use crate::learn::spread_targets;
use crate::model::{Loader, Morphology};
use crate::observer::{Live, RerunSink};
use crate::reproduce::ablate::{Ablation, PAPER_ARMS};
use crate::reproduce::emergence::Emergence;
use crate::reproduce::outcome::Outcome;
use crate::reproduce::paper::reproduce;
use crate::reproduce::plan::request::{Arms, Folder, on_threads};
use crate::reproduce::run::{Extent, PAPER_DRAWS, PAPER_SEEDS, Reproduced, Reproduction};
use crate::reproduce::sweep::Sweep;
use crate::sim::Kinematics;
use crate::study::{DEFAULT_SESSIONS_PER_TARGET, Mode, Preset, SessionOptions, StudyConfig, StudyObserver};

/// The optimisation study (E1), `pdff reproduce`: every arm, `targets` of
/// the paper's targets x `sessions` sessions of every preset asked for,
/// over one or several master seeds.
///
/// ```no_run
/// use pdff::reproduce::plan::StudyPlan;
/// use pdff::study::Silent;
///
/// let mut plan = StudyPlan::default();
/// plan.targets = 4;
/// plan.session.updates = Some(30);
/// let done = plan.run(&Silent)?.complete().expect("not sharded");
/// println!("wrote {}", done.report.display());
/// # Ok::<(), pdff::error::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct StudyPlan {
    /// The arms (default: the paper's three).
    pub arms: Arms,
    /// How their URDF is read (joints, locks, tip, size limits).
    pub loader: Loader,
    /// The preset (`session.preset`; default: both, one after the other,
    /// or the paper's alone in dynamic mode) and what to change about it.
    /// The study's rollouts use the closed-form kinematics unless
    /// `session.kinematics` says otherwise.
    pub session: SessionOptions,
    /// How many of the paper's 20 targets, spread evenly over their list
    /// ([`spread_targets`]; default 20).
    pub targets: usize,
    /// Sessions per target (default 10).
    pub sessions: usize,
    /// The master seed (default 1): every session's seed derives from it,
    /// the arm, the target and the session.
    pub seed: u64,
    /// Replicate over these master seeds (the first is the main study's);
    /// default: `seed` alone.
    pub seeds: Option<Vec<u64>>,
    /// The folder.
    pub folder: Folder,
    /// Put run times in `summary.json` and `REPORT.md` (default; off: two
    /// runs' outputs compare byte for byte).
    pub timings: bool,
    /// Worker threads (0, the default: one per core). The results do not
    /// depend on it.
    pub threads: usize,
    /// Stream the assembled study to the rerun viewer.
    pub stream: Option<StreamPlan>,
}

impl Default for StudyPlan {
    fn default() -> Self {
        Self {
            arms: Arms::Paper,
            loader: Loader::default(),
            session: SessionOptions::default(),
            targets: 20,
            sessions: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
            seeds: None,
            folder: Folder::default(),
            timings: true,
            threads: 0,
            stream: None,
        }
    }
}

/// A study streamed to the rerun viewer once it is assembled: where to,
/// which session beside the curves, and how long a viewer gets to take it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct StreamPlan {
    /// Where the stream goes.
    pub sink: RerunSink,
    /// The session streamed for every arm and preset, as (target, session),
    /// 1-based (default (1, 1)).
    pub session: [usize; 2],
    /// Seconds a viewer gets at the end to take the whole recording before
    /// it is saved to a file instead (default 5; at most a day).
    pub timeout: f64,
}

impl StreamPlan {
    /// A stream to `sink` of the first session, with the default timeout.
    pub fn new(sink: RerunSink) -> Self {
        Self {
            sink,
            session: [1, 1],
            timeout: 5.0,
        }
    }

    /// Checks the timeout.
    pub fn timeout(&self) -> Result<Duration, ParameterError> {
        let t = self.timeout;
        if t.is_finite() && t > 0.0 && t <= 86_400.0 {
            Ok(Duration::from_secs_f64(t))
        } else {
            Err(ParameterError::new(
                "rerun_timeout",
                t,
                "must be a number of seconds > 0 and at most 86400",
            ))
        }
    }

    /// Opens the stream named `name`, falling back to the file `fallback`
    /// when no viewer takes it (`None` when the sink is off).
    pub fn open(&self, name: &str, fallback: &Path) -> Result<Option<Live>, Error> {
        let timeout = self.timeout()?;
        let live = Live::open(&self.sink, name, fallback)?;
        Ok(live.map(|l| l.with_timeout(timeout)))
    }

    /// Checks the session streamed against a study of `targets` x `sessions`.
    fn check(&self, targets: usize, sessions: usize) -> Result<(), ParameterError> {
        self.timeout()?;
        let [t, s] = self.session;
        if !(1..=targets).contains(&t) || !(1..=sessions).contains(&s) {
            return Err(ParameterError::new(
                "rerun_session",
                format!("{t},{s}"),
                "give TARGET,SESSION from 1, TARGET at most the study's targets and SESSION at most its sessions per target",
            ));
        }
        Ok(())
    }
}

impl StudyPlan {
    /// The master seeds: `seeds`, else `seed` alone.
    fn master_seeds(&self, default_count: u64) -> Vec<u64> {
        match &self.seeds {
            Some(s) => s.clone(),
            None => (self.seed..self.seed.saturating_add(default_count)).collect(),
        }
    }

    /// The presets: the one asked for, else both in kinematic mode and the
    /// paper's alone in dynamic mode (one preset is the 1.2 million
    /// rollouts of the study).
    fn presets(&self) -> Vec<Preset> {
        match self.session.preset {
            Some(p) => vec![p],
            None if self.session.is_dynamic() => vec![Preset::Paper],
            None => Preset::ALL.to_vec(),
        }
    }

    /// The study this plan asks for, of `extent`, with `default_seeds`
    /// master seeds from `seed` unless `seeds` are given.
    fn reproduction(&self, extent: Extent, default_seeds: u64) -> Result<Reproduction, Error> {
        extent.validate()?;
        let targets = spread_targets(self.targets)?;
        let mode = self.session.dynamics.mode()?;
        let arms = self.arms.resolve(&self.loader)?;
        let mut r = Reproduction::new(extent, arms, &self.folder.out);
        r.runs = Reproduction::plan(
            &self.presets(),
            &self.session.switches,
            |p| {
                self.session
                    .config_unchecked(p, Kinematics::Analytic, mode.clone())
            },
            &targets,
            self.sessions,
            self.seed,
        );
        r.seeds = self.master_seeds(default_seeds);
        r.resume = self.folder.resume;
        r.force = self.folder.force;
        r.timings = self.timings;
        r.shard = self.folder.shard;
        Ok(r)
    }

    /// Checks the stream asked for against the study (after the study's
    /// own checks, which name its sizes first).
    fn check_stream(&self) -> Result<(), Error> {
        let Some(stream) = &self.stream else {
            return Ok(());
        };
        if self.folder.shard.is_some() && stream.sink.is_on() {
            return Err(RequestError::Exclusive {
                first: "rerun",
                second: "shard",
                why: "the stream shows the assembled study: give it to the final run (`resume`), not to a shard",
            }
            .into());
        }
        Ok(stream.check(self.targets, self.sessions)?)
    }

    /// The study this plan asks for, checked: its arms loaded and named,
    /// its targets chosen, its runs configured, nothing computed yet.
    pub fn resolve(&self) -> Result<Reproduction, Error> {
        let r = self.reproduction(Extent::Study, 1)?;
        r.validate()?;
        self.check_stream()?;
        Ok(r)
    }

    /// Resolves and runs the study on `threads` worker threads.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Reproduced>, Error> {
        let r = self.resolve()?;
        on_threads(self.threads, || reproduce(&r, observer))
    }
}

/// Everything the paper runs, `pdff paper`: the optimisation study of
/// [`StudyPlan`] replicated over ten seeds with the paper's remaining
/// analyses and figures (E2, E3, the variance, the task, the PI^BB
/// illustration), then the factorial ablation, the morphology sweep and
/// "Where PDFF emerges" (the morphology map and the optimizers compared),
/// each of which can be left out.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PaperPlan {
    /// The study (default: [`StudyPlan::default`], over the ten master
    /// seeds from `seed` unless `seeds` are given).
    pub study: StudyPlan,
    /// E3 draws per target (default: the paper's 100).
    pub draws: usize,
    /// The Sakoe-Chiba band (in updates) of the variance figure's DTW
    /// alignment (default: none).
    pub dtw_band: Option<usize>,
    /// Run the factorial ablation (default; it needs the paper's three
    /// arms and kinematic sessions, else it is left out with a notice).
    pub ablation: bool,
    /// Run the morphology sweep (default).
    pub sweep: bool,
    /// Run "Where PDFF emerges" (default; it needs the paper's three arms).
    pub map: bool,
}

impl Default for PaperPlan {
    fn default() -> Self {
        Self {
            study: StudyPlan::default(),
            draws: PAPER_DRAWS,
            dtw_band: None,
            ablation: true,
            sweep: true,
            map: true,
        }
    }
}

impl PaperPlan {
    /// Everything this plan asks for, checked, nothing computed yet; what
    /// is left out (the ablation or the map without the paper's arms or in
    /// a dynamic study) is said to `observer` as a notice.
    pub fn resolve(&self, observer: &dyn StudyObserver) -> Result<Reproduction, Error> {
        let s = &self.study;
        let extent = Extent::Paper {
            draws: self.draws,
            dtw_band: self.dtw_band,
        };
        if self.map && s.session.optimizer.is_some() {
            return Err(RequestError::SetByStudy {
                study: "the paper's \"Where PDFF emerges\", which compares the optimizers,",
                parameter: "optimizer",
                why: "leave out `optimizer`, or leave out the map (`map`)",
            }
            .into());
        }
        let mut r = s.reproduction(extent, PAPER_SEEDS)?;
        let paper_arms: Vec<(String, Morphology)> = r
            .arms
            .iter()
            .filter(|(n, _)| PAPER_ARMS.contains(&n.as_str()))
            .cloned()
            .collect();
        let all_three = paper_arms.len() == PAPER_ARMS.len();
        let first = r
            .runs
            .first()
            .map_or_else(StudyConfig::default, |run| run.config.clone());
        let kinematic = |preset: Preset| {
            s.session
                .config_unchecked(preset, Kinematics::Analytic, Mode::Kinematic)
        };
        if self.ablation {
            if !all_three {
                observer.notice(
                    "the ablation needs the paper's three arms (human, equidistant, inverted_human); left out",
                );
            } else if s.session.is_dynamic() {
                observer.notice("the ablation runs kinematic studies only (this study is dynamic); left out");
            } else {
                let base = StudyConfig::new(
                    kinematic(Preset::Paper),
                    first.targets.clone(),
                    first.sessions_per_target,
                    s.seed,
                );
                r.ablation = Some(Ablation::new(paper_arms.clone(), base, &s.folder.out));
            }
        }
        if self.sweep || self.map {
            // The sweep's and the map's arms are studied alike: the 2013
            // preset, the paper's study size, kinematically.
            let family = StudyConfig::new(
                kinematic(Preset::Matlab2013),
                spread_targets(20)?,
                DEFAULT_SESSIONS_PER_TARGET,
                s.seed,
            );
            if self.sweep {
                r.sweep = Some(Sweep::new(paper_arms.clone(), family.clone(), &s.folder.out));
            }
            if self.map {
                if all_three {
                    r.emergence = Some(Emergence::new(paper_arms, family, &s.folder.out));
                } else {
                    observer.notice(
                        "\"Where PDFF emerges\" compares optimizers on the paper's three arms (human, equidistant, inverted_human); left out",
                    );
                }
            }
        }
        r.validate()?;
        s.check_stream()?;
        Ok(r)
    }

    /// Resolves and runs everything on the study's worker threads.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Reproduced>, Error> {
        let r = self.resolve(observer)?;
        on_threads(self.study.threads, || reproduce(&r, observer))
    }
}
