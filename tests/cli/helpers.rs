//! Helpers of the command-line tests: run pdff, read its output, compare folders.

use std::process::{Command, Output};

use crate::common::*;

pub fn pdff(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs")
}

pub fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

/// Asserts a failure with `code` whose stderr contains every `needle`.
pub fn fails_with(o: &Output, code: i32, needles: &[&str]) {
    let (out, err) = text(o);
    assert_eq!(o.status.code(), Some(code), "stdout: {out}\nstderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

/// Every file under `dir`, by path relative to it, with its bytes.
pub fn tree(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    fn walk(
        base: &std::path::Path,
        dir: &std::path::Path,
        out: &mut std::collections::BTreeMap<String, Vec<u8>>,
    ) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return; // not there (yet)
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                let rel = p.strip_prefix(base).unwrap().display().to_string();
                // A temporary file of a running writer may be renamed away
                // between listing and reading.
                match std::fs::read(&p) {
                    Ok(bytes) => {
                        out.insert(rel, bytes);
                    }
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                    Err(e) => panic!("{}: {e}", p.display()),
                }
            }
        }
    }
    let mut out = std::collections::BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Asserts that two study folders hold the same files with the same bytes.
pub fn same_tree(a: &std::path::Path, b: &std::path::Path) {
    let (ta, tb) = (tree(a), tree(b));
    assert_eq!(
        ta.keys().collect::<Vec<_>>(),
        tb.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (name, bytes) in &ta {
        assert!(*bytes == tb[name], "{name} differs");
    }
}

pub fn session_files(dir: &std::path::Path) -> usize {
    tree(dir)
        .keys()
        .filter(|k| k.contains("sessions/") && k.ends_with(".bin"))
        .count()
}

pub const SMALL_STUDY: [&str; 11] = [
    "reproduce",
    "--urdf",
    "urdf/human.urdf",
    "urdf/three_link.urdf",
    "--targets",
    "2",
    "--sessions",
    "3",
    "--updates",
    "10",
    "--no-timings",
];

/// The arguments of [`small_study`] into `out`, then `extra`.
pub fn small_study_args<'a>(out: &'a std::path::Path, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args: Vec<&str> = SMALL_STUDY.to_vec();
    args.extend(["-q", "--out", out.to_str().unwrap()]);
    args.extend(extra);
    args
}

pub fn small_study(out: &std::path::Path, extra: &[&str]) -> Output {
    pdff(&small_study_args(out, extra))
}

/// A small `pdff paper` into `out` (1 target, 2 sessions, 5 updates, 2 E3
/// draws), then `extra`.
pub fn small_paper(out: &std::path::Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "paper",
        "--targets",
        "1",
        "--sessions",
        "2",
        "--updates",
        "5",
        "--draws",
        "2",
        "--no-timings",
        "-q",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    pdff(&args)
}
