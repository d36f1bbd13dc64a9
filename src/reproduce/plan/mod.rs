//! The front door: one plan per kind of work, what the command line and
//! Python both fill from their arguments.
//!
//! A plan is a request in the user's terms, every field with its documented
//! default: which arms ([`Arms`]), how many of the paper's targets, which
//! preset and what to change about it ([`SessionOptions`]), which seeds,
//! which folder ([`Folder`]). It owns every decision that turns such a
//! request into a study: target selection, arm naming, defaults, overrides
//! and validation. [`StudyPlan::resolve`] (and its siblings) turn it into
//! the study the engine runs; `run` resolves and runs it on its own thread
//! pool. The same request through either door is the same plan, so it gives
//! the same files, byte for byte.
//!
//! * [`StudyPlan`] (`pdff reproduce`, `pdff.reproduce`) and [`PaperPlan`]
//!   (`pdff paper`, `pdff.paper`): the optimisation study over one or
//!   several seeds, and everything the paper runs (`study.rs`);
//! * [`AblationPlan`], [`SweepPlan`], [`MapPlan`] (`families.rs`);
//! * [`MechanismPlan`] (`pdff mechanism`) and [`RobotsPlan`] (`pdff
//!   robots`) (`mechanism.rs`);
//! * [`LearnPlan`], [`SimulatePlan`], [`AnalysisPlan`]: one session, one
//!   free motion, E2 or E3 alone (`single.rs`);
//! * what every request is made of: [`Arms`], [`ArmChoice`], [`Folder`],
//!   the arm-naming rule ([`arm_name`]) and the thread pool
//!   ([`on_threads`]) (`request.rs`).
//!
//! [`SessionOptions`]: crate::study::SessionOptions

mod families;
mod mechanism;
mod request;
mod single;
mod study;

pub use families::{AblationPlan, MapPlan, SweepPlan};
pub use mechanism::{MechanismPlan, RobotsPlan};
pub use request::{ArmChoice, Arms, Folder, MAX_THREADS, arm_name, check_threads, on_threads};
pub use single::{Analysis, AnalysisPlan, LearnPlan, Learning, SimulatePlan, Simulated};
pub use study::{PaperPlan, StreamPlan, StudyPlan};
