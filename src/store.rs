//! Study folders that survive interruptions: every finished session on
//! disk, and a record of the configuration that made them.
//!
//! A study of many sessions ([`run_arm_stored`](crate::experiment::run_arm_stored))
//! writes each session, as it finishes, to one small binary file of a
//! [`SessionFiles`] folder (`ARM/tTARGET_sSESSION.bin`), through a temporary
//! file and a rename, so that a killed process leaves either the whole file
//! or none. A resumed study reads the files it finds and computes only the
//! missing sessions; since every session has its own seed
//! ([`session_seed`](crate::experiment::session_seed)) and the files hold
//! every number bit for bit, the aggregate is the same as that of an
//! uninterrupted run.
//!
//! A session file holds exactly what the aggregation needs, little-endian:
//!
//! ```text
//! "PDFFSES2"                      8 bytes, the format
//! fingerprint                     u64, see study_fingerprint
//! target_index, session, seed     u64 each
//! updates, dofs                   u32 each
//! target x, y                     f64 each
//! final_error                     f64
//! final cost reach, comfort, acceleration, collision   f64 each
//! non_finite                      u64
//! lambdas[u][m]                   updates x dofs f64, update-major
//! checksum                        u64, FNV-1a of every byte before it
//! ```
//!
//! A file that is truncated, fails its checksum, or carries another
//! fingerprint (another configuration, arm or crate version) is not used:
//! the session is computed again and the file replaced.
//!
//! [`StudyRecord`] is the folder's `study.json`: what the whole study was
//! run with, so that a front end can refuse to resume or overwrite a folder
//! made with another configuration.

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::StoreError;
use crate::experiment::{Job, SessionResult, StudyConfig};
use crate::morphology::Morphology;
use crate::task::Cost;

/// The first 8 bytes of every session file.
const MAGIC: &[u8; 8] = b"PDFFSES2";
/// Bytes before the lambdas: magic, 4 x u64, 2 x u32, 6 x f64, u64.
const HEADER: usize = 8 + 4 * 8 + 2 * 4 + 7 * 8 + 8;

/// FNV-1a, 64 bits: a fast, stable hash (not cryptographic).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The fingerprint of one arm's study: a hash of the crate version, the
/// complete study configuration, the arm's name and its morphology (every
/// number, bit for bit, through their `Debug` forms, which print `f64`s
/// exactly). Sessions stored under another fingerprint are never reused.
pub fn study_fingerprint(config: &StudyConfig, name: &str, morphology: &Morphology) -> u64 {
    fnv1a(
        format!(
            "pdff {}\n{config:?}\n{name}\n{morphology:?}",
            env!("CARGO_PKG_VERSION")
        )
        .as_bytes(),
    )
}

