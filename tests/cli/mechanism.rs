//! `pdff mechanism` and `pdff robots` as a user runs them: the files they
//! write, their conclusions, shards merged into the unsharded bytes, and
//! what they refuse.

use std::path::Path;
use std::process::Output;

use crate::helpers::*;

fn small_mechanism(out: &Path, extra: &[&str]) -> Output {
    let out = out.to_str().unwrap();
    let base = [
        "mechanism",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "30",
        "-q",
        "--out",
        out,
    ];
    pdff(&[&base[..], extra].concat())
}

fn small_robots(out: &Path, extra: &[&str]) -> Output {
    let out = out.to_str().unwrap();
    let base = [
        "robots",
        "--targets",
        "1",
        "--sessions",
        "1",
        "--updates",
        "20",
        "-q",
        "--out",
        out,
        "--urdf",
    ];
    pdff(&[&base[..], extra].concat())
}

#[test]
fn the_mechanism_study_writes_its_table_figure_and_conclusion() {
    let dir = tempfile::tempdir().unwrap();
    let o = small_mechanism(dir.path(), &["--preset", "paper"]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        stdout.contains("paper: The centre")
            || stdout.contains("paper: No cell")
            || stdout.contains("paper: Both"),
        "{stdout}"
    );
    assert!(stdout.contains("The fixed-σ control frees 0."), "{stdout}");
    assert!(!stdout.contains("matlab2013"), "--preset paper runs one preset");
    let folder = dir.path().join("mechanism");
    // 17 cells x 3 arms, one preset.
    let csv = std::fs::read_to_string(folder.join("mechanism.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 51, "{csv}");
    for file in ["MECHANISM.md", "mechanism.svg", "study.json"] {
        assert!(folder.join(file).exists(), "{file}");
    }
}

#[test]
fn sharded_mechanism_and_robots_studies_give_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for (name, run) in [
        ("mechanism", &small_mechanism as &dyn Fn(&Path, &[&str]) -> Output),
        ("robots", &small_robots),
    ] {
        let whole = dir.path().join(format!("{name}-whole"));
        let parts = dir.path().join(format!("{name}-parts"));
        assert!(run(&whole, &[]).status.success(), "{name}");
        for shard in ["1/2", "2/2"] {
            let o = run(&parts, &["--shard", shard]);
            let (stdout, err) = text(&o);
            assert!(o.status.success(), "{name} {shard}: {err}");
            assert!(stdout.contains(&format!("shard {shard}: ")), "{stdout}");
        }
        assert!(
            !parts.join(name).join(format!("{}.csv", name)).exists(),
            "shards write no table"
        );
        let o = run(&parts, &["--resume"]);
        let (stdout, err) = text(&o);
        assert!(o.status.success(), "{name} merge: {err}");
        assert!(stdout.contains("read from the folder"), "{stdout}");
        same_tree(&whole, &parts);
    }
}

#[test]
fn the_robots_study_runs_each_robot_in_both_modes_under_gravity() {
    let dir = tempfile::tempdir().unwrap();
    let o = small_robots(dir.path(), &[]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let csv = std::fs::read_to_string(dir.path().join("robots/robots.csv")).unwrap();
    // The six example robots (no paper arm: `--urdf` alone), two modes each.
    assert_eq!(csv.lines().count(), 1 + 12, "{csv}");
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    for pair in rows.chunks(2) {
        assert_eq!((pair[0][1], pair[1][1]), ("kinematic", "dynamic"));
        assert_eq!(pair[0][2], "0", "{:?}", pair[0]);
        let g: f64 = pair[1][2].parse().unwrap();
        assert!(
            (g - pdff::sim::STANDARD_GRAVITY).abs() < 1e-9,
            "{:?}: every example robot stands or hangs in a vertical plane",
            pair[1]
        );
    }
    assert!(
        stdout.contains("Of the 6 robots that feel gravity in their plane"),
        "{stdout}"
    );
}

#[test]
fn the_studies_refuse_what_they_set_themselves() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let o = small_mechanism(&out, &["--optimizer", "cmaes"]);
    fails_with(&o, 2, &["--optimizer"]);
    fails_with(&small_mechanism(&out, &["--targets", "0"]), 2, &["targets"]);
    fails_with(&small_robots(&out, &["--mode", "dynamic"]), 2, &["--mode"]);
    fails_with(&small_robots(&out, &["--sessions", "0"]), 2, &["sessions"]);
    assert!(!out.exists(), "nothing written");
}

#[test]
fn pdff_papers_report_includes_both_studies_once_they_are_in_its_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    assert!(
        small_paper(out, &["--no-ablation", "--no-sweep"])
            .status
            .success()
    );
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(report.contains("run `pdff mechanism` into it"), "{report}");
    assert!(report.contains("run `pdff robots` into it"), "{report}");
    assert!(small_mechanism(out, &[]).status.success());
    assert!(small_robots(out, &[]).status.success());
    assert!(
        small_paper(out, &["--no-ablation", "--no-sweep", "--resume"])
            .status
            .success()
    );
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    let mechanism = std::fs::read_to_string(out.join("mechanism/MECHANISM.md")).unwrap();
    let robots = std::fs::read_to_string(out.join("robots/ROBOTS.md")).unwrap();
    assert!(
        report.contains(&mechanism) && report.contains(&robots),
        "{report}"
    );
    assert!(!report.contains("into it, and a later"), "{report}");
}
