//! `Model(law, kernel)`, the façade, and `Cell`, a solved cell problem that knows its model.

use crate::arrays::{array, broadcast, float, matrices, opt, out};
use crate::errors::{IntoPy, argument, detached};
use crate::laws::{extract_law, law_object, paper_family, py_float, saenopy_repr};
use crate::records::{
    CellCurve, CellFields, CellPoint, CurvePoint, FarFieldCurve, HeldPoint, Limits, NearLock,
    RheometerPoint, SmallStretchSeries, SphereCellCurve, SphereCellFields, SphereLimits,
    StressState, UniaxialPoint,
};
use fibernet::network::{GenerateOptions, Geometry, NetworkCellOptions, NetworkUniaxialOptions};
use fibernet::{
    AnyLaw, CellLoad, CellOptions, Dim, Kernel, Law, Model, Outer, PaperLaw, Rheometer, Stretch,
    SweepOptions,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// The kernel named `name`.
pub fn parse_kernel(name: &str) -> PyResult<Kernel> {
    match name {
        "virial" => Ok(Kernel::Virial),
        "unit" => Ok(Kernel::Unit),
        other => Err(argument(format!(
            "invalid value '{other}' for 'kernel' [possible values: virial, unit]"
        ))),
    }
}

/// The name of `kernel`.
pub fn kernel_name(kernel: Kernel) -> &'static str {
    match kernel {
        Kernel::Virial => "virial",
        Kernel::Unit => "unit",
    }
}

/// The dimension `dim` (2: fiber directions on the circle; 3: on the sphere).
pub fn parse_dim(dim: u32) -> PyResult<Dim> {
    match dim {
        2 => Ok(Dim::Two),
        3 => Ok(Dim::Three),
        other => Err(argument(format!(
            "invalid value '{other}' for 'dim' [possible values: 2, 3]"
        ))),
    }
}

/// Whether the lateral direction `y` is held (`"held"`) or free (`"free"`).
fn parse_lateral(lateral: &str) -> PyResult<bool> {
    match lateral {
        "free" => Ok(false),
        "held" => Ok(true),
        other => Err(argument(format!(
            "invalid value '{other}' for 'lateral' [possible values: free, held]"
        ))),
    }
}

/// A fiber law and a stress kernel: the whole affine model of one network.
///
/// Under `F` a fiber of direction `n` is strained by `e = |F n| - 1` and carries `T(e)`; the
/// stress is the orientation average `Sigma = (1/pi) int T(e) m m / |m|^p da`, `m = F n(a)`,
/// with `p = 1` for `kernel="virial"` (the printed virial form, the default) or `p = 2` for
/// `kernel="unit"` (which reproduces the paper's quoted cell values). Every problem of the model
/// is a method; loops over arrays run in Rust without the GIL.
#[pyclass(name = "Model", module = "fibernet", frozen, eq)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PyModel {
    /// The model.
    pub inner: Model<AnyLaw>,
}

/// The cell's load and options, kept to rebuild it when unpickled.
#[derive(Debug, Clone, Copy)]
struct CellArgs {
    load: CellLoad,
    outer: Outer,
    opts: CellOptions,
    dim: Dim,
}

#[pymethods]
impl PyModel {
    #[new]
    #[pyo3(signature = (law, kernel = "virial"))]
    fn new(law: &Bound<'_, PyAny>, kernel: &str) -> PyResult<Self> {
        let law = extract_law(law)?;
        let kernel = parse_kernel(kernel)?;
        Ok(Self {
            inner: Model::new(law).py()?.with_kernel(kernel),
        })
    }

    /// The fiber law.
    #[getter]
    fn law(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        law_object(py, *self.inner.law())
    }

