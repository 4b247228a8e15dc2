//! Small-strain limits of uniaxial stretch (MODEL.md §4; eq:nu0_transcendental, eq:A, eq:B,
//! app:Ezz) and the material-linear constants.
//!
//! At small strain the fiber law is bilinear (`c = 1` taut, `c = eta` buckled) and the stress is
//! `Sigma = C(a0) : eps` with the *cone-split moduli*
//!
//! ```text
//! C_1111 = (2/pi)[(1-eta) C(a0) + 3 pi eta/16],  C(a) = int_0^a cos^4,
//! C_1122 = (2/pi)[(1-eta) A(a0) +   pi eta/16],  A(a) = int_0^a cos^2 sin^2   (eq:A),
//! C_2222 = (2/pi)[(1-eta) B(a0) + 3 pi eta/16],  B(a) = int_0^a sin^4         (eq:B),
//! ```
//!
//! where `a0` is the crossover angle, `tan^2 a0 = -eps_11/eps_22`. Uniaxial stretch has
//! `eps_22 = -nu eps_11`, so `nu = cot^2 a0`, and `Sigma_22 = 0` is eq:nu0_transcendental,
//! `(1-eta)[A - nu B] + (eta pi/16)(1 - 3 nu) = 0`. The small-strain modulus is then
//! `E0_zz = C_1111 - nu C_1122`
//! `     = (2/pi)[(1-eta)(C(a0) - nu A(a0)) + (pi eta/16)(3 - nu)]` (derived in
//! `docs/derivations/e0-zz.md`); at `eta = 1` it is `1/3` (eq:E0lin).
//!
//! `A`, `B` lose digits to cancellation in their printed closed forms for small `a`; below
//! `a = 1/2` they are summed from their Taylor series.

use crate::Number;
use crate::error::FiberError;
use crate::numeric::roots::{Tolerance, newton_in_bracket};
use num_dual::{Dual, Dual64, first_derivative, implicit_derivative};
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI};

const SERIES_BELOW: f64 = 0.5;
const SERIES_TERMS: usize = 16;

/// Taylor coefficients of `A(a) = sum_j A_COEF[j] a^(2j+1)`:
/// `A_COEF[j] = (-1)^(j+1) 16^j / (8 (2j)! (2j+1))` for `j >= 1` (`A_COEF[0] = 0`).
const A_COEF: [f64; SERIES_TERMS] = moment_coefficients(true);
/// Taylor coefficients of `B(a) = sum_j B_COEF[j] a^(2j+1)`:
/// `B_COEF[j] = (-1)^j (16^j - 4^(j+1)) / (8 (2j)! (2j+1))` for `j >= 2` (`B_COEF[0..2] = 0`).
const B_COEF: [f64; SERIES_TERMS] = moment_coefficients(false);

const fn moment_coefficients(is_a: bool) -> [f64; SERIES_TERMS] {
    let mut c = [0.0; SERIES_TERMS];
    let mut j = 1;
    while j < SERIES_TERMS {
        let mut fact = 1.0; // (2j)!
        let mut k = 2;
        while k <= 2 * j {
            fact *= k as f64;
            k += 1;
        }
        let mut p16 = 1.0;
        let mut p4 = 4.0;
        let mut k = 0;
        while k < j {
            p16 *= 16.0;
            p4 *= 4.0;
            k += 1;
        }
        let den = 8.0 * fact * (2 * j + 1) as f64;
        let odd = j % 2 == 1;
        c[j] = if is_a {
            if odd { p16 / den } else { -p16 / den }
        } else if j < 2 {
            0.0
        } else if odd {
            -(p16 - p4) / den
        } else {
            (p16 - p4) / den
        };
        j += 1;
    }
    c
}

/// Sum `sum_j coef[j] a^(2j+1)` by Horner in `a^2`.
fn odd_series<D: Number>(a: D, coef: &[f64; SERIES_TERMS]) -> D {
    let a2 = a * a;
    let mut acc = D::zero();
    for &c in coef.iter().rev() {
        acc = acc * a2 + c;
    }
    acc * a
}

