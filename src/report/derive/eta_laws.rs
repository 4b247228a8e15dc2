//! Topic `eta-laws`: the `eta -> 0` and `eta -> 1` laws of `nu_c`, `E0_zz` and `n` (NUMERICS §6).

use super::doc::{
    CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, num, opaque, rate, row, tex_num, val,
};
use crate::analytic::eta_laws as el;
use crate::analytic::{far_field, small_strain};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    let _ = kernel; // small-strain laws: the same for both kernels
    let eta = law.eta();
    d.section("Statement");
    d.para(r"As $\eta \to 0$, with $a_\ast^5 = 45\pi\eta/32$ and $b_\ast^5 = 15\pi\eta/64$,");
    d.display(
        r"\nu_c = a_\ast^{-2} - \frac{8}{21} + O(a_\ast^2), \qquad \alpha_{0c} = a_\ast\Big(1 - \frac{a_\ast^2}{7}\Big), \qquad n = b_\ast^2\Big(1 + \frac{2}{7}b_\ast^2 + O(b_\ast^4)\Big);",
    );
    d.para(r"as $\eta \to 1$, to first order in $1 - \eta$,");
    d.display(
        r"\nu_c = \frac13 + \frac{1-\eta}{\sqrt3\,\pi}, \qquad E^0_{zz} = \frac13 - \Big(\frac19 - \frac{\sqrt3}{6\pi}\Big)(1-\eta), \qquad n = 1 - \frac{4(1-\eta)}{3\pi}.",
    );
    d.para(
        r"**A correction to an earlier statement of these laws.** The leading law of $\nu_c$ is $(45\pi\eta/32)^{-2/5}$, but
that of $n$ is $(15\pi\eta/64)^{2/5}$, not $(3\pi\eta/16)^{2/5}$ as once stated: that form drops the taut
wedge's contribution $\alpha_0^5/5$ to $C_{\phi\phi\phi\phi}$, which is of the same order as the
buckled fibers' $3\pi\eta/16$, and is off by the factor $(4/5)^{2/5} = 0.9146\ldots$ (step 5;
`tools/ref_limits.py` finds the ratio $(5/4)^{2/5}$ independently).",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"The small-strain equations of topics `small-strain` (eq:nu0_transcendental) and `far-field` (eq:ff_beta); they involve $\eta$ alone, so these laws hold for every $\varepsilon^\ast$ and both kernels.",
        r"$\eta \to 0$: the crossover angles are small, and the equations are expanded in them; $1 - \eta = 1 + O(\alpha^5)$ does not enter at the orders kept.",
        r"$\eta \to 1$: the roots are smooth in $\eta$ and are expanded about $\alpha_0 = \pi/3$ (small strain) and $\pi/4$ (far field).",
    ]);

    d.section("Derivation");
    d.step(
        r"Small-angle series of the moments (eq:A, eq:B, $C = \int\cos^4$) and of the trigonometric factors:",
        r"A = \frac{\alpha^3}{3} - \frac{4\alpha^5}{15} + \frac{32\alpha^7}{315}, \quad B = \frac{\alpha^5}{5} - \frac{2\alpha^7}{21}, \quad C = \alpha - \frac{2\alpha^3}{3} + \frac{\alpha^5}{3}, \quad \sin^2\alpha = \alpha^2 - \frac{\alpha^4}{3}, \quad \cos^2\alpha = 1 - \alpha^2 + \frac{\alpha^4}{3}.",
    );
    d.step(
        r"In eq:nu0_transcendental times $\sin^2\alpha_0$ (topic `small-strain`, step 8) the taut part
starts at $\alpha^5$ and the buckled part at $\eta$:",
        r"A s^2 - B c^2 = \frac{2\alpha^5}{15} - \frac{26\alpha^7}{315} + \dots = \frac{2\alpha^5}{15}\Big(1 - \frac{13\alpha^2}{21}\Big), \qquad s^2 - 3c^2 = -3 + 4\alpha^2 + \dots",
    );
    d.step(
        r"The balance $(2\alpha^5/15)(1 - 13\alpha^2/21) = (3\pi\eta/16)(1 - 4\alpha^2/3)$ gives at leading
order $a_\ast$ and at the next $\alpha^5(1 + 5\alpha^2/7) = a_\ast^5$:",
        r"a_\ast^5 = \frac{45\pi\eta}{32}, \qquad \alpha_{0c} = a_\ast\Big(1 - \frac{a_\ast^2}{7}\Big) + O(a_\ast^5).",
    );
    d.step(
        r"With $\cot^2\alpha = \alpha^{-2} - 2/3 + O(\alpha^2)$ and $\alpha^{-2} = a_\ast^{-2}(1 + 2a_\ast^2/7)$:",
        r"\nu_c = a_\ast^{-2} + \frac27 - \frac23 + O(a_\ast^2) = \Big(\frac{45\pi\eta}{32}\Big)^{-2/5} - \frac{8}{21} + O(\eta^{2/5}).",
    );
    d.step(
        r"In the far-field condition $\sin^4\alpha\,C_{rrrr} - \cos^4\alpha\,C_{\phi\phi\phi\phi}$
(topic `far-field`), times $\pi/2$, the taut part is $s^4C - c^4B$, in which $c^4B$ contributes the
$\alpha^5/5$ that the earlier form omits; the buckled part is $(3\pi\eta/16)(s^4 - c^4)$:",
        r"s^4 C - c^4 B = \alpha^5 - \frac{\alpha^5}{5} + O(\alpha^7) = \frac45\alpha^5\Big(1 - \frac{22\alpha^2}{21}\Big), \qquad s^4 - c^4 = -\cos 2\alpha = -(1 - 2\alpha^2 + \dots).",
    );
    d.step(
        r"The balance $(4/5)\alpha^5(1 - 22\alpha^2/21) = (3\pi\eta/16)(1 - 2\alpha^2)$ gives
$\alpha^5(1 + 20\alpha^2/21) = b_\ast^5$, $\alpha = b_\ast(1 - 4b_\ast^2/21)$, and with $\tan^2\alpha = \alpha^2(1 + 2\alpha^2/3)$:",
        r"b_\ast^5 = \frac{15\pi\eta}{64}, \qquad n = \tan^2\alpha_0 = b_\ast^2\Big(1 - \frac{8b_\ast^2}{21}\Big)\Big(1 + \frac{2b_\ast^2}{3}\Big) = b_\ast^2\Big(1 + \frac{2}{7}b_\ast^2\Big) + O(b_\ast^6).",
    );
    d.step(
        r"Near $\eta = 1$, write eq:nu0_transcendental as $F(\alpha, \eta) = 0$. At $\eta = 1$, $\alpha = \pi/3$:
$A(\pi/3) = \pi/24 + \sqrt3/64$, $B(\pi/3) = \pi/8 - 9\sqrt3/64$, so $As^2 - Bc^2 = 3\sqrt3/64$ and
$s^2 - 3c^2 = 0$; implicit differentiation gives",
        r"\frac{\partial F}{\partial\eta} = -\frac{3\sqrt3}{64}, \quad \frac{\partial F}{\partial\alpha} = \frac{\pi}{2}\sin\alpha\cos\alpha = \frac{\sqrt3\pi}{8} \quad\Longrightarrow\quad \alpha_{0c} = \frac\pi3 - \frac{3(1-\eta)}{8\pi}.",
    );
    d.step(
        r"With $d\cot^2\alpha/d\alpha = -2\cot\alpha/\sin^2\alpha = -8/(3\sqrt3)$ at $\pi/3$:",
        r"\nu_c = \frac13 + \frac{8}{3\sqrt3}\cdot\frac{3(1-\eta)}{8\pi} = \frac13 + \frac{1-\eta}{\sqrt3\,\pi}.",
    );
    d.step(
        r"For $E^0_{zz} = \frac2\pi[(1-\eta)(C - \nu A) + \frac{\pi\eta}{16}(3 - \nu)]$ (topic `e0-zz`) at $\eta = 1$:
$C(\pi/3) - \frac13 A(\pi/3) = \pi/9 + 5\sqrt3/48$, and the $\eta$-derivative, including $-\frac{\pi}{16}\,d\nu_c/d\eta = \sqrt3/48$, is",
        r"\frac{dE^0_{zz}}{d\eta} = \frac{2}{\pi}\Big[-\frac{\pi}{9} - \frac{5\sqrt3}{48} + \frac{\pi}{6} + \frac{\sqrt3}{48}\Big] = \frac19 - \frac{\sqrt3}{6\pi}.",
    );
    d.step(
        r"For the far field at $\eta = 1$, $\alpha = \pi/4$: $s^4 = c^4 = 1/4$, $B(\pi/4) - C(\pi/4) = -1/2$ and
$C_{rrrr} = C_{\phi\phi\phi\phi} = 3/8$, so with $H = s^4C_{rrrr} - c^4C_{\phi\phi\phi\phi}$ and $dn/d\alpha = 2\tan\alpha\sec^2\alpha = 4$:",
        r"\frac{\partial H}{\partial\eta} = \frac{2}{\pi}\cdot\frac14(B - C) = -\frac{1}{4\pi}, \quad \frac{\partial H}{\partial\alpha} = 4sc\Big(s^2 C_{rrrr} + c^2C_{\phi\phi\phi\phi}\Big) = \frac34 \;\Longrightarrow\; \alpha_0 = \frac\pi4 - \frac{1-\eta}{3\pi}, \quad n = 1 - \frac{4(1-\eta)}{3\pi}.",
    );
    d.step(
        r"Expected rates of the remainders. $\eta \to 0$: the leading $\nu_c$ law is off by $-8/21$
(relative $O(\eta^{2/5})$), the corrected one by $O(a_\ast^2) = O(\eta^{2/5})$; the leading $n$ law by
$O(b_\ast^4) = O(\eta^{4/5})$, the corrected one by $O(b_\ast^6) = O(\eta^{6/5})$. $\eta \to 1$: all three
first-order laws by $O((1-\eta)^2)$.",
        r"\nu_c - \text{law} = O(\eta^{2/5}), \qquad n - \text{law} = O(\eta^{6/5}), \qquad \text{near-one laws} = O\big((1-\eta)^2\big).",
    );

    let nu = small_strain::nu_c(eta)?;
    let n = far_field::exponent(eta)?;
    let e0 = small_strain::e0_zz(eta)?;
    let a_star = crate::analytic::eta_laws::a_star(eta);
    let b_star2 = crate::analytic::eta_laws::b_star2(eta);
    d.section("Numbers at this law");
    d.para(if eta < 0.25 {
        "This $\\eta$ is on the small side ($\\eta < 0.25$, where the library starts its Newton \
         solves from the $\\eta \\to 0$ laws); both families are listed."
    } else {
        "This $\\eta$ is on the large side ($\\eta \\ge 0.25$, where the library starts its Newton \
         solves from the $\\eta \\to 1$ laws); both families are listed."
    });
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\nu_c$ (Newton)", "eq:nu0_transcendental", nu),
            row(r"$a_\ast$", "step 3", a_star),
            row(r"$a_\ast^{-2}$", "step 4", el::nu_c_small_eta_leading(eta)),
            row(r"$a_\ast^{-2} - 8/21$", "step 4", el::nu_c_small_eta(eta)),
            row(
                r"$1/3 + (1-\eta)/(\sqrt3\pi)$",
                "step 8",
                el::nu_c_near_one(eta),
            ),
            row(r"$n$ (Newton)", "eq:ff_beta", n),
            row(r"$b_\ast^2$", "step 6", b_star2),
            row(
                r"$b_\ast^2(1 + 2b_\ast^2/7)$",
                "step 6",
                el::n_small_eta(eta),
            ),
            row(
                r"earlier form $(3\pi\eta/16)^{2/5}$",
                "an earlier statement",
                el::n_small_eta_spec_form(eta),
            ),
            row(r"$1 - 4(1-\eta)/(3\pi)$", "step 10", el::n_near_one(eta)),
            row(r"$E^0_{zz}$ (closed form)", "topic `e0-zz`", e0),
            row(
                r"$1/3 - (1/9 - \sqrt3/(6\pi))(1-\eta)$",
                "step 9",
                el::e0_zz_near_one(eta),
            ),
        ],
    );

    cross_check(d, |d| {
        d.para(
            r"The laws against the Newton solutions (`nu_c`, `exponent`, `e0_zz`) at $\eta = 10^{-6},
10^{-4}$ (small) and $\eta = 0.9, 0.99$ (near one), with the observed power of each remainder
between the two points, $\ln(d_2/d_1)/\ln(x_2/x_1)$ in $x = \eta$ resp. $x = 1 - \eta$, against the
expected one (step 11).",
        );
        let small = [opaque(1e-6), opaque(1e-4)];
        let mut rows = Vec::new();
        type Law = fn(f64) -> f64;
        let nu_f = |e: f64| small_strain::nu_c(e);
        let n_f = |e: f64| far_field::exponent(e);
        let e0_f = |e: f64| small_strain::e0_zz(e);
        let mut family = |name: &str,
                          exact: &dyn Fn(f64) -> Result<f64, FiberError>,
                          law_f: Law,
                          xs: [f64; 2],
                          near_one: bool,
                          expected: &str|
         -> Result<(), FiberError> {
            let mut diffs = [0.0; 2];
            for (i, &e) in xs.iter().enumerate() {
                let want = exact(e)?;
                diffs[i] = want - law_f(e);
                rows.push(check(
                    &format!(r"{name}, $\eta = {}$", tex_num(e)),
                    law_f(e),
                    want,
                    "",
                ));
            }
            let (x1, x2) = if near_one {
                (1.0 - xs[0], 1.0 - xs[1])
            } else {
                (xs[0], xs[1])
            };
            let r = rate(x1, diffs[0], x2, diffs[1]);
            let last = rows.len() - 1;
            rows[last][4] = format!("observed power {}, expected {expected}", val(r));
            Ok(())
        };
        family(
            r"$\nu_c$ vs $a_\ast^{-2} - 8/21$",
            &nu_f,
            el::nu_c_small_eta,
            small,
            false,
            "0.4",
        )?;
        family(
            r"$n$ vs $b_\ast^2$",
            &n_f,
            el::n_small_eta_leading,
            small,
            false,
            "0.8",
        )?;
        family(
            r"$n$ vs $b_\ast^2(1 + 2b_\ast^2/7)$",
            &n_f,
            el::n_small_eta,
            small,
            false,
            "1.2",
        )?;
        let near = [opaque(0.9), opaque(0.99)];
        family(
            r"$\nu_c$ vs near-one law",
            &nu_f,
            el::nu_c_near_one,
            near,
            true,
            "2",
        )?;
        family(
            r"$E^0_{zz}$ vs near-one law",
            &e0_f,
            el::e0_zz_near_one,
            near,
            true,
            "2",
        )?;
        family(
            r"$n$ vs near-one law",
            &n_f,
            el::n_near_one,
            near,
            true,
            "2",
        )?;
        d.table(&CHECK_HEAD, &rows);
        let mut rows = Vec::new();
        for e in small {
            rows.push(vec![
                val(e),
                val(el::nu_c_small_eta_leading(e) - small_strain::nu_c(e)?),
                val(el::n_small_eta_spec_form(e) / far_field::exponent(e)?),
                val(el::n_small_eta_leading(e) / far_field::exponent(e)?),
            ]);
        }
        d.para(&format!(
            "The leading $\\nu_c$ law overshoots by a constant that tends to $8/21 = {}$; the earlier \
             form of $n$ tends to $(4/5)^{{2/5}} = {}$ times $n$, the corrected leading law to 1:",
            num(8.0 / 21.0),
            num(opaque(0.8f64).powf(0.4))
        ));
        d.table(
            &[
                r"$\eta$",
                r"$a_\ast^{-2} - \nu_c$",
                r"$(3\pi\eta/16)^{2/5}/n$",
                r"$b_\ast^2/n$",
            ],
            &rows,
        );
        Ok(())
    })
}
