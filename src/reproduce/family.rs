//! One arm of a family of generated arms (the sweep's, the map's), studied
//! once and stored: its mean curves and the bootstrap of its freeing index,
//! as bits, in `DIR/arms/NAME.json` with a fingerprint of everything that
//! made them, so that an interrupted or sharded run resumes bit for bit.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::analysis::arm_sensitivity;
use crate::analysis::freeing::{ArmFreeing, FreeingRule, freeing};
use crate::analysis::mechanism::sensitivity_freeing_correlation;
use crate::error::{Error, StoreError};
use crate::model::Morphology;
use crate::output::FreeingColumns;
use crate::output::write_result;
use crate::reproduce::folder::stored_piece;
use crate::sim::Arm;
use crate::study::{CurveStats, Experiment, StudyConfig, StudyObserver, canonical_json, fnv1a};

/// A generated arm of a family: its URDF `text` written to
/// `dir/urdf/NAME.urdf` (so that the folder shows what was studied), then
/// loaded.
pub(crate) fn generated_arm(dir: &Path, name: &str, text: &str) -> Result<Morphology, Error> {
    write_result(&dir.join("urdf").join(format!("{name}.urdf")), text)?;
    Ok(Morphology::from_urdf_str(text)?)
}

/// What a family keeps of one arm's study.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct StudiedArm {
    /// `mean_lambda[u][m]` over the arm's sessions.
    pub mean_lambda: Vec<Vec<f64>>,
    /// The 90 % bootstrap interval of the freeing index (over the
    /// resamples where it is defined).
    pub index_interval: Option<[f64; 2]>,
    /// The fraction of resamples where it is defined.
    pub index_defined: f64,
}

/// What the family's tables show of one studied arm.
#[derive(Debug, Clone)]
pub(crate) struct ArmMeasures {
    /// The peaks and their order.
    pub stats: CurveStats,
    /// The freeing measure with the index's interval.
    pub freeing: FreeingColumns,
    /// E2's sensitivity against how early each joint is freed.
    pub sensitivity_correlation: f64,
}

impl StudiedArm {
    /// The peaks, the freeing under `rule` and the sensitivity correlation
    /// of this arm, whose morphology is `morphology`.
    pub fn measures(&self, morphology: &Morphology, rule: FreeingRule) -> Result<ArmMeasures, Error> {
        let joints = freeing(&self.mean_lambda, rule);
        let sensitivity = arm_sensitivity(&Arm::new(morphology)?)?;
        Ok(ArmMeasures {
            stats: CurveStats::of(&self.mean_lambda)?,
            freeing: FreeingColumns::of(&joints, self.index_interval),
            sensitivity_correlation: sensitivity_freeing_correlation(
                &sensitivity,
                &joints,
                self.mean_lambda.len(),
            ),
        })
    }
}

/// A stored arm, every number as `f64::to_bits`.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Stored {
    fingerprint: String,
    mean_lambda: Vec<Vec<u64>>,
    index_interval: Option<[u64; 2]>,
    index_defined: u64,
}

/// What the family's arms are studied with.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FamilyStudy<'a> {
    /// The family's name in progress messages (`sweep`, `map`).
    pub label: &'static str,
    /// Every arm's study.
    pub config: &'a StudyConfig,
    /// The freeing rule of the bootstrap.
    pub rule: FreeingRule,
    /// Reuse stored arms of the same fingerprint.
    pub resume: bool,
    /// The family's folder (arms in `dir/arms/`).
    pub dir: &'a Path,
}

impl FamilyStudy<'_> {
    /// `name`'s study: read from `dir/arms/` when resuming and stored
    /// there under the same fingerprint (`true`), else run and stored.
    pub fn arm(
        &self,
        name: &str,
        morphology: &Morphology,
        observer: &dyn StudyObserver,
    ) -> Result<(StudiedArm, bool), Error> {
        let fingerprint = self.fingerprint(name, morphology)?;
        let file = self.dir.join("arms").join(format!("{name}.json"));
        let stored = stored_piece::<Stored>(self.resume, &file).filter(|st| st.fingerprint == fingerprint);
        if let Some(st) = stored {
            let bits = |v: &[u64]| v.iter().map(|&b| f64::from_bits(b)).collect::<Vec<f64>>();
            return Ok((
                StudiedArm {
                    mean_lambda: st.mean_lambda.iter().map(|l| bits(l)).collect(),
                    index_interval: st.index_interval.map(|i| i.map(f64::from_bits)),
                    index_defined: f64::from_bits(st.index_defined),
                },
                true,
            ));
        }
        observer.starting(self.label, name);
        let study = Experiment::new(morphology, name, self.config)
            .observer(observer)
            .run()?;
        let boot = ArmFreeing::of(&study, self.rule, self.config.seed)?.bootstrap;
        let arm = StudiedArm {
            mean_lambda: study.summary.mean_lambda,
            index_interval: boot.index,
            index_defined: boot.index_defined,
        };
        let stored = Stored {
            fingerprint,
            mean_lambda: arm
                .mean_lambda
                .iter()
                .map(|l| l.iter().map(|v| v.to_bits()).collect())
                .collect(),
            index_interval: arm.index_interval.map(|i| i.map(f64::to_bits)),
            index_defined: arm.index_defined.to_bits(),
        };
        let json = serde_json::to_string(&stored).map_err(crate::error::OutputError::from)?;
        write_result(&file, &(json + "\n"))?;
        Ok((arm, false))
    }

    fn fingerprint(&self, name: &str, m: &Morphology) -> Result<String, StoreError> {
        let rule = (self.rule.margin.to_bits(), self.rule.hold);
        let json = canonical_json(&(env!("CARGO_PKG_VERSION"), self.config, rule, name, m))?;
        Ok(format!("{:016x}", fnv1a(json.as_bytes())))
    }
}
