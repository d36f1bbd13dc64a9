//! The URDF loader: every shipped file loads, every bad file gets the error
//! that names what to fix.

use crate::common::*;
use pdff::error::MorphologyError;
use pdff::model::{Morphology, PaperArm, planar_arm_urdf};

fn load(elements: &[String]) -> Result<Morphology, MorphologyError> {
    Morphology::from_urdf_str(&robot(elements))
}

#[test]
fn every_shipped_urdf_loads() {
    let files = shipped_urdfs();
    assert!(
        files.len() >= 5,
        "urdf/ holds the paper's three arms and two more"
    );
    for f in files {
        let m = Morphology::from_file(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        assert!(m.dofs() >= 3, "{}", f.display());
        assert!(m.is_straight());
        for l in m.links() {
            assert!(l.mass > 0.0, "{}: link {} has an <inertial>", f.display(), l.name);
            assert!(
                l.collision_radius.is_some(),
                "{}: link {} has a collision shape",
                f.display(),
                l.name
            );
        }
        for j in m.joints() {
            assert!(j.lower < 0.0 && j.upper > 0.0 && j.effort > 0.0 && j.velocity > 0.0);
        }
    }
}

#[test]
fn paper_arms_have_the_spec_lengths() {
    let expected = [
        (
            "human",
            [0.422535, 0.352113, 0.112676, 0.042254, 0.042254, 0.028169],
        ),
        ("equidistant", [1.0 / 6.0; 6]),
        (
            "inverted_human",
            [0.028169, 0.042254, 0.042254, 0.112676, 0.352113, 0.422535],
        ),
    ];
    for (name, lengths) in expected {
        let m = Morphology::from_file(root().join(format!("urdf/{name}.urdf"))).unwrap();
        assert_eq!(m.dofs(), 6);
        assert!(
            (m.total_length() - 1.0).abs() < 1e-12,
            "{name} has total length 1"
        );
        for (got, want) in m.lengths().iter().zip(lengths) {
            assert!((got - want).abs() < 1e-6, "{name}: {got} vs {want}");
        }
    }
}

#[test]
fn shipped_paper_urdfs_are_what_the_generator_writes() {
    for arm in PaperArm::ALL {
        let file = std::fs::read_to_string(root().join(format!("urdf/{}.urdf", arm.name()))).unwrap();
        assert_eq!(
            file,
            planar_arm_urdf(arm.name(), &arm.lengths()),
            "regenerate with `pdff urdf --paper`"
        );
    }
}

#[test]
fn ten_dof_and_three_dof_arms_load() {
    let ten = Morphology::from_file(root().join("urdf/equidistant_10dof.urdf")).unwrap();
    assert_eq!(ten.dofs(), 10);
    let three = Morphology::from_file(root().join("urdf/three_link.urdf")).unwrap();
    assert_eq!(three.dofs(), 3);
    for (got, want) in three.lengths().iter().zip([0.5, 0.3, 0.2]) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
}

#[test]
fn two_link_chain_lengths_come_from_joint_origins() {
    let m = load(&two_link_elements()).unwrap();
    assert_eq!(m.lengths(), vec![0.3, 0.2]);
    assert_eq!(m.tip_link(), "tip");
    assert_eq!(m.joints()[0].name, "j1");
}

#[test]
fn continuous_joint_is_unlimited() {
    let mut e = two_link_elements();
    e[5] = joint("j2", "continuous", "a", "b", "0.3 0 0", r#"<axis xyz="0 0 1"/>"#);
    let m = load(&e).unwrap();
    assert!(m.joints()[1].continuous);
    assert_eq!(m.joints()[1].upper, f64::INFINITY);
}

#[test]
fn reversed_axis_turns_the_other_way() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "b", "0.3 0 0", "0 0 -1");
    let m = load(&e).unwrap();
    assert_eq!(m.joints()[1].sign, -1.0);
    let tip = m.end_effector(&[0.0, 0.5]).unwrap();
    assert!(tip[1] < 0.0, "a positive angle about -z turns clockwise: {tip:?}");
}

#[test]
fn arm_in_another_plane_is_measured_in_its_own_plane() {
    // Axes along y, links along z (up): the plane is x-z; lengths still 0.3, 0.2.
    let e = vec![
        link("base"),
        link("a"),
        link("b"),
        link("tip"),
        revolute("j1", "base", "a", "1 2 3", "0 1 0"),
        revolute("j2", "a", "b", "0 0 0.3", "0 1 0"),
        joint("tip_joint", "fixed", "b", "tip", "0 0 0.2", ""),
    ];
    let m = load(&e).unwrap();
    assert!((m.lengths()[0] - 0.3).abs() < 1e-12 && (m.lengths()[1] - 0.2).abs() < 1e-12);
    // A vertical plane: its +y is world up, so the arm stands along +y.
    let tip = m.end_effector(&[0.0, 0.0]).unwrap();
    assert!(
        tip[0].abs() < 1e-12 && (tip[1] - 0.5).abs() < 1e-12,
        "zero posture points up: {tip:?}"
    );
    assert_eq!(m.info().plane_rule, pdff::model::PlaneRule::Vertical);
}

