//! Opening a recording stream where the user asked, and finishing it
//! without ever hanging or losing the recording.

use std::path::{Path, PathBuf};
use std::process::Child;
use std::time::Duration;

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::error::IoError;
use crate::files::{Durability, write_atomic};
use crate::observer::rerun::blueprint::Layout;
use crate::observer::rerun::relay::{Outcome, Relay};
use crate::observer::rerun::viewer::{
    display_problem, install_hint, listening, spawn_viewer, viewer_log, viewer_port, viewer_problem,
};
use crate::observer::sink::{Delivery, RerunSink, StreamError};

/// The application id of every recording (no dots or slashes: rerun forbids them).
pub const APPLICATION_ID: &str = "pdff";

/// How long [`Stream::finish`] waits for a viewer by default: to connect
/// (if it has not yet) and to take the whole recording.
pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(5);

/// Where the messages go.
#[derive(Debug)]
enum Target {
    /// An `.rrd` file written as the data comes.
    File(PathBuf),
    /// A viewer, through the [`Relay`]; `viewer` is the process pdff
    /// started, with its log file.
    Viewer {
        relay: Relay,
        viewer: Option<(Child, PathBuf)>,
    },
}

/// An open recording stream and where it goes.
///
/// Every wait is bounded: [`Stream::finish`] gives a viewer at most
/// [`Stream::timeout`] to connect and take the recording; if it does not
/// (no viewer listening, no display, a viewer that died), the whole
/// recording is written to the fallback file instead and
/// [`Delivery::Fallback`] says why.
#[derive(Debug)]
pub struct Stream {
    rec: RecordingStream,
    target: Target,
    fallback: PathBuf,
    timeout: Duration,
    notice: Option<String>,
}

impl Stream {
    /// Opens `sink` for a recording named `name`; `None` for [`RerunSink::Off`].
    ///
    /// `fallback` is the `.rrd` file the recording goes to when a viewer
    /// cannot take it: at once for [`RerunSink::Spawn`] without a viewer of
    /// this SDK's version on `PATH` or without a display ([`Stream::notice`]
    /// says so), at [`Stream::finish`] for a viewer that did not answer.
    pub fn open(sink: &RerunSink, name: &str, fallback: &Path) -> Result<Option<Stream>, StreamError> {
        let builder = || RecordingStreamBuilder::new(APPLICATION_ID).recording_name(name);
        let err = |e: &dyn std::fmt::Display| StreamError::Open {
            sink: sink.to_string(),
            message: e.to_string(),
        };
        let stream = |rec, target, notice| Stream {
            rec,
            target,
            fallback: fallback.to_path_buf(),
            timeout: DEFAULT_TIMEOUT,
            notice,
        };
        let save = |path: &Path, notice: Option<String>| -> Result<Stream, StreamError> {
            refuse_directory(path).map_err(|m| err(&m))?;
            let rec = builder().save(path).map_err(|e| err(&e))?;
            Ok(stream(rec, Target::File(path.to_path_buf()), notice))
        };
        let relay = |url: &str, viewer, notice| -> Result<Stream, StreamError> {
            let uri = parse_proxy_url(url).map_err(|m| err(&m))?;
            let relay = Relay::start(uri);
            let rec = builder()
                .set_sinks(vec![Box::new(relay.clone()) as Box<dyn rerun::sink::LogSink>])
                .map_err(|e| err(&e))?;
            Ok(stream(rec, Target::Viewer { relay, viewer }, notice))
        };
        Ok(Some(match sink {
            RerunSink::Off => return Ok(None),
            RerunSink::Save(path) => save(path, None)?,
            RerunSink::Connect(url) => {
                relay(url.as_deref().unwrap_or(rerun::DEFAULT_CONNECT_URL), None, None)?
            }
            RerunSink::Spawn => match viewer_problem().or_else(display_problem) {
                Some(why) => {
                    let notice = format!(
                        "{why}: saved the stream to {} instead.\n  view it: rerun {}\n  install the viewer: {}",
                        fallback.display(),
                        fallback.display(),
                        install_hint()
                    );
                    if let Some(dir) = fallback.parent().filter(|d| !d.as_os_str().is_empty()) {
                        std::fs::create_dir_all(dir).map_err(|e| IoError::new("create folder", dir, e))?;
                    }
                    save(fallback, Some(notice))?
                }
                None => {
                    let port = viewer_port().map_err(|m| err(&m))?;
                    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
                    if listening(port) {
                        let notice = format!("a viewer already listens on port {port}: streaming to it");
                        relay(&url, None, Some(notice))?
                    } else {
                        let log = viewer_log(port);
                        let child = spawn_viewer(port, &log).map_err(|m| err(&m))?;
                        let notice =
                            format!("started a viewer on port {port} (its output: {})", log.display());
                        relay(&url, Some((child, log)), Some(notice))?
                    }
                }
            },
        }))
    }

