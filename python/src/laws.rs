//! The fiber laws: `PaperLaw(eta, eps_star)` and `LinearLaw()`.

use crate::arrays::{broadcast, out};
use crate::errors::{IntoPy, detached};
use fibernet::{FiberError, FiberLaw, Law, LinearLaw, PaperLaw};
use pyo3::prelude::*;
use pyo3::types::{PyTuple, PyType};

/// `T(e)` of `law` at every strain, refusing strains at or beyond the lock.
fn tensions<L: FiberLaw + Sync>(law: &L, e: &[f64]) -> Result<Vec<f64>, FiberError> {
    e.iter()
        .map(|&e| {
            if e.is_nan() {
                return Err(FiberError::NotFinite {
                    name: "e",
                    value: e,
                });
            }
            if let Some(es) = law.lock_strain()
                && e >= es
            {
                return Err(FiberError::BeyondLock {
                    stretch: 1.0 + e,
                    lock: 1.0 + es,
                });
            }
            Ok(law.tension(e))
        })
        .collect()
}

/// `U(e)` of `law` at every strain.
fn energies<L: FiberLaw + Sync>(law: &L, e: &[f64]) -> Result<Vec<f64>, FiberError> {
    tensions(law, e)?;
    Ok(e.iter().map(|&e| law.energy(e)).collect())
}

fn map_law(
    py: Python<'_>,
    e: &Bound<'_, PyAny>,
    f: impl FnOnce(&[f64]) -> Result<Vec<f64>, FiberError> + Send,
) -> PyResult<Py<PyAny>> {
    let b = broadcast(&[("e", e)])?;
    let col = &b.columns[0];
    let v = detached(py, || f(col))?;
    out(py, &b.shape, v)
}

/// The paper's fiber law (eq:stiffness_2D): buckled `T = eta e` for `e < 0`, stiffening
/// `T = e / (1 - e/eps*)^2` for `e >= 0`, so the stiffness `dT/de` jumps from `eta` to 1 at
/// `e = 0` and diverges at the lock `e = eps*`.
///
/// `eta` is in `(0, 1]`; `eps_star > 0`, or `inf` (the default) for the bilinear law
/// `T = e` when taut. Raises `fibernet.FiberError` (a `ValueError`) otherwise.
#[pyclass(name = "PaperLaw", module = "fibernet", frozen, eq)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PyPaperLaw {
    /// The law.
    pub inner: PaperLaw,
}

#[pymethods]
impl PyPaperLaw {
    #[new]
    #[pyo3(signature = (eta, eps_star = f64::INFINITY))]
    fn new(eta: f64, eps_star: f64) -> PyResult<Self> {
        Ok(Self {
            inner: PaperLaw::new(eta, eps_star).py()?,
        })
    }

    /// The bilinear law (`eps* = inf`): `T = e` taut, `T = eta e` buckled.
    #[staticmethod]
    fn bilinear(eta: f64) -> PyResult<Self> {
        Ok(Self {
            inner: PaperLaw::bilinear(eta).py()?,
        })
    }

    /// The material-linear reference `eta = 1, eps* = inf` (`T = e` on both branches).
    #[staticmethod]
    fn material_linear() -> Self {
        Self {
            inner: PaperLaw::material_linear(),
        }
    }

    /// Buckling stiffness ratio `eta = c(0-)/c(0+)`.
    #[getter]
    fn eta(&self) -> f64 {
        self.inner.eta()
    }

    /// Limiting (lock) strain `eps*` (`inf` without stiffening).
    #[getter]
    fn eps_star(&self) -> f64 {
        self.inner.eps_star()
    }

    /// Fiber tension `T(e)` at strain(s) `e` (a number or an array; strains at or beyond `eps*`
    /// raise).
    fn tension(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let law = self.inner;
        map_law(py, e, move |e| tensions(&law, e))
    }

    /// Stored energy `U(e) = int_0^e T`: `eta e^2/2` buckled,
    /// `eps*^2 (u/(1 - u) + ln(1 - u))`, `u = e/eps*`, taut.
    fn energy(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let law = self.inner;
        map_law(py, e, move |e| energies(&law, e))
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let l = slf.get().inner;
        Ok((
            slf.get_type(),
            PyTuple::new(slf.py(), [l.eta(), l.eps_star()])?,
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "PaperLaw(eta={}, eps_star={})",
            py_float(self.inner.eta()),
            py_float(self.inner.eps_star())
        )
    }
}

/// A float as Python's `repr` prints it (shortest round trip; `inf`).
pub fn py_float(x: f64) -> String {
    if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else if x.is_nan() {
        "nan".into()
    } else {
        let s = format!("{x:?}");
        s
    }
}

/// The material-linear law `T = e` on both branches (`eta = 1`, no lock), a separate
/// implementation giving the numbers of `PaperLaw.material_linear()`.
#[pyclass(name = "LinearLaw", module = "fibernet", frozen, eq)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PyLinearLaw;

#[pymethods]
impl PyLinearLaw {
    #[new]
    fn new() -> Self {
        Self
    }

    /// Buckling stiffness ratio (1).
    #[getter]
    fn eta(&self) -> f64 {
        Law::Linear(LinearLaw).eta()
    }

    /// Limiting strain (`inf`: no lock).
    #[getter]
    fn eps_star(&self) -> f64 {
        Law::Linear(LinearLaw).eps_star()
    }

    /// Fiber tension `T(e) = e`.
    fn tension(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        map_law(py, e, |e| tensions(&LinearLaw, e))
    }

    /// Stored energy `U(e) = e^2/2`.
    fn energy(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        map_law(py, e, |e| energies(&LinearLaw, e))
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        Ok((slf.get_type(), PyTuple::empty(slf.py())))
    }

    fn __repr__(&self) -> &'static str {
        "LinearLaw()"
    }
}

/// The library law of a Python law object.
///
/// # Errors
/// `TypeError` for anything but `PaperLaw` or `LinearLaw`.
pub fn extract_law(law: &Bound<'_, PyAny>) -> PyResult<Law> {
    if let Ok(l) = law.cast::<PyPaperLaw>() {
        return Ok(Law::Paper(l.get().inner));
    }
    if law.cast::<PyLinearLaw>().is_ok() {
        return Ok(Law::Linear(LinearLaw));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "law must be a fibernet.PaperLaw or fibernet.LinearLaw, got {}",
        law.get_type().name()?
    )))
}

/// The Python object of a library law.
pub fn law_object(py: Python<'_>, law: Law) -> PyResult<Py<PyAny>> {
    Ok(match law {
        Law::Paper(l) => Py::new(py, PyPaperLaw { inner: l })?.into_any(),
        Law::Linear(_) => Py::new(py, PyLinearLaw)?.into_any(),
    })
}
