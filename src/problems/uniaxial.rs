//! Uniaxial stretch (MODEL.md §4; eq:zerosigmaxx, eq:poisson, eq:Ezz, eq:densityratio, eq:S2D).
//!
//! Given the axial stretch `lz = 1 + e1` the lateral stretch `lx` solves `Sigma_xx(lz, lx) = 0`.
//! Since `Sigma_xx = (2/pi)(lx/lz) I_22` and `lx` falls far below the smallest double near the lock,
//! the unknown is `x = ln lx` and the residual is the O(1) reduced integral `I_22(e1, x)` (never
//! `Sigma_xx`, whose factor `lx/lz` would let a root finder accept a bracket end). The root is
//! found by the safeguarded Newton of [`crate::numeric::roots`] with `dI_22/dx` from a dual number,
//! bracketed between `x = 0` (where every fiber is taut, `I_22 > 0`) and a point found below the
//! start, and confirmed by a sign change.
//!
//! Starts: the small-strain asymptote `lx = 1 - nu_c e1`; near the lock the law
//! `ln lx = -C delta^(-1/2) + D`, `delta = 1 + eps* - lz` ([`crate::asymptotic::near_lock`]);
//! along a sweep, the previous point plus the AD tangent `dx/de1` times the step.
//!
//! The tangent modulus `dSigma_zz/dlz` on the path is by implicit differentiation:
//! `dx/de1 = -(dI_22/de1)/(dI_22/dx)` with both partials from one `DualSVec64<2>` evaluation.

use crate::Number;
use crate::asymptotic::small_strain::ln_lateral_start;
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, reduced_integrals};
use crate::kinematics::{Deformation, MAX_STRAIN, buckled_fraction, poisson_ratio};
use crate::law::FiberLaw;
use crate::numeric::roots::{Ad, GenericResidual, Residual, Tolerance, newton_in_bracket};
use crate::observables::Observables;
use crate::observables::serialize_logged;
use num_dual::DualSVec64;
use serde::Serialize;
use std::f64::consts::FRAC_2_PI;

/// How the axial stretch is given.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Stretch {
    /// The axial stretch `lz` itself, `1 < lz < 1 + eps*`.
    Axial(f64),
    /// The reduced stretch `X = (lz - 1)/eps*` in `(0, 1)` (needs a finite `eps*`).
    Reduced(f64),
    /// The axial strain `e1 = lz - 1 > 0`.
    Strain(f64),
}

/// The equilibrium state at one axial stretch. Quantities that can overflow or underflow a double
/// near the lock have their logarithm beside them; the plain value is then `inf` or `0` (and
/// `null` when serialized).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct UniaxialPoint {
    /// Axial stretch `lz`.
    pub stretch: f64,
    /// Axial strain `lz - 1`, carried exactly.
    pub strain: f64,
    /// Reduced stretch `(lz - 1)/eps*` (`None` without a lock).
    pub reduced: Option<f64>,
    /// Lateral stretch `lx` (`0` where it underflows).
    #[serde(serialize_with = "serialize_logged")]
    pub lambda_x: f64,
    /// `ln lx`.
    pub ln_lambda_x: f64,
    /// Anisotropy `k = lz/lx` (`inf` where it overflows).
    #[serde(serialize_with = "serialize_logged")]
    pub k: f64,
    /// `ln k`.
    pub ln_k: f64,
    /// Poisson ratio `nu = (1 - lx)/(lz - 1)` (eq:poisson).
    pub nu: f64,
    /// Nematic order `S = (k-1)/(k+1)` (eq:S2D).
    pub s: f64,
    /// Density ratio `rho/rho0 = 1/(lz lx)` (eq:densityratio; `inf` where it overflows).
    #[serde(serialize_with = "serialize_logged")]
    pub rho: f64,
    /// `ln(rho/rho0)`.
    pub ln_rho: f64,
    /// Buckled fraction `1 - 2 a0/pi` (eq:buckledfrac).
    pub fb: f64,
    /// Crossover angle `a0` (eq:astar).
    pub alpha0: f64,
    /// Axial stress `Sigma_zz` (`inf` where it overflows).
    #[serde(serialize_with = "serialize_logged")]
    pub sigma_zz: f64,
    /// `ln Sigma_zz`.
    pub ln_sigma_zz: f64,
    /// Secant modulus `E_zz = Sigma_zz/(lz - 1)` (eq:Ezz).
    #[serde(serialize_with = "serialize_logged")]
    pub e_zz: f64,
    /// `ln E_zz`.
    pub ln_e_zz: f64,
    /// Tangent modulus `dSigma_zz/dlz` along the equilibrium path.
    #[serde(serialize_with = "serialize_logged")]
    pub e_tangent: f64,
    /// `ln(dSigma_zz/dlz)`.
    pub ln_e_tangent: f64,
    /// Path derivative `d ln lx / d lz` (the continuation predictor).
    pub dln_lambda_x: f64,
}

