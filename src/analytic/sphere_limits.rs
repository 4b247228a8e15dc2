//! Every closed-form limit of one law in three dimensions (`fibernet limits --dim 3`): the
//! small-strain uniaxial values of [`crate::analytic::sphere`], the spherical cell's far field
//! and the lock of 3D uniaxial stretch ([`crate::analytic::sphere_far_field`]).

use crate::analytic::{lock, sphere, sphere_far_field};
use crate::error::FiberError;
use crate::law::FiberLaw;

/// The closed-form limits of a law in 3D (the keys of [`crate::analytic::limits::Limits`], with
/// `n3` for the spherical cell's exponent).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SphereLimits {
    /// The buckling ratio `eta = c(0-)/c(0+)` of the law.
    pub eta: f64,
    /// The lock strain `eps*`, with a lock.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps_star: Option<f64>,
    /// Small-strain Poisson ratio of 3D uniaxial stretch, `nu_c = c0^2/(1 - c0^2)`.
    pub nu_c: f64,
    /// Small-strain crossover cone's half-angle from the stretch axis, `acos c0`.
    pub alpha0_c: f64,
    /// Small-strain modulus `E0_zz` (times the law's taut stiffness).
    pub e0_zz: f64,
    /// Small-strain buckled fraction `c0` (the directions outside the taut cone about the axis).
    pub fb_small: f64,
    /// Density slope `d(rho/rho0)/dlz = 2 nu_c - 1` at `lz = 1` (`rho = 1/(lz lx^2)`).
    pub rho_slope: f64,
    /// Far-field exponent `n3` of the spherical cell, `|u| ~ R^-n3`.
    pub n3: f64,
    /// Far-field cone's half-angle from the radial direction, `tan^2 alpha0 = n3`.
    pub alpha0_far: f64,
    /// Far-field buckled fraction `cos alpha0_far = 1/sqrt(1 + n3)`.
    pub fb_far: f64,
    /// `1/eps*` at the lock of 3D uniaxial stretch, with a finite `eps*`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nu_lock: Option<f64>,
    /// Buckled fraction `1/(1 + eps*)` at the lock, with a finite `eps*`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fb_lock: Option<f64>,
    /// The collapse stretch `lz_c` of 3D stretch thinning (`F = diag(lz, 1, lx)`: `lx -> 0` as
    /// `lz -> lz_c`, no equilibrium beyond), where it exists. Not a closed form but the root of
    /// a 2D integral (docs/MODEL.md §12): [`limits`] leaves it `None`, and the façade's
    /// `Model::limits_sphere` fills it (virial kernel; the unit kernel has no collapse).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub held_collapse: Option<f64>,
    /// `(lz_c - 1)/eps*` of [`SphereLimits::held_collapse`], with a lock.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub held_collapse_reduced: Option<f64>,
}

/// Evaluate every 3D limit of `law`.
///
/// ```
/// let l = fibernet::analytic::sphere_limits::limits(&fibernet::LinearLaw).unwrap();
/// approx::assert_relative_eq!(l.nu_c, 0.25, max_relative = 1e-14);
/// approx::assert_relative_eq!(l.n3, 2.0, max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for a stiffness ratio outside `(0, 1]`.
pub fn limits<L: FiberLaw>(law: &L) -> Result<SphereLimits, FiberError> {
    let eta = law.stiffness_ratio();
    let (c_taut, _) = law.small_strain_stiffness();
    let c0 = sphere::cos_alpha0_c(eta)?;
    let nu_c = sphere::nu_c(eta)?;
    let c_far = sphere_far_field::cos_alpha0_far(eta)?;
    let es = law.lock_strain().filter(|e| e.is_finite());
    Ok(SphereLimits {
        eta,
        eps_star: law.lock_strain(),
        nu_c,
        alpha0_c: sphere::alpha0_c(eta)?,
        e0_zz: c_taut * sphere::e0_zz(eta)?,
        fb_small: c0,
        rho_slope: 2.0 * nu_c - 1.0,
        n3: sphere_far_field::exponent(eta)?,
        alpha0_far: c_far.acos(),
        fb_far: sphere_far_field::fb_far(eta)?,
        nu_lock: es.map(lock::nu_lock).transpose()?,
        fb_lock: es.map(sphere_far_field::fb_lock).transpose()?,
        held_collapse: None,
        held_collapse_reduced: None,
    })
}
