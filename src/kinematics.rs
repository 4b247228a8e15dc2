//! Kinematics of a diagonal deformation (the core layer) `F = diag(l1, l2)` (MODEL.md §2; eq:alphatilde, eq:Palpha,
//! eq:densityratio, eq:Q2D, eq:S2D, eq:Srho, eq:astar, eq:buckledfrac, eq:poisson, app:order).
//!
//! Axis 1 is the stretch axis (`z` in uniaxial stretch, the radial axis for the cell); angles are
//! measured from it. All functions are exact closed forms; the ones that take strains or logarithms
//! do so to keep full relative precision where stretches are close to 1 or overflow.

use crate::Number;
use crate::error::FiberError;
use crate::law::FiberLaw;
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI};

/// The largest principal strain the stress integrals accept. At a stretch `l` the buckled fibers
/// fill the cone `|cos a| < 1/l`; above `1e15` that cone is a few ulps of the angle wide and the
/// crossover can no longer be resolved in double precision (the uniaxial solver stops finding a
/// sign change near `2^52`; `1e15` keeps a margin). Such stretches are refused with this reason.
pub const MAX_STRAIN: f64 = 1e15;

/// A diagonal deformation `F = diag(l1, l2)` carried through its strains `e_i = l_i - 1`, with
/// `ln l2` beside them when `l2` is too small for `1 + e2` to hold its digits.
///
/// The strains are stored scaled, `e_i = s q_i`: ordinarily `s = 1`; with `s` a series variable
/// about zero strain ([`Deformation::from_scaled_strains`]) the kernel returns the reduced
/// integrals divided by `s`, which stay regular at `s = 0` (the small-stretch series of the
/// asymptotic module use this).
#[derive(Debug, Clone, Copy)]
pub struct Deformation<D> {
    pub(crate) s: D,
    pub(crate) q1: D,
    pub(crate) q2: D,
    pub(crate) e1: D,
    pub(crate) e2: D,
    pub(crate) l2: D,
    /// `E_i / s` with `E_i = e_i (2 + e_i) = l_i^2 - 1`.
    pub(crate) b1: D,
    pub(crate) b2: D,
    pub(crate) ln_l2: Option<D>,
    /// `eps* - e1`, given exactly by the caller near the lock (else formed from `e1`).
    pub(crate) gap1: Option<D>,
}

impl<D: Number> Deformation<D> {
    /// From the principal strains `e1 = l1 - 1`, `e2 = l2 - 1` (each `> -1`).
    pub fn from_strains(e1: D, e2: D) -> Self {
        Self {
            s: D::one(),
            q1: e1,
            q2: e2,
            e1,
            e2,
            l2: e2 + 1.0,
            b1: e1 * (e1 + 2.0),
            b2: e2 * (e2 + 2.0),
            ln_l2: None,
            gap1: None,
        }
    }

    /// From scaled strains `e_i = s q_i`. The reduced integrals of such a deformation are returned
    /// divided by `s` (and the stresses likewise), so that they are regular as `s -> 0`: with `s`
    /// a series variable (`taylor::Taylor`) this gives the expansion about zero strain.
    pub fn from_scaled_strains(s: D, q1: D, q2: D) -> Self {
        let e1 = s * q1;
        let e2 = s * q2;
        Self {
            s,
            q1,
            q2,
            e1,
            e2,
            l2: e2 + 1.0,
            b1: q1 * (e1 + 2.0),
            b2: q2 * (e2 + 2.0),
            ln_l2: None,
            gap1: None,
        }
    }

    /// From the principal stretches `l1`, `l2`.
    pub fn from_stretches(l1: D, l2: D) -> Self {
        Self::from_strains(l1 - 1.0, l2 - 1.0)
    }

    /// From `e1 = l1 - 1` and `ln l2`: valid for any `ln l2`, including stretches far below the
    /// smallest positive double (uniaxial stretch near the lock).
    pub fn from_strain_and_log_stretch(e1: D, ln_l2: D) -> Self {
        let e2 = ln_l2.exp_m1();
        Self {
            s: D::one(),
            q1: e1,
            q2: e2,
            e1,
            e2,
            l2: ln_l2.exp(),
            b1: e1 * (e1 + 2.0),
            b2: (ln_l2 * 2.0).exp_m1(),
            ln_l2: Some(ln_l2),
            gap1: None,
        }
    }

    /// The same deformation with the distance `eps* - e1` of axis 1 to the law's lock given
    /// exactly (`None` leaves it to be formed from `e1`). Near the lock `e1` rounds to within a
    /// few ulps of `eps*`, so only the caller, who knows how the stretch was specified, can state
    /// the gap to full precision.
    #[must_use]
    pub fn with_lock_gap(self, gap: Option<D>) -> Self {
        Self { gap1: gap, ..self }
    }

    /// `eps* - e1` as given by [`Deformation::with_lock_gap`], if it was.
    pub fn lock_gap(&self) -> Option<D> {
        self.gap1
    }

    /// Strain along axis 1.
    pub fn e1(&self) -> D {
        self.e1
    }

