//! The contracting cell in a sheet (SPEC §5; eq:cell_ode, eq:cell_bc, eq:tangent_moduli).
//!
//! Reference radius `R`, map `r(R)`, `lr = dr/dR`, `lp = r/R`. With `s = ln(R/Rc)` and the strains
//! `ep = lp - 1 = u/R`, `er = lr - 1` as the state (SPEC §5: strains keep their digits where they
//! are `1e-10`), eq:cell_ode becomes the *autonomous* first-order system
//!
//! ```text
//! d ep/ds = er - ep,
//! d er/ds = [ -lr (Sigma_rr - Sigma_pp)/lp - (dSigma_rr/dlp)(er - ep) ] / (dSigma_rr/dlr),
//! ```
//!
//! with the stresses and their partial derivatives from one evaluation of the stress kernel on
//! dual numbers (axis 1 radial, axis 2 hoop).
//!
//! **Infinite sheet.** The solutions that decay at infinity form one trajectory of this autonomous
//! system (the far-field manifold `u ~ -A R^-n`): changing the amplitude `A` only shifts it in `s`.
//! So the solver integrates that trajectory once, inward from the far-field power law (with
//! `er = -n ep` at a radius where the strain is `~1e-10`; [`CellOptions::far_start`]), and the
//! boundary condition at the cell — `r(Rc) = Rc - uc` or `Sigma_rr(Rc) = T` — is an event on it:
//! its location `s*` is found by Newton on the length of the last step, with the exact derivative
//! of the event function along the flow. The reference radius is then `R/Rc = exp(s - s*)`. A whole
//! traction–contraction curve is one integration with one event per point.
//!
//! **Bounded disc** (`u(R_out) = 0`). Shooting on the slope `er(R_out)`: integrate inward from
//! `(ep, er) = (0, sigma)` to the cell together with the variational equation (the Jacobian-vector
//! product of the right-hand side by a dual number), and solve the cell condition by the
//! safeguarded Newton of [`crate::numeric::roots`].
//!
//! The integrator is `ode_solvers::Dop853` (Dormand–Prince 8(5,3)) at `rtol = 1e-13`.

use crate::Number;
use crate::analytic::far_field;
use crate::asymptotic::far_field::far_field_curve;
use crate::asymptotic::small_strain::effective_eta;
use crate::error::FiberError;
use crate::law::FiberLaw;
use crate::numeric::roots::{Tolerance, newton_bracketed, newton_in_bracket};
use crate::numeric::stress::{Deformation, Kernel, stress};
use nalgebra::{Const, U1};
use num_dual::{Dual64, DualVec};
use ode_solvers::{Dop853, OutputType, System, Vector2, Vector4};
use std::cell::RefCell;
use std::f64::consts::FRAC_2_PI;

/// The load at the cell boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CellLoad {
    /// Displacement control: `uc/Rc` in `(0, 1)`, `r(Rc) = Rc - uc`.
    Contraction(f64),
    /// Traction control: `Sigma_rr(Rc) = T > 0` (the cell pulls).
    Traction(f64),
}

/// The outer boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outer {
    /// Infinite sheet, `r -> R` as `R -> inf`.
    Infinite,
    /// Fixed at `R_out/Rc > 1`: `r(R_out) = R_out`.
    Fixed(f64),
}

/// Options of the cell solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellOptions {
    /// Infinite sheet: the far-field start is placed where the linear solution of the same load
    /// would reach this radius `R/Rc` (default `1e5`).
    pub far_start: f64,
    /// Number of field samples, log-spaced in `R/Rc` over `[1, r_max]` (0: no fields).
    pub points: usize,
    /// Farthest field sample `R/Rc` (default 100).
    pub r_max: f64,
    /// Relative tolerance of the integrator (default `1e-13`).
    pub rtol: f64,
}

impl Default for CellOptions {
    fn default() -> Self {
        Self {
            far_start: 1e5,
            points: 0,
            r_max: 100.0,
            rtol: 1e-13,
        }
    }
}

