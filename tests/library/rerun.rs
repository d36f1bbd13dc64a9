//! The rerun stream, read back with rerun's own decoder: the entities a
//! newcomer is told about exist, every update is logged once, and the
//! values are the session's own.

use std::path::Path;
use std::process::Command;

use crate::common::root;
use pdff::observer::RerunSink;
use pdff::observer::rerun::{Readback, RerunObserver, Stream};
use pdff::prelude::*;

const UPDATES: usize = 12;

/// A viewer executable that exists nowhere.
const NO_VIEWER: &str = "rerun-viewer-that-is-not-installed";

fn human() -> Morphology {
    Morphology::from_file(root().join("urdf/human.urdf")).unwrap()
}

fn config() -> SessionConfig {
    SessionConfig {
        updates: UPDATES,
        ..SessionConfig::default()
    }
}

/// Runs a session of the human arm under an observer writing to `rec`.
fn stream_session(rec: &rerun::RecordingStream, arm: &Morphology, prefix: &str) -> SessionRecord {
    let session = Session::new(arm, [0.0, 0.85], config(), 3).unwrap();
    let mut observer = RerunObserver::new(rec, &session, prefix).unwrap();
    session.run(&mut [&mut observer]).unwrap()
}

fn in_memory(arm: &Morphology, prefix: &str) -> (SessionRecord, Readback) {
    let (rec, storage) = rerun::RecordingStreamBuilder::new("pdff_test").memory().unwrap();
    let record = stream_session(&rec, arm, prefix);
    rec.flush_blocking().unwrap();
    let readback = Readback::from_messages(&storage.take()).unwrap();
    (record, readback)
}

fn session_entities(prefix: &str, dofs: usize) -> Vec<String> {
    let mut e: Vec<String> = [
        "arm/joints",
        "arm/links",
        "arm/path",
        "arm/rollouts",
        "arm/strobe",
        "arm/target",
    ]
    .iter()
    .chain(&[
        "cost/acceleration",
        "cost/comfort",
        "cost/reach",
        "cost/total",
        "exploration/total",
    ])
    .map(|s| s.to_string())
    .collect();
    for m in 1..=dofs {
        e.push(format!("exploration/lambda/joint_{m}"));
        e.push(format!("exploration/relative/joint_{m}"));
    }
    e.iter().map(|p| format!("{prefix}{p}")).collect()
}

#[test]
fn every_documented_entity_is_logged() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    let paths = readback.entity_paths();
    for entity in session_entities("/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
}

#[test]
fn curves_are_the_sessions_numbers_once_per_update() {
    let arm = human();
    let (record, readback) = in_memory(&arm, "");
    // Updates 1..=N before each update, and N + 1 after the last.
    let expected: Vec<i64> = (1..=UPDATES as i64 + 1).collect();
    let lambda_1 = readback.scalars("exploration/lambda/joint_1");
    assert_eq!(lambda_1.iter().map(|p| p.0).collect::<Vec<_>>(), expected);
    assert_eq!(
        lambda_1[0].1,
        config().optimizer.lambda_init,
        "lambda_1 at update 1 is lambda_init"
    );
    for m in 0..6 {
        let logged = readback.scalars(&format!("exploration/lambda/joint_{}", m + 1));
        for (u, lambdas) in record.lambdas.iter().enumerate() {
            assert_eq!(logged[u].1, lambdas[m], "joint {} update {}", m + 1, u + 1);
        }
        assert_eq!(logged[UPDATES].1, record.final_lambdas[m]);
    }
    // Relative exploration sums to 1; the total is Σ lambda.
    let total = readback.scalars("exploration/total");
    for u in 0..=UPDATES {
        let sum: f64 = (1..=6)
            .map(|m| readback.scalars(&format!("exploration/relative/joint_{m}"))[u].1)
            .sum();
        assert!((sum - 1.0).abs() < 1e-12, "update {}: {sum}", u + 1);
    }
    assert_eq!(total[4].1, record.lambdas[4].iter().sum::<f64>());
    let cost = readback.scalars("cost/total");
    let reach = readback.scalars("cost/reach");
    for (u, c) in record.mean_costs.iter().enumerate() {
        assert_eq!(cost[u].1, c.total());
        assert_eq!(reach[u].1, c.reach);
    }
    assert_eq!(cost[UPDATES].1, record.final_cost.total());
}

