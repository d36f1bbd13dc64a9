//! The arm: a [`Morphology`] instantiated as a rapier2d multibody chain.
//!
//! Every link becomes a dynamic rigid body with the URDF's mass properties
//! and a capsule collider along the link; consecutive bodies are connected
//! by revolute multibody joints whose anchors come from the link lengths
//! (the body frame of link `i` has its origin at joint `i` and its +x axis
//! along the link). The base is a fixed body at the plane's origin.
//!
//! In the kinematic mode used by the paper, the arm is posed by giving
//! joint angles: rapier's multibody forward kinematics
//! ([`Multibody::forward_kinematics_single_branch`]) turns them into link
//! poses without stepping any physics. The multibody's own generalized
//! coordinates stay at zero and the angles are passed as a displacement, so
//! posing is a pure function of the angles.

use rapier2d_f64::prelude::*;

use crate::morphology::Morphology;

/// Radius of a link's collision capsule when the URDF gives none.
pub const DEFAULT_LINK_RADIUS: f64 = 0.01;

/// A planar arm as a rapier2d multibody.
pub struct Arm {
    morphology: Morphology,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    multibodies: MultibodyJointSet,
    base: RigidBodyHandle,
    link_bodies: Vec<RigidBodyHandle>,
    multibody: MultibodyIndex,
    /// Multibody link ids from the base to the last arm link.
    branch: Vec<usize>,
    /// Generalized-coordinate index of each joint.
    dof_index: Vec<usize>,
}

impl std::fmt::Debug for Arm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Arm")
            .field("morphology", &self.morphology.name)
            .field("dofs", &self.dofs())
            .finish_non_exhaustive()
    }
}

impl Clone for Arm {
    fn clone(&self) -> Self {
        Self::new(&self.morphology)
    }
}

/// Which forward kinematics a rollout uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kinematics {
    /// rapier2d's multibody forward kinematics (about 0.5 µs for 6 joints).
    #[default]
    Rapier,
    /// The closed-form planar chain of the morphology
    /// ([`Morphology::end_effector`], about 0.1 µs): the same numbers to
    /// 1e-12 (tested), for long studies.
    Analytic,
}

/// Scratch space for [`Arm::end_effector_with`], so that posing the arm in
/// a hot loop allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct PoseScratch {
    displacement: Vec<f64>,
}

impl Arm {
    /// Builds the multibody chain of `morphology`.
    pub fn new(morphology: &Morphology) -> Self {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibodies = MultibodyJointSet::new();
        let base = bodies.insert(RigidBodyBuilder::fixed().build());
        let mut link_bodies = Vec::with_capacity(morphology.dofs());
        let mut parent = base;
        let mut parent_length = 0.0;
        for link in &morphology.links {
            let body = RigidBodyBuilder::dynamic()
                .additional_mass_properties(MassProperties::new(
                    Vector::new(link.com[0], link.com[1]),
                    link.mass,
                    link.inertia,
                ))
                .build();
            let handle = bodies.insert(body);
            let radius = link.collision_radius.unwrap_or(DEFAULT_LINK_RADIUS);
            let collider =
                ColliderBuilder::capsule_from_endpoints(Vector::ZERO, Vector::new(link.length, 0.0), radius)
                    .density(0.0)
                    .build();
            colliders.insert_with_parent(collider, handle, &mut bodies);
            let mut joint = RevoluteJointBuilder::new()
                .local_anchor1(Vector::new(parent_length, 0.0))
                .local_anchor2(Vector::ZERO)
                .build();
            joint.data.local_frame1 = Pose::new(Vector::new(parent_length, 0.0), link.rest_angle);
            multibodies
                .insert(parent, handle, joint, true)
                .expect("a fresh chain link always attaches to its parent");
            link_bodies.push(handle);
            parent = handle;
            parent_length = link.length;
        }
        let multibody = multibodies
            .rigid_body_link(base)
            .expect("the base is the multibody's root")
            .multibody;
        {
            let mb = multibodies
                .get_multibody_mut(multibody)
                .expect("the multibody was just created");
            // Until the first forward kinematics the root counts as a free
            // joint; this call makes it fixed so the dof indices are final.
            mb.forward_kinematics(&bodies, true);
            mb.update_rigid_bodies(&mut bodies, true);
        }
        let mb = multibodies.get_multibody(multibody).expect("exists");
        let link_ids: Vec<usize> = link_bodies
            .iter()
            .map(|h| {
                multibodies
                    .rigid_body_link(*h)
                    .expect("each link is in the chain")
                    .id
            })
            .collect();
        let mut branch = vec![mb.root().link_id()];
        branch.extend(&link_ids);
        let dof_index = link_ids
            .iter()
            .map(|&id| mb.link(id).expect("link exists").assembly_id())
            .collect();
        Self {
            morphology: morphology.clone(),
            bodies,
            colliders,
            multibodies,
            base,
            link_bodies,
            multibody,
            branch,
            dof_index,
        }
    }

