//! What a study run returns: the complete result, or what one shard of it
//! stored.

use crate::study::{Shard, ShardWork};

/// What [`reproduce`](fn@crate::reproduce::reproduce),
/// [`ablate`](fn@crate::reproduce::ablate) and
/// [`sweep`](fn@crate::reproduce::sweep) did: the whole study with its
/// results and reports, or, when run as one shard of several
/// ([`Shard`]), the shard's share of the work, stored in the folder that
/// the shards share. Once every shard is done, the same study run whole
/// with `resume` reads their pieces and writes the reports, byte for byte
/// those of a run that was never sharded.
#[derive(Debug, Clone)]
pub enum Outcome<T> {
    /// The whole study.
    Complete(T),
    /// One shard's share: no report was written.
    Shard(ShardReport),
}

impl<T> Outcome<T> {
    /// The whole study's result; `None` for a shard.
    pub fn complete(self) -> Option<T> {
        match self {
            Outcome::Complete(done) => Some(done),
            Outcome::Shard(_) => None,
        }
    }
}

/// What one shard computed or read, piece by piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct ShardReport {
    /// Which shard.
    pub shard: Shard,
    /// Sessions of the optimisation study, over every seed.
    pub sessions: ShardWork,
    /// Variants of the factorial ablation, when it ran.
    pub variants: Option<ShardWork>,
    /// Arms of the morphology sweep, when it ran.
    pub arms: Option<ShardWork>,
    /// Arms of the morphology map, when it ran.
    pub map_arms: Option<ShardWork>,
}

impl ShardReport {
    /// Nothing done yet by `shard`.
    pub(crate) fn new(shard: Shard) -> Self {
        Self {
            shard,
            sessions: ShardWork::default(),
            variants: None,
            arms: None,
            map_arms: None,
        }
    }
}
