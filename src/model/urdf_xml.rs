//! A first pass over the URDF text, before urdf-rs sees it.
//!
//! urdf-rs 0.9 parses with two DOM parsers whose time grows with the square
//! of the nesting depth, reports a missing attribute as a serde error without
//! element or line (`custom: missing field name`), and cannot tell a missing
//! `lower`/`upper` from a written 0. This pass reads the text once with
//! quick-xml (linear time, constant memory besides the text) and:
//!
//! * refuses malformed XML, xacro macros and documents nested deeper than
//!   [`MAX_NESTING`], with the line, and documents of more than
//!   [`MAX_ELEMENTS`] elements;
//! * refuses, with the line, what urdf-rs would refuse without one: a
//!   missing attribute or element it requires (a link's name, a box's size,
//!   an inertial's mass...) and unknown joint types, every such problem at
//!   once (up to 10);
//! * completes what real files leave out and urdf-rs requires, and says so in
//!   a [`Note`]: a `<material>` without `name` gets an empty one, a `<limit>`
//!   without `velocity` gets `velocity="0"` (not given);
//! * records, per joint, whether `<axis>` and `<limit lower/upper>` were
//!   written, and each joint's and link's line.

use std::collections::HashMap;

use quick_xml::events::{BytesStart, Event};

use crate::error::MorphologyError;
use crate::model::selection::{Note, capped_list};

/// The deepest nesting of elements a URDF document may have (a URDF needs 5).
pub(crate) const MAX_NESTING: usize = 100;

/// The most elements a URDF document may have. Published robots have a few
/// thousand; urdf-rs needs about 1.3 kB of memory and 20 µs per element, so
/// this bounds it near 150 MB and 2 s.
pub(crate) const MAX_ELEMENTS: usize = 100_000;

/// What the first pass learnt about one `<joint>`.
#[derive(Debug, Default, Clone)]
pub(crate) struct JointText {
    /// `<axis>` was written.
    pub axis: bool,
    /// `<limit lower=...>` was written.
    pub lower: bool,
    /// `<limit upper=...>` was written.
    pub upper: bool,
}

/// The text urdf-rs is given, and what the first pass found.
#[derive(Debug, Default)]
pub(crate) struct Prepared {
    /// The document with the completed attributes, if anything was completed.
    pub text: Option<String>,
    /// What was completed.
    pub notes: Vec<Note>,
    /// Per joint name.
    pub joints: HashMap<String, JointText>,
}

/// Attributes urdf-rs requires, by element and the element it must be in
/// (`None`: anywhere).
const REQUIRED_ATTRIBUTES: [(&str, &str, &[&str]); 16] = [
    ("link", "robot", &["name"]),
    ("joint", "robot", &["name", "type"]),
    ("parent", "joint", &["link"]),
    ("child", "joint", &["link"]),
    ("axis", "joint", &["xyz"]),
    ("mimic", "joint", &["joint"]),
    ("safety_controller", "joint", &["k_velocity"]),
    ("mass", "inertial", &["value"]),
    ("inertia", "inertial", &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]),
    ("box", "geometry", &["size"]),
    ("cylinder", "geometry", &["radius", "length"]),
    ("capsule", "geometry", &["radius", "length"]),
    ("sphere", "geometry", &["radius"]),
    ("mesh", "geometry", &["filename"]),
    ("color", "material", &["rgba"]),
    ("texture", "material", &["filename"]),
];

/// Child elements urdf-rs requires, by element and the element it is in.
const REQUIRED_CHILDREN: [(&str, &str, &[&str]); 4] = [
    ("joint", "robot", &["parent", "child"]),
    ("inertial", "link", &["mass", "inertia"]),
    ("visual", "link", &["geometry"]),
    ("collision", "link", &["geometry"]),
];

/// The joint types of the URDF specification.
const JOINT_TYPES: [&str; 7] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "spherical",
];

/// An open element: its name, line, parent's name and children seen.
struct Open {
    name: Vec<u8>,
    line: usize,
    parent: Vec<u8>,
    children: Vec<Vec<u8>>,
}

