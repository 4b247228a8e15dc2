//! Small-stretch start of the uniaxial solver (eq:poisson with `nu -> nu_c`):
//! `lx = 1 - nu_c (lz - 1) + O((lz - 1)^2)`.

use crate::analytic::small_strain::nu_c;
use crate::error::FiberError;
use crate::law::FiberLaw;

/// `ln lx` of the small-strain asymptote `lx = 1 - nu_c e1`, or `None` where it is not positive
/// enough to be a useful start (`nu_c e1 > 1/2`).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] if the law's stiffness ratio is outside `(0, 1]`.
pub fn ln_lateral_start<L: FiberLaw>(law: &L, e1: f64) -> Result<Option<f64>, FiberError> {
    let nu = nu_c(law.stiffness_ratio())?;
    let d = nu * e1;
    Ok((d < 0.5).then(|| (-d).ln_1p()))
}
