//! What is particular to the spherical cell (module docs of [`super`], MODEL.md §11): the
//! crossover cone and buckled fraction of `diag(lr, lt, lt)`, the 3D observables, and the
//! far-field curve `er = n3 eps + h eps^2` with its curvature from the sphere kernel.

use super::CellPoint;
use super::flow::Flow;
use crate::analytic::sphere_far_field;
use crate::asymptotic::far_field::FarFieldCurve;
use crate::error::FiberError;
use crate::kernel::Kernel;
use crate::kernel::sphere::axisymmetric_stress;
use crate::law::FiberLaw;
use crate::observables::Observables;
use crate::problems::uniaxial_sphere::order_s3;
use num_dual::Dual64;

/// The crossover cone's half-angle from the radial axis and the buckled fraction of
/// `diag(1 + er, 1 + et, 1 + et)`: `fb` is the kernel's measure of the buckled directions
/// (`c0` when the radial fibers are taut, `1 - c0` when the tangential ones are), and
/// `cos alpha0 = c0` (`alpha0 = 0` or `pi/2` without a cone).
///
/// # Errors
/// The kernel's.
pub(super) fn crossover<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    er: f64,
    et: f64,
) -> Result<(f64, f64), FiberError> {
    let fb = axisymmetric_stress(law, kernel, er, et)?[2];
    let c0 = if er > 0.0 && et < 0.0 {
        fb
    } else if er < 0.0 && et > 0.0 {
        1.0 - fb
    } else if er >= 0.0 && et >= 0.0 {
        // All taut: the cone is the whole sphere.
        0.0
    } else {
        1.0
    };
    Ok((c0.clamp(0.0, 1.0).acos(), fb))
}

/// The observables of the local deformation `diag(lr, lt, lt)`: `k = lr/lt`, `S3` about the
/// radial axis in the field `s`, `rho/rho0 = 1/(lr lt^2)` and its excess without cancellation.
pub(super) fn observables(p: &CellPoint) -> Observables {
    let ln_l1 = p.er.ln_1p();
    let ln_l2 = p.ep.ln_1p();
    let ln_k = ln_l1 - ln_l2;
    let ln_rho = -(ln_l1 + 2.0 * ln_l2);
    Observables {
        ln_l1,
        ln_l2,
        k: ln_k.exp(),
        ln_k,
        s: order_s3(1.0 + p.er, 1.0 + p.ep),
        rho: ln_rho.exp(),
        ln_rho,
        rho_excess: ln_rho.exp_m1(),
        alpha0: p.alpha0,
        fb: p.fb,
    }
}

/// The strain scale of the law's nonlinearity: `1/max(1, |tau_t|, |tau_b|)` with the
/// second-order coefficients `T = e (1 + tau e)` of each branch (dual numbers at `e = 0`), and
/// at most its taut kink (saenopy's `lambda_s`).
pub(super) fn nonlinear_scale<L: FiberLaw>(law: &L) -> f64 {
    let e = Dual64::new(0.0, 1.0);
    let tau_t = law.taut_ratio(e, None).eps / law.taut_ratio(e, None).re;
    let tau_b = law.buckled_ratio(e).eps / law.buckled_ratio(e).re;
    let mut scale = 1.0 / tau_t.abs().max(tau_b.abs()).max(1.0);
    if let Some(k) = law.taut_kink()
        && k > 0.0
    {
        scale = scale.min(k);
    }
    if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        1.0
    }
}

/// The far-field invariant curve of the spherical cell, `er = n3 eps + h eps^2` (`eps = -ep`).
///
/// Invariance under the flow, `d er/ds = (d er/d eps)(d eps/ds)`, `d eps/ds = -(er - ep)`, gives
/// `der/ds = -eps [n3 (n3 + 1) + (3 n3 + 2) h eps + O(eps^2)]` on the curve. With
/// `der/ds = eps [a1 + (a2 + b h) eps + O(eps^2)]` from the flow (affine in `h` at this order),
/// `h = -a2/(b + 3 n3 + 2)`. `a2` and `b` are taken from the kernel on dual numbers in `eps` at a
/// small `eps = t` (`1e-6` of the law's nonlinear scale): `(der'(t) - der(t)/t)/t`, accurate
/// to `O(t)` relative, which leaves the start's error `O(t eps0^2)`. `g0 = a1` is the kernel's
/// check of the septic, `-n3 (n3 + 1)`.
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`; the
/// kernel's.
pub(super) fn far_field_curve<L: FiberLaw>(
    flow: &Flow<'_, L>,
) -> Result<FarFieldCurve, FiberError> {
    let n = sphere_far_field::exponent(flow.law.stiffness_ratio())?;
    let t = 1e-6 * nonlinear_scale(flow.law);
    // (a1 + (a2 + b h) t, a2 + b h) of the module docs at h.
    let parts = |h: f64| -> Result<(f64, f64), FiberError> {
        let ep = Dual64::new(-t, -1.0);
        let er = Dual64::new(n * t + h * t * t, n + 2.0 * h * t);
        let [_, der] = flow.rhs(ep, er)?;
        let g = der.re / t; // a1 + (a2 + b h) t
        Ok((g, (der.eps - g) / t))
    };
    let (g, d0) = parts(0.0)?;
    let step = d0.abs().max(1.0);
    let (_, d1) = parts(step)?;
    let beta = (d1 - d0) / step;
    let h = -d0 / (beta + 3.0 * n + 2.0);
    Ok(FarFieldCurve {
        n,
        h,
        g0: g - d0 * t,
    })
}
