//! A free motion of the simulated arm: released from a state, under
//! constant joint torques (zero by default) and gravity, no controller and
//! no policy. What `pdff simulate` runs, to check a URDF's physics before
//! learning on it (a pendulum's period, the energy of a free swing, the
//! decay of a damped joint).

use crate::error::{Error, ParameterError};
use crate::model::Morphology;
use crate::sim::controller::Controller;
use crate::sim::world::{DynamicArm, DynamicsConfig};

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
    /// Total energy of every row, kinetic plus potential (J).
    pub fn energy(&self) -> Vec<f64> {
        self.kinetic
            .iter()
            .zip(&self.potential)
            .map(|(k, u)| k + u)
            .collect()
    }
}

/// The most rows one free motion may record.
const MAX_ROWS: f64 = 10_000_000.0;

/// Releases `morphology`, simulated with `dynamics` (its gravity, substeps,
/// solver iterations and obstacles; no controller acts), from `release`'s
/// state, applies its constant torques and records the state at every
/// physics step (`release.dt / dynamics.substeps`).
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
            arm.set_torques(&torques);
            arm.step();
        }
        arm.angles_into(&mut q);
        arm.velocities_into(&mut qd);
        motion.time.push(k as f64 * h);
        motion.angles.push(q.clone());
        motion.velocities.push(qd.clone());
        motion.tip.push(arm.tip());
        motion.kinetic.push(arm.kinetic_energy());
        motion.potential.push(arm.potential_energy());
    }
    Ok(motion)
}