    /// The stress kernel, `"virial"` or `"unit"`.
    #[getter]
    fn kernel(&self) -> &'static str {
        kernel_name(self.inner.kernel())
    }

    /// Principal stresses `(Sigma_11, Sigma_22)` of `F = diag(l1, l2)` (numbers or arrays,
    /// broadcast together), in units of `rho0 c0`.
    fn stress(
        &self,
        py: Python<'_>,
        l1: &Bound<'_, PyAny>,
        l2: &Bound<'_, PyAny>,
    ) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let b = broadcast(&[("l1", l1), ("l2", l2)])?;
        let m = self.inner;
        let (c1, c2) = (&b.columns[0], &b.columns[1]);
        let s = detached(py, || {
            c1.iter()
                .zip(c2)
                .map(|(&a, &b)| m.stress(a, b))
                .collect::<Result<Vec<_>, _>>()
        })?;
        Ok((
            out(py, &b.shape, s.iter().map(|s| s.s11).collect())?,
            out(py, &b.shape, s.iter().map(|s| s.s22).collect())?,
        ))
    }

    /// Uniaxial stretch with traction-free sides: the lateral stretch `lx` solves
    /// `Sigma_xx(lz, lx) = 0` at the axial stretch `lz`, given as exactly one of
    /// `stretch=lz` in `(1, 1 + eps*)`, `reduced=X = (lz - 1)/eps*` in `(0, 1)` (needs a lock) or
    /// `strain=lz - 1 > 0`. A number gives a `UniaxialPoint` of floats, an array a
    /// `UniaxialPoint` of arrays of its shape (each point solved on its own). `dim=3`: fiber
    /// directions on the sphere, both lateral stretches free and equal (`lx = ly` from
    /// `sigma_xx = 0`), `s` then `S3 = <P2(cos theta)>` and `rho/rho0 = 1/(lz lx^2)`, as
    /// `fibernet uniaxial --dim 3`. `lateral="held"` (3D): stretch thinning, `y` held at stretch
    /// 1 and `x` free, as `--lateral held`; it returns a `HeldPoint` (the same keys and
    /// `lambda_y`, `sigma_yy`, `dsigma_yy`).
    #[pyo3(signature = (stretch = None, reduced = None, strain = None, dim = 2, lateral = "free"))]
    fn uniaxial(
        &self,
        py: Python<'_>,
        stretch: Option<&Bound<'_, PyAny>>,
        reduced: Option<&Bound<'_, PyAny>>,
        strain: Option<&Bound<'_, PyAny>>,
        dim: u32,
        lateral: &str,
    ) -> PyResult<Py<PyAny>> {
        let dim = parse_dim(dim)?;
        let held = parse_lateral(lateral)?;
        let (name, obj, make): (&str, _, fn(f64) -> Stretch) = match (stretch, reduced, strain) {
            (Some(o), None, None) => ("stretch", o, Stretch::Axial),
            (None, Some(o), None) => ("reduced", o, Stretch::Reduced),
            (None, None, Some(o)) => ("strain", o, Stretch::Strain),
            _ => {
                return Err(argument(
                    "uniaxial takes exactly one of stretch=, reduced=, strain=",
                ));
            }
        };
        let b = broadcast(&[(name, obj)])?;
        let m = self.inner;
        let col = &b.columns[0];
        if held {
            let pts = detached(py, || {
                col.iter()
                    .map(|&x| m.uniaxial_held(dim, make(x)))
                    .collect::<Result<Vec<_>, _>>()
            })?;
            return Ok(match &b.shape {
                None => Py::new(py, HeldPoint::of(py, &pts[0]))?.into_any(),
                Some(s) => Py::new(py, HeldPoint::of_many(py, s, &pts)?)?.into_any(),
            });
        }
        let pts = detached(py, || {
            col.iter()
                .map(|&x| m.uniaxial_in(dim, make(x)))
                .collect::<Result<Vec<_>, _>>()
        })?;
        Ok(match &b.shape {
            None => Py::new(py, UniaxialPoint::of(py, &pts[0]))?.into_any(),
            Some(s) => Py::new(py, UniaxialPoint::of_many(py, s, &pts)?)?.into_any(),
        })
    }

    /// The stress of the deformation gradient `F` (a 2 x 2 or 3 x 3 matrix, nested sequence or
    /// array; or a stack of shape `(..., n, n)`, each solved on its own), as `fibernet stress
    /// --deformation .. --json`: the dimension is the matrix size. The energy density
    /// `W = <U(|F n| - 1)>` over directions on the circle or sphere depends on `F` through the
    /// principal stretches only (eigenvalues of `F^T F`); `P = dW/dF`, `sigma = (1/J) P F^T`.
    /// Returns a `StressState`.
    fn stress_state(&self, py: Python<'_>, f: &Bound<'_, PyAny>) -> PyResult<StressState> {
        let (batch, n, fs) = matrices("F", f)?;
        let m = self.inner;
        let st = detached(py, || {
            fs.iter()
                .map(|f| m.stress_state(f))
                .collect::<Result<Vec<_>, _>>()
        })?;
        StressState::of_many(py, &batch, n, &st)
    }

    /// The tangent of the first Piola stress at `F` (as for `stress_state`: an `n x n` matrix or
    /// a stack of shape `(..., n, n)`), as `fibernet stress --tangent --json`'s `tangent`: an
    /// array of shape `(..., n, n, n, n)` with `A[..., i, J, k, L] = dP_iJ/dF_kL` (the Hessian
    /// of `W` for the virial kernel), from dual numbers on the principal strains.
    fn piola_tangent(&self, py: Python<'_>, f: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let (batch, n, fs) = matrices("F", f)?;
        let m = self.inner;
        let ts = detached(py, || {
            fs.iter()
                .map(|f| m.piola_tangent(f))
                .collect::<Result<Vec<_>, _>>()
        })?;
        let shape: Vec<usize> = batch.iter().copied().chain([n; 4]).collect();
        let flat = ts
            .iter()
            .flat_map(|t| t.iter().flatten().flatten().flatten().copied())
            .collect();
        array(py, &shape, flat)
    }

    /// Simple shear `F = I + gamma e_x e_y` at `gamma` (a number or an array) in `dim`
    /// dimensions, as `fibernet shear --gamma G --json`: `W`, `dW/dgamma = P_xy`, the Cauchy
    /// and Piola stresses, the principal stretches, `fb`. Returns a `RheometerPoint`.
    #[pyo3(signature = (gamma, dim = 2))]
    fn shear(
        &self,
        py: Python<'_>,
        gamma: &Bound<'_, PyAny>,
        dim: u32,
    ) -> PyResult<RheometerPoint> {
        self.rheometer(py, Rheometer::Shear, gamma, dim)
    }

    /// Extension `F = diag(gamma, 1, 1)` (2D: `diag(gamma, 1)`) at `gamma > 0` (a number or an
    /// array), as `fibernet extension --gamma G --json`; `dW/dgamma = P_xx`. Returns a
    /// `RheometerPoint`.
    #[pyo3(signature = (gamma, dim = 2))]
    fn extension(
        &self,
        py: Python<'_>,
        gamma: &Bound<'_, PyAny>,
        dim: u32,
    ) -> PyResult<RheometerPoint> {
        self.rheometer(py, Rheometer::Extension, gamma, dim)
    }

    /// Uniaxial stretch of the discrete `network` (groups `bottom`/`top`), non-affine, as
    /// `fibernet network uniaxial`: `steps` equal load steps up to `max_reduced` (default 0.9,
    /// needs a lock) or `max_stretch`, Newton to `1e-10` of the largest tension at each. Returns
    /// a dict: `steps` (a list of per-step dicts with the command line's JSON keys, `affine`
    /// holding the affine model's values at the same stretch with this model's kernel), every
    /// numeric step key as a float64 column (`lambda_x`, `k`, `nu`, `s`, `rho`, `fb`,
    /// `grip_force`, `energy`, `gamma`, `iterations`, `residual`, ...), `affine` as a dict of
    /// columns, and `grip_distance`, `width`, `rho0`, `removed_nodes`. With `positions=True`
    /// each step dict also holds `positions`, the `(n, 2)` node positions (the network's node
    /// order; nodes left out of the solve follow the fitted affine map).
    #[pyo3(signature = (network, max_reduced = None, max_stretch = None, steps = 20, bins = 18, positions = false))]
    #[allow(clippy::too_many_arguments)]
    fn network_uniaxial<'py>(
        &self,
        py: Python<'py>,
        network: &crate::network::PyNetwork,
        max_reduced: Option<f64>,
        max_stretch: Option<f64>,
        steps: usize,
        bins: usize,
        positions: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let max = self.max_load(max_reduced, max_stretch)?;
        let model = self.network_model()?;
        crate::network::network_uniaxial(py, model, network, max, steps, bins, positions)
    }

    /// `Model.network_uniaxial` over `seeds` networks generated as `generate(geometry="rect",
    /// width, height, z, seed=s)` for `s = seed, ..., seed + seeds - 1`, run in parallel across
    /// seeds (`threads`, default one per core), as `fibernet network uniaxial --seeds N --json`.
    /// Returns a dict with the command line's keys: `steps` (every number as `{"mean", "sem"}`,
    /// the standard error of the mean), `seeds`, `per_seed` (`{"seed", "steps"}` per run); and
    /// `mean` and `sem`, each `{"steps": {key: float64 column over the steps, "affine": {...}}}`.
    /// The results depend on the seeds only, not on `threads`.
    #[pyo3(signature = (seeds = 4, seed = 1, width = 70.0, height = 70.0, z = 12.0, max_reduced = None, max_stretch = None, steps = 20, bins = 18, threads = None))]
    #[allow(clippy::too_many_arguments)]
    fn network_uniaxial_ensemble<'py>(
        &self,
        py: Python<'py>,
        seeds: usize,
        seed: u64,
        width: f64,
        height: f64,
        z: f64,
        max_reduced: Option<f64>,
        max_stretch: Option<f64>,
        steps: usize,
        bins: usize,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let max = self.max_load(max_reduced, max_stretch)?;
        let model = self.network_model()?;
        let mut opts = NetworkUniaxialOptions::new(max, steps);
        opts.bins = bins;
        let spec = crate::network::EnsembleSpec {
            generation: GenerateOptions::new(Geometry::Rect { width, height }, z, seed),
            seeds,
            threads,
        };
        crate::network::network_uniaxial_ensemble(py, model, &spec, &opts)
    }

    /// `Model.network_cell` over `seeds` annuli generated as `generate(geometry="annulus",
    /// inner, outer, z, seed=s)` for `s = seed, ..., seed + seeds - 1` (the cell radius is
    /// `inner`), in parallel across seeds, as `fibernet network cell --seeds N --json`. Returns
    /// a dict with the command line's keys (`profile`, `continuum`, `steps` with every number as
    /// `{"mean", "sem"}`, `seeds`, `per_seed`) and `mean` and `sem`, each
    /// `{"profile": {key: float64 array over the bins}, "continuum": {...}, "steps": {...}}`.
    #[pyo3(signature = (contraction, seeds = 4, seed = 1, inner = 2.0, outer = 110.0, z = 12.0, steps = 10, bins = 12, threads = None))]
    #[allow(clippy::too_many_arguments)]
    fn network_cell_ensemble<'py>(
        &self,
        py: Python<'py>,
        contraction: f64,
        seeds: usize,
        seed: u64,
        inner: f64,
        outer: f64,
        z: f64,
        steps: usize,
        bins: usize,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let model = self.network_model()?;
        let mut opts = NetworkCellOptions::new(contraction, steps);
        opts.bins = bins;
        opts.radius = Some(inner);
        let spec = crate::network::EnsembleSpec {
            generation: GenerateOptions::new(Geometry::Annulus { inner, outer }, z, seed),
            seeds,
            threads,
        };
        crate::network::network_cell_ensemble(py, model, &spec, &opts)
    }

    /// The contracting cell in the discrete annulus `network` (groups `inner`/`outer`), as
    /// `fibernet network cell --network FILE --json`: `steps` equal load steps of the inner
    /// rim's nodes to `(1 - contraction) X` (outer rim fixed), Newton to `1e-10` of the largest
    /// tension at each. Returns a dict with the command line's keys: `profile` and `continuum`
    /// (dicts of float64 arrays over `bins` annular bins: `r`, `u`, `k`, `s`, `rho`, `fb`,
    /// `gamma`, ...; the continuum is the bounded disc of this model at the rims' attachment
    /// radii), `steps` (per-step dicts: `squeezed` fibers below strain -0.9, the solver report,
    /// `positions` as `(n, 2)` arrays with `positions=True`), `cell_radius`, `outer`, ...
    /// `radius` is the nominal inner radius (default: fitted to the inner rim's nodes).
    #[pyo3(signature = (network, contraction, steps = 10, bins = 12, radius = None, positions = false))]
    #[allow(clippy::too_many_arguments)]
    fn network_cell<'py>(
        &self,
        py: Python<'py>,
        network: &crate::network::PyNetwork,
        contraction: f64,
        steps: usize,
        bins: usize,
        radius: Option<f64>,
        positions: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let model = self.network_model()?;
        crate::network::network_cell(
            py,
            model,
            network,
            contraction,
            steps,
            bins,
            radius,
            positions,
        )
    }

    /// A uniaxial sweep of `n` points from small stretch to the lock, as `fibernet uniaxial
    /// --sweep n`: `lz - 1 = scale X_i`, `X_i = sin^2(pi (i - 1/2)/(2 n))` (denser near both
    /// ends), `scale = max_strain` or `eps*`. Each point continues from the previous one. Returns a
    /// `UniaxialPoint` of 1-d arrays of length `n`. `dim=3` and `lateral="held"` as in
    /// `uniaxial` (held: a `HeldPoint` of arrays; with the virial kernel and no `max_strain`
    /// the sweep ends at the collapse stretch `held_collapse()`, where `lambda_x` reaches 0).
    #[pyo3(signature = (n = 100, max_strain = None, dim = 2, lateral = "free"))]
    fn sweep(
        &self,
        py: Python<'_>,
        n: usize,
        max_strain: Option<f64>,
        dim: u32,
        lateral: &str,
    ) -> PyResult<Py<PyAny>> {
        let dim = parse_dim(dim)?;
        let held = parse_lateral(lateral)?;
        let m = self.inner;
        // Held with the virial kernel and no max_strain: the library ends the sweep at the
        // collapse stretch, as the command line does.
        let to_collapse = held && max_strain.is_none() && m.kernel() == Kernel::Virial;
        if !to_collapse && max_strain.is_none() && m.law().eps_star().is_infinite() {
            // The command line's own check (its message), before the library's.
            return Err(argument(
                "--sweep needs a finite --eps-star or a --max-strain (a number > 0)",
            ));
        }
        let opts = SweepOptions {
            points: n,
            max_strain: if to_collapse {
                None
            } else {
                max_strain.or(Some(m.law().eps_star()))
            },
        };
        if held {
            let pts = detached(py, || m.sweep_held(dim, &opts))?;
            return Ok(Py::new(py, HeldPoint::of_many(py, &[pts.len()], &pts)?)?.into_any());
        }
        let pts = detached(py, || m.sweep_in(dim, &opts))?;
        Ok(Py::new(py, UniaxialPoint::of_many(py, &[pts.len()], &pts)?)?.into_any())
    }

    /// The collapse stretch of 3D stretch thinning (`lateral="held"`), as the error of `fibernet
    /// uniaxial --dim 3 --lateral held` beyond it names: a dict `{"stretch", "strain",
    /// "reduced"}` (`reduced` `None` without a lock), or `None` for the unit kernel (no
    /// collapse).
    fn held_collapse(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let m = self.inner;
        let c = detached(py, || m.held_collapse())?;
        Ok(match c {
            None => py.None(),
            Some(c) => {
                let d = PyDict::new(py);
                d.set_item("stretch", c.stretch)?;
                d.set_item("strain", c.strain)?;
                d.set_item("reduced", c.reduced)?;
                d.into_any().unbind()
            }
        })
    }

    /// The contracting cell of radius `Rc` in a sheet: the radial map `r(R)` solves
    /// eq:cell_ode, `d(R Sigma_rr)/dR = Sigma_pp` in reference coordinates, with
    /// `r(Rc) = Rc - uc` (`contraction=uc/Rc` in `(0, 1)`) or `Sigma_rr(Rc) = T`
    /// (`traction=T > 0`), and `r -> R` far out (`outer=None`, the infinite sheet, where
    /// `u ~ -A R^-n`) or `r(R_out) = R_out` (`outer=R_out/Rc > 1`). Fields are sampled at
    /// `points` radii log-spaced over `[1, r_max]` (`r_max` defaults to 100, or `outer`);
    /// `far_start` is where the inward integration starts (`R/Rc`, infinite sheet). Defaults are
    /// those of `fibernet cell`. `dim=3`: a spherical cell in an infinite medium (`u ~ -A
    /// R^-n3`) or a bounded sphere, as `fibernet cell --dim 3` (keys `s3_c` and fields
    /// `SphereCellFields` with `s3`; `far_start` is then the farthest start, the solver starting
    /// closer where the linear strain is already `1e-6`).
    #[pyo3(signature = (contraction = None, traction = None, outer = None, points = 50, r_max = None, far_start = 1e5, rtol = 1e-13, dim = 2))]
    #[allow(clippy::too_many_arguments)]
    fn cell(
        slf: &Bound<'_, Self>,
        contraction: Option<f64>,
        traction: Option<f64>,
        outer: Option<f64>,
        points: usize,
        r_max: Option<f64>,
        far_start: f64,
        rtol: f64,
        dim: u32,
    ) -> PyResult<PyCell> {
        let dim = parse_dim(dim)?;
        let load = match (contraction, traction) {
            (Some(u), None) => CellLoad::Contraction(u),
            (None, Some(t)) => CellLoad::Traction(t),
            _ => {
                return Err(argument(
                    "cell takes exactly one of contraction=, traction=",
                ));
            }
        };
        // The command line's checks, with its messages.
        let r_max = r_max.unwrap_or(outer.unwrap_or(100.0));
        if let Some(r) = outer
            && r_max > r
        {
            return Err(argument(format!(
                "--r-max must be in [1, --outer = {r}], got {r_max}"
            )));
        }
        if outer.is_none() && r_max * 10.0 > far_start {
            return Err(argument(format!(
                "--r-max must be below --far-start/10 = {}, got {r_max}",
                far_start / 10.0
            )));
        }
        let args = CellArgs {
            load,
            outer: outer.map_or(Outer::Infinite, Outer::Fixed),
            opts: CellOptions {
                far_start,
                points,
                r_max,
                rtol,
            },
            dim,
        };
        solve_cell(slf, args)
    }

    /// The traction–contraction curve of the infinite sheet: the boundary values for every
    /// contraction `uc/Rc` in `contractions` (a number or an array), from one integration of the
    /// far-field trajectory (each value equals `cell(contraction=u)`'s). Returns a `CellCurve`;
    /// with `dim=3` the spherical cell in the infinite medium, a `SphereCellCurve` (`s3_c` for
    /// `s_c`), as `fibernet cell --dim 3 --curve N`.
    #[pyo3(signature = (contractions, far_start = 1e5, rtol = 1e-13, dim = 2))]
    fn traction_curve(
        &self,
        py: Python<'_>,
        contractions: &Bound<'_, PyAny>,
        far_start: f64,
        rtol: f64,
        dim: u32,
    ) -> PyResult<Py<PyAny>> {
        let dim = parse_dim(dim)?;
        let b = broadcast(&[("contractions", contractions)])?;
        let m = self.inner;
        let opts = CellOptions {
            far_start,
            rtol,
            ..CellOptions::default()
        };
        let us = &b.columns[0];
        let pts: Vec<CurvePoint> = detached(py, || {
            Ok(m.traction_curve_in(dim, us, &opts)?
                .iter()
                .map(|c| CurvePoint::of(c))
                .collect())
        })?;
        Ok(match (dim, &b.shape, pts.as_slice()) {
            // One number: floats (`None` where the far field has no exponent).
            (Dim::Two, None, [p]) => Py::new(py, CellCurve::of(py, p))?.into_any(),
            (Dim::Three, None, [p]) => Py::new(py, SphereCellCurve::of(py, p))?.into_any(),
            (Dim::Two, shape, _) => {
                let shape = shape.clone().unwrap_or_default();
                Py::new(py, CellCurve::of_many(py, &shape, &pts)?)?.into_any()
            }
            (Dim::Three, shape, _) => {
                let shape = shape.clone().unwrap_or_default();
                Py::new(py, SphereCellCurve::of_many(py, &shape, &pts)?)?.into_any()
            }
        })
    }

    /// Every closed-form limit of the law (small strain, far field, lock): a `Limits`; with
    /// `dim=3` a `SphereLimits` (3D uniaxial small strain, the spherical cell's `n3`, the 3D
    /// lock), as `fibernet limits --dim 3`.
    #[pyo3(signature = (dim = 2))]
    fn limits(&self, py: Python<'_>, dim: u32) -> PyResult<Py<PyAny>> {
        let m = self.inner;
        Ok(match parse_dim(dim)? {
            Dim::Two => {
                let l = detached(py, || m.limits())?;
                Py::new(py, Limits::of(py, &l))?.into_any()
            }
            Dim::Three => {
                let l = detached(py, || m.limits_sphere())?;
                Py::new(py, SphereLimits::of(py, &l))?.into_any()
            }
        })
    }

    /// The small-stretch series of `nu`, `lambda_x`, `rho/rho0` and `E_zz` about `lz = 1` to
    /// `order` (1..24), by Newton's method on truncated Taylor series; `dim=3`: 3D uniaxial
    /// stretch with both lateral directions free (`fibernet series --dim 3`).
    #[pyo3(signature = (order = 6, dim = 2))]
    fn series(&self, py: Python<'_>, order: usize, dim: u32) -> PyResult<SmallStretchSeries> {
        let dim = parse_dim(dim)?;
        let m = self.inner;
        let s = detached(py, || m.series_in(dim, order))?;
        Ok(SmallStretchSeries::of(py, &s))
    }

    /// The far-field invariant curve of the cell: `n(eta)`, the curvature `h`, `G(0)`.
    fn far_field(&self, py: Python<'_>) -> PyResult<FarFieldCurve> {
        let m = self.inner;
        let f = detached(py, || m.far_field())?;
        Ok(FarFieldCurve::of(py, &f))
    }

    /// The near-lock law `ln lx = -C delta^(-1/2) + D` of uniaxial stretch (needs a lock).
    fn near_lock(&self, py: Python<'_>) -> PyResult<NearLock> {
        let m = self.inner;
        let n = detached(py, || m.near_lock())?;
        Ok(NearLock::of(py, &n))
    }

    /// The derivation `topic` (one of `fibernet.topics()`) as a Markdown document with LaTeX,
    /// evaluated at this model's law and kernel and ending with a cross-check against the
    /// numerics (as `fibernet derive TOPIC`). `LinearLaw` is derived as
    /// `PaperLaw.material_linear()`.
    fn derive(&self, py: Python<'_>, topic: &str) -> PyResult<String> {
        let names: Vec<&str> = fibernet::report::derive::topics().map(|t| t.name).collect();
        if !names.contains(&topic) {
            return Err(argument(format!(
                "TOPIC must be one of {}, got {topic}",
                names.join(", ")
            )));
        }
        let law = match paper_family(*self.inner.law())? {
            Law::Paper(l) => l,
            Law::Linear(_) => PaperLaw::material_linear(),
        };
        let kernel = self.inner.kernel();
        let topic = topic.to_string();
        detached(py, move || {
            fibernet::report::derive::derive(&topic, &law, kernel)
        })
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, pyo3::types::PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let m = slf.get();
        let args: Vec<Py<PyAny>> = vec![
            m.law(py)?,
            pyo3::types::PyString::new(py, m.kernel())
                .into_any()
                .unbind(),
        ];
        Ok((slf.get_type(), PyTuple::new(py, args)?))
    }

    fn __repr__(&self) -> String {
        let law = match self.inner.law() {
            AnyLaw::Paper(l) => format!(
                "PaperLaw(eta={}, eps_star={})",
                py_float(l.eta()),
                py_float(l.eps_star())
            ),
            AnyLaw::Linear(_) => "LinearLaw()".into(),
            AnyLaw::Saenopy(l) => saenopy_repr(l),
        };
        format!("Model({law}, kernel='{}')", self.kernel())
    }
}

