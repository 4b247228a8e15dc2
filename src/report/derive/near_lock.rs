//! Topic `near-lock`: `ln lx = -C delta^(-1/2) + D` (NUMERICS §6).

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, rate, row, tex_num, val};
use crate::asymptotic::near_lock::near_lock;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::{FiberLaw, PaperLaw};
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_PI_2, PI};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    if law.eps_star().is_infinite() {
        return unsupported(
            d,
            law,
            r"With $\varepsilon^\ast = \infty$ there is no lock: the taut tension $T = e$ is finite at
every strain, every $\lambda_z > 1$ is admissible, and there is no $\delta = 1 + \varepsilon^\ast - \lambda_z \to 0$
to expand in (topic `lock`).",
        );
    }
    if kernel == Kernel::Unit {
        return unsupported(
            d,
            law,
            r"The law $\ln\lambda_x = -C\delta^{-1/2} + D$ is derived for the virial kernel, whose buckled
integral grows only like $\ln(1/\lambda_x)$. With the unit-direction kernel the buckled integral
grows like $1/\lambda_x$ and the balance is a power law instead,
$\lambda_x \approx \eta L^{5/2}\delta^{1/2}/(\sqrt2 R)$ (derived and checked in topic `lock`, step 4);
`asymptotic::near_lock` is virial-only.",
        );
    }
    let nl = near_lock(law)?;
    let es = law.eps_star();
    let eta = law.eta();
    let big_l = nl.lock;
    let r = law.lock_residue().unwrap_or(es.powi(3));
    let big_k = r / big_l * PI / (4.0 * (0.5 * big_l).powf(1.5));
    let c0 = 1.0 / big_l;
    let a0 = (es * (2.0 + es)).sqrt().atan();
    let s0 = a0.sin();
    let big_s0 = 0.5 * (FRAC_PI_2 - a0) + 0.5 * s0 * c0;
    let log_part = (4.0 * c0 / (1.0 + s0)).ln() - (1.0 - s0) + big_l.ln();
    // D = -(L/eta) K0 - L S0 + log_part, solved for the finite part K0.
    let k0 = -(eta / big_l) * (nl.d + big_l * big_s0 - log_part);

    d.section("Statement");
    d.para(
        r"Near the lock of uniaxial stretch, $\delta = 1 + \varepsilon^\ast - \lambda_z \to 0$, with the
virial kernel and a law whose taut tension has a double pole $T \sim R/(\varepsilon^\ast - e)^2$
($R = \varepsilon^{\ast3}$ for the paper's law) and a linear buckled branch,",
    );
    d.display(
        r"\ln\lambda_x = -C\,\delta^{-1/2} + D + o(1), \qquad C = \frac{\pi R}{\sqrt2\,\eta\,L^{3/2}} = \frac{\pi\varepsilon^{\ast3}}{\sqrt2\,\eta\,(1+\varepsilon^\ast)^{3/2}}, \qquad L = 1 + \varepsilon^\ast,",
    );
    d.para(r"with the constant");
    d.display(
        r"D = -\frac{L}{\eta}K_0 - L S_0 + \ln\frac{4c_0}{1 + s_0} - (1 - s_0) + \ln L, \qquad c_0 = \frac1L,\ \ s_0 = \sin\alpha_0,\ \ S_0 = \frac{\pi/2 - \alpha_0}{2} + \frac{s_0c_0}{2},",
    );
    d.para(
        r"where $\cos\alpha_0 = 1/L$ and $K_0$ is the finite part of the taut integral at $\delta = 0$
(step 3). Hence $\ln k = \ln\lambda_z - \ln\lambda_x = C\delta^{-1/2} + \ln(L - \delta) - D + o(1)$: $\lambda_x$
vanishes faster than any power of $\delta$ (MODEL.md §4, §7).",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Virial kernel; finite $\varepsilon^\ast$; a double pole of the taut tension at the lock with residue $R$; buckled branch $T = \eta e$.",
        r"$\lambda_x \to 0$ faster than any power of $\delta$ (self-consistently: it is the result), so $O(\lambda_x^2)$ terms of $\lvert m\rvert$ and $O((\lambda_x/\lambda_z)^2\ln)$ terms of the buckled closed form are dropped.",
        r"$o(1)$ collects terms that vanish with $\delta$; they are $O(\delta^{1/2})$ (cross-check).",
    ]);

    d.section("Derivation");
    d.step(
        r"The lateral balance is $I_{22} = I_{22}^{\rm taut} + I_{22}^{\rm buck} = 0$ with the reduced
integrals of `docs/NUMERICS.md` §1. On the taut side, with $\lambda_x \to 0$, $\lvert m\rvert = \lambda_z\cos\alpha$
and the gap to the lock is $\delta + \lambda_z(1 - \cos\alpha) \approx \delta + L\alpha^2/2$ near $\alpha = 0$, so the
integrand has the local form",
        r"\frac{T(e)\sin^2\alpha}{\lvert m\rvert} \approx \frac{R\,\alpha^2}{L(\delta + L\alpha^2/2)^2} = \frac{4R}{L^3}\,\frac{\alpha^2}{(\alpha^2 + c^2)^2}, \qquad c^2 = \frac{2\delta}{L}.",
    );
    d.step(
        r"Its integral over $[0, \alpha_0]$, from the antiderivative $\frac{1}{2c}\arctan\frac{\alpha}{c} - \frac{\alpha}{2(\alpha^2+c^2)}$,
diverges like $\delta^{-1/2}$:",
        r"\frac{4R}{L^3}\int_0^{\alpha_0}\frac{\alpha^2\,d\alpha}{(\alpha^2+c^2)^2} = \frac{4R}{L^3}\Big(\frac{\pi}{4c} - \frac{1}{\alpha_0} + O(c)\Big) = K\delta^{-1/2} - \frac{4R}{L^3\alpha_0} + O(\delta^{1/2}), \qquad K = \frac{R}{L}\,\frac{\pi}{4(L/2)^{3/2}}.",
    );
    d.step(
        r"The rest of the taut integrand, minus its local form, tends to an integrable function as
$\delta \to 0$ (its difference from the local form is $O(\alpha^2)$ relative). With
$f_0(\alpha) = T(L\cos\alpha - 1)\sin^2\alpha/(L\cos\alpha)$ the taut side is $K\delta^{-1/2} + K_0 + o(1)$ with the finite part",
        r"K_0 = \int_0^{\alpha_0}\Big[f_0(\alpha) - \frac{4R}{L^3\alpha^2}\Big]d\alpha - \frac{4R}{L^3\alpha_0}, \qquad \cos\alpha_0 = \frac1L.",
    );
    d.step(
        r"On the buckled side the crossover tends to $\cos\alpha_0 = 1/L$ (topic `lock`) and the
integral $\eta\int_{\alpha_0}^{\pi/2}(\sin^2\alpha - \sin^2\alpha/\lvert m\rvert)\,d\alpha$ takes the logarithmic limit of
its closed form (`docs/NUMERICS.md` §1, $\lambda_x/\lambda_z \to 0$): $\int\sin^2 = S_0$ and
$\int\sin^2/\lvert m\rvert = [\ln(4c_0/(1+s_0)) - \ln(\lambda_x/L) - (1 - s_0)]/L$:",
        r"I_{22}^{\rm buck} = \eta\Big[S_0 - \frac{\ln\frac{4c_0}{1+s_0} - (1 - s_0) + \ln L}{L} + \frac{\ln\lambda_x}{L}\Big].",
    );
    d.step(
        r"Setting $K\delta^{-1/2} + K_0 + I_{22}^{\rm buck} = 0$ and solving for $\ln\lambda_x$:",
        r"\ln\lambda_x = -\frac{LK}{\eta}\,\delta^{-1/2} - \frac{L}{\eta}K_0 - LS_0 + \ln\frac{4c_0}{1+s_0} - (1 - s_0) + \ln L = -C\delta^{-1/2} + D.",
    );
    d.step(
        r"With $K$ from step 2, $C = LK/\eta$ is in closed form; for the paper's law $R = \varepsilon^{\ast3}$:",
        r"C = \frac{\pi R}{4\eta(L/2)^{3/2}} = \frac{\pi R}{\sqrt2\,\eta\,L^{3/2}}, \qquad \ln k = C\delta^{-1/2} + \ln(L - \delta) - D.",
    );

    d.section("Numbers at this law");
    d.table(
        &NUM_HEAD,
        &[
            row(r"$L = 1 + \varepsilon^\ast$", "input", big_l),
            row(r"$R$", "law (double-pole residue)", r),
            row(r"$K$", "step 2", big_k),
            row(r"$\alpha_0 = \arccos(1/L)$", "step 4", a0),
            row(r"$S_0$", "step 4", big_s0),
            row(r"$K_0$", "step 3 (from $D$)", k0),
            row(r"$C$", "step 6", nl.c),
            row(r"$LK/\eta - C$", "step 6", big_l * big_k / eta - nl.c),
            row(r"$D$", "step 5", nl.d),
        ],
    );

    cross_check(d, |d| {
        d.para(
            r"The law against the uniaxial solver at the reduced stretches $X = 1 - 10^{-4}$ and
$1 - 10^{-6}$ ($\delta = \varepsilon^\ast(1 - X)$). The remainder of the law with its constant is
$O(\delta^{1/2})$, so it shrinks tenfold between the points; the leading law alone is off by about
$D$. From the two solver values alone, $C$ and $D$ are also estimated by the secant through them.",
        );
        let mut rows = Vec::new();
        let mut pts = Vec::new();
        for gap in [opaque(1e-4), opaque(1e-6)] {
            let p = solve_uniaxial(law, kernel, Stretch::Reduced(1.0 - gap))?;
            let delta = es - p.strain;
            pts.push((delta, p.ln_lambda_x));
            let tag = format!("$X = 1 - {}$", tex_num(gap));
            rows.push(check(
                &format!(r"$\ln\lambda_x$ vs $-C\delta^{{-1/2}} + D$, {tag}"),
                nl.ln_lateral(delta),
                p.ln_lambda_x,
                r"$O(\delta^{1/2})$",
            ));
            rows.push(check(
                &format!(r"$\ln\lambda_x$ vs $-C\delta^{{-1/2}}$, {tag}"),
                nl.ln_lateral_leading(delta),
                p.ln_lambda_x,
                r"$\approx D$",
            ));
            rows.push(check(
                &format!(r"$\ln k$ vs the law, {tag}"),
                nl.ln_k(delta),
                p.ln_k,
                r"$O(\delta^{1/2})$",
            ));
        }
        let (d1, x1) = pts[0];
        let (d2, x2) = pts[1];
        let r1 = x1 - nl.ln_lateral(d1);
        let r2 = x2 - nl.ln_lateral(d2);
        let c_est = -(x2 - x1) / (d2.powf(-0.5) - d1.powf(-0.5));
        let d_est = x2 + c_est * d2.powf(-0.5);
        rows.push(check(
            "$C$ from the secant",
            nl.c,
            c_est,
            r"$O(\sqrt{\delta_1\delta_2})$",
        ));
        rows.push(check(
            "$D$ from the secant",
            nl.d,
            d_est,
            r"$O(\delta_1^{1/2})$",
        ));
        d.table(&CHECK_HEAD, &rows);
        d.para(&format!(
            "Observed power of the remainder of the law with its constant between the two points: \
             {} (expected 0.5). The deltas are {} and {}.",
            val(rate(d1, r1, d2, r2)),
            val(d1),
            val(d2)
        ));
        Ok(())
    })
}

/// The short document for a combination the law does not cover.
fn unsupported(d: &mut Doc, law: &PaperLaw, why: &str) -> Result<(), FiberError> {
    d.section("Statement");
    d.para(&format!(
        "**Not applicable to this law and kernel.** {}",
        why.trim()
    ));
    d.section("Assumptions");
    d.bullets(&[
        r"The near-lock law needs a finite $\varepsilon^\ast$ (a lock with a double pole of the taut tension), a linear buckled branch, and the virial kernel.",
    ]);
    cross_check(d, |d| {
        let msg = match near_lock(law) {
            Ok(_) => "it accepts the law, but it is derived for the virial kernel only".to_string(),
            Err(e) => format!("it reports \"{e}\""),
        };
        d.para(&format!(
            "Nothing to compare: `asymptotic::near_lock::near_lock` is not applicable ({msg})."
        ));
        Ok(())
    })
}
