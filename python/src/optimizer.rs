//! `pdff.PiBB` (ask/tell on any black-box cost written in Python) and
//! `pdff.minimize` (the one-call form).

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1};
use pyo3::prelude::*;

use pdff::optim::{
    Bounds, CovarianceForm, DEFAULT_ELITES, DEFAULT_FLOOR, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES,
    PiBB, PiBBConfig, Samples, Weighting,
};
use pdff::study::{SessionRng, rng_from_seed};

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

/// `covariance`: `"full"` or `"diagonal"`.
pub fn covariance_form(covariance: &str) -> PyResult<CovarianceForm> {
    match covariance {
        "full" => Ok(CovarianceForm::Full),
        "diagonal" => Ok(CovarianceForm::Diagonal),
        other => Err(errors::bad("covariance", other, "use 'full' or 'diagonal'")),
    }
}

/// `weighting`: `"pibb"` (with eliteness `h`), `"cem"` (with `elites`) or
/// `"cma-es"`.
pub fn weighting(weighting: &str, h: f64, elites: Option<usize>) -> PyResult<Weighting> {
    match weighting {
        "pibb" => Ok(Weighting::PiBB { h }),
        "cem" => Ok(Weighting::CrossEntropy {
            elites: elites.unwrap_or(DEFAULT_ELITES),
        }),
        "cma-es" | "cmaes" => Ok(Weighting::CmaEs),
        other => Err(errors::bad("weighting", other, "use 'pibb', 'cem' or 'cma-es'")),
    }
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
    inner: PiBB,
    rng: SessionRng,
    /// The samples of the last `ask()`, in one buffer (allocated once).
    samples: Samples,
    /// Whether `samples` waits for its costs.
    asked: bool,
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
        config.covariance = covariance_form(covariance)?;
        config.bounds = Bounds::new(floor, relative_floor, ceiling);
        config.mean_as_first_sample = mean_as_first_sample;
        let mut inner = PiBB::new(config, joints, size).map_err(errors::parameter)?;
        inner.set_mean(&mean).map_err(errors::optimizer)?;
        Ok(Self {
            inner,
            rng: rng_from_seed(seed),
            samples: Samples::default(),
            asked: false,
        })
    }

    /// The block-diagonal covariance of the whole parameter vector.
    fn covariance_rows(&self) -> Vec<Vec<f64>> {
        let n = self.inner.dim();
        let mut rows = vec![vec![0.0; n]; n];
        let mut at = 0;
        for d in self.inner.distributions() {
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

    /// Asks for K samples, into the buffer.
    pub fn ask_into_buffer(&mut self) -> &Samples {
        self.inner.ask_into(&mut self.rng, &mut self.samples);
        self.asked = true;
        &self.samples
    }

    /// Tells the costs of the samples last asked.
    pub fn tell_costs(&mut self, costs: &[f64]) -> PyResult<()> {
        if !self.asked {
            return Err(errors::raise(
                "OptimizerError",
                "tell() needs the samples of an ask() first".into(),
            ));
        }
        if costs.len() != self.samples.len() {
            return Err(errors::raise(
                "OptimizerError",
                format!(
                    "tell() got {} costs for the {} samples asked",
                    costs.len(),
                    self.samples.len()
                ),
            ));
        }
        self.inner
            .tell_samples(&self.samples, costs)
            .map_err(errors::optimizer)?;
        self.asked = false;
        Ok(())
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
        let n = self.inner.dim();
        let samples = self.ask_into_buffer();
        let array = Array2::from_shape_vec((samples.len(), n), samples.as_slice().to_vec())
            .map_err(|e| errors::raise("PdffError", format!("samples: {e}")))?;
        Ok(PyArray2::from_owned_array(py, array))
    }

    /// Updates the Gaussians from the costs (shape (K,)) of the samples the
    /// last `ask()` gave. NaN or infinite costs get weight 0; if all are,
    /// `OptimizerError`.
    fn tell(&mut self, costs: PyArrayLike1<'_, f64, AllowTypeChange>) -> PyResult<()> {
        let costs: Vec<f64> = costs.as_array().iter().copied().collect();
        self.tell_costs(&costs)
    }

    /// The current mean, shape (n,).
    #[getter]
    fn mean<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.mean())
    }

    /// The current covariance, block-diagonal, shape (n, n).
    #[getter]
    fn covariance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.covariance_rows(), self.inner.dim())
    }

    /// Each block's exploration magnitude λ (its covariance's largest
    /// eigenvalue), shape (blocks,).
    #[getter]
    fn lambdas<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.lambdas())
    }

    /// Updates done so far.
    #[getter]
    fn updates(&self) -> usize {
        self.inner.updates()
    }

    /// The dimension n of the parameter vector.
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// Samples per update K.
    #[getter]
    fn samples(&self) -> usize {
        self.inner.config().samples
    }

    fn __repr__(&self) -> String {
        format!(
            "PiBB(dim={}, blocks={}, samples={}, updates={})",
            self.inner.dim(),
            self.inner.distributions().len(),
            self.inner.config().samples,
            self.inner.updates()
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
    let mut opt = PyPiBB::build(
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
    let n = opt.inner.dim();
    let mut evaluations = 0usize;
    let mut cost_of = |x: &[f64]| -> PyResult<f64> {
        evaluations += 1;
        f.call1((PyArray1::from_slice(py, x),))?.extract::<f64>()
    };
    let (mut means, mut costs, mut lambdas) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..updates {
        py.check_signals()?;
        means.push(opt.inner.mean().to_vec());
        costs.push(cost_of(opt.inner.mean())?);
        lambdas.push(opt.inner.lambdas().to_vec());
        let rows: Vec<Vec<f64>> = opt.ask_into_buffer().to_rows();
        let sample_costs = rows.iter().map(|r| cost_of(r)).collect::<PyResult<Vec<f64>>>()?;
        opt.tell_costs(&sample_costs)?;
    }
    let x = opt.inner.mean().to_vec();
    let fun = cost_of(&x)?;
    means.push(x.clone());
    costs.push(fun);
    lambdas.push(opt.inner.lambdas().to_vec());
    let blocks = opt.inner.distributions().len();
    Ok(MinimizeResult {
        x: PyArray1::from_vec(py, x).unbind(),
        fun,
        means: matrix(py, &means, n).unbind(),
        costs: PyArray1::from_vec(py, costs).unbind(),
        lambdas: matrix(py, &lambdas, blocks).unbind(),
        evaluations,
    })
}
