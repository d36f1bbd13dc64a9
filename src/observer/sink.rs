//! Where a live stream goes: the sink a user asks for, in every build.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use crate::error::ParameterError;
pub use crate::error::StreamError;

/// Where a live stream of learning goes (`--rerun` on the command line).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
#[non_exhaustive]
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
            ("connect", Some(url)) => match check_viewer_url(url) {
                Ok(()) => Ok(RerunSink::Connect(Some(url.to_string()))),
                Err(why) => Err(ParameterError::new("rerun", s, why)),
            },
            ("save", Some(path)) if !path.is_empty() => Ok(RerunSink::Save(PathBuf::from(path))),
            ("save", _) => Err(ParameterError::new(
                "rerun",
                s,
                "save needs a file: save=PATH.rrd",
            )),
            _ => Err(ParameterError::new("rerun", s, WHY)),
        }
    }
}

/// The form of a viewer URL, for messages.
macro_rules! url_form {
    () => {
        "expected connect=rerun+http://HOST:PORT/proxy, e.g. connect=rerun+http://127.0.0.1:9876/proxy"
    };
}

/// Checks the form of a viewer's gRPC URL: `rerun+http://`, `rerun+https://`
/// or `rerun://` (also `http://`, `https://`), a host, an optional port, and
/// the path `/proxy`. The message says what is wrong and shows the form.
pub(crate) fn check_viewer_url(url: &str) -> Result<(), &'static str> {
    if url.is_empty() {
        return Err(concat!("connect= needs the viewer's URL: ", url_form!()));
    }
    let Some((scheme, rest)) = url.split_once("://") else {
        return Err(concat!("the URL has no scheme (rerun+http://): ", url_form!()));
    };
    if !["rerun+http", "rerun+https", "rerun", "http", "https"].contains(&scheme) {
        return Err(concat!(
            "the scheme must be rerun+http, rerun+https or rerun: ",
            url_form!()
        ));
    }
    let (authority, path) = rest.split_once('/').unwrap_or((rest, ""));
    if path.trim_end_matches('/') != "proxy" {
        return Err(concat!("the URL must end in /proxy: ", url_form!()));
    }
    let (host, port) = match authority.rsplit_once(':') {
        Some((h, p)) if !h.ends_with(']') || h.starts_with('[') => (h, Some(p)),
        _ => (authority, None),
    };
    let host_ok = !host.is_empty()
        && (host.starts_with('[') && host.ends_with(']')
            || host
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '.' || c == '-'));
    if !host_ok {
        return Err(concat!("the host is missing or malformed: ", url_form!()));
    }
    if let Some(p) = port
        && !matches!(p.parse::<u16>(), Ok(1..))
    {
        return Err(concat!(
            "the port must be a number from 1 to 65535: ",
            url_form!()
        ));
    }
    Ok(())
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

/// Where a finished stream went.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Delivery {
    /// The viewer at this URL has every message.
    Viewer(String),
    /// The recording is this file (`save=`, or `spawn` without a viewer).
    File(PathBuf),
    /// The viewer did not get the whole recording (`why`), so all of it was
    /// written to `file` instead.
    Fallback {
        /// The `.rrd` file holding the whole recording.
        file: PathBuf,
        /// What went wrong with the viewer.
        why: String,
    },
}

/// One line for the user: where the recording went and how to open it.
impl fmt::Display for Delivery {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Delivery::Viewer(url) => write!(f, "the viewer at {url} has the whole recording"),
            Delivery::File(file) => {
                write!(
                    f,
                    "wrote {} (open it with: rerun {})",
                    file.display(),
                    file.display()
                )
            }
            Delivery::Fallback { file, why } => write!(
                f,
                "{why}; saved the whole recording to {} instead (open it with: rerun {})",
                file.display(),
                file.display()
            ),
        }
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
        for text in ["", "save", "save=", "spawn=now", "viewer"] {
            let err = text.parse::<RerunSink>().unwrap_err();
            assert_eq!(err.name, "rerun", "{text}");
            assert!(err.why.contains("save"), "{text}: {err}");
        }
    }

    #[test]
    fn viewer_urls_are_checked_and_the_form_shown() {
        for good in [
            "rerun+http://127.0.0.1:9876/proxy",
            "rerun+http://localhost/proxy",
            "rerun://viewer.example.org:443/proxy/",
            "rerun+https://[::1]:9876/proxy",
        ] {
            assert!(check_viewer_url(good).is_ok(), "{good}");
        }
        for bad in [
            "connect=",
            "connect=localhost:9876",
            "connect=ftp://h/proxy",
            "connect=rerun+http://127.0.0.1:9876",
            "connect=rerun+http://127.0.0.1:98765/proxy",
            "connect=rerun+http://:9876/proxy",
            "connect=rerun+http://a b/proxy",
        ] {
            let err = bad.parse::<RerunSink>().unwrap_err();
            assert!(
                err.why.contains("expected connect=rerun+http://HOST:PORT/proxy"),
                "{bad}: {err}"
            );
        }
    }
}
