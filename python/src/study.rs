//! `pdff.reproduce`, `pdff.paper`, `pdff.ablate`, `pdff.sweep`, `pdff.map`:
//! the library's plans from keyword arguments, run with the GIL released
//! and Ctrl-C watched, their results as numpy arrays and lists of dicts.
//! Each builds the same plan as the command of the same name from the same
//! request, so it writes the same files, byte for byte.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use pdff::error::Error;
use pdff::observer::RerunSink;
use pdff::reproduce::plan::{AblationPlan, MapPlan, PaperPlan, StreamPlan, StudyPlan, SweepPlan};
use pdff::reproduce::{Ablated, Mapped, Outcome, Reproduced, ShardReport, Swept};
use pdff::study::{ArmSummary, DEFAULT_SESSIONS_PER_TARGET, StudyObserver};

use crate::arms::PyMorphology;
use crate::errors;
use crate::optimizer::matrix;
use crate::options::{folder, loader, session_options};

/// Stops the study when asked (Ctrl-C seen by the Python thread).
struct Stop(AtomicBool);

impl StudyObserver for Stop {
    fn proceed(&self) -> bool {
        !self.0.load(Ordering::Relaxed)
    }
}

/// Runs `work` on a thread of its own with the GIL released, checking for
/// Ctrl-C every 50 ms: on Ctrl-C the work is told to stop (within one
/// session) and the `KeyboardInterrupt` raised once it has.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&dyn StudyObserver) -> Result<T, Error> + Send,
) -> PyResult<T> {
    let stop = Stop(AtomicBool::new(false));
    let (tx, rx) = std::sync::mpsc::channel::<Result<T, Error>>();
    let rx = std::sync::Mutex::new(rx);
    let result = std::thread::scope(|scope| -> PyResult<Result<T, Error>> {
        let stop = &stop;
        scope.spawn(move || {
            let _ = tx.send(work(stop));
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
    result.map_err(errors::to_py)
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
    if let Some(a) = &done.ablation {
        out.set_item("ablation", ablated_dict(py, a)?)?;
    }
    if let Some(s) = &done.sweep {
        out.set_item("sweep", swept_dict(py, s)?)?;
    }
    if let Some(e) = &done.emergence {
        out.set_item("map", mapped_dict(py, &e.map)?)?;
    }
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

/// The ablation: every variant's name, score and statistics.
fn ablated_dict<'py>(py: Python<'py>, a: &Ablated) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let variants = PyList::empty(py);
    for v in &a.analysis.variants {
        let row = PyDict::new(py);
        row.set_item("index", v.index)?;
        row.set_item("name", &v.name)?;
        row.set_item("score", v.score)?;
        row.set_item("statistics", v.statistics.to_vec())?;
        variants.append(row)?;
    }
    out.set_item("variants", variants)?;
    out.set_item("resumed", a.resumed)?;
    out.set_item("markdown", &a.markdown)?;
    Ok(out)
}

/// The sweep: one dict per arm.
fn swept_dict<'py>(py: Python<'py>, s: &Swept) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let rows = PyList::empty(py);
    for r in &s.rows {
        let row = PyDict::new(py);
        row.set_item("arm", &r.arm)?;
        row.set_item("ratio", r.ratio)?;
        row.set_item("lengths", r.lengths.clone())?;
        row.set_item("rank_correlation", r.rank_correlation)?;
        row.set_item("freed", r.freed)?;
        row.set_item("shoulder_peak", r.shoulder_peak)?;
        row.set_item("order", r.order.clone())?;
        row.set_item("paper_arm", r.paper_arm)?;
        row.set_item("freeing_index", r.freeing.index)?;
        row.set_item("freeing_interval", r.freeing.interval.map(|[a, b]| (a, b)))?;
        row.set_item("sensitivity_correlation", r.sensitivity_correlation)?;
        rows.append(row)?;
    }
    out.set_item("rows", rows)?;
    out.set_item("resumed", s.resumed)?;
    out.set_item("markdown", &s.markdown)?;
    Ok(out)
}

/// The map: one dict per cell, and the pooled correlation.
fn mapped_dict<'py>(py: Python<'py>, m: &Mapped) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let rows = PyList::empty(py);
    for r in &m.rows {
        let row = PyDict::new(py);
        row.set_item("arm", &r.arm)?;
        row.set_item("ratio", r.ratio)?;
        row.set_item("joints", r.joints)?;
        row.set_item("shoulder_peak", r.shoulder_peak)?;
        row.set_item("order", r.order.clone())?;
        row.set_item("freeing_index", r.freeing.index)?;
        row.set_item("freeing_interval", r.freeing.interval.map(|[a, b]| (a, b)))?;
        row.set_item("freed", r.freeing.freed)?;
        row.set_item("index_defined", r.index_defined)?;
        row.set_item("sensitivity_correlation", r.sensitivity_correlation)?;
        rows.append(row)?;
    }
    out.set_item("rows", rows)?;
    out.set_item("pooled_correlation", m.pooled.mean)?;
    out.set_item("pooled_interval", m.pooled.interval.map(|[a, b]| (a, b)))?;
    out.set_item("resumed", m.resumed)?;
    out.set_item("markdown", &m.markdown)?;
    Ok(out)
}

