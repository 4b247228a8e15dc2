//! Far field of the contracting cell (MODEL.md §6; appendix "Far-Field Decay": eq:ff_ac_beta,
//! eq:ff_beta, eq:ff_Crrrr, eq:ff_Cphiphiphiphi, eq:ff_k, eq:ff_S, eq:ff_rho).
//!
//! Far from the cell the strains are small and the law is bilinear; the displacement decays as
//! `u ~ R^-n`, so `eps_r/eps_phi = -n` and the crossover satisfies `tan^2 a0 = n`. Equilibrium
//! then requires `n^2 = C_pppp(a0)/C_rrrr(a0)` with the cone-split fourth moments of
//! [`crate::analytic::small_strain::cone_moduli`]. Eliminating `n`:
//!
//! ```text
//! H(a0) = sin^4 a0 C_rrrr(a0) - cos^4 a0 C_pppp(a0) = 0,   n = tan^2 a0,
//! ```
//!
//! a closed condition in elementary functions of `a0` that depends on `eta` alone: `n(1) = 1`.
//! Decay laws (eq:ff_k, eq:ff_S, eq:ff_rho): `k - 1 ~ -(n+1) u/R`, `S ~ (k-1)/2`,
//! `rho/rho0 - 1 ~ -(1-n) u/R`; the far-field buckled fraction is `1 - (2/pi) atan(sqrt n)`.
//!
//! **Second order: the curvature `h`** of the invariant curve `eps_r = n eps + h eps^2`
//! (`eps = -eps_phi = |u|/R`; `far_field_curve` of the asymptotic layer, which computes it from the full
//! kernel by dual numbers) in closed form, [`curvature`]:
//!
//! ```text
//! h = [ -2 W + (3n - 1)(n + 1) C_rrpp - 6 n^2 (n + 1) C_rrrr ] / (2 (3n + 1) C_rrrr),
//! W = (2/pi) [ (tau_t - 1/2 - p) w_t + eta (tau_b - 1/2 - p) w_b ],
//! w_t = int_0^a0 L^2 (1 + 2n cos^2 a) da,  w_b = int_a0^{pi/2} (the same),  L = n cos^2 a - sin^2 a,
//! w_t = (5n^3 + n^2 - n + 3) a0/8 + sqrt(n) (15n^3 + 13n^2 - 3n - 9)/(24 (n + 1)),
//! w_t + w_b = pi (n + 1)(5n^2 - 4n + 3)/16,
//! ```
//!
//! with `p` the kernel exponent (1 virial, 2 unit) and `T = e (1 + tau_t e + ...)` taut,
//! `eta e (1 + tau_b e + ...)` buckled (`tau_t = 2/eps*`, `tau_b = 0` for the paper's law). The
//! derivation is in `docs/derivations/far-field.md` (steps 12 to 16). At `eta = 1` (`n = 1`,
//! `a0 = pi/4`) it reduces to `h = (2p - 3)/3 - (2 tau_t/3)(1/2 + 2/(3 pi))`: `-1/3` for the
//! material-linear virial law. As `eta -> 0`, `h = -n/6 + O(n^2)` for every kernel and law.

use crate::Number;
use crate::analytic::small_strain::{cone_moduli, lift_root};
use crate::error::FiberError;
use crate::numeric::quadrature::gauss_legendre;
use crate::numeric::roots::{Tolerance, newton_in_bracket};
use num_dual::{Dual, Dual64, first_derivative};
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2};

/// The far-field condition `H(a0) = sin^4 a0 C_rrrr - cos^4 a0 C_pppp` (module docs).
pub fn far_field_residual<D: Number>(eta: D, a0: D) -> D {
    let (s, c) = a0.sin_cos();
    let [c1111, _, c2222] = cone_moduli(eta, a0);
    s.powi(4) * c1111 - c.powi(4) * c2222
}

