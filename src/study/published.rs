//! The numbers the paper publishes ([the model](crate::guide::presets#the-model-as-the-paper-states-it)), for side-by-side reports:
//! the optimisation study (E1) and the joint interactions (E3).

/// A published peak of relative exploration.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct PublishedPeak {
    /// Joint number, from 1.
    pub joint: usize,
    /// Peak value of `lambda_m / Σ lambda`.
    pub value: f64,
    /// Update of the peak.
    pub update: usize,
}

/// What the paper reports for one arm in the optimisation study (E1).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PublishedE1 {
    /// The arm's short name (`human`, `equidistant`, `inverted_human`).
    pub arm: &'static str,
    /// The peaks the text gives numerically.
    pub peaks: &'static [PublishedPeak],
    /// The order of the peaks, as printed.
    pub order: &'static [usize],
    /// The text's qualitative statement about the peak values.
    pub statement: &'static str,
}

/// E1, per arm, as published.
pub const E1: [PublishedE1; 3] = [
    PublishedE1 {
        arm: "human",
        peaks: &[
            PublishedPeak {
                joint: 1,
                value: 0.56,
                update: 7,
            },
            PublishedPeak {
                joint: 2,
                value: 0.42,
                update: 18,
            },
            PublishedPeak {
                joint: 3,
                value: 0.26,
                update: 27,
            },
        ],
        order: &[1, 2, 3, 5, 4],
        statement: "j1 0.56 @ 7, j2 0.42 @ 18, j3 0.26 @ 27; j6 peaks at update 1",
    },
    PublishedE1 {
        arm: "equidistant",
        peaks: &[],
        order: &[2, 3, 4, 1, 5, 6],
        statement: "no peak above 0.3",
    },
    PublishedE1 {
        arm: "inverted_human",
        peaks: &[],
        order: &[3, 4, 5, 6, 1, 2],
        statement: "j6 above 0.42 around update 50; the others below 0.3",
    },
];

/// The paper's statement on total exploration: it rises, peaks around
/// updates 20-25, then falls.
pub const E1_TOTAL_PEAK_UPDATES: (usize, usize) = (20, 25);

/// The published E1 numbers of an arm, by short name.
pub fn e1(arm: &str) -> Option<&'static PublishedE1> {
    E1.iter().find(|p| p.arm == arm)
}

/// A published ratio of the joint-interaction analysis (E3).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct PublishedInteraction {
    /// What it is, as the report's table names it.
    pub quantity: &'static str,
    /// The arm's short name.
    pub arm: &'static str,
    /// The (proximal, distal) pair, joints from 1; `None` for the median over all pairs.
    pub pair: Option<(usize, usize)>,
    /// The published ratio of unchanged rankings.
    pub value: f64,
}

/// E3 as published: two pairs of the human arm and the medians.
pub const E3: [PublishedInteraction; 5] = [
    PublishedInteraction {
        quantity: "human (1,3)",
        arm: "human",
        pair: Some((1, 3)),
        value: 0.89,
    },
    PublishedInteraction {
        quantity: "human (1,6)",
        arm: "human",
        pair: Some((1, 6)),
        value: 0.98,
    },
    PublishedInteraction {
        quantity: "median, human",
        arm: "human",
        pair: None,
        value: 0.89,
    },
    PublishedInteraction {
        quantity: "median, equidistant",
        arm: "equidistant",
        pair: None,
        value: 0.79,
    },
    PublishedInteraction {
        quantity: "median, inverted_human",
        arm: "inverted_human",
        pair: None,
        value: 0.70,
    },
];

/// The paper's threshold in "no peak above 0.3" (equidistant) and "the
/// others below 0.3" (inverted human).
pub const LOW_PEAK: f64 = 0.3;

/// The paper's "joint 6 above 0.42" (inverted human).
pub const INVERTED_J6_ABOVE: f64 = 0.42;

/// The paper says joint 6 of the inverted arm peaks "around update 50";
/// pdff reads "around" as within 15 updates, 35 to 65 (the paper gives no
/// tolerance).
pub const INVERTED_J6_AROUND: (usize, usize) = (35, 65);
