//! The planar chain's inverse dynamics (recursive Newton-Euler) and mass
//! matrix, from the morphology's inertial data: the model behind computed
//! torque, tested against rapier's own multibody mass matrix.

use crate::error::ParameterError;
use crate::model::Morphology;

/// Inverse dynamics of a planar chain (recursive Newton-Euler), in the
/// plane's joint coordinates (`θ_i = sign_i q_i`, the multibody's
/// generalized coordinates): the joint torques that produce accelerations
/// `acc` at angles `angles` and velocities `vel` under `gravity` (the
/// plane-frame gravity vector, m/s²). Writes one torque per joint into `out`.
///
/// Every slice must have one entry per joint.
pub fn inverse_dynamics(
    morphology: &Morphology,
    angles: &[f64],
    vel: &[f64],
    acc: &[f64],
    gravity: [f64; 2],
    out: &mut [f64],
) -> Result<(), ParameterError> {
    let n = morphology.dofs();
    for (what, len) in [
        ("angles", angles.len()),
        ("vel", vel.len()),
        ("acc", acc.len()),
        ("out", out.len()),
    ] {
        if len != n {
            return Err(one_per_joint(what, n));
        }
    }
    // Forward pass: per link, the absolute angle, angular velocity and
    // acceleration, the vectors joint->COM and joint->next joint, the COM's
    // linear acceleration. Gravity enters as an upward base acceleration.
    // On the stack for up to MAX links (a larger array would cost its
    // zeroing on every call: this is the controller's per-step model).
    const MAX: usize = 12;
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
    Ok(())
}

fn one_per_joint(what: &'static str, n: usize) -> ParameterError {
    ParameterError::new(
        what,
        format!("{n} joints"),
        "angles, velocities, accelerations and torques need one entry per joint",
    )
}

/// The joint-space mass matrix `M(q)` of the chain at plane angles `angles`
/// (row-major `n x n`), column `j` being the inverse dynamics of a unit
/// acceleration of joint `j` at rest without gravity.
pub fn mass_matrix(morphology: &Morphology, angles: &[f64]) -> Result<Vec<f64>, ParameterError> {
    let n = morphology.dofs();
    let zero = vec![0.0; n];
    let mut unit = vec![0.0; n];
    let mut column = vec![0.0; n];
    let mut m = vec![0.0; n * n];
    fill_mass_matrix(morphology, angles, &zero, &mut unit, &mut column, &mut m)?;
    Ok(m)
}

/// [`mass_matrix`] into `m` (`n x n`, row-major), with the caller's buffers:
/// `zero` (all zeros), `unit` and `column`, one entry per joint. Allocates
/// nothing.
pub(crate) fn fill_mass_matrix(
    morphology: &Morphology,
    angles: &[f64],
    zero: &[f64],
    unit: &mut [f64],
    column: &mut [f64],
    m: &mut [f64],
) -> Result<(), ParameterError> {
    let n = morphology.dofs();
    if m.len() != n * n {
        return Err(ParameterError::new(
            "m",
            format!("{} entries for {n} joints", m.len()),
            "the mass matrix needs n x n entries",
        ));
    }
    if unit.len() != n {
        return Err(one_per_joint("unit", n));
    }
    for j in 0..n {
        unit.fill(0.0);
        unit[j] = 1.0;
        inverse_dynamics(morphology, angles, zero, unit, [0.0, 0.0], column)?;
        for i in 0..n {
            m[i * n + j] = column[i];
        }
    }
    Ok(())
}
