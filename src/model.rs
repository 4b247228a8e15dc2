//! The façade: one [`Model`] (a fiber law and a stress kernel) with every problem of the model as
//! a method, returning solutions that know their model.
//!
//! ```
//! use fibernet::{CellLoad, CellOptions, Model, Outer, PaperLaw, Stretch, SweepOptions};
//! let model = Model::new(PaperLaw::new(0.05, 0.3)?)?;
//! let point = model.uniaxial(Stretch::Reduced(0.5))?;
//! let sweep = model.sweep(&SweepOptions { points: 20, ..Default::default() })?;
//! let limits = model.limits()?;
//! assert!((sweep[0].nu - limits.nu_c).abs() < 1e-2 && point.nu > 0.0);
//! let cell = model.cell(CellLoad::Contraction(0.3), Outer::Infinite, &CellOptions::default())?;
//! let fields = cell.fields_at(&[1.0, 10.0])?; // no law passed again
//! approx::assert_relative_eq!(fields.k[0], cell.k_c(), max_relative = 1e-12);
//! # Ok::<(), fibernet::FiberError>(())
//! ```

use crate::analytic::limits::{Limits, limits};
use crate::analytic::sphere_limits::SphereLimits;
use crate::asymptotic::far_field::{FarFieldCurve, far_field_curve};
use crate::asymptotic::near_lock::{NearLock, near_lock};
use crate::asymptotic::series::{
    SmallStretchSeries, small_stretch_series, small_stretch_series_sphere,
};
use crate::error::{FiberError, not_nan};
use crate::kernel::Kernel;
use crate::kernel::general::{
    Dim, Rheometer, RheometerPoint, StressState, piola_tangent, rheometer, stress_state,
};
use crate::kernel::stress::{Stress, stress};
use crate::kinematics::Deformation;
use crate::law::{FiberLaw, Law, check_law};
use crate::network::{
    Ensemble, GenerateOptions, Network, NetworkCell, NetworkCellOptions, NetworkSweep,
    NetworkUniaxialOptions, cell_ensemble, network_cell, network_uniaxial, uniaxial_ensemble,
};
use crate::problems::cell::{
    CellFields, CellSolution, solve_cell, solve_cell_in, traction_curve, traction_curve_in,
};
use crate::problems::uniaxial::{UniaxialPoint, solve_uniaxial, sweep_uniaxial_with_progress};
use crate::problems::uniaxial_sphere::{
    HeldCollapse, HeldPoint, held_collapse, solve_held_sphere, solve_uniaxial_sphere,
    sweep_held_sphere, sweep_uniaxial_sphere,
};
use serde::Serialize;

pub use crate::problems::cell::{CellLoad, CellOptions, Outer};
pub use crate::problems::uniaxial::Stretch;

/// A fiber law and a stress kernel: the whole model of one network.
///
/// `L` is any [`FiberLaw`]; the default, [`Law`], is the run-time choice among the provided laws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Model<L = Law> {
    law: L,
    kernel: Kernel,
}

/// Options of a uniaxial sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepOptions {
    /// Number of points (at least 1).
    pub points: usize,
    /// Largest axial strain `lz - 1` of the sweep; `None` for `eps*` (to the lock; required for
    /// a law without a lock).
    pub max_strain: Option<f64>,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            points: 100,
            max_strain: None,
        }
    }
}

/// A solved cell problem together with its model, so that fields can be sampled at any radii
/// without passing the law again. Dereferences to [`CellSolution`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell<L = Law> {
    #[serde(skip)]
    model: Model<L>,
    #[serde(flatten)]
    solution: CellSolution,
}

impl<L: FiberLaw> Cell<L> {
    /// The fields at the given radii `R/Rc` (see [`CellSolution::fields_at`]).
    ///
    /// # Errors
    /// [`FiberError::OutOfRange`] for a radius outside the solved domain.
    pub fn fields_at(&self, radii: &[f64]) -> Result<CellFields, FiberError> {
        self.solution
            .fields_at(&self.model.law, self.model.kernel, radii)
    }

