//! The factorial ablation (`pdff ablate`): the 128 combinations of the presets'
//! switches, each a study of the paper's three arms with the same seeds,
//! into `OUT/ablation/`. Every finished variant is stored
//! (`OUT/ablation/variants/NNN.json`, with a fingerprint of its
//! configuration and arms), so an interrupted ablation resumes where it
//! stopped; variants run one after the other, each one's sessions in
//! parallel, so the numbers do not depend on the thread count.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::analysis::ablation::{
    AblationAnalysis, STATISTICS, SWITCHES, VARIANTS, VariantResult, analyse, score, statistics,
    variant_config, variant_name,
};
use crate::error::{Error, ParameterError, StoreError};
use crate::model::{Morphology, PaperArm};
use crate::output::figures::effects_figure;
use crate::output::robustness::ablation_markdown;
use crate::output::{ablation_effects_csv, ablation_variants_csv, write_result};
use crate::reproduce::engine::{self, Group, RunOptions, Tally, Work};
use crate::reproduce::folder::{pieces_record, stored_piece};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{
    CurveStats, Difference, Experiment, Shard, StudyConfig, StudyObserver, StudyRecord, canonical_json, fnv1a,
};

/// What to ablate and where.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Ablation {
    /// The paper's three arms (by short name: `human`, `equidistant`,
    /// `inverted_human`).
    pub arms: Vec<(String, Morphology)>,
    /// The study every variant runs: targets, sessions, seed, and the
    /// session's numeric options; its switches are overwritten per variant.
    pub base: StudyConfig,
    /// The output folder (the ablation writes `OUT/ablation/`).
    pub out: PathBuf,
    /// Reuse stored variants of the same configuration.
    pub resume: bool,
    /// Write into a folder whose `study.json` records another ablation
    /// (whose variants are then computed again); without it such a folder
    /// is refused.
    pub force: bool,
    /// How many of the best variants the report's ranking shows (the paper
    /// and the 2013 code are always shown).
    pub shown: usize,
    /// Compute only this shard's variants (by index) and write no table;
    /// `None`: the whole ablation.
    pub shard: Option<Shard>,
}

/// The paper's three arms, by the names the ablation needs.
pub(crate) const PAPER_ARMS: [&str; 3] = [
    PaperArm::Human.name(),
    PaperArm::Equidistant.name(),
    PaperArm::InvertedHuman.name(),
];

impl Ablation {
    /// How many variants the ablation runs: every combination of the
    /// seven switches.
    pub const VARIANTS: usize = VARIANTS;

    /// The ablation of the paper's three `arms` (named `human`,
    /// `equidistant` and `inverted_human`), every variant a study like
    /// `base` with its switches set, into `out/ablation/`; the ten best
    /// variants shown, not resumed, not sharded.
    pub fn new(arms: Vec<(String, Morphology)>, base: StudyConfig, out: impl Into<PathBuf>) -> Self {
        Self {
            arms,
            base,
            out: out.into(),
            resume: false,
            force: false,
            shown: 10,
            shard: None,
        }
    }

    /// How many sessions `shard`'s share of the ablation runs (all of them
    /// for [`Shard::whole`]), for progress bars.
    pub fn sessions(&self, shard: Shard) -> usize {
        shard.share(VARIANTS) * self.arms.len() * self.base.targets.len() * self.base.sessions_per_target
    }
}

/// A stored variant; numbers as their bits (`f64::to_bits`), so that a
/// resumed ablation is bit for bit the uninterrupted one.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Stored {
    fingerprint: String,
    index: usize,
    statistics: Vec<u64>,
    human_j2_value: [u64; 2],
    human_j2_update: [usize; 2],
}

/// What [`ablate`] did.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Ablated {
    /// The analysis of all 128 variants.
    pub analysis: AblationAnalysis,
    /// Its `REPORT.md` section (figure paths relative to `OUT`).
    pub markdown: String,
    /// Variants read from the folder instead of computed.
    pub resumed: usize,
}

/// Runs the ablation (see the module documentation), or with
/// [`Ablation::shard`] one shard's share of its variants.
pub fn ablate(a: &Ablation, observer: &dyn StudyObserver) -> Result<Outcome<Ablated>, Error> {
    let options = RunOptions {
        resume: a.resume,
        force: a.force,
        shard: a.shard,
    };
    let mut report = ShardReport::new(a.shard);
    let done = report.take("ablation variants", engine::run(a, &options, observer)?);
    Ok(report.outcome(done))
}

/// The ablation as the engine runs it: 128 pieces, each a variant's study
/// of the three arms.
impl Work for Ablation {
    type Setup = Vec<(StudyConfig, String)>;
    type Piece = ([f64; 11], J2Interval);
    type Done = Ablated;

    fn setup(&self) -> Result<Self::Setup, Error> {
        self.base.validate()?;
        check_arms(self)?;
        (0..VARIANTS)
            .map(|index| {
                let mut config = self.base.clone();
                config.session = variant_config(index, &self.base.session);
                let fingerprint = fingerprint(&config, &self.arms)?;
                Ok((config, fingerprint))
            })
            .collect()
    }

    fn folder(&self) -> PathBuf {
        self.out.join("ablation")
    }

    fn record(&self, _: &Self::Setup) -> Result<StudyRecord, StoreError> {
        pieces_record("ablate", "base", &self.base, Default::default(), &self.arms)
    }

