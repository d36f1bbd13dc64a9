//! The robots study's figure data and `ROBOTS.md` (the table, the
//! conclusion, the figure).

use std::fmt::Write as _;

use crate::analysis::order_string;
use crate::analysis::robots::RobotRow;
use crate::error::FigureError;
use crate::output::figures::robots_figure;
use crate::output::robustness::{freed_joined, index_text, signed_or_undefined};

/// The figure: per robot and mode, when each joint is freed.
pub fn robots_svg(rows: &[RobotRow], updates: usize) -> Result<String, FigureError> {
    let lines: Vec<(String, Vec<Option<usize>>)> = rows
        .iter()
        .map(|r| {
            (
                format!("{}, {}", r.title, r.mode.name()),
                r.freeing.freed_at.clone(),
            )
        })
        .collect();
    robots_figure(&lines, updates)
}

/// `ROBOTS.md`: the study, the conclusion, the table, the figure (at
/// `figure`, relative to the report).
pub fn robots_markdown(rows: &[RobotRow], conclusion: &str, about: &str, figure: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Real physics on real robots\n");
    let _ = writeln!(
        s,
        "Each robot's E1 study twice, with the same targets and session seeds: kinematically (the \
         paper's arm) and in dynamic mode (rapier's multibody with the URDF's inertias, limits and \
         damping, the default computed-torque controller without gravity compensation, under the \
         world's gravity as the URDF places the robot in it). {about}\n"
    );
    let _ = writeln!(s, "<!-- robots summary: pdff robots -->\n{conclusion}\n");
    let _ = writeln!(
        s,
        "| robot | mode | gravity in the plane (m/s²) | freed at (j1 ...) | freeing order | freeing index | sensitivity vs freeing | reached | median error / reach |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let order = r.freeing_order();
        let _ = writeln!(
            s,
            "| {} | {} | {:.2} | {} | {} | {} | {} | {:.0} % | {:.3} |",
            r.title,
            r.mode.name(),
            r.gravity,
            freed_joined(&r.freeing, ", "),
            if order.is_empty() {
                "none".to_string()
            } else {
                order_string(&order)
            },
            index_text(&r.freeing),
            signed_or_undefined(r.sensitivity_correlation),
            100.0 * r.reached,
            r.median_error
        );
    }
    let _ = writeln!(s, "<!-- end of robots summary -->\n");
    let _ = writeln!(s, "![when each joint is freed, per robot and mode]({figure})\n");
    s
}
