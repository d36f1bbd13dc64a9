//! `pdff reproduce`: the E1 study's files and its refusals.

use crate::helpers::*;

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
        &["invalid --samples"],
    );
    fails_with(
        &pdff(&["reproduce", "--urdf", "urdf/missing.urdf"]),
        1,
        &["urdf/missing.urdf"],
    );
    fails_with(
        &pdff(&["reproduce", "--urdf", "urdf/human.urdf", "urdf/human.urdf"]),
        2,
        &["two arms"],
    );
}

#[test]
fn one_thread_and_two_write_the_same_bytes() {
    // The sessions, the bootstrap, the session tables and the replication's
    // interaction analysis all run in parallel; none may depend on it.
    let dir = tempfile::tempdir().unwrap();
    let (one, two) = (dir.path().join("one"), dir.path().join("two"));
    for (out, threads) in [(&one, "1"), (&two, "2")] {
        let o = small_study(out, &["--threads", threads]);
        assert!(o.status.success(), "{:?}", text(&o));
    }
    same_tree(&one, &two);
}
