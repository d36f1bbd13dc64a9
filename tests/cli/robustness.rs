//! Beyond the paper on the command line: `--seeds`, `pdff ablate`, `pdff sweep`.

use crate::helpers::*;

#[test]
fn seeds_replicate_the_study_and_the_report_says_which_claims_hold() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("seeds");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "reproduce",
            "--targets",
            "2",
            "--sessions",
            "2",
            "--updates",
            "15",
            "--no-timings",
            "-q",
            "--out",
        ];
        args.push(out.to_str().unwrap());
        args.extend(extra);
        pdff(&args)
    };
    let o = run(&["--seeds", "1..3"]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(stdout.contains("replication over 3 seeds:"), "{stdout}");
    for f in [
        "replication.json",
        "replication/seed_2/study.json",
        "replication/seed_3/REPORT.md",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    assert!(
        !out.join("replication/seed_1").exists(),
        "seed 1 is the main study"
    );
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for s in [
        "## Replication over seeds",
        "| human: joints 1, 2, 3 freed in that order | paper |",
        "| E3: medians human > equidistant > inverted | - |",
        "### The authors' code and the noise floor",
    ] {
        assert!(report.contains(s), "REPORT.md lacks {s}");
    }
    // The main study is seed 1's: the same files as a plain run of seed 1,
    // but for the report's added section and the replication's files.
    let plain = dir.path().join("plain");
    let o = pdff(&[
        "reproduce",
        "--targets",
        "2",
        "--sessions",
        "2",
        "--updates",
        "15",
        "--no-timings",
        "-q",
        "--out",
        plain.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    for f in [
        "paper/curves_human.csv",
        "matlab2013/sessions_inverted_human.csv",
        "summary.json",
    ] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(plain.join(f)).unwrap(),
            "{f}"
        );
    }
    for bad in ["3..1", "1,1", "x", "1..5000"] {
        fails_with(&run(&["--seeds", bad]), 2, &["--seeds"]);
    }
}

#[test]
fn ablate_runs_every_combination_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ab");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "ablate",
            "--targets",
            "1",
            "--sessions",
            "2",
            "--updates",
            "10",
            "-q",
            "--out",
        ];
        args.push(out.to_str().unwrap());
        args.extend(extra);
        pdff(&args)
    };
    let o = run(&[]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o).0.contains("128 variants (0 read from the folder)"),
        "{:?}",
        text(&o)
    );
    let variants = std::fs::read_to_string(out.join("ablation/variants.csv")).unwrap();
    assert_eq!(variants.lines().count(), 129);
    assert!(
        variants
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("0,paper,paper,paper")
    );
    assert!(
        variants
            .lines()
            .nth(128)
            .unwrap()
            .starts_with("127,bcavnft,matlab2013")
    );
    let effects = std::fs::read_to_string(out.join("ablation/effects.csv")).unwrap();
    assert_eq!(effects.lines().filter(|l| l.starts_with("main,")).count(), 7 * 12);
    assert_eq!(
        effects.lines().filter(|l| l.starts_with("interaction,")).count(),
        2 * 21
    );
    let md = std::fs::read_to_string(out.join("ablation/ABLATION.md")).unwrap();
    assert!(
        md.contains("`paper` (paper)") && md.contains("`bcavnft` (2013 code)"),
        "{md}"
    );
    assert_eq!(
        std::fs::read_dir(out.join("ablation/variants")).unwrap().count(),
        128,
        "every variant stored"
    );
    let before = std::fs::read_to_string(out.join("ablation/variants.csv")).unwrap();
    let o = run(&["--resume"]);
    assert!(
        text(&o).0.contains("128 variants (128 read from the folder)"),
        "{:?}",
        text(&o)
    );
    assert!(
        std::fs::read_to_string(out.join("ablation/variants.csv")).unwrap() == before,
        "a resumed ablation gives the same table, bit for bit"
    );
    // Another study is refused, and forced it reuses nothing.
    fails_with(
        &run(&["--resume", "--seed", "2"]),
        2,
        &["another configuration", "--force"],
    );
    let o = run(&["--resume", "--seed", "2", "--force"]);
    assert!(text(&o).0.contains("(0 read from the folder)"), "{:?}", text(&o));
    // The ablation sets the preset's switches itself: it has no such flags.
    fails_with(
        &run(&["--preset", "paper"]),
        2,
        &["unexpected argument '--preset'"],
    );
    fails_with(
        &run(&["--covariance", "matlab2013"]),
        2,
        &["unexpected argument '--covariance'"],
    );
}

