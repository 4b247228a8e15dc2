//! Traction-free uniaxial stretch of a three-dimensional network (MODEL.md §10, NUMERICS.md
//! "Three dimensions").
//!
//! `F = diag(lz, lx, lx)` with `lz` prescribed and both lateral stretches free and equal by
//! symmetry; `lx` solves `sigma_xx = 0`, i.e. the transverse orientation average
//! `I_t(lz, lx) = <T n_x^2/|m|^p> = 0` (the prefactor `lx^2/J` dropped, as in 2D), in
//! `x = ln lx` by the safeguarded Newton–bisection of `numeric::roots` with the exact AD
//! derivative. The axisymmetric kernel (`kernel::sphere::axisymmetric`) is one integral over
//! `c = cos theta`, so a point costs some ten kernel calls.
//!
//! Reported as in 2D ([`UniaxialPoint`], the same keys): `nu = (1 - lx)/(lz - 1)`, `k = lz/lx`,
//! `rho = 1/(lz lx^2)`, `fb` (the buckled cone about the transverse plane), `alpha0` (the
//! crossover cone's half-angle from the stretch axis), `Sigma_zz = (lz/lx^2) I_a`,
//! `E_zz = Sigma_zz/(lz - 1)`, the tangent `dSigma_zz/dlz` along the path (implicit
//! differentiation of `I_t = 0` by dual numbers), and in the field `s` the order parameter
//! `S3 = <P2(cos theta~)>` of the deformed directions about the stretch axis, in closed form:
//! `<cos^2 theta~> = (lz^2/D)(1 - (lx/sqrt D) atan(sqrt D/lx))`, `D = lz^2 - lx^2`.

use crate::Number;
use crate::error::FiberError;
use crate::kernel::Kernel;
use crate::kernel::sphere::{SphereAverages, axisymmetric_stress_both, principal_both};
use crate::law::FiberLaw;
use crate::numeric::adaptive;
use crate::numeric::quadrature::carlson_rd;
use crate::numeric::roots::{Ad, GenericResidual, Tolerance, newton_in_bracket};
use crate::problems::uniaxial::{Stretch, UniaxialPoint, resolve};
use num_dual::{Dual64, DualNum};

/// Smallest `ln lx` searched (`lx = 1e-300`), free and held: the kernel takes the lateral
/// stretch itself ([`principal_both`], [`axisymmetric_stress_both`]; its strain `lx - 1`
/// rounds to `-1` below `1.1e-16`), and the virial kernel's closed-form buckled branch keeps the
/// layer at the transverse plane exact. Below `1e-300` the squares underflow.
const LN_LX_MIN: f64 = -690.7755278982137;

/// The axisymmetric stress averages of `F = diag(1 + e1, exp(x), exp(x))` from the exact axial
/// strain (its gap to the lock exact) and the lateral stretch itself.
fn lateral_averages<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e1: D,
    x: D,
) -> Result<[D; 3], FiberError> {
    let et = x.exp_m1();
    axisymmetric_stress_both(law, kernel, [e1, et], [e1 + 1.0, lateral_stretch(et, x)])
}

/// `exp(x)` given `et = exp(x) - 1`: `1 + et` above `x = -ln 2` (one transcendental fewer per
/// residual; exact enough there), `exp(x)` below, where `et` loses the stretch's digits.
fn lateral_stretch<D: Number>(et: D, x: D) -> D {
    if x.re() > -std::f64::consts::LN_2 {
        et + 1.0
    } else {
        x.exp()
    }
}

struct Lateral<'a, L> {
    law: &'a L,
    kernel: Kernel,
    e1: f64,
}

impl<L: FiberLaw> GenericResidual for Lateral<'_, L> {
    fn residual<D: Number>(&self, x: D) -> Result<D, FiberError> {
        Ok(lateral_averages(self.law, self.kernel, D::from(self.e1), x)?[1])
    }
}