/// Far-field crossover angle `alpha0_far(eta) = atan(sqrt n)`, by safeguarded Newton from the
/// `eta -> 0` or `eta -> 1` law ([`crate::analytic::eta_laws::alpha0_far_start`]), lifted to
/// dual numbers by implicit differentiation.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn alpha0_far<D: Number>(eta: D) -> Result<D, FiberError> {
    let e = eta.re();
    if e.is_nan() || e <= 0.0 || e > 1.0 {
        return Err(FiberError::EtaOutOfRange { eta: e });
    }
    if e < crate::analytic::eta_laws::SMALL_ETA {
        return Ok(crate::analytic::eta_laws::n_small_eta(eta).sqrt().atan());
    }
    let guess = crate::analytic::eta_laws::alpha0_far_start(e);
    let f = |a: f64, with_derivative: bool| {
        if with_derivative {
            Ok(first_derivative(
                |x: Dual64| far_field_residual(Dual64::from(e), x),
                a,
            ))
        } else {
            Ok((far_field_residual(e, a), f64::NAN))
        }
    };
    // The residual is -C_pppp(0) = -3 eta/8 at a0 = 0 and C_rrrr(pi/2) = 3/8 at a0 = pi/2.
    let a0 = newton_in_bracket(
        f,
        guess,
        (0.0, -3.0 * e / 8.0),
        (FRAC_PI_2, 3.0 / 8.0),
        Tolerance::default(),
        "far-field exponent",
    )?;
    Ok(lift_root(
        |a: Dual<D>, eta: Dual<D>| far_field_residual(eta, a),
        a0,
        eta,
    ))
}

/// Far-field decay exponent `n(eta)`, `|u| ~ R^-n` (eq:ff_beta): `n(1) = 1`.
///
/// ```
/// let n: f64 = fibernet::analytic::far_field::exponent(0.05).unwrap();
/// assert!((n - 0.2826).abs() < 1e-4); // MODEL.md §6
/// ```
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn exponent<D: Number>(eta: D) -> Result<D, FiberError> {
    Ok(alpha0_far(eta)?.tan().powi(2))
}

/// Far-field buckled fraction `1 - (2/pi) atan(sqrt n)`.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn fb_far<D: Number>(eta: D) -> Result<D, FiberError> {
    Ok(-alpha0_far(eta)? * FRAC_2_PI + 1.0)
}

/// Prefactors of the far-field decay laws in terms of `u/R` (eq:ff_k, eq:ff_S, eq:ff_rho):
/// `k - 1 ~ p_k (u/R)`, `S ~ p_s (u/R)`, `rho/rho0 - 1 ~ p_rho (u/R)`, with `p_k = -(n+1)`,
/// `p_s = -(n+1)/2`, `p_rho = -(1-n)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DecayPrefactors {
    /// Decay exponent `n`.
    pub n: f64,
    /// `k - 1 ~ p_k u/R`.
    pub p_k: f64,
    /// `S ~ p_s u/R`.
    pub p_s: f64,
    /// `rho/rho0 - 1 ~ p_rho u/R` (zero at `eta = 1`, where the excess decays as `R^-4`).
    pub p_rho: f64,
}

/// The far-field decay prefactors (eq:ff_k, eq:ff_S, eq:ff_rho).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn decay_prefactors(eta: f64) -> Result<DecayPrefactors, FiberError> {
    let n = exponent(eta)?;
    Ok(DecayPrefactors {
        n,
        p_k: -(n + 1.0),
        p_s: -(n + 1.0) / 2.0,
        p_rho: -(1.0 - n),
    })
}

/// The closed form of the far-field curvature `h` and its parts (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Curvature {
    /// Decay exponent `n = tan^2 a0`.
    pub n: f64,
    /// Far-field crossover angle `a0`.
    pub alpha0: f64,
    /// `C_rrrr(a0)` (eq:ff_Crrrr).
    pub c_rrrr: f64,
    /// `C_rrpp(a0)`.
    pub c_rrpp: f64,
    /// `w_t = int_0^a0 L^2 (1 + 2n cos^2 a) da`, `L = n cos^2 a - sin^2 a`.
    pub w_taut: f64,
    /// `w_b = int_a0^{pi/2} L^2 (1 + 2n cos^2 a) da`.
    pub w_buckled: f64,
    /// The curvature `h`.
    pub h: f64,
}

