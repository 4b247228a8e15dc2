//! Quadrature rules and Carlson's symmetric elliptic integrals, generic over dual numbers.
//!
//! * [`gauss_legendre`]: Gauss–Legendre nodes and weights on `[-1, 1]` from the `gauss-quad` crate
//!   (Bogaert's algorithm), computed once per order and cached. The integrals of this crate sum
//!   over them themselves, so that the integrand and the limits may be dual numbers.
//! * [`carlson_rf`], [`carlson_rd`]: Carlson's `R_F` and `R_D` by the duplication theorem with the
//!   fifth-order series of Carlson (1995, Numer. Algorithms 10, 13–26; DLMF 19.36.1–2). They are
//!   uniformly accurate, including the logarithmic limit in which two arguments vanish, which is
//!   exactly the near-singular layer of the buckled branch of the stress integral.

use crate::Number;
use gauss_quad::legendre::GaussLegendre;
use std::sync::OnceLock;

/// Orders of the Gauss–Legendre rules kept in the cache.
pub const GL_ORDERS: [usize; 8] = [8, 12, 16, 20, 24, 32, 48, 64];

static RULES: [OnceLock<Vec<(f64, f64)>>; 8] = [
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
    OnceLock::new(),
];

/// The cached Gauss–Legendre rule with the smallest order in [`GL_ORDERS`] that is at least `n`
/// (the largest one if `n` exceeds them all), as `(node, weight)` pairs on `[-1, 1]`.
pub fn gauss_legendre(n: usize) -> &'static [(f64, f64)] {
    let idx = GL_ORDERS
        .iter()
        .position(|&m| m >= n)
        .unwrap_or(GL_ORDERS.len() - 1);
    RULES[idx].get_or_init(|| {
        let order = std::num::NonZeroUsize::new(GL_ORDERS[idx]).expect("orders are nonzero");
        GaussLegendre::new(order).as_node_weight_pairs().to_vec()
    })
}

/// `sqrt(x)`, except that an argument that is exactly zero stays zero with its (zero) derivative
/// parts: `R_F(0, y, z)` and `R_D(0, y, z)` are called with a constant zero, whose plain `sqrt`
/// on a dual number would give `0 * inf = NaN` in the derivative.
fn sqrt0<D: Number>(x: D) -> D {
    if x.re() == 0.0 { x } else { x.sqrt() }
}

/// Whether the arguments have drawn together around their mean `a` to within [`CARLSON_TOL`]
/// (judged on the real parts).
fn converged<D: Number>(a: D, args: [D; 3]) -> bool {
    let a = a.re();
    args.iter().all(|v| ((a - v.re()) / a).abs() < CARLSON_TOL)
}

/// Relative spread at which the duplication stops; the truncation error of the fifth-order series
/// is then of order `TOL^6`, below `1e-17`.
const CARLSON_TOL: f64 = 1.5e-3;
/// Hard cap on duplication steps (convergence takes fewer than 30 for any double arguments).
const CARLSON_MAX_STEPS: usize = 60;

/// Carlson's symmetric integral of the first kind,
/// `R_F(x, y, z) = (1/2) int_0^inf dt / sqrt((t+x)(t+y)(t+z))`, for `x, y, z >= 0` with at most one
/// zero.
///
/// ```
/// use fibernet::numeric::quadrature::carlson_rf;
/// // R_F(0, 1, 2) = 1.31102877714605990523... (tools/ref_special.py).
/// approx::assert_relative_eq!(carlson_rf(0.0, 1.0, 2.0), 1.3110287771460599052, max_relative = 2e-16);
/// ```
pub fn carlson_rf<D: Number>(x: D, y: D, z: D) -> D {
    let (mut x, mut y, mut z) = (x, y, z);
    let mut a = (x + y + z) / 3.0;
    for _ in 0..CARLSON_MAX_STEPS {
        if converged(a, [x, y, z]) {
            break;
        }
        let (sx, sy, sz) = (sqrt0(x), sqrt0(y), sqrt0(z));
        let lambda = sx * sy + sy * sz + sz * sx;
        x = (x + lambda) * 0.25;
        y = (y + lambda) * 0.25;
        z = (z + lambda) * 0.25;
        a = (a + lambda) * 0.25;
    }
    let big_x = (a - x) / a;
    let big_y = (a - y) / a;
    let big_z = -(big_x + big_y);
    let e2 = big_x * big_y - big_z * big_z;
    let e3 = big_x * big_y * big_z;
    let series = -e2 * (1.0 / 10.0) + e3 * (1.0 / 14.0) + e2 * e2 * (1.0 / 24.0)
        - e2 * e3 * (3.0 / 44.0)
        + 1.0;
    series / a.sqrt()
}

