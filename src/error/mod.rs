//! Typed errors of the library.
//!
//! Every error that can be caused by user input names what to fix: the file,
//! the joint or link, the parameter and its bad value. The binary adds
//! context on top; the library never panics on user input.
//!
//! # Parameters in messages
//!
//! The library is used through several doors (the `pdff` command line, the
//! Python package, Rust), each with its own spelling of an option: `--lock`
//! on the command line, `lock=` in Python, [`Selection::lock`] in Rust. A
//! message of the library therefore never names a command-line flag; it
//! names the *parameter*, by its snake_case name **in backticks**, and,
//! where it helps, the Rust API beside it:
//!
//! ```text
//! choose the tip link with `tip` (Selection::tip)
//! raise the limit with `max_urdf_bytes`
//! ```
//!
//! A door rewrites each parameter it has a spelling for with
//! [`spell_parameters`]: the command line prints `--tip` and
//! `--max-urdf-bytes`, Python `tip=`. A parameter a door has no spelling
//! for stays as the library wrote it, in backticks. The parameters the
//! messages name, [`PARAMETERS`] (backticks around anything else, a
//! command to run, are left alone):
//!
//! | parameter | Rust | what |
//! |---|---|---|
//! | `joints` | [`Selection::joints`] | the joints of the arm |
//! | `lock` | [`Selection::lock`] | locked joints and their angles |
//! | `tip` | [`Selection::tip`] | the end-effector link |
//! | `max_urdf_bytes` | [`Loader::max_bytes`] | the size limit of a URDF file |
//! | `max_mesh_bytes` | [`Loader::max_mesh_bytes`] | the size limit of a mesh file |
//! | `package_path` | [`Loader::package_path`] | the folder of a ROS package |
//! | `out` | [`Reproduction::out`] | a study's folder |
//! | `force` | [`Reproduction::force`] | replace a folder of another study |
//! | `rerun` | [`RerunSink`] | where a live stream goes |
//!
//! A [`ParameterError`] holds its parameter's snake_case name in
//! [`ParameterError::name`] and prints it bare (`invalid updates = 0: need
//! at least one update`): a name, not a reference in prose, it reads the
//! same through every door.
//!
//! This module is part of the foundation layer: it imports nothing from the
//! rest of the crate, so every layer can use it.
//!
//! [`Selection::joints`]: crate::model::Selection::joints
//! [`Selection::lock`]: crate::model::Selection::lock
//! [`Selection::tip`]: crate::model::Selection::tip
//! [`Loader::max_bytes`]: crate::model::Loader::max_bytes
//! [`Loader::max_mesh_bytes`]: crate::model::Loader::max_mesh_bytes
//! [`Loader::package_path`]: crate::model::Loader::package_path
//! [`Reproduction::out`]: crate::reproduce::Reproduction::out
//! [`Reproduction::force`]: crate::reproduce::Reproduction::force
//! [`RerunSink`]: crate::observer::RerunSink

use std::path::PathBuf;

mod io;
mod morphology;
mod parameter;

pub use io::IoError;

pub use morphology::MorphologyError;
pub(crate) use morphology::{LISTED_NAMES, capped_list, capped_list_of};
pub use parameter::{PARAMETERS, ParameterError, spell_parameters};
pub(crate) use parameter::{non_negative, one_per_joint, positive};

/// Why an optimizer call was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OptimizerError {
    /// `tell` came without the samples of an `ask` to tell the costs of.
    #[error("tell() needs the samples of an ask() first")]
    TellBeforeAsk,
    /// `tell` got a different number of costs than samples.
    #[error("tell() got {samples} samples but {costs} costs")]
    LengthMismatch {
        /// Number of samples.
        samples: usize,
        /// Number of costs.
        costs: usize,
    },
    /// A sample has the wrong dimension.
    #[error("sample {index} has {got} parameters, expected {expected}")]
    DimensionMismatch {
        /// Index of the sample.
        index: usize,
        /// Its length.
        got: usize,
        /// The optimizer's dimension.
        expected: usize,
    },
    /// No sample had a finite cost, so there is nothing to learn from.
    #[error(
        "all {samples} costs of this update are NaN or infinite, so there is nothing to learn from: the samples are too far out (lower lambda_init, or bound the exploration with a ceiling lambda_max) or the cost function fails"
    )]
    NoFiniteCost {
        /// Number of samples.
        samples: usize,
    },
}

