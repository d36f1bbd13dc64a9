//! The `pdff` binary, one module per command: the main commands work, bad
//! input exits non-zero with a message that names what to fix, and never
//! panics. One test binary (one link).

#[path = "../library/common.rs"]
mod common;

mod analyses;
mod bad_input;
mod docs;
mod dynamic;
mod guide;
mod guide_numbers;
mod helpers;
mod inspect;
mod learn;
mod mechanism;
mod package;
mod paper;
mod reproduce;
mod resume;
mod robots;
mod robustness;
mod shard;
mod simulate;
mod slurm;
mod urdf;
