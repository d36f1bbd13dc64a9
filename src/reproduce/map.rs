//! The morphology map (`pdff map`): planar arms over two parameters, the
//! link-length ratio `r` (lengths proportional to `r^i`, total length 1)
//! and the number of joints, each generated as a URDF file
//! (`OUT/map/urdf/`), loaded like any user's arm and studied; per cell the
//! freeing index with its interval, the shoulder's share and the rank
//! correlation of sensitivity and freeing. Every finished arm is stored
//! (`OUT/map/arms/NAME.json`, with a fingerprint), so an interrupted map
//! resumes, and `--shard I/N` splits it over machines.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::analysis::mechanism::{PooledCorrelation, pooled_correlation};
use crate::analysis::sweep::{MapRow, RatioClass, geometric_lengths, ratios};
use crate::error::{Error, ParameterError};
use crate::model::{Morphology, planar_arm_urdf};
use crate::output::emergence::{map_markdown, study_about};
use crate::output::figures::{MapCell, map_figure};
use crate::output::map_csv;
use crate::output::robustness::rule_text;
use crate::output::write_result;
use crate::reproduce::engine::{self, RunOptions};
use crate::reproduce::family::{ArmSource, Family, FamilyArm, FamilyResult};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{Shard, StudyConfig, StudyObserver, session_seed};

/// The most joints an arm of the map may have.
pub const MAX_JOINTS: usize = 20;

/// What to map and where.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Map {
    /// The link ratios `r` (the columns).
    pub ratios: Vec<f64>,
    /// The numbers of joints (the rows).
    pub joints: Vec<usize>,
    /// The study of every arm.
    pub config: StudyConfig,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The output folder (the map writes `OUT/map/`).
    pub out: PathBuf,
    /// Reuse stored arms of the same configuration.
    pub resume: bool,
    /// Write into a folder whose `study.json` records another map (whose
    /// arms are then computed again); without it such a folder is refused.
    pub force: bool,
    /// Study only this shard's arms (by index, row by row) and write no
    /// table; `None`: the whole map.
    pub shard: Option<Shard>,
}

impl Map {
    /// The default smallest ratio.
    pub const FROM: f64 = 0.5;
    /// The default largest ratio.
    pub const TO: f64 = 2.0;
    /// The default number of ratios (evenly spaced in `log r`).
    pub const STEPS: usize = 9;
    /// The default numbers of joints: 3 to 10.
    pub const JOINTS: std::ops::RangeInclusive<usize> = 3..=10;

    /// The default map (`r` from 0.5 to 2 in 9 steps, 3 to 10 joints),
    /// every arm studied with `config`, into `out/map/`; not resumed, not
    /// sharded, the default freeing rule.
    pub fn new(config: StudyConfig, out: impl Into<PathBuf>) -> Self {
        Self {
            ratios: ratios(Self::FROM, Self::TO, Self::STEPS).unwrap_or_default(),
            joints: Self::JOINTS.collect(),
            config,
            rule: FreeingRule::default(),
            out: out.into(),
            resume: false,
            force: false,
            shard: None,
        }
    }

    /// `n` ratios from `from` to `to`, evenly spaced in `log r`.
    pub fn with_ratios(mut self, from: f64, to: f64, n: usize) -> Result<Self, ParameterError> {
        self.ratios = ratios(from, to, n)?;
        Ok(self)
    }

    /// The numbers of joints `from..=to` (2 to [`MAX_JOINTS`]).
    pub fn with_joints(mut self, from: usize, to: usize) -> Result<Self, ParameterError> {
        if from < 2 || to < from || to > MAX_JOINTS {
            return Err(ParameterError::new(
                "joints",
                format!("{from}..{to}"),
                "need 2 <= from <= to <= 20 joints",
            ));
        }
        self.joints = (from..=to).collect();
        Ok(self)
    }

    /// How many arms the map studies.
    pub fn arms(&self) -> usize {
        self.ratios.len() * self.joints.len()
    }

    /// How many sessions `shard`'s share of the map runs, for progress bars.
    pub fn sessions(&self, shard: Shard) -> usize {
        shard.share(self.arms()) * self.config.targets.len() * self.config.sessions_per_target
    }
}

