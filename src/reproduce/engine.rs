//! The one engine every kind of study goes through: it prepares the
//! study's folder, runs (or, resuming, reads) the study's pieces, and either
//! assembles them into the study's tables and reports (a whole run) or
//! stops after its own share of them (one shard of several).
//!
//! A kind of study describes itself by implementing [`Work`]: what it makes
//! before its folder is touched ([`Work::setup`]), the record it keeps in
//! the folder, its pieces in groups (a group's pieces run in parallel, the
//! groups one after another), how one piece is computed or read back, and
//! how the pieces become the result. The kinds: one seed's optimisation
//! study (its sessions, in `seed_study.rs`), the ablation (its variants),
//! the sweep and the map (their arms).
//!
//! Shard `I` of `N` owns the pieces whose index `k` has `k mod N = I - 1`
//! ([`Shard::owns`]); every piece is stored bit for bit, so a whole run
//! that resumes from every shard's pieces writes the reports of an
//! unsharded run, byte for byte.

use std::ops::Range;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use crate::error::{Error, StoreError};
use crate::reproduce::folder::{prepare_folder, prepare_shard_folder};
use crate::study::{SessionResult, Shard, ShardWork, StudyObserver, StudyRecord};

/// Some of a study's pieces, run in parallel; `label` (a run and an arm)
/// is announced to the observer first.
#[derive(Debug, Clone)]
pub(crate) struct Group {
    /// What the group is, for progress: (run, arm).
    pub label: Option<(String, String)>,
    /// The pieces' indices.
    pub pieces: Range<usize>,
}

impl Group {
    /// One piece, announced by nothing (the piece announces itself).
    pub fn one(k: usize) -> Self {
        Self {
            label: None,
            pieces: k..k + 1,
        }
    }
}

/// What a whole run counted while it ran its pieces.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tally {
    /// Per piece, whether it was read from the folder.
    pub stored: Vec<bool>,
    /// Stored sessions that could not be used and were computed again.
    pub discarded: usize,
    /// Why the first of them could not.
    pub first_discarded: Option<String>,
    /// Wall time of each group (s).
    pub seconds: Vec<f64>,
}

impl Tally {
    /// How many pieces were read from the folder.
    pub fn resumed(&self) -> usize {
        self.stored.iter().filter(|s| **s).count()
    }
}

/// A kind of study, as the engine runs it (see the module documentation).
pub(crate) trait Work: Sync {
    /// What the pieces are computed from, made before the folder is
    /// touched: a bad value is refused before anything is written.
    type Setup: Sync;
    /// One piece's result.
    type Piece: Send;
    /// The whole study's result.
    type Done;

    /// Checks the study and makes its setup.
    fn setup(&self) -> Result<Self::Setup, Error>;
    /// The study's folder.
    fn folder(&self) -> PathBuf;
    /// The record the folder keeps of the study (`study.json`).
    fn record(&self, setup: &Self::Setup) -> Result<StudyRecord, StoreError>;
    /// The pieces, in order, in groups.
    fn groups(&self, setup: &Self::Setup) -> Vec<Group>;
    /// Piece `k`: read from the folder when `resume` and stored there by
    /// the same study (`true`), else computed and stored (`false`).
    fn piece(
        &self,
        setup: &Self::Setup,
        k: usize,
        resume: bool,
        observer: &dyn StudyObserver,
    ) -> Result<(Self::Piece, bool), Error>;
    /// The whole study from all its pieces, in order: its tables, figures
    /// and reports written.
    fn assemble(
        &self,
        setup: Self::Setup,
        pieces: Vec<Self::Piece>,
        tally: &Tally,
        observer: &dyn StudyObserver,
    ) -> Result<Self::Done, Error>;
}

/// What may be done with a study's folder, and which share of the study
/// this process runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct RunOptions {
    /// Read pieces already stored instead of computing them.
    pub resume: bool,
    /// Replace a study of another configuration in the folder.
    pub force: bool,
    /// Run only this shard's pieces and assemble nothing.
    pub shard: Option<Shard>,
}

/// A study's result: the whole study, or one shard's share of its pieces.
#[derive(Debug)]
pub(crate) enum Ran<T> {
    /// The whole study, assembled.
    Whole(T),
    /// One shard's pieces, stored; and how many pieces the study has.
    Shard(ShardWork, usize),
}

/// Runs `work` as `options` say, on the current rayon pool.
pub(crate) fn run<W: Work>(
    work: &W,
    options: &RunOptions,
    observer: &dyn StudyObserver,
) -> Result<Ran<W::Done>, Error> {
    let setup = work.setup()?;
    let dir = work.folder();
    let record = work.record(&setup)?;
    let groups = work.groups(&setup);
    let total = groups.iter().map(|g| g.pieces.len()).sum();
    if let Some(shard) = options.shard {
        prepare_shard_folder(&dir, &record, shard, options.force)?;
        let mut done = ShardWork::default();
        for group in groups {
            announce(&group, observer);
            let owned: Vec<usize> = group.pieces.filter(|&k| shard.owns(k)).collect();
            let stored = owned
                .into_par_iter()
                .map(|k| work.piece(&setup, k, options.resume, observer).map(|(_, s)| s))
                .collect::<Result<Vec<bool>, Error>>()?;
            done.owned += stored.len();
            done.resumed += stored.iter().filter(|s| **s).count();
        }
        return Ok(Ran::Shard(done, total));
    }
    prepare_folder(&dir, &record, options.resume, options.force, observer)?;
    let counting = Counting {
        inner: observer,
        discarded: AtomicUsize::new(0),
        first_discarded: Mutex::new(None),
    };
    let mut pieces = Vec::with_capacity(total);
    let mut tally = Tally::default();
    for group in groups {
        announce(&group, &counting);
        let started = Instant::now();
        let results = group
            .pieces
            .into_par_iter()
            .map(|k| work.piece(&setup, k, options.resume, &counting))
            .collect::<Result<Vec<_>, Error>>()?;
        tally.seconds.push(started.elapsed().as_secs_f64());
        for (piece, stored) in results {
            pieces.push(piece);
            tally.stored.push(stored);
        }
    }
    tally.discarded = counting.discarded.into_inner();
    tally.first_discarded = counting
        .first_discarded
        .into_inner()
        .unwrap_or_else(|p| p.into_inner());
    work.assemble(setup, pieces, &tally, observer).map(Ran::Whole)
}

fn announce(group: &Group, observer: &dyn StudyObserver) {
    if let Some((run, arm)) = &group.label {
        observer.starting(run, arm);
    }
}

/// Counts discarded sessions for the report, passing every event on to
/// the caller's observer.
struct Counting<'a> {
    inner: &'a dyn StudyObserver,
    discarded: AtomicUsize,
    first_discarded: Mutex<Option<String>>,
}

impl StudyObserver for Counting<'_> {
    fn session_done(&self, arm: &str, result: &SessionResult) {
        self.inner.session_done(arm, result);
    }

    fn session_resumed(&self, arm: &str, result: &SessionResult) {
        self.inner.session_resumed(arm, result);
    }

    fn session_discarded(&self, arm: &str, why: &StoreError) {
        self.discarded.fetch_add(1, Ordering::Relaxed);
        let mut first = self.first_discarded.lock().unwrap_or_else(|p| p.into_inner());
        first.get_or_insert_with(|| why.to_string());
        self.inner.session_discarded(arm, why);
    }

    fn proceed(&self) -> bool {
        self.inner.proceed()
    }

    fn starting(&self, run: &str, arm: &str) {
        self.inner.starting(run, arm);
    }

    fn notice(&self, message: &str) {
        self.inner.notice(message);
    }
}
