//! `rerun=`: live viewing from Python, with the command line's sinks and
//! guarantees (`pdff::observer::Live`): a viewer that does not take the
//! recording gets it as a file instead, with a warning.

use std::path::Path;
use std::time::Duration;

use pyo3::prelude::*;

use pdff::observer::{Delivery, Live, RerunSink, StreamError};

use crate::errors;

/// The stream `rerun` asks for (`None`: none), falling back to `fallback`.
pub fn open(rerun: Option<&str>, title: &str, fallback: &Path, timeout: f64) -> PyResult<Option<Live>> {
    let Some(text) = rerun else {
        return Ok(None);
    };
    let sink: RerunSink = text.parse().map_err(errors::parameter)?;
    if !(timeout.is_finite() && timeout > 0.0 && timeout <= 86_400.0) {
        return Err(errors::bad(
            "rerun_timeout",
            timeout,
            "must be a number of seconds > 0 and at most 86400",
        ));
    }
    let live = Live::open(&sink, title, fallback).map_err(stream)?;
    Ok(live.map(|l| l.with_timeout(Duration::from_secs_f64(timeout))))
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
    Ok(Some(match delivery {
        Delivery::Viewer(url) => format!("the viewer at {url} has the whole recording"),
        Delivery::File(file) => format!(
            "wrote {} (open it with: rerun {})",
            file.display(),
            file.display()
        ),
        Delivery::Fallback { file, why } => {
            let message = format!(
                "rerun: {why}; saved the whole recording to {} instead (open it with: rerun {})",
                file.display(),
                file.display()
            );
            let warnings = py.import("warnings")?;
            warnings.call_method1("warn", (message.clone(),))?;
            message
        }
    }))
}
