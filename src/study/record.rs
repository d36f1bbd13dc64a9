//! A study folder's `study.json`: what the whole study was run with, so that
//! a front end can refuse to resume or overwrite a folder made with another
//! configuration.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{IoError, StoreError};
use crate::files::{Durability, create_atomic, write_atomic};
use crate::model::Morphology;
use crate::study::config::StudyConfig;
use crate::study::seeds::fnv1a;
use crate::study::store::canonical_json;

/// One arm of a [`StudyRecord`].
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub(crate) struct ArmRecord {
    /// The arm's name.
    pub name: String,
    /// FNV-1a of its morphology's canonical JSON, as 16 hex digits: the
    /// numbers of the arm, not the formatting of its file.
    pub morphology: String,
}

impl ArmRecord {
    /// The record of arm `name`.
    pub fn new(name: &str, morphology: &Morphology) -> Result<Self, StoreError> {
        Ok(Self {
            name: name.to_string(),
            morphology: format!("{:016x}", fnv1a(canonical_json(morphology)?.as_bytes())),
        })
    }
}

/// One preset of a [`StudyRecord`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub(crate) struct PresetRecord {
    /// The preset's label (its folder).
    pub label: String,
    /// The complete study configuration (every switch and number).
    pub config: serde_json::Value,
}

impl PresetRecord {
    /// The record of the preset `label` run with `config`.
    pub fn new(label: &str, config: &StudyConfig) -> Result<Self, StoreError> {
        let config = serde_json::to_value(config).map_err(|e| StoreError::Unusable {
            path: PathBuf::from(StudyRecord::FILE),
            why: format!("cannot encode the study configuration: {e}"),
        })?;
        Ok(Self {
            label: label.to_string(),
            config,
        })
    }
}

/// The format of `study.json` this pdff writes and reads; folders of
/// another format are refused (their sessions' fingerprints differ).
/// Format 3: the sessions of the second sampler (issue #25), whose numbers
/// differ from format 2's in every bit.
pub const STUDY_FORMAT: u32 = 3;

/// What a study folder was made with: its `study.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub(crate) struct StudyRecord {
    /// The record's format ([`STUDY_FORMAT`]).
    pub format: u32,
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
            format: STUDY_FORMAT,
            pdff: env!("CARGO_PKG_VERSION").to_string(),
            command: command.to_string(),
            seed,
            options,
            presets,
            arms,
        }
    }

    /// Reads `dir/study.json`: `Ok(None)` when there is none. A record of
    /// another format (an older pdff's) is [`StoreError::Unusable`], saying so.
    pub fn load(dir: &Path) -> Result<Option<Self>, StoreError> {
        let path = dir.join(Self::FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(IoError::new("read", path, source).into()),
        };
        let unusable = |why: String| StoreError::Unusable {
            path: path.clone(),
            why,
        };
        let value: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| unusable(format!("it is not a pdff study record ({e})")))?;
        if value.get("pdff").is_some() {
            let format = value
                .get("format")
                .and_then(serde_json::Value::as_u64)
                .unwrap_or(1);
            if format != u64::from(STUDY_FORMAT) {
                let age = if format > u64::from(STUDY_FORMAT) {
                    "a newer"
                } else {
                    "an older"
                };
                return Err(unusable(format!(
                    "it was written by {age} pdff ({}, study format {format}; this pdff reads format \
                     {STUDY_FORMAT}), whose stored sessions cannot be reused",
                    value["pdff"].as_str().unwrap_or("?")
                )));
            }
        }
        serde_json::from_value(value)
            .map(Some)
            .map_err(|e| unusable(format!("it is not a pdff study record ({e})")))
    }

    /// Writes `dir/study.json` (a temporary file, then a rename).
    pub fn save(&self, dir: &Path) -> Result<(), StoreError> {
        let path = dir.join(Self::FILE);
        let text = serde_json::to_string_pretty(self).map_err(|e| StoreError::Unusable {
            path: path.clone(),
            why: format!("cannot encode the record: {e}"),
        })? + "\n";
        Ok(write_atomic(&path, text.as_bytes(), Durability::Synced)?)
    }

    /// Creates `dir/study.json` with this record unless the folder has
    /// one already (created atomically): `true` when this call created
    /// it. Of shards starting at once, exactly one writes the record; the
    /// others then read and check it.
    pub fn create(&self, dir: &Path) -> Result<bool, StoreError> {
        let path = dir.join(Self::FILE);
        let text = serde_json::to_string_pretty(self).map_err(|e| StoreError::Unusable {
            path: path.clone(),
            why: format!("cannot encode the record: {e}"),
        })? + "\n";
        Ok(create_atomic(&path, text.as_bytes())?)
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