/// The axial strain `e1`, the reduced stretch and the gap `eps* - e1` to the lock (exact for a
/// reduced stretch: `eps* (1 - X)`, so that every `X < 1` keeps its own distance to the lock).
pub(crate) fn resolve<L: FiberLaw>(
    law: &L,
    input: Stretch,
) -> Result<(f64, Option<f64>, Option<f64>), FiberError> {
    let lock = law.lock_strain();
    let upper = 1.0 + lock.unwrap_or(f64::INFINITY);
    match input {
        Stretch::Reduced(x) => {
            let es = lock.ok_or(FiberError::ReducedOutOfRange { reduced: x })?;
            if x.is_nan() || x <= 0.0 || x >= 1.0 {
                return Err(FiberError::ReducedOutOfRange { reduced: x });
            }
            if es * x > MAX_STRAIN {
                return Err(FiberError::OutOfRange {
                    name: "reduced",
                    range: "(0, 1) with the strain eps* X at most 1e15 (above it the buckled cone |cos a| < 1/lz is narrower than the double resolution of the angle)",
                    value: x,
                });
            }
            if es * x == 0.0 {
                return Err(FiberError::OutOfRange {
                    name: "reduced",
                    range: "(0, 1), with the strain eps* X above 0 in double precision",
                    value: x,
                });
            }
            Ok((es * x, Some(x), Some(es * (1.0 - x))))
        }
        Stretch::Axial(l) if l - 1.0 > MAX_STRAIN && l < upper => Err(beyond_max_strain(l)),
        Stretch::Strain(e) if e > MAX_STRAIN && e + 1.0 < upper => Err(beyond_max_strain(e + 1.0)),
        Stretch::Axial(l) => {
            if l.is_nan() || l <= 1.0 || l >= upper || l.is_infinite() {
                return Err(FiberError::StretchOutOfRange { stretch: l, upper });
            }
            Ok((
                l - 1.0,
                lock.map(|es| (l - 1.0) / es),
                lock.map(|es| (1.0 + es) - l),
            ))
        }
        Stretch::Strain(e) => {
            if e.is_nan() || e <= 0.0 || e + 1.0 >= upper || e.is_infinite() {
                return Err(FiberError::StretchOutOfRange {
                    stretch: 1.0 + e,
                    upper,
                });
            }
            Ok((e, lock.map(|es| e / es), lock.map(|es| es - e)))
        }
    }
}

fn beyond_max_strain(stretch: f64) -> FiberError {
    FiberError::OutOfRange {
        name: "stretch",
        range: "(1, 1 + min(eps*, 1e15)): above 1e15 the buckled cone |cos a| < 1/lz is narrower than the double resolution of the angle",
        value: stretch,
    }
}

/// Leading near-lock estimate of `ln lx` (module docs), for a law with a lock but without the
/// full near-lock law (the unit kernel, a nonlinear buckled branch).
fn ln_lateral_near_lock(eps_star: f64, residue: f64, eta: f64, delta: f64) -> f64 {
    -crate::asymptotic::near_lock::leading_coefficient(eps_star, residue, eta) / delta.sqrt()
}

/// Below this axial strain a point is answered from the small-stretch series where that series
/// has converged to the last bit (its first omitted term below `1e-17` relative); otherwise from the
/// kernel (down to [`DIRECT_STRAIN`]) or from the rescaled law ([`tiny_strain_point`]).
pub const SERIES_STRAIN: f64 = 1e-100;

/// The smallest axial strain the kernel is asked to resolve directly: below it the products of
/// strains in the integrands approach the subnormal range of a double.
pub const DIRECT_STRAIN: f64 = 1e-200;

