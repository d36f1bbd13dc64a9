//! `pdff.Session`: one learning session through the library's
//! `LearnPlan`, its record as numpy arrays, a callback per update, Ctrl-C
//! within one update.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use pdff::analysis::movement;
use pdff::error::{Error, ObserverError};
use pdff::learn::{Cost, Target, TargetFrame};
use pdff::optim::{Flow, Observer, UpdateState};
use pdff::reproduce::plan::{ArmChoice, LearnPlan, Learning};
use pdff::study::{SessionOptions, SessionRecord};

use crate::arms::PyMorphology;
use crate::errors;
use crate::optimizer::matrix;

/// Checks Ctrl-C and calls the user's callback (with the GIL, briefly) at
/// every update.
struct PyObserver {
    callback: Option<Py<PyAny>>,
    error: Option<PyErr>,
}

impl Observer<Cost> for PyObserver {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        let flow = Python::attach(|py| -> PyResult<Flow> {
            py.check_signals()?;
            let Some(callback) = &self.callback else {
                return Ok(Flow::Continue);
            };
            let info = PyDict::new(py);
            info.set_item("update", s.update)?;
            info.set_item("lambdas", PyArray1::from_slice(py, s.lambdas))?;
            info.set_item("cost", s.mean_evaluation.total())?;
            info.set_item("reach", s.mean_evaluation.reach)?;
            info.set_item("comfort", s.mean_evaluation.comfort)?;
            info.set_item("acceleration", s.mean_evaluation.acceleration)?;
            info.set_item(
                "sample_costs",
                PyArray1::from_vec(py, s.sample_evaluations.iter().map(Cost::total).collect()),
            )?;
            let answer = callback.call1(py, (info,))?;
            let stop =
                answer.bind(py).is_instance_of::<pyo3::types::PyBool>() && !answer.extract::<bool>(py)?;
            Ok(if stop { Flow::Stop } else { Flow::Continue })
        });
        flow.map_err(|e| {
            let message = e.to_string();
            self.error = Some(e);
            ObserverError::new(message)
        })
    }
}

/// One learning session: PI^BB learning to reach `target` with
/// `morphology`, from `seed`, with a preset's configuration (`"paper"` or
/// `"matlab2013"`) in `"kinematic"` or `"dynamic"` mode: `pdff learn`'s
/// plan. `target=(x, y)` is in the arm's plane (metres), or with
/// `target_frame="task"` in its task frame (units of the reach, x along the
/// arm's rest direction); without a target, (0, 0.85) in the task frame
/// (for the paper's arms the plane point (0, 0.85)). A target beyond the
/// reach or near the line of the arm's rest pose is warned about
/// (`UserWarning`). Every other keyword is a session option of the library
/// (`updates`, `samples`, `lambda_init`, `h`, `optimizer`, `covariance`,
/// `n_basis`, and in dynamic mode `gravity` (`"world"`, `"off"`,
/// `"plane"`), `gravity_compensation`, `substeps`, `solver_iterations`,
/// `controller`, ...).
#[pyclass(name = "Session", module = "pdff", frozen)]
pub struct PySession {
    morphology: PyMorphology,
    learning: Learning,
}

#[pymethods]
impl PySession {
    #[new]
    #[pyo3(signature = (morphology, target=None, preset="paper", mode="kinematic", seed=1, target_frame=None, **overrides))]
    fn new(
        morphology: PyRef<'_, PyMorphology>,
        target: Option<(f64, f64)>,
        preset: &str,
        mode: &str,
        seed: u64,
        target_frame: Option<&str>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let frame = target_frame
            .map(str::parse::<TargetFrame>)
            .transpose()
            .map_err(errors::parameter)?;
        let mut options = SessionOptions::default();
        options.preset = Some(preset.parse().map_err(errors::parameter)?);
        crate::options::set_mode(&mut options, mode)?;
        let mut plan = LearnPlan::default();
        plan.arm = ArmChoice::Given(Box::new(morphology.inner.clone()));
        plan.target = Target::requested(target.map(|(x, y)| [x, y]), frame);
        plan.seed = seed;
        plan.session = crate::options::session_options(options, overrides)?;
        // Checks the target and the arm now, not at run().
        let learning = plan.resolve().map_err(errors::to_py)?;
        if let Ok(warnings) = morphology.py().import("warnings") {
            for notice in learning.notices() {
                warnings.call_method1("warn", (errors::render(&notice),))?;
            }
        }
        Ok(Self {
            morphology: morphology.clone(),
            learning,
        })
    }

