//! The flags several commands share, in groups, and what a command does
//! with the library's answers that is only the command line's: a progress
//! bar, the shard's summary line, warnings on standard error.
//!
//! * `session.rs`: the preset, optimizer, numeric and dynamic-mode flags,
//!   translated into the library's `SessionOptions`;
//! * `urdf.rs`: the flags of the URDF loader.

mod session;
mod urdf;

use std::path::{Path, PathBuf};

use clap::Args;

use pdff::observer::RerunSink;
use pdff::reproduce::plan::{Folder, StreamPlan};
use pdff::reproduce::{Outcome, ShardReport};
use pdff::study::{SessionResult, Shard, StudyObserver};

pub use session::{DynamicsArgs, GravityArg, NumericArgs, OptimizerArgs, PresetArgs, session_options};
pub use urdf::UrdfOptions;

/// The flags of every study that keeps its pieces in a folder: where, what
/// may be done with it, which share of the study, on how many threads, how
/// quietly.
#[derive(Args, Debug, Clone)]
pub struct StudyArgs {
    /// Output folder.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Continue an interrupted study in --out: read the pieces already stored there
    /// (sessions, variants, arms of the same configuration) and compute only the missing
    /// ones. The results are the same, bit for bit, as those of an uninterrupted run.
    #[arg(long)]
    pub resume: bool,
    /// Write into (or resume) a folder whose study.json records another configuration;
    /// its stored pieces of another configuration are recomputed, never reused.
    #[arg(long)]
    pub force: bool,
    /// Compute only shard I of N of the work (1-based: the pieces whose index is I-1
    /// modulo N) into --out, which all shards share; no report. When every shard is done,
    /// the same command with --resume instead of --shard writes the reports, byte for byte
    /// those of an unsharded run (the guide, chapter "Sharded studies and Slurm").
    #[arg(long, value_parser = parse_shard, value_name = "I/N")]
    pub shard: Option<Shard>,
    /// Worker threads (0: one per core). The results do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// No progress bar, only the summary.
    #[arg(long, short)]
    pub quiet: bool,
}

impl StudyArgs {
    /// The library's folder options.
    pub fn folder(&self) -> Folder {
        let mut f = Folder::new(&self.out);
        f.resume = self.resume;
        f.force = self.force;
        f.shard = self.shard;
        f
    }
}

/// Live streaming to the rerun viewer, shared by the learning commands.
#[derive(Args, Debug, Clone)]
pub struct RerunArgs {
    /// Stream to the rerun viewer (learning, or the simulated motion): off, spawn
    /// (start a viewer; without a viewer of the same version on PATH, save an .rrd file
    /// instead), connect[=URL] (a running viewer), or save=PATH.rrd.
    #[arg(long, default_value = "off", value_name = "SINK")]
    pub rerun: RerunSink,
    /// Seconds a viewer (spawn, connect) gets at the end to connect and take the whole
    /// recording; after that it is saved to an .rrd file instead, with a warning.
    #[arg(long, default_value_t = 5.0, value_name = "SECONDS")]
    pub rerun_timeout: f64,
}

impl RerunArgs {
    /// The library's stream of session `session` (1-based target and
    /// session), or none.
    pub fn stream(&self, session: [usize; 2]) -> StreamPlan {
        let mut s = StreamPlan::new(self.rerun.clone());
        s.session = session;
        s.timeout = self.rerun_timeout;
        s
    }
}

/// Parses `--shard I/N` (shard I of N, 1-based).
pub fn parse_shard(text: &str) -> Result<Shard, String> {
    text.parse()
        .map_err(|e: pdff::error::ParameterError| e.to_string())
}

/// Parses `x,y` into a point of two finite numbers.
pub fn parse_point(text: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [x, y] = parts.as_slice() else {
        return Err(format!("expected two numbers x,y (e.g. 0,0.85), got '{text}'"));
    };
    let parse = |v: &str| -> Result<f64, String> {
        let n: f64 = v.parse().map_err(|_| format!("'{v}' is not a number"))?;
        if n.is_finite() {
            Ok(n)
        } else {
            Err(format!("'{v}' is not a finite number"))
        }
    };
    Ok([parse(x)?, parse(y)?])
}

/// Parses `a,b` into two positive integers.
pub fn parse_pair(text: &str) -> Result<[usize; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let parse = |v: &str| match v.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("'{v}' is not a whole number >= 1")),
    };
    match parts.as_slice() {
        [a, b] => Ok([parse(a)?, parse(b)?]),
        _ => Err(format!(
            "expected two numbers TARGET,SESSION (e.g. 1,1), got '{text}'"
        )),
    }
}

/// A list of master seeds (`--seeds`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Seeds(pub Vec<u64>);

