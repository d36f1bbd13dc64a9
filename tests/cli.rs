//! The `pdff` binary: the main commands work, bad input exits non-zero
//! with a message that names what to fix, and never panics.

mod common;

use std::process::{Command, Output};

use common::*;

fn pdff(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

/// Asserts a failure with `code` whose stderr contains every `needle`.
fn fails_with(o: &Output, code: i32, needles: &[&str]) {
    let (out, err) = text(o);
    assert_eq!(o.status.code(), Some(code), "stdout: {out}\nstderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "stderr lacks {n:?}: {err}");
    }
}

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
        "[default: urdf/human.urdf]",
        "--target",
        "[default: 0,0.85]",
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
fn every_shipped_urdf_passes_inspect() {
    let files: Vec<String> = shipped_urdfs().iter().map(|p| p.display().to_string()).collect();
    let mut args = vec!["inspect"];
    args.extend(files.iter().map(String::as_str));
    let o = pdff(&args);
    assert!(o.status.success(), "{:?}", text(&o));
}

#[test]
fn bad_urdfs_exit_1_naming_the_joint_or_link() {
    let dir = tempfile::tempdir().unwrap();
    let mut slider = two_link_elements();
    slider[5] = joint(
        "slider",
        "prismatic",
        "a",
        "b",
        "0.3 0 0",
        r#"<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>"#,
    );
    let mut tilted = two_link_elements();
    tilted[5] = revolute("elbow", "a", "b", "0.3 0 0", "1 0 0");
    let mut flat = two_link_elements();
    flat[5] = revolute("j2", "a", "b", "0 0 0", "0 0 1");
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("prismatic.urdf", robot(&slider), vec!["'slider'", "prismatic"]),
        ("tilted.urdf", robot(&tilted), vec!["'elbow'", "parallel"]),
        ("flat.urdf", robot(&flat), vec!["link 'a'", "zero length"]),
        (
            "broken.urdf",
            "<robot name='x'><link name='a'>".into(),
            vec!["invalid URDF XML"],
        ),
    ];
    for (name, urdf, needles) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, urdf).unwrap();
        let o = pdff(&["learn", "--urdf", path.to_str().unwrap()]);
        fails_with(&o, 1, &needles);
        let o = pdff(&["inspect", path.to_str().unwrap()]);
        fails_with(&o, 1, &needles);
    }
    fails_with(
        &pdff(&["learn", "--urdf", "urdf/nope.urdf"]),
        1,
        &["urdf/nope.urdf"],
    );
}

