//! The network stress of a diagonal deformation (MODEL.md §3, eq:stress, eq:Sxx, eq:cell_Srr,
//! eq:cell_Sphph).
//!
//! For `F = diag(l1, l2)` and the reference angle `a` measured from axis 1,
//! `m(a) = (l1 cos a, l2 sin a)`, `e(a) = |m| - 1`, the dimensionless Cauchy stress is
//!
//! ```text
//! Sigma_11 = (2/pi) (l1/l2) I_11,   Sigma_22 = (2/pi) (l2/l1) I_22,
//! I_11 = int_0^{pi/2} T(e) cos^2 a / |m|^p da,   I_22 = int_0^{pi/2} T(e) sin^2 a / |m|^p da,
//! ```
//!
//! with `p = 1` for the printed (virial) kernel `T m_i m_j / |m|` and `p = 2` for the unit-direction
//! kernel `T m_i m_j / |m|^2` (MODEL.md §3). The *reduced integrals* `I_11`, `I_22` are O(1) even
//! where the prefactors `l1/l2`, `l2/l1` overflow or underflow, so the uniaxial solver works with
//! them.
//!
//! How each piece is computed (see `docs/NUMERICS.md`):
//! * The integrand has a kink at the crossover angle `a0` (`|m(a0)| = 1`); each side is integrated
//!   on its own. `tan^2 a0 = E1/(-E2)` with `E_i = e_i (2 + e_i) = l_i^2 - 1`, free of cancellation.
//! * Strains are carried, not stretches: `|m|^2 - 1 = E1 cos^2 a + E2 sin^2 a` and
//!   `e = (|m|^2 - 1)/(|m| + 1)` keep full relative precision at strains of `1e-10` (MODEL.md §5).
//! * Taut side: Gauss–Legendre on `[0, a0]`. Near the lock the tension has a double pole at
//!   `a = i atanh(w)`, `w^2 = ((1+eps*)^2 - l1^2)/((1+eps*)^2 - l2^2)`; when that layer is thin the
//!   substitution `a = c sinh(tau)`, `c = atanh(w)`, makes the integrand smooth on the scale of
//!   `tau`. The gap `eps* - e = (eps* - e1) + (l1^2 - l2^2) sin^2 a/(l1 + |m|)` is formed without
//!   cancellation.
//! * Buckled side, linear branch `T = eta e`: the integrand is `eta (m_i m_j - m_i m_j/|m|)`
//!   (virial) or `eta (m_i m_j/|m| - m_i m_j/|m|^2)` (unit). When `l2/l1 < 1/2` (strong anisotropy,
//!   where the layer of width `l2/l1` at `a = pi/2` defeats quadrature) these are integrated in
//!   closed form with Carlson's `R_F`, `R_D` and elementary functions; for `l2/l1 < 1e-9` (down to
//!   `l2` below the smallest double, given through `ln l2`) by the logarithmic limit of those
//!   closed forms, whose neglected terms are `O((l2/l1)^2 ln(l2/l1))`. Otherwise Gauss–Legendre.
//!
//! Everything is generic over [`Number`], so the same code yields partial derivatives and tangent
//! moduli (`Dual64`, `DualSVec64<2>`, nested duals for second derivatives).

use crate::Number;
use crate::error::FiberError;
use crate::kinematics::Deformation;
use crate::law::FiberLaw;
use crate::numeric::adaptive;
use crate::numeric::quadrature::{carlson_rd, gauss_legendre};
use num_dual::DualSVec64;
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2};

/// Which stress integrand to use (INTERFACE.md `--kernel`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kernel {
    /// The printed virial form `T m_i m_j / |m|` (eq:stress without its extra `1/pi`): the default.
    #[default]
    Virial,
    /// The unit-direction form `T m_i m_j / |m|^2`, which reproduces the paper's quoted cell
    /// values (MODEL.md §3).
    Unit,
}

/// Below this ratio `l2/l1` the buckled side uses the closed forms (Carlson).
const CLOSED_FORM_RATIO: f64 = 0.5;
/// Below this ratio `l2/l1` the closed forms are replaced by their logarithmic limit.
const LOG_LIMIT_RATIO: f64 = 1e-9;
/// Gauss–Legendre order on an unmapped side.
const N_PLAIN: usize = 24;
/// A layer is mapped when its scale is below this fraction of the interval.
const MAP_FRACTION: f64 = 0.25;

