//! Topic `lock`: eq:nuinf and the buckled fraction at the lock, and why `lx -> 0`.

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, num, opaque, row, tex_num, val};
use crate::analytic::lock::{alpha0_lock, fb_lock, nu_lock};
use crate::asymptotic::near_lock::near_lock;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::{FiberLaw, PaperLaw};
use crate::problems::uniaxial::{Stretch, solve_uniaxial};
use std::f64::consts::{FRAC_2_PI, PI, SQRT_2};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    if law.eps_star().is_infinite() {
        return no_lock(d, law, kernel);
    }
    let es = law.eps_star();
    let big_l = 1.0 + es;
    let r = law.lock_residue().unwrap_or(es.powi(3));
    d.section("Statement");
    d.para(
        r"As the axial stretch approaches the lock, $\lambda_z \to 1 + \varepsilon^\ast$, the lateral
stretch collapses, $\lambda_x \to 0$, and (eq:nuinf and MODEL.md §4)",
    );
    d.display(
        r"\nu \to \nu_\infty = \frac{1}{\varepsilon^\ast}, \qquad f_b \to 1 - \frac{2}{\pi}\arccos\frac{1}{1+\varepsilon^\ast},",
    );
    d.para(
        r"both independent of $\eta$. With the virial kernel $\lambda_x$ vanishes faster than any power
of $\delta = 1 + \varepsilon^\ast - \lambda_z$, $\ln\lambda_x = -C\delta^{-1/2} + D + o(1)$ (topic
`near-lock`); with the unit-direction kernel only like $\delta^{1/2}$ (step 4), which gives the same
limits, approached more slowly.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Uniaxial stretch with free sides; the law has a lock: the taut tension diverges as $e \to \varepsilon^\ast$, here with a double pole $T \sim R/(\varepsilon^\ast - e)^2$, $R = \varepsilon^{\ast 3}$ for the paper's law (eq:cell_T).",
        r"The buckled branch is linear, $T = \eta e$, with $\eta > 0$.",
        r"Limits are taken along the equilibrium path $\lambda_x(\lambda_z)$.",
    ]);

    d.section("Derivation");
    d.step(
        r"Every fiber must stay below its lock, $e < \varepsilon^\ast$; the fiber along the stretch
axis has $e = \lambda_z - 1$, so $\lambda_z < L \equiv 1 + \varepsilon^\ast$. Near $\alpha = 0$ the gap
to the lock is (with $\lambda_x \to 0$, up to $O(\lambda_x^2)$)",
        r"\varepsilon^\ast - e(\alpha) = \delta + \lambda_z(1 - \cos\alpha) \approx \delta + \frac{L\alpha^2}{2}, \qquad \delta = L - \lambda_z.",
    );
    d.step(
        r"In the lateral balance $I_{22} = I_{22}^{\rm taut} + I_{22}^{\rm buck} = 0$ (eq:zerosigmaxx,
reduced integrals of `docs/NUMERICS.md` §1) the taut part diverges: the double pole over a layer
of width $\sqrt{\delta}$ gives (topic `near-lock`, step 2)",
        r"I_{22}^{\rm taut} = \int_0^{\alpha_0}\frac{T(e)\sin^2\alpha}{\lvert m\rvert}\,d\alpha = K\delta^{-1/2} + O(1), \qquad K = \frac{R}{L}\,\frac{\pi}{4(L/2)^{3/2}}.",
    );
    d.step(
        r"The buckled part must cancel it, but with the virial kernel it grows only logarithmically
as $\lambda_x \to 0$ (the closed form of its integral in the limit $\lambda_x/\lambda_z \to 0$,
`docs/NUMERICS.md` §1), so $\ln(1/\lambda_x)$ must grow like $\delta^{-1/2}$: $\lambda_x$ vanishes
faster than any power of $\delta$,",
        r"I_{22}^{\rm buck} = \frac{\eta}{L}\ln\lambda_x + O(1) \quad\Longrightarrow\quad \ln\lambda_x = -\frac{LK}{\eta}\,\delta^{-1/2} + O(1) = -C\delta^{-1/2} + D, \qquad C = \frac{\pi R}{\sqrt2\,\eta\,L^{3/2}}.",
    );
    d.step(
        r"With the unit-direction kernel the buckled integrand is $\eta(\lvert m\rvert - 1)\sin^2\alpha/\lvert m\rvert^2$,
whose $1/\lvert m\rvert^2$ part integrates to $\pi/(2\lambda_z\lambda_x)$ across the layer of width
$\lambda_x/\lambda_z$ at $\alpha = \pi/2$, and the taut part is $K/L$; the balance is then a power law,
with relative corrections $O(\lambda_x\ln(1/\lambda_x))$ and $O(\delta^{1/2})$:",
        r"\frac{K}{L}\,\delta^{-1/2} \approx \frac{\eta\pi}{2L\lambda_x} \quad\Longrightarrow\quad \lambda_x \approx \frac{\eta L^{5/2}}{\sqrt2\,R}\,\delta^{1/2}.",
    );
    d.step(
        r"Either way $\lambda_x \to 0$, and the Poisson ratio (eq:poisson) tends to eq:nuinf; $\eta$ sets
only how fast $\lambda_x$ vanishes. At finite $\delta$ the remainder is exactly",
        r"\nu = \frac{1 - \lambda_x}{\lambda_z - 1} = \frac{1-\lambda_x}{\varepsilon^\ast - \delta} \to \frac{1}{\varepsilon^\ast}, \qquad \nu - \frac{1}{\varepsilon^\ast} = \frac{\delta - \varepsilon^\ast\lambda_x}{\varepsilon^\ast(\varepsilon^\ast - \delta)}.",
    );
    d.step(
        r"The crossover (eq:astar) tends to its $\lambda_x = 0$ value, $\cos\alpha_0 = 1/\lambda_z$,
computed as $\arctan\sqrt{\varepsilon^\ast(2+\varepsilon^\ast)}$:",
        r"\cos^2\alpha_0 = \frac{1 - \lambda_x^2}{\lambda_z^2 - \lambda_x^2} \to \frac{1}{L^2}, \qquad \alpha_0 \to \arccos\frac{1}{1+\varepsilon^\ast} = \arctan\sqrt{\varepsilon^\ast(2 + \varepsilon^\ast)}.",
    );
    d.step(
        r"Hence the buckled fraction (eq:buckledfrac). At finite $\delta$ and $\lambda_x$: with
$\lambda_x = 0$, $\alpha_0 = \arccos(1/\lambda_z)$ and $d\alpha_0/d\lambda_z = 1/(\lambda_z\sqrt{\lambda_z^2-1})$;
and to first order in $\lambda_x^2$, $\cos^2\alpha_0 = \lambda_z^{-2}[1 - \lambda_x^2(1 - \lambda_z^{-2})]$, which
moves $\alpha_0$ by $\lambda_x^2\sqrt{L^2-1}/(2L^2)$. Together",
        r"f_b \to 1 - \frac{2}{\pi}\arccos\frac{1}{1+\varepsilon^\ast}, \qquad f_b - f_b^{\rm lock} \approx \frac{2}{\pi}\,\frac{\delta}{L\sqrt{L^2 - 1}} - \frac{\lambda_x^2\sqrt{L^2-1}}{\pi L^2}.",
    );
    d.para(
        r"Physically (the paper's energy argument): taut fibers become far more expensive than buckled
ones, so the network shrinks the taut wedge as far as it can, to $2\arccos(1/(1+\varepsilon^\ast))$ at
$\lambda_x \to 0$.",
    );

    let c_lead = crate::asymptotic::near_lock::leading_coefficient(es, r, law.eta());
    d.section("Numbers at this law");
    let mut rows = vec![
        row(r"$L = 1 + \varepsilon^\ast$", "input", big_l),
        row(r"$R$ (double-pole residue)", "law", r),
        row(
            r"$\nu_\infty = 1/\varepsilon^\ast$",
            "eq:nuinf",
            nu_lock(es)?,
        ),
        row(r"$\alpha_0^{\rm lock}$", "step 6", alpha0_lock(es)?),
        row(r"$f_b^{\rm lock}$", "step 7", fb_lock(es)?),
        row(r"$C = \pi R/(\sqrt2\,\eta L^{3/2})$", "step 3", c_lead),
    ];
    if kernel == Kernel::Unit {
        rows.push(row(
            r"$\eta L^{5/2}/(\sqrt2 R)$ (unit kernel)",
            "step 4",
            law.eta() * big_l.powf(2.5) / (SQRT_2 * r),
        ));
    }
    d.table(&NUM_HEAD, &rows);

    cross_check(d, |d| {
        d.para(&format!(
            "The limits against the uniaxial solver at the reduced stretches $X = 1 - 10^{{-4}}$ and \
             $X = 1 - 10^{{-6}}$ ($\\delta = \\varepsilon^\\ast(1 - X)$). The differences should be \
             what steps 5 and 7 predict from the finite $\\delta$ and the asymptotic $\\lambda_x$ \
             {}: the expected column gives that prediction (error $O(\\delta^2)$ {}).",
            if kernel == Kernel::Unit {
                "of step 4, which is itself checked in the rows $\\lambda_x$"
            } else {
                "of step 3, which is so small that it drops out (the prediction takes $\\lambda_x = 0$)"
            },
            if kernel == Kernel::Unit {
                "plus the relative error of step 4's $\\lambda_x$"
            } else {
                "in $f_b$; the remainder of $\\nu$ is then exact"
            }
        ));
        let mut rows = Vec::new();
        let mut lx_rows = Vec::new();
        for gap in [opaque(1e-4), opaque(1e-6)] {
            let x = 1.0 - gap;
            let p = solve_uniaxial(law, kernel, Stretch::Reduced(x))?;
            let delta = es - p.strain;
            let lx = p.lambda_x;
            // The asymptotic lateral stretch: exp(-C delta^(-1/2) + D) (virial; negligible) or the
            // power law of step 4 (unit kernel).
            let lx_law = match kernel {
                Kernel::Virial => 0.0,
                Kernel::Unit => law.eta() * big_l.powf(2.5) * delta.sqrt() / (SQRT_2 * r),
            };
            let pred_nu = (delta - es * lx_law) / (es * (es - delta));
            let root = (big_l * big_l - 1.0).sqrt();
            let pred_fb =
                FRAC_2_PI * delta / (big_l * root) - lx_law * lx_law * root / (PI * big_l * big_l);
            let tag = format!("$X = 1 - {}$", tex_num(gap));
            let mut c = check(
                &format!(r"$\nu$ vs $1/\varepsilon^\ast$, {tag}"),
                1.0 / es,
                p.nu,
                "",
            );
            c[4] = format!("step 5: {}", val(pred_nu));
            rows.push(c);
            let mut c = check(
                &format!(r"$f_b$ vs $f_b^{{\rm lock}}$, {tag}"),
                fb_lock(es)?,
                p.fb,
                "",
            );
            c[4] = format!("step 7: {}", val(pred_fb));
            rows.push(c);
            lx_rows.push(vec![
                tag.clone(),
                val(delta),
                val(p.ln_lambda_x),
                val(-c_lead / delta.sqrt()),
                val(lx),
            ]);
            if kernel == Kernel::Unit {
                let mut c = check(&format!(r"$\lambda_x$ vs step 4, {tag}"), lx_law, lx, "");
                c[4] = format!(
                    "relative {}, $O(\\lambda_x\\ln(1/\\lambda_x))$",
                    val(lx / lx_law - 1.0)
                );
                rows.push(c);
            }
        }
        d.table(&CHECK_HEAD, &rows);
        if kernel == Kernel::Unit {
            return Ok(());
        }
        d.para(
            r"The collapse itself: the solver's $\ln\lambda_x$ beside the leading $-C\delta^{-1/2}$ of
step 3 (with the constant $D$ in topic `near-lock`).",
        );
        d.table(
            &[
                "point",
                r"$\delta$",
                r"$\ln\lambda_x$ (solver)",
                r"$-C\delta^{-1/2}$",
                r"$\lambda_x$",
            ],
            &lx_rows,
        );
        if let Ok(nl) = near_lock(law) {
            d.para(&format!(
                "With the constant, $D = {}$ (topic `near-lock`).",
                num(nl.d)
            ));
        }
        Ok(())
    })
}

