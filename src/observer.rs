//! Watching learning from outside the core: where a live stream goes, and
//! (with the `rerun` cargo feature, on by default) the observer that draws
//! a session in the [rerun](https://rerun.io) viewer.
//!
//! The optimizer and the session only know the [`Observer`] trait; this
//! module is the one place that knows about rerun. The sink description,
//! [`RerunSink`], exists in every build so that command lines parse the same
//! way with or without the feature.
//!
//! ```
//! use pdff::observer::RerunSink;
//!
//! let sink: RerunSink = "save=learning.rrd".parse()?;
//! assert_eq!(sink, RerunSink::Save("learning.rrd".into()));
//! assert_eq!("off".parse::<RerunSink>()?, RerunSink::Off);
//! # Ok::<(), pdff::error::ParameterError>(())
//! ```
//!
//! [`Observer`]: crate::optimizer::Observer

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use crate::arm::Arm;
use crate::error::ParameterError;
use crate::experiment::ArmSummary;
use crate::optimizer::Observer;
use crate::policy::Policy;
use crate::task::Cost;

#[cfg(feature = "rerun")]
pub mod rerun;

/// Where a live stream of learning goes (`--rerun` on the command line).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum RerunSink {
    /// No stream.
    #[default]
    Off,
    /// Start a rerun viewer and stream to it. Without a viewer of the same
    /// version on `PATH`, the stream is saved to a file instead.
    Spawn,
    /// Stream to a running viewer at this gRPC URL (rerun's default URL,
    /// `rerun+http://127.0.0.1:9876/proxy`, when `None`).
    Connect(Option<String>),
    /// Write an `.rrd` recording that `rerun FILE.rrd` opens later.
    Save(PathBuf),
}

impl RerunSink {
    /// Whether anything is streamed.
    pub fn is_on(&self) -> bool {
        !matches!(self, RerunSink::Off)
    }
}

impl FromStr for RerunSink {
    type Err = ParameterError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        const WHY: &str = "use off, spawn, connect, connect=URL or save=PATH.rrd";
        let (kind, arg) = match s.split_once('=') {
            Some((k, a)) => (k, Some(a)),
            None => (s, None),
        };
        match (kind, arg) {
            ("off", None) => Ok(RerunSink::Off),
            ("spawn", None) => Ok(RerunSink::Spawn),
            ("connect", None) => Ok(RerunSink::Connect(None)),
            ("connect", Some(url)) if !url.is_empty() => Ok(RerunSink::Connect(Some(url.to_string()))),
            ("save", Some(path)) if !path.is_empty() => Ok(RerunSink::Save(PathBuf::from(path))),
            ("save", _) => Err(ParameterError::new(
                "--rerun",
                s,
                "save needs a file: save=PATH.rrd",
            )),
            _ => Err(ParameterError::new("--rerun", s, WHY)),
        }
    }
}

impl fmt::Display for RerunSink {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RerunSink::Off => write!(f, "off"),
            RerunSink::Spawn => write!(f, "spawn"),
            RerunSink::Connect(None) => write!(f, "connect"),
            RerunSink::Connect(Some(url)) => write!(f, "connect={url}"),
            RerunSink::Save(path) => write!(f, "save={}", path.display()),
        }
    }
}

/// Why a live stream could not be opened or delivered.
#[derive(Debug, thiserror::Error)]
pub enum StreamError {
    /// The recording stream could not be created (bad URL, unwritable file, ...).
    #[error("cannot open the rerun stream ({sink}): {message}")]
    Open {
        /// The sink that was asked for.
        sink: String,
        /// What went wrong.
        message: String,
    },
    /// Data could not be logged or delivered.
    #[error("cannot deliver the rerun stream: {0}")]
    Deliver(String),
    /// This build has no rerun support.
    #[error(
        "--rerun {0}: this pdff was built without the `rerun` feature; rebuild with the default features \
         (cargo build) or use --rerun off"
    )]
    NotBuilt(String),
}