    /// The model it was solved with.
    pub fn model(&self) -> &Model<L> {
        &self.model
    }

    /// The solution without its model.
    pub fn into_solution(self) -> CellSolution {
        self.solution
    }
}

impl<L> std::ops::Deref for Cell<L> {
    type Target = CellSolution;
    fn deref(&self) -> &CellSolution {
        &self.solution
    }
}

impl<L: FiberLaw + Clone> Model<L> {
    /// A model of `law` with the default (virial) kernel. The law is checked once here
    /// ([`check_law`]).
    ///
    /// # Errors
    /// [`FiberError::InvalidLaw`] for a law that fails the check.
    pub fn new(law: L) -> Result<Self, FiberError> {
        check_law(&law)?;
        Ok(Self {
            law,
            kernel: Kernel::Virial,
        })
    }

    /// The same model with another stress kernel.
    #[must_use]
    pub fn with_kernel(self, kernel: Kernel) -> Self {
        Self { kernel, ..self }
    }

    /// The fiber law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The stress kernel.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// The stress of `F = diag(l1, l2)`.
    ///
    /// # Errors
    /// As [`crate::kernel::stress::stress`].
    pub fn stress(&self, l1: f64, l2: f64) -> Result<Stress<f64>, FiberError> {
        let s = stress(&self.law, self.kernel, &Deformation::from_stretches(l1, l2))?;
        not_nan(s.s11 + s.s22, "the stress")?;
        Ok(s)
    }

    /// The stress of a deformation gradient `F` (2 x 2 or 3 x 3, row-major; the dimension is its
    /// size): `W`, the Piola and Cauchy stresses, principal stretches, buckled fraction.
    ///
    /// # Errors
    /// As [`crate::kernel::general::stress_state`].
    pub fn stress_state(&self, f: &[Vec<f64>]) -> Result<StressState, FiberError> {
        stress_state(&self.law, self.kernel, f)
    }

    /// The tangent `A[i][J][k][L] = dP_iJ/dF_kL` of the first Piola stress at `F` (the Hessian
    /// of `W` for the virial kernel).
    ///
    /// # Errors
    /// As [`crate::kernel::general::piola_tangent`].
    pub fn piola_tangent(&self, f: &[Vec<f64>]) -> Result<Vec<Vec<Vec<Vec<f64>>>>, FiberError> {
        piola_tangent(&self.law, self.kernel, f)
    }

    /// Simple shear `F = I + gamma e_x e_y` or extension `F = diag(gamma, 1, 1)` in `dim`
    /// dimensions, with `dW/dgamma`.
    ///
    /// # Errors
    /// As [`crate::kernel::general::rheometer`].
    pub fn rheometer(
        &self,
        dim: Dim,
        kind: Rheometer,
        gamma: f64,
    ) -> Result<RheometerPoint, FiberError> {
        let p = rheometer(&self.law, self.kernel, dim, kind, gamma)?;
        not_nan(p.dw_dgamma + p.energy, "the rheometer stress")?;
        Ok(p)
    }

    /// Uniaxial stretch with traction-free sides in `dim` dimensions (3D: both lateral stretches
    /// free and equal; the field `s` is then `S3 = <P2(cos theta)>`).
    ///
    /// # Errors
    /// As [`Model::uniaxial`] (2D) or
    /// [`crate::problems::uniaxial_sphere::solve_uniaxial_sphere`] (3D).
    pub fn uniaxial_in(&self, dim: Dim, stretch: Stretch) -> Result<UniaxialPoint, FiberError> {
        match dim {
            Dim::Two => self.uniaxial(stretch),
            Dim::Three => check_point(solve_uniaxial_sphere(&self.law, self.kernel, stretch)?),
        }
    }

    /// A uniaxial sweep in `dim` dimensions (as [`Model::sweep`]).
    ///
    /// # Errors
    /// As [`Model::sweep`].
    pub fn sweep_in(
        &self,
        dim: Dim,
        opts: &SweepOptions,
    ) -> Result<Vec<UniaxialPoint>, FiberError> {
        if dim == Dim::Two {
            return self.sweep(opts);
        }
        let scale = sweep_scale(opts, &self.law)?;
        sweep_uniaxial_sphere(&self.law, self.kernel, opts.points, scale)?
            .into_iter()
            .map(check_point)
            .collect()
    }

