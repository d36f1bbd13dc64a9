//! rapier's simulation of URDF arms held against closed-form mechanics,
//! through [`simulate`] (what `pdff simulate` runs): a pendulum's period at
//! small and large amplitude, the energy of free single and double
//! pendulums, the decay of a damped joint, and a hanging acrobot at rest.
//! The test robots are `urdf/robots/{pendulum, damped_pendulum,
//! double_pendulum, acrobot}.urdf`; they hang along world -z in their files,
//! and feel the URDF world's gravity.

use pdff::model::Morphology;
use pdff::sim::{DynamicsConfig, Motion, Release, STANDARD_GRAVITY, pendulum_period, simulate};

use crate::common::root;

fn robot(name: &str) -> Morphology {
    Morphology::from_file(root().join("urdf/robots").join(name)).unwrap()
}

/// Dynamics with the defaults (world gravity), `substeps` physics steps per
/// 0.02 s and `iterations` solver iterations.
fn dynamics(substeps: usize, iterations: usize) -> DynamicsConfig {
    let mut d = DynamicsConfig::default();
    d.substeps = substeps;
    d.solver_iterations = iterations;
    d
}

fn swing(file: &str, angles: &[f64], seconds: f64, d: &DynamicsConfig) -> Motion {
    simulate(&robot(file), d, &Release::new(angles.to_vec(), seconds, 0.02)).unwrap()
}

/// The pendulum's rod: 1 kg, centre of mass 0.5 m from the pivot, 1/3 kg m²
/// about the pivot (1/12 about its centre, plus m d²).
const ROD: (f64, f64, f64) = (1.0, 0.5, 1.0 / 12.0 + 0.25);

#[test]
fn a_urdf_pendulum_swings_with_the_closed_form_period_at_the_default_step() {
    let (m, d, i) = ROD;
    let mgd = m * STANDARD_GRAVITY * d;
    // 4 √(I / (m g d)) K(sin(θ₀/2)); 2π √(I / (m g d)) at small angles,
    // which the exact period at 5° exceeds by 0.05 %.
    for degrees in [5.0f64, 90.0] {
        let expected = pendulum_period(i, mgd, degrees.to_radians());
        let motion = swing(
            "pendulum.urdf",
            &[degrees.to_radians()],
            20.0,
            &DynamicsConfig::default(),
        );
        let t = motion.period(0).expect("it swings");
        assert!(
            (t / expected - 1.0).abs() < 0.005,
            "released at {degrees}°: period {t:.5} s, closed form {expected:.5} s"
        );
    }
}

#[test]
fn the_energy_of_free_single_and_double_pendulums_drifts_less_than_a_thousandth_at_fine_steps() {
    // 20 s of free swing without damping. The default step (0.02 s, one
    // solver iteration) drifts by percents; these settings keep the largest
    // change of the total energy under 0.1 % of the largest kinetic energy.
    let single = swing(
        "pendulum.urdf",
        &[std::f64::consts::FRAC_PI_2],
        20.0,
        &dynamics(10, 10),
    );
    // Released at rest from 90°, the rod swings through the bottom with
    // all its potential energy above rest, m g d, as kinetic energy.
    let (m, d, _) = ROD;
    let swing_energy = single.kinetic.iter().copied().fold(0.0, f64::max);
    assert!(
        (swing_energy / (m * STANDARD_GRAVITY * d) - 1.0).abs() < 0.01,
        "kinetic energy at the bottom {swing_energy} J"
    );
    let drift_single = single.energy_drift().expect("it moves");
    assert!(drift_single < 1e-3, "single pendulum at 90°: {drift_single}");
    let double = swing("double_pendulum.urdf", &[0.5, 0.25], 20.0, &dynamics(50, 10));
    let drift_double = double.energy_drift().expect("it moves");
    assert!(
        drift_double < 1e-3,
        "double pendulum from (0.5, 0.25): {drift_double}"
    );
    // The drift shrinks with the step: the default's is far larger.
    let coarse = swing(
        "pendulum.urdf",
        &[std::f64::consts::FRAC_PI_2],
        20.0,
        &dynamics(1, 1),
    );
    assert!(coarse.energy_drift().expect("it moves") > 10.0 * drift_single);
    // Nothing moves at rest hanging down: no drift to speak of.
    let rest = swing("pendulum.urdf", &[0.0], 1.0, &DynamicsConfig::default());
    assert_eq!(rest.energy_drift(), None);
    assert_eq!(rest.period(0), None);
}

#[test]
fn a_damped_joint_decays_at_the_closed_form_rate() {
    // Viscous damping c = 0.05 N m s: small oscillations decay as
    // exp(-c t / 2I); fit the logarithm of the peaks over 20 s.
    let (_, _, i) = ROD;
    let c = robot("damped_pendulum.urdf").joints()[0].damping;
    assert_eq!(c, 0.05);
    let motion = swing(
        "damped_pendulum.urdf",
        &[3f64.to_radians()],
        20.0,
        &DynamicsConfig::default(),
    );
    let slope = motion.amplitude_rate(0).expect("it swings");
    let expected = -c / (2.0 * i);
    assert!(
        (slope / expected - 1.0).abs() < 0.02,
        "decay rate {slope:.5} /s, closed form {expected:.5} /s"
    );
}

#[test]
fn the_hanging_acrobot_stays_at_rest_and_swings_about_world_down() {
    let acrobot = robot("acrobot.urdf");
    assert_eq!(
        acrobot.info().world_up,
        [0.0, 1.0, 0.0],
        "a vertical plane, +y up"
    );
    // At rest hanging straight down, under the world's gravity: it stays.
    let rest = swing("acrobot.urdf", &[0.0, 0.0], 5.0, &DynamicsConfig::default());
    let moved = rest.angles.iter().flatten().map(|q| q.abs()).fold(0.0, f64::max);
    assert!(moved < 1e-9, "at rest it moved by {moved} rad");
    // Its links hang along world down: the plane's -y.
    let tip = rest.tip[rest.tip.len() - 1];
    assert!(
        tip[0].abs() < 1e-9 && tip[1] < -3.0,
        "the tip hangs below the shoulder: {tip:?}"
    );
    // Displaced, it swings back and forth about hanging down.
    let swinging = swing("acrobot.urdf", &[0.2, 0.0], 10.0, &DynamicsConfig::default());
    let q: Vec<f64> = swinging.angles.iter().map(|a| a[0]).collect();
    let mean = q.iter().sum::<f64>() / q.len() as f64;
    let (lo, hi) = q
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(*x), h.max(*x)));
    assert!(lo < -0.1 && hi > 0.1, "it swings to both sides: {lo} .. {hi}");
    assert!(mean.abs() < 0.05, "about world down: mean {mean}");
}

#[test]
fn a_release_beyond_the_limits_or_a_diverging_motion_is_an_error_not_nan() {
    let human = Morphology::paper(pdff::model::PaperArm::Human).unwrap();
    let d = DynamicsConfig::default();
    let mut angles = vec![0.0; 6];
    angles[0] = 1e308;
    let err = simulate(&human, &d, &Release::new(angles.clone(), 0.1, 0.02))
        .unwrap_err()
        .to_string();
    assert!(err.contains("invalid angles") && err.contains("limits"), "{err}");
    angles[0] = 0.0;
    let mut release = Release::new(angles, 0.1, 0.02);
    release.velocities = vec![1e308; 6];
    let err = simulate(&human, &d, &release).unwrap_err().to_string();
    assert!(err.contains("diverged"), "{err}");
}
