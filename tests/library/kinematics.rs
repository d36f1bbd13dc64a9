//! Arm, policy, rollout and cost: rapier's forward kinematics against the
//! analytic formula, the basis, the integrator, the two rollout paths.

use crate::common::*;
use pdff::learn::{BasisConfig, BasisShape, Timing};
use pdff::learn::{Comfort, Terminal};
use pdff::prelude::*;
use rand::{RngExt, SeedableRng};

/// The paper's forward kinematics written out: `x = Σ l_i cos(Σ_{j<=i} q_j)`, `y = Σ l_i sin(...)`.
fn spec_fk(lengths: &[f64], q: &[f64]) -> [f64; 2] {
    let (mut x, mut y, mut a) = (0.0, 0.0, 0.0);
    for (l, qi) in lengths.iter().zip(q) {
        a += qi;
        x += l * a.cos();
        y += l * a.sin();
    }
    [x, y]
}

fn random_posture(rng: &mut impl RngExt, n: usize) -> Vec<f64> {
    (0..n)
        .map(|_| rng.random_range(-std::f64::consts::PI..std::f64::consts::PI))
        .collect()
}

#[test]
fn rapier_fk_matches_the_analytic_formula_on_every_shipped_arm() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(7);
    for f in shipped_urdfs() {
        let m = Morphology::from_file(&f).unwrap();
        let arm = Arm::new(&m).unwrap();
        for _ in 0..500 {
            let q = random_posture(&mut rng, m.dofs());
            let want = spec_fk(&m.lengths(), &q);
            let got = arm.end_effector(&q).unwrap();
            let err = ((got[0] - want[0]).powi(2) + (got[1] - want[1]).powi(2)).sqrt();
            // The guide says: rapier's FK equals the closed form to 1e-12.
            assert!(
                err < 1e-12,
                "{}: q {q:?}: rapier {got:?} vs analytic {want:?}",
                f.display()
            );
            // Every joint, not only the tip.
            let joints = arm.joint_positions(&q).unwrap();
            for (i, p) in joints.iter().enumerate() {
                let w = spec_fk(&m.lengths()[..i], &q[..i]);
                assert!(
                    (p[0] - w[0]).abs() < 1e-12 && (p[1] - w[1]).abs() < 1e-12,
                    "joint {i}"
                );
            }
        }
    }
}

