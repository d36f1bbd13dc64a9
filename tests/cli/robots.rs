//! The robots of `urdf/robots/` on the command line (issue 12): each passes
//! `inspect` and learns to reach a target at 0.6 x its reach within 0.05 x
//! its reach (in at least two of the seeds 1, 2 and 3: the Panda-like arm
//! has a local optimum at 7.8 % of its reach that one seed in ten falls
//! into, with either sampler); sub-chains through --joints; refusals name
//! the reason; input is bounded.

use crate::helpers::*;

/// (file, extra options, reach) of every test robot.
const ROBOTS: [(&str, &[&str], f64); 7] = [
    (
        "ur_like.urdf",
        &["--joints", "shoulder_lift_joint,elbow_joint,wrist_1_joint"],
        0.9119,
    ),
    (
        "panda_like.urdf",
        &["--joints", "panda_joint2,panda_joint4,panda_joint6"],
        0.857893,
    ),
    ("acrobot.urdf", &[], 3.05),
    ("rrbot.urdf", &[], 1.85),
    ("double_pendulum.urdf", &[], 1.0),
    ("small_mesh_arm.urdf", &[], 0.2),
    ("saturating_arm.urdf", &[], 1.0),
];

/// The number after `what` in `text`.
fn number_after(text: &str, what: &str) -> f64 {
    let at = text.find(what).unwrap_or_else(|| panic!("no {what:?} in {text}")) + what.len();
    text[at..]
        .trim_start()
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn every_robot_passes_inspect_and_learns_to_reach_within_5_percent() {
    for (file, extra, reach) in ROBOTS {
        let path = format!("urdf/robots/{file}");
        let mut args = vec!["inspect", "--urdf", path.as_str()];
        args.extend(extra);
        let o = pdff(&args);
        let (out, err) = text(&o);
        assert!(o.status.success(), "{file}: {out}{err}");
        let measured = number_after(&out, "reach");
        assert!((measured - reach).abs() < 1e-6, "{file}: reach {measured}");
        for needle in [
            "plane: normal",
            "base link",
            "tip link",
            "locked:",
            "out of plane",
        ] {
            assert!(out.contains(needle), "{file}: no {needle:?} in {out}");
        }
        let target = format!("{},{}", 0.36 * reach, 0.48 * reach);
        let mut errors = Vec::new();
        for seed in ["1", "2", "3"] {
            let mut args = vec![
                "learn",
                "--urdf",
                path.as_str(),
                "--target",
                target.as_str(),
                "--seed",
                seed,
                "-q",
            ];
            args.extend(extra);
            let o = pdff(&args);
            let (out, err) = text(&o);
            assert!(o.status.success(), "{file}: {out}{err}");
            errors.push(number_after(&out, "reach error"));
        }
        let within = errors.iter().filter(|&&e| e <= 0.05 * reach).count();
        assert!(
            within >= 2,
            "{file}: reach errors {errors:?} (seeds 1-3) of reach {reach}"
        );
    }
}

#[test]
fn inspect_shows_the_notes_of_the_leniencies() {
    let o = pdff(&[
        "inspect",
        "urdf/robots/acrobot.urdf",
        "urdf/robots/double_pendulum.urdf",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    for needle in [
        "note: link 'world' is a parent but not declared: it is the fixed base",
        "<material> element(s) without a name (line 20, 39, 62)",
        "far end of its <collision> cylinder",
        "revolute joint(s) without lower/upper limits, or with 0/0 ('hinge')",
    ] {
        assert!(out.contains(needle), "no {needle:?} in {out}");
    }
}

#[test]
fn the_whole_ur_arm_is_refused_for_its_axes_with_the_sub_chains_to_try() {
    let o = pdff(&["inspect", "urdf/robots/ur_like.urdf"]);
    fails_with(
        &o,
        1,
        &[
            "4 problems, the most fundamental first",
            "joint 'shoulder_lift_joint' rotates about",
            "--joints",
            "shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_3_joint",
        ],
    );
    let o = pdff(&["learn", "--urdf", "urdf/robots/ur_like.urdf"]);
    fails_with(&o, 1, &["not parallel"]);
}

#[test]
fn a_lock_outside_the_limits_and_an_unknown_joint_are_refused_by_name() {
    let o = pdff(&[
        "inspect",
        "urdf/robots/panda_like.urdf",
        "--joints",
        "panda_joint2,panda_joint6",
    ]);
    fails_with(
        &o,
        1,
        &[
            "'panda_joint4'",
            "outside its limits",
            "give it an angle within them with --lock",
        ],
    );
    let o = pdff(&[
        "inspect",
        "urdf/robots/panda_like.urdf",
        "--joints",
        "panda_joint2,panda_joint6",
        "--lock",
        "panda_joint4=-1.5",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("panda_joint4=-1.5"), "{out}");
    let o = pdff(&["inspect", "urdf/robots/panda_like.urdf", "--joints", "elbow"]);
    fails_with(&o, 1, &["'elbow'", "'panda_joint1'"]);
    let o = pdff(&["inspect", "urdf/robots/panda_like.urdf", "--lock", "panda_joint4"]);
    fails_with(&o, 2, &["NAME=ANGLE"]);
}

#[test]
fn tip_option_overrides_the_rule() {
    let o = pdff(&[
        "inspect",
        "urdf/robots/ur_like.urdf",
        "--joints",
        "shoulder_lift_joint,elbow_joint,wrist_1_joint",
        "--tip",
        "tool0",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("tip link 'tool0'"), "{out}");
    let o = pdff(&["inspect", "urdf/robots/rrbot.urdf", "--tip", "nowhere"]);
    fails_with(&o, 1, &["'nowhere'", "'camera_link'"]);
}

#[test]
fn the_librarys_errors_and_notes_name_the_flags_to_give() {
    // The library names parameters (`lock`); the command line prints its flags.
    let flags_only = |err: &str| assert!(!err.contains('`'), "a parameter left in backticks: {err}");
    let learn = |extra: &[&str]| {
        let mut args = vec![
            "learn",
            "--urdf",
            "urdf/robots/ur_like.urdf",
            "--updates",
            "1",
            "-q",
        ];
        args.extend_from_slice(extra);
        pdff(&args)
    };
    let o = learn(&["--lock", "nope=1"]);
    fails_with(
        &o,
        1,
        &["--lock names joint 'nope', which the URDF does not have"],
    );
    flags_only(&text(&o).1);
    let o = learn(&["--joints", "shoulder_lift_joint,nope"]);
    fails_with(&o, 1, &["--joints names joint 'nope'"]);
    let o = learn(&[
        "--joints",
        "shoulder_lift_joint,elbow_joint,wrist_1_joint",
        "--tip",
        "nowhere",
    ]);
    fails_with(
        &o,
        1,
        &["--tip names link 'nowhere', which is not the last link of the arm"],
    );
    flags_only(&text(&o).1);
    let o = learn(&[]);
    fails_with(
        &o,
        1,
        &["carve a planar sub-chain out of it with --joints (Selection::joints)"],
    );
    flags_only(&text(&o).1);
    let o = learn(&[
        "--joints",
        "shoulder_lift_joint,elbow_joint",
        "--lock",
        "elbow_joint=0",
    ]);
    fails_with(
        &o,
        1,
        &["is both a joint of the arm (--joints) and locked (--lock): choose one"],
    );
    let o = pdff(&["inspect", "urdf/human.urdf", "--max-urdf-bytes", "100"]);
    fails_with(&o, 1, &["(raise the limit with --max-urdf-bytes)"]);
    flags_only(&text(&o).1);
    // Notes too.
    let o = pdff(&[
        "inspect",
        "urdf/robots/panda_like.urdf",
        "--joints",
        "panda_joint2,panda_joint4,panda_joint6",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        out.contains("no package 'franka_like' was found (give its folder with --package-path franka_like=DIR, or set ROS_PACKAGE_PATH)"),
        "{out}"
    );
    flags_only(&out);
}

#[test]
fn the_saturating_arm_warns_in_dynamic_mode() {
    let o = pdff(&[
        "learn",
        "--urdf",
        "urdf/robots/saturating_arm.urdf",
        "--target",
        "0.36,0.48",
        "--mode",
        "dynamic",
        "--updates",
        "20",
        "-q",
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let saturated = number_after(&out, "torque saturation:");
    assert!(saturated > 0.0, "{out}");
    assert!(
        err.contains("warning: the learned movement saturates the torque"),
        "{err}"
    );
    assert!(err.contains("more than 5% of the arm's reach"), "{err}");
}

#[test]
fn reproduce_takes_a_sub_chain() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ur");
    let o = one_session_study(
        &out,
        &[
            "--urdf",
            "urdf/robots/ur_like.urdf",
            "--joints",
            "shoulder_lift_joint,elbow_joint,wrist_1_joint",
        ],
    );
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{stdout}{err}");
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(
        summary.contains("\"arm\": \"ur_like\"") && summary.contains("\"dofs\": 3"),
        "{summary}"
    );
}

#[test]
fn dev_zero_and_a_1_gb_file_are_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.urdf");
    std::fs::File::create(&big).unwrap().set_len(1 << 30).unwrap();
    fails_with(
        &pdff(&["inspect", big.to_str().unwrap()]),
        1,
        &[
            "larger than the 16777216 bytes",
            "1073741824 bytes",
            "--max-urdf-bytes",
        ],
    );
    #[cfg(unix)]
    fails_with(
        &pdff(&["inspect", "/dev/zero"]),
        1,
        &["larger than the 16777216 bytes"],
    );
    // The limit can be raised (and lowered).
    fails_with(
        &pdff(&["inspect", "urdf/human.urdf", "--max-urdf-bytes", "100"]),
        1,
        &["larger than the 100 bytes"],
    );
}

#[test]
fn a_dynamic_study_reports_torque_saturation_in_summary_json_and_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sat");
    let o = one_session_study(
        &out,
        &["--urdf", "urdf/robots/saturating_arm.urdf", "--mode", "dynamic"],
    );
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{stdout}{err}");
    assert!(
        stdout.contains("the learned movement saturates the torque"),
        "{stdout}"
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    // The kinematic twin has no saturation fields, the dynamic run has both.
    assert_eq!(
        summary.matches("\"saturated_sessions\": 1.0").count(),
        1,
        "{summary}"
    );
    assert_eq!(summary.matches("\"saturated_mean\"").count(), 1, "{summary}");
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    assert!(
        report.contains("Torque saturation, saturating_arm: in 100 % of the sessions"),
        "{report}"
    );
}

/// A paper-preset study of 2 targets x 1 session x 10 updates into `out`,
/// with `extra` options (the arms).
fn one_session_study(out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "reproduce",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "10",
    ];
    args.extend([
        "--preset",
        "paper",
        "--no-timings",
        "-q",
        "--out",
        out.to_str().unwrap(),
    ]);
    args.extend(extra);
    pdff(&args)
}
