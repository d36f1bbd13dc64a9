//! The published claims of the optimisation study (E1), checked against a
//! measured study, in plain language.

use crate::study::published;
use crate::study::{ArmStudy, CurveStats};

/// Joint numbers as `1, 2, 3`.
pub(crate) fn order_string(order: &[usize]) -> String {
    order.iter().map(|j| j.to_string()).collect::<Vec<_>>().join(", ")
}

/// The measured peaks as `j1 0.56 [0.50-0.61] @ 7 [6-8], ...` (90%
/// bootstrap intervals in brackets).
pub(crate) fn peaks_string(summary: &crate::study::ArmSummary) -> String {
    summary
        .peaks
        .iter()
        .zip(&summary.peak_intervals)
        .map(|(p, i)| {
            format!(
                "j{} {:.2} [{:.2}-{:.2}] @ {} [{}-{}]",
                p.joint, p.value, i.value[0], i.value[1], p.update, i.update[0], i.update[1]
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Plain-language checks of the published claims against one measured arm
/// (none for an arm the paper does not study).
pub fn claims(study: &ArmStudy) -> Vec<String> {
    let s = &study.summary;
    let peak = |j: usize| s.peaks.get(j - 1);
    let mut out = Vec::new();
    let Some(published) = published::e1(&study.name) else {
        return out;
    };
    for p in published.peaks {
        if let Some(m) = peak(p.joint) {
            out.push(format!(
                "joint {}: published {:.2} @ {}, measured {:.2} @ {} (value {:+.2}, update {:+})",
                p.joint,
                p.value,
                p.update,
                m.value,
                m.update,
                m.value - p.value,
                m.update as i64 - p.update as i64
            ));
        }
    }
    let same = s.order == published.order;
    out.push(format!(
        "order of peaks: published {}, measured {} ({})",
        order_string(published.order),
        order_string(&s.order),
        if same {
            "same".to_string()
        } else {
            let prefix = s
                .order
                .iter()
                .zip(published.order)
                .take_while(|(a, b)| a == b)
                .count();
            format!("same first {prefix}")
        }
    ));
    match study.name.as_str() {
        "human" => {
            let j6 = peak(6).map_or(0, |p| p.update);
            out.push(format!(
                "joint 6 peaks at update {j6} (published: 1); joints 1, 2, 3 peak in that order: {}",
                yes(peak(1)
                    .zip(peak(2))
                    .zip(peak(3))
                    .is_some_and(|((a, b), c)| a.update < b.update && b.update < c.update))
            ));
        }
        "equidistant" => {
            let max = s.peaks.iter().map(|p| p.value).fold(0.0, f64::max);
            out.push(format!(
                "largest relative peak {max:.2} (published: none above 0.3): {}",
                yes(max <= 0.3)
            ));
        }
        "inverted_human" => {
            let others = s.peaks[..s.peaks.len().saturating_sub(1)]
                .iter()
                .map(|p| p.value)
                .fold(0.0, f64::max);
            if let Some(j6) = peak(6) {
                out.push(format!(
                    "joint 6 peaks at {:.2} @ {} (published: above 0.42 around update 50): {}; the others at most {others:.2} (published: below 0.3): {}",
                    j6.value,
                    j6.update,
                    yes(j6.value > 0.42),
                    yes(others < 0.3)
                ));
            }
        }
        _ => {}
    }
    let (lo, hi) = published::E1_TOTAL_PEAK_UPDATES;
    if let (Some(first), Some(last)) = (s.total.first(), s.total.last()) {
        out.push(format!(
            "total exploration peaks at update {} (published: around {lo}-{hi}), {:.2} from {first:.2} at update 1 to {last:.2} at the end",
            s.total_peak.0, s.total_peak.1,
        ));
    }
    out
}

/// `yes` or `no`.
pub(crate) fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

/// A claim the paper makes about the optimisation study (E1) or the
/// interaction analysis (E3), checkable on one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[non_exhaustive]
pub enum Claim {
    /// Human arm: joints 1, 2 and 3 are freed in that order (their relative
    /// exploration peaks at increasing updates).
    HumanProximodistal,
    /// Human arm: the shoulder's relative peak is the highest of all joints.
    HumanShoulderHighest,
    /// Equidistant arm: no relative peak above 0.3.
    EquidistantFlat,
    /// Inverted human arm: joint 6 peaks above 0.42 around update 50
    /// ([`published::INVERTED_J6_AROUND`]).
    InvertedDistalPeak,
    /// Inverted human arm: every other joint stays below 0.3.
    InvertedOthersLow,
    /// Total exploration rises, peaks at updates 20 to 25, then falls: on
    /// the human arm.
    TotalHuman,
    /// The same on the equidistant arm.
    TotalEquidistant,
    /// The same on the inverted human arm.
    TotalInverted,
    /// E3: the median ratios are ordered human > equidistant > inverted human.
    InteractionsOrdered,
}

impl Claim {
    /// Every claim, E1 first.
    pub const ALL: [Claim; 9] = [
        Claim::HumanProximodistal,
        Claim::HumanShoulderHighest,
        Claim::EquidistantFlat,
        Claim::InvertedDistalPeak,
        Claim::InvertedOthersLow,
        Claim::TotalHuman,
        Claim::TotalEquidistant,
        Claim::TotalInverted,
        Claim::InteractionsOrdered,
    ];

    /// The claim in words.
    pub fn describe(self) -> &'static str {
        match self {
            Claim::HumanProximodistal => "human: joints 1, 2, 3 freed in that order",
            Claim::HumanShoulderHighest => "human: the shoulder's peak is the highest",
            Claim::EquidistantFlat => "equidistant: no peak above 0.3",
            Claim::InvertedDistalPeak => "inverted: joint 6 above 0.42 around update 50 (35-65)",
            Claim::InvertedOthersLow => "inverted: the other joints below 0.3",
            Claim::TotalHuman => "human: the total rises, peaks at 20-25, falls",
            Claim::TotalEquidistant => "equidistant: the total rises, peaks at 20-25, falls",
            Claim::TotalInverted => "inverted: the total rises, peaks at 20-25, falls",
            Claim::InteractionsOrdered => "E3: medians human > equidistant > inverted",
        }
    }

    /// Whether the claim is about the E3 analysis (independent of the preset).
    pub(crate) fn is_e3(self) -> bool {
        self == Claim::InteractionsOrdered
    }

    /// Whether the claim holds for a run whose arms have the statistics
    /// `arms` (by short name) and, for E3, the medians `e3`; `None` when an
    /// arm it needs is not in the run.
    pub fn holds(
        self,
        arms: &dyn Fn(&str) -> Option<CurveStats>,
        e3: &dyn Fn(&str) -> Option<f64>,
    ) -> Option<bool> {
        let peak = |s: &CurveStats, j: usize| s.peaks.get(j - 1).copied();
        let total = |s: &CurveStats| {
            let (lo, hi) = published::E1_TOTAL_PEAK_UPDATES;
            let (at, top) = s.total_peak;
            (lo..=hi).contains(&at) && top > s.total_ends.0 && s.total_ends.1 < top
        };
        Some(match self {
            Claim::HumanProximodistal => {
                let s = arms("human")?;
                let (a, b, c) = (peak(&s, 1)?, peak(&s, 2)?, peak(&s, 3)?);
                a.update < b.update && b.update < c.update
            }
            Claim::HumanShoulderHighest => {
                let s = arms("human")?;
                let j1 = peak(&s, 1)?.value;
                s.peaks[1..].iter().all(|p| p.value < j1)
            }
            Claim::EquidistantFlat => arms("equidistant")?
                .peaks
                .iter()
                .all(|p| p.value <= published::LOW_PEAK),
            Claim::InvertedDistalPeak => {
                let s = arms("inverted_human")?;
                let j6 = peak(&s, 6)?;
                let (lo, hi) = published::INVERTED_J6_AROUND;
                j6.value > published::INVERTED_J6_ABOVE && (lo..=hi).contains(&j6.update)
            }
            Claim::InvertedOthersLow => {
                let s = arms("inverted_human")?;
                let n = s.peaks.len();
                s.peaks[..n.saturating_sub(1)]
                    .iter()
                    .all(|p| p.value < published::LOW_PEAK)
            }
            Claim::TotalHuman => total(&arms("human")?),
            Claim::TotalEquidistant => total(&arms("equidistant")?),
            Claim::TotalInverted => total(&arms("inverted_human")?),
            Claim::InteractionsOrdered => {
                let (h, e, i) = (e3("human")?, e3("equidistant")?, e3("inverted_human")?);
                h > e && e > i
            }
        })
    }
}
