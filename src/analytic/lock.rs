//! Limits at the stiffening lock `lz -> 1 + eps*` of uniaxial stretch (eq:nuinf, eq:astar).
//!
//! As `lz -> 1 + eps*` the lateral stretch collapses, `lx -> 0`, so `nu = (1 - lx)/(lz - 1) ->
//! 1/eps*` (independent of `eta`), and the crossover angle tends to its `lx = 0` value,
//! `cos a0 = 1/lz = 1/(1 + eps*)`, so `fb -> 1 - (2/pi) arccos(1/(1 + eps*))`.

use crate::error::FiberError;

fn check(eps_star: f64) -> Result<(), FiberError> {
    if eps_star.is_nan() || eps_star <= 0.0 || eps_star.is_infinite() {
        return Err(FiberError::EpsStarOutOfRange { eps_star });
    }
    Ok(())
}

/// Limiting Poisson ratio `nu_inf = 1/eps*` (eq:nuinf).
///
/// # Errors
/// [`FiberError::EpsStarOutOfRange`] unless `eps*` is finite and positive.
pub fn nu_lock(eps_star: f64) -> Result<f64, FiberError> {
    check(eps_star)?;
    Ok(1.0 / eps_star)
}

/// Crossover angle at the lock, `arccos(1/(1 + eps*))`, computed as `atan(sqrt(eps*(2 + eps*)))`.
///
/// # Errors
/// [`FiberError::EpsStarOutOfRange`] unless `eps*` is finite and positive.
pub fn alpha0_lock(eps_star: f64) -> Result<f64, FiberError> {
    check(eps_star)?;
    Ok((eps_star * (2.0 + eps_star)).sqrt().atan())
}

/// Buckled fraction at the lock, `1 - (2/pi) arccos(1/(1 + eps*))`.
///
/// ```
/// let fb = fibernet::analytic::lock::fb_lock(0.3).unwrap();
/// approx::assert_relative_eq!(fb, 1.0 - std::f64::consts::FRAC_2_PI * (1.0f64 / 1.3).acos(), max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`FiberError::EpsStarOutOfRange`] unless `eps*` is finite and positive.
pub fn fb_lock(eps_star: f64) -> Result<f64, FiberError> {
    Ok(crate::kinematics::buckled_fraction(alpha0_lock(eps_star)?))
}
