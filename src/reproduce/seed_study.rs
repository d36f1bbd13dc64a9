//! One seed's optimisation study (E1) into one folder, as a [`Work`] of
//! the engine: its pieces are the sessions of every run (preset) and arm,
//! in order, each stored as it finishes under `RUN/sessions/`; assembled,
//! they make the curves, sessions, figures, `summary.json` and `REPORT.md`
//! of the folder (with the paper's extent, E2, E3 and the remaining
//! figures too).

use std::path::PathBuf;

use crate::analysis::{Analyses, against_authors, joint_variance, learned_movements, pibb_illustration};
use crate::error::{Error, StoreError};
use crate::output::markdown::{task_intro, variance_intro};
use crate::output::robustness::authors_markdown;
use crate::output::{
    dynamic_comparison_markdown, report_markdown, summary_json, write_analyses, write_pibb, write_result,
    write_run, write_task, write_variance,
};
use crate::reproduce::engine::{Group, Tally, Work};
use crate::reproduce::run::{Extent, Reproduced, Reproduction};
use crate::sim::Arm;
use crate::study::{
    ArmStudy, Job, PresetRun, SessionFiles, SessionResult, StudyObserver, StudyRecord, stored_or_computed,
    study_fingerprint,
};

/// The PI^BB illustration's `lambda_init` (the paper gives none; see the
/// guide's choices).
const ILLUSTRATION_LAMBDA_INIT: f64 = 4.0;
/// The PI^BB illustration's number of updates.
const ILLUSTRATION_UPDATES: usize = 15;

/// One seed's study: a [`Reproduction`] with one seed, into its `out`.
pub(crate) struct SeedStudy<'a> {
    pub r: &'a Reproduction,
}

/// What every session of one (run, arm) shares.
pub(crate) struct ArmRun {
    run: usize,
    arm: usize,
    kinematic: Arm,
    fingerprint: u64,
    jobs: Vec<Job>,
    /// The index of its first session among all the study's.
    first: usize,
}

/// The sessions' common parts, per (run, arm), and each run's folder of
/// sessions.
pub(crate) struct Setup {
    arms: Vec<ArmRun>,
    sessions: Vec<PathBuf>,
}

impl Setup {
    /// The (run, arm) of session `k` and its job.
    fn locate(&self, k: usize) -> Option<(&ArmRun, Job)> {
        let i = self.arms.partition_point(|a| a.first <= k).checked_sub(1)?;
        let a = &self.arms[i];
        a.jobs.get(k - a.first).map(|&job| (a, job))
    }
}

