//! The morphology of an arm: a planar serial chain.
//!
//! A [`Morphology`] is what the rest of the crate needs to know about an arm:
//! the movable joints from shoulder to tip, each link's length in the arm's
//! plane, its mass properties and the joint limits. It is read from a URDF
//! file with urdf-rs and validated:
//!
//! * the links form one tree with a single root (an undeclared parent link
//!   such as `world` is the fixed base); the joints of the arm lie on one
//!   path from the root (side branches of fixed links are ignored);
//! * the joints of the arm are `revolute` or `continuous` ones, all of them
//!   or those a [`Selection`](crate::model::Selection) picks (the others are
//!   locked); a revolute joint without limits is unlimited; `fixed` and
//!   locked joints are merged into their parent link; `prismatic`,
//!   `floating`, `planar` and `spherical` joints are refused between the
//!   base and the tip and ignored elsewhere;
//! * all axes of the arm are parallel to one direction `n` (either sign): the
//!   plane of the arm is the plane through the first joint orthogonal to `n`;
//!   a joint whose axis is `-n` turns the other way, which is taken care of;
//! * the arm's plane frame has its origin at the first joint, its +x axis
//!   from the first joint to the tip in the zero posture, and +y = n × x;
//! * the link driven by joint `i` reaches from joint `i` to joint `i + 1`,
//!   and the last one from the last joint to the tip (the rule of
//!   [`Loader`](crate::model::Loader): an end-effector link, or the far
//!   end of the last link's shape). Lengths are measured in the plane;
//!   offsets along `n` are allowed and reported in [`LoadInfo`].
//!
//! What the loader assumed is in [`Morphology::info`] ([`LoadInfo`], its
//! [`Note`](crate::model::Note)s).
//!
//! # Limitations
//! `<mimic>`, `<calibration>` and `<safety_controller>` are ignored.
//! `package://` URIs and xacro are never resolved (no ROS tools are called).
//! The collision geometry of a link only gives the radius of the capsule the
//! physics uses along the link. Visual (or collision) shapes and material
//! colours are kept for viewers ([`LinkSpec::shapes`], [`Morphology::base_shapes`]);
//! otherwise a shape is used only as the tip's end when no end-effector link
//! says where the tip is.

use crate::error::{MorphologyError, ParameterError};
use crate::model::selection::LoadInfo;
use crate::model::shapes::LinkShape;

/// Tolerance, relative to the arm's size, below which a length counts as zero.
pub(crate) const LENGTH_EPS: f64 = 1e-9;
/// Tolerance on |a × n| for two unit axes to count as parallel.
pub(crate) const PARALLEL_EPS: f64 = 1e-6;

/// One movable joint of the chain.
///
/// Read it through [`Morphology::joints`]; change one with
/// [`Morphology::with_joint`], which checks the result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct JointSpec {
    /// The joint's URDF name.
    pub name: String,
    /// `true` for a joint without position limits: a `continuous` joint, or
    /// a `revolute` one whose limits are missing or 0/0 (a loader note says so).
    pub continuous: bool,
    /// Lower position limit in radians (`-inf` for a continuous joint).
    pub lower: f64,
    /// Upper position limit in radians (`+inf` for a continuous joint).
    pub upper: f64,
    /// Maximum effort (torque, N m) from `<limit effort>`; 0 when not given.
    pub effort: f64,
    /// Maximum velocity (rad/s) from `<limit velocity>`; 0 when not given.
    pub velocity: f64,
    /// Viscous damping from `<dynamics damping>`; 0 when not given.
    pub damping: f64,
    /// Coulomb friction from `<dynamics friction>`; 0 when not given.
    pub friction: f64,
    /// +1 when the URDF axis is the plane normal, -1 when it is its opposite:
    /// a positive URDF angle turns the arm by `sign * q` in the plane.
    pub sign: f64,
}