/// `A(a) = int_0^a cos^2 t sin^2 t dt = a/8 - sin(4a)/32` (eq:A).
pub fn moment_a<D: Number>(a: D) -> D {
    if a.re().abs() < SERIES_BELOW {
        odd_series(a, &A_COEF)
    } else {
        a * 0.125 - (a * 4.0).sin() / 32.0
    }
}

/// `B(a) = int_0^a sin^4 t dt = 3a/8 - sin(2a)/4 + sin(4a)/32` (eq:B).
pub fn moment_b<D: Number>(a: D) -> D {
    if a.re().abs() < SERIES_BELOW {
        odd_series(a, &B_COEF)
    } else {
        a * 0.375 - (a * 2.0).sin() * 0.25 + (a * 4.0).sin() / 32.0
    }
}

/// `C(a) = int_0^a cos^4 t dt = 3a/8 + sin(2a)/4 + sin(4a)/32`.
pub fn moment_c<D: Number>(a: D) -> D {
    a * 0.5 + (a * 2.0).sin() * 0.25 - moment_a(a)
}

/// The cone-split moduli `[C_1111, C_1122, C_2222]` of the bilinear medium whose fibers within
/// `|a| < a0` of axis 1 are taut (stiffness 1) and the others buckled (stiffness `eta`); module docs.
pub fn cone_moduli<D: Number>(eta: D, a0: D) -> [D; 3] {
    let one_m = -eta + 1.0;
    let c4 = eta * (3.0 * PI / 16.0);
    let c22 = eta * (PI / 16.0);
    [
        (one_m * moment_c(a0) + c4) * FRAC_2_PI,
        (one_m * moment_a(a0) + c22) * FRAC_2_PI,
        (one_m * moment_b(a0) + c4) * FRAC_2_PI,
    ]
}

/// eq:nu0_transcendental multiplied by `sin^2 a0` (so that it stays finite as `a0 -> 0`), as a
/// function of the crossover angle: `(1-eta)(A s^2 - B c^2) + (eta pi/16)(s^2 - 3 c^2)`.
pub fn nu_c_residual<D: Number>(eta: D, a0: D) -> D {
    let (s, c) = a0.sin_cos();
    let (s2, c2) = (s * s, c * c);
    (-eta + 1.0) * (moment_a(a0) * s2 - moment_b(a0) * c2) + eta * (PI / 16.0) * (s2 - c2 * 3.0)
}

fn check_eta(eta: f64) -> Result<(), FiberError> {
    if eta.is_nan() || eta <= 0.0 || eta > 1.0 {
        return Err(FiberError::EtaOutOfRange { eta });
    }
    Ok(())
}

/// Small-strain crossover angle `alpha0_c(eta)`, the root of [`nu_c_residual`] in `(0, pi/2)`,
/// solved by safeguarded Newton started from the `eta -> 0` or `eta -> 1` law
/// ([`crate::analytic::eta_laws::alpha0_c_start`]) and lifted to dual numbers by implicit
/// differentiation (so `d alpha0_c/d eta` is exact).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn alpha0_c<D: Number>(eta: D) -> Result<D, FiberError> {
    let e = eta.re();
    check_eta(e)?;
    if e < crate::analytic::eta_laws::SMALL_ETA {
        return Ok(crate::analytic::eta_laws::alpha0_c_small_eta(eta));
    }
    let guess = crate::analytic::eta_laws::alpha0_c_start(e);
    let f = |a: f64, with_derivative: bool| {
        if with_derivative {
            Ok(first_derivative(
                |x: Dual64| nu_c_residual(Dual64::from(e), x),
                a,
            ))
        } else {
            Ok((nu_c_residual(e, a), f64::NAN))
        }
    };
    // The residual is -3 pi eta/16 at a0 = 0 and pi/16 at a0 = pi/2.
    let a0 = newton_in_bracket(
        f,
        guess,
        (0.0, -3.0 * PI * e / 16.0),
        (FRAC_PI_2, PI / 16.0),
        Tolerance::default(),
        "alpha0_c",
    )?;
    Ok(lift_root(
        |a: Dual<D>, eta: Dual<D>| nu_c_residual(eta, a),
        a0,
        eta,
    ))
}

