//! Topic `density`: eq:densityratio, eq:Srho, eq:rho_small.

use super::Eval;
use super::doc::{Check, Values, quad_tan, sample_point, small_strain_probe, tex_num};
use crate::analytic::small_strain::{nu_c, rho_slope};
use crate::asymptotic::series::small_stretch_series;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{density_ratio, order_parameter, orientation_density};
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, UniaxialPoint, solve_uniaxial};
use std::f64::consts::PI;

const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let p = sample_point(law, kernel)?;
    let (l1, l2, k) = (p.stretch, p.lambda_x, p.k);
    let s = order_parameter(k);
    let slope = rho_slope(law.eta())?;
    let nu = nu_c(law.eta())?;
    let exact = density_ratio(l1, l2);
    let mut v = Values::default();
    v.num("lambda1", l1)
        .num("lambda2", l2)
        .num("k_val", k)
        .num("s_val", s)
        .num("rho", exact)
        .num("rho_k", k / (l1 * l1))
        .num("rho_s", (1.0 + s) / ((1.0 - s) * l1 * l1))
        .num("ln_rho", -l1.ln() - l2.ln())
        .num("nu_c", nu)
        .num("slope", slope)
        .text("densifies", if slope > 0.0 { "yes" } else { "no" });

    let lk = [-p.ln_k.abs(), p.ln_k.abs()];
    let area = 2.0 * quad_tan(|sn, c| 1.0 / (c * c / (l1 * l1) + sn * sn / (l2 * l2)), &lk);
    let deformed = |g: &dyn Fn(f64, f64) -> f64| {
        2.0 * quad_tan(|sn, c| g(sn, c) * orientation_density(sn.atan2(c), k), &lk)
    };
    let sin2 = deformed(&|sn, _| sn * sn);
    let s_num = deformed(&|sn, c| (c - sn) * (c + sn));
    let e = small_strain_probe(law, nu);
    let pe = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
    let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
    // rho - 1 = -(e1 + e2 + e1 e2)/(l1 l2), without cancellation.
    let excess = |q: &UniaxialPoint| {
        let e2 = q.ln_lambda_x.exp_m1();
        -(q.strain + e2 + q.strain * e2) / (q.stretch * q.lambda_x)
    };
    let s1 = excess(&pe) / e;
    let s2 = excess(&p2) / (2.0 * e);
    // The O(e) and O(e^2) terms of the slope: the coefficients rho_2, rho_3 of the series.
    let series = small_stretch_series(law, kernel, 3).map_err(|_| FiberError::Unsupported {
        what: "the density cross-check needs the small-stretch series, which this law's \
               coefficients leave the double range for (see `fibernet series`)",
    })?;
    let (r2, r3) = (series.rho[2].abs(), series.rho[3].abs());
    if !(r2.is_finite() && r3.is_finite()) {
        return Err(FiberError::Unsupported {
            what: "the density cross-check needs the small-stretch series, whose coefficients \
                   leave the double range for this law (see `fibernet series`)",
        });
    }
    let round = 1e-12 * (1.0 + slope.abs());
    let trunc = 2.0 * (r2 * e + r3 * e * e) + round;
    let checks = vec![
        Check::rel(
            r"$\pi/\mathrm{area}$ vs $1/(\lambda_1\lambda_2)$",
            exact,
            PI / area,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"eq:Srho with the quadrature $S$",
            exact,
            (1.0 + s_num) / (2.0 * sin2 * l1 * l1),
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"solver's $\rho/\rho_0$",
            exact,
            p.rho,
            ROUNDING,
            "rounding",
        ),
        Check::abs(
            &format!(r"$(\rho/\rho_0 - 1)/e$ at $e = {}$", tex_num(e)),
            slope,
            s1,
            trunc,
            r"$\rho_2 e + \rho_3 e^2$",
        ),
        Check::abs(
            &format!(r"same at $e = {}$", tex_num(2.0 * e)),
            slope,
            s2,
            2.0 * (2.0 * r2 * e + 4.0 * r3 * e * e) + round,
            r"$2\rho_2 e + 4\rho_3 e^2$",
        ),
        Check::abs(
            r"Richardson $2s(e) - s(2e)$",
            slope,
            2.0 * s1 - s2,
            4.0 * r3 * e * e + 3.0 * round,
            r"$O(e^2)$ plus rounding",
        ),
    ];
    Ok(Eval { values: v, checks })
}