/// What a shard stored: `{"shard": "I/N", "parts": [{"pieces", "owned",
/// "resumed", "total"}], "sessions", "resumed"}` (the last two: the
/// first part's).
fn shard_dict<'py>(py: Python<'py>, report: &ShardReport) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("shard", report.shard.to_string())?;
    let parts = PyList::empty(py);
    for p in &report.parts {
        let row = PyDict::new(py);
        row.set_item("pieces", p.pieces)?;
        row.set_item("owned", p.work.owned)?;
        row.set_item("resumed", p.work.resumed)?;
        row.set_item("total", p.total)?;
        parts.append(row)?;
    }
    out.set_item("parts", parts)?;
    let first = report.parts.first();
    out.set_item("sessions", first.map_or(0, |p| p.work.owned))?;
    out.set_item("resumed", first.map_or(0, |p| p.work.resumed))?;
    Ok(out)
}

/// A whole study's dict (by `whole`), or a shard's.
pub(crate) fn outcome_dict<'py, T>(
    py: Python<'py>,
    outcome: Outcome<T>,
    whole: impl FnOnce(Python<'py>, &T) -> PyResult<Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    match outcome {
        Outcome::Complete(done) => whole(py, &done),
        Outcome::Shard(report) => shard_dict(py, &report),
    }
}

/// The study plan of `pdff.reproduce`'s (and `pdff.paper`'s) arguments.
#[allow(clippy::too_many_arguments)]
fn study_plan(
    folder_: pdff::reproduce::plan::Folder,
    seed: u64,
    seeds: Option<Vec<u64>>,
    targets: usize,
    sessions: usize,
    threads: usize,
    arms_: pdff::reproduce::plan::Arms,
    loader_: pdff::model::Loader,
    timings: bool,
    rerun: Option<&str>,
    rerun_session: (usize, usize),
    rerun_timeout: f64,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<StudyPlan> {
    let mut p = StudyPlan::default();
    p.arms = arms_;
    p.loader = loader_;
    p.session = session_options(Default::default(), options)?;
    p.targets = targets;
    p.sessions = sessions;
    p.seed = seed;
    p.seeds = seeds;
    p.folder = folder_;
    p.timings = timings;
    p.threads = threads;
    let sink: RerunSink = match rerun {
        Some(text) => text.parse().map_err(errors::parameter)?,
        None => RerunSink::Off,
    };
    let mut stream = StreamPlan::new(sink);
    stream.session = [rerun_session.0, rerun_session.1];
    stream.timeout = rerun_timeout;
    p.stream = Some(stream);
    Ok(p)
}

/// Runs the optimisation study (E1) of `pdff reproduce`, with its
/// defaults: the paper's three arms (or `urdf`, a list of files each named
/// by its stem and loaded with `joints`, `lock` and `tip`; or `arms`, a
/// list of `Morphology`), `targets` of the paper's 20 (spread evenly over
/// their list, as the command spreads them) x `sessions` sessions each,
/// master `seed` (or `seeds`, a list), on `threads` worker threads (0: one
/// per core). Every other keyword is a session option of the library
/// (`preset="paper"` or `"matlab2013"`, default both; `updates`,
/// `lambda_init`, `optimizer`, `mode="dynamic"`, ...).
///
/// With `out`, it writes the same folder as the command (`REPORT.md`,
/// `summary.json`, the stored sessions); `resume=True` reads the sessions
/// already there, `force=True` replaces another study, `shard="I/N"`
/// computes one shard and writes no report; `timings=False` leaves the run
/// times out (byte-comparable outputs). Without `out`, it works in a
/// temporary folder that is removed. Returns a dict: `runs` (per preset
/// label and arm: `relative` (U, D), `mean_lambda`, `std_lambda`, `total`,
/// `peaks`, `order`, the final errors), `peaks` (one dict per run, arm and
/// joint: `pandas.DataFrame(result["peaks"])`), `replication` (over the
/// seeds), `report` (the path, or `None`) and `report_text`. Ctrl-C stops
/// within one session; the sessions already stored in `out` are kept, so
/// `resume=True` continues.
#[pyfunction]
#[pyo3(signature = (out=None, seed=1, seeds=None, targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, threads=0, shard=None, resume=false, force=false, arms=None, urdf=None, joints=None, lock=None, tip=None, timings=true, rerun=None, rerun_session=(1, 1), rerun_timeout=5.0, **options))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    seed: u64,
    seeds: Option<Vec<u64>>,
    targets: usize,
    sessions: usize,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    arms: Option<Vec<Bound<'py, PyMorphology>>>,
    urdf: Option<Vec<PathBuf>>,
    joints: Option<Vec<String>>,
    lock: Option<HashMap<String, f64>>,
    tip: Option<String>,
    timings: bool,
    rerun: Option<&str>,
    rerun_session: (usize, usize),
    rerun_timeout: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, temporary) = folder(out, resume, force, shard)?;
    let plan = study_plan(
        f,
        seed,
        seeds,
        targets,
        sessions,
        threads,
        crate::options::arms(urdf, arms)?,
        loader(joints, lock, tip),
        timings,
        rerun,
        rerun_session,
        rerun_timeout,
        options,
    )?;
    let r = plan.resolve().map_err(errors::to_py)?;
    run_study(py, plan.stream.as_ref(), &r, plan.threads, temporary.is_none())
}

