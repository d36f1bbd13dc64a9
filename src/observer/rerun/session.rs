//! Logging one learning session: the arm's movement of every update, the
//! rollouts, the exploration and the costs.
//!
//! This file holds [`RerunObserver`], its static styles and the timelines;
//! what it draws of every update is in `poses.rs` (the arm, the rollouts,
//! the ghost), `shapes.rs` (the URDF shapes and the obstacles) and
//! `curves.rs` (the exploration and cost series).
//!
//! # Timelines: how to play any update's movement
//!
//! * `update` (a sequence, 1 to N, and N + 1 for the learned movement after
//!   the last update): every curve, and the arm *at the terminal time t_N*
//!   of the update's mean movement, with its stroboscopic poses, its path
//!   and the end points of the K rollouts. Scrubbing it shows learning; its
//!   end (where the viewer opens) is the learned movement with the hand on
//!   the target.
//! * `movements` (seconds): update u's movement plays from `u × P` to
//!   `u × P + 0.6` s, with `P` = [`movement_period`] (1 s for the paper's
//!   0.6 s movements), the rollouts' hands moving with it. To play update
//!   9's movement, put the time cursor at 9 s on this timeline and press
//!   play; it holds for the rest of the second, then update 10's plays. The
//!   curves are on this timeline too (update u at u × P s), so no view is
//!   ever empty. Poses after t_N are drawn faded: the cost does not see them.

use rerun::{Color, LineStrips3D, Points3D, Radius, RecordingStream, SeriesLines};

use crate::error::{Error, ObserverError};
use crate::learn::{Cost, DynamicRollout, Policy, Trajectory};
use crate::model::Morphology;
use crate::optim::{Flow, Observer, UpdateState};
use crate::output::palette::{COST_PARTS, NEUTRAL, ROLLOUT, Rgb, joint_colour};
use crate::sim::{Arm, DynamicArm};
use crate::study::{Mode, Session};

/// The timeline of updates (sequence, from 1; the learned movement after the
/// last update is logged at `updates + 1`).
pub const UPDATE_TIMELINE: &str = "update";

/// The timeline on which every update's movement plays (seconds): update
/// `u` from `u × movement_period` on.
pub const MOVEMENT_TIMELINE: &str = "movements";

/// The seconds between the starts of two updates' movements on the
/// [`MOVEMENT_TIMELINE`]: the movement's duration plus at least a quarter
/// second, rounded up to whole seconds (1 s for 0.6 s movements).
pub fn movement_period(duration: f64) -> f64 {
    (duration + 0.25).ceil().max(1.0)
}

/// The gravity arrow of an arm of reach `radius` feeling `gravity` (plane
/// frame, m/s²): from a point up and left of the base, a fifth of the reach
/// long, pointing where gravity pulls. `None` without gravity.
pub(crate) fn gravity_arrow(gravity: [f64; 2], radius: f64) -> Option<rerun::Arrows3D> {
    let g = gravity[0].hypot(gravity[1]);
    if !(g.is_finite() && g > 0.0) {
        return None;
    }
    let length = 0.2 * radius;
    let origin = [-0.85 * radius, 0.85 * radius];
    let vector = [gravity[0] / g * length, gravity[1] / g * length];
    Some(
        rerun::Arrows3D::from_vectors([xyz(vector)])
            .with_origins([xyz(origin)])
            .with_colors([colour(NEUTRAL, 255)])
            .with_labels([format!("gravity {g:.2} m/s²")]),
    )
}

/// A palette colour with `alpha`.
pub(crate) fn colour(c: Rgb, alpha: u8) -> Color {
    Color::from_unmultiplied_rgba(c.0, c.1, c.2, alpha)
}

pub(crate) fn join(prefix: &str, path: &str) -> String {
    if prefix.is_empty() {
        path.to_string()
    } else {
        format!("{prefix}/{path}")
    }
}

pub(super) fn xyz(p: [f64; 2]) -> [f32; 3] {
    [p[0] as f32, p[1] as f32, 0.0]
}

/// The series style of joint `m` of `morphology`: its palette colour, its
/// URDF name.
pub(crate) fn joint_style(morphology: &Morphology, m: usize) -> SeriesLines {
    SeriesLines::new()
        .with_colors([colour(joint_colour(m), 255)])
        .with_names([morphology.joints[m].name.as_str()])
        .with_widths([2.0])
}

