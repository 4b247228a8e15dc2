//! Topic `e0-zz`: the small-strain modulus `E0_zz(eta)` in closed form (NUMERICS §4, eq:Econd,
//! eq:E0lin).

use super::doc::{
    CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, row, small_strain_probe, tex_num,
};
use crate::analytic::eta_laws::e0_zz_near_one;
use crate::analytic::small_strain::{alpha0_c, cone_moduli, e0_zz, moment_a, moment_c, nu_c};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_2_PI, PI};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let eta = law.eta();
    d.section("Statement");
    d.para(
        r"The small-stretch limit of the axial modulus, $E^0_{zz} = \lim_{\lambda_z\to1}\Sigma_{zz}/(\lambda_z - 1)$,
is, in the elementary integrals $A$ (eq:A) and $C(\alpha) = \int_0^\alpha\cos^4 = 3\alpha/8 + \sin 2\alpha/4 + \sin 4\alpha/32$,",
    );
    d.display(
        r"E^0_{zz}(\eta) = \frac{2}{\pi}\left[(1-\eta)\big(C(\alpha_0) - \nu_c A(\alpha_0)\big) + \frac{\pi\eta}{16}\,(3 - \nu_c)\right], \qquad \nu_c = \cot^2\alpha_0,",
    );
    d.para(
        r"with $\alpha_0 = \alpha_0(\eta)$ the root of eq:nu0_transcendental (topic `small-strain`). In
$\alpha_0$ alone, and with the explicit inverse $\eta(\alpha_0)$ of that equation, the whole curve
$(\eta, \nu_c, E^0_{zz})$ is parametrized in closed form by $\alpha_0 \in (0, \pi/3]$:",
    );
    d.display(
        r"E^0_{zz} = \frac{2}{\pi}\left[(1-\eta)\Big(\frac{\alpha_0}{2} + \frac{\sin 2\alpha_0}{4} - \frac{A(\alpha_0)}{\sin^2\alpha_0}\Big) + \frac{\pi\eta}{16}\,\big(3 - \cot^2\alpha_0\big)\right].",
    );
    d.para(r"At $\eta = 1$, $E^0_{zz} = 1/3$ (eq:E0lin). It depends on neither $\varepsilon^\ast$ nor the kernel.");

    d.section("Assumptions");
    d.bullets(&[
        r"Those of topic `small-strain`: small strain, bilinear law near $e = 0$, uniaxial stretch along axis 1 ($z$) with free sides.",
        r"Cauchy and nominal stresses, and secant and tangent moduli, differ at $O(e)$ and share the limit.",
    ]);

    d.section("Derivation");
    d.step(
        r"The axial stress of the small-strain medium is given by the cone-split moduli (topic `small-strain`, step 4):",
        r"\Sigma_{11} = C_{1111}(\alpha_0)\,\varepsilon_{11} + C_{1122}(\alpha_0)\,\varepsilon_{22}.",
    );
    d.step(
        r"The free sides fix the lateral strain, $\varepsilon_{22} = -\nu_c\varepsilon_{11}$ with
$\nu_c = C_{1122}/C_{2222}$ (eq:poisson_lin with the cone-split moduli):",
        r"E^0_{zz} = \frac{\Sigma_{11}}{\varepsilon_{11}} = C_{1111} - \nu_c C_{1122} = C_{1111} - \frac{C_{1122}^2}{C_{2222}} \quad\text{(eq:Econd)}.",
    );
    d.step(
        r"Inserting the moduli, $C_{1111} - \nu_c C_{1122} = (2/\pi)[(1-\eta)(C - \nu_c A) + (3\pi\eta/16) - \nu_c(\pi\eta/16)]$:",
        r"E^0_{zz} = \frac{2}{\pi}\left[(1-\eta)\big(C(\alpha_0) - \nu_c A(\alpha_0)\big) + \frac{\pi\eta}{16}(3 - \nu_c)\right].",
    );
    d.step(
        r"Since $\cos^4 = \cos^2 - \cos^2\sin^2$, $C(\alpha) = \alpha/2 + \sin 2\alpha/4 - A(\alpha)$, and
$1 + \cot^2 = 1/\sin^2$; so $C - \nu_c A$ is elementary in $\alpha_0$ alone:",
        r"C(\alpha_0) - \nu_c A(\alpha_0) = \frac{\alpha_0}{2} + \frac{\sin 2\alpha_0}{4} - \frac{A(\alpha_0)}{\sin^2\alpha_0}.",
    );
    d.step(
        r"With $\eta(\alpha_0) = (A - \nu B)/(A - \nu B - \frac{\pi}{16}(1 - 3\nu))$ (topic `small-strain`, step 10)
this parametrizes the curve explicitly. At $\eta = 1$ the bracket's first term drops and $\nu_c = 1/3$ (eq:nu0lin):",
        r"E^0_{zz}(1) = \frac{2}{\pi}\cdot\frac{\pi}{16}\Big(3 - \frac{1}{3}\Big) = \frac{1}{3} \quad\text{(eq:E0lin)}.",
    );
    d.step(
        r"Implicit differentiation at $\eta = 1$ ($\alpha_0 = \pi/3$, $d\nu_c/d\eta = -1/(\sqrt3\pi)$) gives
the first-order law of topic `eta-laws`:",
        r"E^0_{zz} = \frac13 - \Big(\frac19 - \frac{\sqrt3}{6\pi}\Big)(1 - \eta) + O\big((1-\eta)^2\big).",
    );

    let a0 = alpha0_c(eta)?;
    let nu = nu_c(eta)?;
    let e0 = e0_zz(eta)?;
    let [c11, c12, c22] = cone_moduli(eta, a0);
    let (s, _) = a0.sin_cos();
    let alt = FRAC_2_PI
        * ((1.0 - eta) * (0.5 * a0 + 0.25 * (2.0 * a0).sin() - moment_a(a0) / (s * s))
            + PI * eta / 16.0 * (3.0 - nu));
    d.section("Numbers at this law");
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\alpha_0$", "topic `small-strain`", a0),
            row(r"$\nu_c$", "eq:nu0_transcendental", nu),
            row(r"$A(\alpha_0)$", "eq:A", moment_a(a0)),
            row(r"$C(\alpha_0)$", r"$\int_0^{\alpha_0}\cos^4$", moment_c(a0)),
            row(r"$C_{1111}$", "cone-split", c11),
            row(r"$C_{1122}$", "cone-split", c12),
            row(r"$C_{2222}$", "cone-split", c22),
            row(r"$E^0_{zz}$", "step 3 (`e0_zz`)", e0),
            row(
                r"$C_{1111} - C_{1122}^2/C_{2222}$",
                "eq:Econd",
                c11 - c12 * c12 / c22,
            ),
            row(r"$E^0_{zz}$ in $\alpha_0$ alone", "step 4", alt),
            row(r"$E^0_{zz}(1)$", "eq:E0lin", e0_zz(opaque(1.0))?),
            row(
                r"first-order law at this $\eta$",
                "step 6",
                e0_zz_near_one(eta),
            ),
        ],
    );

    cross_check(d, |d| {
        let e = small_strain_probe(law);
        let p1 = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
        let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
        d.para(&format!(
            "The closed form against the uniaxial solver's secant modulus $E_{{zz}} = \
             \\Sigma_{{zz}}/(\\lambda_z - 1)$ (eq:Ezz) and its tangent modulus \
             $d\\Sigma_{{zz}}/d\\lambda_z$ along the equilibrium path, at $e = {}$ and $2e$. \
             $E_{{zz}}(e) = E^0_{{zz}} + E_1 e + O(e^2)$, so the differences are $O(e)$, the \
             tangent's about twice the secant's, and Richardson's $2E_{{zz}}(e) - E_{{zz}}(2e)$ is \
             $O(e^2)$ away. The algebraic forms of steps 2 and 4 against the library's.",
            tex_num(e)
        ));
        d.table(
            &CHECK_HEAD,
            &[
                check(
                    &format!(r"secant $E_{{zz}}$ at $e = {}$", tex_num(e)),
                    e0,
                    p1.e_zz,
                    r"$O(e)$",
                ),
                check(
                    &format!(r"secant $E_{{zz}}$ at $e = {}$", tex_num(2.0 * e)),
                    e0,
                    p2.e_zz,
                    r"$O(e)$",
                ),
                check(
                    r"Richardson $2E_{zz}(e) - E_{zz}(2e)$",
                    e0,
                    2.0 * p1.e_zz - p2.e_zz,
                    r"$O(e^2)$ plus rounding",
                ),
                check(
                    &format!(
                        r"tangent $d\Sigma_{{zz}}/d\lambda_z$ at $e = {}$",
                        tex_num(e)
                    ),
                    e0,
                    p1.e_tangent,
                    r"$O(e)$",
                ),
                check("eq:Econd form", e0, c11 - c12 * c12 / c22, "rounding"),
                check(r"$\alpha_0$-only form (step 4)", e0, alt, "rounding"),
            ],
        );
        Ok(())
    })
}
