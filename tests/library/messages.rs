//! The library's messages speak of parameters, never of command-line flags
//! (issue 34, "One front door"): the library is used from the command
//! line, from Python and from Rust, and only the door knows its spelling
//! (`--lock`, `lock=`, `Selection::lock`). Reads every file of `src/` but
//! the binary's and fails on a string literal holding a `--flag`; the
//! messages name their parameters in backticks, which each door spells.

use std::path::{Path, PathBuf};

use std::error::Error as _;

use pdff::error::{
    Error, IoError, MorphologyError, ObstacleError, OutputError, PARAMETERS, StoreError, spell_parameters,
};
use pdff::model::{Morphology, Selection};
use pdff::reproduce::Folder;
use pdff::reproduce::plan::StudyPlan;
use pdff::sim::Obstacle;
use pdff::study::Silent;

use crate::common::root;

/// The string literals that must name flags, by file, each with a part of
/// its text; nothing else in the library may.
const ALLOWED: [(&str, &str, &str); 6] = [
    (
        "src/observer/rerun/viewer.rs",
        "cargo install rerun-cli --locked --version",
        "the command that installs the viewer: cargo's flags",
    ),
    (
        "src/observer/rerun/viewer.rs",
        "--version",
        "an argument pdff gives the rerun viewer",
    ),
    (
        "src/observer/rerun/viewer.rs",
        "--port=",
        "an argument pdff gives the rerun viewer",
    ),
    (
        "src/observer/rerun/viewer.rs",
        "--memory-limit=75%",
        "an argument pdff gives the rerun viewer",
    ),
    (
        "src/observer/rerun/viewer.rs",
        "--expect-data-soon",
        "an argument pdff gives the rerun viewer",
    ),
    (
        "src/output/robustness.rs",
        "`pdff reproduce --seeds",
        "a command line quoted in a report file, which must stay byte for byte as it is",
    ),
];

/// Every `.rs` file under `dir`, but those of `src/bin/`.
fn library_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "bin") {
                library_files(&p, out);
            }
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The string literals of Rust `source` (plain, byte and raw strings, as
/// written, escapes included), with their lines; comments, doc comments
/// and character literals are skipped.
fn string_literals(source: &str) -> Vec<(usize, &str)> {
    let bytes = source.as_bytes();
    let n = bytes.len();
    let line = |at: usize| source[..at].matches('\n').count() + 1;
    let ident = |at: usize| bytes[at].is_ascii_alphanumeric() || bytes[at] == b'_';
    let mut found = Vec::new();
    let mut i = 0;
    while i < n {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                i = source[i..].find('\n').map_or(n, |j| i + j);
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let mut depth = 1;
                i += 2;
                while i < n && depth > 0 {
                    if source[i..].starts_with("/*") {
                        depth += 1;
                        i += 2;
                    } else if source[i..].starts_with("*/") {
                        depth -= 1;
                        i += 2;
                    } else {
                        i += 1;
                    }
                }
            }
            b'r' if i == 0 || !ident(i - 1) || (bytes[i - 1] == b'b' && (i < 2 || !ident(i - 2))) => {
                let mut j = i + 1;
                while j < n && bytes[j] == b'#' {
                    j += 1;
                }
                if j < n && bytes[j] == b'"' {
                    let close = format!("\"{}", "#".repeat(j - i - 1));
                    let end = source[j + 1..].find(&close).map_or(n, |e| j + 1 + e);
                    found.push((line(i), &source[j + 1..end]));
                    i = (end + close.len()).min(n);
                } else {
                    i += 1;
                }
            }
            b'"' => {
                let mut j = i + 1;
                while j < n && bytes[j] != b'"' {
                    j += if bytes[j] == b'\\' { 2 } else { 1 };
                }
                found.push((line(i), &source[i + 1..j.min(n)]));
                i = j + 1;
            }
            b'\'' => {
                // A character literal ('"', '\'', 'é') or a lifetime ('a).
                if bytes.get(i + 1) == Some(&b'\\') {
                    i = source[i + 3..].find('\'').map_or(n, |j| i + 3 + j + 1);
                } else {
                    let next = source[i + 1..].chars().next().map_or(1, char::len_utf8);
                    i += if bytes.get(i + 1 + next) == Some(&b'\'') {
                        next + 2
                    } else {
                        1
                    };
                }
            }
            _ => i += 1,
        }
    }
    found
}

/// Whether `text` holds a flag: `--` and a lowercase letter, not after another `-`.
fn names_a_flag(text: &str) -> bool {
    let b = text.as_bytes();
    (0..b.len().saturating_sub(2)).any(|i| {
        b[i] == b'-' && b[i + 1] == b'-' && b[i + 2].is_ascii_lowercase() && (i == 0 || b[i - 1] != b'-')
    })
}