/// Fields of a cell solution at the sample radii (INTERFACE.md `cell`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CellFields {
    /// Reference radius `R/Rc`.
    pub r: Vec<f64>,
    /// Radial displacement `u_r/Rc`.
    pub u: Vec<f64>,
    /// Radial stretch.
    pub lambda_r: Vec<f64>,
    /// Hoop stretch.
    pub lambda_phi: Vec<f64>,
    /// Anisotropy `k = lr/lp`.
    pub k: Vec<f64>,
    /// Nematic order.
    pub s: Vec<f64>,
    /// Density ratio `rho/rho0`.
    pub rho: Vec<f64>,
    /// Density excess `rho/rho0 - 1 = -(er + ep + er ep)/(lr lp)`, without cancellation.
    pub rho_excess: Vec<f64>,
    /// Buckled fraction.
    pub fb: Vec<f64>,
    /// Crossover angle from the radial direction.
    pub alpha0: Vec<f64>,
    /// Radial stress.
    pub sigma_rr: Vec<f64>,
    /// Hoop stress.
    pub sigma_pp: Vec<f64>,
    /// `C_rr = dSigma_rr/dlr` (eq:tangent_moduli).
    pub c_rr: Vec<f64>,
    /// `C_pp = dSigma_pp/dlp` (eq:tangent_moduli).
    pub c_pp: Vec<f64>,
    /// Local exponent `-d ln|u| / d ln R = -er/ep`.
    pub local_exponent: Vec<f64>,
}

/// The local state at one radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellPoint {
    /// `R/Rc`.
    pub r: f64,
    /// Hoop strain `ep = u/R`.
    pub ep: f64,
    /// Radial strain `er = du/dR`.
    pub er: f64,
    /// `Sigma_rr`.
    pub sigma_rr: f64,
    /// `Sigma_pp`.
    pub sigma_pp: f64,
    /// `dSigma_rr/dlr`.
    pub c_rr: f64,
    /// `dSigma_pp/dlp`.
    pub c_pp: f64,
    /// Crossover angle.
    pub alpha0: f64,
}

/// A solved cell problem.
#[derive(Debug, Clone, PartialEq)]
pub struct CellSolution {
    /// Far-field exponent `n(eta)` (infinite sheet only).
    pub n: Option<f64>,
    /// State at the cell boundary.
    pub boundary: CellPoint,
    /// Boundary traction `Sigma_rr(Rc)`.
    pub traction: f64,
    /// Contraction `uc/Rc`.
    pub contraction: f64,
    /// Far-field amplitude `A` of `u/Rc ~ -A (R/Rc)^-n` (infinite sheet only).
    pub amplitude: Option<f64>,
    /// Field samples (empty unless requested).
    pub fields: CellFields,
    track: Track,
}

/// Where the solution's trajectory starts, so that fields can be sampled after the solve.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Track {
    s0: f64,
    y0: [f64; 2],
    s_star: f64,
    rtol: f64,
}

impl CellSolution {
    /// The fields at the given radii `R/Rc` (each in `[1, r_max]`: below the far-field start /
    /// 10 for the infinite sheet, up to `R_out` for the disc), in the given order. `law` and
    /// `kernel` must be the ones the solution was computed with.
    ///
    /// # Errors
    /// [`FiberError::OutOfRange`] for a radius outside the solved domain.
    pub fn fields_at<L: FiberLaw>(
        &self,
        law: &L,
        kernel: Kernel,
        radii: &[f64],
    ) -> Result<CellFields, FiberError> {
        let ln_r: Vec<f64> = radii.iter().map(|r| r.ln()).collect();
        Ok(fields_from(&sample_points(
            law,
            kernel,
            &self.track,
            &ln_r,
        )?))
    }

    /// `lr(Rc)`.
    pub fn lambda_r_c(&self) -> f64 {
        1.0 + self.boundary.er
    }
    /// `lp(Rc) = 1 - uc/Rc`.
    pub fn lambda_phi_c(&self) -> f64 {
        1.0 + self.boundary.ep
    }
    /// `k(Rc)`.
    pub fn k_c(&self) -> f64 {
        self.lambda_r_c() / self.lambda_phi_c()
    }
    /// `S(Rc)`.
    pub fn s_c(&self) -> f64 {
        let k = self.k_c();
        (k - 1.0) / (k + 1.0)
    }
    /// `rho/rho0 (Rc)`.
    pub fn rho_c(&self) -> f64 {
        1.0 / (self.lambda_r_c() * self.lambda_phi_c())
    }
    /// `fb(Rc)`.
    pub fn fb_c(&self) -> f64 {
        1.0 - FRAC_2_PI * self.boundary.alpha0
    }
}

