//! Logging one learning session: the arm's movement of every update, the
//! rollouts, the exploration and the costs.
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

use rerun::{
    Color, LineStrips3D, Points3D, Radius, RecordingStream, Scalars, SeriesLines, Transform3D,
    components::FillMode,
};

use crate::error::{Error, ObserverError};
use crate::learn::{Cost, DynamicRollout, Policy, Trajectory};
use crate::model::{LinkShape, Morphology, ShapeGeometry};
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

/// The joint positions (base to tip) at every step of a movement.
type Poses = Vec<Vec<[f64; 2]>>;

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

fn xyz(p: [f64; 2]) -> [f32; 3] {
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

/// What cannot be drawn of a morphology's shapes, one line per shape
/// (meshes whose file is missing or of a kind rerun cannot read).
pub fn shape_notes(morphology: &Morphology) -> Vec<String> {
    let mut notes = Vec::new();
    let all = morphology
        .base_shapes
        .iter()
        .chain(morphology.links.iter().flat_map(|l| &l.shapes));
    for shape in all {
        if let ShapeGeometry::Mesh { filename, file, .. } = &shape.geometry {
            let why = match file {
                None if filename.starts_with("package://") => {
                    Some("package:// URIs are not resolved (no ROS tools are called)".to_string())
                }
                None => Some("the file was not found".to_string()),
                Some(path) => mesh_media_type(path)
                    .is_none()
                    .then(|| "rerun shows .stl, .obj, .glb and .gltf meshes only".to_string()),
            };
            if let Some(why) = why {
                notes.push(format!(
                    "link '{}': mesh '{filename}' is not drawn: {why}",
                    shape.urdf_link
                ));
            }
        }
    }
    notes
}

fn mesh_media_type(path: &std::path::Path) -> Option<&'static str> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    match ext.as_str() {
        "stl" => Some("model/stl"),
        "obj" => Some("model/obj"),
        "glb" => Some("model/gltf-binary"),
        "gltf" => Some("model/gltf+json"),
        _ => None,
    }
}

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
    rec: RecordingStream,
    arm: Arm,
    /// In dynamic mode: the simulation, to log what rapier did.
    dynamic: Option<DynamicRollout<'a>>,
    policy: &'a Policy,
    target: [f64; 2],
    prefix: String,
    terminal: usize,
    period: f64,
    strobe_every: usize,
    rollouts: bool,
    trajectory: Trajectory,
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

    fn morphology(&self) -> &Morphology {
        self.arm.morphology()
    }

    fn path(&self, rest: &str) -> String {
        join(&self.prefix, rest)
    }

    /// Logging failures (a full disk, a closed viewer) must not stop
    /// learning: rerun itself reports them on stderr once.
    fn log(&self, path: &str, what: &impl rerun::AsComponents) {
        let _ = self.rec.log(self.path(path), what);
    }

    fn log_static(&self, path: &str, what: &impl rerun::AsComponents) {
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
        }
    }

    /// A URDF shape, static, at its pose in its link's frame; in the
    /// URDF's material colour, or `fallback` (translucent) without one.
    fn log_shape(&self, path: &str, shape: &LinkShape, fallback: Rgb) {
        let c = match shape.rgba {
            Some([r, g, b, a]) => Color::from_unmultiplied_rgba(
                (r.clamp(0.0, 1.0) * 255.0) as u8,
                (g.clamp(0.0, 1.0) * 255.0) as u8,
                (b.clamp(0.0, 1.0) * 255.0) as u8,
                (a.clamp(0.0, 1.0) * 255.0) as u8,
            ),
            None => colour(fallback, 150),
        };
        let [x, y, z] = shape.position.map(|v| v as f32);
        let [qx, qy, qz, qw] = shape.rotation.map(|v| v as f32);
        let mut pose =
            Transform3D::from_translation_rotation([x, y, z], rerun::Quaternion::from_xyzw([qx, qy, qz, qw]));
        match &shape.geometry {
            ShapeGeometry::Box { size } => {
                let half = size.map(|s| (s / 2.0) as f32);
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Boxes3D::from_half_sizes([half])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Cylinder { radius, length } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Cylinders3D::from_lengths_and_radii([*length as f32], [*radius as f32])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Capsule { radius, length } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Capsules3D::from_lengths_and_radii([*length as f32], [*radius as f32])
                        .with_translations([[0.0, 0.0, -(*length as f32) / 2.0]])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Sphere { radius } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Ellipsoids3D::from_radii([*radius as f32])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Mesh {
                file: Some(file),
                scale,
                ..
            } if mesh_media_type(file).is_some() => {
                let Ok(asset) = rerun::Asset3D::from_file_path(file) else {
                    return;
                };
                pose = pose.with_scale(scale.map(|s| s as f32));
                self.log_static(path, &pose);
                let asset = match shape.rgba {
                    Some(_) => asset.with_albedo_factor(c.0),
                    None => asset,
                };
                self.log_static(path, &asset);
            }
            // Not drawn; `shape_notes` says why.
            ShapeGeometry::Mesh { .. } => {}
        }
    }

    fn log_obstacles(&self, obstacles: &[crate::sim::Obstacle]) {
        use crate::sim::Shape as ObstacleShape;
        for (k, o) in obstacles.iter().enumerate() {
            let path = format!("arm/obstacles/obstacle_{}", k + 1);
            let [x, y] = o.center.map(|v| v as f32);
            let pose = Transform3D::from_translation_rotation(
                [x, y, 0.0],
                rerun::RotationAxisAngle::new([0.0, 0.0, 1.0], rerun::Angle::from_radians(o.angle as f32)),
            );
            self.log_static(&path, &pose);
            let c = colour(NEUTRAL, 200);
            match o.shape {
                ObstacleShape::Ball { radius } => self.log_static(
                    &path,
                    &rerun::Ellipsoids3D::from_radii([radius as f32]).with_colors([c]),
                ),
                ObstacleShape::Box { half_extents } => self.log_static(
                    &path,
                    &rerun::Boxes3D::from_half_sizes([[
                        half_extents[0] as f32,
                        half_extents[1] as f32,
                        0.02,
                    ]])
                    .with_colors([c]),
                ),
            }
        }
    }

    /// Puts the stream's time at update `update`: `update` on its timeline,
    /// and the movement's start (or `t` into it) on the movement timeline.
    fn at_update(&self, update: usize, t: f64) {
        self.rec.set_time_sequence(UPDATE_TIMELINE, update as i64);
        self.rec
            .set_duration_secs(MOVEMENT_TIMELINE, update as f64 * self.period + t);
    }

    fn log_scalars(&self, state: &UpdateState<'_, Cost>) {
        let total: f64 = state.lambdas.iter().sum();
        for (m, &l) in state.lambdas.iter().enumerate() {
            self.log(
                &format!("exploration/lambda/joint_{}", m + 1),
                &Scalars::single(l),
            );
            self.log(
                &format!("exploration/relative/joint_{}", m + 1),
                &Scalars::single(l / total),
            );
            if l > 0.0 {
                self.log(
                    &format!("exploration/log10/joint_{}", m + 1),
                    &Scalars::single(l.log10()),
                );
            }
        }
        self.log("exploration/total", &Scalars::single(total));
        let c = state.mean_evaluation;
        for (name, value) in [
            ("total", c.total()),
            ("reach", c.reach),
            ("comfort", c.comfort),
            ("acceleration", c.acceleration),
            // Dynamic mode with obstacles and a collision cost only.
            ("collision", c.collision),
        ] {
            if name == "collision" && value == 0.0 {
                continue;
            }
            self.log(&format!("cost/{name}"), &Scalars::single(value));
            if value > 0.0 {
                self.log(&format!("cost/log10/{name}"), &Scalars::single(value.log10()));
            }
        }
    }

    /// The joint positions at every step of `theta`'s movement (simulated in
    /// dynamic mode), and in dynamic mode those of the desired movement.
    fn movement(&mut self, theta: &[f64]) -> (Poses, Option<Poses>) {
        let morphology = self.arm.morphology().clone();
        let poses = |t: &Trajectory| -> Vec<Vec<[f64; 2]>> {
            (0..t.n_steps())
                .map(|s| morphology.joint_positions(t.angles(s)))
                .collect()
        };
        if let Some(d) = self.dynamic.as_mut() {
            return match d.movement(theta) {
                Ok(m) => (poses(&m.trajectory), Some(poses(&m.desired))),
                Err(_) => (Vec::new(), None),
            };
        }
        let mut trajectory = std::mem::take(&mut self.trajectory);
        self.policy.integrate_into(theta, &mut trajectory);
        // The kinematic arm's own (rapier) forward kinematics, as learning uses.
        let out = (0..trajectory.n_steps())
            .map(|s| self.arm.joint_positions(trajectory.angles(s)).unwrap_or_default())
            .collect();
        self.trajectory = trajectory;
        (out, None)
    }

    /// The hand's position at every step of `theta`'s movement.
    fn hand_path(&mut self, theta: &[f64]) -> Vec<[f64; 2]> {
        if let Some(d) = self.dynamic.as_mut() {
            return match d.movement(theta) {
                Ok(m) => (0..m.trajectory.n_steps())
                    .map(|s| self.arm.morphology().end_effector(m.trajectory.angles(s)))
                    .collect(),
                Err(_) => Vec::new(),
            };
        }
        let mut trajectory = std::mem::take(&mut self.trajectory);
        self.policy.integrate_into(theta, &mut trajectory);
        let path = (0..trajectory.n_steps())
            .map(|s| self.arm.morphology().end_effector(trajectory.angles(s)))
            .collect();
        self.trajectory = trajectory;
        path
    }

    /// The arm at every step of one movement: stick figure, joints, link
    /// poses, the rollouts' hands, the ghost; faded after t_N. The step at
    /// t_N is logged on both timelines (the picture of the update
    /// timeline), the others on the movement timeline only, as columns (one
    /// call per entity and update).
    fn log_poses(
        &self,
        update: usize,
        poses: &[Vec<[f64; 2]>],
        hands: &[Vec<[f64; 2]>],
        ghost: Option<&[Vec<[f64; 2]>]>,
        terminal: usize,
    ) {
        let morphology = self.morphology();
        let dofs = morphology.dofs();
        let k = hands.len();
        let rows: Vec<usize> = (0..poses.len()).filter(|&s| s != terminal).collect();
        let fade = |s: usize, a: u8, faded: u8| if s > terminal { faded } else { a };
        let stick = |s: usize| -> (Vec<Vec<[f32; 3]>>, Vec<Color>) {
            let strips = poses[s].windows(2).map(|w| vec![xyz(w[0]), xyz(w[1])]).collect();
            let colours = (0..dofs)
                .map(|m| colour(joint_colour(m), fade(s, 255, 80)))
                .collect();
            (strips, colours)
        };
        let dots = |s: usize| -> (Vec<[f32; 3]>, Vec<Color>) {
            let points = poses[s].iter().copied().map(xyz).collect();
            let mut colours: Vec<Color> = (0..dofs)
                .map(|m| colour(joint_colour(m), fade(s, 255, 80)))
                .collect();
            colours.push(colour(NEUTRAL, fade(s, 255, 80)));
            (points, colours)
        };
        // Each link's frame turns with the link: +x from its joint to the next.
        let link_pose = |s: usize, m: usize| -> Transform3D {
            let [a, b] = [poses[s][m], poses[s][m + 1]];
            Transform3D::from_translation_rotation(
                xyz(a),
                rerun::RotationAxisAngle::new(
                    [0.0, 0.0, 1.0],
                    rerun::Angle::from_radians((b[1] - a[1]).atan2(b[0] - a[0]) as f32),
                ),
            )
        };
        let hand_points =
            |s: usize| -> Vec<[f32; 3]> { hands.iter().map(|h| xyz(h[s.min(h.len() - 1)])).collect() };
        let ghost_strip = |s: usize| -> Option<Vec<[f32; 3]>> {
            ghost
                .and_then(|g| g.get(s))
                .map(|p| p.iter().copied().map(xyz).collect())
        };

        // The picture at t_N, on both timelines.
        self.at_update(update, self.policy.time(terminal));
        let (strips, colours) = stick(terminal);
        self.log("arm/links", &LineStrips3D::new(strips).with_colors(colours));
        let (points, colours) = dots(terminal);
        self.log("arm/joints", &Points3D::new(points).with_colors(colours));
        for m in 0..dofs {
            if !morphology.links[m].shapes.is_empty() {
                self.log(&format!("arm/body/link_{}", m + 1), &link_pose(terminal, m));
            }
        }
        if self.rollouts {
            self.log(
                "arm/rollout_hands",
                &Points3D::new(if k > 0 { hand_points(terminal) } else { Vec::new() }),
            );
        }
        if let Some(strip) = ghost_strip(terminal) {
            self.log("arm/desired/links", &LineStrips3D::new([strip]));
        }
        self.at_update(update, 0.0);
        if rows.is_empty() {
            return;
        }

        // Every other step, on the movement timeline only.
        let times = || {
            rerun::TimeColumn::new_duration_secs(
                MOVEMENT_TIMELINE,
                rows.iter()
                    .map(|&s| update as f64 * self.period + self.policy.time(s)),
            )
        };
        let send =
            |path: &str, columns: rerun::SerializationResult<Vec<rerun::SerializedComponentColumn>>| {
                if let Ok(columns) = columns {
                    let _ = self.rec.send_columns(self.path(path), [times()], columns);
                }
            };
        let mut strips = Vec::new();
        let mut colours = Vec::new();
        for &s in &rows {
            let (a, b) = stick(s);
            strips.extend(a);
            colours.extend(b);
        }
        send(
            "arm/links",
            LineStrips3D::new(strips)
                .with_colors(colours)
                .columns(vec![dofs; rows.len()])
                .map(Iterator::collect),
        );
        let mut points = Vec::new();
        let mut colours = Vec::new();
        for &s in &rows {
            let (a, b) = dots(s);
            points.extend(a);
            colours.extend(b);
        }
        send(
            "arm/joints",
            Points3D::new(points)
                .with_colors(colours)
                .columns(vec![dofs + 1; rows.len()])
                .map(Iterator::collect),
        );
        for m in 0..dofs {
            if morphology.links[m].shapes.is_empty() {
                continue;
            }
            let mut translations = Vec::new();
            let mut rotations = Vec::new();
            for &s in &rows {
                let [a, b] = [poses[s][m], poses[s][m + 1]];
                translations.push(xyz(a));
                rotations.push(rerun::RotationAxisAngle::new(
                    [0.0, 0.0, 1.0],
                    rerun::Angle::from_radians((b[1] - a[1]).atan2(b[0] - a[0]) as f32),
                ));
            }
            send(
                &format!("arm/body/link_{}", m + 1),
                Transform3D::update_fields()
                    .with_many_translation(translations)
                    .with_many_rotation_axis_angle(rotations)
                    .columns_of_unit_batches()
                    .map(Iterator::collect),
            );
        }
        if self.rollouts && k > 0 {
            let points: Vec<[f32; 3]> = rows.iter().flat_map(|&s| hand_points(s)).collect();
            send(
                "arm/rollout_hands",
                Points3D::new(points)
                    .columns(vec![k; rows.len()])
                    .map(Iterator::collect),
            );
        }
        if ghost.is_some() {
            let strips: Vec<Vec<[f32; 3]>> = rows.iter().filter_map(|&s| ghost_strip(s)).collect();
            if strips.len() == rows.len() {
                send(
                    "arm/desired/links",
                    LineStrips3D::new(strips)
                        .columns_of_unit_batches()
                        .map(Iterator::collect),
                );
            }
        }
    }

    fn log_state(&mut self, update: usize, state: &UpdateState<'_, Cost>) {
        self.at_update(update, 0.0);
        self.log_scalars(state);
        let (poses, desired) = self.movement(state.mean);
        let steps = poses.len();
        if steps == 0 {
            return;
        }
        let terminal = self.terminal.min(steps - 1);
        let rollout_paths: Vec<Vec<[f64; 2]>> = if self.rollouts {
            state
                .samples
                .rows()
                .map(|theta| self.hand_path(theta))
                .filter(|p| !p.is_empty())
                .collect()
        } else {
            Vec::new()
        };
        let dofs = self.morphology().dofs();

        // Per update: strobe, path, rollouts (at the movement's start).
        let mut strobe = Vec::new();
        let mut strobe_colours = Vec::new();
        let shown: Vec<usize> = (0..=terminal)
            .filter(|s| s % self.strobe_every == 0 || *s == terminal)
            .collect();
        for (i, &s) in shown.iter().enumerate() {
            let alpha = (50 + 170 * (i + 1) / shown.len()) as u8;
            for (m, w) in poses[s].windows(2).enumerate() {
                strobe.push(vec![xyz(w[0]), xyz(w[1])]);
                strobe_colours.push(colour(joint_colour(m % dofs.max(1)), alpha));
            }
        }
        self.log(
            "arm/strobe",
            &LineStrips3D::new(strobe)
                .with_colors(strobe_colours)
                .with_radii([Radius::new_ui_points(1.0)]),
        );
        let tip = |p: &Vec<[f64; 2]>| xyz(*p.last().unwrap_or(&[0.0, 0.0]));
        let before: Vec<[f32; 3]> = poses[..=terminal].iter().map(tip).collect();
        let after: Vec<[f32; 3]> = poses[terminal..].iter().map(tip).collect();
        self.log(
            "arm/path",
            &LineStrips3D::new([before, after])
                .with_colors([colour(NEUTRAL, 255), colour(NEUTRAL, 70)])
                .with_radii([Radius::new_ui_points(1.5)]),
        );
        if let Some(desired) = &desired {
            let path: Vec<[f32; 3]> = desired.iter().map(tip).collect();
            self.log(
                "arm/desired/path",
                &LineStrips3D::new([path])
                    .with_colors([colour(NEUTRAL, 110)])
                    .with_radii([Radius::new_ui_points(1.0)]),
            );
        }
        if self.rollouts && rollout_paths.is_empty() {
            // After the last update there are no rollouts: empty batches
            // clear the last update's, from the movement's start.
            self.log("arm/rollout_hands", &Points3D::new(Vec::<[f32; 3]>::new()));
        }
        if self.rollouts {
            let strips: Vec<Vec<[f32; 3]>> = rollout_paths
                .iter()
                .map(|p| p.iter().copied().map(xyz).collect())
                .collect();
            self.log(
                "arm/rollouts",
                &LineStrips3D::new(strips)
                    .with_colors([colour(ROLLOUT, 130)])
                    .with_radii([Radius::new_ui_points(1.0)]),
            );
        }
        self.log_poses(update, &poses, &rollout_paths, desired.as_deref(), terminal);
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
