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
//! [`DynamicRollout`] executes a policy on it: the policy's accelerations,
//! integrated as in kinematic mode, are the desired movement; the chosen
//! [`Controller`] drives the joints towards it, `substeps` physics steps per
//! policy step; the cost is computed from the *simulated* movement: the
//! angles reached, the end effector of the simulated arm, and the joint
//! accelerations actually realised, `(q̇_t − q̇_{t−1}) / dt` (at step 0, where
//! nothing has been integrated yet in either mode, the commanded one), plus an
//! optional collision cost: `collision_weight` × seconds during which a link
//! touches an obstacle, up to the terminal step.
//!
//! # Limitations
//! `<limit velocity>` and `<dynamics friction>` are not simulated. An effort
//! limit of 0 (the URDF default when the attribute is missing) means no limit.

use rapier2d_f64::prelude::*;

use crate::controller::{Controller, inverse_dynamics};
use crate::error::{DynamicsError, Error, ParameterError};
use crate::morphology::Morphology;
use crate::obstacle::{Obstacle, Shape};
use crate::policy::{Policy, Trajectory};
use crate::task::{Cost, Task};

/// Standard gravity (m/s²) used by `--gravity`.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Everything that defines the simulated arm besides its morphology.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicsConfig {
    /// The joint controller.
    pub controller: Controller,
    /// Gravity in the arm's plane frame (m/s²). Default `[0, 0]`: the arm
    /// lies on a table. `[0, -9.81]` is a vertical plane with +y up.
    pub gravity: [f64; 2],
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

/// Default physics substeps per policy step, chosen by measurement (README).
pub const DEFAULT_SUBSTEPS: usize = 1;
/// Default solver iterations, chosen by measurement (README).
pub const DEFAULT_SOLVER_ITERATIONS: usize = 1;

impl Default for DynamicsConfig {
    fn default() -> Self {
        Self {
            controller: Controller::default(),
            gravity: [0.0, 0.0],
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
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(ParameterError::new(
                "gravity",
                format!("{:?}", self.gravity),
                "must be finite",
            ));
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
                "solver iterations",
                self.solver_iterations,
                "must be between 1 and 1000",
            ));
        }
        crate::error::non_negative("collision weight", self.collision_weight)?;
        for o in &self.obstacles {
            o.validate()?;
        }
        Ok(())
    }
}