/// The reduced integrals `I_11`, `I_22` of a deformation (module docs).
#[derive(Debug, Clone, Copy)]
pub struct ReducedIntegrals<D> {
    /// `int T cos^2 a / |m|^p da`.
    pub i11: D,
    /// `int T sin^2 a / |m|^p da`.
    pub i22: D,
}

/// The principal stresses `Sigma_11`, `Sigma_22` (normalized by `rho0 c0`).
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Stress<D> {
    /// `Sigma_11`.
    pub s11: D,
    /// `Sigma_22`.
    pub s22: D,
}

/// The reduced integrals `I_11`, `I_22` (module docs) for any law and kernel.
///
/// # Errors
/// [`FiberError::NotFinite`], [`FiberError::NonPositiveStretch`] for bad stretches;
/// [`FiberError::BeyondLock`] if a principal stretch reaches `1 + eps*`;
/// [`FiberError::Unsupported`] for the unit kernel with `l2` below `1e-300`.
pub fn reduced_integrals<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
) -> Result<ReducedIntegrals<D>, FiberError> {
    def.validate(law)?;
    if def.q1.re() < def.q2.re() {
        let r = reduced_integrals_ordered(law, kernel, &def.swapped())?;
        return Ok(ReducedIntegrals {
            i11: r.i22,
            i22: r.i11,
        });
    }
    reduced_integrals_ordered(law, kernel, def)
}

/// The stress `Sigma_11`, `Sigma_22` of `F = diag(l1, l2)` (MODEL.md §3).
///
/// ```
/// use fibernet::{PaperLaw, Deformation, kernel::stress::{stress, Kernel}};
/// // Material-linear small strain: Sigma = C : eps with C_1111 = 3/8, C_1122 = 1/8 (eq:Ctensor).
/// let law = PaperLaw::material_linear();
/// let s = stress(&law, Kernel::Virial, &Deformation::from_strains(1e-8, 0.0)).unwrap();
/// approx::assert_relative_eq!(s.s11 / 1e-8, 0.375, max_relative = 1e-7);
/// approx::assert_relative_eq!(s.s22 / 1e-8, 0.125, max_relative = 1e-7);
/// ```
///
/// # Errors
/// As [`reduced_integrals`].
pub fn stress<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
) -> Result<Stress<D>, FiberError> {
    let r = reduced_integrals(law, kernel, def)?;
    let l1 = def.e1 + 1.0;
    let l2 = def.l2;
    Ok(Stress {
        s11: r.i11 * l1 / l2 * FRAC_2_PI,
        s22: r.i22 * l2 / l1 * FRAC_2_PI,
    })
}

/// Tangent stiffness `dSigma_i/dl_j` (a 2x2 matrix, row `i`, column `j`) of `F = diag(l1, l2)`, by
/// dual numbers; `[0][0]` is `C_rr` and `[1][1]` is `C_pp` of eq:tangent_moduli.
///
/// # Errors
/// As [`reduced_integrals`].
pub fn tangent_stiffness<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    l1: f64,
    l2: f64,
) -> Result<[[f64; 2]; 2], FiberError> {
    type D2 = DualSVec64<2>;
    let x = D2::from_re(l1 - 1.0).derivative(0);
    let y = D2::from_re(l2 - 1.0).derivative(1);
    let s = stress(law, kernel, &Deformation::from_strains(x, y))?;
    let g = |d: D2| {
        let v = d
            .eps
            .unwrap_generic(nalgebra::Const::<2>, nalgebra::Const::<1>);
        [v[0], v[1]]
    };
    Ok([g(s.s11), g(s.s22)])
}

