//! Result records: frozen classes whose attributes are the command line's JSON keys, each a
//! `float` (or `None` for an absent optional value) for one point, or a `float64` array for many
//! (absent values are then `NaN`). They also behave as read-only mappings (`r["nu"]`, `keys()`,
//! `to_dict()`, iteration over the keys) and pickle by value.

use crate::arrays::{array, opt};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple, PyType};

/// A value of a result: a plain number or an optional one.
pub trait Field {
    /// `Some` for a value, `None` where it is absent.
    fn opt(self) -> Option<f64>;
}
impl Field for f64 {
    fn opt(self) -> Option<f64> {
        Some(self)
    }
}
impl Field for Option<f64> {
    fn opt(self) -> Option<f64> {
        self
    }
}

/// A record class (see the module docs) with the given fields, in JSON order.
macro_rules! record_class {
    (
        $(#[doc = $doc:literal])*
        $name:ident { $( $(#[doc = $fdoc:literal])* $field:ident ),+ $(,)? }
    ) => {
        $(#[doc = $doc])*
        #[pyclass(module = "fibernet", frozen, get_all)]
        pub struct $name {
            $( $(#[doc = $fdoc])* pub $field: Py<PyAny>, )+
        }

        impl $name {
            /// The keys, in the command line's JSON order.
            pub const KEYS: &'static [&'static str] = &[$(stringify!($field)),+];

            fn values(&self, py: Python<'_>) -> Vec<Py<PyAny>> {
                vec![$(self.$field.clone_ref(py)),+]
            }
        }

        #[pymethods]
        impl $name {
            #[new]
            #[allow(clippy::too_many_arguments)]
            #[pyo3(signature = ($($field),+))]
            fn py_new($($field: Py<PyAny>),+) -> Self {
                Self { $($field),+ }
            }

            /// The keys (the command line's JSON keys), in order.
            fn keys(&self) -> Vec<&'static str> {
                Self::KEYS.to_vec()
            }

            /// The values, in the order of `keys()`.
            #[pyo3(name = "values")]
            fn py_values(&self, py: Python<'_>) -> Vec<Py<PyAny>> {
                self.values(py)
            }

            /// `(key, value)` pairs, in the order of `keys()`.
            fn items(&self, py: Python<'_>) -> Vec<(&'static str, Py<PyAny>)> {
                Self::KEYS.iter().copied().zip(self.values(py)).collect()
            }

            /// A plain `dict` of the same keys and values.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
                let d = PyDict::new(py);
                for (k, v) in Self::KEYS.iter().zip(self.values(py)) {
                    d.set_item(k, v)?;
                }
                Ok(d)
            }

            fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
                $( if key == stringify!($field) { return Ok(self.$field.clone_ref(py)); } )+
                Err(pyo3::exceptions::PyKeyError::new_err(key.to_string()))
            }

            fn __contains__(&self, key: &str) -> bool {
                Self::KEYS.contains(&key)
            }

            fn __len__(&self) -> usize {
                Self::KEYS.len()
            }

            fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                Ok(PyList::new(py, Self::KEYS)?.try_iter()?.into_any())
            }

            fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
                let py = slf.py();
                Ok((slf.get_type(), PyTuple::new(py, slf.get().values(py))?))
            }

            fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
                let mut parts = Vec::with_capacity(Self::KEYS.len());
                for (k, v) in Self::KEYS.iter().zip(self.values(py)) {
                    parts.push(format!("{k}={}", v.bind(py).repr()?));
                }
                Ok(format!("{}({})", stringify!($name), parts.join(", ")))
            }

            /// `UniaxialPoint[float]` and the like in annotations (the class itself at run time).
            #[classmethod]
            fn __class_getitem__<'py>(cls: &Bound<'py, PyType>, _item: &Bound<'py, PyAny>) -> Bound<'py, PyType> {
                cls.clone()
            }
        }
    };
}

