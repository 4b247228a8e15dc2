//! NumPy inputs and outputs: numbers or arrays in, broadcast together as NumPy does; the loop
//! runs in Rust over owned copies (so that it can run without the GIL), and the results go back
//! as `float` when every input was a number (or a 0-d array), as `float64` arrays of the
//! broadcast shape otherwise.

use crate::errors::argument;
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyFloat;

/// Inputs broadcast to one shape, each as a flat row-major column.
pub struct Broadcast {
    /// `None` when every input was a number.
    pub shape: Option<Vec<usize>>,
    /// One column per input, each of `len()` values.
    pub columns: Vec<Vec<f64>>,
}

/// Read `obj` (a number, a sequence or an array) as a `float64` array.
fn read<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    obj.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>()
        .map_err(|_| {
            PyTypeError::new_err(format!("{name} must be a number or an array of numbers"))
        })
}

/// NumPy's broadcast shape of `shapes`, or the error naming the arguments.
fn broadcast_shape(names: &[&str], shapes: &[Vec<usize>]) -> PyResult<Vec<usize>> {
    let nd = shapes.iter().map(Vec::len).max().unwrap_or(0);
    let mut out = vec![1usize; nd];
    for s in shapes {
        for (i, &d) in s.iter().enumerate() {
            let o = &mut out[nd - s.len() + i];
            if *o == 1 {
                *o = d;
            } else if d != 1 && d != *o {
                return Err(argument(format!(
                    "{} cannot be broadcast together (shapes {:?})",
                    names.join(", "),
                    shapes
                )));
            }
        }
    }
    Ok(out)
}

/// Broadcast the named inputs together.
pub fn broadcast(args: &[(&str, &Bound<'_, PyAny>)]) -> PyResult<Broadcast> {
    let arrays = args
        .iter()
        .map(|(n, o)| read(n, o))
        .collect::<PyResult<Vec<_>>>()?;
    let views: Vec<_> = arrays.iter().map(|a| a.as_array()).collect();
    let shapes: Vec<Vec<usize>> = views.iter().map(|v| v.shape().to_vec()).collect();
    let names: Vec<&str> = args.iter().map(|(n, _)| *n).collect();
    let shape = broadcast_shape(&names, &shapes)?;
    let columns = views
        .iter()
        .map(|v| {
            // broadcast_shape guarantees compatibility.
            let b = v
                .broadcast(IxDyn(&shape))
                .ok_or_else(|| argument("inputs cannot be broadcast together"))?;
            Ok(b.iter().copied().collect())
        })
        .collect::<PyResult<Vec<Vec<f64>>>>()?;
    let scalar = shapes.iter().all(Vec::is_empty);
    Ok(Broadcast {
        shape: (!scalar).then_some(shape),
        columns,
    })
}

/// A result column back to Python: a `float` for scalar inputs, an array of `shape` otherwise.
pub fn out(py: Python<'_>, shape: &Option<Vec<usize>>, v: Vec<f64>) -> PyResult<Py<PyAny>> {
    match shape {
        None => Ok(PyFloat::new(py, v.first().copied().unwrap_or(f64::NAN))
            .into_any()
            .unbind()),
        Some(s) => array(py, s, v),
    }
}

/// A `float64` array of `shape` holding `v` (row-major).
pub fn array(py: Python<'_>, shape: &[usize], v: Vec<f64>) -> PyResult<Py<PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), v)
        .map_err(|e| argument(format!("internal shape error: {e}")))?;
    Ok(a.into_pyarray(py).into_any().unbind())
}

/// A 1-d `float64` array.
pub fn vector(py: Python<'_>, v: Vec<f64>) -> Py<PyAny> {
    v.into_pyarray(py).into_any().unbind()
}

/// A float.
pub fn float(py: Python<'_>, x: f64) -> Py<PyAny> {
    PyFloat::new(py, x).into_any().unbind()
}

/// `None` or a float.
pub fn opt(py: Python<'_>, x: Option<f64>) -> Py<PyAny> {
    match x {
        Some(x) => float(py, x),
        None => py.None(),
    }
}

/// A stack of square matrices from `obj`: `(leading shape, n, matrices row-major)`, `n` 2 or 3
/// (the shape `(..., n, n)`; an `(n, n)` array has an empty leading shape).
pub type Matrices = (Vec<usize>, usize, Vec<Vec<Vec<f64>>>);

/// Read `obj` (a nested sequence or an array of shape `(..., n, n)`, `n` 2 or 3) as [`Matrices`].
pub fn matrices(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Matrices> {
    let a = read(name, obj)?;
    let v = a.as_array();
    let shape = v.shape().to_vec();
    let nd = shape.len();
    let n = if nd >= 2 { shape[nd - 1] } else { 0 };
    if nd < 2 || shape[nd - 2] != n || !(n == 2 || n == 3) {
        return Err(argument(format!(
            "{name} must be a 2 x 2 or 3 x 3 matrix, or a stack of them of shape (..., n, n), got shape {shape:?}"
        )));
    }
    let flat: Vec<f64> = v.iter().copied().collect();
    let mats = flat
        .chunks(n * n)
        .map(|m| m.chunks(n).map(<[f64]>::to_vec).collect())
        .collect();
    Ok((shape[..nd - 2].to_vec(), n, mats))
}
