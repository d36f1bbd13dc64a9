//! The morphology sweep (`pdff sweep`): the family of six-link arms with
//! lengths proportional to `r^i` (see [`crate::analysis::sweep`]), each
//! generated as a URDF file (`OUT/sweep/urdf/`), loaded like any user's
//! arm, and studied; beside them the paper's arms with the same study.
//! Every finished arm is stored (`OUT/sweep/arms/NAME.json`, with a
//! fingerprint), so an interrupted sweep resumes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::analysis::sweep::{SweepRow, effective_ratio, geometric_lengths, proximodistal_index, ratios};
use crate::error::{Error, ParameterError};
use crate::model::{Morphology, planar_arm_urdf};
use crate::output::figures::sweep_figure;
use crate::output::robustness::{rule_text, sweep_markdown};
use crate::output::{sweep_csv, write_result};
use crate::reproduce::engine::{self, RunOptions};
use crate::reproduce::family::{ArmSource, Family, FamilyArm, FamilyResult};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{Shard, StudyConfig, StudyObserver};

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
    let options = RunOptions {
        resume: s.resume,
        force: s.force,
        shard: s.shard,
    };
    let mut report = ShardReport::new(s.shard);
    let done = report.take("sweep arms", engine::run(s, &options, observer)?);
    Ok(report.outcome(done))
}

/// The sweep's arms: the family's, ratio by ratio, then the marks.
impl Family for Sweep {
    const LABEL: &'static str = "sweep";
    type Done = Swept;

    fn config(&self) -> &StudyConfig {
        &self.config
    }

    fn rule(&self) -> FreeingRule {
        self.rule
    }

    fn out(&self) -> &Path {
        &self.out
    }

    fn family_arms(&self) -> Result<Vec<FamilyArm>, Error> {
        let mut arms = Vec::with_capacity(self.arms());
        for &r in &self.ratios {
            let (name, text) = family_arm(r)?;
            arms.push(FamilyArm {
                name,
                source: ArmSource::Generated(text),
                ratio: r,
                joints: LINKS,
            });
        }
        for (name, m) in &self.marks {
            arms.push(FamilyArm {
                name: name.clone(),
                source: ArmSource::Given(Box::new(m.clone())),
                ratio: effective_ratio(&m.lengths()),
                joints: m.dofs(),
            });
        }
        Ok(arms)
    }

    fn record_options(&self) -> (BTreeMap<String, String>, &[(String, Morphology)]) {
        let ratios: Vec<String> = self.ratios.iter().map(|r| format!("{r:?}")).collect();
        let options = [
            ("ratios".to_string(), ratios.join(", ")),
            ("freeing rule".to_string(), rule_text(self.rule)),
        ]
        .into();
        (options, &self.marks)
    }

    fn finish(&self, dir: &Path, results: Vec<FamilyResult>, resumed: usize) -> Result<Swept, Error> {
        let rows: Vec<SweepRow> = results
            .into_iter()
            .map(|r| {
                let index = proximodistal_index(&r.measures.stats);
                let lengths = r.morphology.lengths();
                SweepRow {
                    arm: r.arm.name,
                    ratio: effective_ratio(&lengths),
                    lengths,
                    rank_correlation: index.rank_correlation,
                    freed: index.freed,
                    shoulder_peak: index.shoulder_peak,
                    order: r.measures.stats.order,
                    paper_arm: matches!(r.arm.source, ArmSource::Given(_)),
                    freeing: r.measures.freeing,
                    sensitivity_correlation: r.measures.sensitivity_correlation,
                }
            })
            .collect();
        write_result(&dir.join("sweep.csv"), &sweep_csv(&rows)?)?;
        let point = |r: &SweepRow| {
            let label = if r.paper_arm { r.arm.clone() } else { String::new() };
            (label, r.ratio, r.rank_correlation, r.shoulder_peak)
        };
        let family: Vec<_> = rows.iter().filter(|r| !r.paper_arm).map(point).collect();
        let marks: Vec<_> = rows.iter().filter(|r| r.paper_arm).map(point).collect();
        write_result(&dir.join("sweep.svg"), &sweep_figure(&family, &marks)?)?;
        let c = &self.config;
        let about = format!(
            "Each arm: {} targets x {} sessions of {} updates (seed {}).",
            c.targets.len(),
            c.sessions_per_target,
            c.session.updates,
            c.seed
        );
        let markdown = sweep_markdown(&rows, &about, &rule_text(self.rule), "sweep/sweep.svg");
        write_result(&dir.join("SWEEP.md"), &markdown)?;
        Ok(Swept {
            rows,
            markdown,
            resumed,
        })
    }
}