    /// Stretch thinning in 3D: the `y` direction held at stretch 1, `x` free of traction
    /// ([`crate::problems::uniaxial_sphere::solve_held_sphere`]).
    ///
    /// # Errors
    /// [`FiberError::Unsupported`] in 2D (holding the only lateral direction is extension:
    /// [`crate::kernel::general::rheometer`]); as [`Model::uniaxial_in`] otherwise.
    pub fn uniaxial_held(&self, dim: Dim, stretch: Stretch) -> Result<HeldPoint, FiberError> {
        held_dim(dim)?;
        check_held(solve_held_sphere(&self.law, self.kernel, stretch)?)
    }

    /// A sweep of stretch thinning in 3D (as [`Model::sweep_in`]). With the virial kernel and no
    /// `max_strain` the sweep's axial strains are `(lz_c - 1) X_i`, ending at the collapse
    /// stretch `lz_c` ([`Model::held_collapse`]), which comes before the lock (and also exists
    /// for a law without one).
    ///
    /// # Errors
    /// As [`Model::uniaxial_held`] and [`Model::sweep_in`].
    pub fn sweep_held(&self, dim: Dim, opts: &SweepOptions) -> Result<Vec<HeldPoint>, FiberError> {
        held_dim(dim)?;
        // By default the sweep ends at the collapse stretch, which comes before any lock (the
        // virial kernel; `held_collapse`); an explicit `max_strain` beyond it is refused.
        // A collapse so close to the lock that its root is not resolved (NoConvergence) leaves
        // the sweep to the lock, each point answered or refused on its own.
        let collapse = match opts.max_strain {
            None => match held_collapse(&self.law, self.kernel) {
                Ok(c) => c,
                Err(FiberError::NoConvergence { .. }) => None,
                Err(e) => return Err(e),
            },
            Some(_) => None,
        };
        let scale = match collapse {
            Some(c) => c.strain,
            None => sweep_scale(opts, &self.law)?,
        };
        sweep_held_sphere(&self.law, self.kernel, opts.points, scale)?
            .into_iter()
            .map(check_held)
            .collect()
    }

    /// The collapse stretch of stretch thinning in 3D (`None` for the unit kernel, which has
    /// none; [`crate::problems::uniaxial_sphere::held_collapse`]).
    ///
    /// # Errors
    /// As [`crate::problems::uniaxial_sphere::held_collapse`].
    pub fn held_collapse(&self) -> Result<Option<HeldCollapse>, FiberError> {
        held_collapse(&self.law, self.kernel)
    }

    /// Uniaxial stretch with traction-free sides at one axial stretch.
    ///
    /// # Errors
    /// As [`crate::problems::uniaxial::solve_uniaxial`]; [`FiberError::NotANumber`] if a NaN
    /// reaches the result.
    pub fn uniaxial(&self, stretch: Stretch) -> Result<UniaxialPoint, FiberError> {
        check_point(solve_uniaxial(&self.law, self.kernel, stretch)?)
    }

    /// A uniaxial sweep from small stretch to `max_strain` (or the lock).
    ///
    /// # Errors
    /// As [`Model::sweep_with_progress`].
    pub fn sweep(&self, opts: &SweepOptions) -> Result<Vec<UniaxialPoint>, FiberError> {
        self.sweep_with_progress(opts, |_, _| {})
    }

    /// [`Model::sweep`], calling `progress(done, total)` after each point.
    ///
    /// # Errors
    /// [`FiberError::OutOfRange`] for no points, or no `max_strain` for a law without a lock;
    /// errors of the point solves are passed on.
    pub fn sweep_with_progress(
        &self,
        opts: &SweepOptions,
        progress: impl FnMut(usize, usize),
    ) -> Result<Vec<UniaxialPoint>, FiberError> {
        let scale = sweep_scale(opts, &self.law)?;
        let pts =
            sweep_uniaxial_with_progress(&self.law, self.kernel, opts.points, scale, progress)?;
        pts.into_iter().map(check_point).collect()
    }

