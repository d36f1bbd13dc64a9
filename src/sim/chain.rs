//! The one builder of an arm's rapier2d multibody chain.
//!
//! [`Chain::insert`] turns a [`Morphology`] into rapier objects inside sets
//! that the caller owns (as rapier's own URDF loader does): a fixed base
//! body at the plane's origin, one dynamic body per link with the URDF's
//! mass properties, revolute multibody joints whose frames come from the
//! link lengths and rest angles (the body frame of link `i` has its origin at
//! joint `i` and its +x axis along the link), and optionally a capsule
//! collider along every link and the joints' position limits. The kinematic
//! [`Arm`](crate::sim::Arm) and the dynamic
//! [`DynamicArm`](crate::sim::DynamicArm) are both built by it.
//!
//! Every chain has the URDF's viscous joint damping in place of rapier's
//! default 0.1 per dof, contacts between jointed bodies and self-contacts
//! off, and bodies that never sleep. After building, one forward kinematics
//! pass fixes the root (until then rapier counts it as a free joint), so
//! the dof indices in [`Chain::dof_index`] are final.

use rapier2d_f64::prelude::*;

use crate::error::ChainError;
use crate::model::Morphology;

/// Radius of a link's collision capsule when the URDF gives none.
pub const DEFAULT_LINK_RADIUS: f64 = 0.01;

/// What [`Chain::insert`] builds besides bodies and joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct ChainOptions {
    /// A capsule collider along every link (radius from the URDF's
    /// `<collision>`, else [`DEFAULT_LINK_RADIUS`]; density 0, so the
    /// bodies keep the URDF's mass properties; no friction).
    pub colliders: bool,
    /// The revolute joints' position limits (continuous joints have none).
    pub limits: bool,
}

/// Handles of one arm's chain in the caller's rapier sets.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Chain {
    /// The fixed base body.
    pub base: RigidBodyHandle,
    /// The link bodies, proximal first.
    pub link_bodies: Vec<RigidBodyHandle>,
    /// The link colliders (empty without [`ChainOptions::colliders`]).
    pub link_colliders: Vec<ColliderHandle>,
    /// The multibody holding the chain.
    pub multibody: MultibodyIndex,
    /// The multibody link id of every link body, proximal first.
    pub link_ids: Vec<usize>,
    /// The generalized-coordinate index of every joint.
    pub dof_index: Vec<usize>,
}

impl Chain {
    /// Builds the chain of `morphology` into the given sets.
    pub fn insert(
        morphology: &Morphology,
        options: ChainOptions,
        bodies: &mut RigidBodySet,
        colliders: &mut ColliderSet,
        multibodies: &mut MultibodyJointSet,
    ) -> Result<Chain, ChainError> {
        let refused = |why| ChainError {
            arm: morphology.name.clone(),
            why,
        };
        let base = bodies.insert(RigidBodyBuilder::fixed().build());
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
            if options.colliders {
                let radius = link.collision_radius.unwrap_or(DEFAULT_LINK_RADIUS);
                let collider = ColliderBuilder::capsule_from_endpoints(
                    Vector::ZERO,
                    Vector::new(link.length, 0.0),
                    radius,
                )
                .density(0.0)
                .friction(0.0)
                .build();
                link_colliders.push(colliders.insert_with_parent(collider, handle, bodies));
            }
            let mut builder = RevoluteJointBuilder::new()
                .local_anchor1(Vector::new(parent_length, 0.0))
                .local_anchor2(Vector::ZERO)
                .contacts_enabled(false);
            if options.limits && !joint.continuous {
                // Plane coordinates are `sign * q`: a flipped axis swaps the limits.
                let (a, b) = (joint.sign * joint.lower, joint.sign * joint.upper);
                builder = builder.limits([a.min(b), a.max(b)]);
            }
            let mut data = builder.build();
            data.data.local_frame1 = Pose::new(Vector::new(parent_length, 0.0), link.rest_angle);
            multibodies
                .insert(parent, handle, data, true)
                .ok_or_else(|| refused("a link could not be attached to its parent"))?;
            link_bodies.push(handle);
            parent = handle;
            parent_length = link.length;
        }
        let multibody = multibodies
            .rigid_body_link(base)
            .ok_or_else(|| refused("the base is not the multibody's root"))?
            .multibody;
        let link_ids = link_bodies
            .iter()
            .map(|h| multibodies.rigid_body_link(*h).map(|l| l.id))
            .collect::<Option<Vec<usize>>>()
            .ok_or_else(|| refused("a link body is not in the multibody"))?;
        let mb = multibodies
            .get_multibody_mut(multibody)
            .ok_or_else(|| refused("the multibody was not created"))?;
        mb.set_self_contacts_enabled(false);
        // Until the first forward kinematics the root counts as a free
        // joint; this call makes it fixed so the dof indices are final.
        mb.forward_kinematics(bodies, true);
        mb.update_rigid_bodies(bodies, true);
        let dof_index = link_ids
            .iter()
            .map(|&id| mb.link(id).map(|l| l.assembly_id()))
            .collect::<Option<Vec<usize>>>()
            .ok_or_else(|| refused("a link is missing from the multibody"))?;
        let damping = mb.damping_mut();
        damping.fill(0.0);
        for (&i, j) in dof_index.iter().zip(&morphology.joints) {
            damping[i] = j.damping;
        }
        Ok(Chain {
            base,
            link_bodies,
            link_colliders,
            multibody,
            link_ids,
            dof_index,
        })
    }
}
