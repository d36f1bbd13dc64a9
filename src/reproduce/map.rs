//! The morphology map (`pdff map`): planar arms over two parameters, the
//! link-length ratio `r` (lengths proportional to `r^i`, total length 1)
//! and the number of joints, each generated as a URDF file
//! (`OUT/map/urdf/`), loaded like any user's arm and studied; per cell the
//! freeing index with its interval, the shoulder's share and the rank
//! correlation of sensitivity and freeing. Every finished arm is stored
//! (`OUT/map/arms/NAME.json`, with a fingerprint), so an interrupted map
//! resumes, and `--shard I/N` splits it over machines.

use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::analysis::mechanism::{PooledCorrelation, pooled_correlation};
use crate::analysis::sweep::{RatioClass, geometric_lengths, ratios};
use crate::error::{Error, ParameterError, StoreError};
use crate::model::planar_arm_urdf;
use crate::output::emergence::{MapRow, map_markdown, study_about};
use crate::output::figures::{MapCell, map_figure};
use crate::output::map_csv;
use crate::output::robustness::rule_text;
use crate::output::write_result;
use crate::reproduce::family::{FamilyStudy, generated_arm};
use crate::reproduce::folder::{pieces_record, prepare_folder, prepare_shard_folder};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{Shard, ShardWork, StudyConfig, StudyObserver, session_seed};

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

    fn family_study<'a>(&'a self, dir: &'a Path) -> FamilyStudy<'a> {
        FamilyStudy {
            label: "map",
            config: &self.config,
            rule: self.rule,
            resume: self.resume,
            dir,
        }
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

/// The map's arms: name, ratio, joints and URDF text, row by row.
fn grid(m: &Map) -> Result<Vec<(String, f64, usize, String)>, Error> {
    let mut arms = Vec::with_capacity(m.arms());
    for &n in &m.joints {
        for &r in &m.ratios {
            let name = format!("r_{r:.2}_j{n}");
            let text = planar_arm_urdf(&name, &geometric_lengths(r, n)?);
            arms.push((name, r, n, text));
        }
    }
    Ok(arms)
}

/// Runs the map (see the module documentation), or with [`Map::shard`]
/// one shard's share of its arms.
pub fn map(m: &Map, observer: &dyn StudyObserver) -> Result<Outcome<Mapped>, Error> {
    match m.shard {
        Some(shard) => Ok(Outcome::Shard(ShardReport {
            shard,
            arms: Some(map_shard(m, shard, observer)?),
            ..ShardReport::new(shard)
        })),
        None => map_all(m, observer).map(Outcome::Complete),
    }
}

/// The whole map: every cell, the table, the heat map and `MAP.md`.
pub(crate) fn map_all(m: &Map, observer: &dyn StudyObserver) -> Result<Mapped, Error> {
    m.config.validate()?;
    m.rule.validate()?;
    let dir = m.out.join("map");
    // The grid is generated (and any impossible cell refused) before the
    // folder is touched.
    let grid = grid(m)?;
    prepare_folder(&dir, &record(m)?, m.resume, m.force, observer)?;
    let study = m.family_study(&dir);
    let mut rows = Vec::with_capacity(m.arms());
    let mut resumed = 0;
    for (name, ratio, joints, text) in grid {
        let morphology = generated_arm(&dir, &name, &text)?;
        let (arm, was_stored) = study.arm(&name, &morphology, observer)?;
        resumed += usize::from(was_stored);
        let measures = arm.measures(&morphology, m.rule)?;
        rows.push(MapRow {
            arm: name,
            ratio,
            joints,
            shoulder_peak: measures.stats.peaks.first().map_or(f64::NAN, |p| p.value),
            order: measures.stats.order,
            freeing: measures.freeing,
            index_defined: arm.index_defined,
            sensitivity_correlation: measures.sensitivity_correlation,
        });
    }
    let pool = |label: &str, class: Option<RatioClass>| -> Result<PooledCorrelation, Error> {
        let correlations: Vec<f64> = rows
            .iter()
            .filter(|r| class.is_none_or(|c| RatioClass::of(r.ratio) == c))
            .map(|r| r.sensitivity_correlation)
            .collect();
        Ok(pooled_correlation(
            &correlations,
            1000,
            session_seed(m.config.seed, label, 0, 0),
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
    let about = study_about(&m.config, m.rule);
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

/// Shard `shard` of the map: studies (or, resuming, reads) and stores the
/// arms it owns (by index, row by row); no table. Once every shard is done,
/// [`map`] with `resume` reads them all and writes the outputs, bit for bit
/// those of an unsharded map.
pub(crate) fn map_shard(m: &Map, shard: Shard, observer: &dyn StudyObserver) -> Result<ShardWork, Error> {
    m.config.validate()?;
    m.rule.validate()?;
    let dir = m.out.join("map");
    let grid = grid(m)?;
    prepare_shard_folder(&dir, &record(m)?, shard, m.force)?;
    let study = m.family_study(&dir);
    let mut work = ShardWork::default();
    for (k, (name, _, _, text)) in grid.into_iter().enumerate() {
        if shard.owns(k) {
            let morphology = generated_arm(&dir, &name, &text)?;
            let (_, was_stored) = study.arm(&name, &morphology, observer)?;
            work.owned += 1;
            work.resumed += usize::from(was_stored);
        }
    }
    Ok(work)
}

/// The map's record (`map/study.json`): the study of every arm, the grid
/// and the freeing rule.
fn record(m: &Map) -> Result<crate::study::StudyRecord, StoreError> {
    let ratios: Vec<String> = m.ratios.iter().map(|r| format!("{r:?}")).collect();
    let joints: Vec<String> = m.joints.iter().map(usize::to_string).collect();
    let options = [
        ("ratios".to_string(), ratios.join(", ")),
        ("joints".to_string(), joints.join(", ")),
        ("freeing rule".to_string(), rule_text(m.rule)),
    ]
    .into();
    pieces_record("map", "arms", &m.config, options, &[])
}