    /// The contracting cell.
    ///
    /// # Errors
    /// As [`crate::problems::cell::solve_cell`].
    pub fn cell(
        &self,
        load: CellLoad,
        outer: Outer,
        opts: &CellOptions,
    ) -> Result<Cell<L>, FiberError> {
        let solution = check_cell(solve_cell(&self.law, self.kernel, load, outer, opts)?)?;
        Ok(Cell {
            model: self.clone(),
            solution,
        })
    }

    /// The traction–contraction curve of the infinite sheet (one integration).
    ///
    /// # Errors
    /// As [`crate::problems::cell::traction_curve`].
    pub fn traction_curve(
        &self,
        contractions: &[f64],
        opts: &CellOptions,
    ) -> Result<Vec<Cell<L>>, FiberError> {
        traction_curve(&self.law, self.kernel, contractions, opts)?
            .into_iter()
            .map(|s| {
                Ok(Cell {
                    model: self.clone(),
                    solution: check_cell(s)?,
                })
            })
            .collect()
    }

    /// The contracting cell in `dim` dimensions (3D: the spherical cell).
    ///
    /// # Errors
    /// As [`crate::problems::cell::solve_cell_in`].
    pub fn cell_in(
        &self,
        dim: Dim,
        load: CellLoad,
        outer: Outer,
        opts: &CellOptions,
    ) -> Result<Cell<L>, FiberError> {
        let solution = check_cell(solve_cell_in(
            &self.law,
            self.kernel,
            dim,
            load,
            outer,
            opts,
        )?)?;
        Ok(Cell {
            model: self.clone(),
            solution,
        })
    }

    /// The traction–contraction curve of the infinite medium in `dim` dimensions.
    ///
    /// # Errors
    /// As [`crate::problems::cell::traction_curve_in`].
    pub fn traction_curve_in(
        &self,
        dim: Dim,
        contractions: &[f64],
        opts: &CellOptions,
    ) -> Result<Vec<Cell<L>>, FiberError> {
        traction_curve_in(&self.law, self.kernel, dim, contractions, opts)?
            .into_iter()
            .map(|s| {
                Ok(Cell {
                    model: self.clone(),
                    solution: check_cell(s)?,
                })
            })
            .collect()
    }

    /// Every closed-form limit in three dimensions (small strain, the spherical cell's far
    /// field, lock), and the collapse stretch of stretch thinning ([`Model::held_collapse`]).
    ///
    /// # Errors
    /// As [`crate::analytic::sphere_limits::limits`] and [`Model::held_collapse`].
    pub fn limits_sphere(&self) -> Result<SphereLimits, FiberError> {
        let mut l = crate::analytic::sphere_limits::limits(&self.law)?;
        not_nan(l.nu_c + l.e0_zz + l.n3 + l.fb_far, "the limits")?;
        if let Some(c) = self.held_collapse()? {
            l.held_collapse = Some(c.stretch);
            l.held_collapse_reduced = c.reduced;
        }
        Ok(l)
    }

    /// Every closed-form limit (small strain, far field, lock).
    ///
    /// # Errors
    /// As [`crate::analytic::limits::limits`].
    pub fn limits(&self) -> Result<Limits, FiberError> {
        let l = limits(&self.law)?;
        not_nan(l.nu_c + l.e0_zz + l.n, "the limits")?;
        Ok(l)
    }

    /// The small-stretch series to `order`.
    ///
    /// # Errors
    /// As [`crate::asymptotic::series::small_stretch_series`].
    pub fn series(&self, order: usize) -> Result<SmallStretchSeries, FiberError> {
        self.series_in(Dim::Two, order)
    }