/// One link of the chain: the rigid segment driven by one movable joint,
/// with every fixed child merged into it.
///
/// Read it through [`Morphology::links`]; change one with
/// [`Morphology::with_link`], which checks the result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct LinkSpec {
    /// The URDF name of the link the joint drives.
    pub name: String,
    /// Length in the plane, from this link's joint to the next joint or the tip.
    pub length: f64,
    /// Angle of the link in the plane relative to the previous link in the
    /// zero posture (for the first link: relative to the plane's +x).
    /// Zero for a straight arm.
    pub rest_angle: f64,
    /// Total mass (kg) of the link and its merged fixed children.
    pub mass: f64,
    /// Centre of mass in the link frame (origin at the joint, +x along the link).
    pub com: [f64; 2],
    /// Moment of inertia about the plane normal through the centre of mass.
    pub inertia: f64,
    /// Radius of the collision capsule along the link, from the URDF's
    /// `<collision>` geometry, if any.
    pub collision_radius: Option<f64>,
    /// The URDF's shapes of this link and the fixed links merged into it,
    /// in the link frame, for viewers (see [`LinkShape`](crate::model::LinkShape)); not
    /// part of the morphology's fingerprint.
    #[serde(skip)]
    pub shapes: Vec<LinkShape>,
}

/// A planar serial chain of revolute joints, validated from a URDF.
///
/// Every `Morphology` is valid: the loader ([`Morphology::loader`]),
/// [`Morphology::paper`], [`Morphology::planar_chain`] and the editors
/// [`Morphology::with_joint`] and [`Morphology::with_link`] all check the
/// invariants (one link per joint, at least one joint, finite positive
/// lengths, consistent limits, a unit plane normal) before they return one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Morphology {
    /// The robot's name from `<robot name>`.
    pub(crate) name: String,
    /// Movable joints, proximal (shoulder) first.
    pub(crate) joints: Vec<JointSpec>,
    /// Links, `links[i]` driven by `joints[i]`.
    pub(crate) links: Vec<LinkSpec>,
    /// The URDF link whose origin is the end effector.
    pub(crate) tip_link: String,
    /// The plane normal in the URDF root frame (unit vector).
    pub(crate) normal: [f64; 3],
    /// The URDF's shapes of the fixed base (the links before the first
    /// joint), in the plane frame, for viewers; not part of the fingerprint.
    #[serde(skip)]
    pub(crate) base_shapes: Vec<LinkShape>,
    /// What the URDF loader found and assumed (base, plane axes, locked
    /// joints, out-of-plane offsets, notes). Descriptive only: left out of
    /// serialisation (and so of study fingerprints).
    #[serde(skip)]
    pub(crate) info: LoadInfo,
}

impl Morphology {
    /// A straight planar chain with the given link lengths, for tests and
    /// quick experiments without a file: unit mass per unit length, thin-rod
    /// inertia, joints limited to ±π.
    pub fn planar_chain(name: &str, lengths: &[f64]) -> Result<Self, MorphologyError> {
        if lengths.is_empty() {
            return Err(MorphologyError::NoMovableJoint);
        }
        let mut joints = Vec::new();
        let mut links = Vec::new();
        for (i, &l) in lengths.iter().enumerate() {
            let link = format!("link{}", i + 1);
            finite(l, || format!("link '{link}' length"))?;
            if l <= LENGTH_EPS {
                return Err(MorphologyError::ZeroLengthLink { link });
            }
            joints.push(JointSpec {
                name: format!("joint{}", i + 1),
                continuous: false,
                lower: -std::f64::consts::PI,
                upper: std::f64::consts::PI,
                effort: 100.0,
                velocity: 100.0,
                damping: 0.0,
                friction: 0.0,
                sign: 1.0,
            });
            links.push(LinkSpec {
                name: link,
                length: l,
                rest_angle: 0.0,
                mass: l,
                com: [l / 2.0, 0.0],
                inertia: l * l * l / 12.0,
                collision_radius: None,
                shapes: Vec::new(),
            });
        }
        let chain = Self {
            name: name.to_string(),
            joints,
            links,
            tip_link: "tip".into(),
            normal: [0.0, 0.0, 1.0],
            base_shapes: Vec::new(),
            info: LoadInfo {
                base_link: "base".into(),
                plane_x: [1.0, 0.0, 0.0],
                world_up: [0.0, 0.0, 1.0],
                out_of_plane: vec![0.0; lengths.len() + 1],
                ..LoadInfo::default()
            },
        };
        // A sum of finite lengths can still overflow.
        chain.validate()?;
        Ok(chain)
    }

