//! Joint controllers of the dynamic arm: every control law in one place.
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

use crate::error::{ParameterError, one_per_joint};
use crate::model::Morphology;
use crate::sim::inverse_dynamics::{fill_mass_matrix, inverse_dynamics};

/// How the dynamic arm's joints are driven.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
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

/// Default PD stiffness (N m/rad), chosen by measurement (the guide, chapter *Dynamic mode*).
pub const DEFAULT_KP: f64 = 2000.0;
/// Default PD damping (N m s/rad), chosen by measurement (the guide, chapter *Dynamic mode*).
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
                "feedback",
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

/// The reference a controller tracks over one physics step (URDF convention).
#[derive(Debug, Clone, Copy)]
#[non_exhaustive]
pub struct Reference<'a> {
    /// Desired angles (rad).
    pub q: &'a [f64],
    /// Desired velocities (rad/s).
    pub qd: &'a [f64],
    /// Desired accelerations (rad/s²), the policy's.
    pub acc: &'a [f64],
}

impl<'a> Reference<'a> {
    /// The desired angles, velocities and accelerations of one step.
    pub fn new(q: &'a [f64], qd: &'a [f64], acc: &'a [f64]) -> Self {
        Reference { q, qd, acc }
    }
}

/// The computed-torque law of [`Controller::ComputedTorque`] with its
/// one-step observer of model mismatch: the state it keeps from one physics
/// step to the next. All slices are per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct ComputedTorque {
    gravity_compensation: bool,
    feedback: f64,
    /// Angles, velocities at the end of the step, commanded accelerations
    /// (plane convention).
    scratch: Vec<f64>,
    /// The estimate of the acceleration rapier adds to the model's (plane
    /// convention), from the previous physics step.
    mismatch: Vec<f64>,
    /// The acceleration the model predicted for the last physics step;
    /// empty when that step gives no usable estimate (saturated torque,
    /// a joint near a limit, a singular model).
    predicted: Vec<f64>,
    /// The velocities (plane convention) the last physics step started from.
    start_velocity: Vec<f64>,
    /// Buffers of the prediction under uncompensated gravity, allocated once.
    fall: FallScratch,
}

/// What predicting the fall under gravity needs (`M(q)⁻¹ g(q)`), allocated
/// once per controller: nothing is allocated per physics step.
#[derive(Debug, Clone, PartialEq, Default)]
struct FallScratch {
    /// Zero velocities and accelerations.
    zero: Vec<f64>,
    /// The gravity torques, then the fall acceleration.
    g: Vec<f64>,
    /// The mass matrix (row-major), then its LU factors.
    mass: Vec<f64>,
    /// A unit acceleration.
    unit: Vec<f64>,
    /// One column of the mass matrix.
    column: Vec<f64>,
    /// The LU's row swaps.
    swaps: Vec<(usize, usize)>,
}

impl FallScratch {
    fn new(n: usize) -> Self {
        Self {
            zero: vec![0.0; n],
            g: vec![0.0; n],
            mass: vec![0.0; n * n],
            unit: vec![0.0; n],
            column: vec![0.0; n],
            swaps: Vec::with_capacity(n),
        }
    }

    /// The acceleration `M(q)⁻¹ g(q)` gravity gives the chain at rest at
    /// plane angles `angles`, in `self.g`; `false` when the model is
    /// singular (or a slice is mis-sized).
    fn fall(&mut self, morphology: &Morphology, angles: &[f64], gravity: [f64; 2]) -> bool {
        let n = morphology.dofs();
        let ok = inverse_dynamics(morphology, angles, &self.zero, &self.zero, gravity, &mut self.g).is_ok()
            && fill_mass_matrix(
                morphology,
                angles,
                &self.zero,
                &mut self.unit,
                &mut self.column,
                &mut self.mass,
            )
            .is_ok();
        ok && lu_solve_in_place(&mut self.mass, n, &mut self.g, &mut self.swaps)
    }
}

/// Solves `A x = b` in place (`a` row-major `n x n`, overwritten by its LU
/// factors; `b` becomes `x`) by Gaussian elimination with partial pivoting,
/// operation for operation what nalgebra's `DMatrix::lu().solve()` does (so
/// the same numbers bit for bit, tested), without allocating. `false` when
/// `A` is singular.
fn lu_solve_in_place(a: &mut [f64], n: usize, b: &mut [f64], swaps: &mut Vec<(usize, usize)>) -> bool {
    if a.len() != n * n || b.len() != n {
        return false;
    }
    swaps.clear();
    for i in 0..n {
        // The first entry of largest magnitude on or below the diagonal.
        let (mut piv, mut max) = (i, a[i * n + i].abs());
        for r in i + 1..n {
            let v = a[r * n + i].abs();
            if v > max {
                (piv, max) = (r, v);
            }
        }
        let diag = a[piv * n + i];
        if diag == 0.0 {
            continue;
        }
        if piv != i {
            swaps.push((i, piv));
            for c in 0..n {
                a.swap(i * n + c, piv * n + c);
            }
        }
        let inv_diag = 1.0 / diag;
        for r in i + 1..n {
            a[r * n + i] *= inv_diag;
        }
        for k in i + 1..n {
            let p = a[i * n + k];
            for r in i + 1..n {
                a[r * n + k] += -p * a[r * n + i];
            }
        }
    }
    for &(i, piv) in swaps.iter() {
        b.swap(i, piv);
    }
    // Unit lower triangle, forwards.
    for i in 0..n.saturating_sub(1) {
        let coeff = b[i];
        for r in i + 1..n {
            b[r] += -coeff * a[r * n + i];
        }
    }
    // Upper triangle, backwards.
    for i in (0..n).rev() {
        let diag = a[i * n + i];
        if diag == 0.0 {
            return false;
        }
        let coeff = b[i] / diag;
        b[i] = coeff;
        for r in 0..i {
            b[r] += -coeff * a[r * n + i];
        }
    }
    true
}

