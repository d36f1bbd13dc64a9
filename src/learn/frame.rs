//! The task frame: where an arm's targets lie ([`TaskFrame`]), and a
//! target with its frame ([`Target`]).

use std::str::FromStr;

use crate::error::ParameterError;
use crate::learn::task::paper_targets;
use crate::model::Morphology;

/// `learn`'s target when none is given, in the task frame: (0, 0.85), a
/// quarter turn from the rest direction at 0.85 of the reach.
pub const DEFAULT_TARGET: [f64; 2] = [0.0, 0.85];

/// Targets closer than this to the arm's rest line (degrees) are warned
/// about: the straight arm starts at a pose where no joint's turn changes
/// the distance to them at first order.
pub const REST_LINE_MARGIN_DEGREES: f64 = 5.0;

/// An arm's task frame.
///
/// The paper's arm rests along +x, and its 20 targets lie in the quadrant
/// beside that direction, so every target needs the shoulder to turn. An
/// arm that rests another way (a robot standing upright rests along +y)
/// gets the same task in its own frame: origin at the first joint, x along
/// the rest direction (the chain at its rest angles, all zero), y the
/// counter-clockwise perpendicular in the plane, lengths in units of the
/// reach ([`Morphology::total_length`]). For an arm that rests along +x
/// (the paper's arms, every generated chain) the task frame is the plane's
/// scaled by the reach, and its targets are exactly those of the paper's
/// grid times the reach.
///
/// ```
/// use pdff::learn::TaskFrame;
/// use pdff::model::Morphology;
///
/// // An arm of reach 2 whose first link points straight up (+y).
/// let mut arm = Morphology::planar_chain("upright", &[1.2, 0.8])?;
/// arm = arm.with_link(0, |l| l.rest_angle = std::f64::consts::FRAC_PI_2)?;
/// let frame = TaskFrame::of(&arm);
/// // One reach along the rest direction is the straight arm's tip...
/// let [x, y] = frame.place([1.0, 0.0]);
/// assert!(x.abs() < 1e-12 && (y - 2.0).abs() < 1e-12);
/// // ...and the task's y axis is a quarter turn further, towards -x.
/// let [x, y] = frame.place([0.0, 0.5]);
/// assert!((x + 1.0).abs() < 1e-12 && y.abs() < 1e-12);
/// # Ok::<(), pdff::error::MorphologyError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct TaskFrame {
    /// The first joint, in plane coordinates (the plane's origin).
    pub origin: [f64; 2],
    /// The rest direction: a unit vector in the plane.
    pub x_axis: [f64; 2],
    /// The unit of lengths: the arm's reach (m).
    pub reach: f64,
}

impl TaskFrame {
    /// The task frame of `morphology`: x along the direction from the first
    /// joint to the tip at the rest angles (all zero), or along the first
    /// link when the rest pose folds the tip back onto the first joint.
    pub fn of(morphology: &Morphology) -> Self {
        let reach = morphology.total_length();
        let rest = vec![0.0; morphology.dofs()];
        let tip = morphology.end_effector_unchecked(&rest);
        let direction = if tip[0].hypot(tip[1]) > 1e-9 * reach {
            tip
        } else {
            morphology.first_link_end_unchecked(&rest)
        };
        let norm = direction[0].hypot(direction[1]);
        let x_axis = if norm > 0.0 && norm.is_finite() {
            // A component below 1e-15 is the rounding of a right angle
            // (cos π/2): it is zero, so that an upright arm's targets have no
            // 1e-17 in their coordinates.
            match [direction[0] / norm, direction[1] / norm] {
                [c, s] if c.abs() < 1e-15 => [0.0, s.signum()],
                [c, s] if s.abs() < 1e-15 => [c.signum(), 0.0],
                axis => axis,
            }
        } else {
            [1.0, 0.0]
        };
        Self {
            origin: [0.0, 0.0],
            x_axis,
            reach,
        }
    }