/// `S3 = <P2(cos theta~)>` of the deformed directions of `diag(lz, lx, lx)` (module docs).
pub fn order_s3(lz: f64, lx: f64) -> f64 {
    let d = (lz - lx) * (lz + lx);
    let t = d / (lx * lx);
    let mean_c2 = if t.abs() < 0.2 {
        // <c~^2> = (1 + t) int_0^1 c^2/(1 + t c^2) dc = (1 + t) sum_k (-t)^k/(2k + 3), t = D/lx^2
        // (the closed forms cancel near the isotropic state; 25 terms reach 1e-18 at |t| < 0.2).
        let mut acc = 0.0;
        for k in (0..25).rev() {
            acc = acc * -t + 1.0 / (2 * k + 3) as f64;
        }
        (1.0 + t) * acc
    } else if d > 0.0 {
        let r = d.sqrt();
        lz * lz / d * (1.0 - lx / r * (r / lx).atan())
    } else {
        let r = (-d).sqrt();
        lz * lz / d * (1.0 - lx / r * (r / lx).atanh())
    };
    1.5 * mean_c2 - 0.5
}

/// One point of traction-free uniaxial stretch in 3D.
///
/// ```
/// use fibernet::{LinearLaw, Kernel, Stretch, problems::uniaxial_sphere::solve_uniaxial_sphere};
/// // Material-linear small strain: nu = lambda/(2 (lambda + mu)) = 1/4, E = 1/6 (MODEL.md §10).
/// let p = solve_uniaxial_sphere(&LinearLaw, Kernel::Virial, Stretch::Strain(1e-6)).unwrap();
/// approx::assert_relative_eq!(p.nu, 0.25, max_relative = 1e-5);
/// approx::assert_relative_eq!(p.e_zz, 1.0 / 6.0, max_relative = 1e-5);
/// ```
///
/// # Errors
/// As [`crate::problems::uniaxial::solve_uniaxial`] for the stretch;
/// [`FiberError::NoConvergence`] when no lateral stretch above `1e-300` balances the transverse
/// stress (astronomically close to the lock of a stiffening law, where `lx ~ delta^gamma`
/// collapses, MODEL.md §11); the kernel's errors.
pub fn solve_uniaxial_sphere<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    input: Stretch,
) -> Result<UniaxialPoint, FiberError> {
    let (e1, reduced, _) = resolve(law, input)?;
    let res = Lateral { law, kernel, e1 };
    let f = |x: f64| res.residual(x);
    // Bracket: lx = 1 is all taut (I_t > 0); step ln lx down until I_t < 0.
    let hi = (0.0, f(0.0)?);
    let mut lo_x = -(0.5 * e1.ln_1p()).clamp(1e-300, 0.5);
    let mut lo = (lo_x, f(lo_x)?);
    while lo.1 > 0.0 {
        if lo_x <= LN_LX_MIN {
            return Err(FiberError::NoConvergence {
                solver: "3D uniaxial lateral stretch",
                reason: format!(
                    "no lateral stretch above 1e-300 balances the transverse stress at lz = {} (below it the squared stretch underflows)",
                    1.0 + e1
                ),
            });
        }
        lo_x = (lo_x * 2.0).max(LN_LX_MIN);
        lo = (lo_x, f(lo_x)?);
    }
    let tol = Tolerance {
        abs: 1e-300,
        rel: 4.0 * f64::EPSILON,
    };
    let x = newton_in_bracket(
        Ad(Lateral { law, kernel, e1 }),
        0.5 * (lo.0 + hi.0),
        lo,
        hi,
        tol,
        "3D uniaxial lateral stretch",
    )?;
    assemble(law, kernel, e1, reduced, x)
}

