//! PI^BB: one update against a hand-computed example, the weightings, the
//! eigenvalue bounds, reproducibility, refused input.

use nalgebra::{DMatrix, SymmetricEigen};
use pdff::error::OptimizerError;
use pdff::optim::{Bounds, CovarianceForm, CovarianceUpdate, PiBB, PiBBConfig, Problem, Weighting, weights};
use rand::SeedableRng;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn config(h: f64, floor: f64) -> PiBBConfig {
    {
        let mut c = PiBBConfig::default();
        c.samples = 3;
        c.weighting = Weighting::PiBB { h };
        c.bounds = {
            let mut c = Bounds::default();
            c.floor = floor;
            c
        };
        c
    }
}

/// One joint, two basis weights, mean 0; samples (1,0), (0,2), (-1,1) with
/// costs 1, 2, 3 and h = 1. By hand:
/// P ∝ (e^0, e^-0.5, e^-1) = (1, 0.60653066, 0.36787944), sum 1.97441010
/// P = (0.50648039, 0.30719589, 0.18632372)
/// mean = P1 (1,0) + P2 (0,2) + P3 (-1,1) = (0.32015667, 0.80071549)
/// Sigma = Σ P_k θ_k θ_k' (old mean 0) = [[0.69280411, -0.18632372], [-0.18632372, 1.41510727]]
/// eigenvalues 1.46033850 and 0.64757288.
#[test]
fn one_update_matches_the_hand_computed_example() {
    let mut es = PiBB::new(config(1.0, 1e-9), 1, 2).unwrap();
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    let info = es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    for (w, want) in info.weights.iter().zip([0.50648039, 0.30719589, 0.18632372]) {
        assert!(close(*w, want, 1e-8), "{:?}", info.weights);
    }
    let mean = es.mean();
    assert!(
        close(mean[0], 0.32015667, 1e-8) && close(mean[1], 0.80071549, 1e-8),
        "{mean:?}"
    );
    let cov = &es.distributions()[0].covariance();
    assert!(close(cov[(0, 0)], 0.69280411, 1e-8));
    assert!(close(cov[(0, 1)], -0.18632372, 1e-8) && close(cov[(1, 0)], -0.18632372, 1e-8));
    assert!(close(cov[(1, 1)], 1.41510727, 1e-8));
    assert!(close(es.lambdas()[0], 1.46033850, 1e-8));
}

#[test]
fn covariance_is_taken_around_the_old_mean() {
    // The same samples shifted by the old mean (5, 5) give the same covariance.
    let mut es = PiBB::new(config(1.0, 1e-9), 1, 2).unwrap();
    es.set_mean(&[5.0, 5.0]).unwrap();
    let samples = vec![vec![6.0, 5.0], vec![5.0, 7.0], vec![4.0, 6.0]];
    es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    let cov = &es.distributions()[0].covariance();
    assert!(close(cov[(0, 0)], 0.69280411, 1e-8) && close(cov[(1, 1)], 1.41510727, 1e-8));
    assert!(close(es.mean()[0], 5.32015667, 1e-8));
}

#[test]
fn equal_costs_give_uniform_weights_for_every_weighting() {
    for w in [
        Weighting::PiBB { h: 10.0 },
        Weighting::CrossEntropy { elites: 3 },
        Weighting::CmaRanks,
    ] {
        let p = weights(w, &[4.2; 8]).unwrap();
        assert!(p.iter().all(|x| close(*x, 1.0 / 8.0, 1e-15)), "{w:?}: {p:?}");
    }
}

#[test]
fn pibb_weights_follow_the_formula() {
    let costs = [3.0, 1.0, 2.0, 5.0];
    let p = weights(Weighting::PiBB { h: 10.0 }, &costs).unwrap();
    let raw: Vec<f64> = costs
        .iter()
        .map(|c: &f64| (-10.0 * (c - 1.0) / 4.0).exp())
        .collect();
    let sum: f64 = raw.iter().sum();
    for (got, r) in p.iter().zip(&raw) {
        assert!(close(*got, r / sum, 1e-15));
    }
    assert!(close(p.iter().sum(), 1.0, 1e-15));
}

