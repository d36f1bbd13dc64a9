//! Where a live stream goes: the sink a user asks for, in every build.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use crate::error::ParameterError;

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
