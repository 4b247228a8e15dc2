//! Topic `e0-zz`: the small-strain modulus `E0_zz(eta)` in closed form (NUMERICS §4, eq:Econd,
//! eq:E0lin).

use super::Eval;
use super::doc::{Check, Values, num, opaque, small_strain_probe, tex_num};
use crate::analytic::eta_laws::e0_zz_near_one;
use crate::analytic::small_strain::{alpha0_c, cone_moduli, e0_zz, moment_a, moment_c, nu_c};
use crate::asymptotic::series::small_stretch_series;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_2_PI, PI};

const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    let a0 = alpha0_c(eta)?;
    let nu = nu_c(eta)?;
    let e0 = e0_zz(eta)?;
    let [c11, c12, c22] = cone_moduli(eta, a0);
    let (s, _) = a0.sin_cos();
    // Step 4 of the derivation, in the crossover angle alone.
    let alt = FRAC_2_PI
        * ((1.0 - eta) * (0.5 * a0 + 0.25 * (2.0 * a0).sin() - moment_a(a0) / (s * s))
            + PI * eta / 16.0 * (3.0 - nu));
    let series = small_stretch_series(law, kernel, 2).map_err(|_| FiberError::Unsupported {
        what: "the e0-zz cross-check needs the small-stretch series, which this law's \
               coefficients leave the double range for (see `fibernet series`)",
    })?;
    let (m1, m2) = (series.e_zz[1].abs(), series.e_zz[2].abs());
    if !(m1.is_finite() && m2.is_finite()) {
        return Err(FiberError::Unsupported {
            what: "the e0-zz cross-check needs the small-stretch series, whose coefficients \
                   leave the double range for this law (see `fibernet series`)",
        });
    }
    let mut v = Values::default();
    v.num("alpha0", a0)
        .num("nu_c", nu)
        .num("moment_a", moment_a(a0))
        .num("moment_c", moment_c(a0))
        .num("c11", c11)
        .num("c12", c12)
        .num("c22", c22)
        .num("e0_zz", e0)
        .num("econd", c11 - c12 * c12 / c22)
        .num("alt", alt)
        .num("near_one", e0_zz_near_one(eta))
        .text(
            "e12",
            format!("`{}`, `{}`", num(series.e_zz[1]), num(series.e_zz[2])),
        )
        .tex("e0_one", e0_zz(opaque(1.0))?);

    let e = small_strain_probe(law, nu);
    let p1 = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
    let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
    let round = 1e-14 / e * e0;
    let checks = vec![
        Check::abs(
            &format!(r"secant $E_{{zz}}$ at $e = {}$", tex_num(e)),
            e0,
            p1.e_zz,
            2.0 * (m1 * e + m2 * e * e) + round,
            r"$E_1 e + E_2 e^2$",
        ),
        Check::abs(
            &format!(r"secant $E_{{zz}}$ at $e = {}$", tex_num(2.0 * e)),
            e0,
            p2.e_zz,
            2.0 * (2.0 * m1 * e + 4.0 * m2 * e * e) + round,
            r"$2E_1 e + 4E_2 e^2$",
        ),
        Check::abs(
            r"Richardson $2E_{zz}(e) - E_{zz}(2e)$",
            e0,
            2.0 * p1.e_zz - p2.e_zz,
            4.0 * m2 * e * e + 3.0 * round,
            r"$2E_2 e^2$ plus rounding",
        ),
        Check::abs(
            &format!(
                r"tangent $d\Sigma_{{zz}}/d\lambda_z$ at $e = {}$",
                tex_num(e)
            ),
            e0,
            p1.e_tangent,
            2.0 * (2.0 * m1 * e + 3.0 * m2 * e * e) + round,
            r"$2E_1 e + 3E_2 e^2$",
        ),
        Check::rel(
            "eq:Econd form",
            e0,
            c11 - c12 * c12 / c22,
            ROUNDING,
            "rounding",
        ),
        Check::rel(r"$\alpha_0$-only form (step 4)", e0, alt, 1e-10, "rounding"),
    ];
    Ok(Eval { values: v, checks })
}
