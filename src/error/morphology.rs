//! Why a URDF file could not become an arm, and how messages list names.

use std::path::PathBuf;

use crate::error::io::IoError;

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
pub(crate) const LISTED_PROBLEMS: usize = 10;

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