/// Network strain energy per reference area, `W = (2/pi) int_0^{pi/2} U(e(a)) da` (MODEL.md §3), by
/// Gauss–Legendre on each side of `a0`. Meant for moderate deformations (it is the independent
/// check `Sigma_11 = (dW/dl1)/l2`, `Sigma_22 = (dW/dl2)/l1` in the tests), not for layers.
///
/// # Errors
/// As [`reduced_integrals`].
pub fn energy_density<L: FiberLaw, D: Number>(
    law: &L,
    def: &Deformation<D>,
) -> Result<D, FiberError> {
    def.validate(law)?;
    let d = if def.q1.re() < def.q2.re() {
        def.swapped()
    } else {
        *def
    };
    let a0 = d.crossover();
    if law.adaptive_quadrature() {
        let [w] = adaptive_sides(law, &d, a0, |e, _, _, _, _, _| [law.energy(e)])?;
        return Ok(w * FRAC_2_PI);
    }
    let rule = gauss_legendre(64);
    let mut w = D::zero();
    let mut side = |lo: D, hi: D| {
        let half = (hi - lo) * 0.5;
        let mid = (hi + lo) * 0.5;
        for &(x, wt) in rule {
            let a = mid + half * x;
            let (s, c) = a.sin_cos();
            let big = (d.b1 * c * c + d.b2 * s * s) * d.s;
            let m = (big + 1.0).sqrt();
            let e = big / (m + 1.0);
            w += law.energy(e) * half * wt;
        }
    };
    side(D::zero(), a0);
    side(a0, D::from(FRAC_PI_2));
    Ok(w * FRAC_2_PI)
}

fn reduced_integrals_ordered<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
) -> Result<ReducedIntegrals<D>, FiberError> {
    let a0 = def.crossover();
    if law.adaptive_quadrature() {
        return reduced_integrals_adaptive(law, kernel, def, a0);
    }
    let (t11, t22) = taut_side(law, kernel, def, a0);
    let (b11, b22) = buckled_side(law, kernel, def, a0)?;
    Ok(ReducedIntegrals {
        i11: t11 + b11,
        i22: t22 + b22,
    })
}

/// Relative accuracy of the adaptive path (laws with [`FiberLaw::adaptive_quadrature`]).
pub(crate) const ADAPTIVE_RTOL: f64 = 1e-14;

/// The taut side's breakpoints in the reference angle of an ordered deformation (`l1 >= l2`):
/// `0`, the angle where the strain is the law's taut kink (if it is on the taut side), `a0`.
fn taut_breaks<L: FiberLaw, D: Number>(law: &L, def: &Deformation<D>, a0: D) -> Vec<D> {
    let mut breaks = vec![D::zero()];
    if let Some(es) = law.taut_kink() {
        // |m| = 1 + es at tan^2 a = (E1 - Es)/(Es - E2), E_i = l_i^2 - 1, Es = es (2 + es).
        let big_s = es * (2.0 + es);
        let (e1, e2) = (def.b1 * def.s, def.b2 * def.s);
        if e2.re() < big_s && big_s < e1.re() {
            let a_s = (e1 - big_s).sqrt().atan2((-e2 + big_s).sqrt());
            if a_s.re() < a0.re() {
                breaks.push(a_s);
            }
        }
    }
    breaks.push(a0);
    breaks
}

/// The adaptive path (a law with exponential layers, [`FiberLaw::adaptive_quadrature`]) of an
/// ordered deformation: `int_0^{pi/2} f` of the integrand values `f(e, taut, c^2, s^2, |m|^2,
/// |m|)`, the taut side in the angle `a` from axis 1 (split at the law's kink), the buckled side
/// in `b = pi/2 - a`, so that the layer of width `l2/l1` at `a = pi/2` is resolved however thin
/// (`b` keeps its relative precision near zero). `|m|^2` is formed from strains on the taut
/// side and as `l1^2 cos^2 a + l2^2 sin^2 a` on the buckled one when `l2 < 1/2`.
fn adaptive_sides<L: FiberLaw, D: Number, const K: usize>(
    law: &L,
    def: &Deformation<D>,
    a0: D,
    f: impl Fn(D, bool, D, D, D, D) -> [D; K],
) -> Result<[D; K], FiberError> {
    let taut = adaptive::integrate(&taut_breaks(law, def, a0), ADAPTIVE_RTOL, &mut |a: D| {
        let (sn, cs) = a.sin_cos();
        let (c2, s2) = (cs * cs, sn * sn);
        let bb = def.b1 * c2 + def.b2 * s2;
        let mm = bb * def.s + 1.0;
        let m = mm.sqrt();
        f(def.s * (bb / (m + 1.0)), true, c2, s2, mm, m)
    })?;
    let b0 = -a0 + FRAC_PI_2;
    let l1 = def.e1 + 1.0;
    let deep = def.l2.re() < 0.5 && def.s.re() == 1.0;
    let (l1sq, l2sq) = (l1 * l1, def.l2 * def.l2);
    let buckled = adaptive::integrate(&[D::zero(), b0], ADAPTIVE_RTOL, &mut |b: D| {
        let (sn, cs) = b.sin_cos();
        let (c2, s2) = (sn * sn, cs * cs); // cos^2 a = sin^2 b
        if deep {
            let mm = l1sq * c2 + l2sq * s2;
            let m = mm.sqrt();
            f(m - 1.0, false, c2, s2, mm, m)
        } else {
            let bb = def.b1 * c2 + def.b2 * s2;
            let mm = bb * def.s + 1.0;
            let m = mm.sqrt();
            f(def.s * (bb / (m + 1.0)), false, c2, s2, mm, m)
        }
    })?;
    Ok(std::array::from_fn(|k| taut[k] + buckled[k]))
}

