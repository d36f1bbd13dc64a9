//! A movement: joint angles, velocities and accelerations over time.

/// Joint angles, velocities and accelerations over time, row-major
/// (`step * dofs + joint`).
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct Trajectory {
    /// Time step (s).
    pub dt: f64,
    /// Number of joints.
    pub dofs: usize,
    /// Angles (rad).
    pub q: Vec<f64>,
    /// Angular velocities (rad/s).
    pub qd: Vec<f64>,
    /// Angular accelerations (rad/s²).
    pub qdd: Vec<f64>,
}

impl Trajectory {
    /// A trajectory of `n_steps` steps, all zero.
    pub fn zeros(n_steps: usize, dofs: usize, dt: f64) -> Self {
        Self {
            dt,
            dofs,
            q: vec![0.0; n_steps * dofs],
            qd: vec![0.0; n_steps * dofs],
            qdd: vec![0.0; n_steps * dofs],
        }
    }

    pub(crate) fn resize(&mut self, n_steps: usize, dofs: usize, dt: f64) {
        self.dt = dt;
        self.dofs = dofs;
        for v in [&mut self.q, &mut self.qd, &mut self.qdd] {
            v.resize(n_steps * dofs, 0.0);
        }
    }

    /// Number of time steps.
    pub fn n_steps(&self) -> usize {
        self.q.len().checked_div(self.dofs).unwrap_or(0)
    }

    /// The joint angles at step `step` (empty past the last step).
    pub fn angles(&self, step: usize) -> &[f64] {
        row(&self.q, self.dofs, step)
    }

    /// The joint velocities at step `step` (empty past the last step).
    pub fn velocities(&self, step: usize) -> &[f64] {
        row(&self.qd, self.dofs, step)
    }

    /// The joint accelerations at step `step` (empty past the last step).
    pub fn accelerations(&self, step: usize) -> &[f64] {
        row(&self.qdd, self.dofs, step)
    }
}

/// Row `step` of a row-major buffer of `width` columns; empty when out of range.
fn row(values: &[f64], width: usize, step: usize) -> &[f64] {
    let start = step.saturating_mul(width);
    values.get(start..start.saturating_add(width)).unwrap_or(&[])
}