/// Stresses and the partial derivatives the ODE needs, at strains `(ep, er)`.
struct Local<D> {
    srr: D,
    spp: D,
    srr_lr: D,
    srr_lp: D,
    spp_lp: D,
}

fn local<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ep: D,
    er: D,
) -> Result<Local<D>, FiberError> {
    type V<D> = DualVec<D, Const<2>>;
    let r = V::<D>::from_re(er).derivative(0);
    let p = V::<D>::from_re(ep).derivative(1);
    let st = stress(law, kernel, &Deformation::from_strains(r, p))?;
    let g = |d: V<D>| {
        let v = d.eps.unwrap_generic(Const::<2>, U1);
        (d.re, v[0], v[1])
    };
    let (srr, srr_lr, srr_lp) = g(st.s11);
    let (spp, _, spp_lp) = g(st.s22);
    Ok(Local {
        srr,
        spp,
        srr_lr,
        srr_lp,
        spp_lp,
    })
}

/// Right-hand side `(dep/ds, der/ds)` of the autonomous system (module docs).
fn rhs<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ep: D,
    er: D,
) -> Result<[D; 2], FiberError> {
    let l = local(law, kernel, ep, er)?;
    let lr = er + 1.0;
    let lp = ep + 1.0;
    let dep = er - ep;
    let der = (-(lr * (l.srr - l.spp)) / lp - l.srr_lp * dep) / l.srr_lr;
    Ok([dep, der])
}

/// A predicate on the state that stops the integration.
type StopFn<'a> = Box<dyn FnMut(&[f64]) -> bool + 'a>;

/// The ODE system for ode_solvers: the 2-state flow, or the 4-state flow with its variational
/// equation. A kernel error is stored and stops the integration.
struct Flow<'a, L> {
    law: &'a L,
    kernel: Kernel,
    error: RefCell<Option<FiberError>>,
    stop: Option<StopFn<'a>>,
}

impl<L: FiberLaw> Flow<'_, L> {
    fn record(&self, e: FiberError) {
        let mut slot = self.error.borrow_mut();
        if slot.is_none() {
            *slot = Some(e);
        }
    }
}

impl<L: FiberLaw> System<f64, Vector2<f64>> for Flow<'_, L> {
    fn system(&self, _s: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        match rhs(self.law, self.kernel, y[0], y[1]) {
            Ok([a, b]) => {
                dy[0] = a;
                dy[1] = b;
            }
            Err(e) => {
                self.record(e);
                dy[0] = 0.0;
                dy[1] = 0.0;
            }
        }
    }
    fn solout(&mut self, _s: f64, y: &Vector2<f64>, _dy: &Vector2<f64>) -> bool {
        if self.error.borrow().is_some() {
            return true;
        }
        match self.stop.as_mut() {
            Some(f) => f(y.as_slice()),
            None => false,
        }
    }
}

impl<L: FiberLaw> System<f64, Vector4<f64>> for Flow<'_, L> {
    fn system(&self, _s: f64, y: &Vector4<f64>, dy: &mut Vector4<f64>) {
        let ep = Dual64::new(y[0], y[2]);
        let er = Dual64::new(y[1], y[3]);
        match rhs(self.law, self.kernel, ep, er) {
            Ok([a, b]) => {
                dy[0] = a.re;
                dy[1] = b.re;
                dy[2] = a.eps;
                dy[3] = b.eps;
            }
            Err(e) => {
                self.record(e);
                dy.fill(0.0);
            }
        }
    }
    fn solout(&mut self, _s: f64, _y: &Vector4<f64>, _dy: &Vector4<f64>) -> bool {
        self.error.borrow().is_some()
    }
}