/// Builders of a record from one library result (`of`) or many (`of_many`, arrays of `shape`).
macro_rules! record_from {
    ($name:ident for $src:ty { $( $field:ident : |$p:ident| $get:expr ),+ $(,)? }) => {
        impl $name {
            /// The record of one result.
            pub fn of(py: Python<'_>, x: &$src) -> Self {
                Self { $( $field: opt(py, { let $p = x; Field::opt($get) }), )+ }
            }
            /// The record of many results, each field an array of `shape`.
            pub fn of_many(py: Python<'_>, shape: &[usize], xs: &[$src]) -> PyResult<Self> {
                Ok(Self { $( $field: array(py, shape, xs.iter().map(|$p| Field::opt($get).unwrap_or(f64::NAN)).collect())?, )+ })
            }
        }
    };
}

record_class! {
    /// Uniaxial stretch with traction-free sides at one axial stretch `lz` (or, from a sweep or an
    /// array of stretches, at many: every attribute is then an array).
    ///
    /// The lateral stretch `lx` solves `Sigma_xx(lz, lx) = 0`. Then `k = lz/lx`,
    /// `nu = (1 - lx)/(lz - 1)`, `S = (k - 1)/(k + 1)`, `rho/rho0 = 1/(lz lx)`,
    /// `fb = 1 - 2 alpha0/pi` with `alpha0` the crossover angle, `E_zz = Sigma_zz/(lz - 1)` (secant)
    /// and `e_tangent = dSigma_zz/dlz` along the path. Near the lock `lx` underflows: `lambda_x`,
    /// `k`, `rho`, `sigma_zz`, `e_zz`, `e_tangent` are then `0.0` or `inf` (JSON `null`) and their
    /// logarithms `ln_*` stay exact.
    UniaxialPoint {
        /// Axial stretch `lz`.
        stretch,
        /// Reduced stretch `X = (lz - 1)/eps*` (`None`, or `NaN` in arrays, without a lock).
        reduced,
        /// Lateral stretch `lx`.
        lambda_x,
        /// `ln lx`.
        ln_lambda_x,
        /// Anisotropy `k = lz/lx`.
        k,
        /// `ln k`.
        ln_k,
        /// Poisson ratio `nu = (1 - lx)/(lz - 1)`.
        nu,
        /// Nematic order `S = (k - 1)/(k + 1)`.
        s,
        /// Density ratio `rho/rho0 = 1/(lz lx)`.
        rho,
        /// `ln(rho/rho0)`.
        ln_rho,
        /// Buckled fraction `1 - 2 alpha0/pi`.
        fb,
        /// Crossover angle `alpha0` (fibers with `|angle to z| > alpha0` are buckled).
        alpha0,
        /// Axial stress `Sigma_zz` (units of `rho0 c0`).
        sigma_zz,
        /// `ln Sigma_zz`.
        ln_sigma_zz,
        /// Secant modulus `E_zz = Sigma_zz/(lz - 1)`.
        e_zz,
        /// `ln E_zz`.
        ln_e_zz,
        /// Tangent modulus `dSigma_zz/dlz` on the equilibrium path.
        e_tangent,
        /// `ln(dSigma_zz/dlz)`.
        ln_e_tangent,
        /// Axial strain `lz - 1`, carried exactly.
        strain,
        /// Path derivative `d ln lx / d lz`.
        dln_lambda_x,
    }
}

record_from! { UniaxialPoint for fibernet::UniaxialPoint {
    stretch: |p| p.stretch, reduced: |p| p.reduced, lambda_x: |p| p.lambda_x,
    ln_lambda_x: |p| p.ln_lambda_x, k: |p| p.k, ln_k: |p| p.ln_k, nu: |p| p.nu, s: |p| p.s,
    rho: |p| p.rho, ln_rho: |p| p.ln_rho, fb: |p| p.fb, alpha0: |p| p.alpha0,
    sigma_zz: |p| p.sigma_zz, ln_sigma_zz: |p| p.ln_sigma_zz, e_zz: |p| p.e_zz,
    ln_e_zz: |p| p.ln_e_zz, e_tangent: |p| p.e_tangent, ln_e_tangent: |p| p.ln_e_tangent,
    strain: |p| p.strain, dln_lambda_x: |p| p.dln_lambda_x,
}}

