//! The orientation averages over the unit sphere (three dimensions; MODEL.md §10, NUMERICS.md
//! "Three dimensions").
//!
//! Fiber directions `n` are isotropic on the unit sphere. In the principal frame of `F^T F`, with
//! principal stretches `l_i` and strains `e_i = l_i - 1`, `m = F n` has
//! `|m|^2 = sum_i l_i^2 n_i^2`, the fiber strain is `e = |m| - 1`, and the averages
//! (`<.> = (1/4 pi) int dOmega`) this module computes are
//!
//! ```text
//! W   = <U(e)>                       (energy per reference volume, units rho0 c0)
//! I_i = <T(e) n_i^2 / |m|^p>         (p = 1 virial, p = 2 unit kernel)
//! fb  = <[e < 0]>                    (buckled fraction)
//! ```
//!
//! from which the principal Cauchy stresses are `sigma_i = l_i^2 I_i / J` and, for the virial
//! kernel, `dW/dl_i = l_i I_i` (the second Piola–Kirchhoff stress is `Q diag(I_i) Q^T`).
//!
//! **Axisymmetric** (`l_b = l_c`, the axis `a`): with `c = cos theta` from the axis,
//! `|m|^2 - 1 = E_t + (E_a - E_t) c^2`, `E_i = l_i^2 - 1 = e_i (2 + e_i)` (no cancellation at
//! small strain), and `<.> = int_0^1 dc`: one integral, split at the crossover cone
//! `c0^2 = -E_t/(E_a - E_t)` (a kink of the integrand) and at the cone where the strain is the
//! law's taut kink, each piece by adaptive Gauss–Legendre panels (`numeric::adaptive`), which
//! also resolve the lock's double pole near `c = 1` and the layer of width `l_t/l_a` at `c = 0`.
//!
//! **General** (three distinct stretches): with `n = (c, s cos phi, s sin phi)` about axis `a`,
//! `|m|^2 = l_a^2 c^2 + l_phi^2 (1 - c^2)`, `l_phi^2 = l_b^2 cos^2 phi + l_c^2 sin^2 phi`: the
//! inner integral over `c` is the axisymmetric one with the transverse stretch `l_phi`, and
//! `W = <W_axi(l_a, l_phi)>_phi`, `I_a = <J_a>_phi`, `I_b = <J_t cos^2 phi>_phi`,
//! `I_c = <J_t sin^2 phi>_phi`. The outer average of a smooth `pi`-periodic even function is
//! taken by the trapezoidal rule on `[0, pi/2]` with doubling (spectrally accurate). The axis is
//! the stretch whose `E_i` differs in sign from the other two, so that the crossover cone exists
//! for every `phi` and moves smoothly with it (no cone opening at some `phi` to make the
//! outer integrand non-smooth). The number of trapezoidal nodes is set a priori from the
//! analytic strip (`trapezoid_intervals`); the doubling trapezoid and adaptive panels remain the
//! fallbacks.
//!
//! **Split** (a law whose buckled branch is linear, `T = eta e`, the virial kernel; used at a
//! squared stretch below `1/4` and on the general path at strains above `0.05`): the buckled
//! branch continued over the whole sphere is averaged in closed form (`buckled_sphere`: Carlson's
//! `R_F`, `R_D`; `buckled_axisymmetric`: elementary, from the stretches themselves), and the
//! quadratures take only the difference on the taut pieces, where `|m| >= 1`. The `1/|m|` point
//! singularity of a vanishing stretch is then entirely the closed form's, which has the finite
//! limit (`a_i R_D(.., a_i) -> 0`) or, with two equal vanishing stretches, the logarithm; and
//! the general case costs half the inner evaluations. With a zero principal strain the split
//! average is taken about the stretched axis (`zero_strain_split`). [`principal_stretches`]
//! takes stretches below `1.1e-16`, which have no strain in double. The unit kernel refuses a
//! principal stretch below [`UNIT_MIN_STRETCH`] (its averages diverge).

use crate::Number;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::MAX_STRAIN;
use crate::law::FiberLaw;
use crate::numeric::adaptive;
use crate::numeric::quadrature::{GL_ORDERS, carlson_rd, carlson_rf, gauss_legendre};

/// The panel test of each inner integral: a panel is accepted when its 16-point value and the sum
/// on its halves agree to this fraction of the integral's norm (shared by width). The accepted
/// halves are far more accurate than the difference tested: on a piece where the integrand is
/// analytic (every piece: the kinks are breakpoints) halving a panel squares the convergence
/// factor of the rule, so a difference of `1e-10` leaves an error below `1e-16` (the references
/// confirm `<= 1e-15`, `tests/sphere.rs`).
const INNER_RTOL: f64 = 1e-10;
/// Relative accuracy of the outer (phi) average.
const OUTER_RTOL: f64 = 2e-14;
/// Target of `exp(-a N)` for the a-priori trapezoidal count of the outer average
/// (`trapezoid_intervals`), without a margin on `a`: the singularities are branch points
/// (`c0 ~ E_t^(1/2)` in `fb`, `E_t^(3/2)` in the stresses) of bounded size. Measured: at
/// `(0.2, 0.1, -0.3)` the error is `exp(-a N)` itself (`a = 1.70`: `3.8e-13` of the norm at
/// `N = 18`, `1e-14` at 20), at the bench case `(0.15, -0.05, -0.2)` (`a = 1.155`) it is below
/// `4e-16` from `N = 26`. `1e-15` takes 16 nodes there (it was 18 with `exp(-0.9 a N)`).
const OUTER_TOL: f64 = 1e-15;
/// Largest number of trapezoidal outer nodes before the adaptive fallback.
const TRAPEZOID_MAX: usize = 256;

/// The orientation averages of one deformation over the sphere, in the principal frame.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SphereAverages<D> {
    /// `W = <U(e)>`.
    pub energy: D,
    /// `I_i = <T n_i^2/|m|^p>` along each principal axis (module docs).
    pub i: [D; 3],
    /// Buckled fraction `<[e < 0]>`.
    pub fb: D,
}

/// The distance `eps* - e` of a fiber's strain to the lock, for one inner integral, without
/// cancellation: with `l_max` the largest principal stretch and `g0 = eps* - e_max` (exact for a
/// strain given as a double near `eps*`, by Sterbenz), `eps* - e = g0 + (l_max^2 - |m|^2)/(l_max
/// + |m|)` and `l_max^2 - |m|^2 = da c^2 + dt (1 - c^2)` with `da = E_max - E_a >= 0`,
/// `dt = E_max - E_t >= 0` formed from the strains, `(e_max - e_i)(2 + e_max + e_i)`. Formed as
/// `eps* - e` instead, or from `E_a/(l_a + 1)`, it carries the rounding of the strain, `~1e-17`,
/// which the pole `T ~ 1/gap^2` turns into a relative error `~1e-17/gap` (`3e-10` at
/// `X = 1 - 1e-7`).
#[derive(Debug, Clone, Copy)]
struct Gap<D> {
    g0: D,
    lmax: D,
    da: D,
    dt: D,
}

/// `(g0, l_max, [E_max - E_i])` of [`Gap`] for the principal strains `e` and stretches `l`, for
/// a law with a lock.
fn lock_gap<L: FiberLaw, D: Number, const N: usize>(
    law: &L,
    e: &[D; N],
    l: &[D; N],
) -> Option<(D, D, [D; N])> {
    let es = law.lock_strain()?;
    let m = (0..N)
        .max_by(|&i, &j| e[i].re().total_cmp(&e[j].re()))
        .unwrap_or(0);
    let d = std::array::from_fn(|i| (e[m] - e[i]) * (e[m] + e[i] + 2.0));
    Some((-e[m] + es, l[m], d))
}

/// The [`Gap`] of the inner integral about `axis` at the meridian with `cos^2 phi = c2`,
/// `sin^2 phi = s2` (transverse axes `b`, `c`).
fn gap_at<D: Number>(
    lg: &Option<(D, D, [D; 3])>,
    axis: usize,
    b: usize,
    c: usize,
    c2: D,
    s2: D,
) -> Option<Gap<D>> {
    lg.map(|(g0, lmax, d)| Gap {
        g0,
        lmax,
        da: d[axis],
        dt: d[b] * c2 + d[c] * s2,
    })
}