/// The relative size of the first omitted series term below which the series is taken as exact.
const SERIES_EXACT: f64 = 1e-17;

/// A point at an axial strain `e1 < SERIES_STRAIN`: from the series where it is exact; else by the
/// kernel where it resolves the strain; else, for a law that can be rescaled
/// ([`FiberLaw::rescaled`]), from the same reduced point of the law with every strain scaled up
/// to [`DIRECT_STRAIN`]: the kinematics is linear there to `1e-200`, so the stresses scale with the
/// strains and `nu`, `fb`, `E_zz` and the tangent are unchanged (module docs).
fn tiny_strain_point<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    e1: f64,
    reduced: Option<f64>,
    gap: Option<f64>,
) -> Result<UniaxialPoint, FiberError> {
    if let Some(p) = from_series(law, kernel, e1, reduced)? {
        return Ok(p);
    }
    if e1 >= DIRECT_STRAIN {
        let start = ln_lateral_start(law, e1)?.unwrap_or(-0.5);
        return solve_from(law, kernel, e1, reduced, gap, start);
    }
    let f = DIRECT_STRAIN / e1;
    let Some(scaled) = law.rescaled(f) else {
        return Err(FiberError::OutOfRange {
            name: "strain",
            range: "above 1e-200, or where the small-stretch series is exact, for this law",
            value: e1,
        });
    };
    let (e1s, gaps) = match (reduced, scaled.lock_strain()) {
        (Some(x), Some(es)) => (es * x, Some(es * (1.0 - x))),
        _ => (e1 * f, gap.map(|g| g * f)),
    };
    let start = ln_lateral_start(&scaled, e1s)?.unwrap_or(-0.5);
    let p = solve_from(&scaled, kernel, e1s, reduced, gaps, start)?;
    if p.ln_lambda_x.abs() > 1e-150 {
        // The lateral strain is not small at the scaled point: the kinematics is not linear.
        return Err(FiberError::OutOfRange {
            name: "strain",
            range: "above 1e-200, or where the lateral strain nu (lz - 1) stays below 1e-150",
            value: e1,
        });
    }
    let x = p.ln_lambda_x / f;
    let obs = Observables::of(&Deformation::from_strain_and_log_stretch(e1, x));
    let ln_f = f.ln();
    Ok(UniaxialPoint {
        stretch: 1.0 + e1,
        reduced,
        lambda_x: x.exp(),
        ln_lambda_x: x,
        k: obs.k,
        ln_k: obs.ln_k,
        nu: p.nu,
        s: obs.s,
        rho: obs.rho,
        ln_rho: obs.ln_rho,
        fb: p.fb,
        alpha0: p.alpha0,
        sigma_zz: p.sigma_zz / f,
        ln_sigma_zz: p.ln_sigma_zz - ln_f,
        e_zz: p.e_zz,
        ln_e_zz: p.ln_e_zz,
        e_tangent: p.e_tangent,
        ln_e_tangent: p.ln_e_tangent,
        strain: e1,
        dln_lambda_x: p.dln_lambda_x,
    })
}

