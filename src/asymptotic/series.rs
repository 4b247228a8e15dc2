//! Small-stretch Taylor series of uniaxial stretch about `lz = 1` (MODEL.md §7, issue 3 item 4).
//!
//! In the axial strain `e = lz - 1`, write `lx = 1 - e nu(e)`. The lateral condition
//! `Sigma_xx = 0` is `I_22(e, -e nu) = 0`, which vanishes identically at `e = 0`; on the kernel's
//! scaled strains (`Deformation::from_scaled_strains(e, 1, -nu)`, which returns `I_22/e`) it is a
//! regular equation `G(e, nu) = 0` whose root at `e = 0` is `nu_c`. The coefficients of `nu(e)` are
//! found by Newton's method on truncated Taylor series ([`taylor::Taylor`]):
//! `nu <- nu - G(e, nu)/G_nu(0, nu_c)`, each step exact to one more order (the error at order `k`
//! meets only the constant `G_nu(0, nu_c)`), so `N` steps give `N` orders; no finite differences
//! and no fits. Then `lambda_x = 1 - e nu`, `rho/rho0 = 1/((1 + e)(1 - e nu))`, and
//! `E_zz = Sigma_zz/e = (2/pi)((1+e)/(1 - e nu)) I_11/e` from the same kernel evaluation.
//!
//! The stiffening `T = e + 2 e^2/eps* + ...` enters the stress at second order, i.e. `nu` and
//! `E_zz` from their first-order coefficients on; for `eps* = inf` the first-order coefficient of
//! `nu` vanishes (tools/ref_limits.py finds the same).

use crate::Number;
use crate::analytic::small_strain::nu_c;
use crate::analytic::sphere::nu_c as nu_c_sphere;
use crate::error::FiberError;
use crate::kernel::sphere::axisymmetric_scaled;
use crate::kernel::stress::{Kernel, reduced_integrals};
use crate::kinematics::Deformation;
use crate::law::FiberLaw;
use num_dual::{Dual64, DualNum, first_derivative};
use std::f64::consts::FRAC_2_PI;
use taylor::Taylor;

/// Largest order [`small_stretch_series`] computes.
pub const MAX_ORDER: usize = 24;

/// Taylor coefficients about `lz = 1` in `e = lz - 1`, lowest order first (INTERFACE.md
/// `series`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SmallStretchSeries {
    /// Poisson ratio `nu(e)`; `nu[0] = nu_c`.
    pub nu: Vec<f64>,
    /// Lateral stretch `lx = 1 - e nu(e)`.
    pub lambda_x: Vec<f64>,
    /// Density ratio `rho/rho0 = 1/((1 + e) lx)`.
    pub rho: Vec<f64>,
    /// Secant modulus `E_zz = Sigma_zz/e`; `e_zz[0] = E0_zz`.
    pub e_zz: Vec<f64>,
}

/// `G(e, nu) = I_22(e, -e nu)/e` on the scaled kernel.
fn g<L: FiberLaw, D: Number>(law: &L, kernel: Kernel, e: D, nu: D) -> Result<(D, D), FiberError> {
    let r = reduced_integrals(
        law,
        kernel,
        &Deformation::from_scaled_strains(e, D::one(), -nu),
    )?;
    Ok((r.i22, r.i11))
}

fn series_n<L: FiberLaw, const N: usize>(
    law: &L,
    kernel: Kernel,
    order: usize,
) -> Result<SmallStretchSeries, FiberError> {
    let nu0 = nu_c(law.stiffness_ratio())?;
    // G_nu(0, nu_c) by a dual number.
    let (_, g_nu) = first_derivative(
        |nu: Dual64| {
            g(law, kernel, Dual64::from(0.0), nu)
                .map(|(a, _)| a)
                .unwrap_or(Dual64::from(f64::NAN))
        },
        nu0,
    );
    if !g_nu.is_finite() || g_nu == 0.0 {
        return Err(FiberError::NoConvergence {
            solver: "small-stretch series",
            reason: format!("dG/dnu = {g_nu} at e = 0"),
        });
    }
    let e = Taylor::<N>::variable(0.0);
    let mut nu = Taylor::<N>::constant(nu0);
    for _ in 0..order {
        let (r, _) = g(law, kernel, e, nu)?;
        nu -= r / g_nu;
    }
    let (_, i11) = g(law, kernel, e, nu)?;
    let lx = -(e * nu) + 1.0;
    let rho = ((e + 1.0) * lx).recip();
    let e_zz = (e + 1.0) / lx * i11 * FRAC_2_PI;
    let take = |s: Taylor<N>| s.coeffs()[..=order].to_vec();
    Ok(SmallStretchSeries {
        nu: take(nu),
        lambda_x: take(lx),
        rho: take(rho),
        e_zz: take(e_zz),
    })
}