/// The required children `open` lacks, as problems.
fn missing_children(open: &Open, problems: &mut Vec<MorphologyError>) {
    for (element, parent, children) in REQUIRED_CHILDREN {
        if open.name == element.as_bytes() && open.parent == parent.as_bytes() {
            for child in children {
                if !open.children.iter().any(|c| c == child.as_bytes()) {
                    problems.push(MorphologyError::MissingPart {
                        line: open.line,
                        element: element.to_string(),
                        part: format!("<{child}> element"),
                    });
                }
            }
        }
    }
}

/// A byte offset and the text inserted there.
type Insertion = (usize, &'static str);

/// Counts lines up to a byte offset incrementally (offsets only grow).
struct Lines<'a> {
    text: &'a [u8],
    offset: usize,
    line: usize,
}

impl Lines<'_> {
    fn at(&mut self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        if offset > self.offset {
            self.line += self.text[self.offset..offset]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            self.offset = offset;
        }
        self.line
    }
}

fn attribute(e: &BytesStart<'_>, key: &[u8]) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == key)
        .map(|a| String::from_utf8_lossy(&a.value).into_owned())
}

fn has_attribute(e: &BytesStart<'_>, key: &[u8]) -> bool {
    e.attributes().flatten().any(|a| a.key.as_ref() == key)
}

/// Whether a child of `<robot>` named `name` is an extension element (not
/// a link, a joint or a material).
fn is_extension(name: &[u8]) -> bool {
    !matches!(name, b"link" | b"joint" | b"material")
}