/// A point at a tiny axial strain `e1` from the small-stretch series (order 3): `nu(e)`, `lx =
/// 1 - e nu`, `E_zz(e)`, `Sigma_zz = e E_zz` and the tangent `d(e E_zz)/de`, with the crossover and
/// the rest from the strains. `None` when the series has not converged to the last bit at `e1`
/// (a lock strain not far above `e1`, or a tiny `eta`, whose coefficients grow like `nu_c^k`).
fn from_series<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    e1: f64,
    reduced: Option<f64>,
) -> Result<Option<UniaxialPoint>, FiberError> {
    let exact = |c: &[f64]| {
        let last = c.len() - 1;
        c.iter().all(|v| v.is_finite())
            && (c[last] * e1.powi(last as i32)).abs() <= SERIES_EXACT * c[0].abs()
    };
    let ser = match crate::asymptotic::series::small_stretch_series(law, kernel, 3) {
        Ok(ser) if exact(&ser.nu) && exact(&ser.e_zz) => ser,
        Ok(ser) if ser.nu.iter().chain(&ser.e_zz).all(|c| c.is_finite()) => return Ok(None),
        // For eta below ~1e-100 the higher coefficients (~ nu_c^(k+1)) leave the double range;
        // the order-0 closed forms are then exact as long as nu_c e1 and e1/eps* are below the
        // rounding.
        _ => {
            let eta = law.stiffness_ratio();
            let nu_c = crate::analytic::small_strain::nu_c(eta)?;
            let lock_ok = law.lock_strain().is_none_or(|es| e1 < SERIES_EXACT * es);
            if nu_c * e1 >= SERIES_EXACT || nu_c.is_nan() || !lock_ok {
                return Ok(None);
            }
            let e0 = law.small_strain_stiffness().0 * crate::analytic::small_strain::e0_zz(eta)?;
            crate::asymptotic::series::SmallStretchSeries {
                nu: vec![nu_c],
                lambda_x: vec![1.0, -nu_c],
                rho: vec![1.0, nu_c - 1.0],
                e_zz: vec![e0],
            }
        }
    };
    let poly = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &ck| acc * e1 + ck);
    let nu = poly(&ser.nu);
    let dnu: f64 = ser
        .nu
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, &c)| k as f64 * c * e1.powi(k as i32 - 1))
        .sum();
    let e2 = -e1 * nu;
    let x = e2.ln_1p();
    let e_zz = poly(&ser.e_zz);
    let tangent: f64 = ser
        .e_zz
        .iter()
        .enumerate()
        .map(|(k, &c)| (k + 1) as f64 * c * e1.powi(k as i32))
        .sum();
    let obs = Observables::of(&Deformation::from_strains(e1, e2));
    // tan^2 a0 = e1 (2 + e1)/(-e2 (2 + e2)) = (2 + e1)/(nu (2 + e2)): the ratio, not the strains,
    // which are subnormal here.
    let alpha0 = ((2.0 + e1) / (nu * (2.0 + e2))).sqrt().atan();
    let ln_e_zz = e_zz.ln();
    let ln_sigma = e1.ln() + ln_e_zz;
    Ok(Some(UniaxialPoint {
        stretch: 1.0 + e1,
        reduced,
        lambda_x: 1.0 + e2,
        ln_lambda_x: x,
        k: obs.k,
        ln_k: obs.ln_k,
        nu,
        s: obs.s,
        rho: obs.rho,
        ln_rho: obs.ln_rho,
        fb: buckled_fraction(alpha0),
        alpha0,
        sigma_zz: e1 * e_zz,
        ln_sigma_zz: ln_sigma,
        e_zz,
        ln_e_zz,
        e_tangent: tangent,
        ln_e_tangent: tangent.ln(),
        strain: e1,
        // d ln lx/d lz = (d lx/de)/lx, lx = 1 - e nu.
        dln_lambda_x: -(nu + e1 * dnu) / (1.0 + e2),
    }))
}

/// Solve one uniaxial point.
///
/// ```
/// use fibernet::{PaperLaw, Kernel, problems::uniaxial::{solve_uniaxial, Stretch}};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(0.9)).unwrap();
/// assert!((p.lambda_x - 0.1025).abs() < 1e-4); // MODEL.md §4
/// ```
///
/// # Errors
/// [`FiberError::ReducedOutOfRange`], [`FiberError::StretchOutOfRange`] for a stretch outside
/// `(1, 1 + eps*)`; [`FiberError::NoConvergence`] if the root cannot be confirmed.
pub fn solve_uniaxial<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    input: Stretch,
) -> Result<UniaxialPoint, FiberError> {
    let (e1, reduced, gap) = resolve(law, input)?;
    if e1 < SERIES_STRAIN {
        return tiny_strain_point(law, kernel, e1, reduced, gap);
    }
    let start = match ln_lateral_start(law, e1)? {
        Some(x) => x,
        None => match (
            law.lock_strain(),
            crate::asymptotic::near_lock::near_lock(law),
        ) {
            (Some(es), Ok(nl)) if kernel == Kernel::Virial => {
                nl.ln_lateral(gap.unwrap_or(es - e1)).min(-0.5)
            }
            (Some(es), _) => {
                let eta = law.stiffness_ratio();
                ln_lateral_near_lock(
                    es,
                    law.lock_residue().unwrap_or(es.powi(3)),
                    eta,
                    gap.unwrap_or(es - e1),
                )
                .min(-0.5)
            }
            (None, _) => -0.5 * e1.ln_1p() - 0.5,
        },
    };
    solve_from(law, kernel, e1, reduced, gap, start)
}

