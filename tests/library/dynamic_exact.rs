//! The dynamic rollout's speed-ups change no number: the allocation-free
//! computed-torque controller against the formula it replaced, and rapier
//! handed the joint limits only when they can act against always.

use pdff::learn::DynamicRollout;
use pdff::prelude::*;
use pdff::sim::{
    ComputedTorque, Controller, DynamicArm, DynamicsConfig, Gravity, Obstacle, Reference, STANDARD_GRAVITY,
    effort_limit, inverse_dynamics, mass_matrix,
};

fn arm(name: &str) -> Morphology {
    Morphology::from_file(crate::common::root().join("urdf").join(name)).expect("a shipped arm loads")
}

/// A small deterministic generator of uniform numbers in `[-1, 1)`.
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn vec(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }
}

/// The computed-torque law as it was before the allocation-free rewrite
/// (commit b185ad1), a DMatrix and an LU per physics step under gravity:
/// the oracle of the rewrite.
struct OldComputedTorque {
    gravity_compensation: bool,
    feedback: f64,
    mismatch: Vec<f64>,
    predicted: Vec<f64>,
    start_velocity: Vec<f64>,
}

#[allow(clippy::needless_range_loop)] // a verbatim copy of the old code
impl OldComputedTorque {
    fn new(gravity_compensation: bool, feedback: f64, n: usize) -> Self {
        Self {
            gravity_compensation,
            feedback,
            mismatch: vec![0.0; n],
            predicted: Vec::new(),
            start_velocity: vec![0.0; n],
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn torques(
        &mut self,
        morphology: &Morphology,
        gravity: [f64; 2],
        effort: &[f64],
        realised: Option<&[f64]>,
        (q, qd): (&[f64], &[f64]),
        reference: &Reference<'_>,
        h: f64,
        out: &mut [f64],
    ) {
        let n = morphology.dofs();
        match realised {
            Some(v) if !self.predicted.is_empty() => {
                for i in 0..n {
                    self.mismatch[i] = (v[i] - self.start_velocity[i]) / h - self.predicted[i];
                }
            }
            _ => self.mismatch.fill(0.0),
        }
        let compensated = if self.gravity_compensation {
            gravity
        } else {
            [0.0, 0.0]
        };
        let w = self.feedback / h;
        let (kp, kd) = (w * w, 2.0 * w);
        let (mut angles, mut vel, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            let s = morphology.joints()[i].sign;
            let commanded = s
                * (reference.acc[i] + kp * (reference.q[i] - q[i]) + kd * (reference.qd[i] - qd[i]))
                - self.mismatch[i];
            angles[i] = s * q[i];
            vel[i] = s * qd[i] + h * commanded;
            a[i] = commanded;
        }
        inverse_dynamics(morphology, &angles, &vel, &a, compensated, out).unwrap();
        let mut usable = true;
        for i in 0..n {
            let j = &morphology.joints()[i];
            let tau = out[i] + j.damping * vel[i];
            let e = effort[i];
            usable &= tau.abs() <= e;
            usable &= j.continuous || (q[i] > j.lower + 0.05 && q[i] < j.upper - 0.05);
            out[i] = j.sign * tau.clamp(-e, e);
        }
        self.predicted.clear();
        if usable {
            self.predicted.extend_from_slice(&a);
            if gravity != [0.0, 0.0] && !self.gravity_compensation {
                let zero = vec![0.0; n];
                let mut g = vec![0.0; n];
                let fall = inverse_dynamics(morphology, &angles, &zero, &zero, gravity, &mut g)
                    .and_then(|()| mass_matrix(morphology, &angles))
                    .ok()
                    .and_then(|m| {
                        nalgebra::DMatrix::from_row_slice(n, n, &m)
                            .lu()
                            .solve(&nalgebra::DVector::from_column_slice(&g))
                    });
                match fall {
                    Some(fall) => self
                        .predicted
                        .iter_mut()
                        .zip(fall.iter())
                        .for_each(|(p, f)| *p -= f),
                    None => self.predicted.clear(),
                }
            }
            for i in 0..n {
                self.start_velocity[i] = morphology.joints()[i].sign * qd[i];
            }
        }
    }
}

#[test]
fn the_allocation_free_controller_gives_the_torques_of_the_old_formula() {
    let h = 0.02;
    let mut rng = Uniform(0x9E37_79B9_7F4A_7C15);
    let mut observed = 0;
    for name in ["human.urdf", "inverted_human.urdf", "equidistant.urdf"] {
        let m = arm(name);
        let n = m.dofs();
        let effort: Vec<f64> = m.joints().iter().map(effort_limit).collect();
        for gravity in [[0.0, 0.0], [0.0, -STANDARD_GRAVITY], [1.5, -STANDARD_GRAVITY]] {
            for compensation in [false, true] {
                for feedback in [0.5, 0.0] {
                    for _ in 0..25 {
                        let mut new = ComputedTorque::new(compensation, feedback, n);
                        let mut old = OldComputedTorque::new(compensation, feedback, n);
                        // Three physics steps from random states: the second and
                        // third use the observer's estimate from the one before.
                        for step in 0..3 {
                            let (q, qd) = (rng.vec(n, 2.0), rng.vec(n, 3.0));
                            let (rq, rqd, acc) = (rng.vec(n, 2.0), rng.vec(n, 3.0), rng.vec(n, 20.0));
                            let realised = rng.vec(n, 3.0);
                            let reference = Reference::new(&rq, &rqd, &acc);
                            let seen = (step > 0).then_some(&realised[..]);
                            let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
                            new.torques(&m, gravity, &effort, seen, (&q, &qd), &reference, h, &mut a)
                                .unwrap();
                            old.torques(&m, gravity, &effort, seen, (&q, &qd), &reference, h, &mut b);
                            for (x, y) in a.iter().zip(&b) {
                                assert!(
                                    x.to_bits() == y.to_bits() && (x - y).abs() <= 1e-12,
                                    "{name}, gravity {gravity:?}, compensation {compensation}, \
                                     step {step}: {a:?} vs {b:?}"
                                );
                            }
                            // Count the steps where the observer acted, the gravity
                            // prediction included (so the comparison covers it).
                            if step > 0 && old.mismatch.iter().any(|&x| x != 0.0) {
                                observed += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(observed > 500, "the observer acted on only {observed} steps");
}

/// Every config the bit-for-bit comparison of lazy and eager limits runs.
fn configs() -> Vec<(&'static str, DynamicsConfig)> {
    let g = Gravity::InPlane([0.0, -STANDARD_GRAVITY]);
    vec![
        ("computed torque", DynamicsConfig::default()),
        ("gravity", {
            let mut c = DynamicsConfig::default();
            c.gravity = g;
            c
        }),
        ("gravity compensated", {
            let mut c = DynamicsConfig::default();
            c.gravity = g;
            c.controller = Controller::ComputedTorque {
                gravity_compensation: true,
                feedback: pdff::sim::CT_FEEDBACK,
            };
            c
        }),
        ("4 solver iterations", {
            let mut c = DynamicsConfig::default();
            c.solver_iterations = 4;
            c
        }),
        ("2 substeps", {
            let mut c = DynamicsConfig::default();
            c.substeps = 2;
            c
        }),
        ("an obstacle", {
            let mut c = DynamicsConfig::default();
            c.obstacles = vec![Obstacle::ball([0.3, 0.45], 0.08)];
            c.collision_weight = 1.0;
            c
        }),
    ]
}

#[test]
fn rapier_handed_the_limits_only_when_they_act_moves_the_arm_bit_for_bit_the_same() {
    let mut limited = Morphology::planar_chain("limited", &[0.5, 0.3, 0.2]).unwrap();
    for (i, l) in [0.4, 0.3, 0.6].into_iter().enumerate() {
        limited = limited.with_joint(i, |j| (j.lower, j.upper) = (-l, l)).unwrap();
    }
    let mut rng = Uniform(7);
    for (m, scale) in [(arm("human.urdf"), 60.0), (limited, 15.0)] {
        let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
        let task = Task::new([0.0, 0.85]);
        let thetas: Vec<Vec<f64>> = (0..12).map(|_| rng.vec(policy.n_params(), scale)).collect();
        for (name, config) in configs() {
            let lazy = DynamicArm::new(&m, &config).unwrap();
            assert_eq!(
                lazy.lazy_limits(),
                config.solver_iterations == 1,
                "{name}: computed torque hands the limits lazily at one solver iteration"
            );
            let mut eager = DynamicArm::new(&m, &config).unwrap();
            eager.set_lazy_limits(false);
            assert!(!eager.lazy_limits());
            let mut lazy = DynamicRollout::new(lazy, &policy, &task).unwrap();
            let mut eager = DynamicRollout::new(eager, &policy, &task).unwrap();
            let mut beyond = 0;
            for theta in &thetas {
                let (a, ca) = lazy.run(theta).unwrap();
                let (b, cb) = eager.run(theta).unwrap();
                assert!(
                    a.trajectory.q.iter().all(|x| x.is_finite()),
                    "{}, {name}: a finite movement",
                    m.name()
                );
                let first =
                    |x: &[f64], y: &[f64]| x.iter().zip(y).position(|(p, q)| p.to_bits() != q.to_bits());
                assert_eq!(
                    first(&a.trajectory.q, &b.trajectory.q),
                    None,
                    "{}, {name}: angles",
                    m.name()
                );
                assert_eq!(
                    first(&a.torques, &b.torques),
                    None,
                    "{}, {name}: torques",
                    m.name()
                );
                assert_eq!(
                    first(&a.trajectory.qd, &b.trajectory.qd),
                    None,
                    "{}, {name}: velocities",
                    m.name()
                );
                assert_eq!(
                    first(&a.trajectory.qdd, &b.trajectory.qdd),
                    None,
                    "{}, {name}: accelerations",
                    m.name()
                );
                assert_eq!(first(&a.desired.q, &b.desired.q), None);
                assert_eq!(
                    (a.contact_steps, a.terminal_tip.map(f64::to_bits)),
                    (b.contact_steps, b.terminal_tip.map(f64::to_bits)),
                    "{}, {name}: contacts and tip",
                    m.name()
                );
                assert_eq!(
                    format!("{ca:?}"),
                    format!("{cb:?}"),
                    "{}, {name}: the same cost",
                    m.name()
                );
                let (ca, cb) = (lazy.cost(theta).unwrap(), eager.cost(theta).unwrap());
                assert_eq!(format!("{ca:?}"), format!("{cb:?}"));
                let n = m.dofs();
                beyond += a
                    .trajectory
                    .q
                    .iter()
                    .enumerate()
                    .filter(|(k, q)| {
                        let j = &m.joints()[k % n];
                        !j.continuous && (**q < j.lower || **q > j.upper)
                    })
                    .count();
            }
            // The limits acted: some steps started beyond one.
            assert!(
                beyond > 10,
                "{}, {name}: only {beyond} steps beyond a limit",
                m.name()
            );
        }
    }
    // More solver iterations or PD motors: always handed over.
    let mut four = DynamicArm::new(&arm("human.urdf"), &{
        let mut c = DynamicsConfig::default();
        c.solver_iterations = 4;
        c
    })
    .unwrap();
    four.set_lazy_limits(true);
    assert!(!four.lazy_limits());
    let mut pd = DynamicArm::new(&arm("human.urdf"), &{
        let mut c = DynamicsConfig::default();
        c.controller = Controller::pd();
        c
    })
    .unwrap();
    assert!(!pd.lazy_limits());
    pd.set_lazy_limits(true);
    assert!(!pd.lazy_limits(), "never lazy with motors");
}
