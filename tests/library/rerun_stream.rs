//! Delivering the stream: never a hang, never a lost result. Each test runs
//! `pdff learn` against a real gRPC endpoint (rerun's message-proxy
//! protocol, served in-process by `viewer_server`), or against nothing, or
//! with a viewer that cannot start, and checks the time it took, the CSV,
//! and where the recording went.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::common::root;
use crate::viewer_server::{Server, free_port, url};
use pdff::observer::rerun::{PORT_VARIABLE, Readback, VIEWER_VARIABLE};

const UPDATES: usize = 20;

/// How long the test server may take to decode what pdff delivered: pdff
/// has returned by then, so this bounds only the test's own decoding (rerun
/// unoptimised in the dev profile, two cores shared with the other tests),
/// which took over 10 s in a full `cargo test` at load 7.
const DECODE_TIME: Duration = Duration::from_secs(60);

/// `pdff learn` of the human arm in `dir` with `--rerun SINK`, a CSV, and
/// `extra` arguments; not yet waited for.
fn learn(dir: &Path, sink: &str, extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_pdff"));
    c.current_dir(dir)
        .arg("learn")
        .arg("--urdf")
        .arg(root().join("urdf/human.urdf"))
        .args([
            "--updates",
            &UPDATES.to_string(),
            "-q",
            "--out",
            "run.csv",
            "--rerun",
            sink,
        ])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    c
}

/// Runs `command`, failing the test if it takes longer than `limit`.
fn within(mut command: Command, limit: Duration) -> (Output, Duration) {
    let start = Instant::now();
    let mut child = command.spawn().unwrap();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("pdff did not return within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    (child.wait_with_output().unwrap(), start.elapsed())
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The CSV of a learn run: a header and one row per update.
fn assert_csv(dir: &Path) {
    let csv = std::fs::read_to_string(dir.join("run.csv")).expect("the CSV is written");
    assert_eq!(csv.lines().count(), UPDATES + 1, "{csv}");
}

/// A recording of the whole session.
fn assert_whole(readback: &Readback) {
    assert_whole_of(readback, "");
}

/// [`assert_whole`], with `context` (what pdff said, what a server
/// received) in the failure messages.
fn assert_whole_of(readback: &Readback, context: &str) {
    assert_eq!(
        readback.scalars("exploration/lambda/joint_1").len(),
        UPDATES + 1,
        "every update and the learned movement{context}"
    );
    assert!(
        readback.entity_paths().contains(&"/arm/links".to_string()),
        "the arm{context}"
    );
    assert!(!readback.views().is_empty(), "and its layout{context}");
}

/// What a server received and what pdff said, for a failure message.
fn delivered(server: &Server, err: &str) -> String {
    format!(
        "\nthe server decoded {} messages; pdff said:\n{err}",
        server.messages().len()
    )
}

#[test]
fn connect_with_no_viewer_listening_returns_in_time_with_the_csv_and_a_fallback_file() {
    let dir = tempfile::tempdir().unwrap();
    let sink = format!("connect={}", url(free_port()));
    let (o, took) = within(
        learn(dir.path(), &sink, &["--rerun-timeout", "2"]),
        Duration::from_secs(10),
    );
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(took < Duration::from_secs(10), "{took:?}");
    assert!(
        text(&o.stdout).contains("final: end effector"),
        "the result is printed"
    );
    assert_csv(dir.path());
    assert!(err.contains("warning: rerun: no viewer answered at"), "{err}");
    assert!(
        err.contains("saved the whole recording to learn_human.rrd"),
        "{err}"
    );
    assert_whole(&Readback::from_file(&dir.path().join("learn_human.rrd")).unwrap());
}

#[test]
fn connect_to_a_listening_viewer_delivers_everything() {
    let dir = tempfile::tempdir().unwrap();
    let port = free_port();
    let server = Server::start(port);
    let sink = format!("connect={}", url(port));
    let (o, _) = within(learn(dir.path(), &sink, &[]), Duration::from_secs(60));
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("has the whole recording"), "{err}");
    assert_csv(dir.path());
    assert!(!dir.path().join("learn_human.rrd").exists(), "no fallback needed");
    let readback = server.wait_for(DECODE_TIME, |r| {
        r.scalars("exploration/lambda/joint_1").len() == UPDATES + 1
    });
    assert_whole_of(&readback, &delivered(&server, &err));
}

#[test]
fn a_viewer_that_starts_late_gets_the_whole_recording() {
    let dir = tempfile::tempdir().unwrap();
    let port = free_port();
    let sink = format!("connect={}", url(port));
    let started = Instant::now();
    let child = learn(dir.path(), &sink, &["--rerun-timeout", "20"])
        .spawn()
        .unwrap();
    // pdff learns (a fraction of a second) and waits for a viewer; one comes.
    std::thread::sleep(Duration::from_millis(1500));
    let server = Server::start(port);
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        started.elapsed() < Duration::from_secs(20),
        "{:?}",
        started.elapsed()
    );
    assert_csv(dir.path());
    assert!(err.contains("has the whole recording"), "{err}");
    let readback = server.wait_for(DECODE_TIME, |r| {
        r.scalars("exploration/lambda/joint_1").len() == UPDATES + 1
    });
    assert_whole_of(&readback, &delivered(&server, &err));
}

