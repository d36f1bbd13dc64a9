//! Gaussian-basis joint-acceleration policies ([the model](crate::guide::presets#the-model-as-the-paper-states-it)).
//!
//! The acceleration of joint `m` at time `t` is `qdd[m, t] = g_t · theta_m`,
//! with `B` basis functions per joint. The policy parameters of one arm are
//! stored joint after joint: `theta = [theta_1 (B values), theta_2, ...]`.
//! Angles and velocities start at zero and are integrated with semi-implicit
//! Euler: `qd_t = qd_{t-1} + dt qdd_t`, `q_t = q_{t-1} + dt qd_t`.

use nalgebra::DMatrix;

use crate::error::{ParameterError, positive};
use crate::learn::trajectory::Trajectory;

/// The paper's movement duration `T` (s).
pub const DEFAULT_DURATION: f64 = 0.5;
/// How long the paper's rollouts are executed (s).
pub const DEFAULT_HORIZON: f64 = 0.6;
/// The paper's integration step (s).
pub const DEFAULT_DT: f64 = 0.02;
/// Basis functions per joint in the paper.
pub const DEFAULT_N_BASIS: usize = 5;
/// The paper's basis width `w` (s).
pub const DEFAULT_WIDTH: f64 = 0.05;

/// When the movement happens: its duration, how long it is executed, the step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct Timing {
    /// Movement duration `T` (s): the basis centres span `[0, T]` by default. Paper: 0.5.
    pub duration: f64,
    /// How long the rollout is executed (s). Paper: 0.6.
    pub horizon: f64,
    /// Integration step (s). Paper: 0.02.
    pub dt: f64,
}

impl Default for Timing {
    fn default() -> Self {
        Self {
            duration: DEFAULT_DURATION,
            horizon: DEFAULT_HORIZON,
            dt: DEFAULT_DT,
        }
    }
}

impl Timing {
    /// Number of time steps, `t = 0, dt, ..., horizon`: 31 for the paper.
    pub fn n_steps(&self) -> usize {
        ((self.horizon / self.dt).round() as usize).saturating_add(1)
    }

    /// Index of the time step closest to `t`.
    pub(crate) fn step_at(&self, t: f64) -> usize {
        ((t / self.dt).round() as usize).min(self.n_steps() - 1)
    }

    /// Checks that all times are positive and give at least two steps.
    pub fn validate(&self) -> Result<(), ParameterError> {
        positive("duration", self.duration)?;
        positive("horizon", self.horizon)?;
        positive("dt", self.dt)?;
        if self.horizon / self.dt > 1e6 {
            return Err(ParameterError::new(
                "dt",
                self.dt,
                "gives more than a million time steps; use a larger step",
            ));
        }
        if self.dt > self.horizon || self.n_steps() < 2 {
            return Err(ParameterError::new("dt", self.dt, "must be at most the horizon"));
        }
        Ok(())
    }
}

/// The formula of one basis function.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum BasisShape {
    /// `exp(-(t - c)^2 / w^2)`, as written in the paper.
    Paper,
    /// `exp(-0.5 (t - c)^2 / w^2)`, as in the authors' 2013 code.
    Gaussian,
}

/// The basis functions of every joint.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct BasisConfig {
    /// Number of basis functions per joint, `B`. Paper: 5.
    pub n_basis: usize,
    /// Width `w` (s). Paper: 0.05; 2013 code: 0.04.
    pub width: f64,
    /// First and last centre (s); the others are equidistant in between.
    /// `None`: `[0, T]` (the paper). 2013 code: `(0.16, 0.34)`.
    pub centres: Option<(f64, f64)>,
    /// Divide by the sum of all basis functions at each time (paper: yes;
    /// 2013 code: no).
    pub normalised: bool,
    /// The formula.
    pub shape: BasisShape,
}

impl Default for BasisConfig {
    fn default() -> Self {
        Self {
            n_basis: DEFAULT_N_BASIS,
            width: DEFAULT_WIDTH,
            centres: None,
            normalised: true,
            shape: BasisShape::Paper,
        }
    }
}

/// Timing and basis together: everything that defines the policy class.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct PolicyConfig {
    /// Time steps.
    pub timing: Timing,
    /// Basis functions.
    pub basis: BasisConfig,
}

impl PolicyConfig {
    /// The policy class of `timing` and `basis`.
    pub fn new(timing: Timing, basis: BasisConfig) -> Self {
        Self { timing, basis }
    }
}

/// The policy class for an arm with a given number of joints: evaluates
/// accelerations and integrates them into a [`Trajectory`].
#[derive(Debug, Clone)]
pub struct Policy {
    config: PolicyConfig,
    dofs: usize,
    centres: Vec<f64>,
    /// `n_steps x B`: row `t` is `g_t`.
    basis: DMatrix<f64>,
    /// The same, row-major, for the rollout's inner loop.
    rows: Vec<f64>,
}

