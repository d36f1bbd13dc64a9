//! "Where PDFF emerges": the morphology map's table and text, the
//! optimizer comparison's table, and the section of `REPORT.md` that holds
//! them with the sensitivity correlation.

use std::fmt::Write as _;

use crate::analysis::freeing::FreeingColumns;
use crate::analysis::freeing::FreeingRule;
use crate::analysis::mechanism::PooledCorrelation;
use crate::analysis::optimizers::OptimizerRun;
use crate::analysis::order_string;
use crate::analysis::sweep::MapRow;
use crate::analysis::sweep::RatioClass;
use crate::output::figures::map_axes;
use crate::output::robustness::{freed_joined, index_text, rule_text, signed_or_undefined};
use crate::study::StudyConfig;

/// How the cells' intervals place them: robustly shoulder first (the
/// interval above 0), robustly hand first (below 0), undecided (it holds
/// 0), undefined (no index).
pub(crate) fn verdict(f: &FreeingColumns) -> &'static str {
    match (f.index.is_finite(), f.interval) {
        (false, _) => "undefined",
        _ if f.shoulder_first() => "shoulder first",
        (true, Some([_, hi])) if hi < 0.0 => "hand first",
        _ => "undecided",
    }
}

/// `Each arm: 20 targets x 10 sessions of 100 updates (seed 1); freed:
/// share above 1.5 x 1/n for 5 updates in a row.`
pub fn study_about(c: &StudyConfig, rule: FreeingRule) -> String {
    format!("Each arm: {}; freed: {}.", study_size(c), rule_text(rule))
}

/// `20 targets x 10 sessions of 100 updates (seed 1)`: the size of every
/// arm's study.
pub(crate) fn study_size(c: &StudyConfig) -> String {
    format!(
        "{} targets x {} sessions of {} updates (seed {})",
        c.targets.len(),
        c.sessions_per_target,
        c.session.updates,
        c.seed
    )
}

/// `12 of 56 cells (21 %)`.
fn count_of(n: usize, total: usize) -> String {
    format!(
        "{n} of {total} cells ({:.0} %)",
        100.0 * n as f64 / total.max(1) as f64
    )
}

/// The pooled correlation in words: `+0.45 [+0.38, +0.52] over 50 arms (44 positive)`.
pub fn pooled_text(p: &PooledCorrelation) -> String {
    let interval = p
        .interval
        .map_or(String::new(), |[a, b]| format!(" [{a:+.2}, {b:+.2}]"));
    format!(
        "{}{interval} over {} arms ({} positive)",
        signed_or_undefined(p.mean),
        p.arms,
        p.positive
    )
}