#[test]
fn the_arm_drawn_is_the_movement_learned() {
    let arm = human();
    let (record, readback) = in_memory(&arm, "run");
    let steps = config().policy.timing.n_steps();
    // The learned (final) movement's end-effector path passes through the
    // session's final tip at the terminal step.
    let path = readback.strips_at("run/arm/path", UPDATES as i64 + 1);
    assert_eq!(path.len(), 1);
    assert_eq!(path[0].len(), steps);
    let terminal = config().cost.terminal.step(&config().policy.timing);
    let tip = path[0][terminal];
    assert!(
        (tip[0] as f64 - record.final_tip[0]).abs() < 1e-5,
        "{tip:?} vs {:?}",
        record.final_tip
    );
    assert!(
        (tip[1] as f64 - record.final_tip[1]).abs() < 1e-5,
        "{tip:?} vs {:?}",
        record.final_tip
    );
    // K exploratory rollouts per update, none after the last.
    let rollouts = readback.strips_at("run/arm/rollouts", 1);
    assert_eq!(rollouts.len(), config().optimizer.samples);
    assert!(rollouts.iter().all(|r| r.len() == steps));
    assert!(
        readback
            .strips_at("run/arm/rollouts", UPDATES as i64 + 1)
            .is_empty()
    );
    // Links: one segment per joint, the first starting at the base.
    // Links: at each step one segment per joint, the first from the base.
    let links = readback.strips_at("run/arm/links", 1);
    assert_eq!(links.len(), 6 * steps);
    assert!(links.iter().step_by(6).all(|s| s[0] == [0.0, 0.0]));
    assert!(links.iter().all(|s| s.len() == 2));
    assert_eq!(readback.updates("run/arm/links").len(), steps * (UPDATES + 1));
}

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
    stream
        .send_blueprint(pdff::observer::rerun::session_blueprint(&["a".into()]))
        .unwrap();
    let record = stream_session(stream.recording(), &arm, "a");
    stream.finish().unwrap();
    let readback = Readback::from_file(&file).unwrap();
    let paths = readback.entity_paths();
    for entity in session_entities("/a/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
    // The blueprint goes to its own store, not into the data.
    assert!(paths.iter().all(|p| p.starts_with("/a/")), "{paths:?}");
    let lambda_3 = readback.scalars("a/exploration/lambda/joint_3");
    assert_eq!(lambda_3.len(), UPDATES + 1);
    assert_eq!(lambda_3[UPDATES].1, record.final_lambdas[2]);
}

#[test]
fn spawn_without_a_viewer_saves_the_file_and_says_how_to_view_it() {
    let dir = tempfile::tempdir().unwrap();
    // An empty PATH: no `rerun` viewer to be found.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(["learn", "--urdf"])
        .arg(root().join("urdf/human.urdf"))
        .args(["--updates", "5", "--rerun", "spawn", "-q"])
        .env("PATH", dir.path())
        .env_remove(pdff::observer::rerun::VIEWER_VARIABLE)
        .current_dir(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("no `rerun` viewer on PATH"), "{err}");
    assert!(err.contains("rerun learn_human.rrd"), "{err}");
    assert!(
        err.contains("cargo install rerun-cli --locked --version 0.36"),
        "{err}"
    );
    let readback = Readback::from_file(&dir.path().join("learn_human.rrd")).unwrap();
    assert_eq!(readback.scalars("exploration/total").len(), 6);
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
    // The study's aggregate equals the curves CSV written beside it.
    let csv = std::fs::read_to_string(out.join("paper/curves_human.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = header
        .iter()
        .position(|h| *h == "relative_1")
        .expect("relative_1 column");
    let from_csv: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(column).unwrap().parse().unwrap())
        .collect();
    let logged: Vec<f64> = readback
        .scalars("paper/human/study/exploration/relative/joint_1")
        .iter()
        .map(|p| p.1)
        .collect();
    assert_eq!(logged.len(), 8);
    for (a, b) in logged.iter().zip(&from_csv) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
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
        .env(pdff::observer::rerun::VIEWER_VARIABLE, NO_VIEWER);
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
    assert!(out.contains(&format!("no `{NO_VIEWER}` viewer on PATH")), "{out}");
    assert!(out.contains("rerun human_urdf.rrd"), "{out}");
    let readback = Readback::from_file(&dir.path().join("human_urdf.rrd")).unwrap();
    let lambda_1 = readback.scalars("exploration/lambda/joint_1");
    assert_eq!(lambda_1.len(), 101);
    assert_eq!(lambda_1[0].1, 0.05);
}
