//! What a study run returns: the complete result, or what one shard of it
//! stored.

use crate::reproduce::engine::Ran;
use crate::study::{Shard, ShardWork};

/// What a study did: the whole study with its results and reports, or,
/// when run as one shard of several ([`Shard`]), the shard's share of the
/// work, stored in the folder that the shards share. Once every shard is
/// done, the same study run whole with `resume` reads their pieces and
/// writes the reports, byte for byte those of a run that was never sharded.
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

/// What one shard computed or read, part by part (the sessions of the
/// optimisation study over every seed, the ablation's variants, the sweep's
/// and the map's arms).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct ShardReport {
    /// Which shard.
    pub shard: Shard,
    /// Every part the study has, in the order it ran them.
    pub parts: Vec<ShardPart>,
}

/// One part of a shard's work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct ShardPart {
    /// What its pieces are: `sessions`, `ablation variants`, `sweep arms`,
    /// `map arms`.
    pub pieces: &'static str,
    /// What the shard did with them.
    pub work: ShardWork,
    /// How many pieces the part has, over every shard.
    pub total: usize,
}

impl ShardReport {
    /// Nothing done yet by `shard` (a whole run when `None`: its report
    /// stays empty).
    pub(crate) fn new(shard: Option<Shard>) -> Self {
        Self {
            shard: shard.unwrap_or_else(Shard::whole),
            parts: Vec::new(),
        }
    }

    /// The part of `pieces` (added to one of the same name), or nothing.
    pub fn part(&self, pieces: &str) -> Option<&ShardPart> {
        self.parts.iter().find(|p| p.pieces == pieces)
    }

    /// The result of a whole run, or `None` after adding a shard's work to
    /// this report as part `pieces`.
    pub(crate) fn take<T>(&mut self, pieces: &'static str, ran: Ran<T>) -> Option<T> {
        match ran {
            Ran::Whole(done) => Some(done),
            Ran::Shard(work, total) => {
                match self.parts.iter_mut().find(|p| p.pieces == pieces) {
                    Some(p) => {
                        p.work += work;
                        p.total += total;
                    }
                    None => self.parts.push(ShardPart { pieces, work, total }),
                }
                None
            }
        }
    }

    /// `done` when a whole run gave it, else this shard's report.
    pub(crate) fn outcome<T>(self, done: Option<T>) -> Outcome<T> {
        match done {
            Some(done) => Outcome::Complete(done),
            None => Outcome::Shard(self),
        }
    }
}