/// The inner (axisymmetric) integrals over `c` in `[0, 1]`: `[W, J_a, J_t, fb]` with
/// `J_a = int T c^2/|m|^p`, `J_t = int T (1 - c^2)/|m|^p`.
///
/// `la2`, `lt2` are the squared stretches themselves (`1 + E`): when one is below `1/4`,
/// `|m|^2 = l_a^2 c^2 + l_t^2 (1 - c^2)` is formed from them, since `1 + E_t + ...` would cancel
/// (to nothing when `l_t^2` is below the rounding of 1), and `e = |m| - 1`.
///
/// The energy (component 0) is left at zero unless `with_energy` (the stress alone,
/// for the uniaxial solver, costs less).
///
/// With `minus_buckled = Some(eta)` (a law whose buckled branch is `T = eta e`, the virial
/// kernel) the integrand is the law's minus that buckled branch continued over the whole
/// sphere: zero on the buckled pieces (which are skipped), `(T - eta e)/|m|` and
/// `U - eta e^2/2` on the taut ones, where `|m| >= 1`. The continued branch is averaged in closed
/// form by the caller ([`buckled_sphere`]); `fb` is unchanged.
#[allow(clippy::too_many_arguments)]
fn inner_with<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea_big: D,
    et_big: D,
    la2: D,
    lt2: D,
    with_energy: bool,
    minus_buckled: Option<f64>,
    lock: Option<Gap<D>>,
) -> Result<[D; 4], FiberError> {
    let (a, t) = (ea_big.re(), et_big.re());
    let diff = ea_big - et_big;
    // Which side of the crossover cone is taut: taut_low means taut for c < c0.
    let (c0, taut_low, fb) = if a >= 0.0 && t >= 0.0 {
        (D::zero(), false, D::zero())
    } else if a <= 0.0 && t <= 0.0 {
        (D::zero(), true, D::one())
    } else {
        let c0 = (-et_big / diff).sqrt();
        if a > 0.0 {
            (c0, false, c0)
        } else {
            (c0, true, -c0 + 1.0)
        }
    };
    let c0r = c0.re();
    let mut breaks: Vec<D> = Vec::with_capacity(4);
    breaks.push(D::zero());
    let mut mid = [c0, D::zero()];
    let mut nmid = usize::from(c0r > 0.0 && c0r < 1.0);
    if let Some(es) = law.taut_kink() {
        let big_s = es * (2.0 + es);
        let (lo, hi) = if a < t { (a, t) } else { (t, a) };
        if lo < big_s && big_s < hi {
            let cs = ((-et_big + big_s) / diff).sqrt();
            if cs.re() > 0.0 && cs.re() < 1.0 {
                mid[nmid] = cs;
                nmid += 1;
            }
        }
    }
    if nmid == 2 && mid[1].re() < mid[0].re() {
        mid.swap(0, 1);
    }
    breaks.extend_from_slice(&mid[..nmid]);
    breaks.push(D::one());
    let unit = matches!(kernel, Kernel::Unit);
    let deep = la2.re().min(lt2.re()) < 0.25;
    // The distance to the lock, without cancellation ([`Gap`]).
    let lock = if law.lock_strain().is_some() {
        lock
    } else {
        None
    };
    // The integrand at c, given also 1 - c (exact near c = 1, where it is the variable).
    // Next to the crossover |m|^2 - 1 = (E_a - E_t)(c - c0)(c + c0), exact relative to the
    // distance from the cone (formed as E_t + (E_a - E_t) c^2 it carries an absolute rounding of
    // E_t, which the exponential buckled stiffness of saenopy's law turns into noise).
    let has_cone = c0r > 0.0 && c0r < 1.0;
    let eval = |c: D, omc: D, dc0: D| -> [D; 3] {
        let c2 = c * c;
        let s2 = omc * (-omc + 2.0); // 1 - c^2
        let near_cone = has_cone && (dc0.re().abs() < 0.5 * c0r);
        let (mm, m, e) = if near_cone {
            let g = diff * dc0 * (c + c0);
            let mm = g + 1.0;
            let m = mm.sqrt();
            (mm, m, g / (m + 1.0))
        } else if deep {
            let mm = la2 * c2 + lt2 * s2;
            let m = mm.sqrt();
            (mm, m, m - 1.0)
        } else {
            // |m|^2 - 1 from the nearer end, where it is a small correction.
            let g = if c.re() < 0.5 {
                et_big + diff * c2
            } else {
                ea_big - diff * s2
            };
            let mm = g + 1.0;
            let m = mm.sqrt();
            (mm, m, g / (m + 1.0))
        };
        let taut = if taut_low { c.re() < c0r } else { c.re() > c0r };
        let gap = lock.map(|g| g.g0 + (g.da * c2 + g.dt * s2) / (g.lmax + m));
        let (tension, energy) = match (taut, with_energy, minus_buckled) {
            (false, _, Some(_)) => return [D::zero(); 3],
            (true, true, Some(eta)) => (
                e * (law.taut_ratio(e, gap) - eta),
                law.energy_with_gap(e, gap) - e * e * (0.5 * eta),
            ),
            (true, false, Some(eta)) => (e * (law.taut_ratio(e, gap) - eta), D::zero()),
            (true, true, None) => (e * law.taut_ratio(e, gap), law.energy_with_gap(e, gap)),
            (true, false, None) => (e * law.taut_ratio(e, gap), D::zero()),
            (false, true, None) => (e * law.buckled_ratio(e), law.energy(e)),
            (false, false, None) => (e * law.buckled_ratio(e), D::zero()),
        };
        let f = if unit { tension / mm } else { tension / m };
        [energy, f * c2, f * s2]
    };
    // The pieces below the last breakpoint in c; the last piece in u = 1 - c.
    let n = breaks.len();
    let last = breaks[n - 2];
    let omc0 = -c0 + 1.0;
    // A law without layers: one fixed Gauss–Legendre rule per piece, its order from the
    // Bernstein ellipse of the piece's nearest singularity (`fixed_orders`).
    if !law.adaptive_quadrature() {
        let lock_big = law.lock_strain().map(|es| es * (2.0 + es));
        let re_breaks: [f64; 4] = std::array::from_fn(|k| breaks.get(k).map_or(1.0, |b| b.re()));
        let taut_piece = |lo: f64, hi: f64| {
            let m = 0.5 * (lo + hi);
            if taut_low { m < c0r } else { m > c0r }
        };
        if let Some(orders) = fixed_orders(
            &re_breaks[..n],
            lt2.re(),
            diff.re(),
            lock_big.map(|l| l - et_big.re()),
            taut_piece,
            minus_buckled.is_some(),
        ) {
            let mut r = [D::zero(); 3];
            for k in 0..n - 1 {
                let (lo, hi) = (breaks[k], breaks[k + 1]);
                if hi.re() <= lo.re() || (minus_buckled.is_some() && !taut_piece(lo.re(), hi.re()))
                {
                    continue;
                }
                let top = k == n - 2;
                // The last piece in u = 1 - c, on [0, 1 - lo].
                let (a, b) = if top {
                    (D::zero(), -lo + 1.0)
                } else {
                    (lo, hi)
                };
                let half = (b - a) * 0.5;
                let mid = (b + a) * 0.5;
                let mut q = [D::zero(); 3];
                for &(x, w) in gauss_legendre(orders[k]) {
                    let t = mid + half * x;
                    let v = if top {
                        eval(-t + 1.0, t, omc0 - t)
                    } else {
                        eval(t, -t + 1.0, t - c0)
                    };
                    for j in 0..3 {
                        q[j] += v[j] * w;
                    }
                }
                for j in 0..3 {
                    r[j] += q[j] * half;
                }
            }
            return Ok([r[0], r[1], r[2], fb]);
        }
    }
    let mut r = [D::zero(); 3];
    if n > 2 {
        r = adaptive::integrate(&breaks[..n - 1], INNER_RTOL, &mut |c: D| {
            eval(c, -c + 1.0, c - c0)
        })?;
    }
    let top = adaptive::integrate(&[D::zero(), -last + 1.0], INNER_RTOL, &mut |u: D| {
        eval(-u + 1.0, u, omc0 - u)
    })?;
    Ok([r[0] + top[0], r[1] + top[1], r[2] + top[2], fb])
}

/// Safety exponent on the Bernstein ellipse: a rule is sized as if the nearest singularity were
/// at the ellipse `rho^ELLIPSE_MARGIN` (`rho` its own), which leaves room for the growth of the
/// integrand towards the singularity (the constant `M` of the error bound).
const ELLIPSE_MARGIN: f64 = 0.9;
/// Target of `rho^(-2 n)` for one piece (three decades below the `1e-12` the kernel promises;
/// the references find `<= 1e-15`).
const FIXED_TOL: f64 = 1e-15;

