//! The morphology sweep (`pdff sweep`): the family of six-link arms with
//! lengths proportional to `r^i` (see [`crate::analysis::sweep`]), each
//! generated as a URDF file (`OUT/sweep/urdf/`), loaded like any user's
//! arm, and studied; beside them the paper's arms with the same study.
//! Every finished arm is stored (`OUT/sweep/arms/NAME.json`, with a
//! fingerprint), so an interrupted sweep resumes.

use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::analysis::sweep::{effective_ratio, geometric_lengths, proximodistal_index, ratios};
use crate::error::{Error, ParameterError, StoreError};
use crate::model::{Morphology, planar_arm_urdf};
use crate::output::figures::sweep_figure;
use crate::output::robustness::{SweepRow, rule_text, sweep_markdown};
use crate::output::{sweep_csv, write_result};
use crate::reproduce::family::{FamilyStudy, generated_arm};
use crate::reproduce::folder::{pieces_record, prepare_folder, prepare_shard_folder};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{Shard, ShardWork, StudyConfig, StudyObserver};

/// Links of every arm of the family (the paper's six).
pub(crate) const LINKS: usize = 6;

/// The family's default ratios: from [`Sweep::FROM`] to [`Sweep::TO`] in
/// [`Sweep::STEPS`] steps evenly spaced in `log r`.
fn default_ratios() -> Vec<f64> {
    ratios(Sweep::FROM, Sweep::TO, Sweep::STEPS).unwrap_or_default()
}

/// What to sweep and where.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Sweep {
    /// The family's ratios `r`.
    pub ratios: Vec<f64>,
    /// Arms to study beside the family (the paper's), by name.
    pub marks: Vec<(String, Morphology)>,
    /// The study of every arm.
    pub config: StudyConfig,
    /// The output folder (the sweep writes `OUT/sweep/`).
    pub out: PathBuf,
    /// Reuse stored arms of the same configuration.
    pub resume: bool,
    /// Write into a folder whose `study.json` records another sweep (whose
    /// arms are then computed again); without it such a folder is refused.
    pub force: bool,
    /// Study only this shard's arms (by index: the family, then the
    /// marks) and write no table; `None`: the whole sweep.
    pub shard: Option<Shard>,
    /// When a joint counts as freed (the freeing measure beside the
    /// paper's peak order).
    pub rule: FreeingRule,
}

impl Sweep {
    /// The default smallest ratio (the proximal links long).
    pub const FROM: f64 = 0.5;
    /// The default largest ratio (the distal links long).
    pub const TO: f64 = 2.0;
    /// The default number of ratios.
    pub const STEPS: usize = 9;

    /// The sweep of the default family (`r` from 0.5 to 2 in 9 steps)
    /// beside the arms `marks`, every arm studied with `config`, into
    /// `out/sweep/`; not resumed, not sharded.
    pub fn new(marks: Vec<(String, Morphology)>, config: StudyConfig, out: impl Into<PathBuf>) -> Self {
        Self {
            ratios: default_ratios(),
            marks,
            config,
            out: out.into(),
            resume: false,
            force: false,
            shard: None,
            rule: FreeingRule::default(),
        }
    }

    /// The family `n` ratios from `from` to `to`, evenly spaced in `log r`
    /// (`0 < from <= to`, 1 to 1000 steps).
    pub fn with_ratios(mut self, from: f64, to: f64, n: usize) -> Result<Self, ParameterError> {
        self.ratios = ratios(from, to, n)?;
        Ok(self)
    }

    /// How many arms the sweep studies: the family and the marks.
    pub fn arms(&self) -> usize {
        self.ratios.len() + self.marks.len()
    }

    /// How every arm is studied and stored, in `dir`.
    fn family_study<'a>(&'a self, dir: &'a Path) -> FamilyStudy<'a> {
        FamilyStudy {
            label: "sweep",
            config: &self.config,
            rule: self.rule,
            resume: self.resume,
            dir,
        }
    }

    /// How many sessions `shard`'s share of the sweep runs (all of them
    /// for [`Shard::whole`]), for progress bars.
    pub fn sessions(&self, shard: Shard) -> usize {
        shard.share(self.arms()) * self.config.targets.len() * self.config.sessions_per_target
    }
}

/// What [`sweep`] did.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Swept {
    /// The family's arms, then the marks.
    pub rows: Vec<SweepRow>,
    /// Its `REPORT.md` section (figure path relative to `OUT`).
    pub markdown: String,
    /// Arms read from the folder instead of computed.
    pub resumed: usize,
}

/// The family arm of ratio `r`: its name and URDF text.
pub(crate) fn family_arm(r: f64) -> Result<(String, String), Error> {
    let name = format!("r_{r:.2}");
    let lengths = geometric_lengths(r, LINKS)?;
    Ok((name.clone(), planar_arm_urdf(&name, &lengths)))
}

/// Runs the sweep (see the module documentation), or with
/// [`Sweep::shard`] one shard's share of its arms.
pub fn sweep(s: &Sweep, observer: &dyn StudyObserver) -> Result<Outcome<Swept>, Error> {
    match s.shard {
        Some(shard) => Ok(Outcome::Shard(ShardReport {
            shard,
            arms: Some(sweep_shard(s, shard, observer)?),
            ..ShardReport::new(shard)
        })),
        None => sweep_all(s, observer).map(Outcome::Complete),
    }
}

