//! The plans of one arm and one run: a learning session ([`LearnPlan`],
//! `pdff learn`, `pdff.Session`), a free motion ([`SimulatePlan`], `pdff
//! simulate`), and E2 or E3 alone ([`AnalysisPlan`], `pdff sensitivity`,
//! `pdff interactions`).

use std::path::PathBuf;

use crate::analysis::Analyses;
use crate::error::Error;
use crate::learn::{DEFAULT_DT, REST_LINE_MARGIN_DEGREES, Target, TaskFrame};
use crate::model::{Loader, Morphology};
use crate::output::{rounded, write_analyses};
use crate::reproduce::plan::request::{ArmChoice, Arms};
use crate::sim::{
    DEFAULT_SOLVER_ITERATIONS, DEFAULT_SUBSTEPS, DynamicsConfig, Gravity, Kinematics, Motion, Release,
    simulate,
};
use crate::study::{Preset, Session, SessionConfig, SessionOptions};

/// One learning session, `pdff learn`: PI^BB learning to reach `target`
/// with one arm, from `seed`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct LearnPlan {
    /// The arm (default: the paper's human arm, built into pdff).
    pub arm: ArmChoice,
    /// How its URDF is read.
    pub loader: Loader,
    /// The target (default: (0, 0.85) in the arm's task frame, a quarter
    /// turn from its rest direction at 0.85 of its reach; for the paper's
    /// arms the plane point (0, 0.85)).
    pub target: Target,
    /// The seed (default 1).
    pub seed: u64,
    /// The preset (default: the paper's) and what to change about it; a
    /// session's rollouts pose the rapier multibody unless
    /// `session.kinematics` says otherwise.
    pub session: SessionOptions,
}

impl Default for LearnPlan {
    fn default() -> Self {
        Self {
            arm: ArmChoice::default(),
            loader: Loader::default(),
            target: Target::default(),
            seed: 1,
            session: SessionOptions::default(),
        }
    }
}

/// A session this plan asks for, resolved: the arm, its target, its
/// configuration and seed.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Learning {
    /// The arm.
    pub morphology: Morphology,
    /// Where it came from, in words.
    pub source: String,
    /// The target, in plane coordinates (m).
    pub target: [f64; 2],
    /// The arm's task frame.
    pub frame: TaskFrame,
    /// The session's configuration.
    pub config: SessionConfig,
    /// Its seed.
    pub seed: u64,
}

impl Learning {
    /// The session, ready to run.
    pub fn session(&self) -> Result<Session<'_>, Error> {
        Session::new(&self.morphology, self.target, self.config.clone(), self.seed)
    }

    /// What the user should know before learning, one sentence each: a
    /// target beyond the arm's reach, or one within
    /// [`REST_LINE_MARGIN_DEGREES`] of the line of its rest pose (where the
    /// straight arm starts with no slope to follow).
    pub fn notices(&self) -> Vec<String> {
        let [x, y] = self.target.map(|c| rounded(c, 6));
        let [ox, oy] = self.frame.origin;
        let distance = (self.target[0] - ox).hypot(self.target[1] - oy);
        let reach = self.frame.reach;
        let mut notices = Vec::new();
        if distance > reach * (1.0 + 1e-9) {
            notices.push(format!(
                "target ({x}, {y}) is {distance:.3} from the base, beyond the arm's reach {reach:.3}; learning runs anyway"
            ));
        }
        if let Some(degrees) = self.frame.degrees_from_rest_line(self.target)
            && degrees < REST_LINE_MARGIN_DEGREES
        {
            let [c, s] = self.frame.x_axis;
            let suggestion = self.frame.place(crate::learn::DEFAULT_TARGET);
            notices.push(format!(
                "target ({x}, {y}) lies {degrees:.1}° from the line of the arm's rest pose (direction ({}, {})): \
                 the straight arm starts where turning any joint changes the distance to it only at second order, \
                 so learning will most likely not bend the arm; give a target at least 10° off that line, \
                 e.g. ({}, {}), which is (0, 0.85) in the arm's task frame (`target_frame` task): \
                 0.85 of the reach, a quarter turn from the rest direction",
                round(c),
                round(s),
                round(suggestion[0]),
                round(suggestion[1]),
            ));
        }
        notices
    }
}

impl LearnPlan {
    /// The session this plan asks for, checked (the arm loaded, the
    /// configuration merged, the target and the arm checked).
    pub fn resolve(&self) -> Result<Learning, Error> {
        let (morphology, source) = self.arm.resolve(&self.loader)?;
        let config = self.session.config(Preset::Paper, Kinematics::Rapier)?;
        let frame = TaskFrame::of(&morphology);
        let learning = Learning {
            target: self.target.in_plane(&frame),
            frame,
            morphology,
            source,
            config,
            seed: self.seed,
        };
        learning.session()?;
        Ok(learning)
    }
}

