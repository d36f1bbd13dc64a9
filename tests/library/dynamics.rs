//! Dynamic mode: the rapier2d multibody simulation of the arm.

use pdff::error::{DynamicsError, Error};
use pdff::learn::DynamicRollout;
use pdff::prelude::*;
use pdff::sim::Obstacle;
use pdff::sim::{
    ComputedTorque, Controller, DynamicArm, DynamicsConfig, Gravity, Reference, STANDARD_GRAVITY,
    inverse_dynamics, mass_matrix,
};

fn human() -> Morphology {
    Morphology::from_file(crate::common::root().join("urdf/human.urdf")).expect("human.urdf loads")
}

/// A movement that learning could produce: every joint bends by about half
/// a radian, the proximal ones most.
fn typical_theta(policy: &Policy) -> Vec<f64> {
    let nb = policy.n_basis();
    (0..policy.n_params())
        .map(|i| {
            let (joint, b) = (i / nb, i % nb);
            let sign = if b < nb / 2 { 1.0 } else { -0.5 };
            sign * (8.0 - joint as f64) * if joint % 2 == 0 { 1.0 } else { -1.0 }
        })
        .collect()
}

#[test]
fn computed_torque_without_gravity_reproduces_the_kinematic_movement() {
    for path in [
        "urdf/human.urdf",
        "urdf/inverted_human.urdf",
        "urdf/three_link.urdf",
    ] {
        let m = Morphology::from_file(crate::common::root().join(path)).unwrap();
        let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
        let task = Task::new([0.0, 0.85]);
        let theta = typical_theta(&policy);
        let kinematic = policy.rollout(&theta).unwrap();
        let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
        let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
        let (movement, cost) = rollout.run(&theta).unwrap();
        let last = policy.n_steps() - 1;
        let largest = kinematic.q.iter().fold(0.0f64, |a, q| a.max(q.abs()));
        assert!(
            largest > 0.3,
            "{path}: the test movement is not trivial ({largest})"
        );
        let error = movement.tracking_error(last);
        assert!(
            error < 1e-3,
            "{path}: dynamic angles differ from kinematic ones by {error} rad"
        );
        for (a, b) in movement.trajectory.q.iter().zip(&kinematic.q) {
            assert!((a - b).abs() < 1e-3);
        }
        // The same cost as the kinematic rollout, to the tracking precision.
        let arm = Arm::new(&m).unwrap();
        let reference = Rollout::new(&arm, &policy, &task).unwrap().cost(&theta).unwrap();
        assert!(
            (cost.total() - reference.total()).abs() < 1e-2 * reference.total().max(1e-3),
            "{path}: dynamic cost {cost:?} vs kinematic {reference:?}"
        );
    }
}

#[test]
fn the_controller_model_is_rapiers_mass_matrix() {
    let m = human();
    let mut arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    // Move the arm somewhere with a constant torque, then compare.
    arm.set_torques(&[0.5, -0.2, 0.05, 0.01, -0.003, 0.001]).unwrap();
    for _ in 0..10 {
        arm.step();
    }
    let mut q = vec![0.0; 6];
    arm.angles_into(&mut q).unwrap();
    assert!(q.iter().any(|x| x.abs() > 0.05), "the arm moved: {q:?}");
    let ours = mass_matrix(&m, &q).unwrap();
    let rapier = arm.rapier_mass_matrix();
    for (a, b) in ours.iter().zip(&rapier) {
        assert!(
            (a - b).abs() < 1e-9 * (1.0 + b.abs()),
            "ours {ours:?}\nrapier {rapier:?}"
        );
    }
}

#[test]
fn inverse_dynamics_of_a_pendulum() {
    // One link of mass m, COM at l/2, inertia about the COM I: at angle 0
    // (horizontal) gravity (0, -g) needs torque m g l/2 to hold it.
    let m = Morphology::planar_chain("one", &[0.6]).unwrap();
    let mut tau = [0.0];
    inverse_dynamics(&m, &[0.0], &[0.0], &[0.0], [0.0, -9.81], &mut tau).unwrap();
    assert!((tau[0] - 0.6 * 9.81 * 0.3).abs() < 1e-12);
    // Unit acceleration at rest needs the inertia about the joint.
    inverse_dynamics(&m, &[0.3], &[0.0], &[1.0], [0.0, 0.0], &mut tau).unwrap();
    let about_joint = 0.6f64.powi(3) / 12.0 + 0.6 * 0.3 * 0.3;
    assert!((tau[0] - about_joint).abs() < 1e-12);
}