impl PyModel {
    /// The paper-family model of the network commands (its law and kernel).
    fn network_model(&self) -> PyResult<Model> {
        Ok(Model::new(paper_family(*self.inner.law())?)
            .py()?
            .with_kernel(self.inner.kernel()))
    }

    /// The largest load of a network sweep, as `--max-reduced`/`--max-stretch` give it (default
    /// reduced 0.9, which needs a lock).
    fn max_load(&self, max_reduced: Option<f64>, max_stretch: Option<f64>) -> PyResult<Stretch> {
        match (
            max_stretch,
            max_reduced,
            self.inner.law().eps_star().is_finite(),
        ) {
            (Some(_), Some(_), _) => Err(argument(
                "the argument '--max-reduced <MAX_REDUCED>' cannot be used with '--max-stretch <MAX_STRETCH>'",
            )),
            (Some(l), None, _) => Ok(Stretch::Axial(l)),
            (None, Some(x), _) => Ok(Stretch::Reduced(x)),
            (None, None, true) => Ok(Stretch::Reduced(0.9)),
            (None, None, false) => Err(argument(
                "--max-stretch is required for a law without a lock (a number > 1)",
            )),
        }
    }

    /// `shear` and `extension`.
    fn rheometer(
        &self,
        py: Python<'_>,
        kind: Rheometer,
        gamma: &Bound<'_, PyAny>,
        dim: u32,
    ) -> PyResult<RheometerPoint> {
        let dim = parse_dim(dim)?;
        let b = broadcast(&[("gamma", gamma)])?;
        let m = self.inner;
        let col = &b.columns[0];
        let pts = detached(py, || {
            col.iter()
                .map(|&g| m.rheometer(dim, kind, g))
                .collect::<Result<Vec<_>, _>>()
        })?;
        RheometerPoint::of_many(py, b.shape.as_deref().unwrap_or(&[]), dim.n(), &pts)
    }
}

