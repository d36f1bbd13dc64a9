//! Study folders that survive interruptions: every finished session on disk.
//!
//! A study of many sessions ([`Experiment::store`](crate::study::Experiment::store))
//! writes each session, as it finishes, to one small binary file of a
//! [`SessionFiles`] folder (`ARM/tTARGET_sSESSION.bin`), through a temporary
//! file and a rename, so that a killed process leaves either the whole file
//! or none. A resumed study reads the files it finds and computes only the
//! missing sessions; since every session has its own seed
//! ([`session_seed`](crate::study::session_seed)) and the files hold
//! every number bit for bit, the aggregate is the same as that of an
//! uninterrupted run.
//!
//! A session file holds exactly what the aggregation needs, little-endian:
//!
//! ```text
//! "PDFFSES5"                      8 bytes, the format
//! fingerprint                     u64, see study_fingerprint
//! target_index, session, seed     u64 each
//! updates, dofs                   u32 each
//! target x, y                     f64 each
//! final_error                     f64
//! final cost reach, comfort, acceleration, collision   f64 each
//! non_finite                      u64
//! saturated                       u64, format 6 only (see below)
//! lambdas[u][m]                   updates x dofs f64, update-major
//! checksum                        u64, FNV-1a of every byte before it
//! ```
//!
//! A session whose final movement has no torque saturation (every
//! kinematic session) is written in format 5, `"PDFFSES5"`, without the
//! `saturated` field; one with saturation in format 6, `"PDFFSES6"`, with it.
//! Both are read. Formats 5 and 6 are formats 3 and 4 of the sessions of
//! pdff's second sampler (its own ziggurat and eigen-solver, issue #25):
//! files of formats 1 to 4 hold sessions of other numbers and are refused.
//!
//! A file that is truncated, fails its checksum, or carries another
//! fingerprint (another configuration, arm or crate version) is not used:
//! the session is computed again and the file replaced.
//!
//! The folder's `study.json` is a [`StudyRecord`](crate::study::StudyRecord).

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::{IoError, StoreError};
use crate::files::{Durability, write_atomic};
use crate::learn::Cost;
use crate::model::Morphology;
use crate::study::config::StudyConfig;
use crate::study::job::{Job, SessionResult};
use crate::study::seeds::fnv1a;

/// The first 8 bytes of every session file: format 5 (the sessions of the
/// batch ziggurat and the Householder-QR eigen-solver; fingerprints from
/// serde).
const MAGIC: &[u8; 8] = b"PDFFSES5";
/// Format 6: format 5 with the final movement's torque saturation.
const MAGIC_SATURATED: &[u8; 8] = b"PDFFSES6";
/// The magics of files written by earlier pdffs, recognised to say so:
/// formats 1 and 2 (configurations as `Debug` strings), 3 and 4 (the first
/// sampler, whose sessions have other numbers).
const OLDER_MAGICS: [&[u8; 8]; 4] = [b"PDFFSES1", b"PDFFSES2", b"PDFFSES3", b"PDFFSES4"];
/// Bytes before the lambdas: magic, 4 x u64, 2 x u32, 6 x f64, u64.
const HEADER: usize = 8 + 4 * 8 + 2 * 4 + 7 * 8 + 8;

/// What a study fingerprint hashes, in its canonical JSON form.
#[derive(Serialize)]
struct FingerprintInput<'a> {
    pdff: &'a str,
    format: &'a str,
    config: &'a StudyConfig,
    arm: &'a str,
    morphology: &'a Morphology,
}

/// The fingerprint of one arm's study: FNV-1a of the canonical JSON (serde,
/// fields in declaration order, numbers in shortest round-trip form, so
/// every `f64` bit for bit) of the crate version, the session format, the
/// complete study configuration, the arm's name and its morphology.
/// Sessions stored under another fingerprint are never reused.
pub(crate) fn study_fingerprint(
    config: &StudyConfig,
    name: &str,
    morphology: &Morphology,
) -> Result<u64, StoreError> {
    let input = FingerprintInput {
        pdff: env!("CARGO_PKG_VERSION"),
        format: "PDFFSES5",
        config,
        arm: name,
        morphology,
    };
    canonical_json(&input).map(|json| fnv1a(json.as_bytes()))
}

