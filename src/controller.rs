//! Joint controllers of the dynamic arm, and the planar chain's inverse dynamics.
//!
//! In dynamic mode the policy's accelerations define the *desired* movement
//! (integrated exactly as in kinematic mode); a [`Controller`] turns it into
//! joint torques that rapier's multibody then integrates:
//!
//! * [`Controller::ComputedTorque`]: `τ = M(q) a + c(q, q̇⁺) + D q̇⁺ (+ g(q))`,
//!   the inverse dynamics of the chain with the URDF's inertial data, with
//!   `a = q̈_des + ω² (q_des − q) + 2ω (q̇_des − q̇) − δ` ([`CT_FEEDBACK`]
//!   sets `ω h`) and `q̇⁺ = q̇ + h a` the velocity at the end of the physics
//!   step (rapier treats Coriolis and damping semi-implicitly, so evaluating
//!   them there makes the feed-forward exact to first order). `δ` is the
//!   difference between the acceleration rapier realised over the previous
//!   physics step and the one the model predicted (a one-step observer of
//!   model error; uncompensated gravity is part of the prediction, and steps
//!   with contact, effort saturation or a joint within 0.05 rad of a limit
//!   give no estimate). Without limits, contacts or effort saturation it
//!   reproduces the desired movement; the tests check the angles to 1e-3 rad
//!   and [`mass_matrix`] against rapier's own multibody mass matrix. Gravity
//!   is compensated only on request: by default it is a disturbance that the
//!   feedback resists and the learner has to deal with.
//! * [`Controller::Pd`]: rapier's force-based joint motors (solved implicitly
//!   by the constraint solver, so stiff gains stay stable on light distal
//!   links), pulled towards the desired angle and velocity with gains
//!   `kp` (N m/rad) and `kd` (N m s/rad), capped at the joint's effort limit.

use crate::error::ParameterError;
use crate::morphology::Morphology;

/// How the dynamic arm's joints are driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Controller {
    /// Inverse dynamics of the chain with error feedback (exact tracking
    /// without limits, contacts or effort saturation).
    ComputedTorque {
        /// Add the gravity torques `g(q)` to the feed-forward (only matters with gravity on).
        gravity_compensation: bool,
        /// Bandwidth `ω h` of the error feedback (0: none; default
        /// [`CT_FEEDBACK`]; at most 1, stable below 0.83).
        feedback: f64,
    },
    /// PD joint motors towards the desired angles and velocities.
    Pd {
        /// Stiffness (N m/rad), the same for every joint.
        kp: f64,
        /// Damping (N m s/rad), the same for every joint.
        kd: f64,
    },
}

impl Default for Controller {
    fn default() -> Self {
        Controller::ComputedTorque {
            gravity_compensation: false,
            feedback: CT_FEEDBACK,
        }
    }
}

/// Bandwidth of computed torque's error feedback, as `ω h` for a physics
/// step `h`: the commanded acceleration is `q̈_des + ω² e + 2 ω ė`
/// (critically damped). rapier integrates Coriolis forces semi-implicitly
/// with its own linearisation, so pure feed-forward drifts by a few 1e-3 rad
/// over a movement of the human arm (6e-2 for the inverted human arm); this
/// feedback and the mismatch observer remove the drift. The discrete loop is
/// stable for `ω h < 0.83`; 0.5 leaves it well damped.
pub const CT_FEEDBACK: f64 = 0.5;

/// Default PD stiffness (N m/rad), chosen by measurement (README, "Dynamic mode").
pub const DEFAULT_KP: f64 = 2000.0;
/// Default PD damping (N m s/rad), chosen by measurement (README, "Dynamic mode").
pub const DEFAULT_KD: f64 = 50.0;

impl Controller {
    /// The PD controller with the default gains.
    pub fn pd() -> Self {
        Controller::Pd {
            kp: DEFAULT_KP,
            kd: DEFAULT_KD,
        }
    }

