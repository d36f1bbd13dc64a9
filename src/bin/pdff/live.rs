//! Opening and closing the live stream, telling the user where it goes.
//!
//! The commands write their results (CSV, printed summary, reports) before
//! [`finish_live`]: a viewer problem never costs a result. A recording that
//! cannot be delivered to a viewer is saved to a file with a warning, and
//! the command still exits 0; only a file that cannot be written at all is
//! an error (exit 1, after the results).

use std::path::Path;

use anyhow::Result;

use pdff::observer::{Delivery, Live};

use crate::args::RerunArgs;

/// Opens the live stream asked for (its timeout checked by the library),
/// telling the user where it goes.
pub fn open_live(args: &RerunArgs, name: &str, fallback: &Path) -> Result<Option<Live>> {
    let stream = args.stream([1, 1]);
    let timeout = stream.timeout()?;
    let live = stream.open(name, fallback)?;
    if let Some(live) = &live {
        if let Some(notice) = live.notice() {
            eprintln!("rerun: {notice}");
        }
        match (live.file(), live.url()) {
            (Some(file), _) if live.notice().is_none() => eprintln!("rerun: recording to {}", file.display()),
            (None, Some(url)) => eprintln!(
                "rerun: streaming to {url} (a viewer has until {} s after the end to take it, else it is saved to {})",
                timeout.as_secs_f64(),
                live.fallback().display()
            ),
            _ => {}
        }
    }
    Ok(live)
}

/// Delivers the live stream, after the results are written; says where it went.
pub fn finish_live(live: Option<Live>) -> Result<()> {
    let Some(live) = live else {
        return Ok(());
    };
    let delivery = live.finish()?;
    if matches!(delivery, Delivery::Fallback { .. }) {
        eprintln!("warning: rerun: {delivery}");
    } else {
        eprintln!("rerun: {delivery}");
    }
    Ok(())
}
