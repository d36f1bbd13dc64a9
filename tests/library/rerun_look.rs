//! How the rerun recording looks, read back: the arm drawn y up in a fixed
//! view covering its reach, the plots' axes, colours distinct and visible
//! on the viewer's dark theme, and the robot's own URDF shapes.

use std::path::Path;

use rerun::external::re_sdk_types::blueprint::archetypes as bp;

use crate::rerun::{human, in_memory, in_memory_with};
use pdff::observer::rerun::UPDATE_TIMELINE;
use pdff::output::palette::{DARK_BACKGROUND, MIN_CONTRAST, ROLLOUT, contrast};
use pdff::prelude::*;

#[test]
fn the_arm_is_drawn_y_up_in_a_fixed_view_covering_the_reach_disc() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    let views = readback.views();
    let (_, view, _) = views
        .iter()
        .find(|(name, _, class)| name.ends_with("the arm") && class == "3D")
        .unwrap_or_else(|| panic!("no 3-D arm view in {views:?}"));
    let eye = format!("{view}/EyeControls3D");
    let position = readback
        .blueprint_vector(&eye, bp::EyeControls3D::descriptor_position().component)
        .expect("the eye's position is fixed by the blueprint");
    let target = readback
        .blueprint_vector(&eye, bp::EyeControls3D::descriptor_look_target().component)
        .expect("and where it looks");
    let up = readback
        .blueprint_vector(&eye, bp::EyeControls3D::descriptor_eye_up().component)
        .expect("and which way is up");
    // Looking down the plane's normal from +z at the base, +y up: the arm is
    // drawn the right way up, and counter-clockwise turns look
    // counter-clockwise (+x to the right).
    assert_eq!(up, [0.0, 1.0, 0.0]);
    assert_eq!(target, [0.0, 0.0, 0.0]);
    assert_eq!([position[0], position[1]], [0.0, 0.0]);
    assert!(position[2] > 0.0);
    // The view's half height at the plane (rerun's 3-D eye sees 50° from
    // top to bottom) covers the reach disc with a margin of 10 %.
    const RERUN_EYE_FOV_DEGREES: f64 = 50.0;
    let half = position[2] as f64 * (RERUN_EYE_FOV_DEGREES.to_radians() / 2.0).tan();
    let reach = arm.total_length();
    assert!(half >= reach * 1.1 - 1e-6, "{half} vs {reach}");
    assert!(half <= reach * 1.2, "{half}: the arm fills the view");
    // The target is above the base: y up in the data too.
    let target_point = readback.points_at_time("arm/target", UPDATE_TIMELINE, 1);
    assert_eq!(target_point, vec![[0.0, 0.85, 0.0]]);
    // The plots: the shares' axis leaves room above 1 for the legend.
    let (_, relative, _) = views
        .iter()
        .find(|(name, _, _)| name.starts_with("relative exploration"))
        .unwrap();
    let range = readback.blueprint_range(
        &format!("{relative}/ScalarAxis"),
        bp::ScalarAxis::descriptor_range().component,
    );
    // Shares lie in [0, 1]; the band above 1 holds the legend.
    assert_eq!(range, Some([0.0, 1.55]));
}

#[test]
fn no_two_joints_share_a_colour_and_rollouts_have_their_own() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    let rgb = |c: &[u8; 4]| [c[0], c[1], c[2]];
    let mut joints: Vec<[u8; 3]> = (1..=6)
        .map(|m| rgb(&readback.colours_of(&format!("exploration/lambda/joint_{m}"))[0]))
        .collect();
    let mut links: Vec<[u8; 3]> = readback.colours_of("arm/links").iter().map(rgb).collect();
    links.sort();
    links.dedup();
    joints.sort();
    joints.dedup();
    assert_eq!(joints.len(), 6, "six distinct joint colours");
    assert_eq!(links, joints, "the arm's links in the plots' colours");
    let rollouts: Vec<[u8; 3]> = readback.colours_of("arm/rollouts").iter().map(rgb).collect();
    assert!(!rollouts.is_empty());
    assert!(rollouts.iter().all(|c| *c == [ROLLOUT.0, ROLLOUT.1, ROLLOUT.2]));
    assert!(rollouts.iter().all(|c| !joints.contains(c)));
}

#[test]
fn no_logged_colour_is_too_dark_for_the_viewers_dark_theme() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    let colours = readback.colours();
    assert!(colours.len() > 100);
    for (entity, c) in colours {
        let ratio = contrast((c[0], c[1], c[2]), DARK_BACKGROUND);
        assert!(
            ratio >= MIN_CONTRAST,
            "{entity}: {c:?} has contrast {ratio:.2} on the dark theme"
        );
    }
}