/// Checks that every link has the inertial data dynamics needs: a positive
/// mass and a positive moment of inertia about its joint.
pub fn check_inertia(morphology: &Morphology) -> Result<(), DynamicsError> {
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
    link_bodies: Vec<RigidBodyHandle>,
    link_colliders: Vec<ColliderHandle>,
    multibody: MultibodyIndex,
    link_ids: Vec<usize>,
    dof_index: Vec<usize>,
    /// Plane-coordinate effort limit per joint (`inf` when none).
    effort: Vec<f64>,
    /// URDF viscous damping per joint.
    damping: Vec<f64>,
    scratch: Vec<f64>,
    /// Computed torque's estimate of the acceleration rapier adds to the
    /// model's (plane convention), from the previous physics step.
    mismatch: Vec<f64>,
    /// The acceleration the model predicted for the last physics step, and
    /// the velocities it started from (plane convention); empty when the
    /// last step gives no usable estimate (saturated torque, contact, limit).
    predicted: Vec<f64>,
    start_velocity: Vec<f64>,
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
        let base = bodies.insert(RigidBodyBuilder::fixed().build());
        let collide = !config.obstacles.is_empty();
        let mut link_bodies = Vec::with_capacity(morphology.dofs());
        let mut link_colliders = Vec::new();
        let mut parent = base;
        let mut parent_length = 0.0;
        for (link, joint) in morphology.links.iter().zip(&morphology.joints) {
            let body = RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    Vector::new(link.com[0], link.com[1]),
                    link.mass,
                    link.inertia,
                ))
                .build();
            let handle = bodies.insert(body);
            if collide {
                let radius = link.collision_radius.unwrap_or(crate::arm::DEFAULT_LINK_RADIUS);
                let collider = ColliderBuilder::capsule_from_endpoints(
                    Vector::ZERO,
                    Vector::new(link.length, 0.0),
                    radius,
                )
                .density(0.0)
                .friction(0.0)
                .build();
                link_colliders.push(colliders.insert_with_parent(collider, handle, &mut bodies));
            }
            let mut builder = RevoluteJointBuilder::new()
                .local_anchor1(Vector::new(parent_length, 0.0))
                .local_anchor2(Vector::ZERO)
                .contacts_enabled(false);
            if !joint.continuous {
                // Plane coordinates are `sign * q`: a flipped axis swaps the limits.
                let (a, b) = (joint.sign * joint.lower, joint.sign * joint.upper);
                builder = builder.limits([a.min(b), a.max(b)]);
            }
            let mut data = builder.build();
            data.data.local_frame1 = Pose::new(Vector::new(parent_length, 0.0), link.rest_angle);
            multibodies
                .insert(parent, handle, data, true)
                .expect("a fresh chain link always attaches to its parent");
            link_bodies.push(handle);
            parent = handle;
            parent_length = link.length;
        }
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
        let multibody = multibodies
            .rigid_body_link(base)
            .expect("the base is the multibody's root")
            .multibody;
        let link_ids: Vec<usize> = link_bodies
            .iter()
            .map(|h| {
                multibodies
                    .rigid_body_link(*h)
                    .expect("each link is in the chain")
                    .id
            })
            .collect();
        let effort: Vec<f64> = morphology
            .joints
            .iter()
            .map(|j| if j.effort > 0.0 { j.effort } else { f64::INFINITY })
            .collect();
        let damping: Vec<f64> = morphology.joints.iter().map(|j| j.damping).collect();
        let dof_index = {
            let mb = multibodies
                .get_multibody_mut(multibody)
                .expect("the multibody was just created");
            mb.set_self_contacts_enabled(false);
            // Until the first forward kinematics the root counts as a free
            // joint; this call makes it fixed so the dof indices are final.
            mb.forward_kinematics(&bodies, true);
            mb.update_rigid_bodies(&mut bodies, true);
            let dof_index: Vec<usize> = link_ids
                .iter()
                .map(|&id| mb.link(id).expect("link exists").assembly_id())
                .collect();
            let d = mb.damping_mut();
            d.fill(0.0);
            for (&i, &c) in dof_index.iter().zip(&damping) {
                d[i] = c;
            }
            dof_index
        };
        let params = IntegrationParameters {
            num_solver_iterations: config.solver_iterations,
            ..IntegrationParameters::default()
        };
        let n = morphology.dofs();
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
            link_bodies,
            link_colliders,
            multibody,
            link_ids,
            dof_index,
            effort,
            damping,
            scratch: vec![0.0; 4 * n],
            mismatch: vec![0.0; n],
            predicted: Vec::with_capacity(n),
            start_velocity: vec![0.0; n],
        };
        if let Controller::Pd { kp, kd } = config.controller {
            for i in 0..n {
                let max = arm.effort[i];
                let id = arm.link_ids[i];
                let data = &mut arm.multibody_mut().link_mut(id).expect("link exists").joint.data;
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
        self.link_bodies.len()
    }

    /// The physics step (s).
    pub fn timestep(&self) -> f64 {
        self.params.dt
    }

    /// Sets the physics step (s).
    pub fn set_timestep(&mut self, dt: f64) -> Result<(), ParameterError> {
        crate::error::positive("physics step", dt)?;
        self.params.dt = dt;
        Ok(())
    }

    fn multibody(&self) -> &Multibody {
        self.multibodies
            .get_multibody(self.multibody)
            .expect("the arm's multibody lives as long as the arm")
    }

    fn multibody_mut(&mut self) -> &mut Multibody {
        self.multibodies
            .get_multibody_mut(self.multibody)
            .expect("the arm's multibody lives as long as the arm")
    }

    /// Puts the arm back at rest in the zero posture, removes every applied
    /// torque and forgets contacts: the next rollout does not depend on the
    /// previous one.
    pub fn reset(&mut self) {
        let n = self.dofs();
        let mut disp = vec![0.0; self.multibody().ndofs()];
        for i in 0..n {
            let angle = self
                .multibody()
                .link(self.link_ids[i])
                .expect("link")
                .joint
                .coords()[2];
            disp[self.dof_index[i]] = -angle;
        }
        let bodies = &mut self.bodies;
        let mb = self
            .multibodies
            .get_multibody_mut(self.multibody)
            .expect("the arm's multibody lives as long as the arm");
        mb.apply_displacements(&disp);
        mb.generalized_velocity_mut().fill(0.0);
        self.mismatch.fill(0.0);
        self.predicted.clear();
        mb.forward_kinematics(bodies, false);
        mb.update_rigid_bodies(bodies, false);
        for &h in &self.link_bodies {
            let rb = &mut bodies[h];
            rb.reset_torques(false);
            rb.reset_forces(false);
            rb.set_linvel(Vector::ZERO, false);
            rb.set_angvel(0.0, false);
        }
        if !self.link_colliders.is_empty() {
            // Fresh collision structures: no contact (or its warm-start
            // impulse) survives from the previous rollout.
            self.broad_phase = BroadPhaseBvh::new();
            self.narrow_phase = NarrowPhase::new();
            let handles: Vec<ColliderHandle> = self.colliders.iter().map(|(h, _)| h).collect();
            for h in handles {
                // Mark every collider as changed so the new broad phase sees it.
                let c = &mut self.colliders[h];
                let pose = *c.position();
                c.set_position(pose);
            }
        }
    }

    /// Joint angles in the URDF's convention (one per joint, rad).
    ///
    /// # Panics
    /// If `out` is shorter than [`DynamicArm::dofs`] (the same for every
    /// slice argument of the methods below).
    pub fn angles_into(&self, out: &mut [f64]) {
        let mb = self.multibody();
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.morphology.joints[i].sign * mb.link(self.link_ids[i]).expect("link").joint.coords()[2];
        }
    }

    /// Joint velocities in the URDF's convention (rad/s).
    pub fn velocities_into(&self, out: &mut [f64]) {
        let v = self.multibody().generalized_velocity();
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.morphology.joints[i].sign * v[self.dof_index[i]];
        }
    }

    /// Applies joint torques (URDF convention, N m) until the next call:
    /// each joint's torque acts on its link and, opposite, on its parent.
    pub fn set_torques(&mut self, torques: &[f64]) {
        let n = self.dofs();
        for k in 0..n {
            let own = self.morphology.joints[k].sign * torques[k];
            let child = if k + 1 < n {
                self.morphology.joints[k + 1].sign * torques[k + 1]
            } else {
                0.0
            };
            let rb = &mut self.bodies[self.link_bodies[k]];
            rb.reset_torques(false);
            rb.add_torque(own - child, false);
        }
    }

    /// Sets the PD motors' targets (URDF convention), clamped to the joint
    /// limits, with target velocity 0 there (rapier's solver would otherwise let a stiff motor beat the
    /// limit); no effect with another controller.
    pub fn set_motor_targets(&mut self, angles: &[f64], velocities: &[f64]) {
        let Controller::Pd { kp, kd } = self.config.controller else {
            return;
        };
        for i in 0..self.dofs() {
            let j = &self.morphology.joints[i];
            let (s, target) = (j.sign, angles[i].clamp(j.lower, j.upper));
            let id = self.link_ids[i];
            let data = &mut self.multibody_mut().link_mut(id).expect("link exists").joint.data;
            let velocity = if target == angles[i] { velocities[i] } else { 0.0 };
            data.set_motor(JointAxis::AngX, s * target, s * velocity, kp, kd);
        }
    }

    /// The computed torques (URDF convention) for the physics step of length
    /// `h` that starts at angles `q`, velocities `qd`, with reference state
    /// `q_ref`, `qd_ref` and desired acceleration `acc`: the commanded
    /// acceleration `acc + ω² (q_ref − q) + 2ω (qd_ref − qd) − δ` through the
    /// chain's inverse dynamics, clamped to the effort limits (see
    /// [`crate::controller::Controller::ComputedTorque`]; `δ` is the model
    /// mismatch observed over the previous physics step). All zero with a PD
    /// controller.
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
    ) {
        let n = self.dofs();
        let Controller::ComputedTorque {
            gravity_compensation,
            feedback,
        } = self.config.controller
        else {
            out.fill(0.0);
            return;
        };
        self.observe_mismatch(h);
        let gravity = if gravity_compensation {
            self.config.gravity
        } else {
            [0.0, 0.0]
        };
        let w = feedback / h;
        let (kp, kd) = (w * w, 2.0 * w);
        let (angles, rest) = self.scratch.split_at_mut(n);
        let (vel, rest) = rest.split_at_mut(n);
        let (a, _) = rest.split_at_mut(n);
        for i in 0..n {
            let s = self.morphology.joints[i].sign;
            let commanded =
                s * (acc[i] + kp * (q_ref[i] - q[i]) + kd * (qd_ref[i] - qd[i])) - self.mismatch[i];
            angles[i] = s * q[i];
            vel[i] = s * qd[i] + h * commanded;
            a[i] = commanded;
        }
        inverse_dynamics(&self.morphology, angles, vel, a, gravity, out);
        let mut usable = true;
        for i in 0..n {
            let s = self.morphology.joints[i].sign;
            let tau = out[i] + self.damping[i] * vel[i];
            let e = self.effort[i];
            usable &= tau.abs() <= e;
            let j = &self.morphology.joints[i];
            // Within 0.05 rad of a position limit the limit may push back.
            usable &= j.continuous || (q[i] > j.lower + 0.05 && q[i] < j.upper - 0.05);
            out[i] = s * tau.clamp(-e, e);
        }
        self.predicted.clear();
        if usable {
            // What the model predicts for this step: the commanded
            // acceleration, plus gravity's if it is not compensated.
            self.predicted.extend_from_slice(a);
            if self.config.gravity != [0.0, 0.0] && !gravity_compensation {
                let zero = vec![0.0; n];
                let mut g = vec![0.0; n];
                inverse_dynamics(
                    &self.morphology,
                    angles,
                    &zero,
                    &zero,
                    self.config.gravity,
                    &mut g,
                );
                let m = nalgebra::DMatrix::from_row_slice(
                    n,
                    n,
                    &crate::controller::mass_matrix(&self.morphology, angles),
                );
                if let Some(fall) = m.lu().solve(&nalgebra::DVector::from_column_slice(&g)) {
                    for (p, f) in self.predicted.iter_mut().zip(fall.iter()) {
                        *p -= f;
                    }
                } else {
                    self.predicted.clear();
                }
            }
            for ((v, j), &x) in self
                .start_velocity
                .iter_mut()
                .zip(&self.morphology.joints)
                .zip(qd)
            {
                *v = j.sign * x;
            }
        }
    }

    /// Updates the mismatch estimate from the last physics step, if usable.
    fn observe_mismatch(&mut self, h: f64) {
        if self.predicted.is_empty() || self.in_contact() {
            self.mismatch.fill(0.0);
            return;
        }
        let mb = self
            .multibodies
            .get_multibody(self.multibody)
            .expect("the arm's multibody lives as long as the arm");
        let v = mb.generalized_velocity();
        for i in 0..self.link_bodies.len() {
            let realised = (v[self.dof_index[i]] - self.start_velocity[i]) / h;
            self.mismatch[i] = realised - self.predicted[i];
        }
    }

    /// Advances the world by one physics step.
    pub fn step(&mut self) {
        let g = Vector::new(self.config.gravity[0], self.config.gravity[1]);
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
        let pose = self.bodies[self.link_bodies[last]].position();
        let p = pose.transform_point(Vector::new(self.morphology.links[last].length, 0.0));
        [p.x, p.y]
    }

    /// Positions of every joint and of the tip of the simulated arm.
    pub fn joint_positions(&self) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = self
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
        self.link_colliders.iter().any(|&c| {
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
        let dof_index = self.dof_index.clone();
        let bodies = &self.bodies;
        let mb = self
            .multibodies
            .get_multibody_mut(self.multibody)
            .expect("the arm's multibody lives as long as the arm");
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

/// A simulated movement: the trajectory the arm actually made, the torques
/// the controller commanded, and contacts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SimulatedMovement {
    /// Angles, velocities and realised accelerations at every policy step.
    pub trajectory: Trajectory,
    /// The desired movement (the policy's integrated accelerations).
    pub desired: Trajectory,
    /// Torques per step (`step * dofs + joint`, N m): for computed torque the
    /// torque of the step's last physics step; for PD the PD law evaluated at
    /// the step's start (rapier's motors solve it implicitly, so this is an
    /// estimate), clamped to the effort limit.
    pub torques: Vec<f64>,
    /// Policy steps (up to the simulated horizon) ending with a link in contact.
    pub contact_steps: usize,
    /// The end effector at the terminal step.
    pub terminal_tip: [f64; 2],
}

impl SimulatedMovement {
    /// Largest `|q_sim − q_desired|` over all joints and steps up to `last` (rad).
    pub fn tracking_error(&self, last: usize) -> f64 {
        let n = self.trajectory.dofs;
        self.trajectory.q[..(last + 1) * n]
            .iter()
            .zip(&self.desired.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
}

/// Evaluates parameter vectors on a simulated arm for one (policy, task).
#[derive(Debug)]
pub struct DynamicRollout<'a> {
    arm: DynamicArm,
    policy: &'a Policy,
    task: &'a Task,
    terminal: usize,
    joint_weights: Vec<f64>,
    movement: SimulatedMovement,
    buffers: Vec<f64>,
}

impl<'a> DynamicRollout<'a> {
    /// Binds a simulated arm (built for the same number of joints) to a policy and a task.
    pub fn new(mut arm: DynamicArm, policy: &'a Policy, task: &'a Task) -> Result<Self, Error> {
        if arm.dofs() != policy.dofs() {
            return Err(
                ParameterError::new("policy", policy.dofs(), "must have as many joints as the arm").into(),
            );
        }
        let dt = policy.config().timing.dt;
        arm.set_timestep(dt / arm.config.substeps as f64)?;
        let n = arm.dofs();
        Ok(Self {
            terminal: task.cost.terminal.step(&policy.config().timing),
            joint_weights: Task::joint_weights(n),
            movement: SimulatedMovement::default(),
            buffers: vec![0.0; 6 * n],
            arm,
            policy,
            task,
        })
    }

    /// The simulated arm.
    pub fn arm(&self) -> &DynamicArm {
        &self.arm
    }

    /// The index of the terminal step `t_N`.
    pub fn terminal_step(&self) -> usize {
        self.terminal
    }

    /// Simulates `theta` for policy steps `0..=last` into `self.movement`.
    fn simulate(&mut self, theta: &[f64], last: usize) {
        let policy = self.policy;
        let n = self.arm.dofs();
        let dt = policy.config().timing.dt;
        let substeps = self.arm.config.substeps;
        let h = dt / substeps as f64;
        policy.rollout_into(theta, &mut self.movement.desired);
        let steps = policy.n_steps();
        let m = &mut self.movement;
        if m.trajectory.q.len() != steps * n {
            m.trajectory = Trajectory::zeros(steps, n, dt);
            m.torques = vec![0.0; steps * n];
        } else {
            for v in [
                &mut m.trajectory.q,
                &mut m.trajectory.qd,
                &mut m.trajectory.qdd,
                &mut m.torques,
            ] {
                v.fill(0.0);
            }
        }
        m.contact_steps = 0;
        self.arm.reset();
        let desired = &m.desired;
        let (q, rest) = self.buffers.split_at_mut(n);
        let (qd, rest) = rest.split_at_mut(n);
        let (tau, rest) = rest.split_at_mut(n);
        let (target_q, rest) = rest.split_at_mut(n);
        let (target_qd, _) = rest.split_at_mut(n);
        m.trajectory.qdd[..n].copy_from_slice(&desired.qdd[..n]);
        let pd = matches!(self.arm.config.controller, Controller::Pd { .. });
        for step in 1..=last {
            let acc = &desired.qdd[step * n..(step + 1) * n];
            for sub in 0..substeps {
                self.arm.angles_into(q);
                self.arm.velocities_into(qd);
                // The reference inside the policy step, interpolated linearly:
                // PD motors aim at its value at the end of the physics step,
                // computed torque corrects towards its value at the start.
                let f = (sub + usize::from(pd)) as f64 / substeps as f64;
                let (p0, p1) = (
                    &desired.q[(step - 1) * n..step * n],
                    &desired.q[step * n..(step + 1) * n],
                );
                let (v0, v1) = (
                    &desired.qd[(step - 1) * n..step * n],
                    &desired.qd[step * n..(step + 1) * n],
                );
                for i in 0..n {
                    target_q[i] = p0[i] + f * (p1[i] - p0[i]);
                    target_qd[i] = v0[i] + f * (v1[i] - v0[i]);
                }
                if pd {
                    self.arm.set_motor_targets(target_q, target_qd);
                    if sub == 0 {
                        let Controller::Pd { kp, kd } = self.arm.config.controller else {
                            unreachable!("pd was just matched")
                        };
                        for i in 0..n {
                            let e = self.arm.effort[i];
                            tau[i] = (kp * (target_q[i] - q[i]) + kd * (target_qd[i] - qd[i])).clamp(-e, e);
                        }
                    }
                } else {
                    self.arm.computed_torques(q, qd, target_q, target_qd, acc, h, tau);
                    self.arm.set_torques(tau);
                }
                self.arm.step();
            }
            let k = step * n;
            self.arm.angles_into(&mut m.trajectory.q[k..k + n]);
            self.arm.velocities_into(&mut m.trajectory.qd[k..k + n]);
            for i in 0..n {
                m.trajectory.qdd[k + i] = (m.trajectory.qd[k + i] - m.trajectory.qd[k - n + i]) / dt;
            }
            m.torques[k..k + n].copy_from_slice(tau);
            if self.arm.in_contact() {
                m.contact_steps += 1;
            }
            if step == self.terminal {
                m.terminal_tip = self.arm.tip();
            }
        }
        if self.terminal == 0 {
            m.terminal_tip = self.arm.tip();
        }
    }

    fn cost_of_movement(&self) -> Cost {
        let m = &self.movement;
        let mut cost = self
            .task
            .cost(&m.trajectory, self.terminal, m.terminal_tip, &self.joint_weights);
        cost.collision =
            self.arm.config.collision_weight * m.contact_steps as f64 * self.policy.config().timing.dt;
        cost
    }

    /// Simulates `theta` up to the terminal step (later steps cost nothing)
    /// and returns its cost.
    ///
    /// # Panics
    /// If `theta.len()` differs from the policy's number of parameters.
    pub fn cost(&mut self, theta: &[f64]) -> Cost {
        self.simulate(theta, self.terminal);
        self.cost_of_movement()
    }

    /// Simulates `theta` over the whole horizon; returns the movement and
    /// the cost (the same cost as [`DynamicRollout::cost`]: steps after the
    /// terminal one do not count, contacts included).
    pub fn run(&mut self, theta: &[f64]) -> (SimulatedMovement, Cost) {
        let last = self.policy.n_steps() - 1;
        self.simulate(theta, self.terminal);
        let cost = self.cost_of_movement();
        if last > self.terminal {
            self.simulate(theta, last);
        }
        (self.movement.clone(), cost)
    }

    /// The simulated end effector at the terminal step of `theta`'s movement.
    pub fn terminal_tip(&mut self, theta: &[f64]) -> [f64; 2] {
        self.simulate(theta, self.terminal);
        self.movement.terminal_tip
    }
}
