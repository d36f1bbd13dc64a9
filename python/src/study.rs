//! `pdff.reproduce`: the optimisation study (E1) from Python, its curves
//! and peaks as numpy arrays and lists of dicts.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use pdff::error::Error;
use pdff::learn::paper_targets;
use pdff::model::{Morphology, PaperArm};
use pdff::reproduce::{Extent, Outcome, Reproduced, Reproduction, ShardReport};
use pdff::sim::Kinematics;
use pdff::study::{ArmSummary, DEFAULT_SESSIONS_PER_TARGET, Shard, StudyObserver};

use crate::arms::PyMorphology;
use crate::errors;
use crate::optimizer::matrix;

/// Stops the study when asked (Ctrl-C seen by the Python thread).
struct Stop(AtomicBool);

impl StudyObserver for Stop {
    fn proceed(&self) -> bool {
        !self.0.load(Ordering::Relaxed)
    }
}

/// One joint's relative-exploration peak: `joint`, `update`, `value`.
fn peak_row<'py>(py: Python<'py>, p: &pdff::study::Peak) -> PyResult<Bound<'py, PyDict>> {
    let row = PyDict::new(py);
    row.set_item("joint", p.joint)?;
    row.set_item("update", p.update)?;
    row.set_item("value", p.value)?;
    Ok(row)
}

/// One arm's aggregate as a dict of arrays and lists.
fn summary_dict<'py>(
    py: Python<'py>,
    name: &str,
    dofs: usize,
    s: &ArmSummary,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("arm", name)?;
    d.set_item("sessions", s.sessions)?;
    d.set_item("relative", matrix(py, &s.relative, dofs))?;
    d.set_item("mean_lambda", matrix(py, &s.mean_lambda, dofs))?;
    d.set_item("std_lambda", matrix(py, &s.std_lambda, dofs))?;
    d.set_item("total", PyArray1::from_slice(py, &s.total))?;
    let peaks = PyList::empty(py);
    for p in &s.peaks {
        peaks.append(peak_row(py, p)?)?;
    }
    d.set_item("peaks", peaks)?;
    d.set_item("order", s.order.clone())?;
    d.set_item("total_peak_update", s.total_peak.0)?;
    d.set_item("total_peak", s.total_peak.1)?;
    d.set_item("final_error_mean", s.final_error_mean)?;
    d.set_item("final_error_max", s.final_error_max)?;
    d.set_item("reached", s.reached)?;
    d.set_item("final_cost_mean", s.final_cost_mean)?;
    Ok(d)
}

/// A complete study as `{"runs": {label: {arm: summary}}, "peaks": [...],
/// "report": path or None, "report_text": ...}`.
fn reproduced_dict<'py>(py: Python<'py>, done: &Reproduced, kept: bool) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let runs = PyDict::new(py);
    let peaks = PyList::empty(py);
    for run in &done.runs {
        let arms = PyDict::new(py);
        for study in &run.studies {
            arms.set_item(
                &study.name,
                summary_dict(py, &study.name, study.dofs, &study.summary)?,
            )?;
            for p in &study.summary.peaks {
                let row = peak_row(py, p)?;
                row.set_item("run", &run.label)?;
                row.set_item("arm", &study.name)?;
                peaks.append(row)?;
            }
        }
        runs.set_item(&run.label, arms)?;
    }
    out.set_item("runs", runs)?;
    out.set_item("peaks", peaks)?;
    out.set_item("resumed", done.resumed)?;
    out.set_item("replication", replication_dict(py, &done.replication)?)?;
    out.set_item("report", kept.then(|| done.report.clone()))?;
    out.set_item("report_text", &done.report_text)?;
    Ok(out)
}

