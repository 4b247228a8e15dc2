//! Topic `density`: eq:densityratio, eq:Srho, eq:rho_small.

use super::doc::{
    CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, quad, row, sample_point, small_strain_probe,
    tex_num,
};
use crate::analytic::small_strain::{nu_c, rho_slope};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{density_ratio, order_parameter, orientation_density};
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_PI_2, PI};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    d.section("Statement");
    d.para(
        r"The fiber density of the deformed network, relative to the reference density, is
(eq:densityratio, eq:Srho)",
    );
    d.display(
        r"\frac{\rho}{\rho_0} = \frac{1}{\lambda_1\lambda_2} = \frac{k}{\lambda_1^2} = \frac{1}{\lambda_1^2}\,\frac{1+S}{1-S},",
    );
    d.para(r"and at small uniaxial stretch $\lambda_1 = \lambda_z = 1 + e$ (eq:rho_small)");
    d.display(r"\frac{\rho}{\rho_0} = 1 + (\nu_c - 1)\,e + O(e^2),");
    d.para(
        r"so the network densifies from the outset exactly when $\nu_c > 1$, i.e. when
$\eta < (4-\pi)/(4+\pi)$ (topic `small-strain`). $S$ alone does not fix the density: $\lambda_1$
enters as well (the paper's caveat after eq:Srho).",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Affine, homogeneous (or locally homogeneous) deformation $F = \mathrm{diag}(\lambda_1, \lambda_2)$.",
        r"Fibers are conserved: the number of fibers in a material area element does not change.",
        r"For eq:rho_small: uniaxial stretch with $\lambda_2 = 1 - \nu e + O(e^2)$ and $\nu \to \nu_c$ as $e \to 0$ (eq:poisson).",
        r"The law and the kernel enter only through the equilibrium $\lambda_2(\lambda_1)$ of the cross-check.",
    ]);

    d.section("Derivation");
    d.step(
        r"A reference area element $dA_0$ maps to $dA = J\,dA_0$ with $J = \det F$; the fibers it
contains are conserved, $\rho\,dA = \rho_0\,dA_0$ (eq:densityratio):",
        r"\frac{\rho}{\rho_0} = \frac{1}{J} = \frac{1}{\lambda_1\lambda_2}.",
    );
    d.step(
        r"With $\lambda_2 = \lambda_1/k$ (eq:k_def):",
        r"\frac{\rho}{\rho_0} = \frac{k}{\lambda_1^2}.",
    );
    d.step(
        r"The order parameter $S = (k-1)/(k+1)$ (eq:S2D) is inverted for $k$:",
        r"k = \frac{1+S}{1-S}.",
    );
    d.step(
        r"Substituting step 3 into step 2 gives eq:Srho:",
        r"\frac{\rho}{\rho_0} = \frac{1}{\lambda_1^2}\,\frac{1+S}{1-S}.",
    );
    d.step(
        r"In logarithms, as the library carries it (exact where $\lambda_2$ underflows a double near the lock):",
        r"\ln\frac{\rho}{\rho_0} = -\ln\lambda_1 - \ln\lambda_2 = \ln k - 2\ln\lambda_1.",
    );
    d.step(
        r"At small uniaxial stretch, $\lambda_1 = 1 + e$, $\lambda_2 = 1 - \nu e$, and expanding to
first order gives eq:rho_small:",
        r"\frac{1}{(1+e)(1-\nu e)} = 1 - e + \nu e + O(e^2) = 1 + (\nu_c - 1)\,e + O(e^2).",
    );

    let (p, desc) = sample_point(law, kernel)?;
    let (l1, l2, k) = (p.stretch, p.lambda_x, p.k);
    let s = order_parameter(k);
    let slope = rho_slope(law.eta())?;
    d.section("Numbers at this law");
    d.para(&format!("The sample deformation is {desc}."));
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\lambda_1 = \lambda_z$", "input", l1),
            row(r"$\lambda_2 = \lambda_x$", "uniaxial solver", l2),
            row(r"$k$", "eq:k_def", k),
            row(r"$S$", "eq:S2D", s),
            row(
                r"$\rho/\rho_0 = 1/(\lambda_1\lambda_2)$",
                "eq:densityratio",
                density_ratio(l1, l2),
            ),
            row(r"$k/\lambda_1^2$", "eq:densityratio", k / (l1 * l1)),
            row(
                r"$(1+S)/((1-S)\lambda_1^2)$",
                "eq:Srho",
                (1.0 + s) / ((1.0 - s) * l1 * l1),
            ),
            row(r"$\ln(\rho/\rho_0)$", "step 5", -l1.ln() - l2.ln()),
            row(r"$\nu_c$", "eq:nu0_transcendental", nu_c(law.eta())?),
            row(r"slope $\nu_c - 1$", "eq:rho_small", slope),
        ],
    );
    d.para(if slope > 0.0 {
        "Here $\\nu_c > 1$: the network densifies from the smallest stretch on."
    } else {
        "Here $\\nu_c \\le 1$: the network first rarefies; it densifies only closer to the lock, \
         where $k \\to \\infty$."
    });

    cross_check(d, |d| {
        d.para(
            r"(a) The area of the image of the unit disc, $\frac12\oint r(\theta)^2\,d\theta$ with
$r(\theta)^{-2} = \cos^2\theta/\lambda_1^2 + \sin^2\theta/\lambda_2^2$ (the ellipse in polar
coordinates), by Gauss–Legendre; the density ratio is $\pi$ over it. (b) eq:Srho with $S$ taken from
the quadrature $\langle\cos 2\tilde\alpha\rangle$ of the orientation density (topic `orientation`).
(c) The solver's own density field. (d) The small-stretch slope from the solver at two small
strains $e$ and $2e$, and its Richardson extrapolation $2s(e) - s(2e)$.",
        );
        let area = quad(
            |t: f64| {
                let (sn, c) = t.sin_cos();
                1.0 / (c * c / (l1 * l1) + sn * sn / (l2 * l2))
            },
            -FRAC_PI_2,
            FRAC_PI_2,
            8,
        );
        let s_num = 2.0
            * quad(
                |t| (2.0 * t).cos() * orientation_density(t, k),
                0.0,
                FRAC_PI_2,
                4,
            );
        let exact = density_ratio(l1, l2);
        let e = small_strain_probe(law);
        let pe = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
        let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
        // rho - 1 = -(e1 + e2 + e1 e2)/(l1 l2), without cancellation.
        let excess = |q: &crate::problems::uniaxial::UniaxialPoint| {
            let e2 = q.ln_lambda_x.exp_m1();
            -(q.strain + e2 + q.strain * e2) / (q.stretch * q.lambda_x)
        };
        let s1 = excess(&pe) / e;
        let s2 = excess(&p2) / (2.0 * e);
        d.table(
            &CHECK_HEAD,
            &[
                check(
                    r"$\pi/\mathrm{area}$ vs $1/(\lambda_1\lambda_2)$",
                    exact,
                    PI / area,
                    "rounding",
                ),
                check(
                    r"eq:Srho with the quadrature $S$",
                    exact,
                    (1.0 + s_num) / ((1.0 - s_num) * l1 * l1),
                    "rounding",
                ),
                check(r"solver's $\rho/\rho_0$", exact, p.rho, "rounding"),
                check(
                    &format!(r"$(\rho/\rho_0 - 1)/e$ at $e = {}$", tex_num(e)),
                    slope,
                    s1,
                    r"$O(e)$",
                ),
                check(
                    &format!(r"same at $e = {}$", tex_num(2.0 * e)),
                    slope,
                    s2,
                    r"$O(e)$, twice the above",
                ),
                check(
                    r"Richardson $2s(e) - s(2e)$",
                    slope,
                    2.0 * s1 - s2,
                    r"$O(e^2)$ plus rounding",
                ),
            ],
        );
        Ok(())
    })
}
