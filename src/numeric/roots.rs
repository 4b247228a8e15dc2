//! A safeguarded Newton–bisection root finder for scalar equations.
//!
//! Why not the `roots` crate (see `docs/DEPENDENCIES.md`): its solvers judge convergence with one
//! absolute tolerance for both `x` and `f`, so for residuals that are small in scale (the uniaxial
//! residual carries a factor `lx/lz`, the small-strain residuals a factor of the strain) they accept
//! a bracket end as the root. This solver
//! * takes Newton steps with an exact derivative (from dual numbers), falling back to bisection
//!   whenever a step leaves the bracket or does not halve it;
//! * stops on the *step* in `x`, relative and absolute, never on the size of `f`;
//! * confirms the root before returning it: `f` changes sign across `[x - h, x + h]` with `h` the
//!   final tolerance (or `f(x) = 0` exactly), otherwise it reports failure.

use crate::Number;
use crate::error::FiberError;
use num_dual::Dual64;

/// A scalar residual as the solver sees it: `eval(x, true)` gives `(f(x), f'(x))`,
/// `eval(x, false)` may skip the derivative (anything in its place), which the bracket search and
/// the final confirmation use.
///
/// Closures `FnMut(f64, bool) -> Result<(f64, f64), FiberError>` are residuals (for equations
/// whose derivative comes from elsewhere, e.g. the rate of an ODE event); a residual written once
/// generic over the number type is one through [`Ad`].
pub trait Residual {
    /// The value, and with `with_derivative` the derivative.
    ///
    /// # Errors
    /// The model's, passed on by the solver.
    fn eval(&mut self, x: f64, with_derivative: bool) -> Result<(f64, f64), FiberError>;
}

impl<F: FnMut(f64, bool) -> Result<(f64, f64), FiberError>> Residual for F {
    fn eval(&mut self, x: f64, with_derivative: bool) -> Result<(f64, f64), FiberError> {
        self(x, with_derivative)
    }
}

/// A residual written once, generic over [`Number`]: the solver evaluates it as `f64` where it
/// needs a value and as a dual number where it needs the derivative too (wrap it in [`Ad`]).
pub trait GenericResidual {
    /// `f(x)` in any number type.
    ///
    /// # Errors
    /// The model's.
    fn residual<D: Number>(&self, x: D) -> Result<D, FiberError>;
}

/// The [`Residual`] of a [`GenericResidual`]: values in `f64`, derivatives by one `Dual64`.
#[derive(Debug, Clone, Copy)]
pub struct Ad<R>(pub R);

impl<R: GenericResidual> Residual for Ad<R> {
    fn eval(&mut self, x: f64, with_derivative: bool) -> Result<(f64, f64), FiberError> {
        if with_derivative {
            let v = self.0.residual(Dual64::from_re(x).derivative())?;
            Ok((v.re, v.eps))
        } else {
            Ok((self.0.residual(x)?, f64::NAN))
        }
    }
}

/// Stopping tolerances on the step in `x`: stop when `|dx| <= abs + rel |x|`.
#[derive(Debug, Clone, Copy)]
pub struct Tolerance {
    /// Absolute part.
    pub abs: f64,
    /// Relative part.
    pub rel: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self {
            abs: 1e-300,
            rel: 4.0 * f64::EPSILON,
        }
    }
}

/// Find a root of `f` in the bracket `[lo, hi]` (with `f(lo)`, `f(hi)` of opposite signs), starting
/// from `x0`. `f(x, true)` returns the value and the derivative; `f(x, false)` may skip the
/// derivative (return anything in its place), which the bracket checks and the final confirmation
/// use.
///
/// ```
/// use fibernet::numeric::roots::{newton_bracketed, Tolerance};
/// // A residual scaled by 1e-30: a solver that stops on small |f| would accept x = 0.
/// let f = |x: f64, _: bool| Ok::<_, fibernet::FiberError>((1e-30 * (x * x - 2.0), 2e-30 * x));
/// let r = newton_bracketed(f, 1.0, 0.0, 2.0, Tolerance::default(), "doc").unwrap();
/// approx::assert_relative_eq!(r, 2f64.sqrt(), max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::NoConvergence`] if the bracket does not bracket a sign change, if `f` is not
/// finite, or if no confirmed root is found in 300 steps; errors of `f` are passed on.
pub fn newton_bracketed<R: Residual>(
    mut f: R,
    x0: f64,
    lo: f64,
    hi: f64,
    tol: Tolerance,
    solver: &'static str,
) -> Result<f64, FiberError> {
    let (flo, _) = f.eval(lo, false)?;
    let (fhi, _) = f.eval(hi, false)?;
    newton_in_bracket(f, x0, (lo, flo), (hi, fhi), tol, solver)
}