fn solve_cell(model: &Bound<'_, PyModel>, args: CellArgs) -> PyResult<PyCell> {
    let py = model.py();
    let m = model.get().inner;
    let cell = detached(py, || {
        m.cell_in(args.dim, args.load, args.outer, &args.opts)
    })?;
    let n = cell.fields.r.len();
    let fields = fields_record(py, args.dim, &Some(vec![n]), &cell.fields)?;
    let boundary = Py::new(py, CellPoint::of(py, &cell.boundary))?;
    Ok(PyCell {
        cell,
        model: model.clone().unbind(),
        args,
        fields,
        boundary,
    })
}

/// The fields record of a cell of `dim` (`CellFields` or `SphereCellFields`).
fn fields_record(
    py: Python<'_>,
    dim: Dim,
    shape: &Option<Vec<usize>>,
    f: &fibernet::CellFields,
) -> PyResult<Py<PyAny>> {
    Ok(match dim {
        Dim::Two => Py::new(py, CellFields::of(py, shape, f)?)?.into_any(),
        Dim::Three => Py::new(py, SphereCellFields::of(py, shape, f)?)?.into_any(),
    })
}

/// Rebuild a pickled `Cell` by solving it again (the solve is deterministic, so the result is
/// the same to the last bit).
#[pyfunction]
#[pyo3(signature = (model, contraction, traction, outer, points, r_max, far_start, rtol, dim = 2))]
#[allow(clippy::too_many_arguments)]
pub fn _rebuild_cell(
    model: &Bound<'_, PyModel>,
    contraction: Option<f64>,
    traction: Option<f64>,
    outer: Option<f64>,
    points: usize,
    r_max: f64,
    far_start: f64,
    rtol: f64,
    dim: u32,
) -> PyResult<PyCell> {
    let load = match (contraction, traction) {
        (Some(u), _) => CellLoad::Contraction(u),
        (None, Some(t)) => CellLoad::Traction(t),
        _ => return Err(argument("a pickled Cell needs a contraction or a traction")),
    };
    solve_cell(
        model,
        CellArgs {
            load,
            outer: outer.map_or(Outer::Infinite, Outer::Fixed),
            opts: CellOptions {
                far_start,
                points,
                r_max,
                rtol,
            },
            dim: parse_dim(dim)?,
        },
    )
}

