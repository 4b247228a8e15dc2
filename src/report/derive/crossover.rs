//! Topic `crossover`: eq:astar, eq:buckledfrac, and the cancellation-free `tan^2 a0 = E1/(-E2)`.

use super::doc::{
    CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, num, opaque, quad, row, sample_point,
};
use crate::analytic::{lock, small_strain};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{buckled_fraction, crossover_angle, deformed_angle, orientation_density};
use crate::law::PaperLaw;
use std::f64::consts::FRAC_PI_2;

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    d.section("Statement");
    d.para(
        r"For $F = \mathrm{diag}(\lambda_1, \lambda_2)$ with $\lambda_1 > 1 > \lambda_2$, the fibers
within $\lvert\alpha\rvert < \alpha_0$ of axis 1 are taut and the others buckled, where (eq:astar)",
    );
    d.display(
        r"\cos^2\alpha_0 = \frac{1 - \lambda_2^2}{\lambda_1^2 - \lambda_2^2} \quad\Longleftrightarrow\quad \tan^2\alpha_0 = \frac{E_1}{-E_2}, \qquad E_i = e_i(2 + e_i) = \lambda_i^2 - 1,",
    );
    d.para(r"and the buckled fraction is (eq:buckledfrac)");
    d.display(r"f_b = 1 - \frac{2\alpha_0}{\pi}.");
    d.para(
        r"The crossover exists only when one stretch is above 1 and the other below; otherwise every
fiber is taut ($f_b = 0$) or every fiber buckled ($f_b = 1$). The second form of $\alpha_0$ keeps
all its digits at small strain, where the printed one loses them to cancellation.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Affine deformation; fiber strain $e(\alpha) = \lvert m\rvert - 1$, $m = (\lambda_1\cos\alpha, \lambda_2\sin\alpha)$ (eq:ntilde, eq:law).",
        r"A fiber is taut for $e \ge 0$ and buckled for $e < 0$: the law's two branches meet at zero strain (eq:stiffness_2D).",
        r"Isotropic reference distribution $P(\alpha) = 1/\pi$.",
        r"Axis 1 carries the larger stretch, $\lambda_1 \ge \lambda_2$.",
    ]);

    d.section("Derivation");
    d.step(
        r"The fiber is unstrained where $\lvert m\rvert = 1$. Using $\cos^2 + \sin^2 = 1$ the
squared length minus one is a combination of the $E_i$ alone:",
        r"\lvert m\rvert^2 - 1 = \lambda_1^2\cos^2\alpha + \lambda_2^2\sin^2\alpha - 1 = E_1\cos^2\alpha + E_2\sin^2\alpha.",
    );
    d.step(
        r"This decreases monotonically from $E_1$ at $\alpha = 0$ to $E_2$ at $\alpha = \pi/2$, so
for $E_1 > 0 > E_2$ it has exactly one zero in $(0, \pi/2)$, and the fibers nearer axis 1 are taut:",
        r"\frac{d}{d\alpha}\left(\lvert m\rvert^2 - 1\right) = -(E_1 - E_2)\sin 2\alpha < 0, \qquad E_1\cos^2\alpha_0 + E_2\sin^2\alpha_0 = 0 \iff \tan^2\alpha_0 = \frac{E_1}{-E_2}.",
    );
    d.step(
        r"With $\cos^2\alpha_0 = 1/(1 + \tan^2\alpha_0)$ this is the printed eq:astar:",
        r"\cos^2\alpha_0 = \frac{-E_2}{E_1 - E_2} = \frac{1 - \lambda_2^2}{\lambda_1^2 - \lambda_2^2}.",
    );
    d.step(
        r"Numerically, $E_i = e_i(2 + e_i)$ formed from the strain has full relative precision
however small $e_i$ is, whereas $1 - \lambda_2^2$ and $\lambda_1^2 - \lambda_2^2$ formed from
stretches near 1 lose about $\log_{10}(1/\lvert e\rvert)$ digits. The library takes",
        r"\alpha_0 = \operatorname{atan2}\!\left(\sqrt{E_1}, \sqrt{-E_2}\right), \qquad e(\alpha) = \frac{E_1\cos^2\alpha + E_2\sin^2\alpha}{\lvert m\rvert + 1}.",
    );
    d.step(
        r"The reference distribution is uniform on $(-\pi/2, \pi/2]$ and the taut wedge is
$\lvert\alpha\rvert < \alpha_0$, so the buckled fraction is eq:buckledfrac. Fibers are conserved
(eq:Palphatilde), so the same fraction is found in the deformed distribution beyond the deformed
crossover angle $\tilde\alpha_0$:",
        r"f_b = \frac{\pi - 2\alpha_0}{\pi} = 2\int_{\tilde\alpha_0}^{\pi/2}\tilde P(\tilde\alpha)\,d\tilde\alpha, \qquad \tan\tilde\alpha_0 = \frac{\tan\alpha_0}{k}.",
    );
    d.step(
        r"Two limits of uniaxial stretch follow. At small stretch $e_2 = -\nu_c e_1$, so
$\tan^2\alpha_0 \to 1/\nu_c$ (topic `small-strain`); at the lock $\lambda_2 \to 0$ and
$\cos^2\alpha_0 \to 1/\lambda_1^2 \to 1/(1+\varepsilon^\ast)^2$ (topic `lock`):",
        r"f_b \to 1 - \frac{2}{\pi}\,\mathrm{arccot}\sqrt{\nu_c} \quad(\lambda_z \to 1), \qquad f_b \to 1 - \frac{2}{\pi}\arccos\frac{1}{1+\varepsilon^\ast} \quad(\lambda_z \to 1 + \varepsilon^\ast).",
    );

    let (p, desc) = sample_point(law, kernel)?;
    let (l1, l2) = (p.stretch, p.lambda_x);
    let e1 = p.strain;
    let e2 = p.ln_lambda_x.exp_m1();
    let big1 = e1 * (2.0 + e1);
    let big2 = (2.0 * p.ln_lambda_x).exp_m1();
    let a0 = crossover_angle(e1, e2);
    let fb = buckled_fraction(a0);
    d.section("Numbers at this law");
    d.para(&format!("The sample deformation is {desc}."));
    let mut rows = vec![
        row(r"$e_1 = \lambda_1 - 1$", "input", e1),
        row(
            r"$e_2 = \lambda_2 - 1$",
            r"uniaxial solver, $\mathrm{expm1}(\ln\lambda_2)$",
            e2,
        ),
        row(r"$E_1 = e_1(2 + e_1)$", "step 1", big1),
        row(
            r"$E_2 = \lambda_2^2 - 1$",
            r"$\mathrm{expm1}(2\ln\lambda_2)$",
            big2,
        ),
        row(r"$\alpha_0$", "step 4", a0),
        row(
            r"$\cos^2\alpha_0 = -E_2/(E_1 - E_2)$",
            "step 3",
            -big2 / (big1 - big2),
        ),
        row(r"$f_b = 1 - 2\alpha_0/\pi$", "eq:buckledfrac", fb),
        row(
            r"small-stretch $f_b = 1 - 2\alpha_{0c}/\pi$",
            "topic `small-strain`",
            small_strain::fb_small(law.eta())?,
        ),
    ];
    if law.eps_star().is_finite() {
        rows.push(row(
            r"lock $f_b = 1 - (2/\pi)\arccos(1/(1+\varepsilon^\ast))$",
            "topic `lock`",
            lock::fb_lock(law.eps_star())?,
        ));
    }
    d.table(&NUM_HEAD, &rows);

    cross_check(d, |d| {
        let (s, c) = a0.sin_cos();
        let m_direct = (l1 * l1 * c * c + l2 * l2 * s * s).sqrt();
        let m_e = (big1 * c * c + big2 * s * s) / (m_direct + 1.0);
        let printed = (1.0 - l2 * l2) / (l1 * l1 - l2 * l2);
        let eform = -big2 / (big1 - big2);
        // A tiny uniaxial strain: the printed form loses about 9 of its 16 digits.
        let nu = small_strain::nu_c(law.eta())?;
        let te1 = opaque(1e-9);
        let te2 = -nu * te1;
        let (t1, t2) = (1.0 + te1, 1.0 + te2);
        let (tb1, tb2) = (te1 * (2.0 + te1), te2 * (2.0 + te2));
        let t_eform = -tb2 / (tb1 - tb2);
        let t_printed = (1.0 - t2 * t2) / (t1 * t1 - t2 * t2);
        let k = p.k;
        let at0 = deformed_angle(a0, k);
        let fb_quad = 2.0 * quad(|t| orientation_density(t, k), at0, FRAC_PI_2, 4);
        d.para(&format!(
            "The last two rows use the tiny uniaxial strain $e_1 = 10^{{-9}}$, \
             $e_2 = -\\nu_c e_1$: the $E$ form is evaluated from these strains, the printed \
             eq:astar from the stretches they give as doubles, $\\lambda_1 = {}$, \
             $\\lambda_2 = {}$, and loses about nine digits. The deformed crossover angle of the sample is \
             $\\tilde\\alpha_0 = {}$.",
            num(t1),
            num(t2),
            num(at0)
        ));
        d.table(
            &CHECK_HEAD,
            &[
                check(
                    r"$\lvert m(\alpha_0)\rvert$ from the stretches",
                    1.0,
                    m_direct,
                    "rounding, ~1e-16",
                ),
                check(r"$e(\alpha_0)$ in the $E$ form", 0.0, m_e, "rounding"),
                check(
                    r"$f_b$: quadrature of $2\int_{\tilde\alpha_0}^{\pi/2}\tilde P$",
                    fb,
                    fb_quad,
                    "rounding",
                ),
                check(r"$f_b$ of the solver", fb, p.fb, "rounding"),
                check(r"$\alpha_0$ of the solver", a0, p.alpha0, "rounding"),
                check(
                    r"sample: printed $\cos^2\alpha_0$ vs $E$ form",
                    eform,
                    printed,
                    "rounding",
                ),
                check(
                    r"$e_1 = 10^{-9}$: printed $\cos^2\alpha_0$ vs $E$ form",
                    t_eform,
                    t_printed,
                    r"relative $\sim 10^{-16}/\lvert E_2\rvert$ (cancellation)",
                ),
                check(
                    r"$e_1 = 10^{-9}$: $\tan^2\alpha_0$ vs $1/\nu_c$",
                    1.0 / nu,
                    tb1 / (-tb2),
                    r"$O(e_1)$",
                ),
            ],
        );
        Ok(())
    })
}