    /// Checks that the gains are finite and not negative, PD gains not both
    /// zero, the computed-torque feedback at most 1.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if let Controller::ComputedTorque { feedback, .. } = *self
            && !(0.0..=1.0).contains(&feedback)
        {
            return Err(ParameterError::new(
                "ct-feedback",
                feedback,
                "must be between 0 (pure feed-forward) and 1",
            ));
        }
        if let Controller::Pd { kp, kd } = *self {
            crate::error::non_negative("kp", kp)?;
            crate::error::non_negative("kd", kd)?;
            if kp == 0.0 && kd == 0.0 {
                return Err(ParameterError::new(
                    "kp",
                    kp,
                    "a PD controller needs kp > 0 or kd > 0",
                ));
            }
        }
        Ok(())
    }

    /// A short name for reports, e.g. `computed-torque (feedback 0.5)`,
    /// `computed-torque+g (feedback 0)` or `pd (kp 2000, kd 50)`.
    pub fn label(&self) -> String {
        match *self {
            Controller::ComputedTorque {
                gravity_compensation,
                feedback,
            } => format!(
                "computed-torque{} (feedback {feedback})",
                if gravity_compensation { "+g" } else { "" }
            ),
            Controller::Pd { kp, kd } => format!("pd (kp {kp}, kd {kd})"),
        }
    }
}

/// Inverse dynamics of a planar chain (recursive Newton-Euler), in the
/// plane's joint coordinates (`θ_i = sign_i q_i`, the multibody's
/// generalized coordinates): the joint torques that produce accelerations
/// `acc` at angles `angles` and velocities `vel` under `gravity` (the
/// plane-frame gravity vector, m/s²). Writes one torque per joint into `out`.
///
/// # Panics
/// If a slice's length differs from the morphology's number of joints.
pub fn inverse_dynamics(
    morphology: &Morphology,
    angles: &[f64],
    vel: &[f64],
    acc: &[f64],
    gravity: [f64; 2],
    out: &mut [f64],
) {
    let n = morphology.dofs();
    assert!(angles.len() == n && vel.len() == n && acc.len() == n && out.len() == n);
    // Forward pass: per link, the absolute angle, angular velocity and
    // acceleration, the vectors joint->COM and joint->next joint, the COM's
    // linear acceleration. Gravity enters as an upward base acceleration.
    const MAX: usize = 64;
    let mut small = [[0.0f64; 6]; MAX];
    let mut big;
    let state: &mut [[f64; 6]] = if n <= MAX {
        &mut small[..n]
    } else {
        big = vec![[0.0f64; 6]; n];
        &mut big
    };
    let (mut phi, mut omega, mut alpha) = (0.0, 0.0, 0.0);
    let mut a_joint = [-gravity[0], -gravity[1]];
    for (i, link) in morphology.links.iter().enumerate() {
        phi += link.rest_angle + angles[i];
        omega += vel[i];
        alpha += acc[i];
        let (s, c) = phi.sin_cos();
        let r = [
            c * link.com[0] - s * link.com[1],
            s * link.com[0] + c * link.com[1],
        ];
        let d = [c * link.length, s * link.length];
        let w2 = omega * omega;
        let a_com = [
            a_joint[0] - alpha * r[1] - w2 * r[0],
            a_joint[1] + alpha * r[0] - w2 * r[1],
        ];
        state[i] = [r[0], r[1], d[0], d[1], a_com[0], a_com[1]];
        a_joint = [
            a_joint[0] - alpha * d[1] - w2 * d[0],
            a_joint[1] + alpha * d[0] - w2 * d[1],
        ];
        // Keep alpha for the backward pass in `out` (overwritten there).
        out[i] = alpha;
    }
    // Backward pass: force and torque the joint transmits to its link.
    let (mut f, mut torque) = ([0.0f64, 0.0f64], 0.0);
    for i in (0..n).rev() {
        let link = &morphology.links[i];
        let [rx, ry, dx, dy, ax, ay] = state[i];
        let (fx, fy) = (link.mass * ax, link.mass * ay);
        let cross = |ux: f64, uy: f64, vx: f64, vy: f64| ux * vy - uy * vx;
        torque = link.inertia * out[i] + cross(rx, ry, fx, fy) + torque + cross(dx, dy, f[0], f[1]);
        f = [fx + f[0], fy + f[1]];
        out[i] = torque;
    }
}

/// The joint-space mass matrix `M(q)` of the chain at plane angles `angles`
/// (row-major `n x n`), column `j` being the inverse dynamics of a unit
/// acceleration of joint `j` at rest without gravity.
pub fn mass_matrix(morphology: &Morphology, angles: &[f64]) -> Vec<f64> {
    let n = morphology.dofs();
    let zero = vec![0.0; n];
    let mut unit = vec![0.0; n];
    let mut column = vec![0.0; n];
    let mut m = vec![0.0; n * n];
    for j in 0..n {
        unit.fill(0.0);
        unit[j] = 1.0;
        inverse_dynamics(morphology, angles, &zero, &unit, [0.0, 0.0], &mut column);
        for i in 0..n {
            m[i * n + j] = column[i];
        }
    }
    m
}
