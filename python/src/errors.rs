//! The library's errors as the Python exceptions of `pdff/_errors.py`,
//! with the library's messages.

use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;

use pdff::error::{Error, MorphologyError, OptimizerError, ParameterError};

/// `message` with every parameter the library writes in backticks
/// (`` `lambda_init` ``) spelled as Python's keyword (`lambda_init=`).
pub fn keywords(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(start) = rest.find('`') {
        out.push_str(&rest[..start]);
        let after = &rest[start + 1..];
        match after.find('`') {
            Some(end)
                if !after[..end].is_empty()
                    && after[..end]
                        .chars()
                        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_') =>
            {
                let name = &after[..end];
                rest = &after[end + 1..];
                // `invalid name = value`: the name alone reads best there.
                if rest.starts_with(" = ") {
                    out.push_str(name);
                } else {
                    out.push_str(&keyword(name));
                }
            }
            _ => {
                out.push('`');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The keyword of the library's parameter `name`: `name=`, and for the
/// parts of a study that are on unless turned off, the keyword that turns
/// them off (`map=False`).
fn keyword(name: &str) -> String {
    match name {
        "ablation" | "sweep" | "map" | "timings" => format!("{name}=False"),
        _ => format!("{name}="),
    }
}

/// An instance of the exception class `name` of `pdff._errors` with
/// `message`, its parameters spelled as keywords (a `RuntimeError` if the
/// module cannot be imported).
pub fn raise(name: &str, message: String) -> PyErr {
    let message = keywords(&message);
    Python::attach(|py| {
        let class = py.import("pdff._errors").and_then(|m| m.getattr(name));
        match class {
            Ok(class) => match class.call1((message.clone(),)) {
                Ok(instance) => PyErr::from_value(instance),
                Err(e) => e,
            },
            Err(_) => PyRuntimeError::new_err(message),
        }
    })
}

/// Any library error.
pub fn to_py(e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Morphology(_) | Error::Arm { .. } => raise("UrdfError", message),
        Error::Parameter(_) | Error::Request(_) => raise("ParameterError", message),
        Error::Optimizer(_) => raise("OptimizerError", message),
        Error::Interrupted => PyKeyboardInterrupt::new_err(message),
        Error::Store(_) | Error::File(_) | Error::Output(_) => raise("StudyError", message),
        Error::Dynamics(_) | Error::Chain(_) | Error::Obstacle(_) => raise("SimulationError", message),
        _ => raise("PdffError", message),
    }
}

/// A morphology error.
pub fn morphology(e: MorphologyError) -> PyErr {
    raise("UrdfError", e.to_string())
}

/// A parameter error.
pub fn parameter(e: ParameterError) -> PyErr {
    raise("ParameterError", e.to_string())
}

/// An optimizer error.
pub fn optimizer(e: OptimizerError) -> PyErr {
    raise("OptimizerError", e.to_string())
}

/// A parameter error from its parts, as the library words them.
pub fn bad(name: &'static str, value: impl std::fmt::Display, why: &'static str) -> PyErr {
    parameter(ParameterError::new(name, value, why))
}
