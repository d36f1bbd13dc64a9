//! The joint-interaction analysis (E3 of [the model](crate::guide::presets#the-model-as-the-paper-states-it)): how often perturbing a
//! distal joint leaves the cost ranking of two proximal perturbations
//! unchanged.

use rand_distr::{Distribution, Normal};
use rayon::prelude::*;
use serde::Serialize;

use crate::error::ParameterError;
use crate::learn::distance;
use crate::sim::{Arm, Kinematics, PoseScratch};
use crate::study::median;
use crate::study::{pair_seed, rng_from_seed};

/// E3 for one arm: `ratio[p][d]` (p < d, 0-based) is the fraction of
/// `draws x targets` trials in which the distal perturbation leaves the
/// ranking unchanged; entries with `p >= d` are NaN.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Interactions {
    /// The ratio matrix.
    pub ratio: Vec<Vec<f64>>,
    /// The median over all pairs `p < d`.
    pub median: f64,
}

/// The most E3 draws per target [`check_draws`] accepts.
pub(crate) const MAX_DRAWS: usize = 1_000_000;

/// Checks the number of E3 draws per target: between 1 and [`MAX_DRAWS`].
pub(crate) fn check_draws(draws: usize) -> Result<(), ParameterError> {
    if draws == 0 || draws > MAX_DRAWS {
        return Err(ParameterError::new(
            "draws",
            draws,
            "need between 1 and 1000000 draws per target",
        ));
    }
    Ok(())
}

/// E3: for every pair (proximal `p` < distal `d`), all other joints at 0,
/// draw `P1, P2 ~ N(0, sigma²)` for `p` and four independent `D_ij` for `d`;
/// with `r_ij` the hand's distance to the target in posture `(P_i, D_ij)`,
/// the ranking is unchanged when `sign(r_11 - r_21) == sign(r_12 - r_22)`
/// (ties count as changed). `sigma` is π/10 in the paper. Every pair has
/// its own random stream derived from `seed`. The hand is placed by
/// `kinematics`: rapier's forward kinematics or the closed form, which
/// agree to 1e-12, so the two differ only when two distances tie that
/// closely (in the paper's studies, never: the guide's speed chapter).
/// Refuses a `sigma` that is not finite and positive, no draws, no targets.
pub fn interactions(
    arm: &Arm,
    kinematics: Kinematics,
    targets: &[[f64; 2]],
    draws: usize,
    sigma: f64,
    seed: u64,
) -> Result<Interactions, ParameterError> {
    crate::error::positive("sigma", sigma)?;
    check_draws(draws)?;
    if targets.is_empty() {
        return Err(ParameterError::new(
            "targets",
            "none",
            "needs at least one target",
        ));
    }
    let normal = Normal::new(0.0, sigma).map_err(|_| ParameterError::new("sigma", sigma, "must be > 0"))?;
    let m = arm.dofs();
    // Every pair has its own stream, so the pairs run in parallel and are
    // collected in their order: the same numbers on any number of threads.
    let pairs: Vec<(usize, usize)> = (0..m).flat_map(|p| (p + 1..m).map(move |d| (p, d))).collect();
    let fractions: Vec<f64> = pairs
        .par_iter()
        .map(|&(p, d)| {
            let stream = pair_seed(seed, p, d);
            pair_fraction(arm, kinematics, targets, draws, normal, stream, (p, d))
        })
        .collect();
    let mut ratio = vec![vec![f64::NAN; m]; m];
    for (&(p, d), &v) in pairs.iter().zip(&fractions) {
        ratio[p][d] = v;
    }
    let mut all = fractions;
    Ok(Interactions {
        ratio,
        median: median(&mut all),
    })
}

/// The fraction of E3's `draws x targets` trials of the pair
/// `(p, d)` = (proximal, distal) in which the ranking is unchanged, from
/// the pair's own stream `seed`, the hand placed by `kinematics`.
fn pair_fraction(
    arm: &Arm,
    kinematics: Kinematics,
    targets: &[[f64; 2]],
    draws: usize,
    normal: Normal<f64>,
    seed: u64,
    (p, d): (usize, usize),
) -> f64 {
    let mut rng = rng_from_seed(seed);
    let mut scratch = PoseScratch::default();
    let mut unchanged = 0usize;
    let mut q = vec![0.0; arm.dofs()];
    for _ in 0..draws {
        for &target in targets {
            let prox = [normal.sample(&mut rng), normal.sample(&mut rng)];
            let mut r = [[0.0; 2]; 2];
            for (i, &pi) in prox.iter().enumerate() {
                for rij in r[i].iter_mut() {
                    q[p] = pi;
                    q[d] = normal.sample(&mut rng);
                    *rij = distance(arm.end_effector_by(kinematics, &q, &mut scratch), target);
                }
            }
            let a = (r[0][0] - r[1][0]).partial_cmp(&0.0);
            let b = (r[0][1] - r[1][1]).partial_cmp(&0.0);
            if a == b && a != Some(std::cmp::Ordering::Equal) {
                unchanged += 1;
            }
            q[p] = 0.0;
            q[d] = 0.0;
        }
    }
    unchanged as f64 / (draws * targets.len()) as f64
}
