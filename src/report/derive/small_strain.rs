//! Topic `small-strain`: eq:A, eq:B, eq:nu0_transcendental, the cone-split moduli, and the closed
//! form `eta = (4 - pi)/(4 + pi)` where `nu_c = 1`.

use super::Eval;
use super::doc::{Check, Values, opaque, quad, resid, small_strain_probe, tex_num};
use crate::analytic::small_strain::{
    alpha0_c, cone_moduli, eta_for_nu_c, fb_small, moment_a, moment_b, moment_c, nu_c,
    nu_c_residual, rho_slope,
};
use crate::asymptotic::series::small_stretch_series;
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, tangent_stiffness};
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::PI;

const ROUNDING: f64 = 1e-12;

/// The first two coefficients `nu_1`, `nu_2` of `nu(e)` from the series (topic `series`), or
/// `None` where the series is refused.
pub(crate) fn nu_terms(law: &PaperLaw, kernel: Kernel) -> Option<(f64, f64)> {
    let s = small_stretch_series(law, kernel, 2).ok()?;
    (s.nu[1].is_finite() && s.nu[2].is_finite()).then_some((s.nu[1], s.nu[2]))
}

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    let a0 = alpha0_c(eta)?;
    let nu = nu_c(eta)?;
    let [c11, c12, c22] = cone_moduli(eta, a0);
    let (am, bm, cm) = (moment_a(a0), moment_b(a0), moment_c(a0));
    let eta_one = (4.0 - PI) / (4.0 + PI);
    let terms = nu_terms(law, kernel).ok_or(FiberError::Unsupported {
        what: "the small-strain cross-check needs the small-stretch series, which this law's \
               coefficients leave the double range for (see `fibernet series`)",
    })?;
    let mut v = Values::default();
    v.num("alpha0", a0)
        .num("nu_c", nu)
        .num("moment_a", am)
        .num("moment_b", bm)
        .num("moment_c", cm)
        .num("c11", c11)
        .num("c12", c12)
        .num("c22", c22)
        .resid("resid", nu_c_residual(eta, a0), c11)
        .resid("nu_minus", nu - c12 / c22, nu)
        .num("fb_val", fb_small(eta)?)
        .num("slope", rho_slope(eta)?)
        .text(
            "nu12",
            format!(
                "{}, {}",
                resid(terms.0, (1.0 + nu).powi(2)),
                resid(terms.1, (1.0 + nu).powi(3))
            ),
        )
        .tex("eta_one", eta_one)
        .tex("nu_one", nu_c(opaque(eta_one))? - 1.0);

    let e = small_strain_probe(law, nu);
    let p1 = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
    let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
    let rich = 2.0 * p1.nu - p2.nu;
    let round = 1e-14 / e;
    let (n1, n2) = terms;
    let aq = quad(|t: f64| (t.cos() * t.sin()).powi(2), 0.0, a0, 2);
    let bq = quad(|t: f64| t.sin().powi(4), 0.0, a0, 2);
    let cq = quad(|t: f64| t.cos().powi(4), 0.0, a0, 2);
    let ts = tangent_stiffness(law, kernel, 1.0 + e, 1.0 - nu * e)?;
    // The moduli move at O(e) along the ray; their scale is C_1111 + |C_1122| + C_2222.
    let cscale = c11 + c12.abs() + c22;
    let ctol = 10.0 * (1.0 + nu) * (1.0 + 1.0 / law.eps_star()) * e * cscale + ROUNDING * cscale;
    let mut checks = vec![
        Check::abs(
            &format!(r"$\nu$ at $e = {}$", tex_num(e)),
            nu,
            p1.nu,
            2.0 * (n1.abs() * e + n2.abs() * e * e) + round,
            r"$\nu_1 e + \nu_2 e^2$",
        ),
        Check::abs(
            &format!(r"$\nu$ at $e = {}$", tex_num(2.0 * e)),
            nu,
            p2.nu,
            2.0 * (2.0 * n1.abs() * e + 4.0 * n2.abs() * e * e) + round,
            r"$2\nu_1 e + 4\nu_2 e^2$",
        ),
        Check::abs(
            r"Richardson $2\nu(e) - \nu(2e)$",
            nu,
            rich,
            4.0 * n2.abs() * e * e + 3.0 * round,
            r"$2\nu_2 e^2$ plus rounding",
        ),
        Check::rel(
            r"$(4-\pi)/(4+\pi)$ vs `eta_for_nu_c(1)` (step 10 at $\nu = 1$)",
            eta_one,
            eta_for_nu_c(opaque(1.0))?,
            ROUNDING,
            "rounding",
        ),
    ];
    if eta < 1.0 && nu > 1.0 / 3.0 {
        checks.push(Check::rel(
            r"round trip: `eta_for_nu_c(nu_c)` vs $\eta$ (step 10)",
            eta,
            eta_for_nu_c(nu)?,
            1e-9,
            r"rounding $\times$ the condition of step 10",
        ));
    }
    checks.extend([
        Check::rel(r"$A(\alpha_0)$ by quadrature", am, aq, ROUNDING, "rounding"),
        Check::rel(r"$B(\alpha_0)$ by quadrature", bm, bq, ROUNDING, "rounding"),
        Check::rel(r"$C(\alpha_0)$ by quadrature", cm, cq, ROUNDING, "rounding"),
        Check::abs(
            r"$C_{1111}$ vs $\partial\Sigma_1/\partial\lambda_1$",
            c11,
            ts[0][0],
            ctol,
            r"$O(e)$",
        ),
        Check::abs(
            r"$C_{1122}$ vs $\partial\Sigma_1/\partial\lambda_2$",
            c12,
            ts[0][1],
            ctol,
            r"$O(e)$",
        ),
        Check::abs(
            r"$C_{1122}$ vs $\partial\Sigma_2/\partial\lambda_1$",
            c12,
            ts[1][0],
            ctol,
            r"$O(e)$",
        ),
        Check::abs(
            r"$C_{2222}$ vs $\partial\Sigma_2/\partial\lambda_2$",
            c22,
            ts[1][1],
            ctol,
            r"$O(e)$",
        ),
    ]);
    Ok(Eval { values: v, checks })
}