/// The replication over the seeds: every peak's mean and range, and how
/// often each published claim holds (lists of dicts, for pandas).
fn replication_dict<'py>(py: Python<'py>, r: &pdff::analysis::Replication) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("seeds", r.seeds.clone())?;
    let peaks = PyList::empty(py);
    for arm in &r.arms {
        for (j, (value, update)) in arm.peak_values.iter().zip(&arm.peak_updates).enumerate() {
            let row = PyDict::new(py);
            row.set_item("run", &arm.preset)?;
            row.set_item("arm", &arm.arm)?;
            row.set_item("joint", j + 1)?;
            row.set_item("value_mean", value.mean)?;
            row.set_item("value_min", value.min)?;
            row.set_item("value_max", value.max)?;
            row.set_item("update_mean", update.mean)?;
            row.set_item("update_min", update.min)?;
            row.set_item("update_max", update.max)?;
            peaks.append(row)?;
        }
    }
    out.set_item("peaks", peaks)?;
    let claims = PyList::empty(py);
    for c in &r.claims {
        let row = PyDict::new(py);
        row.set_item("claim", c.claim.describe())?;
        row.set_item("run", c.preset.clone())?;
        row.set_item("holds", c.holds)?;
        row.set_item("seeds", c.seeds)?;
        row.set_item("fraction", c.fraction())?;
        row.set_item("verdict", c.verdict())?;
        claims.append(row)?;
    }
    out.set_item("claims", claims)?;
    Ok(out)
}

fn shard_dict<'py>(py: Python<'py>, report: &ShardReport) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("shard", report.shard.to_string())?;
    out.set_item("sessions", report.sessions.owned)?;
    out.set_item("resumed", report.sessions.resumed)?;
    Ok(out)
}