    /// The y axis: the x axis turned a quarter counter-clockwise.
    pub fn y_axis(&self) -> [f64; 2] {
        [-self.x_axis[1], self.x_axis[0]]
    }

    /// Plane coordinates (m) of the point `task` (in units of the reach,
    /// along the rest direction and its perpendicular). For a frame along
    /// +x this is `task` times the reach, bit for bit.
    pub fn place(&self, task: [f64; 2]) -> [f64; 2] {
        let (u, v) = (task[0] * self.reach, task[1] * self.reach);
        let [c, s] = self.x_axis;
        [self.origin[0] + (u * c - v * s), self.origin[1] + (u * s + v * c)]
    }

    /// Task coordinates of the plane point `plane`: the inverse of
    /// [`TaskFrame::place`].
    pub fn locate(&self, plane: [f64; 2]) -> [f64; 2] {
        let (dx, dy) = (plane[0] - self.origin[0], plane[1] - self.origin[1]);
        let [c, s] = self.x_axis;
        [(dx * c + dy * s) / self.reach, (-dx * s + dy * c) / self.reach]
    }

    /// The paper's 20 targets ([`paper_targets`]) in plane coordinates.
    pub fn paper_targets(&self) -> Vec<[f64; 2]> {
        paper_targets().into_iter().map(|t| self.place(t)).collect()
    }

    /// The angle (degrees, 0 to 90) between the line through the first
    /// joint along the rest direction and the direction to `plane`; `None`
    /// for a point at the first joint.
    pub fn degrees_from_rest_line(&self, plane: [f64; 2]) -> Option<f64> {
        let [u, v] = self.locate(plane);
        if u.hypot(v) <= 1e-12 || !(u.is_finite() && v.is_finite()) {
            return None;
        }
        Some(v.abs().atan2(u.abs()).to_degrees())
    }
}

/// Where a target's coordinates are given: in the arm's plane (metres) or
/// in its [`TaskFrame`] (units of the reach).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum TargetFrame {
    /// Plane coordinates, metres: what an explicit target means unless
    /// told otherwise.
    #[default]
    Plane,
    /// Task-frame coordinates: along the rest direction and its
    /// perpendicular, in units of the reach.
    Task,
}

impl TargetFrame {
    /// `plane` or `task`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "plane",
            Self::Task => "task",
        }
    }
}

impl FromStr for TargetFrame {
    type Err = ParameterError;

    /// `plane` or `task`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.trim() {
            "plane" => Ok(Self::Plane),
            "task" => Ok(Self::Task),
            other => Err(ParameterError::new("target_frame", other, "use plane or task")),
        }
    }
}

/// A target and the frame its coordinates are in.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Target {
    /// The coordinates.
    pub at: [f64; 2],
    /// Their frame.
    pub frame: TargetFrame,
}

impl Target {
    /// The target `at` in `frame`.
    pub fn new(at: [f64; 2], frame: TargetFrame) -> Self {
        Self { at, frame }
    }

    /// The target a request names: `at` in `frame`, where an explicit
    /// target's frame is the plane unless given, and without `at`
    /// [`DEFAULT_TARGET`] in `frame`, the task frame unless given (what
    /// `pdff learn --target --target-frame` and Python's `target=`,
    /// `target_frame=` mean).
    pub fn requested(at: Option<[f64; 2]>, frame: Option<TargetFrame>) -> Self {
        match at {
            Some(at) => Self::new(at, frame.unwrap_or(TargetFrame::Plane)),
            None => Self::new(DEFAULT_TARGET, frame.unwrap_or(TargetFrame::Task)),
        }
    }

    /// The target in plane coordinates (m) for the arm whose frame is
    /// `frame`.
    pub fn in_plane(&self, frame: &TaskFrame) -> [f64; 2] {
        match self.frame {
            TargetFrame::Plane => self.at,
            TargetFrame::Task => frame.place(self.at),
        }
    }
}

impl Default for Target {
    /// [`DEFAULT_TARGET`] in the task frame.
    fn default() -> Self {
        Self::new(DEFAULT_TARGET, TargetFrame::Task)
    }
}
