//! Topic `crossover`: eq:astar, eq:buckledfrac, and the cancellation-free `tan^2 a0 = E1/(-E2)`.

use super::Eval;
use super::doc::{Check, Values, num, opaque, quad, sample_point};
use crate::analytic::{lock, small_strain};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{buckled_fraction, crossover_angle, deformed_angle, orientation_density};
use crate::law::PaperLaw;
use std::f64::consts::FRAC_PI_2;

const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let p = sample_point(law, kernel)?;
    let (l1, l2) = (p.stretch, p.lambda_x);
    let e1 = p.strain;
    let e2 = p.ln_lambda_x.exp_m1();
    let big1 = e1 * (2.0 + e1);
    let big2 = (2.0 * p.ln_lambda_x).exp_m1();
    let a0 = crossover_angle(e1, e2);
    let fb = buckled_fraction(a0);
    let k = p.k;
    let at0 = deformed_angle(a0, k);
    let nu = small_strain::nu_c(law.eta())?;
    // A tiny uniaxial strain: the printed form loses about log10(1/|E2|) digits.
    let te1 = opaque(1e-9) * (1.0 / nu).min(1.0);
    let te2 = -nu * te1;
    let (t1, t2) = (1.0 + te1, 1.0 + te2);
    let (tb1, tb2) = (te1 * (2.0 + te1), te2 * (2.0 + te2));
    let t_eform = -tb2 / (tb1 - tb2);
    let t_printed = (1.0 - t2 * t2) / (t1 * t1 - t2 * t2);
    let mut v = Values::default();
    v.num("e1_s", e1)
        .num("e2_s", e2)
        .num("big1", big1)
        .num("big2", big2)
        .num("alpha0", a0)
        .num("cos2", -big2 / (big1 - big2))
        .num("at0", at0)
        .num("fb_val", fb)
        .num("fb_small", small_strain::fb_small(law.eta())?)
        .text(
            "fb_lock",
            if law.eps_star().is_finite() {
                format!("`{}`", num(lock::fb_lock(law.eps_star())?))
            } else {
                "(no lock)".into()
            },
        )
        .num("te1", te1)
        .text("t_stretches", format!("`{}`, `{}`", num(t1), num(t2)));

    let (s, c) = a0.sin_cos();
    let m_direct = (l1 * l1 * c * c + l2 * l2 * s * s).sqrt();
    let m_e = (big1 * c * c + big2 * s * s) / (m_direct + 1.0);
    let printed = (1.0 - l2 * l2) / (l1 * l1 - l2 * l2);
    let eform = -big2 / (big1 - big2);
    let fb_quad = 2.0 * quad(|t| orientation_density(t, k), at0, FRAC_PI_2, 8);
    let checks = vec![
        Check::rel(
            r"$\lvert m(\alpha_0)\rvert$ from the stretches",
            1.0,
            m_direct,
            ROUNDING,
            "rounding",
        ),
        Check::abs(
            r"$e(\alpha_0)$ in the $E$ form",
            0.0,
            m_e,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$f_b$: quadrature $2\int_{\tilde\alpha_0}^{\pi/2}\tilde P\,d\tilde\alpha$",
            fb,
            fb_quad,
            ROUNDING,
            "rounding",
        ),
        Check::rel(r"$f_b$ of the solver", fb, p.fb, ROUNDING, "rounding"),
        Check::rel(
            r"$\alpha_0$ of the solver",
            a0,
            p.alpha0,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"sample: printed $\cos^2\alpha_0$ vs $E$ form",
            eform,
            printed,
            1e-13 / big2.abs().min(1.0),
            r"rounding $/\lvert E_2\rvert$",
        ),
        Check::rel(
            r"$e_1^{\rm t}$: printed $\cos^2\alpha_0$ vs $E$ form",
            t_eform,
            t_printed,
            1e-13 / tb2.abs(),
            r"rounding $/\lvert E_2\rvert$ (cancellation)",
        ),
        Check::rel(
            r"$e_1^{\rm t}$: $\tan^2\alpha_0$ vs $1/\nu_c$",
            1.0 / nu,
            tb1 / (-tb2),
            (1.0 + nu) * te1,
            r"$O((1+\nu_c) e_1)$",
        ),
    ];
    Ok(Eval { values: v, checks })
}