/// `eps* = inf`: no lock, so the limits do not exist.
fn no_lock(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    d.section("Statement");
    d.para(
        r"**Not applicable to this law.** With $\varepsilon^\ast = \infty$ there is no lock, so the
limits $\nu \to 1/\varepsilon^\ast$ and $f_b \to 1 - (2/\pi)\arccos(1/(1+\varepsilon^\ast))$ of
eq:nuinf do not exist: there is no stretch $\lambda_z \to 1 + \varepsilon^\ast$ to take them at.",
    );
    d.section("Assumptions");
    d.bullets(&[
        r"The taut tension $T = e$ is finite at every strain; every $\lambda_z > 1$ is admissible.",
    ]);
    d.section("Derivation");
    d.step(
        r"The lock limits rest on the divergence of the taut integral as $\delta = 1 + \varepsilon^\ast - \lambda_z \to 0$
(topic `lock` with a finite $\varepsilon^\ast$). Here the taut integral is finite at every finite
stretch, so nothing forces $\lambda_x \to 0$ at a finite $\lambda_z$:",
        r"I_{22}^{\rm taut}(\lambda_z, \lambda_x) < \infty \quad\text{for all } \lambda_z < \infty.",
    );
    d.step(
        r"The formal values $1/\varepsilon^\ast \to 0$ and $1 - (2/\pi)\arccos 0 = 0$ only restate
what holds as $\lambda_z \to \infty$ for any law: $0 < \lambda_x$ bounds $\nu$, and $\cos^2\alpha_0 \to 0$:",
        r"\nu = \frac{1 - \lambda_x}{\lambda_z - 1} < \frac{1}{\lambda_z - 1} \to 0, \qquad \cos^2\alpha_0 = \frac{1-\lambda_x^2}{\lambda_z^2 - \lambda_x^2} < \frac{1}{\lambda_z^2 - \lambda_x^2} \to 0.",
    );
    cross_check(d, |d| {
        let msg = match nu_lock(law.eps_star()) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        };
        d.para(&format!(
            "No closed form to check: `analytic::lock::nu_lock` refuses this law (\"{msg}\"). The \
             uniaxial solver at large strains shows $\\nu$ and $f_b$ approaching 0 with $\\lambda_x$ \
             positive (step 2):"
        ));
        let mut rows = Vec::new();
        for e in [opaque(1.0), opaque(10.0)] {
            let p = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
            rows.push(vec![
                val(e),
                val(p.lambda_x),
                val(p.nu),
                val(1.0 / e),
                val(p.fb),
            ]);
        }
        d.table(
            &[
                r"$\lambda_z - 1$",
                r"$\lambda_x$",
                r"$\nu$",
                r"bound $1/(\lambda_z - 1)$",
                r"$f_b$",
            ],
            &rows,
        );
        Ok(())
    })
}