/// Parses `A..B` (inclusive, A <= B) or `a,b,c` into master seeds.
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

/// The progress of a study on standard error: a bar over its sessions
/// (hidden with --quiet or when standard error is not a terminal), and its
/// notices as warnings. When standard error is a file (a cluster job's
/// log), a study of at least [`LOGGED_STUDY`] sessions prints a line at
/// every tenth of them instead of the bar.
pub struct Progress {
    bar: indicatif::ProgressBar,
    /// Sessions between two log lines, when they are logged.
    every: Option<u64>,
    done: std::sync::atomic::AtomicU64,
    total: u64,
    started: std::time::Instant,
}

/// The smallest study whose progress is logged as lines when standard
/// error is not a terminal.
pub const LOGGED_STUDY: usize = 500;

impl Progress {
    /// A bar over `sessions` sessions; none with `quiet`.
    pub fn new(sessions: usize, quiet: bool) -> Self {
        use std::io::IsTerminal as _;
        let logged = !quiet && sessions >= LOGGED_STUDY && !std::io::stderr().is_terminal();
        Self {
            bar: Self::bar(sessions, quiet),
            every: logged.then(|| (sessions as u64).div_ceil(10)),
            done: std::sync::atomic::AtomicU64::new(0),
            total: sessions as u64,
            started: std::time::Instant::now(),
        }
    }

    /// One more session done (computed or read): the bar moves, and a log
    /// line is printed at every tenth.
    fn advance(&self) {
        self.bar.inc(1);
        if let Some(every) = self.every {
            let done = self.done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            if done.is_multiple_of(every) || done == self.total {
                eprintln!(
                    "progress: {done} of {} sessions, {:.0} s elapsed",
                    self.total,
                    self.started.elapsed().as_secs_f64()
                );
            }
        }
    }

    fn bar(sessions: usize, quiet: bool) -> indicatif::ProgressBar {
        if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            let style = indicatif::ProgressStyle::with_template(
                "{msg:28} [{bar:40}] {pos}/{len} sessions, {elapsed_precise} elapsed, ETA {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> ");
            indicatif::ProgressBar::new(sessions as u64).with_style(style)
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl StudyObserver for Progress {
    fn session_done(&self, _arm: &str, _result: &SessionResult) {
        self.advance();
    }

    fn session_resumed(&self, _arm: &str, _result: &SessionResult) {
        self.advance();
    }

    fn starting(&self, run: &str, arm: &str) {
        self.bar.set_message(format!("{run}: {arm}"));
    }

    fn notice(&self, message: &str) {
        self.bar
            .suspend(|| eprintln!("warning: {}", crate::errors::render(message)));
    }
}

/// An observer that only prints a study's notices, as warnings.
pub struct Notices;

impl StudyObserver for Notices {
    fn notice(&self, message: &str) {
        eprintln!("warning: {}", crate::errors::render(message));
    }
}

/// The whole study's result, or `None` after printing what the shard
/// stored in `folder` and what to run once every shard is done.
pub fn complete<T>(outcome: Outcome<T>, folder: &Path, started: std::time::Instant) -> Option<T> {
    match outcome {
        Outcome::Complete(done) => Some(done),
        Outcome::Shard(report) => {
            print_shard(&report, folder, started);
            None
        }
    }
}

impl StudyArgs {
    /// Runs `study` (of `sessions` sessions in this shard's share) on
    /// `--threads` threads with a progress bar: the whole study's result,
    /// or `None` after printing what a shard stored.
    pub fn run<T: Send>(
        &self,
        sessions: usize,
        study: impl FnOnce(&Progress) -> Result<Outcome<T>, pdff::error::Error> + Send,
    ) -> anyhow::Result<Option<T>> {
        let progress = Progress::new(sessions, self.quiet);
        let started = std::time::Instant::now();
        let outcome = pdff::reproduce::plan::on_threads(self.threads, || study(&progress));
        progress.finish();
        Ok(complete(outcome?, &self.out, started))
    }
}

/// `shard 2/3: 400 of 1200 sessions (0 read from the folder), 43 of 128
/// ablation variants (0 read) stored in 'results' in 12.3 s; ...`.
fn print_shard(report: &ShardReport, folder: &Path, started: std::time::Instant) {
    let parts: Vec<String> = report
        .parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            format!(
                "{} of {} {} ({} read{})",
                p.work.owned,
                p.total,
                p.pieces,
                p.work.resumed,
                if i == 0 { " from the folder" } else { "" }
            )
        })
        .collect();
    println!(
        "shard {}: {} stored in '{}' in {:.1} s; when every shard is done, run the same command with \
         --resume instead of --shard to write the reports",
        report.shard,
        parts.join(", "),
        folder.display(),
        started.elapsed().as_secs_f64()
    );
}
