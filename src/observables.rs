//! What a deformation is reported as: the one place where `k`, `S`, `rho`, `fb` and `alpha0` are
//! computed from the stretches (the solvers, the figures and the derivations all call it).
//!
//! Quantities that can leave the range of a double (near the lock the lateral stretch falls below
//! `1e-300`) are given with their logarithm beside them.

use crate::kinematics::{
    Deformation, buckled_fraction, ln_density_ratio, order_parameter_from_ln_k,
};
use serde::Serialize;

/// The observables of a diagonal deformation `F = diag(l1, l2)`, `l1` along axis 1 (the stretch
/// axis, or the radial direction of the cell).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Observables {
    /// `ln l1`.
    pub ln_l1: f64,
    /// `ln l2`.
    pub ln_l2: f64,
    /// Anisotropy `k = l1/l2` (eq:alphatilde; `inf` where it overflows).
    pub k: f64,
    /// `ln k`.
    pub ln_k: f64,
    /// Nematic order `S = (k - 1)/(k + 1)` (eq:S2D).
    pub s: f64,
    /// Density ratio `rho/rho0 = 1/(l1 l2)` (eq:densityratio; `inf` where it overflows).
    pub rho: f64,
    /// `ln(rho/rho0)`.
    pub ln_rho: f64,
    /// `rho/rho0 - 1`, without cancellation.
    pub rho_excess: f64,
    /// Crossover angle `a0` from axis 1 (eq:astar).
    pub alpha0: f64,
    /// Buckled fraction `fb = 1 - 2 a0/pi` (eq:buckledfrac).
    pub fb: f64,
}

impl Observables {
    /// The observables of a deformation with `l1 >= l2` (the crossover angle is measured from
    /// the axis of the larger stretch).
    pub fn of(def: &Deformation<f64>) -> Self {
        let ln_l1 = def.e1().ln_1p();
        let ln_l2 = def.ln_l2();
        let ln_k = ln_l1 - ln_l2;
        let ln_rho = ln_density_ratio(ln_l1, ln_l2);
        let alpha0 = def.crossover();
        Self {
            ln_l1,
            ln_l2,
            k: ln_k.exp(),
            ln_k,
            s: order_parameter_from_ln_k(ln_k),
            rho: ln_rho.exp(),
            ln_rho,
            rho_excess: ln_rho.exp_m1(),
            alpha0,
            fb: buckled_fraction(alpha0),
        }
    }

    /// From the principal strains `e_i = l_i - 1`.
    pub fn from_strains(e1: f64, e2: f64) -> Self {
        Self::of(&Deformation::from_strains(e1, e2))
    }
}

/// Serializes a value that may leave the range of a double as `null` when it is not a normal
/// finite number (its logarithm is always serialized beside it). For `serialize_with`.
///
/// # Errors
/// The serializer's.
pub fn serialize_logged<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() && v.abs() >= f64::MIN_POSITIVE {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn agrees_with_the_plain_formulas() {
        let (l1, l2): (f64, f64) = (1.3, 0.8);
        let o = Observables::from_strains(l1 - 1.0, l2 - 1.0);
        let k = l1 / l2;
        assert_relative_eq!(o.k, k, max_relative = 1e-15);
        assert_relative_eq!(o.s, (k - 1.0) / (k + 1.0), max_relative = 1e-15);
        assert_relative_eq!(o.rho, 1.0 / (l1 * l2), max_relative = 1e-15);
        assert_relative_eq!(o.rho_excess, 1.0 / (l1 * l2) - 1.0, max_relative = 1e-14);
        let a0 = ((1.0 - l2 * l2) / (l1 * l1 - l2 * l2)).sqrt().acos();
        assert_relative_eq!(o.alpha0, a0, max_relative = 1e-14);
        assert_relative_eq!(
            o.fb,
            1.0 - 2.0 * a0 / std::f64::consts::PI,
            max_relative = 1e-14
        );
    }

    #[test]
    fn tiny_strains_keep_their_digits() {
        let o = Observables::from_strains(3e-12, -1e-12);
        assert_relative_eq!(o.s, 2e-12, max_relative = 1e-9);
        assert_relative_eq!(o.rho_excess, -2e-12, max_relative = 1e-9);
    }
}
