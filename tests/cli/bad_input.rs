//! The guide's table "Bad input and what it gets" (chapter *Command line*), one test per row, so
//! that a failing row does not hide the others. Each row runs every example
//! the table gives and checks the message and the exit code. The rows on
//! URDF files, study folders and rerun sinks are tested with them
//! (`tests/library/morphology.rs`, `resume.rs`, `tests/library/rerun_files.rs`).

use crate::helpers::*;

/// Every `(arguments, what stderr must contain)` exits with 2 and no panic.
fn usage(cases: &[(&[&str], &[&str])]) {
    for (args, needles) in cases {
        let o = pdff(args);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        for n in *needles {
            assert!(err.contains(n), "{args:?}: stderr lacks {n:?}: {err}");
        }
    }
}

/// A temporary folder and a path in it as text.
fn scratch() -> (tempfile::TempDir, impl Fn(&str) -> String) {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().to_path_buf();
    (dir, move |name: &str| root.join(name).display().to_string())
}

const SMALL: [&str; 7] = ["--targets", "1", "--sessions", "1", "--updates", "2", "-q"];

#[test]
fn row_k_below_2_or_above_100000() {
    usage(&[
        (
            &["learn", "--samples", "1"],
            &["invalid --samples = 1", "at least 2"],
        ),
        (
            &["learn", "--samples", "200000"],
            &["invalid --samples", "at most 100000"],
        ),
    ]);
}

#[test]
fn row_h_not_positive() {
    usage(&[
        (&["learn", "--h", "0"], &["invalid --h = 0", "finite number > 0"]),
        (&["learn", "--h", "-1"], &["h = -1"]),
    ]);
}

#[test]
fn row_lambda_not_positive() {
    usage(&[
        (
            &["learn", "--lambda-init", "0"],
            &["invalid --lambda-init = 0", "> 0"],
        ),
        (
            &["learn", "--lambda-min", "-0.1"],
            &["invalid --lambda-min = -0.1"],
        ),
    ]);
}

#[test]
fn row_ceiling_below_the_floor_or_relative_floor_outside_0_1() {
    usage(&[
        (
            &["learn", "--lambda-max", "0.01"],
            &["invalid --lambda-max = 0.01", ">= the floor --lambda-min"],
        ),
        (
            &["learn", "--relative-floor", "2"],
            &["invalid --relative-floor = 2", "[0, 1]"],
        ),
    ]);
}

#[test]
fn row_zero_updates() {
    usage(&[(
        &["learn", "--updates", "0"],
        &["updates = 0", "at least one update"],
    )]);
}

#[test]
fn row_a_session_too_large_to_keep_in_memory() {
    usage(&[(
        &["learn", "--updates", "1000000"],
        &["updates", "10 million rollouts"],
    )]);
}

#[test]
fn row_nan_or_infinite_number() {
    usage(&[
        (&["learn", "--h", "nan"], &["h = NaN", "finite"]),
        (
            &["learn", "--lambda-init", "inf"],
            &["invalid --lambda-init = inf", "finite"],
        ),
        (&["learn", "--dt", "nan"], &["dt = NaN"]),
        (&["learn", "--target", "nan,1"], &["'nan' is not a finite number"]),
    ]);
}

#[test]
fn row_malformed_or_absurd_target() {
    usage(&[
        (&["learn", "--target", "1"], &["two numbers x,y"]),
        (&["learn", "--target", "1e200,0"], &["target", "at most 1e100"]),
    ]);
}

#[test]
fn row_impossible_timing_or_basis() {
    usage(&[
        (&["learn", "--dt", "1"], &["dt = 1", "at most the horizon"]),
        (&["learn", "--dt", "1e-9"], &["dt", "million time steps"]),
        (&["learn", "--n-basis", "0"], &["invalid --n-basis = 0"]),
        (&["learn", "--width", "-0.05"], &["invalid --width = -0.05"]),
    ]);
}

#[test]
fn row_elites_outside_1_to_k() {
    usage(&[(
        &["learn", "--weighting", "cem", "--elites", "30"],
        &["elites = 30", "between 1 and K"],
    )]);
}

#[test]
fn row_target_out_of_reach_warns_and_learns() {
    let o = pdff(&["learn", "-q", "--target", "2,0", "--updates", "3"]);
    let (_, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("warning: target (2, 0) is 2.000 from the base, beyond the arm's reach 1.000; learning runs anyway"),
        "{err}"
    );
}

#[test]
fn row_unknown_preset_switch_value_or_flag() {
    usage(&[
        (
            &["learn", "--preset", "octave"],
            &["'octave'", "possible values: paper, matlab2013"],
        ),
        (&["reproduce", "--preset", "octave"], &["possible values"]),
        (
            &["learn", "--covariance", "full"],
            &["'full'", "possible values: paper, matlab2013"],
        ),
        (&["learn", "--frobnicate"], &["--frobnicate"]),
    ]);
}

