//! The studies of why PDFF emerges and whether it survives physics: the
//! covariance update's factorial study ([`MechanismPlan`], `pdff
//! mechanism`) and the robots kinematic and dynamic ([`RobotsPlan`], `pdff
//! robots`).

use crate::analysis::covariance::Cell;
use crate::analysis::freeing::FreeingRule;
use crate::error::{Error, RequestError};
use crate::learn::spread_targets;
use crate::model::{ExampleRobot, Loader};
use crate::reproduce::mechanism::{Mechanised, Mechanism, mechanism};
use crate::reproduce::outcome::Outcome;
use crate::reproduce::plan::families::kinematic;
use crate::reproduce::plan::request::{Arms, Folder, on_threads};
use crate::reproduce::robots::{Robots, RobotsStudied, StudiedRobot, robots};
use crate::sim::Kinematics;
use crate::study::{
    DEFAULT_SESSIONS_PER_TARGET, DynamicsOptions, Preset, SessionOptions, StudyConfig, StudyObserver,
};

/// The mechanism study, `pdff mechanism`: on the paper's arms with both
/// presets, the covariance update's centre (old or new mean) crossed with
/// its learning rate (1, 0.5, 0.1 and CMA-ES's `c_μ`), beside CMA-ES with
/// per-joint blocks and its rank-μ rate at 1 (step size fixed and
/// adapted) and the fixed-σ control; every cell the same targets and
/// session seeds.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct MechanismPlan {
    /// The arms (default: the paper's three, built into pdff).
    pub arms: Arms,
    /// The presets (default: both; `options.preset` picks one).
    pub presets: Vec<Preset>,
    /// The numbers every cell's sessions share; the cells set the
    /// covariance update and the optimizer themselves; kinematic.
    pub session: SessionOptions,
    /// How many of the paper's 20 targets (default 20).
    pub targets: usize,
    /// Sessions per target (default 10).
    pub sessions: usize,
    /// The master seed (default 1).
    pub seed: u64,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The folder (the study writes `OUT/mechanism/`).
    pub folder: Folder,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

impl Default for MechanismPlan {
    fn default() -> Self {
        Self {
            arms: Arms::Paper,
            presets: Preset::ALL.to_vec(),
            session: SessionOptions::default(),
            targets: 20,
            sessions: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
            rule: FreeingRule::default(),
            folder: Folder::default(),
            threads: 0,
        }
    }
}

impl MechanismPlan {
    /// The study this plan asks for, checked, nothing computed yet.
    pub fn resolve(&self) -> Result<Mechanism, Error> {
        const STUDY: &str = "the mechanism study";
        if self.session.optimizer.is_some() {
            return Err(RequestError::SetByStudy {
                study: STUDY,
                parameter: "optimizer",
                why: "every cell sets its own optimizer and covariance update: leave the optimizer out",
            }
            .into());
        }
        self.rule.validate()?;
        let presets: Vec<Preset> = match self.session.preset {
            Some(p) => vec![p],
            None => self.presets.clone(),
        };
        let targets = spread_targets(self.targets)?;
        let runs = presets
            .iter()
            .map(|&p| {
                let session = kinematic(&self.session, p, STUDY)?;
                let config = StudyConfig::new(session, targets.clone(), self.sessions, self.seed);
                config.validate()?;
                Ok((p.name().to_string(), config))
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let arms = self.arms.resolve(&Loader::default())?;
        Ok(Mechanism {
            arms,
            presets: runs,
            cells: Cell::all(),
            rule: self.rule,
            out: self.folder.out.clone(),
            resume: self.folder.resume,
            force: self.folder.force,
            shard: self.folder.shard,
        })
    }

    /// Resolves and runs the study.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<Mechanised>, Error> {
        let m = self.resolve()?;
        on_threads(self.threads, || mechanism(&m, observer))
    }
}

/// The robots study, `pdff robots`: the example robots (UR-like, Panda-like
/// and iiwa-like sub-chains, acrobot, rrbot, double pendulum) and the
/// paper's arms, each an E1 study kinematically and in dynamic mode under
/// its world's gravity, the same targets and session seeds in both.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RobotsPlan {
    /// The example robots (default: all six).
    pub robots: Vec<ExampleRobot>,
    /// Arms studied after them (default: the paper's three;
    /// `Arms::Files(vec![])`: none).
    pub arms: Arms,
    /// Both modes' sessions (default preset: paper); the dynamic options
    /// given (controller, gravity, ...) shape the dynamic run only.
    pub session: SessionOptions,
    /// How many of the paper's 20 targets (default 20).
    pub targets: usize,
    /// Sessions per target (default [`RobotsPlan::SESSIONS`]).
    pub sessions: usize,
    /// The master seed (default 1).
    pub seed: u64,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The folder (the study writes `OUT/robots/`).
    pub folder: Folder,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

impl Default for RobotsPlan {
    fn default() -> Self {
        Self {
            robots: ExampleRobot::ALL.to_vec(),
            arms: Arms::Paper,
            session: SessionOptions::default(),
            targets: 20,
            sessions: Self::SESSIONS,
            seed: 1,
            rule: FreeingRule::default(),
            folder: Folder::default(),
            threads: 0,
        }
    }
}

impl RobotsPlan {
    /// The default sessions per target: 5, so that a robot's study is 100
    /// sessions per mode and the whole study of nine robots in both modes
    /// takes minutes, not ten (dynamic sessions are slow).
    pub const SESSIONS: usize = 5;

    /// The study this plan asks for, checked, nothing computed yet.
    pub fn resolve(&self) -> Result<Robots, Error> {
        self.rule.validate()?;
        let preset = self.session.preset_or(Preset::Paper);
        let targets = spread_targets(self.targets)?;
        let study = |session| {
            let c = StudyConfig::new(session, targets.clone(), self.sessions, self.seed);
            c.validate().map(|()| c)
        };
        let mut still = self.session.clone();
        still.dynamics = DynamicsOptions::default();
        let kinematic = study(still.config(preset, Kinematics::Analytic)?)?;
        let mut moving = self.session.clone();
        moving.dynamics.dynamic = true;
        let dynamic = study(moving.config(preset, Kinematics::Analytic)?)?;
        let mut robots = self
            .robots
            .iter()
            .map(|r| Ok(StudiedRobot::new(r.name(), r.title(), r.morphology()?)))
            .collect::<Result<Vec<_>, Error>>()?;
        for (name, morphology) in self.arms.resolve(&Loader::default())? {
            let title = name.replace('_', " ");
            robots.push(StudiedRobot::new(name, title, morphology));
        }
        for (i, r) in robots.iter().enumerate() {
            if robots[..i].iter().any(|o| o.name == r.name) {
                return Err(RequestError::DuplicateArm { name: r.name.clone() }.into());
            }
        }
        Ok(Robots {
            robots,
            kinematic,
            dynamic,
            rule: self.rule,
            out: self.folder.out.clone(),
            resume: self.folder.resume,
            force: self.folder.force,
            shard: self.folder.shard,
        })
    }

    /// Resolves and runs the study.
    pub fn run(&self, observer: &dyn StudyObserver) -> Result<Outcome<RobotsStudied>, Error> {
        let r = self.resolve()?;
        on_threads(self.threads, || robots(&r, observer))
    }
}