#[test]
fn the_scan_finds_literals_and_skips_comments_and_characters() {
    let source = "// \"--no\"\n/* \"--no\" */ let a = '\"'; let b = \"--yes\"; let c: &'a str = r#\"--raw\"#; let d = '\\'';\nlet e = \"x\\\"--esc\";";
    let got: Vec<(usize, &str)> = string_literals(source);
    assert_eq!(got, [(2, "--yes"), (2, "--raw"), (3, "x\\\"--esc")]);
    assert!(
        names_a_flag("give --tip")
            && names_a_flag("--rerun")
            && !names_a_flag("|---|")
            && !names_a_flag("a -- b")
    );
}

#[test]
fn no_message_of_the_library_names_a_command_line_flag() {
    let root = root();
    let mut files = Vec::new();
    library_files(&root.join("src"), &mut files);
    assert!(files.len() > 50, "{} files", files.len());
    let mut flags = Vec::new();
    for file in &files {
        let relative = file
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let source = std::fs::read_to_string(file).unwrap();
        for (line, literal) in string_literals(&source) {
            let allowed = ALLOWED
                .iter()
                .any(|(f, part, _)| *f == relative && literal.contains(part));
            if names_a_flag(literal) && !allowed {
                flags.push(format!("{relative}:{line}: \"{literal}\""));
            }
        }
    }
    assert!(
        flags.is_empty(),
        "the library names parameters (`lock`, see pdff::error), the doors spell them as flags; \
         these literals name flags:\n{}",
        flags.join("\n")
    );
}

/// Every word in backticks of `literal` that looks like a parameter's name (snake_case).
fn backticked_names(literal: &str) -> Vec<&str> {
    literal
        .split('`')
        .skip(1)
        .step_by(2)
        .filter(|w| {
            w.starts_with(|c: char| c.is_ascii_lowercase())
                && w.chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        })
        .collect()
}

#[test]
fn every_parameter_a_message_names_is_one_the_doors_spell() {
    // A word in backticks is a parameter (pdff::error::PARAMETERS), which
    // the doors rewrite; anything else in backticks would be left as it is.
    // The report's preset label is text of a file, not a message.
    let allowed = [("src/output/robustness.rs", "matlab2013")];
    let root = root();
    let mut files = Vec::new();
    library_files(&root.join("src"), &mut files);
    let mut unknown = Vec::new();
    let mut named = std::collections::BTreeSet::new();
    for file in &files {
        let relative = file
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let source = std::fs::read_to_string(file).unwrap();
        for (line, literal) in string_literals(&source) {
            // A parameter's name as a literal of its own: a ParameterError's
            // or a RequestError's name, which their messages put in backticks.
            if PARAMETERS.contains(&literal) {
                named.insert(literal.to_string());
            }
            for name in backticked_names(literal) {
                if PARAMETERS.contains(&name) {
                    named.insert(name.to_string());
                } else if !allowed.contains(&(relative.as_str(), name)) {
                    unknown.push(format!("{relative}:{line}: `{name}`"));
                }
            }
        }
    }
    assert!(
        unknown.is_empty(),
        "not in pdff::error::PARAMETERS:\n{}",
        unknown.join("\n")
    );
    // Every parameter is named somewhere (`joints` and `lock` also through UnknownJoint's role).
    for p in PARAMETERS {
        assert!(named.contains(*p), "no message names `{p}`");
    }
}

/// The message of loading `urdf/robots/ur_like.urdf` with `selection`.
fn ur_like(selection: Selection) -> MorphologyError {
    Morphology::loader()
        .selection(selection)
        .file(root().join("urdf/robots/ur_like.urdf"))
        .unwrap_err()
}

