//! The Slurm job array of `examples/slurm/` on a real (single-node) Slurm
//! cluster: `submit.sh` queues N shard tasks and an `afterok` merge job,
//! and the merged folder is byte for byte an unsharded run's.
//!
//! Needs a Slurm controller that answers (`scontrol ping`): `.ci/run`
//! starts one on the machine (`.ci/slurm/start.sh`, with its own
//! `slurm.conf`, which `.ci/run` names in `SLURM_CONF` for the Slurm
//! commands here) and sets `PDFF_SLURM_TEST=1`, which makes the test fail
//! instead of skip when Slurm is not there. A plain `cargo test` without Slurm skips it, saying so.

use std::io::Write as _;
use std::path::Path;
use std::process::Command;

use crate::common::root;
use crate::helpers::*;

/// The variable that makes the Slurm test mandatory.
const REQUIRED: &str = "PDFF_SLURM_TEST";

/// Why no Slurm cluster can run jobs here, if none can.
fn slurm_missing() -> Option<String> {
    match Command::new("scontrol").arg("ping").output() {
        Err(e) => Some(format!("cannot run scontrol: {e}")),
        Ok(o) if String::from_utf8_lossy(&o.stdout).contains("is UP") => None,
        Ok(o) => {
            // Its first line ("Slurmctld(primary) at HOST is DOWN"), not the banner after it.
            let said = format!(
                "{}\n{}",
                String::from_utf8_lossy(&o.stdout),
                String::from_utf8_lossy(&o.stderr)
            );
            let first = said
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty())
                .unwrap_or("no answer");
            Some(format!("scontrol ping: {first}"))
        }
    }
}

/// Whether the Slurm tests can run: `false` (with a message) when no
/// cluster answers and they are not required; a failure when required.
fn slurm_ready() -> bool {
    let Some(why) = slurm_missing() else {
        return true;
    };
    assert!(
        std::env::var_os(REQUIRED).is_none_or(|v| v != "1"),
        "{REQUIRED}=1 asks for the Slurm test, but no Slurm cluster answers ({why}); start one with \
         .ci/slurm/start.sh"
    );
    // Straight to the process's stderr, past the test harness's capture,
    // so that a plain `cargo test` shows why the test did nothing.
    let _ = writeln!(
        std::io::stderr(),
        "skipped: the Slurm test needs a running Slurm cluster ({}); .ci/run starts one and sets {REQUIRED}=1",
        why.trim()
    );
    false
}

/// Submits the small study as `n` shards and a merge with `submit.sh`,
/// the binary being `pdff`; the two job ids.
fn submit(n: usize, pdff: &Path, out: &Path, logs: &Path) -> [String; 2] {
    let o = Command::new("bash")
        .arg("examples/slurm/submit.sh")
        .arg(n.to_string())
        .args(small_study_args(out, &[]))
        .env("PDFF", pdff)
        .env("PDFF_LOGS", logs)
        .current_dir(root())
        .output()
        .unwrap();
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "submit.sh: {stdout} {err}");
    let ids: Vec<String> = stdout.split_whitespace().map(String::from).collect();
    assert_eq!(ids.len(), 2, "ARRAY MERGE job ids: {stdout}");
    [ids[0].clone(), ids[1].clone()]
}

/// Waits for the jobs; whether every task completed.
fn wait(ids: &[String; 2]) -> (bool, String) {
    let o = Command::new("bash")
        .arg(".ci/slurm/wait.sh")
        .arg(ids.join(","))
        .arg("300")
        .current_dir(root())
        .output()
        .unwrap();
    (o.status.success(), text(&o).1)
}

#[test]
fn a_failed_shard_cancels_the_merge_and_a_rerun_of_it_completes_the_study() {
    if !slurm_ready() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts, logs) = (
        dir.path().join("whole"),
        dir.path().join("parts"),
        dir.path().join("logs"),
    );
    // A pdff whose shard 2 fails, as a node lost mid-job would.
    let failing = dir.path().join("pdff_failing_shard_2");
    std::fs::write(
        &failing,
        format!(
            "#!/bin/bash\ncase \"$*\" in *'--shard 2/3'*) echo 'shard 2 lost' >&2; exit 3;; esac\nexec '{}' \"$@\"\n",
            env!("CARGO_BIN_EXE_pdff")
        ),
    )
    .unwrap();
    std::process::Command::new("chmod")
        .arg("+x")
        .arg(&failing)
        .status()
        .unwrap();
    let ids = submit(3, &failing, &parts, &logs);
    let (completed, states) = wait(&ids);
    assert!(!completed, "a shard failed: {states}");
    assert!(
        !logs.join(format!("merge_{}.out", ids[1])).exists() && !parts.join("REPORT.md").exists(),
        "the merge never ran: {states}"
    );
    assert_eq!(session_files(&parts), 16, "shards 1 and 3 stored theirs");
    // The guide's recovery (chapter *Sharded studies and Slurm*): the failed shard again, then the merge.
    assert!(
        small_study(&parts, &["--shard", "2/3", "--resume"])
            .status
            .success()
    );
    let o = small_study(&parts, &["--resume"]);
    assert!(
        text(&o).0.contains("24 of 24 sessions were read"),
        "{:?}",
        text(&o)
    );
    assert!(small_study(&whole, &[]).status.success());
    same_tree(&whole, &parts);
}

#[test]
fn a_slurm_job_array_and_its_merge_give_the_unsharded_bytes() {
    if !slurm_ready() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts, logs) = (
        dir.path().join("whole"),
        dir.path().join("parts"),
        dir.path().join("logs"),
    );
    assert!(small_study(&whole, &[]).status.success());
    let ids = submit(3, Path::new(env!("CARGO_BIN_EXE_pdff")), &parts, &logs);
    let (completed, states) = wait(&ids);
    let log = |name: &str| std::fs::read_to_string(logs.join(name)).unwrap_or_default();
    let merge = log(&format!("merge_{}.out", ids[1]));
    assert!(
        completed,
        "the jobs did not all complete: {states}\nmerge log: {merge}"
    );
    for i in 1..=3 {
        let shard = log(&format!("shard_{}_{i}.out", ids[0]));
        assert!(
            shard.contains(&format!("shard {i}/3: 8 of 24 sessions")),
            "shard {i}'s log: {shard}"
        );
    }
    assert!(merge.contains("24 of 24 sessions were read"), "{merge}");
    same_tree(&whole, &parts);
    assert!(parts.join("REPORT.md").exists());
}
