//! Finding and starting a rerun viewer for `--rerun spawn`.

use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// The environment variable naming the viewer executable (default `rerun`).
pub(crate) const VIEWER_VARIABLE: &str = "PDFF_RERUN_VIEWER";

/// The environment variable naming the port a spawned viewer listens on
/// (default rerun's, 9876; a viewer already listening there is reused).
pub(crate) const PORT_VARIABLE: &str = "PDFF_RERUN_PORT";

/// The command that installs the viewer matching this SDK.
pub fn install_hint() -> String {
    let version = rerun::build_info().version;
    format!("cargo install rerun-cli --locked --version {version}  (or: pip install rerun-sdk=={version})")
}

/// The viewer executable: `$PDFF_RERUN_VIEWER`, or `rerun`.
pub(crate) fn viewer_executable() -> String {
    std::env::var(VIEWER_VARIABLE)
        .ok()
        .filter(|v| !v.is_empty())
        .unwrap_or_else(|| "rerun".to_string())
}

/// The port for a spawned viewer: `$PDFF_RERUN_PORT`, or rerun's default.
pub(crate) fn viewer_port() -> Result<u16, String> {
    match std::env::var(PORT_VARIABLE) {
        Ok(v) if !v.is_empty() => v
            .parse()
            .map_err(|_| format!("{PORT_VARIABLE}={v} is not a port number (1 to 65535)")),
        _ => Ok(rerun::DEFAULT_SERVER_PORT),
    }
}

/// Why no viewer of this SDK's version can be spawned, if so.
pub(crate) fn viewer_problem() -> Option<String> {
    let exe = viewer_executable();
    let output = match Command::new(&exe).arg("--version").stdin(Stdio::null()).output() {
        Ok(o) if o.status.success() => o,
        _ => return Some(format!("no '{exe}' viewer on PATH")),
    };
    let text = String::from_utf8_lossy(&output.stdout);
    let sdk = rerun::build_info().version;
    let wanted = format!("{}.{}.", sdk.major, sdk.minor);
    match text.split_whitespace().nth(1) {
        Some(v) if v.starts_with(&wanted) => None,
        Some(v) => Some(format!("the '{exe}' on PATH is {v}, not {sdk}")),
        None => Some(format!("the '{exe}' on PATH is {}, not {sdk}", text.trim())),
    }
}

/// Why a viewer window cannot open here, if it cannot: on Linux and the
/// BSDs, neither `DISPLAY` nor `WAYLAND_DISPLAY` is set (macOS and Windows
/// always have a display).
pub(crate) fn display_problem() -> Option<String> {
    if cfg!(any(target_os = "macos", target_os = "windows")) {
        return None;
    }
    let set = |v: &str| std::env::var_os(v).is_some_and(|s| !s.is_empty());
    if set("DISPLAY") || set("WAYLAND_DISPLAY") {
        None
    } else {
        Some("no display to open a viewer window on (neither DISPLAY nor WAYLAND_DISPLAY is set)".into())
    }
}

/// Whether something listens on `port` of this machine (a viewer, we assume, as rerun does).
pub(crate) fn listening(port: u16) -> bool {
    let addr = SocketAddr::from(([127, 0, 0, 1], port));
    TcpStream::connect_timeout(&addr, Duration::from_millis(300)).is_ok()
}

/// The file a spawned viewer's output goes to.
pub(crate) fn viewer_log(port: u16) -> PathBuf {
    std::env::temp_dir().join(format!("pdff_rerun_viewer_{port}.log"))
}

/// Starts the viewer listening on `port`, its output (stdout and stderr)
/// into `log`, in a process group of its own (so that Ctrl-C on pdff
/// leaves the window open). pdff never waits for it.
pub(crate) fn spawn_viewer(port: u16, log: &Path) -> Result<Child, String> {
    let out = std::fs::File::create(log).map_err(|e| format!("cannot create {}: {e}", log.display()))?;
    let err = out
        .try_clone()
        .map_err(|e| format!("cannot write {}: {e}", log.display()))?;
    let mut command = Command::new(viewer_executable());
    command
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .arg(format!("--port={port}"))
        .arg("--memory-limit=75%")
        .arg("--expect-data-soon");
    #[cfg(unix)]
    {
        use std::os::unix::process::CommandExt;
        command.process_group(0);
    }
    command
        .spawn()
        .map_err(|e| format!("cannot start '{}': {e}", viewer_executable()))
}
