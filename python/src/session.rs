//! `pdff.Session`: one learning session, its record as numpy arrays, a
//! callback per update, Ctrl-C within one update.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict};

use pdff::error::{Error, ObserverError};
use pdff::learn::{Cost, Policy, Rollout, Task};
use pdff::optim::{Flow, Observer, UpdateState};
use pdff::sim::{Arm, Controller, DynamicsConfig, Gravity};
use pdff::study::{Mode, Preset, Session, SessionConfig, SessionRecord};

use crate::arms::PyMorphology;
use crate::errors;
use crate::optimizer::{covariance_form, matrix};

/// `preset`: `"paper"` or `"matlab2013"`.
pub fn preset(name: &str) -> PyResult<Preset> {
    Preset::ALL
        .into_iter()
        .find(|p| p.name() == name)
        .ok_or_else(|| errors::bad("preset", name, "use 'paper' or 'matlab2013'"))
}

/// The options a session takes besides its preset and mode, with what they set.
const OVERRIDES: &str = "updates, samples, lambda_init, h, covariance, n_basis, gravity, gravity_compensation, substeps, solver_iterations";

/// A preset's session configuration in `mode` with `overrides` applied.
pub fn session_config(
    preset_name: &str,
    mode: &str,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<SessionConfig> {
    let mut config = preset(preset_name)?.config();
    let mut dynamics = match mode {
        "kinematic" => None,
        "dynamic" => Some(DynamicsConfig::default()),
        other => return Err(errors::bad("mode", other, "use 'kinematic' or 'dynamic'")),
    };
    let Some(overrides) = overrides else {
        if let Some(d) = dynamics {
            config.mode = Mode::Dynamic(d);
        }
        return Ok(config);
    };
    let mut keys: Vec<(String, Bound<'_, PyAny>)> = overrides
        .iter()
        .map(|(k, v)| Ok((k.extract::<String>()?, v)))
        .collect::<PyResult<_>>()?;
    keys.sort_by(|a, b| a.0.cmp(&b.0));
    let dynamic_only = |d: &mut Option<DynamicsConfig>, key: &str| -> PyResult<()> {
        if d.is_none() {
            return Err(errors::raise(
                "ParameterError",
                format!("invalid {key}: it applies to mode='dynamic' only"),
            ));
        }
        Ok(())
    };
    for (key, value) in keys {
        match key.as_str() {
            "updates" => config.updates = value.extract()?,
            "samples" => config.optimizer.samples = value.extract()?,
            "lambda_init" => config.optimizer.lambda_init = value.extract()?,
            "h" => config.optimizer.weighting = pdff::optim::Weighting::PiBB { h: value.extract()? },
            "covariance" => config.optimizer.covariance = covariance_form(&value.extract::<String>()?)?,
            "n_basis" => config.policy.basis.n_basis = value.extract()?,
            "gravity" => {
                dynamic_only(&mut dynamics, "gravity")?;
                let g = match value.extract::<String>()?.as_str() {
                    "world" => Gravity::World,
                    "off" => Gravity::Off,
                    "plane" => Gravity::Plane,
                    other => return Err(errors::bad("gravity", other, "use 'world', 'off' or 'plane'")),
                };
                if let Some(d) = dynamics.as_mut() {
                    d.gravity = g;
                }
            }
            "gravity_compensation" => {
                dynamic_only(&mut dynamics, "gravity_compensation")?;
                let on: bool = value.extract()?;
                if let Some(d) = dynamics.as_mut()
                    && let Controller::ComputedTorque {
                        gravity_compensation, ..
                    } = &mut d.controller
                {
                    *gravity_compensation = on;
                }
            }
            "substeps" => {
                dynamic_only(&mut dynamics, "substeps")?;
                if let Some(d) = dynamics.as_mut() {
                    d.substeps = value.extract()?;
                }
            }
            "solver_iterations" => {
                dynamic_only(&mut dynamics, "solver_iterations")?;
                if let Some(d) = dynamics.as_mut() {
                    d.solver_iterations = value.extract()?;
                }
            }
            other => {
                return Err(errors::raise(
                    "ParameterError",
                    format!("unknown session option '{other}': the options are {OVERRIDES}"),
                ));
            }
        }
    }
    if let Some(d) = dynamics {
        config.mode = Mode::Dynamic(d);
    }
    config.validate().map_err(errors::parameter)?;
    Ok(config)
}

/// Records every update's mean, checks Ctrl-C and calls the user's
/// callback (with the GIL, briefly) at every update.
struct PyObserver {
    callback: Option<Py<PyAny>>,
    means: Vec<Vec<f64>>,
    error: Option<PyErr>,
}

impl Observer<Cost> for PyObserver {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.means.push(s.mean.to_vec());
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
/// `"matlab2013"`) in `"kinematic"` or `"dynamic"` mode. Keyword overrides:
/// `updates`, `samples`, `lambda_init`, `h`, `covariance`, `n_basis`, and in
/// dynamic mode `gravity` (`"world"`, `"off"`, `"plane"`),
/// `gravity_compensation`, `substeps`, `solver_iterations`.
#[pyclass(name = "Session", module = "pdff", frozen)]
pub struct PySession {
    morphology: PyMorphology,
    target: [f64; 2],
    config: SessionConfig,
    seed: u64,
}

#[pymethods]
impl PySession {
    #[new]
    #[pyo3(signature = (morphology, target, preset="paper", mode="kinematic", seed=1, **overrides))]
    fn new(
        morphology: PyRef<'_, PyMorphology>,
        target: (f64, f64),
        preset: &str,
        mode: &str,
        seed: u64,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let config = session_config(preset, mode, overrides)?;
        let target = [target.0, target.1];
        // Checks the target and the arm now, not at run().
        Session::new(&morphology.inner, target, config.clone(), seed).map_err(errors::to_py)?;
        Ok(Self {
            morphology: morphology.clone(),
            target,
            config,
            seed,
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
        let name = self.morphology.inner.name().to_string();
        let title = format!(
            "learn {name} ({}, {}) seed {}",
            self.target[0], self.target[1], self.seed
        );
        let fallback = std::path::PathBuf::from(format!("learn_{name}.rrd"));
        let live = crate::live::open(rerun, &title, &fallback, rerun_timeout)?;
        let mut observer = PyObserver {
            callback,
            means: Vec::new(),
            error: None,
        };
        let outcome = py.detach(|| -> Result<SessionRecord, Error> {
            let session = Session::new(
                &self.morphology.inner,
                self.target,
                self.config.clone(),
                self.seed,
            )?;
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
        let mut means = observer.means;
        means.push(record.final_mean.clone());
        let mut result = SessionResult::new(py, &self.morphology, self.target, &self.config, record, means)?;
        result.rerun = delivered?;
        Ok(result)
    }

    /// The session's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }

    fn __repr__(&self) -> String {
        format!(
            "Session('{}', target=({}, {}), seed={}, {} updates)",
            self.morphology.inner.name(),
            self.target[0],
            self.target[1],
            self.seed,
            self.config.updates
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
    means: Vec<Vec<f64>>,
    lambda_rows: Vec<Vec<f64>>,
    morphology: PyMorphology,
    config: SessionConfig,
}

impl SessionResult {
    fn new(
        py: Python<'_>,
        morphology: &PyMorphology,
        target: [f64; 2],
        config: &SessionConfig,
        record: SessionRecord,
        means: Vec<Vec<f64>>,
    ) -> PyResult<Self> {
        let d = morphology.inner.dofs();
        let relative: Vec<Vec<f64>> = record
            .lambdas
            .iter()
            .map(|l| {
                let sum: f64 = l.iter().sum();
                l.iter().map(|x| x / sum).collect()
            })
            .collect();
        let part =
            |f: fn(&Cost) -> f64| PyArray1::from_vec(py, record.mean_costs.iter().map(f).collect()).unbind();
        let k = record.sample_costs.first().map_or(0, Vec::len);
        let movement = movement_of(morphology, target, config, &record.final_mean)?;
        Ok(Self {
            lambdas: matrix(py, &record.lambdas, d).unbind(),
            relative: matrix(py, &relative, d).unbind(),
            costs: part(Cost::total),
            reach_costs: part(|c| c.reach),
            comfort_costs: part(|c| c.comfort),
            acceleration_costs: part(|c| c.acceleration),
            sample_costs: matrix(py, &record.sample_costs, k).unbind(),
            final_angles: PyArray1::from_vec(py, movement.terminal_angles).unbind(),
            tip: PyArray1::from_slice(py, &record.final_tip).unbind(),
            final_error: record.final_error,
            final_cost: record.final_cost.total(),
            non_finite: record.non_finite,
            updates: record.lambdas.len(),
            target: (target[0], target[1]),
            rerun: None,
            means,
            lambda_rows: record.lambdas.clone(),
            morphology: morphology.clone(),
            config: config.clone(),
        })
    }
}

/// A mean's desired movement (the policy's integrated accelerations, posed
/// by the kinematic arm) and its angles at t_N.
struct Movement {
    time: Vec<f64>,
    angles: Vec<Vec<f64>>,
    tips: Vec<Vec<f64>>,
    terminal_angles: Vec<f64>,
}

fn movement_of(
    morphology: &PyMorphology,
    target: [f64; 2],
    config: &SessionConfig,
    theta: &[f64],
) -> PyResult<Movement> {
    let m = &morphology.inner;
    let arm = Arm::new(m).map_err(errors::to_py)?;
    let policy = Policy::new(config.policy, m.dofs()).map_err(errors::parameter)?;
    let task = Task::for_arm(m, target, config.cost);
    let mut rollout = Rollout::new(&arm, &policy, &task).map_err(errors::parameter)?;
    let (trajectory, _) = rollout.run(theta).map_err(errors::parameter)?;
    let steps = trajectory.n_steps();
    let angles: Vec<Vec<f64>> = (0..steps).map(|t| trajectory.angles(t).to_vec()).collect();
    let tips = angles.iter().map(|q| m.end_effector(q).to_vec()).collect();
    let terminal = rollout.terminal_step().min(steps.saturating_sub(1));
    Ok(Movement {
        time: (0..steps).map(|t| policy.time(t)).collect(),
        terminal_angles: angles.get(terminal).cloned().unwrap_or_default(),
        angles,
        tips,
    })
}

#[pymethods]
impl SessionResult {
    /// The mean movement of update `u` (1 to U; U + 1 is the learned one):
    /// a dict of `time` (T,), `angles` (T, D) and `tip` (T, 2), the policy's
    /// desired movement posed kinematically (in dynamic mode, what the
    /// controller was asked to track).
    fn movement<'py>(&self, py: Python<'py>, u: usize) -> PyResult<Bound<'py, PyDict>> {
        let theta = u
            .checked_sub(1)
            .and_then(|i| self.means.get(i))
            .ok_or_else(|| errors::bad("u", u, "give an update from 1 to U + 1 (the learned movement)"))?;
        let mv = movement_of(
            &self.morphology,
            [self.target.0, self.target.1],
            &self.config,
            theta,
        )?;
        let d = self.morphology.inner.dofs();
        let out = PyDict::new(py);
        out.set_item("time", PyArray1::from_vec(py, mv.time))?;
        out.set_item("angles", matrix(py, &mv.angles, d))?;
        out.set_item("tip", matrix(py, &mv.tips, 2))?;
        Ok(out)
    }

    /// λ of one joint (0 is the shoulder) at every update, shape (U,).
    fn lambda_of<'py>(&self, py: Python<'py>, joint: usize) -> PyResult<Bound<'py, PyArray1<f64>>> {
        if joint >= self.morphology.inner.dofs() {
            return Err(errors::bad(
                "joint",
                joint,
                "give a joint from 0 (the shoulder) to D - 1",
            ));
        }
        Ok(PyArray1::from_vec(
            py,
            self.lambda_rows.iter().map(|l| l[joint]).collect(),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "SessionResult({} updates, final_error={:.4}, final_cost={:.5})",
            self.updates, self.final_error, self.final_cost
        )
    }
}