    /// The small-stretch series to `order` in `dim` dimensions (3D: both lateral directions
    /// free, [`crate::asymptotic::series::small_stretch_series_sphere`]).
    ///
    /// # Errors
    /// As [`Model::series`].
    pub fn series_in(&self, dim: Dim, order: usize) -> Result<SmallStretchSeries, FiberError> {
        let s = match dim {
            Dim::Two => small_stretch_series(&self.law, self.kernel, order)?,
            Dim::Three => small_stretch_series_sphere(&self.law, self.kernel, order)?,
        };
        let finite = [&s.nu, &s.lambda_x, &s.rho, &s.e_zz]
            .iter()
            .all(|v| v.iter().all(|c| c.is_finite()));
        if !finite {
            // The coefficients grow like nu_c^(k+1): for a tiny eta they overflow a double.
            return Err(FiberError::OutOfRange {
                name: "order",
                range: "the orders whose coefficients stay finite (they grow like nu_c^(k+1) and overflow a double at this eta)",
                value: order as f64,
            });
        }
        Ok(s)
    }

    /// The far-field invariant curve of the cell (`n`, `h`).
    ///
    /// # Errors
    /// As [`crate::asymptotic::far_field::far_field_curve`].
    pub fn far_field(&self) -> Result<FarFieldCurve, FiberError> {
        let f = far_field_curve(&self.law, self.kernel)?;
        not_nan(f.n, "the far-field exponent n")?;
        not_nan(f.h, "the far-field curvature h")?;
        Ok(f)
    }

    /// The near-lock law of uniaxial stretch.
    ///
    /// # Errors
    /// As [`crate::asymptotic::near_lock::near_lock`].
    pub fn near_lock(&self) -> Result<NearLock, FiberError> {
        let n = near_lock(&self.law)?;
        not_nan(n.c + n.d, "the near-lock law")?;
        Ok(n)
    }

    /// Uniaxial stretch of the discrete network `net` with this model's law, non-affine, with
    /// the affine model's values (this model's kernel; `opts.kernel` is overridden) beside
    /// every step; `progress(done, total)` after each load step.
    ///
    /// ```
    /// use fibernet::network::{GenerateOptions, Geometry, NetworkUniaxialOptions, generate};
    /// use fibernet::{Model, PaperLaw, Stretch};
    /// let net = generate(&GenerateOptions::new(Geometry::Rect { width: 8.0, height: 8.0 }, 12.0, 1))?;
    /// let model = Model::new(PaperLaw::new(0.05, 0.3)?)?;
    /// let sweep = model.network_uniaxial(&net, &NetworkUniaxialOptions::new(Stretch::Reduced(0.3), 2), |_, _| {})?;
    /// assert_eq!(sweep.steps.len(), 2);
    /// # Ok::<(), fibernet::FiberError>(())
    /// ```
    ///
    /// # Errors
    /// As [`crate::network::network_uniaxial`].
    pub fn network_uniaxial(
        &self,
        net: &Network,
        opts: &NetworkUniaxialOptions,
        progress: impl FnMut(usize, usize),
    ) -> Result<NetworkSweep, FiberError> {
        let opts = NetworkUniaxialOptions {
            kernel: self.kernel,
            ..*opts
        };
        network_uniaxial(net, &self.law, &opts, progress)
    }

    /// The contracting cell in the annulus network `net` (groups `inner`, `outer`) with this
    /// model's law, beside the continuum disc of this model's kernel (`opts.kernel` is
    /// overridden); `progress(done, total)` after each load step.
    ///
    /// ```
    /// use fibernet::network::{GenerateOptions, Geometry, NetworkCellOptions, generate};
    /// use fibernet::{Model, PaperLaw};
    /// let net = generate(&GenerateOptions::new(Geometry::Annulus { inner: 2.0, outer: 12.0 }, 12.0, 1))?;
    /// let model = Model::new(PaperLaw::new(0.05, 0.3)?)?;
    /// let mut opts = NetworkCellOptions::new(0.1, 2);
    /// opts.bins = 4;
    /// let cell = model.network_cell(&net, &opts, |_, _| {})?;
    /// assert!(cell.profile.u[0] > cell.profile.u[3]);
    /// # Ok::<(), fibernet::FiberError>(())
    /// ```
    ///
    /// # Errors
    /// As [`crate::network::network_cell`].
    pub fn network_cell(
        &self,
        net: &Network,
        opts: &NetworkCellOptions,
        progress: impl FnMut(usize, usize),
    ) -> Result<NetworkCell, FiberError> {
        let opts = NetworkCellOptions {
            kernel: self.kernel,
            ..*opts
        };
        network_cell(net, &self.law, &opts, progress)
    }
}

