//! Interrupted studies: `--resume`, `--force`, a killed process.

use std::process::Command;

use crate::common::*;
use crate::helpers::*;

#[test]
fn a_partly_computed_study_resumes_to_the_same_bytes_as_an_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    let o = small_study(&whole, &[]);
    assert!(o.status.success(), "{:?}", text(&o));
    // 2 presets x 2 arms x 2 targets x 3 sessions.
    assert_eq!(session_files(&whole), 24);

    // A study stopped halfway holds some of its sessions and no report:
    // one shard of four stores 6 of them.
    let o = small_study(&parts, &["--shard", "1/4"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_eq!(
        session_files(&parts),
        6,
        "exactly the shard's sessions are stored"
    );
    assert!(!parts.join("REPORT.md").exists());
    let o = small_study(&parts, &["--resume"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("6 of 24 sessions were read"), "{out}");
    same_tree(&whole, &parts);

    // A damaged session file is computed again, with a warning.
    let damaged = parts.join("paper/sessions/human/t01_s002.bin");
    let bytes = std::fs::read(&damaged).unwrap();
    std::fs::write(&damaged, &bytes[..bytes.len() / 2]).unwrap();
    let o = small_study(&parts, &["--resume"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("1 stored sessions could not be used") && err.contains("t01_s002.bin"),
        "{err}"
    );
    assert!(out.contains("23 of 24 sessions were read"), "{out}");
    same_tree(&whole, &parts);
}

/// Sends `signal` (`STOP`, `KILL`) to process `pid`.
#[cfg(unix)]
fn signal(pid: u32, signal: &str) {
    let status = Command::new("kill")
        .args([&format!("-{signal}"), &pid.to_string()])
        .status()
        .unwrap();
    assert!(status.success(), "kill -{signal} {pid}");
}

/// Waits until process `pid` is stopped: `kill` returns once the signal is
/// sent, and the threads of the process stop a moment later (`/proc/PID/stat`
/// says `T` then). Elsewhere than Linux, waits a second.
#[cfg(unix)]
fn wait_until_stopped(pid: u32) {
    let stat = format!("/proc/{pid}/stat");
    if !std::path::Path::new(&stat).exists() {
        std::thread::sleep(std::time::Duration::from_secs(1));
        return;
    }
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
    loop {
        let text = std::fs::read_to_string(&stat).unwrap_or_default();
        // The state follows the command name in parentheses.
        let state = text.rsplit_once(") ").and_then(|(_, rest)| rest.chars().next());
        if state == Some('T') {
            return;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "process {pid} did not stop: {text}"
        );
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
}

#[cfg(unix)]
#[test]
fn a_killed_study_resumes_to_the_same_bytes_as_an_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, killed) = (dir.path().join("whole"), dir.path().join("killed"));
    // 3 arms x 20 targets x 10 sessions of 20 updates, one preset, over
    // four seeds on one thread: seconds of work, so that the kill comes
    // long before the end.
    let study = |out: &std::path::Path| -> Vec<String> {
        [
            "reproduce",
            "--preset",
            "paper",
            "--updates",
            "20",
            "--seeds",
            "1..4",
            "--threads",
            "1",
            "--no-timings",
            "-q",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([out.display().to_string()])
        .collect()
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(study(&killed))
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Once sessions are stored the process is frozen (SIGSTOP), so the
    // folder holds a known number of them when it is killed (SIGKILL: no
    // chance to clean up, as when a machine's job limit strikes).
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    while session_files(&killed) < 3 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the study ended before it was stopped"
        );
        assert!(std::time::Instant::now() < deadline, "no progress in 2 minutes");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    signal(child.id(), "STOP");
    wait_until_stopped(child.id());
    let stored = session_files(&killed);
    signal(child.id(), "KILL");
    let status = child.wait().unwrap();
    assert!(!status.success(), "killed, not finished: {status}");
    assert!(!killed.join("REPORT.md").exists());
    assert!(
        stored < 600,
        "{stored} sessions: the first seed's study was not done"
    );
    assert_eq!(
        session_files(&killed),
        stored,
        "the frozen process wrote nothing more"
    );

    let o = pdff(&study(&whole).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{:?}", text(&o));
    let mut resume = study(&killed);
    resume.push("--resume".into());
    let o = pdff(&resume.iter().map(String::as_str).collect::<Vec<_>>());
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        out.contains(&format!("{stored} of 600 sessions were read")),
        "{out}"
    );
    // A temporary file a kill left behind (a session being written) is not
    // part of the study.
    let leftovers: Vec<String> = tree(&killed)
        .into_keys()
        .filter(|k| k.ends_with(".tmp"))
        .collect();
    for k in &leftovers {
        std::fs::remove_file(killed.join(k)).unwrap();
    }
    same_tree(&whole, &killed);
}

#[test]
fn a_folder_of_another_configuration_is_refused_unless_forced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let o = small_study(&out, &[]);
    assert!(o.status.success(), "{:?}", text(&o));
    let before = tree(&out);
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap()).unwrap();
    assert_eq!(record["command"], "reproduce");
    assert_eq!(record["seed"], 1);
    assert_eq!(record["arms"][1]["name"], "three_link");
    assert_eq!(record["presets"][0]["label"], "paper");
    assert_eq!(record["options"]["sessions"], "3");
    assert_eq!(record["format"], 3, "study.json format 3");
    assert_eq!(
        record["presets"][0]["config"]["session"]["optimizer"]["samples"], 20,
        "the configuration is structured JSON from serde, not a Debug string"
    );

    for extra in [&["--seed", "2"][..], &["--seed", "2", "--resume"], &["--h", "5"]] {
        fails_with(
            &small_study(&out, extra),
            2,
            &["another configuration", "--force"],
        );
    }
    fails_with(
        &small_study(&out, &["--seed", "2"]),
        2,
        &["seed: 2 here, 1 in the folder"],
    );
    fails_with(&small_study(&out, &["--h", "5"]), 2, &["preset paper"]);
    assert!(tree(&out) == before, "a refused run leaves the folder alone");

    // Forced: a study of seed 2, none of whose sessions come from seed 1.
    let forced = small_study(&out, &["--seed", "2", "--force", "--resume"]);
    let (stdout, err) = text(&forced);
    assert!(forced.status.success(), "{err}");
    assert!(!stdout.contains("sessions were read"), "{stdout}");
    assert!(err.contains("24 stored sessions could not be used"), "{err}");
    let fresh = dir.path().join("fresh");
    assert!(small_study(&fresh, &["--seed", "2"]).status.success());
    same_tree(&fresh, &out);

    // A damaged record is refused too; resuming an empty folder runs it all.
    std::fs::write(out.join("study.json"), "{ not json").unwrap();
    fails_with(
        &small_study(&out, &["--seed", "2"]),
        2,
        &["study.json", "--force"],
    );
    let empty = dir.path().join("empty");
    let o = small_study(&empty, &["--resume"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o).1.contains("has no study.json to resume from"),
        "{:?}",
        text(&o)
    );
}

#[test]
fn a_folder_made_by_an_older_pdff_is_refused_with_a_clear_message() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("old");
    std::fs::create_dir_all(out.join("paper/sessions/human")).unwrap();
    // What pdff 0.1.0 before the serde fingerprints wrote: no format field,
    // configurations as Debug strings, session files of format 2.
    std::fs::write(
        out.join("study.json"),
        r#"{"pdff": "0.1.0", "command": "reproduce", "seed": 1, "options": {},
            "presets": [{"label": "paper", "config": "StudyConfig { .. }"}], "arms": []}"#,
    )
    .unwrap();
    std::fs::write(out.join("paper/sessions/human/t00_s000.bin"), b"PDFFSES2").unwrap();
    let before = tree(&out);
    for extra in [&[][..], &["--resume"]] {
        fails_with(
            &small_study(&out, extra),
            2,
            &["older pdff", "study format 1", "cannot be reused", "--force"],
        );
    }
    assert!(tree(&out) == before, "the old folder is left alone");
    let o = small_study(&out, &["--force"]);
    assert!(o.status.success(), "{:?}", text(&o));
    // A folder of study format 2: the first sampler's sessions (session
    // files PDFFSES3), whose numbers this pdff's differ from in every bit.
    let out = dir.path().join("format2");
    std::fs::create_dir_all(out.join("paper/sessions/human")).unwrap();
    std::fs::write(
        out.join("study.json"),
        r#"{"format": 2, "pdff": "0.1.0", "command": "reproduce", "seed": 1, "options": {},
            "presets": [], "arms": []}"#,
    )
    .unwrap();
    std::fs::write(out.join("paper/sessions/human/t00_s000.bin"), b"PDFFSES3").unwrap();
    let before = tree(&out);
    fails_with(
        &small_study(&out, &["--resume"]),
        2,
        &[
            "older pdff",
            "study format 2; this pdff reads format 3",
            "--force",
        ],
    );
    assert!(tree(&out) == before, "the format-2 folder is left alone");
    // One from a later pdff is called newer.
    std::fs::write(
        out.join("study.json"),
        r#"{"format": 99, "pdff": "9.0.0", "command": "reproduce", "seed": 1, "options": {},
            "presets": [], "arms": []}"#,
    )
    .unwrap();
    fails_with(
        &small_study(&out, &["--resume"]),
        2,
        &["a newer pdff", "study format 99"],
    );
}
