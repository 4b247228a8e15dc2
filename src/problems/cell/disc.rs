//! The bounded disc `u(R_out) = 0`: shooting on the outer slope with the variational equation.

use super::fields::{Track, fields_from, grid, sample_points};
use super::flow::Flow;
use super::{CellLoad, CellOptions, CellSolution};
use crate::error::FiberError;
use crate::law::FiberLaw;
use crate::numeric::roots::{Tolerance, newton_in_bracket};

/// Bounded disc: shoot on `sigma = er(R_out)` with `ep(R_out) = 0`.
pub(super) fn solve_bounded<L: FiberLaw>(
    flow: Flow<'_, L>,
    load: CellLoad,
    r_out: f64,
    opts: &CellOptions,
) -> Result<CellSolution, FiberError> {
    let s_out = r_out.ln();
    // Integrate (ep, er, dep/dsigma, der/dsigma) from s_out to 0. The variational part is
    // carried as the derivative in ln sigma (sigma d/dsigma), on the scale of the state itself:
    // the integrator has one absolute tolerance, and a variational part 1/sigma times larger
    // than the state drove its first step to underflow for small slopes.
    let shoot = |sigma: f64| -> Result<[f64; 4], FiberError> {
        // ep starts at exactly 0: an absolute tolerance on the scale of the solution is needed.
        let atol = opts.rtol * sigma * 1e-3;
        let y = flow.variational_to(s_out, 0.0, [0.0, sigma, 0.0, sigma], atol, opts.rtol)?;
        Ok([y[0], y[1], y[2] / sigma, y[3] / sigma])
    };
    // Value-only residual on the 2-state flow (cheaper); Err means the shot failed (a fiber
    // locks, or r <= 0 before the cell), which only happens past the load.
    let value = |sigma: f64| -> Result<f64, FiberError> {
        let y = flow.flow_to(s_out, 0.0, [0.0, sigma], opts.rtol)?;
        flow.event_value(load, y)
    };
    let residual = |sigma: f64, with_derivative: bool| -> Result<(f64, f64), FiberError> {
        if !with_derivative {
            return Ok((value(sigma)?, f64::NAN));
        }
        let y = shoot(sigma)?;
        // Increasing in sigma for both loads: g < 0 below the load, g >= 0 past it.
        match load {
            CellLoad::Contraction(u) => Ok((-y[0] - u, -y[2])),
            CellLoad::Traction(t) => {
                let l = flow.local(y[0], y[1])?;
                Ok((l.srr - t, l.srr_lp * y[2] + l.srr_lr * y[3]))
            }
        }
    };
    // Start from the linear anisotropic annulus with the far-field cone:
    // u = a R^-n + b R^q, u(R_out) = 0, u(Rc) = -uc  =>
    // er(R_out) = (q + n) uc R_out^(-n-1)/(1 - R_out^(-(q + n))), with q = n on the sheet and
    // q = n3 - 1 on the sphere (the second root of the indicial equation).
    let (n, gap) = flow.linear_modes()?;
    let uc_guess = match load {
        CellLoad::Contraction(u) => u,
        CellLoad::Traction(t) => (3.0 * t).min(0.5),
    };
    // 1 - R_out^(-2n) as -expm1(-2 n ln R_out): n is ~eta^(1/5)/... for a tiny eta, and the
    // difference would round to 0 (the limit n -> 0 is uc/(R_out ln R_out)).
    let sigma0 = gap * uc_guess * r_out.powf(-n - 1.0) / -(-gap * s_out).exp_m1();
    // Bracket around the start by factors of 1.5; a failed shot counts as "past the load".
    let past = |sigma: f64| -> Result<(bool, f64), FiberError> {
        match value(sigma) {
            Ok(g) => Ok((g >= 0.0, g)),
            Err(FiberError::NoConvergence { .. })
            | Err(FiberError::BeyondLock { .. })
            | Err(FiberError::NonPositiveStretch { .. }) => Ok((true, f64::NAN)),
            Err(e) => Err(e),
        }
    };
    let (p0, g0) = past(sigma0)?;
    let (mut lo, mut glo, mut hi, mut ghi) = (sigma0, g0, sigma0, g0);
    if p0 {
        for _ in 0..200 {
            lo /= 1.5;
            let (p, g) = past(lo)?;
            glo = g;
            if !p {
                break;
            }
            hi = lo;
            ghi = g;
        }
    } else {
        for _ in 0..200 {
            hi *= 1.5;
            let (p, g) = past(hi)?;
            ghi = g;
            if p {
                break;
            }
            lo = hi;
            glo = g;
        }
    }
    // A failed shot at the upper end: bisect until it integrates.
    for _ in 0..100 {
        if !ghi.is_nan() {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let (p, g) = past(mid)?;
        if p {
            hi = mid;
            ghi = g;
        } else {
            lo = mid;
            glo = g;
        }
    }
    if !(glo < 0.0 && ghi >= 0.0) {
        return Err(FiberError::NoConvergence {
            solver: "cell (bounded disc)",
            reason: "the load is not reached: every outer slope that gets to the cell has a fiber at its lock or the cell boundary collapsing first".into(),
        });
    }
    let x0 = lo - glo * (hi - lo) / (ghi - glo);
    let sigma = newton_in_bracket(
        residual,
        x0,
        (lo, glo),
        (hi, ghi),
        // The value residual (2-state flow) and the Newton residual (4-state flow) are two
        // integrations at rtol, whose roots differ by about rtol: a step tolerance below that
        // makes the sign-change confirmation search through the integrator's noise (seen: 4e-13
        // apart at rtol = 1e-13), so the step tolerance is 10 rtol.
        Tolerance {
            abs: 1e-300,
            rel: 10.0 * opts.rtol,
        },
        "cell (bounded disc)",
    )?;
    let mut y = shoot(sigma)?;
    if let CellLoad::Contraction(u) = load {
        // The cell condition ep(Rc) = -uc holds to the shooting tolerance: state it exactly.
        y[0] = -u;
    }
    let bnd = flow.point(1.0, y[0], y[1])?;
    // Here s = ln(R/Rc) itself: the cell is at s = 0, the start at s_out.
    let track = Track {
        s0: s_out,
        y0: [0.0, sigma],
        s_star: 0.0,
        rtol: opts.rtol,
    };
    let o = CellOptions {
        r_max: opts.r_max.min(r_out),
        ..*opts
    };
    let fields = fields_from(&sample_points(flow, &track, &grid(&o))?, flow.dim);
    Ok(CellSolution {
        n: None,
        traction: bnd.sigma_rr,
        contraction: -bnd.ep,
        boundary: bnd,
        amplitude: None,
        fields,
        dim: flow.dim,
        track,
        scale: 1.0,
        law_factor: 1.0,
    })
}
