//! The paper's three arms.

/// The three morphologies of the paper (SPEC §1), each with 6 joints and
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

    /// The short name used for files and reports: `human`, `equidistant`,
    /// `inverted_human`.
    pub fn name(self) -> &'static str {
        match self {
            PaperArm::Human => "human",
            PaperArm::Equidistant => "equidistant",
            PaperArm::InvertedHuman => "inverted_human",
        }
    }
}