/// The residual of the lateral equilibrium, `I_22(e1, x)` with `x = ln lx` (module docs),
/// written once for every number type.
struct LateralResidual<'a, L> {
    law: &'a L,
    kernel: Kernel,
    e1: f64,
    gap: Option<f64>,
}

impl<L: FiberLaw> GenericResidual for LateralResidual<'_, L> {
    fn residual<D: Number>(&self, x: D) -> Result<D, FiberError> {
        let def = Deformation::from_strain_and_log_stretch(D::from(self.e1), x)
            .with_lock_gap(self.gap.map(D::from));
        Ok(reduced_integrals(self.law, self.kernel, &def)?.i22)
    }
}

/// Solve one uniaxial point at axial strain `e1` from the start `x0` for `ln lx`.
fn solve_from<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    e1: f64,
    reduced: Option<f64>,
    gap: Option<f64>,
    x0: f64,
) -> Result<UniaxialPoint, FiberError> {
    let mut residual = Ad(LateralResidual {
        law,
        kernel,
        e1,
        gap,
    });
    let x0 = x0.min(-f64::MIN_POSITIVE);
    // One Newton step from the start gives the scale of the search for the bracket: try twice
    // the step past the start, then widen by 4 until the residual changes sign. The root lies
    // below x = 0, where every fiber is taut and the residual is positive.
    let (f0, df0) = residual.eval(x0, true)?;
    if f0 == 0.0 {
        return assemble(law, kernel, e1, reduced, gap, x0);
    }
    let newton = -f0 / df0;
    let dir = if f0 > 0.0 { -1.0 } else { 1.0 };
    let mut d = if newton.is_finite() && newton * dir > 0.0 {
        2.0 * newton.abs()
    } else {
        (0.25 * x0.abs()).max(1e-3 * e1)
    }
    .max(4.0 * f64::EPSILON * x0.abs())
    .max(1e-300);
    let (lo, hi) = loop {
        let xt = (x0 + dir * d).min(0.0);
        if xt < -1e306 {
            return Err(FiberError::NoConvergence {
                solver: "uniaxial",
                reason: "the lateral stretch would be below exp(-1e306)".into(),
            });
        }
        let (ft, _) = residual.eval(xt, false)?;
        if ft == 0.0 {
            return assemble(law, kernel, e1, reduced, gap, xt);
        }
        if ft.signum() != f0.signum() || xt == 0.0 {
            break if dir < 0.0 {
                ((xt, ft), (x0, f0))
            } else {
                ((x0, f0), (xt, ft))
            };
        }
        d *= 4.0;
    };
    let start = if newton.is_finite() { x0 + newton } else { x0 };
    let x = newton_in_bracket(residual, start, lo, hi, Tolerance::default(), "uniaxial")?;
    assemble(law, kernel, e1, reduced, gap, x)
}