impl ComputedTorque {
    /// The law for an arm of `dofs` joints, with the parameters of
    /// [`Controller::ComputedTorque`].
    pub fn new(gravity_compensation: bool, feedback: f64, dofs: usize) -> Self {
        Self {
            gravity_compensation,
            feedback,
            scratch: vec![0.0; 3 * dofs],
            mismatch: vec![0.0; dofs],
            predicted: Vec::with_capacity(dofs),
            start_velocity: vec![0.0; dofs],
            fall: FallScratch::new(dofs),
        }
    }

    /// Forgets the observer's estimate (a new movement starts at rest).
    pub fn reset(&mut self) {
        self.mismatch.fill(0.0);
        self.predicted.clear();
    }

    /// The torques (URDF convention) for the physics step of length `h`
    /// that starts at `(q, qd)`, tracking `reference`:
    /// `τ = M(q) a + c(q, q̇⁺) + D q̇⁺ (+ g(q))` with
    /// `a = acc + ω² (q_ref − q) + 2ω (qd_ref − qd) − δ`, `ω h = feedback`,
    /// `q̇⁺ = q̇ + h a`, clamped to `effort`. `realised` holds the plane
    /// velocities rapier reached at the end of the previous physics step
    /// (`None` when a contact makes them useless), from which the observer
    /// updates `δ`. `gravity` is the world's (plane frame); it is
    /// compensated only on request, otherwise it is part of the prediction.
    /// The controller (made for [`ComputedTorque::new`]'s `dofs`) and every
    /// slice have one value per joint of `morphology`, or an error.
    #[allow(clippy::too_many_arguments)]
    pub fn torques(
        &mut self,
        morphology: &Morphology,
        gravity: [f64; 2],
        effort: &[f64],
        realised: Option<&[f64]>,
        (q, qd): (&[f64], &[f64]),
        reference: &Reference<'_>,
        h: f64,
        out: &mut [f64],
    ) -> Result<(), ParameterError> {
        let n = morphology.dofs();
        for (what, len) in [
            ("controller", self.mismatch.len()),
            ("effort", effort.len()),
            ("realised", realised.map_or(n, <[f64]>::len)),
            ("angles", q.len()),
            ("velocities", qd.len()),
            ("reference_angles", reference.q.len()),
            ("reference_velocities", reference.qd.len()),
            ("reference_accelerations", reference.acc.len()),
            ("out", out.len()),
        ] {
            one_per_joint(what, len, n)?;
        }
        self.torques_unchecked(morphology, gravity, effort, realised, (q, qd), reference, h, out);
        Ok(())
    }

    /// [`ComputedTorque::torques`] with every length checked by the caller.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn torques_unchecked(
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
        self.observe(realised, h);
        let compensated = if self.gravity_compensation {
            gravity
        } else {
            [0.0, 0.0]
        };
        let w = self.feedback / h;
        let (kp, kd) = (w * w, 2.0 * w);
        let (angles, rest) = self.scratch.split_at_mut(n);
        let (vel, rest) = rest.split_at_mut(n);
        let (a, _) = rest.split_at_mut(n);
        for i in 0..n {
            let s = morphology.joints[i].sign;
            let commanded = s
                * (reference.acc[i] + kp * (reference.q[i] - q[i]) + kd * (reference.qd[i] - qd[i]))
                - self.mismatch[i];
            angles[i] = s * q[i];
            vel[i] = s * qd[i] + h * commanded;
            a[i] = commanded;
        }
        if inverse_dynamics(morphology, angles, vel, a, compensated, out).is_err() {
            // Only a caller's mis-sized `out` gets here: no torque, no estimate.
            out.fill(0.0);
            self.predicted.clear();
            return;
        }
        let mut usable = true;
        for i in 0..n {
            let j = &morphology.joints[i];
            let tau = out[i] + j.damping * vel[i];
            let e = effort[i];
            usable &= tau.abs() <= e;
            // Within 0.05 rad of a position limit the limit may push back.
            usable &= j.continuous || (q[i] > j.lower + 0.05 && q[i] < j.upper - 0.05);
            out[i] = j.sign * tau.clamp(-e, e);
        }
        self.predicted.clear();
        if usable {
            // What the model predicts for this step: the commanded
            // acceleration, plus gravity's if it is not compensated.
            self.predicted.extend_from_slice(a);
            if gravity != [0.0, 0.0] && !self.gravity_compensation {
                if self.fall.fall(morphology, angles, gravity) {
                    for (p, f) in self.predicted.iter_mut().zip(&self.fall.g) {
                        *p -= f;
                    }
                } else {
                    self.predicted.clear();
                }
            }
            for ((v, j), &x) in self.start_velocity.iter_mut().zip(&morphology.joints).zip(qd) {
                *v = j.sign * x;
            }
        }
    }

    /// Updates the mismatch estimate from the last physics step, if usable.
    fn observe(&mut self, realised: Option<&[f64]>, h: f64) {
        match realised {
            Some(v) if !self.predicted.is_empty() => {
                for (((m, &v), &start), &predicted) in self
                    .mismatch
                    .iter_mut()
                    .zip(v)
                    .zip(&self.start_velocity)
                    .zip(&self.predicted)
                {
                    *m = (v - start) / h - predicted;
                }
            }
            _ => self.mismatch.fill(0.0),
        }
    }
}
