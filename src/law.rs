//! Single-fiber laws behind one trait (SPEC §1, eq:cell_T and eq:stiffness_2D).
//!
//! A fiber law gives the tension `T(e)/c0` of a fiber at engineering strain `e = |F n| - 1`,
//! separately on the buckled branch (`e < 0`) and the taut branch (`e >= 0`): the stress integrals
//! split at the crossover angle and call each branch on its own side, so no branch is ever chosen
//! by the sign of a rounded strain. Every method is generic over num-dual's dual numbers, so one
//! code path gives values, tangent moduli, Jacobians and Taylor coefficients.
//!
//! Laws provided: [`PaperLaw`] (buckling ratio `eta` and strain stiffening toward `eps*`; with
//! `eps* = inf` it is the bilinear law, with `eta = 1` as well the material-linear one) and
//! [`LinearLaw`] (the material-linear reference as a type of its own, which shows how other laws
//! plug in).

use crate::Number;
use crate::error::FiberError;

/// A single-fiber tension law `T(e)/c0`.
///
/// Implementations must give a tension that is continuous at `e = 0` with `T(0) = 0`; the stress
/// integrand then vanishes at the crossover angle, which the quadrature relies on.
pub trait FiberLaw {
    /// Tension on the taut branch, `e >= 0`.
    fn taut_tension<D: Number>(&self, e: D) -> D;

    /// Tension on the buckled branch, `e < 0`.
    fn buckled_tension<D: Number>(&self, e: D) -> D;

    /// `T(s phi)/s` on the taut branch, for a strain written as `e = s phi` (the stress kernel
    /// works with strains scaled by `s`, so that it stays regular as `s -> 0` when `s` carries a
    /// Taylor series about zero strain). `gap` is `eps* - e`, formed by the caller without
    /// cancellation, for laws with a lock strain. The default divides `taut_tension(s phi)` by `s`,
    /// which is singular at `s = 0`; laws meant for small-strain series override it.
    fn taut_tension_scaled<D: Number>(&self, s: D, phi: D, gap: Option<D>) -> D {
        let _ = gap;
        self.taut_tension(s * phi) / s
    }

    /// `T(s phi)/s` on the buckled branch (see [`FiberLaw::taut_tension_scaled`]).
    fn buckled_tension_scaled<D: Number>(&self, s: D, phi: D) -> D {
        self.buckled_tension(s * phi) / s
    }

    /// Strain energy `U(e) = int_0^e T` per `c0` (used to check the stress against `dW/dl`).
    fn energy<D: Number>(&self, e: D) -> D;

    /// The limiting strain `eps*` at which the taut tension diverges, if any.
    fn lock_strain(&self) -> Option<f64>;

    /// The strength `R` of the double pole of the taut tension at the lock,
    /// `T(e) ~ R/(eps* - e)^2` as `e -> eps*`, if the law has one (it sets the near-lock law of
    /// uniaxial stretch, [`crate::asymptotic::near_lock`]).
    fn lock_residue(&self) -> Option<f64> {
        None
    }

    /// `Some(eta)` when the buckled branch is exactly linear, `T = eta e`; the stress kernel then
    /// integrates the buckled side in closed form (Carlson's elliptic integrals).
    fn buckled_linear_stiffness(&self) -> Option<f64>;

    /// Small-strain stiffnesses `(c(0+), c(0-))`, the slopes of the two branches at `e = 0`.
    fn small_strain_stiffness(&self) -> (f64, f64);
}

/// The paper's law (eq:cell_T): `T = eta e` for `e < 0`, `T = e/(1 - e/eps*)^2` for
/// `0 <= e < eps*`.
///
/// `eps* = inf` removes the stiffening (the bilinear law); `eta = 1, eps* = inf` is the
/// material-linear reference.
///
/// ```
/// use fibernet::{FiberLaw, PaperLaw};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// approx::assert_relative_eq!(law.buckled_tension(-0.1), -0.005, max_relative = 1e-15);
/// approx::assert_relative_eq!(law.taut_tension(0.15), 0.6, max_relative = 1e-15);
/// assert!(PaperLaw::new(0.0, 0.3).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperLaw {
    eta: f64,
    eps_star: f64,
}

