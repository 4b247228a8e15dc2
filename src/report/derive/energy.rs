//! Topic `energy`: the virial stress as the derivative of the strain energy,
//! `Sigma_11 = (dW/dl1)/l2`, `Sigma_22 = (dW/dl2)/l1` (MODEL.md §3, eq:Sxx).

use super::Eval;
use super::doc::{Check, Values, num, rate, sample_point};
use crate::analytic::small_strain::nu_c;
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, energy_density, stress};
use crate::kinematics::Deformation;
use crate::law::PaperLaw;
use num_dual::Dual64;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let p = sample_point(law, kernel)?;
    let (l1, l2) = (p.stretch, p.lambda_x);
    let (e1, e2) = (p.strain, p.ln_lambda_x.exp_m1());
    let w = |a: Dual64, b: Dual64| energy_density(law, &Deformation::from_strains(a, b));
    let w1 = w(Dual64::from(e1).derivative(), Dual64::from(e2))?;
    let w2 = w(Dual64::from(e1), Dual64::from(e2).derivative())?;
    let def = Deformation::from_strains(e1, e2);
    let sv = stress(law, Kernel::Virial, &def)?;
    let su = stress(law, Kernel::Unit, &def)?;
    let h = 1e-3 * e1;
    let wp = energy_density(law, &Deformation::from_strains(e1 + h, e2))?;
    let wm = energy_density(law, &Deformation::from_strains(e1 - h, e2))?;
    let fd = (wp - wm) / (2.0 * h);
    let nu = nu_c(law.eta())?;
    // Two rays: uniaxial-like diag(1 + e, 1 - nu_c e), scaled so that its largest strain is
    // 1e-3 (where that stays below 1e-3 eps*), and compression diag(1 - e, 1 - e/2) (every fiber
    // buckled; any eps*). The kernels' difference is O(e^2): relative O(e), far above rounding.
    let es = 1e-3 / nu.max(1.0);
    // Its axial strain must itself stand above rounding: e_s >= 1e-7 (nu_c <= 1e4).
    let uniaxial = es <= 1e-2 * law.eps_star() && es >= 1e-7;
    let gap = |q1: f64, q2: f64, e: f64| -> Result<f64, FiberError> {
        let d = Deformation::from_strains(q1 * e, q2 * e);
        Ok(stress(law, Kernel::Unit, &d)?.s11 - stress(law, Kernel::Virial, &d)?.s11)
    };
    let mut rays = vec![("compression $(1 - e, 1 - e/2)$", -1.0, -0.5, 1e-3)];
    if uniaxial {
        rays.push((r"$(1 + e, 1 - \nu_c e)$", 1.0, -nu, es));
    }
    let mut rate_checks = Vec::new();
    for (name, q1, q2, e) in rays {
        let (g1, g2) = (gap(q1, q2, e)?, gap(q1, q2, e / 10.0)?);
        rate_checks.push(Check::abs(
            &format!(
                r"observed power of $\Sigma^{{\rm unit}}_{{11}} - \Sigma^{{\rm virial}}_{{11}}$, ray {name}, $e = {}$",
                super::doc::tex_num(e)
            ),
            2.0,
            rate(e, g1, e / 10.0, g2),
            0.05,
            r"$O(e)$ relative corrections",
        ));
    }
    let mut v = Values::default();
    v.text("stretches", format!("`{}`, `{}`", num(l1), num(l2)))
        .num("w_val", w1.re)
        .num("dw1", w1.eps)
        .resid("dw2", w2.eps, w1.eps)
        .num("s11", sv.s11)
        .resid("s22", sv.s22, sv.s11)
        .num("s11_unit", su.s11)
        .text(
            "e_small",
            if uniaxial {
                format!("`{}`", num(es))
            } else {
                "(ray not used)".into()
            },
        );
    let mut checks = vec![
        Check::rel(
            r"$\Sigma_{11}$ vs $(\partial W/\partial\lambda_1)/\lambda_2$",
            sv.s11,
            w1.eps / l2,
            1e-10,
            "two quadratures",
        ),
        Check::abs(
            r"$\Sigma_{22}$ vs $(\partial W/\partial\lambda_2)/\lambda_1$ (both 0 at the uniaxial equilibrium)",
            sv.s22,
            w2.eps / l1,
            1e-10 * sv.s11.abs(),
            r"two quadratures, $10^{-10}\Sigma_{11}$",
        ),
        Check::rel(
            r"$\partial W/\partial\lambda_1$: dual number vs central difference",
            w1.eps,
            fd,
            1e-5,
            r"$O(h^2)$",
        ),
    ];
    checks.extend(rate_checks);
    Ok(Eval { values: v, checks })
}