#[test]
fn selection_errors_name_their_parameter_in_backticks_for_every_door_to_spell() {
    let e = ur_like(Selection::all().lock("nope", 1.0)).to_string();
    assert!(
        e.contains("`lock` names joint 'nope', which the URDF does not have"),
        "{e}"
    );
    let flag = |name: &str| Some(format!("--{}", name.replace('_', "-")));
    let keyword = |name: &str| Some(format!("{name}="));
    assert!(
        spell_parameters(&e, flag).contains("--lock names joint 'nope'"),
        "{e}"
    );
    assert!(
        spell_parameters(&e, keyword).contains("lock= names joint 'nope'"),
        "{e}"
    );
    let e =
        ur_like(Selection::joints(["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]).tip("nowhere"));
    assert!(e.to_string().contains("`tip` names link 'nowhere'"), "{e}");
    let e = ur_like(Selection::all()).to_string();
    assert!(e.contains("with `joints` (Selection::joints)"), "{e}");
    assert!(!e.contains("--"), "{e}");
}

/// The names given as a string literal to the constructors of
/// [`pdff::error::ParameterError`] in `source` (and to the helpers that
/// make one: `positive`, `non_negative`, `one_per_joint`, `empty`, and
/// Python's `errors::bad`).
fn parameter_names(source: &str) -> Vec<&str> {
    let mut names = Vec::new();
    for call in [
        "ParameterError::new(",
        "positive(",
        "non_negative(",
        "one_per_joint(",
        "empty(",
        "errors::bad(",
    ] {
        let mut rest = source;
        while let Some(at) = rest.find(call) {
            let before = rest[..at].chars().last();
            rest = &rest[at + call.len()..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                continue; // is_empty(, a longer name
            }
            if let Some(literal) = rest.trim_start().strip_prefix('"') {
                names.push(&literal[..literal.find('"').unwrap_or(0)]);
            }
        }
    }
    names
}

#[test]
fn every_parameter_error_names_its_parameter_in_snake_case() {
    let root = root();
    let mut files = Vec::new();
    library_files(&root.join("src"), &mut files);
    library_files(&root.join("python/src"), &mut files);
    let snake = |n: &str| {
        n.starts_with(|c: char| c.is_ascii_lowercase())
            && n.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
    };
    let mut seen = 0;
    let mut bad = Vec::new();
    for file in &files {
        let source = std::fs::read_to_string(file).unwrap();
        for name in parameter_names(&source) {
            seen += 1;
            if !snake(name) {
                bad.push(format!(
                    "{}: {name:?}",
                    file.strip_prefix(&root).unwrap().display()
                ));
            }
        }
    }
    assert!(seen > 100, "{seen} names");
    assert!(
        bad.is_empty(),
        "ParameterError::name is the parameter's snake_case name; these are not:\n{}",
        bad.join("\n")
    );
}

/// Asserts that `e` is an I/O failure on `path`, with the words `action`,
/// that keeps its [`std::io::Error`] as its source.
fn io_failure(e: &dyn std::error::Error, io: &IoError, action: &str, path: &Path) {
    assert_eq!(io.action, action);
    assert_eq!(io.path, path);
    let message = e.to_string();
    assert!(
        message.starts_with(&format!("cannot {action} '{}': ", path.display())),
        "{message}"
    );
    let source = e.source().unwrap_or_else(|| panic!("no source: {message}"));
    assert!(source.is::<std::io::Error>(), "{source:?}");
}

#[test]
fn every_io_failure_is_one_io_error_naming_its_path_with_the_io_error_as_source() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("missing.urdf");
    let e = Morphology::from_file(&urdf).unwrap_err();
    match &e {
        MorphologyError::Io(io) => io_failure(&e, io, "read URDF file", &urdf),
        other => panic!("{other}"),
    }
    let toml = dir.path().join("missing.toml");
    let e = Obstacle::from_file(&toml).unwrap_err();
    match &e {
        ObstacleError::Io(io) => io_failure(&e, io, "read obstacle file", &toml),
        other => panic!("{other}"),
    }
    // A study whose record (`study.json`) is a folder, not a file.
    let out = dir.path().join("study");
    let record = out.join("study.json");
    std::fs::create_dir_all(&record).unwrap();
    let mut plan = StudyPlan::default();
    plan.targets = 1;
    plan.sessions = 1;
    plan.session.updates = Some(2);
    plan.folder = Folder::new(&out);
    let Err(e) = plan.run(&Silent) else {
        panic!("a record that is a folder is refused");
    };
    match &e {
        Error::Store(StoreError::Io(io)) => io_failure(&e, io, "read", &record),
        other => panic!("{other}"),
    }
    // A result below a file.
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, "").unwrap();
    let e = pdff::output::write_urdf(&blocker.join("arm.urdf"), "text").unwrap_err();
    match &e {
        OutputError::Io(io) => io_failure(&e, io, "write", &blocker),
        other => panic!("{other}"),
    }
    let e = Error::from(IoError::new("write", &blocker, std::io::Error::other("no")));
    assert!(matches!(&e, Error::Io(_)) && e.source().is_some_and(|s| s.is::<std::io::Error>()));
}

#[test]
fn parse_and_encoding_errors_keep_the_parsers_error_as_source() {
    // quick-xml's error (the first pass), urdf-rs's (a field it needs).
    for text in [
        "<robot name=\"r\"><link name=\"a\"></robot>",
        "this is not xml",
        "<robot name=\"r\"><link name=\"a\"><visual><geometry><box size=\"a b c\"/></geometry></visual></link></robot>",
    ] {
        let e = Morphology::from_urdf_str(text).unwrap_err();
        assert!(matches!(e, MorphologyError::Xml { .. }), "{e:?}");
        let source = e.source().unwrap_or_else(|| panic!("no source: {e}"));
        assert!(e.to_string().contains(&source.to_string()), "{e} / {source}");
    }
    // pdff's own refusal has none.
    let e = Morphology::from_urdf_str("<robot name=\"r\"><xacro:macro name=\"m\"/></robot>").unwrap_err();
    assert!(matches!(e, MorphologyError::Xml { source: None, .. }), "{e:?}");

    let e = Obstacle::from_toml_str("[[obstacle]\nshape = ").unwrap_err();
    assert!(matches!(e, ObstacleError::Toml { .. }), "{e:?}");
    assert!(e.source().is_some(), "{e}");
    let e = Obstacle::from_toml_str("[[obstacle]]\nshape = \"cone\"\ncenter = [0, 0]").unwrap_err();
    assert!(matches!(e, ObstacleError::Toml { source: None, .. }), "{e:?}");

    let e = OutputError::from(csv::Error::from(std::io::Error::other("disk full")));
    assert!(e.to_string().starts_with("cannot encode CSV: "), "{e}");
    assert!(e.source().is_some_and(|s| s.is::<csv::Error>()), "{e:?}");
}

/// Opens a stream with the library's one error type.
fn open_stream(sink: &str, fallback: &Path) -> Result<Option<pdff::observer::Live>, Error> {
    let sink: pdff::observer::RerunSink = sink.parse()?;
    Ok(pdff::observer::Live::open(&sink, "test", fallback)?)
}

#[test]
fn a_stream_error_is_one_of_the_librarys_errors() {
    let dir = tempfile::tempdir().unwrap();
    let e = Error::from(pdff::observer::StreamError::Deliver("gone".into()));
    assert!(matches!(e, Error::Stream(_)), "{e:?}");
    assert_eq!(e.to_string(), "cannot deliver the rerun stream: gone");
    let missing = dir.path().join("no/such/x.rrd");
    let e = open_stream(&format!("save={}", missing.display()), &missing).unwrap_err();
    assert!(matches!(e, Error::Stream(_)), "{e:?}");
    assert!(matches!(open_stream("off", &missing), Ok(None)));
    #[cfg(feature = "rerun")]
    {
        // A recording read back that is not there: an I/O error naming it.
        let e = pdff::observer::rerun::Readback::from_file(&missing).unwrap_err();
        match &e {
            pdff::observer::StreamError::Io(io) => io_failure(&e, io, "read", &missing),
            other => panic!("{other}"),
        }
    }
}

#[test]
fn lists_of_names_are_lists_and_print_quoted_and_capped_as_before() {
    use crate::common::{joint, link, revolute, robot, two_link_elements};
    let names = |n: usize| (1..=n).map(|i| format!("j{i}")).collect::<Vec<String>>();
    let e = MorphologyError::UnknownJoint {
        joint: "x".into(),
        role: "lock",
        candidates: names(12),
    };
    assert_eq!(
        e.to_string(),
        "`lock` names joint 'x', which the URDF does not have; its revolute and continuous joints: \
         'j1', 'j2', 'j3', 'j4', 'j5', 'j6', 'j7', 'j8', 'j9', 'j10' and 2 more"
    );
    // The joints form a cycle: no root.
    let cycle = robot(&[
        link("a"),
        link("b"),
        revolute("j1", "a", "b", "0.1 0 0", "0 0 1"),
        revolute("j2", "b", "a", "0.1 0 0", "0 0 1"),
    ]);
    match Morphology::from_urdf_str(&cycle).unwrap_err() {
        MorphologyError::RootNotUnique { roots } => assert!(roots.is_empty()),
        other => panic!("{other}"),
    }
    // Two roots.
    let mut two = two_link_elements();
    two.push(link("loose"));
    let e = Morphology::from_urdf_str(&robot(&two)).unwrap_err();
    match &e {
        MorphologyError::RootNotUnique { roots } => assert_eq!(*roots, ["base", "loose"]),
        other => panic!("{other}"),
    }
    assert!(e.to_string().ends_with("but 'base', 'loose' are roots"), "{e}");
    // Every joint set aside: by kind, each a list.
    let slider = robot(&[
        link("a"),
        link("b"),
        link("c"),
        joint(
            "slider",
            "prismatic",
            "a",
            "b",
            "0 0 0",
            r#"<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>"#,
        ),
        revolute("elbow", "b", "c", "0.1 0 0", "0 0 1"),
    ]);
    let e = Morphology::loader()
        .selection(Selection::all().lock("elbow", 0.0))
        .text(&slider)
        .unwrap_err();
    match &e {
        MorphologyError::NothingToMove { set_aside } => assert_eq!(
            *set_aside,
            [
                ("prismatic".to_string(), vec!["slider".to_string()]),
                ("locked".to_string(), vec!["elbow".to_string()])
            ]
        ),
        other => panic!("{other}"),
    }
    assert_eq!(
        e.to_string(),
        "no revolute or continuous joint to move (ignored: prismatic 'slider'; locked 'elbow')"
    );
}