/// The parameter `rho` of the Bernstein ellipse (foci at the ends of `[lo, hi]`) through the point
/// `x + i y`: the half sum of the distances to the foci, in units of the half width, is
/// `(rho + 1/rho)/2`.
fn bernstein_rho(lo: f64, hi: f64, x: f64, y: f64) -> f64 {
    let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let (zx, zy) = ((x - mid) / half, y / half);
    // Moderate arguments: sqrt of the sums of squares (libm's hypot costs ten times more).
    let zy2 = zy * zy;
    let a = 0.5 * (((zx - 1.0) * (zx - 1.0) + zy2).sqrt() + ((zx + 1.0) * (zx + 1.0) + zy2).sqrt());
    a + (a * a - 1.0).max(0.0).sqrt()
}

/// The Gauss–Legendre order of each inner piece between the (real) breakpoints `breaks` in `c`,
/// for a law whose branches are analytic in the strain except at the lock, or `None` when some
/// piece would need more than 64 nodes (the adaptive panels then take the integral).
///
/// On a piece, the integrand is analytic in `c` except where `|m|^2 = lt2 + diff c^2` vanishes
/// (the square root `|m|`; `c^2 = -lt2/diff`) and, on a taut piece, at the lock
/// (`|m| = 1 + eps*`, `c^2 = lock_rel/diff` with `lock_rel = E* - E_t`, `E* = eps* (2 + eps*)`).
/// Gauss–Legendre with `n` nodes then converges like `rho^(-2n)` (Trefethen, *Approximation
/// Theory and Approximation Practice*, Thm 19.3: error `<= (64/15) M rho^(-2n)/(rho^2 - 1)` for an
/// integrand analytic and bounded by `M` inside the ellipse `E_rho`), `rho` that of the nearest
/// singularity. The order is the smallest with `(rho^m)^(-2n) <= 1e-15`, `m = 0.9`.
fn fixed_orders(
    breaks: &[f64],
    lt2: f64,
    diff: f64,
    lock_rel: Option<f64>,
    taut_piece: impl Fn(f64, f64) -> bool,
    taut_only: bool,
) -> Option<[usize; 3]> {
    let mut orders = [8usize; 3];
    for (k, w) in breaks.windows(2).enumerate() {
        let (lo, hi) = (w[0], w[1]);
        if hi <= lo || (taut_only && !taut_piece(lo, hi)) {
            continue;
        }
        let mut rho = f64::INFINITY;
        if diff != 0.0 {
            let mut qs = [Some(-lt2 / diff), None];
            if taut_piece(lo, hi) {
                qs[1] = lock_rel.map(|l| l / diff);
            }
            for q in qs.into_iter().flatten() {
                let r = q.abs().sqrt();
                let pts = if q >= 0.0 {
                    [(r, 0.0), (-r, 0.0)]
                } else {
                    [(0.0, r), (0.0, r)]
                };
                for (x, y) in pts {
                    rho = rho.min(bernstein_rho(lo, hi, x, y));
                }
            }
        }
        let need = if rho.is_finite() && rho > 1.0 {
            (-FIXED_TOL.ln()) / (2.0 * ELLIPSE_MARGIN * rho.ln())
        } else if rho.is_infinite() {
            0.0
        } else {
            return None;
        };
        if need.is_nan() || need > 64.0 {
            return None;
        }
        orders[k] = GL_ORDERS
            .iter()
            .copied()
            .find(|&m| m as f64 >= need)
            .unwrap_or(64);
    }
    Some(orders)
}

/// The number of trapezoidal intervals on `[0, pi/2]` for the outer average of the general case,
/// or `None` when no a-priori count applies (the doubling trapezoid then decides).
///
/// The inner integral depends on `phi` through `E_t(phi) = Ebar + dE cos 2 phi`, and is analytic
/// in `E_t` except where the crossover cone reaches the equator (`E_t = 0`), a transverse stretch
/// vanishes (`E_t = -1`), the transverse strain reaches the lock (`E_t = E*`) or the anisotropy
/// vanishes (`E_t = E_a`). Each such value is reached at a complex `theta = 2 phi` with
/// `|Im theta| = acosh(|(E_s - Ebar)/dE|)`; the trapezoidal rule with `N` nodes per period of
/// a periodic function analytic in the strip `|Im theta| < a` converges like `exp(-a N)`
/// (Trefethen and Weideman, SIAM Review 56 (2014), Thm 3.2: error `<= 4 pi M/(exp(a N) - 1)`).
/// The count is sized for `exp(-a N) <= 1e-15` (`OUTER_TOL`); `n` intervals on `[0, pi/2]` of the even
/// `pi`-periodic integrand are `N = 2n` nodes per period `2 pi` of `theta`.
///
/// `with_m0 = false` leaves out `E_t = -1`: the taut cap `[c0, 1]` about a stretched axis (the
/// only piece of the split integrand, `inner_with`) keeps `|m| >= 1` there.
fn trapezoid_intervals(
    ea: f64,
    eb: f64,
    ec: f64,
    lock_big: Option<f64>,
    with_m0: bool,
) -> Option<usize> {
    let (mean, half) = (0.5 * (eb + ec), 0.5 * (eb - ec));
    if half == 0.0 {
        return Some(4);
    }
    let mut a = f64::INFINITY;
    for es in [Some(0.0), with_m0.then_some(-1.0), Some(ea), lock_big]
        .into_iter()
        .flatten()
    {
        let r = ((es - mean) / half).abs();
        if r <= 1.0 {
            return None;
        }
        a = a.min(r.acosh());
    }
    let nodes = -(OUTER_TOL.ln()) / a;
    let n = (0.5 * nodes).ceil().max(4.0);

    if n <= TRAPEZOID_MAX as f64 {
        Some(n as usize)
    } else {
        None
    }
}

/// Finite strains, positive stretches, below the law's lock.
fn validate<L: FiberLaw, D: Number>(law: &L, strains: &[D; 3]) -> Result<(), FiberError> {
    const NAMES: [&str; 3] = ["l1", "l2", "l3"];
    for (i, e) in strains.iter().enumerate() {
        let e = e.re();
        if !e.is_finite() {
            return Err(FiberError::NotFinite {
                name: NAMES[i],
                value: e + 1.0,
            });
        }
        if e <= -1.0 {
            return Err(FiberError::NonPositiveStretch {
                name: NAMES[i],
                value: e + 1.0,
            });
        }
        if e > MAX_STRAIN {
            return Err(FiberError::OutOfRange {
                name: NAMES[i],
                range: "(0, 1e15]: above it the buckled cone is narrower than the double resolution of the angle",
                value: e + 1.0,
            });
        }
        if let Some(es) = law.lock_strain()
            && e >= es
        {
            return Err(FiberError::BeyondLock {
                stretch: 1.0 + e,
                lock: 1.0 + es,
            });
        }
    }
    Ok(())
}

/// [`validate`] for stretches: finite, positive, below the law's lock.
fn validate_stretches<L: FiberLaw, D: Number>(law: &L, l: &[D; 3]) -> Result<(), FiberError> {
    const NAMES: [&str; 3] = ["l1", "l2", "l3"];
    for (i, x) in l.iter().enumerate() {
        let x = x.re();
        if !x.is_finite() {
            return Err(FiberError::NotFinite {
                name: NAMES[i],
                value: x,
            });
        }
        if x <= 0.0 {
            return Err(FiberError::NonPositiveStretch {
                name: NAMES[i],
                value: x,
            });
        }
    }
    // The strain checks (size, lock) on the stretches above 1/2, where l - 1 is exact.
    let e: [D; 3] = std::array::from_fn(|i| {
        if l[i].re() > 0.5 {
            l[i] - 1.0
        } else {
            D::from(-0.5)
        }
    });
    validate(law, &e)
}

/// `sqrt`, keeping an exact zero (with its zero derivative parts) zero.
fn sqrt0<D: Number>(x: D) -> D {
    if x.re() == 0.0 { x } else { x.sqrt() }
}

