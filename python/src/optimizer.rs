//! `pdff.PiBB` (ask/tell on any black-box cost written in Python) and
//! `pdff.minimize` (the one-call form).

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1};
use pyo3::prelude::*;

use pdff::error::ObserverError;
use pdff::optim::{
    Bounds, DEFAULT_ELITES, DEFAULT_FLOOR, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES, Flow, Observer,
    PiBB, PiBBConfig, Search, UpdateState, Weighting,
};
use pdff::study::{SessionRng, WeightingKind, rng_from_seed};

use crate::errors;

/// Rows of equal length as a 2-D array.
pub fn matrix<'py>(py: Python<'py>, rows: &[Vec<f64>], columns: usize) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    match Array2::from_shape_vec((rows.len(), columns), flat) {
        Ok(a) => PyArray2::from_owned_array(py, a),
        // Rows of unequal length never come from the library; an empty array
        // rather than a panic.
        Err(_) => PyArray2::zeros(py, [0, columns], false),
    }
}

/// `weighting` (`"pibb"` with eliteness `h`, `"cem"` with `elites`, or
/// `"cma-es"`), through the library's names.
pub fn weighting(weighting: &str, h: f64, elites: Option<usize>) -> PyResult<Weighting> {
    Ok(
        match weighting.parse::<WeightingKind>().map_err(errors::parameter)? {
            WeightingKind::PiBB => Weighting::PiBB { h },
            WeightingKind::CrossEntropy => Weighting::CrossEntropy {
                elites: elites.unwrap_or(DEFAULT_ELITES),
            },
            _ => Weighting::CmaRanks,
        },
    )
}

/// PI^BB, ask/tell: one covariance-adapting Gaussian per block of the
/// parameter vector (`blocks=None`: one over all of it; `blocks=[5] * 6`:
/// one per joint of a 6-joint arm with 5 basis functions, as in the paper).
///
/// `sigma` is the initial standard deviation (the covariance starts as
/// `sigma**2 * I`; default `sqrt(0.05)`, the paper's). The other options
/// are the library's `PiBBConfig`: `samples` K per update, `covariance`
/// `"full"` or `"diagonal"`, `weighting` `"pibb"` (eliteness `h`), `"cem"`
/// (`elites`) or `"cma-es"`, eigenvalue bounds `floor`, `relative_floor`,
/// `ceiling`, and `mean_as_first_sample` (the 2013 code's). `seed` fixes
/// every sample: the same seed gives the same numbers as the Rust library.
#[pyclass(name = "PiBB", module = "pdff")]
pub struct PyPiBB {
    search: Search,
    rng: SessionRng,
}

impl PyPiBB {
    /// The optimizer of `mean` with these options.
    #[allow(clippy::too_many_arguments)]
    pub fn build(
        mean: Vec<f64>,
        sigma: Option<f64>,
        blocks: Option<Vec<usize>>,
        samples: usize,
        covariance: &str,
        weighting_name: &str,
        h: f64,
        elites: Option<usize>,
        floor: f64,
        relative_floor: Option<f64>,
        ceiling: Option<f64>,
        mean_as_first_sample: bool,
        seed: u64,
    ) -> PyResult<Self> {
        let n = mean.len();
        let (joints, size) = match blocks.as_deref() {
            None => (1, n),
            Some([]) => return Err(errors::bad("blocks", "[]", "give at least one block")),
            Some(b @ [first, ..]) => {
                if b.iter().any(|s| s != first) || b.iter().sum::<usize>() != n {
                    return Err(errors::bad(
                        "blocks",
                        format!("{b:?} for a mean of {n} values"),
                        "blocks must have equal sizes that add up to the mean's length",
                    ));
                }
                (b.len(), *first)
            }
        };
        let lambda_init = match sigma {
            None => DEFAULT_LAMBDA_INIT,
            Some(s) if s.is_finite() && s > 0.0 => s * s,
            Some(s) => return Err(errors::bad("sigma", s, "must be a finite number > 0")),
        };
        if lambda_init < floor {
            return Err(errors::raise(
                "ParameterError",
                format!(
                    "invalid sigma = {}: its variance {lambda_init} is below the eigenvalue floor {floor}, which would \
                     raise it to the floor; give a smaller floor= too",
                    lambda_init.sqrt()
                ),
            ));
        }
        let mut config = PiBBConfig::default();
        config.samples = samples;
        config.lambda_init = lambda_init;
        config.weighting = weighting(weighting_name, h, elites)?;
        config.covariance = covariance.parse().map_err(errors::parameter)?;
        config.bounds = Bounds::new(floor, relative_floor, ceiling);
        config.mean_as_first_sample = mean_as_first_sample;
        let mut inner = PiBB::new(config, joints, size).map_err(errors::parameter)?;
        inner.set_mean(&mean).map_err(errors::optimizer)?;
        Ok(Self {
            search: Search::new(inner),
            rng: rng_from_seed(seed),
        })
    }

