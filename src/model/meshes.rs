//! Finding and reading the mesh files a URDF names, without ROS: paths
//! relative to the URDF's folder, `file://` URIs, and `package://NAME/...`
//! URIs of ROS robot description packages, looked for the way a workspace
//! lays them out; meshes read (STL, OBJ, COLLADA, with `mesh-loader`) for
//! the tip rule, within a size bound.
//!
//! A `package://NAME/rest` URI is looked for, in this order:
//! 1. in the folder given for NAME (`--package-path NAME=DIR`,
//!    [`Loader::package_path`](crate::model::Loader::package_path));
//! 2. in the nearest ancestor folder of the URDF file that holds a
//!    `package.xml` whose `<name>` is NAME (the folder's own name may
//!    differ);
//! 3. in a folder named NAME among the URDF file's ancestor folders and
//!    their children;
//! 4. in the folders of `ROS_PACKAGE_PATH`: the first folder at most three
//!    levels below one (or the folder itself) whose `package.xml` names
//!    NAME, not looking inside other packages, as ROS does; else a child
//!    folder named NAME without a `package.xml`.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::model::selection::{Note, capped_list_of};
use crate::model::shapes::{LinkShape, ShapeGeometry};

/// How many mesh files a note lists before "and N more".
const LISTED_MESHES: usize = 3;

/// The largest mesh file read by default (64 MiB): larger ones are not
/// read, for drawing or for the tip.
pub const MAX_MESH_BYTES: u64 = 64 << 20;

/// The largest `package.xml` read (1 MiB).
const MAX_PACKAGE_XML: u64 = 1 << 20;

/// Where mesh files are looked for, and how large one may be.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct MeshFinder {
    /// The URDF file's folder (`None` for URDF text).
    pub(crate) folder: Option<PathBuf>,
    /// Package folders given by name.
    pub(crate) packages: Vec<(String, PathBuf)>,
    /// `ROS_PACKAGE_PATH`'s folders.
    pub(crate) ros_package_path: Vec<PathBuf>,
    /// The largest mesh file read (bytes).
    pub(crate) max_bytes: u64,
}

/// Where a mesh's file is, or why it is not used.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Found {
    /// The file, within the size bound; `package` says which package folder
    /// held it (for a `package://` URI) and how it was found.
    File {
        path: PathBuf,
        package: Option<(String, PathBuf, &'static str)>,
    },
    /// The file exists but is larger than the bound.
    TooLarge { path: PathBuf, bytes: u64 },
    /// Not found: why.
    Missing(String),
}

impl MeshFinder {
    /// A finder for a URDF read from `folder` (`None`: text), with the
    /// named package folders, `ROS_PACKAGE_PATH`'s value and the size bound.
    pub(crate) fn new(
        folder: Option<&Path>,
        packages: &[(String, PathBuf)],
        ros_package_path: Option<&str>,
        max_bytes: u64,
    ) -> Self {
        Self {
            folder: folder.map(Path::to_path_buf),
            packages: packages.to_vec(),
            ros_package_path: ros_package_path
                .map(|p| {
                    std::env::split_paths(p)
                        .filter(|d| !d.as_os_str().is_empty())
                        .collect()
                })
                .unwrap_or_default(),
            max_bytes,
        }
    }

    /// The file `filename` (as the URDF writes it) names.
    pub(crate) fn find(&self, filename: &str) -> Found {
        let (path, package) = if let Some(rest) = filename.strip_prefix("package://") {
            let (name, inner) = rest.split_once('/').unwrap_or((rest, ""));
            match self.package_dir(name) {
                Some((dir, how)) => (dir.join(inner), Some((name.to_string(), dir, how))),
                None => {
                    return Found::Missing(format!(
                        "no package '{name}' was found (give its folder with `package_path` {name}=DIR, or set ROS_PACKAGE_PATH)"
                    ));
                }
            }
        } else if let Some(rest) = filename.strip_prefix("file://") {
            (PathBuf::from(rest), None)
        } else if filename.contains("://") {
            return Found::Missing("only package://, file:// and plain paths are read".into());
        } else {
            match &self.folder {
                Some(folder) => (folder.join(filename), None),
                None => return Found::Missing("a relative path in URDF text read without its folder".into()),
            }
        };
        match std::fs::metadata(&path) {
            Ok(m) if m.is_file() && m.len() > self.max_bytes => Found::TooLarge { path, bytes: m.len() },
            Ok(m) if m.is_file() => Found::File { path, package },
            _ => Found::Missing(format!("the file {} does not exist", path.display())),
        }
    }

    /// The folder of package `name`, and how it was found.
    fn package_dir(&self, name: &str) -> Option<(PathBuf, &'static str)> {
        if let Some((_, dir)) = self.packages.iter().find(|(n, _)| n == name) {
            return Some((dir.clone(), "`package_path`"));
        }
        // The ancestors of the URDF's folder as an absolute path (a relative
        // one has none above the working folder).
        let absolute = self.folder.as_deref().map(|f| {
            let f = if f.as_os_str().is_empty() {
                Path::new(".")
            } else {
                f
            };
            f.canonicalize().unwrap_or_else(|_| f.to_path_buf())
        });
        let ancestors: Vec<&Path> = absolute
            .as_deref()
            .map(|f| f.ancestors().collect())
            .unwrap_or_default();
        if let Some(dir) = ancestors
            .iter()
            .find(|a| package_name(a).as_deref() == Some(name))
        {
            return Some((dir.to_path_buf(), "its package.xml, above the URDF"));
        }
        for a in &ancestors {
            if a.file_name().is_some_and(|n| n == name) {
                return Some((a.to_path_buf(), "a folder named after it, above the URDF"));
            }
            let child = a.join(name);
            if child.is_dir() {
                return Some((child, "a folder named after it, beside one above the URDF"));
            }
        }
        for root in &self.ros_package_path {
            if let Some(dir) = package_below(root, name, ROS_PACKAGE_DEPTH) {
                return Some((dir, "ROS_PACKAGE_PATH"));
            }
            let named = root.join(name);
            if named.is_dir() && !named.join("package.xml").is_file() {
                return Some((named, "ROS_PACKAGE_PATH"));
            }
        }
        None
    }
}

