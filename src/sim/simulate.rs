//! A free motion of the simulated arm: released from a state, under
//! constant joint torques (zero by default) and gravity, no controller and
//! no policy. What `pdff simulate` runs, to check a URDF's physics before
//! learning on it (a pendulum's period, the energy of a free swing, the
//! decay of a damped joint).

use crate::error::{Error, ParameterError};
use crate::model::Morphology;
use crate::sim::config::DynamicsConfig;
use crate::sim::controller::Controller;
use crate::sim::world::DynamicArm;

/// Where a free motion starts and what drives it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Release {
    /// Joint angles at release (URDF convention, rad), one per joint.
    pub angles: Vec<f64>,
    /// Joint velocities at release (rad/s); empty: all zero.
    pub velocities: Vec<f64>,
    /// Constant joint torques (N m); empty: all zero.
    pub torques: Vec<f64>,
    /// How long to simulate (s).
    pub seconds: f64,
    /// The step (s) that, divided by the dynamics' substeps, is the physics
    /// step, as in a dynamic rollout.
    pub dt: f64,
}

impl Release {
    /// Released at rest from `angles`, without torques, for `seconds`,
    /// recorded every `dt` (the policies' step,
    /// [`DEFAULT_DT`](crate::learn::DEFAULT_DT), is what learning uses).
    pub fn new(angles: Vec<f64>, seconds: f64, dt: f64) -> Self {
        Self {
            angles,
            velocities: Vec::new(),
            torques: Vec::new(),
            seconds,
            dt,
        }
    }
}

/// A recorded free motion: one row per physics step, the release first.
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct Motion {
    /// Time of each row (s).
    pub time: Vec<f64>,
    /// Joint angles (URDF convention, rad), one row per time.
    pub angles: Vec<Vec<f64>>,
    /// Joint velocities (rad/s).
    pub velocities: Vec<Vec<f64>>,
    /// The end effector in the plane frame (m).
    pub tip: Vec<[f64; 2]>,
    /// Kinetic energy (J).
    pub kinetic: Vec<f64>,
    /// Potential energy in the simulated gravity (J), zero with every
    /// centre of mass at the base.
    pub potential: Vec<f64>,
}

impl Motion {
    /// Checks that every column has one row per time and every row of
    /// angles and velocities one value per joint of a `dofs`-joint arm (as
    /// [`simulate`] makes them): what the writers and the viewer need of a
    /// motion built or edited by hand.
    pub fn check(&self, dofs: usize) -> Result<(), ParameterError> {
        let rows = self.time.len();
        for (what, len) in [
            ("angles", self.angles.len()),
            ("velocities", self.velocities.len()),
            ("tip", self.tip.len()),
            ("kinetic", self.kinetic.len()),
            ("potential", self.potential.len()),
        ] {
            if len != rows {
                return Err(ParameterError::new(
                    what,
                    format!("{len} rows for {rows} times"),
                    "give one row per time",
                ));
            }
        }
        for (what, table) in [("angles", &self.angles), ("velocities", &self.velocities)] {
            if let Some(row) = table.iter().find(|r| r.len() != dofs) {
                return Err(ParameterError::new(
                    what,
                    format!("a row of {} values for {dofs} joints", row.len()),
                    "give one value per joint in every row",
                ));
            }
        }
        Ok(())
    }

    /// Total energy of every row, kinetic plus potential (J).
    pub fn energy(&self) -> Vec<f64> {
        self.kinetic
            .iter()
            .zip(&self.potential)
            .map(|(k, u)| k + u)
            .collect()
    }

    /// The energy drift: the largest change of the total energy from the
    /// release, as a fraction of the largest kinetic energy of the motion
    /// (for a pendulum released at rest, the energy it swings with). `None`
    /// when nothing moves.
    pub fn energy_drift(&self) -> Option<f64> {
        let largest = self.largest_energy_change()?;
        let swing = self.kinetic.iter().copied().fold(0.0, f64::max);
        (swing > 0.0).then(|| largest / swing)
    }

    /// The largest change of the total energy from the release (J); `None`
    /// for an empty motion.
    pub fn largest_energy_change(&self) -> Option<f64> {
        let energy = self.energy();
        let first = *energy.first()?;
        Some(energy.iter().map(|e| (e - first).abs()).fold(0.0, f64::max))
    }