    /// The optimizer.
    fn inner(&self) -> &PiBB {
        self.search.optimizer()
    }

    /// The block-diagonal covariance of the whole parameter vector.
    fn covariance_rows(&self) -> Vec<Vec<f64>> {
        let n = self.inner().dim();
        let mut rows = vec![vec![0.0; n]; n];
        let mut at = 0;
        for d in self.inner().distributions() {
            let c = d.covariance();
            for i in 0..c.nrows() {
                for j in 0..c.ncols() {
                    rows[at + i][at + j] = c[(i, j)];
                }
            }
            at += c.nrows();
        }
        rows
    }
}

#[pymethods]
impl PyPiBB {
    #[new]
    #[pyo3(signature = (mean, sigma=None, blocks=None, samples=DEFAULT_SAMPLES, covariance="full", weighting="pibb", h=DEFAULT_H, elites=None, floor=DEFAULT_FLOOR, relative_floor=None, ceiling=None, mean_as_first_sample=false, seed=1))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        mean: PyArrayLike1<'_, f64, AllowTypeChange>,
        sigma: Option<f64>,
        blocks: Option<Vec<usize>>,
        samples: usize,
        covariance: &str,
        weighting: &str,
        h: f64,
        elites: Option<usize>,
        floor: f64,
        relative_floor: Option<f64>,
        ceiling: Option<f64>,
        mean_as_first_sample: bool,
        seed: u64,
    ) -> PyResult<Self> {
        let mean: Vec<f64> = mean.as_array().iter().copied().collect();
        Self::build(
            mean,
            sigma,
            blocks,
            samples,
            covariance,
            weighting,
            h,
            elites,
            floor,
            relative_floor,
            ceiling,
            mean_as_first_sample,
            seed,
        )
    }

    /// K samples to evaluate, shape (K, n).
    fn ask<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.inner().dim();
        let samples = self.search.ask(&mut self.rng).to_vec();
        let array = Array2::from_shape_vec((samples.len() / n.max(1), n), samples)
            .map_err(|e| errors::raise("PdffError", format!("samples: {e}")))?;
        Ok(PyArray2::from_owned_array(py, array))
    }

    /// Updates the Gaussians from the costs (shape (K,)) of the samples the
    /// last `ask()` gave. NaN or infinite costs get weight 0; if all are,
    /// `OptimizerError`.
    fn tell(&mut self, costs: PyArrayLike1<'_, f64, AllowTypeChange>) -> PyResult<()> {
        let costs: Vec<f64> = costs.as_array().iter().copied().collect();
        self.search.tell(&costs).map_err(errors::optimizer)
    }

    /// The current mean, shape (n,).
    #[getter]
    fn mean<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner().mean())
    }

    /// The current covariance, block-diagonal, shape (n, n).
    #[getter]
    fn covariance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.covariance_rows(), self.inner().dim())
    }

    /// Each block's exploration magnitude λ (its covariance's largest
    /// eigenvalue), shape (blocks,).
    #[getter]
    fn lambdas<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner().lambdas())
    }

    /// Updates done so far.
    #[getter]
    fn updates(&self) -> usize {
        self.inner().updates()
    }

    /// The dimension n of the parameter vector.
    #[getter]
    fn dim(&self) -> usize {
        self.inner().dim()
    }

    /// Samples per update K.
    #[getter]
    fn samples(&self) -> usize {
        self.inner().config().samples
    }

    fn __repr__(&self) -> String {
        format!(
            "PiBB(dim={}, blocks={}, samples={}, updates={})",
            self.inner().dim(),
            self.inner().distributions().len(),
            self.inner().config().samples,
            self.inner().updates()
        )
    }
}

/// What `pdff.minimize` found, with its history.
#[pyclass(module = "pdff", frozen, get_all)]
pub struct MinimizeResult {
    /// The final mean, shape (n,).
    pub x: Py<PyArray1<f64>>,
    /// Its cost.
    pub fun: f64,
    /// The mean before every update and the final one, shape (U + 1, n).
    pub means: Py<PyArray2<f64>>,
    /// The cost of the mean before every update and the final one, shape (U + 1,).
    pub costs: Py<PyArray1<f64>>,
    /// Each block's λ before every update and after the last, shape (U + 1, blocks).
    pub lambdas: Py<PyArray2<f64>>,
    /// How many times the cost function was called.
    pub evaluations: usize,
}