record_class! {
    /// Stretch thinning in 3D (`Model.uniaxial(dim=3, lateral="held")`, as `fibernet uniaxial
    /// --dim 3 --lateral held`): `F = diag(lx, 1, lz)` with `y` held at stretch 1 and `lx` from
    /// `sigma_xx = 0`. The keys of `UniaxialPoint` (`nu = (1 - lx)/(lz - 1)`, `rho = 1/(lz lx)`,
    /// `s` the order `S3` about the stretch axis, `alpha0` the half-angle of the taut wedge about
    /// the held axis, `fb = 1 - 2 alpha0/pi`) and the stress that holds `y`.
    HeldPoint {
        /// Axial stretch `lz`.
        stretch,
        /// Reduced stretch `X = (lz - 1)/eps*` (`None` without a lock).
        reduced,
        /// Free lateral stretch `lx`.
        lambda_x,
        /// `ln lx`.
        ln_lambda_x,
        /// Anisotropy `k = lz/lx`.
        k,
        /// `ln k`.
        ln_k,
        /// Poisson ratio `(1 - lx)/(lz - 1)`.
        nu,
        /// Order parameter `S3`.
        s,
        /// Density ratio `1/(lz lx)`.
        rho,
        /// `ln(rho/rho0)`.
        ln_rho,
        /// Buckled fraction.
        fb,
        /// Half-angle of the taut wedge about the held axis.
        alpha0,
        /// Axial Cauchy stress `sigma_zz`.
        sigma_zz,
        /// `ln sigma_zz`.
        ln_sigma_zz,
        /// Secant modulus.
        e_zz,
        /// `ln E_zz`.
        ln_e_zz,
        /// Tangent modulus along the path.
        e_tangent,
        /// `ln(e_tangent)`.
        ln_e_tangent,
        /// Axial strain `lz - 1`.
        strain,
        /// Path derivative `d ln lx / d lz`.
        dln_lambda_x,
        /// The held stretch, 1.
        lambda_y,
        /// The Cauchy stress `sigma_yy` that holds `y`.
        sigma_yy,
        /// Its tangent `d sigma_yy / d lz` along the path.
        dsigma_yy,
    }
}

record_from! { HeldPoint for fibernet::problems::uniaxial_sphere::HeldPoint {
    stretch: |p| p.point.stretch, reduced: |p| p.point.reduced, lambda_x: |p| p.point.lambda_x,
    ln_lambda_x: |p| p.point.ln_lambda_x, k: |p| p.point.k, ln_k: |p| p.point.ln_k,
    nu: |p| p.point.nu, s: |p| p.point.s, rho: |p| p.point.rho, ln_rho: |p| p.point.ln_rho,
    fb: |p| p.point.fb, alpha0: |p| p.point.alpha0, sigma_zz: |p| p.point.sigma_zz,
    ln_sigma_zz: |p| p.point.ln_sigma_zz, e_zz: |p| p.point.e_zz, ln_e_zz: |p| p.point.ln_e_zz,
    e_tangent: |p| p.point.e_tangent, ln_e_tangent: |p| p.point.ln_e_tangent,
    strain: |p| p.point.strain, dln_lambda_x: |p| p.point.dln_lambda_x,
    lambda_y: |p| p.lambda_y, sigma_yy: |p| p.sigma_yy, dsigma_yy: |p| p.dsigma_yy,
}}

record_class! {
    /// The closed-form and asymptotic limits of one law (or, from `fibernet.limits` with arrays,
    /// of many).
    ///
    /// Small strain: `nu_c = cot^2 alpha0_c` solves eq:nu0_transcendental, `E0_zz` the modulus,
    /// `fb_small = 1 - 2 alpha0_c/pi`, `rho/rho0 ~ 1 + (nu_c - 1)(lz - 1)`. Far field of the cell:
    /// `u ~ R^-n` with `n(eta)` from eq:ff_beta, `alpha0_far = atan(sqrt n)`. At the lock
    /// (finite `eps*`): `nu -> 1/eps*` and `fb_lock`.
    Limits {
        /// The law's buckling ratio `eta`.
        eta,
        /// The lock strain `eps*` (`None`, or `NaN` in arrays, without a lock).
        eps_star,
        /// Small-strain Poisson ratio `nu_c`.
        nu_c,
        /// Small-strain crossover angle, `nu_c = cot^2 alpha0_c`.
        alpha0_c,
        /// Small-strain modulus `E0_zz`.
        e0_zz,
        /// Small-strain buckled fraction `1 - 2 alpha0_c/pi`.
        fb_small,
        /// Density slope `nu_c - 1`.
        rho_slope,
        /// Far-field exponent `n`.
        n,
        /// Far-field crossover angle `atan(sqrt n)`.
        alpha0_far,
        /// Far-field buckled fraction.
        fb_far,
        /// `1/eps*` (without a lock: `None` / `NaN`).
        nu_lock,
        /// Buckled fraction at the lock (without a lock: `None` / `NaN`).
        fb_lock,
    }
}

