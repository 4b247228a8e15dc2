//! Adaptive Gauss–Legendre quadrature of a vector of integrands over dual numbers.
//!
//! Each piece between consecutive breakpoints starts as one panel; a panel is accepted when its
//! 16-point Gauss–Legendre value and the sum of the values on its two halves agree (in the real
//! parts of every component) to a tolerance, and is halved otherwise. The accepted value is the
//! sum on the halves, whose error is far below the difference tested (the rule converges
//! geometrically on a panel once the integrand is resolved). The tolerance of a panel is
//! `rtol` times the `L1` norm of the component over all the pieces (estimated from the first
//! pass), shared in proportion to the panel's width, with a floor of a few roundings of the
//! panel's own `L1` norm (below which the difference is noise). The panels follow the real parts
//! only; the dual parts are integrated on the same nodes, and the breakpoints may be dual numbers
//! (a kink of the integrand that moves with the parameters stays at a panel end, so the
//! derivatives are integrated as accurately as the values).

// The loops run over the K components of several parallel arrays at once.
#![allow(clippy::needless_range_loop)]

use crate::Number;
use crate::error::FiberError;
use crate::numeric::quadrature::gauss_legendre;

/// Gauss–Legendre order on each panel.
const ORDER: usize = 16;
/// Most panels refined before giving up.
const MAX_PANELS: usize = 20_000;
/// Rounding floor, in units of the panel's `L1` norm: an integrand whose rounding is amplified
/// (a tension next to its lock, `T ~ 1/gap^2` with `gap` formed by subtraction) is noisy at
/// about `1e-14` of its size.
const NOISE: f64 = 2e-14;

/// One panel: ends, its Gauss–Legendre value, and the `L1` norm of the real parts.
struct Panel<D, const K: usize> {
    lo: D,
    hi: D,
    q: [D; K],
    abs: [f64; K],
}

fn rule<D: Number, const K: usize>(lo: D, hi: D, f: &mut impl FnMut(D) -> [D; K]) -> Panel<D, K> {
    let half = (hi - lo) * 0.5;
    let mid = (hi + lo) * 0.5;
    let mut q = [D::zero(); K];
    let mut abs = [0.0; K];
    for &(x, w) in gauss_legendre(ORDER) {
        let v = f(mid + half * x);
        for k in 0..K {
            q[k] += v[k] * w;
            abs[k] += v[k].re().abs() * w;
        }
    }
    for k in 0..K {
        q[k] *= half;
        abs[k] *= half.re().abs();
    }
    Panel { lo, hi, q, abs }
}

/// `int f` over `[b_0, b_last]`, split at the breakpoints `breaks` (increasing; equal neighbours
/// are skipped), to relative accuracy `rtol` in every component (module docs).
///
/// # Errors
/// [`FiberError::NoConvergence`] if more than 20000 panels would be needed, or the integrand is
/// not finite at a node.
pub fn integrate<D: Number, const K: usize>(
    breaks: &[D],
    rtol: f64,
    f: &mut impl FnMut(D) -> [D; K],
) -> Result<[D; K], FiberError> {
    let mut todo: Vec<Panel<D, K>> = Vec::with_capacity(16);
    let mut scale = [0.0; K];
    let mut total = 0.0;
    for w in breaks.windows(2) {
        if w[1].re() > w[0].re() {
            let p = rule(w[0], w[1], f);
            for k in 0..K {
                scale[k] += p.abs[k];
            }
            total += w[1].re() - w[0].re();
            todo.push(p);
        }
    }
    let mut sum = [D::zero(); K];
    let mut panels = 0;
    while let Some(p) = todo.pop() {
        panels += 1;
        if panels > MAX_PANELS {
            return Err(FiberError::NoConvergence {
                solver: "adaptive quadrature",
                reason: format!(
                    "more than {MAX_PANELS} panels (still refining at [{:e}, {:e}])",
                    p.lo.re(),
                    p.hi.re()
                ),
            });
        }
        let mid = (p.lo + p.hi) * 0.5;
        let left = rule(p.lo, mid, f);
        let right = rule(mid, p.hi, f);
        let share = (p.hi.re() - p.lo.re()) / total;
        let mut ok = true;
        let mut worst = (0usize, 0.0f64, 0.0f64);
        for k in 0..K {
            let two = left.q[k].re() + right.q[k].re();
            let diff = (two - p.q[k].re()).abs();
            if diff.is_nan() {
                return Err(FiberError::NoConvergence {
                    solver: "adaptive quadrature",
                    reason: "the integrand is not finite".into(),
                });
            }
            let tol = (rtol * scale[k] * share).max(NOISE * (left.abs[k] + right.abs[k]));
            if diff > tol {
                ok = false;
                worst = (k, diff, tol);
                break;
            }
        }
        // At the rounding of its ends a panel cannot be refined further: its nodes are rounded
        // (relative noise f'/f times the rounding of x, large next to a pole), so it is accepted
        // when the difference, however noisy, is negligible on the scale of the whole integral.
        let at_rounding = (p.hi.re() - p.lo.re())
            <= 1e-300 + 256.0 * f64::EPSILON * p.hi.re().abs().max(p.lo.re().abs());
        let negligible = at_rounding && worst.1 <= 1e-3 * rtol * scale[worst.0];
        if ok || negligible {
            for k in 0..K {
                sum[k] += left.q[k] + right.q[k];
            }
        } else if at_rounding {
            return Err(FiberError::NoConvergence {
                solver: "adaptive quadrature",
                reason: format!(
                    "a panel shrank to the rounding of its ends at [{:e}, {:e}] (component {}: difference {:e} above the tolerance {:e})",
                    p.lo.re(),
                    p.hi.re(),
                    worst.0,
                    worst.1,
                    worst.2
                ),
            });
        } else {
            todo.push(left);
            todo.push(right);
        }
    }
    Ok(sum)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use num_dual::{Dual64, first_derivative};

    #[test]
    fn layers_and_kinks() {
        // int_0^1 exp(-x/1e-3) dx = 1e-3 (1 - e^-1000); int_0^1 |x - 1/3| dx = 5/18 with the kink
        // given as a breakpoint.
        let r = integrate(&[0.0, 1.0], 1e-14, &mut |x: f64| [(-x / 1e-3).exp()]).unwrap();
        assert_relative_eq!(r[0], 1e-3, max_relative = 1e-14);
        let r = integrate(&[0.0, 1.0 / 3.0, 1.0], 1e-14, &mut |x: f64| {
            [(x - 1.0 / 3.0).abs()]
        })
        .unwrap();
        assert_relative_eq!(r[0], 5.0 / 18.0, max_relative = 1e-14);
    }

    #[test]
    fn moving_breakpoint_differentiates() {
        // F(p) = int_0^1 |x - p| dx = p^2 - p + 1/2, F'(p) = 2p - 1, with the kink at a dual p.
        let p = 0.3;
        let (v, d) = first_derivative(
            |p: Dual64| {
                integrate(
                    &[Dual64::from(0.0), p, Dual64::from(1.0)],
                    1e-14,
                    &mut |x| [if x.re < p.re { p - x } else { x - p }],
                )
                .unwrap()[0]
            },
            p,
        );
        assert_relative_eq!(v, p * p - p + 0.5, max_relative = 1e-14);
        assert_relative_eq!(d, 2.0 * p - 1.0, max_relative = 1e-13);
    }

    #[test]
    fn refuses_nan() {
        assert!(matches!(
            integrate(&[0.0, 1.0], 1e-14, &mut |_x: f64| [f64::NAN]),
            Err(FiberError::NoConvergence { .. })
        ));
    }
}
