//! Writing files so that a failed or concurrent run never leaves a half
//! written file and never destroys an earlier result.
//!
//! [`write_atomic`] is the one way the crate writes a file: the contents go
//! to a uniquely named temporary file in the destination's folder, which is
//! then renamed onto the destination. A reader sees either the old file or
//! the complete new one; two processes writing the same file at once each
//! write their own temporary file, and the last rename wins.
//!
//! This module is part of the foundation layer: it imports nothing from the
//! rest of the crate but [`crate::error`].

use std::io::Write as _;
use std::path::Path;

use crate::error::IoError;

/// Whether [`write_atomic`] waits for the data to reach the disk before the
/// rename.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    /// `fsync` the file before renaming it: a power cut cannot leave an
    /// empty file under the final name. For results (reports, figures,
    /// tables).
    Synced,
    /// Rename without waiting for the disk. For data that is cheap to
    /// recompute and checks itself when read back (session files carry a
    /// checksum).
    Unsynced,
}

/// Writes `contents` to `path` through a uniquely named temporary file in
/// the same folder and a rename, creating the parent folders first.
pub fn write_atomic(path: &Path, contents: &[u8], durability: Durability) -> Result<(), IoError> {
    let tmp = temporary_beside(path, contents, durability)?;
    tmp.persist(path)
        .map_err(|e| IoError::new("write", path, e.error))?;
    Ok(())
}

/// Creates `path` with `contents` unless it exists, atomically (a
/// uniquely named temporary file, then a link that fails if the name is
/// taken): of several processes creating one file at once exactly one
/// succeeds, and every reader sees a complete file. Returns whether this
/// call created it (`false`: it existed, and is left as it is).
pub fn create_atomic(path: &Path, contents: &[u8]) -> Result<bool, IoError> {
    let tmp = temporary_beside(path, contents, Durability::Synced)?;
    match tmp.persist_noclobber(path) {
        Ok(_) => Ok(true),
        Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => Ok(false),
        Err(e) => Err(IoError::new("write", path, e.error)),
    }
}

/// A uniquely named temporary file holding `contents` in `path`'s folder
/// (created first), named after `path`, synced when `durability` says so;
/// removed when dropped unless persisted.
fn temporary_beside(
    path: &Path,
    contents: &[u8],
    durability: Durability,
) -> Result<tempfile::NamedTempFile, IoError> {
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |source: std::io::Error| IoError::new("write", path, source)
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    std::fs::create_dir_all(dir).map_err(fail(dir))?;
    let name = path
        .file_name()
        .map_or_else(|| "file".into(), |n| n.to_string_lossy());
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    // Results are files like any other: read-write for all, less the
    // user's umask (0644 under the usual 022), not the temporary file's
    // private 0600.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(fail(dir))?;
    tmp.write_all(contents).map_err(fail(tmp.path()))?;
    if durability == Durability::Synced {
        tmp.as_file().sync_all().map_err(fail(tmp.path()))?;
    }
    Ok(tmp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_replaces_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a/b/report.md");
        write_atomic(&path, b"one", Durability::Synced).unwrap();
        write_atomic(&path, b"two", Durability::Unsynced).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(path.parent().unwrap()).unwrap().collect();
        assert_eq!(names.len(), 1, "only the file itself: {names:?}");
    }

    #[cfg(unix)]
    #[test]
    fn results_get_the_umasks_mode_not_a_temporary_files() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        write_atomic(&path, b"x", Durability::Unsynced).unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        // Whatever the umask, the owner can read and write, and nothing
        // the umask allows is taken away: the temporary file's 0600 would
        // fail this under the usual 022 (0644 expected).
        let umask_allows_group_read = {
            let probe = dir.path().join("probe");
            std::fs::write(&probe, b"").unwrap();
            std::fs::metadata(&probe).unwrap().permissions().mode() & 0o040 != 0
        };
        assert_eq!(mode & 0o600, 0o600, "{mode:o}");
        assert_eq!(mode & 0o040 != 0, umask_allows_group_read, "{mode:o}");
    }

    #[test]
    fn a_folder_below_a_file_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("plain");
        std::fs::write(&file, "earlier").unwrap();
        let e = write_atomic(&file.join("x.csv"), b"new", Durability::Synced).unwrap_err();
        assert!(e.to_string().contains("plain"), "{e}");
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "earlier");
    }

    #[test]
    fn of_concurrent_creators_exactly_one_creates_and_the_file_is_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("study.json");
        let contents: Vec<Vec<u8>> = (0..8u8).map(|i| vec![i; 100_000]).collect();
        let created: Vec<bool> = std::thread::scope(|s| {
            let handles: Vec<_> = contents
                .iter()
                .map(|c| {
                    let path = &path;
                    s.spawn(move || create_atomic(path, c).unwrap())
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(created.iter().filter(|&&c| c).count(), 1, "{created:?}");
        let winner = created.iter().position(|&c| c).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), contents[winner]);
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no temporary file left"
        );
        assert!(!create_atomic(&path, b"later").unwrap());
        assert_eq!(std::fs::read(&path).unwrap(), contents[winner]);
    }

    #[test]
    fn concurrent_writers_of_one_file_never_corrupt_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("shared.bin");
        let contents: Vec<Vec<u8>> = (0..8u8).map(|i| vec![i; 100_000]).collect();
        std::thread::scope(|s| {
            for c in &contents {
                let path = &path;
                s.spawn(move || {
                    for _ in 0..5 {
                        write_atomic(path, c, Durability::Unsynced).unwrap();
                    }
                });
            }
        });
        let got = std::fs::read(&path).unwrap();
        assert!(contents.contains(&got), "the file is one writer's whole contents");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