/// The buckled branch `T = eta e` continued over the whole sphere, virial kernel, in closed form:
/// `[<eta e^2/2>, <eta e n_i^2/|m|>]` for the squared principal stretches `a = sq` (at most one
/// zero). With `<|m|> = R_G(a)`, `<|m|^2> = (a_0 + a_1 + a_2)/3` and
/// `<n_i^2/|m|> = 2 dR_G/da_i = (R_F(a) - a_i R_D(a_j, a_k, a_i)/3)/2` (Carlson; the sum over
/// `i` is `R_F = <1/|m|>` by `sum_i a_i R_D(.., a_i) = 3 R_F`, DLMF 19.21.13), and
/// `6 R_G = 3 z R_F - (x - z)(y - z) R_D(x, y, z) + 3 sqrt(x y/z)` with `z` the middle value
/// (DLMF 19.21.10, no cancellation). A vanishing `a_i` leaves `a_i R_D -> 0`: the finite limit of
/// the average at a vanishing stretch.
fn buckled_sphere<D: Number>(eta: f64, a: [D; 3]) -> [D; 4] {
    let rf = carlson_rf(a[0], a[1], a[2]);
    let rd: [Option<D>; 3] = std::array::from_fn(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        (a[i].re() > 0.0).then(|| carlson_rd(a[j], a[k], a[i]))
    });
    let mut out = [D::zero(); 4];
    for i in 0..3 {
        let t = rd[i].map_or(D::zero(), |d| a[i] * d / 3.0);
        let v = (rf - t) * 0.5;
        out[i + 1] = (-v + 1.0 / 3.0) * eta;
    }
    // The middle value as z.
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&p, &q| a[p].re().total_cmp(&a[q].re()));
    let (x, z, y) = (a[idx[0]], a[idx[1]], a[idx[2]]);
    let rdz = rd[idx[1]].unwrap_or(D::zero());
    let rg = (z * rf * 3.0 - (x - z) * (y - z) * rdz + sqrt0(x * y / z) * 3.0) / 6.0;
    let m2 = (a[0] + a[1] + a[2]) / 3.0;
    out[0] = (m2 - rg * 2.0 + 1.0) * (0.5 * eta);
    out
}

/// [`buckled_sphere`] for an axisymmetric deformation, from the stretches `la` (axis) and `lt`
/// (each transverse), by elementary functions of the stretches themselves (a transverse stretch
/// of `1e-300` has no square in double): `[W, I_axis, I_each_transverse]`. With
/// `|m|^2 = l_t^2 + k^2 c^2`, `k^2 = l_a^2 - l_t^2`, `G0 = int_0^1 dc/|m|`,
/// `G2 = int_0^1 c^2/|m| dc`, `M1 = int_0^1 |m| dc`: for `k^2 > 0`, `A = ln((k + l_a)/l_t)`
/// (`asinh(k/l_t)`), `G0 = A/k`, `G2 = l_a/(2k^2) - l_t^2 A/(2k^3)`, `M1 = l_a/2 + l_t^2 A/(2k)`;
/// for `k^2 = -K^2 < 0`, `B = atan(K/l_a)`, `G0 = B/K`, `G2 = -l_a/(2K^2) + l_t^2 B/(2K^3)`,
/// `M1 = l_a/2 + l_t^2 B/(2K)`. Then `I_a = eta (1/3 - G2)`, `I_t = eta (1/3 - (G0 - G2)/2)`,
/// `W = (eta/2)(<|m|^2> - 2 M1 + 1)`. The caller keeps `|k^2|` away from zero (the forms cancel
/// there).
fn buckled_axisymmetric<D: Number>(eta: f64, la: D, lt: D) -> [D; 3] {
    let k2 = (la - lt) * (la + lt);
    let lt2 = lt * lt;
    let (g0, g2, m1) = if k2.re() > 0.0 {
        let k = k2.sqrt();
        let a = (k + la).ln() - lt.ln();
        (
            a / k,
            la / (k2 * 2.0) - lt2 * a / (k2 * k * 2.0),
            la * 0.5 + lt2 * a / (k * 2.0),
        )
    } else {
        let kk = (-k2).sqrt();
        let bb = (kk / la).atan();
        (
            bb / kk,
            la / (k2 * 2.0) + lt2 * bb / (-k2 * kk * 2.0),
            la * 0.5 + lt2 * bb / (kk * 2.0),
        )
    };
    let m2 = (la * la + lt2 * 2.0) / 3.0;
    [
        (m2 - m1 * 2.0 + 1.0) * (0.5 * eta),
        (-g2 + 1.0 / 3.0) * eta,
        (-(g0 - g2) * 0.5 + 1.0 / 3.0) * eta,
    ]
}

/// The averages of an axisymmetric deformation: axial strain `ea`, transverse strain `et`
/// (both principal stretches across the axis are `1 + et`). `i[0]` is along the axis, `i[1]` and
/// `i[2]` across it (equal).
///
/// ```
/// use fibernet::{LinearLaw, kernel::{Kernel, sphere::axisymmetric}};
/// // Material-linear small strain: sigma_zz = (3 lambda + 2 mu)... with C_ijkl = <n_i n_j n_k n_l>:
/// // sigma_aa = (3/15) e_a + (2/15) e_t, sigma_tt = (1/15) e_a + (4/15) e_t.
/// let (ea, et) = (1e-8, -0.3e-8);
/// let s = axisymmetric(&LinearLaw, Kernel::Virial, ea, et).unwrap();
/// approx::assert_relative_eq!(s.i[0], 0.2 * ea + 2.0 / 15.0 * et, max_relative = 1e-7);
/// approx::assert_relative_eq!(s.i[1], ea / 15.0 + 4.0 / 15.0 * et, max_relative = 1e-7);
/// ```
///
/// # Errors
/// [`FiberError::NotFinite`], [`FiberError::NonPositiveStretch`], [`FiberError::OutOfRange`] for
/// bad stretches; [`FiberError::BeyondLock`] at or beyond the lock;
/// [`FiberError::NoConvergence`] if the quadrature cannot resolve the integrand.
pub fn axisymmetric<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea: D,
    et: D,
) -> Result<SphereAverages<D>, FiberError> {
    let [w, ja, jt, fb] = axisymmetric_inner(law, kernel, ea, et, true)?;
    let half = jt * 0.5;
    Ok(SphereAverages {
        energy: w,
        i: [ja, half, half],
        fb,
    })
}

/// The stress averages `[I_axis, I_trans, fb]` of an axisymmetric deformation, as
/// [`axisymmetric`] without the energy (the uniaxial solver's residual).
///
/// # Errors
/// As [`axisymmetric`].
pub fn axisymmetric_stress<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea: D,
    et: D,
) -> Result<[D; 3], FiberError> {
    let [_, ja, jt, fb] = axisymmetric_inner(law, kernel, ea, et, false)?;
    Ok([ja, jt * 0.5, fb])
}

/// The checked inner integrals `[W, J_a, J_t, fb]` of the axisymmetric strains `ea` (axis) and
/// `et` (the two transverse ones), the energy only `with_energy`.
fn axisymmetric_inner<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea: D,
    et: D,
    with_energy: bool,
) -> Result<[D; 4], FiberError> {
    validate(law, &[ea, et, et])?;
    axisymmetric_split(law, kernel, [ea, et], [ea + 1.0, et + 1.0], with_energy)
}

/// The stress averages `[I_axis, I_trans, fb]` of an axisymmetric deformation given both its
/// strains `e = [e_a, e_t]` and its stretches `l = [l_a, l_t]`, each as precise as the caller
/// has them (`e_a` exact near the lock, `l_t` below `1.1e-16`, where `e_t` rounds to `-1`): the
/// uniaxial solver's residual at any lateral stretch.
///
/// # Errors
/// As [`axisymmetric`].
pub fn axisymmetric_stress_both<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 2],
    l: [D; 2],
) -> Result<[D; 3], FiberError> {
    validate_both(law, &[e[0], e[1], e[1]], &[l[0], l[1], l[1]])?;
    let lmin = l[0].re().min(l[1].re());
    if matches!(kernel, Kernel::Unit) && lmin < UNIT_MIN_AXI_STRETCH {
        return Err(FiberError::OutOfRange {
            name: "stretch",
            range: "unit kernel: smallest principal stretch >= 1e-12 with the other two equal; its averages diverge as it vanishes",
            value: lmin,
        });
    }
    let [_, ja, jt, fb] = axisymmetric_split(law, kernel, e, l, false)?;
    Ok([ja, jt * 0.5, fb])
}