    /// How long [`Stream::finish`] waits for a viewer (default [`DEFAULT_TIMEOUT`]).
    pub fn with_timeout(mut self, timeout: Duration) -> Self {
        self.timeout = timeout;
        self
    }

    /// How long [`Stream::finish`] waits for a viewer.
    pub fn timeout(&self) -> Duration {
        self.timeout
    }

    /// The recording stream, to log more or to attach observers.
    pub fn recording(&self) -> &RecordingStream {
        &self.rec
    }

    /// The `.rrd` file written, if the stream goes to a file.
    pub fn file(&self) -> Option<&Path> {
        match &self.target {
            Target::File(path) => Some(path),
            Target::Viewer { .. } => None,
        }
    }

    /// The viewer's URL, if the stream goes to a viewer.
    pub fn url(&self) -> Option<&str> {
        match &self.target {
            Target::File(_) => None,
            Target::Viewer { relay, .. } => Some(relay.url()),
        }
    }

    /// The file the recording goes to if the viewer does not take it.
    pub fn fallback(&self) -> &Path {
        &self.fallback
    }

    /// A message for the user about where the stream went, when it is not
    /// simply where asked (spawn fell back to a file, reused a viewer,
    /// started one).
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// Sends `layout` as the layout the viewer opens with.
    pub fn send_layout(&self, layout: &Layout) -> Result<(), StreamError> {
        layout.send(&self.rec)
    }

    /// Delivers everything logged, never waiting longer than
    /// [`Stream::timeout`] for a viewer. A file is complete afterwards. A
    /// viewer that did not take the whole recording in time gets nothing
    /// more, and the whole recording goes to the fallback file
    /// ([`Delivery::Fallback`]); an error only when even that file cannot be
    /// written.
    pub fn finish(self) -> Result<Delivery, StreamError> {
        let Stream {
            rec,
            target,
            fallback,
            timeout,
            ..
        } = self;
        match target {
            Target::File(path) => {
                rec.flush_with_timeout(timeout.max(Duration::from_secs(60)))
                    .map_err(|e| StreamError::Deliver(format!("cannot finish {}: {e}", path.display())))?;
                rec.disconnect();
                Ok(Delivery::File(path))
            }
            Target::Viewer { relay, viewer } => {
                // Everything logged reaches the relay at once (it never blocks).
                let _ = rec.flush_with_timeout(timeout);
                let outcome = relay.finish(timeout);
                rec.disconnect();
                match outcome {
                    Outcome::Delivered => Ok(Delivery::Viewer(relay.url().to_string())),
                    Outcome::Pending | Outcome::Failed(_) => {
                        let mut why = match outcome {
                            Outcome::Failed(why) => why,
                            _ => format!("the viewer at {} did not take the recording", relay.url()),
                        };
                        why.push_str(&format!(" within {} s", timeout.as_secs_f64()));
                        if let Some((mut child, log)) = viewer
                            && let Ok(Some(status)) = child.try_wait()
                            && !status.success()
                        {
                            why.push_str(&format!(
                                "; the viewer pdff started exited ({status}), its output is in {}",
                                log.display()
                            ));
                        }
                        write_messages(&fallback, relay.messages())?;
                        Ok(Delivery::Fallback { file: fallback, why })
                    }
                }
            }
        }
    }
}

/// Writes `messages` as an `.rrd` file at `path` (atomically).
fn write_messages(path: &Path, messages: Vec<rerun::log::LogMsg>) -> Result<(), StreamError> {
    let bytes = re_log_encoding::Encoder::encode(messages.into_iter().map(Ok)).map_err(|e| {
        StreamError::Deliver(format!("cannot encode the recording for {}: {e}", path.display()))
    })?;
    Ok(write_atomic(path, &bytes, Durability::Synced)?)
}

/// The SDK's parse of a viewer URL, which must be a `/proxy` endpoint.
fn parse_proxy_url(url: &str) -> Result<rerun::external::re_uri::ProxyUri, String> {
    use rerun::external::re_uri::RedapUri;
    match url.parse::<RedapUri>() {
        Ok(RedapUri::Proxy(uri)) => Ok(uri),
        Ok(_) => Err(format!("{url} is not a viewer's /proxy endpoint")),
        Err(e) => Err(format!("{url}: {e}")),
    }
}

/// rerun writes files through a background thread and only reports a bad
/// path later; catch the common mistake here.
fn refuse_directory(path: &Path) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!(
            "{} is a directory; give a file name such as run.rrd",
            path.display()
        ));
    }
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => {
            Err(format!("the folder {} does not exist", dir.display()))
        }
        _ => Ok(()),
    }
}
