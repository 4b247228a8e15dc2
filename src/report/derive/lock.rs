//! Topic `lock`: eq:nuinf and the buckled fraction at the lock, and why `lx -> 0`.

use super::Eval;
use super::doc::{Check, Values, num, rate, tex_num};
use crate::analytic::lock::{alpha0_lock, fb_lock, nu_lock};
use crate::asymptotic::near_lock::{leading_coefficient, near_lock};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::{FiberLaw, PaperLaw};
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_2_PI, PI, SQRT_2};

/// The smallest gap `1 - X` the cross-check uses: below it `1 - X` is not resolved by a double
/// near 1 well enough for a two-point comparison.
const MIN_GAP: f64 = 1e-13;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    if law.eps_star().is_infinite() {
        return Err(FiberError::Unsupported {
            what: "the lock limits need a finite eps* (with eps* = inf nothing locks: nu and fb \
                   tend to 0 only as the stretch grows without bound)",
        });
    }
    let es = law.eps_star();
    let eta = law.eta();
    let big_l = 1.0 + es;
    let r = law.lock_residue().ok_or(FiberError::Unsupported {
        what: "the lock topic needs a law with a double-pole lock",
    })?;
    let c_lead = leading_coefficient(es, r, eta);
    if !r.is_finite() || !c_lead.is_finite() || !big_l.powf(2.5).is_finite() {
        return Err(FiberError::Unsupported {
            what: "the lock topic needs the residue R* = eps*^3 and L^(5/2) inside the double \
                   range (eps* up to about 5e102)",
        });
    }
    let unit_pre = eta * big_l.powf(2.5) / (SQRT_2 * r);
    let root = (big_l * big_l - 1.0).sqrt();
    // The first gap: where lx is negligible (virial) or small (unit kernel), at most 1e-4.
    let g = match kernel {
        Kernel::Virial => {
            let nl = near_lock(law)?;
            // -C delta^(-1/2) + D = -40.
            let sd = nl.c / (40.0 + nl.d.max(0.0));
            (sd * sd / es).min(1e-4)
        }
        Kernel::Unit => {
            let sd = 1e-2 / unit_pre;
            (sd * sd / es).min(1e-4)
        }
    };
    if g.is_nan() || g / 100.0 < MIN_GAP {
        return Err(FiberError::Unsupported {
            what: "at this law lambda_x becomes small only within a reduced-stretch gap 1 - X \
                   below 1e-11 of the lock, which a double does not resolve for the comparison",
        });
    }
    let fbl = fb_lock(es)?;
    let mut checks = Vec::new();
    let mut lxs = Vec::new();
    let mut pts = Vec::new();
    for gap in [g, g / 100.0] {
        let p = solve_uniaxial(law, kernel, Stretch::Reduced(1.0 - gap))?;
        let delta = es * gap;
        let lx = p.lambda_x;
        lxs.push(lx);
        let lx_law = match kernel {
            Kernel::Virial => 0.0,
            Kernel::Unit => unit_pre * delta.sqrt(),
        };
        pts.push((delta, lx));
        let tag = format!("$1 - X = {}$", tex_num(gap));
        let (nu_tol, fb_lx) = match kernel {
            Kernel::Virial => (1e-10, 0.0),
            Kernel::Unit => {
                let rel = 10.0 * ((delta / big_l).sqrt() + lx_law * (1.0 / lx_law).ln());
                checks.push(Check::rel(
                    &format!(r"$\lambda_x$ vs step 4, {tag}"),
                    lx_law,
                    lx,
                    rel,
                    r"$O(\delta^{1/2}) + O(\lambda_x\ln(1/\lambda_x))$",
                ));
                (rel * lx_law + 1e-10, rel * lx_law * lx_law)
            }
        };
        checks.push(Check::rel(
            &format!(r"$\nu$ vs $(1 - \lambda_x)/(\varepsilon^\ast - \delta)$ (step 5), {tag}"),
            (1.0 - lx_law) / (es - delta),
            p.nu,
            nu_tol,
            if kernel == Kernel::Virial {
                r"rounding ($\lambda_x$ negligible)"
            } else {
                r"the error of the step 4 $\lambda_x$"
            },
        ));
        let pred_fb =
            FRAC_2_PI * delta / (big_l * root) - lx_law * lx_law * root / (PI * big_l * big_l);
        checks.push(Check::abs(
            &format!(r"$f_b$ vs $f_b^{{\rm lock}}$ + step 7, {tag}"),
            fbl + pred_fb,
            p.fb,
            10.0 * (delta / big_l).powi(2) + 2.0 * fb_lx + 1e-12,
            r"$O(\delta^2)$",
        ));
    }
    if kernel == Kernel::Unit {
        checks.push(Check::abs(
            r"observed power of $\lambda_x$ in $\delta$",
            0.5,
            rate(pts[0].0, pts[0].1, pts[1].0, pts[1].1),
            0.05,
            r"$O(\delta^{1/2})$ corrections",
        ));
    }
    let mut v = Values::default();
    v.num("big_l", big_l)
        .num("residue", r)
        .num("nu_lock", nu_lock(es)?)
        .num("a0_lock", alpha0_lock(es)?)
        .num("fb_lock", fbl)
        .num("c_lead", c_lead)
        .num("unit_pre", unit_pre)
        .text("gaps", format!("`{}`, `{}`", num(g), num(g / 100.0)))
        .text("lxs", format!("`{}`, `{}`", num(lxs[0]), num(lxs[1])));
    Ok(Eval { values: v, checks })
}
