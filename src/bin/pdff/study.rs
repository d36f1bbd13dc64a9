//! `pdff reproduce` and `pdff paper`: the optimisation study (E1), and the
//! whole paper, into one folder, through [`pdff::reproduce::reproduce`].

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result, bail};
use clap::Args;

use pdff::error::{Error, OptimizerError, ParameterError};
use pdff::model::Note;
use pdff::observer::RerunSink;
use pdff::reproduce::{
    Ablation, Emergence, Extent, Outcome, PAPER_DRAWS, PAPER_SEEDS, Reproduction, Sweep, reproduce,
};
use pdff::sim::Kinematics;
use pdff::study::published;
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, Mode, Preset, SessionResult, Shard, StudyObserver};

use crate::args::{
    LearningOptions, RerunArgs, UrdfOptions, check_threads, load_arms, parse_pair, parse_shard, pick_targets,
};
use crate::live::{finish_live, open_live};

/// `pdff reproduce` and `pdff paper`.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Draws per target of the interaction analysis (pdff paper only).
    #[arg(long, default_value_t = PAPER_DRAWS)]
    pub draws: usize,
    /// Sakoe-Chiba band (in updates) of the DTW alignment of the variance figure
    /// (pdff paper only; default: no band).
    #[arg(long)]
    pub dtw_band: Option<usize>,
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
    /// Output folder.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Worker threads (0: one per core). The results do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// No progress bar, only the summary.
    #[arg(long, short)]
    pub quiet: bool,
    /// With --rerun: the session streamed for every arm and preset, as
    /// TARGET,SESSION (1-based, TARGET among those used) beside the aggregated curves.
    #[arg(long, value_parser = parse_pair, default_value = "1,1")]
    pub rerun_session: [usize; 2],
    /// Continue an interrupted study in --out: read the sessions already stored under
    /// PRESET/sessions/ and compute only the missing ones. The results are the same, bit
    /// for bit, as those of an uninterrupted run.
    #[arg(long)]
    pub resume: bool,
    /// Write into (or resume) a folder whose study.json records another configuration;
    /// its stored sessions of another configuration are recomputed, never reused.
    #[arg(long)]
    pub force: bool,
    /// Leave run times out of summary.json and REPORT.md, so that two runs' outputs can be
    /// compared byte for byte.
    #[arg(long)]
    pub no_timings: bool,
    /// Stop (exit 1) once this many sessions have been computed, as an interruption would;
    /// for testing --resume.
    #[arg(long, hide = true)]
    pub stop_after: Option<usize>,
    /// Stop making progress (sleep) once this many sessions are stored, until killed; for
    /// testing that a killed study resumes.
    #[arg(long, hide = true)]
    pub hang_after: Option<usize>,
    /// Replicate the study over several master seeds: A..B (inclusive) or a,b,c. The first
    /// seed's study is the main one (this folder's files and REPORT.md), the others go to
    /// replication/seed_S/; REPORT.md then says per claim in how many seeds it holds.
    /// Default: --seed alone for reproduce, the 10 seeds from --seed on for paper.
    #[arg(long, value_parser = parse_seeds)]
    pub seeds: Option<Seeds>,
    /// pdff paper: leave out the factorial ablation of the paper-vs-code switches (128 studies).
    #[arg(long)]
    pub no_ablation: bool,
    /// pdff paper: leave out the morphology sweep.
    #[arg(long)]
    pub no_sweep: bool,
    /// pdff paper: leave out "Where PDFF emerges" (the morphology map over link ratio and
    /// number of joints, 72 studies, and the comparison of optimizers on the paper's arms).
    #[arg(long)]
    pub no_map: bool,
    /// Compute only shard I of N of the work (1-based: the sessions whose index is I-1
    /// modulo N, of every seed, and likewise the paper's ablation variants and sweep arms)
    /// into --out, which all shards share; no report. When every shard is done, the same
    /// command with --resume instead of --shard writes the reports, byte for byte those of
    /// an unsharded run (the guide, chapter "Sharded studies and Slurm").
    #[arg(long, value_parser = parse_shard, value_name = "I/N")]
    pub shard: Option<Shard>,
    #[command(flatten)]
    pub learning: LearningOptions,
    #[command(flatten)]
    pub rerun: RerunArgs,
}

/// A list of master seeds (`--seeds`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Seeds(pub Vec<u64>);

