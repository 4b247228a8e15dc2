//! Newton's method on the exact sparse Hessian (docs/NETWORK.md §4): a Cholesky factorization
//! of the Hessian of the free degrees of freedom, a diagonal shift when a pivot is not positive
//! (compressed fibers make the Hessian indefinite), Armijo backtracking on the energy, and a
//! step cap that keeps every fiber below its lock.

use super::graph::Network;
use super::system::System;
use crate::law::FiberLaw;

/// Tolerances of the equilibrium solver.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SolverOptions {
    /// Converged when the largest free nodal force is below this times the largest fiber
    /// tension (default `1e-10`), or below the forces' rounding level where that is larger
    /// (`Evaluation::force_noise`, per component; at strains near 1e-6, or along fibers near the lock).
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

/// How one equilibrium solve went.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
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
}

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
        let l = d[0].hypot(d[1]);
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
    let mut shifted = 0;
    let mut residual = f64::INFINITY;
    for it in 0..=opts.max_iterations {
        let ev = sys.evaluate(net, law, x, true).map_err(|e| NewtonFailure {
            reason: e.to_string(),
            residual,
        })?;
        residual = relative_residual(sys, &ev.gradient, ev.max_tension);
        // Every free force below the tolerance, or below its own rounding level where that is
        // larger (tiny strains; components along very stiff fibers).
        let resolved = (0..ev.gradient.len()).all(|d| {
            sys.free_index(d).is_none()
                || ev.gradient[d].abs() <= (opts.tolerance * ev.max_tension).max(ev.force_noise[d])
        });
        let fail = |reason: String| NewtonFailure { reason, residual };
        if sys.free_count() == 0 {
            return Ok(NewtonReport {
                iterations: it,
                residual: 0.0,
                shifted,
                regularized: false,
            });
        }
        let plain = sys
            .factor(&ev.hessian, 0.0)
            .map_err(|e| fail(e.to_string()))?;
        let md = sys.max_diagonal(&ev.hessian).max(f64::MIN_POSITIVE);
        if resolved {
            if plain.is_some() {
                return Ok(NewtonReport {
                    iterations: it,
                    residual,
                    shifted,
                    regularized: false,
                });
            }
            if sys
                .factor(&ev.hessian, 1e-10 * md)
                .map_err(|e| fail(e.to_string()))?
                .is_some()
            {
                return Ok(NewtonReport {
                    iterations: it,
                    residual,
                    shifted,
                    regularized: true,
                });
            }
        }
        if it == opts.max_iterations {
            break;
        }
        let factor = match plain {
            Some(f) => f,
            None => {
                shifted += 1;
                let mut tau = 1e-8 * md;
                loop {
                    if let Some(f) = sys
                        .factor(&ev.hessian, tau)
                        .map_err(|e| fail(e.to_string()))?
                    {
                        break f;
                    }
                    tau *= 10.0;
                    if tau > 1e4 * md {
                        return Err(fail("the Hessian does not factor with any shift".into()));
                    }
                }
            }
        };
        let g = sys.gather(&ev.gradient);
        let minus_g: Vec<f64> = g.iter().map(|v| -v).collect();
        let p = factor.solve(&minus_g);
        let gp = dot(&g, &p);
        if gp.is_nan() || gp >= 0.0 {
            if resolved {
                return Err(fail(
                    "a saddle point: zero force but the Hessian is not positive definite".into(),
                ));
            }
            return Err(fail(format!("no descent direction (g.p = {gp:.3e})")));
        }
        let mut alpha = step_cap(sys, net, law, x, &p, opts.lock_fraction);
        let e0 = ev.energy;
        let noise = ev.energy_noise;
        let mut trial = x.to_vec();
        let mut accepted = false;
        for _ in 0..60 {
            trial.copy_from_slice(x);
            sys.step(&mut trial, &p, alpha);
            let et = sys.energy(net, law, &trial);
            // Armijo, up to the energy's rounding level (below it a decrease cannot be seen;
            // the force residual decides convergence).
            if et <= e0 + 1e-4 * alpha * gp + noise {
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            return Err(fail("the line search found no decrease".into()));
        }
        x.copy_from_slice(&trial);
    }
    Err(NewtonFailure {
        reason: format!(
            "no convergence in {} Newton iterations",
            opts.max_iterations
        ),
        residual,
    })
}