/// An arm whose links carry every kind of URDF shape: a box on the base, a
/// cylinder and a sphere (named material), a capsule that only a
/// `<collision>` gives, and meshes (one found, one `package://`, one missing).
fn shapes_urdf(dir: &Path) -> std::path::PathBuf {
    let inertial = r#"<inertial><origin xyz="0.1 0 0"/><mass value="0.2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.002"/></inertial>"#;
    let urdf = format!(
        r#"<robot name="shapes">
  <material name="steel"><color rgba="0.7 0.7 0.75 1"/></material>
  <link name="base"><visual><geometry><box size="0.1 0.1 0.05"/></geometry></visual></link>
  <link name="upper">{inertial}
    <visual><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.3"/></geometry><material name="steel"/></visual>
    <visual><origin xyz="0.3 0 0"/><geometry><sphere radius="0.03"/></geometry></visual>
  </link>
  <link name="fore">{inertial}
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><capsule radius="0.015" length="0.2"/></geometry></collision>
  </link>
  <link name="hand">{inertial}
    <visual><geometry><mesh filename="hand.stl" scale="0.001 0.001 0.001"/></geometry></visual>
    <visual><geometry><mesh filename="package://robot/meshes/finger.dae"/></geometry></visual>
    <visual><geometry><mesh filename="missing.obj"/></geometry></visual>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="fore"/><child link="hand"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="hand"/><child link="tip"/><origin xyz="0.1 0 0"/></joint>
</robot>"#
    );
    let stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 100 0 0\nvertex 0 20 0\nendloop\nendfacet\nendsolid t\n";
    std::fs::write(dir.join("hand.stl"), stl).unwrap();
    let path = dir.join("shapes.urdf");
    std::fs::write(&path, urdf).unwrap();
    path
}

#[test]
fn the_robots_own_shapes_are_drawn_and_what_cannot_be_is_said() {
    let dir = tempfile::tempdir().unwrap();
    let arm = Morphology::from_file(shapes_urdf(dir.path())).unwrap();
    let config = {
        let mut c = SessionConfig::default();
        c.updates = 3;
        c
    };
    let (_, _, readback) = in_memory_with(&arm, [0.3, 0.3], config, "");
    let has = |entity: &str, component: &str| {
        let c = readback.components(entity);
        assert!(
            c.iter().any(|x| x == component),
            "{entity}: {c:?} has no {component}"
        );
        assert!(readback.has_static(entity), "{entity} is static");
    };
    has("arm/base/shape_1", "Boxes3D:half_sizes");
    has("arm/body/link_1/shape_1", "Cylinders3D:lengths");
    has("arm/body/link_1/shape_2", "Ellipsoids3D:half_sizes");
    has("arm/body/link_2/shape_1", "Capsules3D:lengths");
    has("arm/body/link_3/shape_1", "Asset3D:blob");
    // The package:// and missing meshes are not drawn, and said so.
    let paths = readback.entity_paths();
    assert!(
        !paths.contains(&"/arm/body/link_3/shape_2".to_string()),
        "{paths:?}"
    );
    let notes = pdff::observer::rerun::shape_notes(&arm);
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(notes[0].contains("package://robot/meshes/finger.dae") && notes[0].contains("not found"));
    assert!(notes[1].contains("missing.obj") && notes[1].contains("not found"));
    // The loader's notes say why, each file with its own reason.
    let why: Vec<String> = arm
        .info()
        .notes
        .iter()
        .filter(|n| matches!(n, pdff::model::Note::MeshesNotFound { .. }))
        .map(|n| n.to_string())
        .collect();
    assert_eq!(why.len(), 2, "{why:?}");
    assert!(
        why[0].contains("finger.dae") && why[0].contains("no package 'robot' was found"),
        "{why:?}"
    );
    assert!(
        why[1].contains("missing.obj") && why[1].contains("does not exist"),
        "{why:?}"
    );
    // Each link's shapes move with it: its pose is at its joint.
    for update in 1..=4 {
        let joints = readback.points_at_time("arm/joints", UPDATE_TIMELINE, update);
        for (m, joint) in joints.iter().enumerate().take(3) {
            let pose = readback
                .translation_at_time(&format!("arm/body/link_{}", m + 1), UPDATE_TIMELINE, update)
                .unwrap();
            assert_eq!(pose, *joint, "link {} at update {update}", m + 1);
        }
    }
}
