//! Tables as CSV text, written with the `csv` crate (so a name with a comma
//! or a quote stays one field).

use rayon::prelude::*;

use crate::analysis::Analyses;
use crate::analysis::ablation::{AblationAnalysis, STATISTICS, switches};
use crate::analysis::covariance::MechanismRow;
use crate::analysis::optimizers::OptimizerRun;
use crate::analysis::robots::RobotRow;
use crate::analysis::sweep::{MapRow, SweepRow};
use crate::error::{OutputError, ParameterError};
use crate::model::Morphology;
use crate::output::robustness::{freed_joined, interval_fields};
use crate::sim::Motion;
use crate::study::{ArmStudy, ArmSummary, Difference, SessionRecord, same_shape};

/// A CSV table being written: a header, then rows of already formatted
/// fields, or rows formatted field by field ([`Table::field`]).
struct Table(csv::Writer<Vec<u8>>, String);

impl Table {
    fn new<S: AsRef<str>>(header: impl IntoIterator<Item = S>) -> Result<Self, OutputError> {
        let mut t = Table::empty();
        t.row(header)?;
        Ok(t)
    }

    /// A table without a header: rows to join to others'.
    fn empty() -> Self {
        Table(csv::WriterBuilder::new().from_writer(Vec::new()), String::new())
    }

    /// Formats one field of the current row in a buffer the table reuses
    /// (no allocation per field, the csv crate's quoting all the same).
    fn field(&mut self, value: std::fmt::Arguments) -> Result<(), OutputError> {
        use std::fmt::Write;
        self.1.clear();
        self.1
            .write_fmt(value)
            .map_err(|e| csv::Error::from(std::io::Error::other(e)))?;
        Ok(self.0.write_field(self.1.as_bytes())?)
    }

    /// Ends the row that [`Table::field`] wrote.
    fn end_row(&mut self) -> Result<(), OutputError> {
        Ok(self.0.write_record(None::<&[u8]>)?)
    }

    fn row<S: AsRef<str>>(&mut self, fields: impl IntoIterator<Item = S>) -> Result<(), OutputError> {
        Ok(self
            .0
            .write_record(fields.into_iter().map(|f| f.as_ref().to_owned()))?)
    }

    fn finish(self) -> Result<String, OutputError> {
        let bytes = self
            .0
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()))?;
        String::from_utf8(bytes)
            .map_err(|e| csv::Error::from(std::io::Error::new(std::io::ErrorKind::InvalidData, e)).into())
    }
}

/// Per-update aggregate curves of one arm: mean `lambda_m`, total, relative,
/// standard deviation and quartiles of `lambda_m` over sessions.
pub fn curves_csv(summary: &ArmSummary) -> Result<String, OutputError> {
    let dofs = summary.peaks.len();
    let updates = summary.total.len();
    let fits = |widths: Vec<usize>| widths.len() == updates && widths.iter().all(|&w| w == dofs);
    let widths = |rows: &[Vec<f64>]| rows.iter().map(Vec::len).collect::<Vec<_>>();
    if !(fits(widths(&summary.mean_lambda))
        && fits(widths(&summary.relative))
        && fits(widths(&summary.std_lambda))
        && fits(summary.quartiles.iter().map(Vec::len).collect()))
    {
        return Err(ParameterError::new(
            "summary",
            format!("{updates} updates x {dofs} joints"),
            "every curve needs one row per update and one value per joint",
        )
        .into());
    }
    let mut header = vec!["update".to_string(), "total".to_string()];
    for prefix in ["lambda", "relative", "std", "q1", "median", "q3"] {
        header.extend((1..=dofs).map(|m| format!("{prefix}_{m}")));
    }
    let mut t = Table::new(header)?;
    for u in 0..summary.total.len() {
        let mut row = vec![(u + 1).to_string(), summary.total[u].to_string()];
        row.extend(
            summary.mean_lambda[u]
                .iter()
                .chain(&summary.relative[u])
                .chain(&summary.std_lambda[u])
                .map(f64::to_string),
        );
        for k in 0..3 {
            row.extend(summary.quartiles[u].iter().map(|q| q[k].to_string()));
        }
        t.row(row)?;
    }
    t.finish()
}

