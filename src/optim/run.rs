//! The optimisation loop: [`run`] drives ask/tell on a [`Problem`] and tells
//! [`Observer`]s what happens. Observers return a [`Flow`] (a satisfied
//! observer can stop the run) or an error (a failing one stops it with
//! that error); the optimizer itself knows nothing of files or screens.

use rand::Rng;

use crate::error::{Error, ObserverError, OptimizerError};
use crate::optim::distribution::JointDistribution;
use crate::optim::pibb::PiBB;
use crate::optim::samples::Samples;

/// An ask/tell optimizer with one exploration magnitude per joint, as
/// [`run`] drives it: [`PiBB`] (and its variants) and [`CmaEs`](crate::optim::CmaEs).
pub trait AskTell {
    /// Samples per update, `K`.
    fn samples(&self) -> usize;
    /// Total dimension, joints x basis functions.
    fn dim(&self) -> usize;
    /// The current mean, all joints concatenated.
    fn mean(&self) -> &[f64];
    /// The exploration magnitude of each joint.
    fn lambdas(&self) -> &[f64];
    /// Each joint's (marginal) search distribution.
    fn distributions(&self) -> &[JointDistribution];
    /// Whether [`AskTell::ask_into`] makes the first sample the mean
    /// itself (so that a deterministic problem need not evaluate it again).
    fn first_sample_is_mean(&self) -> bool;
    /// Draws the `K` samples of an update into `samples`.
    fn ask_into<R: Rng + ?Sized>(&mut self, rng: &mut R, samples: &mut Samples);
    /// Turns the samples' costs into weights (summing to 1; non-finite
    /// costs get 0); fails when no cost is finite.
    fn weigh(&mut self, costs: &[f64], weights: &mut Vec<f64>) -> Result<(), OptimizerError>;
    /// Updates the search distribution from weighted samples.
    fn update_samples(&mut self, samples: &Samples, weights: &[f64]) -> Result<(), OptimizerError>;
}

impl AskTell for PiBB {
    fn samples(&self) -> usize {
        self.config().samples
    }
    fn dim(&self) -> usize {
        PiBB::dim(self)
    }
    fn mean(&self) -> &[f64] {
        PiBB::mean(self)
    }
    fn lambdas(&self) -> &[f64] {
        PiBB::lambdas(self)
    }
    fn distributions(&self) -> &[JointDistribution] {
        PiBB::distributions(self)
    }
    fn first_sample_is_mean(&self) -> bool {
        self.config().mean_as_first_sample
    }
    fn ask_into<R: Rng + ?Sized>(&mut self, rng: &mut R, samples: &mut Samples) {
        PiBB::ask_into(self, rng, samples);
    }
    fn weigh(&mut self, costs: &[f64], weights: &mut Vec<f64>) -> Result<(), OptimizerError> {
        PiBB::weigh(self, costs, weights)
    }
    fn update_samples(&mut self, samples: &Samples, weights: &[f64]) -> Result<(), OptimizerError> {
        PiBB::update_samples(self, samples, weights)
    }
}

/// What [`run`] optimises: evaluates a parameter vector.
pub trait Problem {
    /// The result of one evaluation (a plain `f64`, or a cost with parts).
    type Evaluation: Evaluation;
    /// Evaluates `theta`.
    fn evaluate(&mut self, theta: &[f64]) -> Self::Evaluation;

    /// Whether evaluating the same `theta` again always gives the same
    /// evaluation, bit for bit (no noise, nothing carried from one
    /// evaluation to the next). [`run`] then reuses the mean's evaluation
    /// for a first sample that is the mean itself
    /// ([`PiBBConfig::mean_as_first_sample`](crate::optim::PiBBConfig::mean_as_first_sample))
    /// instead of evaluating it twice. `false` unless a problem says so.
    fn is_deterministic(&self) -> bool {
        false
    }
}

/// An evaluation the optimizer can rank: it reduces to one number.
pub trait Evaluation: Clone {
    /// The scalar the optimizer minimises.
    fn total(&self) -> f64;
}

impl Evaluation for f64 {
    fn total(&self) -> f64 {
        *self
    }
}

impl<F: FnMut(&[f64]) -> f64> Problem for F {
    type Evaluation = f64;
    fn evaluate(&mut self, theta: &[f64]) -> f64 {
        self(theta)
    }
}

/// What observers see at one update of [`run`]. `update` counts from 1;
/// the distribution and the mean's evaluation are those *before* the
/// update (so update 1 shows the initial distribution).
#[derive(Debug)]
#[non_exhaustive]
pub struct UpdateState<'a, E> {
    /// The update's number, from 1; in `observe_final`, one past the last.
    pub update: usize,
    /// Per-joint distributions before this update.
    pub distributions: &'a [JointDistribution],
    /// `lambda_m` per joint before this update.
    pub lambdas: &'a [f64],
    /// The mean before this update.
    pub mean: &'a [f64],
    /// The evaluation of that mean.
    pub mean_evaluation: &'a E,
    /// The samples drawn at this update (empty in init and final).
    pub samples: &'a Samples,
    /// Their evaluations.
    pub sample_evaluations: &'a [E],
    /// Their weights.
    pub weights: &'a [f64],
    /// How many samples had a non-finite cost.
    pub non_finite: usize,
}

