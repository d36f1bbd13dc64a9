//! The rerun recording, read back with rerun's own decoder: the entities a
//! newcomer is told about exist, every update is logged once, the values
//! are the session's own, every update's movement can be played, the arm
//! is drawn y up in a fixed view with its own shapes, and the colours are
//! distinct and visible on the viewer's dark theme.

use std::path::Path;
use std::process::Command;

use rerun::external::re_sdk_types::blueprint::archetypes as bp;

use crate::common::root;
use pdff::error::ObserverError;
use pdff::observer::RerunSink;
use pdff::observer::rerun::{
    MOVEMENT_TIMELINE, Readback, RerunObserver, Stream, UPDATE_TIMELINE, movement_period, session_layout,
};
use pdff::output::palette::{DARK_BACKGROUND, MIN_CONTRAST, ROLLOUT, contrast};
use pdff::prelude::*;

const UPDATES: usize = 12;

/// A viewer executable that exists nowhere.
const NO_VIEWER: &str = "rerun-viewer-that-is-not-installed";

fn human() -> Morphology {
    Morphology::from_file(root().join("urdf/human.urdf")).unwrap()
}

fn config() -> SessionConfig {
    {
        let mut c = SessionConfig::default();
        c.updates = UPDATES;
        c
    }
}

/// Keeps the mean of every update (and the final one), to check what is drawn.
#[derive(Default)]
struct Means(Vec<Vec<f64>>);

impl Observer<Cost> for Means {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.0.push(s.mean.to_vec());
        Ok(Flow::Continue)
    }

    fn observe_final(&mut self, s: &UpdateState<'_, Cost>) -> Result<(), ObserverError> {
        self.0.push(s.mean.to_vec());
        Ok(())
    }
}

/// Runs a session of `arm` to `target` under an observer writing to `rec`
/// (with the layout); returns its record and every update's mean.
fn stream_session(
    rec: &rerun::RecordingStream,
    arm: &Morphology,
    target: [f64; 2],
    config: SessionConfig,
    prefix: &str,
) -> (SessionRecord, Vec<Vec<f64>>) {
    let session = Session::new(arm, target, config, 3).unwrap();
    session_layout("test", prefix, arm.total_length())
        .send(rec)
        .unwrap();
    let mut observer = RerunObserver::new(rec, &session, prefix).unwrap();
    let mut means = Means::default();
    let record = session.run(&mut [&mut means, &mut observer]).unwrap();
    (record, means.0)
}

fn in_memory_with(
    arm: &Morphology,
    target: [f64; 2],
    config: SessionConfig,
    prefix: &str,
) -> (SessionRecord, Vec<Vec<f64>>, Readback) {
    let (rec, storage) = rerun::RecordingStreamBuilder::new("pdff_test").memory().unwrap();
    let (record, means) = stream_session(&rec, arm, target, config, prefix);
    rec.flush_blocking().unwrap();
    let readback = Readback::from_messages(&storage.take()).unwrap();
    (record, means, readback)
}

fn in_memory(arm: &Morphology, prefix: &str) -> (SessionRecord, Readback) {
    let (record, _, readback) = in_memory_with(arm, [0.0, 0.85], config(), prefix);
    (record, readback)
}

