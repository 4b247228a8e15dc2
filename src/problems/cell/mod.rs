//! The contracting cell in a sheet (MODEL.md §5; eq:cell_ode, eq:cell_bc, eq:tangent_moduli).
//!
//! Reference radius `R`, map `r(R)`, `lr = dr/dR`, `lp = r/R`. With `s = ln(R/Rc)` and the strains
//! `ep = lp - 1 = u/R`, `er = lr - 1` as the state (MODEL.md §5: strains keep their digits where they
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

mod disc;
mod fields;
mod flow;
mod sheet;

use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::FiberLaw;
use crate::observables::Observables;
use fields::{Track, fields_from, sample_points};
use flow::Flow;
use serde::Serialize;

/// The load at the cell boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum CellLoad {
    /// Displacement control: `uc/Rc` in `(0, 1)`, `r(Rc) = Rc - uc`.
    Contraction(f64),
    /// Traction control: `Sigma_rr(Rc) = T > 0` (the cell pulls).
    Traction(f64),
}

/// The outer boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Outer {
    /// Infinite sheet, `r -> R` as `R -> inf`.
    Infinite,
    /// Fixed at `R_out/Rc > 1`: `r(R_out) = R_out`.
    Fixed(f64),
}

/// Options of the cell solver.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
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
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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

impl CellPoint {
    /// The point with its strains and stresses multiplied by `g` (the linear response).
    fn scaled(self, g: f64) -> Self {
        if g == 1.0 {
            return self;
        }
        Self {
            ep: self.ep * g,
            er: self.er * g,
            sigma_rr: self.sigma_rr * g,
            sigma_pp: self.sigma_pp * g,
            ..self
        }
    }

    /// `k`, `S`, `rho`, `fb` of the local deformation `diag(lr, lp)`.
    pub fn observables(&self) -> Observables {
        Observables::from_strains(self.er, self.ep)
    }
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
    /// The factor the strains and stresses of the integrated trajectory are multiplied by: `1`,
    /// or below `1` for a load under [`TINY_LOAD`] (solved at that load and scaled, module docs).
    scale: f64,
    /// The factor the law was rescaled by for that solve (`1` otherwise).
    law_factor: f64,
}

/// The serialized form of a [`CellSolution`]: the boundary values under their names, then the
/// fields.
#[derive(Serialize)]
struct CellSolutionSer<'a> {
    n: Option<f64>,
    lambda_r_c: f64,
    lambda_phi_c: f64,
    k_c: f64,
    s_c: f64,
    rho_c: f64,
    fb_c: f64,
    traction: f64,
    contraction: f64,
    amplitude: Option<f64>,
    fields: &'a CellFields,
}

impl Serialize for CellSolution {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        CellSolutionSer {
            n: self.n,
            lambda_r_c: self.lambda_r_c(),
            lambda_phi_c: self.lambda_phi_c(),
            k_c: self.k_c(),
            s_c: self.s_c(),
            rho_c: self.rho_c(),
            fb_c: self.fb_c(),
            traction: self.traction,
            contraction: self.contraction,
            amplitude: self.amplitude,
            fields: &self.fields,
        }
        .serialize(s)
    }
}

