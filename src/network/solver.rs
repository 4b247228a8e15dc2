//! Newton's method on the exact sparse Hessian (docs/NETWORK.md §4): a Cholesky factorization
//! of the Hessian of the free degrees of freedom, a diagonal shift when a pivot is not positive
//! (compressed fibers make the Hessian indefinite), Armijo backtracking on the energy, and a
//! step cap that keeps every fiber below its lock.

use super::graph::Network;
use super::system::{Evaluation, Factor, System};
use crate::law::FiberLaw;

/// Tolerances of the equilibrium solver.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SolverOptions {
    /// Converged when the largest free nodal force is below this times the largest fiber
    /// tension (default `1e-10`), or below the forces' rounding level where that is larger
    /// (`System::force_noise`, per component; at strains near 1e-6, or along fibers near the lock).
    pub tolerance: f64,
    /// Newton iterations allowed per load step (default 100).
    pub max_iterations: usize,
    /// A step may take a fiber at most this fraction of the way from its strain to its lock
    /// (default 0.5).
    pub lock_fraction: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 100,
            lock_fraction: 0.5,
        }
    }
}

/// How one equilibrium solve went (the default: nothing to solve).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct NewtonReport {
    /// Newton iterations taken.
    pub iterations: usize,
    /// Largest free nodal force over the largest fiber tension at the solution.
    pub residual: f64,
    /// Iterations whose Hessian needed a shift to factor.
    pub shifted: usize,
    /// The Hessian at the solution factors only with a shift of `1e-10` of its largest diagonal:
    /// the state has zero-energy modes (mechanisms), regularized away.
    pub regularized: bool,
    /// Cholesky factorizations made (Newton steps, shifts and the final stability check; the
    /// other iterations were chord steps with an earlier factor).
    pub factorizations: usize,
    /// Zero-energy modes at the solution (eigenvalues of the Hessian below
    /// [`MECHANISM_LEVEL`] of its largest diagonal, counted by inertia); 0 unless `regularized`.
    pub mechanisms: usize,
}

/// Eigenvalues of the Hessian below this fraction of its largest diagonal entry are counted
/// as mechanisms (zero-energy modes) of a converged state.
pub const MECHANISM_LEVEL: f64 = 1e-8;

/// A failed solve: why, and the relative residual then.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonFailure {
    /// Why it stopped.
    pub reason: String,
    /// Largest free force over largest tension when it stopped.
    pub residual: f64,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The largest `alpha <= 1` for which no fiber goes more than `fraction` of the way from its
/// present strain to the lock along `x + alpha p`.
fn step_cap<L: FiberLaw>(
    sys: &System,
    net: &Network,
    law: &L,
    x: &[[f64; 2]],
    p: &[f64],
    fraction: f64,
) -> f64 {
    let Some(es) = law.lock_strain() else {
        return 1.0;
    };
    let delta = |node: usize, c: usize| sys.free_index(2 * node + c).map_or(0.0, |f| p[f]);
    let mut cap: f64 = 1.0;
    for (&[i, j], &l0) in net.fibers().iter().zip(net.rest_lengths()) {
        let d = [x[j][0] - x[i][0], x[j][1] - x[i][1]];
        let dd = [delta(j, 0) - delta(i, 0), delta(j, 1) - delta(i, 1)];
        let l = super::system::length(d);
        let e = l / l0 - 1.0;
        let r = l0 * (1.0 + e + fraction * (es - e));
        let (a, b, c) = (dot(&dd, &dd), dot(&d, &dd), l * l - r * r);
        if a == 0.0 {
            continue;
        }
        // |d + alpha dd| = r: the positive root (c < 0 inside).
        let disc = (b * b - a * c).max(0.0);
        let alpha = if b > 0.0 {
            -c / (b + disc.sqrt())
        } else {
            (disc.sqrt() - b) / a
        };
        if alpha.is_finite() && alpha > 0.0 {
            cap = cap.min(alpha);
        }
    }
    cap
}

