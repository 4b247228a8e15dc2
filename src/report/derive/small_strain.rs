//! Topic `small-strain`: eq:A, eq:B, eq:nu0_transcendental, the cone-split moduli, and the closed
//! form `eta = (4 - pi)/(4 + pi)` where `nu_c = 1`.

use super::doc::{
    CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, quad, row, small_strain_probe, tex_num,
};
use crate::analytic::small_strain::{
    alpha0_c, cone_moduli, eta_for_nu_c, fb_small, moment_a, moment_b, moment_c, nu_c,
    nu_c_residual, rho_slope,
};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, tangent_stiffness};
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::PI;

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let eta = law.eta();
    d.section("Statement");
    d.para(
        r"At small uniaxial stretch the Poisson ratio tends to $\nu_c = \cot^2\alpha_0$, where the
small-strain crossover angle $\alpha_0$ solves (eq:nu0_transcendental)",
    );
    d.display(
        r"(1-\eta)\left[A(\alpha_0) - \nu_c B(\alpha_0)\right] + \frac{\eta\pi}{16}\left(1 - 3\nu_c\right) = 0,",
    );
    d.para(r"with the moments (eq:A, eq:B)");
    d.display(
        r"A(\alpha) = \int_0^{\alpha}\cos^2\theta\sin^2\theta\,d\theta = \frac{\alpha}{8} - \frac{\sin 4\alpha}{32}, \qquad B(\alpha) = \int_0^{\alpha}\sin^4\theta\,d\theta = \frac{3\alpha}{8} - \frac{\sin 2\alpha}{4} + \frac{\sin 4\alpha}{32}.",
    );
    d.para(
        r"The root is unique in $(0, \pi/2)$; $\nu_c(1) = 1/3$, $\nu_c \to \infty$ as $\eta \to 0$,
and $\nu_c = 1$ exactly at $\eta = (4-\pi)/(4+\pi)$. On the way the small-strain stress is
$\Sigma = C(\alpha_0) : \varepsilon$ with the *cone-split moduli* of step 4. None of this depends
on $\varepsilon^\ast$ or on the kernel.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Small strain, $\lvert\varepsilon\rvert \ll 1$: the geometric factors of the stress ($J$, $\lvert m\rvert^p$, $\lambda_1/\lambda_2$) and the stiffening $T = e + 2e^2/\varepsilon^\ast + \dots$ contribute at $O(\varepsilon^2)$ only.",
        r"Near $e = 0$ the law is bilinear: slope 1 on the taut branch, $\eta$ on the buckled one (eq:ff_law).",
        r"Uniaxial stretch along axis 1 with traction-free sides, $\Sigma_{22} = 0$ (eq:zerosigmaxx).",
        r"Isotropic reference distribution; angles from the stretch axis.",
    ]);

    d.section("Derivation");
    d.step(
        r"To first order in the strains the fiber strain is the normal strain along the fiber:",
        r"e(\alpha) = \lvert m\rvert - 1 = \varepsilon_{11}\cos^2\alpha + \varepsilon_{22}\sin^2\alpha + O(\varepsilon^2).",
    );
    d.step(
        r"In eq:stress (MODEL.md §3 normalization) the factors $(\lambda_1/\lambda_2)^{\pm1}/\lvert m\rvert^p$
are $1 + O(\varepsilon)$ and multiply $T = O(\varepsilon)$, so with $n = (\cos\alpha, \sin\alpha)$",
        r"\Sigma_{ij} = \frac{2}{\pi}\int_0^{\pi/2} T\big(e(\alpha)\big)\,n_i n_j\,d\alpha + O(\varepsilon^2).",
    );
    d.step(
        r"The bilinear law splits the integral at the crossover, $\tan^2\alpha_0 = -\varepsilon_{11}/\varepsilon_{22}$
(topic `crossover`, linearized), into the taut wedge and the buckled rest:",
        r"\Sigma_{ij} = \frac{2}{\pi}\left[\int_0^{\alpha_0} e\,n_in_j\,d\alpha + \eta\int_{\alpha_0}^{\pi/2} e\,n_in_j\,d\alpha\right].",
    );
    d.step(
        r"Inserting step 1 and using the quadrant moments $\int_0^{\pi/2}\cos^4 = \int_0^{\pi/2}\sin^4 = 3\pi/16$,
$\int_0^{\pi/2}\cos^2\sin^2 = \pi/16$ gives $\Sigma_{11} = C_{1111}\varepsilon_{11} + C_{1122}\varepsilon_{22}$,
$\Sigma_{22} = C_{1122}\varepsilon_{11} + C_{2222}\varepsilon_{22}$ with the cone-split moduli",
        r"C_{1111} = \frac{2}{\pi}\Big[(1-\eta)C(\alpha_0) + \frac{3\pi\eta}{16}\Big], \quad C_{1122} = \frac{2}{\pi}\Big[(1-\eta)A(\alpha_0) + \frac{\pi\eta}{16}\Big], \quad C_{2222} = \frac{2}{\pi}\Big[(1-\eta)B(\alpha_0) + \frac{3\pi\eta}{16}\Big].",
    );
    d.para(
        r"Here $C(\alpha) = \int_0^\alpha\cos^4$. The moduli depend on the strain only through the
ratio $\varepsilon_{22}/\varepsilon_{11}$, so the stress is linear along each ray. They are also the
*tangent* moduli there: differentiating $C(\alpha_0):\varepsilon$ with respect to $\alpha_0$ gives the
integrand at $\alpha_0$, which carries the fiber strain $e(\alpha_0) = 0$.",
    );
    d.step(
        r"The moments follow from $\cos^2\sin^2 = (1 - \cos 4\theta)/8$,
$\sin^4 = (3 - 4\cos 2\theta + \cos 4\theta)/8$, $\cos^4 = (3 + 4\cos 2\theta + \cos 4\theta)/8$:",
        r"A = \frac{\alpha}{8} - \frac{\sin 4\alpha}{32}, \quad B = \frac{3\alpha}{8} - \frac{\sin 2\alpha}{4} + \frac{\sin 4\alpha}{32}, \quad C = \frac{3\alpha}{8} + \frac{\sin 2\alpha}{4} + \frac{\sin 4\alpha}{32} = \frac{\alpha}{2} + \frac{\sin 2\alpha}{4} - A.",
    );
    d.para(
        r"(For $\alpha < 1/2$ the library sums their Taylor series, $A = \alpha^3/3 - 4\alpha^5/15 + \dots$,
$B = \alpha^5/5 - 2\alpha^7/21 + \dots$: the printed forms lose about $2\log_{10}(1/\alpha)$ digits there.)",
    );
    d.step(
        r"Uniaxial stretch has $\varepsilon_{22} = -\nu\varepsilon_{11}$, so the crossover of step 3 is
fixed by $\nu$ alone:",
        r"\tan^2\alpha_0 = \frac{1}{\nu}, \qquad \nu = \cot^2\alpha_0.",
    );
    d.step(
        r"The free sides require $\Sigma_{22} = 0$, i.e. $C_{1122} = \nu\,C_{2222}$; multiplied by $\pi/2$
this is eq:nu0_transcendental:",
        r"(1-\eta)\left[A(\alpha_0) - \nu B(\alpha_0)\right] + \frac{\eta\pi}{16}(1 - 3\nu) = 0, \qquad \nu = \cot^2\alpha_0.",
    );
    d.step(
        r"Multiplied by $\sin^2\alpha_0$ it stays finite as $\alpha_0 \to 0$; this is the function the
library solves, negative at 0 and positive at $\pi/2$:",
        r"F(\alpha_0) = (1-\eta)\left(A s^2 - B c^2\right) + \frac{\eta\pi}{16}\left(s^2 - 3c^2\right), \qquad F(0) = -\frac{3\pi\eta}{16}, \quad F(\pi/2) = \frac{\pi}{16},",
    );
    d.para(r"with $s = \sin\alpha_0$, $c = \cos\alpha_0$.");
    d.step(
        r"Since $A' s^2 - B' c^2 = c^2s^2\,s^2 - s^4\,c^2 = 0$, the derivative has one sign, so the
root is unique:",
        r"F'(\alpha) = 2\sin\alpha\cos\alpha\left[(1-\eta)\big(A(\alpha) + B(\alpha)\big) + \frac{\pi\eta}{4}\right] > 0 \quad\text{on } (0, \pi/2).",
    );
    d.step(
        r"eq:nu0_transcendental is linear in $\eta$, so the curve $\eta \mapsto \alpha_0$ has an
explicit inverse (with $\nu = \cot^2\alpha_0$):",
        r"\eta(\alpha_0) = \frac{A - \nu B}{A - \nu B - \frac{\pi}{16}(1 - 3\nu)}.",
    );
    d.step(
        r"At $\eta = 1$ only the last term survives (eq:nu0lin); as $\eta \to 0$ the bracket must
vanish, which forces $\alpha_0 \to 0$ and $\nu_c \to \infty$ (topic `eta-laws`):",
        r"\eta = 1:\ \ \nu_c = \frac{1}{3},\ \ \alpha_0 = \frac{\pi}{3}; \qquad \eta \to 0:\ \ \nu_c \sim \Big(\frac{45\pi\eta}{32}\Big)^{-2/5}.",
    );
    d.step(
        r"Where $\nu_c = 1$, $\alpha_0 = \pi/4$, $\sin 4\alpha_0 = 0$, $\sin 2\alpha_0 = 1$:
$A(\pi/4) = \pi/32$, $B(\pi/4) = 3\pi/32 - 1/4$, and the equation is linear in $\eta$:",
        r"(1-\eta)\Big(\frac14 - \frac{\pi}{16}\Big) = \frac{\pi\eta}{8} \iff (1-\eta)(4-\pi) = 2\pi\eta \iff \eta = \frac{4-\pi}{4+\pi}.",
    );
    d.step(
        r"Finally the buckled fraction and the density slope at small stretch (eq:buckledfrac, eq:rho_small):",
        r"f_b = 1 - \frac{2\alpha_0}{\pi}, \qquad \frac{\rho}{\rho_0} = 1 + (\nu_c - 1)(\lambda_z - 1) + O\big((\lambda_z-1)^2\big).",
    );

    let a0 = alpha0_c(eta)?;
    let nu = nu_c(eta)?;
    let [c11, c12, c22] = cone_moduli(eta, a0);
    let (am, bm, cm) = (moment_a(a0), moment_b(a0), moment_c(a0));
    // Step 10 in the angle itself (`eta_for_nu_c` takes nu and rejects a nu_c that rounds below
    // 1/3, as nu_c(1) may).
    let x = am - nu * bm;
    let eta_inv = x / (x - PI / 16.0 * (1.0 - 3.0 * nu));
    let eta_one = (4.0 - PI) / (4.0 + PI);
    d.section("Numbers at this law");
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\alpha_0$", "step 8 (Newton)", a0),
            row(r"$\nu_c = \cot^2\alpha_0$", "eq:nu0_transcendental", nu),
            row(r"$A(\alpha_0)$", "eq:A", am),
            row(r"$B(\alpha_0)$", "eq:B", bm),
            row(r"$C(\alpha_0)$", "step 5", cm),
            row(r"$C_{1111}$", "step 4", c11),
            row(r"$C_{1122}$", "step 4", c12),
            row(r"$C_{2222}$", "step 4", c22),
            row(r"$F(\alpha_0)$", "step 8", nu_c_residual(eta, a0)),
            row(r"$\nu_c - C_{1122}/C_{2222}$", "step 7", nu - c12 / c22),
            row(r"$\eta(\alpha_0) - \eta$", "step 10", eta_inv - eta),
            row(r"$f_b$", "step 13", fb_small(eta)?),
            row(r"$\nu_c - 1$", "eq:rho_small", rho_slope(eta)?),
            row(r"$(4-\pi)/(4+\pi)$", "step 12", eta_one),
            row(
                r"$\nu_c\big((4-\pi)/(4+\pi)\big) - 1$",
                "step 12",
                nu_c(opaque(eta_one))? - 1.0,
            ),
        ],
    );

    cross_check(d, |d| {
        let e = small_strain_probe(law);
        let p1 = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
        let p2 = solve_uniaxial(law, kernel, Stretch::Strain(2.0 * e))?;
        let rich = 2.0 * p1.nu - p2.nu;
        let aq = quad(|t: f64| (t.cos() * t.sin()).powi(2), 0.0, a0, 2);
        let bq = quad(|t: f64| t.sin().powi(4), 0.0, a0, 2);
        let cq = quad(|t: f64| t.cos().powi(4), 0.0, a0, 2);
        let ts = tangent_stiffness(law, kernel, 1.0 + e, 1.0 - nu * e)?;
        d.para(&format!(
            "$\\nu_c$ against the uniaxial solver (`solve_uniaxial`, {} kernel) at the axial strains \
             $e = {}$ and $2e$: $\\nu(e) = \\nu_c + \\nu_1 e + O(e^2)$, so the difference is $O(e)$ \
             (and $O(e^2)$ when $\\nu_1 = 0$, as for $\\varepsilon^\\ast = \\infty$), and the \
             Richardson value $2\\nu(e) - \\nu(2e)$ is $O(e^2)$ away. The moments against \
             Gauss–Legendre quadrature. The cone-split moduli against the tangent stiffness \
             $\\partial\\Sigma_i/\\partial\\lambda_j$ of the kernel (dual numbers) at \
             $F = \\mathrm{{diag}}(1 + e, 1 - \\nu_c e)$, which has the crossover $\\alpha_0$ \
             (step 4: the moduli are the tangent moduli); the difference is $O(e)$.",
            match kernel {
                Kernel::Virial => "virial",
                Kernel::Unit => "unit-direction",
            },
            tex_num(e)
        ));
        d.table(
            &CHECK_HEAD,
            &[
                check(
                    &format!(r"$\nu$ at $e = {}$", tex_num(e)),
                    nu,
                    p1.nu,
                    r"$O(e)$",
                ),
                check(
                    &format!(r"$\nu$ at $e = {}$", tex_num(2.0 * e)),
                    nu,
                    p2.nu,
                    r"$O(e)$",
                ),
                check(
                    r"Richardson $2\nu(e) - \nu(2e)$",
                    nu,
                    rich,
                    r"$O(e^2)$ plus rounding",
                ),
                check(
                    r"$(4-\pi)/(4+\pi)$ vs `eta_for_nu_c(1)` (step 10 at $\nu = 1$)",
                    eta_one,
                    eta_for_nu_c(opaque(1.0))?,
                    "rounding",
                ),
                check(r"$A(\alpha_0)$ by quadrature", am, aq, "rounding"),
                check(r"$B(\alpha_0)$ by quadrature", bm, bq, "rounding"),
                check(r"$C(\alpha_0)$ by quadrature", cm, cq, "rounding"),
                check(
                    r"$C_{1111}$ vs $\partial\Sigma_1/\partial\lambda_1$",
                    c11,
                    ts[0][0],
                    r"$O(e)$",
                ),
                check(
                    r"$C_{1122}$ vs $\partial\Sigma_1/\partial\lambda_2$",
                    c12,
                    ts[0][1],
                    r"$O(e)$",
                ),
                check(
                    r"$C_{1122}$ vs $\partial\Sigma_2/\partial\lambda_1$",
                    c12,
                    ts[1][0],
                    r"$O(e)$",
                ),
                check(
                    r"$C_{2222}$ vs $\partial\Sigma_2/\partial\lambda_2$",
                    c22,
                    ts[1][1],
                    r"$O(e)$",
                ),
            ],
        );
        Ok(())
    })
}