impl<L: FiberLaw + Clone + Sync> Model<L> {
    /// [`Model::network_uniaxial`] over networks generated from `generation` with each of
    /// `seeds`, in parallel across seeds (rayon's current pool); per-seed results and their
    /// mean and standard error; `progress(seeds done, seeds)`.
    ///
    /// # Errors
    /// As [`crate::network::uniaxial_ensemble`].
    pub fn network_uniaxial_ensemble(
        &self,
        generation: &GenerateOptions,
        seeds: &[u64],
        opts: &NetworkUniaxialOptions,
        progress: impl Fn(usize, usize) + Sync,
    ) -> Result<Ensemble<NetworkSweep>, FiberError> {
        let opts = NetworkUniaxialOptions {
            kernel: self.kernel,
            ..*opts
        };
        uniaxial_ensemble(generation, seeds, &self.law, &opts, progress)
    }

    /// [`Model::network_cell`] over networks generated from `generation` with each of `seeds`,
    /// in parallel across seeds; per-seed results and their mean and standard error.
    ///
    /// # Errors
    /// As [`crate::network::cell_ensemble`].
    pub fn network_cell_ensemble(
        &self,
        generation: &GenerateOptions,
        seeds: &[u64],
        opts: &NetworkCellOptions,
        progress: impl Fn(usize, usize) + Sync,
    ) -> Result<Ensemble<NetworkCell>, FiberError> {
        let opts = NetworkCellOptions {
            kernel: self.kernel,
            ..*opts
        };
        cell_ensemble(generation, seeds, &self.law, &opts, progress)
    }
}

fn check_point(p: UniaxialPoint) -> Result<UniaxialPoint, FiberError> {
    not_nan(p.ln_lambda_x, "the lateral stretch")?;
    not_nan(p.ln_sigma_zz, "the axial stress")?;
    not_nan(p.nu, "the Poisson ratio")?;
    not_nan(p.fb, "the buckled fraction")?;
    not_nan(p.dln_lambda_x, "the path tangent")?;
    Ok(p)
}

/// The strain scale of a 3D sweep: `max_strain`, else the lock strain.
fn sweep_scale<L: FiberLaw>(opts: &SweepOptions, law: &L) -> Result<f64, FiberError> {
    match (opts.max_strain, law.lock_strain()) {
        (Some(s), _) => Ok(s),
        (None, Some(es)) => Ok(es),
        (None, None) => Err(FiberError::OutOfRange {
            name: "max_strain",
            range: "(0, inf) (required for a law without a lock)",
            value: f64::NAN,
        }),
    }
}

fn held_dim(dim: Dim) -> Result<(), FiberError> {
    match dim {
        Dim::Three => Ok(()),
        Dim::Two => Err(FiberError::Unsupported {
            what: "a held lateral direction in two dimensions (holding the only lateral direction is extension: `fibernet extension --dim 2`)",
        }),
    }
}

fn check_held(p: HeldPoint) -> Result<HeldPoint, FiberError> {
    not_nan(p.sigma_yy + p.dsigma_yy, "the holding stress")?;
    Ok(HeldPoint {
        point: check_point(p.point)?,
        ..p
    })
}

fn check_cell(s: CellSolution) -> Result<CellSolution, FiberError> {
    let b = &s.boundary;
    not_nan(b.er + b.ep, "the cell boundary strains")?;
    not_nan(b.sigma_rr + b.sigma_pp, "the cell boundary stresses")?;
    not_nan(s.fields.u.iter().sum(), "the cell fields")?;
    Ok(s)
}