record_from! { Limits for fibernet::Limits {
    eta: |l| l.eta, eps_star: |l| l.eps_star, nu_c: |l| l.nu_c, alpha0_c: |l| l.alpha0_c,
    e0_zz: |l| l.e0_zz, fb_small: |l| l.fb_small, rho_slope: |l| l.rho_slope, n: |l| l.n,
    alpha0_far: |l| l.alpha0_far, fb_far: |l| l.fb_far, nu_lock: |l| l.nu_lock,
    fb_lock: |l| l.fb_lock,
}}

record_class! {
    /// The closed-form limits of one law in three dimensions (`Model.limits(dim=3)`, as
    /// `fibernet limits --dim 3`): 3D uniaxial small strain (the crossover cone `cos alpha0_c`
    /// from its quintic), the spherical cell's far field (`n3` from its septic in the cone's
    /// cosine) and the lock of 3D uniaxial stretch.
    SphereLimits {
        /// The law's buckling ratio `eta`.
        eta,
        /// The lock strain `eps*` (`None` without a lock).
        eps_star,
        /// Small-strain Poisson ratio `nu_c = c0^2/(1 - c0^2)` of 3D uniaxial stretch.
        nu_c,
        /// Half-angle of the small-strain crossover cone about the stretch axis, `acos c0`.
        alpha0_c,
        /// Small-strain modulus `E0_zz`.
        e0_zz,
        /// Small-strain buckled fraction `c0`.
        fb_small,
        /// Density slope `2 nu_c - 1`.
        rho_slope,
        /// Far-field exponent `n3` of the spherical cell, `|u| ~ R^-n3`.
        n3,
        /// Far-field cone half-angle about the radial direction, `tan^2 alpha0_far = n3`.
        alpha0_far,
        /// Far-field buckled fraction `1/sqrt(1 + n3)`.
        fb_far,
        /// `1/eps*` at the lock (`None` without a lock).
        nu_lock,
        /// Buckled fraction `1/(1 + eps*)` at the lock (`None` without a lock).
        fb_lock,
        /// The collapse stretch `lz_c` of stretch thinning (`Model.held_collapse()`; `None`
        /// where there is none: the unit kernel, or a collapse beyond the lock).
        held_collapse,
        /// `(lz_c - 1)/eps*` (`None` without a lock or a collapse).
        held_collapse_reduced,
    }
}

record_from! { SphereLimits for fibernet::analytic::sphere_limits::SphereLimits {
    eta: |l| l.eta, eps_star: |l| l.eps_star, nu_c: |l| l.nu_c, alpha0_c: |l| l.alpha0_c,
    e0_zz: |l| l.e0_zz, fb_small: |l| l.fb_small, rho_slope: |l| l.rho_slope, n3: |l| l.n3,
    alpha0_far: |l| l.alpha0_far, fb_far: |l| l.fb_far, nu_lock: |l| l.nu_lock,
    fb_lock: |l| l.fb_lock, held_collapse: |l| l.held_collapse,
    held_collapse_reduced: |l| l.held_collapse_reduced,
}}

record_class! {
    /// The far-field invariant curve of the cell, `er = n eps + h eps^2` in the strains
    /// `ep = -eps`, `er` (so `u ~ -A R^-n` far out).
    FarFieldCurve {
        /// Decay exponent `n(eta)` (eq:ff_beta).
        n,
        /// Curvature `h` of the invariant curve.
        h,
        /// `G(0) = -n (n + 1)` from the kernel (a check of the kernel against eq:ff_beta).
        g0,
    }
}

