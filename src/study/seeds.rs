//! Every random stream of the crate, derived in one place.
//!
//! A study's sessions, its bootstrap, the interaction analysis (E3) and the
//! task figure each get their own stream, derived from the master seed by
//! [`session_seed`] from `(seed, arm name, index, index)`: a stream never
//! depends on the order in which work runs or on which other arms, targets
//! or analyses are in the run, so a seed fixes every number on any number of
//! threads. The streams that are not sessions use target indices no study
//! uses ([`STREAM_BOOTSTRAP`], [`STREAM_INTERACTIONS`], [`STREAM_TASK_FIGURE`]).

use rand::SeedableRng;

/// The random number generator of the crate (xoshiro256++: fast, and its
/// stream for a given seed is fixed by its algorithm, not by a crate version).
pub type SessionRng = rand::rngs::Xoshiro256PlusPlus;

/// The generator for `seed`.
pub fn rng_from_seed(seed: u64) -> SessionRng {
    SessionRng::seed_from_u64(seed)
}

/// The target index of an arm's bootstrap stream (session index `usize::MAX`).
pub const STREAM_BOOTSTRAP: usize = usize::MAX;
/// The target index of an arm's E3 stream (session index 0).
pub const STREAM_INTERACTIONS: usize = usize::MAX - 1;
/// The target index of an arm's task-figure session (session index 0).
pub const STREAM_TASK_FIGURE: usize = usize::MAX - 2;

/// The random seed of one session: a SplitMix64 hash of the master seed,
/// the arm's name (FNV-1a), the target's index and the session's index.
/// Independent of the order in which sessions run and of which other arms
/// or targets are in the study.
pub fn session_seed(seed: u64, arm: &str, target: usize, session: usize) -> u64 {
    mix(mix(mix(mix(seed) ^ fnv1a(arm.as_bytes())) ^ target as u64) ^ session as u64)
}

/// The seed of an arm's bootstrap resampling.
pub fn bootstrap_seed(seed: u64, arm: &str) -> u64 {
    session_seed(seed, arm, STREAM_BOOTSTRAP, usize::MAX)
}

/// The seed of an arm's E3 draws.
pub fn interactions_seed(seed: u64, arm: &str) -> u64 {
    session_seed(seed, arm, STREAM_INTERACTIONS, 0)
}

/// The seed of an arm's session in the task figure.
pub fn task_figure_seed(seed: u64, arm: &str) -> u64 {
    session_seed(seed, arm, STREAM_TASK_FIGURE, 0)
}

/// The stream of one (proximal `p`, distal `d`) pair of the E3 draws, from
/// the arm's [`interactions_seed`].
pub fn pair_seed(arm_seed: u64, p: usize, d: usize) -> u64 {
    arm_seed ^ ((p as u64) << 32 | d as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// SplitMix64's finaliser.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// FNV-1a, 64 bits: a fast, stable hash (not cryptographic), also the
/// checksum of session files and the study fingerprint.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