/// A solved cell problem (from `Model.cell`): the boundary values, the far-field exponent and
/// amplitude (infinite sheet), the fields at the requested samples, and `fields_at(radii)` for
/// any other radii. Keys as `fibernet cell --json`. Pickles by its model and load (unpickling
/// solves it again).
#[pyclass(name = "Cell", module = "fibernet", frozen)]
pub struct PyCell {
    cell: fibernet::Cell<AnyLaw>,
    model: Py<PyModel>,
    args: CellArgs,
    fields: Py<PyAny>,
    boundary: Py<CellPoint>,
}

/// The keys of a cell in `dim` (as `fibernet cell --json`; `s3_c` in 3D).
fn cell_keys(dim: Dim) -> [&'static str; 11] {
    [
        "n",
        "lambda_r_c",
        "lambda_phi_c",
        "k_c",
        if dim == Dim::Three { "s3_c" } else { "s_c" },
        "rho_c",
        "fb_c",
        "traction",
        "contraction",
        "amplitude",
        "fields",
    ]
}

#[pymethods]
impl PyCell {
    /// Far-field exponent `n` (`None` for a bounded disc).
    #[getter]
    fn n(&self) -> Option<f64> {
        self.cell.n
    }
    /// `lambda_r(Rc)`.
    #[getter]
    fn lambda_r_c(&self) -> f64 {
        self.cell.lambda_r_c()
    }
    /// `lambda_phi(Rc) = 1 - uc/Rc`.
    #[getter]
    fn lambda_phi_c(&self) -> f64 {
        self.cell.lambda_phi_c()
    }
    /// `k(Rc)`.
    #[getter]
    fn k_c(&self) -> f64 {
        self.cell.k_c()
    }
    /// `S(Rc)` (a spherical cell: `S3(Rc)`, also as `s3_c`).
    #[getter]
    fn s_c(&self) -> f64 {
        self.cell.s_c()
    }
    /// `S3(Rc)` of a spherical cell (`None` for a planar one).
    #[getter]
    fn s3_c(&self) -> Option<f64> {
        (self.args.dim == Dim::Three).then(|| self.cell.s_c())
    }
    /// 2 (a disc-shaped cell in a sheet) or 3 (a spherical cell).
    #[getter]
    fn dim(&self) -> usize {
        self.args.dim.n()
    }
    /// `rho/rho0 (Rc)`.
    #[getter]
    fn rho_c(&self) -> f64 {
        self.cell.rho_c()
    }
    /// `fb(Rc)`.
    #[getter]
    fn fb_c(&self) -> f64 {
        self.cell.fb_c()
    }
    /// Boundary traction `Sigma_rr(Rc)`.
    #[getter]
    fn traction(&self) -> f64 {
        self.cell.traction
    }
    /// Contraction `uc/Rc`.
    #[getter]
    fn contraction(&self) -> f64 {
        self.cell.contraction
    }
    /// Far-field amplitude `A` of `u/Rc ~ -A (R/Rc)^-n` (`None` for a bounded disc).
    #[getter]
    fn amplitude(&self) -> Option<f64> {
        self.cell.amplitude
    }
    /// The fields at the requested samples (a `CellFields` of 1-d arrays; `SphereCellFields`
    /// for a spherical cell).
    #[getter]
    fn fields(&self, py: Python<'_>) -> Py<PyAny> {
        self.fields.clone_ref(py)
    }
    /// The state at the cell boundary (a `CellPoint`).
    #[getter]
    fn boundary(&self, py: Python<'_>) -> Py<CellPoint> {
        self.boundary.clone_ref(py)
    }
    /// The model it was solved with.
    #[getter]
    fn model(&self, py: Python<'_>) -> Py<PyModel> {
        self.model.clone_ref(py)
    }