impl Policy {
    /// Builds the basis for `dofs` joints.
    pub fn new(config: PolicyConfig, dofs: usize) -> Result<Self, ParameterError> {
        config.timing.validate()?;
        let b = config.basis;
        if b.n_basis == 0 || b.n_basis > 1000 {
            return Err(ParameterError::new(
                "n_basis",
                b.n_basis,
                "must be between 1 and 1000",
            ));
        }
        if config.timing.n_steps().saturating_mul(b.n_basis) > 10_000_000 {
            return Err(ParameterError::new(
                "n_basis",
                format!("{} (x {} time steps)", b.n_basis, config.timing.n_steps()),
                "time steps x basis functions must be at most 10 million: use fewer basis functions or a larger dt",
            ));
        }
        if dofs == 0 {
            return Err(ParameterError::new(
                "dofs",
                dofs,
                "the arm needs at least one joint",
            ));
        }
        if config.timing.n_steps().max(1).saturating_mul(dofs) > 10_000_000 {
            return Err(ParameterError::new(
                "dofs",
                format!("{dofs} (x {} time steps)", config.timing.n_steps()),
                "time steps x joints must be at most 10 million: a trajectory keeps every step of every joint",
            ));
        }
        positive("width", b.width)?;
        let (first, last) = b.centres.unwrap_or((0.0, config.timing.duration));
        if !first.is_finite() || !last.is_finite() || first > last {
            return Err(ParameterError::new(
                "centres",
                format!("{first}..{last}"),
                "must be finite with first <= last",
            ));
        }
        let centres: Vec<f64> = if b.n_basis == 1 {
            vec![(first + last) / 2.0]
        } else {
            (0..b.n_basis)
                .map(|i| first + (last - first) * i as f64 / (b.n_basis - 1) as f64)
                .collect()
        };
        let n = config.timing.n_steps();
        let factor = match b.shape {
            BasisShape::Paper => 1.0,
            BasisShape::Gaussian => 0.5,
        };
        let mut basis = DMatrix::zeros(n, b.n_basis);
        for step in 0..n {
            let t = step as f64 * config.timing.dt;
            for (j, c) in centres.iter().enumerate() {
                basis[(step, j)] = (-factor * (t - c).powi(2) / (b.width * b.width)).exp();
            }
            if b.normalised {
                let sum: f64 = basis.row(step).sum();
                if sum > 0.0 {
                    basis.row_mut(step).unscale_mut(sum);
                }
            }
        }
        let rows = (0..n)
            .flat_map(|t| basis.row(t).iter().copied().collect::<Vec<_>>())
            .collect();
        Ok(Self {
            config,
            dofs,
            centres,
            basis,
            rows,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PolicyConfig {
        &self.config
    }

    /// Number of joints.
    pub fn dofs(&self) -> usize {
        self.dofs
    }

    /// Basis functions per joint, `B`.
    pub fn n_basis(&self) -> usize {
        self.config.basis.n_basis
    }

    /// Total number of parameters, `dofs * B`.
    pub fn n_params(&self) -> usize {
        self.dofs * self.n_basis()
    }

    /// Number of time steps.
    pub fn n_steps(&self) -> usize {
        self.basis.nrows()
    }

    /// The basis centres (s).
    pub fn centres(&self) -> &[f64] {
        &self.centres
    }

    /// The basis activations: row `t` is `g_t` (normalised if configured).
    pub fn basis(&self) -> &DMatrix<f64> {
        &self.basis
    }

    /// The basis activations row-major: `B` values per time step.
    pub(crate) fn basis_rows(&self) -> &[f64] {
        &self.rows
    }

    /// The time of step `i`.
    pub fn time(&self, step: usize) -> f64 {
        step as f64 * self.config.timing.dt
    }

    /// Executes parameters `theta`: the accelerations `g_t · theta_m` of every
    /// joint at every step, integrated into velocities and angles.
    pub fn rollout(&self, theta: &[f64]) -> Result<Trajectory, ParameterError> {
        self.check(theta)?;
        let mut traj = Trajectory::zeros(self.n_steps(), self.dofs, self.config.timing.dt);
        self.integrate_into(theta, &mut traj);
        Ok(traj)
    }

    /// Checks that `theta` has [`Policy::n_params`] entries.
    pub fn check(&self, theta: &[f64]) -> Result<(), ParameterError> {
        if theta.len() == self.n_params() {
            Ok(())
        } else {
            Err(ParameterError::new(
                "theta",
                format!("{} parameters", theta.len()),
                "needs dofs x B parameters, one block of basis weights per joint",
            ))
        }
    }

    /// [`Policy::rollout`] into an existing trajectory (resized as needed),
    /// for hot loops: no allocation once `traj` has the size.
    pub fn rollout_into(&self, theta: &[f64], traj: &mut Trajectory) -> Result<(), ParameterError> {
        self.check(theta)?;
        self.integrate_into(theta, traj);
        Ok(())
    }

    /// [`Policy::rollout_into`] without the check, for the rollouts (whose
    /// `theta` has the policy's size). Panics if `theta` is shorter.
    pub(crate) fn integrate_into(&self, theta: &[f64], traj: &mut Trajectory) {
        let (n, m, nb) = (self.n_steps(), self.dofs, self.n_basis());
        traj.resize(n, m, self.config.timing.dt);
        let dt = self.config.timing.dt;
        for joint in 0..m {
            let w = &theta[joint * nb..(joint + 1) * nb];
            let (mut q, mut qd) = (0.0, 0.0);
            for (step, g) in self.rows.chunks_exact(nb).enumerate() {
                let acc: f64 = g.iter().zip(w).map(|(a, b)| a * b).sum();
                if step > 0 {
                    qd += dt * acc;
                    q += dt * qd;
                }
                let k = step * m + joint;
                traj.qdd[k] = acc;
                traj.qd[k] = qd;
                traj.q[k] = q;
            }
        }
    }
}
