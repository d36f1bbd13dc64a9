//! The optimizer as a variable: does PDFF belong to PI^BB, or to
//! optimisation in general? E1 on the same arms, targets and session seeds
//! with four optimizers ([`Optimizer`]), each judged by the freeing measure
//! ([`crate::analysis::freeing`]) beside the paper's peak order.
//!
//! * PI^BB, as the study's configuration says (the paper's);
//! * CMA-ES proper ([`CmaEs`](crate::optim::CmaEs)): one covariance over
//!   all joints' weights, evolution paths, step size; a joint's
//!   exploration is the trace of its block;
//! * the cross-entropy method: PI^BB's per-joint Gaussians, the
//!   `K / 2` cheapest samples weighted equally, the covariance fitted
//!   around the *new* mean;
//! * a fixed-σ control: PI^BB's mean update, no covariance adaptation.
//!   Its exploration never changes, so a measure that finds "freeing" in it
//!   is wrong;
//! * and, as a diagnostic, PI^BB with its covariance fitted around the new
//!   mean: CEM differs from PI^BB in its weights *and* in its centre, and
//!   this variant tells the two apart.
//!
//! Every optimizer runs the sessions of the same seeds: the arm's name,
//! target and session index fix them ([`crate::study::session_seed`]).

use crate::analysis::freeing::{ArmFreeing, FreeingRule};
use crate::error::Error;
use crate::model::Morphology;
use crate::study::{Experiment, Optimizer, StudyConfig, StudyObserver, median};

/// One arm under one optimizer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub struct OptimizerRun {
    /// The arm's name.
    pub arm: String,
    /// The optimizer.
    pub optimizer: Optimizer,
    /// How it frees the joints.
    pub freeing: ArmFreeing,
    /// The fraction of sessions whose final mean reaches the target
    /// (within the study's tolerance).
    pub reached: f64,
    /// The median final distance to the target, relative to the arm's reach.
    pub median_error: f64,
    /// The peak of the mean total exploration: update and value.
    pub total_peak: (usize, f64),
}

/// E1 of every arm with every optimizer (the study's sessions, targets and
/// seeds; its session configuration set per optimizer by
/// [`Optimizer::session`]), judged under `rule`.
pub fn compare_optimizers(
    arms: &[(String, Morphology)],
    study: &StudyConfig,
    optimizers: &[Optimizer],
    rule: FreeingRule,
    observer: &dyn StudyObserver,
) -> Result<Vec<OptimizerRun>, Error> {
    rule.validate()?;
    let mut runs = Vec::with_capacity(arms.len() * optimizers.len());
    for (name, morphology) in arms {
        for &optimizer in optimizers {
            let mut config = study.clone();
            config.session = optimizer.session(&study.session);
            observer.starting(optimizer.key(), name);
            let result = Experiment::new(morphology, name, &config)
                .observer(observer)
                .run()?;
            let mut errors: Vec<f64> = result
                .sessions
                .iter()
                .map(|s| s.final_error / result.reach)
                .collect();
            runs.push(OptimizerRun {
                arm: name.clone(),
                optimizer,
                freeing: ArmFreeing::of(&result, rule, study.seed)?,
                reached: result.summary.reached,
                median_error: median(&mut errors),
                total_peak: result.summary.total_peak,
            });
        }
    }
    Ok(runs)
}