/// Lift a root `x0` of `g(x, p) = 0` found in `f64` to the dual type of `p` by implicit
/// differentiation (num-dual's `implicit_derivative`: Newton steps in the dual type, one per
/// derivative order, so the derivatives are exact).
pub(crate) fn lift_root<D: Number>(g: impl Fn(Dual<D>, Dual<D>) -> Dual<D>, x0: f64, p: D) -> D {
    implicit_derivative(|x: Dual<D>, p: &Dual<D>| g(x, *p), x0, &p)
}

/// Small-strain Poisson ratio `nu_c(eta) = cot^2 alpha0_c` (eq:nu0_transcendental):
/// `nu_c(1) = 1/3`, `nu_c -> inf` as `eta -> 0`.
///
/// ```
/// approx::assert_relative_eq!(fibernet::analytic::small_strain::nu_c(1.0).unwrap(), 1.0 / 3.0, max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn nu_c<D: Number>(eta: D) -> Result<D, FiberError> {
    let a0 = alpha0_c(eta)?;
    let (s, c) = a0.sin_cos();
    Ok((c / s).powi(2))
}

/// The buckling ratio at which the small-strain Poisson ratio equals `nu` (the inverse of
/// [`nu_c`]), in closed form: at `a0 = acot(sqrt nu)` eq:nu0_transcendental is linear in `eta`,
/// `eta = (A - nu B) / ((A - nu B) - (pi/16)(1 - 3 nu))`. For `nu = 1` it is
/// `(4 - pi)/(4 + pi) = 0.1201983...`, where the network starts to densify (eq:rho_small).
///
/// ```
/// let e = fibernet::analytic::small_strain::eta_for_nu_c(1.0).unwrap();
/// approx::assert_relative_eq!(e, (4.0 - std::f64::consts::PI) / (4.0 + std::f64::consts::PI), max_relative = 1e-15);
/// approx::assert_relative_eq!(fibernet::analytic::small_strain::nu_c(e).unwrap(), 1.0, max_relative = 1e-14);
/// ```
///
/// # Errors
/// [`FiberError::OutOfRange`] unless `nu > 1/3` (the range of `nu_c` over `eta` in `(0, 1)`;
/// `nu = 1/3` gives `eta = 1`).
pub fn eta_for_nu_c(nu: f64) -> Result<f64, FiberError> {
    // nu_c(1) evaluates to 1/3 within a few ulps (on either side): accept that as eta = 1.
    let third = 1.0 / 3.0;
    if nu.is_nan() || nu < third * (1.0 - 1e-12) || nu.is_infinite() {
        return Err(FiberError::OutOfRange {
            name: "nu_c",
            range: "[1/3, inf)",
            value: nu,
        });
    }
    let a0 = (1.0 / nu.sqrt()).atan();
    let d = moment_a(a0) - nu * moment_b(a0);
    let eta = d / (d - PI / 16.0 * (1.0 - 3.0 * nu));
    Ok(if nu <= third * (1.0 + 1e-12) {
        1.0
    } else {
        eta.min(1.0)
    })
}

/// Small-strain modulus `E0_zz(eta) = lim E_zz` in closed form (module docs); `1/3` at `eta = 1`.
///
/// ```
/// approx::assert_relative_eq!(fibernet::analytic::small_strain::e0_zz(1.0).unwrap(), 1.0 / 3.0, max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn e0_zz<D: Number>(eta: D) -> Result<D, FiberError> {
    let a0 = alpha0_c(eta)?;
    let (s, c) = a0.sin_cos();
    let nu = (c / s).powi(2);
    Ok(
        ((-eta + 1.0) * (moment_c(a0) - nu * moment_a(a0)) + eta * (PI / 16.0) * (-nu + 3.0))
            * FRAC_2_PI,
    )
}

