//! Errors crossing into Python.
//!
//! Every [`FiberError`] becomes `fibernet.FiberError`, a subclass of `ValueError`, whose message is
//! the one line the command line prints for the same error (without its `error: ` prefix), and
//! whose `kind` attribute names the variant (`"EtaOutOfRange"`, `"BeyondLock"`, ...).
//!
//! The rendering lives in the binary (`src/cli/mod.rs`, `impl From<FiberError> for UserError`):
//! it maps library parameter names to the command line's flags, a concern the library keeps out
//! of its `Display`. It is reproduced here line for line ([`cli_message`], [`g6`], [`flag`]);
//! `python/tests/test_errors.py` runs the binary on the
//! same bad inputs and asserts the two messages are equal, so the copies cannot drift apart.
//!
//! A Rust panic never unwinds into the interpreter: [`guard`] catches it and raises
//! `RuntimeError("internal error (a Rust panic): ...")`.

use fibernet::FiberError;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The Python exception class (its own module, so that its Python name is `FiberError` beside
/// the library's enum of that name).
mod exception {
    use pyo3::exceptions::PyValueError;
    pyo3::create_exception!(
        fibernet,
        FiberError,
        PyValueError,
        "Bad input or a failed solve in fibernet (a ValueError). `str(e)` is the command line's \
         one-line message for the same error; `e.kind` names the Rust `FiberError` variant \
         (`\"Argument\"` for argument combinations the bindings reject themselves)."
    );
}
pub use exception::FiberError as FiberErrorPy;

/// A number as `%.6g` would print it (a copy of the CLI's `g6`).
pub fn g6(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-4..6).contains(&e) {
        let decimals = (5 - e).max(0) as usize;
        let t = format!("{x:.decimals$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    } else {
        let t = format!("{x:.5e}");
        let (m, ex) = t.split_once('e').unwrap_or((&t, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        format!("{m}e{ex}")
    }
}

/// The command-line flag of a library parameter name (a copy of the CLI's `flag`).
pub fn flag(name: &str) -> String {
    match name {
        "strain scale" => "--max-strain".into(),
        "max_strain" => "--max-strain".into(),
        n => format!("--{}", n.replace('_', "-")),
    }
}

/// The command line's one-line message for `e` (a copy of the CLI's `From<FiberError>`).
pub fn cli_message(e: &FiberError) -> String {
    match e.clone() {
        FiberError::EtaOutOfRange { eta } => {
            format!("--eta must be in (0, 1], got {}", g6(eta))
        }
        FiberError::EpsStarOutOfRange { eps_star } => {
            format!("--eps-star must be > 0 (or inf), got {}", g6(eps_star))
        }
        FiberError::ReducedOutOfRange { reduced } => format!(
            "--reduced must be in (0, 1) and needs a finite --eps-star, got {}",
            g6(reduced)
        ),
        FiberError::StretchOutOfRange { stretch, upper } => format!(
            "--stretch must be in (1, {}), got {}",
            g6(upper),
            g6(stretch)
        ),
        FiberError::OutOfRange { name, range, value } => {
            format!("{} must be in {range}, got {}", flag(name), g6(value))
        }
        FiberError::BeyondLock { stretch, lock } => format!(
            "a fiber reaches its lock: stretch {} at or beyond 1 + eps* = {}",
            g6(stretch),
            g6(lock)
        ),
        other => other.to_string(),
    }
}

/// The variant's name (`"EtaOutOfRange"`), from its `Debug` form.
fn kind(e: &FiberError) -> String {
    let d = format!("{e:?}");
    d.split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap_or("")
        .to_string()
}

/// `fibernet.FiberError` for a library error.
pub fn to_py(e: FiberError) -> PyErr {
    let err = FiberErrorPy::new_err(cli_message(&e));
    let k = kind(&e);
    Python::attach(|py| {
        // Setting an attribute on a fresh exception object cannot fail in practice; if it did,
        // the message alone still reaches the user.
        let _ = err.value(py).setattr("kind", k);
    });
    err
}

/// A `fibernet.FiberError` with a message of the bindings' own (argument combinations the
/// command line rejects through its parser), with `kind = "Argument"`.
pub fn argument(msg: impl Into<String>) -> PyErr {
    let err = FiberErrorPy::new_err(msg.into());
    Python::attach(|py| {
        let _ = err.value(py).setattr("kind", "Argument");
    });
    err
}

/// Extension trait: `.py()?` on a library result.
pub trait IntoPy<T> {
    /// The result with its error as a Python exception.
    fn py(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for Result<T, FiberError> {
    fn py(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

/// Run `f`, turning a Rust panic into `RuntimeError` (never an abort, never a `PanicException`,
/// which derives from `BaseException` and escapes `except Exception`).
pub fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => Err(panic_error(payload)),
    }
}

/// [`guard`] for work done without the GIL: the closure returns a library result, the panic is
/// caught before the GIL is taken back.
pub fn detached<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> Result<T, FiberError> + Send,
) -> PyResult<T> {
    let r = py.detach(|| catch_unwind(AssertUnwindSafe(f)));
    match r {
        Ok(r) => r.py(),
        Err(payload) => Err(panic_error(payload)),
    }
}

fn panic_error(payload: Box<dyn std::any::Any + Send>) -> PyErr {
    let msg = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    PyRuntimeError::new_err(format!(
        "internal error (a Rust panic): {msg}; please report it"
    ))
}