/// Runs everything `pdff paper` runs, with its defaults: the study of
/// `pdff.reproduce` (the same arguments) over the ten master seeds from
/// `seed`, E2 and E3 (`draws` per target), the remaining figures (the DTW
/// variance with band `dtw_band`), then the factorial ablation, the
/// morphology sweep and "Where PDFF emerges" (`ablation`, `sweep`, `map`:
/// `False` leaves one out). Returns `pdff.reproduce`'s dict, with
/// `ablation`, `sweep` and `map` when they ran.
#[pyfunction]
#[pyo3(signature = (out=None, seed=1, seeds=None, targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, threads=0, shard=None, resume=false, force=false, arms=None, urdf=None, joints=None, lock=None, tip=None, timings=true, draws=100, dtw_band=None, ablation=true, sweep=true, map=true, rerun=None, rerun_session=(1, 1), rerun_timeout=5.0, **options))]
#[allow(clippy::too_many_arguments)]
pub fn paper<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    seed: u64,
    seeds: Option<Vec<u64>>,
    targets: usize,
    sessions: usize,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    arms: Option<Vec<Bound<'py, PyMorphology>>>,
    urdf: Option<Vec<PathBuf>>,
    joints: Option<Vec<String>>,
    lock: Option<HashMap<String, f64>>,
    tip: Option<String>,
    timings: bool,
    draws: usize,
    dtw_band: Option<usize>,
    ablation: bool,
    sweep: bool,
    map: bool,
    rerun: Option<&str>,
    rerun_session: (usize, usize),
    rerun_timeout: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, temporary) = folder(out, resume, force, shard)?;
    let mut plan = PaperPlan::default();
    plan.study = study_plan(
        f,
        seed,
        seeds,
        targets,
        sessions,
        threads,
        crate::options::arms(urdf, arms)?,
        loader(joints, lock, tip),
        timings,
        rerun,
        rerun_session,
        rerun_timeout,
        options,
    )?;
    plan.draws = draws;
    plan.dtw_band = dtw_band;
    plan.ablation = ablation;
    plan.sweep = sweep;
    plan.map = map;
    let r = plan.resolve(&Warnings).map_err(errors::to_py)?;
    run_study(
        py,
        plan.study.stream.as_ref(),
        &r,
        plan.study.threads,
        temporary.is_none(),
    )
}

/// Passes a plan's notices on as Python warnings.
struct Warnings;

impl StudyObserver for Warnings {
    fn notice(&self, message: &str) {
        Python::attach(|py| {
            if let Ok(w) = py.import("warnings") {
                let _ = w.call_method1("warn", (message,));
            }
        });
    }
}

/// Runs the resolved study `r` and, once it is complete, streams it.
fn run_study<'py>(
    py: Python<'py>,
    stream: Option<&StreamPlan>,
    r: &pdff::reproduce::Reproduction,
    threads: usize,
    kept: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let live = match stream {
        Some(s) if s.sink.is_on() => s
            .open("study", &r.out.join("study.rrd"))
            .map_err(crate::errors::to_py)?,
        _ => None,
    };
    let outcome = interruptible(py, |stop| {
        pdff::reproduce::plan::on_threads(threads, || pdff::reproduce::reproduce(r, stop))
    })?;
    let done = match outcome {
        Outcome::Complete(done) => done,
        Outcome::Shard(report) => return shard_dict(py, &report),
    };
    let session = stream.map_or([1, 1], |s| s.session);
    let streamed = match &live {
        Some(l) => py.detach(|| l.stream_study(&done.runs, &r.arms, session)),
        None => Ok(()),
    };
    let result = reproduced_dict(py, &done, kept)?;
    let delivered = crate::live::finish(py, live)?;
    streamed.map_err(errors::to_py)?;
    result.set_item("rerun", delivered)?;
    Ok(result)
}