fn integration_error(e: impl std::fmt::Display) -> FiberError {
    FiberError::NoConvergence {
        solver: "cell ODE",
        reason: e.to_string(),
    }
}

/// Integrate the 2-state flow from `s0` to `s1` and return every accepted step `(s, y)`; stops
/// early when `stop` returns true.
fn integrate2<'a, L: FiberLaw>(
    law: &'a L,
    kernel: Kernel,
    s0: f64,
    s1: f64,
    y0: [f64; 2],
    rtol: f64,
    stop: Option<StopFn<'a>>,
) -> Result<(Vec<f64>, Vec<[f64; 2]>), FiberError> {
    let flow = Flow {
        law,
        kernel,
        error: RefCell::new(None),
        stop,
    };
    let mut solver = Dop853::new(flow, s0, s1, 0.0, Vector2::new(y0[0], y0[1]), rtol, 1e-300);
    solver.set_output(OutputType::Sparse);
    let res = solver.integrate();
    let (xs, ys) = solver.results().get();
    let xs = xs.clone();
    let ys: Vec<[f64; 2]> = ys.iter().map(|v| [v[0], v[1]]).collect();
    // The error slot lives in the solver's system; the solver consumed `flow`.
    res.map_err(integration_error)?;
    Ok((xs, ys))
}

/// Like [`integrate2`] but returns the final state only, and reports a kernel error.
fn flow_to<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    s0: f64,
    s1: f64,
    y0: [f64; 2],
    rtol: f64,
) -> Result<[f64; 2], FiberError> {
    let flow = Flow {
        law,
        kernel,
        error: RefCell::new(None),
        stop: None,
    };
    // A component may start at exactly 0 (the bounded disc's outer edge).
    let atol = rtol * 1e-3 * y0[0].abs().max(y0[1].abs());
    let mut solver = Dop853::new(flow, s0, s1, 0.0, Vector2::new(y0[0], y0[1]), rtol, atol);
    solver.set_output(OutputType::Sparse);
    solver.integrate().map_err(integration_error)?;
    let (xs, ys) = solver.results().get();
    let last = ys.last().ok_or_else(|| integration_error("no output"))?;
    if (xs.last().copied().unwrap_or(s0) - s1).abs() > 1e-12 * (1.0 + s1.abs()) {
        return Err(integration_error("integration stopped early"));
    }
    Ok([last[0], last[1]])
}

fn point<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    r: f64,
    ep: f64,
    er: f64,
) -> Result<CellPoint, FiberError> {
    let l = local(law, kernel, ep, er)?;
    let alpha0 = Deformation::from_strains(er, ep).crossover();
    Ok(CellPoint {
        r,
        ep,
        er,
        sigma_rr: l.srr,
        sigma_pp: l.spp,
        c_rr: l.srr_lr,
        c_pp: l.spp_lp,
        alpha0,
    })
}

fn validate(load: CellLoad, outer: Outer, opts: &CellOptions) -> Result<(), FiberError> {
    match load {
        CellLoad::Contraction(u) if !(u > 0.0 && u < 1.0) => {
            return Err(FiberError::OutOfRange {
                name: "contraction",
                range: "(0, 1)",
                value: u,
            });
        }
        CellLoad::Traction(t) if !(t > 0.0 && t.is_finite()) => {
            return Err(FiberError::OutOfRange {
                name: "traction",
                range: "(0, inf)",
                value: t,
            });
        }
        _ => {}
    }
    if let Outer::Fixed(r) = outer
        && !(r > 1.0 && r.is_finite())
    {
        return Err(FiberError::OutOfRange {
            name: "outer",
            range: "(1, inf)",
            value: r,
        });
    }
    if !(opts.r_max >= 1.0 && opts.r_max.is_finite()) {
        return Err(FiberError::OutOfRange {
            name: "r_max",
            range: "[1, inf)",
            value: opts.r_max,
        });
    }
    if !(opts.far_start > 10.0 && opts.far_start.is_finite()) {
        return Err(FiberError::OutOfRange {
            name: "far_start",
            range: "(10, inf)",
            value: opts.far_start,
        });
    }
    Ok(())
}