    /// One joint's angle over the motion, about its mean, with the mean.
    fn about_mean(&self, joint: usize) -> Option<(Vec<f64>, f64)> {
        if self.time.len() != self.angles.len() {
            return None;
        }
        let q: Vec<f64> = self
            .angles
            .iter()
            .map(|a| a.get(joint).copied())
            .collect::<Option<_>>()?;
        let mean = q.iter().sum::<f64>() / q.len().max(1) as f64;
        Some((q.iter().map(|x| x - mean).collect(), mean))
    }

    /// The mean period (s) of joint `joint`'s oscillation: the time between
    /// its first and last upward crossings of its mean angle (interpolated
    /// between rows), over their number less one. `None` with fewer than two
    /// crossings (no full swing), no such joint, or not one time per row.
    pub fn period(&self, joint: usize) -> Option<f64> {
        let (q, _) = self.about_mean(joint)?;
        let crossings: Vec<f64> = (1..q.len())
            .filter(|&i| q[i - 1] < 0.0 && q[i] >= 0.0)
            .map(|i| {
                let f = -q[i - 1] / (q[i] - q[i - 1]);
                self.time[i - 1] + f * (self.time[i] - self.time[i - 1])
            })
            .collect();
        match crossings.as_slice() {
            [first, .., last] => Some((last - first) / (crossings.len() - 1) as f64),
            _ => None,
        }
    }

    /// The rate (1/s) at which joint `joint`'s oscillation grows: the slope
    /// of the least-squares line through the logarithms of its peaks above
    /// its mean angle (each refined by the parabola through it and its
    /// neighbours) against time. Negative when it decays: −c / 2I for a
    /// pendulum with viscous damping c and inertia I about its pivot.
    /// `None` with fewer than three peaks (or as [`Motion::period`]).
    pub fn amplitude_rate(&self, joint: usize) -> Option<f64> {
        let (q, _) = self.about_mean(joint)?;
        if q.len() < 3 {
            return None;
        }
        let peaks: Vec<(f64, f64)> = (1..q.len() - 1)
            .filter(|&k| q[k] > 0.0 && q[k] > q[k - 1] && q[k] >= q[k + 1])
            .map(|k| {
                let (a, b, c) = (q[k - 1], q[k], q[k + 1]);
                let h = 0.5 * (self.time[k + 1] - self.time[k - 1]);
                let curvature = a - 2.0 * b + c;
                let offset = if curvature < 0.0 {
                    0.5 * (a - c) / curvature
                } else {
                    0.0
                };
                (self.time[k] + offset * h, b - 0.25 * (a - c) * offset)
            })
            .filter(|p| p.1 > 0.0)
            .collect();
        if peaks.len() < 3 {
            return None;
        }
        let n = peaks.len() as f64;
        let mean_t = peaks.iter().map(|p| p.0).sum::<f64>() / n;
        let mean_l = peaks.iter().map(|p| p.1.ln()).sum::<f64>() / n;
        let spread = peaks.iter().map(|p| (p.0 - mean_t).powi(2)).sum::<f64>();
        let slope = peaks
            .iter()
            .map(|p| (p.0 - mean_t) * (p.1.ln() - mean_l))
            .sum::<f64>()
            / spread;
        slope.is_finite().then_some(slope)
    }
}

/// The closed-form period (s) of a rigid pendulum released at rest from
/// `amplitude` (rad from hanging straight down, |amplitude| < π): with
/// `inertia` its moment of inertia about the pivot (kg m²) and `torque` the
/// gravity torque per unit sine of its angle, m g d (N m, d the distance
/// from the pivot to its centre of mass), T = 4 √(I / (m g d)) K(sin(θ₀/2)),
/// K the complete elliptic integral of the first kind (by the
/// arithmetic-geometric mean). At small amplitudes this is 2π √(I / (m g d)).
/// What [`Motion::period`] of a URDF pendulum is checked against.
pub fn pendulum_period(inertia: f64, torque: f64, amplitude: f64) -> f64 {
    let k = (amplitude / 2.0).sin().abs();
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    for _ in 0..64 {
        if (a - b).abs() <= 1e-15 * a {
            break;
        }
        (a, b) = ((a + b) / 2.0, (a * b).sqrt());
    }
    let elliptic_k = std::f64::consts::PI / (2.0 * a);
    4.0 * (inertia / torque).sqrt() * elliptic_k
}

