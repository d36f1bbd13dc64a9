//! PI^BB asked and told in turn, pycma's convention: [`Search`] keeps the
//! samples of the last ask until their costs are told, and refuses a tell
//! without an ask or with the wrong number of costs. What Python's
//! `pdff.PiBB` binds.

use rand::Rng;

use crate::error::OptimizerError;
use crate::optim::pibb::PiBB;
use crate::optim::samples::Samples;

/// A [`PiBB`] with the buffer of its last samples (see the module
/// documentation).
///
/// ```
/// use pdff::optim::{PiBB, PiBBConfig, Search};
/// use rand::SeedableRng;
///
/// let mut search = Search::new(PiBB::new(PiBBConfig::default(), 1, 3)?);
/// let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(1);
/// for _ in 0..50 {
///     let costs: Vec<f64> = search.ask(&mut rng).chunks(3).map(|x| x.iter().map(|v| v * v).sum()).collect();
///     search.tell(&costs)?;
/// }
/// assert!(search.optimizer().mean().iter().all(|m| m.abs() < 0.5));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Search {
    optimizer: PiBB,
    samples: Samples,
    asked: bool,
}

impl Search {
    /// `optimizer`, nothing asked yet.
    pub fn new(optimizer: PiBB) -> Self {
        Self {
            optimizer,
            samples: Samples::default(),
            asked: false,
        }
    }

    /// The optimizer.
    pub fn optimizer(&self) -> &PiBB {
        &self.optimizer
    }

    /// The `K` samples of an update, row after row (`K` x dimension
    /// numbers), drawn from `rng`; they wait for their costs.
    pub fn ask<R: Rng + ?Sized>(&mut self, rng: &mut R) -> &[f64] {
        self.optimizer.ask_into(rng, &mut self.samples);
        self.asked = true;
        self.samples.as_slice()
    }

    /// Updates the optimizer from the costs of the samples last asked (one
    /// per sample; NaN and infinite costs get weight 0).
    pub fn tell(&mut self, costs: &[f64]) -> Result<(), OptimizerError> {
        if !self.asked {
            return Err(OptimizerError::TellBeforeAsk);
        }
        if costs.len() != self.samples.len() {
            return Err(OptimizerError::LengthMismatch {
                samples: self.samples.len(),
                costs: costs.len(),
            });
        }
        self.optimizer.tell_samples(&self.samples, costs)?;
        self.asked = false;
        Ok(())
    }
}