impl PaperLaw {
    /// A law with buckling ratio `eta` in `(0, 1]` and limiting strain `eps_star > 0` (may be
    /// `f64::INFINITY`).
    ///
    /// # Errors
    /// [`FiberError::EtaOutOfRange`] for NaN or `eta` outside `(0, 1]`;
    /// [`FiberError::EpsStarOutOfRange`] for NaN or `eps_star <= 0`.
    pub fn new(eta: f64, eps_star: f64) -> Result<Self, FiberError> {
        if eta.is_nan() || eta <= 0.0 || eta > 1.0 {
            return Err(FiberError::EtaOutOfRange { eta });
        }
        if eps_star.is_nan() || eps_star <= 0.0 {
            return Err(FiberError::EpsStarOutOfRange { eps_star });
        }
        Ok(Self { eta, eps_star })
    }

    /// The bilinear law (`eps* = inf`).
    ///
    /// # Errors
    /// As [`PaperLaw::new`].
    pub fn bilinear(eta: f64) -> Result<Self, FiberError> {
        Self::new(eta, f64::INFINITY)
    }

    /// The material-linear reference, `eta = 1, eps* = inf`.
    pub fn material_linear() -> Self {
        Self {
            eta: 1.0,
            eps_star: f64::INFINITY,
        }
    }

    /// Buckling stiffness ratio `eta`.
    pub fn eta(&self) -> f64 {
        self.eta
    }

    /// Limiting strain `eps*` (`inf` for no stiffening).
    pub fn eps_star(&self) -> f64 {
        self.eps_star
    }
}

impl FiberLaw for PaperLaw {
    fn taut_tension<D: Number>(&self, e: D) -> D {
        if self.eps_star.is_infinite() {
            return e;
        }
        let g = -e / self.eps_star + 1.0;
        e / (g * g)
    }

    fn buckled_tension<D: Number>(&self, e: D) -> D {
        e * self.eta
    }

    fn taut_tension_scaled<D: Number>(&self, s: D, phi: D, gap: Option<D>) -> D {
        if self.eps_star.is_infinite() {
            return phi;
        }
        let g = gap.unwrap_or_else(|| -(s * phi) + self.eps_star) / self.eps_star;
        phi / (g * g)
    }

    fn buckled_tension_scaled<D: Number>(&self, _s: D, phi: D) -> D {
        phi * self.eta
    }

    fn energy<D: Number>(&self, e: D) -> D {
        if e.re() < 0.0 {
            return e * e * (0.5 * self.eta);
        }
        if self.eps_star.is_infinite() {
            return e * e * 0.5;
        }
        // U = eps*^2 (u/(1-u) + ln(1-u)), u = e/eps*. The two terms cancel to u^2/2 at small u,
        // so there U = eps*^2 u^2 sum_k (k+1)/(k+2) u^k (25 terms reach 1e-17 for u < 0.2).
        let u = e / self.eps_star;
        let es2 = self.eps_star * self.eps_star;
        if u.re() < 0.2 {
            let mut acc = D::zero();
            for k in (0..25).rev() {
                acc = acc * u + (k as f64 + 1.0) / (k as f64 + 2.0);
            }
            return acc * u * u * es2;
        }
        let one_minus = -u + 1.0;
        (u / one_minus + (-u).ln_1p()) * es2
    }

    fn lock_strain(&self) -> Option<f64> {
        self.eps_star.is_finite().then_some(self.eps_star)
    }

    fn lock_residue(&self) -> Option<f64> {
        // T = e eps*^2/(eps* - e)^2 -> eps*^3/(eps* - e)^2.
        self.eps_star.is_finite().then(|| self.eps_star.powi(3))
    }

    fn buckled_linear_stiffness(&self) -> Option<f64> {
        Some(self.eta)
    }