/// A live stream, whatever the build: with the `rerun` feature it wraps a
/// [`rerun::Stream`]; without it, it cannot exist and [`Live::open`] refuses
/// every sink but [`RerunSink::Off`].
///
/// ```no_run
/// use std::path::Path;
/// use pdff::observer::{Live, RerunSink};
/// use pdff::prelude::*;
///
/// let arm = Arm::new(&Morphology::from_file("urdf/human.urdf")?);
/// let session = Session::new(&arm, [0.0, 0.85], SessionConfig::default(), 1)?;
/// let live = Live::open(&RerunSink::Spawn, "human", Path::new("human.rrd"))?;
/// let mut observers = Vec::new();
/// if let Some(live) = &live {
///     live.show_sessions(&[String::new()])?;
///     observers.push(live.session_observer(&arm, session.policy(), session.task().target, ""));
/// }
/// let mut refs: Vec<&mut dyn Observer<Cost>> = observers.iter_mut().map(|o| &mut **o as _).collect();
/// session.run(&mut refs)?;
/// if let Some(live) = live {
///     live.finish()?;
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct Live {
    #[cfg(feature = "rerun")]
    stream: rerun::Stream,
    #[cfg(not(feature = "rerun"))]
    never: std::convert::Infallible,
}

impl Live {
    /// Opens `sink` for a recording called `name` (`None` for off). With
    /// [`RerunSink::Spawn`] and no matching viewer, the stream goes to
    /// `fallback` and [`Live::notice`] says how to view it.
    pub fn open(sink: &RerunSink, name: &str, fallback: &Path) -> Result<Option<Live>, StreamError> {
        #[cfg(feature = "rerun")]
        {
            Ok(rerun::Stream::open(sink, name, fallback)?.map(|stream| Live { stream }))
        }
        #[cfg(not(feature = "rerun"))]
        {
            let _ = (name, fallback);
            match sink {
                RerunSink::Off => Ok(None),
                other => Err(StreamError::NotBuilt(other.to_string())),
            }
        }
    }

    /// What the user should know about where the stream went, if anything.
    pub fn notice(&self) -> Option<&str> {
        #[cfg(feature = "rerun")]
        return self.stream.notice();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// The `.rrd` file being written, if the stream goes to a file.
    pub fn file(&self) -> Option<&Path> {
        #[cfg(feature = "rerun")]
        return self.stream.file();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// Lays the viewer out for sessions logged under `prefixes`.
    pub fn show_sessions(&self, prefixes: &[String]) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.send_blueprint(rerun::session_blueprint(prefixes));
        #[cfg(not(feature = "rerun"))]
        match (self.never, prefixes).0 {}
    }

    /// Lays the viewer out for a study: one tab per `(study prefix, session prefix)`.
    pub fn show_study(&self, pairs: &[(String, String)]) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.send_blueprint(rerun::study_blueprint(pairs));
        #[cfg(not(feature = "rerun"))]
        match (self.never, pairs).0 {}
    }

    /// An observer that logs a session of `arm` reaching `target` under `prefix`.
    pub fn session_observer<'a>(
        &self,
        arm: &'a Arm,
        policy: &'a Policy,
        target: [f64; 2],
        prefix: &str,
    ) -> Box<dyn Observer<Cost> + 'a> {
        #[cfg(feature = "rerun")]
        return Box::new(rerun::RerunObserver::new(
            self.stream.recording(),
            arm,
            policy,
            target,
            prefix,
        ));
        #[cfg(not(feature = "rerun"))]
        match (self.never, arm, policy, target, prefix).0 {}
    }

    /// Logs a study's aggregated exploration curves under `prefix`.
    pub fn log_summary(&self, prefix: &str, summary: &ArmSummary) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return rerun::log_summary(self.stream.recording(), prefix, summary);
        #[cfg(not(feature = "rerun"))]
        match (self.never, prefix, summary).0 {}
    }

    /// Delivers everything (a file is complete afterwards).
    pub fn finish(self) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.finish();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinks_parse_and_print_back() {
        for text in [
            "off",
            "spawn",
            "connect",
            "connect=rerun+http://10.0.0.2:9876/proxy",
            "save=a/b.rrd",
        ] {
            let sink: RerunSink = text.parse().unwrap();
            assert_eq!(sink.to_string(), text);
        }
        assert_eq!("connect".parse::<RerunSink>().unwrap(), RerunSink::Connect(None));
    }

    #[test]
    fn bad_sinks_say_what_to_write() {
        for text in ["", "save", "save=", "spawn=now", "viewer", "connect="] {
            let err = text.parse::<RerunSink>().unwrap_err();
            assert_eq!(err.name, "--rerun", "{text}");
            assert!(err.why.contains("save"), "{text}: {err}");
        }
    }
}