#[test]
fn with_gravity_and_a_zero_policy_the_arm_falls_down() {
    let m = human();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    // Pure feed-forward: nothing resists gravity.
    let config = {
        let mut c = DynamicsConfig::default();
        c.gravity = Gravity::InPlane([0.0, -STANDARD_GRAVITY]);
        c.controller = Controller::ComputedTorque {
            gravity_compensation: false,
            feedback: 0.0,
        };
        c
    };
    let arm = DynamicArm::new(&m, &config).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let zero = vec![0.0; policy.n_params()];
    let (movement, _) = rollout.run(&zero).unwrap();
    let traj = &movement.trajectory;
    let n = traj.dofs;
    // The shoulder turns clockwise (negative angle, +x towards -y), faster and faster.
    let q1: Vec<f64> = (0..traj.n_steps()).map(|s| traj.q[s * n]).collect();
    assert!(q1[traj.n_steps() - 1] < -0.3, "shoulder angle {q1:?}");
    assert!(
        q1.windows(2).all(|w| w[1] <= w[0] + 1e-12),
        "monotone fall {q1:?}"
    );
    // The first step follows the model: from rest, q̈ = -M⁻¹ g(0), and
    // semi-implicit Euler gives q_1 = dt² q̈.
    let mut g = vec![0.0; n];
    inverse_dynamics(
        &m,
        &vec![0.0; n],
        &vec![0.0; n],
        &vec![0.0; n],
        [0.0, -STANDARD_GRAVITY],
        &mut g,
    )
    .unwrap();
    let mm = nalgebra::DMatrix::from_row_slice(n, n, &mass_matrix(&m, &vec![0.0; n]).unwrap());
    let acc = mm.lu().solve(&nalgebra::DVector::from_column_slice(&g)).unwrap();
    let dt = policy.config().timing.dt;
    for i in 0..n {
        let predicted = -dt * dt * acc[i];
        assert!(
            (traj.q[n + i] - predicted).abs() < 1e-6 * (1.0 + predicted.abs()),
            "joint {i}: q after one step {} vs model {predicted}",
            traj.q[n + i]
        );
    }
    // The tip ends below the table's line.
    let mut last = vec![0.0; n];
    last.copy_from_slice(traj.angles(traj.n_steps() - 1));
    assert!(m.end_effector(&last).unwrap()[1] < -0.2);
    // The default controller's error feedback resists: the arm sags the
    // same way, much less.
    let sagging = {
        let mut c = config.clone();
        c.controller = Controller::default();
        c
    };
    let arm = DynamicArm::new(&m, &sagging).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (sag, _) = rollout.run(&zero).unwrap();
    let sag1 = sag.trajectory.q[(traj.n_steps() - 1) * n];
    assert!(
        sag1 < 0.0 && sag1 > 0.2 * q1[traj.n_steps() - 1],
        "sag {sag1} vs fall {q1:?}"
    );
    // With gravity compensation the same zero policy holds the arm still.
    let held = {
        let mut c = config;
        c.controller = Controller::ComputedTorque {
            gravity_compensation: true,
            feedback: 0.0,
        };
        c
    };
    let arm = DynamicArm::new(&m, &held).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (movement, _) = rollout.run(&zero).unwrap();
    let drift = movement.trajectory.q.iter().fold(0.0f64, |a, q| a.max(q.abs()));
    assert!(drift < 1e-3, "compensated arm drifts by {drift}");
}