/// The bytes of one session file (see the module documentation).
pub fn encode_session(fingerprint: u64, r: &SessionResult) -> Vec<u8> {
    let dofs = r.lambdas.first().map_or(0, Vec::len);
    let mut b = Vec::with_capacity(HEADER + 8 * r.lambdas.len() * dofs + 8);
    b.extend_from_slice(MAGIC);
    for v in [fingerprint, r.target_index as u64, r.session as u64, r.seed] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&(r.lambdas.len() as u32).to_le_bytes());
    b.extend_from_slice(&(dofs as u32).to_le_bytes());
    let c = &r.final_cost;
    for v in [
        r.target[0],
        r.target[1],
        r.final_error,
        c.reach,
        c.comfort,
        c.acceleration,
        c.collision,
    ] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&(r.non_finite as u64).to_le_bytes());
    for l in &r.lambdas {
        for v in l {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    let sum = fnv1a(&b);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

/// Reads a session file's bytes: its fingerprint and the session, or what
/// is wrong with them.
pub fn decode_session(bytes: &[u8]) -> Result<(u64, SessionResult), String> {
    if bytes.len() < HEADER + 8 {
        return Err(format!("{} bytes is too short for a session file", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("not a pdff session file (wrong format marker)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("the checksum does not match: the file is damaged".into());
    }
    let mut at = 8;
    let mut next = |n: usize| {
        let s = &body[at..at + n];
        at += n;
        s
    };
    let u64_ = |s: &[u8]| u64::from_le_bytes(s.try_into().expect("8 bytes"));
    let f64_ = |s: &[u8]| f64::from_le_bytes(s.try_into().expect("8 bytes"));
    let fingerprint = u64_(next(8));
    let target_index = u64_(next(8));
    let session = u64_(next(8));
    let seed = u64_(next(8));
    let updates = u32::from_le_bytes(next(4).try_into().expect("4 bytes")) as usize;
    let dofs = u32::from_le_bytes(next(4).try_into().expect("4 bytes")) as usize;
    let mut f = [0.0; 7];
    for v in &mut f {
        *v = f64_(next(8));
    }
    let non_finite = u64_(next(8));
    let expected = updates
        .checked_mul(dofs)
        .and_then(|n| n.checked_mul(8))
        .and_then(|n| n.checked_add(HEADER));
    if expected != Some(body.len()) {
        return Err(format!(
            "{updates} updates x {dofs} joints do not fit its {} bytes",
            bytes.len()
        ));
    }
    let lambdas = (0..updates)
        .map(|_| (0..dofs).map(|_| f64_(next(8))).collect())
        .collect();
    let index = |v: u64| usize::try_from(v).map_err(|_| format!("{v} is out of range"));
    Ok((
        fingerprint,
        SessionResult {
            target_index: index(target_index)?,
            session: index(session)?,
            target: [f[0], f[1]],
            seed,
            lambdas,
            final_error: f[2],
            final_cost: Cost {
                reach: f[3],
                comfort: f[4],
                acceleration: f[5],
                collision: f[6],
            },
            non_finite: index(non_finite)?,
        },
    ))
}

/// What a stored session must match to be reused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Expected {
    /// [`study_fingerprint`] of the arm's study.
    pub fingerprint: u64,
    /// Which session.
    pub job: Job,
    /// Its seed.
    pub seed: u64,
    /// Its (scaled) target.
    pub target: [f64; 2],
    /// Number of updates.
    pub updates: usize,
    /// Number of joints.
    pub dofs: usize,
}

/// A folder of per-session files, one sub-folder per arm.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SessionFiles {
    dir: PathBuf,
    resume: bool,
}

impl SessionFiles {
    /// Sessions under `dir`. With `resume`, stored sessions are read and
    /// reused; without, every session is computed and its file replaced.
    pub fn new(dir: impl Into<PathBuf>, resume: bool) -> Self {
        Self {
            dir: dir.into(),
            resume,
        }
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Whether stored sessions are reused.
    pub fn resumes(&self) -> bool {
        self.resume
    }

    /// The file of one session of arm `arm`.
    pub fn path(&self, arm: &str, job: Job) -> PathBuf {
        self.dir
            .join(arm)
            .join(format!("t{:02}_s{:03}.bin", job.target_index, job.session))
    }

    /// Writes one session's file (a temporary file, then a rename).
    pub fn save(&self, arm: &str, fingerprint: u64, result: &SessionResult) -> Result<(), StoreError> {
        let path = self.path(
            arm,
            Job {
                target_index: result.target_index,
                session: result.session,
            },
        );
        write_replacing(&path, &encode_session(fingerprint, result))
    }

    /// Reads one stored session: `Ok(None)` when there is no file,
    /// [`StoreError::Unusable`] when the file does not hold the session
    /// `expected` describes.
    pub fn load(&self, arm: &str, expected: &Expected) -> Result<Option<SessionResult>, StoreError> {
        let path = self.path(arm, expected.job);
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(StoreError::Io { path, source }),
        };
        let unusable = |why: String| StoreError::Unusable {
            path: path.clone(),
            why,
        };
        let (fingerprint, r) = decode_session(&bytes).map_err(unusable)?;
        if fingerprint != expected.fingerprint {
            return Err(unusable(
                "it was made with another configuration, arm or pdff version".into(),
            ));
        }
        let dofs = r.lambdas.first().map_or(0, Vec::len);
        if r.target_index != expected.job.target_index
            || r.session != expected.job.session
            || r.seed != expected.seed
            || r.target.map(f64::to_bits) != expected.target.map(f64::to_bits)
            || r.lambdas.len() != expected.updates
            || dofs != expected.dofs
        {
            return Err(unusable("it holds another session than its name says".into()));
        }
        Ok(Some(r))
    }
}

/// Writes `contents` to `path` through `path.tmp` and a rename, creating
/// the folders. Unlike [`report::write_atomic`](crate::report::write_atomic)
/// it does not wait for the disk (`fsync`): a session file is cheap to
/// recompute, and a file damaged by a power cut fails its checksum.
fn write_replacing(path: &Path, contents: &[u8]) -> Result<(), StoreError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| StoreError::Io { path, source }
    };
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(contents))
        .map_err(io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(io(path))
}

/// One arm of a [`StudyRecord`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ArmRecord {
    /// The arm's name.
    pub name: String,
    /// FNV-1a of its morphology's `Debug` form, as 16 hex digits: the
    /// numbers of the arm, not the formatting of its file.
    pub morphology: String,
}

