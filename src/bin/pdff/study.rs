//! `pdff reproduce` and `pdff paper`: their flags, translated into the
//! library's [`StudyPlan`] and [`PaperPlan`], run, and their results
//! printed.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::error::{Error, OptimizerError};
use pdff::model::{Morphology, Note};
use pdff::reproduce::plan::{Arms, PaperPlan, StudyPlan, on_threads};
use pdff::reproduce::{PAPER_DRAWS, Reproduced, Reproduction, reproduce};
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, Mode, published};

use crate::args::{
    DynamicsArgs, Notices, NumericArgs, OptimizerArgs, PresetArgs, Progress, RerunArgs, Seeds, StudyArgs,
    UrdfOptions, complete, parse_pair, parse_seeds, session_options,
};
use crate::live::{finish_live, open_live};

/// `pdff reproduce` (and the study of `pdff paper`).
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// The arms' URDF files (each file's stem names the arm; default: the paper's three
    /// arms, built into pdff).
    #[arg(long, num_args = 1..)]
    pub urdf: Vec<PathBuf>,
    #[command(flatten)]
    pub urdf_options: UrdfOptions,
    /// Sessions per target.
    #[arg(long, default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// How many of the paper's 20 targets to use (spread evenly over the list).
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Master seed: every session's seed derives from it, the arm, the target and the session.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Replicate the study over several master seeds: A..B (inclusive) or a,b,c. The first
    /// seed's study is the main one (this folder's files and REPORT.md), the others go to
    /// replication/seed_S/; REPORT.md then says per claim in how many seeds it holds.
    /// Default: --seed alone for reproduce, the 10 seeds from --seed on for paper.
    #[arg(long, value_parser = parse_seeds)]
    pub seeds: Option<Seeds>,
    /// Leave run times out of summary.json and REPORT.md, so that two runs' outputs can be
    /// compared byte for byte.
    #[arg(long)]
    pub no_timings: bool,
    /// With --rerun: the session streamed for every arm and preset, as
    /// TARGET,SESSION (1-based, TARGET among those used) beside the aggregated curves.
    #[arg(long, value_parser = parse_pair, default_value = "1,1")]
    pub rerun_session: [usize; 2],
    #[command(flatten)]
    pub study: StudyArgs,
    #[command(flatten)]
    pub preset: PresetArgs,
    #[command(flatten)]
    pub optimizer: OptimizerArgs,
    #[command(flatten)]
    pub numeric: NumericArgs,
    #[command(flatten)]
    pub dynamics: DynamicsArgs,
    #[command(flatten)]
    pub rerun: RerunArgs,
}

/// `pdff paper`: the study's flags and what the paper runs beside it.
#[derive(Args, Debug)]
pub struct PaperArgs {
    #[command(flatten)]
    pub study: ReproduceArgs,
    /// Draws per target of the interaction analysis (E3).
    #[arg(long, default_value_t = PAPER_DRAWS)]
    pub draws: usize,
    /// Sakoe-Chiba band (in updates) of the DTW alignment of the variance figure
    /// (default: no band).
    #[arg(long)]
    pub dtw_band: Option<usize>,
    /// Leave out the factorial ablation of the paper-vs-code switches (128 studies).
    #[arg(long)]
    pub no_ablation: bool,
    /// Leave out the morphology sweep.
    #[arg(long)]
    pub no_sweep: bool,
    /// Leave out "Where PDFF emerges" (the morphology map over link ratio and number of
    /// joints, 72 studies, and the comparison of optimizers on the paper's arms).
    #[arg(long)]
    pub no_map: bool,
}

impl ReproduceArgs {
    /// The library's plan of the study.
    pub fn plan(&self) -> StudyPlan {
        let mut p = StudyPlan::default();
        p.arms = Arms::files_or_paper(&self.urdf);
        p.loader = self.urdf_options.loader();
        p.session = session_options(
            Some(&self.preset),
            Some(&self.optimizer),
            &self.numeric,
            Some(&self.dynamics),
        );
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.seed = self.seed;
        p.seeds = self.seeds.as_ref().map(|s| s.0.clone());
        p.folder = self.study.folder();
        p.timings = !self.no_timings;
        p.threads = self.study.threads;
        p.stream = Some(self.rerun.stream(self.rerun_session));
        p
    }
}

impl PaperArgs {
    /// The library's plan of the paper.
    pub fn plan(&self) -> PaperPlan {
        let mut p = PaperPlan::default();
        p.study = self.study.plan();
        p.draws = self.draws;
        p.dtw_band = self.dtw_band;
        p.ablation = !self.no_ablation;
        p.sweep = !self.no_sweep;
        p.map = !self.no_map;
        p
    }
}

/// Runs `pdff reproduce`.
pub fn run_reproduce(args: &ReproduceArgs) -> Result<()> {
    let r = args.plan().resolve()?;
    run(args, &r)
}

/// Runs `pdff paper`.
pub fn run_paper(args: &PaperArgs) -> Result<()> {
    let r = args.plan().resolve(&Notices)?;
    run(&args.study, &r)
}

