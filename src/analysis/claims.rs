//! The published claims of the optimisation study (E1), checked against a
//! measured study, in plain language.

use crate::study::ArmStudy;
use crate::study::published;

/// Joint numbers as `1, 2, 3`.
pub fn order_string(order: &[usize]) -> String {
    order.iter().map(|j| j.to_string()).collect::<Vec<_>>().join(", ")
}

/// The measured peaks as `j1 0.56 [0.50-0.61] @ 7 [6-8], ...` (90%
/// bootstrap intervals in brackets).
pub fn peaks_string(summary: &crate::study::ArmSummary) -> String {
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
            let others = s.peaks[..s.peaks.len() - 1]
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
    out.push(format!(
        "total exploration peaks at update {} (published: around {lo}-{hi}), {:.2} from {:.2} at update 1 to {:.2} at the end",
        s.total_peak.0,
        s.total_peak.1,
        s.total[0],
        s.total[s.total.len() - 1]
    ));
    out
}

/// `yes` or `no`.
pub fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}