fn session_entities(prefix: &str, dofs: usize) -> Vec<String> {
    let mut e: Vec<String> = [
        "arm/joints",
        "arm/links",
        "arm/path",
        "arm/reach",
        "arm/rollouts",
        "arm/rollout_hands",
        "arm/strobe",
        "arm/target",
        "cost/acceleration",
        "cost/comfort",
        "cost/reach",
        "cost/total",
        "cost/log10/acceleration",
        "cost/log10/comfort",
        "cost/log10/reach",
        "cost/log10/total",
        "exploration/total",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for m in 1..=dofs {
        e.push(format!("exploration/lambda/joint_{m}"));
        e.push(format!("exploration/relative/joint_{m}"));
        e.push(format!("exploration/log10/joint_{m}"));
        e.push(format!("arm/body/link_{m}"));
        e.push(format!("arm/body/link_{m}/shape_1"));
    }
    e.iter().map(|p| format!("{prefix}{p}")).collect()
}

/// Nanoseconds of `seconds` on a duration timeline, plus 1 µs: a query
/// that falls on the row logged at `seconds` (the next step is 20 ms later).
fn at(seconds: f64) -> i64 {
    (seconds * 1e9).round() as i64 + 1_000
}

#[test]
fn every_documented_entity_is_logged() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    let paths = readback.entity_paths();
    for entity in session_entities("/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
}

#[test]
fn curves_are_the_sessions_numbers_once_per_update() {
    let arm = human();
    let (record, readback) = in_memory(&arm, "");
    // Updates 1..=N before each update, and N + 1 after the last.
    let expected: Vec<i64> = (1..=UPDATES as i64 + 1).collect();
    let lambda_1 = readback.scalars("exploration/lambda/joint_1");
    assert_eq!(lambda_1.iter().map(|p| p.0).collect::<Vec<_>>(), expected);
    assert_eq!(
        lambda_1[0].1,
        config().optimizer.lambda_init,
        "lambda_1 at update 1 is lambda_init"
    );
    for m in 0..6 {
        let logged = readback.scalars(&format!("exploration/lambda/joint_{}", m + 1));
        let log10 = readback.scalars(&format!("exploration/log10/joint_{}", m + 1));
        for (u, lambdas) in record.lambdas.iter().enumerate() {
            assert_eq!(logged[u].1, lambdas[m], "joint {} update {}", m + 1, u + 1);
            assert_eq!(log10[u].1, lambdas[m].log10(), "joint {} update {}", m + 1, u + 1);
        }
        assert_eq!(logged[UPDATES].1, record.final_lambdas[m]);
    }
    // Relative exploration sums to 1; the total is Σ lambda.
    let total = readback.scalars("exploration/total");
    for u in 0..=UPDATES {
        let sum: f64 = (1..=6)
            .map(|m| readback.scalars(&format!("exploration/relative/joint_{m}"))[u].1)
            .sum();
        assert!((sum - 1.0).abs() < 1e-12, "update {}: {sum}", u + 1);
    }
    assert_eq!(total[4].1, record.lambdas[4].iter().sum::<f64>());
    let cost = readback.scalars("cost/total");
    let reach = readback.scalars("cost/reach");
    let log_reach = readback.scalars("cost/log10/reach");
    for (u, c) in record.mean_costs.iter().enumerate() {
        assert_eq!(cost[u].1, c.total());
        assert_eq!(reach[u].1, c.reach);
        assert_eq!(log_reach[u].1, c.reach.log10());
    }
    assert_eq!(cost[UPDATES].1, record.final_cost.total());
    // The curves are on the movement timeline too, update u at u x P s, so
    // that no plot is empty there ("no error badges on any timeline").
    let period = movement_period(0.6);
    assert_eq!(period, 1.0);
    let on_movements = readback.scalars_on("exploration/total", MOVEMENT_TIMELINE);
    assert_eq!(on_movements.len(), UPDATES + 1);
    for (u, (time, value)) in on_movements.iter().enumerate() {
        assert_eq!(*time, ((u + 1) as f64 * period * 1e9).round() as i64);
        assert_eq!(*value, total[u].1);
    }
}

#[test]
fn series_are_named_after_the_urdf_joints() {
    let arm = human();
    let (_, readback) = in_memory(&arm, "");
    for m in 1..=6 {
        assert_eq!(
            readback.series_names(&format!("exploration/lambda/joint_{m}")),
            vec![format!("joint{m}")],
            "the URDF's joint name"
        );
    }
    // Another arm, other names.
    let mut named = human();
    for (i, name) in ["shoulder", "elbow", "wrist", "f1", "f2", "f3"]
        .into_iter()
        .enumerate()
    {
        named = named.with_joint(i, |j| j.name = name.to_string()).unwrap();
    }
    let (_, readback) = in_memory(&named, "");
    assert_eq!(
        readback.series_names("exploration/relative/joint_2"),
        vec!["elbow"]
    );
    assert_eq!(
        readback.series_names("exploration/log10/joint_1"),
        vec!["log₁₀ λ shoulder"]
    );
}

#[test]
fn the_arm_drawn_is_the_movement_learned() {
    let arm = human();
    let (record, readback) = in_memory(&arm, "run");
    let steps = config().policy.timing.n_steps();
    let terminal = config().cost.terminal.step(&config().policy.timing);
    // The learned (final) movement's hand path: up to t_N, ending at the
    // session's final tip; after t_N, faded, from there on.
    let path = readback.strips_at("run/arm/path", UPDATES as i64 + 1);
    assert_eq!(path.len(), 2);
    assert_eq!(path[0].len(), terminal + 1);
    assert_eq!(path[1].len(), steps - terminal);
    let tip = path[0][terminal];
    for k in 0..2 {
        assert!(
            (tip[k] as f64 - record.final_tip[k]).abs() < 1e-5,
            "{tip:?} vs {:?}",
            record.final_tip
        );
    }
    assert_eq!(path[1][0], tip);
    assert!(
        path.iter().flatten().all(|p| p[2] == 0.0),
        "the arm lies in the plane z = 0"
    );
    // K exploratory rollouts per update, none after the last.
    let rollouts = readback.strips_at("run/arm/rollouts", 1);
    assert_eq!(rollouts.len(), config().optimizer.samples);
    assert!(rollouts.iter().all(|r| r.len() == steps));
    assert!(
        readback
            .strips_at("run/arm/rollouts", UPDATES as i64 + 1)
            .is_empty()
    );
    // On the update timeline, one picture per update: the pose at t_N, one
    // segment per joint, the first from the base.
    let links = readback.strips_at("run/arm/links", 1);
    assert_eq!(links.len(), 6);
    assert_eq!(links[0][0], [0.0, 0.0, 0.0]);
    assert!(links.iter().all(|s| s.len() == 2));
    assert_eq!(readback.updates("run/arm/links").len(), UPDATES + 1);
    // On the movement timeline, every step of every update.
    assert_eq!(
        readback.times("run/arm/links", MOVEMENT_TIMELINE).len(),
        steps * (UPDATES + 1)
    );
}

/// The documented scheme: on the `movements` timeline, update u's movement
/// plays from u s on; what the viewer shows at u + t is update u's mean
/// movement at t (faded after t_N), with the K rollouts' hands.
#[test]
fn every_updates_movement_is_playable() {
    let arm = human();
    let (record, means, readback) = in_memory_with(&arm, [0.0, 0.85], config(), "");
    let policy = Policy::new(config().policy, 6).unwrap();
    let period = movement_period(policy.time(policy.n_steps() - 1));
    let terminal = config().cost.terminal.step(&config().policy.timing);
    let total = record.total_exploration();
    let peak = 1 + total
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    for update in [1, peak, UPDATES + 1] {
        let trajectory = policy.rollout(&means[update - 1]).unwrap();
        for step in 0..policy.n_steps() {
            let t = update as f64 * period + policy.time(step);
            let expected = arm.joint_positions(trajectory.angles(step));
            let shown = readback.points_at_time("arm/joints", MOVEMENT_TIMELINE, at(t));
            assert_eq!(shown.len(), 7, "update {update} step {step}");
            for (p, e) in shown.iter().zip(&expected) {
                assert!(
                    (p[0] as f64 - e[0]).abs() < 1e-5 && (p[1] as f64 - e[1]).abs() < 1e-5,
                    "update {update} step {step}: {p:?} vs {e:?}"
                );
            }
            let hands = readback.points_at_time("arm/rollout_hands", MOVEMENT_TIMELINE, at(t));
            let k = if update <= UPDATES {
                config().optimizer.samples
            } else {
                0
            };
            assert_eq!(hands.len(), k, "update {update} step {step}");
            // Anything after t_N is faded.
            let links = readback.strips_at_time("arm/links", MOVEMENT_TIMELINE, at(t));
            assert_eq!(links.len(), 6);
        }
        // The update timeline shows the same movement at t_N.
        let expected = arm.joint_positions(trajectory.angles(terminal));
        let shown = readback.points_at_time("arm/joints", UPDATE_TIMELINE, update as i64);
        let hand = shown[6];
        assert!((hand[0] as f64 - expected[6][0]).abs() < 1e-5, "update {update}");
        assert!((hand[1] as f64 - expected[6][1]).abs() < 1e-5, "update {update}");
    }
}

/// The default view (the end of the update timeline, which the layout opens
/// on and follows) is the learned movement at t_N: the hand where the
/// terminal says it is, on the target (the paper's 100 updates).
#[test]
fn the_default_view_is_the_learned_movement_at_t_n_with_the_hand_on_the_target() {
    let arm = human();
    let (record, _, readback) = in_memory_with(&arm, [0.0, 0.85], SessionConfig::default(), "");
    let hand = readback.points_at_time("arm/joints", UPDATE_TIMELINE, i64::MAX)[6];
    let error = (hand[0] as f64).hypot(hand[1] as f64 - 0.85);
    assert!(
        (error - record.final_error).abs() < 1e-5,
        "{error} vs {}",
        record.final_error
    );
    assert!(
        record.final_error < 0.02,
        "hand on the target: {}",
        record.final_error
    );
    assert_eq!(readback.opening_timeline().as_deref(), Some(UPDATE_TIMELINE));
}

#[test]
fn poses_after_t_n_are_faded() {
    let arm = human();
    let (_, _, readback) = in_memory_with(&arm, [0.0, 0.85], config(), "");
    let period = movement_period(0.6);
    let timing = config().policy.timing;
    let terminal = config().cost.terminal.step(&timing);
    assert!(
        terminal + 1 < timing.n_steps(),
        "the paper preset moves on after t_N"
    );
    // Colours of the stick figure per row: opaque up to t_N, faded after.
    let alphas: Vec<u8> = readback.colours_of("arm/links").iter().map(|c| c[3]).collect();
    assert!(
        alphas.contains(&255) && alphas.iter().any(|&a| a < 128),
        "{alphas:?}"
    );
    let path = readback.strips_at_time("arm/path", MOVEMENT_TIMELINE, at(period + 0.55));
    assert_eq!(path.len(), 2, "the path up to t_N and the faded rest");
}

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

#[test]
fn dynamic_mode_streams_the_simulated_movement_with_the_desired_as_a_ghost() {
    let arm = human();
    let config = {
        let mut c = SessionConfig::default();
        c.updates = 4;
        c.mode = Mode::Dynamic(DynamicsConfig::default());
        c
    };
    let (record, means, readback) = in_memory_with(&arm, [0.0, 0.85], config.clone(), "");
    let paths = readback.entity_paths();
    for e in ["/arm/desired/links", "/arm/desired/path", "/arm/links"] {
        assert!(paths.contains(&e.to_string()), "{e} missing from {paths:?}");
    }
    let terminal = config.cost.terminal.step(&config.policy.timing);
    // The arm drawn is the simulated one: its hand at t_N is the session's
    // (simulated) final tip.
    let hand = readback.points_at_time("arm/joints", UPDATE_TIMELINE, 5)[6];
    assert!(
        (hand[0] as f64 - record.final_tip[0]).abs() < 1e-5,
        "{hand:?} vs {:?}",
        record.final_tip
    );
    assert!((hand[1] as f64 - record.final_tip[1]).abs() < 1e-5);
    // The ghost is the policy's desired movement.
    let policy = Policy::new(config.policy, 6).unwrap();
    let desired = policy.rollout(&means[4]).unwrap();
    let ghost = readback.strips_at_time("arm/desired/links", UPDATE_TIMELINE, 5);
    let expected = arm.end_effector(desired.angles(terminal));
    let ghost_hand = ghost[0].last().unwrap();
    assert!(
        (ghost_hand[0] as f64 - expected[0]).abs() < 1e-5,
        "{ghost_hand:?} vs {expected:?}"
    );
    assert!((ghost_hand[1] as f64 - expected[1]).abs() < 1e-5);
}

/// The guide's obstacle command (chapter *Dynamic mode*), drawn: the viewer simulates each update's
/// whole movement (past t_N) with the arm pressed on the ball, then the next
/// rollout; rapier's own consistency check once stopped this at an early
/// update (a contact left behind by the reset).
#[test]
fn a_dynamic_session_against_an_obstacle_streams_every_update() {
    let arm = human();
    let config = {
        let mut c = SessionConfig::default();
        c.mode = Mode::Dynamic({
            let mut c = pdff::sim::DynamicsConfig::default();
            c.obstacles = vec![pdff::sim::Obstacle::ball([0.3, 0.5], 0.05)];
            c.collision_weight = 1.0;
            c
        });
        c
    };
    let (record, _, readback) = in_memory_with(&arm, [0.0, 0.85], config.clone(), "");
    assert_eq!(record.lambdas.len(), config.updates);
    let paths = readback.entity_paths();
    assert!(
        paths.iter().any(|p| p.starts_with("/arm/obstacles/")),
        "the obstacle is drawn: {paths:?}"
    );
    // The learned movement is there, after the last update.
    let hand = readback.points_at_time("arm/joints", UPDATE_TIMELINE, config.updates as i64 + 1);
    assert_eq!(hand.len(), 7);
}

#[test]
fn a_saved_file_decodes_to_the_same_stream() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("session.rrd");
    let arm = human();
    let stream = Stream::open(&RerunSink::Save(file.clone()), "test", Path::new("unused.rrd"))
        .unwrap()
        .unwrap();
    assert_eq!(stream.file(), Some(file.as_path()));
    assert!(stream.notice().is_none());
    let (record, _) = stream_session(stream.recording(), &arm, [0.0, 0.85], config(), "a");
    assert_eq!(
        stream.finish().unwrap(),
        pdff::observer::Delivery::File(file.clone())
    );
    let readback = Readback::from_file(&file).unwrap();
    let paths = readback.entity_paths();
    for entity in session_entities("/a/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
    // The layout goes to its own store, not into the data.
    assert!(paths.iter().all(|p| p.starts_with("/a/")), "{paths:?}");
    assert!(!readback.views().is_empty());
    let lambda_3 = readback.scalars("a/exploration/lambda/joint_3");
    assert_eq!(lambda_3.len(), UPDATES + 1);
    assert_eq!(lambda_3[UPDATES].1, record.final_lambdas[2]);
}

#[test]
fn a_bad_file_is_refused_before_learning() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no/such/folder/x.rrd");
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--updates", "5", "-q", "--rerun"])
        .arg(format!("save={}", missing.display()))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("does not exist"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!o.stdout.starts_with(b"final"), "learning did not run");
    // Not a file name at all.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--rerun", "save="])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("save=PATH.rrd"));
    // Not a sink.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args(["learn", "--rerun", "viewer"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("use off, spawn, connect, connect=URL or save=PATH.rrd"),
        "{err}"
    );
}

