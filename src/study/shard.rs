//! Sharded studies: `N` processes (a cluster's job array, or a shell loop)
//! each compute one share of a study's work into the same folder; a final
//! run with `--resume` reads every stored piece and writes the reports.
//!
//! Shard `I` of `N` (1-based, as job arrays count) owns the pieces whose
//! index `k` (in the study's own order: a study's sessions in job order,
//! the ablation's variants, the sweep's arms) has `k mod N = I - 1`. Every
//! piece has its own seed and is stored bit for bit, so the assembled
//! reports are those of an unsharded run, byte for byte, for any `N`.

use std::fmt;
use std::str::FromStr;

use crate::error::ParameterError;

/// The most shards a study may be split into.
pub(crate) const MAX_SHARDS: usize = 100_000;

/// Shard `index` of `count` (1-based): which share of a study this process
/// computes.
///
/// ```
/// use pdff::study::Shard;
///
/// let s: Shard = "2/3".parse().unwrap();
/// assert_eq!((s.index(), s.count()), (2, 3));
/// assert!(s.owns(1) && s.owns(4) && !s.owns(0) && !s.owns(2));
/// assert!("0/3".parse::<Shard>().is_err() && "4/3".parse::<Shard>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    index: usize,
    count: usize,
}

/// What a valid shard looks like, in every refusal.
const FORM: &str = "expected I/N with 1 <= I <= N <= 100000 (shard I of N, e.g. 2/8)";

impl Shard {
    /// Shard `index` of `count`; refuses `index` outside `1..=count` and
    /// `count` outside `1..=MAX_SHARDS`.
    pub fn new(index: usize, count: usize) -> Result<Self, ParameterError> {
        if count == 0 || count > MAX_SHARDS || index == 0 || index > count {
            return Err(ParameterError::new("shard", format!("{index}/{count}"), FORM));
        }
        Ok(Self { index, count })
    }

    /// The whole study as one shard (`1/1`).
    pub fn whole() -> Self {
        Self { index: 1, count: 1 }
    }

    /// Which shard, from 1.
    pub fn index(&self) -> usize {
        self.index
    }

    /// How many shards.
    pub fn count(&self) -> usize {
        self.count
    }

    /// How many of `pieces` pieces (indices `0..pieces`) this shard owns.
    pub fn share(&self, pieces: usize) -> usize {
        // The pieces k < `pieces` with k % count == index - 1, without
        // overflowing for any `pieces`.
        pieces / self.count + usize::from(pieces % self.count >= self.index)
    }

    /// Whether piece `k` (0-based, in the study's order) is this shard's.
    pub fn owns(&self, k: usize) -> bool {
        k % self.count == self.index - 1
    }
}

impl FromStr for Shard {
    type Err = ParameterError;

    /// Parses `I/N`, e.g. `2/8`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let refuse = || ParameterError::new("shard", text, FORM);
        let (i, n) = text.split_once('/').ok_or_else(refuse)?;
        let number = |v: &str| v.trim().parse::<usize>().map_err(|_| refuse());
        Shard::new(number(i)?, number(n)?).map_err(|_| refuse())
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// What one shard did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct ShardWork {
    /// The pieces (sessions, variants or arms) this shard owns.
    pub owned: usize,
    /// Of them, those read from the folder (with `--resume`) instead of computed.
    pub resumed: usize,
}

impl std::ops::AddAssign for ShardWork {
    /// Adds another share's counts.
    fn add_assign(&mut self, other: ShardWork) {
        self.owned += other.owned;
        self.resumed += other.resumed;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_piece_has_exactly_one_shard() {
        for n in 1..=9 {
            for k in 0..50 {
                let owners = (1..=n).filter(|&i| Shard::new(i, n).unwrap().owns(k)).count();
                assert_eq!(owners, 1, "piece {k} of {n} shards");
            }
            for pieces in 0..30 {
                for i in 1..=n {
                    let s = Shard::new(i, n).unwrap();
                    assert_eq!(s.share(pieces), (0..pieces).filter(|&k| s.owns(k)).count());
                }
            }
        }
        // No overflow at the top: usize::MAX = 2 q + 1 pieces.
        let q = usize::MAX / 2;
        assert_eq!(Shard::new(1, 2).unwrap().share(usize::MAX), q + 1);
        assert_eq!(Shard::new(2, 2).unwrap().share(usize::MAX), q);
    }

    #[test]
    fn bad_forms_are_refused_with_the_form() {
        for bad in [
            "0/3", "4/3", "1/0", "0/0", "x", "1/", "/2", "a/b", "1/2/3", "-1/2", "", "1/100001",
        ] {
            let e = bad.parse::<Shard>().unwrap_err().to_string();
            assert!(e.contains("I/N") && e.contains("2/8"), "{bad}: {e}");
        }
        assert_eq!(" 3 / 7 ".trim().parse::<Shard>().unwrap().to_string(), "3/7");
        assert_eq!("1/1".parse::<Shard>().unwrap(), Shard::whole());
    }
}
