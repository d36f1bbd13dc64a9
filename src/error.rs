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

/// Why a URDF file could not become a [`Morphology`](crate::model::Morphology).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MorphologyError {
    /// The file could not be read (missing, unreadable, a folder, not
    /// UTF-8): `cannot read URDF file 'PATH': why`.
    #[error(transparent)]
    Io(IoError),
    /// The text is not a URDF document urdf-rs can parse.
    #[error("invalid URDF XML: {message}")]
    Xml {
        /// What is wrong, with the line where the XML reader says so.
        message: String,
        /// The XML reader's or urdf-rs's error, when one of them found it
        /// (`None` for what pdff's own first pass refuses: a xacro macro,
        /// an unknown joint type).
        #[source]
        source: Option<Box<dyn std::error::Error + Send + Sync>>,
    },
    /// The document nests its elements deeper than any URDF does.
    #[error(
        "the URDF nests its elements {depth} levels deep, more than the {limit} allowed: is it really a URDF file?"
    )]
    TooDeep {
        /// The nesting depth found.
        depth: usize,
        /// The deepest nesting accepted.
        limit: usize,
    },
    /// An attribute or a child element that a URDF requires is missing.
    #[error("line {line}: <{element}> has no {part}, which a URDF requires")]
    MissingPart {
        /// The element's line (1-based).
        line: usize,
        /// The element.
        element: String,
        /// What is missing (`size="..." attribute`, `<mass> element`).
        part: String,
    },
    /// The document has more elements than any URDF does.
    #[error(
        "the URDF has more than {limit} elements (the first one over the limit is at line {line}): is it really a URDF file?"
    )]
    TooManyElements {
        /// The line where the limit was passed.
        line: usize,
        /// The most elements accepted.
        limit: usize,
    },
    /// A joint of a type a planar revolute chain cannot contain.
    #[error(
        "joint '{joint}' has type {kind} and lies between the base and the tip: only revolute, continuous and fixed joints can be there (a planar chain of rotary joints; prismatic and other joints off the chain, such as a gripper's fingers, are ignored)"
    )]
    UnsupportedJoint {
        /// The joint's name.
        joint: String,
        /// Its URDF type (`prismatic`, `floating`, `planar`, `spherical`).
        kind: String,
    },
    /// A joint refers to a link that does not exist.
    #[error("joint '{joint}' refers to link '{link}', which the URDF does not define")]
    UnknownLink {
        /// The joint's name.
        joint: String,
        /// The missing link.
        link: String,
    },
    /// The links do not form one tree with a single root.
    #[error(
        "the URDF must describe one chain with a single root link, but {} are roots",
        if .roots.is_empty() { "none (the joints form a cycle)".to_string() } else { quoted(.roots) }
    )]
    RootNotUnique {
        /// The links no joint has as child (none if the joints form a cycle).
        roots: Vec<String>,
    },
    /// Links that the root does not reach: their joints form a cycle.
    #[error(
        "links {} are not reached from the root link: their joints form a cycle; the URDF must be a tree",
        quoted(.links)
    )]
    Cycle {
        /// The links, by name.
        links: Vec<String>,
    },
    /// Two links or two joints with the same name.
    #[error("the URDF has two {kind}s named '{name}': names must be unique")]
    DuplicateName {
        /// `link` or `joint`.
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// A link is the child of more than one joint, or the joints form a cycle.
    #[error(
        "link '{link}' is the child of more than one joint ({}); the URDF must be a tree",
        quoted(.joints)
    )]
    LinkWithTwoParents {
        /// The link.
        link: String,
        /// The joints that claim it as child.
        joints: Vec<String>,
    },
    /// Movable joints on more than one branch.
    #[error(
        "link '{link}' branches into several sub-chains with movable joints ({}); the arm must be a single serial chain",
        quoted(.joints)
    )]
    BranchingChain {
        /// The link where the chain splits.
        link: String,
        /// The joints that start the competing branches.
        joints: Vec<String>,
    },
    /// After the last joint of the arm the fixed links end in several places
    /// that do not coincide in the plane, and the last link has no geometry
    /// that would end it: the tip is ambiguous.
    #[error(
        "after the last joint of the arm, link '{link}' branches into several end links ({}) that lie at different points of the plane, and it has no box, cylinder, capsule or sphere to end the arm: choose the tip link with `tip` (Selection::tip)",
        quoted(.candidates)
    )]
    AmbiguousTip {
        /// The last link of the arm.
        link: String,
        /// The candidate end links.
        candidates: Vec<String>,
    },
    /// The tip asked for is not after the last joint of the arm.
    #[error(
        "`tip` names link '{link}', which is not the last link of the arm nor linked to it by fixed (or locked) joints; candidates: {}",
        quoted(.candidates)
    )]
    UnknownTip {
        /// The link asked for.
        link: String,
        /// The links that could be the tip.
        candidates: Vec<String>,
    },
    /// A joint named in a selection (`joints`, `lock`) is not in the URDF.
    #[error(
        "`{role}` names joint '{joint}', which the URDF does not have; its revolute and continuous joints: {}",
        quoted(.candidates)
    )]
    UnknownJoint {
        /// The name asked for.
        joint: String,
        /// The parameter that names it: `joints` or `lock`.
        role: &'static str,
        /// The revolute and continuous joints.
        candidates: Vec<String>,
    },
    /// A joint named in a selection is not revolute or continuous.
    #[error(
        "`{role}` names joint '{joint}' of type {kind}: only revolute and continuous joints can be joints of the arm or locked"
    )]
    NotRevolute {
        /// The joint.
        joint: String,
        /// Its type.
        kind: String,
        /// The parameter that names it: `joints` or `lock`.
        role: &'static str,
    },
    /// A joint both selected and locked.
    #[error("joint '{joint}' is both a joint of the arm (`joints`) and locked (`lock`): choose one")]
    LockedAndSelected {
        /// The joint.
        joint: String,
    },
    /// A locked joint's angle is not finite or outside its limits.
    #[error(
        "joint '{joint}' would be locked at {angle} rad, outside its limits [{lower}, {upper}]: give it an angle within them with `lock` (Selection::lock)"
    )]
    BadLockAngle {
        /// The joint.
        joint: String,
        /// The angle asked for (0 by default).
        angle: f64,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
    /// The file is larger than the limit, refused before reading it.
    #[error(
        "'{path}' is larger than the {limit} bytes a URDF file may have ({size}): is it really a URDF? (raise the limit with `max_urdf_bytes`)"
    )]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size (`N bytes`), or what was read of a file that is not a regular one.
        size: String,
        /// The limit in bytes.
        limit: u64,
    },
    /// Several problems at once, the most fundamental first (structure,
    /// selection, joint types, branching, axes, tip, numbers).
    #[error("{count} problems, the most fundamental first:{list}{hint}", count = .problems.len(), list = list_problems(.problems))]
    Several {
        /// Every problem found.
        problems: Vec<MorphologyError>,
        /// What to do about them, if there is advice (starts with a newline).
        hint: String,
    },
    /// The chain has no revolute or continuous joint.
    #[error("the URDF has no revolute or continuous joint: nothing to move")]
    NoMovableJoint,
    /// No revolute or continuous joint is left to move: `set_aside` says
    /// which joints there are and why none is the arm's (their types, or
    /// that they are locked).
    #[error("no revolute or continuous joint to move (ignored: {})", by_kind(.set_aside))]
    NothingToMove {
        /// The joints set aside, by kind (`prismatic`, `locked`), in the
        /// order of the file: `("locked", ["elbow", "wrist"])`.
        set_aside: Vec<(String, Vec<String>)>,
    },
    /// A movable joint's axis is zero or not a finite vector.
    #[error("joint '{joint}' has an invalid axis {axis:?}: give a non-zero <axis xyz=\"...\"/>")]
    InvalidAxis {
        /// The joint's name.
        joint: String,
        /// The axis as written in the URDF.
        axis: [f64; 3],
    },
    /// A movable joint's axis is not parallel to the first joint's axis.
    #[error(
        "joint '{joint}' rotates about {axis:?} (world frame), not parallel to the first joint '{first}' axis {first_axis:?}: all axes of a planar arm must be parallel"
    )]
    NonParallelAxes {
        /// The offending joint.
        joint: String,
        /// Its axis in the base frame.
        axis: [f64; 3],
        /// The first movable joint, which defines the plane.
        first: String,
        /// Its axis in the base frame.
        first_axis: [f64; 3],
    },
    /// Two consecutive joints (or the last joint and the tip) coincide in the plane.
    #[error(
        "link '{link}' has zero length in the arm's plane (its joint and the next joint or tip coincide); move the next joint's <origin>"
    )]
    ZeroLengthLink {
        /// The link.
        link: String,
    },
    /// The last movable joint's link has no fixed child that marks the end effector.
    #[error(
        "link '{link}' ends the chain but nothing marks where its end effector is: add a fixed joint from it to a tip link whose <origin> is the end of the link, or give it a <collision> or <visual> box, cylinder, capsule or sphere that reaches along the link"
    )]
    MissingTip {
        /// The last link of the chain.
        link: String,
    },
    /// The last link's only geometry is meshes, and the one the tip would
    /// come from cannot be used.
    #[error(
        "link '{link}' ends the chain and its tip would be the far end of mesh '{mesh}', which cannot be used: {why}; or add a fixed joint from it to a tip link whose <origin> is the end of the link"
    )]
    MeshTipUnavailable {
        /// The last link of the chain.
        link: String,
        /// The mesh's file name, as the URDF writes it.
        mesh: String,
        /// Why it cannot be used (not found, too large, not a mesh).
        why: String,
    },
    /// A revolute joint whose limits are empty or inverted.
    #[error(
        "revolute joint '{joint}' has limits lower={lower} >= upper={upper}; give <limit lower=... upper=...> with lower < upper, or use type=\"continuous\""
    )]
    InvalidLimits {
        /// The joint's name.
        joint: String,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A number in the URDF is NaN, infinite, or negative where it must not be.
    #[error("{element} has an invalid value {value:?}: {why}")]
    InvalidNumber {
        /// Where the number is, e.g. `joint 'j1' <origin xyz>`.
        element: String,
        /// The value.
        value: f64,
        /// What is allowed.
        why: &'static str,
    },
    /// An index past the arm's joints or links, given to
    /// [`Morphology::with_joint`](crate::model::Morphology::with_joint) or
    /// [`Morphology::with_link`](crate::model::Morphology::with_link).
    #[error("there is no {what} {index}: the arm has {count} (indices start at 0)")]
    NoSuchIndex {
        /// `joint` or `link`.
        what: &'static str,
        /// The index asked for.
        index: usize,
        /// How many the arm has.
        count: usize,
    },
}

