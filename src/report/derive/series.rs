//! Topic `series`: the small-stretch Taylor series of `nu`, `lx`, `rho`, `E_zz`
//! (`asymptotic::series::small_stretch_series`).

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, row, tex_num, val};
use crate::analytic::small_strain::{e0_zz, nu_c};
use crate::asymptotic::series::small_stretch_series;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};

const ORDER: usize = 6;

fn horner(c: &[f64], e: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * e + k)
}

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let eta = law.eta();
    d.section("Statement");
    d.para(
        r"In the axial strain $e = \lambda_z - 1$ of uniaxial stretch, write $\lambda_x = 1 - e\,\nu(e)$. The
Poisson ratio, the lateral stretch, the density ratio and the secant modulus have Taylor series about
$e = 0$,",
    );
    d.display(
        r"\nu(e) = \sum_{j\ge0}\nu_j e^j, \quad \lambda_x = 1 - \sum_{j\ge1}\nu_{j-1}e^j, \quad \frac{\rho}{\rho_0} = \frac{1}{(1+e)\lambda_x} = \sum_j \rho_j e^j, \quad E_{zz} = \frac{\Sigma_{zz}}{e} = \sum_j E_j e^j,",
    );
    d.para(
        r"with $\nu_0 = \nu_c$, $E_0 = E^0_{zz}$, $\rho_1 = \nu_c - 1$ (eq:rho_small), whose coefficients
`small_stretch_series` computes to any order by Newton's method on truncated Taylor series (no finite
differences, no fits). They are given below to order 6.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Uniaxial stretch with free sides, $\Sigma_{xx} = 0$ (eq:zerosigmaxx); each branch of the law analytic at $e = 0$ (the paper's taut branch $T = e/(1 - e/\varepsilon^\ast)^2 = e + 2e^2/\varepsilon^\ast + \dots$).",
        r"The series converge for $e$ below the nearest singularity (at most the lock $e = \varepsilon^\ast$).",
        r"The coefficients depend on the kernel from $\nu_1$, $E_1$ on; $\nu_0$, $E_0$ do not.",
    ]);

    d.section("Derivation");
    d.step(
        r"The lateral condition is $I_{22}(e, -e\nu) = 0$ (reduced integral, `docs/NUMERICS.md` §1),
which holds identically at $e = 0$. On the kernel's scaled strains (`Deformation::from_scaled_strains(e, 1, -nu)`,
$e_i = e\,q_i$, which returns $I/e$) it becomes a regular equation:",
        r"G(e, \nu) = \frac{I_{22}(e, -e\nu)}{e} = 0, \qquad G(0, \nu) = \frac{\pi}{2}\big(C_{1122} - \nu\,C_{2222}\big).",
    );
    d.step(
        r"At $e = 0$ this is eq:nu0_transcendental (topic `small-strain`), so the root there is
$\nu_c$. The integrand's kink moves with $(e, \nu)$, but it sits where the tension vanishes, so each side
and its moving end are analytic and $G$ is analytic in $(e, \nu)$ near $(0, \nu_c)$:",
        r"G(0, \nu_c) = 0, \qquad G_\nu(0, \nu_c) = -\frac{\pi}{2}C_{2222}(\alpha_{0c}) \neq 0 \quad\Longrightarrow\quad \nu(e) \text{ analytic}.",
    );
    d.step(
        r"With $e$ a truncated Taylor variable and the Jacobian frozen at $e = 0$, Newton's iteration
gains exactly one order per step: if $\nu^{(m)} - \nu = O(e^j)$, then $G(e, \nu^{(m)}) = G_\nu(0,\nu_c)(\nu^{(m)} - \nu) + O(e^{j+1})$, so",
        r"\nu^{(m+1)} = \nu^{(m)} - \frac{G(e, \nu^{(m)})}{G_\nu(0, \nu_c)}, \qquad \nu^{(m+1)} - \nu = O(e^{j+1}); \qquad \nu^{(0)} = \nu_c \Longrightarrow \nu^{(N)} \text{ exact to } O(e^{N}).",
    );
    d.step(
        r"The other series follow from the same evaluation: $\lambda_x$ by definition, the density from
eq:densityratio, and the modulus from $\Sigma_{zz} = (2/\pi)(\lambda_z/\lambda_x)I_{11}$ (eq:Ezz):",
        r"\lambda_x = 1 - e\nu, \qquad \frac{\rho}{\rho_0} = \frac{1}{(1+e)(1 - e\nu)}, \qquad E_{zz} = \frac{2}{\pi}\,\frac{1+e}{1 - e\nu}\,\frac{I_{11}(e, -e\nu)}{e}.",
    );
    d.step(
        r"Low orders in closed form: $\rho_1 = \nu_c - 1$ (eq:rho_small), $E_0 = E^0_{zz}$ (topic `e0-zz`),
and the stiffening $T = e + 2e^2/\varepsilon^\ast + \dots$ enters the stress at second order, i.e.
$\nu$ and $E_{zz}$ at first order. For $\varepsilon^\ast = \infty$ the computed $\nu_1$ vanishes to rounding
(`tools/ref_limits.py` finds the same):",
        r"\rho_1 = \nu_0 - 1, \qquad \lambda_{x,j} = -\nu_{j-1}, \qquad \rho_2 = \nu_1 + \nu_0^2 - \nu_0 + 1 \;\;(\text{from } (1+e)^{-1}(1-e\nu)^{-1}).",
    );

    let s = small_stretch_series(law, kernel, ORDER)?;
    d.section("Numbers at this law");
    let mut rows = Vec::new();
    for j in 0..=ORDER {
        rows.push(vec![
            format!("{j}"),
            val(s.nu[j]),
            val(s.lambda_x[j]),
            val(s.rho[j]),
            val(s.e_zz[j]),
        ]);
    }
    d.table(
        &[
            r"$j$",
            r"$\nu_j$",
            r"$\lambda_{x,j}$",
            r"$\rho_j$",
            r"$E_j$",
        ],
        &rows,
    );
    let nu0 = s.nu[0];
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\nu_0 - \nu_c$", "step 2", nu0 - nu_c(eta)?),
            row(r"$E_0 - E^0_{zz}$", "step 5", s.e_zz[0] - e0_zz(eta)?),
            row(r"$\rho_1 - (\nu_0 - 1)$", "step 5", s.rho[1] - (nu0 - 1.0)),
            row(
                r"$\rho_2 - (\nu_1 + \nu_0^2 - \nu_0 + 1)$",
                "step 5",
                s.rho[2] - (s.nu[1] + nu0 * nu0 - nu0 + 1.0),
            ),
            row(r"$\lambda_{x,1} + \nu_0$", "step 5", s.lambda_x[1] + nu0),
        ],
    );

    cross_check(d, |d| {
        let s8 = small_stretch_series(law, kernel, 8)?;
        let cap = 0.1 * law.eps_star();
        let strains: Vec<f64> = [opaque(1e-3), opaque(1e-2), opaque(2e-2)]
            .iter()
            .map(|&e: &f64| e.min(cap))
            .collect();
        d.para(
            r"The order-6 series against the uniaxial solver's $\nu$ and $E_{zz}$. The truncation
error is predicted by the next two coefficients (from the order-8 series), $\nu_7e^7 + \nu_8e^8$.
At $e = 10^{-3}$ that is far below the solver's rounding ($\sim 10^{-16}$), so the difference there is
rounding; at the larger strains the truncation shows and should match the prediction.",
        );
        let mut rows = Vec::new();
        for &e in &strains {
            let p = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
            let sum = horner(&s.nu, e);
            let tail = s8.nu[7] * e.powi(7) + s8.nu[8] * e.powi(8);
            let mut c = check(&format!(r"$\nu$ at $e = {}$", tex_num(e)), sum, p.nu, "");
            c[4] = format!("tail {}", val(tail));
            rows.push(c);
            let sum_e = horner(&s.e_zz, e);
            let tail_e = s8.e_zz[7] * e.powi(7) + s8.e_zz[8] * e.powi(8);
            let mut c = check(
                &format!(r"$E_{{zz}}$ at $e = {}$", tex_num(e)),
                sum_e,
                p.e_zz,
                "",
            );
            c[4] = format!("tail {}", val(tail_e));
            rows.push(c);
            let sum_r = horner(&s.rho, e);
            let tail_r = s8.rho[7] * e.powi(7) + s8.rho[8] * e.powi(8);
            let mut c = check(
                &format!(r"$\rho/\rho_0$ at $e = {}$", tex_num(e)),
                sum_r,
                p.rho,
                "",
            );
            c[4] = format!("tail {}", val(tail_r));
            rows.push(c);
        }
        d.table(&CHECK_HEAD, &rows);
        d.para(&format!(
            "The orders-0..6 coefficients of the order-8 computation (a different internal \
             precision) agree with the order-6 ones: largest relative difference of $\\nu_j$ {}.",
            val(max_rel(&s.nu, &s8.nu, ORDER))
        ));
        Ok(())
    })
}

/// Largest relative difference of the first `order + 1` coefficients, relative to the largest
/// coefficient where one is zero.
fn max_rel(a: &[f64], b: &[f64], order: usize) -> f64 {
    let scale = a[..=order].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (0..=order)
        .map(|j| (a[j] - b[j]).abs() / a[j].abs().max(1e-3 * scale))
        .fold(0.0, f64::max)
}
