//! The user's guide: every chapter of pdff's manual, as documentation-only
//! modules (nothing here is code). The chapters are Markdown files next to
//! this one (`src/guide/*.md`), readable on their own and linking to one
//! another as files (`cli.md#pdff-learn`), as the repository host shows
//! them; the build script copies them for rustdoc with those links made
//! intra-doc links (`crate::guide::cli#pdff-learn`), and here rustdoc
//! renders them, checks their links, and runs every Rust example in them as
//! a test.
//! Their command-line transcripts are run against the real binary by
//! `tests/cli/guide.rs` (with [trycmd](https://docs.rs/trycmd)).
//!
//! | chapter | for |
//! |---|---|
//! | [`tutorial`] | the library, step by step: an arm, a rollout, PI^BB, a session, a study |
//! | [`cli`] | every command and option, exit codes, resuming, bad input, the output files |
//! | [`viewer`] | watching learning live in the rerun viewer |
//! | [`urdf`] | the paper's arms and the rules of the URDF loader |
//! | [`robots`] | bringing your own robot: sub-chains, tips, what `inspect` says |
//! | [`presets`] | the paper's settings and the authors' 2013 code's |
//! | [`science`] | what the study shows, and which published claims hold |
//! | [`dynamic`] | the physics-simulated arm: controllers, gravity, obstacles |
//! | [`cluster`] | sharded studies, on one machine or a Slurm cluster |
//! | [`python`] | pdff from Python: install, the API, numpy, speed |
//! | [`speed`] | how fast, where the time goes, building |
//! | [`architecture`] | the layers, the public API and what semver covers |
//! | [`choices`] | where the sources are silent, what pdff chose |

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/tutorial.md"))]
pub mod tutorial {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/cli.md"))]
pub mod cli {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/viewer.md"))]
pub mod viewer {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/urdf.md"))]
pub mod urdf {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/robots.md"))]
pub mod robots {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/presets.md"))]
pub mod presets {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/science.md"))]
pub mod science {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/dynamic.md"))]
pub mod dynamic {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/cluster.md"))]
pub mod cluster {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/python.md"))]
pub mod python {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/speed.md"))]
pub mod speed {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/architecture.md"))]
pub mod architecture {}

#[doc = include_str!(concat!(env!("OUT_DIR"), "/guide/choices.md"))]
pub mod choices {}