#[test]
fn the_same_theta_gives_the_same_cost_whatever_ran_before() {
    for obstacles in [vec![], vec![Obstacle::ball([0.3, 0.45], 0.08)]] {
        let m = human();
        let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
        let task = Task::new([0.0, 0.85]);
        let theta = typical_theta(&policy);
        let other: Vec<f64> = theta.iter().map(|x| -1.5 * x).collect();
        for controller in [Controller::default(), Controller::pd()] {
            let config = {
                let mut c = DynamicsConfig::default();
                c.controller = controller;
                c.obstacles = obstacles.clone();
                c.collision_weight = 1.0;
                c
            };
            let arm = DynamicArm::new(&m, &config).unwrap();
            let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
            let first = rollout.cost(&theta).unwrap();
            rollout.cost(&other).unwrap();
            let again = rollout.cost(&theta).unwrap();
            assert_eq!(first, again, "{controller:?}, {} obstacles", obstacles.len());
        }
    }
}

#[test]
fn a_urdf_without_inertia_is_refused_in_dynamic_mode_only() {
    let text = crate::common::robot(&[
        "<link name=\"base\"/>".into(),
        "<link name=\"l1\"/>".into(),
        "<link name=\"tip\"/>".into(),
        crate::common::revolute("j1", "base", "l1", "0 0 0", "0 0 1"),
        crate::common::joint("t", "fixed", "l1", "tip", "0.5 0 0", ""),
    ]);
    let m = Morphology::from_urdf_str(&text).expect("kinematic mode loads it");
    let session = Session::new(&m, [0.0, 0.4], SessionConfig::default(), 1);
    assert!(session.is_ok());
    let dynamic = {
        let mut c = SessionConfig::default();
        c.mode = Mode::Dynamic(DynamicsConfig::default());
        c
    };
    match Session::new(&m, [0.0, 0.4], dynamic, 1) {
        Err(Error::Dynamics(DynamicsError::MissingInertia { link, .. })) => assert_eq!(link, "l1"),
        other => panic!("expected MissingInertia, got {other:?}"),
    }
    let err = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap_err();
    assert!(
        err.to_string().contains("'l1'") && err.to_string().contains("<inertial>"),
        "{err}"
    );
}

/// Weights that turn joint `joint` alone to `angle` at the terminal step.
fn turn_joint(policy: &Policy, task: &Task, joint: usize, angle: f64) -> Vec<f64> {
    let nb = policy.n_basis();
    let mut theta = vec![0.0; policy.n_params()];
    theta[joint * nb..(joint + 1) * nb].fill(1.0);
    let unit = policy.rollout(&theta).unwrap();
    let terminal = task.cost.terminal.step(&policy.config().timing);
    let scale = angle / unit.angles(terminal)[joint];
    theta.iter_mut().for_each(|x| *x *= scale);
    theta
}