/// Carlson's symmetric integral of the second kind,
/// `R_D(x, y, z) = (3/2) int_0^inf dt / (sqrt((t+x)(t+y)) (t+z)^(3/2))`, for `x, y >= 0` (not both
/// zero) and `z > 0`.
///
/// ```
/// use fibernet::numeric::quadrature::carlson_rd;
/// // R_D(0, 2, 1) = 1.79721035210338831... (tools/ref_special.py).
/// approx::assert_relative_eq!(carlson_rd(0.0, 2.0, 1.0), 1.7972103521033883112, max_relative = 1e-15);
/// ```
pub fn carlson_rd<D: Number>(x: D, y: D, z: D) -> D {
    let (mut x, mut y, mut z) = (x, y, z);
    let mut a = (x + y + z * 3.0) / 5.0;
    let mut sum = D::zero();
    let mut fac = 1.0;
    for _ in 0..CARLSON_MAX_STEPS {
        if converged(a, [x, y, z]) {
            break;
        }
        let (sx, sy, sz) = (sqrt0(x), sqrt0(y), sqrt0(z));
        let lambda = sx * sy + sy * sz + sz * sx;
        sum += ((z + lambda) * sz).recip() * fac;
        fac *= 0.25;
        x = (x + lambda) * 0.25;
        y = (y + lambda) * 0.25;
        z = (z + lambda) * 0.25;
        a = (a + lambda) * 0.25;
    }
    let big_x = (a - x) / a;
    let big_y = (a - y) / a;
    let big_z = -(big_x + big_y) / 3.0;
    let xy = big_x * big_y;
    let z2 = big_z * big_z;
    let e2 = xy - z2 * 6.0;
    let e3 = (xy * 3.0 - z2 * 8.0) * big_z;
    let e4 = (xy - z2) * z2 * 3.0;
    let e5 = xy * z2 * big_z;
    let series = -e2 * (3.0 / 14.0) + e3 * (1.0 / 6.0) + e2 * e2 * (9.0 / 88.0)
        - e4 * (3.0 / 22.0)
        - e2 * e3 * (9.0 / 52.0)
        + e5 * (3.0 / 26.0)
        + 1.0;
    sum * 3.0 + series * fac / (a * a.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use num_dual::{Dual64, first_derivative};

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        for &n in &GL_ORDERS {
            let rule = gauss_legendre(n);
            assert_eq!(rule.len(), n);
            let deg = 2 * n - 2; // even degree below 2n - 1
            let s: f64 = rule.iter().map(|&(x, w)| w * x.powi(deg as i32)).sum();
            assert_relative_eq!(s, 2.0 / (deg as f64 + 1.0), max_relative = 1e-13);
        }
    }

    #[test]
    fn carlson_reference_values() {
        // tests/data/special_reference.txt, from tools/ref_special.py (mpmath, 40 digits).
        let cases_rf = [
            ((1.0, 2.0, 0.0), 1.311_028_777_146_059_905_232),
            ((2.0, 3.0, 4.0), 0.584_082_841_677_151_706_692_8),
            ((0.0, 1e-40, 1.0), 47.437_996_221_000_804_334_55),
        ];
        for ((x, y, z), r) in cases_rf {
            assert_relative_eq!(carlson_rf(x, y, z), r, max_relative = 2e-16);
        }
        let cases_rd = [
            ((2.0, 3.0, 4.0), 0.165_105_272_942_610_533_486_7),
            ((0.0, 2.0, 1.0), 1.797_210_352_103_388_311_160),
            ((1e-30, 1.0, 1e-30), 1.499_999_999_999_999_874_995e30),
        ];
        for ((x, y, z), r) in cases_rd {
            assert_relative_eq!(carlson_rd(x, y, z), r, max_relative = 4e-16);
        }
    }

    #[test]
    fn carlson_complete_integrals_match_elementary_limits() {
        // R_F(0, y, y) = pi/(2 sqrt y), R_D(0, y, y) = 3 pi/(4 y^(3/2)).
        let y: f64 = 2.5;
        assert_relative_eq!(
            carlson_rf(0.0, y, y),
            std::f64::consts::PI / (2.0 * y.sqrt()),
            max_relative = 1e-15
        );
        assert_relative_eq!(
            carlson_rd(0.0, y, y),
            0.75 * std::f64::consts::PI / y.powf(1.5),
            max_relative = 1e-15
        );
        // Logarithmic limit: R_F(0, t, 1) ~ ln(4/sqrt t) as t -> 0 (DLMF 19.20.3 with corrections
        // O(t ln t)).
        let t: f64 = 1e-40;
        assert_relative_eq!(
            carlson_rf(0.0, t, 1.0),
            (4.0 / t.sqrt()).ln(),
            max_relative = 1e-15
        );
    }

    #[test]
    fn derivatives_stay_finite_with_a_zero_argument() {
        // A constant zero argument (the complete integrals) must not poison the derivative.
        let (_, d) = first_derivative(
            |y: Dual64| carlson_rd(Dual64::from(0.0), y, Dual64::from(2.0)),
            1e-6,
        );
        assert!(d.is_finite());
        let h = 1e-12;
        let fd = (carlson_rd(0.0, 1e-6 + h, 2.0) - carlson_rd(0.0, 1e-6 - h, 2.0)) / (2.0 * h);
        assert_relative_eq!(d, fd, max_relative = 1e-5);
        let (_, d) = first_derivative(
            |y: Dual64| carlson_rf(Dual64::from(0.0), y, Dual64::from(2.0)),
            0.3,
        );
        assert!(d.is_finite());
    }

    #[test]
    fn carlson_derivatives_match_dlmf() {
        // d R_F / dx = -R_D(y, z, x)/6 (DLMF 19.18.1).
        let (y, z) = (0.7, 1.9);
        let x0 = 0.3;
        let (_, d) = first_derivative(
            |x: Dual64| carlson_rf(x, Dual64::from(y), Dual64::from(z)),
            x0,
        );
        assert_relative_eq!(d, -carlson_rd(y, z, x0) / 6.0, max_relative = 1e-13);
    }
}