/// Parses `A..B` (inclusive, A <= B) or `a,b,c` into seeds.
pub fn parse_seeds(text: &str) -> Result<Seeds, String> {
    let number = |v: &str| {
        v.trim()
            .parse::<u64>()
            .map_err(|_| format!("'{v}' is not a whole number >= 0"))
    };
    let seeds: Vec<u64> = match text.split_once("..") {
        Some((a, b)) => {
            let (a, b) = (number(a)?, number(b)?);
            if a > b || b - a >= pdff::reproduce::MAX_SEEDS as u64 {
                return Err(format!(
                    "'{text}': expected A..B with A <= B and at most {} seeds",
                    pdff::reproduce::MAX_SEEDS
                ));
            }
            (a..=b).collect()
        }
        None => text.split(',').map(number).collect::<Result<_, _>>()?,
    };
    let mut sorted = seeds.clone();
    sorted.sort_unstable();
    sorted.dedup();
    if sorted.len() != seeds.len() || seeds.is_empty() {
        return Err(format!("'{text}': every seed at most once (e.g. 1..10 or 1,4,9)"));
    }
    Ok(Seeds(seeds))
}

/// A progress bar over all sessions of a study, fed from worker threads;
/// sessions read from the study folder count as done. It stops the study
/// after `stop_after` computed sessions.
struct Bar {
    bar: indicatif::ProgressBar,
    computed: AtomicUsize,
    stored: AtomicUsize,
    stop_after: Option<usize>,
    hang_after: Option<usize>,
}

impl StudyObserver for Bar {
    fn session_done(&self, _arm: &str, _result: &SessionResult) {
        self.bar.inc(1);
        let stored = self.stored.fetch_add(1, Ordering::SeqCst) + 1;
        if self.hang_after.is_some_and(|n| stored >= n) {
            loop {
                std::thread::park();
            }
        }
    }

    fn session_resumed(&self, _arm: &str, _result: &SessionResult) {
        self.bar.inc(1);
    }

    fn proceed(&self) -> bool {
        let n = self.computed.fetch_add(1, Ordering::Relaxed);
        self.stop_after.is_none_or(|limit| n < limit)
    }

    fn starting(&self, run: &str, arm: &str) {
        self.bar.set_message(format!("{run}: {arm}"));
    }

    fn notice(&self, message: &str) {
        self.bar.suspend(|| eprintln!("warning: {message}"));
    }
}

