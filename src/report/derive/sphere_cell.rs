//! Topic `sphere-cell`: the spherical cell's ODE (Cauchy and nominal forms), the far-field
//! septic for `n3`, the decay laws and the eta laws (MODEL.md §11, NUMERICS.md §12).

use super::Eval;
use super::doc::{Check, Values, num, quad};
use crate::analytic::sphere_far_field as ff3;
use crate::error::FiberError;
use crate::kernel::general::Dim;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::cell::{CellLoad, CellOptions, Outer, far_field_curve_in, solve_cell_in};

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    if law.eps_star() < 1e-5 {
        return Err(FiberError::Unsupported {
            what: "the sphere-cell cross-check samples the decay laws at strains near 1e-6 for a \
                   cell contraction of 0.1 eps*, which needs eps* >= 1e-5",
        });
    }
    let eta = law.eta();
    let c0 = ff3::cos_alpha0_far(eta)?;
    let n3 = ff3::exponent(eta)?;
    // The cone-split moments by quadrature (not their closed forms): k = 1 for c > c0.
    let m = |f: &dyn Fn(f64) -> f64| eta * quad(f, 0.0, c0, 4) + quad(f, c0, 1.0, 4);
    let m40 = m(&|c: f64| c.powi(4));
    let m22 = m(&|c: f64| c * c * (1.0 - c * c));
    let m04 = m(&|c: f64| (1.0 - c * c).powi(2));
    let w = 1.0 - eta;
    let m40_closed = (1.0 - w * c0.powi(5)) / 5.0;
    let indicial = m40 * n3 * n3 - m40 * n3 + m22 - m04;
    let curve = far_field_curve_in(law, kernel, Dim::Three)?;
    let pre = ff3::decay_prefactors(eta)?;
    // A cell solve: the local exponent and the decay laws far out.
    let uc = 0.3f64.min(0.1 * law.eps_star());
    let opts = CellOptions {
        points: 0,
        r_max: 1000.0,
        ..CellOptions::default()
    };
    let sol = solve_cell_in(
        law,
        kernel,
        Dim::Three,
        CellLoad::Contraction(uc),
        Outer::Infinite,
        &opts,
    )?;
    // The local exponent at R/Rc = 1000; the decay laws where the linear strain is about 1e-6
    // (k - 1 is formed from k, so a smaller strain would lose its digits to rounding).
    let r_s = (uc / 1e-6).powf(1.0 / (n3 + 1.0)).clamp(1.0, 1000.0);
    let f = sol.fields_at(law, kernel, &[1000.0, r_s])?;
    let eps = -f.u[0] / f.r[0];
    let le = f.local_exponent[0];
    let ep_s = f.u[1] / f.r[1];
    let eps_s = -ep_s;
    let k_pref = (f.k[1] - 1.0) / ep_s;
    let s3_pref = f.s[1] / (f.k[1] - 1.0);
    let rho_pref = f.rho_excess[1] / ep_s;
    let tol_s = 10.0 * (1.0 + n3 * n3 + curve.h.abs()) * eps_s + 1e-14 / eps_s;
    let near_one = ff3::exponent_eta_near_one(eta);
    let small = ff3::exponent_small_eta(eta);
    let mut v = Values::default();
    v.num("c0", c0)
        .num("n3", n3)
        .num("alpha0", c0.acos())
        .resid("septic", ff3::far_field_residual(eta, c0), 1.0)
        .text(
            "moments",
            format!("`{}`, `{}`, `{}`", num(m40), num(m22), num(m04)),
        )
        .num("n3_second", ff3::second_exponent(eta)?)
        .num("fb_far", ff3::fb_far(eta)?)
        .text(
            "prefactors",
            format!(
                "`{}`, `{}`, `{}`",
                num(pre.p_k),
                num(pre.p_s3),
                num(pre.p_rho)
            ),
        )
        .num("h_curv", curve.h)
        .num("g_zero", curve.g0)
        .text("eta_laws", format!("`{}`, `{}`", num(near_one), num(small)))
        .num("const_n3_zero", ff3::exponent_at_zero_eta())
        .num("const_n3_slope", ff3::exponent_slope_at_zero_eta())
        .text(
            "cell_c",
            format!(
                "`{}`, `{}`, `{}`",
                num(uc),
                num(sol.k_c()),
                num(sol.traction)
            ),
        )
        .num("le_far", le)
        .num("r_s", r_s);
    let checks = vec![
        Check::abs(
            r"indicial equation $M_{40}n_3^2 - M_{40}n_3 + M_{22} - M_{04}$ at the septic's $n_3$ (moments by quadrature)",
            0.0,
            indicial,
            1e-14,
            "rounding",
        ),
        Check::rel(
            r"$M_{40}$: closed form (step 3) vs quadrature",
            m40_closed,
            m40,
            1e-14,
            "rounding",
        ),
        Check::rel(
            r"kernel's $G(0)$ (the flow at $\varepsilon \to 0$) vs $-n_3(n_3+1)$",
            -n3 * (n3 + 1.0),
            curve.g0,
            1e-8,
            r"$O(t^2)$, $t = 10^{-6}$ of the law's scale",
        ),
        Check::abs(
            r"local exponent at $R/R_c = 10^3$ vs $n_3 + h\varepsilon$",
            n3 + curve.h * eps,
            le,
            10.0 * (1.0 + n3 + curve.h.abs()) * eps * eps + 1e-9,
            r"$O(\varepsilon^2)$",
        ),
        Check::abs(
            r"$(k-1)/(u/R)$ at $R_s$ vs $-(n_3+1)$",
            pre.p_k,
            k_pref,
            tol_s,
            r"$O(\varepsilon)$ + rounding of $k - 1$",
        ),
        Check::abs(
            r"$S_3/(k-1)$ at $R_s$ vs $2/5$",
            0.4,
            s3_pref,
            tol_s,
            r"$O(\varepsilon)$ + rounding of $k - 1$",
        ),
        Check::abs(
            r"$(\rho/\rho_0 - 1)/(u/R)$ at $R_s$ vs $-(2-n_3)$",
            pre.p_rho,
            rho_pref,
            tol_s,
            r"$O(\varepsilon)$",
        ),
        Check::abs(
            r"$n_3$ vs the $\eta \to 1$ law (step 7)",
            near_one,
            n3,
            0.6 * w * w + 1e-15,
            r"$O((1-\eta)^2)$: at most $0.6(1-\eta)^2$ on $(0, 1]$",
        ),
    ];
    Ok(Eval { values: v, checks })
}