/// Small-strain buckled fraction `1 - 2 alpha0_c/pi`.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn fb_small<D: Number>(eta: D) -> Result<D, FiberError> {
    Ok(-alpha0_c(eta)? * FRAC_2_PI + 1.0)
}

/// Slope of the density ratio at small stretch, `rho/rho0 = 1 + (nu_c - 1)(lz - 1) + ...`
/// (eq:rho_small).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn rho_slope<D: Number>(eta: D) -> Result<D, FiberError> {
    Ok(nu_c(eta)? - 1.0)
}

/// The material-linear constants (app:Ezz), computed from the fourth moments of the isotropic
/// distribution rather than typed in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearConstants {
    /// `C_1111 = C_2222 = <n_1^4> = 3/8`.
    pub c1111: f64,
    /// `C_1122 = <n_1^2 n_2^2> = 1/8`.
    pub c1122: f64,
    /// Lamé `lambda = C_1122 = 1/8` (eq:lame).
    pub lame_lambda: f64,
    /// Lamé `mu = (C_1111 - C_1122)/2 = 1/8` (eq:lame).
    pub lame_mu: f64,
    /// `nu = lambda/(lambda + 2 mu) = 1/3` (eq:nu0lin).
    pub poisson: f64,
    /// `E = C_1111 - C_1122^2/C_2222 = 1/3` (eq:E0lin).
    pub young: f64,
}

/// The material-linear constants: `C_ijkl = (1/8)(d_ij d_kl + d_ik d_jl + d_il d_jk)`.
pub fn linear_constants() -> LinearConstants {
    let [c1111, c1122, c2222] = cone_moduli(1.0, FRAC_PI_2);
    let lame_lambda = c1122;
    let lame_mu = 0.5 * (c1111 - c1122);
    LinearConstants {
        c1111,
        c1122,
        lame_lambda,
        lame_mu,
        poisson: lame_lambda / (lame_lambda + 2.0 * lame_mu),
        young: c1111 - c1122 * c1122 / c2222,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn moments_series_and_closed_forms_agree_at_switch() {
        for &a in &[0.4999999f64, 0.5000001] {
            let closed_a = a * 0.125 - (4.0 * a).sin() / 32.0;
            let closed_b = 0.375 * a - (2.0 * a).sin() / 4.0 + (4.0 * a).sin() / 32.0;
            assert_relative_eq!(moment_a(a), closed_a, max_relative = 1e-14);
            assert_relative_eq!(moment_b(a), closed_b, max_relative = 1e-13);
        }
        // Leading terms a^3/3 and a^5/5.
        let a: f64 = 1e-4;
        assert_relative_eq!(moment_a(a), a.powi(3) / 3.0, max_relative = 1e-7);
        assert_relative_eq!(moment_b(a), a.powi(5) / 5.0, max_relative = 1e-7);
    }

    #[test]
    fn linear_constants_are_appendix_values() {
        let c = linear_constants();
        assert_relative_eq!(c.c1111, 0.375, max_relative = 1e-15);
        assert_relative_eq!(c.c1122, 0.125, max_relative = 1e-15);
        assert_relative_eq!(c.lame_lambda, 0.125, max_relative = 1e-15);
        assert_relative_eq!(c.lame_mu, 0.125, max_relative = 1e-15);
        assert_relative_eq!(c.poisson, 1.0 / 3.0, max_relative = 1e-15);
        assert_relative_eq!(c.young, 1.0 / 3.0, max_relative = 1e-15);
    }

    #[test]
    fn nu_c_rejects_bad_eta() {
        assert!(matches!(nu_c(0.0), Err(FiberError::EtaOutOfRange { .. })));
        assert!(matches!(
            nu_c(f64::NAN),
            Err(FiberError::EtaOutOfRange { .. })
        ));
    }
}