fn assemble<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    e1: f64,
    reduced: Option<f64>,
    x: f64,
) -> Result<UniaxialPoint, FiberError> {
    let lz = 1.0 + e1;
    let lx = x.exp();
    let et = x.exp_m1();
    // Partials of I_t and of Sigma_zz = (lz/lx^2) I_a in e1 and in x, by dual numbers.
    let sigma = |e: Dual64, xx: Dual64| -> Result<(Dual64, Dual64), FiberError> {
        let r = lateral_averages(law, kernel, e, xx)?;
        Ok((r[1], (e + 1.0) * (xx * -2.0).exp() * r[0]))
    };
    let (it_e, sz_e) = sigma(Dual64::from(e1).derivative(), Dual64::from(x))?;
    let (it_x, sz_x) = sigma(Dual64::from(e1), Dual64::from(x).derivative())?;
    let dx_de = -it_e.eps / it_x.eps;
    let s_zz = sz_e.re;
    let tangent = sz_e.eps + sz_x.eps * dx_de;
    let fb = lateral_averages(law, kernel, e1, x)?[2];
    let ln_k = e1.ln_1p() - x;
    let ln_rho = -e1.ln_1p() - 2.0 * x;
    let ln = |v: f64| if v > 0.0 { v.ln() } else { f64::NAN };
    let point = UniaxialPoint {
        stretch: lz,
        strain: e1,
        reduced,
        lambda_x: lx,
        ln_lambda_x: x,
        k: ln_k.exp(),
        ln_k,
        nu: -et / e1,
        s: order_s3(lz, lx),
        rho: ln_rho.exp(),
        ln_rho,
        fb,
        // The crossover cone: cos alpha0 = c0 = fb (taut inside the cone about the axis).
        alpha0: fb.clamp(0.0, 1.0).acos(),
        sigma_zz: s_zz,
        ln_sigma_zz: ln(s_zz),
        e_zz: s_zz / e1,
        ln_e_zz: ln(s_zz / e1),
        e_tangent: tangent,
        ln_e_tangent: ln(tangent),
        dln_lambda_x: dx_de,
    };
    Ok(point)
}

/// A 3D sweep of `n` points of the axial strain `scale X_i`, `X_i` as in the 2D sweep
/// ([`crate::problems::uniaxial::sweep_points`]).
///
/// # Errors
/// [`FiberError::OutOfRange`] for `n = 0` or a bad scale; errors of the point solves.
pub fn sweep_uniaxial_sphere<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    n: usize,
    scale: f64,
) -> Result<Vec<UniaxialPoint>, FiberError> {
    if n == 0 || !(scale.is_finite() && scale > 0.0) {
        return Err(FiberError::OutOfRange {
            name: "points",
            range: "at least 1, with a finite positive strain scale",
            value: n as f64,
        });
    }
    crate::problems::uniaxial::sweep_points(n)
        .into_iter()
        .map(|xr| solve_uniaxial_sphere(law, kernel, Stretch::Strain(scale * xr)))
        .collect()
}

/// One point of stretch thinning in 3D: `F = diag(lz, 1, lx)` (axes `z, y, x`), `lz`
/// prescribed, `y` held, `lx` from `sigma_xx = 0` (MODEL.md §10, "Stretch thinning"). The keys of
/// [`UniaxialPoint`] (with `lambda_x` the free lateral stretch, `nu = (1 - lx)/(lz - 1)`,
/// `rho = 1/(lz lx)`, `Sigma_zz = (lz/lx) I_z`, `s` the order `S3` about the stretch axis,
/// `alpha0` the half-angle of the taut wedge about the held axis, with `fb = 1 - 2 alpha0/pi`),
/// and the stress that holds `y`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HeldPoint {
    /// The keys of a free uniaxial point.
    #[serde(flatten)]
    pub point: UniaxialPoint,
    /// The held stretch, 1.
    pub lambda_y: f64,
    /// The Cauchy stress `sigma_yy = I_y/(lz lx)` needed to hold `y` (units `rho0 c0`).
    pub sigma_yy: f64,
    /// Its tangent `d sigma_yy/d lz` along the path.
    pub dsigma_yy: f64,
}

struct HeldResidual<'a, L> {
    law: &'a L,
    kernel: Kernel,
    e1: f64,
}

/// The sphere averages of `F = diag(1 + e1, 1, exp(x))` from both the strains (the axial one
/// exact, so its gap to the lock is) and the stretches (a stretch under `1.1e-16` has no strain
/// form: `lx - 1` rounds to `-1`).
fn held_averages<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e1: D,
    x: D,
) -> Result<SphereAverages<D>, FiberError> {
    let et = x.exp_m1();
    principal_both(
        law,
        kernel,
        [e1, D::zero(), et],
        [e1 + 1.0, D::one(), lateral_stretch(et, x)],
    )
}

impl<L: FiberLaw> GenericResidual for HeldResidual<'_, L> {
    fn residual<D: Number>(&self, x: D) -> Result<D, FiberError> {
        Ok(held_averages(self.law, self.kernel, D::from(self.e1), x)?.i[2])
    }
}

