//! The infinite sheet: one inward integration of the far-field trajectory, the cell condition
//! as an event on it (module docs of [`super`]).

use super::fields::{Track, fields_from, grid, sample_points};
use super::flow::Flow;
use super::{CellLoad, CellOptions, CellSolution};
use crate::error::FiberError;
use crate::law::FiberLaw;
use crate::numeric::ode::{OdeEnd, Stop};
use crate::numeric::roots::{Tolerance, newton_bracketed};

pub(super) fn solve_infinite<L: FiberLaw>(
    flow: Flow<'_, L>,
    loads: &[CellLoad],
    opts: &CellOptions,
) -> Result<Vec<CellSolution>, FiberError> {
    // Start on the far-field invariant curve er = n eps + h eps^2 (asymptotic::far_field), where
    // the linear solution of the largest load reaches R/Rc = far_start.
    let curve = flow.far_field_curve()?;
    let n = curve.n;
    let u_scale = loads
        .iter()
        .map(|l| match *l {
            CellLoad::Contraction(u) => u,
            CellLoad::Traction(t) => (t * 3.0).min(0.5),
        })
        .fold(0.0f64, f64::max);
    let eps0 = flow.far_start_strain(u_scale, n, opts);
    let y0 = curve.state(eps0);
    // Integrate inward (decreasing s) from s = 0 until every event has been passed.
    let mut order: Vec<usize> = (0..loads.len()).collect();
    let key = |l: &CellLoad| match *l {
        CellLoad::Contraction(u) => u,
        CellLoad::Traction(t) => t,
    };
    order.sort_by(|&a, &b| key(&loads[a]).total_cmp(&key(&loads[b])));
    let last_load = loads[*order.last().expect("at least one load")];
    let s_end = -(opts.far_start.ln() * 3.0 + 50.0);
    let stop: Stop<'_, 2> =
        Box::new(move |y: &[f64; 2]| flow.event_value(last_load, *y).is_ok_and(|g| g >= 0.0));
    let (traj, end) = flow.trajectory(0.0, s_end, y0, opts.rtol, Some(stop))?;
    let (xs, ys) = (&traj.s, &traj.y);
    // A fiber locking on the way is the answer, with its own variant; a trial state with
    // r <= 0 means the cell boundary collapses before the load is reached (below).
    if let OdeEnd::Failed(e @ FiberError::BeyondLock { .. }) = end {
        return Err(e);
    }
    let last = *ys.last().ok_or(FiberError::NoConvergence {
        solver: "cell",
        reason: "the integrator returned no step".into(),
    })?;
    if flow.event_value(last_load, last)? < 0.0 {
        // A fiber may lock just past the last accepted step: probe it.
        let s_last = *xs.last().expect("a step");
        if let Err(e @ FiberError::BeyondLock { .. }) =
            flow.flow_to(s_last, s_last - 1e-3, last, opts.rtol)
        {
            return Err(e);
        }
        let reason = match last_load {
            CellLoad::Traction(t) => {
                format!(
                    "the traction {} is not reached before the cell boundary collapses",
                    crate::error::g6(t)
                )
            }
            CellLoad::Contraction(u) => {
                format!("the contraction {} is not reached", crate::error::g6(u))
            }
        };
        return Err(FiberError::NoConvergence {
            solver: "cell",
            reason,
        });
    }
    let mut sols: Vec<Option<CellSolution>> = vec![None; loads.len()];
    // Loads are of one kind and sorted; their events come in order along the trajectory, so the
    // scan for each starts where the previous one stopped.
    let mut j = 0;
    for &i in &order {
        let load = loads[i];
        // First accepted step at which the event function is >= 0.
        while j < ys.len() && flow.event_value(load, ys[j])? < 0.0 {
            j += 1;
        }
        j = j.max(1);
        let (s_prev, y_prev) = (xs[j - 1], ys[j - 1]);
        let (s_star, mut y_star) =
            locate_event(flow, load, s_prev, y_prev, xs[j] - s_prev, opts.rtol)?;
        if let CellLoad::Contraction(u) = load {
            // The event equation is ep = -uc; it is solved to ~1e-15: state it exactly.
            y_star[0] = -u;
        }
        let bnd = flow.point(1.0, y_star[0], y_star[1])?;
        // u/Rc = ep R/Rc with R/Rc = exp(s - s*). On the invariant curve d ln(eps)/ds =
        // -(n+1) - h eps, so eps = A (R/Rc)^-(n+1) exp(h eps/(n+1)) + O(eps^3): from the start,
        // A = eps0 exp(-(n+1) s*) exp(-h eps0/(n+1)).
        let amplitude = eps0 * (-s_star * (n + 1.0) - curve.h * eps0 / (n + 1.0)).exp();
        let track = Track {
            s0: 0.0,
            y0,
            s_star,
            rtol: opts.rtol,
        };
        if opts.points > 0 && opts.r_max.ln() + s_star > 0.0 {
            return Err(FiberError::OutOfRange {
                name: "r_max",
                range: "below the far-field start radius / 10",
                value: opts.r_max,
            });
        }
        let fields = fields_from(&sample_points(flow, &track, &grid(opts))?, flow.dim);
        sols[i] = Some(CellSolution {
            n: Some(n),
            traction: bnd.sigma_rr,
            contraction: -bnd.ep,
            boundary: bnd,
            amplitude: Some(amplitude),
            fields,
            dim: flow.dim,
            track,
            scale: 1.0,
            law_factor: 1.0,
        });
    }
    Ok(sols
        .into_iter()
        .map(|s| s.expect("every load solved"))
        .collect())
}

/// Newton on the length `h` of a last step from `(s_prev, y_prev)` so that the event function
/// vanishes at its end; `h0` is the length to the first step past the event.
fn locate_event<L: FiberLaw>(
    flow: Flow<'_, L>,
    load: CellLoad,
    s_prev: f64,
    y_prev: [f64; 2],
    h0: f64,
    rtol: f64,
) -> Result<(f64, [f64; 2]), FiberError> {
    let g0 = flow.event_value(load, y_prev)?;
    if g0 == 0.0 {
        return Ok((s_prev, y_prev));
    }
    let f = |h: f64, _: bool| -> Result<(f64, f64), FiberError> {
        let y = if h == 0.0 {
            y_prev
        } else {
            flow.flow_to(s_prev, s_prev + h, y_prev, rtol)?
        };
        Ok((flow.event_value(load, y)?, flow.event_rate(load, y)?))
    };
    // h runs from 0 (g < 0) to h0 (g >= 0); h0 < 0 for inward integration.
    let h = newton_bracketed(
        f,
        0.5 * h0,
        0.0,
        h0,
        Tolerance {
            abs: 1e-15,
            rel: 1e-15,
        },
        "cell event",
    )?;
    let y = if h == 0.0 {
        y_prev
    } else {
        flow.flow_to(s_prev, s_prev + h, y_prev, rtol)?
    };
    Ok((s_prev + h, y))
}
