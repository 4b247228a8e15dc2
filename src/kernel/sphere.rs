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
//! outer integrand non-smooth).

use crate::Number;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::MAX_STRAIN;
use crate::law::FiberLaw;
use crate::numeric::adaptive;

/// The panel test of each inner integral: a panel is accepted when its 16-point value and the sum
/// on its halves agree to this fraction of the integral's norm (shared by width). The accepted
/// halves are far more accurate than the difference tested: on a piece where the integrand is
/// analytic (every piece: the kinks are breakpoints) halving a panel squares the convergence
/// factor of the rule, so a difference of `1e-10` leaves an error below `1e-16` (the references
/// confirm `<= 1e-15`, `tests/sphere.rs`).
const INNER_RTOL: f64 = 1e-10;
/// Relative accuracy of the outer (phi) average.
const OUTER_RTOL: f64 = 2e-14;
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

/// The inner (axisymmetric) integrals over `c` in `[0, 1]`: `[W, J_a, J_t, fb]` with
/// `J_a = int T c^2/|m|^p`, `J_t = int T (1 - c^2)/|m|^p`.
///
/// `la2`, `lt2` are the squared stretches themselves (`1 + E`): when one is below `1/4`,
/// `|m|^2 = l_a^2 c^2 + l_t^2 (1 - c^2)` is formed from them, since `1 + E_t + ...` would cancel
/// (to nothing when `l_t^2` is below the rounding of 1), and `e = |m| - 1`.
fn inner<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea_big: D,
    et_big: D,
    la2: D,
    lt2: D,
) -> Result<[D; 4], FiberError> {
    inner_with(law, kernel, ea_big, et_big, la2, lt2, true)
}

/// [`inner`], with the energy (component 0) left at zero unless `with_energy` (the stress alone,
/// for the uniaxial solver, costs less).
#[allow(clippy::too_many_arguments)]
fn inner_with<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    ea_big: D,
    et_big: D,
    la2: D,
    lt2: D,
    with_energy: bool,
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
    let (la, lt) = (la2.sqrt(), lt2.sqrt());
    // The distance to the lock, without cancellation: at the end of largest strain it is
    // eps* - e_end, and away from it grows by (l_end^2 - |m|^2)/(l_end + |m|).
    let axis_top = a >= t;
    let gap_end = law.lock_strain().map(|es| {
        if axis_top {
            -(ea_big / (la + 1.0)) + es
        } else {
            -(et_big / (lt + 1.0)) + es
        }
    });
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
        let gap = gap_end.map(|g0| {
            if axis_top {
                g0 + diff * s2 / (la + m)
            } else {
                g0 - diff * c2 / (lt + m)
            }
        });
        let (tension, energy) = match (taut, with_energy) {
            (true, true) => (e * law.taut_ratio(e, gap), law.energy_with_gap(e, gap)),
            (true, false) => (e * law.taut_ratio(e, gap), D::zero()),
            (false, true) => (e * law.buckled_ratio(e), law.energy(e)),
            (false, false) => (e * law.buckled_ratio(e), D::zero()),
        };
        let f = if unit { tension / mm } else { tension / m };
        [energy, f * c2, f * s2]
    };
    // The pieces below the last breakpoint in c; the last piece in u = 1 - c.
    let n = breaks.len();
    let last = breaks[n - 2];
    let mut r = [D::zero(); 3];
    if n > 2 {
        r = adaptive::integrate(&breaks[..n - 1], INNER_RTOL, &mut |c: D| {
            eval(c, -c + 1.0, c - c0)
        })?;
    }
    let omc0 = -c0 + 1.0;
    let top = adaptive::integrate(&[D::zero(), -last + 1.0], INNER_RTOL, &mut |u: D| {
        eval(-u + 1.0, u, omc0 - u)
    })?;
    Ok([r[0] + top[0], r[1] + top[1], r[2] + top[2], fb])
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
    validate(law, &[ea, et, et])?;
    let (la, lt) = (ea + 1.0, et + 1.0);
    let [w, ja, jt, fb] = inner(
        law,
        kernel,
        ea * (ea + 2.0),
        et * (et + 2.0),
        la * la,
        lt * lt,
    )?;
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
    validate(law, &[ea, et, et])?;
    let (la, lt) = (ea + 1.0, et + 1.0);
    let [_, ja, jt, fb] = inner_with(
        law,
        kernel,
        ea * (ea + 2.0),
        et * (et + 2.0),
        la * la,
        lt * lt,
        false,
    )?;
    Ok([ja, jt * 0.5, fb])
}

/// The averages of a deformation with principal strains `e = [e1, e2, e3]` (any order): one
/// inner integral when two are equal, the outer average over `phi` otherwise (module docs).
///
/// # Errors
/// As [`axisymmetric`]; [`FiberError::NoConvergence`] when the outer average does not converge
/// (principal stretches of extreme ratios).
pub fn principal<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: [D; 3],
) -> Result<SphereAverages<D>, FiberError> {
    validate(law, &e)?;
    let big: [D; 3] = [
        e[0] * (e[0] + 2.0),
        e[1] * (e[1] + 2.0),
        e[2] * (e[2] + 2.0),
    ];
    let sq: [D; 3] = std::array::from_fn(|i| (e[i] + 1.0) * (e[i] + 1.0));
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
    let mut out = SphereAverages {
        energy: D::zero(),
        i: [D::zero(); 3],
        fb: D::zero(),
    };
    if plain && r[b] == r[c] {
        let [w, ja, jt, fb] = inner(law, kernel, big[axis], big[b], sq[axis], sq[b])?;
        out.energy = w;
        out.i[axis] = ja;
        out.i[b] = jt * 0.5;
        out.i[c] = jt * 0.5;
        out.fb = fb;
        return Ok(out);
    }
    // Outer trapezoidal average over phi in [0, pi/2], nodes phi_j = j (pi/2)/n.
    let node = |phi: f64| -> Result<[D; 5], FiberError> {
        let (s, co) = phi.sin_cos();
        let (c2, s2) = (co * co, s * s);
        let et = big[b] * c2 + big[c] * s2;
        let lt2 = sq[b] * c2 + sq[c] * s2;
        let [w, ja, jt, fb] = inner(law, kernel, big[axis], et, sq[axis], lt2)?;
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
                let [w, ja, jt, fb] = inner(law, kernel, big[axis], et, sq[axis], lt2)?;
                Ok([w, ja, jt * c2, jt * s2, fb])
            },
        );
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