    /// Strain along axis 2.
    pub fn e2(&self) -> D {
        self.e2
    }

    /// `ln l2`, from the stored logarithm or `ln_1p(e2)`.
    pub fn ln_l2(&self) -> D {
        self.ln_l2.unwrap_or_else(|| self.e2.ln_1p())
    }

    /// The crossover angle `a0` from axis 1 at which `|m| = 1` (eq:astar): `tan^2 a0 = E1/(-E2)`.
    /// `pi/2` when every fiber is taut or the deformation is the identity, `0` when every fiber is
    /// buckled. Assumes `l1 >= l2`.
    pub fn crossover(&self) -> D {
        let (q1, q2) = (self.q1.re(), self.q2.re());
        if q1 <= 0.0 {
            if q1 == 0.0 && q2 >= 0.0 {
                return D::from(FRAC_PI_2);
            }
            return D::zero();
        }
        if q2 >= 0.0 {
            return D::from(FRAC_PI_2);
        }
        self.b1.sqrt().atan2((-self.b2).sqrt())
    }

    /// The same deformation with the axes exchanged.
    pub(crate) fn swapped(&self) -> Self {
        Self {
            s: self.s,
            q1: self.q2,
            q2: self.q1,
            e1: self.e2,
            e2: self.e1,
            l2: self.e1 + 1.0,
            b1: self.b2,
            b2: self.b1,
            ln_l2: None,
            gap1: None,
        }
    }

    /// Finite strains, positive stretches, below the law's lock.
    pub(crate) fn validate<L: FiberLaw>(&self, law: &L) -> Result<(), FiberError> {
        let (e1, e2) = (self.e1.re(), self.e2.re());
        if e1.is_nan() || e1.is_infinite() {
            return Err(FiberError::NotFinite {
                name: "l1",
                value: e1 + 1.0,
            });
        }
        if e2.is_nan() || e2.is_infinite() {
            return Err(FiberError::NotFinite {
                name: "l2",
                value: e2 + 1.0,
            });
        }
        if e1.max(e2) > MAX_STRAIN {
            return Err(FiberError::OutOfRange {
                name: if e1 > e2 { "l1" } else { "l2" },
                range: "(0, 1e15]: above it the buckled cone |cos a| < 1/l is narrower than the double resolution of the angle",
                value: 1.0 + e1.max(e2),
            });
        }
        if e1 <= -1.0 {
            return Err(FiberError::NonPositiveStretch {
                name: "l1",
                value: e1 + 1.0,
            });
        }
        if e2 <= -1.0 && self.ln_l2.is_none() {
            return Err(FiberError::NonPositiveStretch {
                name: "l2",
                value: e2 + 1.0,
            });
        }
        if let Some(gap) = self.gap1
            && (gap.re().is_nan() || gap.re() <= 0.0)
        {
            return Err(FiberError::BeyondLock {
                stretch: 1.0 + e1,
                lock: 1.0 + law.lock_strain().unwrap_or(f64::INFINITY),
            });
        }
        if let Some(es) = law.lock_strain() {
            let emax = if self.gap1.is_some() { e2 } else { e1.max(e2) };
            if emax >= es {
                return Err(FiberError::BeyondLock {
                    stretch: 1.0 + emax,
                    lock: 1.0 + es,
                });
            }
        }
        Ok(())
    }
}

/// Deformed angle `at` of a fiber at reference angle `a` (eq:alphatilde): `tan at = tan a / k`.
pub fn deformed_angle(a: f64, k: f64) -> f64 {
    (a.sin()).atan2(k * a.cos())
}

/// Deformed orientation density `P(at) = (1/pi) k/(cos^2 at + k^2 sin^2 at)` on `(-pi/2, pi/2]`
/// (eq:Palpha); normalized to one over that interval.
///
/// ```
/// use fibernet::kinematics::orientation_density;
/// let k = 2.0;
/// approx::assert_relative_eq!(orientation_density(0.0, k), k / std::f64::consts::PI);
/// approx::assert_relative_eq!(orientation_density(std::f64::consts::FRAC_PI_2, k), 1.0 / (std::f64::consts::PI * k));
/// ```
pub fn orientation_density(at: f64, k: f64) -> f64 {
    let (s, c) = at.sin_cos();
    k / (PI * (c * c + k * k * s * s))
}

/// Nematic order `S = (k - 1)/(k + 1)` (eq:S2D), from `ln k` so that it stays exact when `k`
/// overflows: `S = tanh(ln k / 2)`.
pub fn order_parameter_from_ln_k<D: Number>(ln_k: D) -> D {
    (ln_k * 0.5).tanh()
}

/// Nematic order `S = (k - 1)/(k + 1)` (eq:S2D).
pub fn order_parameter(k: f64) -> f64 {
    (k - 1.0) / (k + 1.0)
}

/// Nematic tensor `Q = (S/2) diag(1, -1)` in the (axis 1, axis 2) frame (eq:Q2D, with axis 1 the
/// stretch axis; the paper prints it in the (x, z) order).
pub fn nematic_tensor(k: f64) -> [[f64; 2]; 2] {
    let s = order_parameter(k);
    [[0.5 * s, 0.0], [0.0, -0.5 * s]]
}