#[pymethods]
impl MinimizeResult {
    fn __repr__(&self) -> String {
        format!(
            "MinimizeResult(fun={}, evaluations={})",
            self.fun, self.evaluations
        )
    }
}

/// Minimises `f` (a function of a 1-D numpy array returning a float) from
/// `x0` with PI^BB over `updates` updates of K samples; `options` are
/// `PiBB`'s (`sigma`, `blocks`, `samples`, `covariance`, `weighting`, `h`,
/// `elites`, `floor`, `relative_floor`, `ceiling`, `seed`). Each update
/// evaluates the mean once and the K samples once.
#[pyfunction]
#[pyo3(signature = (f, x0, updates=100, sigma=None, blocks=None, samples=DEFAULT_SAMPLES, covariance="full", weighting="pibb", h=DEFAULT_H, elites=None, floor=DEFAULT_FLOOR, relative_floor=None, ceiling=None, seed=1))]
#[allow(clippy::too_many_arguments)]
pub fn minimize(
    py: Python<'_>,
    f: Bound<'_, PyAny>,
    x0: PyArrayLike1<'_, f64, AllowTypeChange>,
    updates: usize,
    sigma: Option<f64>,
    blocks: Option<Vec<usize>>,
    samples: usize,
    covariance: &str,
    weighting: &str,
    h: f64,
    elites: Option<usize>,
    floor: f64,
    relative_floor: Option<f64>,
    ceiling: Option<f64>,
    seed: u64,
) -> PyResult<MinimizeResult> {
    if updates == 0 {
        return Err(errors::bad("updates", 0, "need at least one update"));
    }
    let mean: Vec<f64> = x0.as_array().iter().copied().collect();
    let opt = PyPiBB::build(
        mean,
        sigma,
        blocks,
        samples,
        covariance,
        weighting,
        h,
        elites,
        floor,
        relative_floor,
        ceiling,
        false,
        seed,
    )?;
    let mut rng = opt.rng;
    let mut pibb = opt.search.optimizer().clone();
    let n = pibb.dim();
    let blocks = pibb.distributions().len();
    // The cost function in Python: the first exception it raises is kept
    // (every later evaluation is NaN, so that the run stops at once).
    let mut failure: Option<PyErr> = None;
    let mut evaluations = 0usize;
    let mut cost = |x: &[f64]| -> f64 {
        if failure.is_some() {
            return f64::NAN;
        }
        evaluations += 1;
        match f
            .call1((PyArray1::from_slice(py, x),))
            .and_then(|v| v.extract::<f64>())
        {
            Ok(c) => c,
            Err(e) => {
                failure = Some(e);
                f64::NAN
            }
        }
    };
    let mut history = History::default();
    let outcome = pdff::optim::run(&mut pibb, &mut cost, updates, &mut rng, &mut [&mut history]);
    if let Some(e) = failure.take() {
        return Err(e);
    }
    if let Some(e) = history.interrupt.take() {
        return Err(e);
    }
    let fun = outcome.map_err(errors::to_py)?;
    let History {
        mut means,
        mut costs,
        mut lambdas,
        ..
    } = history;
    let x = pibb.mean().to_vec();
    means.push(x.clone());
    costs.push(fun);
    lambdas.push(pibb.lambdas().to_vec());
    Ok(MinimizeResult {
        x: PyArray1::from_vec(py, x).unbind(),
        fun,
        means: matrix(py, &means, n).unbind(),
        costs: PyArray1::from_vec(py, costs).unbind(),
        lambdas: matrix(py, &lambdas, blocks).unbind(),
        evaluations,
    })
}

/// What `minimize` keeps of every update, through the library's run loop;
/// it stops the run on Ctrl-C.
#[derive(Default)]
struct History {
    means: Vec<Vec<f64>>,
    costs: Vec<f64>,
    lambdas: Vec<Vec<f64>>,
    interrupt: Option<PyErr>,
}

impl Observer<f64> for History {
    fn observe_update(&mut self, s: &UpdateState<'_, f64>) -> Result<Flow, ObserverError> {
        self.means.push(s.mean.to_vec());
        self.costs.push(*s.mean_evaluation);
        self.lambdas.push(s.lambdas.to_vec());
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            let message = e.to_string();
            self.interrupt = Some(e);
            return Err(ObserverError::new(message));
        }
        Ok(Flow::Continue)
    }
}