/// `[W, J_a, J_t, fb]` of the axisymmetric `E = [E_a, E_t]`, `l = [l_a, l_t]`: with a squared
/// stretch below `1/4`, a law with a linear buckled branch and the virial kernel, the split of
/// [`principal_core`] (closed form of the continued buckled branch by [`buckled_axisymmetric`]
/// plus the taut pieces), which is exact at a vanishing transverse stretch (the panels on the
/// layer of width `l_t/l_a` at `c = 0` lost `2e-12` at `l_t = 1e-6` and `8e-7` at `1e-12`
/// against `axi_thin` of tools/ref_sphere.py); else [`inner_with`] as it is.
fn axisymmetric_split<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 2],
    l: [D; 2],
    with_energy: bool,
) -> Result<[D; 4], FiberError> {
    let big = [e[0] * (e[0] + 2.0), e[1] * (e[1] + 2.0)];
    let gap = lock_gap(law, &e, &l).map(|(g0, lmax, d)| Gap {
        g0,
        lmax,
        da: d[0],
        dt: d[1],
    });
    let (la2, lt2) = (l[0] * l[0], l[1] * l[1]);
    let (a2, t2) = (la2.re(), lt2.re());
    let split = match (kernel, law.buckled_linear_stiffness()) {
        (Kernel::Virial, Some(eta)) if !law.adaptive_quadrature() => Some(eta),
        _ => None,
    }
    .filter(|_| a2.min(t2) < 0.25 && (a2 - t2).abs() > 0.1 * a2.max(t2));
    let mut r = inner_with(
        law,
        kernel,
        big[0],
        big[1],
        la2,
        lt2,
        with_energy,
        split,
        gap,
    )?;
    if let Some(eta) = split {
        let [wb, ia, it] = buckled_axisymmetric(eta, l[0], l[1]);
        r[0] += wb;
        r[1] += ia;
        r[2] += it * 2.0;
    }
    Ok(r)
}

/// The averages of a deformation with principal strains `e = [e1, e2, e3]` (any order): one
/// inner integral when two are equal, the outer average over `phi` otherwise (module docs).
///
/// # Errors
/// As [`axisymmetric`]; [`FiberError::NoConvergence`] when the outer average does not converge
/// (principal stretches of extreme ratios); [`FiberError::OutOfRange`] for the unit kernel at a
/// principal stretch below [`UNIT_MIN_STRETCH`] (its average diverges there).
pub fn principal<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 3],
) -> Result<SphereAverages<D>, FiberError> {
    validate(law, &e)?;
    let l: [D; 3] = std::array::from_fn(|i| e[i] + 1.0);
    principal_core(law, kernel, e, l)
}

/// [`principal`] given the principal stretches `l` themselves instead of the strains: a stretch
/// below `1.1e-16` (`l - 1` rounds to `-1`) is representable only so. For a stretch near one
/// the strain form keeps more digits.
///
/// ```
/// use fibernet::{PaperLaw, kernel::{Kernel, sphere::principal_stretches}};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// // Stretch thinning with a held y at lx = 1e-200: the virial averages have a finite limit.
/// let s = principal_stretches(&law, Kernel::Virial, [1.272, 1.0, 1e-200]).unwrap();
/// assert!(s.i[2] < 0.0 && s.i[2] > -1e-3);
/// ```
///
/// # Errors
/// As [`principal`].
pub fn principal_stretches<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    l: [D; 3],
) -> Result<SphereAverages<D>, FiberError> {
    validate_stretches(law, &l)?;
    let e: [D; 3] = std::array::from_fn(|i| l[i] - 1.0);
    principal_core(law, kernel, e, l)
}

/// [`principal`] given both the principal strains `e` and the stretches `l`, each as precise as
/// the caller has them: a strain near the lock exact (the gap `eps* - e` is then exact), a
/// stretch below `1.1e-16` (whose strain rounds to `-1`) itself. The stretch-thinning solver's
/// kernel at any lateral stretch.
///
/// # Errors
/// As [`principal`].
pub fn principal_both<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 3],
    l: [D; 3],
) -> Result<SphereAverages<D>, FiberError> {
    validate_both(law, &e, &l)?;
    principal_core(law, kernel, e, l)
}

/// [`validate_stretches`], with the lock checked on the strains `e` (exact where given).
fn validate_both<L: FiberLaw, D: Number>(
    law: &L,
    e: &[D; 3],
    l: &[D; 3],
) -> Result<(), FiberError> {
    validate_stretches(law, l)?;
    let ec: [D; 3] = std::array::from_fn(|i| if l[i].re() > 0.5 { e[i] } else { D::from(-0.5) });
    validate(law, &ec)
}

/// Smallest principal stretch the unit kernel answers outside the axisymmetric case (and
/// [`UNIT_MIN_AXI_STRETCH`] in it): its averages `<T n_i^2/|m|^2>` diverge logarithmically as a
/// stretch vanishes, and the nested panels that resolve the layer grow without bound.
pub const UNIT_MIN_STRETCH: f64 = 1e-4;
/// Smallest transverse stretch of the axisymmetric unit kernel (the uniaxial solver's range).
pub const UNIT_MIN_AXI_STRETCH: f64 = 1e-12;

/// [`principal`] on the strains `e_i` and the stretches `l_i` (validated; `E_i = l_i^2 - 1` is
/// formed as `e_i (e_i + 2)`).
fn principal_core<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 3],
    l: [D; 3],
) -> Result<SphereAverages<D>, FiberError> {
    let big: [D; 3] = std::array::from_fn(|i| e[i] * (e[i] + 2.0));
    let lg = lock_gap(law, &e, &l);
    let sq: [D; 3] = std::array::from_fn(|i| l[i] * l[i]);
    let r = [big[0].re(), big[1].re(), big[2].re()];
    // The axis: the odd one of an equal pair, else the one whose sign differs from the others.
    // With dual numbers equal values may carry different derivatives: the phi average then
    // (constant in phi at the real level, so it converges at once) keeps them exact.
    let plain = D::NDERIV == 0;
    let axis = if plain && r[1] == r[2] {
        0
    } else if plain && r[0] == r[2] {
        1
    } else if plain && r[0] == r[1] {
        2
    } else if let Some(z) = zero_axis(&r) {
        z
    } else {
        let pos = r.iter().filter(|&&x| x > 0.0).count();
        let neg = r.iter().filter(|&&x| x < 0.0).count();
        if pos == 1 && neg >= 1 {
            (0..3).find(|&i| r[i] > 0.0).unwrap_or(0)
        } else if neg == 1 && pos >= 1 {
            (0..3).find(|&i| r[i] < 0.0).unwrap_or(0)
        } else {
            // One sign throughout (or zeros): the largest stretch, whose lock layer then sits at c = 1.
            (0..3).max_by(|&i, &j| r[i].total_cmp(&r[j])).unwrap_or(0)
        }
    };
    let (b, c) = match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    let lmin = l.iter().map(|x| x.re()).fold(f64::INFINITY, f64::min);
    let axisymmetric = plain && r[b] == r[c];
    if matches!(kernel, Kernel::Unit) {
        let floor = if axisymmetric {
            UNIT_MIN_AXI_STRETCH
        } else {
            UNIT_MIN_STRETCH
        };
        if lmin < floor {
            return Err(FiberError::OutOfRange {
                name: "stretch",
                range: "unit kernel: smallest principal stretch >= 1e-4 (1e-12 with the other two equal); its averages diverge as it vanishes",
                value: lmin,
            });
        }
    }
    if sq.iter().filter(|x| x.re() == 0.0).count() > 1 && !axisymmetric {
        return Err(FiberError::OutOfRange {
            name: "stretch",
            range: "at most one principal stretch whose square underflows (1e-154), unless the two are equal",
            value: lmin,
        });
    }
    // A law with a linear buckled branch, the virial kernel: that branch continued over the whole
    // sphere in closed form (`buckled_sphere`), the difference on the taut pieces only, where
    // `|m| >= 1`: exact at a vanishing stretch, whose `1/|m|` point singularity is the closed
    // form's. Used where it pays (a small stretch, or the general path: half the inner
    // evaluations) and the strains are not small (the closed form's `1/3 - <n_i^2/|m|>` cancels
    // like the strain).
    let split = match (kernel, law.buckled_linear_stiffness()) {
        (Kernel::Virial, Some(eta)) if !law.adaptive_quadrature() => Some(eta),
        _ => None,
    };
    let rmax = r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let smin = lmin * lmin;
    if axisymmetric {
        let [w, ja, jt, fb] =
            axisymmetric_split(law, kernel, [e[axis], e[b]], [l[axis], l[b]], true)?;
        let mut out = SphereAverages {
            energy: w,
            i: [D::zero(); 3],
            fb,
        };
        out.i[axis] = ja;
        out.i[b] = jt * 0.5;
        out.i[c] = jt * 0.5;
        return Ok(out);
    }
    let split = split.filter(|_| smin < 0.25 || rmax >= 0.05);
    let mut out = match (split, zero_axis(&r)) {
        (Some(eta), Some(z)) => {
            // Split with a zero principal strain: about the stretched one (module docs).
            let (p, n) = if r[(z + 1) % 3] > 0.0 {
                ((z + 1) % 3, (z + 2) % 3)
            } else {
                ((z + 2) % 3, (z + 1) % 3)
            };
            zero_strain_split(law, kernel, big, sq, p, z, n, eta, lg)?
        }
        _ => principal_outer(law, kernel, big, sq, axis, b, c, split, lg)?,
    };
    if let Some(eta) = split {
        let [wb, i0, i1, i2] = buckled_sphere(eta, sq);
        out.energy += wb;
        out.i[0] += i0;
        out.i[1] += i1;
        out.i[2] += i2;
    }
    Ok(out)
}

