//! Topic `orientation`: eq:alphatilde, eq:Palphatilde, eq:Palpha, eq:Q2D, eq:StoQ, eq:S2D, app:order.

use super::doc::{CHECK_HEAD, Doc, NUM_HEAD, check, cross_check, opaque, quad, row, sample_point};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{deformed_angle, order_parameter, orientation_density, orientation_tensor};
use crate::law::PaperLaw;
use std::f64::consts::{FRAC_1_PI, FRAC_2_PI, FRAC_PI_2};

pub(crate) fn render(d: &mut Doc, law: &PaperLaw, kernel: Kernel) -> Result<(), FiberError> {
    d.section("Statement");
    d.para(
        r"For a diagonal deformation $F = \mathrm{diag}(\lambda_1, \lambda_2)$, with axis 1 the
stretch axis ($z$ in uniaxial stretch, the radial direction for the cell) and $k = \lambda_1/\lambda_2$
the anisotropy (eq:k_def), a fiber at the reference angle $\alpha$ from axis 1 points after the
deformation at the angle $\tilde\alpha$ with $\tan\tilde\alpha = \tan\alpha/k$ (eq:alphatilde). The
deformed orientation density is (eq:Palpha)",
    );
    d.display(
        r"\tilde P(\tilde\alpha) = \frac{1}{\pi}\,\frac{k}{\cos^2\tilde\alpha + k^2\sin^2\tilde\alpha}, \qquad \tilde\alpha \in (-\pi/2, \pi/2],",
    );
    d.para(
        r"and the nematic tensor and scalar order parameter are (eq:Q2D, eq:StoQ, eq:S2D, app:order)",
    );
    d.display(
        r"Q = \frac{1}{2}\,\frac{k-1}{k+1}\,\mathrm{diag}(1, -1), \qquad S = \frac{k-1}{k+1} = \tanh\frac{\ln k}{2}.",
    );
    d.para(
        r"The paper prints $Q$ in the $(x, z)$ order, $\mathrm{diag}(-1, 1)$; here axis 1 ($z$) comes
first.",
    );

    d.section("Assumptions");
    d.bullets(&[
        r"Affine deformation: every fiber direction $\hat n$ maps to $m = F\hat n$.",
        r"Isotropic reference state: $P(\alpha) = 1/\pi$ on $(-\pi/2, \pi/2]$.",
        r"Fibers are conserved (eq:Palphatilde).",
        r"$F$ is diagonal in the frame of axis 1 (uniaxial stretch; the cell in polar coordinates).",
        r"No fiber law enters: this topic is pure kinematics. The law and the kernel only select the sample deformation of the cross-check.",
    ]);

    d.section("Derivation");
    d.step(
        r"The reference direction $\hat n = (\cos\alpha, \sin\alpha)$ maps to
$m = (\lambda_1\cos\alpha, \lambda_2\sin\alpha)$, whose angle from axis 1 is (eq:alphatilde)",
        r"\tan\tilde\alpha = \frac{\lambda_2\sin\alpha}{\lambda_1\cos\alpha} = \frac{\tan\alpha}{k}.",
    );
    d.step(
        r"No fiber is created or lost, so the fibers in $d\alpha$ are those in its image
$d\tilde\alpha$ (eq:Palphatilde):",
        r"\tilde P(\tilde\alpha)\,d\tilde\alpha = P(\alpha)\,d\alpha = \frac{d\alpha}{\pi}.",
    );
    d.step(
        r"Inverting step 1, $\alpha = \arctan(k\tan\tilde\alpha)$, and differentiating gives the
Jacobian, which with step 2 is eq:Palpha:",
        r"\frac{d\alpha}{d\tilde\alpha} = \frac{k\sec^2\tilde\alpha}{1 + k^2\tan^2\tilde\alpha} = \frac{k}{\cos^2\tilde\alpha + k^2\sin^2\tilde\alpha}.",
    );
    d.step(
        r"$\tilde P$ is normalized, since $\alpha$ runs over $(-\pi/2, \pi/2]$ exactly once as
$\tilde\alpha$ does; it peaks at $\tilde\alpha = 0$ and is smallest at $\tilde\alpha = \pm\pi/2$ for $k > 1$:",
        r"\int_{-\pi/2}^{\pi/2}\tilde P\,d\tilde\alpha = \frac{1}{\pi}\Big[\arctan(k\tan\tilde\alpha)\Big]_{-\pi/2}^{\pi/2} = 1, \qquad \tilde P(0) = \frac{k}{\pi}, \quad \tilde P(\pm\pi/2) = \frac{1}{\pi k}.",
    );
    d.step(
        r"The orientation tensor averages the unit deformed direction $m/\lvert m\rvert$ over
$\tilde P$; by step 2 this is an average over the reference angle with weight $1/\pi$. The
off-diagonal part is odd in $\alpha$ and vanishes (app:order):",
        r"A_{ij} = \langle \hat m_i \hat m_j\rangle = \frac{1}{\pi}\int_{-\pi/2}^{\pi/2}\frac{m_i m_j}{\lvert m\rvert^2}\,d\alpha, \qquad A_{12} = 0.",
    );
    d.step(
        r"With $t = \tan\alpha$ ($d\alpha = dt/(1+t^2)$, $\lvert m\rvert^2 = \lambda_2^2\cos^2\alpha\,(k^2 + t^2)$)
and the partial fractions $[(t^2+k^2)(t^2+1)]^{-1} = (k^2-1)^{-1}[(t^2+1)^{-1} - (t^2+k^2)^{-1}]$, $\int_0^\infty dt/(t^2+c^2) = \pi/2c$:",
        r"I_c = \int_0^{\pi/2}\frac{\cos^2\alpha}{\lvert m\rvert^2}\,d\alpha = \frac{1}{\lambda_2^2}\int_0^\infty\frac{dt}{(t^2+k^2)(t^2+1)} = \frac{\pi}{2\lambda_1(\lambda_1+\lambda_2)}.",
    );
    d.step(
        r"Hence, with $A_{11} + A_{22} = 1$,",
        r"A_{11} = \frac{2\lambda_1^2}{\pi}I_c = \frac{\lambda_1}{\lambda_1 + \lambda_2} = \frac{k}{k+1}, \qquad A_{22} = \frac{1}{k+1}.",
    );
    d.step(
        r"Subtracting the isotropic part gives eq:Q2D; comparing with $Q = S(\hat e_1\hat e_1 - I/2)$
(eq:StoQ, director along axis 1) gives eq:S2D. Since $\hat m_1 = \cos\tilde\alpha$, $S$ is also the
mean of $\cos 2\tilde\alpha$; the library evaluates it as $\tanh(\ln k/2)$, exact where $k$ overflows:",
        r"Q_{11} = A_{11} - \tfrac12 = \frac{1}{2}\frac{k-1}{k+1}, \qquad S = \frac{k-1}{k+1} = \langle\cos 2\tilde\alpha\rangle.",
    );

    let (p, desc) = sample_point(law, kernel)?;
    let (l1, l2, k) = (p.stretch, p.lambda_x, p.k);
    d.section("Numbers at this law");
    d.para(&format!(
        "The sample deformation is {desc}: $\\lambda_1 = \\lambda_z$, $\\lambda_2 = \\lambda_x$."
    ));
    let a = orientation_tensor(l1, l2);
    d.table(
        &NUM_HEAD,
        &[
            row(r"$\lambda_1 = \lambda_z$", "input", l1),
            row(r"$\lambda_2 = \lambda_x$", "uniaxial solver", l2),
            row(r"$k = \lambda_1/\lambda_2$", "eq:k_def", k),
            row(r"$\ln k$", "uniaxial solver", p.ln_k),
            row(
                r"$\tilde P(0) = k/\pi$",
                "eq:Palpha",
                orientation_density(0.0, k),
            ),
            row(
                r"$\tilde P(\pi/2) = 1/(\pi k)$",
                "eq:Palpha",
                orientation_density(FRAC_PI_2, k),
            ),
            row(
                r"$A_{11} = \lambda_1/(\lambda_1+\lambda_2)$",
                "app:order",
                a[0][0],
            ),
            row(r"$Q_{11} = S/2$", "eq:Q2D", a[0][0] - 0.5),
            row(r"$S = (k-1)/(k+1)$", "eq:S2D", order_parameter(k)),
        ],
    );

    cross_check(d, |d| {
        d.para(
            r"The closed forms against Gauss–Legendre quadrature (4 panels of 64 nodes on
$[0, \pi/2]$, doubled by symmetry) of the density $\tilde P$ over the *deformed* angle, and of the
orientation integral over the *reference* angle. $\tilde P$ is analytic in a strip of half-width
$\mathrm{artanh}(1/k)$ about the real axis, so the quadrature is converged to rounding.",
        );
        let pk = |t: f64| orientation_density(t, k);
        let norm = 2.0 * quad(pk, 0.0, FRAC_PI_2, 4);
        let cos2 = 2.0 * quad(|t| t.cos().powi(2) * pk(t), 0.0, FRAC_PI_2, 4);
        let cos2t = 2.0 * quad(|t| (2.0 * t).cos() * pk(t), 0.0, FRAC_PI_2, 4);
        let a11_ref = FRAC_2_PI
            * quad(
                |al: f64| {
                    let (s, c) = al.sin_cos();
                    let m2 = l1 * l1 * c * c + l2 * l2 * s * s;
                    l1 * l1 * c * c / m2
                },
                0.0,
                FRAC_PI_2,
                4,
            );
        let a1 = opaque(0.5);
        let at1 = deformed_angle(a1, k);
        let frac = quad(pk, 0.0, at1, 4);
        let s_closed = order_parameter(k);
        d.table(
            &CHECK_HEAD,
            &[
                check(
                    r"$\int\tilde P\,d\tilde\alpha$",
                    1.0,
                    norm,
                    "rounding, ~1e-16",
                ),
                check(
                    r"$\langle\cos^2\tilde\alpha\rangle = k/(k+1)$",
                    k / (k + 1.0),
                    cos2,
                    "rounding",
                ),
                check(
                    r"$\langle\cos 2\tilde\alpha\rangle = S$",
                    s_closed,
                    cos2t,
                    "rounding",
                ),
                check(
                    r"$A_{11}$ by $\frac{2}{\pi}\int_0^{\pi/2}\lambda_1^2\cos^2\alpha/\lvert m\rvert^2\,d\alpha$",
                    a[0][0],
                    a11_ref,
                    "rounding",
                ),
                check(
                    r"fibers in $[0, \tilde\alpha(0.5)]$: $\int\tilde P = 0.5/\pi$ (eq:Palphatilde)",
                    a1 * FRAC_1_PI,
                    frac,
                    "rounding",
                ),
                check(
                    r"$S$ of the solver, $\tanh(\ln k/2)$",
                    s_closed,
                    p.s,
                    "rounding",
                ),
            ],
        );
        d.para(&format!(
            "The deformed angle of the reference angle 0.5 is $\\tilde\\alpha = {}$; the fraction of \
             fibers between it and 0 is the same before and after the deformation (step 2).",
            super::doc::num(at1)
        ));
        Ok(())
    })
}