/// Solve the contracting-cell problem.
///
/// ```
/// use fibernet::{PaperLaw, Kernel, numeric::cell::{solve_cell, CellLoad, Outer, CellOptions}};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// let sol = solve_cell(&law, Kernel::Virial, CellLoad::Contraction(0.3), Outer::Infinite, &CellOptions::default()).unwrap();
/// assert!((sol.k_c() - 1.5187).abs() < 1e-4); // SPEC §8
/// ```
///
/// # Errors
/// [`FiberError::OutOfRange`] for a contraction outside `(0, 1)`, a traction that is not
/// positive, `R_out <= 1`, or bad options; [`FiberError::BeyondLock`] when a fiber reaches its
/// locking strain before the load is reached; [`FiberError::NoConvergence`] when the traction is
/// not reached or the shooting fails.
pub fn solve_cell<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    load: CellLoad,
    outer: Outer,
    opts: &CellOptions,
) -> Result<CellSolution, FiberError> {
    validate(load, outer, opts)?;
    match outer {
        Outer::Infinite => {
            let mut sols = solve_infinite(law, kernel, &[load], opts)?;
            Ok(sols.remove(0))
        }
        Outer::Fixed(r_out) => solve_bounded(law, kernel, load, r_out, opts),
    }
}

/// The traction–contraction curve of the infinite sheet: one integration of the far-field
/// trajectory with one event per contraction (no fields).
///
/// # Errors
/// As [`solve_cell`].
pub fn traction_curve<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    contractions: &[f64],
    opts: &CellOptions,
) -> Result<Vec<CellSolution>, FiberError> {
    if contractions.is_empty() {
        return Ok(Vec::new());
    }
    let loads: Vec<CellLoad> = contractions
        .iter()
        .map(|&u| CellLoad::Contraction(u))
        .collect();
    for l in &loads {
        validate(*l, Outer::Infinite, opts)?;
    }
    let o = CellOptions { points: 0, ..*opts };
    solve_infinite(law, kernel, &loads, &o)
}

fn event_value<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    load: CellLoad,
    y: [f64; 2],
) -> Result<f64, FiberError> {
    Ok(match load {
        CellLoad::Contraction(u) => -y[0] - u,
        CellLoad::Traction(t) => local(law, kernel, y[0], y[1])?.srr - t,
    })
}

/// Derivative of the event function along the flow, `dg/ds`.
fn event_rate<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    load: CellLoad,
    y: [f64; 2],
) -> Result<f64, FiberError> {
    let [dep, der] = rhs(law, kernel, y[0], y[1])?;
    Ok(match load {
        CellLoad::Contraction(_) => -dep,
        CellLoad::Traction(_) => {
            let l = local(law, kernel, y[0], y[1])?;
            l.srr_lr * der + l.srr_lp * dep
        }
    })
}