/// The numerical part of [`principal_core`] off the axisymmetric case: the outer average over
/// `phi` about `axis` of the inner integrals, those minus the continued buckled branch with
/// `split` (`inner_with`).
#[allow(clippy::too_many_arguments)]
fn principal_outer<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    big: [D; 3],
    sq: [D; 3],
    axis: usize,
    b: usize,
    c: usize,
    split: Option<f64>,
    lg: Option<(D, D, [D; 3])>,
) -> Result<SphereAverages<D>, FiberError> {
    let r = [big[0].re(), big[1].re(), big[2].re()];
    let inner = |law: &L, kernel: Kernel, ea: D, et: D, la2: D, lt2: D, g: Option<Gap<D>>| {
        inner_with(law, kernel, ea, et, la2, lt2, true, split, g)
    };
    let mut out = SphereAverages {
        energy: D::zero(),
        i: [D::zero(); 3],
        fb: D::zero(),
    };
    if r[axis] == 0.0 && r[b] * r[c] < 0.0 {
        return zero_strain_outer(law, kernel, big, sq, axis, b, c, out, split, lg);
    }
    // Outer trapezoidal average over phi in [0, pi/2], nodes phi_j = j (pi/2)/n.
    let node = |phi: f64| -> Result<[D; 5], FiberError> {
        let (s, co) = phi.sin_cos();
        let (c2, s2) = (co * co, s * s);
        let et = big[b] * c2 + big[c] * s2;
        let lt2 = sq[b] * c2 + sq[c] * s2;
        let g = gap_at(&lg, axis, b, c, D::from(c2), D::from(s2));
        let [w, ja, jt, fb] = inner(law, kernel, big[axis], et, sq[axis], lt2, g)?;
        Ok([w, ja, jt * c2, jt * s2, fb])
    };
    let add = |acc: &mut [D; 5], v: [D; 5], wt: f64| {
        for k in 0..5 {
            acc[k] += v[k] * wt;
        }
    };
    // saenopy's kink cone opens at the phi where l_phi has the kink strain: the outer integrand
    // is not smooth there, so adaptive panels split at it take the average.
    let kink_phi = law.taut_kink().and_then(|es| {
        let big_s = es * (2.0 + es);
        let (lo, hi) = (r[b].min(r[c]), r[b].max(r[c]));
        (lo < big_s && big_s < hi).then(|| ((-big[c] + big_s) / (big[b] - big[c])).sqrt().acos())
    });
    if let Some(phi_s) = kink_phi {
        return outer_adaptive(
            &[D::zero(), phi_s, D::from(std::f64::consts::FRAC_PI_2)],
            out,
            axis,
            b,
            c,
            |phi| {
                let (s, co) = phi.sin_cos();
                let (c2, s2) = (co * co, s * s);
                let et = big[b] * c2 + big[c] * s2;
                let lt2 = sq[b] * c2 + sq[c] * s2;
                let g = gap_at(&lg, axis, b, c, c2, s2);
                let [w, ja, jt, fb] = inner(law, kernel, big[axis], et, sq[axis], lt2, g)?;
                Ok([w, ja, jt * c2, jt * s2, fb])
            },
        );
    }
    // A lock on a transverse axis pinches the strip of the trapezoidal rule (its point tends to
    // the real phi of that axis): graded Gauss–Legendre panels toward it.
    if !law.adaptive_quadrature()
        && let Some(lock) = lock_phi(&lg, axis, b, c)
        && lock.1 < 0.25
    {
        let mut sing = vec![lock];
        let (eb, ec) = (r[b], r[c]);
        let mut others = vec![0.0, r[axis]];
        if split.is_none() || r[axis] < 0.0 {
            others.push(-1.0);
        }
        for es in others {
            match phi_singularity(eb - es, ec - es) {
                Some(p) => sing.push(p),
                None => sing.clear(),
            }
            if sing.is_empty() {
                break;
            }
        }
        if !sing.is_empty() {
            let mut sum = [D::zero(); 5];
            for (lo, hi, order) in graded_panels(0.0, std::f64::consts::FRAC_PI_2, &sing, 120) {
                let (half, mid) = (0.5 * (hi - lo), 0.5 * (hi + lo));
                for &(x, wt) in gauss_legendre(order) {
                    add(&mut sum, node(mid + half * x)?, half * wt);
                }
            }
            let k = std::f64::consts::FRAC_2_PI;
            out.energy = sum[0] * k;
            out.i[axis] = sum[1] * k;
            out.i[b] = sum[2] * k;
            out.i[c] = sum[3] * k;
            out.fb = sum[4] * k;
            return Ok(out);
        }
    }
    if !law.adaptive_quadrature()
        && let Some(n) = trapezoid_intervals(
            r[axis],
            r[b],
            r[c],
            law.lock_strain().map(|es| es * (2.0 + es)),
            split.is_none() || r[axis] < 0.0,
        )
    {
        let mut sum = [D::zero(); 5];
        let h = std::f64::consts::FRAC_PI_2 / n as f64;
        for j in 0..=n {
            let wt = if j == 0 || j == n { 0.5 } else { 1.0 };
            add(&mut sum, node(h * j as f64)?, wt);
        }
        let mean: [D; 5] = std::array::from_fn(|k| sum[k] / n as f64);
        out.energy = mean[0];
        out.i[axis] = mean[1];
        out.i[b] = mean[2];
        out.i[c] = mean[3];
        out.fb = mean[4];
        return Ok(out);
    }
    let mut sum = [D::zero(); 5];
    add(&mut sum, node(0.0)?, 0.5);
    add(&mut sum, node(std::f64::consts::FRAC_PI_2)?, 0.5);
    let mut n = 1usize;
    let mut prev = sum;
    loop {
        // Halve the spacing: add the odd multiples of (pi/2)/(2n).
        let m = 2 * n;
        let h = std::f64::consts::FRAC_PI_2 / m as f64;
        for j in (1..m).step_by(2) {
            add(&mut sum, node(h * j as f64)?, 1.0);
        }
        n = m;
        let mean: [D; 5] = std::array::from_fn(|k| sum[k] / n as f64);
        let stress_scale = mean[1].re().abs() + mean[2].re().abs() + mean[3].re().abs();
        let conv = (0..5).all(|k| {
            let scale = if k == 0 || k == 4 {
                mean[k].re().abs()
            } else {
                stress_scale
            };
            (mean[k].re() - prev[k].re()).abs() <= OUTER_RTOL * scale
        });
        if conv && n >= 4 {
            out.energy = mean[0];
            out.i[axis] = mean[1];
            out.i[b] = mean[2];
            out.i[c] = mean[3];
            out.fb = mean[4];
            return Ok(out);
        }
        if n >= TRAPEZOID_MAX {
            // Not spectrally convergent: a principal strain is zero (the crossover cone touches
            // an end of the phi range) or the stretches are of extreme ratios. Adaptive panels,
            // which refine toward an end singularity geometrically.
            return outer_adaptive(
                &[D::zero(), D::from(std::f64::consts::FRAC_PI_2)],
                out,
                axis,
                b,
                c,
                |phi: D| node(phi.re()),
            );
        }
        prev = mean;
    }
}

/// The axis for principal strains of which one is exactly zero and the other two of opposite
/// signs (simple shear, stretch thinning with a held direction): that one.
fn zero_axis(r: &[f64; 3]) -> Option<usize> {
    (0..3).find(|&i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        r[i] == 0.0 && r[j] * r[k] < 0.0
    })
}

/// The points `phi` (as `(re, im)`, nearest `[0, pi/2]`) where `E_t(phi) = mean + half cos 2 phi`
/// takes the real value `es` off the real axis (`|es - mean| > |half|`).
fn complex_phis(mean: f64, half: f64, es: f64) -> Vec<(f64, f64)> {
    let r = (es - mean) / half;
    if !r.is_finite() || r.abs() <= 1.0 {
        return Vec::new();
    }
    let im = 0.5 * r.abs().acosh();
    let re0 = if r > 0.0 {
        0.0
    } else {
        std::f64::consts::FRAC_PI_2
    };
    vec![
        (re0, im),
        (re0 + std::f64::consts::PI, im),
        (re0 - std::f64::consts::PI, im),
    ]
}