    fn groups(&self, _: &Self::Setup) -> Vec<Group> {
        (0..VARIANTS).map(Group::one).collect()
    }

    fn piece(
        &self,
        setup: &Self::Setup,
        index: usize,
        resume: bool,
        observer: &dyn StudyObserver,
    ) -> Result<(Self::Piece, bool), Error> {
        let (config, fingerprint) = &setup[index];
        variant(self, index, config, fingerprint, resume, observer)
    }

    fn assemble(
        &self,
        _: Self::Setup,
        pieces: Vec<Self::Piece>,
        tally: &Tally,
        _: &dyn StudyObserver,
    ) -> Result<Ablated, Error> {
        let dir = self.folder();
        let variants = pieces
            .into_iter()
            .enumerate()
            .map(|(index, (stats, interval))| VariantResult {
                index,
                name: variant_name(index),
                score: score(&stats),
                statistics: stats,
                human_j2_interval: interval,
            })
            .collect();
        let analysis = analyse(variants)?;
        write_result(&dir.join("variants.csv"), &ablation_variants_csv(&analysis)?)?;
        write_result(&dir.join("effects.csv"), &ablation_effects_csv(&analysis)?)?;
        let rows: Vec<&str> = Difference::ALL.iter().map(|d| d.name()).collect();
        let mut columns: Vec<&str> = vec!["score"];
        columns.extend(STATISTICS);
        let values: Vec<Vec<f64>> = (0..SWITCHES)
            .map(|i| {
                std::iter::once(analysis.main_effects[STATISTICS.len()][i])
                    .chain((0..STATISTICS.len()).map(|k| analysis.main_effects[k][i]))
                    .collect()
            })
            .collect();
        let svg = effects_figure(
            "main effects of the 2013 code's choices (each column scaled to its largest)",
            &rows,
            &columns,
            &values,
        )?;
        write_result(&dir.join("effects.svg"), &svg)?;
        let markdown = ablation_markdown(&analysis, "ablation/effects.svg", self.shown);
        write_result(&dir.join("ABLATION.md"), &markdown)?;
        Ok(Ablated {
            analysis,
            markdown,
            resumed: tally.resumed(),
        })
    }
}

/// The human j2 peak's interval of a variant: its value's and its update's bounds.
type J2Interval = ([f64; 2], [usize; 2]);

/// Refuses an ablation without the paper's three arms.
fn check_arms(a: &Ablation) -> Result<(), Error> {
    for need in PAPER_ARMS {
        if !a.arms.iter().any(|(n, _)| n == need) {
            return Err(ParameterError::new(
                "arms",
                need,
                "the ablation needs the paper's three arms, named human, equidistant and inverted_human",
            )
            .into());
        }
    }
    Ok(())
}

/// Variant `index`, studied with `config`: read from the ablation's
/// `variants/` folder when resuming and stored there under the same
/// `fingerprint` (`true`), else computed and stored.
fn variant(
    a: &Ablation,
    index: usize,
    config: &StudyConfig,
    fingerprint: &str,
    resume: bool,
    observer: &dyn StudyObserver,
) -> Result<(([f64; 11], J2Interval), bool), Error> {
    let file = a.folder().join("variants").join(format!("{index:03}.json"));
    let stored = stored_piece::<Stored>(resume, &file).filter(|s| {
        s.fingerprint == fingerprint && s.index == index && s.statistics.len() == STATISTICS.len()
    });
    Ok(match stored {
        Some(s) => {
            let st: [f64; 11] = std::array::from_fn(|k| f64::from_bits(s.statistics[k]));
            (
                (st, (s.human_j2_value.map(f64::from_bits), s.human_j2_update)),
                true,
            )
        }
        None => {
            let name = variant_name(index);
            let mut summaries = Vec::new();
            for (arm, morphology) in &a.arms {
                observer.starting(&format!("ablation {name}"), arm);
                let study = Experiment::new(morphology, arm, config)
                    .observer(observer)
                    .run()?;
                summaries.push((arm.clone(), study.summary));
            }
            let curves = |arm: &str| {
                summaries
                    .iter()
                    .find(|(n, _)| n == arm)
                    .and_then(|(_, s)| CurveStats::of(&s.mean_lambda).ok())
            };
            let st = statistics(&curves).ok_or_else(|| {
                ParameterError::new("arms", "six joints", "every paper arm needs six joints")
            })?;
            let j2 = summaries
                .iter()
                .find(|(n, _)| n == "human")
                .and_then(|(_, s)| s.peak_intervals.get(1))
                .map(|i| (i.value, i.update))
                .unwrap_or(([f64::NAN; 2], [0; 2]));
            let stored = Stored {
                fingerprint: fingerprint.to_string(),
                index,
                statistics: st.iter().map(|v| v.to_bits()).collect(),
                human_j2_value: j2.0.map(f64::to_bits),
                human_j2_update: j2.1,
            };
            let json = serde_json::to_string_pretty(&stored).map_err(crate::error::OutputError::from)?;
            write_result(&file, &(json + "\n"))?;
            ((st, j2), false)
        }
    })
}

/// A variant's fingerprint: FNV-1a of its configuration's and arms' canonical JSON.
fn fingerprint(config: &StudyConfig, arms: &[(String, Morphology)]) -> Result<String, StoreError> {
    let json = canonical_json(&(env!("CARGO_PKG_VERSION"), config, arms))?;
    Ok(format!("{:016x}", fnv1a(json.as_bytes())))
}
