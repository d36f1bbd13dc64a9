//! Rerun recordings as files and from the command line: a saved file
//! decodes to the same stream, a bad file is refused before learning,
//! `reproduce` streams the study and one session, the `human_urdf` example
//! writes its recording, and a motion out of shape is an error.

use std::path::Path;
use std::process::Command;

use crate::common::root;
use crate::rerun::{UPDATES, config, human, session_entities, stream_session};
use pdff::observer::RerunSink;
use pdff::observer::rerun::{Readback, Stream};

/// A viewer executable that exists nowhere.
const NO_VIEWER: &str = "rerun-viewer-that-is-not-installed";

#[test]
fn a_saved_file_decodes_to_the_same_stream() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("session.rrd");
    let arm = human();
    let stream = Stream::open(&RerunSink::Save(file.clone()), "test", Path::new("unused.rrd"))
        .unwrap()
        .unwrap();
    assert_eq!(stream.file(), Some(file.as_path()));
    assert!(stream.notice().is_none());
    let (record, _) = stream_session(stream.recording(), &arm, [0.0, 0.85], config(), "a");
    assert_eq!(
        stream.finish().unwrap(),
        pdff::observer::Delivery::File(file.clone())
    );
    let readback = Readback::from_file(&file).unwrap();
    let paths = readback.entity_paths();
    for entity in session_entities("/a/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
    // The layout goes to its own store, not into the data.
    assert!(paths.iter().all(|p| p.starts_with("/a/")), "{paths:?}");
    assert!(!readback.views().is_empty());
    let lambda_3 = readback.scalars("a/exploration/lambda/joint_3");
    assert_eq!(lambda_3.len(), UPDATES + 1);
    assert_eq!(lambda_3[UPDATES].1, record.final_lambdas[2]);
}

#[test]
fn a_bad_file_is_refused_before_learning() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no/such/folder/x.rrd");
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--updates", "5", "-q", "--rerun"])
        .arg(format!("save={}", missing.display()))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("does not exist"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!o.stdout.starts_with(b"final"), "learning did not run");
    // Not a file name at all.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--rerun", "save="])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("save=PATH.rrd"));
    // Not a sink.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--rerun", "viewer"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("use off, spawn, connect, connect=URL or save=PATH.rrd"),
        "{err}"
    );
}

#[test]
fn reproduce_streams_the_study_curves_and_one_session() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let file = dir.path().join("study.rrd");
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args([
            "reproduce",
            "--urdf",
            "urdf/human.urdf",
            "--preset",
            "paper",
            "--targets",
            "2",
        ])
        .args([
            "--sessions",
            "2",
            "--updates",
            "8",
            "-q",
            "--rerun-session",
            "2,1",
            "--out",
        ])
        .arg(&out)
        .arg("--rerun")
        .arg(format!("save={}", file.display()))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let readback = Readback::from_file(&file).unwrap();
    let paths = readback.entity_paths();
    for entity in session_entities("/paper/human/session/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
    // The study's curves: mean relative and absolute exploration, the
    // quartile band of each joint's lambda, the total.
    for m in 1..=6 {
        for e in [
            format!("/paper/human/study/exploration/relative/joint_{m}"),
            format!("/paper/human/study/exploration/lambda/joint_{m}"),
            format!("/paper/human/study/exploration/quartiles/joint_{m}/q1"),
            format!("/paper/human/study/exploration/quartiles/joint_{m}/q3"),
        ] {
            assert!(paths.contains(&e), "{e} missing");
        }
    }
    assert!(paths.contains(&"/paper/human/study/exploration/total".to_string()));
    // The study's aggregate equals the curves CSV written beside it.
    let csv = std::fs::read_to_string(out.join("paper/curves_human.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name} column"))
    };
    let from_csv = |name: &str| -> Vec<f64> {
        let c = column(name);
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(c).unwrap().parse().unwrap())
            .collect()
    };
    for (entity, name) in [
        ("paper/human/study/exploration/relative/joint_1", "relative_1"),
        ("paper/human/study/exploration/lambda/joint_2", "lambda_2"),
        ("paper/human/study/exploration/quartiles/joint_3/q3", "q3_3"),
        ("paper/human/study/exploration/total", "total"),
    ] {
        let logged: Vec<f64> = readback.scalars(entity).iter().map(|p| p.1).collect();
        let expected = from_csv(name);
        assert_eq!(logged.len(), 8, "{entity}");
        for (a, b) in logged.iter().zip(&expected) {
            assert!((a - b).abs() <= 1e-5 * b.abs().max(1e-3), "{entity}: {a} vs {b}");
        }
    }
    // Tabs named for what they hold.
    let names = readback.container_names();
    for tab in [
        "paper human: study of 4 sessions",
        "paper human: session 2,1, target (0.4, 0.4)",
    ] {
        assert!(names.iter().any(|n| n == tab), "no tab '{tab}' in {names:?}");
    }
    // Out of range: refused before the study runs.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args([
            "reproduce",
            "--targets",
            "2",
            "--rerun-session",
            "3,1",
            "--rerun",
            "off",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--rerun-session"));
}

/// `cargo run --example human_urdf` on a machine without a viewer exits 0
/// and writes `human_urdf.rrd` (run through cargo, as a newcomer would;
/// the example is already built by `cargo test`, so this only runs it).
#[test]
fn the_human_urdf_example_writes_its_recording() {
    let cargo = std::env::var_os("CARGO").expect("run under cargo test");
    let dir = tempfile::tempdir().unwrap();
    let mut command = Command::new(&cargo);
    // cargo test sets the package's CARGO_* variables for the test; build
    // scripts watch some of them, so a nested cargo would rebuild.
    for (key, _) in std::env::vars_os() {
        let key = key.to_string_lossy().into_owned();
        let ours = [
            "CARGO_MANIFEST_",
            "CARGO_PKG_",
            "CARGO_CRATE_",
            "CARGO_BIN_",
            "CARGO_PRIMARY_",
            "CARGO_TARGET_TMPDIR",
        ];
        if ours.iter().any(|p| key.starts_with(p)) {
            command.env_remove(&key);
        }
    }
    command
        .args(["run", "--quiet", "--example", "human_urdf", "--manifest-path"])
        .arg(root().join("Cargo.toml"))
        .current_dir(dir.path())
        // No viewer, even on a machine that has one (PATH must stay as it
        // is: build scripts watch it).
        .env("PDFF_RERUN_VIEWER", NO_VIEWER);
    if !cfg!(debug_assertions) {
        command.arg("--release");
    }
    let o = command.output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.contains(&format!("no '{NO_VIEWER}' viewer on PATH")), "{out}");
    assert!(out.contains("rerun human_urdf.rrd"), "{out}");
    let readback = Readback::from_file(&dir.path().join("human_urdf.rrd")).unwrap();
    let lambda_1 = readback.scalars("exploration/lambda/joint_1");
    assert_eq!(lambda_1.len(), 101);
    assert_eq!(lambda_1[0].1, 0.05);
}

#[test]
fn a_motion_out_of_shape_is_an_error_not_a_panic() {
    let (rec, _storage) = rerun::RecordingStreamBuilder::new("pdff_test").memory().unwrap();
    let mut m = pdff::sim::Motion::default();
    m.time.push(0.0);
    let err = pdff::observer::rerun::log_motion(&rec, "t", &human(), &m, [0.0, -9.81])
        .unwrap_err()
        .to_string();
    assert!(err.contains("invalid angles = 0 rows for 1 times"), "{err}");
}