/// Every session's raw `lambda_m` curves, one row per (session, joint):
/// `target_index,target_x,target_y,session,seed,final_error,joint,u1,...,uN`
/// with 6 significant digits.
pub fn sessions_csv(study: &ArmStudy) -> Result<String, OutputError> {
    let updates = study.sessions.first().map_or(0, |s| s.lambdas.len());
    same_shape(&study.sessions, updates, study.dofs)?;
    let mut header: Vec<String> = [
        "target_index",
        "target_x",
        "target_y",
        "session",
        "seed",
        "final_error",
        "joint",
    ]
    .map(String::from)
    .to_vec();
    header.extend((1..=updates).map(|u| format!("u{u}")));
    // Formatting the numbers is most of the time: each session's rows are
    // written on their own, in parallel, then joined in order.
    let parts = study
        .sessions
        .par_iter()
        .map(|r| {
            let mut t = Table::empty();
            for m in 0..study.dofs {
                t.field(format_args!("{}", r.target_index))?;
                t.field(format_args!("{}", r.target[0]))?;
                t.field(format_args!("{}", r.target[1]))?;
                t.field(format_args!("{}", r.session))?;
                t.field(format_args!("{}", r.seed))?;
                t.field(format_args!("{:.6e}", r.final_error))?;
                t.field(format_args!("{}", m + 1))?;
                for l in &r.lambdas {
                    t.field(format_args!("{:.6e}", l[m]))?;
                }
                t.end_row()?;
            }
            t.finish()
        })
        .collect::<Result<Vec<String>, OutputError>>()?;
    let mut text = Table::new(header)?.finish()?;
    text.extend(parts);
    Ok(text)
}

/// One session, per update: `lambda_m` per joint, their total, the cost of
/// the mean and its parts, the samples' minimum and mean cost.
///
/// A dynamic-mode record has one more column, `saturated`: the torque
/// saturation of the mean's movement ((step, joint) pairs at the effort limit).
pub fn session_csv(record: &SessionRecord) -> Result<String, OutputError> {
    let dofs = record.final_lambdas.len();
    let mut header = vec!["update".to_string()];
    header.extend((1..=dofs).map(|m| format!("lambda_{m}")));
    header.extend(
        [
            "lambda_total",
            "cost_total",
            "cost_reach",
            "cost_comfort",
            "cost_acceleration",
            "samples_min",
            "samples_mean",
        ]
        .map(String::from),
    );
    if record.dynamic {
        header.push("saturated".into());
    }
    let mut t = Table::new(header)?;
    let updates = record.lambdas.len();
    if record.mean_costs.len() != updates
        || record.sample_costs.len() != updates
        || record.lambdas.iter().any(|l| l.len() != dofs)
    {
        return Err(ParameterError::new(
            "record",
            format!("{updates} updates x {dofs} joints"),
            "lambdas, mean costs and sample costs need one row per update, lambdas one value per joint",
        )
        .into());
    }
    for (u, (lambdas, cost)) in record.lambdas.iter().zip(&record.mean_costs).enumerate() {
        let samples = &record.sample_costs[u];
        let min = samples.iter().copied().fold(f64::INFINITY, f64::min);
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        let mut row = vec![(u + 1).to_string()];
        row.extend(lambdas.iter().map(f64::to_string));
        row.extend(
            [
                lambdas.iter().sum::<f64>(),
                cost.total(),
                cost.reach,
                cost.comfort,
                cost.acceleration,
                min,
                mean,
            ]
            .map(|v| v.to_string()),
        );
        if record.dynamic {
            row.push(cost.saturated.to_string());
        }
        t.row(row)?;
    }
    t.finish()
}

