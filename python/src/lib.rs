//! `pdff._pdff`: the Python bindings of the `pdff` library.
//!
//! This crate converts types (numpy arrays in and out), releases the GIL
//! while Rust works, turns the library's errors into the exceptions of
//! `pdff/_errors.py`, and lets Ctrl-C stop a long run. It holds no study
//! logic: every number comes from the `pdff` crate.

use pyo3::prelude::*;

mod arms;
mod causes;
mod errors;
mod live;
mod optimizer;
mod options;
mod session;
mod study;

/// The extension module; `pdff/__init__.py` re-exports what it defines.
#[pymodule]
fn _pdff(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<arms::PyMorphology>()?;
    m.add_class::<arms::PyArm>()?;
    m.add_class::<optimizer::PyPiBB>()?;
    m.add_class::<optimizer::MinimizeResult>()?;
    m.add_function(wrap_pyfunction!(optimizer::minimize, m)?)?;
    m.add_class::<session::PySession>()?;
    m.add_class::<session::SessionResult>()?;
    m.add_function(wrap_pyfunction!(study::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(study::paper, m)?)?;
    m.add_function(wrap_pyfunction!(study::ablate, m)?)?;
    m.add_function(wrap_pyfunction!(study::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(study::map, m)?)?;
    m.add_function(wrap_pyfunction!(causes::mechanism, m)?)?;
    m.add_function(wrap_pyfunction!(causes::robots, m)?)?;
    m.add("HAS_RERUN", cfg!(feature = "rerun"))?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
