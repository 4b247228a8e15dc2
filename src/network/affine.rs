//! The affine model of a discrete set of fiber directions (docs/NETWORK.md §5): the directions
//! of a network's fibers, the traction-free uniaxial stretch of such a set, and the virial
//! stress of a deformed network (which under an affine placement is the discrete affine stress
//! of `kernel::discrete` times the fiber density `rho0`).

use super::graph::Network;
use crate::error::FiberError;
use crate::kernel::discrete::{Direction, discrete_stress};
use crate::law::FiberLaw;

/// The reference directions of `net`'s fibers, angles from the `y` axis (the stretch axis, as
/// axis 1 of the model), weights the rest lengths.
pub fn fiber_directions(net: &Network) -> Vec<Direction> {
    net.fibers()
        .iter()
        .zip(net.rest_lengths())
        .map(|(&[i, j], &l0)| {
            let (p, q) = (net.nodes()[i], net.nodes()[j]);
            Direction {
                angle: (q[0] - p[0]).atan2(q[1] - p[1]),
                weight: l0,
            }
        })
        .collect()
}

/// The lateral stretch `lx` of traction-free uniaxial stretch `lz` along axis 1 for the discrete
/// directions `dirs` under the affine deformation `F = diag(lz, lx)`: the root of `Sigma_22 = 0`,
/// found by bisection to the last bit (`Sigma_22 (J/lx^2) = sum_k w_k T(e_k) sin^2 a_k/|m_k|`
/// increases with `lx`).
///
/// ```
/// use fibernet::{PaperLaw, kernel::discrete::Direction, network::discrete_uniaxial_lateral};
/// use std::f64::consts::PI;
/// // A triangular lattice stretched along a bond: the oblique bonds stay unstrained.
/// let dirs: Vec<_> = [0.0, PI / 3.0, -PI / 3.0].iter().map(|&a| Direction { angle: a, weight: 1.0 }).collect();
/// let lx = discrete_uniaxial_lateral(&PaperLaw::new(0.05, 0.3)?, &dirs, 1.2)?;
/// approx::assert_relative_eq!(lx, ((4.0 - 1.44) / 3.0f64).sqrt(), max_relative = 1e-14);
/// # Ok::<(), fibernet::FiberError>(())
/// ```
///
/// # Errors
/// [`FiberError::NonPositiveStretch`] for `lz <= 0`; [`FiberError::BeyondLock`] if a direction
/// along axis 1 is locked at `lz`; [`FiberError::NoConvergence`] if no lateral stretch balances
/// (no direction off axis 1).
pub fn discrete_uniaxial_lateral<L: FiberLaw>(
    law: &L,
    dirs: &[Direction],
    lz: f64,
) -> Result<f64, FiberError> {
    if !(lz > 0.0 && lz.is_finite()) {
        return Err(FiberError::NonPositiveStretch {
            name: "lz",
            value: lz,
        });
    }
    let h = |lx: f64| -> Result<f64, FiberError> {
        let s = discrete_stress(law, dirs, [[lz, 0.0], [0.0, lx]])?;
        Ok(s[1][1] * lz / lx)
    };
    let none = || FiberError::NoConvergence {
        solver: "discrete affine uniaxial",
        reason: format!("no lateral stretch balances Sigma_22 at lz = {lz}"),
    };
    let mut lo = 1e-12;
    if h(lo)? >= 0.0 {
        return Err(none());
    }
    // Grow the upper end until Sigma_22 > 0 (or a fiber would lock: then bisect toward it).
    let mut hi = 1.0;
    loop {
        match h(hi) {
            Ok(v) if v > 0.0 => break,
            Ok(_) => {
                lo = hi;
                hi *= 2.0;
                if hi > 1e6 {
                    return Err(none());
                }
            }
            Err(FiberError::BeyondLock { .. }) => {
                // Shrink toward lo until admissible and positive, or give up.
                let mut ok = false;
                let mut t = hi;
                for _ in 0..200 {
                    t = 0.5 * (lo + t);
                    if let Ok(v) = h(t) {
                        if v > 0.0 {
                            hi = t;
                            ok = true;
                            break;
                        }
                        lo = t;
                    }
                }
                if !ok {
                    return Err(none());
                }
                break;
            }
            Err(e) => return Err(e),
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if h(mid)? > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The virial (Cauchy) stress of the network at positions `x`, per `c0`:
/// `sigma = (1/(J A0)) sum_f T_f l_f n_f n_f^T` with `A0` the reference area and `J A0` the
/// current one (`j` given). Row 0 is `x`, row 1 is `y`.
///
/// # Errors
/// [`FiberError::BeyondLock`] for a fiber at its lock.
pub fn virial_stress<L: FiberLaw>(
    net: &Network,
    law: &L,
    x: &[[f64; 2]],
    area: f64,
) -> Result<[[f64; 2]; 2], FiberError> {
    let mut s = [[0.0; 2]; 2];
    for (&[i, j], &l0) in net.fibers().iter().zip(net.rest_lengths()) {
        let d = [x[j][0] - x[i][0], x[j][1] - x[i][1]];
        let l = d[0].hypot(d[1]);
        let e = l / l0 - 1.0;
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
        for a in 0..2 {
            for b in 0..2 {
                s[a][b] += t * d[a] * d[b] / l / area;
            }
        }
    }
    Ok(s)
}
