//! Dynamic mode: the rapier2d multibody simulation of the arm.

mod common;

use pdff::controller::{Controller, inverse_dynamics, mass_matrix};
use pdff::dynamics::{DynamicArm, DynamicRollout, DynamicsConfig, STANDARD_GRAVITY};
use pdff::error::{DynamicsError, Error};
use pdff::obstacle::Obstacle;
use pdff::prelude::*;

fn human() -> Morphology {
    Morphology::from_file(common::root().join("urdf/human.urdf")).expect("human.urdf loads")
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
        let m = Morphology::from_file(common::root().join(path)).unwrap();
        let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
        let task = Task::new([0.0, 0.85]);
        let theta = typical_theta(&policy);
        let kinematic = policy.rollout(&theta);
        let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
        let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
        let (movement, cost) = rollout.run(&theta);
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
        let arm = Arm::new(&m);
        let reference = Rollout::new(&arm, &policy, &task).cost(&theta);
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
    arm.set_torques(&[0.5, -0.2, 0.05, 0.01, -0.003, 0.001]);
    for _ in 0..10 {
        arm.step();
    }
    let mut q = vec![0.0; 6];
    arm.angles_into(&mut q);
    assert!(q.iter().any(|x| x.abs() > 0.05), "the arm moved: {q:?}");
    let ours = mass_matrix(&m, &q);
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
    inverse_dynamics(&m, &[0.0], &[0.0], &[0.0], [0.0, -9.81], &mut tau);
    assert!((tau[0] - 0.6 * 9.81 * 0.3).abs() < 1e-12);
    // Unit acceleration at rest needs the inertia about the joint.
    inverse_dynamics(&m, &[0.3], &[0.0], &[1.0], [0.0, 0.0], &mut tau);
    let about_joint = 0.6f64.powi(3) / 12.0 + 0.6 * 0.3 * 0.3;
    assert!((tau[0] - about_joint).abs() < 1e-12);
}

#[test]
fn with_gravity_and_a_zero_policy_the_arm_falls_down() {
    let m = human();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    // Pure feed-forward: nothing resists gravity.
    let config = DynamicsConfig {
        gravity: [0.0, -STANDARD_GRAVITY],
        controller: Controller::ComputedTorque {
            gravity_compensation: false,
            feedback: 0.0,
        },
        ..DynamicsConfig::default()
    };
    let arm = DynamicArm::new(&m, &config).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let zero = vec![0.0; policy.n_params()];
    let (movement, _) = rollout.run(&zero);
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
    );
    let mm = nalgebra::DMatrix::from_row_slice(n, n, &mass_matrix(&m, &vec![0.0; n]));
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
    assert!(m.end_effector(&last)[1] < -0.2);
    // The default controller's error feedback resists: the arm sags the
    // same way, much less.
    let sagging = DynamicsConfig {
        controller: Controller::default(),
        ..config.clone()
    };
    let arm = DynamicArm::new(&m, &sagging).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (sag, _) = rollout.run(&zero);
    let sag1 = sag.trajectory.q[(traj.n_steps() - 1) * n];
    assert!(
        sag1 < 0.0 && sag1 > 0.2 * q1[traj.n_steps() - 1],
        "sag {sag1} vs fall {q1:?}"
    );
    // With gravity compensation the same zero policy holds the arm still.
    let held = DynamicsConfig {
        controller: Controller::ComputedTorque {
            gravity_compensation: true,
            feedback: 0.0,
        },
        ..config
    };
    let arm = DynamicArm::new(&m, &held).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let (movement, _) = rollout.run(&zero);
    let drift = movement.trajectory.q.iter().fold(0.0f64, |a, q| a.max(q.abs()));
    assert!(drift < 1e-3, "compensated arm drifts by {drift}");
}

fn timed() {
    let m = human();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    let theta = typical_theta(&policy);
    let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let t0 = std::time::Instant::now();
    for _ in 0..1000 {
        std::hint::black_box(rollout.cost(&theta));
    }
    eprintln!("dynamic rollout: {:.1} µs", t0.elapsed().as_secs_f64() * 1e3);
}

#[test]
fn print_timing() {
    timed();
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
            let config = DynamicsConfig {
                controller,
                obstacles: obstacles.clone(),
                collision_weight: 1.0,
                ..DynamicsConfig::default()
            };
            let arm = DynamicArm::new(&m, &config).unwrap();
            let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
            let first = rollout.cost(&theta);
            rollout.cost(&other);
            let again = rollout.cost(&theta);
            assert_eq!(first, again, "{controller:?}, {} obstacles", obstacles.len());
        }
    }
}

#[test]
fn a_urdf_without_inertia_is_refused_in_dynamic_mode_only() {
    let text = common::robot(&[
        "<link name=\"base\"/>".into(),
        "<link name=\"l1\"/>".into(),
        "<link name=\"tip\"/>".into(),
        common::revolute("j1", "base", "l1", "0 0 0", "0 0 1"),
        common::joint("t", "fixed", "l1", "tip", "0.5 0 0", ""),
    ]);
    let m = Morphology::from_urdf_str(&text).expect("kinematic mode loads it");
    let arm = Arm::new(&m);
    let session = Session::new(&arm, [0.0, 0.4], SessionConfig::default(), 1);
    assert!(session.is_ok());
    let dynamic = SessionConfig {
        mode: Mode::Dynamic(DynamicsConfig::default()),
        ..SessionConfig::default()
    };
    match Session::new(&arm, [0.0, 0.4], dynamic, 1) {
        Err(Error::Dynamics(DynamicsError::MissingInertia { link, .. })) => assert_eq!(link, "l1"),
        other => panic!("expected MissingInertia, got {other:?}"),
    }
    let err = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap_err();
    assert!(
        err.to_string().contains("'l1'") && err.to_string().contains("<inertial>"),
        "{err}"
    );
}