/// A free motion ([`simulate`](crate::sim::simulate)) of `morphology`, one
/// row per physics step: `time`, `angle_JOINT` and `velocity_JOINT` per joint
/// (named after the URDF joints), `tip_x`, `tip_y`, `kinetic`, `potential`,
/// `energy`.
pub fn motion_csv(morphology: &Morphology, motion: &Motion) -> Result<String, OutputError> {
    motion.check(morphology.dofs())?;
    let names: Vec<&str> = morphology.joints().iter().map(|j| j.name.as_str()).collect();
    let mut header = vec!["time".to_string()];
    header.extend(names.iter().map(|n| format!("angle_{n}")));
    header.extend(names.iter().map(|n| format!("velocity_{n}")));
    header.extend(["tip_x", "tip_y", "kinetic", "potential", "energy"].map(String::from));
    let mut t = Table::new(header)?;
    let energy = motion.energy();
    for (i, time) in motion.time.iter().enumerate() {
        t.field(format_args!("{time}"))?;
        for v in motion.angles[i].iter().chain(&motion.velocities[i]) {
            t.field(format_args!("{v}"))?;
        }
        let [x, y] = motion.tip[i];
        for v in [x, y, motion.kinetic[i], motion.potential[i], energy[i]] {
            t.field(format_args!("{v}"))?;
        }
        t.end_row()?;
    }
    t.finish()
}

/// E2 as CSV: `arm,joint,position,difference`.
pub fn sensitivity_csv(a: &Analyses) -> Result<String, OutputError> {
    let mut t = Table::new(["arm", "joint", "position", "difference"])?;
    for (name, pos, vals) in &a.sensitivity {
        for (m, (p, v)) in pos.iter().zip(vals).enumerate() {
            t.row([name.clone(), (m + 1).to_string(), p.to_string(), v.to_string()])?;
        }
    }
    t.finish()
}

/// E3 as CSV: `arm,proximal,distal,ratio`.
pub fn interactions_csv(a: &Analyses) -> Result<String, OutputError> {
    let mut t = Table::new(["arm", "proximal", "distal", "ratio"])?;
    for (name, i) in &a.interactions {
        for (p, row) in i.ratio.iter().enumerate() {
            for (d, v) in row.iter().enumerate().filter(|(_, v)| v.is_finite()) {
                t.row([
                    name.clone(),
                    (p + 1).to_string(),
                    (d + 1).to_string(),
                    v.to_string(),
                ])?;
            }
        }
    }
    t.finish()
}

/// Every variant of the ablation: its switches, score, statistics and the
/// human joint 2's bootstrap intervals.
pub fn ablation_variants_csv(a: &AblationAnalysis) -> Result<String, OutputError> {
    let mut header = vec!["index".to_string(), "variant".to_string()];
    header.extend(Difference::ALL.iter().map(|d| d.name().to_string()));
    header.push("score".into());
    header.extend(STATISTICS.iter().map(|s| s.to_string()));
    header.extend(
        [
            "human_j2_value_5%",
            "human_j2_value_95%",
            "human_j2_update_5%",
            "human_j2_update_95%",
        ]
        .map(String::from),
    );
    let mut t = Table::new(header)?;
    for v in &a.variants {
        let mut row = vec![v.index.to_string(), v.name.clone()];
        row.extend(
            switches(v.index)
                .iter()
                .map(|on| if *on { "matlab2013" } else { "paper" }.to_string()),
        );
        row.push(v.score.to_string());
        row.extend(v.statistics.iter().map(f64::to_string));
        let ([v0, v1], [u0, u1]) = v.human_j2_interval;
        row.extend([v0.to_string(), v1.to_string(), u0.to_string(), u1.to_string()]);
        t.row(row)?;
    }
    t.finish()
}