record_from! { FarFieldCurve for fibernet::FarFieldCurve { n: |f| f.n, h: |f| f.h, g0: |f| f.g0 } }

record_class! {
    /// The near-lock law of uniaxial stretch, `ln lx = -C delta^(-1/2) + D + o(1)` with
    /// `delta = 1 + eps* - lz`.
    NearLock {
        /// Leading coefficient `C`.
        c,
        /// Constant `D`.
        d,
        /// `L = 1 + eps*`.
        lock,
    }
}

record_from! { NearLock for fibernet::asymptotic::near_lock::NearLock {
    c: |n| n.c, d: |n| n.d, lock: |n| n.lock,
}}

record_class! {
    /// Taylor coefficients about `lz = 1` in `e = lz - 1`, lowest order first:
    /// `nu = sum nu[k] e^k`, and likewise `lambda_x`, `rho/rho0`, `E_zz`.
    SmallStretchSeries {
        /// Poisson ratio.
        nu,
        /// Lateral stretch.
        lambda_x,
        /// Density ratio.
        rho,
        /// Secant modulus.
        e_zz,
    }
}

impl SmallStretchSeries {
    /// The record of a library series (four 1-d arrays).
    pub fn of(py: Python<'_>, s: &fibernet::SmallStretchSeries) -> Self {
        use crate::arrays::vector;
        Self {
            nu: vector(py, s.nu.clone()),
            lambda_x: vector(py, s.lambda_x.clone()),
            rho: vector(py, s.rho.clone()),
            e_zz: vector(py, s.e_zz.clone()),
        }
    }
}

record_class! {
    /// Fields of a cell solution at reference radii `R/Rc` (arrays of the radii's shape).
    ///
    /// `u = r - R` (over `Rc`), `lambda_r = dr/dR`, `lambda_phi = r/R`, `k = lambda_r/lambda_phi`
    /// (or its inverse, the larger over the smaller), `S = (k - 1)/(k + 1)`,
    /// `rho/rho0 = 1/(lambda_r lambda_phi)`, the stresses `Sigma_rr`, `Sigma_pp`, the tangent moduli
    /// `C_rr = dSigma_rr/dlambda_r`, `C_pp = dSigma_pp/dlambda_phi`, and
    /// `local_exponent = -d ln|u| / d ln R` (tends to `n` far out).
    CellFields {
        /// Reference radius `R/Rc`.
        r,
        /// Displacement `u_r/Rc`.
        u,
        /// Radial stretch.
        lambda_r,
        /// Hoop stretch.
        lambda_phi,
        /// Anisotropy `k`.
        k,
        /// Nematic order `S`.
        s,
        /// Density ratio `rho/rho0`.
        rho,
        /// `rho/rho0 - 1`, without cancellation.
        rho_excess,
        /// Buckled fraction.
        fb,
        /// Crossover angle.
        alpha0,
        /// Radial stress.
        sigma_rr,
        /// Hoop stress.
        sigma_pp,
        /// Radial tangent modulus.
        c_rr,
        /// Hoop tangent modulus.
        c_pp,
        /// `-d ln|u| / d ln R`.
        local_exponent,
    }
}

impl CellFields {
    /// The record of library fields, each column an array of `shape` (its product is the
    /// length), or floats for `None` (one radius given as a number).
    pub fn of(
        py: Python<'_>,
        shape: &Option<Vec<usize>>,
        f: &fibernet::CellFields,
    ) -> PyResult<Self> {
        let a = |v: &Vec<f64>| crate::arrays::out(py, shape, v.clone());
        Ok(Self {
            r: a(&f.r)?,
            u: a(&f.u)?,
            lambda_r: a(&f.lambda_r)?,
            lambda_phi: a(&f.lambda_phi)?,
            k: a(&f.k)?,
            s: a(&f.s)?,
            rho: a(&f.rho)?,
            rho_excess: a(&f.rho_excess)?,
            fb: a(&f.fb)?,
            alpha0: a(&f.alpha0)?,
            sigma_rr: a(&f.sigma_rr)?,
            sigma_pp: a(&f.sigma_pp)?,
            c_rr: a(&f.c_rr)?,
            c_pp: a(&f.c_pp)?,
            local_exponent: a(&f.local_exponent)?,
        })
    }
}