#[test]
fn position_and_effort_limits_hold() {
    let m = Morphology::planar_chain("limited", &[0.5, 0.3, 0.2])
        .unwrap()
        .with_joint(0, |j| (j.lower, j.upper) = (-0.4, 0.4))
        .unwrap();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    let theta = turn_joint(&policy, &task, 0, 1.5);
    let n = m.dofs();
    let steps = policy.n_steps();
    assert!(
        policy.rollout(&theta).unwrap().angles(steps - 1)[0] > 1.4,
        "the policy asks to pass the limit"
    );
    {
        let controller = Controller::default();
        let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
        let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
        let (movement, _) = rollout.run(&theta).unwrap();
        let terminal = rollout.terminal_step();
        let q1: Vec<f64> = (0..=terminal).map(|s| movement.trajectory.q[s * n]).collect();
        // rapier's limit engages once the joint has crossed it: one step of
        // overshoot (at most 0.02 rad here), then it holds the joint there.
        let top = q1.iter().copied().fold(f64::MIN, f64::max);
        assert!(
            top <= 0.4 + 0.02 + 1e-9,
            "{controller:?}: joint 1 reached {top} > limit 0.4: {q1:?}"
        );
        let pressed = q1
            .iter()
            .position(|&q| q >= 0.4 - 1e-9)
            .expect("reaches the limit");
        for &q in &q1[pressed + 2..] {
            assert!(
                (q - 0.4).abs() < 1e-3,
                "{controller:?}: held at the limit: {q1:?}"
            );
        }
    }
    // PD motors aim at most at the limit, but at one solver iteration their
    // momentum carries the joint past it by up to 0.036 rad before rapier's
    // limit and the motor bring it back (the guide, chapter *Dynamic mode*).
    let config = {
        let mut c = DynamicsConfig::default();
        c.controller = Controller::pd();
        c
    };
    let mut rollout = DynamicRollout::new(DynamicArm::new(&m, &config).unwrap(), &policy, &task).unwrap();
    let (movement, _) = rollout.run(&theta).unwrap();
    let q1: Vec<f64> = (0..steps).map(|s| movement.trajectory.q[s * n]).collect();
    let top = q1.iter().copied().fold(f64::MIN, f64::max);
    assert!(top <= 0.4 + 0.04, "PD: joint 1 reached {top}: {q1:?}");
    assert!(
        (q1[steps - 1] - 0.4).abs() < 0.05,
        "PD: joint 1 ends at its limit: {q1:?}"
    );
    // Effort: joint 2 capped at 0.05 N m cannot follow a fast bend.
    let m = Morphology::planar_chain("weak", &[0.5, 0.3, 0.2])
        .unwrap()
        .with_joint(1, |j| j.effort = 0.05)
        .unwrap();
    let theta = turn_joint(&policy, &task, 1, -1.0);
    let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (movement, _) = rollout.run(&theta).unwrap();
    let tau2 = (0..steps)
        .map(|s| movement.torques[s * n + 1].abs())
        .fold(0.0, f64::max);
    assert!(tau2 <= 0.05 + 1e-12, "joint 2 torque {tau2}");
    assert!(tau2 > 0.049, "joint 2 saturates ({tau2})");
    let lag = (movement.desired.angles(steps - 1)[1] - movement.trajectory.angles(steps - 1)[1]).abs();
    assert!(lag > 0.1, "the capped joint cannot follow (lag {lag})");
}

#[test]
fn an_obstacle_stops_the_end_effector_short_of_a_target_behind_it() {
    let m = human();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 1.0]);
    let theta = turn_joint(&policy, &task, 0, std::f64::consts::FRAC_PI_2);
    let free = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let mut rollout = DynamicRollout::new(free, &policy, &task).unwrap();
    let tip = rollout.terminal_tip(&theta).unwrap();
    let distance = |t: [f64; 2]| ((t[0] - task.target[0]).powi(2) + (t[1] - task.target[1]).powi(2)).sqrt();
    assert!(
        distance(tip) < 0.01,
        "without the obstacle the arm reaches the target: {tip:?}"
    );
    // A ball on the way, at 45° and half the reach.
    let (c, s) = (
        std::f64::consts::FRAC_PI_4.cos(),
        std::f64::consts::FRAC_PI_4.sin(),
    );
    let blocked = {
        let mut d = DynamicsConfig::default();
        d.obstacles = vec![Obstacle::ball([0.3 * c, 0.3 * s], 0.08)];
        d.collision_weight = 2.0;
        d
    };
    let arm = DynamicArm::new(&m, &blocked).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (movement, cost) = rollout.run(&theta).unwrap();
    let tip = movement.terminal_tip;
    let angle = tip[1].atan2(tip[0]);
    assert!(
        angle < std::f64::consts::FRAC_PI_4,
        "the arm stopped before the ball: tip {tip:?}"
    );
    assert!(distance(tip) > 0.5, "far from the target: {tip:?}");
    assert!(movement.contact_steps > 0);
    assert!(cost.collision > 0.0 && cost.total() > cost.reach + cost.comfort + cost.acceleration);
    // The same obstacle, read from TOML.
    let toml = format!(
        "[[obstacle]]\nshape = \"ball\"\ncenter = [{}, {}]\nradius = 0.08\n",
        0.3 * c,
        0.3 * s
    );
    assert_eq!(Obstacle::from_toml_str(&toml).unwrap(), blocked.obstacles);
}