/// The parts of the cost as logged: name, colour.
pub(crate) const COST_SERIES: [(&str, Rgb); 5] = [
    ("total", NEUTRAL),
    ("reach", COST_PARTS[0]),
    ("comfort", COST_PARTS[1]),
    ("acceleration", COST_PARTS[2]),
    ("collision", COST_PARTS[3]),
];

/// Logs a session to rerun: plug into [`Session::run`].
///
/// The entities (under the observer's prefix):
///
/// | entity | what |
/// |---|---|
/// | `arm/target`, `arm/reach` | the target; the reach circle (static) |
/// | `arm/links`, `arm/joints` | the stick figure of the mean movement, each link in its joint's colour |
/// | `arm/body/link_M/shape_K` | link M's URDF shapes (static) under a pose that moves with the link |
/// | `arm/base/shape_K` | the fixed base's URDF shapes (static) |
/// | `arm/strobe` | stroboscopic poses of the mean movement up to t_N, fading in |
/// | `arm/path` | the hand's path up to t_N, and faded after it |
/// | `arm/rollouts`, `arm/rollout_hands` | the K rollouts' hand paths, and their hands |
/// | `arm/desired/links`, `arm/desired/path` | dynamic mode: the policy's desired movement (a faint ghost) |
/// | `arm/obstacles` | dynamic mode: the obstacles (static) |
/// | `exploration/lambda/joint_M`, `exploration/relative/joint_M`, `exploration/total` | `lambda_M`, `lambda_M / Σ lambda`, `Σ lambda` |
/// | `exploration/log10/joint_M` | `log₁₀ lambda_M` (what the plot shows: the floor 0.05 and a peak of 100 both readable) |
/// | `cost/{total,reach,comfort,acceleration,collision}`, `cost/log10/...` | the cost of the mean and its parts, and their log₁₀ (what the plot shows) |
///
/// The stroboscopic poses are about ten postures up to t_N, evenly spaced
/// in time. See the module documentation for the timelines.
pub struct RerunObserver<'a> {
    pub(super) rec: RecordingStream,
    pub(super) arm: Arm,
    /// In dynamic mode: the simulation, to log what rapier did.
    pub(super) dynamic: Option<DynamicRollout<'a>>,
    pub(super) policy: &'a Policy,
    target: [f64; 2],
    prefix: String,
    pub(super) terminal: usize,
    pub(super) period: f64,
    pub(super) strobe_every: usize,
    pub(super) rollouts: bool,
    pub(super) trajectory: Trajectory,
}

impl<'a> RerunObserver<'a> {
    /// An observer logging `session` under `prefix` (`""` for the root) to
    /// `rec`; it poses its own copy of the session's arm (in dynamic mode,
    /// its own simulation of it).
    pub fn new(rec: &RecordingStream, session: &'a Session<'_>, prefix: &str) -> Result<Self, Error> {
        let policy = session.policy();
        let config = session.config();
        let terminal = config.cost.terminal.step(&config.policy.timing);
        let dynamic = match &config.mode {
            Mode::Kinematic => None,
            Mode::Dynamic(d) => Some(DynamicRollout::new(
                DynamicArm::new(session.morphology(), d)?,
                policy,
                session.task(),
            )?),
        };
        let duration = policy.time(policy.n_steps().saturating_sub(1));
        Ok(Self {
            rec: rec.clone(),
            arm: Arm::new(session.morphology())?,
            dynamic,
            policy,
            target: session.task().target,
            prefix: prefix.trim_end_matches('/').to_string(),
            terminal,
            period: movement_period(duration),
            strobe_every: (terminal / 10).max(1),
            rollouts: true,
            trajectory: Trajectory::default(),
        })
    }

    /// Whether to draw the K exploratory rollouts (default: yes).
    pub fn with_rollouts(mut self, rollouts: bool) -> Self {
        self.rollouts = rollouts;
        self
    }

    pub(super) fn morphology(&self) -> &Morphology {
        self.arm.morphology()
    }

    pub(super) fn path(&self, rest: &str) -> String {
        join(&self.prefix, rest)
    }

    /// Logging failures (a full disk, a closed viewer) must not stop
    /// learning: rerun itself reports them on stderr once.
    pub(super) fn log(&self, path: &str, what: &impl rerun::AsComponents) {
        let _ = self.rec.log(self.path(path), what);
    }

    pub(super) fn log_static(&self, path: &str, what: &impl rerun::AsComponents) {
        let _ = self.rec.log_static(self.path(path), what);
    }

