//! The Slurm job array of `examples/slurm/` on a real (single-node) Slurm
//! cluster: `submit.sh` queues N shard tasks and an `afterok` merge job,
//! and the merged folder is byte for byte an unsharded run's.
//!
//! Needs a Slurm controller that answers (`scontrol ping`): `.ci/run`
//! starts one on the machine (`.ci/slurm/start.sh`) and sets
//! `PDFF_SLURM_TEST=1`, which makes the test fail instead of skip when
//! Slurm is not there. A plain `cargo test` without Slurm skips it, saying so.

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
        Ok(o) => Some(format!(
            "scontrol ping: {}{}",
            String::from_utf8_lossy(&o.stdout).trim(),
            String::from_utf8_lossy(&o.stderr).trim()
        )),
    }
}

#[test]
fn a_slurm_job_array_and_its_merge_give_the_unsharded_bytes() {
    if let Some(why) = slurm_missing() {
        assert!(
            std::env::var_os(REQUIRED).is_none_or(|v| v != "1"),
            "{REQUIRED}=1 asks for the Slurm test, but no Slurm cluster answers ({why}); start one with \
             .ci/slurm/start.sh"
        );
        eprintln!(
            "skipped: the Slurm test needs a running Slurm cluster ({why}); .ci/run starts one and sets \
             {REQUIRED}=1"
        );
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts, logs) = (
        dir.path().join("whole"),
        dir.path().join("parts"),
        dir.path().join("logs"),
    );
    assert!(small_study(&whole, &[]).status.success());
    let mut study: Vec<&str> = SMALL_STUDY.to_vec();
    study.extend(["-q", "--out", parts.to_str().unwrap()]);
    let o = Command::new("bash")
        .arg("examples/slurm/submit.sh")
        .arg("3")
        .args(&study)
        .env("PDFF", env!("CARGO_BIN_EXE_pdff"))
        .env("PDFF_LOGS", &logs)
        .current_dir(root())
        .output()
        .unwrap();
    let (out, err) = text(&o);
    assert!(o.status.success(), "submit.sh: {out} {err}");
    let ids: Vec<&str> = out.split_whitespace().collect();
    assert_eq!(ids.len(), 2, "ARRAY MERGE job ids: {out}");
    let o = Command::new("bash")
        .arg(".ci/slurm/wait.sh")
        .arg(ids.join(","))
        .arg("300")
        .current_dir(root())
        .output()
        .unwrap();
    let log = |name: &str| std::fs::read_to_string(logs.join(name)).unwrap_or_default();
    let merge = log(&format!("merge_{}.out", ids[1]));
    assert!(
        o.status.success(),
        "the jobs did not all complete: {:?}\nmerge log: {merge}",
        text(&o)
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
    assert!(Path::new(&parts.join("REPORT.md")).exists());
}