/// The reduced integrals by adaptive panels (a law with exponential layers), split at the
/// crossover and at the law's taut kink.
fn reduced_integrals_adaptive<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
    a0: D,
) -> Result<ReducedIntegrals<D>, FiberError> {
    let inv_s = def.s.recip();
    let [i11, i22] = adaptive_sides(law, def, a0, |e, taut, c2, s2, mm, m| {
        // The side decides the branch, not the sign of a rounded strain; T/s (scaled strains).
        let t = if taut {
            e * law.taut_ratio(e, None)
        } else {
            e * law.buckled_ratio(e)
        } * inv_s;
        let w = match kernel {
            Kernel::Virial => t / m,
            Kernel::Unit => t / mm,
        };
        [w * c2, w * s2]
    })?;
    Ok(ReducedIntegrals { i11, i22 })
}

/// Parameters of an integration variable over `[0, len]` in which a layer of scale `c` at `0` is
/// resolved by `x = c sinh(tau)`.
#[derive(Clone, Copy)]
enum Map {
    Plain,
    Sinh(f64),
    /// Plain, in panels graded geometrically toward the far end, where a singularity sits at
    /// distance `d` (this value) from the interval: the panel next to it has width `3 d` and each
    /// next one is 4 times wider, so every panel sees the singularity at 2/3 of its half-width
    /// and the rule converges at the same rate on all of them.
    Graded(f64),
}

/// Gauss–Legendre quadrature over an angle `theta` in `[0, len]`, handing `f` the values
/// `(cos^2 theta, sin^2 theta, weight)` at each node (the weight includes the Jacobian of the map).
///
/// Unmapped, the variable is `t = tan(theta/2)`: `cos theta = (1 - t^2)/(1 + t^2)`,
/// `sin theta = 2t/(1 + t^2)`, `dtheta = 2 dt/(1 + t^2)`, so the nodes cost no trigonometric
/// function (the map is analytic on `[0, pi/2]`, which keeps the convergence of the rule). With a
/// layer of scale `c` at `theta = 0`, `theta = c sinh(tau)`.
/// Gauss–Legendre in `t = tan(theta/2)` over `[t_lo, t_hi]` (see [`for_each_node`]). A function
/// of its own, always inlined: as a closure the compiler kept it out of line, a call per node.
#[inline(always)]
fn tan_half_panel<D: Number>(t_lo: D, t_hi: D, f: &mut impl FnMut(D, D, D)) {
    let half = (t_hi - t_lo) * 0.5;
    for &(x, w) in gauss_legendre(N_PLAIN) {
        let t = t_lo + half * (1.0 + x);
        let t2 = t * t;
        let inv = (t2 + 1.0).recip();
        let c = (-t2 + 1.0) * inv;
        let sn = t * inv * 2.0;
        f(c * c, sn * sn, inv * half * (2.0 * w));
    }
}

