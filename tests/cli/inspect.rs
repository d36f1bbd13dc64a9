//! `pdff inspect`: shipped and broken URDF files.

use crate::common::*;
use crate::helpers::*;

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
    slider[4] = joint(
        "slider",
        "prismatic",
        "base",
        "a",
        "0 0 0",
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
fn a_rest_angle_a_rounding_error_below_zero_prints_as_plus_zero() {
    // The UR5-like forearm's rest angle is about -1e-17: it printed "-0.0000".
    let o = pdff(&[
        "inspect",
        "--urdf",
        "urdf/robots/ur_like.urdf",
        "--joints",
        "shoulder_lift_joint,elbow_joint,wrist_1_joint",
    ]);
    let (stdout, stderr) = text(&o);
    assert!(o.status.success(), "{stderr}");
    let forearm = stdout.lines().find(|l| l.contains("forearm_link")).unwrap();
    assert!(forearm.contains("rest +0.0000"), "{forearm}");
    assert!(!stdout.contains("-0.0000"), "{stdout}");
}