    /// The fields at reference radii `R/Rc` (a number or an array, each in `[1, r_max]` of the
    /// solve: below `far_start/10` for the infinite sheet, up to `outer` for a disc), as a
    /// `CellFields` (or `SphereCellFields`) of the radii's shape.
    fn fields_at(&self, py: Python<'_>, radii: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let b = broadcast(&[("radii", radii)])?;
        let col = &b.columns[0];
        let cell = &self.cell;
        let f = detached(py, || cell.fields_at(col))?;
        fields_record(py, self.args.dim, &b.shape, &f)
    }

    /// The keys (as `fibernet cell --json`), in order.
    fn keys(&self) -> Vec<&'static str> {
        cell_keys(self.args.dim).to_vec()
    }

    /// A plain `dict` as `fibernet cell --json` (the fields as a nested `dict` of arrays).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for k in cell_keys(self.args.dim) {
            if k == "fields" {
                d.set_item(k, self.fields.bind(py).call_method0("to_dict")?)?;
            } else {
                d.set_item(k, self.__getitem__(py, k)?)?;
            }
        }
        Ok(d)
    }

    fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        Ok(match key {
            "n" => opt(py, self.cell.n),
            "lambda_r_c" => float(py, self.lambda_r_c()),
            "lambda_phi_c" => float(py, self.lambda_phi_c()),
            "k_c" => float(py, self.k_c()),
            "s_c" if self.args.dim == Dim::Two => float(py, self.s_c()),
            "s3_c" if self.args.dim == Dim::Three => float(py, self.s_c()),
            "rho_c" => float(py, self.rho_c()),
            "fb_c" => float(py, self.fb_c()),
            "traction" => float(py, self.traction()),
            "contraction" => float(py, self.contraction()),
            "amplitude" => opt(py, self.cell.amplitude),
            "fields" => self.fields.clone_ref(py).into_any(),
            _ => return Err(pyo3::exceptions::PyKeyError::new_err(key.to_string())),
        })
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let f = py.import("fibernet._core")?.getattr("_rebuild_cell")?;
        let (u, t) = match self.args.load {
            CellLoad::Contraction(u) => (Some(u), None),
            CellLoad::Traction(t) => (None, Some(t)),
        };
        let outer = match self.args.outer {
            Outer::Infinite => None,
            Outer::Fixed(r) => Some(r),
        };
        let o = self.args.opts;
        let args: Vec<Py<PyAny>> = vec![
            self.model.clone_ref(py).into_any(),
            opt(py, u),
            opt(py, t),
            opt(py, outer),
            o.points.into_pyobject(py)?.into_any().unbind(),
            float(py, o.r_max),
            float(py, o.far_start),
            float(py, o.rtol),
            self.args.dim.n().into_pyobject(py)?.into_any().unbind(),
        ];
        Ok((f, PyTuple::new(py, args)?))
    }

    fn __repr__(&self) -> String {
        format!(
            "Cell(contraction={}, traction={}, k_c={}, n={})",
            py_float(self.contraction()),
            py_float(self.traction()),
            py_float(self.k_c()),
            self.cell.n.map_or("None".into(), py_float)
        )
    }
}
