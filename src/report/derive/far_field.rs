//! Topic `far-field`: eq:ff_ac_beta, eq:ff_beta, eq:ff_Crrrr, eq:ff_Cphiphiphiphi, eq:ff_k,
//! eq:ff_S, eq:ff_rho, and the invariant-curve curvature `h` (NUMERICS §5).

use super::Eval;
use super::doc::{Check, Values, num, opaque};
use crate::analytic::far_field::{
    alpha0_far, decay_prefactors, exponent, far_field_residual, fb_far,
};
use crate::analytic::far_field::{curvature_w_taut_closed, curvature_w_total_closed};
use crate::analytic::small_strain::cone_moduli;
use crate::asymptotic::far_field::{curvature_closed_form, far_field_curve};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::cell::{CellLoad, CellOptions, Outer, solve_cell};

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    let a0 = alpha0_far(eta)?;
    let n = exponent(eta)?;
    let [crr, crp, cpp] = cone_moduli(eta, a0);
    let pre = decay_prefactors(eta)?;
    let curve = far_field_curve(law, kernel)?;
    let closed = curvature_closed_form(law, kernel)?;
    let w_t_closed = curvature_w_taut_closed(closed.n, closed.alpha0);
    let w_total = curvature_w_total_closed(closed.n);
    let uc = opaque(0.3_f64).min(0.1 * law.eps_star());
    let opts = CellOptions {
        points: 1,
        r_max: 1000.0,
        ..Default::default()
    };
    let sol = solve_cell(
        law,
        kernel,
        CellLoad::Contraction(uc),
        Outer::Infinite,
        &opts,
    )?;
    let f = &sol.fields;
    let last = f.r.len() - 1;
    let (rr, u) = (f.r[last], f.u[last]);
    let eps = -u / rr;
    let le = f.local_exponent[last];
    let mut v = Values::default();
    v.num("alpha0", a0)
        .num("n_far", n)
        .num("fb_far", fb_far(eta)?)
        .num("crr", crr)
        .num("crp", crp)
        .num("cpp", cpp)
        .resid("resid", far_field_residual(eta, a0), crr)
        .resid("n2_minus", n * n - cpp / crr, n * n)
        .num("p_k", pre.p_k)
        .num("p_s", pre.p_s)
        .resid("p_rho", pre.p_rho, 1.0)
        .num("h_curv", curve.h)
        .num("h_closed", closed.h)
        .text(
            "w_tb",
            format!("`{}`, `{}`", num(closed.w_taut), num(closed.w_buckled)),
        )
        .num("w_t_closed", w_t_closed)
        .num("g_zero", curve.g0)
        .resid("g0_plus", curve.g0 + n * (n + 1.0), n * (n + 1.0))
        .num("rho2", n * n - n + 1.0 - curve.h)
        .num("u_c", uc)
        .text(
            "cell_c",
            format!("`{}`, `{}`", num(sol.k_c()), num(sol.traction)),
        )
        .num("eps_far", eps)
        .num("le_far", le)
        .num("le_rem", (le - n - curve.h * eps) / (eps * eps));
    let c = 10.0 * (1.0 + n + curve.h.abs());
    let integ = 1e-9;
    let mut checks = vec![
        Check::abs(
            r"$h$: closed form (step 13) vs dual numbers (step 12)",
            closed.h,
            curve.h,
            1e-12 * (closed.h.abs() + n / 6.0),
            r"rounding ($10^{-12}(\lvert h\rvert + n/6)$)",
        ),
        Check::abs(
            r"$w_t$: closed form vs quadrature (step 14)",
            w_t_closed,
            closed.w_taut,
            4e-16 * closed.alpha0 + 1e-15 * closed.w_taut,
            r"rounding of $3\alpha_0/8$",
        ),
        Check::rel(
            r"$w_t + w_b$: closed form vs quadrature (step 14)",
            w_total,
            closed.w_taut + closed.w_buckled,
            1e-14,
            "rounding",
        ),
        Check::abs(
            r"local exponent at $R/R_c = 10^3$ vs $n + h\varepsilon$",
            n + curve.h * eps,
            le,
            c * c * eps * eps + integ * n,
            r"$O(\varepsilon^2)$",
        ),
        Check::abs(
            r"$k - 1 = 2S/(1-S)$ vs $(n+1)\varepsilon + (h+n+1)\varepsilon^2$",
            curve.anisotropy_excess(eps),
            2.0 * f.s[last] / (1.0 - f.s[last]),
            c * c * c * eps.powi(3) + integ * eps,
            r"$O(\varepsilon^3)$",
        ),
        Check::abs(
            r"$\rho/\rho_0 - 1$ vs step 17",
            curve.density_excess(eps),
            f.rho_excess[last],
            c * c * c * eps.powi(3) + integ * eps,
            r"$O(\varepsilon^3)$",
        ),
        Check::abs(
            r"$S$ vs $(k-1)/2$ (eq:ff_S), $k - 1$ of the curve",
            0.5 * curve.anisotropy_excess(eps),
            f.s[last],
            c * c * eps * eps + integ * eps,
            r"$O(\varepsilon^2)$",
        ),
        Check::abs(
            r"$f_b$ vs $f_b^\infty$",
            fb_far(eta)?,
            f.fb[last],
            c * eps / n.sqrt(),
            r"$O(\varepsilon/\sqrt n)$",
        ),
        Check::rel(
            r"$G(0)$ of the kernel vs $-n(n+1)$ (step 11)",
            -n * (n + 1.0),
            curve.g0,
            1e-12,
            "rounding",
        ),
    ];
    if let Some(amp) = sol.amplitude {
        checks.push(Check::rel(
            r"$\lvert u\rvert$ vs $AR^{-n}(1 + h\varepsilon/(n+1))$",
            amp * rr.powf(-n) * (1.0 + curve.h * eps / (n + 1.0)),
            -u,
            c * c * eps * eps + integ,
            r"relative $O(\varepsilon^2)$",
        ));
    }
    Ok(Eval { values: v, checks })
}
