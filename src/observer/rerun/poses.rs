//! The arm's movement of every update: the poses (simulated in dynamic
//! mode), the stick figure, the links' frames, the stroboscopic poses, the
//! hand's path, the rollouts and the desired ghost, on both timelines.

use rerun::{Color, LineStrips3D, Points3D, Radius, Transform3D};

use crate::learn::{Cost, Trajectory};
use crate::observer::rerun::session::{MOVEMENT_TIMELINE, RerunObserver, colour, xyz};
use crate::optim::UpdateState;
use crate::output::palette::{NEUTRAL, ROLLOUT, joint_colour};

/// The joint positions (base to tip) at every step of a movement.
type Poses = Vec<Vec<[f64; 2]>>;

impl RerunObserver<'_> {
    /// The joint positions at every step of `theta`'s movement (simulated in
    /// dynamic mode), and in dynamic mode those of the desired movement.
    fn movement(&mut self, theta: &[f64]) -> (Poses, Option<Poses>) {
        let morphology = self.arm.morphology().clone();
        let poses = |t: &Trajectory| -> Vec<Vec<[f64; 2]>> {
            (0..t.n_steps())
                .map(|s| morphology.joint_positions_unchecked(t.angles(s)))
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
                    .map(|s| {
                        self.arm
                            .morphology()
                            .end_effector_unchecked(m.trajectory.angles(s))
                    })
                    .collect(),
                Err(_) => Vec::new(),
            };
        }
        let mut trajectory = std::mem::take(&mut self.trajectory);
        self.policy.integrate_into(theta, &mut trajectory);
        let path = (0..trajectory.n_steps())
            .map(|s| self.arm.morphology().end_effector_unchecked(trajectory.angles(s)))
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

    pub(super) fn log_state(&mut self, update: usize, state: &UpdateState<'_, Cost>) {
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