/// The first pass (see the module documentation).
pub(crate) fn prepare(text: &str) -> Result<Prepared, MorphologyError> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut lines = Lines {
        text: text.as_bytes(),
        offset: 0,
        line: 1,
    };
    let mut prepared = Prepared::default();
    let mut insertions: Vec<Insertion> = Vec::new();
    let mut unnamed_materials = Vec::new();
    // Extension elements (children of <robot> other than links, joints and
    // materials: <gazebo>, <transmission>, ...), by name, and how many.
    let mut extensions: Vec<(String, usize)> = Vec::new();
    let mut without_velocity = Vec::new();
    // The open elements, and the joint we are in.
    let mut stack: Vec<Open> = Vec::new();
    let mut problems: Vec<MorphologyError> = Vec::new();
    let mut joint: Option<String> = None;
    let mut elements = 0usize;
    loop {
        let start = reader.buffer_position() as usize;
        let event = reader.read_event().map_err(|e| {
            let at = reader.error_position() as usize;
            MorphologyError::Xml {
                message: format!("line {}: {e}", lines.at(at)),
                source: Some(Box::new(e)),
            }
        })?;
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                if let Some(open) = stack.pop() {
                    if open.name == b"joint" {
                        joint = None;
                    }
                    missing_children(&open, &mut problems);
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().as_ref().to_vec();
        // The tag starts at the first '<' at or after `start` (text events
        // are separate, so this is `start` itself in practice).
        let tag = text
            .get(start..)
            .and_then(|t| t.find('<'))
            .map_or(start, |i| start + i);
        let line = lines.at(tag);
        if name.starts_with(b"xacro:") {
            return Err(MorphologyError::Xml {
                message: format!(
                    "line {line}: <{}> is a xacro macro: expand the file first (`xacro arm.urdf.xacro > arm.urdf`)",
                    String::from_utf8_lossy(&name)
                ),
                source: None,
            });
        }
        elements += 1;
        if elements > MAX_ELEMENTS {
            return Err(MorphologyError::TooManyElements {
                line,
                limit: MAX_ELEMENTS,
            });
        }
        let depth = stack.len() + 1;
        if depth > MAX_NESTING {
            return Err(MorphologyError::TooDeep {
                depth,
                limit: MAX_NESTING,
            });
        }
        let after_name = tag + 1 + name.len();
        let parent: Vec<u8> = stack.last().map_or(Vec::new(), |o| o.name.clone());
        let parent = parent.as_slice();
        for (element, inside, attributes) in REQUIRED_ATTRIBUTES {
            if name == element.as_bytes() && parent == inside.as_bytes() {
                for a in attributes {
                    if !has_attribute(e, a.as_bytes()) {
                        problems.push(MorphologyError::MissingPart {
                            line,
                            element: element.to_string(),
                            part: format!("{a}=\"...\" attribute"),
                        });
                    }
                }
            }
        }
        if name == b"joint"
            && parent == b"robot"
            && let Some(t) = attribute(e, b"type")
            && !JOINT_TYPES.contains(&t.as_str())
        {
            problems.push(MorphologyError::Xml {
                message: format!(
                    "line {line}: joint type '{t}' is not a URDF joint type ({})",
                    JOINT_TYPES.join(", ")
                ),
                source: None,
            });
        }
        // Only the elements with required children keep theirs.
        if let Some(open) = stack.last_mut()
            && REQUIRED_CHILDREN
                .iter()
                .any(|(e, _, _)| open.name == e.as_bytes())
        {
            open.children.push(name.clone());
        }
        let top_level = stack.len() == 1 && parent == b"robot";
        let in_extension = stack.get(1).is_some_and(|o| is_extension(&o.name));
        if top_level && is_extension(&name) {
            let n = String::from_utf8_lossy(&name).into_owned();
            match extensions.iter_mut().find(|(e, _)| *e == n) {
                Some((_, count)) => *count += 1,
                None => extensions.push((n, 1)),
            }
        }
        match name.as_slice() {
            // What an extension holds is not URDF (a Gazebo <material> is a
            // name in its text): urdf-rs skips it, and so does this pass.
            _ if in_extension => {}
            b"joint" if parent == b"robot" => {
                let n = attribute(e, b"name").unwrap_or_default();
                prepared.joints.insert(n.clone(), JointText::default());
                joint = if empty { None } else { Some(n) };
            }
            b"material" if !has_attribute(e, b"name") => {
                insertions.push((after_name, " name=\"\""));
                unnamed_materials.push(line);
            }
            b"axis" => {
                if let Some(j) = joint.as_ref().and_then(|j| prepared.joints.get_mut(j)) {
                    j.axis = true;
                }
            }
            b"limit" if joint.is_some() => {
                let j = joint.clone().unwrap_or_default();
                if let Some(jt) = prepared.joints.get_mut(&j) {
                    jt.lower = has_attribute(e, b"lower");
                    jt.upper = has_attribute(e, b"upper");
                }
                if !has_attribute(e, b"velocity") {
                    insertions.push((after_name, " velocity=\"0\""));
                    without_velocity.push(j);
                }
            }
            _ => {}
        }
        let open = Open {
            name,
            line,
            parent: parent.to_vec(),
            children: Vec::new(),
        };
        if empty {
            missing_children(&open, &mut problems);
        } else {
            stack.push(open);
        }
        if problems.len() >= crate::model::selection::LISTED_NAMES {
            break;
        }
    }
    match problems.len() {
        0 => {}
        1 => return Err(problems.remove(0)),
        _ => {
            return Err(MorphologyError::Several {
                problems,
                hint: String::new(),
            });
        }
    }
    if !unnamed_materials.is_empty() {
        prepared.notes.push(Note::UnnamedMaterial {
            lines: capped_list(unnamed_materials.iter().map(|l| l.to_string()), ""),
            count: unnamed_materials.len(),
        });
    }
    if !extensions.is_empty() {
        let gazebo = extensions
            .iter()
            .find(|(e, _)| e == "gazebo")
            .map_or(0, |(_, n)| *n);
        let others: Vec<String> = extensions
            .iter()
            .filter(|(e, _)| e != "gazebo")
            .map(|(e, n)| format!("{n} <{e}>"))
            .collect();
        prepared.notes.push(Note::ExtensionsIgnored {
            gazebo,
            others: others.join(", "),
        });
    }
    if !without_velocity.is_empty() {
        prepared.notes.push(Note::LimitWithoutVelocity {
            joints: capped_list(without_velocity.iter().map(String::as_str), "'"),
            count: without_velocity.len(),
        });
    }
    prepared.text = if insertions.is_empty() {
        None
    } else {
        let extra: usize = insertions.iter().map(|(_, s)| s.len()).sum();
        let mut out = String::with_capacity(text.len() + extra);
        let mut from = 0;
        for (at, s) in insertions {
            out.push_str(&text[from..at]);
            out.push_str(s);
            from = at;
        }
        out.push_str(&text[from..]);
        Some(out)
    };
    Ok(prepared)
}