#[test]
fn cross_entropy_and_cma_weights() {
    let costs = [3.0, 1.0, 2.0, 5.0];
    let p = weights(Weighting::CrossEntropy { elites: 2 }, &costs).unwrap();
    assert_eq!(p, vec![0.0, 0.5, 0.5, 0.0]);
    // CMA-ES, mu = 2: ln(2.5) - ln(1), ln(2.5) - ln(2), normalised.
    let p = weights(Weighting::CmaRanks, &costs).unwrap();
    let (a, b) = (2.5f64.ln(), 2.5f64.ln() - 2f64.ln());
    assert!(close(p[1], a / (a + b), 1e-15) && close(p[2], b / (a + b), 1e-15));
    assert_eq!((p[0], p[3]), (0.0, 0.0));
    // An odd K = 5: mu = 2 and Hansen's ln((K + 1) / 2) = ln 3, not ln 2.5.
    let p = weights(Weighting::CmaRanks, &[3.0, 1.0, 2.0, 5.0, 4.0]).unwrap();
    let (a, b) = (3f64.ln(), 3f64.ln() - 2f64.ln());
    assert!(
        close(p[1], a / (a + b), 1e-15) && close(p[2], b / (a + b), 1e-15),
        "{p:?}"
    );
    assert_eq!((p[0], p[3], p[4]), (0.0, 0.0, 0.0));
    // A single sample takes all the weight.
    assert_eq!(weights(Weighting::CmaRanks, &[7.0]).unwrap(), vec![1.0]);
}

#[test]
fn non_finite_costs_get_zero_weight() {
    let p = weights(Weighting::PiBB { h: 10.0 }, &[1.0, f64::NAN, 2.0, f64::INFINITY]).unwrap();
    assert_eq!((p[1], p[3]), (0.0, 0.0));
    assert!(close(p[0] + p[2], 1.0, 1e-15) && p[0] > p[2]);
    assert!(weights(Weighting::CmaRanks, &[f64::NAN, f64::NAN]).is_none());

    let mut es = PiBB::new(config(10.0, 0.05), 1, 2).unwrap();
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    let info = es.tell(&samples, &[1.0, f64::NAN, 3.0]).unwrap();
    assert_eq!(info.non_finite, 1);
    assert!(es.mean().iter().all(|x| x.is_finite()));
    let err = es.tell(&samples, &[f64::NAN; 3]).unwrap_err();
    assert_eq!(err, OptimizerError::NoFiniteCost { samples: 3 });
}

#[test]
fn eigenvalue_floor_clamps_small_directions_only() {
    // The hand example's eigenvalues are 1.46 and 0.648; a floor of 1.0
    // lifts the small one to 1.0 and keeps the large one and the eigenvectors.
    let mut es = PiBB::new(config(1.0, 1.0), 1, 2).unwrap();
    // The initial covariance 0.05 I is already lifted to the floor.
    assert!(close(es.lambdas()[0], 1.0, 1e-12));
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    let cov = es.distributions()[0].covariance().clone();
    let eig = SymmetricEigen::new(cov.clone());
    let mut v: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    v.sort_by(f64::total_cmp);
    assert!(close(v[0], 1.0, 1e-10) && close(v[1], 1.46033850, 1e-8), "{v:?}");
    // The principal direction is unchanged: it is the unclamped matrix's.
    let raw = DMatrix::from_row_slice(2, 2, &[0.69280411, -0.18632372, -0.18632372, 1.41510727]);
    let raw_eig = SymmetricEigen::new(raw);
    let i = raw_eig.eigenvalues.imax();
    let u = raw_eig.eigenvectors.column(i);
    assert!(close((&cov * u).norm(), 1.46033850, 1e-7));
    assert_eq!(
        cov[(0, 1)],
        cov[(1, 0)],
        "rebuilt covariance is exactly symmetric"
    );
}

#[test]
fn ceiling_and_relative_floor() {
    let mut c = config(1.0, 1e-9);
    c.bounds.ceiling = Some(1.0);
    c.bounds.relative_floor = Some(0.9);
    let mut es = PiBB::new(c, 1, 2).unwrap();
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    // 1.46 -> ceiling 1.0; 0.648 -> 0.9 x 1.0.
    let mut v: Vec<f64> = es.distributions()[0].eigenvalues().iter().copied().collect();
    v.sort_by(f64::total_cmp);
    assert!(close(v[0], 0.9, 1e-12) && close(v[1], 1.0, 1e-12), "{v:?}");
}