/// A stand-in viewer executable: it reports the SDK's version, and when
/// started prints a line on each stream and exits with status 3 (a viewer
/// that cannot open its window).
fn dying_viewer(dir: &Path) -> std::path::PathBuf {
    let path = dir.join("fake_rerun");
    let version = rerun::build_info().version;
    std::fs::write(
        &path,
        format!(
            "#!/bin/sh\nif [ \"$1\" = \"--version\" ]; then echo \"rerun-cli {version} (pdff test stand-in)\"; exit 0; fi\n\
             echo 'fake viewer: cannot open a window' >&2\necho 'fake viewer: stdout'\nexit 3\n"
        ),
    )
    .unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    path
}

#[cfg(unix)]
#[test]
fn spawn_without_a_display_saves_the_file_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let viewer = dying_viewer(dir.path());
    let mut command = learn(dir.path(), "spawn", &[]);
    command
        .env(VIEWER_VARIABLE, &viewer)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    let (o, took) = within(command, Duration::from_secs(10));
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(took < Duration::from_secs(10));
    assert!(err.contains("no display to open a viewer window on"), "{err}");
    assert!(!err.contains("fake viewer"), "the viewer was not started: {err}");
    assert_csv(dir.path());
    assert_whole(&Readback::from_file(&dir.path().join("learn_human.rrd")).unwrap());
}

#[cfg(unix)]
#[test]
fn spawn_with_a_viewer_that_dies_falls_back_and_keeps_its_output_apart() {
    let dir = tempfile::tempdir().unwrap();
    let viewer = dying_viewer(dir.path());
    let port = free_port();
    let mut command = learn(dir.path(), "spawn", &["--rerun-timeout", "2"]);
    command
        .env(VIEWER_VARIABLE, &viewer)
        .env(PORT_VARIABLE, port.to_string())
        .env("DISPLAY", ":31999");
    let (o, took) = within(command, Duration::from_secs(10));
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(took < Duration::from_secs(10));
    assert_csv(dir.path());
    assert!(err.contains("started a viewer on port"), "{err}");
    assert!(err.contains("exited (exit status: 3)"), "{err}");
    assert!(
        !err.contains("fake viewer:"),
        "the viewer's output stays out of pdff's: {err}"
    );
    let log = std::env::temp_dir().join(format!("pdff_rerun_viewer_{port}.log"));
    let logged = std::fs::read_to_string(&log).unwrap();
    assert!(logged.contains("fake viewer: cannot open a window") && logged.contains("fake viewer: stdout"));
    let _ = std::fs::remove_file(log);
    assert_whole(&Readback::from_file(&dir.path().join("learn_human.rrd")).unwrap());
}

#[test]
fn spawn_without_a_viewer_saves_the_file_and_says_how_to_view_it() {
    let dir = tempfile::tempdir().unwrap();
    // An empty PATH: no 'rerun' viewer to be found.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(["learn", "--urdf"])
        .arg(root().join("urdf/human.urdf"))
        .args(["--updates", "5", "--rerun", "spawn", "-q"])
        .env("PATH", dir.path())
        .env_remove(VIEWER_VARIABLE)
        .current_dir(dir.path())
        .output()
        .unwrap();
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("no 'rerun' viewer on PATH"), "{err}");
    assert!(err.contains("rerun learn_human.rrd"), "{err}");
    assert!(
        err.contains("cargo install rerun-cli --locked --version 0.36"),
        "{err}"
    );
    let readback = Readback::from_file(&dir.path().join("learn_human.rrd")).unwrap();
    assert_eq!(readback.scalars("exploration/total").len(), 6);
}

#[test]
fn a_malformed_viewer_url_or_timeout_is_a_usage_error_showing_the_form() {
    for bad in [
        "connect=localhost:9876",
        "connect=rerun+http://127.0.0.1:9876",
        "connect=",
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
            .current_dir(root())
            .args(["learn", "--rerun", bad])
            .output()
            .unwrap();
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(
            err.contains("expected connect=rerun+http://HOST:PORT/proxy, e.g. connect=rerun+http://127.0.0.1:9876/proxy"),
            "{bad}: {err}"
        );
    }
    for bad in ["0", "-1", "nan", "1e9"] {
        let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
            .current_dir(root())
            .args(["learn", "--updates", "2", "--rerun", "connect"])
            .arg(format!("--rerun-timeout={bad}"))
            .output()
            .unwrap();
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains("--rerun-timeout"), "{err}");
        assert!(!err.contains("final"), "refused before learning: {err}");
    }
}