/// Why a study folder's stored sessions or configuration record could not be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StoreError {
    /// A file of the study folder could not be read or written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// A stored file is truncated, corrupt, or belongs to another configuration.
    #[error("'{path}' cannot be used: {why}")]
    Unusable {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        why: String,
    },
    /// The folder holds a study made with another configuration, and was
    /// not to be replaced.
    #[error(
        "'{}' holds a study made with another configuration ({}); {} the same options, choose another `out`, or pass `force` to replace it",
        .dir.display(),
        .differences.join("; "),
        if *.resume { "resume it with" } else { "rerun it with" }
    )]
    OtherStudy {
        /// The folder.
        dir: PathBuf,
        /// What differs, in words.
        differences: Vec<String>,
        /// Whether a resume was asked for.
        resume: bool,
    },
    /// A shard found the folder's `study.json` recording another study
    /// than its own: the shards of one study must all be given the same
    /// command (a runtime error, exit 1: in a job array another job wrote
    /// the folder first). Nothing in the folder was changed.
    #[error(
        "shard {shard}: '{}' holds another study ({}); every shard of one study must run the same command \
         with the same `out` (nothing in the folder was changed)",
        .dir.display(),
        .differences.join("; ")
    )]
    OtherShardStudy {
        /// The folder.
        dir: PathBuf,
        /// The shard, as `I/N`.
        shard: String,
        /// What differs, in words.
        differences: Vec<String>,
    },
    /// The folder's `study.json` is damaged or from an older pdff, and the
    /// folder was not to be replaced.
    #[error("{record}; choose another `out`, or pass `force` to replace the study in it")]
    UnusableRecord {
        /// Why the record cannot be used.
        record: Box<StoreError>,
    },
}

/// Why an arm cannot be simulated in dynamic mode.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A link lacks the inertial data dynamics needs (kinematic mode does not need it).
    #[error(
        "link '{link}' cannot be simulated: {what}. Dynamic mode needs every link's <inertial> (mass > 0, inertia); kinematic mode does not"
    )]
    MissingInertia {
        /// The link's URDF name.
        link: String,
        /// What is missing.
        what: &'static str,
    },
}

/// Why an obstacle description was refused.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ObstacleError {
    /// The file could not be read: `cannot read obstacle file 'PATH': why`.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The text is not TOML of the expected form.
    #[error("invalid obstacle TOML: {message}")]
    Toml {
        /// What the TOML parser or the schema check says.
        message: String,
        /// The TOML parser's error (`None` for a schema check's refusal).
        #[source]
        source: Option<Box<dyn std::error::Error + Send + Sync>>,
    },
    /// A command-line obstacle is malformed.
    #[error("invalid obstacle '{spec}': {why} (expected ball:x,y,r or box:x,y,hx,hy[,angle])")]
    Spec {
        /// The text given.
        spec: String,
        /// What is wrong.
        why: String,
    },
    /// A size or coordinate is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
}

/// rapier refused to build an arm's multibody chain. Every
/// [`Morphology`](crate::model::Morphology) builds (its invariants hold by
/// construction); this error keeps a rapier surprise from becoming a panic.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("cannot build the rapier multibody chain of arm '{arm}': {why}")]
pub struct ChainError {
    /// The morphology's name.
    pub arm: String,
    /// What rapier refused.
    pub why: &'static str,
}

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw the {figure} figure: {message}")]
pub struct FigureError {
    /// Which figure.
    pub figure: &'static str,
    /// What plotters said.
    pub message: String,
}