#[test]
fn reproduce_streams_the_study_curves_and_one_session() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let file = dir.path().join("study.rrd");
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args([
            "reproduce",
            "--urdf",
            "urdf/human.urdf",
            "--preset",
            "paper",
            "--targets",
            "2",
        ])
        .args([
            "--sessions",
            "2",
            "--updates",
            "8",
            "-q",
            "--rerun-session",
            "2,1",
            "--out",
        ])
        .arg(&out)
        .arg("--rerun")
        .arg(format!("save={}", file.display()))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let readback = Readback::from_file(&file).unwrap();
    let paths = readback.entity_paths();
    for entity in session_entities("/paper/human/session/", 6) {
        assert!(paths.contains(&entity), "{entity} missing from {paths:?}");
    }
    // The study's curves: mean relative and absolute exploration, the
    // quartile band of each joint's lambda, the total.
    for m in 1..=6 {
        for e in [
            format!("/paper/human/study/exploration/relative/joint_{m}"),
            format!("/paper/human/study/exploration/lambda/joint_{m}"),
            format!("/paper/human/study/exploration/quartiles/joint_{m}/q1"),
            format!("/paper/human/study/exploration/quartiles/joint_{m}/q3"),
        ] {
            assert!(paths.contains(&e), "{e} missing");
        }
    }
    assert!(paths.contains(&"/paper/human/study/exploration/total".to_string()));
    // The study's aggregate equals the curves CSV written beside it.
    let csv = std::fs::read_to_string(out.join("paper/curves_human.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name} column"))
    };
    let from_csv = |name: &str| -> Vec<f64> {
        let c = column(name);
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(c).unwrap().parse().unwrap())
            .collect()
    };
    for (entity, name) in [
        ("paper/human/study/exploration/relative/joint_1", "relative_1"),
        ("paper/human/study/exploration/lambda/joint_2", "lambda_2"),
        ("paper/human/study/exploration/quartiles/joint_3/q3", "q3_3"),
        ("paper/human/study/exploration/total", "total"),
    ] {
        let logged: Vec<f64> = readback.scalars(entity).iter().map(|p| p.1).collect();
        let expected = from_csv(name);
        assert_eq!(logged.len(), 8, "{entity}");
        for (a, b) in logged.iter().zip(&expected) {
            assert!((a - b).abs() <= 1e-5 * b.abs().max(1e-3), "{entity}: {a} vs {b}");
        }
    }
    // Tabs named for what they hold.
    let names = readback.container_names();
    for tab in [
        "paper human: study of 4 sessions",
        "paper human: session 2,1, target (0.4, 0.4)",
    ] {
        assert!(names.iter().any(|n| n == tab), "no tab '{tab}' in {names:?}");
    }
    // Out of range: refused before the study runs.
    let o = Command::new(env!("CARGO_BIN_EXE_pdff"))
        .current_dir(root())
        .args([
            "reproduce",
            "--targets",
            "2",
            "--rerun-session",
            "3,1",
            "--rerun",
            "off",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--rerun-session"));
}

/// `cargo run --example human_urdf` on a machine without a viewer exits 0
/// and writes `human_urdf.rrd` (run through cargo, as a newcomer would;
/// the example is already built by `cargo test`, so this only runs it).
#[test]
fn the_human_urdf_example_writes_its_recording() {
    let cargo = std::env::var_os("CARGO").expect("run under cargo test");
    let dir = tempfile::tempdir().unwrap();
    let mut command = Command::new(&cargo);
    // cargo test sets the package's CARGO_* variables for the test; build
    // scripts watch some of them, so a nested cargo would rebuild.
    for (key, _) in std::env::vars_os() {
        let key = key.to_string_lossy().into_owned();
        let ours = [
            "CARGO_MANIFEST_",
            "CARGO_PKG_",
            "CARGO_CRATE_",
            "CARGO_BIN_",
            "CARGO_PRIMARY_",
            "CARGO_TARGET_TMPDIR",
        ];
        if ours.iter().any(|p| key.starts_with(p)) {
            command.env_remove(&key);
        }
    }
    command
        .args(["run", "--quiet", "--example", "human_urdf", "--manifest-path"])
        .arg(root().join("Cargo.toml"))
        .current_dir(dir.path())
        // No viewer, even on a machine that has one (PATH must stay as it
        // is: build scripts watch it).
        .env(pdff::observer::rerun::VIEWER_VARIABLE, NO_VIEWER);
    if !cfg!(debug_assertions) {
        command.arg("--release");
    }
    let o = command.output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.contains(&format!("no '{NO_VIEWER}' viewer on PATH")), "{out}");
    assert!(out.contains("rerun human_urdf.rrd"), "{out}");
    let readback = Readback::from_file(&dir.path().join("human_urdf.rrd")).unwrap();
    let lambda_1 = readback.scalars("exploration/lambda/joint_1");
    assert_eq!(lambda_1.len(), 101);
    assert_eq!(lambda_1[0].1, 0.05);
}

#[test]
fn a_motion_out_of_shape_is_an_error_not_a_panic() {
    let (rec, _storage) = rerun::RecordingStreamBuilder::new("pdff_test").memory().unwrap();
    let mut m = pdff::sim::Motion::default();
    m.time.push(0.0);
    let err = pdff::observer::rerun::log_motion(&rec, "t", &human(), &m, [0.0, -9.81])
        .unwrap_err()
        .to_string();
    assert!(err.contains("invalid angles = 0 rows for 1 times"), "{err}");
}