/// Orientation tensor `A_ij = <m_i m_j/|m|^2>` over the deformed distribution (app:order):
/// `A_11 = l1/(l1 + l2)`, `A_22 = l2/(l1 + l2)`, `A_12 = 0`.
pub fn orientation_tensor(l1: f64, l2: f64) -> [[f64; 2]; 2] {
    let s = l1 + l2;
    [[l1 / s, 0.0], [0.0, l2 / s]]
}

/// Density ratio `rho/rho0 = 1/(l1 l2)` (eq:densityratio), as its logarithm `-ln l1 - ln l2`.
pub fn ln_density_ratio<D: Number>(ln_l1: D, ln_l2: D) -> D {
    -ln_l1 - ln_l2
}

/// Density ratio `rho/rho0 = 1/(l1 l2)` (eq:densityratio).
pub fn density_ratio(l1: f64, l2: f64) -> f64 {
    1.0 / (l1 * l2)
}

/// Crossover angle `a0` (eq:astar) from the strains `e_i = l_i - 1`, for `e1 >= e2`:
/// `tan^2 a0 = e1 (2 + e1) / (-e2 (2 + e2))`, i.e. `cos^2 a0 = (1 - l2^2)/(l1^2 - l2^2)`, without
/// cancellation. `pi/2` if every fiber is taut (`e2 >= 0`), `0` if every fiber is buckled
/// (`e1 <= 0`).
pub fn crossover_angle<D: Number>(e1: D, e2: D) -> D {
    Deformation::from_strains(e1, e2).crossover()
}

/// Buckled fraction `fb = 1 - 2 a0/pi` (eq:buckledfrac).
pub fn buckled_fraction<D: Number>(a0: D) -> D {
    -a0 * FRAC_2_PI + 1.0
}

/// Poisson ratio `nu = (1 - l2)/(l1 - 1)` (eq:poisson), from the strains: `nu = -e2/e1`.
pub fn poisson_ratio<D: Number>(e1: D, e2: D) -> D {
    -e2 / e1
}

/// Reference angle of the fiber that is deformed into `at` (inverse of [`deformed_angle`]).
pub fn reference_angle(at: f64, k: f64) -> f64 {
    let a = (k * at.sin()).atan2(at.cos());
    if a > FRAC_PI_2 { a - PI } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn orientation_density_is_normalized_and_transports() {
        // int P(at) dat over (-pi/2, pi/2] = 1, and P(at) dat = da/pi (eq:Palphatilde).
        let k = 3.7;
        // Integrate in the reference angle: P(at(a)) dat/da = 1/pi.
        let h = 1e-6;
        for &a in &[0.1, 0.7, 1.3] {
            let dat = (deformed_angle(a + h, k) - deformed_angle(a - h, k)) / (2.0 * h);
            assert_relative_eq!(
                orientation_density(deformed_angle(a, k), k) * dat,
                1.0 / PI,
                max_relative = 1e-8
            );
        }
        // Normalization over one period: the midpoint rule is spectrally accurate for a smooth
        // periodic integrand.
        let n = 400;
        let h = PI / n as f64;
        let s: f64 = (0..n)
            .map(|i| h * orientation_density(-FRAC_PI_2 + h * (i as f64 + 0.5), 1.3))
            .sum();
        assert_relative_eq!(s, 1.0, max_relative = 1e-12);
    }

    #[test]
    fn orientation_tensor_matches_q() {
        let (l1, l2) = (1.3, 0.6);
        let a = orientation_tensor(l1, l2);
        let q = nematic_tensor(l1 / l2);
        assert_relative_eq!(a[0][0] - 0.5, q[0][0], max_relative = 1e-15);
        assert_relative_eq!(a[1][1] - 0.5, q[1][1], max_relative = 1e-15);
        assert_relative_eq!(a[0][0] + a[1][1], 1.0);
    }

    #[test]
    fn crossover_matches_eq_astar() {
        let (l1, l2): (f64, f64) = (1.2, 0.7);
        let a0 = crossover_angle(l1 - 1.0, l2 - 1.0);
        assert_relative_eq!(
            a0.cos().powi(2),
            (1.0 - l2 * l2) / (l1 * l1 - l2 * l2),
            max_relative = 1e-14
        );
        assert_eq!(crossover_angle(0.1, 0.05), FRAC_PI_2);
        assert_eq!(crossover_angle(-0.1, -0.2), 0.0);
    }

    #[test]
    fn order_from_log_agrees() {
        for &k in &[1.0, 1.5, 10.0, 1e10] {
            assert_relative_eq!(
                order_parameter_from_ln_k(f64::ln(k)),
                order_parameter(k),
                max_relative = 1e-15
            );
        }
        assert_eq!(order_parameter_from_ln_k(1e5), 1.0);
    }

    #[test]
    fn reference_angle_inverts() {
        let k = 2.5;
        for &a in &[0.0, 0.3, 1.2, 1.5] {
            assert_relative_eq!(reference_angle(deformed_angle(a, k), k), a, epsilon = 1e-15);
        }
    }
}
