//! Dynamic mode: the arm as a physics-simulated rapier2d multibody.
//!
//! [`DynamicArm`] owns a whole rapier world: the chain of link bodies with
//! the URDF's masses, centres of mass and inertias, revolute multibody joints
//! with the URDF's position limits and viscous damping (rapier's default
//! damping of 0.1 per dof is replaced by the URDF value, 0 when absent),
//! optional static [`Obstacle`]s, and the physics pipeline. The world is
//! built once and *reset in place* between rollouts, so one rollout costs
//! only its physics steps. Link colliders exist only when there are
//! obstacles (without them the collision pipeline has nothing to do), and the
//! multibody never collides with itself.
//!
//! The chain is built by [`Chain::insert`], the same builder as the
//! kinematic arm's; the joints are driven by a [`Controller`]. Executing a
//! policy on the simulated arm, and its cost, is
//! [`DynamicRollout`](crate::learn::DynamicRollout)'s job.
//!
//! # Limitations
//! `<limit velocity>` and `<dynamics friction>` are not simulated. An effort
//! limit of 0 (the URDF default when the attribute is missing) means no limit.

use rapier2d_f64::prelude::*;

use crate::error::{DynamicsError, Error, ParameterError, one_per_joint};
use crate::model::{JointSpec, Morphology};
use crate::sim::chain::{Chain, ChainOptions};
use crate::sim::config::DynamicsConfig;
use crate::sim::controller::{ComputedTorque, Controller, Reference};
use crate::sim::inverse_dynamics::mass_matrix;
use crate::sim::obstacle::Shape;

/// The arm's multibody in its set (a field of its own, so that the bodies
/// can be borrowed beside it).
fn multibody_mut(multibodies: &mut MultibodyJointSet, index: MultibodyIndex) -> &mut Multibody {
    multibodies
        .get_multibody_mut(index)
        .expect("Chain::insert created this multibody; the set is never changed")
}

/// The effort limit of a joint (N m): the URDF's `<limit effort>`, or no
/// limit (`inf`) where it is 0 or missing.
pub fn effort_limit(joint: &JointSpec) -> f64 {
    if joint.effort > 0.0 {
        joint.effort
    } else {
        f64::INFINITY
    }
}

/// Checks that every link has the inertial data dynamics needs: a positive
/// mass and a positive moment of inertia about its joint.
pub(crate) fn check_inertia(morphology: &Morphology) -> Result<(), DynamicsError> {
    for link in &morphology.links {
        let about_joint = link.inertia + link.mass * (link.com[0].powi(2) + link.com[1].powi(2));
        if link.mass <= 0.0 {
            return Err(DynamicsError::MissingInertia {
                link: link.name.clone(),
                what: "its mass is 0",
            });
        }
        if about_joint <= 0.0 {
            return Err(DynamicsError::MissingInertia {
                link: link.name.clone(),
                what: "its moment of inertia about its joint is 0",
            });
        }
    }
    Ok(())
}

/// A planar arm simulated by rapier2d: one multibody chain in its own world.
pub struct DynamicArm {
    morphology: Morphology,
    config: DynamicsConfig,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    multibodies: MultibodyJointSet,
    impulse_joints: ImpulseJointSet,
    soft_bodies: SoftBodySet,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    ccd: CCDSolver,
    pipeline: PhysicsPipeline,
    params: IntegrationParameters,
    chain: Chain,
    /// Plane-coordinate effort limit per joint (`inf` when none).
    effort: Vec<f64>,
    /// The computed-torque law and its observer (None with a PD controller).
    computed_torque: Option<ComputedTorque>,
    /// The joint velocities rapier reached (plane convention), for the observer.
    realised: Vec<f64>,
    /// The multibody's generalized displacement that [`DynamicArm::reset`] applies.
    displacement: Vec<f64>,
    /// Every collider of the world (the set never changes after `new`).
    collider_handles: Vec<ColliderHandle>,
    /// Per joint, its position limits in the plane convention (`None`: continuous).
    limits: Vec<Option<[f64; 2]>>,
    /// Hand rapier a joint's limit only for the steps that start beyond it
    /// (see [`DynamicArm::set_lazy_limits`]).
    lazy_limits: bool,
    /// The gravity in the plane frame (m/s²), resolved from the configuration.
    gravity: [f64; 2],
}