/// What [`map`] did.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Mapped {
    /// Every cell, row by row (joints), ratio by ratio.
    pub rows: Vec<MapRow>,
    /// The sensitivity-freeing correlation pooled over the cells.
    pub pooled: PooledCorrelation,
    /// Its section of `REPORT.md` (`MAP.md` with the figure's path
    /// relative to `OUT`).
    pub markdown: String,
    /// Arms read from the folder instead of computed.
    pub resumed: usize,
}

/// Runs the map (see the module documentation), or with [`Map::shard`]
/// one shard's share of its arms.
pub fn map(m: &Map, observer: &dyn StudyObserver) -> Result<Outcome<Mapped>, Error> {
    let options = RunOptions {
        resume: m.resume,
        force: m.force,
        shard: m.shard,
    };
    let mut report = ShardReport::new(m.shard);
    let done = report.take("map arms", engine::run(m, &options, observer)?);
    Ok(report.outcome(done))
}

/// The map's arms, row by row (joints), ratio by ratio.
impl Family for Map {
    const LABEL: &'static str = "map";
    type Done = Mapped;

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
        for &n in &self.joints {
            for &r in &self.ratios {
                let name = format!("r_{r:.2}_j{n}");
                let text = planar_arm_urdf(&name, &geometric_lengths(r, n)?);
                arms.push(FamilyArm {
                    name,
                    source: ArmSource::Generated(text),
                    ratio: r,
                    joints: n,
                });
            }
        }
        Ok(arms)
    }

    fn record_options(&self) -> (BTreeMap<String, String>, &[(String, Morphology)]) {
        let ratios: Vec<String> = self.ratios.iter().map(|r| format!("{r:?}")).collect();
        let joints: Vec<String> = self.joints.iter().map(usize::to_string).collect();
        let options = [
            ("ratios".to_string(), ratios.join(", ")),
            ("joints".to_string(), joints.join(", ")),
            ("freeing rule".to_string(), rule_text(self.rule)),
        ]
        .into();
        (options, &[])
    }

    fn finish(&self, dir: &Path, results: Vec<FamilyResult>, resumed: usize) -> Result<Mapped, Error> {
        let rows: Vec<MapRow> = results
            .into_iter()
            .map(|r| MapRow {
                arm: r.arm.name,
                ratio: r.arm.ratio,
                joints: r.arm.joints,
                shoulder_peak: r.measures.stats.peaks.first().map_or(f64::NAN, |p| p.value),
                order: r.measures.stats.order,
                freeing: r.measures.freeing,
                index_defined: r.studied.index_defined,
                sensitivity_correlation: r.measures.sensitivity_correlation,
            })
            .collect();
        let pool = |label: &str, class: Option<RatioClass>| -> Result<PooledCorrelation, Error> {
            let correlations: Vec<f64> = rows
                .iter()
                .filter(|r| class.is_none_or(|c| RatioClass::of(r.ratio) == c))
                .map(|r| r.sensitivity_correlation)
                .collect();
            Ok(pooled_correlation(
                &correlations,
                1000,
                session_seed(self.config.seed, label, 0, 0),
            )?)
        };
        let pooled = pool("map", None)?;
        let by_ratio = RatioClass::ALL
            .into_iter()
            .map(|c| Ok((c, pool(c.label(), Some(c))?)))
            .collect::<Result<Vec<_>, Error>>()?;
        write_result(&dir.join("map.csv"), &map_csv(&rows)?)?;
        let cells: Vec<MapCell> = rows
            .iter()
            .map(|r| MapCell {
                ratio: r.ratio,
                joints: r.joints,
                index: r.freeing.index,
                interval: r.freeing.interval,
                shoulder_peak: r.shoulder_peak,
                freed: r.freeing.freed,
            })
            .collect();
        write_result(&dir.join("map.svg"), &map_figure(&cells)?)?;
        let about = study_about(&self.config, self.rule);
        // MAP.md sits beside its figure; the report, one folder up.
        write_result(
            &dir.join("MAP.md"),
            &map_markdown(&rows, &pooled, &by_ratio, &about, "map.svg"),
        )?;
        let markdown = map_markdown(&rows, &pooled, &by_ratio, &about, "map/map.svg");
        Ok(Mapped {
            rows,
            pooled,
            markdown,
            resumed,
        })
    }
}