#[inline(always)]
fn for_each_node<D: Number>(len: D, map: Map, mut f: impl FnMut(D, D, D)) {
    match map {
        Map::Plain => tan_half_panel(D::zero(), (len * 0.5).tan(), &mut f),
        Map::Graded(d) => {
            let len_r = len.re();
            let mut hi = (len * 0.5).tan();
            let mut width = 3.0 * d;
            while width < len_r {
                let lo = D::from((0.5 * (len_r - width)).tan());
                tan_half_panel(lo, hi, &mut f);
                hi = lo;
                width *= 4.0;
            }
            tan_half_panel(D::zero(), hi, &mut f);
        }
        Map::Sinh(c) => {
            // The layer sits at theta = i c, i.e. t = tan(theta/2) = i tanh(c/2): map
            // t = c_t sinh(tau) with c_t = tanh(c/2), still free of trigonometric functions.
            let ct = (0.5 * c).tanh();
            let t_end = (len * 0.5).tan();
            let tau0 = (t_end / ct).asinh();
            let n = match tau0.re() {
                t if t <= 4.5 => 24,
                t if t <= 7.0 => 32,
                t if t <= 11.0 => 48,
                _ => 64,
            };
            let half = tau0 * 0.5;
            for &(x, w) in gauss_legendre(n) {
                let tau = half * (1.0 + x);
                let em = tau.exp_m1();
                let ep = em + 1.0;
                let sinh = em * (em + 2.0) / ep * 0.5;
                let cosh = (ep + ep.recip()) * 0.5;
                let t = sinh * ct;
                let t2 = t * t;
                let inv = (t2 + 1.0).recip();
                let cs = (-t2 + 1.0) * inv;
                let sn = t * inv * 2.0;
                f(cs * cs, sn * sn, inv * cosh * ct * half * (2.0 * w));
            }
        }
    }
}

fn taut_side<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
    a0: D,
) -> (D, D) {
    let mut p11 = D::zero();
    let mut p22 = D::zero();
    if a0.re() <= 0.0 {
        return (p11, p22);
    }
    let l1 = def.e1 + 1.0;
    let diff = def.b1 - def.b2; // (l1^2 - l2^2)/s
    let lock = law.lock_strain();
    let mut map = Map::Plain;
    if let Some(es) = lock {
        let (e1, e2) = (def.e1.re(), def.e2.re());
        let gap1 = def.gap1.map_or(es - e1, |g| g.re());
        let d = gap1 * (2.0 + es + e1);
        let g = (es - e2) * (2.0 + es + e2);
        let c = (d / g).sqrt().atanh();
        if c < MAP_FRACTION * a0.re() {
            map = Map::Sinh(c);
        }
    }
    if matches!(map, Map::Plain) {
        // The branch point of |m| at a = pi/2 + i atanh(l2/l1) near the end of [0, a0] (large
        // l1 without a lock): panels graded toward it.
        let a0r = a0.re();
        let d = (FRAC_PI_2 - a0r).hypot((def.l2.re() / l1.re()).min(0.999_999).atanh());
        if d < 0.3 * a0r {
            map = Map::Graded(d);
        }
    }
    let gap0 = lock.map(|es| def.gap1.unwrap_or_else(|| -def.e1 + es));
    for_each_node(a0, map, |c2, s2, w| {
        let bb = def.b1 * c2 + def.b2 * s2; // (|m|^2 - 1)/s
        let mm = bb * def.s + 1.0;
        let m = mm.sqrt();
        let phi = bb / (m + 1.0); // e/s
        let gap = gap0.map(|g0| g0 + diff * def.s * s2 / (l1 + m));
        let t = phi * law.taut_ratio(def.s * phi, gap);
        let f = match kernel {
            Kernel::Virial => t / m,
            Kernel::Unit => t / mm,
        } * w;
        p11 += f * c2;
        p22 += f * s2;
    });
    (p11, p22)
}