/// How many folders deep below a `ROS_PACKAGE_PATH` folder packages are
/// looked for (a workspace's `src/`, a repository, a metapackage's folder).
const ROS_PACKAGE_DEPTH: usize = 3;

/// The folder at or below `dir` (at most `depth` levels down, sorted by
/// name, hidden folders skipped) whose `package.xml` names `name`; as ROS
/// does, the search does not go into another package's folder.
fn package_below(dir: &Path, name: &str, depth: usize) -> Option<PathBuf> {
    if dir.join("package.xml").is_file() {
        return (package_name(dir).as_deref() == Some(name)).then(|| dir.to_path_buf());
    }
    if depth == 0 {
        return None;
    }
    let mut children: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.is_dir()
                && !p
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect();
    children.sort();
    children.iter().find_map(|c| package_below(c, name, depth - 1))
}

/// The `<name>` of the `package.xml` in `dir`, if there is one.
fn package_name(dir: &Path) -> Option<String> {
    let file = std::fs::File::open(dir.join("package.xml")).ok()?;
    let mut text = String::new();
    file.take(MAX_PACKAGE_XML).read_to_string(&mut text).ok()?;
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut depth = 0usize;
    let mut in_name = false;
    loop {
        match reader.read_event().ok()? {
            quick_xml::events::Event::Start(e) => {
                depth += 1;
                in_name = depth == 2 && e.name().as_ref() == b"name";
            }
            quick_xml::events::Event::End(_) => {
                depth = depth.saturating_sub(1);
                in_name = false;
            }
            quick_xml::events::Event::Text(t) if in_name => {
                let name = String::from_utf8_lossy(t.as_ref()).trim().to_string();
                return (!name.is_empty()).then_some(name);
            }
            quick_xml::events::Event::Eof => return None,
            _ => {}
        }
    }
}

/// The vertices of the mesh in `path` (at most `max_bytes` long), in its
/// own frame: every mesh of the file together. `None` when it cannot be
/// read or parsed.
pub(crate) fn mesh_vertices(path: &Path, max_bytes: u64) -> Option<Vec<[f64; 3]>> {
    let file = std::fs::File::open(path).ok()?;
    let mut bytes = Vec::new();
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .ok()?;
    if bytes.len() as u64 > max_bytes {
        return None;
    }
    let scene = mesh_loader::Loader::default()
        .load_from_slice(&bytes, path)
        .ok()?;
    let vertices: Vec<[f64; 3]> = scene
        .meshes
        .iter()
        .flat_map(|m| m.vertices.iter())
        .map(|v| [f64::from(v[0]), f64::from(v[1]), f64::from(v[2])])
        .filter(|v| v.iter().all(|c| c.is_finite()))
        .collect();
    (!vertices.is_empty()).then_some(vertices)
}

/// Sets the file of every mesh shape (see [`ShapeGeometry::Mesh`]) with
/// `finder`, and notes which packages were found and which meshes were not
/// (each file name once).
pub(crate) fn resolve_shapes<'s>(
    shapes: impl Iterator<Item = &'s mut LinkShape>,
    finder: &MeshFinder,
    notes: &mut Vec<Note>,
) {
    let mut packages: Vec<(String, PathBuf, &'static str)> = Vec::new();
    let mut missing: Vec<(String, String)> = Vec::new();
    let mut too_large: Vec<String> = Vec::new();
    for shape in shapes {
        let ShapeGeometry::Mesh { filename, file, .. } = &mut shape.geometry else {
            continue;
        };
        match finder.find(filename) {
            Found::File { path, package } => {
                *file = Some(path);
                if let Some(p) = package
                    && !packages.iter().any(|(n, _, _)| *n == p.0)
                {
                    packages.push(p);
                }
            }
            Found::TooLarge { .. } => {
                if !too_large.contains(filename) {
                    too_large.push(filename.clone());
                }
            }
            Found::Missing(why) => {
                if !missing.iter().any(|(f, _)| f == filename) {
                    missing.push((filename.clone(), why));
                }
            }
        }
    }
    if !packages.is_empty() {
        notes.push(Note::PackagesFound {
            packages: capped_list_of(
                packages
                    .iter()
                    .map(|(n, dir, how)| format!("'{n}' in {} ({how})", dir.display())),
                "",
                LISTED_MESHES,
            ),
            count: packages.len(),
        });
    }
    // One note per reason, in the order the reasons first appear.
    let mut reasons: Vec<&str> = Vec::new();
    for (_, why) in &missing {
        if !reasons.contains(&why.as_str()) {
            reasons.push(why);
        }
    }
    for why in reasons {
        let files: Vec<&str> = missing
            .iter()
            .filter(|(_, w)| w == why)
            .map(|(f, _)| f.as_str())
            .collect();
        notes.push(Note::MeshesNotFound {
            meshes: capped_list_of(files.iter().copied(), "'", LISTED_MESHES),
            count: files.len(),
            why: why.to_string(),
        });
    }
    if !too_large.is_empty() {
        notes.push(Note::MeshesTooLarge {
            meshes: capped_list_of(too_large.iter().map(String::as_str), "'", LISTED_MESHES),
            count: too_large.len(),
            max_bytes: finder.max_bytes,
        });
    }
}