/// The averages when the axis strain is exactly zero and the transverse ones differ in sign
/// (module docs, "zero principal strain"). About that axis `|m|^2 - 1 = E_t(phi) (1 - c^2)`: a
/// meridian is taut or buckled as a whole, the inner integrals have no crossover cone, and the
/// outer integrand has one kink, at `phi0` where `E_t(phi0) = 0`
/// (`cos^2 phi0 = -E_c/(E_b - E_c)`), and is analytic on either side. Each side is taken by one
/// Gauss–Legendre rule sized by the Bernstein ellipse of its nearest complex singularity
/// (`E_t = -1`, `E_t = E*`), as the inner pieces are; by the adaptive panels for a law that asks
/// for them (its kink adds the `phi` where `E_t = E_s`) or when more than 64 nodes would be
/// needed. The kink is a dual breakpoint, which keeps the derivative of `fb` exact.
#[allow(clippy::too_many_arguments)]
fn zero_strain_outer<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    big: [D; 3],
    sq: [D; 3],
    axis: usize,
    b: usize,
    c: usize,
    out: SphereAverages<D>,
    split: Option<f64>,
    lg: Option<(D, D, [D; 3])>,
) -> Result<SphereAverages<D>, FiberError> {
    let node = |phi: D| -> Result<[D; 5], FiberError> {
        let (s, co) = phi.sin_cos();
        let (c2, s2) = (co * co, s * s);
        let et = big[b] * c2 + big[c] * s2;
        let lt2 = sq[b] * c2 + sq[c] * s2;
        let g = gap_at(&lg, axis, b, c, c2, s2);
        let [w, ja, jt, fb] =
            inner_with(law, kernel, big[axis], et, sq[axis], lt2, true, split, g)?;
        Ok([w, ja, jt * c2, jt * s2, fb])
    };
    let phi_at = |es: D| ((-big[c] + es) / (big[b] - big[c])).sqrt().acos();
    let phi0 = phi_at(D::zero());
    let mut breaks = vec![D::zero(), phi0, D::from(std::f64::consts::FRAC_PI_2)];
    if let Some(es) = law.taut_kink() {
        let big_s = es * (2.0 + es);
        let (lo, hi) = (big[b].re().min(big[c].re()), big[b].re().max(big[c].re()));
        if lo < big_s && big_s < hi {
            breaks.push(phi_at(D::from(big_s)));
        }
    }
    breaks.sort_by(|x, y| x.re().total_cmp(&y.re()));
    if law.adaptive_quadrature() {
        return outer_adaptive(&breaks, out, axis, b, c, node);
    }
    let (mean, half) = (
        0.5 * (big[b].re() + big[c].re()),
        0.5 * (big[b].re() - big[c].re()),
    );
    let mut sing = complex_phis(mean, half, -1.0);
    match lock_phi(&lg, axis, b, c) {
        Some(p) => sing.push(p),
        None => {
            if let Some(es) = law.lock_strain() {
                sing.extend(complex_phis(mean, half, es * (2.0 + es)));
            }
        }
    }
    let mut orders: Vec<Option<usize>> = Vec::with_capacity(breaks.len());
    for w in breaks.windows(2) {
        let (lo, hi) = (w[0].re(), w[1].re());
        // A buckled side of the split integrand is zero (and fb = 1): any rule is exact.
        let mid = 0.5 * (lo + hi);
        let (cm, sm) = (mid.cos(), mid.sin());
        if split.is_some() && big[b].re() * cm * cm + big[c].re() * sm * sm <= 0.0 {
            orders.push(Some(8));
            continue;
        }
        let rho = sing
            .iter()
            .map(|&(x, y)| bernstein_rho(lo, hi, x, y))
            .fold(f64::INFINITY, f64::min);
        let need = if rho.is_infinite() {
            0.0
        } else {
            (-FIXED_TOL.ln()) / (2.0 * ELLIPSE_MARGIN * rho.ln())
        };
        match GL_ORDERS.iter().copied().find(|&m| m as f64 >= need) {
            Some(m) => orders.push(Some(m.max(12))),
            // A lock pinching the strip: graded panels on this side.
            None => orders.push(None),
        }
    }
    let mut sum = [D::zero(); 5];
    for (w, &order) in breaks.windows(2).zip(&orders) {
        if w[1].re() <= w[0].re() {
            continue;
        }
        let mut rule = |lo: D, hi: D, order: usize| -> Result<(), FiberError> {
            let half = (hi - lo) * 0.5;
            let mid = (hi + lo) * 0.5;
            for &(x, wt) in gauss_legendre(order) {
                let v = node(mid + half * x)?;
                for k in 0..5 {
                    sum[k] += v[k] * half * wt;
                }
            }
            Ok(())
        };
        match order {
            Some(order) => rule(w[0], w[1], order)?,
            None => {
                // Panel ends are real; the dual parts of the side's ends (the kink phi0) enter
                // through the outermost panels' ends.
                let panels = graded_panels(w[0].re(), w[1].re(), &sing, 120);
                for (lo, hi, order) in panels {
                    let lo_d = if lo == w[0].re() { w[0] } else { D::from(lo) };
                    let hi_d = if hi == w[1].re() { w[1] } else { D::from(hi) };
                    rule(lo_d, hi_d, order)?;
                }
            }
        }
    }
    let k = std::f64::consts::FRAC_2_PI;
    let mut out = out;
    out.energy = sum[0] * k;
    out.i[axis] = sum[1] * k;
    out.i[b] = sum[2] * k;
    out.i[c] = sum[3] * k;
    out.fb = sum[4] * k;
    Ok(out)
}

/// The split averages (`inner_with` with `minus_buckled`) when the strain `b` is exactly zero,
/// `axis` is stretched and `c` compressed (stretch thinning with a held direction). About the
/// stretched axis `E_t(phi) = E_c sin^2 phi`: the crossover cone `c0 = sqrt(-E_t/(E_a - E_t))`
/// is `sin phi` times an analytic function, so the inner integrals over the taut cap `[c0, 1]`
/// are analytic in `phi` on the closed `[0, pi/2]` (the cone reaches the equator at `phi = 0`,
/// which makes them `|phi|^3`-like across it, the end of the range: no trapezoidal rule, but
/// Gauss–Legendre on `[0, pi/2]`). The cap keeps `|m| >= 1`, so a vanishing stretch `c` is no
/// singularity; the remaining ones are `E_t = E_a` and `E_t = E*` at imaginary `phi`. The rule
/// is sized by their Bernstein ellipse (`(rho^0.9)^(-2n) <= 1e-15`), on panels halved until
/// each takes at most 32 nodes. The lock layer at the axis (`c = 1`) stays the inner panels'.
#[allow(clippy::too_many_arguments)]
fn zero_strain_split<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    big: [D; 3],
    sq: [D; 3],
    axis: usize,
    b: usize,
    c: usize,
    eta: f64,
    lg: Option<(D, D, [D; 3])>,
) -> Result<SphereAverages<D>, FiberError> {
    let ec = big[c].re();
    let mut sing: Vec<(f64, f64)> = Vec::with_capacity(2);
    let mut es_list = vec![big[axis].re()];
    if let Some(es) = law.lock_strain() {
        es_list.push(es * (2.0 + es));
    }
    for es in es_list {
        let q = es / ec; // sin^2 phi at the singularity
        if q < 0.0 {
            sing.push((0.0, (-q).sqrt().asinh()));
        } else if q > 1.0 {
            sing.push((std::f64::consts::FRAC_PI_2, q.sqrt().acosh()));
        } else {
            // A real singularity inside: not this configuration.
            return principal_outer(law, kernel, big, sq, axis, b, c, Some(eta), lg);
        }
    }
    let done = graded_panels(0.0, std::f64::consts::FRAC_PI_2, &sing, 60);
    let mut sum = [D::zero(); 5];
    for (lo, hi, order) in done {
        let (half, mid) = (0.5 * (hi - lo), 0.5 * (hi + lo));
        for &(x, wt) in gauss_legendre(order) {
            let phi = mid + half * x;
            let (s, co) = phi.sin_cos();
            let (c2, s2) = (co * co, s * s);
            // E_t = E_b cos^2 + E_c sin^2 with E_b = 0 (kept for its dual part).
            let et = big[b] * c2 + big[c] * s2;
            let lt2 = sq[b] * c2 + sq[c] * s2;
            let g = gap_at(&lg, axis, b, c, D::from(c2), D::from(s2));
            let [w, ja, jt, fb] = inner_with(
                law,
                kernel,
                big[axis],
                et,
                sq[axis],
                lt2,
                true,
                Some(eta),
                g,
            )?;
            let v = [w, ja, jt * c2, jt * s2, fb];
            for k in 0..5 {
                sum[k] += v[k] * (half * wt);
            }
        }
    }
    let k = std::f64::consts::FRAC_2_PI;
    let mut out = SphereAverages {
        energy: sum[0] * k,
        i: [D::zero(); 3],
        fb: sum[4] * k,
    };
    out.i[axis] = sum[1] * k;
    out.i[b] = sum[2] * k;
    out.i[c] = sum[3] * k;
    Ok(out)
}

