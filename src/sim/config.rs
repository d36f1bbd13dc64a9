//! What defines the simulated arm besides its morphology: the
//! [`DynamicsConfig`] (controller, gravity, steps, obstacles) and the
//! [`Gravity`] rule, with its projection into the arm's plane.

use crate::error::ParameterError;
use crate::model::Morphology;
use crate::sim::controller::Controller;
use crate::sim::obstacle::Obstacle;

/// Standard gravity (m/s²): the URDF world's, and `--gravity plane`'s.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Which gravity the simulated arm feels.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum Gravity {
    /// The URDF's world gravity, (0, 0, -9.81) m/s² in the root frame (z is
    /// up, ROS REP 103), projected into the arm's plane: none for an arm on
    /// a table (the paper's), all of it for an arm moving in a vertical
    /// plane. The default.
    #[default]
    World,
    /// No gravity.
    Off,
    /// 9.81 m/s² along the plane's -y, whatever the plane: an arm that lies
    /// flat in its file, stood up with +y up.
    Plane,
    /// This vector in the plane frame (m/s²).
    InPlane([f64; 2]),
}

impl Gravity {
    /// The gravity `morphology` feels, in its plane frame (m/s²).
    pub fn in_plane(&self, morphology: &Morphology) -> [f64; 2] {
        match *self {
            Gravity::World => {
                let up = morphology.info().world_up;
                // + 0.0: an arm on a table feels +0, not -0.
                [-STANDARD_GRAVITY * up[0] + 0.0, -STANDARD_GRAVITY * up[1] + 0.0]
            }
            Gravity::Off => [0.0, 0.0],
            Gravity::Plane => [0.0, -STANDARD_GRAVITY],
            Gravity::InPlane(g) => g,
        }
    }

    /// `world`, `off`, `plane` or `vector`.
    pub fn name(&self) -> &'static str {
        match self {
            Gravity::World => "world",
            Gravity::Off => "off",
            Gravity::Plane => "plane",
            Gravity::InPlane(_) => "vector",
        }
    }
}

/// Everything that defines the simulated arm besides its morphology.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct DynamicsConfig {
    /// The joint controller.
    pub controller: Controller,
    /// The gravity the arm feels: by default the URDF world's, projected
    /// into the arm's plane ([`Gravity::in_plane`]).
    pub gravity: Gravity,
    /// Physics steps per policy step (the physics step is `dt / substeps`).
    /// The controller acts at every physics step.
    pub substeps: usize,
    /// rapier's `num_solver_iterations`: the solver's internal substeps of
    /// each physics step (constraints: limits, PD motors, contacts).
    pub solver_iterations: usize,
    /// Static obstacles in the plane.
    pub obstacles: Vec<Obstacle>,
    /// Cost per second of contact between a link and an obstacle.
    pub collision_weight: f64,
}

/// Default physics substeps per policy step, chosen by measurement (the guide, chapter *Dynamic mode*).
pub const DEFAULT_SUBSTEPS: usize = 1;
/// Default solver iterations, chosen by measurement (the guide, chapter *Dynamic mode*).
pub const DEFAULT_SOLVER_ITERATIONS: usize = 1;

impl Default for DynamicsConfig {
    fn default() -> Self {
        Self {
            controller: Controller::default(),
            gravity: Gravity::World,
            substeps: DEFAULT_SUBSTEPS,
            solver_iterations: DEFAULT_SOLVER_ITERATIONS,
            obstacles: Vec::new(),
            collision_weight: 0.0,
        }
    }
}

impl DynamicsConfig {
    /// Checks every number.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.controller.validate()?;
        if let Gravity::InPlane(g) = self.gravity
            && !g.iter().all(|g| g.is_finite())
        {
            return Err(ParameterError::new("gravity", format!("{g:?}"), "must be finite"));
        }
        if self.substeps == 0 || self.substeps > 1000 {
            return Err(ParameterError::new(
                "substeps",
                self.substeps,
                "must be between 1 and 1000",
            ));
        }
        if self.solver_iterations == 0 || self.solver_iterations > 1000 {
            return Err(ParameterError::new(
                "solver_iterations",
                self.solver_iterations,
                "must be between 1 and 1000",
            ));
        }
        crate::error::non_negative("collision_weight", self.collision_weight)?;
        for o in &self.obstacles {
            o.validate()?;
        }
        Ok(())
    }
}