fn buckled_side<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    def: &Deformation<D>,
    a0: D,
) -> Result<(D, D), FiberError> {
    let b0 = -a0 + FRAC_PI_2;
    if b0.re() <= 0.0 {
        return Ok((D::zero(), D::zero()));
    }
    let l1 = def.e1 + 1.0;
    let ratio = def.l2.re() / l1.re();
    if let Some(eta) = law.buckled_linear_stiffness()
        && ratio < CLOSED_FORM_RATIO
    {
        return buckled_closed_form(eta, kernel, def, a0, b0, ratio);
    }
    // Quadrature in b = pi/2 - a on [0, b0]; a layer of width ~ atanh(l2/l1) at b = 0.
    let c = ratio.min(0.999_999).atanh();
    let map = if c < MAP_FRACTION * b0.re() {
        Map::Sinh(c)
    } else {
        Map::Plain
    };
    // Deep in the buckled wedge (l2 < 1/2, near a = pi/2) `1 + bb` cancels (to nothing when
    // l2^2 is below the rounding of 1): form |m|^2 = l1^2 cos^2 a + l2^2 sin^2 a directly, and
    // e = |m| - 1. Strains are O(1) then, so the deformation is unscaled (s = 1) and the absolute
    // error of e near the crossover, where T is small, is that of a double.
    // Deep in the buckled wedge (l2 < 1/2, near a = pi/2) `1 + bb` cancels (to nothing when
    // l2^2 is below the rounding of 1): form |m|^2 = l1^2 cos^2 a + l2^2 sin^2 a directly, and
    // e = |m| - 1. Strains are O(1) then, so the deformation is unscaled (s = 1), and near the
    // crossover, where T is small, e keeps the absolute error of a double. Two loops, so that the
    // ordinary one stays as lean as it was (a branch per node cost 40 % of a uniaxial point).
    let deep = def.l2.re() < 0.5 && def.s.re() == 1.0;
    let mut p11 = D::zero();
    let mut p22 = D::zero();
    if deep {
        let (l1sq, l2sq) = (l1 * l1, def.l2 * def.l2);
        for_each_node(b0, map, |cb2, sb2, w| {
            let (c2, s2) = (sb2, cb2); // cos^2 a = sin^2 b, sin^2 a = cos^2 b
            let mm = l1sq * c2 + l2sq * s2;
            let m = mm.sqrt();
            let f = buckled_weight(law, kernel, def.s, mm, m, m - 1.0) * w;
            p11 += f * c2;
            p22 += f * s2;
        });
    } else {
        for_each_node(b0, map, |cb2, sb2, w| {
            let (c2, s2) = (sb2, cb2);
            let bb = def.b1 * c2 + def.b2 * s2;
            let mm = bb * def.s + 1.0;
            let m = mm.sqrt();
            let f = buckled_weight(law, kernel, def.s, mm, m, bb / (m + 1.0)) * w;
            p11 += f * c2;
            p22 += f * s2;
        });
    }
    Ok((p11, p22))
}

/// `T/|m|^p` of a buckled fiber at `|m|^2 = mm`, strain `e = s phi`.
#[inline(always)]
fn buckled_weight<L: FiberLaw, D: Number>(law: &L, kernel: Kernel, s: D, mm: D, m: D, phi: D) -> D {
    let t = phi * law.buckled_ratio(s * phi);
    match kernel {
        Kernel::Virial => t / m,
        Kernel::Unit => t / mm,
    }
}