/// Relative residual: largest free force over largest tension (the force itself when no fiber
/// carries tension).
pub fn relative_residual(sys: &System, gradient: &[f64], max_tension: f64) -> f64 {
    let g = sys.gather(gradient);
    let m = g.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if max_tension > 0.0 {
        m / max_tension
    } else {
        m
    }
}

/// The secant predictor of a load step: `x + r (x - prev)`, the last two solutions extrapolated
/// by the ratio `r` of the new step to the last one (uniaxial and cell load stepping).
pub fn secant(x: &[[f64; 2]], prev: &[[f64; 2]], r: f64) -> Vec<[f64; 2]> {
    x.iter()
        .zip(prev)
        .map(|(a, b)| [a[0] + r * (a[0] - b[0]), a[1] + r * (a[1] - b[1])])
        .collect()
}

/// Whether every free force is below `tolerance` times the largest tension, or below its own
/// rounding level where that is larger. The per-component levels ([`System::force_noise`], a
/// second pass over the fibers) are computed only when the largest free force is within their
/// bound ([`super::system::Evaluation::force_noise_bound`]), that is near convergence.
fn resolved<L: FiberLaw>(
    sys: &System,
    net: &Network,
    law: &L,
    x: &[[f64; 2]],
    ev: &super::system::Evaluation,
    tolerance: f64,
) -> Result<bool, crate::error::FiberError> {
    let level = tolerance * ev.max_tension;
    let free = |d: &usize| sys.free_index(*d).is_some();
    let largest = (0..ev.gradient.len())
        .filter(free)
        .fold(0.0f64, |m, d| m.max(ev.gradient[d].abs()));
    if largest <= level {
        return Ok(true);
    }
    if largest > ev.force_noise_bound {
        return Ok(false);
    }
    let noise = sys.force_noise(net, law, x)?;
    Ok((0..ev.gradient.len())
        .filter(free)
        .all(|d| ev.gradient[d].abs() <= level.max(noise[d])))
}

/// Minimize the energy over the free degrees of freedom from `x` (prescribed ones held).
///
/// # Errors
/// [`NewtonFailure`] with the reason (no descent, line search, iterations, a fiber at its lock,
/// a saddle point) and the residual.
pub fn minimize<L: FiberLaw>(
    sys: &System,
    net: &Network,
    law: &L,
    x: &mut [[f64; 2]],
    opts: &SolverOptions,
) -> Result<NewtonReport, NewtonFailure> {
    minimize_reusing(sys, net, law, x, opts, &mut None)
}

/// Chord steps (with the last factor) are tried only below this relative residual, where
/// Newton's quadratic phase has begun and the last factor is close to the Hessian here.
const CHORD_START: f64 = 1e-5;

/// A chord step is kept while it shrinks the residual at least this much; a slower step
/// makes the next iteration refactor.
const CHORD_CONTRACTION: f64 = 0.1;