#[test]
fn obstacles_parse_from_toml_and_the_command_line() {
    let text = "[[obstacle]]\nshape = \"box\"\ncenter = [0.6, 0.1]\nhalf_extents = [0.05, 0.2]\nangle = 0.3\n\n\
                [[obstacle]]\nshape = \"ball\"\ncenter = [0.35, 0.35]\nradius = 0.05\n";
    let v = Obstacle::from_toml_str(text).unwrap();
    assert_eq!(
        v,
        vec![
            Obstacle::cuboid([0.6, 0.1], [0.05, 0.2], 0.3),
            Obstacle::ball([0.35, 0.35], 0.05)
        ]
    );
    assert_eq!(Obstacle::parse("ball:0.35,0.35,0.05").unwrap(), v[1]);
    assert_eq!(Obstacle::parse("box:0.6,0.1,0.05,0.2,0.3").unwrap(), v[0]);
    for bad in [
        "ball:1,2",
        "cone:1,2,3",
        "ball:1,x,3",
        "ball:0,0,-1",
        "box:0,0,0.1,nan",
        "ball",
    ] {
        assert!(Obstacle::parse(bad).is_err(), "{bad}");
    }
    for bad in [
        "[[obstacle]]\nshape = \"ball\"\ncenter = [0, 0]\n",
        "[[obstacle]]\nshape = \"ball\"\ncenter = [0, 0]\nradius = 0.0\n",
        "[[obstacle]]\nshape = \"box\"\ncenter = [0, 0]\nradius = 0.1\n",
        "[[obstacle]]\nshape = \"ball\"\ncenter = [0, 0]\nradius = 0.1\ncolour = 1\n",
        "not toml [",
    ] {
        assert!(Obstacle::from_toml_str(bad).is_err(), "{bad}");
    }
}

#[test]
fn invalid_dynamics_parameters_are_parameter_errors() {
    let m = human();
    let bad = [
        {
            let mut c = DynamicsConfig::default();
            c.controller = Controller::Pd {
                kp: f64::NAN,
                kd: 1.0,
            };
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.controller = Controller::Pd { kp: 0.0, kd: 0.0 };
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.controller = Controller::Pd { kp: -1.0, kd: 1.0 };
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.controller = Controller::ComputedTorque {
                gravity_compensation: false,
                feedback: 2.0,
            };
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.substeps = 0;
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.solver_iterations = 0;
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.gravity = Gravity::InPlane([0.0, f64::INFINITY]);
            c
        },
        {
            let mut c = DynamicsConfig::default();
            c.collision_weight = -1.0;
            c
        },
    ];
    for config in bad {
        assert!(
            matches!(DynamicArm::new(&m, &config), Err(Error::Parameter(_))),
            "{config:?}"
        );
        let session = {
            let mut c = SessionConfig::default();
            c.mode = Mode::Dynamic(config);
            c
        };
        assert!(session.validate().is_err());
    }
}

#[test]
fn pd_motors_pull_the_joints_to_their_targets() {
    let m = Morphology::planar_chain("two", &[0.5, 0.3]).unwrap();
    let config = {
        let mut c = DynamicsConfig::default();
        c.controller = Controller::Pd { kp: 100.0, kd: 10.0 };
        c
    };
    let mut arm = DynamicArm::new(&m, &config).unwrap();
    arm.set_timestep(0.02).unwrap();
    let mut q = vec![0.0; 2];
    for _ in 0..50 {
        arm.set_motor_targets(&[1.0, -0.5], &[0.0, 0.0]).unwrap();
        arm.step();
    }
    arm.angles_into(&mut q).unwrap();
    assert!((q[0] - 1.0).abs() < 1e-3 && (q[1] + 0.5).abs() < 1e-3, "{q:?}");
}

#[test]
fn a_dynamic_session_learns_to_reach() {
    let m = human();
    let config = {
        let mut c = SessionConfig::default();
        c.mode = Mode::Dynamic(DynamicsConfig::default());
        c.updates = 40;
        c
    };
    let a = Session::new(&m, [0.0, 0.85], config.clone(), 3)
        .unwrap()
        .run(&mut [])
        .unwrap();
    let b = Session::new(&m, [0.0, 0.85], config, 3)
        .unwrap()
        .run(&mut [])
        .unwrap();
    assert_eq!(a, b, "a seed fixes every number");
    assert!(a.final_error < 0.1, "final error {}", a.final_error);
    assert!(a.mean_costs[0].total() > 5.0 * a.final_cost.total());
}

