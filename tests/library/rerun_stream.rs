//! Delivering the stream: never a hang, never a lost result. Each test runs
//! `pdff learn` against a real gRPC endpoint (rerun's message-proxy
//! protocol, served in-process by `viewer_server`), or against nothing, or
//! with a viewer that cannot start, and checks that it returns, the CSV,
//! what pdff says it waited for, and where the recording went. No test
//! asserts that something is fast: a run that does not return within
//! [`HANG`] fails as a hang, and a test that must not wait for a viewer
//! gives pdff a `--rerun-timeout` longer than that.

use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::common::root;
use crate::viewer_server::{Server, free_port, url};
use pdff::observer::rerun::Readback;

/// The environment variables the guide documents (viewer.md).
const VIEWER_VARIABLE: &str = "PDFF_RERUN_VIEWER";
const PORT_VARIABLE: &str = "PDFF_RERUN_PORT";

const UPDATES: usize = 20;

/// How long a pdff run may take before the test calls it a hang: far more
/// than any run here needs (20 updates, then at most its own
/// `--rerun-timeout` of waiting), so only a hang reaches it.
const HANG: Duration = Duration::from_secs(300);

/// A `--rerun-timeout` longer than [`HANG`]: a run that waited for a viewer
/// would be caught as a hang.
const LONGER_THAN_HANG: &str = "3600";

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

/// Runs `command` to its end, failing the test as a hang if it has not
/// returned within [`HANG`].
fn run(mut command: Command) -> Output {
    finish(command.spawn().unwrap())
}

/// Waits for `child` to end (its output collected), failing the test as a
/// hang if it has not within [`HANG`].
fn finish(mut child: Child) -> Output {
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > HANG {
            let _ = child.kill();
            panic!("pdff did not return within {HANG:?}: a hang");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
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
    let url = url(free_port());
    let sink = format!("connect={url}");
    let o = run(learn(dir.path(), &sink, &["--rerun-timeout", "2"]));
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        text(&o.stdout).contains("final: end effector"),
        "the result is printed"
    );
    assert_csv(dir.path());
    // In time: it gave up after its own timeout, as it says.
    assert!(
        err.contains(&format!("warning: rerun: no viewer answered at {url} within 2 s")),
        "{err}"
    );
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
    let o = run(learn(dir.path(), &sink, &[]));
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
    // A timeout no late viewer reaches: only a viewer that never gets the
    // recording makes pdff give up, and then the test fails on its message.
    let mut child = learn(dir.path(), &sink, &["--rerun-timeout", "240"])
        .spawn()
        .unwrap();
    // pdff writes its CSV once it has learned, then waits for a viewer:
    // the viewer starts only then.
    let csv = dir.path().join("run.csv");
    let start = Instant::now();
    while !csv.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "pdff ended before writing its CSV"
        );
        assert!(start.elapsed() < HANG, "no CSV within {HANG:?}: a hang");
        std::thread::sleep(Duration::from_millis(10));
    }
    let server = Server::start(port);
    let o = finish(child);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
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
    // At once: with a day to wait for a viewer, a run that waited for one
    // would be caught as a hang.
    let mut command = learn(dir.path(), "spawn", &["--rerun-timeout", LONGER_THAN_HANG]);
    command
        .env(VIEWER_VARIABLE, &viewer)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    let o = run(command);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("no display to open a viewer window on"), "{err}");
    assert!(!err.contains("fake viewer"), "the viewer was not started: {err}");
    assert!(
        err.contains("rerun: wrote learn_human.rrd"),
        "straight to the file, no viewer waited for: {err}"
    );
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
    let o = run(command);
    let err = text(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert_csv(dir.path());
    assert!(err.contains("started a viewer on port"), "{err}");
    // It gave up after its own timeout, as it says.
    assert!(
        err.contains("within 2 s; the viewer pdff started exited (exit status: 3)"),
        "{err}"
    );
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