fn assemble<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    e1: f64,
    reduced: Option<f64>,
    gap: Option<f64>,
    x: f64,
) -> Result<UniaxialPoint, FiberError> {
    type D2 = DualSVec64<2>;
    let ed = D2::from_re(e1).derivative(0);
    let xd = D2::from_re(x).derivative(1);
    // The gap eps* - e1 moves with e1: value `g` exactly, derivative -1 along e1.
    let gap_d = gap.map(|g| (-ed + e1) + g);
    let def = Deformation::from_strain_and_log_stretch(ed, xd).with_lock_gap(gap_d);
    let r = reduced_integrals(law, kernel, &def)?;
    let grad = |d: D2| {
        let v = d
            .eps
            .unwrap_generic(nalgebra::Const::<2>, nalgebra::Const::<1>);
        (v[0], v[1])
    };
    let (g22_e, g22_x) = grad(r.i22);
    let (g11_e, g11_x) = grad(r.i11);
    let i11 = r.i11.re;
    let dx_de = -g22_e / g22_x;
    let ln_lz = e1.ln_1p();
    let ln_sigma = FRAC_2_PI.ln() + ln_lz - x + i11.ln();
    let dln_sigma = 1.0 / (1.0 + e1) - dx_de + (g11_e + g11_x * dx_de) / i11;
    let sigma = ln_sigma.exp();
    let obs = Observables::of(&Deformation::from_strain_and_log_stretch(e1, x));
    let ln_e_tangent = ln_sigma + dln_sigma.ln();
    if !(dx_de.is_finite() && ln_e_tangent.is_finite()) {
        // The derivatives of the integrals over- or underflow (ln lambda_x beyond about
        // -1e300: eta near 1e-300 at the lock); the tangent has no representable value.
        return Err(FiberError::Unsupported {
            what: "a uniaxial point whose path tangent leaves the double range (eta near 1e-300 at the lock)",
        });
    }
    let _ = law;
    Ok(UniaxialPoint {
        stretch: 1.0 + e1,
        strain: e1,
        reduced,
        lambda_x: x.exp(),
        ln_lambda_x: x,
        k: obs.k,
        ln_k: obs.ln_k,
        nu: poisson_ratio(e1, x.exp_m1()),
        s: obs.s,
        rho: obs.rho,
        ln_rho: obs.ln_rho,
        fb: obs.fb,
        alpha0: obs.alpha0,
        sigma_zz: sigma,
        ln_sigma_zz: ln_sigma,
        e_zz: (ln_sigma - e1.ln()).exp(),
        ln_e_zz: ln_sigma - e1.ln(),
        e_tangent: sigma * dln_sigma,
        ln_e_tangent,
        dln_lambda_x: dx_de,
    })
}

/// Reduced stretches of an `n`-point sweep over `(0, 1)`, denser near both ends:
/// `X_i = sin^2(pi (i - 1/2) / (2 n))`, `i = 1..n`.
pub fn sweep_points(n: usize) -> Vec<f64> {
    (1..=n)
        .map(|i| {
            let t = (std::f64::consts::FRAC_PI_2 * (i as f64 - 0.5) / n as f64).sin();
            t * t
        })
        .collect()
}

/// A sweep of `n` points of the axial strain `e1 = scale X_i` (module docs; `scale = eps*` gives
/// the reduced stretches `X_i`). The first point starts from the small-strain asymptote, each next
/// one from the previous point and the AD tangent.
///
/// # Errors
/// [`FiberError::OutOfRange`] for `n = 0` or a scale that is not positive and finite, or that
/// reaches the lock; errors of the point solves are passed on.
pub fn sweep_uniaxial<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    n: usize,
    scale: f64,
) -> Result<Vec<UniaxialPoint>, FiberError> {
    sweep_uniaxial_with_progress(law, kernel, n, scale, |_, _| {})
}

/// [`sweep_uniaxial`], calling `progress(done, total)` after each point (for long sweeps).
///
/// # Errors
/// As [`sweep_uniaxial`].
pub fn sweep_uniaxial_with_progress<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    n: usize,
    scale: f64,
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<UniaxialPoint>, FiberError> {
    if n == 0 {
        return Err(FiberError::OutOfRange {
            name: "sweep",
            range: "1..",
            value: 0.0,
        });
    }
    if !(scale.is_finite() && scale > 0.0) || law.lock_strain().is_some_and(|es| scale > es) {
        return Err(FiberError::OutOfRange {
            name: "strain scale",
            range: "(0, eps*]",
            value: scale,
        });
    }
    let lock = law.lock_strain();
    let mut out: Vec<UniaxialPoint> = Vec::with_capacity(n);
    for (i, xr) in sweep_points(n).into_iter().enumerate() {
        let e1 = scale * xr;
        let reduced = lock.map(|es| if scale == es { xr } else { e1 / es });
        let gap = lock.map(|es| {
            if scale == es {
                es * (1.0 - xr)
            } else {
                es - e1
            }
        });
        let p = match out.last() {
            _ if e1 < SERIES_STRAIN => tiny_strain_point(law, kernel, e1, reduced, gap)?,
            Some(prev) => {
                let x0 = prev.ln_lambda_x + prev.dln_lambda_x * (e1 - prev.strain);
                solve_from(law, kernel, e1, reduced, gap, x0)?
            }
            None => {
                let input = Stretch::Strain(e1);
                solve_uniaxial(law, kernel, input)?
            }
        };
        out.push(p);
        progress(i + 1, n);
    }
    Ok(out)
}
