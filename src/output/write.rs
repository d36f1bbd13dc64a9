//! Writing a study's outputs into its folder: every file through
//! [`write_atomic`], so a failed run never leaves a half-written file and
//! never destroys an earlier result. These functions render and write; they
//! compute nothing.

use std::path::Path;

use rayon::prelude::*;

use crate::analysis::{Analyses, IllustratedUpdate, LearnedMovement, Variance};
use crate::error::OutputError;
use crate::files::{Durability, write_atomic};
use crate::model::Morphology;
use crate::output::csv::{
    curves_csv, interactions_csv, motion_csv, sensitivity_csv, session_csv, sessions_csv,
};
use crate::output::figures::{
    ArmPoses, ExplorationCurves, PibbUpdate, interactions_figure, pibb_figure, results_figure,
    sensitivity_figure, task_figure, variance_figure,
};
use crate::output::markdown::{analyses_markdown, pibb_markdown, task_markdown, variance_markdown};
use crate::sim::Motion;
use crate::study::{PresetRun, SessionRecord};

/// Writes a result file (text, table, figure) durably.
pub(crate) fn write_result(path: &Path, contents: &str) -> Result<(), OutputError> {
    Ok(write_atomic(path, contents.as_bytes(), Durability::Synced)?)
}

/// Writes one session's table ([`session_csv`]) to `path`, durably: the
/// folders are created, and an earlier file is replaced only once the new
/// one is complete.
pub fn write_session_csv(path: &Path, record: &SessionRecord) -> Result<(), OutputError> {
    write_result(path, &session_csv(record)?)
}

/// Writes a simulated motion's table ([`motion_csv`]) to `path`, durably
/// (as [`write_session_csv`]).
pub fn write_motion_csv(path: &Path, morphology: &Morphology, motion: &Motion) -> Result<(), OutputError> {
    write_result(path, &motion_csv(morphology, motion)?)
}

/// Writes a URDF document (such as
/// [`checked_planar_arm_urdf`](crate::model::checked_planar_arm_urdf)'s) to
/// `path`, durably (as [`write_session_csv`]).
pub fn write_urdf(path: &Path, urdf: &str) -> Result<(), OutputError> {
    write_result(path, urdf)
}

/// Writes curves, sessions and figures of one run under `dir`; returns the
/// figure paths relative to `dir`'s parent, for the report.
pub fn write_run(dir: &Path, run: &PresetRun) -> Result<Vec<String>, OutputError> {
    let folder = dir
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    // Each arm's three files are rendered and written on their own thread
    // (the rendering is most of the time); the figure list keeps the arms'
    // order.
    run.studies
        .par_iter()
        .map(|study| {
            write_result(
                &dir.join(format!("curves_{}.csv", study.name)),
                &curves_csv(&study.summary)?,
            )?;
            write_result(
                &dir.join(format!("sessions_{}.csv", study.name)),
                &sessions_csv(study)?,
            )?;
            let name = format!("figure_{}.svg", study.name);
            let title = format!(
                "{} arm, {} preset: relative exploration per joint and total",
                study.name, run.label
            );
            let s = &study.summary;
            let peaks: Vec<(usize, usize, f64)> =
                s.peaks.iter().map(|p| (p.joint, p.update, p.value)).collect();
            let curves = ExplorationCurves {
                relative: &s.relative,
                total: &s.total,
                peaks: &peaks,
            };
            write_result(&dir.join(&name), &results_figure(&title, &curves)?)?;
            Ok(format!("{folder}/{name}"))
        })
        .collect()
}

/// Writes the computed parts of E2 and E3 (CSV, figures, `analyses.md`)
/// into `dir` and returns their Markdown.
pub fn write_analyses(dir: &Path, a: &Analyses) -> Result<String, OutputError> {
    if !a.sensitivity.is_empty() {
        write_result(&dir.join("sensitivity.csv"), &sensitivity_csv(a)?)?;
        write_result(&dir.join("sensitivity.svg"), &sensitivity_figure(&a.sensitivity)?)?;
    }
    if !a.interactions.is_empty() {
        write_result(&dir.join("interactions.csv"), &interactions_csv(a)?)?;
        let heat: Vec<(String, Vec<Vec<f64>>, f64)> = a
            .interactions
            .iter()
            .map(|(n, i)| (n.clone(), i.ratio.clone(), i.median))
            .collect();
        write_result(&dir.join("interactions.svg"), &interactions_figure(&heat)?)?;
    }
    let md = analyses_markdown(a);
    write_result(&dir.join("analyses.md"), &md)?;
    Ok(md)
}

/// Writes the variance figure of preset `label` (`LABEL/variance_human_joint1.svg`
/// under `dir`) and returns its Markdown line.
pub fn write_variance(dir: &Path, label: &str, arm: &str, v: &Variance) -> Result<String, OutputError> {
    let name = format!("{label}/variance_{arm}_joint{}.svg", v.joint + 1);
    let title = format!(
        "{arm} arm, joint {}, {label} preset: λ{} over {} sessions",
        v.joint + 1,
        v.joint + 1,
        v.sessions
    );
    let svg = variance_figure(&title, (&v.aligned.0, &v.aligned.1), (&v.plain.0, &v.plain.1))?;
    write_result(&dir.join(&name), &svg)?;
    Ok(variance_markdown(label, v, &name))
}

/// Writes the task figure of preset `label` (`LABEL/task.svg` under `dir`)
/// and returns its Markdown.
pub fn write_task(dir: &Path, label: &str, movements: &[LearnedMovement]) -> Result<String, OutputError> {
    let arms: Vec<ArmPoses> = movements
        .iter()
        .map(|m| {
            (
                format!("{} (error {:.3})", m.arm, m.error),
                m.poses.clone(),
                m.target,
            )
        })
        .collect();
    let name = format!("{label}/task.svg");
    write_result(&dir.join(&name), &task_figure(&arms)?)?;
    Ok(task_markdown(label, &name))
}

/// Writes the PI^BB illustration (`pibb.svg` under `dir`) and returns its Markdown.
pub fn write_pibb(
    dir: &Path,
    first: &IllustratedUpdate,
    history: &[IllustratedUpdate],
) -> Result<String, OutputError> {
    let update = PibbUpdate {
        samples: &first.samples,
        weights: &first.weights,
        before: first.before,
        after: first.after,
    };
    let befores: Vec<_> = history.iter().map(|u| u.before).collect();
    write_result(&dir.join("pibb.svg"), &pibb_figure(&update, &befores)?)?;
    let end = history.last().map(|u| u.after.0).unwrap_or([0.0; 2]);
    Ok(pibb_markdown(end, history.len(), "pibb.svg"))
}