/// The ablation's main effects (per statistic and the score) and
/// interactions (on the score and the human j2 value).
pub fn ablation_effects_csv(a: &AblationAnalysis) -> Result<String, OutputError> {
    let mut t = Table::new(["kind", "switch", "other", "statistic", "effect"])?;
    for (k, effects) in a.main_effects.iter().enumerate() {
        let stat = STATISTICS.get(k).copied().unwrap_or("score");
        for (i, e) in effects.iter().enumerate() {
            t.row(["main", Difference::ALL[i].name(), "", stat, &e.to_string()])?;
        }
    }
    for (stat, list) in [
        ("score", &a.score_interactions),
        ("human j2 value", &a.j2_interactions),
    ] {
        for ((x, y), e) in list {
            t.row([
                "interaction",
                Difference::ALL[*x].name(),
                Difference::ALL[*y].name(),
                stat,
                &e.to_string(),
            ])?;
        }
    }
    t.finish()
}

/// The morphology sweep, one row per arm.
pub fn sweep_csv(rows: &[SweepRow]) -> Result<String, OutputError> {
    let mut t = Table::new([
        "arm",
        "paper_arm",
        "ratio",
        "lengths",
        "rank_correlation",
        "freed",
        "shoulder_peak",
        "order",
        "freed_at",
        "freeing_index",
        "freeing_freed",
        "freeing_index_lo",
        "freeing_index_hi",
        "sensitivity_correlation",
    ])?;
    for r in rows {
        let lengths: Vec<String> = r.lengths.iter().map(f64::to_string).collect();
        let order: Vec<String> = r.order.iter().map(usize::to_string).collect();
        let f = &r.freeing;
        let [lo, hi] = interval_fields(f);
        t.row([
            r.arm.clone(),
            r.paper_arm.to_string(),
            r.ratio.to_string(),
            lengths.join(" "),
            r.rank_correlation.to_string(),
            r.freed.to_string(),
            r.shoulder_peak.to_string(),
            order.join(" "),
            freed_joined(f, " "),
            f.index.to_string(),
            f.freed.to_string(),
            lo,
            hi,
            r.sensitivity_correlation.to_string(),
        ])?;
    }
    t.finish()
}

/// `map.csv`: one row per cell.
pub fn map_csv(rows: &[MapRow]) -> Result<String, OutputError> {
    let mut t = Table::new([
        "arm",
        "ratio",
        "joints",
        "freeing_index",
        "freeing_index_lo",
        "freeing_index_hi",
        "index_defined",
        "freed",
        "freed_at",
        "verdict",
        "shoulder_peak",
        "peak_order",
        "sensitivity_correlation",
    ])?;
    for r in rows {
        let f = &r.freeing;
        let [lo, hi] = interval_fields(f);
        let order: Vec<String> = r.order.iter().map(usize::to_string).collect();
        t.row([
            r.arm.clone(),
            r.ratio.to_string(),
            r.joints.to_string(),
            f.index.to_string(),
            lo,
            hi,
            r.index_defined.to_string(),
            f.freed.to_string(),
            freed_joined(f, " "),
            crate::output::emergence::verdict(f).to_string(),
            r.shoulder_peak.to_string(),
            order.join(" "),
            r.sensitivity_correlation.to_string(),
        ])?;
    }
    t.finish()
}

/// `optimizers.csv`: one row per arm and optimizer.
pub fn optimizers_csv(runs: &[OptimizerRun]) -> Result<String, OutputError> {
    let mut t = Table::new([
        "arm",
        "optimizer",
        "peak_order",
        "freed_at",
        "freeing_index",
        "freeing_index_lo",
        "freeing_index_hi",
        "freed",
        "shoulder_peak",
        "total_peak_update",
        "total_peak",
        "reached",
        "median_error",
    ])?;
    for r in runs {
        let columns = r.freeing.columns();
        let [lo, hi] = interval_fields(&columns);
        let order: Vec<String> = r.freeing.peak_order.iter().map(usize::to_string).collect();
        t.row([
            r.arm.clone(),
            r.optimizer.key().to_string(),
            order.join(" "),
            freed_joined(&columns, " "),
            columns.index.to_string(),
            lo,
            hi,
            columns.freed.to_string(),
            r.freeing.shoulder_peak.to_string(),
            r.total_peak.0.to_string(),
            r.total_peak.1.to_string(),
            r.reached.to_string(),
            r.median_error.to_string(),
        ])?;
    }
    t.finish()
}

