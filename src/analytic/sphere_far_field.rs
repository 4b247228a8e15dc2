//! Far field of the spherical cell (MODEL.md §11, `derive sphere-cell`): the exponent
//! `n3(eta)` of `|u| ~ R^-n3`, its crossover cone, the far-field buckled fraction, the decay
//! laws, the `eta -> 0` and `eta -> 1` laws, and the limits at the lock of 3D uniaxial stretch.
//!
//! Far from a spherical cell the strains are small and the law is bilinear (stiffness 1 taut,
//! `eta` buckled). With `u = -A R^-n` (`A > 0`: the cell contracts), `er = du/dR = -n ep`,
//! `ep = et = u/R < 0`, and a fiber at `c = cos theta` from the radial direction has the strain
//! `e = er c^2 + et (1 - c^2) = et (1 - (1 + n) c^2)`: it is taut inside the cone
//! `c0^2 = 1/(1 + n)` about the radial axis (`n = tan^2 alpha0`, as in 2D), buckled outside.
//! The small-strain stresses are `sigma_rr = M40 er + M22 et`, `sigma_tt = (M22 er + M04 et)/2`
//! with the cone-split moments `M_ij = int_0^1 k(c) c^i (1 - c^2)^(j/2) dc` (`k = 1` for
//! `c > c0`, `eta` below):
//!
//! ```text
//! M40 = [1 - (1 - eta) c0^5]/5,
//! M22 = 2/15 - (1 - eta)(c0^3/3 - c0^5/5),
//! M04 = 8/15 - (1 - eta)(c0 - 2 c0^3/3 + c0^5/5).
//! ```
//!
//! Equilibrium `d sigma_rr/dR + 2 (sigma_rr - sigma_tt)/R = 0` for `u = R^p` (the moduli are
//! constant along the ray `er/et = p`) is `M40 p^2 + M40 p + M22 - M04 = 0`; its roots sum to
//! `-1`. With `p = -n` and `n = (1 - c0^2)/c0^2`, times `5 c0^4`, every term is a polynomial and
//! the condition collapses to the **septic in `cos alpha0`**
//!
//! ```text
//! P(c0) = 1 - 3 c0^2 + 2 (1 - eta) c0^5 (2 - c0^2) = 0,      n3 = (1 - c0^2)/c0^2,
//! ```
//!
//! algebraic, as the small-strain quintic of [`crate::analytic::sphere`] (in 2D the far-field
//! condition is transcendental). `P(0) = 1`, `P(1) = -2 eta`; its root in `(0, 1)` is unique (a
//! sign scan of `P` over `c` for `eta` from `1e-12` to 1, `tests/sphere_cell.rs`).
//! `eta = 1`: `c0^2 = 1/3`, `n3 = 2` (the linear-elastic `u ~ R^-2`). `eta = 1/2`:
//! `c0 = (sqrt 5 - 1)/2` and `n3` is the golden ratio `(1 + sqrt 5)/2` exactly (with
//! `c^2 = 1 - c` the septic reduces to zero). `eta -> 0`: unlike 2D (`n -> 0`), `n3` tends to
//! a finite `n3(0) = 0.81423...`: the root of `1 - 3c^2 + 4c^5 - 2c^7 = (1 - c)^2 q(c)` other
//! than the double root `c = 1`, approached linearly in `eta` ([`exponent_small_eta`]).
//! `eta -> 1`: `n3 = 2 - (10 sqrt 3/27)(1 - eta) + O((1 - eta)^2)` ([`exponent_eta_near_one`]).
//!
//! The second root `p = n3 - 1` of the indicial equation: the decaying ray `p = -n3` is
//! repelling outward (a nearby solution leaves it for a uniform strain at infinity) and
//! attracting inward, as long as `n3 - 1 > -n3`, i.e. `n3 > 1/2`, which holds for every
//! `eta`: the decaying solution is unique, and the inward integration from it is stable (a
//! perturbation shrinks as `R^(2 n3 - 1)`).
//!
//! Decay laws (first order in `u/R`): `k - 1 ~ -(n3 + 1) u/R`, `S3 ~ (2/5)(k - 1)`,
//! `rho/rho0 - 1 ~ -(2 - n3) u/R` (zero at `eta = 1`, as the 2D excess). The buckled fraction is
//! the measure of `c < c0`: `fb_far = c0 = 1/sqrt(1 + n3)`.
//!
//! **Lock of 3D uniaxial stretch** (`F = diag(lz, lx, lx)`, `lz -> 1 + eps*`): the taut average
//! `I_t` diverges like `(R*/L^3) ln(1/delta)` near the axis (`delta = 1 + eps* - lz`,
//! `L = 1 + eps*`), the buckled one like `-(eta/(2L)) ln(1/lx)`, so `lx -> 0` as a power,
//! `lx ~ delta^gamma`, `gamma = 2 eps*^3/(eta L^2)` (MODEL.md §11): `nu -> 1/eps*` and the
//! crossover cone `c0^2 = (1 - lx^2)/(lz^2 - lx^2) -> 1/lz^2`, so `fb = c0 -> 1/(1 + eps*)`
//! ([`fb_lock`]).

