//! Topic `linear-moduli`: eq:Ctensor, eq:lame, eq:nu0lin, eq:E0lin (app:Ezz).

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, quad, row};
use crate::analytic::small_strain::{cone_moduli, linear_constants};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, tangent_stiffness};
use crate::law::PaperLaw;
use std::f64::consts::{FRAC_1_PI, FRAC_PI_2, FRAC_PI_4};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let eta = law.eta();
    d.section("Statement");
    d.para(
        r"For the material-linear network ($T = e$ on both branches) at small strain, the stiffness
tensor is the fourth moment of the isotropic orientation distribution (eq:Ctensor), in units of
$\rho_0 c_0$:",
    );
    d.display(
        r"C_{ijkl} = \langle n_in_jn_kn_l\rangle = \frac18\left(\delta_{ij}\delta_{kl} + \delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk}\right),",
    );
    d.para(r"so that (eq:lame, eq:nu0lin, eq:E0lin)");
    d.display(
        r"\lambda = \mu = \frac18, \qquad \nu = \frac{\lambda}{\lambda + 2\mu} = \frac13, \qquad E = C_{1111} - \frac{C_{1122}^2}{C_{2222}} = \frac13.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Material-linear fibers, $\eta = 1$. Stiffening ($\varepsilon^\ast < \infty$) changes $T$ at $O(e^2)$ only, so the constants hold at small strain for $\eta = 1$ and any $\varepsilon^\ast$.",
        r"Small strain: the geometric factors of eq:stress are $1 + O(\varepsilon)$ (topic `small-strain`, step 2).",
        r"Isotropic reference distribution, $n = (\cos\alpha, \sin\alpha)$, average $\langle f\rangle = \frac1\pi\int_{-\pi/2}^{\pi/2} f\,d\alpha$.",
    ]);

    d.section("Derivation");
    d.step(
        r"To first order the fiber strain is $e = n_kn_l\varepsilon_{kl}$ and the stress is the
orientation average of $T\,n_in_j$; for the even integrands here $\frac2\pi\int_0^{\pi/2} = \frac1\pi\int_{-\pi/2}^{\pi/2}$:",
        r"\Sigma_{ij} = \frac{2}{\pi}\int_0^{\pi/2} e\,n_in_j\,d\alpha = \langle n_in_jn_kn_l\rangle\,\varepsilon_{kl}.",
    );
    d.step(
        r"The moments with an odd power of $\cos\alpha$ or $\sin\alpha$ vanish; the others are",
        r"\langle\cos^4\alpha\rangle = \langle\sin^4\alpha\rangle = \frac{1}{\pi}\cdot\frac{3\pi}{8} = \frac38, \qquad \langle\cos^2\alpha\sin^2\alpha\rangle = \frac{1}{\pi}\cdot\frac{\pi}{8} = \frac18.",
    );
    d.step(
        r"A fully symmetric isotropic fourth-rank tensor in two dimensions is a multiple of the
symmetrized $\delta\delta$; contracting $i = j$, $k = l$ (with $\delta_{ii} = 2$) gives
$\langle 1\rangle = 1 = c\,(4 + 2 + 2)$, so $c = 1/8$ (eq:Ctensor), consistent with step 2
($C_{1111} = 3c$, $C_{1122} = C_{1212} = c$):",
        r"\langle n_in_jn_kn_l\rangle = c\left(\delta_{ij}\delta_{kl} + \delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk}\right), \qquad c = \frac18.",
    );
    d.step(
        r"Comparing with the isotropic form $\lambda\delta_{ij}\delta_{kl} + \mu(\delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk})$
identifies the two-dimensional Lamé constants (eq:lame):",
        r"\lambda = C_{1122} = \frac18, \qquad \mu = \frac{C_{1111} - C_{1122}}{2} = \frac18.",
    );
    d.step(
        r"Free sides, $\Sigma_{22} = C_{1122}\varepsilon_{11} + C_{2222}\varepsilon_{22} = 0$, give the
Poisson ratio (eq:poisson_lin, eq:nu0lin):",
        r"\nu = -\frac{\varepsilon_{22}}{\varepsilon_{11}} = \frac{C_{1122}}{C_{2222}} = \frac{1/8}{3/8} = \frac13 = \frac{\lambda}{\lambda + 2\mu}.",
    );
    d.step(
        r"Eliminating $\varepsilon_{22}$ from $\Sigma_{11}$ gives the axial modulus (eq:Econd, eq:E0lin),
which is also the two-dimensional Young's modulus $4\mu(\lambda+\mu)/(\lambda+2\mu)$:",
        r"E = C_{1111} - \frac{C_{1122}^2}{C_{2222}} = \frac38 - \frac{1/64}{3/8} = \frac13 = \frac{4\mu(\lambda+\mu)}{\lambda+2\mu}.",
    );
    d.step(
        r"These are the cone-split moduli of topic `small-strain` at $\eta = 1$, where the split is
immaterial: with $C(\pi/2) = B(\pi/2) = 3\pi/16$ and $A(\pi/2) = \pi/16$ they are what
`linear_constants()` evaluates. For $\eta < 1$ the small-strain medium is not isotropic: its moduli
depend on the strain ratio through $\alpha_0$; at $\varepsilon_{22} = -\varepsilon_{11}$, $\alpha_0 = \pi/4$ and",
        r"C_{1111}(\pi/4) = \frac2\pi\Big[(1-\eta)\Big(\frac{3\pi}{32} + \frac14\Big) + \frac{3\pi\eta}{16}\Big], \quad C_{1122}(\pi/4) = \frac2\pi\Big[(1-\eta)\frac{\pi}{32} + \frac{\pi\eta}{16}\Big], \quad C_{2222}(\pi/4) = \frac2\pi\Big[(1-\eta)\Big(\frac{3\pi}{32} - \frac14\Big) + \frac{3\pi\eta}{16}\Big].",
    );

    let lc = linear_constants();
    d.section("Numbers at this law");
    d.para(if eta == 1.0 {
        r"This law has $\eta = 1$: its small-strain moduli are the material-linear constants below."
    } else {
        r"This law has $\eta < 1$: the constants below are those of the material-linear reference; the
law's own small-strain moduli are cone-split (step 7 and topic `small-strain`), and the last rows
give them at $\alpha_0 = \pi/4$."
    });
    let [q11, q12, q22] = cone_moduli(eta, opaque(FRAC_PI_4));
    d.table(
        &NUM_HEAD,
        &[
            row(r"$C_{1111} = C_{2222}$", "eq:Ctensor", lc.c1111),
            row(r"$C_{1122} = C_{1212}$", "eq:Ctensor", lc.c1122),
            row(r"Lamé $\lambda$", "eq:lame", lc.lame_lambda),
            row(r"Lamé $\mu$", "eq:lame", lc.lame_mu),
            row(r"$\nu$", "eq:nu0lin", lc.poisson),
            row(r"$E$", "eq:E0lin", lc.young),
            row(r"this law: $C_{1111}(\pi/4)$", "step 7", q11),
            row(r"this law: $C_{1122}(\pi/4)$", "step 7", q12),
            row(r"this law: $C_{2222}(\pi/4)$", "step 7", q22),
        ],
    );

    cross_check(d, |d| {
        let m4 = FRAC_1_PI * 2.0 * quad(|t: f64| t.cos().powi(4), 0.0, FRAC_PI_2, 2);
        let m22 = FRAC_1_PI * 2.0 * quad(|t: f64| (t.cos() * t.sin()).powi(2), 0.0, FRAC_PI_2, 2);
        let h = opaque(1e-9);
        let lin = opaque(PaperLaw::material_linear());
        let ts = tangent_stiffness(&lin, kernel, 1.0 + h, 1.0 - h)?;
        let tl = tangent_stiffness(law, kernel, 1.0 + h, 1.0 - h)?;
        d.para(
            r"The moments by Gauss–Legendre quadrature; the constants against the tangent stiffness
$\partial\Sigma_i/\partial\lambda_j$ of the stress kernel (dual numbers,
`tangent_stiffness(&PaperLaw::material_linear(), kernel, 1 + 1e-9, 1 - 1e-9)`), which differs from
$C$ at $O(\varepsilon) = O(10^{-9})$ through the geometric factors; and the same for this law
against its cone-split moduli at $\alpha_0 = \pi/4$ (the crossover of $F = \mathrm{diag}(1 + 10^{-9}, 1 - 10^{-9})$),
where stiffening adds $O(\varepsilon/\varepsilon^\ast)$.",
        );
        d.table(
            &CHECK_HEAD,
            &[
                check(r"$\langle\cos^4\rangle$ by quadrature", lc.c1111, m4, "rounding"),
                check(
                    r"$\langle\cos^2\sin^2\rangle$ by quadrature",
                    lc.c1122,
                    m22,
                    "rounding",
                ),
                check(
                    r"$C_{1111}$ vs $\partial\Sigma_1/\partial\lambda_1$",
                    lc.c1111,
                    ts[0][0],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"$C_{1122}$ vs $\partial\Sigma_1/\partial\lambda_2$",
                    lc.c1122,
                    ts[0][1],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"$C_{1122}$ vs $\partial\Sigma_2/\partial\lambda_1$",
                    lc.c1122,
                    ts[1][0],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"$C_{2222}$ vs $\partial\Sigma_2/\partial\lambda_2$",
                    lc.c1111,
                    ts[1][1],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"$\nu$ vs $(\partial\Sigma_2/\partial\lambda_1)/(\partial\Sigma_2/\partial\lambda_2)$",
                    lc.poisson,
                    ts[1][0] / ts[1][1],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"$E$ vs $\partial_1\Sigma_1 - \partial_2\Sigma_1\,\partial_1\Sigma_2/\partial_2\Sigma_2$",
                    lc.young,
                    ts[0][0] - ts[0][1] * ts[1][0] / ts[1][1],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"this law: $C_{1111}(\pi/4)$ vs $\partial\Sigma_1/\partial\lambda_1$",
                    q11,
                    tl[0][0],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"this law: $C_{1122}(\pi/4)$ vs $\partial\Sigma_1/\partial\lambda_2$",
                    q12,
                    tl[0][1],
                    r"$O(\varepsilon)$",
                ),
                check(
                    r"this law: $C_{2222}(\pi/4)$ vs $\partial\Sigma_2/\partial\lambda_2$",
                    q22,
                    tl[1][1],
                    r"$O(\varepsilon)$",
                ),
            ],
        );
        Ok(())
    })
}