/// Runs `pdff reproduce` (`paper` false) or `pdff paper`.
pub fn run(args: &ReproduceArgs, paper: bool) -> Result<()> {
    let targets = pick_targets(args.targets)?;
    check_threads(args.threads)?;
    let extent = if paper {
        Extent::Paper {
            draws: args.draws,
            dtw_band: args.dtw_band,
        }
    } else {
        Extent::Study
    };
    // The draws are checked before any file is read, so that `pdff paper`
    // fails at once.
    extent.validate()?;
    let arms = load_arms(&args.urdf, &args.urdf_options)?;
    let mode = args.learning.dynamics.mode()?;
    let dynamic = matches!(mode, Mode::Dynamic(_));
    for (name, m) in &arms {
        for note in &m.info().notes {
            // Unlimited joints matter in dynamic mode only: there they are a warning.
            if dynamic && matches!(note, Note::UnlimitedRevolute { .. }) {
                eprintln!("warning: {name}: {}", crate::errors::render(note));
            } else if !args.quiet {
                eprintln!("note: {name}: {}", crate::errors::render(note));
            }
        }
    }
    // Dynamic mode runs the paper preset unless told otherwise (one
    // preset is the 1.2 million rollouts of the study).
    let presets: Vec<Preset> = match args.learning.preset {
        Some(p) => vec![p.into()],
        None if dynamic => vec![Preset::Paper],
        None => Preset::ALL.to_vec(),
    };
    let mut r = Reproduction::new(extent, arms, &args.out);
    r.runs = Reproduction::plan(
        &presets,
        &args.learning.switches(),
        |p| args.learning.config(p, Kinematics::Analytic, &mode),
        &targets,
        args.sessions,
        args.seed,
    );
    r.seeds = match &args.seeds {
        Some(Seeds(s)) => s.clone(),
        None if paper => (args.seed..args.seed.saturating_add(PAPER_SEEDS)).collect(),
        None => vec![args.seed],
    };
    r.resume = args.resume;
    r.force = args.force;
    r.timings = !args.no_timings;
    r.shard = args.shard;
    if paper && !args.no_ablation {
        let session = args
            .learning
            .config(Preset::Paper, Kinematics::Analytic, &Mode::Kinematic);
        match Ablation::beside(&r, session, args.seed) {
            Ok(a) => r.ablation = Some(a),
            Err(why) => eprintln!("note: {why}; left out"),
        }
    }
    if paper && !args.no_map && args.learning.optimizer.is_some() {
        bail!(crate::UsageError(
            "pdff paper compares the optimizers itself in \"Where PDFF emerges\": leave out --optimizer, or add --no-map".into()
        ));
    }
    if paper && !(args.no_sweep && args.no_map) {
        // The sweep's and the map's arms are studied alike.
        let family = crate::sweep::SweepOptions::default().study(&args.learning, args.seed)?;
        if !args.no_sweep {
            r.sweep = Some(Sweep::beside(&r, family.clone()));
        }
        if !args.no_map {
            match Emergence::beside(&r, family) {
                Ok(e) => r.emergence = Some(e),
                Err(why) => eprintln!("note: {why}; left out"),
            }
        }
    }
    r.validate()?;
    let [t, s] = args.rerun_session;
    if t > targets.len() || s > args.sessions {
        return Err(ParameterError::new(
            "--rerun-session",
            format!("{t},{s}"),
            "TARGET must be at most --targets and SESSION at most --sessions",
        )
        .into());
    }
    if args.shard.is_some() && args.rerun.rerun != RerunSink::Off {
        bail!(crate::UsageError(
            "--rerun streams the assembled study: give it to the final --resume run, not to a shard".into()
        ));
    }
    let live = open_live(&args.rerun, "study", &args.out.join("study.rrd"))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("cannot start the worker threads")?;
    let total = r.sessions();
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(r.planned_sessions() as u64).with_style(
            indicatif::ProgressStyle::with_template(
                "{msg:28} [{bar:40}] {pos}/{len} sessions, {elapsed_precise} elapsed, ETA {eta}",
            )?
            .progress_chars("=> "),
        )
    };
    let observer = Bar {
        bar: bar.clone(),
        computed: AtomicUsize::new(0),
        stored: AtomicUsize::new(0),
        stop_after: args.stop_after,
        hang_after: args.hang_after,
    };
    let outcome = pool.install(|| reproduce(&r, &observer));
    bar.finish_and_clear();
    let done = match outcome {
        Ok(Outcome::Complete(done)) => done,
        Ok(Outcome::Shard(report)) => {
            let mut parts = vec![format!(
                "{} of {} sessions ({} read from the folder)",
                report.sessions.owned,
                total * r.seeds.len(),
                report.sessions.resumed
            )];
            if let Some(v) = report.variants {
                parts.push(format!(
                    "{} of {} ablation variants ({} read)",
                    v.owned,
                    Ablation::VARIANTS,
                    v.resumed
                ));
            }
            if let (Some(a), Some(s)) = (report.arms, &r.sweep) {
                parts.push(format!(
                    "{} of {} sweep arms ({} read)",
                    a.owned,
                    s.arms(),
                    a.resumed
                ));
            }
            if let (Some(a), Some(e)) = (report.map_arms, &r.emergence) {
                parts.push(format!(
                    "{} of {} map arms ({} read)",
                    a.owned,
                    e.map.arms(),
                    a.resumed
                ));
            }
            println!(
                "shard {}: {} stored in '{}'; when every shard is done, run the same command with \
                 --resume instead of --shard to write the reports",
                report.shard,
                parts.join(", "),
                args.out.display()
            );
            return Ok(());
        }
        Err(Error::Interrupted) => match args.shard {
            Some(shard) => bail!(
                "shard {shard}: stopped after {} computed sessions, as --stop-after asked; run the same \
                 command with --resume to finish the shard",
                args.stop_after.unwrap_or(0)
            ),
            None => bail!(
                "stopped after {} computed sessions, as --stop-after asked; the finished sessions are in '{}': \
                 run the same command with --resume to finish",
                args.stop_after.unwrap_or(0),
                args.out.display()
            ),
        },
        Err(e @ Error::Optimizer(OptimizerError::NoFiniteCost { .. })) if dynamic => {
            return Err(anyhow::Error::from(e).context(
                "the dynamic study failed: every cost of an update is NaN, so the simulation diverged (try --substeps 4 or \
                 --gravity-compensation)",
            ));
        }
        Err(e) => return Err(e.into()),
    };
    let replication = &done.replication;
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
            args.out.display()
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