/// Runs the factorial ablation of `pdff ablate`, with its defaults: the
/// paper's three arms (or `urdf`, three files named human, equidistant and
/// inverted_human), `targets` x `sessions`, master `seed`, the `shown`
/// best variants ranked in ABLATION.md; `out`, `resume`, `force`, `shard`
/// and `threads` as for `reproduce`. Session options: the numbers only
/// (`updates`, `samples`, `lambda_init`, ...), the ablation sets the rest.
#[pyfunction]
#[pyo3(signature = (out=None, urdf=None, targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, seed=1, shown=10, threads=0, shard=None, resume=false, force=false, **options))]
#[allow(clippy::too_many_arguments)]
pub fn ablate<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    urdf: Option<Vec<PathBuf>>,
    targets: usize,
    sessions: usize,
    seed: u64,
    shown: usize,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, _temporary) = folder(out, resume, force, shard)?;
    let mut plan = AblationPlan::default();
    plan.arms = crate::options::arms(urdf, None)?;
    plan.session = session_options(Default::default(), options)?;
    plan.targets = targets;
    plan.sessions = sessions;
    plan.seed = seed;
    plan.shown = shown;
    plan.folder = f;
    plan.threads = threads;
    let outcome = interruptible(py, |stop| plan.run(stop))?;
    outcome_dict(py, outcome, ablated_dict)
}

/// Runs the morphology sweep of `pdff sweep`, with its defaults: `ratios`
/// (from, to, steps; default (0.5, 2, 9)), beside `marks` (files; default
/// the paper's three, `[]` none), every arm's study `targets` x `sessions`
/// (session options as for `reproduce`, preset default `"matlab2013"`),
/// master `seed`; `out`, `resume`, `force`, `shard`, `threads` as for
/// `reproduce`.
#[pyfunction]
#[pyo3(signature = (out=None, ratios=(0.5, 2.0, 9), marks=None, targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, seed=1, threads=0, shard=None, resume=false, force=false, **options))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    ratios: (f64, f64, usize),
    marks: Option<Vec<PathBuf>>,
    targets: usize,
    sessions: usize,
    seed: u64,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, _temporary) = folder(out, resume, force, shard)?;
    let mut plan = SweepPlan::default();
    (plan.from, plan.to, plan.steps) = ratios;
    plan.marks = crate::options::arms(marks, None)?;
    plan.session = session_options(Default::default(), options)?;
    plan.targets = targets;
    plan.sessions = sessions;
    plan.seed = seed;
    plan.folder = f;
    plan.threads = threads;
    let outcome = interruptible(py, |stop| plan.run(stop))?;
    outcome_dict(py, outcome, swept_dict)
}

/// Runs the morphology map of `pdff map`, with its defaults: `ratios`
/// (from, to, steps; default (0.5, 2, 9)) x `joints` (fewest, most;
/// default (3, 10)), every arm's study `targets` x `sessions` (session
/// options as for `reproduce`, preset default `"matlab2013"`), a joint
/// freed when its share stays above `margin` x 1/n for `hold` updates,
/// master `seed`; `out`, `resume`, `force`, `shard`, `threads` as for
/// `reproduce`.
#[pyfunction]
#[pyo3(signature = (out=None, ratios=(0.5, 2.0, 9), joints=(3, 10), targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, margin=1.5, hold=5, seed=1, threads=0, shard=None, resume=false, force=false, **options))]
#[allow(clippy::too_many_arguments)]
pub fn map<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    ratios: (f64, f64, usize),
    joints: (usize, usize),
    targets: usize,
    sessions: usize,
    margin: f64,
    hold: usize,
    seed: u64,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, _temporary) = folder(out, resume, force, shard)?;
    let mut plan = MapPlan::default();
    (plan.from, plan.to, plan.steps) = ratios;
    (plan.min_joints, plan.max_joints) = joints;
    plan.session = session_options(Default::default(), options)?;
    plan.targets = targets;
    plan.sessions = sessions;
    plan.margin = margin;
    plan.hold = hold;
    plan.seed = seed;
    plan.folder = f;
    plan.threads = threads;
    let outcome = interruptible(py, |stop| plan.run(stop))?;
    outcome_dict(py, outcome, mapped_dict)
}