/// `S3 = <P2(cos theta~)>` about the axis 1 of `diag(l1, l2, l3)`:
/// `<cos^2 theta~> = R_D(l2^-2, l3^-2, l1^-2)/(3 l1 l2 l3)` (Carlson; from
/// `<n_1^2/(n.A n)> = (1/2) int_0^inf (1 + a_1 t)^(-3/2) (1 + a_2 t)^(-1/2) (1 + a_3 t)^(-1/2) dt`,
/// `A = diag(l_i^2)`, the Gaussian form of the sphere average).
pub fn order_s3_general(l: [f64; 3]) -> f64 {
    let inv = |x: f64| 1.0 / (x * x);
    let rd = carlson_rd(inv(l[1]), inv(l[2]), inv(l[0]));
    0.5 * rd / (l[0] * l[1] * l[2]) - 0.5
}

/// `I_x(lz, 0+)`: the virial average `<T(e) n_x^2/|m|>` of `F = diag(lz, 1, lx)` in the limit
/// `lx -> 0`, at the axial strain `e1 = lz - 1` ([`held_collapse`]).
///
/// About the `x` axis, `n = (c, s cos phi, s sin phi)` (components `x, y, z`), and at `lx = 0`
/// `|m| = s L(phi)` with `L^2 = 1 + (lz^2 - 1) sin^2 phi`; with `c dc = -s ds` and
/// `s = sin t`,
///
/// ```text
/// I_x(lz, 0) = (2/pi) int_0^{pi/2} dphi (1/L) int_0^{pi/2} T(L sin t - 1) cos^2 t dt,
/// ```
///
/// the inner integral split at the crossover `sin t = 1/L` and at the law's taut kink, every
/// piece smooth; both by the adaptive panels of `numeric::adaptive`.
fn ix_collapsed<L: FiberLaw, D: Number>(law: &L, e1: D) -> Result<D, FiberError> {
    ix_collapsed_to(law, e1, 1e-10)
}

