//! Experiments: many sessions in parallel, aggregated as in the paper.
//!
//! The optimisation study (E1 of [the model](crate::guide::presets#the-model-as-the-paper-states-it)) runs, for one arm, every target of
//! the grid scaled to the arm's reach, several sessions per target, and
//! averages `lambda_m` over all sessions at each update. From the averages
//! come the total exploration `Σ_m lambda_m`, the relative exploration
//! `lambda_m / Σ lambda`, and for every joint the update at which its
//! relative exploration peaks.
//!
//! Sessions run in parallel with rayon. Each session's random stream is
//! derived from `(seed, arm name, target index, session index)` by
//! [`session_seed`](crate::study::session_seed), and results are stored in job order, so the numbers
//! are the same for any number of threads.

use rayon::prelude::*;

use crate::error::{Error, StoreError};
use crate::learn::TaskFrame;
use crate::model::Morphology;
use crate::sim::Arm;
use crate::study::config::StudyConfig;
use crate::study::job::{Job, SessionResult, run_job_on};
use crate::study::seeds::bootstrap_seed;
use crate::study::session::Mode;
use crate::study::store::{Expected, SessionFiles, study_fingerprint};
use crate::study::summary::ArmSummary;

/// Watches a study: called from worker threads as sessions finish.
pub trait StudyObserver: Sync {
    /// A session of arm `arm` has been computed.
    fn session_done(&self, _arm: &str, _result: &SessionResult) {}
    /// A session of arm `arm` was read from the study's [`SessionFiles`]
    /// instead of being computed.
    fn session_resumed(&self, _arm: &str, _result: &SessionResult) {}
    /// A stored session of arm `arm` could not be used (damaged, or made
    /// with another configuration) and is computed again; `why` says why.
    fn session_discarded(&self, _arm: &str, _why: &StoreError) {}
    /// Asked before every session that has to be computed: `false` stops
    /// the study, which then returns [`Error::Interrupted`]. The default
    /// always proceeds.
    fn proceed(&self) -> bool {
        true
    }
    /// A front end starts the study of arm `arm` in run `run` (for progress).
    fn starting(&self, _run: &str, _arm: &str) {}
    /// Something the user should know that is not an error (e.g. a resume
    /// that finds nothing to resume from).
    fn notice(&self, _message: &str) {}
}

/// An observer that does nothing.
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl StudyObserver for Silent {}

/// The study of one arm: every session and their aggregate.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ArmStudy {
    /// The arm's name (used in file names and seeds).
    pub name: String,
    /// Its total length.
    pub reach: f64,
    /// Its number of joints.
    pub dofs: usize,
    /// The gravity its sessions felt in the arm's plane (m/s²): dynamic
    /// mode's [`Gravity::in_plane`](crate::sim::Gravity::in_plane), `[0, 0]`
    /// in kinematic mode.
    pub gravity: [f64; 2],
    /// Every session, ordered by target then session.
    pub sessions: Vec<SessionResult>,
    /// The aggregate.
    pub summary: ArmSummary,
}

/// One arm's study, ready to run: every session of a [`StudyConfig`] on
/// one morphology (its targets scaled to the arm's reach, several sessions
/// per target), in parallel on the current rayon pool, and their aggregate.
///
/// ```
/// use pdff::model::{Morphology, PaperArm};
/// use pdff::study::{Experiment, Preset, StudyConfig};
///
/// let human = Morphology::paper(PaperArm::Human)?;
/// // Two of the paper's targets, two sessions each, 10 updates: a small study.
/// let mut config = StudyConfig::new(Preset::Matlab2013.config(), vec![[0.0, 0.85], [0.6, 0.6]], 2, 1);
/// config.session.updates = 10;
/// let study = Experiment::new(&human, "human", &config).run()?;
/// assert_eq!(study.sessions.len(), 4);
/// println!("the shoulder's relative exploration peaks at update {}", study.summary.peaks[0].update);
/// # Ok::<(), pdff::error::Error>(())
/// ```
///
/// The numbers depend only on the configuration, the morphology and the
/// arm's name (which seeds its sessions), not on the number of threads.
/// With [`Experiment::store`], every session is written to a folder as it
/// finishes, and a study interrupted halfway resumes from there.
#[derive(Clone, Copy)]
pub struct Experiment<'a> {
    morphology: &'a Morphology,
    name: &'a str,
    config: &'a StudyConfig,
    observer: &'a dyn StudyObserver,
    files: Option<&'a SessionFiles>,
}

impl std::fmt::Debug for Experiment<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Experiment")
            .field("arm", &self.name)
            .field("config", self.config)
            .field("files", &self.files)
            .finish_non_exhaustive()
    }
}

