//! The data of the paper's illustration of PI^BB (its Fig. 2).

use crate::error::{Error, ParameterError};
use crate::optim::{Bounds, PiBB, PiBBConfig, Weighting};
use crate::study::rng_from_seed;

/// One update of the illustration: the samples with their weights, and the
/// distribution (mean, covariance) before and after.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct IllustratedUpdate {
    /// The samples.
    pub samples: Vec<[f64; 2]>,
    /// Their weights.
    pub weights: Vec<f64>,
    /// Mean and covariance before the update.
    pub before: ([f64; 2], [[f64; 2]; 2]),
    /// Mean and covariance after it.
    pub after: ([f64; 2], [[f64; 2]; 2]),
}

/// The most updates [`pibb_illustration`] draws.
pub const MAX_ILLUSTRATED_UPDATES: usize = 100_000;

/// The data of the paper's PI^BB illustration (its Fig. 2): PI^BB with
/// K = 15 and h = 10 on `J(θ) = ‖θ‖` in 2-D from `θ = (10, 10)` and
/// `Σ = lambda_init I`; returns the first update and `updates` updates.
pub fn pibb_illustration(
    lambda_init: f64,
    updates: usize,
    seed: u64,
) -> Result<(IllustratedUpdate, Vec<IllustratedUpdate>), Error> {
    let config = PiBBConfig {
        samples: 15,
        lambda_init,
        weighting: Weighting::PiBB { h: 10.0 },
        bounds: Bounds {
            floor: 1e-6,
            ..Bounds::default()
        },
        ..PiBBConfig::default()
    };
    if updates > MAX_ILLUSTRATED_UPDATES {
        return Err(ParameterError::new(
            "updates",
            updates,
            "the illustration keeps every update: at most 100000",
        )
        .into());
    }
    let mut es = PiBB::new(config, 1, 2)?;
    es.set_mean(&[10.0, 10.0])?;
    let mut rng = rng_from_seed(seed);
    let state = |es: &PiBB| {
        let d = &es.distributions()[0];
        let (m, c) = (d.mean(), d.covariance());
        ([m[0], m[1]], [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]])
    };
    let mut history = Vec::with_capacity(updates);
    for _ in 0..updates.max(1) {
        let before = state(&es);
        let samples = es.ask(&mut rng);
        let costs: Vec<f64> = samples
            .iter()
            .map(|s| (s[0] * s[0] + s[1] * s[1]).sqrt())
            .collect();
        let info = es.tell(&samples, &costs)?;
        history.push(IllustratedUpdate {
            samples: samples.iter().map(|s| [s[0], s[1]]).collect(),
            weights: info.weights,
            before,
            after: state(&es),
        });
    }
    let first = history[0].clone();
    Ok((first, history))
}