/// The canonical JSON text of `value` (one line, declaration order): what
/// fingerprints hash.
pub(crate) fn canonical_json(value: &impl Serialize) -> Result<String, StoreError> {
    serde_json::to_string(value).map_err(|e| StoreError::Unusable {
        path: PathBuf::new(),
        why: format!("cannot encode the study configuration: {e}"),
    })
}

/// The bytes of one session file (see the module documentation).
pub(crate) fn encode_session(fingerprint: u64, r: &SessionResult) -> Vec<u8> {
    let dofs = r.lambdas.first().map_or(0, Vec::len);
    let saturated = r.final_cost.saturated;
    let mut b = Vec::with_capacity(HEADER + 8 + 8 * r.lambdas.len() * dofs + 8);
    b.extend_from_slice(if saturated > 0 { MAGIC_SATURATED } else { MAGIC });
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
    if saturated > 0 {
        b.extend_from_slice(&(saturated as u64).to_le_bytes());
    }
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
pub(crate) fn decode_session(bytes: &[u8]) -> Result<(u64, SessionResult), String> {
    if bytes.len() < HEADER + 8 {
        return Err(format!("{} bytes is too short for a session file", bytes.len()));
    }
    if OLDER_MAGICS.iter().any(|m| &bytes[..8] == *m) {
        return Err("it was written by an older pdff (session format 1 to 4)".into());
    }
    let with_saturation = &bytes[..8] == MAGIC_SATURATED;
    if &bytes[..8] != MAGIC && !with_saturation {
        return Err("not a pdff session file (wrong format marker)".into());
    }
    let header = HEADER + if with_saturation { 8 } else { 0 };
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64_(sum) {
        return Err("the checksum does not match: the file is damaged".into());
    }
    let mut at = 8;
    let mut next = |n: usize| {
        let s = body.get(at..at + n).unwrap_or(&[]);
        at += n;
        s
    };
    let fingerprint = u64_(next(8));
    let target_index = u64_(next(8));
    let session = u64_(next(8));
    let seed = u64_(next(8));
    let updates = u32_(next(4)) as usize;
    let dofs = u32_(next(4)) as usize;
    let mut f = [0.0; 7];
    for v in &mut f {
        *v = f64_(next(8));
    }
    let non_finite = u64_(next(8));
    let saturated = if with_saturation { u64_(next(8)) } else { 0 };
    let expected = updates
        .checked_mul(dofs)
        .and_then(|n| n.checked_mul(8))
        .and_then(|n| n.checked_add(header));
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
                saturated: index(saturated)?,
            },
            non_finite: index(non_finite)?,
        },
    ))
}

/// Little-endian numbers from the decoder's slices (which have the right
/// length once the file's size has been checked).
fn u64_(s: &[u8]) -> u64 {
    u64::from_le_bytes(s.try_into().unwrap_or([0; 8]))
}

fn f64_(s: &[u8]) -> f64 {
    f64::from_bits(u64_(s))
}

fn u32_(s: &[u8]) -> u32 {
    u32::from_le_bytes(s.try_into().unwrap_or([0; 4]))
}

/// What a stored session must match to be reused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Expected {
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
    pub(crate) fn path(&self, arm: &str, job: Job) -> PathBuf {
        self.dir
            .join(arm)
            .join(format!("t{:02}_s{:03}.bin", job.target_index, job.session))
    }

    /// Writes one session's file (a temporary file, then a rename).
    pub(crate) fn save(&self, arm: &str, fingerprint: u64, result: &SessionResult) -> Result<(), StoreError> {
        let path = self.path(
            arm,
            Job {
                target_index: result.target_index,
                session: result.session,
            },
        );
        // Unsynced: a session is cheap to recompute, and a file damaged by
        // a power cut fails its checksum.
        Ok(write_atomic(
            &path,
            &encode_session(fingerprint, result),
            Durability::Unsynced,
        )?)
    }

    /// Reads one stored session: `Ok(None)` when there is no file,
    /// [`StoreError::Unusable`] when the file does not hold the session
    /// `expected` describes.
    pub(crate) fn load(&self, arm: &str, expected: &Expected) -> Result<Option<SessionResult>, StoreError> {
        let path = self.path(arm, expected.job);
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(IoError::new("read", path, source).into()),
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
