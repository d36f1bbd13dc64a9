//! `--mode dynamic` on the command line.

use crate::common::*;
use crate::helpers::*;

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
    // The gravity each arm felt: the world's, none for an arm on a table.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap()).unwrap();
    let dynamic_run = summary
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["dynamics"].is_object())
        .expect("a dynamic run");
    assert_eq!(dynamic_run["dynamics"]["gravity"], "world");
    assert_eq!(dynamic_run["arms"][0]["gravity"], serde_json::json!([0.0, 0.0]));
    assert!(
        report.contains("gravity world (in each arm's plane: three_link [0.0, 0.0] m/s²)"),
        "{report}"
    );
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

#[test]
fn a_dynamic_paper_studies_its_sweep_kinematically_where_sweep_itself_refuses_dynamic() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let o = pdff(&[
        "paper",
        "--mode",
        "dynamic",
        "--updates",
        "2",
        "--targets",
        "1",
        "--sessions",
        "1",
        "--seeds",
        "1",
        "--no-ablation",
        "--no-map",
        "-q",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(out.join("sweep/SWEEP.md").exists(), "the sweep ran beside it");
    // The sweep itself is kinematic: it has no --mode at all.
    fails_with(
        &pdff(&["sweep", "--mode", "dynamic"]),
        2,
        &["unexpected argument '--mode'"],
    );
}
