//! The library's errors as the Python exceptions of `pdff/_errors.py`,
//! with the library's messages in Python's words: a parameter the library
//! names (`` `lock` ``, see `pdff::error`) is written as the keyword
//! argument that sets it (`lock=`).

use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;

use pdff::error::{Error, MorphologyError, OptimizerError, PARAMETERS, ParameterError, spell_parameters};

/// The library's parameters (`pdff::error::PARAMETERS`) that no keyword
/// argument of the Python package sets: the file size limits and the
/// package folders keep the library's defaults.
const NO_KEYWORD: [&str; 3] = ["max_urdf_bytes", "max_mesh_bytes", "package_path"];

/// The keyword argument of the library's parameter `name` (`lock` →
/// `lock=`; for the parts of a study that are on unless turned off, the
/// keyword that turns them off: `map=False`), if the Python package has one.
pub fn keyword(name: &str) -> Option<String> {
    if NO_KEYWORD.contains(&name) {
        return None;
    }
    Some(match name {
        "ablation" | "sweep" | "map" | "timings" => format!("{name}=False"),
        _ => format!("{name}="),
    })
}

/// A message of the library with its parameters spelled as keyword
/// arguments; a parameter Python has no keyword for stays as the library
/// wrote it. In `invalid `samples` = 0` the name alone reads best.
pub fn render(message: &str) -> String {
    let mut message = message.to_string();
    for p in PARAMETERS {
        let quoted = format!("`{p}` = ");
        if message.contains(&quoted) {
            message = message.replace(&quoted, &format!("{p} = "));
        }
    }
    spell_parameters(&message, keyword)
}

/// An instance of the exception class `name` of `pdff._errors` with
/// `message`, its parameters spelled as keyword arguments (a `RuntimeError`
/// if the module cannot be imported).
pub fn raise(name: &str, message: String) -> PyErr {
    let message = render(&message);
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
        Error::Store(_) | Error::Io(_) | Error::Output(_) => raise("StudyError", message),
        Error::Dynamics(_) | Error::Chain(_) | Error::Obstacle(_) => raise("SimulationError", message),
        // RerunUnavailable for a build without rerun, else StudyError.
        Error::Stream(e) => crate::live::stream(e),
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

#[cfg(test)]
mod tests {
    use super::*;
    use pdff::model::{Morphology, Selection};

    /// The message of loading `urdf/robots/ur_like.urdf` with `selection`.
    fn ur_like(selection: Selection) -> String {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/robots/ur_like.urdf");
        match Morphology::loader().selection(selection).file(path) {
            Ok(_) => panic!("{path} loaded"),
            Err(e) => render(&e.to_string()),
        }
    }

    #[test]
    fn the_librarys_parameters_become_keyword_arguments() {
        let lock = ur_like(Selection::all().lock("nope", 1.0));
        assert!(lock.contains("lock= names joint 'nope'"), "{lock}");
        assert!(!lock.contains("--lock") && !lock.contains("`lock`"), "{lock}");
        let tip = ur_like(
            Selection::joints(["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]).tip("nowhere"),
        );
        assert!(tip.contains("tip= names link 'nowhere'"), "{tip}");
        let joints = ur_like(Selection::all());
        assert!(joints.contains("with joints= (Selection::joints)"), "{joints}");
        // A parameter without a keyword stays as the library wrote it.
        assert_eq!(render("raise `max_urdf_bytes`"), "raise `max_urdf_bytes`");
        assert_eq!(render("choose another `out`"), "choose another out=");
    }
}
