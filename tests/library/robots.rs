//! Real robots, real URDF files (issue 12): the robots in `urdf/robots/`,
//! the loader's leniencies and their notes, planar sub-chains
//! ([`Selection`]), the tip rule, every problem at once, bounded input, the
//! scale-free reach cost and torque saturation. Each case names what it pins.

use crate::common::*;
use pdff::error::MorphologyError;
use pdff::learn::Task;
use pdff::model::{MAX_URDF_BYTES, Morphology, Note, PaperArm, Selection, planar_arm_urdf};
use pdff::sim::DynamicsConfig;
use pdff::study::{Mode, Session, SessionConfig};

fn robot_file(name: &str) -> std::path::PathBuf {
    root().join("urdf/robots").join(name)
}

fn load_robot(name: &str, selection: &Selection) -> Morphology {
    Morphology::loader()
        .selection(selection.clone())
        .file(robot_file(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn ur_selection() -> Selection {
    Selection::joints(["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"])
}

fn panda_selection() -> Selection {
    Selection::joints(["panda_joint2", "panda_joint4", "panda_joint6"])
}

fn assert_lengths(m: &Morphology, want: &[f64], tolerance: f64) {
    assert_eq!(m.dofs(), want.len(), "{}", m.name());
    for (got, want) in m.lengths().iter().zip(want) {
        assert!(
            (got - want).abs() <= tolerance,
            "{}: {:?} vs {want:?}",
            m.name(),
            m.lengths()
        );
    }
}

fn has_note(m: &Morphology, pred: impl Fn(&Note) -> bool) -> bool {
    m.info().notes.iter().any(pred)
}

/// The problems of an error, one or several.
fn problems(e: &MorphologyError) -> Vec<&MorphologyError> {
    match e {
        MorphologyError::Several { problems, .. } => problems.iter().collect(),
        one => vec![one],
    }
}

#[test]
fn ur_like_sub_chain_has_the_ur5_lengths_and_its_tool_frame_is_a_coincident_tip() {
    let m = load_robot("ur_like.urdf", &ur_selection());
    // Upper arm 0.425, forearm 0.39225, wrist 1 to wrist 2 0.09465 in the plane.
    assert_lengths(&m, &[0.425, 0.39225, 0.09465], 1e-12);
    assert_eq!(m.tip_link(), "ee_link");
    assert_eq!(m.info().base_link, "world");
    let locked: Vec<&str> = m.info().locked.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(locked, ["shoulder_pan_joint", "wrist_2_joint", "wrist_3_joint"]);
    assert!(has_note(
        &m,
        |n| matches!(n, Note::CoincidentTips { tip, others } if tip == "ee_link" && others.contains("tool0"))
    ));
    // The offsets along the axes (0.13585 - 0.1197, then 0.093 + 0.0823) are
    // out of the plane, whose normal (x × y, +y world up) is the axes' -y.
    let off = &m.info().out_of_plane;
    assert!(
        (off[1] - 0.1197).abs() < 1e-12 && (off[3] - (0.1197 - 0.093 - 0.0823)).abs() < 1e-12,
        "{off:?}"
    );
    // The wrist link stands at a right angle to the forearm.
    assert!((m.links()[2].rest_angle.abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    // The tool frame as the tip gives the same arm.
    let tool = load_robot("ur_like.urdf", &ur_selection().tip("tool0"));
    assert_eq!(tool.tip_link(), "tool0");
    assert_eq!(tool.lengths(), m.lengths());
}

#[test]
fn ur_like_whole_is_refused_for_its_axes_with_every_skew_joint_and_a_suggestion() {
    let e = Morphology::from_file(robot_file("ur_like.urdf")).unwrap_err();
    let list = problems(&e);
    let skew: Vec<&str> = list
        .iter()
        .map(|p| match p {
            MorphologyError::NonParallelAxes { joint, first, .. } => {
                assert_eq!(first, "shoulder_pan_joint");
                joint.as_str()
            }
            other => panic!("not an axis problem: {other}"),
        })
        .collect();
    assert_eq!(
        skew,
        [
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_3_joint"
        ]
    );
    let msg = e.to_string();
    assert!(msg.starts_with("4 problems"), "{msg}");
    assert!(
        msg.contains("with `joints` (Selection::joints)")
            && msg.contains("shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_3_joint"),
        "{msg}"
    );
    assert!(!msg.contains("tool0"), "the tool frame is no problem: {msg}");
}

#[test]
fn panda_like_sub_chain_has_the_panda_lengths_with_the_hand_as_tip_and_ignores_the_fingers() {
    let m = load_robot("panda_like.urdf", &panda_selection());
    // (0.316, 0.0825), (0.384, 0.0825), (0.088, 0.107): the published offsets.
    let want = [
        0.316f64.hypot(0.0825),
        0.384f64.hypot(0.0825),
        0.088f64.hypot(0.107),
    ];
    assert_lengths(&m, &want, 1e-12);
    assert!(
        (want[0] - 0.327).abs() < 5e-4 && (want[1] - 0.393).abs() < 5e-4 && (want[2] - 0.139).abs() < 5e-4
    );
    assert_eq!(m.tip_link(), "panda_hand");
    assert!(has_note(
        &m,
        |n| matches!(n, Note::IgnoredJoints { joints, count: 2 } if joints.contains("panda_finger_joint1"))
    ));
    assert!(m.info().out_of_plane.iter().all(|o| o.abs() < 1e-12));
    // The fingers hang on a prismatic joint: their mass is not the hand's.
    let hand_and_link7_and_link6 = 1.55 + 0.54 + 0.73;
    assert!(
        (m.links()[2].mass - hand_and_link7_and_link6).abs() < 1e-12,
        "{}",
        m.links()[2].mass
    );
}

#[test]
fn a_locked_joint_outside_its_limits_is_refused_and_a_lock_inside_them_moves_the_arm() {
    // Without panda_joint4 in the arm it is locked at 0, outside [-3.0718, -0.0698].
    let sel = Selection::joints(["panda_joint2", "panda_joint6"]);
    let panda = |sel: Selection| {
        Morphology::loader()
            .selection(sel)
            .file(robot_file("panda_like.urdf"))
    };
    let e = panda(sel.clone()).unwrap_err();
    assert!(
        problems(&e).iter().any(|p| matches!(p, MorphologyError::BadLockAngle { joint, angle, .. } if joint == "panda_joint4" && *angle == 0.0)),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("joint 'panda_joint4' would be locked at 0 rad, outside its limits [-3.0718, -0.0698]: give it an angle within them with `lock` (Selection::lock)"),
        "{e}"
    );
    let bent = panda(sel.lock("panda_joint4", -1.5)).unwrap();
    assert_eq!(bent.dofs(), 2);
    assert_eq!(
        bent.info()
            .locked
            .iter()
            .find(|(n, _)| n == "panda_joint4")
            .map(|l| l.1),
        Some(-1.5)
    );
    // Locking the elbow bends the arm: shoulder to hand is shorter than stretched.
    let straight = 0.316f64.hypot(0.0825) + 0.384f64.hypot(0.0825);
    assert!(bent.lengths()[0] < straight - 0.05, "{:?}", bent.lengths());
}

#[test]
fn selection_mistakes_name_the_joint_and_the_candidates() {
    let bad = |sel: Selection| {
        Morphology::loader()
            .selection(sel)
            .file(robot_file("panda_like.urdf"))
            .unwrap_err()
    };
    let e = bad(Selection::joints(["panda_joint2", "elbow"]));
    assert!(
        matches!(e, MorphologyError::UnknownJoint { ref joint, role: "joints", ref candidates } if joint == "elbow" && candidates.iter().any(|c| c == "panda_joint7")),
        "{e}"
    );
    let e = bad(Selection::joints(["panda_finger_joint1"]));
    assert!(
        matches!(e, MorphologyError::NotRevolute { ref kind, .. } if kind == "prismatic"),
        "{e}"
    );
    let e = bad(panda_selection().lock("panda_joint4", 0.5));
    assert!(
        problems(&e)
            .iter()
            .any(|p| matches!(p, MorphologyError::LockedAndSelected { joint } if joint == "panda_joint4")),
        "{e}"
    );
    let e = bad(panda_selection().tip("panda_link3"));
    assert!(
        matches!(e, MorphologyError::UnknownTip { ref link, ref candidates } if link == "panda_link3" && candidates.contains(&"panda_hand".to_string())),
        "{e}"
    );
    let e = bad(Selection::joints(["panda_joint2", "panda_joint4"]).lock("panda_joint1", f64::NAN));
    assert!(
        matches!(e, MorphologyError::BadLockAngle { ref joint, .. } if joint == "panda_joint1"),
        "{e}"
    );
}

#[test]
fn acrobot_with_undeclared_world_and_nameless_materials_loads_with_its_tip_from_geometry() {
    let m = load_robot("acrobot.urdf", &Selection::all());
    // The lower link's cylinder (length 2.1, centred 1 below the elbow) ends 2.05 below it.
    assert_lengths(&m, &[1.0, 2.05], 1e-12);
    assert_eq!(m.info().base_link, "world");
    assert!(has_note(
        &m,
        |n| matches!(n, Note::UndeclaredBase { link } if link == "world")
    ));
    assert!(has_note(
        &m,
        |n| matches!(n, Note::UnnamedMaterial { count: 3, lines } if lines.starts_with("20"))
    ));
    assert!(has_note(
        &m,
        |n| matches!(n, Note::TipFromGeometry { link, element: "collision", shape: "cylinder" } if link == "lower_link")
    ));
    assert!(m.joints().iter().all(|j| j.continuous));
}

#[test]
fn rrbot_ignores_its_camera_and_laser_for_the_tip_but_counts_their_mass() {
    let m = load_robot("rrbot.urdf", &Selection::all());
    // link3's box reaches from 0.05 below to 0.95 above its joint.
    assert_lengths(&m, &[0.9, 0.95], 1e-12);
    assert_eq!(m.tip_link(), "link3");
    assert!(has_note(&m, |n| matches!(
        n,
        Note::TipFromGeometry { shape: "box", .. }
    )));
    assert!(has_note(
        &m,
        |n| matches!(n, Note::IgnoredLinks { links, count: 2 } if links.contains("camera_link") && links.contains("hokuyo_link"))
    ));
    assert!(
        (m.links()[1].mass - (1.0 + 2e-5)).abs() < 1e-12,
        "{}",
        m.links()[1].mass
    );
}

#[test]
fn double_pendulum_without_limits_is_unlimited_with_a_note() {
    let m = load_robot("double_pendulum.urdf", &Selection::all());
    assert_lengths(&m, &[0.5, 0.5], 1e-12);
    let hinge = &m.joints()[1];
    assert!(hinge.continuous && hinge.lower == f64::NEG_INFINITY && hinge.upper == f64::INFINITY);
    assert_eq!(hinge.effort, 5.0);
    assert!(has_note(
        &m,
        |n| matches!(n, Note::UnlimitedRevolute { joints, count: 1 } if joints == "'hinge'")
    ));
    // A written 0/0 is the same as missing.
    let mut e = two_link_elements();
    e[5] = joint(
        "j2",
        "revolute",
        "a",
        "b",
        "0.3 0 0",
        r#"<axis xyz="0 0 1"/><limit lower="0" upper="0" effort="1" velocity="1"/>"#,
    );
    let m = Morphology::from_urdf_str(&robot(&e)).unwrap();
    assert!(m.joints()[1].continuous);
}

#[test]
fn small_mesh_arm_never_reads_its_missing_meshes() {
    let m = load_robot("small_mesh_arm.urdf", &Selection::all());
    assert_lengths(&m, &[0.12, 0.08], 1e-12);
    assert!(m.links().iter().all(|l| l.collision_radius.is_none()));
    assert!((m.length_scale() - 0.2).abs() < 1e-15);
}

#[test]
fn limit_without_velocity_and_joint_without_axis_are_notes() {
    // Both axes along x (j1's by the URDF default), the links along y.
    let e = vec![
        link("base"),
        link("a"),
        link("b"),
        link("tip"),
        joint(
            "j1",
            "revolute",
            "base",
            "a",
            "0 0 0",
            r#"<limit lower="-1" upper="1" effort="1"/>"#,
        ),
        joint(
            "j2",
            "revolute",
            "a",
            "b",
            "0 0.3 0",
            r#"<axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="2"/>"#,
        ),
        joint("tip_joint", "fixed", "b", "tip", "0 0.2 0", ""),
    ];
    let m = Morphology::from_urdf_str(&robot(&e)).unwrap();
    assert_eq!(m.lengths(), [0.3, 0.2]);
    assert_eq!(m.joints()[0].velocity, 0.0);
    assert_eq!(m.joints()[1].velocity, 2.0);
    assert!(has_note(
        &m,
        |n| matches!(n, Note::LimitWithoutVelocity { joints, count: 1 } if joints == "'j1'")
    ));
    assert!(has_note(
        &m,
        |n| matches!(n, Note::DefaultAxis { joints, count: 1 } if joints == "'j1'")
    ));
}

#[test]
fn one_message_reports_every_problem_most_fundamental_first() {
    // A slider between base and tip, a skew axis, and no tip.
    let e = vec![
        link("base"),
        link("s"),
        link("a"),
        link("b"),
        joint(
            "slider",
            "prismatic",
            "base",
            "s",
            "0 0 0",
            r#"<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>"#,
        ),
        revolute("j1", "s", "a", "0 0 0", "0 0 1"),
        revolute("j2", "a", "b", "0.3 0 0", "0 1 0"),
    ];
    let err = Morphology::from_urdf_str(&robot(&e)).unwrap_err();
    let list = problems(&err);
    assert_eq!(list.len(), 3, "{err}");
    assert!(
        matches!(list[0], MorphologyError::UnsupportedJoint { joint, .. } if joint == "slider"),
        "{err}"
    );
    assert!(
        matches!(list[1], MorphologyError::NonParallelAxes { joint, .. } if joint == "j2"),
        "{err}"
    );
    assert!(
        matches!(list[2], MorphologyError::MissingTip { link } if link == "b"),
        "{err}"
    );
    assert_eq!(list.len(), 3, "{err}");
}

#[test]
fn lists_in_messages_are_capped() {
    let mut e = two_link_elements();
    for i in 0..30 {
        e.push(link(&format!("stray{i}")));
    }
    let msg = Morphology::from_urdf_str(&robot(&e)).unwrap_err().to_string();
    assert!(msg.contains("and 21 more"), "{msg}");
    assert!(msg.len() < 400, "{} characters: {msg}", msg.len());
}

#[test]
fn files_above_the_size_limit_are_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("arm.urdf");
    std::fs::write(&path, robot(&two_link_elements())).unwrap();
    assert!(Morphology::from_file(&path).is_ok());
    let e = Morphology::loader().max_bytes(100).file(&path).unwrap_err();
    assert!(
        matches!(e, MorphologyError::TooLarge { limit: 100, ref size, .. } if size.ends_with(" bytes")),
        "{e}"
    );
    assert_eq!(MAX_URDF_BYTES, 16 << 20, "the documented default");
    #[cfg(unix)]
    {
        let e = Morphology::from_file("/dev/zero").unwrap_err();
        assert!(matches!(e, MorphologyError::TooLarge { .. }), "{e}");
    }
}

#[test]
fn huge_coordinates_are_named_too_large_not_zero_length() {
    let mut e = two_link_elements();
    e[6] = joint("tip_joint", "fixed", "b", "tip", "1e308 1e308 0", "");
    let msg = Morphology::from_urdf_str(&robot(&e)).unwrap_err().to_string();
    assert!(
        msg.contains("joint 'tip_joint' <origin xyz>") && msg.contains("1e308") && msg.contains("too large"),
        "{msg}"
    );
}

#[test]
fn xacro_and_broken_xml_are_refused_with_their_line() {
    let xacro = "<robot name=\"x\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<xacro:property name=\"l\" value=\"1\"/>\n</robot>";
    let msg = Morphology::from_urdf_str(xacro).unwrap_err().to_string();
    assert!(msg.contains("line 2") && msg.contains("xacro"), "{msg}");
    let broken = "<robot name=\"x\">\n<link name=\"a\">\n</robot>";
    let e = Morphology::from_urdf_str(broken).unwrap_err();
    assert!(
        matches!(e, MorphologyError::Xml { .. }) && e.to_string().contains("line 3"),
        "{e}"
    );
}

#[test]
fn a_cycle_beside_the_root_is_named() {
    let mut e = two_link_elements();
    e.push(link("c"));
    e.push(link("d"));
    e.push(revolute("jc", "c", "d", "0.1 0 0", "0 0 1"));
    e.push(revolute("jd", "d", "c", "0.1 0 0", "0 0 1"));
    let e = Morphology::from_urdf_str(&robot(&e)).unwrap_err();
    assert!(
        matches!(e, MorphologyError::Cycle { ref links } if *links == ["c", "d"]),
        "{e}"
    );
}

#[test]
fn the_paper_arms_have_length_scale_exactly_one() {
    for arm in PaperArm::ALL {
        let m = Morphology::from_file(root().join(format!("urdf/{}.urdf", arm.name()))).unwrap();
        let total = m.total_length();
        println!(
            "{}: total length {total:?} (bits {:#x})",
            arm.name(),
            total.to_bits()
        );
        assert!((total - 1.0).abs() < 1e-12);
        assert_eq!(m.length_scale(), 1.0, "{}", arm.name());
    }
    let m = Morphology::planar_chain("x", &[0.1, 0.2]).unwrap();
    assert!((m.length_scale() - 0.3).abs() < 1e-15);
}

#[test]
fn the_same_arm_at_0_2_2_and_20_metres_reaches_equally_well() {
    // PI^BB amplifies last-bit differences between the copies over 100
    // updates, so each copy's error is the mean over 8 sessions.
    let mut relative = Vec::new();
    for scale in [0.2, 2.0, 20.0] {
        let lengths = [0.5 * scale, 0.3 * scale, 0.2 * scale];
        let m = Morphology::from_urdf_str(&planar_arm_urdf("three_link", &lengths)).unwrap();
        let target = [0.36 * scale, 0.48 * scale];
        let task = Task::for_arm(&m, target, Default::default());
        assert_eq!(task.length_scale, m.length_scale());
        let mut sum = 0.0;
        for seed in 1..=8 {
            let record = Session::new(&m, target, SessionConfig::default(), seed)
                .unwrap()
                .run(&mut [])
                .unwrap();
            sum += record.final_error / scale;
        }
        relative.push(sum / 8.0);
    }
    println!("mean final error / reach at 0.2, 2, 20 m: {relative:?}");
    let (lo, hi) = relative
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
    assert!(
        hi < 0.05,
        "every copy reaches within 5% of its reach: {relative:?}"
    );
    assert!(
        hi <= 1.1 * lo,
        "relative errors within 10% of each other: {relative:?}"
    );
}

#[test]
fn dynamic_mode_counts_torque_saturation() {
    let config = {
        let mut c = SessionConfig::default();
        c.updates = 10;
        c.mode = Mode::Dynamic(DynamicsConfig::default());
        c
    };
    let weak = load_robot("saturating_arm.urdf", &Selection::all());
    let record = Session::new(&weak, [0.36, 0.48], config.clone(), 1)
        .unwrap()
        .run(&mut [])
        .unwrap();
    assert!(record.dynamic);
    assert!(record.final_cost.saturated > 0, "{:?}", record.final_cost);
    let csv = pdff::output::session_csv(&record).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",saturated"), "{csv}");
    let strong = Morphology::from_file(root().join("urdf/three_link.urdf")).unwrap();
    let record = Session::new(&strong, [0.36, 0.48], config, 1)
        .unwrap()
        .run(&mut [])
        .unwrap();
    assert_eq!(record.final_cost.saturated, 0);
    // Kinematic mode: no column.
    let record = Session::new(
        &strong,
        [0.36, 0.48],
        {
            let mut c = SessionConfig::default();
            c.updates = 2;
            c
        },
        1,
    )
    .unwrap()
    .run(&mut [])
    .unwrap();
    assert!(!pdff::output::session_csv(&record).unwrap().contains("saturated"));
}

#[test]
fn missing_required_attributes_and_elements_are_refused_with_their_lines() {
    let text = "<robot name=\"m\">\n<link name=\"base\"/>\n<link>\n<inertial><mass/></inertial>\n\
                <collision><geometry><box/></geometry></collision>\n</link>\n\
                <joint name=\"j1\" type=\"hinge\"><parent link=\"base\"/><child link=\"a\"/></joint>\n</robot>";
    let e = Morphology::from_urdf_str(text).unwrap_err();
    let msg = e.to_string();
    for needle in [
        "line 3: <link> has no name=\"...\" attribute",
        "line 4: <mass> has no value=\"...\" attribute",
        "line 4: <inertial> has no <inertia> element",
        "line 5: <box> has no size=\"...\" attribute",
        "line 7: joint type 'hinge' is not a URDF joint type",
    ] {
        assert!(msg.contains(needle), "no {needle:?} in {msg}");
    }
    assert_eq!(problems(&e).len(), 5, "{msg}");
    // A transmission's <joint> has no type and is not a URDF joint.
    let mut e = two_link_elements();
    e.push(r#"<transmission name="t"><joint name="j1"><hardwareInterface>x</hardwareInterface></joint></transmission>"#.into());
    assert!(Morphology::from_urdf_str(&robot(&e)).is_ok());
}
