//! The mechanism study (`pdff mechanism`): the covariance update's centre
//! crossed with its learning rate, beside CMA-ES with per-joint blocks and
//! the fixed-σ control (the cells of [`crate::analysis::covariance`]), on
//! the paper's three arms with both presets, every cell with the same
//! targets and session seeds, into `OUT/mechanism/`. Each (preset, cell,
//! arm) is one stored piece, so the study shards and resumes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::analysis::covariance::{Cell, MechanismRow, conclusion};
use crate::analysis::freeing::{FreeingColumns, FreeingRule, freeing};
use crate::error::{Error, StoreError};
use crate::model::Morphology;
use crate::output::emergence::study_size;
use crate::output::robustness::rule_text;
use crate::output::{mechanism_csv, mechanism_markdown, mechanism_svg, write_result};
use crate::reproduce::cells::{CellPiece, CellStudy, rule_option, run_cells};
use crate::reproduce::engine::RunOptions;
use crate::reproduce::family::StudiedArm;
use crate::reproduce::outcome::Outcome;
use crate::study::{
    ArmRecord, CurveStats, Peak, PresetRecord, Shard, StudyConfig, StudyObserver, StudyRecord,
};

/// What the mechanism study runs and where.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Mechanism {
    /// The arms (the paper's three by default).
    pub arms: Vec<(String, Morphology)>,
    /// Per preset, its name and the study every cell starts from
    /// (targets, sessions per target, seed, the preset's session).
    pub presets: Vec<(String, StudyConfig)>,
    /// The cells (default: [`Cell::all`]).
    pub cells: Vec<Cell>,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The output folder (the study writes `OUT/mechanism/`).
    pub out: PathBuf,
    /// Reuse stored pieces of the same configuration.
    pub resume: bool,
    /// Replace a folder that records another study.
    pub force: bool,
    /// Compute only this shard's pieces and write no table.
    pub shard: Option<Shard>,
}

/// What [`mechanism`] did.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Mechanised {
    /// Per preset, cell and arm, in that order.
    pub rows: Vec<MechanismRow>,
    /// The conclusion, one paragraph per preset.
    pub conclusion: Vec<String>,
    /// `MECHANISM.md` (the figure's path relative to `OUT`).
    pub markdown: String,
    /// Pieces read from the folder instead of computed.
    pub resumed: usize,
}

impl Mechanism {
    /// How many sessions `shard`'s share runs.
    pub fn sessions(&self, shard: Shard) -> usize {
        let per_arm: Vec<usize> = self
            .presets
            .iter()
            .map(|(_, c)| c.targets.len() * c.sessions_per_target)
            .collect();
        let per_preset = self.cells.len() * self.arms.len();
        (0..per_preset * self.presets.len())
            .filter(|&k| shard.owns(k))
            .map(|k| per_arm[k / per_preset])
            .sum()
    }
}

/// Runs the mechanism study, or with [`Mechanism::shard`] one shard's share.
pub fn mechanism(m: &Mechanism, observer: &dyn StudyObserver) -> Result<Outcome<Mechanised>, Error> {
    let options = RunOptions {
        resume: m.resume,
        force: m.force,
        shard: m.shard,
    };
    run_cells(m, options, "mechanism cells", observer)
}

impl CellStudy for Mechanism {
    const LABEL: &'static str = "mechanism";
    type Done = Mechanised;

    fn out(&self) -> &Path {
        &self.out
    }

    fn rule(&self) -> FreeingRule {
        self.rule
    }

    fn pieces(&self) -> Result<Vec<CellPiece>, Error> {
        let mut pieces = Vec::new();
        for (preset, base) in &self.presets {
            for cell in &self.cells {
                for (arm, morphology) in &self.arms {
                    let mut config = base.clone();
                    config.session = cell.session(&base.session, morphology.dofs());
                    pieces.push(CellPiece {
                        file: format!("{preset}-{}-{arm}", cell.key()),
                        arm: arm.clone(),
                        morphology: morphology.clone(),
                        config,
                    });
                }
            }
        }
        Ok(pieces)
    }

    fn record(&self) -> Result<StudyRecord, StoreError> {
        let cells: Vec<String> = self.cells.iter().map(Cell::key).collect();
        let options = BTreeMap::from([("cells".to_string(), cells.join(",")), rule_option(self.rule)]);
        let seed = self.presets.first().map_or(1, |(_, c)| c.seed);
        Ok(StudyRecord::new(
            "mechanism",
            seed,
            options,
            self.presets
                .iter()
                .map(|(name, c)| PresetRecord::new(name, c))
                .collect::<Result<_, _>>()?,
            self.arms
                .iter()
                .map(|(n, m)| ArmRecord::new(n, m))
                .collect::<Result<_, _>>()?,
        ))
    }

    fn finish(
        &self,
        dir: &Path,
        studied: Vec<(CellPiece, StudiedArm)>,
        resumed: usize,
    ) -> Result<Mechanised, Error> {
        let per_preset = self.cells.len() * self.arms.len();
        let rows = studied
            .into_iter()
            .enumerate()
            .map(|(k, (piece, arm))| {
                let (preset, base) = &self.presets[k / per_preset];
                let cell = self.cells[(k % per_preset) / self.arms.len()];
                row(preset, cell, base, &piece, &arm, self.rule)
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let conclusion = conclusion(&rows);
        write_result(&dir.join("mechanism.csv"), &mechanism_csv(&rows)?)?;
        write_result(&dir.join("mechanism.svg"), &mechanism_svg(&rows)?)?;
        let about = study_about(self);
        let markdown = mechanism_markdown(&rows, &conclusion, &about, "mechanism/mechanism.svg");
        write_result(&dir.join("MECHANISM.md"), &markdown)?;
        Ok(Mechanised {
            rows,
            conclusion,
            markdown,
            resumed,
        })
    }
}

/// `Each arm and cell: 20 targets x 10 sessions of 100 updates (seed 1).`
fn study_about(m: &Mechanism) -> String {
    m.presets.first().map_or(String::new(), |(_, c)| {
        format!(
            "Each arm and cell: {}, the same session seeds in every cell; freed: {}.",
            study_size(c),
            rule_text(m.rule)
        )
    })
}

/// One table row from a piece's study.
fn row(
    preset: &str,
    cell: Cell,
    base: &StudyConfig,
    piece: &CellPiece,
    arm: &StudiedArm,
    rule: FreeingRule,
) -> Result<MechanismRow, Error> {
    let joints = freeing(&arm.mean_lambda, rule);
    let stats = CurveStats::of(&arm.mean_lambda)?;
    let largest_share = Peak::largest(&stats.peaks);
    let dimension = piece.morphology.dofs() * base.session.policy.basis.n_basis;
    Ok(MechanismRow::new(
        preset,
        cell,
        cell.rate(dimension, base.session.optimizer.samples),
        &piece.arm,
        FreeingColumns::of(&joints, arm.index_interval),
        largest_share,
        arm.outcome.map_or(f64::NAN, |o| o.reached),
    ))
}