    fn small_strain_stiffness(&self) -> (f64, f64) {
        (1.0, self.eta)
    }
}

/// The material-linear law `T = e` on both branches, as a separate implementation of
/// [`FiberLaw`]. It gives the same numbers as `PaperLaw::material_linear()`; tests use the pair
/// to check that the integrals do not depend on which law type they are handed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinearLaw;

impl FiberLaw for LinearLaw {
    fn taut_tension<D: Number>(&self, e: D) -> D {
        e
    }
    fn buckled_tension<D: Number>(&self, e: D) -> D {
        e
    }
    fn taut_tension_scaled<D: Number>(&self, _s: D, phi: D, _gap: Option<D>) -> D {
        phi
    }
    fn buckled_tension_scaled<D: Number>(&self, _s: D, phi: D) -> D {
        phi
    }
    fn energy<D: Number>(&self, e: D) -> D {
        e * e * 0.5
    }
    fn lock_strain(&self) -> Option<f64> {
        None
    }
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        Some(1.0)
    }
    fn small_strain_stiffness(&self) -> (f64, f64) {
        (1.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual64, first_derivative};

    #[test]
    fn constructors_reject_bad_input() {
        assert!(matches!(
            PaperLaw::new(f64::NAN, 0.3),
            Err(FiberError::EtaOutOfRange { .. })
        ));
        assert!(matches!(
            PaperLaw::new(1.5, 0.3),
            Err(FiberError::EtaOutOfRange { eta }) if eta == 1.5
        ));
        assert!(matches!(
            PaperLaw::new(-0.1, 0.3),
            Err(FiberError::EtaOutOfRange { .. })
        ));
        assert!(matches!(
            PaperLaw::new(0.5, 0.0),
            Err(FiberError::EpsStarOutOfRange { eps_star }) if eps_star == 0.0
        ));
        assert!(matches!(
            PaperLaw::new(0.5, f64::NAN),
            Err(FiberError::EpsStarOutOfRange { .. })
        ));
        assert!(PaperLaw::new(1.0, f64::INFINITY).is_ok());
    }

    #[test]
    fn stiffness_matches_eq_stiffness_2d() {
        // c(e) = (1 + e/eps*)/(1 - e/eps*)^3 on the taut branch (eq:stiffness_2D), by AD.
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        for &e in &[0.0, 0.01, 0.1, 0.2, 0.29] {
            let (_, c) = first_derivative(|x: Dual64| law.taut_tension(x), e);
            let u: f64 = e / 0.3;
            let expected = (1.0 + u) / (1.0 - u).powi(3);
            approx::assert_relative_eq!(c, expected, max_relative = 1e-14);
        }
        let (_, c) = first_derivative(|x: Dual64| law.buckled_tension(x), -0.2);
        assert_eq!(c, 0.05);
    }

    #[test]
    fn energy_derivative_is_tension() {
        let law = PaperLaw::new(0.2, 0.5).unwrap();
        for &e in &[-0.3, -1e-3, 1e-6, 0.1, 0.4] {
            let (_, t) = first_derivative(|x: Dual64| law.energy(x), e);
            let expected = if e < 0.0 {
                law.buckled_tension(e)
            } else {
                law.taut_tension(e)
            };
            approx::assert_relative_eq!(t, expected, max_relative = 1e-12);
        }
    }

    #[test]
    fn scaled_forms_agree_with_plain_form() {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        let (s, phi) = (0.5, 0.246);
        let e = s * phi;
        approx::assert_relative_eq!(
            law.taut_tension_scaled(s, phi, Some(0.3 - e)) * s,
            law.taut_tension(e),
            max_relative = 1e-15
        );
        approx::assert_relative_eq!(
            law.taut_tension_scaled(s, phi, None) * s,
            law.taut_tension(e),
            max_relative = 1e-15
        );
        approx::assert_relative_eq!(
            law.buckled_tension_scaled(s, -phi) * s,
            law.buckled_tension(-e),
            max_relative = 1e-15
        );
    }
}