/// The sign of [`ix_collapsed`] (whether `e1` is at or beyond the collapse), with the outer
/// panel test loosened where the tight one cannot converge: close to the lock the inner
/// integrals' rounding, amplified by the lock's peak, makes the outer integrand jump by more
/// than a `1e-10` test tolerates on a tiny panel (and the law's own rounding near its pole
/// does the same to the inner integrand); there the average is large and positive and looser
/// tests decide its sign as surely.
fn collapsed_sign<L: FiberLaw>(law: &L, e1: f64) -> Result<f64, FiberError> {
    let mut last = None;
    for rtol in [1e-10, 1e-7, 1e-4] {
        match ix_collapsed_to(law, e1, rtol) {
            Ok(v) => return Ok(v),
            Err(e @ FiberError::NoConvergence { .. }) => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.expect("three attempts"))
}

/// Whether the axial strain `e1` is at or beyond the collapse (`I_x(lz, 0+) >= 0`), decided at
/// `e1` itself: with the gap to the lock formed exactly ([`ix_collapsed_to`]) the average is
/// resolved up to the last double below the lock.
fn beyond_collapse<L: FiberLaw>(law: &L, e1: f64) -> Result<bool, FiberError> {
    Ok(collapsed_sign(law, e1)? >= 0.0)
}

/// [`ix_collapsed`] with the outer panel test at `outer_rtol`.
///
/// Integrated in `p = pi/2 - phi` and `t' = pi/2 - t` (so `sin phi = cos p`,
/// `L^2 = 1 + (lz^2 - 1) cos^2 p`, `sin t = cos t'`): near a lock the tension's double pole sits
/// just beyond the corner `(p, t') = (0, 0)` (the direction of `z`), where both variables keep
/// their relative precision, and the gap to the lock is formed from its non-negative parts,
/// `eps* - e = (eps* - e1) + (lz - L) + L (1 - cos t')` with
/// `lz - L = (lz^2 - 1) sin^2 p/(lz + L)` and `1 - cos t' = 2 sin^2(t'/2)`: exact relative to
/// itself, since `eps* - e1` is exact for a double `e1` near `eps*`. (Formed as `eps* - e` it
/// carried the rounding of `e`, `~1e-17`, which at a gap of `1e-6` the pole's `1/gap^2` turned
/// into noise that no panel test passes: the Newton of [`held_collapse`] failed there.) The
/// peak of width `sqrt(eps* - e1)` at the corner is resolved by the panels' geometric refinement
/// toward both ends.
fn ix_collapsed_to<L: FiberLaw, D: Number>(
    law: &L,
    e1: D,
    outer_rtol: f64,
) -> Result<D, FiberError> {
    // The panel tests (`numeric::adaptive`): the accepted panels are far more accurate than the
    // difference tested; the outer test is the looser one, so that the inner integrals' own
    // rounding never keeps the outer panels refining.
    let inner_rtol = 1e-2 * outer_rtol;
    use std::f64::consts::FRAC_PI_2;
    let big = e1 * (e1 + 2.0); // lz^2 - 1
    let lz = e1 + 1.0;
    let kink = law.taut_kink();
    let lock_gap = law.lock_strain().map(|es| -e1 + es);
    let mut failure: Option<FiberError> = None;
    let mut outer = |p: D| -> [D; 1] {
        let (sp, cp) = p.sin_cos();
        let l = (big * cp * cp + 1.0).sqrt();
        // `L - 1 = (L^2 - 1)/(L + 1)` and the strain `e = L cos t' - 1 = (L - 1) - 2 L sin^2(t'/2)`
        // without the cancellation of `L cos t' - 1`: at small strain (a tiny `eta` collapses at
        // `lz - 1 ~ 1e-3`) that difference carries an absolute rounding of `1e-16`, above the
        // inner panel tests of an average of size `1e-8`.
        let lm1 = big * cp * cp / (l + 1.0);
        // The crossover `e = 0`: `sin^2(t'/2) = (L - 1)/(2L)`; taut for `t'` below it.
        let tc = if lm1.re() > 0.0 {
            (lm1 / (l * 2.0)).sqrt().asin() * 2.0
        } else {
            D::zero()
        };
        let mut breaks = vec![D::zero(), tc];
        if let Some(ks) = kink {
            let r = l.recip() * (1.0 + ks);
            if r.re() < 1.0 {
                breaks.push(r.acos());
            }
        }
        breaks.push(D::from(FRAC_PI_2));
        breaks.sort_by(|x, y| x.re().total_cmp(&y.re()));
        let tc_re = tc.re();
        let gap_axis = lock_gap.map(|g| g + big * sp * sp / (lz + l));
        let v = adaptive::integrate(&breaks, inner_rtol, &mut |t: D| {
            let st = t.sin();
            let h = (t * 0.5).sin();
            // `L (1 - cos t')`, in the strain and in the gap to the lock.
            let drop = l * h * h * 2.0;
            let e = lm1 - drop;
            let tension = if t.re() >= tc_re {
                e * law.buckled_ratio(e)
            } else {
                let gap = gap_axis.map(|g| g + drop);
                e * law.taut_ratio(e, gap)
            };
            [tension * st * st]
        });
        match v {
            Ok([v]) => [v / l],
            Err(err) => {
                failure.get_or_insert(err);
                [D::from(f64::NAN)]
            }
        }
    };
    let mut breaks = vec![D::zero()];
    if let Some(ks) = kink {
        // The meridian at which the largest strain L - 1 reaches the kink:
        // cos^2 p = ks (ks + 2)/(lz^2 - 1).
        let c2 = (D::from(ks) * (ks + 2.0)) / big;
        if c2.re() > 0.0 && c2.re() < 1.0 {
            breaks.push(c2.sqrt().acos());
        }
    }
    breaks.push(D::from(FRAC_PI_2));
    let r = adaptive::integrate(&breaks, outer_rtol, &mut outer);
    if let Some(err) = failure {
        return Err(err);
    }
    Ok(r?[0] * std::f64::consts::FRAC_2_PI)
}

struct Collapsed<'a, L> {
    law: &'a L,
}

impl<L: FiberLaw> GenericResidual for Collapsed<'_, L> {
    fn residual<D: Number>(&self, e1: D) -> Result<D, FiberError> {
        ix_collapsed(self.law, e1)
    }
}