    /// The morphology this arm was built from.
    pub fn morphology(&self) -> &Morphology {
        &self.morphology
    }

    /// Number of joints.
    pub fn dofs(&self) -> usize {
        self.link_bodies.len()
    }

    /// The rapier bodies (base first, then one per link), for inspection.
    pub fn bodies(&self) -> &RigidBodySet {
        &self.bodies
    }

    /// The rapier colliders (one capsule per link).
    pub fn colliders(&self) -> &ColliderSet {
        &self.colliders
    }

    /// The rapier multibody joint set holding the chain.
    pub fn multibody_joints(&self) -> &MultibodyJointSet {
        &self.multibodies
    }

    /// The handle of the fixed base body.
    pub fn base(&self) -> RigidBodyHandle {
        self.base
    }

    /// The handles of the link bodies, proximal first.
    pub fn link_bodies(&self) -> &[RigidBodyHandle] {
        &self.link_bodies
    }

    fn multibody(&self) -> &Multibody {
        self.multibodies
            .get_multibody(self.multibody)
            .expect("the arm's multibody lives as long as the arm")
    }

    fn fill_displacement(&self, q: &[f64], scratch: &mut PoseScratch) {
        let n = self.multibody().ndofs();
        scratch.displacement.clear();
        scratch.displacement.resize(n, 0.0);
        for ((joint, &i), &qi) in self.morphology.joints.iter().zip(&self.dof_index).zip(q) {
            scratch.displacement[i] = joint.sign * qi;
        }
    }

    /// Pose (in the plane frame) of the body of link `link` (0-based) at
    /// joint angles `q`: its origin is the link's joint, its +x the link.
    fn link_pose(&self, q: &[f64], link: usize, scratch: &mut PoseScratch) -> Pose {
        self.fill_displacement(q, scratch);
        self.multibody().forward_kinematics_single_branch(
            &self.bodies,
            &self.branch[..link + 2],
            Some(&scratch.displacement),
            None,
        )
    }

    /// End-effector position at joint angles `q` (one per joint, radians),
    /// computed by rapier's multibody forward kinematics.
    ///
    /// # Panics
    /// If `q.len()` differs from [`Arm::dofs`].
    pub fn end_effector(&self, q: &[f64]) -> [f64; 2] {
        self.end_effector_with(q, &mut PoseScratch::default())
    }

    /// [`Arm::end_effector`] reusing `scratch`: no allocation after the first call.
    pub fn end_effector_with(&self, q: &[f64], scratch: &mut PoseScratch) -> [f64; 2] {
        assert_eq!(q.len(), self.dofs(), "one angle per joint");
        let last = self.dofs() - 1;
        let pose = self.link_pose(q, last, scratch);
        let tip = pose.transform_point(Vector::new(self.morphology.links[last].length, 0.0));
        [tip.x, tip.y]
    }

    /// The end effector at `q` by the chosen forward kinematics.
    pub fn end_effector_by(&self, kinematics: Kinematics, q: &[f64], scratch: &mut PoseScratch) -> [f64; 2] {
        match kinematics {
            Kinematics::Rapier => self.end_effector_with(q, scratch),
            Kinematics::Analytic => self.morphology.end_effector(q),
        }
    }

    /// Positions of the base joint, every further joint and the tip at
    /// joint angles `q`: `dofs() + 1` points, from rapier's forward kinematics.
    pub fn joint_positions(&self, q: &[f64]) -> Vec<[f64; 2]> {
        assert_eq!(q.len(), self.dofs(), "one angle per joint");
        let mut scratch = PoseScratch::default();
        let mut out = Vec::with_capacity(self.dofs() + 1);
        for i in 0..self.dofs() {
            let p = self.link_pose(q, i, &mut scratch).translation;
            out.push([p.x, p.y]);
        }
        out.push(self.end_effector_with(q, &mut scratch));
        out
    }
}