    fn styles(&self) {
        let morphology = self.morphology().clone();
        let dofs = morphology.dofs();
        for m in 0..dofs {
            let style = joint_style(&morphology, m);
            self.log_static(&format!("exploration/lambda/joint_{}", m + 1), &style);
            self.log_static(&format!("exploration/relative/joint_{}", m + 1), &style);
            let log_style = style.with_names([format!("log₁₀ λ {}", morphology.joints[m].name)]);
            self.log_static(&format!("exploration/log10/joint_{}", m + 1), &log_style);
        }
        let total = SeriesLines::new()
            .with_colors([colour(NEUTRAL, 255)])
            .with_names(["Σ λ"])
            .with_widths([2.0]);
        self.log_static("exploration/total", &total);
        for (name, c) in COST_SERIES {
            let style = SeriesLines::new()
                .with_colors([colour(c, 255)])
                .with_names([name])
                .with_widths([2.0]);
            self.log_static(&format!("cost/{name}"), &style);
            let log_style = SeriesLines::new()
                .with_colors([colour(c, 255)])
                .with_names([format!("log₁₀ {name}")])
                .with_widths([2.0]);
            self.log_static(&format!("cost/log10/{name}"), &log_style);
        }
        let target = Points3D::new([xyz(self.target)])
            .with_colors([colour(NEUTRAL, 255)])
            .with_radii([Radius::new_ui_points(6.0)])
            .with_labels(["target"]);
        self.log_static("arm/target", &target);
        let reach = morphology.total_length();
        let circle: Vec<[f32; 3]> = (0..=128)
            .map(|i| {
                let a = i as f64 / 128.0 * std::f64::consts::TAU;
                xyz([reach * a.cos(), reach * a.sin()])
            })
            .collect();
        self.log_static(
            "arm/reach",
            &LineStrips3D::new([circle])
                .with_colors([colour(NEUTRAL, 90)])
                .with_radii([Radius::new_ui_points(0.75)]),
        );
        // Sizes (and the rollouts' and ghost's colours) never change: static,
        // so that the rows of every step carry positions (and link colours) only.
        self.log_static(
            "arm/links",
            &LineStrips3D::update_fields().with_radii([Radius::new_ui_points(2.5)]),
        );
        self.log_static(
            "arm/joints",
            &Points3D::update_fields().with_radii([Radius::new_ui_points(4.0)]),
        );
        self.log_static(
            "arm/rollout_hands",
            &Points3D::update_fields()
                .with_radii([Radius::new_ui_points(3.0)])
                .with_colors([colour(ROLLOUT, 230)]),
        );
        if self.dynamic.is_some() {
            self.log_static(
                "arm/desired/links",
                &LineStrips3D::update_fields()
                    .with_radii([Radius::new_ui_points(1.5)])
                    .with_colors([colour(NEUTRAL, 110)]),
            );
        }
        for (k, shape) in morphology.base_shapes.iter().enumerate() {
            self.log_shape(&format!("arm/base/shape_{}", k + 1), shape, NEUTRAL);
        }
        for (m, link) in morphology.links.iter().enumerate() {
            for (k, shape) in link.shapes.iter().enumerate() {
                self.log_shape(
                    &format!("arm/body/link_{}/shape_{}", m + 1, k + 1),
                    shape,
                    joint_colour(m),
                );
            }
        }
        if let Some(d) = &self.dynamic {
            self.log_obstacles(&d.arm().config().obstacles);
            if let Some(arrow) = gravity_arrow(d.arm().gravity(), reach) {
                self.log_static("arm/gravity", &arrow);
            }
        }
    }

    /// Puts the stream's time at update `update`: `update` on its timeline,
    /// and the movement's start (or `t` into it) on the movement timeline.
    pub(super) fn at_update(&self, update: usize, t: f64) {
        self.rec.set_time_sequence(UPDATE_TIMELINE, update as i64);
        self.rec
            .set_duration_secs(MOVEMENT_TIMELINE, update as f64 * self.period + t);
    }
}

impl Observer<Cost> for RerunObserver<'_> {
    fn observe_init(&mut self, _state: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.styles();
        Ok(Flow::Continue)
    }

    fn observe_update(&mut self, state: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.log_state(state.update, state);
        Ok(Flow::Continue)
    }

    fn observe_final(&mut self, state: &UpdateState<'_, Cost>) -> Result<(), ObserverError> {
        self.log_state(state.update, state);
        Ok(())
    }
}