/// Gauss–Legendre panels `(lo, hi, order)` on `[lo, hi]` for an integrand analytic except at the
/// complex points `sing` (`(re, im)`): a panel takes the smallest order with
/// `(rho^0.9)^(-2n) <= 1e-15` (`rho` the Bernstein ellipse of its nearest singularity, as
/// [`fixed_orders`]) when that is at most 32, and is halved otherwise; at most `max_panels`
/// (the last ones then take 64 nodes). A singularity close to the real axis (a lock pinching the
/// strip) is thus approached by panels halving geometrically toward it, each of a fixed order.
fn graded_panels(
    lo: f64,
    hi: f64,
    sing: &[(f64, f64)],
    max_panels: usize,
) -> Vec<(f64, f64, usize)> {
    let need = |lo: f64, hi: f64| {
        let rho = sing
            .iter()
            .map(|&(x, y)| bernstein_rho(lo, hi, x, y))
            .fold(f64::INFINITY, f64::min);
        if rho.is_infinite() {
            0.0
        } else {
            (-FIXED_TOL.ln()) / (2.0 * ELLIPSE_MARGIN * rho.ln())
        }
    };
    let mut panels = vec![(lo, hi)];
    let mut done: Vec<(f64, f64, usize)> = Vec::new();
    while let Some((lo, hi)) = panels.pop() {
        let n = need(lo, hi);
        if n <= 32.0 || done.len() + panels.len() > max_panels {
            let m = GL_ORDERS
                .iter()
                .copied()
                .find(|&m| m as f64 >= n)
                .unwrap_or(64)
                .max(12);
            done.push((lo, hi, m));
        } else {
            let mid = 0.5 * (lo + hi);
            panels.push((lo, mid));
            panels.push((mid, hi));
        }
    }
    done
}

/// The complex `phi` (as `(re, im)`, nearest `[0, pi/2]`) where
/// `E_t(phi) = E_b cos^2 phi + E_c sin^2 phi` takes a value `E_s`, given `db = E_b - E_s` and
/// `dc = E_c - E_s` (formed by the caller without cancellation: at a lock `E* - E_max` is
/// `g0 (2 l_max + g0)` from the exact gap). `sin^2 phi = db/(db - dc)`; `None` when `E_s` lies
/// between `E_b` and `E_c` (a real point).
fn phi_singularity(db: f64, dc: f64) -> Option<(f64, f64)> {
    let prod = db * dc;
    if prod.is_nan() || prod <= 0.0 {
        return None;
    }
    let q = db / (db - dc);
    if q < 0.0 {
        Some((0.0, (db / (dc - db)).sqrt().asinh()))
    } else {
        Some((std::f64::consts::FRAC_PI_2, (dc / (db - dc)).sqrt().asinh()))
    }
}

/// The lock's point in `phi` for the inner integrals about `axis` (the transverse strain
/// `E_t(phi)` reaching `E*`), from the exact gap `lg`, or `None` without a lock or when the
/// largest stretch is the axis (the lock is then at `c = 1` for every `phi`).
fn lock_phi<D: Number>(
    lg: &Option<(D, D, [D; 3])>,
    axis: usize,
    b: usize,
    c: usize,
) -> Option<(f64, f64)> {
    let (g0, lmax, d) = lg.as_ref()?;
    if d[axis].re() == 0.0 {
        return None;
    }
    let (g0, lmax) = (g0.re(), lmax.re());
    let star = g0 * (2.0 * lmax + g0); // E* - E_max
    phi_singularity(-(star + d[b].re()), -(star + d[c].re()))
}

/// The outer average over `phi` by adaptive panels between `breaks`.
fn outer_adaptive<D: Number>(
    breaks: &[D],
    mut out: SphereAverages<D>,
    axis: usize,
    b: usize,
    c: usize,
    node: impl Fn(D) -> Result<[D; 5], FiberError>,
) -> Result<SphereAverages<D>, FiberError> {
    let mut failed = None;
    let v = adaptive::integrate(breaks, OUTER_RTOL, &mut |phi: D| match node(phi) {
        Ok(v) => v,
        Err(e) => {
            failed = Some(e);
            [D::from(f64::NAN); 5]
        }
    });
    if let Some(e) = failed {
        return Err(e);
    }
    let v = v.map_err(|_| FiberError::NoConvergence {
        solver: "sphere average over phi",
        reason: "the outer average did not converge (principal stretches of extreme ratios?)"
            .into(),
    })?;
    let k = std::f64::consts::FRAC_2_PI;
    out.energy = v[0] * k;
    out.i[axis] = v[1] * k;
    out.i[b] = v[2] * k;
    out.i[c] = v[3] * k;
    out.fb = v[4] * k;
    Ok(out)
}

/// Gauss–Legendre order of each piece of [`axisymmetric_scaled`].
const SCALED_ORDER: usize = 48;

/// The axisymmetric stress averages on *scaled* strains: axial strain `e s_a`, transverse
/// `e s_t`, returned divided by `e`, `[I_a/e, I_t/e]` (`I_t` the sum over both transverse
/// axes, `J_t`), regular at `e = 0`: the small-stretch series' equation (the 3D analogue of
/// [`crate::kinematics::Deformation::from_scaled_strains`]). The branches and the crossover cone
/// follow the signs of `s_a`, `s_t` (taut where `G = S_t + (S_a - S_t) c^2 > 0`,
/// `S_i = s_i (2 + e s_i)`, `|m|^2 - 1 = e G`), so that `e` may be a truncated Taylor series
/// with zero real part.
///
/// Each piece (`[0, c0]`, `[c0, 1]`) is taken by one 48-point Gauss–Legendre rule: at `e = 0`
/// the Taylor coefficient of order `k` of the integrand is a polynomial in `c` (each order of
/// `e` brings at most one factor `G`, of degree 2, and the law's and the kinematics' functions
/// are analytic at zero strain), of degree at most `2k + 4` also after the piece is mapped to a
/// fixed interval (the cone `c0(e)` is a series too), so the rule is exact to order 45 and the
/// coefficients carry only rounding. For a real `e != 0` it is accurate only while the
/// singularities stay far (small strains): the series' use.
///
/// # Errors
/// [`FiberError::OutOfRange`] when `s_a` and `s_t` are not of opposite signs (no cone).
pub fn axisymmetric_scaled<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: D,
    sa: D,
    st: D,
) -> Result<[D; 2], FiberError> {
    let sign = sa.re() * st.re();
    if sign.is_nan() || sign >= 0.0 {
        return Err(FiberError::OutOfRange {
            name: "scaled strains",
            range: "axial and transverse of opposite signs",
            value: sa.re(),
        });
    }
    let big_a = sa * (e * sa + 2.0);
    let big_t = st * (e * st + 2.0);
    let diff = big_a - big_t;
    let c0 = (-big_t / diff).sqrt();
    let taut_low = sa.re() < 0.0;
    let unit = matches!(kernel, Kernel::Unit);
    let lock = law.lock_strain();
    let eval = |c: D, taut: bool| -> [D; 2] {
        let c2 = c * c;
        let s2 = -c2 + 1.0;
        let g = big_t + diff * c2; // (|m|^2 - 1)/e
        let m = (e * g + 1.0).sqrt();
        let eps_over_e = g / (m + 1.0);
        let eps = e * eps_over_e;
        let ratio = if taut {
            law.taut_ratio(eps, lock.map(|es| -eps + es))
        } else {
            law.buckled_ratio(eps)
        };
        let t_over_e = ratio * eps_over_e;
        let f = if unit {
            t_over_e / (m * m)
        } else {
            t_over_e / m
        };
        [f * c2, f * s2]
    };
    let mut out = [D::zero(); 2];
    for (lo, hi, taut) in [(D::zero(), c0, taut_low), (c0, D::one(), !taut_low)] {
        let half = (hi - lo) * 0.5;
        let mid = (hi + lo) * 0.5;
        for &(x, w) in gauss_legendre(SCALED_ORDER) {
            let v = eval(mid + half * x, taut);
            out[0] += v[0] * half * w;
            out[1] += v[1] * half * w;
        }
    }
    Ok(out)
}