fn solve_infinite<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    loads: &[CellLoad],
    opts: &CellOptions,
) -> Result<Vec<CellSolution>, FiberError> {
    // Start on the far-field invariant curve er = n eps + h eps^2 (asymptotic::far_field), where
    // the linear solution of the largest load reaches R/Rc = far_start.
    let curve = far_field_curve(law, kernel)?;
    let n = curve.n;
    let u_scale = loads
        .iter()
        .map(|l| match *l {
            CellLoad::Contraction(u) => u,
            CellLoad::Traction(t) => (t * 3.0).min(0.5),
        })
        .fold(0.0f64, f64::max);
    let eps0 = u_scale * opts.far_start.powf(-(n + 1.0));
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
    let stop_law = law;
    let stop: StopFn<'_> = Box::new(move |y: &[f64]| {
        event_value(stop_law, kernel, last_load, [y[0], y[1]]).is_ok_and(|g| g >= 0.0)
    });
    let (xs, ys) = integrate2(law, kernel, 0.0, s_end, y0, opts.rtol, Some(stop))?;
    // Re-raise a kernel error met on the way (the lock, or r <= 0), naming where it happened.
    let last = *ys.last().ok_or_else(|| integration_error("no output"))?;
    if event_value(law, kernel, last_load, last).is_err()
        || event_value(law, kernel, last_load, last)? < 0.0
    {
        let reason = match rhs(law, kernel, last[0], last[1]) {
            Err(e) => return Err(e),
            Ok(_) => match last_load {
                CellLoad::Traction(t) => {
                    format!("the traction {t} is not reached before the cell boundary collapses")
                }
                CellLoad::Contraction(u) => format!("the contraction {u} is not reached"),
            },
        };
        // A fiber may lock just past the last accepted step: probe it.
        let probe = flow_to(
            law,
            kernel,
            *xs.last().unwrap(),
            xs.last().unwrap() - 1e-3,
            last,
            opts.rtol,
        );
        if let Err(e @ FiberError::BeyondLock { .. }) = probe {
            return Err(e);
        }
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
        while j < ys.len() && event_value(law, kernel, load, ys[j])? < 0.0 {
            j += 1;
        }
        j = j.max(1);
        let (s_prev, y_prev) = (xs[j - 1], ys[j - 1]);
        let (s_star, mut y_star) =
            locate_event(law, kernel, load, s_prev, y_prev, xs[j] - s_prev, opts.rtol)?;
        if let CellLoad::Contraction(u) = load {
            // The event equation is ep = -uc; it is solved to ~1e-15: state it exactly.
            y_star[0] = -u;
        }
        let bnd = point(law, kernel, 1.0, y_star[0], y_star[1])?;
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
        let fields = fields_from(&sample_points(law, kernel, &track, &grid(opts))?);
        sols[i] = Some(CellSolution {
            n: Some(n),
            traction: bnd.sigma_rr,
            contraction: -bnd.ep,
            boundary: bnd,
            amplitude: Some(amplitude),
            fields,
            track,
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
    law: &L,
    kernel: Kernel,
    load: CellLoad,
    s_prev: f64,
    y_prev: [f64; 2],
    h0: f64,
    rtol: f64,
) -> Result<(f64, [f64; 2]), FiberError> {
    let g0 = event_value(law, kernel, load, y_prev)?;
    if g0 == 0.0 {
        return Ok((s_prev, y_prev));
    }
    let f = |h: f64, _: bool| -> Result<(f64, f64), FiberError> {
        let y = if h == 0.0 {
            y_prev
        } else {
            flow_to(law, kernel, s_prev, s_prev + h, y_prev, rtol)?
        };
        Ok((
            event_value(law, kernel, load, y)?,
            event_rate(law, kernel, load, y)?,
        ))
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
        flow_to(law, kernel, s_prev, s_prev + h, y_prev, rtol)?
    };
    Ok((s_prev + h, y))
}

/// The log-spaced sample radii `ln(R/Rc)` of the options: `points` values over `[0, ln r_max]`.
fn grid(opts: &CellOptions) -> Vec<f64> {
    let m = opts.points;
    let ln_max = opts.r_max.ln();
    (0..m)
        .map(|i| {
            if m == 1 {
                0.0
            } else {
                ln_max * i as f64 / (m - 1) as f64
            }
        })
        .collect()
}

/// The state at `ln(R/Rc) = ln_r[i]` for every `i`, in the given order, by integrating the
/// trajectory from its start `(s0, y0)` inward to each radius in turn; `R/Rc = exp(s - s_star)`.
fn sample_points<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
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
        if target < s {
            y = flow_to(law, kernel, s, target, y, track.rtol)?;
            s = target;
        }
        pts[i] = Some(point(law, kernel, ln_r[i].exp(), y[0], y[1])?);
    }
    Ok(pts
        .into_iter()
        .map(|p| p.expect("every radius sampled"))
        .collect())
}

