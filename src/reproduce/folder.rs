//! The study folder's policy: what a run may do with a folder that already
//! holds a study.

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::StoreError;
use crate::model::Morphology;
use crate::study::{ArmRecord, PresetRecord, Shard, StudyConfig, StudyObserver, StudyRecord};

/// Checks `out` against the study about to run and records it there:
/// refuses a folder whose `study.json` records another configuration (or is
/// damaged, or older) unless `force`. Writing the record first also fails
/// early, before any computation, when `out` cannot be written.
pub fn prepare_folder(
    out: &Path,
    record: &StudyRecord,
    resume: bool,
    force: bool,
    observer: &dyn StudyObserver,
) -> Result<(), StoreError> {
    let earlier = match StudyRecord::load(out) {
        Ok(r) => r,
        Err(e @ StoreError::Unusable { .. }) if !force => {
            return Err(StoreError::UnusableRecord { record: Box::new(e) });
        }
        Err(StoreError::Unusable { .. }) => None,
        Err(e) => return Err(e),
    };
    match &earlier {
        Some(old) => {
            let differences = record.differences(old);
            if !differences.is_empty() && !force {
                return Err(StoreError::OtherStudy {
                    dir: out.to_path_buf(),
                    differences,
                    resume,
                });
            }
        }
        None if resume => observer.notice(&format!(
            "'{}' has no {} to resume from; running the whole study",
            out.display(),
            StudyRecord::FILE
        )),
        None => {}
    }
    record.save(out)
}

/// [`prepare_folder`] for one shard of a study whose shards may start at
/// the same moment: `study.json` is created once (by whichever shard comes
/// first, atomically) and every shard checks it against its own record;
/// one that disagrees is refused ([`StoreError::OtherShardStudy`]) before
/// it writes anything. With `force` the record is replaced, as unsharded.
pub fn prepare_shard_folder(
    out: &Path,
    record: &StudyRecord,
    shard: Shard,
    force: bool,
) -> Result<(), StoreError> {
    if force {
        return record.save(out);
    }
    if record.create(out)? {
        return Ok(());
    }
    let earlier = match StudyRecord::load(out) {
        Ok(Some(r)) => r,
        // Removed between the creation attempt and the read: try again.
        Ok(None) => return prepare_shard_folder(out, record, shard, force),
        Err(e @ StoreError::Unusable { .. }) => {
            return Err(StoreError::UnusableRecord { record: Box::new(e) });
        }
        Err(e) => return Err(e),
    };
    let differences = record.differences(&earlier);
    if differences.is_empty() {
        Ok(())
    } else {
        Err(StoreError::OtherShardStudy {
            dir: out.to_path_buf(),
            shard: shard.to_string(),
            differences,
        })
    }
}

/// The piece a resumed run stored in `file` (a variant, an arm), when
/// `resume` and it reads and parses; `None` means compute it again.
pub(crate) fn stored_piece<T: serde::de::DeserializeOwned>(resume: bool, file: &Path) -> Option<T> {
    if !resume {
        return None;
    }
    let text = std::fs::read_to_string(file).ok()?;
    serde_json::from_str(&text).ok()
}

/// The record of a study made of stored pieces (the ablation's variants,
/// the sweep's arms), kept as `study.json` in its folder: the `command`,
/// the study every piece starts from (`config`, labelled `label`), the
/// options that define the pieces, and the arms.
pub(crate) fn pieces_record(
    command: &str,
    label: &str,
    config: &StudyConfig,
    options: BTreeMap<String, String>,
    arms: &[(String, Morphology)],
) -> Result<StudyRecord, StoreError> {
    Ok(StudyRecord::new(
        command,
        config.seed,
        options,
        vec![PresetRecord::new(label, config)?],
        arms.iter()
            .map(|(n, m)| ArmRecord::new(n, m))
            .collect::<Result<_, _>>()?,
    ))
}