/// A free motion of the simulated arm, `pdff simulate`: released from
/// `angles` (and `velocities`) under constant `torques` and gravity, no
/// controller, for `seconds`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SimulatePlan {
    /// The arm (default: the paper's human arm).
    pub arm: ArmChoice,
    /// How its URDF is read.
    pub loader: Loader,
    /// Joint angles at release (rad, the URDF's convention; empty, the
    /// default: all 0).
    pub angles: Vec<f64>,
    /// Joint velocities at release (rad/s; empty: all 0).
    pub velocities: Vec<f64>,
    /// Constant joint torques (N m; empty: all 0).
    pub torques: Vec<f64>,
    /// How long (s; default 10).
    pub seconds: f64,
    /// The step that, divided by `substeps`, is the physics step (s;
    /// default: the policies' step).
    pub dt: f64,
    /// Physics steps per `dt`.
    pub substeps: usize,
    /// rapier solver iterations per physics step.
    pub solver_iterations: usize,
    /// Gravity (default: the URDF world's).
    pub gravity: Gravity,
}

impl Default for SimulatePlan {
    fn default() -> Self {
        Self {
            arm: ArmChoice::default(),
            loader: Loader::default(),
            angles: Vec::new(),
            velocities: Vec::new(),
            torques: Vec::new(),
            seconds: 10.0,
            dt: DEFAULT_DT,
            substeps: DEFAULT_SUBSTEPS,
            solver_iterations: DEFAULT_SOLVER_ITERATIONS,
            gravity: Gravity::World,
        }
    }
}

/// A free motion, simulated.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Simulated {
    /// The arm.
    pub morphology: Morphology,
    /// Where it came from, in words.
    pub source: String,
    /// The dynamics it was simulated with.
    pub dynamics: DynamicsConfig,
    /// The gravity it felt in its plane (m/s²).
    pub gravity: [f64; 2],
    /// The motion.
    pub motion: Motion,
}

impl SimulatePlan {
    /// Loads the arm and simulates the motion.
    pub fn run(&self) -> Result<Simulated, Error> {
        let (morphology, source) = self.arm.resolve(&self.loader)?;
        let angles = if self.angles.is_empty() {
            vec![0.0; morphology.dofs()]
        } else {
            self.angles.clone()
        };
        let dynamics = DynamicsConfig {
            gravity: self.gravity,
            substeps: self.substeps,
            solver_iterations: self.solver_iterations,
            ..DynamicsConfig::default()
        };
        let mut release = Release::new(angles, self.seconds, self.dt);
        release.velocities = self.velocities.clone();
        release.torques = self.torques.clone();
        let motion = simulate(&morphology, &dynamics, &release)?;
        Ok(Simulated {
            gravity: dynamics.gravity.in_plane(&morphology),
            morphology,
            source,
            dynamics,
            motion,
        })
    }
}

/// Which analysis [`AnalysisPlan`] runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Analysis {
    /// E2: the sensitivity of the reach cost to each joint.
    Sensitivity,
    /// E3: the interactions of every (proximal, distal) pair.
    Interactions,
}

/// E2 or E3 alone, `pdff sensitivity` and `pdff interactions`.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct AnalysisPlan {
    /// Which analysis.
    pub analysis: Analysis,
    /// The arms (default: the paper's three).
    pub arms: Arms,
    /// How their URDF is read.
    pub loader: Loader,
    /// E3's draws per target (default 100).
    pub draws: usize,
    /// E3's master seed (default 1).
    pub seed: u64,
    /// The folder its tables, figure and `analyses.md` go to (default `results`).
    pub out: PathBuf,
}

impl AnalysisPlan {
    /// The analysis `analysis` of the paper's arms, with the defaults.
    pub fn new(analysis: Analysis) -> Self {
        Self {
            analysis,
            arms: Arms::Paper,
            loader: Loader::default(),
            draws: 100,
            seed: 1,
            out: PathBuf::from("results"),
        }
    }

    /// Loads the arms, runs the analysis and writes its files.
    pub fn run(&self) -> Result<Analyses, Error> {
        let arms = self.arms.resolve(&self.loader)?;
        let a = match self.analysis {
            Analysis::Interactions => Analyses::default().with_interactions(&arms, self.draws, self.seed)?,
            Analysis::Sensitivity => Analyses::default().with_sensitivity(&arms)?,
        };
        write_analyses(&self.out, &a)?;
        Ok(a)
    }
}

/// `x` to 4 decimals, for a message.
fn round(x: f64) -> f64 {
    rounded(x, 4)
}
