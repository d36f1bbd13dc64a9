//! Robots in their own world: the plane frame follows the URDF's z-up root
//! frame (ROS REP 103), so an arm moving in a vertical plane has +y world up
//! and +x horizontal, and feels the world's gravity projected into its
//! plane; an arm on a table (the paper's) keeps +x towards its tip and feels
//! none.

use pdff::model::{Morphology, PaperArm, PlaneRule, Selection};
use pdff::sim::{DynamicArm, DynamicsConfig, Gravity, STANDARD_GRAVITY};

use crate::common::{link, revolute, robot, root};

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn load(file: &str, joints: Option<&[&str]>) -> Morphology {
    let selection = match joints {
        Some(j) => Selection::joints(j.iter().copied()),
        None => Selection::all(),
    };
    Morphology::loader()
        .selection(selection)
        .file(root().join("urdf/robots").join(file))
        .unwrap_or_else(|e| panic!("{file}: {e}"))
}

#[test]
fn published_arms_in_vertical_planes_have_world_up_as_their_plus_y() {
    for (file, joints) in [
        (
            "ur_like.urdf",
            Some(&["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"][..]),
        ),
        ("acrobot.urdf", None),
        ("rrbot.urdf", None),
        ("double_pendulum.urdf", None),
        ("iiwa_like.urdf", Some(&["joint2", "joint4", "joint6"][..])),
        (
            "panda_like.urdf",
            Some(&["panda_joint2", "panda_joint4", "panda_joint6"][..]),
        ),
    ] {
        let m = load(file, joints);
        let info = m.info();
        assert_eq!(info.plane_rule, PlaneRule::Vertical, "{file}");
        assert!(
            close(&info.world_up, &[0.0, 1.0, 0.0]),
            "{file}: world up {:?}",
            info.world_up
        );
        assert!(
            info.plane_x[2].abs() < 1e-12,
            "{file}: +x is horizontal: {:?}",
            info.plane_x
        );
        // (x, y, normal) right-handed, y being world up (+z).
        assert!(
            close(&cross(info.plane_x, [0.0, 0.0, 1.0]), &m.normal()),
            "{file}: normal {:?}",
            m.normal()
        );
        // In the world's gravity these arms feel all of it, along -y.
        assert!(
            close(&Gravity::World.in_plane(&m), &[0.0, -STANDARD_GRAVITY]),
            "{file}"
        );
    }
    // The iiwa stands straight up at zero, the acrobot hangs straight down.
    let iiwa = load("iiwa_like.urdf", Some(&["joint2", "joint4", "joint6"]));
    let tip = iiwa.end_effector(&[0.0; 3]).unwrap();
    assert!(
        tip[0].abs() < 1e-12 && (tip[1] - (0.42 + 0.40 + 0.081)).abs() < 1e-12,
        "{tip:?}"
    );
    let acrobot = load("acrobot.urdf", None);
    let tip = acrobot.end_effector(&[0.0; 2]).unwrap();
    assert!(tip[0].abs() < 1e-12 && tip[1] < -3.0, "{tip:?}");
}

#[test]
fn arms_on_a_table_keep_their_frame_and_feel_no_world_gravity() {
    for arm in PaperArm::ALL {
        let m = Morphology::paper(arm).unwrap();
        let info = m.info();
        assert_eq!(info.plane_rule, PlaneRule::Horizontal);
        assert_eq!(info.world_up, [0.0, 0.0, 1.0]);
        assert_eq!(m.normal(), [0.0, 0.0, 1.0]);
        assert_eq!(info.plane_x, [1.0, 0.0, 0.0], "+x from the shoulder to the tip");
        let g = Gravity::World.in_plane(&m);
        assert!(
            g == [0.0, 0.0] && g[0].is_sign_positive() && g[1].is_sign_positive(),
            "{g:?}"
        );
        // The dynamic mode's default is the world's gravity: none here.
        assert_eq!(DynamicsConfig::default().gravity, Gravity::World);
        assert_eq!(
            DynamicArm::new(&m, &DynamicsConfig::default()).unwrap().gravity(),
            [0.0, 0.0]
        );
        // `--gravity plane` stands the arm up, whatever its plane.
        assert_eq!(Gravity::Plane.in_plane(&m), [0.0, -STANDARD_GRAVITY]);
        assert_eq!(Gravity::Off.in_plane(&m), [0.0, 0.0]);
    }
}

#[test]
fn a_tilted_plane_has_world_up_projected_as_its_plus_y() {
    // Axes along (0, 1, 1)/√2: a plane tilted 45° from the vertical, the
    // links along world x.
    let axis = "0 0.7071067811865476 0.7071067811865476";
    let e = vec![
        link("base"),
        link("a"),
        link("b"),
        link("tip"),
        revolute("j1", "base", "a", "0 0 0", axis),
        revolute("j2", "a", "b", "0.3 0 0", axis),
        crate::common::joint("t", "fixed", "b", "tip", "0.2 0 0", ""),
    ];
    let m = Morphology::from_urdf_str(&robot(&e)).unwrap();
    let info = m.info();
    assert_eq!(info.plane_rule, PlaneRule::Tilted);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // World up: half in the plane (its +y), half along the normal; none along +x.
    assert!(info.world_up[0].abs() < 1e-12, "{:?}", info.world_up);
    assert!((info.world_up[1] - h).abs() < 1e-12, "{:?}", info.world_up);
    assert!((info.world_up[2].abs() - h).abs() < 1e-12, "{:?}", info.world_up);
    assert!(info.plane_x[2].abs() < 1e-12, "+x horizontal: {:?}", info.plane_x);
    // The arm lies along +x, and feels the in-plane part of gravity.
    assert!(close(&m.end_effector(&[0.0, 0.0]).unwrap(), &[0.5, 0.0]));
    let g = Gravity::World.in_plane(&m);
    assert!(
        g[0].abs() < 1e-12 && (g[1] + STANDARD_GRAVITY * h).abs() < 1e-12,
        "{g:?}"
    );
}
