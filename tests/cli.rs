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
        2,
        &["lengths = 0", "finite number > 0"],
    );
    fails_with(
        &pdff(&["urdf", "--name", "bad", "--lengths", "0.5,nan"]),
        2,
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

/// Every file under `dir`, by path relative to it, with its bytes.
fn tree(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    fn walk(
        base: &std::path::Path,
        dir: &std::path::Path,
        out: &mut std::collections::BTreeMap<String, Vec<u8>>,
    ) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                let rel = p.strip_prefix(base).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = std::collections::BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Asserts that two study folders hold the same files with the same bytes.
fn same_tree(a: &std::path::Path, b: &std::path::Path) {
    let (ta, tb) = (tree(a), tree(b));
    assert_eq!(
        ta.keys().collect::<Vec<_>>(),
        tb.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (name, bytes) in &ta {
        assert!(*bytes == tb[name], "{name} differs");
    }
}

fn session_files(dir: &std::path::Path) -> usize {
    tree(dir)
        .keys()
        .filter(|k| k.contains("sessions/") && k.ends_with(".bin"))
        .count()
}

const SMALL_STUDY: [&str; 11] = [
    "reproduce",
    "--urdf",
    "urdf/human.urdf",
    "urdf/three_link.urdf",
    "--targets",
    "2",
    "--sessions",
    "3",
    "--updates",
    "10",
    "--no-timings",
];

fn small_study(out: &std::path::Path, extra: &[&str]) -> Output {
    let mut args: Vec<&str> = SMALL_STUDY.to_vec();
    args.extend(["-q", "--out", out.to_str().unwrap()]);
    args.extend(extra);
    pdff(&args)
}

#[test]
fn a_stopped_study_resumes_to_the_same_bytes_as_an_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    let o = small_study(&whole, &[]);
    assert!(o.status.success(), "{:?}", text(&o));
    // 2 presets x 2 arms x 2 targets x 3 sessions.
    assert_eq!(session_files(&whole), 24);

    fails_with(&small_study(&parts, &["--stop-after", "5"]), 1, &["--resume"]);
    assert_eq!(
        session_files(&parts),
        5,
        "exactly the computed sessions are stored"
    );
    assert!(!parts.join("REPORT.md").exists());
    fails_with(
        &small_study(&parts, &["--stop-after", "7", "--resume"]),
        1,
        &["--resume"],
    );
    assert_eq!(
        session_files(&parts),
        12,
        "a resumed run adds to the stored sessions"
    );
    let o = small_study(&parts, &["--resume"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("12 of 24 sessions were read"), "{out}");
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

#[test]
fn a_killed_study_resumes_to_the_same_bytes_as_an_uninterrupted_one() {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let (whole, killed) = (dir.path().join("whole"), dir.path().join("killed"));
    // 3 arms x 20 targets x 10 sessions of 20 updates, one preset.
    let study = |out: &std::path::Path| -> Vec<String> {
        [
            "reproduce",
            "--preset",
            "paper",
            "--updates",
            "20",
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
    // Kill it once it has stored some sessions: far fewer than the 600.
    loop {
        let stored = killed
            .join("paper/sessions/human")
            .read_dir()
            .map_or(0, |d| d.count());
        if stored >= 10 {
            break;
        }
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the study ended before it was killed: {status}");
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(9), "killed, not finished");
    assert!(!killed.join("REPORT.md").exists());
    let stored = session_files(&killed);
    assert!((10..600).contains(&stored), "{stored} sessions stored");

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

/// The README's table of bad inputs, row by row: what each gets.
#[test]
fn every_bad_input_of_the_readme_table_gets_its_message_and_exit_code() {
    let dir = tempfile::tempdir().unwrap();
    let d = |name: &str| dir.path().join(name).display().to_string();
    let small = ["--targets", "1", "--sessions", "1", "--updates", "2", "-q"];
    let usage: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["learn", "--samples", "1"],
            vec!["samples (K) = 1", "at least 2"],
        ),
        (
            vec!["learn", "--samples", "200000"],
            vec!["samples (K)", "at most 100000"],
        ),
        (vec!["learn", "--h", "0"], vec!["h = 0", "finite number > 0"]),
        (vec!["learn", "--h", "-1"], vec!["h = -1"]),
        (
            vec!["learn", "--lambda-init", "0"],
            vec!["lambda_init = 0", "> 0"],
        ),
        (
            vec!["learn", "--lambda-min", "-0.1"],
            vec!["lambda_min (floor) = -0.1"],
        ),
        (
            vec!["learn", "--lambda-max", "0.01"],
            vec!["ceiling = 0.01", ">= the floor"],
        ),
        (
            vec!["learn", "--relative-floor", "2"],
            vec!["relative floor = 2", "[0, 1]"],
        ),
        (
            vec!["learn", "--updates", "0"],
            vec!["updates = 0", "at least one update"],
        ),
        (
            vec!["learn", "--updates", "1000000"],
            vec!["updates", "10 million rollouts"],
        ),
        (vec!["learn", "--h", "nan"], vec!["h = NaN", "finite"]),
        (
            vec!["learn", "--lambda-init", "inf"],
            vec!["lambda_init = inf", "finite"],
        ),
        (vec!["learn", "--dt", "nan"], vec!["dt = NaN"]),
        (vec!["learn", "--width", "-0.05"], vec!["basis width = -0.05"]),
        (vec!["learn", "--dt", "1"], vec!["dt = 1", "at most the horizon"]),
        (vec!["learn", "--dt", "1e-9"], vec!["dt", "million time steps"]),
        (vec!["learn", "--n-basis", "0"], vec!["n_basis = 0"]),
        (
            vec!["learn", "--weighting", "cem", "--elites", "30"],
            vec!["elites = 30", "between 1 and K"],
        ),
        (
            vec!["learn", "--target", "nan,1"],
            vec!["'nan' is not a finite number"],
        ),
        (vec!["learn", "--target", "1"], vec!["two numbers x,y"]),
        (
            vec!["learn", "--target", "1e200,0"],
            vec!["target", "at most 1e100"],
        ),
        (
            vec!["learn", "--preset", "octave"],
            vec!["'octave'", "possible values: paper, matlab2013"],
        ),
        (vec!["reproduce", "--preset", "octave"], vec!["possible values"]),
        (
            vec!["learn", "--covariance", "full"],
            vec!["'full'", "possible values: paper, matlab2013"],
        ),
        (vec!["learn", "--frobnicate"], vec!["--frobnicate"]),
        (
            vec!["reproduce", "--targets", "0"],
            vec!["targets = 0", "between 1 and 20"],
        ),
        (
            vec!["reproduce", "--sessions", "0"],
            vec!["sessions", "at least one"],
        ),
        (
            vec!["reproduce", "--sessions", "100000"],
            vec!["sessions", "10 million session-updates"],
        ),
        (
            vec!["reproduce", "--threads", "5000"],
            vec!["threads = 5000", "at most 1024"],
        ),
        (vec!["reproduce", "--h", "0", "--targets", "1"], vec!["h = 0"]),
        (
            vec!["paper", "--draws", "0"],
            vec!["draws = 0", "between 1 and 1000000"],
        ),
        (
            vec!["interactions", "--draws", "2000000"],
            vec!["draws = 2000000"],
        ),
        (
            vec!["urdf", "--name", "a", "--lengths", "0.5,-0.3"],
            vec!["lengths = -0.3", "finite number > 0"],
        ),
        (
            vec!["urdf", "--name", "a\"<b", "--lengths", "0.5"],
            vec!["name = 'a\"<b'", "letters, digits"],
        ),
    ];
    for (args, needles) in &usage {
        let o = pdff(args);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: stderr lacks {n:?}: {err}");
        }
    }

    // Unreadable inputs and invalid URDFs (the URDF table has one test per
    // problem in tests/morphology.rs) are runtime failures naming the file.
    let latin1 = d("latin1.urdf");
    std::fs::write(&latin1, b"<robot name=\"\xe9\"/>").unwrap();
    let deep = d("deep.urdf");
    std::fs::write(
        &deep,
        format!("<robot name=\"r\">{}</robot>", "<link name=\"a\">".repeat(200)),
    )
    .unwrap();
    for (args, needles) in [
        (
            vec!["learn", "--urdf", "urdf/nope.urdf"],
            vec!["urdf/nope.urdf", "No such file"],
        ),
        (
            vec!["learn", "--urdf", "urdf"],
            vec!["cannot read URDF file 'urdf'", "directory"],
        ),
        (vec!["inspect", latin1.as_str()], vec!["latin1.urdf", "UTF-8"]),
        (vec!["inspect", deep.as_str()], vec!["levels deep"]),
        (
            vec!["sensitivity", "--urdf", "urdf/nope.urdf"],
            vec!["urdf/nope.urdf"],
        ),
    ] {
        fails_with(&pdff(&args), 1, &needles);
    }
    // Each cause is said once.
    let (_, err) = text(&pdff(&["learn", "--urdf", "urdf"]));
    assert_eq!(err.matches("directory").count(), 1, "{err}");

    // Unwritable outputs: a runtime failure naming the path; a study finds out
    // before it computes anything.
    let file = d("a_file");
    std::fs::write(&file, "earlier results\n").unwrap();
    let below = format!("{file}/out");
    let mut reproduce = vec!["reproduce", "--out", below.as_str()];
    reproduce.extend(small);
    for args in [
        reproduce.clone(),
        vec!["learn", "-q", "--updates", "2", "--out", below.as_str()],
        vec!["sensitivity", "--out", below.as_str()],
        vec!["urdf", "--paper", "human", "--out", below.as_str()],
    ] {
        fails_with(&pdff(&args), 1, &["a_file"]);
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "earlier results\n");

    // A target out of reach: a warning, and the session runs.
    let o = pdff(&["learn", "-q", "--target", "2,0", "--updates", "3"]);
    assert!(
        o.status.success() && text(&o).1.contains("beyond the arm's reach"),
        "{:?}",
        text(&o)
    );

    // Costs that are all NaN or infinite: a runtime failure that says what to fix;
    // some of them: weight 0, counted and reported.
    fails_with(
        &pdff(&["learn", "-q", "--lambda-init", "1e307", "--updates", "3"]),
        1,
        &["NaN or infinite", "lower lambda_init"],
    );
    let o = pdff(&["learn", "-q", "--lambda-init", "6e306", "--updates", "20"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o)
            .0
            .contains("36 rollouts had a NaN or infinite cost and got weight 0"),
        "{:?}",
        text(&o)
    );
    let out = d("nan_study");
    let o = pdff(&[
        "reproduce",
        "--preset",
        "paper",
        "--urdf",
        "urdf/human.urdf",
        "--lambda-init",
        "6e306",
        "--updates",
        "20",
        "--targets",
        "1",
        "--sessions",
        "1",
        "-q",
        "--out",
        out.as_str(),
    ]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let count = stdout
        .split("warning: ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|n| n.parse::<usize>().ok())
        .unwrap_or_else(|| panic!("no count of non-finite rollouts in {stdout}"));
    assert!(
        count > 0 && stdout.contains("rollouts of human had a NaN or infinite cost"),
        "{stdout}"
    );
    let summary = std::fs::read_to_string(dir.path().join("nan_study/summary.json")).unwrap();
    assert!(
        summary.contains(&format!("\"non_finite_rollouts\": {count}")),
        "{summary}"
    );
    let report = std::fs::read_to_string(dir.path().join("nan_study/REPORT.md")).unwrap();
    assert!(report.contains(&format!(
        "- {count} rollouts had a NaN or infinite cost and got weight 0."
    )));
}

#[test]
fn paper_resumes_its_e1_study_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    let run = |out: &std::path::Path, extra: &[&str]| {
        let mut args = vec![
            "paper",
            "--targets",
            "1",
            "--sessions",
            "2",
            "--updates",
            "5",
            "--draws",
            "2",
            "--no-timings",
            "-q",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        pdff(&args)
    };
    assert!(run(&whole, &[]).status.success());
    fails_with(&run(&parts, &["--stop-after", "4"]), 1, &["--resume"]);
    assert_eq!(session_files(&parts), 4);
    // reproduce and paper are different studies: one cannot resume the other.
    fails_with(
        &small_study(&parts, &["--resume"]),
        2,
        &["command: reproduce here, paper in the folder"],
    );
    let o = run(&parts, &["--resume"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o).0.contains("4 of 12 sessions were read"),
        "{:?}",
        text(&o)
    );
    same_tree(&whole, &parts);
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
