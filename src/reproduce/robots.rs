//! The robots study (`pdff robots`): the example robots and the paper's
//! arms, each studied kinematically and in dynamic mode under its world's
//! gravity with the same targets and session seeds (see
//! [`crate::analysis::robots`]), into `OUT/robots/`. Each (robot, mode) is
//! one stored piece, so the study shards and resumes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::analysis::freeing::FreeingRule;
use crate::analysis::robots::{RobotMode, RobotRow, robots_conclusion};
use crate::error::{Error, StoreError};
use crate::model::Morphology;
use crate::output::emergence::study_size;
use crate::output::robustness::rule_text;
use crate::output::{robots_csv, robots_markdown, robots_svg, write_result};
use crate::reproduce::cells::{CellPiece, CellStudy, rule_option, run_cells};
use crate::reproduce::engine::RunOptions;
use crate::reproduce::family::StudiedArm;
use crate::reproduce::outcome::Outcome;
use crate::study::{ArmRecord, Mode, PresetRecord, Shard, StudyConfig, StudyObserver, StudyRecord};

/// One robot of the study.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct StudiedRobot {
    /// Its name (files, seeds).
    pub name: String,
    /// Its name in tables.
    pub title: String,
    /// Its morphology.
    pub morphology: Morphology,
}

impl StudiedRobot {
    /// A robot of this name, title and morphology.
    pub fn new(name: impl Into<String>, title: impl Into<String>, morphology: Morphology) -> Self {
        Self {
            name: name.into(),
            title: title.into(),
            morphology,
        }
    }
}

/// What the robots study runs and where.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Robots {
    /// The robots.
    pub robots: Vec<StudiedRobot>,
    /// The kinematic study and the dynamic one: the same targets, sessions
    /// and seed, their sessions' modes differing.
    pub kinematic: StudyConfig,
    /// See [`Robots::kinematic`].
    pub dynamic: StudyConfig,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The output folder (the study writes `OUT/robots/`).
    pub out: PathBuf,
    /// Reuse stored pieces of the same configuration.
    pub resume: bool,
    /// Replace a folder that records another study.
    pub force: bool,
    /// Compute only this shard's pieces and write no table.
    pub shard: Option<Shard>,
}

/// What [`robots`] did.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct RobotsStudied {
    /// Per robot, kinematic then dynamic.
    pub rows: Vec<RobotRow>,
    /// The conclusion.
    pub conclusion: String,
    /// `ROBOTS.md` (the figure's path relative to `OUT`).
    pub markdown: String,
    /// Pieces read from the folder instead of computed.
    pub resumed: usize,
}

impl Robots {
    /// How many sessions `shard`'s share runs.
    pub fn sessions(&self, shard: Shard) -> usize {
        let per = self.kinematic.targets.len() * self.kinematic.sessions_per_target;
        (0..2 * self.robots.len()).filter(|&k| shard.owns(k)).count() * per
    }

    fn config(&self, mode: RobotMode) -> &StudyConfig {
        match mode {
            RobotMode::Kinematic => &self.kinematic,
            RobotMode::Dynamic => &self.dynamic,
        }
    }
}

/// Runs the robots study, or with [`Robots::shard`] one shard's share.
pub fn robots(r: &Robots, observer: &dyn StudyObserver) -> Result<Outcome<RobotsStudied>, Error> {
    let options = RunOptions {
        resume: r.resume,
        force: r.force,
        shard: r.shard,
    };
    run_cells(r, options, "robot studies", observer)
}

impl CellStudy for Robots {
    const LABEL: &'static str = "robots";
    type Done = RobotsStudied;

    fn out(&self) -> &Path {
        &self.out
    }

    fn rule(&self) -> FreeingRule {
        self.rule
    }

    fn pieces(&self) -> Result<Vec<CellPiece>, Error> {
        Ok(self
            .robots
            .iter()
            .flat_map(|robot| {
                RobotMode::BOTH.into_iter().map(move |mode| CellPiece {
                    file: format!("{}-{}", robot.name, mode.name()),
                    arm: robot.name.clone(),
                    morphology: robot.morphology.clone(),
                    config: self.config(mode).clone(),
                })
            })
            .collect())
    }

    fn record(&self) -> Result<StudyRecord, StoreError> {
        let options = BTreeMap::from([rule_option(self.rule)]);
        Ok(StudyRecord::new(
            "robots",
            self.kinematic.seed,
            options,
            vec![
                PresetRecord::new("kinematic", &self.kinematic)?,
                PresetRecord::new("dynamic", &self.dynamic)?,
            ],
            self.robots
                .iter()
                .map(|r| ArmRecord::new(&r.name, &r.morphology))
                .collect::<Result<_, _>>()?,
        ))
    }

    fn finish(
        &self,
        dir: &Path,
        studied: Vec<(CellPiece, StudiedArm)>,
        resumed: usize,
    ) -> Result<RobotsStudied, Error> {
        let rows = studied
            .into_iter()
            .enumerate()
            .map(|(k, (piece, arm))| {
                let robot = &self.robots[k / 2];
                let mode = RobotMode::BOTH[k % 2];
                let measures = arm.measures(&piece.morphology, self.rule)?;
                let gravity = match &piece.config.session.mode {
                    Mode::Dynamic(d) => {
                        let [x, y] = d.gravity.in_plane(&piece.morphology);
                        x.hypot(y)
                    }
                    _ => 0.0,
                };
                let outcome = arm.outcome;
                Ok(RobotRow::new(
                    &robot.name,
                    &robot.title,
                    mode,
                    gravity,
                    measures.freeing,
                    measures.sensitivity_correlation,
                    outcome.map_or(f64::NAN, |o| o.reached),
                    outcome.map_or(f64::NAN, |o| o.median_error),
                ))
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let conclusion = robots_conclusion(&rows);
        write_result(&dir.join("robots.csv"), &robots_csv(&rows)?)?;
        write_result(
            &dir.join("robots.svg"),
            &robots_svg(&rows, self.kinematic.session.updates)?,
        )?;
        let about = format!(
            "Each robot and mode: {}, the targets placed in each robot's task frame; freed: {}.",
            study_size(&self.kinematic),
            rule_text(self.rule)
        );
        let markdown = robots_markdown(&rows, &conclusion, &about, "robots/robots.svg");
        write_result(&dir.join("ROBOTS.md"), &markdown)?;
        Ok(RobotsStudied {
            rows,
            conclusion,
            markdown,
            resumed,
        })
    }
}
