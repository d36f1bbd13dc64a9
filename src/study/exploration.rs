//! The relative exploration of one update, in one place: each joint's
//! share `lambda_m / Σ lambda` of the exploration.

/// The relative exploration of one update, `lambda_m / Σ lambda`: each
/// joint's share of the exploration.
pub fn relative_exploration(lambdas: &[f64]) -> Vec<f64> {
    let total: f64 = lambdas.iter().sum();
    lambdas.iter().map(|x| x / total).collect()
}