/// Runs the resolved study `r` of `args`, prints its results and streams it.
fn run(args: &ReproduceArgs, r: &Reproduction) -> Result<()> {
    let dynamic = r
        .runs
        .iter()
        .any(|run| matches!(run.config.session.mode, Mode::Dynamic(_)));
    print_notes(&r.arms, dynamic, args.study.quiet);
    let live = open_live(&args.rerun, "study", &args.study.out.join("study.rrd"))?;
    let progress = Progress::new(r.planned_sessions(), args.study.quiet);
    let started = std::time::Instant::now();
    let outcome = on_threads(args.study.threads, || reproduce(r, &progress));
    progress.finish();
    let outcome = match outcome {
        Err(e @ Error::Optimizer(OptimizerError::NoFiniteCost { .. })) if dynamic => {
            return Err(anyhow::Error::from(e).context(
                "the dynamic study failed: every cost of an update is NaN, so the simulation diverged (try --substeps 4 or \
                 --gravity-compensation)",
            ));
        }
        other => other?,
    };
    let Some(done) = complete(outcome, &args.study.out, started) else {
        return Ok(());
    };
    print_study(r, &done);
    // The results are written and printed: only now the stream, whose
    // viewer may be slow or absent.
    if let Some(live) = &live {
        for (_, morphology) in &r.arms {
            for note in live.shape_notes(morphology) {
                eprintln!("rerun: {note}");
            }
        }
        live.stream_study(&done.runs, &r.arms, args.rerun_session)?;
    }
    finish_live(live)
}

/// The loader's notes on every arm; unlimited joints matter in dynamic
/// mode only, where they are warnings.
fn print_notes(arms: &[(String, Morphology)], dynamic: bool, quiet: bool) {
    for (name, m) in arms {
        for note in &m.info().notes {
            if dynamic && matches!(note, Note::UnlimitedRevolute { .. }) {
                eprintln!("warning: {name}: {}", crate::errors::render(note));
            } else if !quiet {
                eprintln!("note: {name}: {}", crate::errors::render(note));
            }
        }
    }
}

/// What the study found, per preset and arm, and over the seeds.
fn print_study(r: &Reproduction, done: &Reproduced) {
    let total = r.sessions();
    if let (n @ 1.., first) = &done.discarded {
        eprintln!(
            "warning: {n} stored sessions could not be used and were computed again (the first: {})",
            first.as_deref().unwrap_or("?")
        );
    }
    if done.resumed > 0 {
        println!(
            "{} of {total} sessions were read from '{}'",
            done.resumed,
            r.out.display()
        );
    }
    if let Some(a) = &done.analyses {
        for (name, i) in &a.interactions {
            println!("E3 {name:<16} median {:.3}", i.median);
        }
    }
    for run in &done.runs {
        match run.seconds {
            Some(t) => println!("preset {} ({t:.2} s):", run.label),
            None => println!("preset {}:", run.label),
        }
        for st in &run.studies {
            let s = &st.summary;
            let peaks: Vec<String> = s
                .peaks
                .iter()
                .map(|p| format!("j{} {:.2}@{}", p.joint, p.value, p.update))
                .collect();
            let published = published::e1(&st.name)
                .map(|p| format!(" (published {:?})", p.order))
                .unwrap_or_default();
            println!(
                "  {:<16} peaks {}  order {:?}{published}  total peak {:.2}@{}  mean error {:.4}",
                st.name,
                peaks.join(" "),
                s.order,
                s.total_peak.1,
                s.total_peak.0,
                s.final_error_mean
            );
            if let Mode::Dynamic(d) = &run.config.session.mode {
                println!(
                    "  {:<16} gravity ({}) in its plane: {:?} m/s²",
                    st.name,
                    d.gravity.name(),
                    st.gravity
                );
            }
            if s.non_finite > 0 {
                println!(
                    "  warning: {} rollouts of {} had a NaN or infinite cost and got weight 0",
                    s.non_finite, st.name
                );
            }
            if s.saturated_sessions > 0.0 {
                println!(
                    "  warning: in {:.0}% of the sessions of {} the learned movement saturates the torque (mean {:.1} (step, joint) pairs at <limit effort>)",
                    100.0 * s.saturated_sessions,
                    st.name,
                    s.saturated_mean
                );
            }
        }
    }
    let replication = &done.replication;
    if replication.seeds.len() > 1 {
        println!("replication over {} seeds:", replication.seeds.len());
        for c in &replication.claims {
            println!(
                "  {:<55} {:<28} {:>2} of {} ({})",
                c.claim.describe(),
                c.preset.as_deref().unwrap_or("-"),
                c.holds,
                c.seeds,
                c.verdict()
            );
        }
    }
    let first = &r.runs[0].config.session;
    let computed_rollouts = (total - done.resumed) * first.updates * (first.optimizer.samples + 1);
    println!(
        "{total} sessions ({computed_rollouts} rollouts computed) in {:.2} s; wrote {}",
        done.seconds,
        done.report.display()
    );
}
