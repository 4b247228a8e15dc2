//! The affine stress of a discrete orientation distribution (docs/NETWORK.md §5): fibers in
//! finitely many reference directions `a_k` with weights `w_k` (a lattice, or the fibers of a
//! network), each strained affinely, `m_k = F n_k`, `e_k = |m_k| - 1`. The orientation integral
//! of MODEL.md §3 becomes a weighted sum,
//! `Sigma = (1/J) sum_k w_k T(e_k) m_k m_k^T / |m_k|` with `sum_k w_k = 1` (the virial kernel,
//! normalized by `rho0 c0` as the continuum stress), and the energy density
//! `W = sum_k w_k U(e_k)`.

use crate::error::FiberError;
use crate::law::FiberLaw;

/// One reference direction: its angle from axis 1 and its weight (fiber length fraction).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Direction {
    /// Reference angle from axis 1, radians.
    pub angle: f64,
    /// Weight (normalized by the sum of all weights).
    pub weight: f64,
}

fn strain_and_tension<L: FiberLaw>(
    law: &L,
    f: [[f64; 2]; 2],
    d: &Direction,
) -> Result<([f64; 2], f64, f64), FiberError> {
    let (s, c) = d.angle.sin_cos();
    let m = [f[0][0] * c + f[0][1] * s, f[1][0] * c + f[1][1] * s];
    let e = m[0].hypot(m[1]) - 1.0;
    if let Some(es) = law.lock_strain()
        && e >= es
    {
        return Err(FiberError::BeyondLock {
            stretch: 1.0 + e,
            lock: 1.0 + es,
        });
    }
    let t = if e < 0.0 {
        law.buckled_tension(e)
    } else {
        law.taut_tension(e)
    };
    Ok((m, e, t))
}

fn total_weight(dirs: &[Direction]) -> Result<f64, FiberError> {
    let w: f64 = dirs.iter().map(|d| d.weight).sum();
    if dirs.iter().all(|d| d.weight >= 0.0 && d.angle.is_finite()) && w > 0.0 && w.is_finite() {
        Ok(w)
    } else {
        Err(FiberError::OutOfRange {
            name: "direction weights",
            range: "finite, >= 0, with a positive sum",
            value: w,
        })
    }
}

/// The Cauchy stress (normalized by `rho0 c0`, virial kernel) of the directions `dirs` under the
/// affine deformation `f` (row-major, `f[i][j] = F_ij`).
///
/// ```
/// use fibernet::{PaperLaw, kernel::discrete::{discrete_stress, Direction}};
/// use std::f64::consts::PI;
/// // Three directions 60 degrees apart are isotropic to second order: at small strain the
/// // material-linear stress is the continuum one, Sigma_11 = 3/8 e, Sigma_22 = 1/8 e.
/// let dirs: Vec<_> = (0..3).map(|k| Direction { angle: k as f64 * PI / 3.0, weight: 1.0 }).collect();
/// let s = discrete_stress(&PaperLaw::material_linear(), &dirs, [[1.0 + 1e-8, 0.0], [0.0, 1.0]])?;
/// approx::assert_relative_eq!(s[0][0] / 1e-8, 0.375, max_relative = 1e-6);
/// approx::assert_relative_eq!(s[1][1] / 1e-8, 0.125, max_relative = 1e-6);
/// # Ok::<(), fibernet::FiberError>(())
/// ```
///
/// # Errors
/// [`FiberError::BeyondLock`] if a direction reaches its lock; [`FiberError::OutOfRange`] for
/// negative or non-finite weights; [`FiberError::NonPositiveStretch`] for `det F <= 0`.
pub fn discrete_stress<L: FiberLaw>(
    law: &L,
    dirs: &[Direction],
    f: [[f64; 2]; 2],
) -> Result<[[f64; 2]; 2], FiberError> {
    let w = total_weight(dirs)?;
    let j = f[0][0] * f[1][1] - f[0][1] * f[1][0];
    if j.is_nan() || j <= 0.0 {
        return Err(FiberError::NonPositiveStretch {
            name: "det F",
            value: j,
        });
    }
    let mut s = [[0.0; 2]; 2];
    for d in dirs {
        let (m, e, t) = strain_and_tension(law, f, d)?;
        let scale = d.weight / w * t / (1.0 + e) / j;
        for a in 0..2 {
            for b in 0..2 {
                s[a][b] += scale * m[a] * m[b];
            }
        }
    }
    Ok(s)
}

/// The energy density `W = sum_k w_k U(e_k)` (per `rho0 c0`, weights normalized) of the
/// directions `dirs` under `f`.
///
/// # Errors
/// As [`discrete_stress`].
pub fn discrete_energy_density<L: FiberLaw>(
    law: &L,
    dirs: &[Direction],
    f: [[f64; 2]; 2],
) -> Result<f64, FiberError> {
    let w = total_weight(dirs)?;
    let mut u = 0.0;
    for d in dirs {
        let (_, e, _) = strain_and_tension(law, f, d)?;
        u += d.weight / w * law.energy(e);
    }
    Ok(u)
}