/// `MAP.md` (and the map's part of the report): the verdicts in numbers,
/// the grid of indices with intervals, the shoulder's shares, the pooled
/// sensitivity correlation, the figure.
pub fn map_markdown(
    rows: &[MapRow],
    pooled: &PooledCorrelation,
    by_ratio: &[(RatioClass, PooledCorrelation)],
    about: &str,
    figure: &str,
) -> String {
    let mut s = String::new();
    let (ratios, joints) = map_axes(rows.iter().map(|r| (r.ratio, r.joints)));
    let cell = |n: usize, r: f64| rows.iter().find(|c| c.joints == n && c.ratio == r);
    let _ = writeln!(s, "### Morphology map: link ratio x number of joints\n");
    let _ = writeln!(
        s,
        "Planar arms with lengths proportional to r^i (shoulder first, total length 1), for {} ratios \
         and {} to {} joints. {about} The freeing index is Spearman's rank correlation of joint number \
         and freeing update over the freed joints (+1: strictly shoulder first), with its 90 % bootstrap \
         interval over sessions. A cell is *shoulder first* when the whole interval is above 0, *hand \
         first* when it is below, *undecided* when it holds 0, *undefined* when fewer than two joints \
         are freed.\n",
        ratios.len(),
        joints.first().copied().unwrap_or(0),
        joints.last().copied().unwrap_or(0),
    );
    let _ = writeln!(
        s,
        "| cells | shoulder first | hand first | undecided | undefined |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|");
    for class in RatioClass::ALL {
        let cells: Vec<&MapRow> = rows.iter().filter(|r| RatioClass::of(r.ratio) == class).collect();
        if cells.is_empty() {
            continue;
        }
        let count = |v: &str| cells.iter().filter(|r| verdict(&r.freeing) == v).count();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            class.label(),
            count_of(count("shoulder first"), cells.len()),
            count_of(count("hand first"), cells.len()),
            count_of(count("undecided"), cells.len()),
            count_of(count("undefined"), cells.len()),
        );
    }
    let _ = writeln!(s, "\nFreeing index [90 % interval] (rows: joints, columns: r):\n");
    let header: Vec<String> = ratios.iter().map(|r| format!("{r:.2}")).collect();
    let _ = writeln!(s, "| joints | {} |", header.join(" | "));
    let _ = writeln!(s, "|---|{}", "---|".repeat(ratios.len()));
    for &n in &joints {
        let cells: Vec<String> = ratios
            .iter()
            .map(|&r| cell(n, r).map_or("-".to_string(), |c| index_text(&c.freeing)))
            .collect();
        let _ = writeln!(s, "| {n} | {} |", cells.join(" | "));
    }
    let _ = writeln!(
        s,
        "\nThe shoulder's peak share (its relative exploration at its peak; uniform: 1/n):\n"
    );
    let _ = writeln!(s, "| joints | {} |", header.join(" | "));
    let _ = writeln!(s, "|---|{}", "---|".repeat(ratios.len()));
    for &n in &joints {
        let cells: Vec<String> = ratios
            .iter()
            .map(|&r| cell(n, r).map_or("-".to_string(), |c| format!("{:.2}", c.shoulder_peak)))
            .collect();
        let _ = writeln!(s, "| {n} | {} |", cells.join(" | "));
    }
    let _ = writeln!(
        s,
        "\nSensitivity as the explanation: Spearman's rank correlation of E2's sensitivity at the start \
         posture and how early each joint is freed, per arm, averaged over the map's arms where it is \
         defined: {} (90 % bootstrap interval over arms). E2's sensitivity falls from the shoulder to \
         the hand on every arm (a joint's lever is the rest of the arm), so +1 means shoulder first with \
         every joint freed. By link ratio:\n",
        pooled_text(pooled)
    );
    let _ = writeln!(s, "| arms | sensitivity vs freeing |");
    let _ = writeln!(s, "|---|---|");
    for (class, p) in by_ratio {
        let _ = writeln!(s, "| {} | {} |", class.label(), pooled_text(p));
    }
    s.push('\n');
    let _ = writeln!(s, "![map]({figure})\n");
    s
}

/// The optimizer comparison: per arm and optimizer, the peak order, when
/// each joint is freed, the freeing index with its interval, the
/// shoulder's peak share, how many sessions reach and the median error.
pub fn optimizers_markdown(runs: &[OptimizerRun], about: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "### The optimizer as a variable\n");
    let _ = writeln!(
        s,
        "E1 on the paper's arms with four optimizers, the same targets and session seeds for each: \
         PI^BB (the paper's), CMA-ES proper (one covariance over all weights with evolution paths; a \
         joint's exploration is the trace of its block), the cross-entropy method (the K/2 best samples \
         weighted equally, the covariance fitted around the new mean) and a control whose covariances \
         never adapt (fixed sigma: the measure must find nothing there). The last rows per arm, PI^BB \
         with its covariance fitted around the new mean, tell CEM's two differences from PI^BB (its \
         weights, its centre) apart. The uniform share is 1/6 = 0.17. {about}\n"
    );
    let _ = writeln!(
        s,
        "| arm | optimizer | peak order | freed at (j1 ...) | freeing index | shoulder peak | largest peak | reached | median error / reach |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    for r in runs {
        let f = r.freeing.columns();
        let order = if r.freeing.peak_order.is_empty() {
            "none (every peak at update 1)".to_string()
        } else {
            order_string(&r.freeing.peak_order)
        };
        let (joint, value) = r.freeing.largest_peak;
        let _ = writeln!(
            s,
            "| {} | {} | {order} | {} | {} | {:.2} | j{joint} {value:.2} | {:.0} % | {:.3} |",
            r.arm,
            r.optimizer.name(),
            freed_joined(&f, ", "),
            index_text(&f),
            r.freeing.shoulder_peak,
            100.0 * r.reached,
            r.median_error
        );
    }
    s.push('\n');
    s
}

/// The report's "Where PDFF emerges" section: the map's text, the
/// sensitivity correlation pooled over the sweep's and the map's arms, and
/// the optimizer table.
pub fn emergence_markdown(map: &str, pooled: &PooledCorrelation, optimizers: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Where PDFF emerges\n");
    let _ = writeln!(
        s,
        "The paper's explanation is that the joints that move the hand most are freed first. Over every \
         arm of the sweep and the map the rank correlation of E2's sensitivity at the start posture and \
         how early each joint is freed is {} (90 % bootstrap interval over arms; +1 would be the \
         paper's mechanism exactly, 0 no relation).\n",
        pooled_text(pooled)
    );
    s.push_str(map);
    s.push_str(optimizers);
    s
}