/// Why an output (a table, a figure, a report) could not be made or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A file or folder could not be written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// A figure failed.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// A JSON document could not be encoded.
    #[error("cannot encode JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// A CSV table could not be encoded.
    #[error("cannot encode CSV: {0}")]
    Csv(#[from] csv::Error),
    /// The data do not fit together (a record or motion edited by hand).
    #[error("cannot write these data: {0}")]
    Data(#[from] ParameterError),
}

/// A request that cannot be planned as asked: options that do not apply to
/// it, or that contradict each other. Parameters are named as the library
/// names them, in backticks (`` `gravity` ``); the command line and Python
/// render them in their own spelling (`--gravity`, `gravity=`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RequestError {
    /// Options of dynamic mode given for a kinematic session.
    #[error(
        "{} {} dynamic mode only (the kinematic arm has no physics): set `mode` to dynamic, or leave {} out",
        list_parameters(.parameters),
        if .parameters.len() == 1 { "applies to" } else { "apply to" },
        if .parameters.len() == 1 { "it" } else { "them" }
    )]
    DynamicOnly {
        /// The options given, by their library names.
        parameters: Vec<&'static str>,
    },
    /// A study that runs kinematically only was asked for dynamic mode.
    #[error("{study} runs kinematic studies only: leave out `mode` (or set it to kinematic)")]
    KinematicOnly {
        /// Which study (`the sweep`, `the map`, `the ablation`).
        study: &'static str,
    },
    /// An option that the study sets itself.
    #[error("{study} sets `{parameter}` itself: {why}")]
    SetByStudy {
        /// Which study.
        study: &'static str,
        /// The option given.
        parameter: &'static str,
        /// Why, and what to do instead.
        why: &'static str,
    },
    /// Two options that exclude each other.
    #[error("`{first}` and `{second}` exclude each other: {why}")]
    Exclusive {
        /// One option.
        first: &'static str,
        /// The other.
        second: &'static str,
        /// Why, and what to do instead.
        why: &'static str,
    },
    /// Two arms of one study with the same name (their names seed the
    /// sessions and name the files).
    #[error("two arms are named '{name}' (an arm from a file is named by the file's stem): rename one file")]
    DuplicateArm {
        /// The name.
        name: String,
    },
}

/// `` `a`, `b`, `c` ``: the parameters, each in backticks.
fn list_parameters(parameters: &[&'static str]) -> String {
    let quoted: Vec<String> = parameters.iter().map(|p| format!("`{p}`")).collect();
    quoted.join(", ")
}

/// Any error the library can return.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Loading or validating a morphology failed.
    #[error(transparent)]
    Morphology(#[from] MorphologyError),
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The optimizer refused an update.
    #[error(transparent)]
    Optimizer(#[from] OptimizerError),
    /// A study folder could not be read or written.
    #[error(transparent)]
    Store(#[from] StoreError),
    /// A study was stopped by its observer (see
    /// [`StudyObserver::proceed`](crate::study::StudyObserver::proceed))
    /// before all its sessions were computed. The sessions finished so far
    /// are kept in the study's [`SessionFiles`](crate::study::SessionFiles),
    /// if it has any, so that it can be resumed.
    #[error("the study was stopped before all its sessions were computed; the finished sessions are stored")]
    Interrupted,
    /// The arm cannot be simulated in dynamic mode.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// An obstacle description was refused.
    #[error(transparent)]
    Obstacle(#[from] ObstacleError),
    /// A file or folder could not be read or written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// rapier could not build an arm's chain.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// An observer of a run failed (e.g. a stream could not be delivered).
    #[error(transparent)]
    Observer(#[from] ObserverError),
    /// An output could not be made or written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A request could not be planned as asked.
    #[error(transparent)]
    Request(#[from] RequestError),
    /// An arm of a request could not be loaded: which one, and why.
    #[error("{arm} is not a usable arm: {source}")]
    Arm {
        /// The arm: its file (`'urdf/x.urdf'`), or the built-in arm.
        arm: String,
        /// Why.
        #[source]
        source: MorphologyError,
    },
    /// A live stream could not be opened or delivered.
    #[error(transparent)]
    Stream(#[from] StreamError),
}

/// Why a live stream could not be opened or delivered: the library's
/// [`Error::Stream`], re-exported as `pdff::observer::StreamError`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StreamError {
    /// The recording stream could not be created (bad URL, unwritable file, ...).
    #[error("cannot open the rerun stream ({sink}): {message}")]
    Open {
        /// The sink that was asked for.
        sink: String,
        /// What went wrong.
        message: String,
    },
    /// Data could not be logged or delivered.
    #[error("cannot deliver the rerun stream: {0}")]
    Deliver(String),
    /// A file of the stream could not be read or written (the folder of a
    /// fallback recording, the fallback recording, a recording read back).
    #[error(transparent)]
    Io(#[from] IoError),
    /// This build has no rerun support.
    #[error(
        "`rerun` {0}: this pdff was built without the rerun feature; rebuild with the default features \
         (cargo build) or use `rerun` off"
    )]
    NotBuilt(String),
}

/// Why an observer of an optimisation run failed; the run stops with it.
#[derive(Debug, thiserror::Error)]
#[error("observer failed: {0}")]
pub struct ObserverError(pub Box<dyn std::error::Error + Send + Sync>);

impl ObserverError {
    /// Wraps any error.
    pub fn new(e: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self {
        Self(e.into())
    }
}

impl From<FigureError> for Error {
    fn from(e: FigureError) -> Self {
        Error::Output(OutputError::Figure(e))
    }
}