/// Runs the optimisation study (E1) of `pdff reproduce`: the paper's three
/// arms (or `arms`, a list of `Morphology`), `targets` of the paper's 20
/// (all by default) x `sessions` sessions each, for `preset` (`"paper"`,
/// `"matlab2013"`, or `None`: both), master `seeds` (a list; default
/// `[1]`), on `threads` worker threads (default: one per core).
///
/// With `out`, it writes the same folder as the command (`REPORT.md`,
/// `summary.json`, the stored sessions); `resume=True` reads the sessions
/// already there, `force=True` replaces another study, `shard="I/N"`
/// computes one shard and writes no report. Without `out`, it works in a
/// temporary folder that is removed. Returns a dict: `runs` (per preset
/// label and arm: `relative` (U, D), `mean_lambda`, `std_lambda`, `total`,
/// `peaks`, `order`, the final errors), `peaks` (one dict per run, arm and
/// joint: `pandas.DataFrame(result["peaks"])`), `replication` (over the
/// seeds: `peaks` with each peak's mean and range, `claims` with how often
/// each published claim holds and its verdict), `report` (the path, or
/// `None`) and `report_text`. Ctrl-C stops within one session; the
/// sessions already stored in `out` are kept, so `resume=True` continues.
#[pyfunction]
#[pyo3(signature = (out=None, preset=None, seeds=None, targets=None, sessions=DEFAULT_SESSIONS_PER_TARGET, threads=None, shard=None, resume=false, force=false, arms=None, rerun=None, rerun_session=(1, 1), rerun_timeout=5.0))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    preset: Option<&str>,
    seeds: Option<Vec<u64>>,
    targets: Option<usize>,
    sessions: usize,
    threads: Option<usize>,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    arms: Option<Vec<Bound<'py, PyMorphology>>>,
    rerun: Option<&str>,
    rerun_session: (usize, usize),
    rerun_timeout: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let presets = match preset {
        None => pdff::study::Preset::ALL.to_vec(),
        Some(p) => vec![crate::session::preset(p)?],
    };
    let all_targets = paper_targets();
    let targets = match targets {
        None => all_targets.len(),
        Some(t) if (1..=all_targets.len()).contains(&t) => t,
        Some(t) => return Err(errors::bad("targets", t, "give 1 to 20 of the paper's targets")),
    };
    let arms: Vec<(String, Morphology)> = match arms {
        Some(list) => {
            let mut named: Vec<(String, Morphology)> = Vec::new();
            for m in list {
                let m = m.get().inner.clone();
                let name = m.name().to_string();
                if named.iter().any(|(n, _)| *n == name) {
                    return Err(errors::bad("arms", name, "two arms have this name"));
                }
                named.push((name, m));
            }
            named
        }
        None => PaperArm::ALL
            .into_iter()
            .map(|a| {
                Ok((
                    a.name().to_string(),
                    Morphology::paper(a).map_err(errors::morphology)?,
                ))
            })
            .collect::<PyResult<_>>()?,
    };
    let temporary = match &out {
        Some(_) => None,
        None => Some(
            tempfile::tempdir()
                .map_err(|e| errors::raise("StudyError", format!("cannot make a temporary folder: {e}")))?,
        ),
    };
    let folder = match (&out, &temporary) {
        (Some(o), _) => o.clone(),
        (None, t) => t.as_ref().map(|t| t.path().to_path_buf()).unwrap_or_default(),
    };
    let mut r = Reproduction::new(Extent::Study, arms, &folder);
    r.runs = Reproduction::plan(
        &presets,
        &[],
        |p| {
            let mut c = p.config();
            c.kinematics = Kinematics::Analytic;
            c
        },
        &all_targets[..targets],
        sessions,
        seeds.as_ref().and_then(|s| s.first().copied()).unwrap_or(1),
    );
    if let Some(s) = seeds {
        r.seeds = s;
    }
    r.resume = resume;
    r.force = force;
    r.timings = false;
    r.shard = match shard {
        None => None,
        Some(text) => Some(text.parse::<Shard>().map_err(errors::parameter)?),
    };
    r.validate().map_err(errors::to_py)?;
    if r.shard.is_some() && rerun.is_some() {
        return Err(errors::bad(
            "rerun",
            rerun.unwrap_or_default(),
            "rerun streams the assembled study: give it to the final resume=True run, not to a shard",
        ));
    }
    let (t, s) = rerun_session;
    if rerun.is_some() && (!(1..=targets).contains(&t) || !(1..=sessions).contains(&s)) {
        return Err(errors::bad(
            "rerun_session",
            format!("({t}, {s})"),
            "give (TARGET, SESSION) with TARGET at most targets and SESSION at most sessions, from 1",
        ));
    }
    let live = crate::live::open(rerun, "study", &folder.join("study.rrd"), rerun_timeout)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| errors::raise("PdffError", format!("cannot start the worker threads: {e}")))?;
    let stop = Stop(AtomicBool::new(false));
    let (tx, rx) = std::sync::mpsc::channel::<Result<Outcome<Reproduced>, Error>>();
    let rx = std::sync::Mutex::new(rx);
    let outcome = std::thread::scope(|scope| -> PyResult<Result<Outcome<Reproduced>, Error>> {
        let (r, stop, pool) = (&r, &stop, &pool);
        scope.spawn(move || {
            let _ = tx.send(pool.install(|| pdff::reproduce::reproduce(r, stop)));
        });
        let mut interrupt: Option<PyErr> = None;
        loop {
            match py.detach(|| match rx.lock() {
                Ok(rx) => rx.recv_timeout(Duration::from_millis(50)),
                Err(_) => Err(std::sync::mpsc::RecvTimeoutError::Disconnected),
            }) {
                Ok(result) => {
                    return match interrupt {
                        Some(e) => Err(e),
                        None => Ok(result),
                    };
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                    if interrupt.is_none()
                        && let Err(e) = py.check_signals()
                    {
                        stop.0.store(true, Ordering::Relaxed);
                        interrupt = Some(e);
                    }
                }
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(errors::raise(
                        "PdffError",
                        "the study's thread ended without a result".into(),
                    ));
                }
            }
        }
    })?;
    match outcome.map_err(errors::to_py)? {
        Outcome::Complete(done) => {
            let streamed = match &live {
                Some(l) => py.detach(|| l.stream_study(&done.runs, &r.arms, [t, s])),
                None => Ok(()),
            };
            let result = reproduced_dict(py, &done, temporary.is_none())?;
            let delivered = crate::live::finish(py, live)?;
            streamed.map_err(errors::to_py)?;
            result.set_item("rerun", delivered)?;
            Ok(result)
        }
        Outcome::Shard(report) => shard_dict(py, &report),
    }
}