/// The problems of [`MorphologyError::Several`], one a line, the first
/// [`LISTED_PROBLEMS`] and how many more.
fn list_problems(problems: &[MorphologyError]) -> String {
    let mut out = String::new();
    for p in problems.iter().take(LISTED_PROBLEMS) {
        out.push_str("\n  - ");
        out.push_str(&p.to_string());
    }
    if problems.len() > LISTED_PROBLEMS {
        out.push_str(&format!("\n  - and {} more", problems.len() - LISTED_PROBLEMS));
    }
    out
}

/// How many problems a [`MorphologyError::Several`] message lists.
pub const LISTED_PROBLEMS: usize = 10;

/// How many names an error message or a note lists before "and N more".
pub(crate) const LISTED_NAMES: usize = 10;

/// `'a', 'b', ... and N more`: the first [`LISTED_NAMES`] items, each
/// between `quote`s, and how many were left out.
pub(crate) fn capped_list<S: AsRef<str>>(items: impl IntoIterator<Item = S>, quote: &str) -> String {
    capped_list_of(items, quote, LISTED_NAMES)
}

/// [`capped_list`] with the first `listed` items (for long names: files).
pub(crate) fn capped_list_of<S: AsRef<str>>(
    items: impl IntoIterator<Item = S>,
    quote: &str,
    listed: usize,
) -> String {
    let mut shown = Vec::new();
    let mut more = 0usize;
    for item in items {
        if shown.len() < listed {
            shown.push(format!("{quote}{}{quote}", item.as_ref()));
        } else {
            more += 1;
        }
    }
    let mut out = shown.join(", ");
    if more > 0 {
        out.push_str(&format!(" and {more} more"));
    }
    out
}

