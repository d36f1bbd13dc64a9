//! A study made of arm studies under different configurations (the
//! mechanism's cells, the robots' two modes), as one kind of [`Work`]: a
//! piece per (configuration, arm), each studied once and stored as
//! `DIR/arms/FILE.json` with a fingerprint, so that an interrupted or
//! sharded run resumes bit for bit. What differs between such studies
//! (their pieces, record and tables) is a [`CellStudy`].

use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::error::{Error, ParameterError, StoreError};
use crate::model::Morphology;
use crate::reproduce::engine::{self, Group, RunOptions, Tally, Work};
use crate::reproduce::family::{FamilyStudy, StudiedArm};
use crate::reproduce::outcome::{Outcome, ShardReport};
use crate::study::{StudyConfig, StudyObserver, StudyRecord};

/// One piece of a cell study: an arm studied with a configuration.
#[derive(Debug, Clone)]
pub(crate) struct CellPiece {
    /// Its file under `DIR/arms/` (without `.json`): unique per piece.
    pub file: String,
    /// The arm's name (its sessions' seeds): the same in every cell, so
    /// that every cell runs the same seeds.
    pub arm: String,
    /// The arm.
    pub morphology: Morphology,
    /// The study.
    pub config: StudyConfig,
}

/// What one kind of cell study has of its own.
pub(crate) trait CellStudy: Sync {
    /// Its folder under `OUT`, and its name in progress messages.
    const LABEL: &'static str;
    /// Its whole result.
    type Done;
    /// The output folder (the study writes `OUT/LABEL/`).
    fn out(&self) -> &Path;
    /// When a joint counts as freed.
    fn rule(&self) -> FreeingRule;
    /// The pieces, in order, checked (nothing is written before).
    fn pieces(&self) -> Result<Vec<CellPiece>, Error>;
    /// The record its folder keeps.
    fn record(&self) -> Result<StudyRecord, StoreError>;
    /// Its tables, figure and text from every piece's study, into `dir`.
    fn finish(
        &self,
        dir: &Path,
        studied: Vec<(CellPiece, StudiedArm)>,
        resumed: usize,
    ) -> Result<Self::Done, Error>;
}

/// Every cell study runs through the engine alike: a piece per cell and arm.
impl<C: CellStudy> Work for Cells<'_, C> {
    type Setup = Vec<CellPiece>;
    type Piece = StudiedArm;
    type Done = C::Done;

    fn setup(&self) -> Result<Vec<CellPiece>, Error> {
        self.0.rule().validate()?;
        let pieces = self.0.pieces()?;
        for p in &pieces {
            p.config.validate()?;
        }
        Ok(pieces)
    }

    fn folder(&self) -> PathBuf {
        self.0.out().join(C::LABEL)
    }

    fn record(&self, _: &Vec<CellPiece>) -> Result<StudyRecord, StoreError> {
        self.0.record()
    }

    fn groups(&self, pieces: &Vec<CellPiece>) -> Vec<Group> {
        (0..pieces.len()).map(Group::one).collect()
    }

    fn piece(
        &self,
        pieces: &Vec<CellPiece>,
        k: usize,
        resume: bool,
        observer: &dyn StudyObserver,
    ) -> Result<(StudiedArm, bool), Error> {
        let p = pieces
            .get(k)
            .ok_or_else(|| ParameterError::new("piece", k, "is not one of the study's pieces"))?;
        let dir = self.folder();
        let study = FamilyStudy {
            label: C::LABEL,
            config: &p.config,
            rule: self.0.rule(),
            resume,
            dir: &dir,
            outcomes: true,
        };
        study.arm(&p.file, &p.arm, &p.morphology, observer)
    }

    fn assemble(
        &self,
        pieces: Vec<CellPiece>,
        studied: Vec<StudiedArm>,
        tally: &Tally,
        _: &dyn StudyObserver,
    ) -> Result<C::Done, Error> {
        let joined = pieces.into_iter().zip(studied).collect();
        self.0.finish(&self.folder(), joined, tally.resumed())
    }
}

/// The freeing rule as an option of a cell study's record
/// (`rule = "1.5 x 1/n for 5"`).
pub(crate) fn rule_option(rule: FreeingRule) -> (String, String) {
    (
        "rule".to_string(),
        format!("{} x 1/n for {}", rule.margin, rule.hold),
    )
}

/// A cell study as the engine runs it.
struct Cells<'a, C>(&'a C);

/// Runs `study` through the engine as `options` say: the whole study, or
/// one shard's share of its pieces (named `pieces` in the shard's report).
pub(crate) fn run_cells<C: CellStudy>(
    study: &C,
    options: RunOptions,
    pieces: &'static str,
    observer: &dyn StudyObserver,
) -> Result<Outcome<C::Done>, Error> {
    let mut report = ShardReport::new(options.shard);
    let done = report.take(pieces, engine::run(&Cells(study), &options, observer)?);
    Ok(report.outcome(done))
}