impl<'a> Experiment<'a> {
    /// The study of `config` on `morphology`, named `name` (the name seeds
    /// every session and names its files), watched by no observer and
    /// stored nowhere.
    pub fn new(morphology: &'a Morphology, name: &'a str, config: &'a StudyConfig) -> Self {
        Self {
            morphology,
            name,
            config,
            observer: &Silent,
            files: None,
        }
    }

    /// Tells `observer` about every session (progress, resumed sessions,
    /// and whether to proceed: see [`StudyObserver::proceed`]).
    pub fn observer(mut self, observer: &'a dyn StudyObserver) -> Self {
        self.observer = observer;
        self
    }

    /// Writes every session to `files` as soon as it is computed; when
    /// `files` resumes ([`SessionFiles::new`]), the sessions stored there by
    /// the same study are read instead of computed, and the result is bit
    /// for bit that of an uninterrupted run.
    pub fn store(mut self, files: &'a SessionFiles) -> Self {
        self.files = Some(files);
        self
    }

    /// Runs every session and aggregates them.
    pub fn run(&self) -> Result<ArmStudy, Error> {
        let config = self.config;
        config.validate()?;
        // One kinematic arm for all the sessions (each would build its own).
        let arm = Arm::new(self.morphology)?;
        let files = match self.files {
            Some(files) => Some((files, study_fingerprint(config, self.name, self.morphology)?)),
            None => None,
        };
        let sessions = config
            .jobs()
            .into_par_iter()
            .map(|job| stored_or_computed(&arm, self.name, config, files, job, self.observer).map(|(r, _)| r))
            .collect::<Result<Vec<_>, Error>>()?;
        ArmStudy::of_sessions(self.morphology, self.name, config, sessions)
    }
}

impl ArmStudy {
    /// The study of `morphology` named `name` made of its `sessions` (all
    /// of `config`'s, in job order): their aggregate.
    pub(crate) fn of_sessions(
        morphology: &Morphology,
        name: &str,
        config: &StudyConfig,
        sessions: Vec<SessionResult>,
    ) -> Result<Self, Error> {
        let reach = morphology.total_length();
        Ok(ArmStudy {
            name: name.to_string(),
            reach,
            dofs: morphology.dofs(),
            gravity: match &config.session.mode {
                Mode::Dynamic(d) => d.gravity.in_plane(morphology),
                Mode::Kinematic => [0.0, 0.0],
            },
            summary: ArmSummary::new(&sessions, reach, bootstrap_seed(config.seed, name))?,
            sessions,
        })
    }
}

/// Session `job` of the study `config` of the arm `arm` named `name`: read
/// from `files` when it resumes and holds it (`true`), else computed and
/// stored there (`false`); `observer` hears of either, and may stop the
/// study before a session is computed ([`Error::Interrupted`]).
pub(crate) fn stored_or_computed(
    arm: &Arm,
    name: &str,
    config: &StudyConfig,
    files: Option<(&SessionFiles, u64)>,
    job: Job,
    observer: &dyn StudyObserver,
) -> Result<(SessionResult, bool), Error> {
    if let Some((files, fingerprint)) = files
        && files.resumes()
        && let Some(target) = job.target(config, &TaskFrame::of(arm.morphology()))
    {
        let expected = Expected {
            fingerprint,
            job,
            seed: job.seed(config, name),
            target,
            updates: config.session.updates,
            dofs: arm.dofs(),
        };
        match files.load(name, &expected) {
            Ok(Some(r)) => {
                observer.session_resumed(name, &r);
                return Ok((r, true));
            }
            Ok(None) => {}
            Err(e @ StoreError::Unusable { .. }) => observer.session_discarded(name, &e),
            Err(e) => return Err(e.into()),
        }
    }
    if !observer.proceed() {
        return Err(Error::Interrupted);
    }
    let r = run_job_on(arm, name, config, job)?;
    if let Some((files, fingerprint)) = files {
        files.save(name, fingerprint, &r)?;
    }
    observer.session_done(name, &r);
    Ok((r, false))
}

/// One preset's run of the study over several arms.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct PresetRun {
    /// `paper` or `matlab2013`, with the switches and the mode (its folder).
    pub label: String,
    /// The switches applied on top of the preset, e.g. `basis=matlab2013`.
    pub switches: Vec<String>,
    /// The configuration.
    pub config: StudyConfig,
    /// One study per arm.
    pub studies: Vec<ArmStudy>,
    /// Wall time of the run (s); `None` leaves run times out of the
    /// summary and the report, so that two runs can be compared byte for byte.
    pub seconds: Option<f64>,
    /// How many of the run's sessions were read from the study folder
    /// instead of computed (reported beside the run time).
    pub resumed: usize,
    /// For a dynamic run, the index (in the list of runs) of the same study
    /// run kinematically, to compare them.
    pub kinematic_twin: Option<usize>,
}