#[test]
fn mis_sized_inputs_of_the_model_and_the_tracking_are_errors_not_panics() {
    let m = human();
    let mut tau = vec![0.0; 6];
    assert!(inverse_dynamics(&m, &[0.0; 5], &[0.0; 6], &[0.0; 6], [0.0, 0.0], &mut tau).is_err());
    assert!(mass_matrix(&m, &[0.0; 7]).is_err());
    let policy = Policy::new(PolicyConfig::default(), 6).unwrap();
    let task = Task::new([0.0, 0.85]);
    let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    assert!(rollout.cost(&[0.0; 4]).is_err());
    let (movement, _) = rollout.run(&vec![0.0; 30]).unwrap();
    // Past the movement's last step there is nothing more to compare.
    assert_eq!(movement.tracking_error(1_000_000), movement.tracking_error(30));
}

#[test]
fn driving_an_arm_with_the_wrong_number_of_values_is_an_error_not_a_panic() {
    let m = human();
    let mut arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let six = [0.0; 6];
    let err = arm.set_torques(&[]).unwrap_err().to_string();
    assert!(
        err.contains("torques") && err.contains("0 values for 6 joints"),
        "{err}"
    );
    assert!(arm.set_torques(&[0.0; 7]).is_err());
    assert!(arm.set_motor_targets(&six, &[0.0; 2]).is_err());
    let mut out = [0.0; 6];
    assert!(
        arm.computed_torques(&[], &six, &six, &six, &six, 0.01, &mut out)
            .is_err()
    );
    assert!(
        arm.computed_torques(&six, &six, &six, &six, &six, 0.01, &mut [0.0; 3])
            .is_err()
    );
    arm.computed_torques(&six, &six, &six, &six, &six, 0.01, &mut out)
        .unwrap();
    assert!(out.iter().all(|t| t.is_finite()));
    // A controller made for another number of joints.
    let reference = Reference::new(&six, &six, &six);
    let mut controller_for = |dofs: usize| {
        ComputedTorque::new(false, 0.5, dofs).torques(
            &m,
            [0.0, -9.81],
            &six,
            None,
            (&six, &six),
            &reference,
            0.01,
            &mut out,
        )
    };
    let err = controller_for(0).unwrap_err().to_string();
    assert!(err.contains("invalid `controller` = 0 values"), "{err}");
    controller_for(6).unwrap();
}

/// Reading the state needs one entry per joint: a slice of another length
/// is an error that leaves it untouched (a short one used to be filled in
/// part, a long one beyond the joints left as it was, both silently).
#[test]
fn reading_the_state_into_a_slice_of_the_wrong_length_is_an_error_not_a_partial_read() {
    let m = human();
    let mut arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let (angles, velocities) = ([0.1, -0.2, 0.3, -0.4, 0.5, -0.6], [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    arm.set_state(&angles, &velocities).unwrap();
    for len in [0, 1, 5, 7] {
        let mut out = vec![f64::NAN; len];
        let err = arm.angles_into(&mut out).unwrap_err().to_string();
        assert!(
            err.contains("angles") && err.contains(&format!("{len} values for 6 joints")),
            "{err}"
        );
        let err = arm.velocities_into(&mut out).unwrap_err().to_string();
        assert!(
            err.contains("velocities") && err.contains(&format!("{len} values for 6 joints")),
            "{err}"
        );
        assert!(out.iter().all(|x| x.is_nan()), "left untouched: {out:?}");
    }
    let (mut q, mut qd) = ([0.0; 6], [0.0; 6]);
    arm.angles_into(&mut q).unwrap();
    arm.velocities_into(&mut qd).unwrap();
    for i in 0..6 {
        assert!((q[i] - angles[i]).abs() < 1e-12, "{q:?}");
        assert!((qd[i] - velocities[i]).abs() < 1e-12, "{qd:?}");
    }
}
