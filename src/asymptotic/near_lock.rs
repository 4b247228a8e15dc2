//! Uniaxial stretch near the lock `lz -> 1 + eps*` (MODEL.md §4 and §7; derivation in
//! `docs/derivations/near-lock.md`).
//!
//! With `delta = 1 + eps* - lz -> 0` the lateral stretch collapses faster than any power. Balance
//! of the reduced lateral integral `I_22 = 0`:
//! * taut side: the tension has a double pole `T ~ R/(eps* - e)^2` (`R = eps*^3` for the paper's
//!   law) and `eps* - e = delta + l1 (1 - cos a)`, so near `a = 0`
//!   `I_22^taut = K delta^(-1/2) + K0 + o(1)`, `K = (R/L) pi / (4 (L/2)^(3/2))`, `L = 1 + eps*`,
//!   where `K0` is the finite part
//!   `K0 = int_0^{a0} [f0(a) - 4R/(L^3 a^2)] da - 4R/(L^3 a0)`, `f0 = T(L cos a - 1) sin^2 a/(L cos a)`,
//!   `cos a0 = 1/L`;
//! * buckled side (`lx -> 0`, the logarithmic limit of the closed form):
//!   `I_22^buck = eta [S0 - (ln(4 c0/(1 + s0)) - (1 - s0) + ln L)/L + ln(lx)/L]` with `c0 = 1/L`,
//!   `s0 = sin a0`, `S0 = (pi/2 - a0)/2 + s0 c0/2`.
//!
//! Hence `ln lx = -C delta^(-1/2) + D + o(1)` with
//! `C = L K/eta = pi R / (sqrt 2 eta L^(3/2))` (for the paper's law
//! `pi eps*^3 / (sqrt 2 eta (1+eps*)^(3/2))`) and
//! `D = -(L/eta) K0 - L S0 + ln(4 c0/(1 + s0)) - (1 - s0) + ln L`, and
//! `ln k = ln lz - ln lx = C delta^(-1/2) + (ln L - D) + o(1)`.

use crate::error::FiberError;
use crate::law::FiberLaw;
use crate::numeric::quadrature::gauss_legendre;
use std::f64::consts::{FRAC_PI_2, PI};

/// The leading coefficient `C = (pi R / (sqrt 2 eta L^(3/2)))`, `L = 1 + eps*`, of the near-lock
/// law for a lock of residue `R` (`R = eps*^3` for the paper's law) and buckling ratio `eta`.
pub fn leading_coefficient(eps_star: f64, residue: f64, eta: f64) -> f64 {
    let big_l = 1.0 + eps_star;
    PI * residue / (std::f64::consts::SQRT_2 * eta * big_l.powf(1.5))
}

/// The near-lock law `ln lx = -C delta^(-1/2) + D` (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NearLock {
    /// Leading coefficient `C` (closed form).
    pub c: f64,
    /// Constant `D` (closed form plus one regular quadrature for `K0`).
    pub d: f64,
    /// `L = 1 + eps*`.
    pub lock: f64,
    /// The coefficient `K = (R/L) pi/(4 (L/2)^(3/2))` of the taut integral's `delta^(-1/2)`.
    pub k: f64,
    /// The finite part `K0` of the taut integral at `delta = 0` (one regular quadrature).
    pub k0: f64,
    /// The buckled wedge's `S0 = (pi/2 - a0)/2 + s0 c0/2` at the lock, `c0 = 1/L`.
    pub s0: f64,
    /// The crossover at the lock, `a0 = arccos(1/L)`.
    pub alpha0: f64,
}

impl NearLock {
    /// `ln lx` at `delta = 1 + eps* - lz`, leading term only.
    pub fn ln_lateral_leading(&self, delta: f64) -> f64 {
        -self.c / delta.sqrt()
    }

    /// `ln lx` at `delta`, with the constant.
    pub fn ln_lateral(&self, delta: f64) -> f64 {
        -self.c / delta.sqrt() + self.d
    }

    /// `ln k` at `delta`, with the constant: `C delta^(-1/2) + ln(L - delta) - D`.
    pub fn ln_k(&self, delta: f64) -> f64 {
        (self.lock - delta).ln() - self.ln_lateral(delta)
    }
}

/// The near-lock law of a law with a double-pole lock (virial kernel).
///
/// ```
/// let law = fibernet::PaperLaw::new(0.05, 0.3).unwrap();
/// let nl = fibernet::asymptotic::near_lock::near_lock(&law).unwrap();
/// // C = pi eps*^3 / (sqrt 2 eta (1 + eps*)^(3/2)).
/// let c = std::f64::consts::PI * 0.027 / (2f64.sqrt() * 0.05 * 1.3f64.powf(1.5));
/// approx::assert_relative_eq!(nl.c, c, max_relative = 1e-14);
/// ```
///
/// # Errors
/// [`FiberError::Unsupported`] for a law without a lock or without a linear buckled branch.
pub fn near_lock<L: FiberLaw>(law: &L) -> Result<NearLock, FiberError> {
    let (Some(es), Some(r)) = (law.lock_strain(), law.lock_residue()) else {
        return Err(FiberError::Unsupported {
            what: "the near-lock law needs a law with a lock strain and a double pole there",
        });
    };
    if law.buckled_linear_stiffness().is_none() {
        return Err(FiberError::Unsupported {
            what: "the near-lock law needs a linear buckled branch",
        });
    }
    let eta = law.stiffness_ratio();
    let big_l = 1.0 + es;
    let c0 = 1.0 / big_l;
    let a0 = (es * (2.0 + es)).sqrt().atan(); // arccos(1/L)
    let s0 = a0.sin();
    // K0: finite part of the taut integral at delta = 0 (the integrand minus its 1/a^2 pole).
    let pole = 4.0 * r / big_l.powi(3);
    let half = 0.5 * a0;
    let mut k0 = -pole / a0;
    for &(x, w) in gauss_legendre(64) {
        let a = half * (1.0 + x);
        let (s, c) = a.sin_cos();
        let m = big_l * c;
        // gap = eps* - e = L (1 - cos a) = 2 L sin^2(a/2), without the cancellation of 1 - cos;
        // and e = eps* - gap, not L cos a - 1, which loses log10(1/eps*) digits at a small eps*.
        let sh = (0.5 * a).sin();
        let gap = 2.0 * big_l * sh * sh;
        let e = es - gap;
        let t = e * law.taut_ratio(e, Some(gap));
        k0 += half * w * (t * s * s / m - pole / (a * a));
    }
    let big_s0 = 0.5 * (FRAC_PI_2 - a0) + 0.5 * s0 * c0;
    let d = -(big_l / eta) * k0 - big_l * big_s0 + (4.0 * c0 / (1.0 + s0)).ln() - (1.0 - s0)
        + big_l.ln();
    Ok(NearLock {
        c: leading_coefficient(es, r, eta),
        d,
        lock: big_l,
        k: r / big_l * PI / (4.0 * (0.5 * big_l).powf(1.5)),
        k0,
        s0: big_s0,
        alpha0: a0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::PaperLaw;
    use std::f64::consts::SQRT_2;

    #[test]
    fn closed_form_coefficient() {
        let law = PaperLaw::new(0.2, 0.5).unwrap();
        let nl = near_lock(&law).unwrap();
        let want = PI * 0.125 / (SQRT_2 * 0.2 * 1.5f64.powf(1.5));
        assert!((nl.c - want).abs() < 1e-14 * want);
        assert!(near_lock(&PaperLaw::bilinear(0.2).unwrap()).is_err());
    }
}
