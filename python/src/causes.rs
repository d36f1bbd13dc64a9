//! `pdff.mechanism` and `pdff.robots`: why PDFF emerges (the covariance
//! update's centre crossed with its learning rate) and whether it survives
//! real physics on real robots, through the library's plans, as the
//! commands of the same names build them.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use pdff::reproduce::plan::{MechanismPlan, RobotsPlan};
use pdff::reproduce::{Mechanised, RobotsStudied};
use pdff::study::DEFAULT_SESSIONS_PER_TARGET;

use crate::options::{folder, session_options};
use crate::study::{interruptible, outcome_dict};

/// The mechanism study: one dict per preset, cell and arm, the
/// conclusion per preset, the markdown.
fn mechanised_dict<'py>(py: Python<'py>, m: &Mechanised) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let rows = PyList::empty(py);
    for r in &m.rows {
        let row = PyDict::new(py);
        row.set_item("preset", &r.preset)?;
        row.set_item("cell", r.cell.key())?;
        row.set_item("name", r.cell.name())?;
        row.set_item("rate", r.rate)?;
        row.set_item("arm", &r.arm)?;
        row.set_item("freed_at", r.freeing.freed_at.clone())?;
        row.set_item("freed", r.freeing.freed)?;
        row.set_item("freeing_index", r.freeing.index)?;
        row.set_item("freeing_interval", r.freeing.interval.map(|[a, b]| (a, b)))?;
        row.set_item("largest_share", r.largest_share)?;
        row.set_item("reached", r.reached)?;
        rows.append(row)?;
    }
    out.set_item("rows", rows)?;
    out.set_item("conclusion", m.conclusion.clone())?;
    out.set_item("resumed", m.resumed)?;
    out.set_item("markdown", &m.markdown)?;
    Ok(out)
}

/// The robots study: one dict per robot and mode, the conclusion, the
/// markdown.
fn robots_dict<'py>(py: Python<'py>, s: &RobotsStudied) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let rows = PyList::empty(py);
    for r in &s.rows {
        let row = PyDict::new(py);
        row.set_item("robot", &r.robot)?;
        row.set_item("title", &r.title)?;
        row.set_item("mode", r.mode.name())?;
        row.set_item("gravity", r.gravity)?;
        row.set_item("freed_at", r.freeing.freed_at.clone())?;
        row.set_item("freeing_order", r.freeing_order())?;
        row.set_item("freeing_index", r.freeing.index)?;
        row.set_item("freeing_interval", r.freeing.interval.map(|[a, b]| (a, b)))?;
        row.set_item("sensitivity_correlation", r.sensitivity_correlation)?;
        row.set_item("reached", r.reached)?;
        row.set_item("median_error", r.median_error)?;
        rows.append(row)?;
    }
    out.set_item("rows", rows)?;
    out.set_item("conclusion", &s.conclusion)?;
    out.set_item("resumed", s.resumed)?;
    out.set_item("markdown", &s.markdown)?;
    Ok(out)
}

/// Runs the mechanism study of `pdff mechanism`, with its defaults: the
/// paper's three arms (or `urdf`), both presets (`preset=` runs one),
/// every cell `targets` x `sessions`, master `seed`; `out`, `resume`,
/// `force`, `shard`, `threads` as for `reproduce`. Session options: the
/// numbers only (`updates`, `samples`, ...), the cells set the optimizer.
#[pyfunction]
#[pyo3(signature = (out=None, urdf=None, targets=20, sessions=DEFAULT_SESSIONS_PER_TARGET, seed=1, threads=0, shard=None, resume=false, force=false, **options))]
#[allow(clippy::too_many_arguments)]
pub fn mechanism<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    urdf: Option<Vec<PathBuf>>,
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
    let mut plan = MechanismPlan::default();
    plan.arms = crate::options::arms(urdf, None)?;
    plan.session = session_options(Default::default(), options)?;
    plan.targets = targets;
    plan.sessions = sessions;
    plan.seed = seed;
    plan.folder = f;
    plan.threads = threads;
    let outcome = interruptible(py, |stop| plan.run(stop))?;
    outcome_dict(py, outcome, mechanised_dict)
}

/// Runs the robots study of `pdff robots`, with its defaults: the six
/// example robots, then the paper's arms (or `urdf`; `[]`: none), each
/// kinematic and dynamic under its world's gravity (`gravity_compensation`
/// lets the controller cancel it), `targets` x `sessions` (default 5),
/// master `seed`; `out`, `resume`, `force`, `shard`, `threads` as for
/// `reproduce`.
#[pyfunction]
#[pyo3(signature = (out=None, urdf=None, targets=20, sessions=RobotsPlan::SESSIONS, seed=1, gravity_compensation=false, threads=0, shard=None, resume=false, force=false, **options))]
#[allow(clippy::too_many_arguments)]
pub fn robots<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    urdf: Option<Vec<PathBuf>>,
    targets: usize,
    sessions: usize,
    seed: u64,
    gravity_compensation: bool,
    threads: usize,
    shard: Option<&str>,
    resume: bool,
    force: bool,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, _temporary) = folder(out, resume, force, shard)?;
    let mut plan = RobotsPlan::default();
    plan.arms = crate::options::arms(urdf, None)?;
    plan.session = session_options(Default::default(), options)?;
    if gravity_compensation {
        plan.session.dynamics.gravity_compensation = Some(true);
    }
    plan.targets = targets;
    plan.sessions = sessions;
    plan.seed = seed;
    plan.folder = f;
    plan.threads = threads;
    let outcome = interruptible(py, |stop| plan.run(stop))?;
    outcome_dict(py, outcome, robots_dict)
}
