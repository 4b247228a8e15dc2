//! The fiber laws: `PaperLaw(eta, eps_star)`, `LinearLaw()` and
//! `SaenopyLaw(k, d0, lambda_s, ds)`.

use crate::arrays::{broadcast, out};
use crate::errors::{IntoPy, detached};
use fibernet::{AnyLaw, FiberError, FiberLaw, Law, LinearLaw, PaperLaw, SaenopyLaw};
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

/// saenopy's semi-affine fiber material (`saenopy.materials.SemiAffineFiberMaterial`): the
/// stiffness is `k exp(e/d0)` for `e < 0` (buckling), `k` for `0 <= e < lambda_s` and
/// `k exp((e - lambda_s)/ds)` beyond (strain stiffening); the tension is the integral of the
/// stiffness from `e = 0`, the energy the integral of the tension:
///
/// ```text
/// T = k d0 (exp(e/d0) - 1)                               e < 0
/// T = k e                                                0 <= e < lambda_s
/// T = k lambda_s + k ds (exp((e - lambda_s)/ds) - 1)     e >= lambda_s
/// ```
///
/// `d0=None`: linear compression; `lambda_s=None, ds=None` (both or neither): no stiffening.
/// No lock; the small-strain stiffness is `k` on both sides (`eta = 1`). Stresses are in units
/// of the fiber density (`k` carries the stiffness). saenopy's collagen parameters are
/// `SaenopyLaw(1645, 0.0008, 0.0075, 0.033)`. Raises `fibernet.FiberError` for a value out of
/// its range (the command line's message).
#[pyclass(name = "SaenopyLaw", module = "fibernet", frozen, eq)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PySaenopyLaw {
    /// The law.
    pub inner: SaenopyLaw,
}

#[pymethods]
impl PySaenopyLaw {
    #[new]
    #[pyo3(signature = (k, d0 = None, lambda_s = None, ds = None))]
    fn new(k: f64, d0: Option<f64>, lambda_s: Option<f64>, ds: Option<f64>) -> PyResult<Self> {
        Ok(Self {
            inner: SaenopyLaw::new(k, d0, lambda_s, ds).py()?,
        })
    }

    /// Linear stiffness `k`.
    #[getter]
    fn k(&self) -> f64 {
        self.inner.k()
    }

    /// Buckling decay strain `d0` (`None`: linear compression).
    #[getter]
    fn d0(&self) -> Option<f64> {
        self.inner.d0()
    }

    /// Onset strain of the stiffening `lambda_s` (`None`: no stiffening).
    #[getter]
    fn lambda_s(&self) -> Option<f64> {
        self.inner.lambda_s()
    }

    /// Strain scale of the stiffening `ds` (`None`: no stiffening).
    #[getter]
    fn ds(&self) -> Option<f64> {
        self.inner.ds()
    }

    /// Buckling stiffness ratio `c(0-)/c(0+)` (1).
    #[getter]
    fn eta(&self) -> f64 {
        AnyLaw::Saenopy(self.inner).eta()
    }

    /// Limiting strain (`inf`: no lock).
    #[getter]
    fn eps_star(&self) -> f64 {
        AnyLaw::Saenopy(self.inner).eps_star()
    }

    /// Fiber tension `T(e)` at strain(s) `e` (a number or an array).
    fn tension(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let law = self.inner;
        map_law(py, e, move |e| tensions(&law, e))
    }

    /// Stored energy `U(e) = int_0^e T` at strain(s) `e`.
    fn energy(&self, py: Python<'_>, e: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let law = self.inner;
        map_law(py, e, move |e| energies(&law, e))
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let l = slf.get().inner;
        let py = slf.py();
        let opt = |x: Option<f64>| -> Py<PyAny> { crate::arrays::opt(py, x) };
        Ok((
            slf.get_type(),
            PyTuple::new(
                py,
                [
                    crate::arrays::float(py, l.k()),
                    opt(l.d0()),
                    opt(l.lambda_s()),
                    opt(l.ds()),
                ],
            )?,
        ))
    }

    fn __repr__(&self) -> String {
        saenopy_repr(&self.inner)
    }
}

/// `SaenopyLaw(k=.., d0=.., lambda_s=.., ds=..)` as Python prints it.
pub fn saenopy_repr(l: &SaenopyLaw) -> String {
    let opt = |x: Option<f64>| x.map_or("None".to_string(), py_float);
    format!(
        "SaenopyLaw(k={}, d0={}, lambda_s={}, ds={})",
        py_float(l.k()),
        opt(l.d0()),
        opt(l.lambda_s()),
        opt(l.ds())
    )
}

/// The library law of a Python law object.
///
/// # Errors
/// `TypeError` for anything but `PaperLaw`, `LinearLaw` or `SaenopyLaw`.
pub fn extract_law(law: &Bound<'_, PyAny>) -> PyResult<AnyLaw> {
    if let Ok(l) = law.cast::<PyPaperLaw>() {
        return Ok(AnyLaw::Paper(l.get().inner));
    }
    if law.cast::<PyLinearLaw>().is_ok() {
        return Ok(AnyLaw::Linear(LinearLaw));
    }
    if let Ok(l) = law.cast::<PySaenopyLaw>() {
        return Ok(AnyLaw::Saenopy(l.get().inner));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "law must be a fibernet.PaperLaw, fibernet.LinearLaw or fibernet.SaenopyLaw, got {}",
        law.get_type().name()?
    )))
}

/// The Python object of a library law.
pub fn law_object(py: Python<'_>, law: AnyLaw) -> PyResult<Py<PyAny>> {
    Ok(match law {
        AnyLaw::Paper(l) => Py::new(py, PyPaperLaw { inner: l })?.into_any(),
        AnyLaw::Linear(_) => Py::new(py, PyLinearLaw)?.into_any(),
        AnyLaw::Saenopy(l) => Py::new(py, PySaenopyLaw { inner: l })?.into_any(),
    })
}

/// The paper-family law of `law` (`LinearLaw` as `PaperLaw.material_linear()`), for the
/// problems written for the paper's law only (derivations, discrete networks); saenopy's law is
/// refused with the command line's message.
///
/// # Errors
/// `fibernet.FiberError` (a `ValueError`) for `SaenopyLaw`.
pub fn paper_family(law: AnyLaw) -> PyResult<Law> {
    match law {
        AnyLaw::Paper(l) => Ok(Law::Paper(l)),
        AnyLaw::Linear(l) => Ok(Law::Linear(l)),
        AnyLaw::Saenopy(_) => Err(crate::errors::argument(
            "--law saenopy is not available for this command (it takes --law paper or linear)",
        )),
    }
}
