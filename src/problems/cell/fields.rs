//! Field samples of a solved cell: the trajectory is integrated again from its start to any radii.

use super::flow::Flow;
use super::{CellFields, CellOptions, CellPoint};
use crate::error::FiberError;
use crate::kernel::general::Dim;
use crate::law::FiberLaw;

/// Where a solution's trajectory starts, so that fields can be sampled after the solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Track {
    pub s0: f64,
    pub y0: [f64; 2],
    pub s_star: f64,
    pub rtol: f64,
}

/// The log-spaced sample radii `ln(R/Rc)` of the options: `points` values over `[0, ln r_max]`.
pub(super) fn grid(opts: &CellOptions) -> Vec<f64> {
    let m = opts.points;
    let ln_max = opts.r_max.ln();
    (0..m)
        .map(|i| {
            if m == 1 {
                0.0
            } else if i == m - 1 {
                // Exactly: `ln_max (m-1)/(m-1)` can round below it, a step of one ulp from the
                // start of a bounded disc's trajectory.
                ln_max
            } else {
                ln_max * i as f64 / (m - 1) as f64
            }
        })
        .collect()
}

/// The state at `ln(R/Rc) = ln_r[i]` for every `i`, in the given order, by integrating the
/// trajectory from its start `(s0, y0)` inward to each radius in turn; `R/Rc = exp(s - s_star)`.
pub(super) fn sample_points<L: FiberLaw>(
    flow: Flow<'_, L>,
    track: &Track,
    ln_r: &[f64],
) -> Result<Vec<CellPoint>, FiberError> {
    let mut order: Vec<usize> = (0..ln_r.len()).collect();
    order.sort_by(|&a, &b| ln_r[b].total_cmp(&ln_r[a])); // outermost first
    let mut pts: Vec<Option<CellPoint>> = vec![None; ln_r.len()];
    let (mut s, mut y) = (track.s0, track.y0);
    for &i in &order {
        let target = track.s_star + ln_r[i];
        if target > track.s0 + 1e-12 * (1.0 + track.s0.abs())
            || !ln_r[i].is_finite()
            || ln_r[i] < 0.0
        {
            return Err(FiberError::OutOfRange {
                name: "sample radius R/Rc",
                range: "[1, the far-field start / 10] (or [1, R_out])",
                value: ln_r[i].exp(),
            });
        }
        // A target within rounding of the current point is that point (no step of an ulp).
        if target < s - 1e-13 * (1.0 + s.abs()) {
            y = flow.flow_to(s, target, y, track.rtol)?;
            s = target;
        }
        pts[i] = Some(flow.point(ln_r[i].exp(), y[0], y[1])?);
    }
    Ok(pts
        .into_iter()
        .map(|p| p.expect("every radius sampled"))
        .collect())
}

pub(super) fn fields_from(pts: &[CellPoint], dim: Dim) -> CellFields {
    let mut f = CellFields {
        dim,
        ..CellFields::default()
    };
    for p in pts {
        let o = p.observables();
        f.r.push(p.r);
        f.u.push(p.ep * p.r);
        f.lambda_r.push(1.0 + p.er);
        f.lambda_phi.push(1.0 + p.ep);
        f.k.push(o.k);
        f.s.push(o.s);
        f.rho.push(o.rho);
        f.rho_excess.push(o.rho_excess);
        f.fb.push(o.fb);
        f.alpha0.push(p.alpha0);
        f.sigma_rr.push(p.sigma_rr);
        f.sigma_pp.push(p.sigma_pp);
        f.c_rr.push(p.c_rr);
        f.c_pp.push(p.c_pp);
        f.local_exponent.push(-p.er / p.ep);
    }
    f
}