#[test]
fn row_dynamic_options_without_mode_dynamic() {
    usage(&[
        (
            &["learn", "--obstacles", "o.toml", "--kp", "nan"],
            &[
                "--kp, --obstacles apply to dynamic mode only",
                "set --mode to dynamic",
            ],
        ),
        (
            &["reproduce", "--substeps", "0"],
            &["--substeps applies to dynamic mode only"],
        ),
        // The sweep and the map are kinematic: they have no --mode at all.
        (&["sweep", "--mode", "dynamic"], &["unexpected argument '--mode'"]),
    ]);
}

#[test]
fn row_study_size() {
    usage(&[
        (
            &["reproduce", "--targets", "0"],
            &["targets = 0", "between 1 and 20"],
        ),
        (
            &["reproduce", "--targets", "21"],
            &["targets = 21", "between 1 and 20"],
        ),
        (&["reproduce", "--sessions", "0"], &["sessions", "at least one"]),
        (
            &["reproduce", "--sessions", "100000"],
            &["sessions", "10 million session-updates"],
        ),
        (
            &["reproduce", "--threads", "5000"],
            &["threads = 5000", "at most 1024"],
        ),
        (&["reproduce", "--h", "0", "--targets", "1"], &["invalid --h = 0"]),
    ]);
}

#[test]
fn row_e3_draws() {
    usage(&[
        (
            &["paper", "--draws", "0"],
            &["draws = 0", "between 1 and 1000000"],
        ),
        (&["interactions", "--draws", "2000000"], &["draws = 2000000"]),
    ]);
}

#[test]
fn row_urdf_command_lengths_or_name() {
    usage(&[
        (
            &["urdf", "--name", "a", "--lengths", "0.5,-0.3"],
            &["lengths = -0.3", "finite number > 0"],
        ),
        (
            &["urdf", "--name", "a\"<b", "--lengths", "0.5"],
            &["name = 'a\"<b'", "letters, digits"],
        ),
    ]);
}

#[test]
fn row_unreadable_input() {
    let (_dir, d) = scratch();
    let latin1 = d("latin1.urdf");
    std::fs::write(&latin1, b"<robot name=\"\xe9\"/>").unwrap();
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
}

#[test]
fn row_invalid_urdf_nested_too_deep() {
    let (_dir, d) = scratch();
    let deep = d("deep.urdf");
    std::fs::write(
        &deep,
        format!("<robot name=\"r\">{}</robot>", "<link name=\"a\">".repeat(200)),
    )
    .unwrap();
    fails_with(&pdff(&["inspect", deep.as_str()]), 1, &["levels deep"]);
}

#[test]
fn row_two_arms_with_the_same_file_name() {
    let (_dir, d) = scratch();
    let other = d("human.urdf");
    std::fs::copy("urdf/human.urdf", &other).unwrap();
    let mut args = vec!["reproduce", "--urdf", "urdf/human.urdf", other.as_str()];
    args.extend(SMALL);
    fails_with(&pdff(&args), 2, &["two arms are named 'human'"]);
}

#[test]
fn row_unwritable_output_leaves_earlier_files_alone() {
    let (_dir, d) = scratch();
    let file = d("a_file");
    std::fs::write(&file, "earlier results\n").unwrap();
    let below = format!("{file}/out");
    let mut reproduce = vec!["reproduce", "--out", below.as_str()];
    reproduce.extend(SMALL);
    for args in [
        reproduce.clone(),
        vec!["learn", "-q", "--updates", "2", "--out", below.as_str()],
        vec!["sensitivity", "--out", below.as_str()],
        vec!["urdf", "--paper", "human", "--out", below.as_str()],
    ] {
        fails_with(&pdff(&args), 1, &["a_file"]);
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "earlier results\n");
}

#[test]
fn row_rerun_session_outside_the_study() {
    let mut args = vec!["reproduce", "--rerun-session", "3,1"];
    args.extend(["--targets", "2", "--sessions", "1", "--updates", "2", "-q"]);
    usage(&[(
        &args,
        &["rerun-session = 3,1: give TARGET,SESSION from 1, TARGET at most the study's targets"],
    )]);
}

#[test]
fn row_every_cost_of_an_update_nan_or_infinite() {
    fails_with(
        &pdff(&["learn", "-q", "--lambda-init", "1e307", "--updates", "3"]),
        1,
        &["NaN or infinite", "lower lambda_init"],
    );
}

#[test]
fn row_some_costs_nan_or_infinite_are_counted_everywhere() {
    let o = pdff(&["learn", "-q", "--lambda-init", "4e306", "--updates", "20"]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        text(&o)
            .0
            .contains("17 rollouts had a NaN or infinite cost and got weight 0"),
        "{:?}",
        text(&o)
    );
    let (_dir, d) = scratch();
    let out = d("nan_study");
    let o = pdff(&[
        "reproduce",
        "--preset",
        "paper",
        "--urdf",
        "urdf/human.urdf",
        "--lambda-init",
        "4e306",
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
    let summary = std::fs::read_to_string(format!("{out}/summary.json")).unwrap();
    assert!(
        summary.contains(&format!("\"non_finite_rollouts\": {count}")),
        "{summary}"
    );
    let report = std::fs::read_to_string(format!("{out}/REPORT.md")).unwrap();
    assert!(report.contains(&format!(
        "- {count} rollouts had a NaN or infinite cost and got weight 0."
    )));
}