    /// Runs every update with the GIL released and returns its record.
    /// `callback(info)`, if given, sees each update (a dict: `update`,
    /// `lambdas`, `cost` and its parts, `sample_costs`) and may return
    /// `False` to stop after it. Ctrl-C stops within one update
    /// (`KeyboardInterrupt`). `rerun="spawn"|"connect"|"connect=URL"|"save=FILE.rrd"`
    /// streams the session to the rerun viewer as `pdff learn --rerun` does
    /// (a viewer gets `rerun_timeout` seconds at the end to take it, else it
    /// is saved to `learn_ARM.rrd` with a warning); a build without live
    /// viewing raises `RerunUnavailable`, which says how to get it.
    #[pyo3(signature = (callback=None, rerun=None, rerun_timeout=5.0))]
    fn run(
        &self,
        py: Python<'_>,
        callback: Option<Py<PyAny>>,
        rerun: Option<&str>,
        rerun_timeout: f64,
    ) -> PyResult<SessionResult> {
        let l = &self.learning;
        let name = l.morphology.name().to_string();
        let [x, y] = l.target.map(|c| pdff::output::rounded(c, 6));
        let title = format!("learn {name} ({x}, {y}) seed {}", l.seed);
        let fallback = std::path::PathBuf::from(format!("learn_{name}.rrd"));
        let live = crate::live::open(rerun, &title, &fallback, rerun_timeout)?;
        let mut observer = PyObserver {
            callback,
            error: None,
        };
        let outcome = py.detach(|| -> Result<SessionRecord, Error> {
            let session = l.session()?;
            match &live {
                Some(live) => {
                    live.show_session(&session, "", &title)?;
                    let mut viewer = live.session_observer(&session, "")?;
                    session.run(&mut [&mut observer, viewer.as_mut()])
                }
                None => session.run(&mut [&mut observer]),
            }
        });
        // The results first: a viewer problem never costs them.
        let delivered = crate::live::finish(py, live);
        if let Some(e) = observer.error.take() {
            return Err(e);
        }
        let record = outcome.map_err(errors::to_py)?;
        let mut result = SessionResult::new(py, &self.morphology, l, record)?;
        result.rerun = delivered?;
        Ok(result)
    }

    /// The session's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.learning.seed
    }

    fn __repr__(&self) -> String {
        let l = &self.learning;
        format!(
            "Session('{}', target=({}, {}), seed={}, {} updates)",
            l.morphology.name(),
            l.target[0],
            l.target[1],
            l.seed,
            l.config.updates
        )
    }
}

/// What a session recorded, as numpy arrays (U updates, D joints, K samples).
#[pyclass(module = "pdff", frozen)]
pub struct SessionResult {
    /// λ of every joint before every update, shape (U, D).
    #[pyo3(get)]
    pub lambdas: Py<PyArray2<f64>>,
    /// λ / Σλ, shape (U, D).
    #[pyo3(get)]
    pub relative: Py<PyArray2<f64>>,
    /// The cost of the mean before every update, shape (U,).
    #[pyo3(get)]
    pub costs: Py<PyArray1<f64>>,
    /// Its reach part, shape (U,).
    #[pyo3(get)]
    pub reach_costs: Py<PyArray1<f64>>,
    /// Its comfort part, shape (U,).
    #[pyo3(get)]
    pub comfort_costs: Py<PyArray1<f64>>,
    /// Its acceleration part, shape (U,).
    #[pyo3(get)]
    pub acceleration_costs: Py<PyArray1<f64>>,
    /// The K samples' costs at every update, shape (U, K).
    #[pyo3(get)]
    pub sample_costs: Py<PyArray2<f64>>,
    /// The joint angles at t_N of the final mean movement, shape (D,).
    #[pyo3(get)]
    pub final_angles: Py<PyArray1<f64>>,
    /// Its end effector, shape (2,).
    #[pyo3(get)]
    pub tip: Py<PyArray1<f64>>,
    /// Its distance to the target.
    #[pyo3(get)]
    pub final_error: f64,
    /// The final mean's cost.
    #[pyo3(get)]
    pub final_cost: f64,
    /// Rollouts with a NaN or infinite cost.
    #[pyo3(get)]
    pub non_finite: usize,
    /// Updates run (fewer than asked when the callback stopped the run).
    #[pyo3(get)]
    pub updates: usize,
    /// The target.
    #[pyo3(get)]
    pub target: (f64, f64),
    /// Where the rerun stream went (`None` without `rerun=`).
    #[pyo3(get)]
    pub rerun: Option<String>,
    record: SessionRecord,
    learning: Learning,
}