fn fields_from(pts: &[CellPoint]) -> CellFields {
    let mut f = CellFields::default();
    for p in pts {
        let lr = 1.0 + p.er;
        let lp = 1.0 + p.ep;
        let k = lr / lp;
        f.r.push(p.r);
        f.u.push(p.ep * p.r);
        f.lambda_r.push(lr);
        f.lambda_phi.push(lp);
        f.k.push(k);
        // S = (k-1)/(k+1) = (er - ep)/(2 + er + ep) without cancellation.
        f.s.push((p.er - p.ep) / (2.0 + p.er + p.ep));
        f.rho.push(1.0 / (lr * lp));
        f.rho_excess.push(-(p.er + p.ep + p.er * p.ep) / (lr * lp));
        f.fb.push(1.0 - FRAC_2_PI * p.alpha0);
        f.alpha0.push(p.alpha0);
        f.sigma_rr.push(p.sigma_rr);
        f.sigma_pp.push(p.sigma_pp);
        f.c_rr.push(p.c_rr);
        f.c_pp.push(p.c_pp);
        f.local_exponent.push(-p.er / p.ep);
    }
    f
}

/// Bounded disc: shoot on `sigma = er(R_out)` with `ep(R_out) = 0`.
fn solve_bounded<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    load: CellLoad,
    r_out: f64,
    opts: &CellOptions,
) -> Result<CellSolution, FiberError> {
    let s_out = r_out.ln();
    // Integrate (ep, er, dep/dsigma, der/dsigma) from s_out to 0.
    let shoot = |sigma: f64| -> Result<[f64; 4], FiberError> {
        let flow = Flow {
            law,
            kernel,
            error: RefCell::new(None),
            stop: None,
        };
        let y0 = Vector4::new(0.0, sigma, 0.0, 1.0);
        // ep starts at exactly 0: an absolute tolerance on the scale of the solution is needed.
        let atol = opts.rtol * sigma * 1e-3;
        let mut solver = Dop853::new(flow, s_out, 0.0, 0.0, y0, opts.rtol, atol);
        solver.set_output(OutputType::Sparse);
        solver.integrate().map_err(integration_error)?;
        let (xs, ys) = solver.results().get();
        let y = ys.last().ok_or_else(|| integration_error("no output"))?;
        if xs.last().copied().unwrap_or(s_out).abs() > 1e-12 {
            // Stopped by a kernel error: reproduce it at the last state.
            rhs(law, kernel, y[0], y[1])?;
            return Err(integration_error("integration stopped early"));
        }
        Ok([y[0], y[1], y[2], y[3]])
    };
    // Value-only residual on the 2-state flow (cheaper); Err means the shot failed (a fiber
    // locks, or r <= 0 before the cell), which only happens past the load.
    let value = |sigma: f64| -> Result<f64, FiberError> {
        let y = flow_to(law, kernel, s_out, 0.0, [0.0, sigma], opts.rtol)?;
        event_value(law, kernel, load, y)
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
                let l = local(law, kernel, y[0], y[1])?;
                Ok((l.srr - t, l.srr_lp * y[2] + l.srr_lr * y[3]))
            }
        }
    };
    // Start from the linear anisotropic annulus with the far-field cone:
    // u = a R^-n + b R^n, u(R_out) = 0, u(Rc) = -uc  =>  er(R_out) = 2 n uc R_out^(-n-1)/(1 - R_out^(-2n)).
    let n = far_field::exponent(effective_eta(law))?;
    let uc_guess = match load {
        CellLoad::Contraction(u) => u,
        CellLoad::Traction(t) => (3.0 * t).min(0.5),
    };
    let sigma0 = 2.0 * n * uc_guess * r_out.powf(-n - 1.0) / (1.0 - r_out.powf(-2.0 * n));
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
            reason: "no outer slope reaches the load at the cell (a fiber locks first?)".into(),
        });
    }
    let x0 = lo - glo * (hi - lo) / (ghi - glo);
    let sigma = newton_in_bracket(
        residual,
        x0,
        (lo, glo),
        (hi, ghi),
        Tolerance {
            abs: 1e-300,
            rel: 1e-14,
        },
        "cell (bounded disc)",
    )?;
    let y = shoot(sigma)?;
    let bnd = point(law, kernel, 1.0, y[0], y[1])?;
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
    let fields = fields_from(&sample_points(law, kernel, &track, &grid(&o))?);
    Ok(CellSolution {
        n: None,
        traction: bnd.sigma_rr,
        contraction: -bnd.ep,
        boundary: bnd,
        amplitude: None,
        fields,
        track,
    })
}