/// The collapse of stretch thinning ([`held_collapse`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HeldCollapse {
    /// The collapse stretch `lz_c`.
    pub stretch: f64,
    /// `lz_c - 1`.
    pub strain: f64,
    /// `(lz_c - 1)/eps*` for a law with a lock.
    pub reduced: Option<f64>,
}

/// The collapse stretch of stretch thinning in 3D (virial kernel): the axial stretch `lz_c` at
/// which the free lateral stretch of `F = diag(lz, 1, lx)` reaches zero, `I_x(lz_c, 0+) = 0`.
///
/// As `lx -> 0` the virial average `I_x = <T n_x^2/|m|>` has a finite limit (the fibers near the
/// `x` axis give an integrable `1/|m|` point singularity on the sphere), which increases with
/// `lz` from `eta (1/3 - pi/4) < 0` at `lz = 1` (for the paper's law) and, for a law with a
/// lock, diverges (logarithmically) as `lz` reaches it. Its root `lz_c` bounds the equilibria:
/// for `lz < lz_c` a unique `lx > 0` balances the normal stress, and `lx -> 0` linearly as
/// `lz -> lz_c`; beyond it none does (the held fibers in the `y z` plane cannot shorten).
/// For linear fibers `I_x(lz, 0) = 1/3 - pi/(4 AGM(1, lz))`, so `AGM(1, lz_c) = 3 pi/4`,
/// `lz_c = 4.3088...`. With the unit kernel the limit is `-inf` (the buckled fibers near the
/// `x` axis give `int ds/s`): there is no collapse, and this returns `None`. It also returns
/// `None` when the limit is still negative at the largest double strain below a lock (the
/// divergence at the lock is only logarithmic, so for a stiff buckled branch the collapse may lie
/// closer to the lock than a double resolves): since the limit increases with `lz`, every
/// representable stretch below the lock then has an equilibrium. The limit is resolved up to
/// that last double (the gap to the lock is formed exactly, [`ix_collapsed_to`]); the root is
/// bracketed between probes at decades of the gap (`1 - X = 1e-1, ..., 1e-16`).
///
/// ```
/// use fibernet::{PaperLaw, Kernel, problems::uniaxial_sphere::held_collapse};
/// let c = held_collapse(&PaperLaw::new(0.05, 0.3).unwrap(), Kernel::Virial).unwrap().unwrap();
/// assert!(c.reduced.unwrap() > 0.9 && c.reduced.unwrap() < 0.92);
/// ```
///
/// # Errors
/// [`FiberError::NoConvergence`] if the quadrature or the root finder fails.
pub fn held_collapse<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
) -> Result<Option<HeldCollapse>, FiberError> {
    if kernel == Kernel::Unit {
        return Ok(None);
    }
    let f = |e: f64| ix_collapsed(law, e);
    let lo = (0.0, f(0.0)?);
    let fail = |why: String| FiberError::NoConvergence {
        solver: "3D stretch thinning collapse stretch",
        reason: why,
    };
    if lo.1 == 0.0 && law.stiffness_ratio() < 1e-300 {
        return Err(fail(format!(
            "eta = {:e} is so small that the collapsed normal stress eta (1/3 - pi/4) at lz = 1 underflows to 0 (the collapse strain would be about 1.656 eta^(2/5))",
            law.stiffness_ratio()
        )));
    }
    if lo.1 >= 0.0 {
        return Err(fail(format!(
            "the collapsed normal stress is {} >= 0 at lz = 1",
            lo.1
        )));
    }
    let mut lo = lo;
    let mut hi = None;
    if let Some(es) = law.lock_strain() {
        // Probes at gaps of decades to the lock, then the largest double below it: the average
        // increases with lz, so a negative value there proves that no representable stretch
        // below the lock collapses. The last negative probe is the bracket's low end.
        let last = f64::from_bits(es.to_bits() - 1);
        let probes = (1..=16)
            .map(|k| es * (1.0 - 10f64.powi(-k)))
            .chain(std::iter::once(last))
            .filter(|&e| e > 0.0 && e < es);
        for e in probes {
            if e <= lo.0 {
                continue;
            }
            let v = collapsed_sign(law, e)?;
            if v > 0.0 {
                hi = Some((e, v));
                break;
            }
            lo = (e, v);
        }
        if hi.is_none() {
            return Ok(None);
        }
    } else {
        let mut e = 1.0;
        while e <= 1e6 {
            let v = f(e)?;
            if v > 0.0 {
                hi = Some((e, v));
                break;
            }
            e *= 2.0;
        }
    }
    let mut hi = hi.ok_or_else(|| {
        fail("the collapsed normal stress stays negative up to the lock (or lz = 1e6)".into())
    })?;
    // A tiny `eta` collapses at a tiny strain (`lz_c - 1 = 1.656 eta^(2/5)` as `eta -> 0`, down
    // to `1e-120` at `eta = 1e-300`): narrow a bracket that starts at zero strain to one decade
    // first, so that Newton's method is not left with hundreds of bisections.
    while lo.0 == 0.0 && hi.0 > 1e-290 {
        let e = 0.1 * hi.0;
        let v = f(e)?;
        if v < 0.0 {
            lo = (e, v);
        } else {
            hi = (e, v);
        }
    }
    // To the last bits of the strain (`1 eps`, not the default `4 eps`): near a lock the gap
    // `eps* - e_c` (`2.6e-9` at `eta = 0.9`) is the meaningful quantity, and the collapsed
    // average, its gap formed exactly, is smooth there at the scale of one ulp of `e`.
    let tol = Tolerance {
        abs: 1e-300,
        rel: f64::EPSILON,
    };
    let e = newton_in_bracket(
        Ad(Collapsed { law }),
        0.5 * (lo.0 + hi.0),
        lo,
        hi,
        tol,
        "3D stretch thinning collapse stretch",
    )?;
    Ok(Some(HeldCollapse {
        stretch: 1.0 + e,
        strain: e,
        reduced: law.lock_strain().map(|es| e / es),
    }))
}

