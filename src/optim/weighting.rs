//! How sample costs become weights: PI^BB's exponentiated normalised costs,
//! the cross-entropy method's elites, or CMA-ES's rank weights.

use crate::error::OptimizerError;

/// The number of elites of the cross-entropy weighting when none is
/// given: half the paper's K.
pub const DEFAULT_ELITES: usize = 10;

/// How sample costs become weights.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum Weighting {
    /// `P_k ∝ exp(-h (J_k - min J) / (max J - min J))` (PI^BB, PI², paper: h = 10).
    PiBB {
        /// Eliteness parameter `h`; larger is greedier.
        h: f64,
    },
    /// The `elites` cheapest samples get equal weight (cross-entropy method).
    CrossEntropy {
        /// How many samples are kept.
        elites: usize,
    },
    /// CMA-ES rank weights: `w_i ∝ ln((K + 1) / 2) - ln i` for the
    /// `μ = K/2` best (the defaults of Hansen's tutorial): CMA-ES's
    /// weights on PI^BB's per-joint update, not CMA-ES itself (that is
    /// [`Optimizer::CmaEs`](crate::study::Optimizer::CmaEs)).
    #[serde(rename = "CmaEs")]
    CmaRanks,
}

/// The unnormalised CMA-ES weight of the `rank`-th cheapest (from 1) of
/// `samples` samples: `ln((K + 1) / 2) - ln rank` (Hansen's tutorial,
/// positive for every rank up to `K / 2`). One formula for the weighting
/// and for CMA-ES's variance-effective selection mass.
pub(crate) fn rank_weight(samples: usize, rank: usize) -> f64 {
    ((samples as f64 + 1.0) / 2.0).ln() - (rank as f64).ln()
}

/// [`weights_into`] as a `Result`: the error names the samples when no
/// cost is finite. What every optimizer's `weigh` does.
pub(crate) fn weigh_into(
    weighting: Weighting,
    costs: &[f64],
    w: &mut Vec<f64>,
    order: &mut Vec<usize>,
) -> Result<(), OptimizerError> {
    if weights_into(weighting, costs, w, order) {
        Ok(())
    } else {
        Err(OptimizerError::NoFiniteCost { samples: costs.len() })
    }
}

/// The weights of `costs` under `weighting`, summing to 1. Costs that are NaN
/// or infinite get weight 0; if all finite costs are equal, they share the
/// weight uniformly. Returns `None` when no cost is finite.
pub fn weights(weighting: Weighting, costs: &[f64]) -> Option<Vec<f64>> {
    let mut w = Vec::with_capacity(costs.len());
    weights_into(weighting, costs, &mut w, &mut Vec::with_capacity(costs.len())).then_some(w)
}

/// [`weights`] into `w` (resized to the costs), with `order` as scratch
/// for the rank-based weightings: allocation-free once both have room.
/// Returns `false` (and leaves `w` unspecified) when no cost is finite.
pub(crate) fn weights_into(
    weighting: Weighting,
    costs: &[f64],
    w: &mut Vec<f64>,
    order: &mut Vec<usize>,
) -> bool {
    if !costs.iter().any(|c| c.is_finite()) {
        return false;
    }
    w.clear();
    w.resize(costs.len(), 0.0);
    match weighting {
        Weighting::PiBB { h } => {
            let (lo, hi) = costs
                .iter()
                .filter(|c| c.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &c| {
                    (lo.min(c), hi.max(c))
                });
            let range = hi - lo;
            for (wk, &c) in w.iter_mut().zip(costs) {
                if c.is_finite() {
                    *wk = if range > 0.0 {
                        (-h * (c - lo) / range).exp()
                    } else {
                        1.0
                    };
                }
            }
        }
        Weighting::CrossEntropy { .. } | Weighting::CmaRanks => {
            order.clear();
            order.extend((0..costs.len()).filter(|&k| costs[k].is_finite()));
            order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]));
            match weighting {
                Weighting::CrossEntropy { elites } => {
                    for &k in order.iter().take(elites) {
                        w[k] = 1.0;
                    }
                }
                _ if costs.len() == 1 => w[order[0]] = 1.0,
                _ => {
                    let mu = (costs.len() / 2).min(order.len());
                    for (rank, &k) in order.iter().take(mu).enumerate() {
                        w[k] = rank_weight(costs.len(), rank + 1);
                    }
                }
            }
            // Equal costs carry equal information: give tied samples the
            // mean of their weights, so that all-equal costs are uniform.
            let mut i = 0;
            while i < order.len() {
                let mut j = i;
                while j + 1 < order.len() && costs[order[j + 1]] == costs[order[i]] {
                    j += 1;
                }
                if j > i {
                    let mean = order[i..=j].iter().map(|&k| w[k]).sum::<f64>() / (j - i + 1) as f64;
                    for &k in &order[i..=j] {
                        w[k] = mean;
                    }
                }
                i = j + 1;
            }
        }
    }
    let sum: f64 = w.iter().sum();
    for x in w.iter_mut() {
        *x /= sum;
    }
    true
}