/// As [`newton_bracketed`], with the residuals at the bracket ends already known.
///
/// # Errors
/// As [`newton_bracketed`].
pub fn newton_in_bracket<R: Residual>(
    mut f: R,
    x0: f64,
    (lo, flo): (f64, f64),
    (hi, fhi): (f64, f64),
    tol: Tolerance,
    solver: &'static str,
) -> Result<f64, FiberError> {
    let fail = |reason: String| FiberError::NoConvergence { solver, reason };
    if flo == 0.0 {
        return Ok(lo);
    }
    if fhi == 0.0 {
        return Ok(hi);
    }
    if !(flo.is_finite() && fhi.is_finite()) || flo.signum() == fhi.signum() {
        return Err(fail(format!(
            "no sign change on [{lo:e}, {hi:e}]: f = {flo:e}, {fhi:e}"
        )));
    }
    // Orient so that f(a) < 0 < f(b).
    let (mut a, mut b) = if flo < 0.0 { (lo, hi) } else { (hi, lo) };
    // Start at x0 if it lies in the closed bracket (a good start is often a bracket end).
    let mut x = if x0 >= lo.min(hi) && x0 <= lo.max(hi) {
        x0
    } else {
        0.5 * (lo + hi)
    };
    // As in Numerical Recipes' rtsafe: bisect when the Newton step leaves the bracket or is not
    // at most half the step before last (slow convergence).
    let mut dx_old = (b - a).abs();
    let mut dx = dx_old;
    for _ in 0..300 {
        let (fx, dfx) = f.eval(x, true)?;
        if !fx.is_finite() {
            return Err(fail(format!("residual is not finite at x = {x:e}")));
        }
        if fx == 0.0 {
            return Ok(x);
        }
        if fx < 0.0 {
            a = x
        } else {
            b = x
        }
        let newton = x - fx / dfx;
        let inside = dfx.is_finite() && dfx != 0.0 && (newton - a) * (newton - b) < 0.0;
        let width = (b - a).abs();
        let fast = (newton - x).abs() <= 0.5 * dx_old;
        dx_old = dx;
        let x_new = if inside && fast {
            newton
        } else {
            0.5 * (a + b)
        };
        let step = (x_new - x).abs();
        dx = step;
        let h = tol.abs + tol.rel * x_new.abs();
        if width <= h {
            // The bracket itself (ends of opposite sign) is within the tolerance.
            return Ok(x_new);
        }
        let (x_prev, f_prev) = (x, fx);
        x = x_new;
        if step <= h {
            return confirm(&mut f, x, h, (x_prev, f_prev), (a, b), solver);
        }
    }
    Err(fail("300 steps without convergence".into()))
}

