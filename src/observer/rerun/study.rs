//! A study's aggregated curves in a recording.

use rerun::{RecordingStream, Scalars, SeriesLines, TimeColumn};

use crate::model::Morphology;
use crate::observer::rerun::session::{MOVEMENT_TIMELINE, UPDATE_TIMELINE, colour, join, joint_style};
use crate::observer::sink::StreamError;
use crate::output::palette::{NEUTRAL, joint_colour};
use crate::study::ArmSummary;

/// Logs a study's aggregated curves (over its sessions, one value per
/// update) under `prefix`, styled like a session's and named after the
/// arm's joints:
///
/// | entity | what |
/// |---|---|
/// | `PREFIX/exploration/relative/joint_M` | mean `lambda_M` / `Σ` of the means (the paper's curve; `curves_ARM.csv`'s `relative_M`) |
/// | `PREFIX/exploration/lambda/joint_M` | mean `lambda_M` over the sessions |
/// | `PREFIX/exploration/quartiles/joint_M/{q1,q3}` | its first and third quartiles (thin, faded: the band) |
/// | `PREFIX/exploration/total` | `Σ` of the mean `lambda_m` |
///
/// Every curve is on both timelines: update `u` at `u` on `update` and at
/// `u × period` s on `movements` (so that no view is empty on either).
pub fn log_summary(
    rec: &RecordingStream,
    prefix: &str,
    summary: &ArmSummary,
    morphology: &Morphology,
    period: f64,
) -> Result<(), StreamError> {
    let e = |e: rerun::RecordingStreamError| StreamError::Deliver(e.to_string());
    let n = summary.total.len();
    let send = |path: String, values: Vec<f64>, style: SeriesLines| -> Result<(), StreamError> {
        rec.log_static(path.as_str(), &style).map_err(e)?;
        let updates = TimeColumn::new_sequence(UPDATE_TIMELINE, 1..=n as i64);
        let seconds = TimeColumn::new_duration_secs(MOVEMENT_TIMELINE, (1..=n).map(|u| u as f64 * period));
        let columns = Scalars::new(values)
            .columns_of_unit_batches()
            .map_err(|err| StreamError::Deliver(err.to_string()))?;
        rec.send_columns(path.as_str(), [updates, seconds], columns)
            .map_err(e)
    };
    let dofs = summary
        .relative
        .first()
        .map_or(0, Vec::len)
        .min(morphology.dofs());
    for m in 0..dofs {
        let column = |f: &dyn Fn(usize) -> f64| (0..n).map(f).collect::<Vec<f64>>();
        send(
            join(prefix, &format!("exploration/relative/joint_{}", m + 1)),
            column(&|u| summary.relative[u][m]),
            joint_style(morphology, m),
        )?;
        send(
            join(prefix, &format!("exploration/lambda/joint_{}", m + 1)),
            column(&|u| summary.mean_lambda[u][m]),
            joint_style(morphology, m).with_names([format!("{} mean", morphology.joints[m].name)]),
        )?;
        for (q, name) in [(0, "q1"), (2, "q3")] {
            let style = SeriesLines::new()
                .with_colors([colour(joint_colour(m), 150)])
                .with_names([format!("{} {name}", morphology.joints[m].name)])
                .with_widths([1.0]);
            send(
                join(prefix, &format!("exploration/quartiles/joint_{}/{name}", m + 1)),
                column(&|u| summary.quartiles[u][m][q]),
                style,
            )?;
        }
    }
    let total = SeriesLines::new()
        .with_colors([colour(NEUTRAL, 255)])
        .with_names(["Σ λ"])
        .with_widths([2.0]);
    send(join(prefix, "exploration/total"), summary.total.clone(), total)
}
