//! Keyword arguments into the library's options: every string through the
//! library's `FromStr`, every session option into `SessionOptions`, the
//! folder options into `Folder`. Nothing here decides what a study is.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict};

use pdff::model::{Loader, Morphology, Selection};
use pdff::reproduce::plan::{Arms, Folder};
use pdff::study::{Difference, Preset, SessionOptions, Shard};

use crate::arms::PyMorphology;
use crate::errors;

/// The session options a keyword may set, by their library names.
pub const SESSION_OPTIONS: &str = "preset, switches, kinematics, updates, samples, optimizer, weighting, h, elites, \
     lambda_init, lambda_min, lambda_max, relative_floor, covariance, n_basis, width, duration, horizon, dt, mode, \
     controller, kp, kd, ct_feedback, gravity, gravity_compensation, substeps, solver_iterations, obstacle_file, \
     obstacles, collision_weight";

/// A string option through the library's `FromStr`.
fn parsed<T>(value: &Bound<'_, PyAny>) -> PyResult<T>
where
    T: std::str::FromStr<Err = pdff::error::ParameterError>,
{
    value.extract::<String>()?.parse::<T>().map_err(errors::parameter)
}

/// Sets one session option `key` to `value`; `Ok(false)` for a key that is
/// not a session option.
pub fn set_session_option(o: &mut SessionOptions, key: &str, value: &Bound<'_, PyAny>) -> PyResult<bool> {
    match key {
        "preset" => o.preset = Some(parsed::<Preset>(value)?),
        "switches" => {
            let map: std::collections::BTreeMap<String, String> = value.extract()?;
            o.switches = map
                .iter()
                .map(|(d, p)| Ok((d.parse::<Difference>()?, p.parse::<Preset>()?)))
                .collect::<Result<_, pdff::error::ParameterError>>()
                .map_err(errors::parameter)?;
        }
        "kinematics" => o.kinematics = Some(parsed(value)?),
        "updates" => o.updates = Some(value.extract()?),
        "samples" => o.samples = Some(value.extract()?),
        "optimizer" => o.optimizer = Some(parsed(value)?),
        "weighting" => o.weighting = Some(parsed(value)?),
        "h" => o.h = Some(value.extract()?),
        "elites" => o.elites = Some(value.extract()?),
        "lambda_init" => o.lambda_init = Some(value.extract()?),
        "lambda_min" => o.lambda_min = Some(value.extract()?),
        "lambda_max" => o.lambda_max = Some(value.extract()?),
        "relative_floor" => o.relative_floor = Some(value.extract()?),
        "covariance" => o.covariance = Some(parsed(value)?),
        "n_basis" => o.n_basis = Some(value.extract()?),
        "width" => o.width = Some(value.extract()?),
        "duration" => o.duration = Some(value.extract()?),
        "horizon" => o.horizon = Some(value.extract()?),
        "dt" => o.dt = Some(value.extract()?),
        "mode" => set_mode(o, &value.extract::<String>()?)?,
        "controller" => o.dynamics.controller = Some(parsed(value)?),
        "kp" => o.dynamics.kp = Some(value.extract()?),
        "kd" => o.dynamics.kd = Some(value.extract()?),
        "ct_feedback" => o.dynamics.ct_feedback = Some(value.extract()?),
        "gravity" => o.dynamics.gravity = Some(parsed(value)?),
        "gravity_compensation" => o.dynamics.gravity_compensation = Some(value.extract()?),
        "substeps" => o.dynamics.substeps = Some(value.extract()?),
        "solver_iterations" => o.dynamics.solver_iterations = Some(value.extract()?),
        "obstacle_file" => o.dynamics.obstacle_file = Some(value.extract::<PathBuf>()?),
        "obstacles" => {
            let specs: Vec<String> = value.extract()?;
            o.dynamics.obstacles = specs
                .iter()
                .map(|s| pdff::sim::Obstacle::parse(s))
                .collect::<Result<_, _>>()
                .map_err(|e| errors::to_py(e.into()))?;
        }
        "collision_weight" => o.dynamics.collision_weight = Some(value.extract()?),
        _ => return Ok(false),
    }
    Ok(true)
}

/// Sets the mode, `kinematic` or `dynamic` (the library's names).
pub fn set_mode(o: &mut SessionOptions, mode: &str) -> PyResult<()> {
    let parsed: pdff::study::Mode = mode.parse().map_err(errors::parameter)?;
    o.dynamics.dynamic = matches!(parsed, pdff::study::Mode::Dynamic(_));
    Ok(())
}

/// The session options of `kwargs` (every key must be one), on top of `o`.
pub fn session_options(
    mut o: SessionOptions,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<SessionOptions> {
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let key: String = key.extract()?;
            if !set_session_option(&mut o, &key, &value)? {
                return Err(errors::raise(
                    "ParameterError",
                    format!("unknown option '{key}': the session options are {SESSION_OPTIONS}"),
                ));
            }
        }
    }
    Ok(o)
}

/// The arms of a study: `urdf` (files, each named by its stem, loaded with
/// `joints`, `lock`, `tip`), or `arms` (Morphology objects, each named as
/// it was loaded), or the paper's three.
pub fn arms(urdf: Option<Vec<PathBuf>>, arms: Option<Vec<Bound<'_, PyMorphology>>>) -> PyResult<Arms> {
    match (urdf, arms) {
        (Some(_), Some(_)) => Err(errors::bad(
            "urdf",
            "with arms",
            "give the arms either as files (urdf=) or as Morphology objects (arms=)",
        )),
        (Some(paths), None) => Ok(Arms::Files(paths)),
        (None, Some(list)) => Ok(Arms::Given(
            list.iter()
                .map(|m| {
                    let m = m.get();
                    (m.study_name.clone(), m.inner.clone())
                })
                .collect::<Vec<(String, Morphology)>>(),
        )),
        (None, None) => Ok(Arms::Paper),
    }
}

/// The loader of `joints`, `lock` (a dict of angles) and `tip`.
pub fn loader(
    joints: Option<Vec<String>>,
    lock: Option<std::collections::HashMap<String, f64>>,
    tip: Option<String>,
) -> Loader {
    let mut selection = match joints {
        Some(j) => Selection::joints(j),
        None => Selection::all(),
    };
    let mut locks: Vec<(String, f64)> = lock.unwrap_or_default().into_iter().collect();
    locks.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, angle) in locks {
        selection = selection.lock(name, angle);
    }
    if let Some(t) = tip {
        selection = selection.tip(t);
    }
    Morphology::loader().selection(selection)
}

/// A study's folder: `out` (or a temporary folder, returned to be removed),
/// `resume`, `force`, `shard` (`"I/N"`).
pub fn folder(
    out: Option<PathBuf>,
    resume: bool,
    force: bool,
    shard: Option<&str>,
) -> PyResult<(Folder, Option<tempfile::TempDir>)> {
    let (path, temporary) = match out {
        Some(o) => (o, None),
        None => {
            let t = tempfile::tempdir()
                .map_err(|e| errors::raise("StudyError", format!("cannot make a temporary folder: {e}")))?;
            (t.path().to_path_buf(), Some(t))
        }
    };
    let mut f = Folder::new(path);
    f.resume = resume;
    f.force = force;
    f.shard = match shard {
        None => None,
        Some(text) => Some(text.parse::<Shard>().map_err(errors::parameter)?),
    };
    Ok((f, temporary))
}
