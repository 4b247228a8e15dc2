//! Topic `sphere-small-strain`: the 3D small-strain closed forms (the crossover cone's quintic,
//! `nu_c`, `E0_zz`), the material-linear limit and the eta laws (MODEL.md §10,
//! `analytic::sphere`, `analytic::sphere_eta_laws`).

use super::Eval;
use super::doc::{Check, Values, opaque, tex_num};
use crate::analytic::sphere::{cos_alpha0_c, e0_zz, nu_c};
use crate::analytic::sphere_eta_laws as el;
use crate::asymptotic::series::small_stretch_series_sphere;
use crate::error::FiberError;
use crate::kernel::general::principal_tangent;
use crate::kernel::stress::Kernel;
use crate::law::{LinearLaw, PaperLaw};
use crate::problems::uniaxial::Stretch;
use crate::problems::uniaxial_sphere::solve_uniaxial_sphere;

const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    if eta < 1e-4 {
        // nu_c grows like eta^(-1/3)/2: the probe strain times nu_c^2 leaves the linear regime,
        // and the series' Newton step loses the digits of its residual.
        return Err(FiberError::Unsupported {
            what: "the 3D small-strain cross-checks need eta >= 1e-4 (below, nu_c is large and the small-strain probe leaves the linear regime); the closed forms themselves hold (analytic::sphere)",
        });
    }
    let c0 = cos_alpha0_c(eta)?;
    let nu = nu_c(eta)?;
    let e0 = e0_zz(eta)?;
    let c2 = c0 * c0;
    let quintic = 1.0 - 5.0 * c2 + (1.0 - eta) * c2 * c0 * (5.0 - c2);
    let m = el::material_linear_3d();
    let mut v = Values::default();
    v.num("c0", c0)
        .num("alpha0", c0.acos())
        .num("nu_c", nu)
        .num("e0_zz", e0)
        .num("fb", c0)
        .num("lambda", m.lambda)
        .num("mu", m.mu)
        .num("young", m.young)
        .num("poisson", m.poisson)
        .num("nu_one", el::nu_c_near_one(eta))
        .num("e0_one", el::e0_zz_near_one(eta))
        .num("x_star", el::x_star(eta))
        .num("nu_small", el::nu_c_small_eta(eta))
        .num("e0_small", el::e0_zz_small_eta(eta));
    // The 3D solver at a small strain, where it differs from the closed forms at O(e).
    let e = opaque(1e-7f64).min(1e-4 * law.eps_star());
    let p = solve_uniaxial_sphere(law, kernel, Stretch::Strain(e))?;
    let series = small_stretch_series_sphere(law, kernel, 1)?;
    let h = opaque(1e-8);
    let t = principal_tangent(&LinearLaw, kernel, &[1.0 + h, 1.0 - 0.3 * h, 1.0 + 0.1 * h])?;
    let tiny = opaque(1e-8);
    let near = opaque(0.99);
    v.text("probe", tex_num(e));
    let solver_tol = 100.0 * e * (1.0 + 1.0 / law.eps_star()) + 1e-9;
    let checks = vec![
        Check::abs(
            r"quintic $p(c_0)$ at the computed root",
            0.0,
            quintic,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$\nu_c$ vs the 3D solver at $e = $ probe",
            nu,
            p.nu,
            solver_tol,
            r"$O(e)$",
        ),
        Check::rel(
            r"$E^0_{zz}$ vs the 3D solver's $E_{zz}$ at $e = $ probe",
            e0,
            p.e_zz,
            solver_tol,
            r"$O(e)$",
        ),
        Check::rel(
            r"$\cos\alpha_0$ vs the solver's buckled fraction",
            c0,
            p.fb,
            solver_tol,
            r"$O(e)$",
        ),
        Check::rel(
            r"$\nu_c$ vs the series' $\nu_0$ (Newton on Taylor series)",
            nu,
            series.nu[0],
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$\lambda + 2\mu$ vs the sphere kernel's $\partial\sigma_1/\partial\lambda_1$ (linear law)",
            m.lambda + 2.0 * m.mu,
            t[0][0],
            1000.0 * h,
            r"$O(h)$",
        ),
        Check::rel(
            r"$\lambda$ vs $\partial\sigma_1/\partial\lambda_2$ (linear law)",
            m.lambda,
            t[0][1],
            1000.0 * h,
            r"$O(h)$",
        ),
        Check::abs(
            &format!(
                r"$\nu_c$ vs $1/(2x_\ast) - 1/2$ at $\eta = {}$",
                tex_num(tiny)
            ),
            el::nu_c_small_eta(tiny),
            nu_c(tiny)?,
            2.0 * el::x_star(tiny),
            r"$O(x_\ast)$",
        ),
        Check::abs(
            &format!(
                r"$E^0_{{zz}}$ vs $x_\ast/2 - 3x_\ast^2/4$ at $\eta = {}$",
                tex_num(tiny)
            ),
            el::e0_zz_small_eta(tiny),
            e0_zz(tiny)?,
            2.0 * el::x_star(tiny).powi(3),
            r"$O(x_\ast^3)$",
        ),
        Check::abs(
            &format!(r"$\nu_c$ vs near-one law at $\eta = {}$", tex_num(near)),
            el::nu_c_near_one(near),
            nu_c(near)?,
            (1.0 - near) * (1.0 - near),
            r"$O((1-\eta)^2)$",
        ),
        Check::abs(
            &format!(
                r"$E^0_{{zz}}$ vs near-one law at $\eta = {}$",
                tex_num(near)
            ),
            el::e0_zz_near_one(near),
            e0_zz(near)?,
            (1.0 - near) * (1.0 - near),
            r"$O((1-\eta)^2)$",
        ),
    ];
    Ok(Eval { values: v, checks })
}