/// The error for an axial strain `e1` at or beyond the collapse.
fn collapse_error<L: FiberLaw>(law: &L, kernel: Kernel, e1: f64) -> FiberError {
    match held_collapse(law, kernel) {
        Ok(Some(c)) => FiberError::HeldCollapse {
            stretch: 1.0 + e1,
            collapse: c.stretch,
            reduced_note: c
                .reduced
                .map(|x| format!(", reduced (lz_c - 1)/eps* = {x}"))
                .unwrap_or_default(),
        },
        Ok(None) => FiberError::NoConvergence {
            solver: "3D stretch thinning lateral stretch",
            reason: format!("no collapse, yet no lateral stretch at lz = {}", 1.0 + e1),
        },
        Err(e) => e,
    }
}

/// One point of stretch thinning in 3D (the `y` direction held; [`HeldPoint`]).
///
/// ```
/// use fibernet::{LinearLaw, Kernel, Stretch, problems::uniaxial_sphere::solve_held_sphere};
/// // Material-linear small strain: sigma_xx = lambda (e_z + e_x) + 2 mu e_x = 0 with
/// // lambda = mu gives nu = 1/3 (MODEL.md §10).
/// let p = solve_held_sphere(&LinearLaw, Kernel::Virial, Stretch::Strain(1e-6)).unwrap();
/// approx::assert_relative_eq!(p.point.nu, 1.0 / 3.0, max_relative = 1e-5);
/// ```
///
/// # Errors
/// As [`solve_uniaxial_sphere`].
pub fn solve_held_sphere<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    input: Stretch,
) -> Result<HeldPoint, FiberError> {
    let (e1, reduced, _) = resolve(law, input)?;
    let res = HeldResidual { law, kernel, e1 };
    let f = |x: f64| res.residual(x);
    // An equilibrium exists only below the collapse stretch (virial kernel; `held_collapse`).
    if kernel == Kernel::Virial && beyond_collapse(law, e1)? {
        return Err(collapse_error(law, kernel, e1));
    }
    let hi = (0.0, f(0.0)?);
    let mut lo_x = -(0.5 * e1.ln_1p()).clamp(1e-300, 0.5);
    let mut lo = (lo_x, f(lo_x)?);
    while lo.1 > 0.0 {
        if lo_x <= LN_LX_MIN {
            return Err(FiberError::NoConvergence {
                solver: "3D stretch thinning lateral stretch",
                reason: format!(
                    "no lateral stretch in [1e-300, 1] balances the normal stress at lz = {}: at or beyond the collapse stretch of stretch thinning (here within rounding of it, or too close to the lock to resolve it)",
                    1.0 + e1
                ),
            });
        }
        lo_x = (lo_x * 2.0).max(LN_LX_MIN);
        lo = (lo_x, f(lo_x)?);
    }
    let tol = Tolerance {
        abs: 1e-300,
        rel: 4.0 * f64::EPSILON,
    };
    let x = newton_in_bracket(
        Ad(HeldResidual { law, kernel, e1 }),
        0.5 * (lo.0 + hi.0),
        lo,
        hi,
        tol,
        "3D stretch thinning lateral stretch",
    )?;
    let lz = 1.0 + e1;
    let lx = x.exp();
    let et = x.exp_m1();
    // (I_x, Sigma_zz = (lz/lx) I_z, sigma_yy = I_y/(lz lx)) by dual numbers in e1 and in x.
    let sigma = |e: Dual64, xx: Dual64| -> Result<[Dual64; 3], FiberError> {
        let r = held_averages(law, kernel, e, xx)?;
        let inv_lx = (-xx).exp();
        Ok([
            r.i[2],
            (e + 1.0) * inv_lx * r.i[0],
            r.i[1] * inv_lx / (e + 1.0),
        ])
    };
    let [ix_e, sz_e, sy_e] = sigma(Dual64::from(e1).derivative(), Dual64::from(x))?;
    let [ix_x, sz_x, sy_x] = sigma(Dual64::from(e1), Dual64::from(x).derivative())?;
    let dx_de = -ix_e.eps / ix_x.eps;
    let s_zz = sz_e.re;
    let tangent = sz_e.eps + sz_x.eps * dx_de;
    let fb = held_averages(law, kernel, e1, x)?.fb;
    let ln_k = e1.ln_1p() - x;
    let ln_rho = -e1.ln_1p() - x;
    let ln = |v: f64| if v > 0.0 { v.ln() } else { f64::NAN };
    // The taut wedge about the held axis: cos^2 alpha0 = (1 - lx^2)/(lz^2 - lx^2).
    let big_x = et * (2.0 + et);
    let alpha0 = (-big_x / (e1 * (2.0 + e1) - big_x))
        .sqrt()
        .clamp(0.0, 1.0)
        .acos();
    let point = UniaxialPoint {
        stretch: lz,
        strain: e1,
        reduced,
        lambda_x: lx,
        ln_lambda_x: x,
        k: ln_k.exp(),
        ln_k,
        nu: -et / e1,
        s: order_s3_general([lz, 1.0, lx]),
        rho: ln_rho.exp(),
        ln_rho,
        fb,
        alpha0,
        sigma_zz: s_zz,
        ln_sigma_zz: ln(s_zz),
        e_zz: s_zz / e1,
        ln_e_zz: ln(s_zz / e1),
        e_tangent: tangent,
        ln_e_tangent: ln(tangent),
        dln_lambda_x: dx_de,
    };
    Ok(HeldPoint {
        point,
        lambda_y: 1.0,
        sigma_yy: sy_e.re,
        dsigma_yy: sy_e.eps + sy_x.eps * dx_de,
    })
}

/// A sweep of stretch thinning, `n` points of the axial strain `scale X_i` (as
/// [`sweep_uniaxial_sphere`]).
///
/// # Errors
/// As [`sweep_uniaxial_sphere`].
pub fn sweep_held_sphere<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    n: usize,
    scale: f64,
) -> Result<Vec<HeldPoint>, FiberError> {
    if n == 0 || !(scale.is_finite() && scale > 0.0) {
        return Err(FiberError::OutOfRange {
            name: "points",
            range: "at least 1, with a finite positive strain scale",
            value: n as f64,
        });
    }
    crate::problems::uniaxial::sweep_points(n)
        .into_iter()
        .map(|xr| solve_held_sphere(law, kernel, Stretch::Strain(scale * xr)))
        .collect()
}
