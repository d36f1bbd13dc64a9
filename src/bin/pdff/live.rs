//! Opening and closing the live stream, telling the user where it goes.

use std::path::Path;

use anyhow::Result;

use pdff::observer::{Live, RerunSink};

/// Opens the live stream asked for, telling the user where it goes.
pub fn open_live(sink: &RerunSink, name: &str, fallback: &Path) -> Result<Option<Live>> {
    let live = Live::open(sink, name, fallback)?;
    if let Some(live) = &live {
        match (live.notice(), live.file()) {
            (Some(notice), _) => eprintln!("rerun: {notice}"),
            (None, Some(file)) => eprintln!("rerun: recording to {}", file.display()),
            (None, None) => eprintln!("rerun: streaming ({sink})"),
        }
    }
    Ok(live)
}

/// Flushes the live stream before exit.
pub fn finish_live(live: Option<Live>) -> Result<()> {
    if let Some(live) = live {
        let file = live.file().map(Path::to_path_buf);
        live.finish()?;
        if let Some(file) = file {
            eprintln!(
                "rerun: wrote {} (open it with: rerun {})",
                file.display(),
                file.display()
            );
        }
    }
    Ok(())
}