/// The whole sweep, its table, figure and `SWEEP.md`.
pub(crate) fn sweep_all(s: &Sweep, observer: &dyn StudyObserver) -> Result<Swept, Error> {
    s.config.validate()?;
    let dir = s.out.join("sweep");
    // The family is generated (and any impossible ratio refused) before the
    // folder is touched.
    let urdfs = family_urdfs(s)?;
    prepare_folder(&dir, &record(s)?, s.resume, s.force, observer)?;
    let arms = family(s, &dir, urdfs)?;
    let mut rows = Vec::with_capacity(arms.len());
    let mut resumed = 0;
    let study = s.family_study(&dir);
    for (name, morphology, paper) in &arms {
        let (arm, was_stored) = study.arm(name, morphology, observer)?;
        resumed += usize::from(was_stored);
        let measures = arm.measures(morphology, s.rule)?;
        let index = proximodistal_index(&measures.stats);
        let lengths = morphology.lengths();
        rows.push(SweepRow {
            arm: name.clone(),
            ratio: effective_ratio(&lengths),
            lengths,
            rank_correlation: index.rank_correlation,
            freed: index.freed,
            shoulder_peak: index.shoulder_peak,
            order: measures.stats.order,
            paper_arm: *paper,
            freeing: measures.freeing,
            sensitivity_correlation: measures.sensitivity_correlation,
        });
    }
    write_result(&dir.join("sweep.csv"), &sweep_csv(&rows)?)?;
    let point = |r: &SweepRow| {
        let label = if r.paper_arm { r.arm.clone() } else { String::new() };
        (label, r.ratio, r.rank_correlation, r.shoulder_peak)
    };
    let family: Vec<_> = rows.iter().filter(|r| !r.paper_arm).map(point).collect();
    let marks: Vec<_> = rows.iter().filter(|r| r.paper_arm).map(point).collect();
    write_result(&dir.join("sweep.svg"), &sweep_figure(&family, &marks)?)?;
    let c = &s.config;
    let about = format!(
        "Each arm: {} targets x {} sessions of {} updates (seed {}).",
        c.targets.len(),
        c.sessions_per_target,
        c.session.updates,
        c.seed
    );
    let markdown = sweep_markdown(&rows, &about, &rule_text(s.rule), "sweep/sweep.svg");
    write_result(&dir.join("SWEEP.md"), &markdown)?;
    Ok(Swept {
        rows,
        markdown,
        resumed,
    })
}

/// The family's arms, name and URDF text, ratio by ratio.
fn family_urdfs(s: &Sweep) -> Result<Vec<(String, String)>, Error> {
    s.ratios.iter().map(|&r| family_arm(r)).collect()
}

/// The family's arms of `urdfs` (their URDF files written to `dir/urdf/`,
/// then loaded), then the marks: each with its name and whether it is a
/// mark.
fn family(
    s: &Sweep,
    dir: &Path,
    urdfs: Vec<(String, String)>,
) -> Result<Vec<(String, Morphology, bool)>, Error> {
    let mut arms: Vec<(String, Morphology, bool)> = Vec::new();
    for (name, text) in urdfs {
        let morphology = generated_arm(dir, &name, &text)?;
        arms.push((name, morphology, false));
    }
    for (name, m) in &s.marks {
        arms.push((name.clone(), m.clone(), true));
    }
    Ok(arms)
}

/// Shard `shard` of the sweep: studies (or, resuming, reads) and stores
/// the arms the shard owns (by their index: the family, then the marks);
/// no table. Once every shard is done, [`sweep`] with `resume` reads them
/// all and writes the outputs, bit for bit those of an unsharded sweep.
pub(crate) fn sweep_shard(s: &Sweep, shard: Shard, observer: &dyn StudyObserver) -> Result<ShardWork, Error> {
    s.config.validate()?;
    let dir = s.out.join("sweep");
    // Every shard checks (the first creates) the folder's record: a shard
    // of another sweep is refused before it computes or writes anything.
    let urdfs = family_urdfs(s)?;
    prepare_shard_folder(&dir, &record(s)?, shard, s.force)?;
    let mut work = ShardWork::default();
    let study = s.family_study(&dir);
    for (k, (name, morphology, _)) in family(s, &dir, urdfs)?.iter().enumerate() {
        if shard.owns(k) {
            let (_, was_stored) = study.arm(name, morphology, observer)?;
            work.owned += 1;
            work.resumed += usize::from(was_stored);
        }
    }
    Ok(work)
}

/// The sweep's record (`sweep/study.json`): the study of every arm, the
/// family's ratios and the marked arms.
fn record(s: &Sweep) -> Result<crate::study::StudyRecord, StoreError> {
    let ratios: Vec<String> = s.ratios.iter().map(|r| format!("{r:?}")).collect();
    let options = [
        ("ratios".to_string(), ratios.join(", ")),
        ("freeing rule".to_string(), rule_text(s.rule)),
    ]
    .into();
    pieces_record("sweep", "arms", &s.config, options, &s.marks)
}
