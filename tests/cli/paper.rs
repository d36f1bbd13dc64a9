//! `pdff paper`: the whole paper in one folder, resumable.

use crate::helpers::*;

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
        "replication.json",
        "replication/seed_10/REPORT.md",
        "ablation/variants.csv",
        "ablation/effects.svg",
        "sweep/sweep.svg",
        "sweep/urdf/r_1.00.urdf",
        "map/map.svg",
        "map/map.csv",
        "map/MAP.md",
        "map/urdf/r_0.50_j10.urdf",
        "optimizers/optimizers.csv",
        "optimizers/OPTIMIZERS.md",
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
        "## The authors' code beside pdff",
        "## Replication over seeds",
        "The same study with 10 master seeds (1, 2, 3, 4, 5, 6, 7, 8, 9, 10)",
        "### Which published claims hold",
        "## Factorial ablation of the paper-vs-code differences",
        "![main effects](ablation/effects.svg)",
        "## Morphology sweep: where does PDFF emerge?",
        "![sweep](sweep/sweep.svg)",
        "## Where PDFF emerges",
        "### Morphology map: link ratio x number of joints",
        "![map](map/map.svg)",
        "### The optimizer as a variable",
        "| human | CMA-ES |",
        "| inverted_human | fixed sigma |",
    ] {
        assert!(report.contains(s), "REPORT.md lacks {s}");
    }
    // The long parts can be left out.
    let short = dir.path().join("short");
    let o = pdff(&[
        "paper",
        "--targets",
        "1",
        "--sessions",
        "1",
        "--updates",
        "5",
        "--draws",
        "2",
        "--seeds",
        "1",
        "--no-ablation",
        "--no-sweep",
        "--no-map",
        "-q",
        "--out",
        short.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let report = std::fs::read_to_string(short.join("REPORT.md")).unwrap();
    assert!(!report.contains("## Replication over seeds") && !report.contains("## Factorial ablation"));
    assert!(!report.contains("## Where PDFF emerges"));
    for left_out in ["ablation", "sweep", "map", "optimizers"] {
        assert!(!short.join(left_out).exists(), "{left_out}");
    }
    let e3 = std::fs::read_to_string(out.join("interactions.csv")).unwrap();
    assert_eq!(e3.lines().count(), 1 + 3 * 15, "15 pairs per 6-joint arm");
}

#[test]
fn paper_resumes_its_e1_study_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    assert!(small_paper(&whole, &[]).status.success());
    // Half of the main seed's sessions (one shard of two of that seed
    // alone), as a stopped run leaves them.
    let half = [
        "--seeds",
        "1",
        "--shard",
        "1/2",
        "--no-ablation",
        "--no-sweep",
        "--no-map",
    ];
    assert!(small_paper(&parts, &half).status.success());
    assert_eq!(session_files(&parts), 6);
    // reproduce and paper are different studies: one cannot resume the other.
    fails_with(
        &small_study(&parts, &["--resume"]),
        2,
        &["command: reproduce here, paper in the folder"],
    );
    let o = small_paper(&parts, &["--resume"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o).0.contains("6 of 12 sessions were read"),
        "{:?}",
        text(&o)
    );
    same_tree(&whole, &parts);
}