/// `mechanism.csv`: one row per preset, cell and arm.
pub fn mechanism_csv(rows: &[MechanismRow]) -> Result<String, OutputError> {
    let mut t = Table::new([
        "preset",
        "cell",
        "covariance_rate",
        "arm",
        "freed_at",
        "freed",
        "freeing_index",
        "freeing_index_lo",
        "freeing_index_hi",
        "largest_share_joint",
        "largest_share",
        "reached",
    ])?;
    for r in rows {
        let [lo, hi] = interval_fields(&r.freeing);
        t.row([
            r.preset.clone(),
            r.cell.key(),
            r.rate.to_string(),
            r.arm.clone(),
            freed_joined(&r.freeing, " "),
            r.freeing.freed.to_string(),
            r.freeing.index.to_string(),
            lo,
            hi,
            r.largest_share.0.to_string(),
            r.largest_share.1.to_string(),
            r.reached.to_string(),
        ])?;
    }
    t.finish()
}

/// `robots.csv`: one row per robot and mode.
pub fn robots_csv(rows: &[RobotRow]) -> Result<String, OutputError> {
    let mut t = Table::new([
        "robot",
        "mode",
        "gravity_in_plane",
        "freed_at",
        "freed",
        "freeing_order",
        "freeing_index",
        "freeing_index_lo",
        "freeing_index_hi",
        "sensitivity_correlation",
        "reached",
        "median_error_share",
    ])?;
    for r in rows {
        let [lo, hi] = interval_fields(&r.freeing);
        let order: Vec<String> = r.freeing_order().iter().map(usize::to_string).collect();
        t.row([
            r.robot.clone(),
            r.mode.name().to_string(),
            r.gravity.to_string(),
            freed_joined(&r.freeing, " "),
            r.freeing.freed.to_string(),
            order.join(" "),
            r.freeing.index.to_string(),
            lo,
            hi,
            r.sensitivity_correlation.to_string(),
            r.reached.to_string(),
            r.median_error.to_string(),
        ])?;
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_with_a_comma_or_a_quote_stays_one_field() {
        let mut t = Table::new(["arm", "value"]).unwrap();
        t.row(["my,arm \"v2\"", "1"]).unwrap();
        let text = t.finish().unwrap();
        assert_eq!(text, "arm,value\n\"my,arm \"\"v2\"\"\",1\n");
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let row = r.records().next().unwrap().unwrap();
        assert_eq!(&row[0], "my,arm \"v2\"");
    }

    #[test]
    fn rows_written_field_by_field_are_the_rows_written_whole() {
        let mut whole = Table::empty();
        whole.row(["1", "2.500000e-1", "a,b", ""]).unwrap();
        whole.row(["", "-0", "NaN", "\"q\""]).unwrap();
        let mut by_field = Table::empty();
        by_field.field(format_args!("{}", 1)).unwrap();
        by_field.field(format_args!("{:.6e}", 0.25)).unwrap();
        by_field.field(format_args!("{}", "a,b")).unwrap();
        by_field.field(format_args!("")).unwrap();
        by_field.end_row().unwrap();
        by_field.field(format_args!("")).unwrap();
        by_field.field(format_args!("{}", -0.0)).unwrap();
        by_field.field(format_args!("{}", f64::NAN)).unwrap();
        by_field.field(format_args!("{}", "\"q\"")).unwrap();
        by_field.end_row().unwrap();
        assert_eq!(by_field.finish().unwrap(), whole.finish().unwrap());
    }
}