/// `names`, each between single quotes, capped at [`LISTED_NAMES`]: how a
/// message prints a list of links or joints.
fn quoted(names: &[String]) -> String {
    capped_list(names, "'")
}

/// The joints [`MorphologyError::NothingToMove`] set aside, by kind:
/// `prismatic 'slider'; locked 'elbow', 'wrist'`.
fn by_kind(set_aside: &[(String, Vec<String>)]) -> String {
    set_aside
        .iter()
        .map(|(kind, joints)| format!("{kind} {}", quoted(joints)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// A parameter outside its allowed range (policy, task, optimizer, session).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {} = {value}: {why}", parameter_name(.name))]
pub struct ParameterError {
    /// The parameter's name, snake_case (`updates`, `lambda_init`): the
    /// library's, which each door spells its own way (see the [module
    /// docs](self)).
    pub name: &'static str,
    /// The offending value, formatted.
    pub value: String,
    /// What a valid value looks like.
    pub why: &'static str,
}

impl ParameterError {
    /// Builds the error for parameter `name` with value `value`.
    pub fn new(name: &'static str, value: impl std::fmt::Display, why: &'static str) -> Self {
        Self {
            name,
            value: value.to_string(),
            why,
        }
    }
}

/// The parameters the library's messages name, each in backticks (see the
/// [module docs](self)): [`spell_parameters`] rewrites these and nothing
/// else, so that backticks in the text of another crate's error (serde's
/// `` missing field `name` ``) stay as they are.
pub const PARAMETERS: &[&str] = &[
    // Loading an arm.
    "urdf",
    "joints",
    "lock",
    "tip",
    "max_urdf_bytes",
    "max_mesh_bytes",
    "package_path",
    // A study's folder, its shards and the live stream.
    "out",
    "force",
    "resume",
    "shard",
    "threads",
    "rerun",
    "rerun_session",
    "rerun_timeout",
    // What a study runs.
    "arms",
    "preset",
    "seeds",
    "sessions",
    "targets",
    "target",
    "draws",
    "ablation",
    "sweep",
    "map",
    "timings",
    "ratios",
    "ratio",
    "margin",
    "lengths",
    // A session and its optimizer.
    "optimizer",
    "updates",
    "samples",
    "sigma",
    "lambda_init",
    "weighting",
    "covariance",
    "elites",
    "relative_floor",
    "ceiling",
    "resamples",
    "policy",
    "n_basis",
    "centres",
    "length_scale",
    "dt",
    "hold",
    "release",
    "terminal",
    "switch",
    "joint_weights",
    "kinematics",
    "switches",
    // Dynamic mode.
    "mode",
    "controller",
    "kp",
    "kd",
    "ct_feedback",
    "feedback",
    "gravity",
    "gravity_compensation",
    "substeps",
    "solver_iterations",
    "obstacle_file",
    "obstacles",
    "collision_weight",
    "perturbation",
    "seconds",
    "torques",
];

/// `text` with every parameter it names (one of [`PARAMETERS`] in
/// backticks, see the [module docs](self)) that `spelling` has a spelling
/// for written that way; other parameters, and any other text in
/// backticks, stay as they are. How a door (the command line, Python)
/// turns the library's messages into its own words:
///
/// ```
/// use pdff::error::spell_parameters;
///
/// let flag = |name: &str| (name != "max_urdf_bytes").then(|| format!("--{}", name.replace('_', "-")));
/// assert_eq!(
///     spell_parameters("choose the tip link with `tip`, or run `make all`", flag),
///     "choose the tip link with --tip, or run `make all`"
/// );
/// assert_eq!(spell_parameters("raise `max_urdf_bytes`", flag), "raise `max_urdf_bytes`");
/// assert_eq!(spell_parameters("missing field `name`", flag), "missing field `name`");
/// ```
pub fn spell_parameters(text: &str, spelling: impl Fn(&str) -> Option<String>) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('`') {
        out.push_str(&rest[..open]);
        let inside = &rest[open + 1..];
        let Some(close) = inside.find('`') else {
            out.push_str(&rest[open..]);
            return out;
        };
        let quoted = &inside[..close];
        let spelled = if PARAMETERS.contains(&quoted) {
            spelling(quoted)
        } else {
            None
        };
        match spelled {
            Some(spelled) => out.push_str(&spelled),
            None => out.push_str(&rest[open..open + close + 2]),
        }
        rest = &inside[close + 1..];
    }
    out.push_str(rest);
    out
}

/// A parameter's name as messages write it: in backticks when it is one of
/// [`PARAMETERS`] (so that a door spells it its own way), else as it is
/// (`joint angles`, `q`).
fn parameter_name(name: &str) -> String {
    if PARAMETERS.contains(&name) {
        format!("`{name}`")
    } else {
        name.to_string()
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "must be a finite number > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "must be a finite number >= 0"))
    }
}

/// A slice of `got` values where the arm's `n` joints need one each.
pub(crate) fn one_per_joint(what: &'static str, got: usize, n: usize) -> Result<(), ParameterError> {
    if got == n {
        Ok(())
    } else {
        Err(ParameterError::new(
            what,
            format!("{got} values for {n} joints"),
            "give one per joint of the arm",
        ))
    }
}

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

/// A file or folder that could not be read or written: the one shape of
/// every I/O failure of the library, which names the path and keeps the
/// [`std::io::Error`] as its [`source`](std::error::Error::source). The
/// errors of what was being done wrap it ([`MorphologyError::Io`],
/// [`ObstacleError::Io`], [`StoreError::Io`], [`OutputError::Io`],
/// [`Error::Io`]) without changing its message. (Results are written
/// through a temporary file and a rename: a failed write leaves the file
/// as it was.)
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} '{path}': {source}")]
pub struct IoError {
    /// What was being done: `read URDF file`, `read obstacle file`,
    /// `read`, `write`.
    pub action: &'static str,
    /// The file or folder.
    pub path: PathBuf,
    /// The underlying I/O error.
    #[source]
    pub source: std::io::Error,
}

impl IoError {
    /// The failure `source` of `action` (`read`, `write`, ...) on `path`.
    pub fn new(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self {
            action,
            path: path.into(),
            source,
        }
    }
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
