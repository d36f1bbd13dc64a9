//! The rerun recording of a session, read back with rerun's own decoder:
//! the entities a newcomer is told about exist, every update is logged
//! once, the values are the session's own, every update's movement can be
//! played, in dynamic mode too; and the helpers the other rerun modules
//! share. How the recording looks is `rerun_look.rs`'s; recordings as
//! files and from the command line, `rerun_files.rs`'s.

use crate::common::root;
use pdff::error::ObserverError;
use pdff::observer::rerun::{
    MOVEMENT_TIMELINE, Readback, RerunObserver, UPDATE_TIMELINE, movement_period, session_layout,
};
use pdff::prelude::*;

/// The updates of the sessions streamed here.
pub(crate) const UPDATES: usize = 12;

/// The paper's human arm, from its URDF file.
pub(crate) fn human() -> Morphology {
    Morphology::from_file(root().join("urdf/human.urdf")).unwrap()
}

/// The paper preset with [`UPDATES`] updates.
pub(crate) fn config() -> SessionConfig {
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
pub(crate) fn stream_session(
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

/// [`stream_session`] into memory; returns its record, every update's
/// mean and the recording read back.
pub(crate) fn in_memory_with(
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

/// [`in_memory_with`] of the paper preset's target (0, 0.85) and [`config`].
pub(crate) fn in_memory(arm: &Morphology, prefix: &str) -> (SessionRecord, Readback) {
    let (record, _, readback) = in_memory_with(arm, [0.0, 0.85], config(), prefix);
    (record, readback)
}

/// The entities of one session's recording under `prefix`, for an arm of
/// `dofs` joints.
pub(crate) fn session_entities(prefix: &str, dofs: usize) -> Vec<String> {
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
            let expected = arm.joint_positions(trajectory.angles(step)).unwrap();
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
        let expected = arm.joint_positions(trajectory.angles(terminal)).unwrap();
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
    let expected = arm.end_effector(desired.angles(terminal)).unwrap();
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
