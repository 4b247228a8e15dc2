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
//!
//! **The spherical cell** ([`solve_cell_in`] with [`Dim::Three`]; MODEL.md §11): the same code
//! path with the dimension as a parameter. The stresses are those of `diag(lr, lt, lt)` from the
//! axisymmetric sphere average (`kernel::sphere`), the hoop term of the flow carries the two
//! tangential directions (`d sigma_rr/dr + 2 (sigma_rr - sigma_tt)/r = 0`), the far field is
//! `u ~ R^-n3` ([`crate::analytic::sphere_far_field`]) with its curvature from the kernel
//! (`sphere.rs`), and the observables are the 3D ones (`S3` about the radial axis,
//! `rho = 1/(lr lt^2)`, the buckled fraction as a measure on the sphere).

mod disc;
mod fields;
mod flow;
mod sheet;
mod sphere;

use crate::error::FiberError;
use crate::kernel::general::Dim;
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

/// Fields of a cell solution at the sample radii (INTERFACE.md `cell`). Serialized with the keys
/// of its dimension: the order parameter is `s` on the sheet and `s3` on the sphere.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CellFields {
    /// The dimension of the solution (2: the sheet or disc; 3: the sphere).
    pub dim: Dim,
    /// Reference radius `R/Rc`.
    pub r: Vec<f64>,
    /// Radial displacement `u_r/Rc`.
    pub u: Vec<f64>,
    /// Radial stretch.
    pub lambda_r: Vec<f64>,
    /// Hoop stretch (3D: `lambda_theta = lambda_phi`).
    pub lambda_phi: Vec<f64>,
    /// Anisotropy `k = lr/lp`.
    pub k: Vec<f64>,
    /// Nematic order: `S` (2D), `S3 = <P2(cos theta~)>` about the radial axis (3D, key `s3`).
    pub s: Vec<f64>,
    /// Density ratio `rho/rho0` (3D: `1/(lr lt^2)`).
    pub rho: Vec<f64>,
    /// Density excess `rho/rho0 - 1`, without cancellation.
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
    /// `C_pp = dSigma_pp/dlp` (eq:tangent_moduli; 3D: both tangential stretches together).
    pub c_pp: Vec<f64>,
    /// Local exponent `-d ln|u| / d ln R = -er/ep`.
    pub local_exponent: Vec<f64>,
}

impl Serialize for CellFields {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut m = s.serialize_struct("CellFields", 15)?;
        m.serialize_field("r", &self.r)?;
        m.serialize_field("u", &self.u)?;
        m.serialize_field("lambda_r", &self.lambda_r)?;
        m.serialize_field("lambda_phi", &self.lambda_phi)?;
        m.serialize_field("k", &self.k)?;
        match self.dim {
            Dim::Two => m.serialize_field("s", &self.s)?,
            Dim::Three => m.serialize_field("s3", &self.s)?,
        }
        m.serialize_field("rho", &self.rho)?;
        m.serialize_field("rho_excess", &self.rho_excess)?;
        m.serialize_field("fb", &self.fb)?;
        m.serialize_field("alpha0", &self.alpha0)?;
        m.serialize_field("sigma_rr", &self.sigma_rr)?;
        m.serialize_field("sigma_pp", &self.sigma_pp)?;
        m.serialize_field("c_rr", &self.c_rr)?;
        m.serialize_field("c_pp", &self.c_pp)?;
        m.serialize_field("local_exponent", &self.local_exponent)?;
        m.end()
    }
}

/// The local state at one radius.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellPoint {
    /// The dimension (the sheet or the sphere).
    pub dim: Dim,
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
    /// Buckled fraction (2D: `1 - 2 alpha0/pi`; 3D: the measure of the buckled directions on
    /// the sphere, from the kernel).
    pub fb: f64,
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

    /// `k`, `S`, `rho`, `fb` of the local deformation `diag(lr, lp)` (3D: `diag(lr, lt, lt)`,
    /// with `S3` in the field `s`).
    pub fn observables(&self) -> Observables {
        match self.dim {
            Dim::Two => Observables::from_strains(self.er, self.ep),
            Dim::Three => sphere::observables(self),
        }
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
    dim: Dim,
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
    #[serde(skip_serializing_if = "Option::is_none")]
    s_c: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    s3_c: Option<f64>,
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
            s_c: (self.dim == Dim::Two).then(|| self.s_c()),
            s3_c: (self.dim == Dim::Three).then(|| self.s_c()),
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
            return self.fields_on(Flow::new_in(law, kernel, self.dim), ln_r);
        }
        let scaled = law
            .rescaled(self.law_factor)
            .ok_or(FiberError::Unsupported {
                what: "this law cannot be rescaled for a tiny load",
            })?;
        self.fields_on(Flow::new_in(&scaled, kernel, self.dim), ln_r)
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
        Ok(fields_from(&pts, self.dim))
    }

    /// The dimension it was solved in.
    pub fn dim(&self) -> Dim {
        self.dim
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
    /// `S(Rc)` (3D: `S3(Rc)`).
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
    solve_cell_in(law, kernel, Dim::Two, load, outer, opts)
}

/// Solve the contracting-cell problem in `dim` dimensions: the disc or sheet ([`Dim::Two`], as
/// [`solve_cell`]) or the spherical cell in an infinite medium or a sphere of radius `R_out`
/// ([`Dim::Three`], module docs).
///
/// ```
/// use fibernet::{LinearLaw, Kernel, Dim, problems::cell::{solve_cell_in, CellLoad, Outer, CellOptions}};
/// let sol = solve_cell_in(&LinearLaw, Kernel::Virial, Dim::Three, CellLoad::Contraction(1e-6),
///     Outer::Infinite, &CellOptions::default()).unwrap();
/// assert!((sol.n.unwrap() - 2.0).abs() < 1e-14); // u ~ R^-2
/// ```
///
/// # Errors
/// As [`solve_cell`].
pub fn solve_cell_in<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    dim: Dim,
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
            Some(l) => solve_cell_in(l, kernel, dim, big, outer, &bare)?,
            None => solve_cell_in(law, kernel, dim, big, outer, &bare)?,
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
    let flow = Flow::new_in(law, kernel, dim);
    match outer {
        Outer::Infinite => {
            let mut sols = sheet::solve_infinite(flow, &[load], opts)?;
            Ok(sols.remove(0))
        }
        Outer::Fixed(r_out) => disc::solve_bounded(flow, load, r_out, opts),
    }
}

/// The far-field invariant curve `er = n eps + h eps^2` the infinite-medium solver starts on, in
/// `dim` dimensions (2D: [`crate::asymptotic::far_field::far_field_curve`]; 3D: `n3` of
/// [`crate::analytic::sphere_far_field`] with the curvature from the sphere kernel, and `g0` the
/// kernel's value of `-n3 (n3 + 1)`).
///
/// # Errors
/// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`.
pub fn far_field_curve_in<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    dim: Dim,
) -> Result<crate::asymptotic::far_field::FarFieldCurve, FiberError> {
    Flow::new_in(law, kernel, dim).far_field_curve()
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
    traction_curve_in(law, kernel, Dim::Two, contractions, opts)
}

/// [`traction_curve`] in `dim` dimensions (3D: the spherical cell in an infinite medium).
///
/// # Errors
/// As [`solve_cell`].
pub fn traction_curve_in<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    dim: Dim,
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
    sheet::solve_infinite(Flow::new_in(law, kernel, dim), &loads, &o)
}
