//! Topic `linear-moduli`: eq:Ctensor, eq:lame, eq:nu0lin, eq:E0lin (app:Ezz).

use super::Eval;
use super::doc::{Check, Values, opaque, quad};
use crate::analytic::small_strain::{cone_moduli, linear_constants};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, tangent_stiffness};
use crate::law::PaperLaw;
use std::f64::consts::{FRAC_1_PI, FRAC_PI_2, FRAC_PI_4};

const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    let lc = linear_constants();
    let [q11, q12, q22] = cone_moduli(eta, opaque(FRAC_PI_4));
    let mut v = Values::default();
    v.num("c1111", lc.c1111)
        .num("c1122", lc.c1122)
        .num("lame_lambda", lc.lame_lambda)
        .num("lame_mu", lc.lame_mu)
        .num("poisson", lc.poisson)
        .num("young", lc.young)
        .num("q11", q11)
        .num("q12", q12)
        .num("q22", q22);
    let m4 = FRAC_1_PI * 2.0 * quad(|t: f64| t.cos().powi(4), 0.0, FRAC_PI_2, 2);
    let m22 = FRAC_1_PI * 2.0 * quad(|t: f64| (t.cos() * t.sin()).powi(2), 0.0, FRAC_PI_2, 2);
    let h = opaque(1e-9_f64);
    let hl = h.min(1e-5 * law.eps_star());
    let lin = opaque(PaperLaw::material_linear());
    let ts = tangent_stiffness(&lin, kernel, 1.0 + h, 1.0 - h)?;
    // Below 1e-13 a strain is not resolved by 1 + h well enough for the law's rows.
    let own = hl >= 1e-13;
    let tl = if own {
        tangent_stiffness(law, kernel, 1.0 + hl, 1.0 - hl)?
    } else {
        [[0.0; 2]; 2]
    };
    v.text(
        "own",
        if own {
            format!("`{}`", super::doc::num(hl))
        } else {
            "not checked: $10^{-5}\\varepsilon^\\ast$ is below what $1 + h$ resolves".into()
        },
    );
    let geo = 1000.0 * h + 1e-12;
    let stiff = 1000.0 * hl + 1000.0 * hl / law.eps_star() + 1e-12;
    let t = |q: &str, c: f64, n: f64, tol: f64, why: &str| Check::rel(q, c, n, tol, why);
    let mut checks = vec![
        t(
            r"$\langle\cos^4\rangle$ by quadrature",
            lc.c1111,
            m4,
            ROUNDING,
            "rounding",
        ),
        t(
            r"$\langle\cos^2\sin^2\rangle$ by quadrature",
            lc.c1122,
            m22,
            ROUNDING,
            "rounding",
        ),
        t(
            r"$C_{1111}$ vs $\partial\Sigma_1/\partial\lambda_1$",
            lc.c1111,
            ts[0][0],
            geo,
            r"$O(h)$",
        ),
        t(
            r"$C_{1122}$ vs $\partial\Sigma_1/\partial\lambda_2$",
            lc.c1122,
            ts[0][1],
            geo,
            r"$O(h)$",
        ),
        t(
            r"$C_{1122}$ vs $\partial\Sigma_2/\partial\lambda_1$",
            lc.c1122,
            ts[1][0],
            geo,
            r"$O(h)$",
        ),
        t(
            r"$C_{2222}$ vs $\partial\Sigma_2/\partial\lambda_2$",
            lc.c1111,
            ts[1][1],
            geo,
            r"$O(h)$",
        ),
        t(
            r"$\nu$ vs $(\partial\Sigma_2/\partial\lambda_1)/(\partial\Sigma_2/\partial\lambda_2)$",
            lc.poisson,
            ts[1][0] / ts[1][1],
            geo,
            r"$O(h)$",
        ),
        t(
            r"$E$ vs $\partial_1\Sigma_1 - \partial_2\Sigma_1\,\partial_1\Sigma_2/\partial_2\Sigma_2$",
            lc.young,
            ts[0][0] - ts[0][1] * ts[1][0] / ts[1][1],
            geo,
            r"$O(h)$",
        ),
    ];
    if own {
        checks.extend([
            t(
                r"this law: $C_{1111}(\pi/4)$ vs $\partial\Sigma_1/\partial\lambda_1$",
                q11,
                tl[0][0],
                stiff,
                r"$O(h(1 + 1/\varepsilon^\ast))$",
            ),
            t(
                r"this law: $C_{1122}(\pi/4)$ vs $\partial\Sigma_1/\partial\lambda_2$",
                q12,
                tl[0][1],
                stiff,
                r"$O(h(1 + 1/\varepsilon^\ast))$",
            ),
            t(
                r"this law: $C_{2222}(\pi/4)$ vs $\partial\Sigma_2/\partial\lambda_2$",
                q22,
                tl[1][1],
                stiff,
                r"$O(h(1 + 1/\varepsilon^\ast))$",
            ),
        ]);
    }
    Ok(Eval { values: v, checks })
}
