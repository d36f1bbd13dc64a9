//! The kinematic arm: a [`Morphology`] instantiated as a rapier2d multibody
//! chain by [`Chain::insert`] (with a capsule collider along every link).
//!
//! In the kinematic mode used by the paper, the arm is posed by giving
//! joint angles: rapier's multibody forward kinematics
//! ([`Multibody::forward_kinematics_single_branch`]) turns them into link
//! poses without stepping any physics. The multibody's own generalized
//! coordinates stay at zero and the angles are passed as a displacement, so
//! posing is a pure function of the angles.

use rapier2d_f64::prelude::*;

use crate::error::{ChainError, Error, ParameterError};
use crate::model::Morphology;
use crate::sim::chain::{Chain, ChainOptions};

/// A planar arm as a rapier2d multibody.
#[derive(Clone)]
pub struct Arm {
    morphology: Morphology,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    multibodies: MultibodyJointSet,
    chain: Chain,
    /// Multibody link ids from the base to the last arm link.
    branch: Vec<usize>,
}

impl std::fmt::Debug for Arm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Arm")
            .field("morphology", &self.morphology.name)
            .field("dofs", &self.dofs())
            .finish_non_exhaustive()
    }
}

/// Which forward kinematics a rollout uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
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
pub(crate) struct PoseScratch {
    displacement: Vec<f64>,
}

impl Arm {
    /// Builds the multibody chain of `morphology` (with a capsule collider
    /// along every link, no joint limits).
    pub fn new(morphology: &Morphology) -> Result<Self, Error> {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibodies = MultibodyJointSet::new();
        let options = ChainOptions {
            colliders: true,
            limits: false,
        };
        let chain = Chain::insert(morphology, options, &mut bodies, &mut colliders, &mut multibodies)?;
        let mb = multibodies
            .get_multibody(chain.multibody)
            .ok_or_else(|| ChainError {
                arm: morphology.name.clone(),
                why: "the multibody was not created",
            })?;
        let mut branch = vec![mb.root().link_id()];
        branch.extend(&chain.link_ids);
        Ok(Self {
            morphology: morphology.clone(),
            bodies,
            colliders,
            multibodies,
            chain,
            branch,
        })
    }

    /// The morphology this arm was built from.
    pub fn morphology(&self) -> &Morphology {
        &self.morphology
    }

    /// Number of joints.
    pub fn dofs(&self) -> usize {
        self.chain.link_bodies.len()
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

    /// The handles of the chain: base, link bodies and colliders, multibody.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    fn multibody(&self) -> &Multibody {
        // `new` checked that the multibody exists; the sets are never changed.
        &self.multibodies[self.chain.multibody]
    }

    fn fill_displacement(&self, q: &[f64], scratch: &mut PoseScratch) {
        let n = self.multibody().ndofs();
        scratch.displacement.clear();
        scratch.displacement.resize(n, 0.0);
        for ((joint, &i), &qi) in self.morphology.joints.iter().zip(&self.chain.dof_index).zip(q) {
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
    pub fn end_effector(&self, q: &[f64]) -> Result<[f64; 2], ParameterError> {
        self.end_effector_with(q, &mut PoseScratch::default())
    }

    /// [`Arm::end_effector`] for hot loops: reuses `scratch`, so that it
    /// allocates nothing after the first call.
    pub(crate) fn end_effector_with(
        &self,
        q: &[f64],
        scratch: &mut PoseScratch,
    ) -> Result<[f64; 2], ParameterError> {
        self.check(q)?;
        Ok(self.pose_tip(q, scratch))
    }

    /// The end effector at `q` without checking its length: missing angles
    /// count as 0, extra ones are ignored.
    fn pose_tip(&self, q: &[f64], scratch: &mut PoseScratch) -> [f64; 2] {
        let last = self.dofs() - 1;
        let pose = self.link_pose(q, last, scratch);
        let tip = pose.transform_point(Vector::new(self.morphology.links[last].length, 0.0));
        [tip.x, tip.y]
    }

    /// The end effector at `q` by the chosen forward kinematics, without
    /// checking `q`'s length (the rollouts' angles have the arm's).
    pub(crate) fn end_effector_by(
        &self,
        kinematics: Kinematics,
        q: &[f64],
        scratch: &mut PoseScratch,
    ) -> [f64; 2] {
        match kinematics {
            Kinematics::Rapier => self.pose_tip(q, scratch),
            Kinematics::Analytic => self.morphology.end_effector_unchecked(q),
        }
    }

    /// Positions of the base joint, every further joint and the tip at
    /// joint angles `q`: `dofs() + 1` points, from rapier's forward kinematics.
    pub fn joint_positions(&self, q: &[f64]) -> Result<Vec<[f64; 2]>, ParameterError> {
        self.check(q)?;
        let mut scratch = PoseScratch::default();
        let mut out = Vec::with_capacity(self.dofs() + 1);
        for i in 0..self.dofs() {
            let p = self.link_pose(q, i, &mut scratch).translation;
            out.push([p.x, p.y]);
        }
        out.push(self.pose_tip(q, &mut scratch));
        Ok(out)
    }

    fn check(&self, q: &[f64]) -> Result<(), ParameterError> {
        self.morphology.check_angles(q)
    }
}
