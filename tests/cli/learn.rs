//! `pdff learn`: one session, its CSV, its help, its warnings.

use std::process::Command;

use crate::common::*;
use crate::helpers::*;

#[test]
fn learn_reaches_the_target_and_writes_the_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("runs/human.csv");
    let o = pdff(&[
        "learn",
        "--urdf",
        "urdf/human.urdf",
        "--target",
        "0,0.85",
        "--updates",
        "100",
        "--seed",
        "1",
        "--out",
        csv.to_str().unwrap(),
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("update   10/100"), "progress is printed: {err}");
    let error: f64 = out
        .split("reach error ")
        .nth(1)
        .and_then(|s| s.split(',').next())
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or_else(|| panic!("no reach error in {out}"));
    assert!(error < 0.05, "{out}");
    let data = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = data.lines().collect();
    assert_eq!(lines.len(), 101);
    assert!(lines[0].starts_with("update,lambda_1,lambda_2,lambda_3,lambda_4,lambda_5,lambda_6,lambda_total,cost_total,cost_reach,cost_comfort,cost_acceleration"));
    assert!(lines[1].starts_with("1,0.05,0.05,0.05,0.05,0.05,0.05,"));
    assert_eq!(lines[100].split(',').count(), lines[0].split(',').count());
    // Same seed, same file.
    let again = dir.path().join("again.csv");
    let o2 = pdff(&["learn", "-q", "--seed", "1", "--out", again.to_str().unwrap()]);
    assert!(o2.status.success());
    assert_eq!(std::fs::read_to_string(&again).unwrap(), data);
}

#[test]
fn help_documents_every_option_with_its_default() {
    let (out, _) = text(&pdff(&["learn", "--help"]));
    for s in [
        "--urdf",
        "the paper's human arm, built into pdff",
        "--target",
        "[default: 0,0.85 in the task frame",
        "--target-frame",
        "--updates",
        "[default: 100]",
        "--seed",
        "--samples",
        "[default: 20]",
        "--h ",
        "[default: 10]",
        "--lambda-init",
        "--lambda-min",
        "[default: 0.05]",
        "--width",
        "--dt",
        "[default: 0.02]",
        "--out",
    ] {
        assert!(out.contains(s), "--help lacks {s}: {out}");
    }
}

#[test]
fn impossible_parameters_are_usage_errors() {
    fails_with(&pdff(&["learn", "--samples", "1"]), 2, &["invalid --samples = 1"]);
    fails_with(&pdff(&["learn", "--h", "0"]), 2, &["h"]);
    fails_with(
        &pdff(&["learn", "--lambda-init", "-1"]),
        2,
        &["invalid --lambda-init = -1"],
    );
    fails_with(&pdff(&["learn", "--updates", "0"]), 2, &["updates"]);
    fails_with(&pdff(&["learn", "--target", "nan,1"]), 2, &["finite"]);
    fails_with(&pdff(&["learn", "--target", "1"]), 2, &["two numbers"]);
    fails_with(&pdff(&["learn", "--dt", "0"]), 2, &["dt"]);
    fails_with(&pdff(&["learn", "--frobnicate"]), 2, &["--frobnicate"]);
}

#[test]
fn a_target_out_of_reach_warns_but_learns() {
    let o = pdff(&["learn", "-q", "--target", "2,0", "--updates", "5"]);
    let (_, err) = text(&o);
    assert!(o.status.success());
    assert!(err.contains("warning") && err.contains("reach"), "{err}");
}

#[test]
fn a_failing_run_leaves_earlier_results_alone() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("keep.csv");
    std::fs::write(&csv, "earlier results\n").unwrap();
    let o = pdff(&[
        "learn",
        "--urdf",
        "urdf/nope.urdf",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "earlier results\n");
    // An unwritable output is a runtime error after learning, with the path.
    let blocked = csv.join("below_a_file.csv");
    fails_with(
        &pdff(&[
            "learn",
            "-q",
            "--updates",
            "2",
            "--out",
            blocked.to_str().unwrap(),
        ]),
        1,
        &["keep.csv"],
    );
}

/// `pdff learn | head -1`: the reader goes away early; pdff must not panic.
#[cfg(unix)]
#[test]
fn a_closed_output_pipe_ends_pdff_without_a_panic() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args([
            "inspect",
            "urdf/human.urdf",
            "urdf/equidistant.urdf",
            "urdf/inverted_human.urdf",
        ])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn learn_takes_any_of_the_compared_optimizers() {
    for (optimizer, name) in [
        ("cmaes", "CMA-ES"),
        ("cem", "CEM"),
        ("fixed", "fixed sigma"),
        ("pibb-new-mean", "PI^BB, new-mean covariance"),
    ] {
        let o = pdff(&[
            "learn",
            "--optimizer",
            optimizer,
            "--updates",
            "20",
            "--fk",
            "analytic",
        ]);
        let (stdout, err) = text(&o);
        assert!(o.status.success(), "{optimizer}: {err}");
        assert!(err.contains(&format!(", optimizer {name}")), "{err}");
        assert!(
            stdout.contains("reach error") || err.contains("reach error"),
            "{stdout}{err}"
        );
    }
    // The fixed control's exploration never moves: the same sum at the start and the end.
    let o = pdff(&[
        "learn",
        "--optimizer",
        "fixed",
        "--updates",
        "20",
        "--fk",
        "analytic",
    ]);
    let all = format!("{}{}", text(&o).0, text(&o).1);
    assert!(
        all.contains("sum lambda 0.3000 at update 1, peak 0.3000 at update 1, 0.3000 at update 20"),
        "{all}"
    );
    // PI^BB is the default and says nothing of it.
    let o = pdff(&["learn", "--updates", "5", "--fk", "analytic"]);
    assert!(!text(&o).1.contains("optimizer"), "{:?}", text(&o));
    fails_with(&pdff(&["learn", "--optimizer", "sgd"]), 2, &["sgd"]);
    // Where the optimizer is the experiment's own variable, it is refused.
    // The ablation's switches are PI^BB's: it has no --optimizer at all.
    fails_with(
        &pdff(&["ablate", "--optimizer", "cmaes"]),
        2,
        &["unexpected argument '--optimizer'"],
    );
    fails_with(
        &pdff(&["paper", "--optimizer", "cem"]),
        2,
        &["leave out --optimizer, or leave out the map (--no-map)"],
    );
}