/// The most rows one free motion may record.
const MAX_ROWS: f64 = 10_000_000.0;

/// Releases `morphology`, simulated with `dynamics` (its gravity, substeps,
/// solver iterations and obstacles; no controller acts), from `release`'s
/// state, applies its constant torques and records the state at every
/// physics step (`release.dt / dynamics.substeps`). Release angles beyond
/// a joint's limits, and a motion whose state stops being finite (it
/// diverged), are errors.
pub fn simulate(
    morphology: &Morphology,
    dynamics: &DynamicsConfig,
    release: &Release,
) -> Result<Motion, Error> {
    let n = morphology.dofs();
    let positive = |name: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(ParameterError::new(name, v, "must be a finite number > 0"))
        }
    };
    positive("seconds", release.seconds)?;
    positive("dt", release.dt)?;
    let zeros = vec![0.0; n];
    let or_zeros = |v: &[f64]| if v.is_empty() { zeros.clone() } else { v.to_vec() };
    let velocities = or_zeros(&release.velocities);
    let torques = or_zeros(&release.torques);
    if torques.len() != n || torques.iter().any(|t| !t.is_finite()) {
        return Err(ParameterError::new(
            "torques",
            format!("{torques:?}"),
            "give one finite torque per joint of the arm",
        )
        .into());
    }
    let h = release.dt / dynamics.substeps.max(1) as f64;
    let steps = (release.seconds / h).round();
    if steps > MAX_ROWS {
        return Err(ParameterError::new(
            "seconds",
            release.seconds,
            "at most 10 million physics steps: lengthen dt or shorten the motion",
        )
        .into());
    }
    for (joint, &angle) in morphology.joints().iter().zip(&release.angles) {
        if !(joint.lower..=joint.upper).contains(&angle) {
            return Err(ParameterError::new(
                "angles",
                format!(
                    "{angle} for joint '{}' (limits {} to {})",
                    joint.name, joint.lower, joint.upper
                ),
                "release every joint within its limits",
            )
            .into());
        }
    }
    // No controller acts on a free motion: computed torque is only ever
    // computed when a rollout asks (a PD controller would add motors).
    let mut config = dynamics.clone();
    config.controller = Controller::default();
    let mut arm = DynamicArm::new(morphology, &config)?;
    arm.set_timestep(h)?;
    arm.set_state(&release.angles, &velocities)?;
    let mut motion = Motion::default();
    let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..=(steps as usize) {
        if k > 0 {
            arm.apply_torques(&torques);
            arm.step();
        }
        arm.read_angles(&mut q);
        arm.read_velocities(&mut qd);
        if !q.iter().chain(&qd).all(|x| x.is_finite()) {
            return Err(ParameterError::new(
                "release",
                format!("a state that is no longer finite at t = {} s", k as f64 * h),
                "the simulation diverged: release with smaller velocities or torques, or use a smaller dt or more substeps",
            )
            .into());
        }
        motion.time.push(k as f64 * h);
        motion.angles.push(q.clone());
        motion.velocities.push(qd.clone());
        motion.tip.push(arm.tip());
        motion.kinetic.push(arm.kinetic_energy());
        motion.potential.push(arm.potential_energy());
    }
    Ok(motion)
}

#[cfg(test)]
mod tests {
    use super::pendulum_period;

    #[test]
    fn the_pendulum_period_is_the_elliptic_integrals() {
        let two_pi = 2.0 * std::f64::consts::PI;
        // Unit I / (m g d): 2π at zero amplitude, K(sin 45°) = 1.8540746773
        // at 90°, and the series 1 + θ²/16 + 11 θ⁴/3072 at 0.1 rad.
        assert!((pendulum_period(1.0, 1.0, 0.0) - two_pi).abs() < 1e-12);
        let quarter = pendulum_period(1.0, 1.0, std::f64::consts::FRAC_PI_2);
        assert!((quarter - 4.0 * 1.854_074_677_3).abs() < 1e-9, "{quarter}");
        let t = 0.1f64;
        let series = two_pi * (1.0 + t * t / 16.0 + 11.0 * t.powi(4) / 3072.0);
        assert!((pendulum_period(1.0, 1.0, t) / series - 1.0).abs() < 1e-8);
        // It scales with √(I / (m g d)).
        assert!((pendulum_period(4.0, 1.0, 0.0) - 2.0 * two_pi).abs() < 1e-12);
    }
}
