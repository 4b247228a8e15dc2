//! Far-field asymptotics of the contracting cell beyond the power law (MODEL.md §6; extends the
//! appendix "Far-Field Decay").
//!
//! The solutions of eq:cell_ode that decay at infinity lie on one invariant curve of the
//! autonomous system of the cell problem (`problems::cell`). Written as a graph over the hoop strain
//! `eps = -ep = |u|/R`,
//!
//! ```text
//! er = n eps + h eps^2 + O(eps^3),
//! ```
//!
//! where the linear term is the power law `u ~ -A R^-n` (eq:ff_beta) and the curvature `h` is the
//! first nonlinear correction (geometric nonlinearity of `e = |F n| - 1`, the virial factors, and
//! the stiffening `T = e + 2 e^2/eps* + ...`). Invariance of the curve under the flow,
//! `d er/ds = (d er/d eps)(d eps/ds)` with `d eps/ds = -(er - ep)`, gives at first order the
//! condition `G(0) = -n (n+1)` — the far-field equation itself, recovered here from the stress
//! kernel as a check — and at second order `G'(0) = -(3n + 2) h`, where
//! `G(t) = (d er/ds)/t` evaluated on `(ep, er) = (-t, n t + h t^2)`. `G'(0)` is affine in `h`; it
//! is computed exactly by a dual number in `t` on the kernel's scaled strains (regular at zero
//! strain), so `h = -G_0'(0) / (beta + 3n + 2)` with `beta = dG'(0)/dh`.
//!
//! Uses: the infinite-sheet solver starts on `er = n eps + h eps^2` (error `O(eps^3)` instead of
//! `O(eps^2)`), and the density excess at `eta = 1`, where its first-order prefactor `-(1-n)`
//! vanishes, is `rho/rho0 - 1 ~ (n^2 - n + 1 - h) (u/R)^2 ~ R^-4` (MODEL.md §6).

use crate::analytic::far_field::{Curvature, curvature, exponent};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, stress};
use crate::kinematics::Deformation;
use crate::law::FiberLaw;
use nalgebra::{Const, U1};
use num_dual::{Dual64, DualVec};

/// `G(t)` of the module docs as a dual number in `t` at `t = 0`, on the curve
/// `(ep, er) = (-t, n t + h t^2)`: returns `(G(0), G'(0))`.
fn g_at_zero<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    n: f64,
    h: f64,
) -> Result<(f64, f64), FiberError> {
    type V = DualVec<Dual64, Const<2>>;
    let t = Dual64::new(0.0, 1.0);
    let q1 = V::from_re(t * h + n).derivative(0); // er / t
    let q2 = V::from_re(Dual64::from(-1.0)).derivative(1); // ep / t
    let s = V::from_re(t);
    // Scaled stresses Sigma/t, and their q-derivatives dSigma/de.
    let st = stress(law, kernel, &Deformation::from_scaled_strains(s, q1, q2))?;
    let parts = |d: V| {
        let v = d.eps.unwrap_generic(Const::<2>, U1);
        (d.re, v[0], v[1])
    };
    let (srr, srr_lr, srr_lp) = parts(st.s11);
    let (spp, _, _) = parts(st.s22);
    let (q1r, q2r) = (t * h + n, Dual64::from(-1.0));
    let lr = t * q1r + 1.0;
    let lp = t * q2r + 1.0;
    let g = (-(lr * (srr - spp)) / lp - srr_lp * (q1r - q2r)) / srr_lr;
    Ok((g.re, g.eps))
}

/// The far-field invariant curve `er = n eps + h eps^2` (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FarFieldCurve {
    /// Decay exponent `n(eta)` (eq:ff_beta).
    pub n: f64,
    /// Curvature `h` of the invariant curve.
    pub h: f64,
    /// `G(0)` from the kernel; equals `-n (n+1)` (a check of the kernel against eq:ff_beta).
    pub g0: f64,
}

impl FarFieldCurve {
    /// The state `(ep, er)` on the curve at hoop strain `ep = -eps`.
    pub fn state(&self, eps: f64) -> [f64; 2] {
        [-eps, self.n * eps + self.h * eps * eps]
    }

    /// Density excess `rho/rho0 - 1` to second order in `eps = |u|/R`:
    /// `(1 - n) eps + (n^2 - n + 1 - h) eps^2` (first order: eq:ff_rho).
    pub fn density_excess(&self, eps: f64) -> f64 {
        let n = self.n;
        (1.0 - n) * eps + (n * n - n + 1.0 - self.h) * eps * eps
    }

    /// Anisotropy `k - 1 = (er - ep)/(1 + ep)` to second order: `(n+1) eps + (h + n + 1) eps^2`
    /// (first order: eq:ff_k).
    pub fn anisotropy_excess(&self, eps: f64) -> f64 {
        (self.n + 1.0) * eps + (self.h + self.n + 1.0) * eps * eps
    }
}

/// Compute the far-field curve of a law (module docs).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`.
pub fn far_field_curve<L: FiberLaw>(law: &L, kernel: Kernel) -> Result<FarFieldCurve, FiberError> {
    let n = exponent(law.stiffness_ratio())?;
    let (g0, d0) = g_at_zero(law, kernel, n, 0.0)?;
    // G'(0) is affine in h: the slope from a second point at the scale of G_0' (a stiff law,
    // eps* = 1e-12, has G_0' ~ 1e12, and a unit step would lose the slope to cancellation).
    let step = d0.abs().max(1.0);
    let (_, d1) = g_at_zero(law, kernel, n, step)?;
    let beta = (d1 - d0) / step;
    let h = -d0 / (beta + 3.0 * n + 2.0);
    Ok(FarFieldCurve { n, h, g0 })
}

/// The curvature `h` of [`far_field_curve`] from its closed form
/// ([`crate::analytic::far_field::curvature`]), with the kernel's exponent `p` and the law's
/// second-order coefficients `tau = d(T/e)/de` (taut) and `d(T/(eta e))/de` (buckled) at `e = 0`,
/// taken by a dual number. An independent route to the same number as [`far_field_curve`]
/// (which expands the full kernel instead); `tests/far_field_curvature.rs` compares the two.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`.
pub fn curvature_closed_form<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
) -> Result<Curvature, FiberError> {
    let eta = law.stiffness_ratio();
    let p = match kernel {
        Kernel::Virial => 1.0,
        Kernel::Unit => 2.0,
    };
    let e = Dual64::new(0.0, 1.0);
    let tau_taut = law.taut_ratio(e, None).eps;
    let tau_buckled = law.buckled_ratio(e).eps / eta;
    curvature(eta, p, tau_taut, tau_buckled)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::PaperLaw;

    #[test]
    fn kernel_reproduces_far_field_condition() {
        // G(0) = -n(n+1): the scaled kernel at zero strain and the closed-form n agree.
        for eta in [0.05, 0.3, 1.0] {
            let law = PaperLaw::new(eta, 0.3).unwrap();
            let c = far_field_curve(&law, Kernel::Virial).unwrap();
            let want = -c.n * (c.n + 1.0);
            assert!(
                (c.g0 - want).abs() < 1e-13 * want.abs(),
                "eta {eta}: {} vs {want}",
                c.g0
            );
        }
    }
}