impl ArmRecord {
    /// The record of arm `name`.
    pub fn new(name: &str, morphology: &Morphology) -> Self {
        Self {
            name: name.to_string(),
            morphology: format!("{:016x}", fnv1a(format!("{morphology:?}").as_bytes())),
        }
    }
}

/// One preset of a [`StudyRecord`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PresetRecord {
    /// The preset's label (its folder).
    pub label: String,
    /// The complete study configuration, in its `Debug` form.
    pub config: String,
}

impl PresetRecord {
    /// The record of the preset `label` run with `config`.
    pub fn new(label: &str, config: &StudyConfig) -> Self {
        Self {
            label: label.to_string(),
            config: format!("{config:?}"),
        }
    }
}

/// What a study folder was made with: its `study.json`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct StudyRecord {
    /// The crate version that made the folder.
    pub pdff: String,
    /// The command (`reproduce`, `paper`).
    pub command: String,
    /// The master seed.
    pub seed: u64,
    /// Other options that change the results, by name.
    pub options: BTreeMap<String, String>,
    /// Every preset with its configuration.
    pub presets: Vec<PresetRecord>,
    /// Every arm.
    pub arms: Vec<ArmRecord>,
}

impl StudyRecord {
    /// The record's file name in a study folder.
    pub const FILE: &'static str = "study.json";

    /// A record for the current crate version.
    pub fn new(
        command: &str,
        seed: u64,
        options: BTreeMap<String, String>,
        presets: Vec<PresetRecord>,
        arms: Vec<ArmRecord>,
    ) -> Self {
        Self {
            pdff: env!("CARGO_PKG_VERSION").to_string(),
            command: command.to_string(),
            seed,
            options,
            presets,
            arms,
        }
    }

    /// Reads `dir/study.json`: `Ok(None)` when there is none.
    pub fn load(dir: &Path) -> Result<Option<Self>, StoreError> {
        let path = dir.join(Self::FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(StoreError::Io { path, source }),
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| StoreError::Unusable {
                path,
                why: format!("it is not a pdff study record ({e})"),
            })
    }

    /// Writes `dir/study.json` (a temporary file, then a rename).
    pub fn save(&self, dir: &Path) -> Result<(), StoreError> {
        let text = serde_json::to_string_pretty(self).expect("a record always serialises") + "\n";
        crate::report::write_atomic(&dir.join(Self::FILE), text.as_bytes()).map_err(|e| match e {
            crate::report::OutputError::Io { path, source } => StoreError::Io { path, source },
            other => StoreError::Unusable {
                path: dir.join(Self::FILE),
                why: other.to_string(),
            },
        })
    }

    /// What differs from `other`, in words (empty: the same study).
    pub fn differences(&self, other: &StudyRecord) -> Vec<String> {
        let mut d = Vec::new();
        let differ = |d: &mut Vec<String>, what: &str, a: String, b: String| {
            if a != b {
                d.push(format!("{what}: {a} here, {b} in the folder"));
            }
        };
        differ(&mut d, "pdff version", self.pdff.clone(), other.pdff.clone());
        differ(&mut d, "command", self.command.clone(), other.command.clone());
        differ(&mut d, "seed", self.seed.to_string(), other.seed.to_string());
        let keys: std::collections::BTreeSet<&String> =
            self.options.keys().chain(other.options.keys()).collect();
        for k in keys {
            let get = |o: &BTreeMap<String, String>| o.get(k).cloned().unwrap_or_else(|| "-".into());
            differ(&mut d, k, get(&self.options), get(&other.options));
        }
        let labels = |r: &StudyRecord| {
            r.presets
                .iter()
                .map(|p| p.label.clone())
                .collect::<Vec<_>>()
                .join(", ")
        };
        differ(&mut d, "presets", labels(self), labels(other));
        for p in &self.presets {
            if let Some(q) = other.presets.iter().find(|q| q.label == p.label)
                && q.config != p.config
            {
                d.push(format!(
                    "preset {}: another configuration (switches or numeric options)",
                    p.label
                ));
            }
        }
        let names = |r: &StudyRecord| {
            r.arms
                .iter()
                .map(|a| a.name.clone())
                .collect::<Vec<_>>()
                .join(", ")
        };
        differ(&mut d, "arms", names(self), names(other));
        for a in &self.arms {
            if let Some(b) = other.arms.iter().find(|b| b.name == a.name)
                && b.morphology != a.morphology
            {
                d.push(format!("arm {}: another morphology (the URDF changed)", a.name));
            }
        }
        d
    }
}