record_class! {
    /// Fields of a spherical cell (`Model.cell(dim=3)`) at reference radii `R/Rc`, as the
    /// `fields` of `fibernet cell --dim 3 --json`: the keys of `CellFields` with `s3 =
    /// <P2(cos theta)>` about the radial axis in place of `s`; `lambda_phi` is the hoop stretch
    /// of both tangential directions and `rho/rho0 = 1/(lambda_r lambda_phi^2)`.
    SphereCellFields {
        /// Reference radius `R/Rc`.
        r,
        /// Displacement `u_r/Rc`.
        u,
        /// Radial stretch.
        lambda_r,
        /// Hoop stretch (both tangential directions).
        lambda_phi,
        /// Anisotropy `k`.
        k,
        /// Order parameter `S3`.
        s3,
        /// Density ratio `rho/rho0`.
        rho,
        /// `rho/rho0 - 1`, without cancellation.
        rho_excess,
        /// Buckled fraction.
        fb,
        /// Half-angle of the crossover cone.
        alpha0,
        /// Radial stress.
        sigma_rr,
        /// Hoop stress.
        sigma_pp,
        /// Radial tangent modulus.
        c_rr,
        /// Hoop tangent modulus.
        c_pp,
        /// `-d ln|u| / d ln R`.
        local_exponent,
    }
}

impl SphereCellFields {
    /// As [`CellFields::of`].
    pub fn of(
        py: Python<'_>,
        shape: &Option<Vec<usize>>,
        f: &fibernet::CellFields,
    ) -> PyResult<Self> {
        let c = CellFields::of(py, shape, f)?;
        Ok(Self {
            r: c.r,
            u: c.u,
            lambda_r: c.lambda_r,
            lambda_phi: c.lambda_phi,
            k: c.k,
            s3: c.s,
            rho: c.rho,
            rho_excess: c.rho_excess,
            fb: c.fb,
            alpha0: c.alpha0,
            sigma_rr: c.sigma_rr,
            sigma_pp: c.sigma_pp,
            c_rr: c.c_rr,
            c_pp: c.c_pp,
            local_exponent: c.local_exponent,
        })
    }
}

record_class! {
    /// The state at the cell boundary `R = Rc`: strains `ep = lambda_phi - 1`, `er = lambda_r - 1`,
    /// stresses and tangent moduli, crossover angle.
    CellPoint {
        /// Reference radius `R/Rc` (1 at the boundary).
        r,
        /// Hoop strain `lambda_phi - 1 = -uc/Rc`.
        ep,
        /// Radial strain `lambda_r - 1`.
        er,
        /// Radial stress.
        sigma_rr,
        /// Hoop stress.
        sigma_pp,
        /// Radial tangent modulus.
        c_rr,
        /// Hoop tangent modulus.
        c_pp,
        /// Crossover angle.
        alpha0,
    }
}

record_from! { CellPoint for fibernet::CellPoint {
    r: |p| p.r, ep: |p| p.ep, er: |p| p.er, sigma_rr: |p| p.sigma_rr, sigma_pp: |p| p.sigma_pp,
    c_rr: |p| p.c_rr, c_pp: |p| p.c_pp, alpha0: |p| p.alpha0,
}}

/// One point of a traction–contraction curve (the values `fibernet cell --curve` prints).
pub struct CurvePoint {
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
}

impl CurvePoint {
    /// The boundary values of a solution.
    pub fn of(s: &fibernet::CellSolution) -> Self {
        Self {
            n: s.n,
            lambda_r_c: s.lambda_r_c(),
            lambda_phi_c: s.lambda_phi_c(),
            k_c: s.k_c(),
            s_c: s.s_c(),
            rho_c: s.rho_c(),
            fb_c: s.fb_c(),
            traction: s.traction,
            contraction: s.contraction,
            amplitude: s.amplitude,
        }
    }
}

