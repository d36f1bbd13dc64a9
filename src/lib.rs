//! # pdff: proximodistal freezing and freeing of degrees of freedom
//!
//! A reference implementation of Stulp & Oudeyer, *Proximodistal
//! Exploration in Motor Learning as an Emergent Property of Optimization*:
//! planar arms described as URDF files, simulated as rapier2d multibody
//! chains, learning to reach with PI^BB, a covariance-adapting evolution
//! strategy whose per-joint exploration freezes and frees degrees of
//! freedom in a proximodistal order.
//!
//! **Start with [the guide](guide)**: a [tutorial](guide::tutorial) of
//! the library, [the command line](guide::cli), [the viewer](guide::viewer),
//! [URDF arms](guide::urdf) and [your own robot](guide::robots),
//! [the science](guide::science), and the rest; [`prelude`] imports the
//! usual names.
//!
//! ```
//! use pdff::prelude::*;
//!
//! let human = Morphology::paper(PaperArm::Human)?;
//! let record = Session::new(&human, [0.0, 0.85], SessionConfig::default(), 1)?.run(&mut [])?;
//! println!("the hand ends {:.3} from the target", record.final_error);
//! # Ok::<(), pdff::error::Error>(())
//! ```
//!
//! The crate is built in layers; each imports only the ones above it in
//! this list (a test, `tests/library/layers.rs`, holds the code to it):
//!
//! ```text
//! error, files   the foundation: typed errors, atomic file writes (crate-private)
//! model          Morphology: URDF loading and generation
//! sim            the rapier2d chain: kinematic Arm, DynamicArm, controllers, obstacles
//! learn          Policy, Trajectory, Task, the one Cost, Rollout, DynamicRollout
//! optim          PI^BB (ask/tell), run + Observer
//! study          Session, presets, seeds, studies, statistics, resumable folders
//! analysis       E2, E3, DTW, the figures' data, the published claims checked
//! output         CSV, JSON, Markdown, SVG figures (render only)
//! observer       rerun sinks and the live stream
//! reproduce      the front door: a plan per kind of study, one engine that runs,
//!                shards, resumes and assembles them
//! guide          the user's guide (documentation only)
//! ```
//!
//! The core (model, sim, learn, optim) never imports study, analysis,
//! output, observer or reproduce. What the public API covers, and which file
//! formats are versioned: [the architecture chapter](guide::architecture).
#![warn(missing_docs)]
// docs.rs (`--cfg docsrs`, nightly) marks what a cargo feature gates.
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod error;
pub(crate) mod files;

pub mod model;

pub mod sim;

pub mod learn;

pub mod optim;

pub mod study;

pub mod analysis;

pub mod output;

pub mod observer;

pub mod reproduce;

pub mod guide;

/// rapier2d (the `f64` build), whose types [`sim::Arm`], [`sim::DynamicArm`]
/// and [`sim::Chain`] expose.
pub use rapier2d_f64 as rapier2d;
/// urdf-rs, whose [`Robot`](urdf_rs::Robot) [`model::Loader::robot`] takes.
pub use urdf_rs;

/// Internals the crate's own benchmarks measure (`benches/`). Not part of
/// the public API: they may change in any release (see the guide's
/// [architecture](crate::guide::architecture) chapter).
#[doc(hidden)]
pub mod __bench {
    pub use crate::optim::eigen::EigenSolver;
}

/// The names most programs need: `use pdff::prelude::*;`.
pub mod prelude {
    pub use crate::error::Error;
    pub use crate::learn::{Cost, CostConfig, DynamicRollout, Policy, PolicyConfig, Rollout, Task};
    pub use crate::learn::{TaskFrame, paper_targets};
    pub use crate::model::{Morphology, PaperArm, Selection};
    pub use crate::optim::{Flow, Observer, PiBB, PiBBConfig, UpdateState, Weighting};
    pub use crate::reproduce::{
        AblationPlan, Arms, Extent, LearnPlan, MapPlan, Outcome, PaperPlan, Reproduction, StudyPlan,
        SweepPlan, reproduce,
    };
    pub use crate::sim::{Arm, Controller, DynamicArm, DynamicsConfig, Kinematics, Obstacle};
    pub use crate::study::{
        Experiment, Mode, Optimizer, Preset, Session, SessionConfig, SessionOptions, SessionRecord, Silent,
        StudyConfig, rng_from_seed,
    };
}

/// The README's code examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