impl Work for SeedStudy<'_> {
    type Setup = Setup;
    type Piece = SessionResult;
    type Done = Reproduced;

    fn setup(&self) -> Result<Setup, Error> {
        let r = self.r;
        r.validate()?;
        let mut arms = Vec::new();
        let mut first = 0;
        for (run, plan) in r.runs.iter().enumerate() {
            for (arm, (name, morphology)) in r.arms.iter().enumerate() {
                let jobs = plan.config.jobs();
                let n = jobs.len();
                arms.push(ArmRun {
                    run,
                    arm,
                    // One kinematic arm for all the sessions (each would build its own).
                    kinematic: Arm::new(morphology)?,
                    fingerprint: study_fingerprint(&plan.config, name, morphology)?,
                    jobs,
                    first,
                });
                first += n;
            }
        }
        let sessions = r
            .runs
            .iter()
            .map(|plan| r.out.join(&plan.label).join("sessions"))
            .collect();
        Ok(Setup { arms, sessions })
    }

    fn folder(&self) -> PathBuf {
        self.r.out.clone()
    }

    fn record(&self, _: &Setup) -> Result<StudyRecord, StoreError> {
        self.r.record()
    }

    fn groups(&self, setup: &Setup) -> Vec<Group> {
        setup
            .arms
            .iter()
            .map(|a| Group {
                label: Some((self.r.runs[a.run].label.clone(), self.r.arms[a.arm].0.clone())),
                pieces: a.first..a.first + a.jobs.len(),
            })
            .collect()
    }

    fn piece(
        &self,
        setup: &Setup,
        k: usize,
        resume: bool,
        observer: &dyn StudyObserver,
    ) -> Result<(SessionResult, bool), Error> {
        let (a, job) = setup.locate(k).ok_or_else(|| {
            crate::error::ParameterError::new("session", k, "is not one of the study's sessions")
        })?;
        let r = self.r;
        let files = SessionFiles::new(&setup.sessions[a.run], resume);
        stored_or_computed(
            &a.kinematic,
            &r.arms[a.arm].0,
            &r.runs[a.run].config,
            Some((&files, a.fingerprint)),
            job,
            observer,
        )
    }

    fn assemble(
        &self,
        setup: Setup,
        pieces: Vec<SessionResult>,
        tally: &Tally,
        _: &dyn StudyObserver,
    ) -> Result<Reproduced, Error> {
        let r = self.r;
        let mut pieces = pieces.into_iter();
        let mut runs: Vec<PresetRun> = Vec::with_capacity(r.runs.len());
        let (mut seconds, mut resumed_total) = (0.0, 0);
        for (g, a) in setup.arms.iter().enumerate() {
            let plan = &r.runs[a.run];
            if runs.len() == a.run {
                runs.push(PresetRun {
                    label: plan.label.clone(),
                    switches: plan.switches.clone(),
                    config: plan.config.clone(),
                    studies: Vec::with_capacity(r.arms.len()),
                    seconds: r.timings.then_some(0.0),
                    resumed: 0,
                    kinematic_twin: plan.kinematic_twin,
                });
            }
            let run = &mut runs[a.run];
            let sessions: Vec<SessionResult> = pieces.by_ref().take(a.jobs.len()).collect();
            let resumed = tally.stored[a.first..a.first + a.jobs.len()]
                .iter()
                .filter(|s| **s)
                .count();
            let (name, morphology) = &r.arms[a.arm];
            run.studies
                .push(ArmStudy::of_sessions(morphology, name, &plan.config, sessions)?);
            run.resumed += resumed;
            resumed_total += resumed;
            let t = tally.seconds.get(g).copied().unwrap_or(0.0);
            seconds += t;
            if let Some(s) = &mut run.seconds {
                *s += t;
            }
        }
        let mut figures = Vec::with_capacity(runs.len());
        for run in &runs {
            figures.push(write_run(&r.out.join(&run.label), run)?);
        }
        write_result(&r.out.join("summary.json"), &summary_json(&runs)?)?;
        let mut report = report_markdown(&runs, &figures);
        let authors = against_authors(&runs)?;
        if !authors.is_empty() {
            report.push('\n');
            report.push_str(&authors_markdown(&authors));
        }
        if runs.iter().any(|run| run.kinematic_twin.is_some()) {
            report.push('\n');
            report.push_str(&dynamic_comparison_markdown(&runs));
        }
        let analyses = match r.extent {
            Extent::Study => None,
            Extent::Paper { draws, dtw_band } => {
                let a = Analyses::default()
                    .with_kinematics(r.kinematics())
                    .with_sensitivity(&r.arms)?
                    .with_interactions(&r.arms, draws, r.seed())?;
                report.push('\n');
                report.push_str(&write_analyses(&r.out, &a)?);
                report.push_str(&paper_figures(r, &runs, dtw_band)?);
                Some(a)
            }
        };
        let path = r.out.join("REPORT.md");
        write_result(&path, &report)?;
        Ok(Reproduced {
            runs,
            analyses,
            resumed: resumed_total,
            discarded: (tally.discarded, tally.first_discarded.clone()),
            seconds,
            report: path,
            report_text: report,
            replication: Default::default(),
            ablation: None,
            sweep: None,
            emergence: None,
        })
    }
}

/// The paper's remaining figures for every run: the variance of the human
/// arm's shoulder (if a `human` arm is in the run), the learned movements
/// to (0, 0.85) x reach of every arm, and the PI^BB illustration. Returns
/// their Markdown.
fn paper_figures(r: &Reproduction, runs: &[PresetRun], dtw_band: Option<usize>) -> Result<String, Error> {
    let mut md = variance_intro();
    for run in runs {
        let Some(human) = run.studies.iter().find(|s| s.name == "human") else {
            continue;
        };
        if let Some(v) = joint_variance(human, 0, dtw_band) {
            md.push_str(&write_variance(&r.out, &run.label, "human", &v)?);
        }
    }
    md.push_str(&task_intro());
    for run in runs {
        let movements = learned_movements(&r.arms, &run.config.session, r.seed())?;
        md.push_str(&write_task(&r.out, &run.label, &movements)?);
    }
    let (first, history) = pibb_illustration(ILLUSTRATION_LAMBDA_INIT, ILLUSTRATION_UPDATES, r.seed())?;
    md.push_str(&write_pibb(&r.out, &first, &history)?);
    Ok(md)
}
