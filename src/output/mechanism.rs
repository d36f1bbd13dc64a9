//! The mechanism study's figure data and `MECHANISM.md` (the table, the
//! conclusion, the figure).

use std::fmt::Write as _;

use crate::analysis::covariance::{Cell, Centre, MechanismRow, RATES};
use crate::error::FigureError;
use crate::output::figures::{LineStyle, RateLine, mechanism_figure};
use crate::output::numbers::rounded;
use crate::output::robustness::{freed_joined, index_text};
use crate::study::first_seen;

/// The figure: per preset, each arm's joints freed against the rate, for
/// both centres.
pub fn mechanism_svg(rows: &[MechanismRow]) -> Result<String, FigureError> {
    let presets = first_seen(rows.iter().map(|r| r.preset.as_str()));
    let arms = first_seen(rows.iter().map(|r| r.arm.as_str()));
    let joints = rows.iter().map(|r| r.freeing.freed_at.len()).max().unwrap_or(1);
    let panels: Vec<(String, Vec<RateLine>)> = presets
        .iter()
        .map(|&preset| {
            let mut lines = Vec::new();
            for (a, &arm) in arms.iter().enumerate() {
                let of_arm = || rows.iter().filter(move |r| r.preset == preset && r.arm == arm);
                for centre in [Centre::OldMean, Centre::NewMean] {
                    let points = of_arm()
                        .filter(|r| matches!(r.cell, Cell::PiBB { centre: c, .. } if c == centre))
                        .map(|r| (r.rate, r.freeing.freed))
                        .collect();
                    let (label, style) = match centre {
                        Centre::OldMean => (Some(arm.replace('_', " ")), LineStyle::Solid),
                        Centre::NewMean => (None, LineStyle::Dashed),
                    };
                    lines.push(RateLine::new(label, a, style, points));
                }
                for (step_size, style) in [(false, LineStyle::Up), (true, LineStyle::Square)] {
                    let points = of_arm()
                        .filter(|r| r.cell == Cell::CmaEsBlocks { step_size })
                        .map(|r| (r.rate, r.freeing.freed))
                        .collect();
                    lines.push(RateLine::new(None, a, style, points));
                }
            }
            (format!("{preset} preset: joints freed"), lines)
        })
        .collect();
    mechanism_figure(&panels, joints)
}

/// The opening marker of the summary that `MECHANISM.md` and the guide
/// share (the guide's copy is checked against a fresh run).
pub const SUMMARY_BEGIN: &str = "<!-- mechanism summary: pdff mechanism -->\n";
/// Its closing marker.
pub const SUMMARY_END: &str = "<!-- end of mechanism summary -->";

/// The conclusion and a table of one row per preset and cell: the joints
/// each arm frees, on how many arms the freeing is robustly shoulder first,
/// the first arm's freeing index and the mean success rate, between
/// [`SUMMARY_BEGIN`] and [`SUMMARY_END`].
pub fn mechanism_summary(rows: &[MechanismRow], conclusion: &[String]) -> String {
    let arms = first_seen(rows.iter().map(|r| r.arm.as_str()));
    let cells = first_seen(rows.iter().map(|r| (r.preset.as_str(), r.cell)));
    let first = arms.first().copied().unwrap_or_default().replace('_', " ");
    let names: Vec<String> = arms.iter().map(|a| a.replace('_', " ")).collect();
    let mut s = String::from(SUMMARY_BEGIN);
    let _ = writeln!(s, "{}\n", conclusion.join("\n\n"));
    let _ = writeln!(
        s,
        "| preset | cell | α | joints freed ({}) | shoulder first | {first}'s freeing index | reached |",
        names.join(", ")
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for (preset, cell) in cells {
        let of: Vec<&MechanismRow> = rows
            .iter()
            .filter(|r| r.preset == preset && r.cell == cell)
            .collect();
        let freed: Vec<String> = of.iter().map(|r| r.freeing.freed.to_string()).collect();
        let robust = of.iter().filter(|r| r.freeing.shoulder_first()).count();
        let reached = of.iter().map(|r| r.reached).sum::<f64>() / of.len().max(1) as f64;
        let rate = of.first().map_or(f64::NAN, |r| r.rate);
        let _ = writeln!(
            s,
            "| {preset} | {} | {} | {} | {robust} of {} | {} | {:.0} % |",
            cell.name(),
            if rate.is_finite() {
                format!("{}", rounded(rate, 4))
            } else {
                "–".into()
            },
            freed.join(", "),
            of.len(),
            of.first().map_or(String::new(), |r| index_text(&r.freeing)),
            100.0 * reached
        );
    }
    s.push_str(SUMMARY_END);
    s
}

/// `MECHANISM.md`: what was crossed, the table, the conclusion, the
/// figure (at `figure`, relative to the report).
pub fn mechanism_markdown(rows: &[MechanismRow], conclusion: &[String], about: &str, figure: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Why PDFF emerges: the covariance update\n");
    let rates: Vec<String> = RATES
        .iter()
        .map(|r| match r {
            crate::analysis::covariance::Rate::Value(v) => format!("{v}"),
            crate::analysis::covariance::Rate::CmaMu => "CMA-ES's c_μ".into(),
        })
        .collect();
    let _ = writeln!(
        s,
        "PI^BB sets each joint's covariance to the weighted spread of its samples around the old mean \
         at every update. Here the centre (old or new mean) is crossed with the learning rate α of \
         C ← (1 − α) C + α Ĉ ({}), everything else PI^BB's; beside them, CMA-ES with one covariance \
         block per joint and its rank-μ rate raised to 1 (no rank-one update), with its step size \
         fixed or adapted, and a control whose covariances never adapt. {about}\n",
        rates.join(", ")
    );
    let _ = writeln!(s, "{}\n", mechanism_summary(rows, conclusion));
    let _ = writeln!(s, "Every cell and arm:\n");
    let _ = writeln!(
        s,
        "| preset | cell | α | arm | freed at (j1 ...) | freeing index | largest share | reached |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for r in rows {
        let rate = if r.rate.is_finite() {
            format!("{}", rounded(r.rate, 4))
        } else {
            "–".into()
        };
        let (joint, share) = r.largest_share;
        let _ = writeln!(
            s,
            "| {} | {} | {rate} | {} | {} | {} | j{joint} {share:.2} | {:.0} % |",
            r.preset,
            r.cell.name(),
            r.arm.replace('_', " "),
            freed_joined(&r.freeing, ", "),
            index_text(&r.freeing),
            100.0 * r.reached
        );
    }
    let _ = writeln!(
        s,
        "\n![joints freed against the covariance learning rate]({figure})\n"
    );
    s
}
