//! Far field of the contracting cell (MODEL.md §6; appendix "Far-Field Decay": eq:ff_ac_beta,
//! eq:ff_beta, eq:ff_Crrrr, eq:ff_Cphiphiphiphi, eq:ff_k, eq:ff_S, eq:ff_rho).
//!
//! Far from the cell the strains are small and the law is bilinear; the displacement decays as
//! `u ~ R^-n`, so `eps_r/eps_phi = -n` and the crossover satisfies `tan^2 a0 = n`. Equilibrium
//! then requires `n^2 = C_pppp(a0)/C_rrrr(a0)` with the cone-split fourth moments of
//! [`crate::analytic::small_strain::cone_moduli`]. Eliminating `n`:
//!
//! ```text
//! h(a0) = sin^4 a0 C_rrrr(a0) - cos^4 a0 C_pppp(a0) = 0,   n = tan^2 a0,
//! ```
//!
//! a closed condition in elementary functions of `a0` that depends on `eta` alone: `n(1) = 1`.
//! Decay laws (eq:ff_k, eq:ff_S, eq:ff_rho): `k - 1 ~ -(n+1) u/R`, `S ~ (k-1)/2`,
//! `rho/rho0 - 1 ~ -(1-n) u/R`; the far-field buckled fraction is `1 - (2/pi) atan(sqrt n)`.

use crate::Number;
use crate::analytic::small_strain::{cone_moduli, lift_root};
use crate::error::FiberError;
use crate::numeric::roots::{Tolerance, newton_in_bracket};
use num_dual::{Dual, Dual64, first_derivative};
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2};

/// The far-field condition `h(a0) = sin^4 a0 C_rrrr - cos^4 a0 C_pppp` (module docs).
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
