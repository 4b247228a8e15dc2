//! All closed-form limits of one law in one struct (what `fibernet limits` prints).

use crate::analytic::{far_field, lock, small_strain};
use crate::error::FiberError;
use crate::kinematics::buckled_fraction;
use crate::law::FiberLaw;

/// The closed-form and asymptotic limits of a law (`fibernet limits`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Limits {
    /// The buckling ratio `eta = c(0-)/c(0+)` of the law.
    pub eta: f64,
    /// The lock strain `eps*`, with a lock.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps_star: Option<f64>,
    /// Small-strain Poisson ratio `nu_c` (eq:nu0_transcendental).
    pub nu_c: f64,
    /// Small-strain crossover angle, `nu_c = cot^2 alpha0_c`.
    pub alpha0_c: f64,
    /// Small-strain modulus `E0_zz`.
    pub e0_zz: f64,
    /// Small-strain buckled fraction `1 - 2 alpha0_c/pi`.
    pub fb_small: f64,
    /// Density slope `nu_c - 1` (eq:rho_small).
    pub rho_slope: f64,
    /// Far-field exponent `n` (eq:ff_beta).
    pub n: f64,
    /// Far-field crossover angle `atan(sqrt n)`.
    pub alpha0_far: f64,
    /// Far-field buckled fraction.
    pub fb_far: f64,
    /// `1/eps*` (eq:nuinf), with a finite `eps*`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nu_lock: Option<f64>,
    /// Buckled fraction at the lock, with a finite `eps*`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fb_lock: Option<f64>,
}

/// Evaluate every limit of `law`.
///
/// ```
/// let l = fibernet::analytic::limits::limits(&fibernet::PaperLaw::new(1.0, 0.3).unwrap()).unwrap();
/// approx::assert_relative_eq!(l.nu_c, 1.0 / 3.0, max_relative = 1e-15);
/// approx::assert_relative_eq!(l.n, 1.0, max_relative = 1e-15);
/// approx::assert_relative_eq!(l.nu_lock.unwrap(), 1.0 / 0.3, max_relative = 1e-15);
/// ```
///
/// # Errors
/// Only if a solve fails (it does not for valid laws).
pub fn limits<L: FiberLaw>(law: &L) -> Result<Limits, FiberError> {
    let eta = law.stiffness_ratio();
    let (c_taut, _) = law.small_strain_stiffness();
    let alpha0_c = small_strain::alpha0_c(eta)?;
    let nu_c = small_strain::nu_c(eta)?;
    let alpha0_far = far_field::alpha0_far(eta)?;
    let es = law.lock_strain().unwrap_or(f64::INFINITY);
    let finite = es.is_finite();
    Ok(Limits {
        eta,
        eps_star: law.lock_strain(),
        nu_c,
        alpha0_c,
        // E0_zz is linear in the stiffnesses: c(0+) times its value at c(0+) = 1.
        e0_zz: c_taut * small_strain::e0_zz(eta)?,
        fb_small: buckled_fraction(alpha0_c),
        rho_slope: nu_c - 1.0,
        n: alpha0_far.tan().powi(2),
        alpha0_far,
        fb_far: buckled_fraction(alpha0_far),
        nu_lock: if finite {
            Some(lock::nu_lock(es)?)
        } else {
            None
        },
        fb_lock: if finite {
            Some(lock::fb_lock(es)?)
        } else {
            None
        },
    })
}
