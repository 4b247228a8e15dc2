//! Topic `cell-ode`: the cell's equilibrium ODE (eq:cell_ode), the tangent moduli
//! (eq:tangent_moduli) and the far-field plateau of `C_rr - C_pp`.

use super::Eval;
use super::doc::{Check, Values, num, opaque};
use crate::analytic::far_field::{alpha0_far, exponent};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, stress, tangent_stiffness};
use crate::kinematics::Deformation;
use crate::law::PaperLaw;
use crate::problems::cell::{CellLoad, CellOptions, Outer, solve_cell};
use std::f64::consts::PI;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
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
    let d = 1e-4;
    let r0 = opaque(2.0);
    let f = sol.fields_at(law, kernel, &[r0 * (1.0 - d), r0, r0 * (1.0 + d)])?;
    let (lr, lp) = (f.lambda_r[1], f.lambda_phi[1]);
    let (srr, spp) = (f.sigma_rr[1], f.sigma_pp[1]);
    let dsrr = (f.sigma_rr[2] - f.sigma_rr[0]) / (2.0 * r0 * d);
    let r = r0 * lp;
    let balance = (srr - spp) / r;
    let residual = dsrr / lr + balance;
    // The tangent moduli against central differences of the kernel's stress, in the strains
    // (which the solver carries; the stretches round them away at a tiny eta).
    let (er, ep) = (f.lambda_r[1] - 1.0, f.lambda_phi[1] - 1.0);
    let (er, ep) = (
        if er.abs() < 1e-3 {
            sol_strain(&sol, law, kernel, r0)?.0
        } else {
            er
        },
        if ep.abs() < 1e-3 {
            sol_strain(&sol, law, kernel, r0)?.1
        } else {
            ep
        },
    );
    let (hr, hp) = (1e-6 * er.abs(), 1e-6 * ep.abs());
    let s = |a: f64, b: f64| stress(law, kernel, &Deformation::from_strains(a, b));
    let crr_fd = (s(er + hr, ep)?.s11 - s(er - hr, ep)?.s11) / (2.0 * hr);
    let cpp_fd = (s(er, ep + hp)?.s22 - s(er, ep - hp)?.s22) / (2.0 * hp);
    // The plateau.
    let n = exponent(eta)?;
    let a0 = alpha0_far(eta)?;
    let plateau = (1.0 - eta) * (2.0 * a0).sin() / PI;
    let far = |eps: f64| -> Result<[[f64; 2]; 2], FiberError> {
        tangent_stiffness(law, kernel, 1.0 + n * eps, 1.0 - eps)
    };
    // The far-field ray needs its radial strain n eps resolved by the stretch 1 + n eps.
    let far_ok = n * 1e-8 >= 1e-13;
    let last = sol.fields.r.len() - 1;
    let eps_cell = -sol.fields.u[last] / sol.fields.r[last];
    let cell_diff = sol.fields.c_rr[last] - sol.fields.c_pp[last];
    // The cell's far field is on the ray only where eps << n (the crossover moves by eps/n).
    let cell_ok = eps_cell < 1e-3 * n;
    let two = |a: f64, b: f64| format!("`{}`, `{}`", num(a), num(b));
    let mut v = Values::default();
    v.num("u_c", uc)
        .text("stretches", two(lr, lp))
        .text("sigmas", two(srr, spp))
        .text("moduli", two(f.c_rr[1], f.c_pp[1]))
        .num("n_far", n)
        .num("alpha0", a0)
        .num("plateau", plateau);
    let cscale = f.c_rr[1].abs() + f.c_pp[1].abs();
    let mut checks = vec![
        Check::abs(
            r"eq:cell_ode at $R/R_c = 2$: $\frac{1}{\lambda_r}\frac{d\Sigma_{rr}}{dR} + \frac{\Sigma_{rr} - \Sigma_{\phi\phi}}{r}$",
            0.0,
            residual,
            1e-6 * balance.abs(),
            r"central difference $O(10^{-8})$, integrator",
        ),
        Check::rel(
            r"$C_{rr}$ at $R/R_c = 2$ vs a central difference of $\Sigma_{rr}$",
            f.c_rr[1],
            crr_fd,
            1e-6,
            "central difference",
        ),
    ];
    // A stress in the subnormal range (a tiny eta times a tiny strain) has lost its digits.
    if spp.abs() > 1e-290 {
        checks.push(Check::rel(
            r"$C_{\phi\phi}$ at $R/R_c = 2$ vs a central difference of $\Sigma_{\phi\phi}$",
            f.c_pp[1],
            cpp_fd,
            1e-6,
            "central difference",
        ));
    }
    if far_ok {
        let (t8, t6) = (far(opaque(1e-8))?, far(opaque(1e-6))?);
        let fscale = t8[0][0].abs() + t8[1][1].abs();
        v.num("far_diff", t8[0][0] - t8[1][1]);
        checks.extend([
            Check::abs(
                r"$C_{rr} - C_{\phi\phi}$ at $\varepsilon = 10^{-8}$ vs the plateau",
                plateau,
                t8[0][0] - t8[1][1],
                10.0 * 1e-8 / n.min(1.0) * fscale + 1e-12 * fscale,
                r"$O(\varepsilon/n)$",
            ),
            Check::abs(
                r"same at $\varepsilon = 10^{-6}$",
                plateau,
                t6[0][0] - t6[1][1],
                10.0 * 1e-6 / n.min(1.0) * fscale + 1e-12 * fscale,
                r"$O(\varepsilon/n)$",
            ),
        ]);
    } else {
        v.text(
            "far_diff",
            "(not evaluated: $n\\varepsilon$ below the resolution of $1 + n\\varepsilon$)",
        );
    }
    if cell_ok {
        checks.push(Check::abs(
            r"the cell's $C_{rr} - C_{\phi\phi}$ at $R/R_c = 10^3$ vs the plateau",
            plateau,
            cell_diff,
            100.0 * eps_cell / n * cscale + 1e-9 * cscale,
            r"$O(\varepsilon/n)$ at the cell's $\varepsilon$ there",
        ));
    }
    v.text(
        "cell_far",
        if cell_ok {
            format!("`{}`, `{}`", num(eps_cell), num(cell_diff))
        } else {
            format!(
                "`{}` (not on the ray: $\\varepsilon \\ge 10^{{-3}}n$)",
                num(eps_cell)
            )
        },
    );
    Ok(Eval { values: v, checks })
}

/// The strains `(e_r, e_phi)` of the solution at `R/Rc = r`, carried exactly by the solver's
/// state (the fields report stretches, which round a strain below `1e-16` away).
fn sol_strain(
    sol: &crate::problems::cell::CellSolution,
    law: &PaperLaw,
    kernel: Kernel,
    r: f64,
) -> Result<(f64, f64), FiberError> {
    let f = sol.fields_at(law, kernel, &[r])?;
    // u = r_deformed - R: e_phi = u/R; e_r from the local exponent, e_r = -(exponent) u/R
    // (d u/dR = -(d ln|u|/d ln R) u/R).
    let ep = f.u[0] / r;
    Ok((-f.local_exponent[0] * ep, ep))
}
