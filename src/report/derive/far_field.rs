//! Topic `far-field`: eq:ff_ac_beta, eq:ff_beta, eq:ff_Crrrr, eq:ff_Cphiphiphiphi, eq:ff_k,
//! eq:ff_S, eq:ff_rho, and the invariant-curve curvature `h` (NUMERICS §5).

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, num, opaque, row, val};
use crate::analytic::far_field::{
    alpha0_far, decay_prefactors, exponent, far_field_residual, fb_far,
};
use crate::analytic::small_strain::cone_moduli;
use crate::asymptotic::far_field::far_field_curve;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::cell::{CellLoad, CellOptions, Outer, solve_cell};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let eta = law.eta();
    d.section("Statement");
    d.para(
        r"Far from a contracting cell the displacement decays as $u \sim -A R^{-n}$, where the
exponent $n(\eta)$ and the far-field crossover angle $\alpha_0$ solve (eq:ff_ac_beta, eq:ff_beta,
eq:ff_Crrrr, eq:ff_Cphiphiphiphi)",
    );
    d.display(
        r"\tan^2\alpha_0 = n, \qquad n^2 = \frac{C_{\phi\phi\phi\phi}(\alpha_0)}{C_{rrrr}(\alpha_0)} \quad\Longleftrightarrow\quad \sin^4\alpha_0\,C_{rrrr}(\alpha_0) - \cos^4\alpha_0\,C_{\phi\phi\phi\phi}(\alpha_0) = 0,",
    );
    d.para(
        r"which has exactly one root and depends on $\eta$ alone ($n(1) = 1$). The order and density
decay with it (eq:ff_k, eq:ff_S, eq:ff_rho), and the buckled fraction tends to a constant:",
    );
    d.display(
        r"k - 1 \simeq -(n+1)\frac{u}{R}, \quad S \simeq \frac{k-1}{2}, \quad \frac{\rho}{\rho_0} - 1 \simeq -(1-n)\frac{u}{R}, \quad f_b^\infty = 1 - \frac{2}{\pi}\arctan\sqrt n.",
    );
    d.para(
        r"Beyond the power law, the decaying solutions lie on one invariant curve
$\varepsilon_r = n\varepsilon + h\varepsilon^2 + O(\varepsilon^3)$, $\varepsilon = -\varepsilon_\phi = \lvert u\rvert/R$,
of the autonomous cell system (`docs/NUMERICS.md` §5, §7). Its curvature $h$ gives the local exponent
$n + h\varepsilon$ and the density excess to second order; at $\eta = 1$ the first-order excess
vanishes and the excess decays as $R^{-4}$:",
    );
    d.display(
        r"\frac{\rho}{\rho_0} - 1 = (1-n)\,\varepsilon + (n^2 - n + 1 - h)\,\varepsilon^2 + O(\varepsilon^3), \qquad \eta = 1:\ \ \frac{\rho}{\rho_0} - 1 \simeq (1 - h)\,\frac{A^2}{R^4}.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Infinite sheet, $u \to 0$ as $R \to \infty$; far out the strains are small and $r \simeq R$ (eq:ff_small).",
        r"To first order the law is bilinear (eq:ff_law): stiffening and the geometric nonlinearity of $e = \lvert Fn\rvert - 1$ enter only at second order, i.e. in $h$ (which therefore depends on $\varepsilon^\ast$ and the kernel, while $n$ does not).",
        r"Radially taut and azimuthally compressed, $\varepsilon_r > 0 > \varepsilon_\phi$; angles from the radial direction.",
    ]);

    d.section("Derivation");
    d.step(
        r"To first order the fiber strain is (eq:ff_ef), with the crossover of the linearized eq:cell_astar (eq:ff_ac)",
        r"e(\alpha) = \varepsilon_r\cos^2\alpha + \varepsilon_\phi\sin^2\alpha, \qquad \tan^2\alpha_0 = -\frac{\varepsilon_r}{\varepsilon_\phi}.",
    );
    d.step(
        r"The linearized stress (eq:ff_Srr) is that of topic `small-strain` with axis 1 radial: the
far field is linear but anisotropic, with the cone-split moduli (eq:ff_Crrrr, eq:ff_Cphiphiphiphi)",
        r"\Sigma_{rr} = C_{rrrr}\varepsilon_r + C_{rr\phi\phi}\varepsilon_\phi, \quad \Sigma_{\phi\phi} = C_{rr\phi\phi}\varepsilon_r + C_{\phi\phi\phi\phi}\varepsilon_\phi, \quad C_{rrrr} = \frac{2}{\pi}\Big[\int_0^{\alpha_0}\cos^4 + \eta\int_{\alpha_0}^{\pi/2}\cos^4\Big],\ \ C_{\phi\phi\phi\phi} = \frac{2}{\pi}\Big[\int_0^{\alpha_0}\sin^4 + \eta\int_{\alpha_0}^{\pi/2}\sin^4\Big].",
    );
    d.step(
        r"Far out eq:cell_ode becomes (eq:ff_equil)",
        r"\frac{d\Sigma_{rr}}{dR} + \frac{\Sigma_{rr} - \Sigma_{\phi\phi}}{R} = 0, \qquad \varepsilon_r = \frac{du}{dR}, \quad \varepsilon_\phi = \frac{u}{R}.",
    );
    d.step(
        r"For the power law $u \propto R^{-n}$ (eq:ff_ansatz) the strain ratio is constant,
$\varepsilon_r/\varepsilon_\phi = -n$, so the crossover and the moduli do not depend on $R$, and step 1
gives eq:ff_ac_beta:",
        r"\varepsilon_\phi = \frac{u}{R}, \quad \varepsilon_r = -n\,\frac{u}{R}, \qquad \tan^2\alpha_0 = n.",
    );
    d.step(
        r"Then $\Sigma_{rr} = (C_{rr\phi\phi} - nC_{rrrr})\,u/R \propto R^{-n-1}$, so
$d\Sigma_{rr}/dR = -(n+1)\Sigma_{rr}/R$; in step 3 the $C_{rr\phi\phi}$ terms cancel and eq:ff_beta remains:",
        r"\Big[-(n+1)(C_{rr\phi\phi} - nC_{rrrr}) + (C_{rr\phi\phi} - nC_{rrrr}) + (nC_{rr\phi\phi} - C_{\phi\phi\phi\phi})\Big]\frac{u}{R^2} = \big(n^2 C_{rrrr} - C_{\phi\phi\phi\phi}\big)\frac{u}{R^2} = 0.",
    );
    d.para(
        r"The other solution of the second-order equation, $u \propto R$ ($n = -1$), does not vanish
at infinity and is excluded.",
    );
    d.step(
        r"Eliminating $n = \tan^2\alpha_0$ gives one equation in $\alpha_0$, elementary through
$C_{rrrr} = (2/\pi)[(1-\eta)C(\alpha_0) + 3\pi\eta/16]$, $C_{\phi\phi\phi\phi} = (2/\pi)[(1-\eta)B(\alpha_0) + 3\pi\eta/16]$:",
        r"H(\alpha_0) \equiv \sin^4\alpha_0\,C_{rrrr}(\alpha_0) - \cos^4\alpha_0\,C_{\phi\phi\phi\phi}(\alpha_0) = 0, \qquad H(0) = -\frac{3\eta}{8}, \quad H(\pi/2) = \frac38.",
    );
    d.step(
        r"The moduli's own derivatives cancel, $\sin^4\alpha\cdot\frac2\pi(1-\eta)\cos^4\alpha - \cos^4\alpha\cdot\frac2\pi(1-\eta)\sin^4\alpha = 0$,
so $H$ is increasing and the root unique:",
        r"H'(\alpha) = 4\sin\alpha\cos\alpha\left(\sin^2\alpha\,C_{rrrr} + \cos^2\alpha\,C_{\phi\phi\phi\phi}\right) > 0.",
    );
    d.step(
        r"At $\eta = 1$ the two moduli are equal, so $\tan^4\alpha_0 = 1$: the classical decay.",
        r"\eta = 1: \quad \alpha_0 = \frac{\pi}{4}, \quad n = 1, \quad f_b^\infty = \frac12.",
    );
    d.step(
        r"To first order $k - 1 = (\varepsilon_r - \varepsilon_\phi)/(1 + \varepsilon_\phi)$,
$S = (k-1)/(k+1)$ and $\rho/\rho_0 - 1 = 1/((1+\varepsilon_r)(1+\varepsilon_\phi)) - 1$ give eq:ff_k, eq:ff_S, eq:ff_rho;
and eq:buckledfrac with $\alpha_0 = \arctan\sqrt n$ gives $f_b^\infty$:",
        r"k - 1 \simeq -(n+1)\frac{u}{R}, \qquad S \simeq -\frac{n+1}{2}\frac{u}{R}, \qquad \frac{\rho}{\rho_0} - 1 \simeq -(1-n)\frac{u}{R}.",
    );
    d.step(
        r"Beyond first order: in $s = \ln R$ the cell equation is the autonomous system
$d\varepsilon_\phi/ds = \varepsilon_r - \varepsilon_\phi$, $d\varepsilon_r/ds = F(\varepsilon_\phi, \varepsilon_r)$
(`docs/NUMERICS.md` §7). On the curve $(\varepsilon_\phi, \varepsilon_r) = (-t, nt + ht^2)$ invariance
requires $d\varepsilon_r/ds = (n + 2ht)\,dt/ds$ with $dt/ds = -(\varepsilon_r - \varepsilon_\phi)$, i.e. for
$G(t) = F(-t, nt + ht^2)/t$",
        r"G(t) = -(n + 2ht)(n + 1 + ht) \quad\Longrightarrow\quad G(0) = -n(n+1), \qquad G'(0) = -(3n+2)\,h.",
    );
    d.step(
        r"At first order $F = [-(\Sigma_{rr} - \Sigma_{\phi\phi}) - C_{rr\phi\phi}(\varepsilon_r - \varepsilon_\phi)]/C_{rrrr}$,
so $G(0) = -n - C_{\phi\phi\phi\phi}/C_{rrrr}$: the condition $G(0) = -n(n+1)$ *is* eq:ff_beta, which the
library evaluates from the full stress kernel as a check:",
        r"G(0) = -n - \frac{C_{\phi\phi\phi\phi}}{C_{rrrr}} = -n(n+1) \iff n^2 C_{rrrr} = C_{\phi\phi\phi\phi}.",
    );
    d.step(
        r"$G'(0)$ is affine in $h$, $G'(0) = G_0' + \beta h$ (expand $F$ to second order in $t$); it is
computed exactly by a dual number in $t$ on the kernel's scaled strains, and the invariance condition
is solved for $h$:",
        r"G_0' + \beta h = -(3n+2)h \quad\Longrightarrow\quad h = -\frac{G_0'}{\beta + 3n + 2}.",
    );
    d.step(
        r"Consequences. The local exponent is $-\varepsilon_r/\varepsilon_\phi = n + h\varepsilon$;
integrating $d\ln\varepsilon/ds = -(n+1) - h\varepsilon$ gives the amplitude correction; and
$\rho/\rho_0 - 1 = -x + x^2 + \dots$ with $x = \varepsilon_r + \varepsilon_\phi + \varepsilon_r\varepsilon_\phi = (n-1)\varepsilon + (h - n)\varepsilon^2$
gives the second-order excess:",
        r"-\frac{\varepsilon_r}{\varepsilon_\phi} = n + h\varepsilon + O(\varepsilon^2), \qquad \lvert u\rvert = A R^{-n}\Big(1 + \frac{h\varepsilon}{n+1} + O(\varepsilon^2)\Big), \qquad \frac{\rho}{\rho_0} - 1 = (1-n)\varepsilon + (n^2 - n + 1 - h)\varepsilon^2.",
    );
    d.step(
        r"At $\eta = 1$, $n = 1$ and the first-order term vanishes (the linear far field is
area-preserving, $\varepsilon_r = -\varepsilon_\phi$); with $\varepsilon = A R^{-2}$ the excess decays as $R^{-4}$
(the paper's $R^{-2(n+1)}$, MODEL.md §6), with a coefficient that the curvature sets:",
        r"\frac{\rho}{\rho_0} - 1 = (1 - h)\,\varepsilon^2 + O(\varepsilon^3) = (1 - h)\,A^2 R^{-4} + O(R^{-6}).",
    );

    let a0 = alpha0_far(eta)?;
    let n = exponent(eta)?;
    let [crr, crp, cpp] = cone_moduli(eta, a0);
    let pre = decay_prefactors(eta)?;
    let curve = far_field_curve(law, kernel)?;
    d.section("Numbers at this law");
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\alpha_0$", "step 6 (Newton)", a0),
            row(r"$n = \tan^2\alpha_0$", "eq:ff_ac_beta", n),
            row(r"$f_b^\infty$", "step 9", fb_far(eta)?),
            row(r"$C_{rrrr}(\alpha_0)$", "eq:ff_Crrrr", crr),
            row(r"$C_{rr\phi\phi}(\alpha_0)$", "step 2", crp),
            row(
                r"$C_{\phi\phi\phi\phi}(\alpha_0)$",
                "eq:ff_Cphiphiphiphi",
                cpp,
            ),
            row(r"$H(\alpha_0)$", "step 6", far_field_residual(eta, a0)),
            row(
                r"$n^2 - C_{\phi\phi\phi\phi}/C_{rrrr}$",
                "eq:ff_beta",
                n * n - cpp / crr,
            ),
            row(r"$k - 1$ prefactor $-(n+1)$", "eq:ff_k", pre.p_k),
            row(r"$S$ prefactor $-(n+1)/2$", "eq:ff_S", pre.p_s),
            row(
                r"$\rho/\rho_0 - 1$ prefactor $-(1-n)$",
                "eq:ff_rho",
                pre.p_rho,
            ),
            row(r"curvature $h$", "step 12", curve.h),
            row(r"$G(0)$ from the kernel", "step 11", curve.g0),
            row(r"$G(0) + n(n+1)$", "step 11", curve.g0 + n * (n + 1.0)),
            row(r"$n^2 - n + 1 - h$", "step 13", n * n - n + 1.0 - curve.h),
        ],
    );
    d.para(
        r"(MODEL.md §6 quotes $n(1) = 1$ and $n(0.05) = 0.2826$, which the paper rounds to 0.28.)",
    );

    cross_check(d, |d| {
        let opts = CellOptions {
            points: 3,
            r_max: 1000.0,
            ..Default::default()
        };
        let sol = solve_cell(
            law,
            kernel,
            CellLoad::Contraction(opaque(0.3)),
            Outer::Infinite,
            &opts,
        )?;
        let f = &sol.fields;
        d.para(
            r"The infinite-sheet cell solver (`solve_cell`, $u_c/R_c = 0.3$, fields at
$R/R_c = 1, 10^{1.5}, 10^3$) against the far-field laws. The solver integrates the decaying trajectory
inward from a start on the curve of step 10 at $R/R_c \approx 10^5$; an error of that start lies along
the growing solution $u \propto R$, whose share shrinks like $(R/R_{\rm start})^{n+1}$ inward, so at
$R/R_c = 10^3$ the trajectory is the solver's own. Its local exponent differs from $n$ by
$h\varepsilon = h\lvert u\rvert/R$ (step 13), leaving $O(\varepsilon^2)$; the last column shows the
remainder over $\varepsilon^2$, which should be $O(1)$.",
        );
        let mut rows = Vec::new();
        for i in 0..f.r.len() {
            let eps = -f.u[i] / f.r[i];
            let le = f.local_exponent[i];
            rows.push(vec![
                val(f.r[i]),
                val(eps),
                val(le),
                val(le - n),
                val(curve.h * eps),
                val((le - n - curve.h * eps) / (eps * eps)),
            ]);
        }
        d.table(
            &[
                r"$R/R_c$",
                r"$\varepsilon = \lvert u\rvert/R$",
                "local exponent",
                r"exponent $- n$",
                r"$h\varepsilon$",
                r"(exponent $- n - h\varepsilon)/\varepsilon^2$",
            ],
            &rows,
        );
        let last = f.r.len() - 1;
        let (rr, u) = (f.r[last], f.u[last]);
        let eps = -u / rr;
        let mut rows = vec![
            check(
                r"local exponent at $R/R_c = 10^3$ vs $n + h\varepsilon$",
                n + curve.h * eps,
                f.local_exponent[last],
                r"$O(\varepsilon^2)$",
            ),
            check(
                r"$k - 1$ vs $(n+1)\varepsilon + (h+n+1)\varepsilon^2$",
                curve.anisotropy_excess(eps),
                f.k[last] - 1.0,
                r"$O(\varepsilon^3)$",
            ),
            check(
                r"$\rho/\rho_0 - 1$ vs step 13",
                curve.density_excess(eps),
                f.rho_excess[last],
                r"$O(\varepsilon^3)$",
            ),
            check(
                r"$S$ vs $(k-1)/2$ (eq:ff_S)",
                0.5 * (f.k[last] - 1.0),
                f.s[last],
                r"$O(\varepsilon^2)$",
            ),
            check(
                r"$f_b$ vs $f_b^\infty$",
                fb_far(eta)?,
                f.fb[last],
                r"$O(\varepsilon)$",
            ),
        ];
        if let Some(amp) = sol.amplitude {
            rows.push(check(
                r"$\lvert u\rvert$ vs $AR^{-n}(1 + h\varepsilon/(n+1))$",
                amp * rr.powf(-n) * (1.0 + curve.h * eps / (n + 1.0)),
                -u,
                r"relative $O(\varepsilon^2)$",
            ));
        }
        d.table(&CHECK_HEAD, &rows);
        d.para(&format!(
            "Cell: $k(R_c) = {}$, traction $\\Sigma_{{rr}}(R_c) = {}$, far-field amplitude $A = {}$.",
            num(sol.k_c()),
            num(sol.traction),
            sol.amplitude.map_or("n/a".into(), num)
        ));
        Ok(())
    })
}