/// What an observer tells [`run`] after looking at an update.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Flow {
    /// Go on (the default).
    #[default]
    Continue,
    /// This update is the last: apply it, then finish the run (the
    /// observers still see [`Observer::observe_final`]).
    Stop,
}

/// Watches [`run`]: all methods default to doing nothing and continuing.
/// An error from any of them stops the run and is returned by it.
pub trait Observer<E> {
    /// Before the first update.
    fn observe_init(&mut self, _state: &UpdateState<'_, E>) -> Result<Flow, ObserverError> {
        Ok(Flow::Continue)
    }
    /// At every update, once its samples are evaluated and weighed, just
    /// before the distributions are updated.
    fn observe_update(&mut self, _state: &UpdateState<'_, E>) -> Result<Flow, ObserverError> {
        Ok(Flow::Continue)
    }
    /// After the last update, with the final distribution and mean.
    fn observe_final(&mut self, _state: &UpdateState<'_, E>) -> Result<(), ObserverError> {
        Ok(())
    }
}

/// Asks every observer with `ask`; `Stop` if any says so (all are asked).
fn poll<E>(
    observers: &mut [&mut dyn Observer<E>],
    mut ask: impl FnMut(&mut dyn Observer<E>) -> Result<Flow, ObserverError>,
) -> Result<Flow, ObserverError> {
    let mut flow = Flow::Continue;
    for o in observers.iter_mut() {
        if ask(&mut **o)? == Flow::Stop {
            flow = Flow::Stop;
        }
    }
    Ok(flow)
}

/// Runs up to `updates` ask/evaluate/tell cycles of `optimizer` on
/// `problem`, telling every observer (an observer's [`Flow::Stop`] makes
/// the current update the last). Returns the evaluation of the final mean.
///
/// The loop reuses its buffers ([`AskTell::ask_into`],
/// [`AskTell::update_samples`]): after the first update it allocates only
/// what the optimizer, the observers and the problem do.
pub fn run<O: AskTell, P: Problem, R: Rng + ?Sized>(
    optimizer: &mut O,
    problem: &mut P,
    updates: usize,
    rng: &mut R,
    observers: &mut [&mut dyn Observer<P::Evaluation>],
) -> Result<P::Evaluation, Error> {
    let none = Samples::default();
    let mut mean = optimizer.mean().to_vec();
    let mut mean_eval = problem.evaluate(&mean);
    let mut lambdas = optimizer.lambdas().to_vec();
    let state = UpdateState {
        update: 1,
        distributions: optimizer.distributions(),
        lambdas: &lambdas,
        mean: &mean,
        mean_evaluation: &mean_eval,
        samples: &none,
        sample_evaluations: &[],
        weights: &[],
        non_finite: 0,
    };
    let mut flow = poll(observers, |o| o.observe_init(&state))?;
    let k = optimizer.samples();
    let reuse_mean = optimizer.first_sample_is_mean() && problem.is_deterministic();
    let mut samples = Samples::zeros(k, optimizer.dim());
    let mut evals: Vec<P::Evaluation> = Vec::with_capacity(k);
    let mut costs = Vec::with_capacity(k);
    let mut w = Vec::with_capacity(k);
    let mut update = 1;
    while update <= updates && flow == Flow::Continue {
        optimizer.ask_into(rng, &mut samples);
        evals.clear();
        for (k, s) in samples.rows().enumerate() {
            evals.push(if k == 0 && reuse_mean {
                // `ask_into` copied the mean into this sample.
                mean_eval.clone()
            } else {
                problem.evaluate(s)
            });
        }
        costs.clear();
        costs.extend(evals.iter().map(Evaluation::total));
        optimizer.weigh(&costs, &mut w)?;
        let state = UpdateState {
            update,
            distributions: optimizer.distributions(),
            lambdas: &lambdas,
            mean: &mean,
            mean_evaluation: &mean_eval,
            samples: &samples,
            sample_evaluations: &evals,
            weights: &w,
            non_finite: costs.iter().filter(|c| !c.is_finite()).count(),
        };
        flow = poll(observers, |o| o.observe_update(&state))?;
        optimizer.update_samples(&samples, &w)?;
        mean.copy_from_slice(optimizer.mean());
        mean_eval = problem.evaluate(&mean);
        lambdas.copy_from_slice(optimizer.lambdas());
        update += 1;
    }
    let state = UpdateState {
        update,
        distributions: optimizer.distributions(),
        lambdas: &lambdas,
        mean: &mean,
        mean_evaluation: &mean_eval,
        samples: &none,
        sample_evaluations: &[],
        weights: &[],
        non_finite: 0,
    };
    for o in observers.iter_mut() {
        o.observe_final(&state)?;
    }
    Ok(mean_eval)
}