use crate::error::FiberError;

/// The septic `P(c) = 1 - 3 c^2 + 2 w c^5 (2 - c^2)` with `w = 1 - eta` (module docs).
pub fn far_field_residual(eta: f64, c: f64) -> f64 {
    septic(1.0 - eta, c)
}

fn septic(w: f64, c: f64) -> f64 {
    let c2 = c * c;
    1.0 - 3.0 * c2 + 2.0 * w * c2 * c2 * c * (2.0 - c2)
}

/// The root in `(0, 1)` of the septic for `w = 1 - eta` in `[0, 1)`, by bisection to the last
/// bit. At `w = 1` (`eta = 0`, used by the limit law) `c = 1` is a double root with `P < 0`
/// around it, so the bracket `(0, 0.9)` isolates the simple root.
fn root(w: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, if w < 1.0 { 1.0 } else { 0.9 });
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if septic(w, mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn check(eta: f64) -> Result<(), FiberError> {
    if eta.is_nan() || eta <= 0.0 || eta > 1.0 {
        return Err(FiberError::EtaOutOfRange { eta });
    }
    Ok(())
}

/// `cos alpha0` of the far-field cone of the spherical cell, the root of the septic (module
/// docs); `1/sqrt 3` at `eta = 1`.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for `eta` outside `(0, 1]` or NaN.
pub fn cos_alpha0_far(eta: f64) -> Result<f64, FiberError> {
    check(eta)?;
    Ok(root(1.0 - eta))
}

/// The far-field cone's half-angle from the radial direction, `alpha0 = acos c0`,
/// `tan^2 alpha0 = n3`.
///
/// # Errors
/// As [`cos_alpha0_far`].
pub fn alpha0_far(eta: f64) -> Result<f64, FiberError> {
    Ok(cos_alpha0_far(eta)?.acos())
}

/// `n3 = (1 - c^2)/c^2` at a root of the septic with `w = 1 - eta`, in the form the septic
/// gives it, `n3 = 2 - 2 w c^3 (2 - c^2)`: exactly 2 at `w = 0`, and without the division.
fn n_of_c(w: f64, c: f64) -> f64 {
    2.0 - 2.0 * w * c * c * c * (2.0 - c * c)
}

/// The far-field exponent `n3(eta)` of the spherical cell, `|u| ~ R^-n3` (module docs): 2 at
/// `eta = 1`, the golden ratio at `eta = 1/2`.
///
/// ```
/// let n3 = fibernet::analytic::sphere_far_field::exponent(1.0).unwrap();
/// approx::assert_relative_eq!(n3, 2.0, max_relative = 1e-15);
/// ```
///
/// # Errors
/// As [`cos_alpha0_far`].
pub fn exponent(eta: f64) -> Result<f64, FiberError> {
    Ok(n_of_c(1.0 - eta, cos_alpha0_far(eta)?))
}

/// The far-field buckled fraction `fb = c0 = 1/sqrt(1 + n3)` (the directions outside the taut
/// cone about the radial axis).
///
/// # Errors
/// As [`cos_alpha0_far`].
pub fn fb_far(eta: f64) -> Result<f64, FiberError> {
    cos_alpha0_far(eta)
}

/// The second root `n3 - 1` of the indicial equation `p^2 + p + (M22 - M04)/M40 = 0` (module
/// docs): the exponent of the other small-strain mode `u ~ R^(n3 - 1)` along the cone of the
/// decaying one (the bounded sphere's starting guess).
///
/// # Errors
/// As [`cos_alpha0_far`].
pub fn second_exponent(eta: f64) -> Result<f64, FiberError> {
    Ok(exponent(eta)? - 1.0)
}

/// The prefactors of the far-field decay laws in `u/R` (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DecayPrefactors3 {
    /// `n3`.
    pub n3: f64,
    /// `k - 1 ~ p_k u/R`, `p_k = -(n3 + 1)`.
    pub p_k: f64,
    /// `S3 ~ p_s3 u/R`, `p_s3 = -(2/5)(n3 + 1)`.
    pub p_s3: f64,
    /// `rho/rho0 - 1 ~ p_rho u/R`, `p_rho = -(2 - n3)`.
    pub p_rho: f64,
}