impl SessionResult {
    fn new(
        py: Python<'_>,
        morphology: &PyMorphology,
        learning: &Learning,
        record: SessionRecord,
    ) -> PyResult<Self> {
        let d = morphology.inner.dofs();
        let part =
            |f: fn(&Cost) -> f64| PyArray1::from_vec(py, record.mean_costs.iter().map(f).collect()).unbind();
        let k = record.sample_costs.first().map_or(0, Vec::len);
        let learned = movement(
            &learning.morphology,
            learning.target,
            &learning.config,
            &record.final_mean,
        )
        .map_err(errors::to_py)?;
        Ok(Self {
            lambdas: matrix(py, &record.lambdas, d).unbind(),
            relative: matrix(py, &record.relative_exploration(), d).unbind(),
            costs: part(Cost::total),
            reach_costs: part(|c| c.reach),
            comfort_costs: part(|c| c.comfort),
            acceleration_costs: part(|c| c.acceleration),
            sample_costs: matrix(py, &record.sample_costs, k).unbind(),
            final_angles: PyArray1::from_slice(py, learned.terminal_angles()).unbind(),
            tip: PyArray1::from_slice(py, &record.final_tip).unbind(),
            final_error: record.final_error,
            final_cost: record.final_cost.total(),
            non_finite: record.non_finite,
            updates: record.lambdas.len(),
            target: (learning.target[0], learning.target[1]),
            rerun: None,
            record,
            learning: learning.clone(),
        })
    }
}

#[pymethods]
impl SessionResult {
    /// The mean movement of update `u` (1 to U; U + 1 is the learned one):
    /// a dict of `time` (T,), `angles` (T, D) and `tip` (T, 2), the policy's
    /// desired movement posed kinematically (in dynamic mode, what the
    /// controller was asked to track).
    fn movement<'py>(&self, py: Python<'py>, u: usize) -> PyResult<Bound<'py, PyDict>> {
        let r = &self.record;
        let theta = match u.checked_sub(1) {
            Some(i) if i < r.means.len() => &r.means[i],
            Some(i) if i == r.means.len() => &r.final_mean,
            _ => {
                return Err(errors::bad(
                    "u",
                    u,
                    "give an update from 1 to U + 1 (the learned movement)",
                ));
            }
        };
        let l = &self.learning;
        let mv = movement(&l.morphology, l.target, &l.config, theta).map_err(errors::to_py)?;
        let tips: Vec<Vec<f64>> = mv.tips().iter().map(|t| t.to_vec()).collect();
        let out = PyDict::new(py);
        out.set_item("time", PyArray1::from_slice(py, &mv.time))?;
        out.set_item("angles", matrix(py, &mv.angles, l.morphology.dofs()))?;
        out.set_item("tip", matrix(py, &tips, 2))?;
        Ok(out)
    }

    /// λ of one joint (0 is the shoulder) at every update, shape (U,).
    fn lambda_of<'py>(&self, py: Python<'py>, joint: usize) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let lambdas = self.record.lambda_of(joint).map_err(errors::parameter)?;
        Ok(PyArray1::from_vec(py, lambdas))
    }

    fn __repr__(&self) -> String {
        format!(
            "SessionResult({} updates, final_error={:.4}, final_cost={:.5})",
            self.updates, self.final_error, self.final_cost
        )
    }
}