    /// Checks the invariants every morphology obeys: at least one joint,
    /// one link per joint, finite positive link lengths with a finite sum,
    /// finite rest angles, centres of mass and collision radii, non-negative
    /// masses and inertias, limits `lower < upper` (or a continuous joint),
    /// non-negative effort, velocity, damping and friction, joint signs of
    /// ±1 and a unit plane normal. Every constructor and editor ends with
    /// this check.
    pub(crate) fn validate(&self) -> Result<(), MorphologyError> {
        let bad = |element: String, value: f64, why: &'static str| {
            Err(MorphologyError::InvalidNumber { element, value, why })
        };
        if self.joints.is_empty() {
            return Err(MorphologyError::NoMovableJoint);
        }
        if self.links.len() != self.joints.len() {
            return bad(
                "the morphology's links".into(),
                self.links.len() as f64,
                "there must be exactly one link per joint",
            );
        }
        for l in &self.links {
            let el = |what: &str| format!("link '{}' {what}", l.name);
            if !l.length.is_finite() {
                return bad(
                    el("length"),
                    l.length,
                    "a link length must be finite (are the <origin> coordinates too large?)",
                );
            }
            if l.length <= 0.0 {
                return Err(MorphologyError::ZeroLengthLink { link: l.name.clone() });
            }
            for (v, what) in [
                (l.rest_angle, "rest angle"),
                (l.com[0], "centre of mass x"),
                (l.com[1], "centre of mass y"),
            ] {
                if !v.is_finite() {
                    return bad(
                        el(what),
                        v,
                        "must be a finite number (are the numbers too large?)",
                    );
                }
            }
            for (v, what) in [(l.mass, "mass"), (l.inertia, "inertia")] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(
                        el(what),
                        v,
                        "must be a finite number >= 0 (are the numbers too large?)",
                    );
                }
            }
            if let Some(r) = l.collision_radius
                && !(r.is_finite() && r > 0.0)
            {
                return bad(el("collision radius"), r, "must be a finite number > 0");
            }
        }
        let total = self.total_length();
        if !total.is_finite() {
            return bad(
                "the arm's total length".into(),
                total,
                "must be finite (are the <origin> coordinates too large?)",
            );
        }
        for j in &self.joints {
            let el = |what: &str| format!("joint '{}' {what}", j.name);
            if j.continuous {
                if j.lower != f64::NEG_INFINITY || j.upper != f64::INFINITY {
                    return bad(
                        el("limits"),
                        j.lower,
                        "a continuous joint has no limits (-inf, inf)",
                    );
                }
            } else if !(j.lower.is_finite() && j.upper.is_finite() && j.lower < j.upper) {
                return Err(MorphologyError::InvalidLimits {
                    joint: j.name.clone(),
                    lower: j.lower,
                    upper: j.upper,
                });
            }
            for (v, what) in [
                (j.effort, "effort"),
                (j.velocity, "velocity"),
                (j.damping, "damping"),
                (j.friction, "friction"),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(el(what), v, "must be a finite number >= 0");
                }
            }
            if j.sign != 1.0 && j.sign != -1.0 {
                return bad(el("sign"), j.sign, "must be +1 or -1");
            }
        }
        let n = self.normal;
        let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let off = (norm - 1.0).abs();
        if off.is_nan() || off >= 1e-9 {
            return bad("the plane normal".into(), norm, "must be a unit vector");
        }
        Ok(())
    }

    /// The robot's name from `<robot name>`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The movable joints, proximal (shoulder) first.
    pub fn joints(&self) -> &[JointSpec] {
        &self.joints
    }

    /// The links, `links()[i]` driven by `joints()[i]`.
    pub fn links(&self) -> &[LinkSpec] {
        &self.links
    }

    /// The URDF link whose origin is the end effector.
    pub fn tip_link(&self) -> &str {
        &self.tip_link
    }

    /// The plane normal in the URDF root frame (unit vector).
    pub fn normal(&self) -> [f64; 3] {
        self.normal
    }

    /// The URDF's shapes of the fixed base (the links before the first
    /// joint), in the plane frame, for viewers.
    pub fn base_shapes(&self) -> &[LinkShape] {
        &self.base_shapes
    }

    /// What the URDF loader found and assumed: base, plane axes, locked
    /// joints, out-of-plane offsets and every [`Note`](crate::model::Note).
    pub fn info(&self) -> &LoadInfo {
        &self.info
    }

    /// The same arm with joint `index` (0: the shoulder) changed by `edit`,
    /// checked like a loaded one: for instance a weaker elbow, or limits
    /// for a study of their effect.
    ///
    /// ```
    /// use pdff::model::{Morphology, PaperArm};
    ///
    /// let arm = Morphology::paper(PaperArm::Human)?.with_joint(1, |elbow| elbow.effort = 0.5)?;
    /// assert_eq!(arm.joints()[1].effort, 0.5);
    /// // Limits that cross are refused.
    /// assert!(arm.with_joint(0, |j| (j.lower, j.upper) = (1.0, -1.0)).is_err());
    /// # Ok::<(), pdff::error::MorphologyError>(())
    /// ```
    pub fn with_joint(
        &self,
        index: usize,
        edit: impl FnOnce(&mut JointSpec),
    ) -> Result<Self, MorphologyError> {
        let mut edited = self.clone();
        let joint = edited
            .joints
            .get_mut(index)
            .ok_or_else(|| no_such("joint", index, self.dofs()))?;
        edit(joint);
        edited.validate()?;
        Ok(edited)
    }

    /// The same arm with link `index` (0: the upper arm) changed by `edit`,
    /// checked like a loaded one (see [`Morphology::with_joint`]).
    pub fn with_link(&self, index: usize, edit: impl FnOnce(&mut LinkSpec)) -> Result<Self, MorphologyError> {
        let mut edited = self.clone();
        let link = edited
            .links
            .get_mut(index)
            .ok_or_else(|| no_such("link", index, self.dofs()))?;
        edit(link);
        edited.validate()?;
        Ok(edited)
    }

    /// Number of movable joints (degrees of freedom).
    pub fn dofs(&self) -> usize {
        self.joints.len()
    }

    /// Link lengths in the plane, proximal first.
    pub fn lengths(&self) -> Vec<f64> {
        self.links.iter().map(|l| l.length).collect()
    }

    /// Sum of the link lengths: the reach of the straight arm.
    pub fn total_length(&self) -> f64 {
        self.links.iter().map(|l| l.length).sum()
    }

    /// The arm's length scale: its reach ([`Morphology::total_length`])
    /// rounded to 12 significant digits, the unit of distances in the reach
    /// cost. The rounding makes an arm whose links add up to 1 up to
    /// floating-point rounding (the paper's arms: their lengths are
    /// normalised in the file) have a scale of exactly 1, so that their costs
    /// are the paper's formula bit for bit; it changes any other scale by less
    /// than 5e-13 of itself.
    pub fn length_scale(&self) -> f64 {
        let reach = self.total_length();
        if !(reach.is_finite() && reach > 0.0) {
            return reach;
        }
        let digits = 11 - reach.log10().floor() as i32;
        let factor = 10f64.powi(digits);
        let rounded = (reach * factor).round() / factor;
        if rounded.is_finite() && rounded > 0.0 {
            rounded
        } else {
            reach
        }
    }

    /// `true` when every link rests straight along its predecessor (the
    /// paper's arms), so that the zero posture is a straight line along +x.
    pub fn is_straight(&self) -> bool {
        self.links.iter().all(|l| l.rest_angle.abs() < 1e-12)
    }

    /// Planar forward kinematics computed analytically (no physics engine):
    /// the positions of the base, every further joint and the tip, in the
    /// plane frame. `q` holds one angle per joint in the URDF's sign
    /// convention, or it is an error (as for [`Arm`](crate::sim::Arm)).
    pub fn joint_positions(&self, q: &[f64]) -> Result<Vec<[f64; 2]>, ParameterError> {
        self.check_angles(q)?;
        Ok(self.joint_positions_unchecked(q))
    }

    /// [`Morphology::joint_positions`] without checking `q`'s length: missing
    /// angles end the chain early, extra ones are ignored.
    pub(crate) fn joint_positions_unchecked(&self, q: &[f64]) -> Vec<[f64; 2]> {
        std::iter::once([0.0, 0.0]).chain(self.link_ends(q)).collect()
    }

    /// The end effector's position (analytic forward kinematics, no
    /// allocation) at `q`, one angle per joint, or an error (as for
    /// [`Arm`](crate::sim::Arm)).
    pub fn end_effector(&self, q: &[f64]) -> Result<[f64; 2], ParameterError> {
        self.check_angles(q)?;
        Ok(self.end_effector_unchecked(q))
    }

    /// [`Morphology::end_effector`] without checking `q`'s length, for hot
    /// loops whose angles have the arm's size (the rollouts'): missing
    /// angles give the tip of the links they reach, extra ones are ignored.
    pub(crate) fn end_effector_unchecked(&self, q: &[f64]) -> [f64; 2] {
        self.link_ends(q).last().unwrap_or([0.0, 0.0])
    }

    /// The far end of the first link at angles `q` (one per joint).
    pub(crate) fn first_link_end_unchecked(&self, q: &[f64]) -> [f64; 2] {
        self.link_ends(q).next().unwrap_or([0.0, 0.0])
    }

    /// Checks that `q` holds one angle per joint: the error of every
    /// forward kinematics, analytic and rapier's.
    pub(crate) fn check_angles(&self, q: &[f64]) -> Result<(), ParameterError> {
        if q.len() == self.dofs() {
            Ok(())
        } else {
            Err(ParameterError::new(
                "q",
                format!("{} angles", q.len()),
                "give one angle per joint of the arm",
            ))
        }
    }

    /// The far end of every link at angles `q`, proximal first.
    fn link_ends<'a>(&'a self, q: &'a [f64]) -> impl Iterator<Item = [f64; 2]> + 'a {
        self.links.iter().zip(&self.joints).zip(q).scan(
            (0.0, 0.0, 0.0),
            |(x, y, angle), ((link, joint), qi)| {
                *angle += link.rest_angle + joint.sign * qi;
                let (sin, cos) = angle.sin_cos();
                *x += link.length * cos;
                *y += link.length * sin;
                Some([*x, *y])
            },
        )
    }
}

/// The error for an index past the arm's `count` joints or links.
fn no_such(what: &'static str, index: usize, count: usize) -> MorphologyError {
    MorphologyError::NoSuchIndex { what, index, count }
}

/// `value` if it is finite, else an [`MorphologyError::InvalidNumber`] naming `element`.
pub(crate) fn finite(value: f64, element: impl FnOnce() -> String) -> Result<f64, MorphologyError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MorphologyError::InvalidNumber {
            element: element(),
            value,
            why: "must be a finite number",
        })
    }
}