/// Confirm the converged Newton iterate `x` by a sign change of the residual within a few `h`;
/// where the residual's rounding noise is larger than its change over that distance (a residual
/// computed by quadrature, near a root of tiny slope), bisect the bracket `(a, b)` instead.
fn confirm<R: Residual>(
    f: &mut R,
    x: f64,
    h: f64,
    (x_prev, f_prev): (f64, f64),
    (a, b): (f64, f64),
    solver: &'static str,
) -> Result<f64, FiberError> {
    // Cheapest proof: the last evaluated point x_prev is within h of x; one evaluation just past
    // x, away from x_prev, with the opposite sign brackets the root in a 2h-wide interval.
    let d = if x >= x_prev { 1.0 } else { -1.0 };
    let reach = h.max((x - x_prev).abs()).max(4.0 * f64::EPSILON * x.abs());
    let (fa, _) = f.eval(x + d * reach, false)?;
    if fa == 0.0 || fa.signum() != f_prev.signum() {
        return Ok(x);
    }
    let (fx, _) = f.eval(x, false)?;
    if fx == 0.0 {
        return Ok(x);
    }
    // Widen h by a few ulps so that x +- h are distinct doubles; the residual must have the
    // opposite sign on one side within h.
    let h = h.max(4.0 * f64::EPSILON * x.abs()).max(f64::MIN_POSITIVE);
    for k in 0..4 {
        let hk = h * 4f64.powi(k);
        for side in [-1.0, 1.0] {
            let (fs, _) = f.eval(x + side * hk, false)?;
            if fs == 0.0 || fs.signum() != fx.signum() {
                return Ok(x);
            }
        }
    }
    // The residual's rounding noise exceeds its change over 64 h about `x`. Bisection of the
    // bracket keeps `f(a) < 0 < f(b)` at every step, so it ends at a sign change of the computed
    // residual within `h`: a root to the residual's own rounding level (at most ~2100 halvings,
    // from the widest bracket of doubles to the narrowest).
    let (mut a, mut b) = (a, b);
    for _ in 0..2200 {
        let m = 0.5 * (a + b);
        let hm = h.max(4.0 * f64::EPSILON * m.abs());
        if (b - a).abs() <= 2.0 * hm || m == a || m == b {
            return Ok(m);
        }
        let (fm, _) = f.eval(m, false)?;
        if fm == 0.0 {
            return Ok(m);
        }
        if !fm.is_finite() {
            break;
        }
        if fm < 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    Err(FiberError::NoConvergence {
        solver,
        reason: format!("no sign change of the residual around x = {x:e}"),
    })
}

#[cfg(test)]
mod generic_tests {
    use super::*;

    struct Cubic(f64);
    impl GenericResidual for Cubic {
        fn residual<D: Number>(&self, x: D) -> Result<D, FiberError> {
            Ok(x * x * x - x.sin() * self.0 - 2.0)
        }
    }

    #[test]
    fn a_generic_residual_is_solved_with_its_dual_derivative() {
        let mut r = Ad(Cubic(0.5));
        // The derivative from the dual number matches a central difference.
        for x in [0.3, 1.1, 2.0] {
            let (_, d) = r.eval(x, true).unwrap();
            let h = 1e-6;
            let fd =
                (r.eval(x + h, false).unwrap().0 - r.eval(x - h, false).unwrap().0) / (2.0 * h);
            assert!((d - fd).abs() < 1e-8 * d.abs(), "{d} vs {fd}");
        }
        let x = newton_bracketed(Ad(Cubic(0.5)), 1.0, 0.0, 3.0, Tolerance::default(), "t").unwrap();
        assert!(Cubic(0.5).residual(x).unwrap().abs() < 1e-14);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_tiny_scaled_root() {
        let f = |x: f64, _: bool| Ok((1e-300 * (x - 0.3), 1e-300));
        let r = newton_bracketed(f, 0.9, 0.0, 1.0, Tolerance::default(), "t").unwrap();
        assert!((r - 0.3).abs() < 1e-15);
    }

    #[test]
    fn survives_bad_derivative() {
        // Derivative deliberately wrong: must still converge by bisection.
        let f = |x: f64, _: bool| Ok((x.powi(3) - 0.001, 1e-9));
        let r = newton_bracketed(f, 0.5, -1.0, 1.0, Tolerance::default(), "t").unwrap();
        assert!((r - 0.1).abs() < 1e-15);
    }

    /// A residual computed with a bias (a quadrature's rounding): just left of its true root
    /// `c` it sits on a plateau of tiny positive values, `1e-19`, for a width of `1e-9`, where
    /// the Newton step `f/f'` is below the tolerance but no sign change lies within 64 h. The
    /// bisection of the bracket then finds the computed residual's sign change, at the
    /// plateau's left end. (Before the bisection was added, this failed with "no sign change".)
    #[test]
    fn a_biased_residual_is_bisected_to_its_sign_change() {
        let c = 0.3;
        let f = |x: f64, _: bool| {
            let v = if x >= c {
                1e-3 * (x - c) + 1e-19
            } else if x > c - 1e-9 {
                1e-19
            } else {
                1e-3 * (x - c + 1e-9)
            };
            Ok((v, 1e-3))
        };
        let tol = Tolerance {
            abs: 0.0,
            rel: 4.0 * f64::EPSILON,
        };
        let r = newton_bracketed(f, 0.9, 0.0, 1.0, tol, "t").unwrap();
        assert!((r - (c - 1e-9)).abs() < 1e-15, "{r}");
    }

    #[test]
    fn reports_missing_sign_change() {
        let f = |x: f64, _: bool| Ok((x * x + 1.0, 2.0 * x));
        assert!(matches!(
            newton_bracketed(f, 0.0, -1.0, 1.0, Tolerance::default(), "t"),
            Err(FiberError::NoConvergence { .. })
        ));
    }
}