#[test]
fn fixed_joints_in_the_middle_are_merged() {
    // j2's link "a" carries a fixed child "a2" with its own mass, 0.1 further.
    let e = vec![
        link("base"),
        link("a"),
        link("a2"),
        link("b"),
        link("tip"),
        revolute("j1", "base", "a", "0 0 0", "0 0 1"),
        joint("fix", "fixed", "a", "a2", "0.1 0 0", ""),
        revolute("j2", "a2", "b", "0.2 0 0", "0 0 1"),
        joint("tip_joint", "fixed", "b", "tip", "0.2 0 0", ""),
    ];
    let m = load(&e).unwrap();
    assert_eq!(m.dofs(), 2);
    assert!((m.lengths()[0] - 0.3).abs() < 1e-12);
    // Two masses of 0.1 with centres at 0.05 and 0.15 along the link.
    assert!((m.links()[0].mass - 0.2).abs() < 1e-12);
    assert!((m.links()[0].com[0] - 0.1).abs() < 1e-12);
    // Inertia: 2 x 0.001 about their own centres + 2 x 0.1 x 0.05² (parallel axes).
    assert!((m.links()[0].inertia - (0.002 + 0.0005)).abs() < 1e-12);
    // The tip link's mass (0.1 at 0.05 past the tip) merges into the last link.
    assert!((m.links()[1].mass - 0.2).abs() < 1e-12);
}

#[test]
fn fixed_side_branches_are_ignored() {
    let mut e = two_link_elements();
    e.push(link("camera"));
    e.push(joint("camera_mount", "fixed", "a", "camera", "0.1 0.1 0", ""));
    assert_eq!(load(&e).unwrap().dofs(), 2);
}

// ---- every error, named after what it catches, with its URDF inline ----

#[test]
fn missing_file_names_the_path() {
    let err = Morphology::from_file("no/such/arm.urdf").unwrap_err();
    assert!(matches!(err, MorphologyError::Io { .. }));
    assert!(err.to_string().contains("no/such/arm.urdf"));
}

#[test]
fn invalid_xml_is_an_xml_error() {
    let err = Morphology::from_urdf_str("<robot name=\"x\"><link name=\"a\"></robot").unwrap_err();
    assert!(matches!(err, MorphologyError::Xml { .. }), "{err:?}");
    let err = Morphology::from_urdf_str("this is not xml").unwrap_err();
    assert!(matches!(err, MorphologyError::Xml { .. }), "{err:?}");
}

#[test]
fn prismatic_floating_planar_and_spherical_joints_between_base_and_tip_are_refused_by_name() {
    // The slider carries the revolute joint j2: it is part of the chain.
    for kind in ["prismatic", "floating", "planar", "spherical"] {
        let mut e = two_link_elements();
        e[4] = joint(
            "slider",
            kind,
            "base",
            "a",
            "0 0 0",
            r#"<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>"#,
        );
        match load(&e) {
            Err(MorphologyError::UnsupportedJoint { joint, kind: k }) => {
                assert_eq!(joint, "slider");
                assert_eq!(k, kind);
            }
            // urdf-rs 0.9 may not parse every type name; then it is at least an XML error.
            Err(MorphologyError::Xml { message, .. }) => panic!("{kind}: parsed as XML error {message}"),
            other => panic!("{kind}: {other:?}"),
        }
        let msg = load(&e).unwrap_err().to_string();
        assert!(msg.contains("'slider'") && msg.contains(kind), "{msg}");
    }
}

#[test]
fn movable_joints_that_branch_are_refused() {
    let mut e = two_link_elements();
    e.push(link("c"));
    e.push(link("c_tip"));
    e.push(revolute("j2b", "a", "c", "0.3 0 0", "0 0 1"));
    e.push(joint("c_tip_joint", "fixed", "c", "c_tip", "0.1 0 0", ""));
    let err = load(&e).unwrap_err();
    assert!(
        matches!(err, MorphologyError::BranchingChain { ref link, .. } if link == "a"),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(msg.contains("'j2'") && msg.contains("'j2b'"), "{msg}");
}

#[test]
fn non_parallel_axes_name_the_joint() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "b", "0.3 0 0", "0 1 0");
    let err = load(&e).unwrap_err();
    assert!(
        matches!(err, MorphologyError::NonParallelAxes { ref joint, ref first, .. } if joint == "j2" && first == "j1"),
        "{err:?}"
    );
}

