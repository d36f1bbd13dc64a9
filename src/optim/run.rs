//! The optimisation loop: [`run`] drives ask/tell on a [`Problem`] and tells
//! [`Observer`]s what happens. Observers return a [`Flow`] (a satisfied
//! observer can stop the run) or an error (a failing one stops it with
//! that error); the optimizer itself knows nothing of files or screens.

use rand::Rng;

use crate::error::{Error, ObserverError};
use crate::optim::distribution::JointDistribution;
use crate::optim::pibb::PiBB;
use crate::optim::samples::Samples;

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
/// The loop reuses its buffers ([`PiBB::ask_into`], [`PiBB::update_samples`]):
/// after the first update it allocates only what the observers and the
/// problem do.
pub fn run<P: Problem, R: Rng + ?Sized>(
    optimizer: &mut PiBB,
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
    let k = optimizer.config().samples;
    let reuse_mean = optimizer.config().mean_as_first_sample && problem.is_deterministic();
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
