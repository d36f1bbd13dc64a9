//! `rerun=`: live viewing from Python, with the command line's sinks and
//! guarantees (`pdff::observer::Live`): a viewer that does not take the
//! recording gets it as a file instead, with a warning.

use std::path::Path;

use pyo3::prelude::*;

use pdff::observer::{Delivery, Live, StreamError};
use pdff::reproduce::plan::StreamPlan;

use crate::errors;

/// The stream `rerun` asks for (`None`: none), falling back to
/// `fallback`; the timeout is checked by the library.
pub fn open(rerun: Option<&str>, title: &str, fallback: &Path, timeout: f64) -> PyResult<Option<Live>> {
    let Some(text) = rerun else {
        return Ok(None);
    };
    let mut plan = StreamPlan::new(text.parse().map_err(errors::parameter)?);
    plan.timeout = timeout;
    plan.open(title, fallback).map_err(errors::to_py)
}

/// A stream error; a build without rerun says how to get it.
pub fn stream(e: StreamError) -> PyErr {
    match e {
        StreamError::NotBuilt(sink) => errors::raise(
            "RerunUnavailable",
            format!(
                "rerun='{sink}': this pdff was built without live viewing; reinstall it with \
                 MATURIN_PEP517_ARGS=\"--features rerun\" pip install ./python (a longer build), \
                 or stream with the command line (pdff learn --rerun {sink})"
            ),
        ),
        other => errors::raise("StudyError", other.to_string()),
    }
}

/// Delivers the stream; where it went, as a sentence (a viewer that did not
/// take it is a Python warning, and the recording is saved instead).
pub fn finish(py: Python<'_>, live: Option<Live>) -> PyResult<Option<String>> {
    let Some(live) = live else {
        return Ok(None);
    };
    let delivery = py.detach(|| live.finish()).map_err(stream)?;
    let message = delivery.to_string();
    if matches!(delivery, Delivery::Fallback { .. }) {
        let warnings = py.import("warnings")?;
        warnings.call_method1("warn", (format!("rerun: {message}"),))?;
        return Ok(Some(format!("rerun: {message}")));
    }
    Ok(Some(message))
}
