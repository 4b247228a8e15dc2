//! Topic `near-lock`: `ln lx = -C delta^(-1/2) + D` (NUMERICS §6).

use super::Eval;
use super::doc::{Check, Values, num, opaque, rate, tex_num};
use crate::asymptotic::near_lock::near_lock;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::{FiberLaw, PaperLaw};
use crate::problems::uniaxial::{Stretch, solve_uniaxial};

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    if law.eps_star().is_infinite() {
        return Err(FiberError::Unsupported {
            what: "the near-lock law needs a finite eps* (with eps* = inf there is no lock to \
                   approach)",
        });
    }
    if kernel == Kernel::Unit {
        return Err(FiberError::Unsupported {
            what: "the near-lock law is derived for the virial kernel; with the unit kernel the \
                   lateral stretch vanishes as a power of the gap instead (topic lock)",
        });
    }
    let nl = near_lock(law)?;
    let es = law.eps_star();
    let eta = law.eta();
    let big_l = nl.lock;
    let r = law.lock_residue().ok_or(FiberError::Unsupported {
        what: "the near-lock law needs a lock residue",
    })?;
    // The gaps: deep enough that C delta^(-1/2) >= 10 (1 + |D|) (the law's regime), at most
    // 1 - X = 1e-4, and the second a hundred times closer.
    let sd = nl.c / (10.0 * (1.0 + nl.d.abs()));
    let g = opaque(1e-4_f64).min(sd * sd / es);
    if g.is_nan() || g / 100.0 < 1e-13 {
        return Err(FiberError::Unsupported {
            what: "at this law the near-lock regime (C delta^(-1/2) large against D) lies closer \
                   to the lock than a reduced-stretch gap 1 - X of 1e-11, which a double does not \
                   resolve for the comparison",
        });
    }
    if es * (1.0 - g / 100.0) > crate::kinematics::MAX_STRAIN {
        return Err(FiberError::Unsupported {
            what: "the near-lock cross-check solves uniaxial points near the lock, which needs a \
                   lock strain eps* of at most 1e15 (above it the buckled cone |cos a| < 1/lz is \
                   narrower than the double resolution of the angle)",
        });
    }
    let mut pts = Vec::new();
    for gap in [g, g / 100.0] {
        let p = solve_uniaxial(law, kernel, Stretch::Reduced(1.0 - gap))?;
        pts.push((es * gap, p.ln_lambda_x, p.ln_k, gap));
    }
    let mut v = Values::default();
    v.num("big_l", big_l)
        .num("residue", r)
        .num("big_k", nl.k)
        .num("alpha0", nl.alpha0)
        .num("big_s0", nl.s0)
        .num("k_zero", nl.k0)
        .num("c_coef", nl.c)
        .resid("c_minus", big_l * nl.k / eta - nl.c, nl.c)
        .num("d_const", nl.d)
        .text(
            "deltas",
            format!("`{}`, `{}`", num(pts[0].0), num(pts[1].0)),
        )
        .text("ln_lx", format!("`{}`, `{}`", num(pts[0].1), num(pts[1].1)));
    let bound = |delta: f64| 10.0 * (1.0 + nl.c / es.sqrt() + nl.d.abs()) * (delta / es).sqrt();
    let mut checks = Vec::new();
    for &(delta, ln_lx, ln_k, gap) in &pts {
        let tag = format!("$X = 1 - {}$", tex_num(gap));
        checks.push(Check::abs(
            &format!(r"$\ln\lambda_x$ vs $-C\delta^{{-1/2}} + D$, {tag}"),
            nl.ln_lateral(delta),
            ln_lx,
            bound(delta),
            r"$O(\delta^{1/2})$",
        ));
        checks.push(Check::abs(
            &format!(r"$\ln k$ vs the law, {tag}"),
            nl.ln_k(delta),
            ln_k,
            bound(delta),
            r"$O(\delta^{1/2})$",
        ));
    }
    let (d1, x1, _, _) = pts[0];
    let (d2, x2, _, _) = pts[1];
    let r1 = x1 - nl.ln_lateral(d1);
    let r2 = x2 - nl.ln_lateral(d2);
    let e_coef = r1.abs() / d1.sqrt();
    let c_est = -(x2 - x1) / (d2.powf(-0.5) - d1.powf(-0.5));
    let d_est = x2 + c_est * d2.powf(-0.5);
    checks.extend([
        Check::abs(
            "observed power of the remainder",
            0.5,
            rate(d1, r1, d2, r2),
            0.1,
            r"the next term, $O(\delta^{1/2})$ relative",
        ),
        Check::abs(
            "$C$ from the secant",
            nl.c,
            c_est,
            3.0 * e_coef * (d1 * d2).sqrt() + 1e-9 * nl.c,
            r"$E\sqrt{\delta_1\delta_2}$",
        ),
        Check::abs(
            "$D$ from the secant",
            nl.d,
            d_est,
            3.0 * e_coef * d1.sqrt() + 1e-9 * (1.0 + nl.c / d2.sqrt()),
            r"$E\sqrt{\delta_1}$",
        ),
    ]);
    Ok(Eval { values: v, checks })
}