/// The far-field decay prefactors of the spherical cell.
///
/// # Errors
/// As [`cos_alpha0_far`].
pub fn decay_prefactors(eta: f64) -> Result<DecayPrefactors3, FiberError> {
    let n3 = exponent(eta)?;
    Ok(DecayPrefactors3 {
        n3,
        p_k: -(n3 + 1.0),
        p_s3: -0.4 * (n3 + 1.0),
        p_rho: -(2.0 - n3),
    })
}

/// `n3(0)`, the limit of `n3` as `eta -> 0` (module docs): `0.8142295...`.
pub fn exponent_at_zero_eta() -> f64 {
    n_of_c(1.0, root(1.0))
}

/// `dn3/deta` at `eta = 0` by implicit differentiation of the septic at its simple root:
/// `dc/deta = 2 c^5 (2 - c^2)/P_c`, `P_c = -6c + 2 (10 c^4 - 7 c^6)`, `dn3/dc = -2/c^3`.
pub fn exponent_slope_at_zero_eta() -> f64 {
    let c = root(1.0);
    let c2 = c * c;
    let p_c = -6.0 * c + 2.0 * c2 * c2 * (10.0 - 7.0 * c2);
    let dc = 2.0 * c2 * c2 * c * (2.0 - c2) / p_c;
    -2.0 / (c2 * c) * dc
}

/// The `eta -> 0` law `n3 = n3(0) + n3'(0) eta + O(eta^2)`.
pub fn exponent_small_eta(eta: f64) -> f64 {
    exponent_at_zero_eta() + exponent_slope_at_zero_eta() * eta
}

/// The `eta -> 1` law `n3 = 2 - (10 sqrt 3/27)(1 - eta) + O((1 - eta)^2)`: at `c0^2 = 1/3`,
/// `P_c = -2 sqrt 3`, `dP/dw = 10/(27 sqrt 3)`, so `dc0/dw = 5/81`, and `dn3/dc = -6 sqrt 3`.
pub fn exponent_eta_near_one(eta: f64) -> f64 {
    2.0 - 10.0 * 3f64.sqrt() / 27.0 * (1.0 - eta)
}

/// The buckled fraction at the lock of 3D uniaxial stretch, `1/(1 + eps*)` (module docs; the
/// Poisson ratio there is `1/eps*` as in 2D, [`crate::analytic::lock::nu_lock`]).
///
/// # Errors
/// [`FiberError::EpsStarOutOfRange`] unless `eps*` is finite and positive.
pub fn fb_lock(eps_star: f64) -> Result<f64, FiberError> {
    crate::analytic::lock::nu_lock(eps_star)?;
    Ok(1.0 / (1.0 + eps_star))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn golden_ratio_at_one_half() {
        let phi = 0.5 * (1.0 + 5f64.sqrt());
        assert!((exponent(0.5).unwrap() - phi).abs() < 4e-15);
        assert!((exponent(1.0).unwrap() - 2.0).abs() < 4e-15);
        assert!(exponent(0.0).is_err() && exponent(f64::NAN).is_err());
    }
}