#[test]
fn sweep_generates_loadable_arms_and_a_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sw");
    let o = pdff(&[
        "sweep",
        "--steps",
        "5",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "15",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(stdout.contains("8 arms (0 read from the folder)"), "{stdout}");
    let urdfs: Vec<_> = std::fs::read_dir(out.join("sweep/urdf")).unwrap().collect();
    assert_eq!(urdfs.len(), 5);
    let r1 = out.join("sweep/urdf/r_1.00.urdf");
    let o = pdff(&["inspect", r1.to_str().unwrap()]);
    assert!(
        o.status.success() && text(&o).0.contains("6 joints"),
        "{:?}",
        text(&o)
    );
    let csv = std::fs::read_to_string(out.join("sweep/sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 8);
    assert!(csv.contains("\nhuman,true,0.58"), "{csv}");
    let svg = std::fs::read_to_string(out.join("sweep/sweep.svg")).unwrap();
    assert!(svg.contains("inverted_human") && svg.contains("proximodistal index"));
    fails_with(
        &pdff(&["sweep", "--from", "2", "--to", "1"]),
        2,
        &["invalid --from/--to/--steps = 2..1"],
    );
}

/// A small map into `out` (3 ratios x 3-4 joints, 2 targets, 2 sessions,
/// 20 updates).
pub(crate) fn small_map(out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "map",
        "--steps",
        "3",
        "--min-joints",
        "3",
        "--max-joints",
        "4",
        "--targets",
        "2",
        "--sessions",
        "2",
        "--updates",
        "20",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    pdff(&args)
}

#[test]
fn map_writes_a_heat_map_and_table_and_resumes_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    let o = small_map(&out, &[]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(stdout.contains("6 arms (0 read from the folder)"), "{stdout}");
    assert!(stdout.contains("sensitivity vs freeing, pooled over"), "{stdout}");
    let urdfs: Vec<_> = std::fs::read_dir(out.join("map/urdf")).unwrap().collect();
    assert_eq!(urdfs.len(), 6);
    let o = pdff(&["inspect", out.join("map/urdf/r_2.00_j4.urdf").to_str().unwrap()]);
    assert!(
        o.status.success() && text(&o).0.contains("4 joints"),
        "{:?}",
        text(&o)
    );
    let csv = std::fs::read_to_string(out.join("map/map.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 6, "{csv}");
    assert!(
        csv.starts_with("arm,ratio,joints,freeing_index,freeing_index_lo,freeing_index_hi"),
        "{csv}"
    );
    assert!(csv.contains("\nr_0.50_j3,0.5,3,"), "{csv}");
    let md = std::fs::read_to_string(out.join("map/MAP.md")).unwrap();
    for s in [
        "### Morphology map: link ratio x number of joints",
        "| r < 1 (proximal links long) |",
        "| joints | 0.50 | 1.00 | 2.00 |",
        "Sensitivity as the explanation",
        "![map](map.svg)",
    ] {
        assert!(md.contains(s), "MAP.md lacks {s}:\n{md}");
    }
    let svg = std::fs::read_to_string(out.join("map/map.svg")).unwrap();
    assert!(
        svg.contains("freeing index [90 % interval]") && svg.contains("shoulder"),
        "{svg}"
    );
    // Resumed: every arm read, the same bytes.
    let o = small_map(&out, &["--resume"]);
    assert!(
        text(&o).0.contains("6 arms (6 read from the folder)"),
        "{:?}",
        text(&o)
    );
    assert_eq!(std::fs::read_to_string(out.join("map/map.csv")).unwrap(), csv);
    assert_eq!(std::fs::read_to_string(out.join("map/MAP.md")).unwrap(), md);
    // Another rule is another map: refused, and forced nothing is reused.
    fails_with(
        &small_map(&out, &["--resume", "--margin", "1.25"]),
        2,
        &["another configuration", "--force"],
    );
    let o = small_map(&out, &["--resume", "--margin", "1.25", "--force"]);
    assert!(text(&o).0.contains("(0 read from the folder)"), "{:?}", text(&o));
    // Impossible grids and rules are refused before anything runs.
    let bad = dir.path().join("bad");
    let map = |extra: &[&str]| pdff(&[&["map", "--out", bad.to_str().unwrap()], extra].concat());
    fails_with(
        &map(&["--min-joints", "1"]),
        2,
        &["invalid --min-joints/--max-joints = "],
    );
    fails_with(
        &map(&["--min-joints", "5", "--max-joints", "4"]),
        2,
        &["invalid --min-joints/--max-joints = "],
    );
    fails_with(
        &map(&["--max-joints", "21"]),
        2,
        &["invalid --min-joints/--max-joints = 3..21"],
    );
    fails_with(&map(&["--margin", "0.9"]), 2, &["invalid --margin = 0.9"]);
    fails_with(&map(&["--hold", "0"]), 2, &["invalid --hold = 0"]);
    fails_with(
        &map(&["--from", "-1"]),
        2,
        &["invalid --from/--to/--steps = -1..2"],
    );
    fails_with(&map(&["--mode", "dynamic"]), 2, &["unexpected argument '--mode'"]);
    assert!(!bad.exists(), "a refused map writes nothing");
}

#[test]
fn a_long_study_logs_its_progress_when_standard_error_is_a_file() {
    // 128 variants x 3 arms x 1 target x 4 sessions: at least the 500 from
    // which a study logs a line at every tenth (standard error is a pipe
    // here, as in a cluster job's log); with -q it prints none.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ab");
    let args = [
        "ablate",
        "--targets",
        "1",
        "--sessions",
        "4",
        "--updates",
        "2",
        "--out",
    ];
    let o = pdff(&[&args[..], &[out.to_str().unwrap()]].concat());
    let (_, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("progress: ")).collect();
    assert_eq!(lines.len(), 10, "{err}");
    assert!(lines[0].starts_with("progress: 154 of 1536 sessions"), "{err}");
    assert!(lines[9].starts_with("progress: 1536 of 1536 sessions"), "{err}");
    let o = pdff(&[&args[..], &[out.to_str().unwrap(), "--force", "-q"]].concat());
    assert!(!text(&o).1.contains("progress: "), "{:?}", text(&o));
}
