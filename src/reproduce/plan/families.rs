//! The studies of many arms or many variants: the factorial ablation
//! ([`AblationPlan`]), the morphology sweep ([`SweepPlan`]) and the
//! morphology map ([`MapPlan`]). Each is kinematic, each arm's study the
//! same, and each stores its pieces so that it shards and resumes.

use crate::analysis::freeing::FreeingRule;
use crate::error::{Error, RequestError};
use crate::learn::spread_targets;
use crate::model::Loader;
use crate::reproduce::ablate::{Ablated, Ablation, ablate};
use crate::reproduce::map::{Map, Mapped, map};
use crate::reproduce::outcome::Outcome;
use crate::reproduce::plan::request::{Arms, Folder, on_threads};
use crate::reproduce::sweep::{Sweep, Swept, sweep};
use crate::sim::Kinematics;
use crate::study::{
    DEFAULT_SESSIONS_PER_TARGET, Mode, Preset, SessionConfig, SessionOptions, StudyConfig, StudyObserver,
};

/// The kinematic session of `preset` that `options` describe; `study`
/// names the study in the refusal of dynamic mode.
pub(super) fn kinematic(
    options: &SessionOptions,
    preset: Preset,
    study: &'static str,
) -> Result<SessionConfig, Error> {
    if options.is_dynamic() {
        return Err(RequestError::KinematicOnly { study }.into());
    }
    // Refuses dynamic-only options without dynamic mode.
    options.dynamics.mode()?;
    Ok(options.config_unchecked(preset, Kinematics::Analytic, Mode::Kinematic))
}

/// The factorial ablation, `pdff ablate`: all 128 combinations of the seven
/// switches between the paper's text and the authors' 2013 code, each a
/// study of the paper's three arms with the same seeds.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct AblationPlan {
    /// The paper's three arms (default: as built into pdff; files must be
    /// named `human`, `equidistant` and `inverted_human`).
    pub arms: Arms,
    /// The numbers every variant's sessions share; the ablation sets the
    /// preset and the switches itself, and runs PI^BB kinematically.
    pub session: SessionOptions,
    /// How many of the paper's 20 targets (default 20).
    pub targets: usize,
    /// Sessions per target (default 10).
    pub sessions: usize,
    /// The master seed, the same for every variant (default 1).
    pub seed: u64,
    /// How many of the best variants the ranking shows (default 10).
    pub shown: usize,
    /// The folder (the ablation writes `OUT/ablation/`).
    pub folder: Folder,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

impl Default for AblationPlan {
    fn default() -> Self {
        Self {
            arms: Arms::Paper,
            session: SessionOptions::default(),
            targets: 20,
            sessions: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
            shown: 10,
            folder: Folder::default(),
            threads: 0,
        }
    }
}

impl AblationPlan {
    /// The ablation this plan asks for, checked, nothing computed yet.
    pub fn resolve(&self) -> Result<Ablation, Error> {
        const STUDY: &str = "the ablation";
        let o = &self.session;
        if o.preset.is_some() || !o.switches.is_empty() {
            return Err(RequestError::SetByStudy {
                study: STUDY,
                parameter: if o.preset.is_some() { "preset" } else { "switches" },
                why: "every variant sets its preset's switches: leave the preset and the switches out",
            }
            .into());
        }
        if o.optimizer.is_some() {
            return Err(RequestError::SetByStudy {
                study: STUDY,
                parameter: "optimizer",
                why: "its switches are PI^BB's: leave the optimizer out",
            }
            .into());
        }
        let session = kinematic(o, Preset::Paper, STUDY)?;
        let targets = spread_targets(self.targets)?;
        let arms = self.arms.resolve(&Loader::default())?;
        let mut a = Ablation::new(
            arms,
            StudyConfig::new(session, targets, self.sessions, self.seed),
            &self.folder.out,
        );
        a.resume = self.folder.resume;
        a.force = self.folder.force;
        a.shard = self.folder.shard;
        a.shown = self.shown;
        a.base.validate()?;
        Ok(a)
    }

    /// Resolves and runs the ablation.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Ablated>, Error> {
        let a = self.resolve()?;
        on_threads(self.threads, || ablate(&a, observer))
    }
}

