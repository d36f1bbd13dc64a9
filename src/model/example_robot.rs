//! The example robots shipped in `urdf/robots/`, compiled into the
//! library: arms with the kinematics of robots that robotics projects
//! publish (UR5, Franka Panda, KUKA iiwa 14, each learned through a planar
//! sub-chain of three parallel joints) and the ROS tutorials' planar ones
//! (acrobot, rrbot, double pendulum), each standing or hanging in its own
//! world under its own gravity. `pdff robots` studies them beside the
//! paper's arms.

use crate::error::MorphologyError;
use crate::model::morphology::Morphology;
use crate::model::selection::Selection;

/// One of the example robots (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ExampleRobot {
    /// The UR5's kinematics, through shoulder lift, elbow and wrist 1.
    UrLike,
    /// The Franka Panda's kinematics, through joints 2, 4 and 6 (the hand
    /// is the tip).
    PandaLike,
    /// The KUKA iiwa 14's kinematics, through joints 2, 4 and 6 (the flange
    /// is the tip).
    IiwaLike,
    /// The two-link acrobot, hanging.
    Acrobot,
    /// Gazebo's two-link rrbot, standing.
    Rrbot,
    /// A two-link double pendulum, hanging.
    DoublePendulum,
}

impl ExampleRobot {
    /// All six, the 3-D arms first.
    pub const ALL: [ExampleRobot; 6] = [
        Self::UrLike,
        Self::PandaLike,
        Self::IiwaLike,
        Self::Acrobot,
        Self::Rrbot,
        Self::DoublePendulum,
    ];

    /// Its name in files and seeds: the URDF file's stem (`ur_like`, ...).
    pub const fn name(self) -> &'static str {
        match self {
            Self::UrLike => "ur_like",
            Self::PandaLike => "panda_like",
            Self::IiwaLike => "iiwa_like",
            Self::Acrobot => "acrobot",
            Self::Rrbot => "rrbot",
            Self::DoublePendulum => "double_pendulum",
        }
    }

    /// Its name in tables: `UR-like (shoulder lift, elbow, wrist 1)`, ...
    pub const fn title(self) -> &'static str {
        match self {
            Self::UrLike => "UR-like (shoulder lift, elbow, wrist 1)",
            Self::PandaLike => "Panda-like (joints 2, 4, 6)",
            Self::IiwaLike => "iiwa-like (joints 2, 4, 6)",
            Self::Acrobot => "acrobot",
            Self::Rrbot => "rrbot",
            Self::DoublePendulum => "double pendulum",
        }
    }

    /// The joints it learns through (`None`: the whole chain).
    pub fn joints(self) -> Option<[&'static str; 3]> {
        match self {
            Self::UrLike => Some(["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]),
            Self::PandaLike => Some(["panda_joint2", "panda_joint4", "panda_joint6"]),
            Self::IiwaLike => Some(["joint2", "joint4", "joint6"]),
            Self::Acrobot | Self::Rrbot | Self::DoublePendulum => None,
        }
    }

    /// Its URDF file (`urdf/robots/NAME.urdf` of the crate, compiled in).
    pub fn urdf(self) -> &'static str {
        match self {
            Self::UrLike => include_str!("../../urdf/robots/ur_like.urdf"),
            Self::PandaLike => include_str!("../../urdf/robots/panda_like.urdf"),
            Self::IiwaLike => include_str!("../../urdf/robots/iiwa_like.urdf"),
            Self::Acrobot => include_str!("../../urdf/robots/acrobot.urdf"),
            Self::Rrbot => include_str!("../../urdf/robots/rrbot.urdf"),
            Self::DoublePendulum => include_str!("../../urdf/robots/double_pendulum.urdf"),
        }
    }

    /// Its morphology: the URDF through its joints.
    pub fn morphology(self) -> Result<Morphology, MorphologyError> {
        let selection = match self.joints() {
            Some(joints) => Selection::joints(joints),
            None => Selection::all(),
        };
        Morphology::loader().selection(selection).text(self.urdf())
    }
}