#[test]
fn diagonal_covariance_drops_the_correlations() {
    let mut c = config(1.0, 1e-9);
    c.covariance = CovarianceForm::Diagonal;
    let mut es = PiBB::new(c, 1, 2).unwrap();
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    let cov = &es.distributions()[0].covariance();
    assert_eq!((cov[(0, 1)], cov[(1, 0)]), (0.0, 0.0));
    assert!(close(cov[(0, 0)], 0.69280411, 1e-8) && close(cov[(1, 1)], 1.41510727, 1e-8));
}

#[test]
fn ask_draws_k_samples_with_the_right_spread_and_mean_first_if_asked() {
    let mut c = {
        let mut c = PiBBConfig::default();
        c.samples = 4000;
        c.lambda_init = 0.5;
        c
    };
    let mut es = PiBB::new(c, 2, 3).unwrap();
    es.set_mean(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(5);
    let s = es.ask(&mut rng);
    assert_eq!(s.len(), 4000);
    for d in 0..6 {
        let mean = s.iter().map(|x| x[d]).sum::<f64>() / 4000.0;
        let var = s.iter().map(|x| (x[d] - mean).powi(2)).sum::<f64>() / 3999.0;
        assert!(close(mean, (d + 1) as f64, 0.05), "dim {d}: mean {mean}");
        assert!(close(var, 0.5, 0.05), "dim {d}: var {var}");
    }
    c.samples = 5;
    c.mean_as_first_sample = true;
    let mut es = PiBB::new(c, 2, 3).unwrap();
    let s = es.ask(&mut rng);
    assert_eq!(s[0], vec![0.0; 6]);
    assert!(s[1].iter().any(|x| *x != 0.0));
}

#[test]
fn same_seed_same_numbers() {
    let run = |seed| {
        let mut es = PiBB::new(PiBBConfig::default(), 3, 4).unwrap();
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(seed);
        for _ in 0..20 {
            let s = es.ask(&mut rng);
            let costs: Vec<f64> = s
                .iter()
                .map(|x| x.iter().map(|v| (v - 1.0).powi(2)).sum())
                .collect();
            es.tell(&s, &costs).unwrap();
        }
        (es.mean().to_vec(), es.lambdas().to_vec())
    };
    assert_eq!(run(11), run(11));
    assert_ne!(run(11), run(12));
}

#[test]
fn bad_configurations_and_calls_are_refused() {
    let bad = [
        {
            let mut c = PiBBConfig::default();
            c.samples = 1;
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.lambda_init = 0.0;
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.weighting = Weighting::PiBB { h: -1.0 };
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.weighting = Weighting::PiBB { h: f64::NAN };
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.weighting = Weighting::CrossEntropy { elites: 21 };
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.bounds = {
                let mut c = Bounds::default();
                c.floor = -0.1;
                c
            };
            c
        },
        {
            let mut c = PiBBConfig::default();
            c.bounds = {
                let mut c = Bounds::default();
                c.ceiling = Some(0.01);
                c
            };
            c
        },
    ];
    for c in bad {
        assert!(PiBB::new(c, 6, 5).is_err(), "{c:?}");
    }
    let mut es = PiBB::new(PiBBConfig::default(), 2, 2).unwrap();
    assert!(matches!(
        es.tell(&[vec![0.0; 4]], &[1.0, 2.0]),
        Err(OptimizerError::LengthMismatch { .. })
    ));
    assert!(matches!(
        es.tell(&[vec![0.0; 3]], &[1.0]),
        Err(OptimizerError::DimensionMismatch { .. })
    ));
}

/// Numeric safety over long random runs: whatever the costs (random, tied,
/// NaN, ±inf, all non-finite), every covariance stays exactly symmetric,
/// finite and positive definite within its bounds, and the mean stays finite.
/// An update whose costs are all non-finite is refused and changes nothing.
#[test]
fn covariances_stay_symmetric_positive_definite_over_long_random_runs() {
    use rand::RngExt;
    let weightings = [
        Weighting::PiBB { h: 10.0 },
        Weighting::PiBB { h: 1e6 },
        Weighting::CrossEntropy { elites: 5 },
        Weighting::CmaRanks,
    ];
    let bounds = [Bounds::default(), Bounds::new(0.05, Some(0.05), Some(10.0))];
    let mut refused = 0;
    for (c, covariance) in [CovarianceForm::Full, CovarianceForm::Diagonal]
        .into_iter()
        .enumerate()
    {
        for (w, &weighting) in weightings.iter().enumerate() {
            for (b, &bounds) in bounds.iter().enumerate() {
                let mut config = PiBBConfig::default();
                config.samples = 20;
                config.lambda_init = 0.05;
                config.weighting = weighting;
                config.covariance = covariance;
                config.bounds = bounds;
                config.mean_as_first_sample = b == 1;
                let mut es = PiBB::new(config, 3, 5).unwrap();
                let seed = (c * 100 + w * 10 + b) as u64;
                let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(seed);
                for update in 0..2000 {
                    let samples = es.ask(&mut rng);
                    let mode = rng.random_range(0..20u32);
                    let costs: Vec<f64> = (0..samples.len())
                        .map(|_| match (mode, rng.random_range(0..20u32)) {
                            (0, _) => f64::NAN,
                            (1, _) => 3.0,
                            (_, 0..=2) => f64::NAN,
                            (_, 3) => f64::INFINITY,
                            (_, 4) => f64::NEG_INFINITY,
                            (_, 5) => rng.random_range(-1.0..1.0) * 1e300,
                            _ => rng.random_range(-10.0..10.0),
                        })
                        .collect();
                    let before = es.distributions().to_vec();
                    match es.tell(&samples, &costs) {
                        Ok(info) => {
                            let nan = costs.iter().filter(|c| !c.is_finite()).count();
                            assert_eq!(info.non_finite, nan);
                            for (k, x) in info.weights.iter().enumerate() {
                                assert!(x.is_finite() && *x >= 0.0, "weight {x}");
                                if !costs[k].is_finite() {
                                    assert_eq!(*x, 0.0, "a non-finite cost gets weight 0");
                                }
                            }
                            assert!((info.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                        }
                        Err(OptimizerError::NoFiniteCost { .. }) => {
                            assert!(costs.iter().all(|c| !c.is_finite()));
                            assert_eq!(
                                es.distributions(),
                                &before[..],
                                "a refused update changes nothing"
                            );
                            refused += 1;
                        }
                        Err(e) => panic!("{e}"),
                    }
                    for (m, d) in es.distributions().iter().enumerate() {
                        let cov = d.covariance();
                        let at =
                            format!("{covariance:?} {weighting:?} bounds {b}, update {update}, joint {m}");
                        assert!(cov.iter().all(|x| x.is_finite()), "{at}: {cov}");
                        assert!(d.mean().iter().all(|x| x.is_finite()), "{at}");
                        for i in 0..5 {
                            for j in 0..i {
                                assert_eq!(cov[(i, j)].to_bits(), cov[(j, i)].to_bits(), "{at}: symmetric");
                                if covariance == CovarianceForm::Diagonal {
                                    assert_eq!(cov[(i, j)], 0.0, "{at}: diagonal");
                                }
                            }
                        }
                        assert!(cov.clone().cholesky().is_some(), "{at}: positive definite {cov}");
                        let eig = SymmetricEigen::new(cov.clone()).eigenvalues;
                        let (lo, hi) = (eig.min(), eig.max());
                        assert!(
                            lo >= bounds.floor * (1.0 - 1e-9),
                            "{at}: smallest eigenvalue {lo}"
                        );
                        if let Some(ceiling) = bounds.ceiling {
                            assert!(hi <= ceiling * (1.0 + 1e-9), "{at}: largest eigenvalue {hi}");
                        }
                        assert!(
                            (d.lambda() - hi).abs() <= 1e-9 * hi,
                            "{at}: lambda {} vs {hi}",
                            d.lambda()
                        );
                    }
                }
            }
        }
    }
    assert!(refused > 100, "all-NaN updates were exercised: {refused}");
}

/// A problem that counts its evaluations and says whether it is
/// deterministic (its cost is a function of theta either way).
struct Counted {
    evaluations: usize,
    deterministic: bool,
}

impl Problem for Counted {
    type Evaluation = f64;
    fn evaluate(&mut self, theta: &[f64]) -> f64 {
        self.evaluations += 1;
        theta.iter().map(|x| (x - 0.5).powi(2)).sum()
    }
    fn is_deterministic(&self) -> bool {
        self.deterministic
    }
}

/// Every update's mean and sample costs, as an observer sees them.
#[derive(Default)]
struct Seen(Vec<(Vec<f64>, f64, Vec<f64>)>);

impl pdff::optim::Observer<f64> for Seen {
    fn observe_update(
        &mut self,
        s: &pdff::optim::UpdateState<'_, f64>,
    ) -> Result<pdff::optim::Flow, pdff::error::ObserverError> {
        self.0
            .push((s.mean.to_vec(), *s.mean_evaluation, s.sample_evaluations.to_vec()));
        Ok(pdff::optim::Flow::Continue)
    }
}

#[test]
fn a_deterministic_problem_is_not_evaluated_again_at_the_mean_as_first_sample() {
    let updates = 30;
    for first_is_mean in [false, true] {
        let config = {
            let mut c = PiBBConfig::default();
            c.samples = 8;
            c.mean_as_first_sample = first_is_mean;
            c
        };
        let mut outcomes = Vec::new();
        for deterministic in [false, true] {
            let mut es = PiBB::new(config, 2, 3).unwrap();
            let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(5);
            let mut problem = Counted {
                evaluations: 0,
                deterministic,
            };
            let mut seen = Seen::default();
            let last = pdff::optim::run(&mut es, &mut problem, updates, &mut rng, &mut [&mut seen]).unwrap();
            // One evaluation of the initial mean, then per update K samples
            // and the new mean, less the first sample when it is the mean
            // of a deterministic problem.
            let reused = usize::from(first_is_mean && deterministic);
            assert_eq!(problem.evaluations, 1 + updates * (8 + 1 - reused));
            if first_is_mean {
                for (mean, mean_cost, costs) in &seen.0 {
                    assert_eq!(costs[0].to_bits(), mean_cost.to_bits());
                    assert_eq!(costs[0].to_bits(), problem.evaluate(mean).to_bits());
                }
            }
            outcomes.push((es.mean().to_vec(), es.lambdas().to_vec(), last.to_bits(), seen.0));
        }
        // Reusing the evaluation changes no number.
        assert_eq!(
            outcomes[0], outcomes[1],
            "first sample is the mean: {first_is_mean}"
        );
    }
}

/// The cross-entropy variant re-centres the covariance on the new mean:
/// the hand example's samples around its new mean (0.32015667, 0.80071549),
/// Σ P_k (θ_k - θ')(θ_k - θ')' = Σ P_k θ_k θ_k' - θ' θ'', for 5 basis sizes
/// (the unrolled kernels and the general one), full and diagonal.
#[test]
fn the_cross_entropy_variant_takes_the_covariance_around_the_new_mean() {
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    let mut c = config(1.0, 1e-9);
    c.covariance_update = CovarianceUpdate::AboutNewMean;
    let mut es = PiBB::new(c, 1, 2).unwrap();
    es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    let (m0, m1) = (0.32015667, 0.80071549);
    let want = [
        [0.69280411 - m0 * m0, -0.18632372 - m0 * m1],
        [-0.18632372 - m0 * m1, 1.41510727 - m1 * m1],
    ];
    let cov = es.distributions()[0].covariance();
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert!(close(cov[(i, j)], *w, 1e-7), "{cov}");
        }
    }
    // Any basis size, two joints, both forms: against the direct formula.
    for b in [1, 3, 5, 9] {
        for form in [CovarianceForm::Full, CovarianceForm::Diagonal] {
            let mut c = config(2.0, 1e-12);
            c.samples = 6;
            c.covariance = form;
            c.covariance_update = CovarianceUpdate::AboutNewMean;
            let mut es = PiBB::new(c, 2, b).unwrap();
            let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(b as u64);
            let samples = es.ask(&mut rng);
            let costs: Vec<f64> = (0..6).map(|k| k as f64).collect();
            let w = weights(Weighting::PiBB { h: 2.0 }, &costs).unwrap();
            es.tell(&samples, &costs).unwrap();
            for m in 0..2 {
                let mean = &es.mean()[m * b..(m + 1) * b];
                let cov = es.distributions()[m].covariance();
                for i in 0..b {
                    for j in 0..b {
                        if form == CovarianceForm::Diagonal && i != j {
                            continue;
                        }
                        let direct: f64 = samples
                            .iter()
                            .zip(&w)
                            .map(|(s, wk)| wk * (s[m * b + i] - mean[i]) * (s[m * b + j] - mean[j]))
                            .sum();
                        assert!(
                            close(
                                cov[(i, j)],
                                direct.max(if i == j { 1e-12 } else { f64::MIN }),
                                1e-12
                            ),
                            "b {b} {form:?} ({i}, {j}): {} vs {direct}",
                            cov[(i, j)]
                        );
                    }
                }
            }
        }
    }
}

/// The fixed-σ control moves the means as PI^BB does and keeps every
/// covariance at `lambda_init I`.
#[test]
fn the_fixed_control_moves_the_mean_and_keeps_the_covariance() {
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    let mut c = config(1.0, 0.05);
    c.lambda_init = 0.3;
    c.covariance_update = CovarianceUpdate::Fixed;
    let mut es = PiBB::new(c, 1, 2).unwrap();
    let mut adaptive = PiBB::new(config(1.0, 0.05), 1, 2).unwrap();
    for _ in 0..3 {
        es.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
        adaptive.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    }
    assert_eq!(es.mean(), adaptive.mean());
    assert!(close(es.lambdas()[0], 0.3, 1e-15), "{:?}", es.lambdas());
    let cov = es.distributions()[0].covariance();
    for (got, want) in cov.iter().zip([0.3, 0.0, 0.0, 0.3]) {
        assert!(close(*got, want, 1e-15), "{cov}");
    }
    // Serialised, the default leaves no trace (fingerprints stay).
    let json = serde_json::to_string(&PiBBConfig::default()).unwrap();
    assert!(!json.contains("covariance_update"), "{json}");
    let json = serde_json::to_string(&c).unwrap();
    assert!(json.contains("\"covariance_update\":\"Fixed\""), "{json}");
    let back: PiBBConfig = serde_json::from_str(&json).unwrap();
    assert_eq!(back, c);
}

#[test]
fn sizes_beyond_memory_are_errors_not_capacity_overflows() {
    use pdff::learn::{Policy, PolicyConfig};
    use pdff::optim::CmaEs;
    let err = PiBB::new(PiBBConfig::default(), 1 << 62, 1)
        .unwrap_err()
        .to_string();
    assert!(err.contains("too many weights"), "{err}");
    assert!(PiBB::new(PiBBConfig::default(), usize::MAX, 2).is_err());
    let mut big_k = PiBBConfig::default();
    big_k.samples = 100_000;
    let err = PiBB::new(big_k, 1000, 5).unwrap_err().to_string();
    assert!(err.contains("at most 50 million numbers"), "{err}");
    assert!(CmaEs::new(20, 0.05, 1 << 62, 4).is_err());
    assert!(CmaEs::new(20, 0.05, 1000, 5).is_err(), "a 5000 x 5000 covariance");
    CmaEs::new(20, 0.05, 6, 5).unwrap();
    assert!(Policy::new(PolicyConfig::default(), 1 << 62).is_err());
    assert!(pdff::analysis::sweep::geometric_lengths(2.0, usize::MAX).is_err());
    assert!(pdff::analysis::pibb_illustration(0.05, usize::MAX, 1).is_err());
    // A row index whose offset overflows is no row (it wrapped to row 0).
    let samples = pdff::optim::Samples::zeros(3, 2);
    assert!(samples.row(2).is_some());
    assert_eq!(samples.row(usize::MAX / 2 + 1), None);
}