impl std::fmt::Debug for DynamicArm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DynamicArm")
            .field("morphology", &self.morphology.name)
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl DynamicArm {
    /// Builds the world for `morphology`; refuses links without inertial
    /// data ([`DynamicsError::MissingInertia`]) and invalid parameters.
    pub fn new(morphology: &Morphology, config: &DynamicsConfig) -> Result<Self, Error> {
        config.validate()?;
        check_inertia(morphology)?;
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibodies = MultibodyJointSet::new();
        let options = ChainOptions {
            colliders: !config.obstacles.is_empty(),
            limits: true,
        };
        let chain = Chain::insert(morphology, options, &mut bodies, &mut colliders, &mut multibodies)?;
        for o in &config.obstacles {
            let builder = match o.shape {
                Shape::Ball { radius } => ColliderBuilder::ball(radius),
                Shape::Box { half_extents } => ColliderBuilder::cuboid(half_extents[0], half_extents[1]),
            };
            colliders.insert(
                builder
                    .position(Pose::new(Vector::new(o.center[0], o.center[1]), o.angle))
                    .friction(0.0)
                    .build(),
            );
        }
        let effort: Vec<f64> = morphology.joints.iter().map(effort_limit).collect();
        let params = IntegrationParameters {
            num_solver_iterations: config.solver_iterations,
            // No body enables CCD; without obstacles there is not even a
            // collider to sweep, so skip its per-step bookkeeping.
            max_ccd_substeps: if config.obstacles.is_empty() {
                0
            } else {
                IntegrationParameters::default().max_ccd_substeps
            },
            ..IntegrationParameters::default()
        };
        let n = morphology.dofs();
        let computed_torque = match config.controller {
            Controller::ComputedTorque {
                gravity_compensation,
                feedback,
            } => Some(ComputedTorque::new(gravity_compensation, feedback, n)),
            Controller::Pd { .. } => None,
        };
        let mut arm = Self {
            morphology: morphology.clone(),
            config: config.clone(),
            bodies,
            colliders,
            multibodies,
            impulse_joints: ImpulseJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            ccd: CCDSolver::new(),
            pipeline: PhysicsPipeline::new(),
            params,
            chain,
            effort,
            computed_torque,
            realised: vec![0.0; n],
            displacement: Vec::new(),
            collider_handles: Vec::new(),
            limits: Vec::new(),
            lazy_limits: false,
            gravity: config.gravity.in_plane(morphology),
        };
        arm.displacement = vec![0.0; arm.multibody().ndofs()];
        arm.collider_handles = arm.colliders.iter().map(|(h, _)| h).collect();
        arm.limits = (0..n)
            .map(|i| {
                let data = &arm.link(i).joint.data;
                let ang: JointAxesMask = JointAxis::AngX.into();
                data.limit_axes.contains(ang).then(|| {
                    let l = data.limits[JointAxis::AngX as usize];
                    [l.min, l.max]
                })
            })
            .collect();
        // Without motors the limits are the only joint constraints, and
        // rapier's limit is a no-op on a step that starts inside it.
        arm.set_lazy_limits(true);
        if let Controller::Pd { kp, kd } = config.controller {
            for i in 0..n {
                let max = arm.effort[i];
                let data = arm.joint_data_mut(i);
                data.set_motor_model(JointAxis::AngX, MotorModel::ForceBased);
                data.set_motor(JointAxis::AngX, 0.0, 0.0, kp, kd);
                if max.is_finite() {
                    data.set_motor_max_force(JointAxis::AngX, max);
                }
            }
        }
        Ok(arm)
    }

    /// The morphology.
    pub fn morphology(&self) -> &Morphology {
        &self.morphology
    }

    /// The configuration.
    pub fn config(&self) -> &DynamicsConfig {
        &self.config
    }

    /// Number of joints.
    pub fn dofs(&self) -> usize {
        self.chain.link_bodies.len()
    }

    /// The handles of the chain: base, link bodies and colliders, multibody.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The gravity the arm feels, in its plane frame (m/s²).
    pub fn gravity(&self) -> [f64; 2] {
        self.gravity
    }

    /// Each joint's effort limit (N m; `inf` where the URDF gives none or 0).
    pub fn effort_limits(&self) -> &[f64] {
        &self.effort
    }

    /// The physics step (s).
    pub fn timestep(&self) -> f64 {
        self.params.dt
    }

    /// Sets the physics step (s).
    pub fn set_timestep(&mut self, dt: f64) -> Result<(), ParameterError> {
        crate::error::positive("dt", dt)?;
        self.params.dt = dt;
        Ok(())
    }

    fn multibody(&self) -> &Multibody {
        // `new` built the multibody; the sets are never changed afterwards.
        &self.multibodies[self.chain.multibody]
    }

    fn multibody_mut(&mut self) -> &mut Multibody {
        multibody_mut(&mut self.multibodies, self.chain.multibody)
    }

    /// The multibody link of joint `i`.
    fn link(&self, i: usize) -> &MultibodyLink {
        let id = self.chain.link_ids[i];
        self.multibody()
            .link(id)
            .expect("Chain::insert returned the id of a link of this multibody")
    }

    /// The joint data of joint `i`, to set its motor.
    fn joint_data_mut(&mut self, i: usize) -> &mut GenericJoint {
        let id = self.chain.link_ids[i];
        &mut self
            .multibody_mut()
            .link_mut(id)
            .expect("Chain::insert returned the id of a link of this multibody")
            .joint
            .data
    }

    /// Puts the arm back at rest in the zero posture, removes every applied
    /// torque and forgets contacts: the next rollout does not depend on the
    /// previous one.
    pub fn reset(&mut self) {
        let n = self.dofs();
        let mut disp = std::mem::take(&mut self.displacement);
        disp.fill(0.0);
        for i in 0..n {
            disp[self.chain.dof_index[i]] = -self.link(i).joint.coords()[2];
        }
        if let Some(ct) = &mut self.computed_torque {
            ct.reset();
        }
        let bodies = &mut self.bodies;
        let mb = multibody_mut(&mut self.multibodies, self.chain.multibody);
        mb.apply_displacements(&disp);
        self.displacement = disp;
        mb.generalized_velocity_mut().fill(0.0);
        mb.forward_kinematics(bodies, false);
        mb.update_rigid_bodies(bodies, false);
        for &h in &self.chain.link_bodies {
            let rb = &mut bodies[h];
            rb.reset_torques(false);
            rb.reset_forces(false);
            rb.set_linvel(Vector::ZERO, false);
            rb.set_angvel(0.0, false);
        }
        if !self.chain.link_colliders.is_empty() {
            // Fresh collision structures: no contact (or its warm-start
            // impulse) survives from the previous rollout.
            self.broad_phase = BroadPhaseBvh::new();
            self.narrow_phase = NarrowPhase::new();
            for &h in &self.collider_handles {
                // Mark every collider as changed so the new broad phase sees it.
                let c = &mut self.colliders[h];
                let pose = *c.position();
                c.set_position(pose);
            }
        }
    }

    /// Puts the arm in the state `angles`, `velocities` (URDF
    /// convention, one per joint, rad and rad/s) with no torque applied and
    /// no contact remembered: where a free motion starts
    /// ([`simulate`](crate::sim::simulate)). Refuses slices of the wrong
    /// length and numbers that are not finite.
    pub fn set_state(&mut self, angles: &[f64], velocities: &[f64]) -> Result<(), ParameterError> {
        let n = self.dofs();
        for (what, v) in [("angles", angles), ("velocities", velocities)] {
            one_per_joint(what, v.len(), n)?;
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(ParameterError::new(what, x, "must be finite"));
            }
        }
        self.reset();
        let mut disp = std::mem::take(&mut self.displacement);
        disp.fill(0.0);
        let joints = self.morphology.joints.iter().zip(&self.chain.dof_index);
        for ((joint, &dof), angle) in joints.clone().zip(angles) {
            disp[dof] = joint.sign * angle;
        }
        let bodies = &mut self.bodies;
        let mb = multibody_mut(&mut self.multibodies, self.chain.multibody);
        mb.apply_displacements(&disp);
        self.displacement = disp;
        for ((joint, &dof), velocity) in joints.zip(velocities) {
            mb.generalized_velocity_mut()[dof] = joint.sign * velocity;
        }
        mb.forward_kinematics(bodies, false);
        mb.update_rigid_bodies(bodies, false);
        Ok(())
    }

    /// The arm's kinetic energy (J), `½ θ̇ᵀ M(θ) θ̇`: the chain's mass matrix
    /// ([`mass_matrix`](crate::sim::mass_matrix)) at the multibody's angles
    /// and generalized velocities.
    pub fn kinetic_energy(&self) -> f64 {
        let n = self.dofs();
        let v = self.multibody().generalized_velocity();
        let theta: Vec<f64> = (0..n).map(|i| self.link(i).joint.coords()[2]).collect();
        let omega: Vec<f64> = (0..n).map(|i| v[self.chain.dof_index[i]]).collect();
        let Ok(m) = mass_matrix(&self.morphology, &theta) else {
            return f64::NAN;
        };
        let mut energy = 0.0;
        for i in 0..n {
            for j in 0..n {
                energy += 0.5 * omega[i] * m[i * n + j] * omega[j];
            }
        }
        energy
    }

    /// The arm's potential energy (J) in the configured gravity, zero with
    /// every centre of mass at the base: `-Σ m g·p`.
    pub fn potential_energy(&self) -> f64 {
        let g = self.gravity;
        self.chain
            .link_bodies
            .iter()
            .zip(&self.morphology.links)
            .map(|(h, link)| {
                let p = self.bodies[*h]
                    .position()
                    .transform_point(Vector::new(link.com[0], link.com[1]));
                -link.mass * (g[0] * p.x + g[1] * p.y)
            })
            .sum()
    }

    /// Joint angles in the URDF's convention (rad) into `out`, which has
    /// one entry per joint, or an error (and `out` is left as it was).
    pub fn angles_into(&self, out: &mut [f64]) -> Result<(), ParameterError> {
        one_per_joint("angles_out", out.len(), self.dofs())?;
        self.read_angles(out);
        Ok(())
    }

    /// [`DynamicArm::angles_into`] of one entry per joint (checked by the
    /// caller): the per-step inner loop of a dynamic rollout.
    pub(crate) fn read_angles(&self, out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate().take(self.dofs()) {
            *o = self.morphology.joints[i].sign * self.link(i).joint.coords()[2];
        }
    }

    /// Joint velocities in the URDF's convention (rad/s) into `out`, which
    /// has one entry per joint, or an error (and `out` is left as it was).
    pub fn velocities_into(&self, out: &mut [f64]) -> Result<(), ParameterError> {
        one_per_joint("velocities_out", out.len(), self.dofs())?;
        self.read_velocities(out);
        Ok(())
    }

    /// [`DynamicArm::velocities_into`] of one entry per joint (checked by
    /// the caller).
    pub(crate) fn read_velocities(&self, out: &mut [f64]) {
        let v = self.multibody().generalized_velocity();
        for (i, o) in out.iter_mut().enumerate().take(self.dofs()) {
            *o = self.morphology.joints[i].sign * v[self.chain.dof_index[i]];
        }
    }

    /// Applies joint torques (URDF convention, N m) until the next call:
    /// each joint's torque acts on its link and, opposite, on its parent.
    /// One torque per joint, or an error.
    pub fn set_torques(&mut self, torques: &[f64]) -> Result<(), ParameterError> {
        one_per_joint("torques", torques.len(), self.dofs())?;
        self.apply_torques(torques);
        Ok(())
    }

    /// [`DynamicArm::set_torques`] of one torque per joint (checked by the caller).
    pub(crate) fn apply_torques(&mut self, torques: &[f64]) {
        let n = self.dofs();
        for k in 0..n {
            let own = self.morphology.joints[k].sign * torques[k];
            let child = if k + 1 < n {
                self.morphology.joints[k + 1].sign * torques[k + 1]
            } else {
                0.0
            };
            let rb = &mut self.bodies[self.chain.link_bodies[k]];
            rb.reset_torques(false);
            rb.add_torque(own - child, false);
        }
    }

    /// Sets the PD motors' targets (URDF convention), clamped to the joint
    /// limits, with target velocity 0 there (rapier's solver would otherwise let a stiff motor beat the
    /// limit); no effect with another controller. One angle and one
    /// velocity per joint, or an error.
    pub fn set_motor_targets(&mut self, angles: &[f64], velocities: &[f64]) -> Result<(), ParameterError> {
        one_per_joint("angles", angles.len(), self.dofs())?;
        one_per_joint("velocities", velocities.len(), self.dofs())?;
        self.aim_motors(angles, velocities);
        Ok(())
    }

    /// [`DynamicArm::set_motor_targets`] of one angle and one velocity per
    /// joint (checked by the caller).
    pub(crate) fn aim_motors(&mut self, angles: &[f64], velocities: &[f64]) {
        let Controller::Pd { kp, kd } = self.config.controller else {
            return;
        };
        for i in 0..self.dofs() {
            let j = &self.morphology.joints[i];
            let (s, target) = (j.sign, angles[i].clamp(j.lower, j.upper));
            let velocity = if target == angles[i] { velocities[i] } else { 0.0 };
            self.joint_data_mut(i)
                .set_motor(JointAxis::AngX, s * target, s * velocity, kp, kd);
        }
    }

    /// The computed torques (URDF convention) for the physics step of length
    /// `h` that starts at angles `q`, velocities `qd`, with reference state
    /// `q_ref`, `qd_ref` and desired acceleration `acc`: see
    /// [`ComputedTorque::torques`]; the observer sees the velocities rapier
    /// reached over the previous physics step unless a link touches an
    /// obstacle. All zero with a PD controller. Every slice has one value
    /// per joint, or an error.
    #[allow(clippy::too_many_arguments)]
    pub fn computed_torques(
        &mut self,
        q: &[f64],
        qd: &[f64],
        q_ref: &[f64],
        qd_ref: &[f64],
        acc: &[f64],
        h: f64,
        out: &mut [f64],
    ) -> Result<(), ParameterError> {
        let n = self.dofs();
        for (what, len) in [
            ("angles", q.len()),
            ("velocities", qd.len()),
            ("reference_angles", q_ref.len()),
            ("reference_velocities", qd_ref.len()),
            ("accelerations", acc.len()),
            ("out", out.len()),
        ] {
            one_per_joint(what, len, n)?;
        }
        self.computed_torques_into(q, qd, q_ref, qd_ref, acc, h, out);
        Ok(())
    }

    /// [`DynamicArm::computed_torques`] of slices with one value per joint
    /// (checked by the caller).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn computed_torques_into(
        &mut self,
        q: &[f64],
        qd: &[f64],
        q_ref: &[f64],
        qd_ref: &[f64],
        acc: &[f64],
        h: f64,
        out: &mut [f64],
    ) {
        let contact = self.in_contact();
        let Some(ct) = self.computed_torque.as_mut() else {
            out.fill(0.0);
            return;
        };
        let mb = &self.multibodies[self.chain.multibody];
        let v = mb.generalized_velocity();
        for (r, &i) in self.realised.iter_mut().zip(&self.chain.dof_index) {
            *r = v[i];
        }
        let reference = Reference {
            q: q_ref,
            qd: qd_ref,
            acc,
        };
        ct.torques_unchecked(
            &self.morphology,
            self.gravity,
            &self.effort,
            (!contact).then_some(&self.realised[..]),
            (q, qd),
            &reference,
            h,
            out,
        );
    }

    /// Whether rapier is handed a joint's position limit only for the
    /// physics steps that start with the joint beyond it (`true`, the
    /// default with computed torque and one solver iteration) or always
    /// (`false`).
    ///
    /// rapier 0.36 enforces a multibody joint limit with a velocity
    /// constraint whose impulse bounds are `[0, 0]` unless the joint's
    /// coordinate at the start of the step is already beyond the limit: on
    /// every other step the constraint is built and solved (about a tenth
    /// of a rollout) for an impulse of exactly zero. Handing it over only
    /// when it can act gives the same movement bit for bit (tested on
    /// movements driven into the limits); `false` is the reference.
    ///
    /// Never lazy with PD motors (their constraints read the limits) nor
    /// with more than one solver iteration (rapier then moves the joints
    /// between its internal substeps, and a limit can engage inside the
    /// step): the call is then a no-op.
    pub fn set_lazy_limits(&mut self, lazy: bool) {
        let motors = matches!(self.config.controller, Controller::Pd { .. });
        self.lazy_limits = lazy && !motors && self.config.solver_iterations == 1;
        if !self.lazy_limits {
            self.hand_over_limits(true);
        }
    }

    /// Whether limits are handed to rapier lazily ([`DynamicArm::set_lazy_limits`]).
    pub fn lazy_limits(&self) -> bool {
        self.lazy_limits
    }

    /// Enables each joint's limit in rapier where `all`, else only where the
    /// joint's coordinate is beyond it (rapier's own activation test).
    fn hand_over_limits(&mut self, all: bool) {
        let ang: JointAxesMask = JointAxis::AngX.into();
        for i in 0..self.limits.len() {
            let Some([lo, hi]) = self.limits[i] else {
                continue;
            };
            let id = self.chain.link_ids[i];
            let joint = &mut multibody_mut(&mut self.multibodies, self.chain.multibody)
                .link_mut(id)
                .expect("Chain::insert returned the id of a link of this multibody")
                .joint;
            let q = joint.coords()[2];
            joint.data.limit_axes.set(ang, all || q < lo || hi < q);
        }
    }

    /// Advances the world by one physics step.
    pub fn step(&mut self) {
        if self.lazy_limits {
            self.hand_over_limits(false);
        }
        let g = Vector::new(self.gravity[0], self.gravity[1]);
        self.pipeline.step(
            g,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibodies,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
    }

    /// The end effector of the simulated arm (plane frame).
    pub fn tip(&self) -> [f64; 2] {
        let last = self.dofs() - 1;
        let pose = self.bodies[self.chain.link_bodies[last]].position();
        let p = pose.transform_point(Vector::new(self.morphology.links[last].length, 0.0));
        [p.x, p.y]
    }

    /// Positions of every joint and of the tip of the simulated arm.
    pub fn joint_positions(&self) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = self
            .chain
            .link_bodies
            .iter()
            .map(|h| {
                let t = self.bodies[*h].position().translation;
                [t.x, t.y]
            })
            .collect();
        out.push(self.tip());
        out
    }

    /// `true` when some link touches an obstacle.
    pub fn in_contact(&self) -> bool {
        self.chain.link_colliders.iter().any(|&c| {
            self.narrow_phase
                .contact_pairs_with(c)
                .any(|p| p.has_any_active_contact())
        })
    }

    /// The mass matrix of rapier's multibody at the current posture
    /// (row-major, joints in the plane convention), reassembled by rapier
    /// itself; for checking the controller's model.
    pub fn rapier_mass_matrix(&mut self) -> Vec<f64> {
        let n = self.dofs();
        let dof_index = self.chain.dof_index.clone();
        let bodies = &self.bodies;
        let mb = multibody_mut(&mut self.multibodies, self.chain.multibody);
        // Reassembles M at the current posture (dt = 0: no damping term).
        mb.dof_inverse_inertia(bodies);
        let lu = mb.inv_augmented_mass();
        let total = mb.ndofs();
        let mut inverse = nalgebra::DMatrix::zeros(total, total);
        for j in 0..total {
            let mut e = nalgebra::DVector::zeros(total);
            e[j] = 1.0;
            lu.solve_mut(&mut e);
            inverse.set_column(j, &e);
        }
        let m = inverse
            .try_inverse()
            .unwrap_or_else(|| nalgebra::DMatrix::zeros(total, total));
        let mut out = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                out[i * n + j] = m[(dof_index[i], dof_index[j])];
            }
        }
        out
    }
}
