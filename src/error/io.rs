//! The one I/O error: what was being done, on which path, and why.

use std::path::PathBuf;

/// A file or folder that could not be read or written: the one shape of
/// every I/O failure of the library, which names the path and keeps the
/// [`std::io::Error`] as its [`source`](std::error::Error::source). The
/// errors of what was being done wrap it ([`MorphologyError::Io`],
/// [`ObstacleError::Io`], [`StoreError::Io`], [`OutputError::Io`],
/// [`Error::Io`]) without changing its message. (Results are written
/// through a temporary file and a rename: a failed write leaves the file
/// as it was.)
///
/// [`MorphologyError::Io`]: crate::error::MorphologyError::Io
/// [`ObstacleError::Io`]: crate::error::ObstacleError::Io
/// [`StoreError::Io`]: crate::error::StoreError::Io
/// [`OutputError::Io`]: crate::error::OutputError::Io
/// [`Error::Io`]: crate::error::Error::Io
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} '{path}': {source}")]
pub struct IoError {
    /// What was being done: `read URDF file`, `read obstacle file`,
    /// `read`, `write`.
    pub action: &'static str,
    /// The file or folder.
    pub path: PathBuf,
    /// The underlying I/O error.
    #[source]
    pub source: std::io::Error,
}

impl IoError {
    /// The failure `source` of `action` (`read`, `write`, ...) on `path`.
    pub fn new(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self {
            action,
            path: path.into(),
            source,
        }
    }
}