#[test]
fn rotated_joint_frame_makes_an_axis_non_parallel() {
    // The axis is z in j2's frame, but j2's frame is rolled by 90° about x.
    let mut e = two_link_elements();
    e[5] = r#"<joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0.3 0 0" rpy="1.5707963 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
        .to_string();
    assert!(matches!(
        load(&e).unwrap_err(),
        MorphologyError::NonParallelAxes { .. }
    ));
}

#[test]
fn zero_axis_is_refused() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "b", "0.3 0 0", "0 0 0");
    assert!(matches!(load(&e).unwrap_err(), MorphologyError::InvalidAxis { ref joint, .. } if joint == "j2"));
}

#[test]
fn no_movable_joint_is_refused() {
    let e = vec![
        link("base"),
        link("tip"),
        joint("f", "fixed", "base", "tip", "1 0 0", ""),
    ];
    assert!(matches!(load(&e).unwrap_err(), MorphologyError::NoMovableJoint));
}

#[test]
fn zero_length_link_names_the_link() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "b", "0 0 0", "0 0 1");
    let err = load(&e).unwrap_err();
    assert!(
        matches!(err, MorphologyError::ZeroLengthLink { ref link } if link == "a"),
        "{err:?}"
    );
    // An offset along the axis only is still zero length in the plane.
    let mut e = two_link_elements();
    e[6] = joint("tip_joint", "fixed", "b", "tip", "0 0 0.5", "");
    assert!(matches!(load(&e).unwrap_err(), MorphologyError::ZeroLengthLink { ref link } if link == "b"));
}

#[test]
fn chain_without_tip_link_says_how_to_add_one() {
    let mut e = two_link_elements();
    e.retain(|x| !x.contains("tip"));
    let err = load(&e).unwrap_err();
    assert!(
        matches!(err, MorphologyError::MissingTip { ref link } if link == "b"),
        "{err:?}"
    );
    assert!(err.to_string().contains("fixed joint"));
}

#[test]
fn two_tips_are_ambiguous() {
    let mut e = two_link_elements();
    e.push(link("tip2"));
    e.push(joint("tip2_joint", "fixed", "b", "tip2", "0.1 0 0", ""));
    assert!(matches!(load(&e).unwrap_err(), MorphologyError::AmbiguousTip { ref link, .. } if link == "b"));
}

#[test]
fn inverted_limits_name_the_joint() {
    let mut e = two_link_elements();
    e[5] = joint(
        "j2",
        "revolute",
        "a",
        "b",
        "0.3 0 0",
        r#"<axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="1" velocity="1"/>"#,
    );
    assert!(
        matches!(load(&e).unwrap_err(), MorphologyError::InvalidLimits { ref joint, .. } if joint == "j2")
    );
}

#[test]
fn nan_and_negative_numbers_are_refused_with_their_place() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "b", "NaN 0 0", "0 0 1");
    let msg = load(&e).unwrap_err().to_string();
    assert!(msg.contains("joint 'j2' <origin xyz>"), "{msg}");

    let mut e = two_link_elements();
    e[1] = r#"<link name="a"><inertial><mass value="-1"/>
        <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#
        .into();
    let msg = load(&e).unwrap_err().to_string();
    assert!(msg.contains("link 'a'") && msg.contains("mass"), "{msg}");
}

#[test]
fn unknown_link_and_two_roots_and_two_parents() {
    let mut e = two_link_elements();
    e[5] = revolute("j2", "a", "ghost", "0.3 0 0", "0 0 1");
    assert!(
        matches!(load(&e).unwrap_err(), MorphologyError::UnknownLink { ref link, .. } if link == "ghost")
    );

    let mut e = two_link_elements();
    e.push(link("floating_piece"));
    let msg = load(&e).unwrap_err().to_string();
    assert!(
        msg.contains("'floating_piece'") && msg.contains("'base'"),
        "{msg}"
    );

    let mut e = two_link_elements();
    e.push(revolute("j3", "base", "b", "0.1 0 0", "0 0 1"));
    assert!(
        matches!(load(&e).unwrap_err(), MorphologyError::LinkWithTwoParents { ref link, .. } if link == "b")
    );
}

#[test]
fn a_cycle_has_no_root() {
    let e = vec![
        link("a"),
        link("b"),
        revolute("j1", "a", "b", "0.1 0 0", "0 0 1"),
        revolute("j2", "b", "a", "0.1 0 0", "0 0 1"),
    ];
    assert!(matches!(
        load(&e).unwrap_err(),
        MorphologyError::RootNotUnique { .. }
    ));
}