#[test]
fn rapier_fk_handles_bent_rest_postures_and_reversed_axes() {
    // A chain bent at rest (j2's origin off the line) whose j3 turns about -z.
    let e = vec![
        link("base"),
        link("a"),
        link("b"),
        link("c"),
        link("tip"),
        revolute("j1", "base", "a", "0 0 0", "0 0 1"),
        revolute("j2", "a", "b", "0.3 0.1 0", "0 0 1"),
        revolute("j3", "b", "c", "0.2 -0.05 0.02", "0 0 -1"),
        joint("tip_joint", "fixed", "c", "tip", "0.1 0.1 0", ""),
    ];
    let m = Morphology::from_urdf_str(&robot(&e)).unwrap();
    assert!(!m.is_straight());
    let arm = Arm::new(&m).unwrap();
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(8);
    for _ in 0..500 {
        let q = random_posture(&mut rng, 3);
        let (a, b) = (arm.end_effector(&q).unwrap(), m.end_effector(&q).unwrap());
        assert!(
            (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
            "{a:?} vs {b:?}"
        );
    }
    // The zero posture's tip lies on +x by definition of the plane frame.
    let tip = arm.end_effector(&[0.0; 3]).unwrap();
    assert!(tip[0] > 0.0 && tip[1].abs() < 1e-12, "{tip:?}");
    // A positive angle of j3 (axis -z) turns the tip clockwise about joint 3.
    let joint3 = arm.joint_positions(&[0.0; 3]).unwrap()[2];
    let turned = arm.end_effector(&[0.0, 0.0, 0.1]).unwrap();
    let cross = |p: [f64; 2]| (p[0] - joint3[0], p[1] - joint3[1]);
    let (a, b) = (cross(tip), cross(turned));
    assert!(a.0 * b.1 - a.1 * b.0 < 0.0, "clockwise");
}

#[test]
fn normalised_basis_sums_to_one_at_every_step() {
    let p = Policy::new(PolicyConfig::default(), 6).unwrap();
    assert_eq!(p.n_steps(), 31);
    assert_eq!(p.n_params(), 30);
    assert_eq!(p.centres(), &[0.0, 0.125, 0.25, 0.375, 0.5]);
    for t in 0..p.n_steps() {
        let sum: f64 = p.basis().row(t).sum();
        assert!((sum - 1.0).abs() < 1e-12, "step {t}: {sum}");
    }
    // At t = 0 the first basis function dominates: exp(0) against exp(-(0.125/0.05)²).
    let g0 = p.basis().row(0);
    let raw = [
        1.0,
        (-6.25f64).exp(),
        (-25.0f64).exp(),
        (-56.25f64).exp(),
        (-100.0f64).exp(),
    ];
    let total: f64 = raw.iter().sum();
    for (got, r) in g0.iter().zip(raw) {
        assert!((got - r / total).abs() < 1e-15);
    }
}

#[test]
fn matlab_basis_is_not_normalised() {
    let config = PolicyConfig::new(Timing::default(), {
        let mut c = BasisConfig::default();
        c.width = 0.04;
        c.centres = Some((0.16, 0.34));
        c.normalised = false;
        c.shape = BasisShape::Gaussian;
        c
    });
    let p = Policy::new(config, 6).unwrap();
    // exp(-0.5 (t - c)²/w²) at t = 0.16 = c_1: exactly 1.
    assert_eq!(p.basis()[(8, 0)], 1.0);
    assert!((p.basis()[(8, 1)] - (-0.5f64 * (0.045f64 / 0.04).powi(2)).exp()).abs() < 1e-15);
    assert!(
        p.basis().row(0).sum() < 0.01,
        "far from the centres the activations vanish"
    );
}

#[test]
fn constant_acceleration_integrates_exactly() {
    // With a normalised basis, equal weights give a constant acceleration a.
    let p = Policy::new(PolicyConfig::default(), 2).unwrap();
    let a = 3.0;
    let traj = p.rollout(&[a; 10]).unwrap();
    let dt = 0.02;
    for n in 0..p.n_steps() {
        let nf = n as f64;
        // Semi-implicit Euler: qd_n = n a dt, q_n = a dt² n (n + 1) / 2.
        for m in 0..2 {
            assert!((traj.accelerations(n)[m] - a).abs() < 1e-12);
            assert!((traj.qd[n * 2 + m] - nf * a * dt).abs() < 1e-12);
            assert!((traj.angles(n)[m] - a * dt * dt * nf * (nf + 1.0) / 2.0).abs() < 1e-12);
        }
    }
}

#[test]
fn cost_parts_by_hand() {
    let arm = Arm::new(&Morphology::from_file(root().join("urdf/human.urdf")).unwrap()).unwrap();
    let policy = Policy::new(PolicyConfig::default(), 6).unwrap();
    let task = Task::new([0.0, 0.85]);
    let mut rollout = Rollout::new(&arm, &policy, &task).unwrap();
    // Zero policy: the arm stays stretched along +x.
    let c = rollout.cost(&[0.0; 30]).unwrap();
    assert!((c.reach - 100.0 * (1.0 + 0.85 * 0.85)).abs() < 1e-9, "{c:?}");
    assert_eq!((c.comfort, c.acceleration), (0.0, 0.0));
    // Constant acceleration a on every joint, terminal step 25 (t = 0.5 s):
    // 26 steps x 1e-5 x a² (the joint weights sum to 1); comfort = the
    // final angle a dt² 25·26/2.
    let a = 2.0;
    let c = rollout.cost(&[a; 30]).unwrap();
    assert!((c.acceleration - 26.0 * 1e-5 * a * a).abs() < 1e-12, "{c:?}");
    assert!(
        (c.comfort - a * 0.02 * 0.02 * 25.0 * 26.0 / 2.0).abs() < 1e-12,
        "{c:?}"
    );
    // Read at the last executed step instead (the 2013 code): 31 steps.
    let mut task = task.clone();
    task.cost.terminal = Terminal::LastStep;
    let c = Rollout::new(&arm, &policy, &task)
        .unwrap()
        .cost(&[a; 30])
        .unwrap();
    assert!((c.acceleration - 31.0 * 1e-5 * a * a).abs() < 1e-12, "{c:?}");
    assert!(
        (c.comfort - a * 0.02 * 0.02 * 30.0 * 31.0 / 2.0).abs() < 1e-12,
        "{c:?}"
    );
    assert_eq!(
        pdff::learn::joint_weights(6),
        vec![
            6.0 / 21.0,
            5.0 / 21.0,
            4.0 / 21.0,
            3.0 / 21.0,
            2.0 / 21.0,
            1.0 / 21.0
        ]
    );
}

#[test]
fn fast_cost_agrees_with_the_step_by_step_rollout() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(9);
    // 5 basis functions (the paper's) take the unrolled path, 1 and 9 the
    // general one.
    for (f, n_basis) in shipped_urdfs()
        .into_iter()
        .flat_map(|f| [(f.clone(), 5), (f.clone(), 1), (f, 9)])
    {
        let arm = Arm::new(&Morphology::from_file(&f).unwrap()).unwrap();
        let mut config = PolicyConfig::default();
        config.basis.n_basis = n_basis;
        let policy = Policy::new(config, arm.dofs()).unwrap();
        for (comfort, terminal) in [
            (Comfort::FinalMaxAngle, Terminal::LastStep),
            (Comfort::LastJointOverMovement, Terminal::LastStep),
            (Comfort::FinalMaxAngle, Terminal::MovementEnd),
            (Comfort::LastJointOverMovement, Terminal::MovementEnd),
        ] {
            let mut task = Task::new([0.3, 0.6]);
            task.cost.comfort = comfort;
            task.cost.terminal = terminal;
            let mut rollout = Rollout::new(&arm, &policy, &task).unwrap();
            for _ in 0..50 {
                let theta: Vec<f64> = (0..policy.n_params())
                    .map(|_| rng.random_range(-20.0..20.0))
                    .collect();
                let fast = rollout.cost(&theta).unwrap();
                let (traj, slow) = rollout.run(&theta).unwrap();
                for (x, y) in [
                    (fast.reach, slow.reach),
                    (fast.comfort, slow.comfort),
                    (fast.acceleration, slow.acceleration),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                        "{}: {fast:?} vs {slow:?}",
                        f.display()
                    );
                }
                // The reference path's tip is rapier's FK of its own terminal angles.
                let t = rollout.terminal_step();
                let tip = arm.end_effector(traj.angles(t)).unwrap();
                let spec = spec_fk(&arm.morphology().lengths(), traj.angles(t));
                assert!((tip[0] - spec[0]).abs() < 1e-9 && (tip[1] - spec[1]).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn movement_end_terminal_is_step_25() {
    let t = Timing::default();
    assert_eq!(Terminal::LastStep.step(&t), 30);
    assert_eq!(Terminal::MovementEnd.step(&t), 25);
}

#[test]
fn paper_targets_are_the_twenty_of_the_spec() {
    let t = paper_targets();
    assert_eq!(t.len(), 20);
    for p in [[0.0, 1.0], [0.6, 0.8], [0.8, 0.6], [0.8, 0.2], [0.0, 0.2]] {
        assert!(
            t.iter()
                .any(|q| (q[0] - p[0]).abs() < 1e-12 && (q[1] - p[1]).abs() < 1e-12),
            "{p:?}"
        );
    }
    assert!(!t.iter().any(|q| q[0] > 0.9 || (q[0] > 0.7 && q[1] > 0.7)));
    let arm = pdff::model::Morphology::planar_chain("two", &[1.5, 0.5]).unwrap();
    assert_eq!(pdff::learn::TaskFrame::of(&arm).paper_targets()[3], [0.0, 1.6]);
}

#[test]
fn bad_policy_parameters_are_refused() {
    for (timing, basis) in [
        (
            {
                let mut c = Timing::default();
                c.dt = 0.0;
                c
            },
            BasisConfig::default(),
        ),
        (
            {
                let mut c = Timing::default();
                c.dt = f64::NAN;
                c
            },
            BasisConfig::default(),
        ),
        (
            {
                let mut c = Timing::default();
                c.horizon = -1.0;
                c
            },
            BasisConfig::default(),
        ),
        (Timing::default(), {
            let mut c = BasisConfig::default();
            c.n_basis = 0;
            c
        }),
        (Timing::default(), {
            let mut c = BasisConfig::default();
            c.width = 0.0;
            c
        }),
        (Timing::default(), {
            let mut c = BasisConfig::default();
            c.centres = Some((0.4, 0.1));
            c
        }),
    ] {
        assert!(
            Policy::new(PolicyConfig::new(timing, basis), 6).is_err(),
            "{timing:?} {basis:?}"
        );
    }
}

#[test]
fn wrong_sizes_are_errors_not_panics() {
    let m = Morphology::from_file(root().join("urdf/human.urdf")).unwrap();
    let arm = Arm::new(&m).unwrap();
    assert!(arm.end_effector(&[0.0; 5]).is_err());
    assert!(arm.joint_positions(&[0.0; 7]).is_err());
    let policy = Policy::new(PolicyConfig::default(), 6).unwrap();
    assert!(policy.rollout(&[0.0; 29]).is_err());
    let task = Task::new([0.0, 0.85]);
    let mut rollout = Rollout::new(&arm, &policy, &task).unwrap();
    assert!(rollout.cost(&[0.0; 31]).is_err());
    assert!(rollout.run(&[0.0; 3]).is_err());
    let three = Policy::new(PolicyConfig::default(), 3).unwrap();
    assert!(
        Rollout::new(&arm, &three, &task).is_err(),
        "a policy for 3 joints on a 6-joint arm"
    );
}

/// The morphology's analytic kinematics refuse a posture with the wrong
/// number of angles, with the rapier arm's error (they used to give the tip
/// of the links the angles reached, and ignore extra angles).
#[test]
fn the_analytic_kinematics_refuse_the_wrong_number_of_angles_as_the_arm_does() {
    let m = Morphology::from_file(root().join("urdf/human.urdf")).unwrap();
    let arm = Arm::new(&m).unwrap();
    for len in [0, 1, 5, 7] {
        let q = vec![0.1; len];
        let err = m.end_effector(&q).unwrap_err();
        assert_eq!(err, arm.end_effector(&q).unwrap_err(), "{len} angles");
        assert!(err.to_string().contains(&format!("{len} angles")), "{err}");
        assert_eq!(
            m.joint_positions(&q).unwrap_err(),
            arm.joint_positions(&q).unwrap_err(),
            "{len} angles"
        );
    }
    let q = [0.1, -0.2, 0.3, 0.0, 0.5, -0.6];
    let (analytic, rapier) = (m.end_effector(&q).unwrap(), arm.end_effector(&q).unwrap());
    assert!((analytic[0] - rapier[0]).abs() < 1e-9 && (analytic[1] - rapier[1]).abs() < 1e-9);
    let joints = m.joint_positions(&q).unwrap();
    assert_eq!(joints.len(), 7);
    assert_eq!(joints[6], analytic);
}

#[test]
fn a_cost_of_a_step_the_trajectory_lacks_is_an_error_not_a_hang() {
    let task = Task::new([0.5, 0.5]);
    let trajectory = pdff::learn::Trajectory::zeros(31, 2, 0.02);
    let weights = pdff::learn::joint_weights(2);
    for terminal in [31, usize::MAX] {
        let err = task
            .cost(&trajectory, terminal, [0.0, 0.0], &weights)
            .unwrap_err()
            .to_string();
        assert!(err.contains("invalid `terminal` = "), "{err}");
    }
    assert!(task.cost(&trajectory, 30, [0.0, 0.0], &[1.0]).is_err());
    let cost = task.cost(&trajectory, 30, [0.5, 0.5], &weights).unwrap();
    assert_eq!(cost.total(), 0.0);
}