/// `w_t` of the module docs in closed form (it cancels to `(8/15) a0^5` as `a0 -> 0`: use it
/// where `n` is not small; [`curvature`] integrates the nonnegative integrand instead).
pub fn curvature_w_taut_closed(n: f64, a0: f64) -> f64 {
    (((5.0 * n + 1.0) * n - 1.0) * n + 3.0) * a0 / 8.0
        + n.sqrt() * (((15.0 * n + 13.0) * n - 3.0) * n - 9.0) / (24.0 * (n + 1.0))
}

/// `w_t + w_b = pi (n + 1)(5n^2 - 4n + 3)/16` of the module docs.
pub fn curvature_w_total_closed(n: f64) -> f64 {
    std::f64::consts::PI * (n + 1.0) * ((5.0 * n - 4.0) * n + 3.0) / 16.0
}

/// The far-field curvature `h` in closed form (module docs), for the kernel exponent `p` (1
/// virial, 2 unit) and the law's second-order coefficients `tau_taut`, `tau_buckled`
/// (`T = e (1 + tau_taut e)` taut, `eta e (1 + tau_buckled e)` buckled at small `|e|`).
///
/// `w_t`, `w_b` are integrated by Gauss-Legendre (24 nodes, exact to rounding for this
/// trigonometric polynomial) with `L = sin(a0 - a) sin(a0 + a)/cos^2 a0`, which has no
/// cancellation; the printed closed forms lose `2 log10(1/n)` digits as `n -> 0`.
///
/// ```
/// use fibernet::analytic::far_field::curvature;
/// // material-linear, virial kernel: h = -1/3
/// let c = curvature(1.0, 1.0, 0.0, 0.0).unwrap();
/// assert!((c.h + 1.0 / 3.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]`.
pub fn curvature(
    eta: f64,
    p: f64,
    tau_taut: f64,
    tau_buckled: f64,
) -> Result<Curvature, FiberError> {
    let a0: f64 = alpha0_far(eta)?;
    let n = a0.tan().powi(2);
    let [c_rrrr, c_rrpp, _] = cone_moduli(eta, a0);
    let cos2_a0 = a0.cos().powi(2);
    let g = |a: f64| {
        let l = (a0 - a).sin() * (a0 + a).sin() / cos2_a0;
        l * l * (1.0 + 2.0 * n * a.cos().powi(2))
    };
    let integrate = |lo: f64, hi: f64| {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        gauss_legendre(24)
            .iter()
            .map(|&(x, w)| w * g(mid + half * x))
            .sum::<f64>()
            * half
    };
    let w_taut = integrate(0.0, a0);
    let w_buckled = integrate(a0, FRAC_PI_2);
    let w = FRAC_2_PI * ((tau_taut - 0.5 - p) * w_taut + eta * (tau_buckled - 0.5 - p) * w_buckled);
    let h = (-2.0 * w + (3.0 * n - 1.0) * (n + 1.0) * c_rrpp - 6.0 * n * n * (n + 1.0) * c_rrrr)
        / (2.0 * (3.0 * n + 1.0) * c_rrrr);
    Ok(Curvature {
        n,
        alpha0: a0,
        c_rrrr,
        c_rrpp,
        w_taut,
        w_buckled,
        h,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn exponent_is_one_for_linear_material() {
        assert_relative_eq!(exponent(1.0).unwrap(), 1.0, max_relative = 1e-15);
        assert_relative_eq!(fb_far(1.0).unwrap(), 0.5, max_relative = 1e-15);
    }

    #[test]
    fn exponent_rejects_bad_eta() {
        assert!(matches!(
            exponent(1.5),
            Err(FiberError::EtaOutOfRange { .. })
        ));
    }
}
