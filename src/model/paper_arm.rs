//! The paper's three arms, their URDF files compiled into the library.

/// The three morphologies of the paper ([the model](crate::guide::presets#the-model-as-the-paper-states-it)), each with 6 joints and
/// total length 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PaperArm {
    /// Relative lengths 1.5, 1.25, 0.4, 0.15, 0.15, 0.1 (upper arm, forearm,
    /// hand, finger phalanges), normalised to sum 1.
    Human,
    /// Six links of 1/6.
    Equidistant,
    /// The human lengths reversed: the longest link is the most distal.
    InvertedHuman,
}

impl PaperArm {
    /// All three, in the paper's order.
    pub const ALL: [PaperArm; 3] = [PaperArm::Human, PaperArm::Equidistant, PaperArm::InvertedHuman];

    /// Link lengths, proximal first, summing to 1.
    pub fn lengths(self) -> Vec<f64> {
        const HUMAN: [f64; 6] = [1.5, 1.25, 0.4, 0.15, 0.15, 0.1];
        let total: f64 = HUMAN.iter().sum();
        let human = HUMAN.map(|l| l / total);
        match self {
            PaperArm::Human => human.to_vec(),
            PaperArm::Equidistant => vec![1.0 / 6.0; 6],
            PaperArm::InvertedHuman => human.iter().rev().copied().collect(),
        }
    }

    /// The arm's URDF file (`urdf/NAME.urdf` of the crate, compiled in):
    /// what [`Morphology::paper`](crate::model::Morphology::paper) loads and
    /// `pdff urdf --paper NAME` writes out, written by
    /// [`planar_arm_urdf`](crate::model::planar_arm_urdf) from
    /// [`PaperArm::lengths`].
    pub fn urdf(self) -> &'static str {
        match self {
            PaperArm::Human => include_str!("../../urdf/human.urdf"),
            PaperArm::Equidistant => include_str!("../../urdf/equidistant.urdf"),
            PaperArm::InvertedHuman => include_str!("../../urdf/inverted_human.urdf"),
        }
    }

    /// The arm whose [`PaperArm::name`] is `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }

    /// The short name used for files and reports: `human`, `equidistant`,
    /// `inverted_human`.
    pub const fn name(self) -> &'static str {
        match self {
            PaperArm::Human => "human",
            PaperArm::Equidistant => "equidistant",
            PaperArm::InvertedHuman => "inverted_human",
        }
    }
}