/// [`minimize`], given (and returning in `factor`) a Cholesky factor of a nearby Hessian: the
/// factor of the previous load step's solution.
///
/// A factorization costs about ten times a solve with it on these matrices (docs/NETWORK.md
/// §4), so below the relative residual [`CHORD_START`] an iteration reuses the last factor (a
/// chord step `p = -F^-1 g`, a descent direction since `F` is positive definite) as long as
/// each such step shrinks the residual by [`CHORD_CONTRACTION`]; otherwise, and always above
/// [`CHORD_START`], it factors the Hessian at the current state (the Newton step). The factor
/// passed in is thus used only when the start is already that close (small load steps).
/// Convergence always ends with a factorization of the true Hessian at the solution (the
/// stability check), which is handed back in `factor`.
///
/// # Errors
/// As [`minimize`].
pub fn minimize_reusing<L: FiberLaw>(
    sys: &System,
    net: &Network,
    law: &L,
    x: &mut [[f64; 2]],
    opts: &SolverOptions,
    factor: &mut Option<Factor>,
) -> Result<NewtonReport, NewtonFailure> {
    let mut shifted = 0;
    let mut factorizations = 0;
    let mut residual = f64::INFINITY;
    // Whether `factor` was made at the current state (else it is stale: a chord step).
    let mut fresh = false;
    let mut chord_residual: Option<f64> = None;
    // One buffer for every iteration's evaluation (no fresh Hessian pages per iteration).
    let mut ev = Evaluation::default();
    for it in 0..=opts.max_iterations {
        sys.evaluate_into(net, law, x, true, &mut ev)
            .map_err(|e| NewtonFailure {
                reason: e.to_string(),
                residual,
            })?;
        residual = relative_residual(sys, &ev.gradient, ev.max_tension);
        if residual > CHORD_START {
            // Far from the solution the Hessian changes too much between iterations.
            *factor = None;
        }
        if let Some(before) = chord_residual.take()
            && residual > CHORD_CONTRACTION * before
        {
            // The last chord step converged too slowly: factor here.
            *factor = None;
        }
        // Every free force below the tolerance, or below its own rounding level where that is
        // larger (tiny strains; components along very stiff fibers).
        let resolved =
            resolved(sys, net, law, x, &ev, opts.tolerance).map_err(|e| NewtonFailure {
                reason: e.to_string(),
                residual,
            })?;
        let fail = |reason: String| NewtonFailure { reason, residual };
        let report = |regularized, factorizations| NewtonReport {
            iterations: it,
            residual,
            shifted,
            regularized,
            factorizations,
            mechanisms: 0,
        };
        if sys.free_count() == 0 {
            return Ok(NewtonReport {
                residual: 0.0,
                ..report(false, factorizations)
            });
        }
        let md = sys.max_diagonal(&ev.hessian).max(f64::MIN_POSITIVE);
        if resolved {
            // The stability check: the true Hessian factors, and no pivot is tiny (a zero-energy
            // mode can leave a pivot of rounding size on either side of zero).
            factorizations += 1;
            *factor = None;
            let plain = sys
                .factor(&ev.hessian, 0.0)
                .map_err(|e| fail(e.to_string()))?;
            let level = MECHANISM_LEVEL * md;
            let small = plain.as_ref().map(|f| f.small_pivots(level));
            if let (Some(f), Some(0)) = (plain, small) {
                *factor = Some(f);
                return Ok(report(false, factorizations));
            }
            factorizations += 1;
            if let Some(f) = sys
                .factor(&ev.hessian, 1e-10 * md)
                .map_err(|e| fail(e.to_string()))?
            {
                // Positive semi-definite up to 1e-10 of the largest diagonal: the zero-energy
                // modes are the eigenvalues below `level`, counted by inertia.
                factorizations += 1;
                let mechanisms = sys
                    .eigenvalues_below(&ev.hessian, level)
                    .map_err(|e| fail(e.to_string()))?;
                *factor = Some(f);
                return Ok(NewtonReport {
                    mechanisms,
                    ..report(true, factorizations)
                });
            }
            *factor = None;
        }
        if it == opts.max_iterations {
            break;
        }
        let newton = |factor: &mut Option<Factor>,
                      factorizations: &mut usize,
                      shifted: &mut usize|
         -> Result<(), NewtonFailure> {
            // Free the old factor first: two at once would double the peak memory.
            *factor = None;
            *factorizations += 1;
            if let Some(f) = sys
                .factor(&ev.hessian, 0.0)
                .map_err(|e| fail(e.to_string()))?
            {
                *factor = Some(f);
                return Ok(());
            }
            *shifted += 1;
            let mut tau = 1e-8 * md;
            loop {
                *factorizations += 1;
                if let Some(f) = sys
                    .factor(&ev.hessian, tau)
                    .map_err(|e| fail(e.to_string()))?
                {
                    *factor = Some(f);
                    return Ok(());
                }
                tau *= 10.0;
                if tau > 1e4 * md {
                    return Err(fail("the Hessian does not factor with any shift".into()));
                }
            }
        };
        if factor.is_none() {
            newton(factor, &mut factorizations, &mut shifted)?;
            fresh = true;
        }
        let g = sys.gather(&ev.gradient);
        let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
        // A stale factor that gives no descent or no decrease is replaced by a fresh one and
        // the step retried; a fresh one that fails ends the solve.
        let step = loop {
            let f = factor.as_ref().expect("a factor was just made");
            let p = f.solve(&minus_g);
            let gp = dot(&g, &p);
            let outcome = if gp.is_nan() || gp >= 0.0 {
                Err(if resolved {
                    "a saddle point: zero force but the Hessian is not positive definite".into()
                } else {
                    format!("no descent direction (g.p = {gp:.3e})")
                })
            } else {
                line_search(sys, net, law, x, &p, gp, ev.energy, ev.energy_noise, opts)
                    .ok_or_else(|| "the line search found no decrease".to_string())
            };
            match outcome {
                Ok(trial) => break trial,
                Err(reason) if fresh => return Err(fail(reason)),
                Err(_) => {
                    newton(factor, &mut factorizations, &mut shifted)?;
                    fresh = true;
                }
            }
        };
        if !fresh {
            chord_residual = Some(residual);
        }
        // The factor belongs to the state before the step: the next use is a chord step.
        fresh = false;
        x.copy_from_slice(&step);
    }
    Err(NewtonFailure {
        reason: format!(
            "no convergence in {} Newton iterations",
            opts.max_iterations
        ),
        residual,
    })
}

