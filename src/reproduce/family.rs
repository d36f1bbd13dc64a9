//! A family of generated arms (the sweep's, the map's), as one kind of
//! [`Work`]: each arm is generated as a URDF file (`DIR/urdf/NAME.urdf`),
//! loaded like any user's arm, studied once and stored: its mean curves and
//! the bootstrap of its freeing index, as bits, in `DIR/arms/NAME.json` with
//! a fingerprint of everything that made them, so that an interrupted or
//! sharded run resumes bit for bit. The sweep and the map share all of it
//! but their grid and their tables ([`Family`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::analysis::arm_sensitivity;
use crate::analysis::freeing::FreeingColumns;
use crate::analysis::freeing::{ArmFreeing, FreeingRule, freeing};
use crate::analysis::mechanism::sensitivity_freeing_correlation;
use crate::error::{Error, StoreError};
use crate::model::Morphology;
use crate::output::write_result;
use crate::reproduce::engine::{Group, Tally, Work};
use crate::reproduce::folder::{pieces_record, stored_piece};
use crate::sim::Arm;
use crate::study::{
    CurveStats, Experiment, StudyConfig, StudyObserver, StudyRecord, canonical_json, fnv1a, median,
};

/// One arm of a family: generated from its URDF text, or given (one of
/// the arms a sweep marks beside its family).
#[derive(Debug, Clone)]
pub(crate) struct FamilyArm {
    /// Its name (files, seeds).
    pub name: String,
    /// The generated URDF text, or the given arm.
    pub source: ArmSource,
    /// Its link ratio `r` (the grid's, for a generated arm).
    pub ratio: f64,
    /// Its number of joints.
    pub joints: usize,
}

/// Where a family's arm comes from.
#[derive(Debug, Clone)]
pub(crate) enum ArmSource {
    /// Generated: its URDF text, written to the family's folder, then loaded.
    Generated(String),
    /// Given (a mark).
    Given(Box<Morphology>),
}

/// One studied arm of a family, with what its tables show.
#[derive(Debug, Clone)]
pub(crate) struct FamilyResult {
    /// The arm.
    pub arm: FamilyArm,
    /// Its morphology.
    pub morphology: Morphology,
    /// Its study.
    pub studied: StudiedArm,
    /// Its peaks, freeing and sensitivity correlation.
    pub measures: ArmMeasures,
}

/// What the sweep and the map each have of their own: their arms, their
/// record's options, their tables.
pub(crate) trait Family: Sync {
    /// The family's folder under `OUT`, and its name in progress messages
    /// (`sweep`, `map`).
    const LABEL: &'static str;
    /// The family's whole result.
    type Done;
    /// The study of every arm.
    fn config(&self) -> &StudyConfig;
    /// When a joint counts as freed.
    fn rule(&self) -> FreeingRule;
    /// The output folder (the family writes `OUT/LABEL/`).
    fn out(&self) -> &Path;
    /// The arms, in order (generated in memory, refused before any file is
    /// written when impossible).
    fn family_arms(&self) -> Result<Vec<FamilyArm>, Error>;
    /// The options of the family's record, and the arms it names.
    fn record_options(&self) -> (BTreeMap<String, String>, &[(String, Morphology)]);
    /// The tables, figure and text of the studied arms, into `dir`.
    fn finish(&self, dir: &Path, results: Vec<FamilyResult>, resumed: usize) -> Result<Self::Done, Error>;
}

/// Every family runs through the engine alike: a piece per arm.
impl<F: Family> Work for F {
    type Setup = Vec<FamilyArm>;
    type Piece = (Morphology, StudiedArm);
    type Done = F::Done;

    fn setup(&self) -> Result<Vec<FamilyArm>, Error> {
        self.config().validate()?;
        self.rule().validate()?;
        self.family_arms()
    }

    fn folder(&self) -> PathBuf {
        self.out().join(F::LABEL)
    }

    fn record(&self, _: &Vec<FamilyArm>) -> Result<StudyRecord, StoreError> {
        let (options, arms) = self.record_options();
        pieces_record(F::LABEL, "arms", self.config(), options, arms)
    }

    fn groups(&self, arms: &Vec<FamilyArm>) -> Vec<Group> {
        (0..arms.len()).map(Group::one).collect()
    }