/// The small-stretch series of `nu`, `lambda_x`, `rho/rho0` and `E_zz` to `order` (module docs).
///
/// ```
/// use fibernet::{PaperLaw, Kernel, asymptotic::series::small_stretch_series};
/// let s = small_stretch_series(&PaperLaw::material_linear(), Kernel::Virial, 3).unwrap();
/// approx::assert_relative_eq!(s.nu[0], 1.0 / 3.0, max_relative = 1e-14);
/// assert!(s.nu[1].abs() < 1e-14); // no first-order term without stiffening
/// approx::assert_relative_eq!(s.e_zz[0], 1.0 / 3.0, max_relative = 1e-14);
/// ```
///
/// # Errors
/// [`FiberError::OutOfRange`] for `order` outside `1..=MAX_ORDER`.
pub fn small_stretch_series<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    order: usize,
) -> Result<SmallStretchSeries, FiberError> {
    match order {
        1..=6 => series_n::<L, 7>(law, kernel, order),
        7..=12 => series_n::<L, 13>(law, kernel, order),
        13..=MAX_ORDER => series_n::<L, 25>(law, kernel, order),
        _ => Err(FiberError::OutOfRange {
            name: "order",
            range: "1..=24",
            value: order as f64,
        }),
    }
}

/// `G3(e, nu) = I_t(e, -e nu)/e` on the sphere's scaled kernel, with `I_a/e`.
fn g3<L: FiberLaw, D: Number>(law: &L, kernel: Kernel, e: D, nu: D) -> Result<(D, D), FiberError> {
    let [ia, it] = axisymmetric_scaled(law, kernel, e, D::one(), -nu)?;
    Ok((it, ia))
}

fn series_sphere_n<L: FiberLaw, const N: usize>(
    law: &L,
    kernel: Kernel,
    order: usize,
) -> Result<SmallStretchSeries, FiberError> {
    let nu0 = nu_c_sphere(law.stiffness_ratio())?;
    let (_, g_nu) = first_derivative(
        |nu: Dual64| {
            g3(law, kernel, Dual64::from(0.0), nu)
                .map(|(a, _)| a)
                .unwrap_or(Dual64::from(f64::NAN))
        },
        nu0,
    );
    if !g_nu.is_finite() || g_nu == 0.0 {
        return Err(FiberError::NoConvergence {
            solver: "3D small-stretch series",
            reason: format!("dG/dnu = {g_nu} at e = 0"),
        });
    }
    let e = Taylor::<N>::variable(0.0);
    let mut nu = Taylor::<N>::constant(nu0);
    for _ in 0..order {
        let (r, _) = g3(law, kernel, e, nu)?;
        nu -= r / g_nu;
    }
    let (_, ia) = g3(law, kernel, e, nu)?;
    let lx = -(e * nu) + 1.0;
    let rho = ((e + 1.0) * lx * lx).recip();
    // E_zz = Sigma_zz/e = (lz/lx^2) I_a/e.
    let e_zz = (e + 1.0) / (lx * lx) * ia;
    let take = |s: Taylor<N>| s.coeffs()[..=order].to_vec();
    Ok(SmallStretchSeries {
        nu: take(nu),
        lambda_x: take(lx),
        rho: take(rho),
        e_zz: take(e_zz),
    })
}

/// The small-stretch series of 3D uniaxial stretch (both lateral directions free,
/// `F = diag(1 + e, lx, lx)`), to `order`: as [`small_stretch_series`], on the sphere's scaled
/// kernel ([`axisymmetric_scaled`]); `nu[0]` is the 3D `nu_c` of the quintic
/// ([`crate::analytic::sphere::nu_c`]), `rho = 1/((1 + e) lx^2)`, `E_zz = (lz/lx^2) I_a/e`.
///
/// ```
/// use fibernet::{PaperLaw, Kernel, asymptotic::series::small_stretch_series_sphere};
/// let s = small_stretch_series_sphere(&PaperLaw::material_linear(), Kernel::Virial, 3).unwrap();
/// approx::assert_relative_eq!(s.nu[0], 0.25, max_relative = 1e-14);
/// approx::assert_relative_eq!(s.e_zz[0], 1.0 / 6.0, max_relative = 1e-14);
/// ```
///
/// # Errors
/// As [`small_stretch_series`].
pub fn small_stretch_series_sphere<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    order: usize,
) -> Result<SmallStretchSeries, FiberError> {
    match order {
        1..=6 => series_sphere_n::<L, 7>(law, kernel, order),
        7..=12 => series_sphere_n::<L, 13>(law, kernel, order),
        13..=MAX_ORDER => series_sphere_n::<L, 25>(law, kernel, order),
        _ => Err(FiberError::OutOfRange {
            name: "order",
            range: "1..=24",
            value: order as f64,
        }),
    }
}