/// A line search along `p` from `x` (energy `e0`, slope `gp`), starting at the lock cap: Armijo
/// backtracking on the energy, or, where the predicted decrease is below the energy's rounding
/// level `noise`, a search on the slope; the accepted positions, or `None` after 60 trials.
#[allow(clippy::too_many_arguments)]
fn line_search<L: FiberLaw>(
    sys: &System,
    net: &Network,
    law: &L,
    x: &[[f64; 2]],
    p: &[f64],
    gp: f64,
    e0: f64,
    noise: f64,
    opts: &SolverOptions,
) -> Option<Vec<[f64; 2]>> {
    let mut alpha = step_cap(sys, net, law, x, p, opts.lock_fraction);
    let mut trial = x.to_vec();
    if alpha * gp.abs() <= noise {
        // The decrease the slope predicts is below the energy's rounding level: energies
        // cannot tell a good step from a bad one here (accepting any step within that level
        // let Newton cycle between two states about a fiber at the taut-buckled kink, a chord
        // step undoing each Newton step, for 100 iterations). The slope along the step can:
        // accept `alpha` once `phi'(alpha) = g(x + alpha p) . p` is below `|g . p|/2` (no more
        // than a mild overshoot of the minimum along `p`; `phi` convex there, the energy then
        // went down), else move to the zero of the secant of `phi'`, within `[0.1, 0.9] alpha`.
        for _ in 0..60 {
            trial.copy_from_slice(x);
            sys.step(&mut trial, p, alpha);
            let Ok(ev) = sys.evaluate(net, law, &trial, false) else {
                alpha *= 0.5;
                continue;
            };
            let slope = dot(&sys.gather(&ev.gradient), p);
            // The slope's own rounding level (the forces' levels along `p`).
            let Ok(force_noise) = sys.force_noise(net, law, &trial) else {
                alpha *= 0.5;
                continue;
            };
            let level: f64 = sys
                .gather(&force_noise)
                .iter()
                .zip(p)
                .map(|(n, q)| n * q.abs())
                .sum();
            if slope <= 0.5 * gp.abs() + level {
                return Some(trial);
            }
            alpha *= (-gp / (slope - gp)).clamp(0.1, 0.9);
        }
        return None;
    }
    for _ in 0..60 {
        trial.copy_from_slice(x);
        sys.step(&mut trial, p, alpha);
        let et = sys.energy(net, law, &trial);
        // Armijo, with a real decrease (a resolvable slope, above).
        if et <= e0 + 1e-4 * alpha * gp {
            return Some(trial);
        }
        alpha *= 0.5;
    }
    None
}
