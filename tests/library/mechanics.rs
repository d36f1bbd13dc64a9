//! rapier's simulation of URDF arms held against closed-form mechanics,
//! through [`simulate`] (what `pdff simulate` runs): a pendulum's period at
//! small and large amplitude, the energy of free single and double
//! pendulums, the decay of a damped joint, and a hanging acrobot at rest.
//! The test robots are `urdf/robots/{pendulum, damped_pendulum,
//! double_pendulum, acrobot}.urdf`; they hang along world -z in their files,
//! and feel the URDF world's gravity.

use pdff::model::Morphology;
use pdff::sim::{DynamicsConfig, Motion, Release, STANDARD_GRAVITY, simulate};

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

/// The mean period of a joint's oscillation about 0: the time between its
/// first and last upward zero crossings (interpolated), over their count.
fn period(motion: &Motion, joint: usize) -> f64 {
    let q: Vec<f64> = motion.angles.iter().map(|a| a[joint]).collect();
    let crossings: Vec<f64> = (1..q.len())
        .filter(|&i| q[i - 1] < 0.0 && q[i] >= 0.0)
        .map(|i| {
            let f = -q[i - 1] / (q[i] - q[i - 1]);
            motion.time[i - 1] + f * (motion.time[i] - motion.time[i - 1])
        })
        .collect();
    assert!(
        crossings.len() >= 3,
        "it oscillates: {} crossings",
        crossings.len()
    );
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// The complete elliptic integral of the first kind, K(k), by the
/// arithmetic-geometric mean: K = π / (2 AGM(1, √(1 - k²))).
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    while (a - b).abs() > 1e-15 {
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
    }
    std::f64::consts::PI / (2.0 * a)
}

/// The pendulum's rod: 1 kg, centre of mass 0.5 m from the pivot, 1/3 kg m²
/// about the pivot (1/12 about its centre, plus m d²).
const ROD: (f64, f64, f64) = (1.0, 0.5, 1.0 / 12.0 + 0.25);

/// The largest change of the total energy over a motion, as a fraction of
/// the energy the swing has above rest (`above_rest`).
fn drift(motion: &Motion, above_rest: f64) -> f64 {
    let e = motion.energy();
    e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max) / above_rest
}

#[test]
fn a_urdf_pendulum_swings_with_the_closed_form_period_at_the_default_step() {
    let (m, d, i) = ROD;
    let mgd = m * STANDARD_GRAVITY * d;
    let small = 2.0 * std::f64::consts::PI * (i / mgd).sqrt();
    for (degrees, expected) in [
        // Small angles: 2π √(I / (m g d)) (the exact period is 0.05 % longer at 5°).
        (5.0f64, small),
        // Large: 4 √(I / (m g d)) K(sin(θ₀/2)).
        (
            90.0,
            4.0 * (i / mgd).sqrt() * elliptic_k((90.0f64.to_radians() / 2.0).sin()),
        ),
    ] {
        let motion = swing(
            "pendulum.urdf",
            &[degrees.to_radians()],
            20.0,
            &DynamicsConfig::default(),
        );
        let t = period(&motion, 0);
        assert!(
            (t / expected - 1.0).abs() < 0.005,
            "released at {degrees}°: period {t:.5} s, closed form {expected:.5} s"
        );
    }
}

#[test]
fn the_energy_of_free_single_and_double_pendulums_drifts_less_than_a_thousandth_at_fine_steps() {
    // 20 s of free swing without damping. The default step (0.02 s, one
    // solver iteration) drifts by percents; these settings keep the drift
    // under 0.1 % of the swing's energy above rest.
    let (m, d, _) = ROD;
    let single = swing(
        "pendulum.urdf",
        &[std::f64::consts::FRAC_PI_2],
        20.0,
        &dynamics(10, 10),
    );
    let drift_single = drift(&single, m * STANDARD_GRAVITY * d);
    assert!(drift_single < 1e-3, "single pendulum at 90°: {drift_single}");
    // Two 0.5 kg, 0.5 m rods; at rest their centres hang 0.25 and 0.75 m down.
    let double = swing("double_pendulum.urdf", &[0.5, 0.25], 20.0, &dynamics(50, 10));
    let rest = -STANDARD_GRAVITY * (0.5 * 0.25 + 0.5 * 0.75);
    let drift_double = drift(&double, double.energy()[0] - rest);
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
    assert!(drift(&coarse, m * STANDARD_GRAVITY * d) > 10.0 * drift_single);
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
    let q: Vec<f64> = motion.angles.iter().map(|a| a[0]).collect();
    let h = motion.time[1] - motion.time[0];
    // Each peak refined by the parabola through it and its neighbours.
    let peaks: Vec<(f64, f64)> = (1..q.len() - 1)
        .filter(|&k| q[k] > 0.0 && q[k] > q[k - 1] && q[k] >= q[k + 1])
        .map(|k| {
            let (a, b, c) = (q[k - 1], q[k], q[k + 1]);
            let offset = 0.5 * (a - c) / (a - 2.0 * b + c);
            (motion.time[k] + offset * h, b - 0.25 * (a - c) * offset)
        })
        .collect();
    assert!(peaks.len() >= 10, "{} peaks", peaks.len());
    let n = peaks.len() as f64;
    let mean_t = peaks.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_l = peaks.iter().map(|p| p.1.ln()).sum::<f64>() / n;
    let slope = peaks
        .iter()
        .map(|p| (p.0 - mean_t) * (p.1.ln() - mean_l))
        .sum::<f64>()
        / peaks.iter().map(|p| (p.0 - mean_t).powi(2)).sum::<f64>();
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