/// Closed form of the buckled side for `T = eta e` (module docs; derivation in
/// `docs/NUMERICS.md`).
fn buckled_closed_form<D: Number>(
    eta: f64,
    kernel: Kernel,
    def: &Deformation<D>,
    a0: D,
    b0: D,
    ratio: f64,
) -> Result<(D, D), FiberError> {
    let l1 = def.e1 + 1.0;
    let l2 = def.l2;
    let (s0, c0) = a0.sin_cos();
    let sc = s0 * c0 * 0.5;
    let int_s2 = b0 * 0.5 + sc; // int_{a0}^{pi/2} sin^2
    let int_c2 = b0 * 0.5 - sc; // int_{a0}^{pi/2} cos^2
    let (js, jc) = if ratio < LOG_LIMIT_RATIO {
        // int sin^2/|m| ~ [ln(4 tan(b0/2)) - ln(l2/l1) - (1 - cos b0)]/l1, int cos^2/|m| ~ (1 - cos b0)/l1.
        let ln_r = def.ln_l2() - l1.ln();
        let one_minus = -s0 + 1.0;
        let js = ((c0 * 4.0 / (s0 + 1.0)).ln() - ln_r - one_minus) / l1;
        (js, one_minus / l1)
    } else {
        let l1sq = l1 * l1;
        let l2sq = l2 * l2;
        let m0sq = l1sq * c0 * c0 + l2sq * s0 * s0;
        let complete = carlson_rd(D::zero(), l2sq, l1sq);
        let js = if s0.re() > 0.0 {
            (complete - s0 * s0 * s0 * carlson_rd(l1sq * c0 * c0, m0sq, l1sq)) * l1sq / 3.0
        } else {
            complete * l1sq / 3.0
        };
        let jc = l2sq * c0 * c0 * c0 / 3.0 * carlson_rd(l2sq * s0 * s0, m0sq, l2sq);
        (js, jc)
    };
    // The closed forms are of the unscaled integrals; the kernel returns them divided by s.
    let eta = def.s.recip() * eta;
    match kernel {
        Kernel::Virial => Ok(((int_c2 - jc) * eta, (int_s2 - js) * eta)),
        Kernel::Unit => {
            if l2.re() < 1e-300 {
                return Err(FiberError::Unsupported {
                    what: "the unit kernel with l2 below 1e-300",
                });
            }
            let l1sq = l1 * l1;
            let l2sq = l2 * l2;
            let at = (l1 * c0).atan2(l2 * s0);
            let den = l1sq - l2sq;
            let ks = (l1 / l2 * at - b0) / den;
            let kc = (b0 - l2 / l1 * at) / den;
            Ok(((jc - kc) * eta, (js - ks) * eta))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::{LinearLaw, PaperLaw};
    use approx::assert_relative_eq;

    #[test]
    fn isotropic_linear_moduli() {
        // eq:Ctensor: Sigma_11 = (3/8) e1 + (1/8) e2 at small strain (material-linear).
        let law = LinearLaw;
        let (e1, e2) = (2e-9, -0.5e-9);
        let s = stress(&law, Kernel::Virial, &Deformation::from_strains(e1, e2)).unwrap();
        assert_relative_eq!(s.s11, 0.375 * e1 + 0.125 * e2, max_relative = 1e-8);
        assert_relative_eq!(s.s22, 0.125 * e1 + 0.375 * e2, max_relative = 1e-8);
    }

    #[test]
    fn swapping_axes_swaps_stresses() {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        let a = stress(&law, Kernel::Virial, &Deformation::from_strains(0.1, -0.2)).unwrap();
        let b = stress(&law, Kernel::Virial, &Deformation::from_strains(-0.2, 0.1)).unwrap();
        assert_relative_eq!(a.s11, b.s22, max_relative = 1e-14);
        assert_relative_eq!(a.s22, b.s11, max_relative = 1e-14);
    }

    #[test]
    fn closed_form_and_quadrature_agree_at_the_switch() {
        // Just above and below l2/l1 = 1/2 the two buckled-side methods must agree.
        let law = PaperLaw::new(0.3, 1.0).unwrap();
        for kernel in [Kernel::Virial, Kernel::Unit] {
            let e1 = 0.2;
            let l2a = 0.5 * 1.2 * (1.0 + 1e-12);
            let l2b = 0.5 * 1.2 * (1.0 - 1e-12);
            let a =
                reduced_integrals(&law, kernel, &Deformation::from_strains(e1, l2a - 1.0)).unwrap();
            let b =
                reduced_integrals(&law, kernel, &Deformation::from_strains(e1, l2b - 1.0)).unwrap();
            assert_relative_eq!(a.i11, b.i11, max_relative = 1e-11);
            assert_relative_eq!(a.i22, b.i22, max_relative = 1e-11);
        }
    }

    #[test]
    fn log_limit_joins_closed_form() {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        let e1 = 0.25;
        let x_hi = (1.25f64 * 1.0000001e-9).ln();
        let x_lo = (1.25f64 * 0.9999999e-9).ln();
        let a = reduced_integrals(
            &law,
            Kernel::Virial,
            &Deformation::from_strain_and_log_stretch(e1, x_hi),
        )
        .unwrap();
        let b = reduced_integrals(
            &law,
            Kernel::Virial,
            &Deformation::from_strain_and_log_stretch(e1, x_lo),
        )
        .unwrap();
        // The two differ by the true change over the interval, ~1e-7 relative of the log term.
        assert_relative_eq!(a.i22, b.i22, max_relative = 1e-7);
        assert_relative_eq!(a.i11, b.i11, max_relative = 1e-12);
    }

    #[test]
    fn rejects_lock_and_bad_stretches() {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        assert!(matches!(
            stress(&law, Kernel::Virial, &Deformation::from_strains(0.3, -0.1)),
            Err(FiberError::BeyondLock { .. })
        ));
        assert!(matches!(
            stress(&law, Kernel::Virial, &Deformation::from_strains(0.1, -1.0)),
            Err(FiberError::NonPositiveStretch { .. })
        ));
        assert!(matches!(
            stress(
                &law,
                Kernel::Virial,
                &Deformation::from_strains(f64::NAN, -0.1)
            ),
            Err(FiberError::NotFinite { .. })
        ));
    }
}