    fn piece(
        &self,
        arms: &Vec<FamilyArm>,
        k: usize,
        resume: bool,
        observer: &dyn StudyObserver,
    ) -> Result<(Self::Piece, bool), Error> {
        let dir = self.folder();
        let arm = arms
            .get(k)
            .ok_or_else(|| crate::error::ParameterError::new("arm", k, "is not one of the family's arms"))?;
        let morphology = match &arm.source {
            ArmSource::Generated(text) => generated_arm(&dir, &arm.name, text)?,
            ArmSource::Given(m) => (**m).clone(),
        };
        let study = FamilyStudy {
            label: F::LABEL,
            config: self.config(),
            rule: self.rule(),
            resume,
            dir: &dir,
            outcomes: false,
        };
        let (studied, stored) = study.arm(&arm.name, &arm.name, &morphology, observer)?;
        Ok(((morphology, studied), stored))
    }

    fn assemble(
        &self,
        arms: Vec<FamilyArm>,
        pieces: Vec<Self::Piece>,
        tally: &Tally,
        _: &dyn StudyObserver,
    ) -> Result<F::Done, Error> {
        let results = arms
            .into_iter()
            .zip(pieces)
            .map(|(arm, (morphology, studied))| {
                let measures = studied.measures(&morphology, self.rule())?;
                Ok(FamilyResult {
                    arm,
                    morphology,
                    studied,
                    measures,
                })
            })
            .collect::<Result<Vec<_>, Error>>()?;
        self.finish(&self.folder(), results, tally.resumed())
    }
}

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
    /// How well its sessions reached (kept when the study asks for it).
    pub outcome: Option<ArmOutcome>,
}

/// How well an arm's sessions reached their targets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ArmOutcome {
    /// The fraction of sessions whose final mean reaches the target.
    pub reached: f64,
    /// The median final distance to the target, as a share of the reach.
    pub median_error: f64,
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
    /// Reached fraction and median error share, when kept.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    outcome: Option<[u64; 2]>,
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
    /// Keep how well each arm's sessions reached ([`StudiedArm::outcome`]).
    pub outcomes: bool,
}

impl FamilyStudy<'_> {
    /// `name`'s study (the name fixes its sessions' seeds), kept as
    /// `dir/arms/FILE.json`: read from there when resuming and stored
    /// under the same fingerprint (`true`), else run and stored.
    pub fn arm(
        &self,
        file: &str,
        name: &str,
        morphology: &Morphology,
        observer: &dyn StudyObserver,
    ) -> Result<(StudiedArm, bool), Error> {
        let fingerprint = self.fingerprint(name, morphology)?;
        let file = self.dir.join("arms").join(format!("{file}.json"));
        let stored = stored_piece::<Stored>(self.resume, &file)
            .filter(|st| st.fingerprint == fingerprint && st.outcome.is_some() == self.outcomes);
        if let Some(st) = stored {
            let bits = |v: &[u64]| v.iter().map(|&b| f64::from_bits(b)).collect::<Vec<f64>>();
            return Ok((
                StudiedArm {
                    mean_lambda: st.mean_lambda.iter().map(|l| bits(l)).collect(),
                    index_interval: st.index_interval.map(|i| i.map(f64::from_bits)),
                    index_defined: f64::from_bits(st.index_defined),
                    outcome: st.outcome.map(|[r, e]| ArmOutcome {
                        reached: f64::from_bits(r),
                        median_error: f64::from_bits(e),
                    }),
                },
                true,
            ));
        }
        observer.starting(self.label, name);
        let study = Experiment::new(morphology, name, self.config)
            .observer(observer)
            .run()?;
        let boot = ArmFreeing::of(&study, self.rule, self.config.seed)?.bootstrap;
        let outcome = self.outcomes.then(|| {
            let mut errors: Vec<f64> = study
                .sessions
                .iter()
                .map(|s| s.final_error / study.reach)
                .collect();
            ArmOutcome {
                reached: study.summary.reached,
                median_error: median(&mut errors),
            }
        });
        let arm = StudiedArm {
            mean_lambda: study.summary.mean_lambda,
            index_interval: boot.index,
            index_defined: boot.index_defined,
            outcome,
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
            outcome: arm
                .outcome
                .map(|o| [o.reached.to_bits(), o.median_error.to_bits()]),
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