/// The morphology sweep, `pdff sweep`: six-link arms with lengths
/// proportional to `r^i`, from the human-like (`r < 1`) through the
/// equidistant (`r = 1`) to the inverted (`r > 1`), each studied alike,
/// beside marked arms.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SweepPlan {
    /// The smallest link ratio (default 0.5).
    pub from: f64,
    /// The largest link ratio (default 2).
    pub to: f64,
    /// How many ratios, evenly spaced in `log r` (default 9).
    pub steps: usize,
    /// The arms studied beside the family and marked in the figure
    /// (default: the paper's three; `Arms::Files(vec![])`: none).
    pub marks: Arms,
    /// Every arm's sessions (preset default: matlab2013, the choices that
    /// reproduce the paper's figures); kinematic.
    pub session: SessionOptions,
    /// How many of the paper's targets each arm's study uses (default 20).
    pub targets: usize,
    /// Sessions per target (default 10).
    pub sessions: usize,
    /// The master seed (default 1).
    pub seed: u64,
    /// The folder (the sweep writes `OUT/sweep/`).
    pub folder: Folder,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

impl Default for SweepPlan {
    fn default() -> Self {
        Self {
            from: Sweep::FROM,
            to: Sweep::TO,
            steps: Sweep::STEPS,
            marks: Arms::Paper,
            session: SessionOptions::default(),
            targets: 20,
            sessions: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
            folder: Folder::default(),
            threads: 0,
        }
    }
}

impl SweepPlan {
    /// The sweep this plan asks for, checked, nothing computed yet.
    pub fn resolve(&self) -> Result<Sweep, Error> {
        let session = kinematic(
            &self.session,
            self.session.preset_or(Preset::Matlab2013),
            "the sweep",
        )?;
        let config = StudyConfig::new(session, spread_targets(self.targets)?, self.sessions, self.seed);
        let marks = self.marks.resolve(&Loader::default())?;
        let mut s =
            Sweep::new(marks, config, &self.folder.out).with_ratios(self.from, self.to, self.steps)?;
        s.resume = self.folder.resume;
        s.force = self.folder.force;
        s.shard = self.folder.shard;
        s.config.validate()?;
        Ok(s)
    }

    /// Resolves and runs the sweep.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Swept>, Error> {
        let s = self.resolve()?;
        on_threads(self.threads, || sweep(&s, observer))
    }
}

/// The morphology map, `pdff map`: planar arms over the link ratio `r`
/// (lengths proportional to `r^i`) and the number of joints, each studied
/// alike; per cell the freeing index with its interval.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct MapPlan {
    /// The smallest link ratio (default 0.5).
    pub from: f64,
    /// The largest link ratio (default 2).
    pub to: f64,
    /// How many ratios, evenly spaced in `log r` (default 9).
    pub steps: usize,
    /// The fewest joints (default 3).
    pub min_joints: usize,
    /// The most joints (default 10, at most 20).
    pub max_joints: usize,
    /// A joint is freed when its share of the exploration stays above
    /// `margin` x 1/n for `hold` updates in a row (default 1.5 and 5).
    pub margin: f64,
    /// See `margin`.
    pub hold: usize,
    /// Every arm's sessions (preset default: matlab2013); kinematic.
    pub session: SessionOptions,
    /// How many of the paper's targets each arm's study uses (default 20).
    pub targets: usize,
    /// Sessions per target (default 10).
    pub sessions: usize,
    /// The master seed (default 1).
    pub seed: u64,
    /// The folder (the map writes `OUT/map/`).
    pub folder: Folder,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

impl Default for MapPlan {
    fn default() -> Self {
        let rule = FreeingRule::default();
        Self {
            from: Map::FROM,
            to: Map::TO,
            steps: Map::STEPS,
            min_joints: *Map::JOINTS.start(),
            max_joints: *Map::JOINTS.end(),
            margin: rule.margin,
            hold: rule.hold,
            session: SessionOptions::default(),
            targets: 20,
            sessions: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
            folder: Folder::default(),
            threads: 0,
        }
    }
}

impl MapPlan {
    /// The map this plan asks for, checked, nothing computed yet.
    pub fn resolve(&self) -> Result<Map, Error> {
        let session = kinematic(
            &self.session,
            self.session.preset_or(Preset::Matlab2013),
            "the map",
        )?;
        let config = StudyConfig::new(session, spread_targets(self.targets)?, self.sessions, self.seed);
        let mut m = Map::new(config, &self.folder.out)
            .with_ratios(self.from, self.to, self.steps)?
            .with_joints(self.min_joints, self.max_joints)?;
        m.rule = FreeingRule::new(self.margin, self.hold)?;
        m.resume = self.folder.resume;
        m.force = self.folder.force;
        m.shard = self.folder.shard;
        m.config.validate()?;
        Ok(m)
    }

    /// Resolves and runs the map.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Mapped>, Error> {
        let m = self.resolve()?;
        on_threads(self.threads, || map(&m, observer))
    }
}