record_class! {
    /// The traction–contraction curve of a cell in the infinite sheet: the boundary values of one
    /// solution per contraction, each attribute an array of the contractions' shape.
    CellCurve {
        /// Far-field exponent `n`.
        n,
        /// `lambda_r(Rc)`.
        lambda_r_c,
        /// `lambda_phi(Rc) = 1 - uc/Rc`.
        lambda_phi_c,
        /// `k(Rc)`.
        k_c,
        /// `S(Rc)`.
        s_c,
        /// `rho/rho0 (Rc)`.
        rho_c,
        /// `fb(Rc)`.
        fb_c,
        /// Boundary traction `Sigma_rr(Rc)`.
        traction,
        /// Contraction `uc/Rc`.
        contraction,
        /// Far-field amplitude `A` of `u/Rc ~ -A (R/Rc)^-n`.
        amplitude,
    }
}

record_from! { CellCurve for CurvePoint {
    n: |c| c.n, lambda_r_c: |c| c.lambda_r_c, lambda_phi_c: |c| c.lambda_phi_c,
    k_c: |c| c.k_c, s_c: |c| c.s_c, rho_c: |c| c.rho_c, fb_c: |c| c.fb_c,
    traction: |c| c.traction, contraction: |c| c.contraction, amplitude: |c| c.amplitude,
}}

record_class! {
    /// The traction–contraction curve of a spherical cell in the infinite 3D medium
    /// (`traction_curve(dim=3)`): as `CellCurve`, with `S3(Rc) = <P2(cos theta)>` as `s3_c`.
    SphereCellCurve {
        /// Far-field exponent `n3`.
        n,
        /// `lambda_r(Rc)`.
        lambda_r_c,
        /// `lambda_theta(Rc) = lambda_phi(Rc) = 1 - uc/Rc`.
        lambda_phi_c,
        /// `k(Rc) = lambda_r/lambda_phi`.
        k_c,
        /// `S3(Rc)`.
        s3_c,
        /// `rho/rho0 (Rc)`.
        rho_c,
        /// `fb(Rc)`.
        fb_c,
        /// Boundary traction `Sigma_rr(Rc)`.
        traction,
        /// Contraction `uc/Rc`.
        contraction,
        /// Far-field amplitude `A` of `u/Rc ~ -A (R/Rc)^-n3`.
        amplitude,
    }
}

record_from! { SphereCellCurve for CurvePoint {
    n: |c| c.n, lambda_r_c: |c| c.lambda_r_c, lambda_phi_c: |c| c.lambda_phi_c,
    k_c: |c| c.k_c, s3_c: |c| c.s_c, rho_c: |c| c.rho_c, fb_c: |c| c.fb_c,
    traction: |c| c.traction, contraction: |c| c.contraction, amplitude: |c| c.amplitude,
}}

record_class! {
    /// One figure panel written by `fibernet.figures`.
    Figure {
        /// Path of the SVG file written.
        path,
        /// File name inside the output folder, e.g. `fig-poisson-a.svg`.
        file,
        /// The caption printed above the plot.
        title,
        /// Number of curves drawn.
        series,
        /// Number of legend entries.
        legend_entries,
    }
}

record_class! {
    /// The stress of a deformation gradient `F` (from `Model.stress_state`), as `fibernet stress
    /// --json`: for one `n x n` matrix every value is a float or an array of the matrix's
    /// shape; for a stack of shape `(..., n, n)` each gains the stack's leading axes.
    ///
    /// `W(F) = <U(|F n| - 1)>` over directions on the circle (`n = 2`) or the sphere (`n = 3`),
    /// the first Piola stress `P = dW/dF` and the Cauchy stress `(1/J) P F^T`, in units of
    /// `rho0 c0` (`W` per reference area or volume).
    StressState {
        /// 2 or 3 (an int).
        dim,
        /// The deformation gradient `F`, shape `(..., n, n)`.
        deformation,
        /// `J = det F`.
        j,
        /// Energy density `W`.
        energy,
        /// First Piola stress `P`, shape `(..., n, n)`, row-major as `F`.
        piola,
        /// Cauchy stress `sigma`, shape `(..., n, n)`.
        cauchy,
        /// Principal stretches, largest first, shape `(..., n)`.
        principal_stretches,
        /// Principal Cauchy stresses in the order of `principal_stretches`, shape `(..., n)`.
        principal_cauchy,
        /// Buckled fraction of the fiber directions.
        fb,
    }
}