#[test]
fn impossible_parameters_are_usage_errors() {
    fails_with(&pdff(&["learn", "--samples", "1"]), 2, &["samples (K)"]);
    fails_with(&pdff(&["learn", "--h", "0"]), 2, &["h"]);
    fails_with(&pdff(&["learn", "--lambda-init", "-1"]), 2, &["lambda_init"]);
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

#[test]
fn urdf_command_writes_loadable_arms_and_refuses_bad_lengths() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("four.urdf");
    let o = pdff(&[
        "urdf",
        "--name",
        "four",
        "--lengths",
        "0.4,0.3,0.2,0.1",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = pdff(&[
        "learn",
        "-q",
        "--urdf",
        path.to_str().unwrap(),
        "--target",
        "0.3,0.5",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    fails_with(
        &pdff(&["urdf", "--name", "bad", "--lengths", "0.5,0,0.2"]),
        1,
        &["zero length"],
    );
    fails_with(
        &pdff(&["urdf", "--name", "bad", "--lengths", "0.5,nan"]),
        1,
        &["finite"],
    );
}

#[test]
fn reproduce_writes_curves_sessions_figures_summary_and_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let o = pdff(&[
        "reproduce",
        "--urdf",
        "urdf/human.urdf",
        "urdf/three_link.urdf",
        "--targets",
        "2",
        "--sessions",
        "2",
        "--updates",
        "10",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    assert!(
        stdout.contains("preset paper") && stdout.contains("preset matlab2013"),
        "{stdout}"
    );
    for preset in ["paper", "matlab2013"] {
        for arm in ["human", "three_link"] {
            let curves = std::fs::read_to_string(out.join(format!("{preset}/curves_{arm}.csv"))).unwrap();
            assert_eq!(curves.lines().count(), 11, "header + 10 updates");
            let sessions = std::fs::read_to_string(out.join(format!("{preset}/sessions_{arm}.csv"))).unwrap();
            let dofs = if arm == "human" { 6 } else { 3 };
            assert_eq!(
                sessions.lines().count(),
                1 + 2 * 2 * dofs,
                "one row per session and joint"
            );
            let svg = std::fs::read_to_string(out.join(format!("{preset}/figure_{arm}.svg"))).unwrap();
            assert!(svg.contains("<svg") && svg.contains("joint 1"));
        }
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary.as_array().unwrap().len(), 2);
    assert_eq!(summary[0]["arms"][0]["arm"], "human");
    assert_eq!(summary[0]["arms"][0]["sessions"], 4);
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(
        report.contains("| human |")
            && report.contains("0.56 @ 7")
            && report.contains("paper/figure_human.svg")
    );
    assert!(!out.join("REPORT.md.tmp").exists());
}

#[test]
fn reproduce_refuses_impossible_studies() {
    fails_with(&pdff(&["reproduce", "--targets", "0"]), 2, &["targets"]);
    fails_with(&pdff(&["reproduce", "--targets", "21"]), 2, &["targets"]);
    fails_with(&pdff(&["reproduce", "--sessions", "0"]), 2, &["sessions"]);
    fails_with(
        &pdff(&["reproduce", "--samples", "1", "--targets", "1"]),
        2,
        &["samples (K)"],
    );
    fails_with(
        &pdff(&["reproduce", "--urdf", "urdf/missing.urdf"]),
        1,
        &["urdf/missing.urdf"],
    );
    fails_with(
        &pdff(&["reproduce", "--urdf", "urdf/human.urdf", "urdf/human.urdf"]),
        1,
        &["two arms"],
    );
}

#[test]
fn paper_writes_every_study_and_figure_into_one_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let o = pdff(&[
        "paper",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "10",
        "--draws",
        "5",
        "--dtw-band",
        "10",
        "-q",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    for f in [
        "REPORT.md",
        "summary.json",
        "sensitivity.csv",
        "sensitivity.svg",
        "interactions.csv",
        "interactions.svg",
        "pibb.svg",
        "paper/figure_human.svg",
        "paper/variance_human_joint1.svg",
        "paper/task.svg",
        "matlab2013/task.svg",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for s in [
        "## Sensitivity analysis (E2)",
        "| human (1,3) | 0.89 |",
        "median, inverted_human | 0.70",
        "pibb.svg",
        "task.svg",
    ] {
        assert!(report.contains(s), "REPORT.md lacks {s}");
    }
    let e3 = std::fs::read_to_string(out.join("interactions.csv")).unwrap();
    assert_eq!(e3.lines().count(), 1 + 3 * 15, "15 pairs per 6-joint arm");
}

#[test]
fn sensitivity_and_interactions_commands() {
    let dir = tempfile::tempdir().unwrap();
    let o = pdff(&["sensitivity", "--out", dir.path().to_str().unwrap()]);
    let (out, _) = text(&o);
    assert!(
        o.status.success() && out.contains("human") && out.contains("inverted_human"),
        "{out}"
    );
    let csv = std::fs::read_to_string(dir.path().join("sensitivity.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 18);
    let o = pdff(&[
        "interactions",
        "--draws",
        "20",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(
        o.status.success() && text(&o).0.contains("median"),
        "{:?}",
        text(&o)
    );
    fails_with(&pdff(&["interactions", "--draws", "0"]), 2, &["draws"]);
}

#[test]
fn dynamic_mode_learns_reproduces_and_refuses_bad_physics() {
    let o = pdff(&[
        "learn",
        "--mode",
        "dynamic",
        "--updates",
        "30",
        "--quiet",
        "--target",
        "0,0.85",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{out}\n{err}");
    assert!(out.contains("reach error"), "{out}");
    let o = pdff(&[
        "learn",
        "--mode",
        "dynamic",
        "--gravity",
        "--controller",
        "pd",
        "--updates",
        "5",
        "--quiet",
        "--obstacle",
        "ball:0.2,0.5,0.05",
        "--collision-weight",
        "1",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("dyn");
    let o = pdff(&[
        "reproduce",
        "--mode",
        "dynamic",
        "--urdf",
        "urdf/three_link.urdf",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "10",
        "--quiet",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let report = std::fs::read_to_string(out_dir.join("REPORT.md")).unwrap();
    assert!(
        report.contains("## Dynamic mode: does PDFF still emerge?"),
        "{report}"
    );
    assert!(report.contains("| three_link | kinematic |") && report.contains("| three_link | dynamic |"));
    for bad in [
        vec!["--kp", "NaN", "--controller", "pd"],
        vec!["--kp", "-1", "--controller", "pd"],
        vec!["--substeps", "0"],
        vec!["--ct-feedback", "3"],
        vec!["--collision-weight", "-1"],
        vec!["--obstacle", "ball:0,0,-1"],
        vec!["--obstacle", "cone:1,2,3"],
    ] {
        let mut args = vec!["learn", "--mode", "dynamic", "--updates", "2", "--quiet"];
        args.extend(bad.iter().copied());
        let o = pdff(&args);
        fails_with(&o, 2, &[]);
    }
    let toml = dir.path().join("bad.toml");
    std::fs::write(
        &toml,
        "[[obstacle]]\nshape = \"ball\"\ncenter = [0, 0]\nradius = -1\n",
    )
    .unwrap();
    let o = pdff(&[
        "learn",
        "--mode",
        "dynamic",
        "--quiet",
        "--obstacles",
        toml.to_str().unwrap(),
    ]);
    fails_with(&o, 2, &["radius"]);
    let o = pdff(&[
        "learn",
        "--mode",
        "dynamic",
        "--quiet",
        "--obstacles",
        "/nonexistent.toml",
    ]);
    fails_with(&o, 1, &["nonexistent.toml"]);
    // No inertial data: fine kinematically, a clear error dynamically.
    let urdf = dir.path().join("massless.urdf");
    std::fs::write(
        &urdf,
        robot(&[
            "<link name=\"base\"/>".into(),
            "<link name=\"l1\"/>".into(),
            "<link name=\"tip\"/>".into(),
            revolute("j1", "base", "l1", "0 0 0", "0 0 1"),
            joint("t", "fixed", "l1", "tip", "0.5 0 0", ""),
        ]),
    )
    .unwrap();
    let u = urdf.to_str().unwrap();
    let o = pdff(&[
        "learn",
        "--urdf",
        u,
        "--target",
        "0,0.4",
        "--updates",
        "2",
        "--quiet",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = pdff(&[
        "learn",
        "--urdf",
        u,
        "--target",
        "0,0.4",
        "--updates",
        "2",
        "--quiet",
        "--mode",
        "dynamic",
    ]);
    fails_with(&o, 1, &["'l1'", "<inertial>"]);
}
