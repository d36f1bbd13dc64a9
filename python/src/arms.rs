//! `pdff.Morphology` and `pdff.Arm`: URDF arms, posed with numpy arrays.

use std::collections::HashMap;
use std::path::PathBuf;

use numpy::ndarray::{Array2, Array3};
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArray3, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use pdff::model::{Morphology, PaperArm};
use pdff::reproduce::plan::arm_name;
use pdff::sim::Arm;

use crate::errors;

/// A planar arm: its joints, links and where its tip is, loaded from a URDF
/// file (`Morphology.from_urdf`) or one of the paper's three arms
/// (`Morphology.paper`).
#[pyclass(name = "Morphology", module = "pdff", frozen)]
#[derive(Clone)]
pub struct PyMorphology {
    pub inner: Morphology,
    /// Its name in a study: its file's stem (the library's rule,
    /// `pdff::reproduce::plan::arm_name`, as for `urdf=`), or the paper
    /// arm's name.
    pub study_name: String,
}

#[pymethods]
impl PyMorphology {
    /// Loads the arm of a URDF file. `joints`: the joints of a planar
    /// sub-chain (default: every revolute and continuous joint); `lock`: the
    /// angles (rad) of the other joints, as a dict (default 0); `tip`: the
    /// end-effector link (default: the loader's tip rule).
    #[staticmethod]
    #[pyo3(signature = (path, joints=None, lock=None, tip=None))]
    fn from_urdf(
        py: Python<'_>,
        path: PathBuf,
        joints: Option<Vec<String>>,
        lock: Option<HashMap<String, f64>>,
        tip: Option<String>,
    ) -> PyResult<Self> {
        let loader = crate::options::loader(joints, lock, tip);
        let loaded = py.detach(|| loader.file(&path));
        Ok(Self {
            inner: loaded.map_err(errors::morphology)?,
            study_name: arm_name(&path),
        })
    }

    /// One of the paper's three arms, built into pdff: `"human"`,
    /// `"equidistant"` or `"inverted_human"`.
    #[staticmethod]
    fn paper(name: &str) -> PyResult<Self> {
        let arm = PaperArm::ALL
            .into_iter()
            .find(|a| a.name() == name || a.name().replace('_', "-") == name)
            .ok_or_else(|| errors::bad("name", name, "use 'human', 'equidistant' or 'inverted_human'"))?;
        Ok(Self {
            inner: Morphology::paper(arm).map_err(errors::morphology)?,
            study_name: arm.name().to_string(),
        })
    }

    /// The arm's name (the URDF's robot name).
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// Number of joints D.
    #[getter]
    fn dofs(&self) -> usize {
        self.inner.dofs()
    }

    /// Link lengths in the arm's plane (m), shape (D,).
    #[getter]
    fn lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.lengths())
    }

    /// The URDF names of the joints, shoulder first.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// The arm's reach: the sum of its link lengths (m).
    #[getter]
    fn reach(&self) -> f64 {
        self.inner.total_length()
    }

    /// What the loader assumed where the file was silent, one sentence each.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner
            .info()
            .notes
            .iter()
            .map(|n| errors::render(&n.to_string()))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Morphology('{}', dofs={}, reach={:.4})",
            self.inner.name(),
            self.inner.dofs(),
            self.inner.total_length()
        )
    }
}

/// The kinematic arm of a morphology (rapier's forward kinematics, the
/// paper's mode): where its joints and hand are for given joint angles.
#[pyclass(name = "Arm", module = "pdff", frozen)]
pub struct PyArm {
    inner: Arm,
}

/// The postures of `q`: one of shape (D,) or a batch of shape (N, D), as
/// rows, and whether it was a batch.
fn postures(q: &PyArrayLikeDyn<'_, f64, AllowTypeChange>, dofs: usize) -> PyResult<(Vec<Vec<f64>>, bool)> {
    let view = q.as_array();
    match view.ndim() {
        1 if view.len() == dofs => Ok((vec![view.iter().copied().collect()], false)),
        2 if view.shape()[1] == dofs => Ok((
            view.outer_iter()
                .map(|row| row.iter().copied().collect())
                .collect(),
            true,
        )),
        _ => Err(errors::bad(
            "q",
            format!("an array of shape {:?}", q.shape()),
            "give one posture of shape (D,) or a batch of shape (N, D), D the arm's joints",
        )),
    }
}

#[pymethods]
impl PyArm {
    /// The arm of `morphology`.
    #[new]
    fn new(morphology: &PyMorphology) -> PyResult<Self> {
        Ok(Self {
            inner: Arm::new(&morphology.inner).map_err(errors::to_py)?,
        })
    }

    /// Number of joints D.
    #[getter]
    fn dofs(&self) -> usize {
        self.inner.dofs()
    }

    /// The end effector for joint angles `q` (rad): shape (2,) for one
    /// posture of shape (D,), (N, 2) for a batch of shape (N, D).
    fn end_effector<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (rows, batch) = postures(&q, self.inner.dofs())?;
        let tips = py
            .detach(|| {
                rows.iter()
                    .map(|r| self.inner.end_effector(r))
                    .collect::<Result<Vec<_>, _>>()
            })
            .map_err(errors::parameter)?;
        if batch {
            let rows: Vec<Vec<f64>> = tips.iter().map(|t| t.to_vec()).collect();
            Ok(crate::optimizer::matrix(py, &rows, 2).into_any())
        } else {
            Ok(PyArray1::from_slice(py, &tips[0]).into_any())
        }
    }

    /// The positions of the base, every joint and the tip: shape (D + 1, 2)
    /// for one posture, (N, D + 1, 2) for a batch.
    fn joint_positions<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.inner.dofs();
        let (rows, batch) = postures(&q, n)?;
        let points = py
            .detach(|| {
                rows.iter()
                    .map(|r| self.inner.joint_positions(r))
                    .collect::<Result<Vec<_>, _>>()
            })
            .map_err(errors::parameter)?;
        let flat: Vec<f64> = points.iter().flatten().flatten().copied().collect();
        let shape_error =
            |e: numpy::ndarray::ShapeError| errors::raise("PdffError", format!("joint positions: {e}"));
        if batch {
            let array = Array3::from_shape_vec((points.len(), n + 1, 2), flat).map_err(shape_error)?;
            Ok(PyArray3::from_owned_array(py, array).into_any())
        } else {
            let array = Array2::from_shape_vec((n + 1, 2), flat).map_err(shape_error)?;
            Ok(PyArray2::from_owned_array(py, array).into_any())
        }
    }
}