impl CellFields {
    /// No samples.
    pub fn is_empty(&self) -> bool {
        self.r.is_empty()
    }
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
        self.fields_at_ln(law, kernel, &ln_r)
    }

    /// The fields at `ln(R/Rc)` for each value of `ln_r`, with the law the solution was solved
    /// with (`law` rescaled by `law_factor` on the tiny-load path).
    fn fields_at_ln<L: FiberLaw>(
        &self,
        law: &L,
        kernel: Kernel,
        ln_r: &[f64],
    ) -> Result<CellFields, FiberError> {
        if self.law_factor == 1.0 {
            return self.fields_on(Flow::new(law, kernel), ln_r);
        }
        let scaled = law
            .rescaled(self.law_factor)
            .ok_or(FiberError::Unsupported {
                what: "this law cannot be rescaled for a tiny load",
            })?;
        self.fields_on(Flow::new(&scaled, kernel), ln_r)
    }

    /// The fields at `ln(R/Rc)` for each value of `ln_r`, scaled as the solution is.
    fn fields_on<L: FiberLaw>(
        &self,
        flow: Flow<'_, L>,
        ln_r: &[f64],
    ) -> Result<CellFields, FiberError> {
        let pts: Vec<CellPoint> = sample_points(flow, &self.track, ln_r)?
            .into_iter()
            .map(|p| p.scaled(self.scale))
            .collect();
        Ok(fields_from(&pts))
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
        self.boundary.observables().k
    }
    /// `S(Rc)`.
    pub fn s_c(&self) -> f64 {
        self.boundary.observables().s
    }
    /// `rho/rho0 (Rc)`.
    pub fn rho_c(&self) -> f64 {
        self.boundary.observables().rho
    }
    /// `fb(Rc)`.
    pub fn fb_c(&self) -> f64 {
        self.boundary.observables().fb
    }
}

/// Loads below this size are answered from the linear response (scaled from this load).
pub const TINY_LOAD: f64 = 1e-100;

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
/// use fibernet::{PaperLaw, Kernel, problems::cell::{solve_cell, CellLoad, Outer, CellOptions}};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// let sol = solve_cell(&law, Kernel::Virial, CellLoad::Contraction(0.3), Outer::Infinite, &CellOptions::default()).unwrap();
/// assert!((sol.k_c() - 1.5187).abs() < 1e-4); // MODEL.md §8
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
    let size = match load {
        CellLoad::Contraction(u) => u,
        CellLoad::Traction(t) => t,
    };
    if size < TINY_LOAD {
        // Linear response: solve at TINY_LOAD and scale (the trajectory of the load itself
        // would run through subnormal strains).
        let f = TINY_LOAD / size;
        let big = match load {
            CellLoad::Contraction(_) => CellLoad::Contraction(TINY_LOAD),
            CellLoad::Traction(_) => CellLoad::Traction(TINY_LOAD),
        };
        let bare = CellOptions { points: 0, ..*opts };
        // With the law rescaled by `f` (`f T(e/f)`: the material's own nonlinearity, e.g. a
        // lock at `eps*`, moves to `f eps*`), the solution at `f` times the load is `f` times
        // the solution, up to the geometric nonlinearity (relative `1e-100`). A law that cannot
        // be rescaled is solved as it is (linear there only if its nonlinearity sets in far
        // above `TINY_LOAD`).
        let scaled = law.rescaled(f);
        let mut sol = match &scaled {
            Some(l) => solve_cell(l, kernel, big, outer, &bare)?,
            None => solve_cell(law, kernel, big, outer, &bare)?,
        };
        sol.law_factor = if scaled.is_some() { f } else { 1.0 };
        sol.scale = f.recip();
        sol.boundary = sol.boundary.scaled(sol.scale);
        sol.traction = sol.boundary.sigma_rr;
        sol.contraction = -sol.boundary.ep;
        match load {
            CellLoad::Contraction(u) => {
                sol.contraction = u;
                sol.boundary.ep = -u;
            }
            CellLoad::Traction(t) => {
                sol.traction = t;
                sol.boundary.sigma_rr = t;
            }
        }
        sol.amplitude = sol.amplitude.map(|a| a / f);
        if opts.points > 0 {
            sol.fields = sol.fields_at_ln(law, kernel, &fields::grid(opts))?;
        }
        return Ok(sol);
    }
    match outer {
        Outer::Infinite => {
            let mut sols = sheet::solve_infinite(Flow::new(law, kernel), &[load], opts)?;
            Ok(sols.remove(0))
        }
        Outer::Fixed(r_out) => disc::solve_bounded(Flow::new(law, kernel), load, r_out, opts),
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
    sheet::solve_infinite(Flow::new(law, kernel), &loads, &o)
}
