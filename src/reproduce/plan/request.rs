//! What every plan's request is made of: which arms ([`Arms`],
//! [`ArmChoice`]) and how they are named ([`arm_name`]), the study's folder
//! ([`Folder`]), and the pool of worker threads a plan runs on.

use std::path::{Path, PathBuf};

use crate::error::{Error, ParameterError, RequestError};
use crate::model::{Loader, Morphology, PaperArm};
use crate::study::Shard;

/// Which arms a study runs.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub enum Arms {
    /// The paper's three (`human`, `equidistant`, `inverted_human`), as
    /// built into pdff: the default.
    #[default]
    Paper,
    /// URDF files, each arm named by its file's stem ([`arm_name`]).
    Files(Vec<PathBuf>),
    /// Arms already loaded, with their names.
    Given(Vec<(String, Morphology)>),
}

impl Arms {
    /// The arms with their names, loaded by `loader`; two arms of the same
    /// name are refused ([`RequestError::DuplicateArm`]: the name seeds the
    /// sessions and names the files).
    pub fn resolve(&self, loader: &Loader) -> Result<Vec<(String, Morphology)>, Error> {
        let arms: Vec<(String, Morphology)> = match self {
            Arms::Paper => PaperArm::ALL
                .into_iter()
                .map(|arm| Ok((arm.name().to_string(), load_paper(arm, loader)?)))
                .collect::<Result<_, Error>>()?,
            Arms::Files(paths) => paths
                .iter()
                .map(|p| Ok((arm_name(p), load_file(p, loader)?)))
                .collect::<Result<_, Error>>()?,
            Arms::Given(arms) => arms.clone(),
        };
        for (i, (name, _)) in arms.iter().enumerate() {
            if arms[..i].iter().any(|(n, _)| n == name) {
                return Err(RequestError::DuplicateArm { name: name.clone() }.into());
            }
        }
        Ok(arms)
    }

    /// Files, or the paper's arms when there are none.
    pub fn files_or_paper(paths: &[PathBuf]) -> Self {
        if paths.is_empty() {
            Arms::Paper
        } else {
            Arms::Files(paths.to_vec())
        }
    }
}

/// Which one arm a session or a motion uses.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ArmChoice {
    /// One of the paper's arms, built into pdff (default: the human arm).
    Paper(PaperArm),
    /// A URDF file.
    File(PathBuf),
    /// An arm already loaded.
    Given(Box<Morphology>),
}

impl Default for ArmChoice {
    fn default() -> Self {
        ArmChoice::Paper(PaperArm::Human)
    }
}

impl ArmChoice {
    /// The arm, loaded by `loader`, and where it came from in words
    /// (`the built-in paper arm`, the file's path).
    pub fn resolve(&self, loader: &Loader) -> Result<(Morphology, String), Error> {
        Ok(match self {
            ArmChoice::Paper(arm) => (load_paper(*arm, loader)?, "the built-in paper arm".to_string()),
            ArmChoice::File(path) => (load_file(path, loader)?, path.display().to_string()),
            ArmChoice::Given(m) => ((**m).clone(), format!("the arm '{}'", m.name())),
        })
    }
}

/// The name of the arm of URDF file `path` in a study: the file's stem
/// (`urdf/human.urdf` is `human`), `arm` for a path without one.
pub fn arm_name(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "arm".into(), |s| s.to_string_lossy().into_owned())
}

/// One of the paper's arms from the URDF compiled into pdff, with the
/// loader's options.
fn load_paper(arm: PaperArm, loader: &Loader) -> Result<Morphology, Error> {
    loader.text(arm.urdf()).map_err(|source| Error::Arm {
        arm: format!("the built-in arm '{}' with these options", arm.name()),
        source,
    })
}

/// The arm of URDF file `path`, saying which file is not usable.
fn load_file(path: &Path, loader: &Loader) -> Result<Morphology, Error> {
    loader.file(path).map_err(|source| Error::Arm {
        arm: format!("'{}'", path.display()),
        source,
    })
}

/// A study's folder and what may be done with it.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct Folder {
    /// The output folder (default `results`).
    pub out: PathBuf,
    /// Read the pieces already stored there instead of computing them.
    pub resume: bool,
    /// Replace a study of another configuration there.
    pub force: bool,
    /// Run only this shard's pieces and write no report.
    pub shard: Option<Shard>,
}

impl Default for Folder {
    /// `results`, not resumed, not forced, the whole study.
    fn default() -> Self {
        Self {
            out: PathBuf::from("results"),
            resume: false,
            force: false,
            shard: None,
        }
    }
}

impl Folder {
    /// The folder `out`, not resumed, not forced, the whole study.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Self {
            out: out.into(),
            ..Self::default()
        }
    }
}

/// The most worker threads a study may ask for.
pub const MAX_THREADS: usize = 1024;

/// Runs `f` on a pool of `threads` worker threads (0: one per core).
pub fn on_threads<T>(threads: usize, f: impl FnOnce() -> Result<T, Error> + Send) -> Result<T, Error>
where
    T: Send,
{
    check_threads(threads)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|_| ParameterError::new("threads", threads, "the worker threads cannot be started"))?;
    pool.install(f)
}

/// Checks a number of worker threads (at most [`MAX_THREADS`]; 0: one per core).
pub fn check_threads(threads: usize) -> Result<(), ParameterError> {
    if threads > MAX_THREADS {
        return Err(ParameterError::new(
            "threads",
            threads,
            "at most 1024 worker threads (0: one per core)",
        ));
    }
    Ok(())
}