impl StressState {
    /// The record of the states of a stack of shape `batch` (empty: one matrix).
    pub fn of_many(
        py: Python<'_>,
        batch: &[usize],
        n: usize,
        xs: &[fibernet::StressState],
    ) -> PyResult<Self> {
        let with = |extra: &[usize]| -> Vec<usize> { batch.iter().chain(extra).copied().collect() };
        let mat = |get: &dyn Fn(&fibernet::StressState) -> &Vec<Vec<f64>>| {
            array(
                py,
                &with(&[n, n]),
                xs.iter()
                    .flat_map(|x| get(x).iter().flatten().copied())
                    .collect(),
            )
        };
        let vecs = |get: &dyn Fn(&fibernet::StressState) -> &Vec<f64>| {
            array(
                py,
                &with(&[n]),
                xs.iter().flat_map(|x| get(x).iter().copied()).collect(),
            )
        };
        let nums = |get: &dyn Fn(&fibernet::StressState) -> f64| -> PyResult<Py<PyAny>> {
            if batch.is_empty() {
                Ok(opt(py, Some(get(&xs[0]))))
            } else {
                array(py, batch, xs.iter().map(get).collect())
            }
        };
        Ok(Self {
            dim: n.into_pyobject(py)?.into_any().unbind(),
            deformation: mat(&|x| &x.deformation)?,
            j: nums(&|x| x.j)?,
            energy: nums(&|x| x.energy)?,
            piola: mat(&|x| &x.piola)?,
            cauchy: mat(&|x| &x.cauchy)?,
            principal_stretches: vecs(&|x| &x.principal_stretches)?,
            principal_cauchy: vecs(&|x| &x.principal_cauchy)?,
            fb: nums(&|x| x.fb)?,
        })
    }
}

record_class! {
    /// A rheometer deformation (from `Model.shear` or `Model.extension`), as `fibernet shear
    /// --gamma G --json`: simple shear `F = I + gamma e_x e_y` or extension `F = diag(gamma, 1,
    /// 1)` (2D: `diag(gamma, 1)`). For a number `gamma` the scalars are floats and the matrices
    /// `(n, n)` arrays; for an array of `gamma` each value gains its axes.
    RheometerPoint {
        /// The deformation parameter `gamma`.
        gamma,
        /// Energy density `W(gamma)`.
        energy,
        /// `dW/dgamma = P : dF/dgamma` (`P_xy` in shear, `P_xx` in extension).
        dw_dgamma,
        /// Cauchy stress, shape `(..., n, n)`.
        cauchy,
        /// First Piola stress, shape `(..., n, n)`.
        piola,
        /// Principal stretches, largest first, shape `(..., n)`.
        principal_stretches,
        /// Buckled fraction.
        fb,
    }
}

impl RheometerPoint {
    /// The record of the points of an array of shape `batch` (empty: one number).
    pub fn of_many(
        py: Python<'_>,
        batch: &[usize],
        n: usize,
        xs: &[fibernet::RheometerPoint],
    ) -> PyResult<Self> {
        let with = |extra: &[usize]| -> Vec<usize> { batch.iter().chain(extra).copied().collect() };
        let mat = |get: &dyn Fn(&fibernet::RheometerPoint) -> &Vec<Vec<f64>>| {
            array(
                py,
                &with(&[n, n]),
                xs.iter()
                    .flat_map(|x| get(x).iter().flatten().copied())
                    .collect(),
            )
        };
        let nums = |get: &dyn Fn(&fibernet::RheometerPoint) -> f64| -> PyResult<Py<PyAny>> {
            if batch.is_empty() {
                Ok(opt(py, Some(get(&xs[0]))))
            } else {
                array(py, batch, xs.iter().map(get).collect())
            }
        };
        Ok(Self {
            gamma: nums(&|x| x.gamma)?,
            energy: nums(&|x| x.energy)?,
            dw_dgamma: nums(&|x| x.dw_dgamma)?,
            cauchy: mat(&|x| &x.cauchy)?,
            piola: mat(&|x| &x.piola)?,
            principal_stretches: array(
                py,
                &with(&[n]),
                xs.iter()
                    .flat_map(|x| x.principal_stretches.iter().copied())
                    .collect(),
            )?,
            fb: nums(&|x| x.fb)?,
        })
    }
}
