//! Topic `orientation`: eq:alphatilde, eq:Palphatilde, eq:Palpha, eq:Q2D, eq:StoQ, eq:S2D, app:order.

use super::Eval;
use super::doc::{Check, Values, opaque, quad, quad_tan, sample_point};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::kinematics::{deformed_angle, order_parameter, orientation_density, orientation_tensor};
use crate::law::PaperLaw;
use std::f64::consts::{FRAC_1_PI, FRAC_2_PI, FRAC_PI_2};

/// Rounding of a quadrature of some hundred terms.
const ROUNDING: f64 = 1e-12;

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let p = sample_point(law, kernel)?;
    let (l1, l2, k) = (p.stretch, p.lambda_x, p.k);
    let a = orientation_tensor(l1, l2);
    let a1 = opaque(0.5);
    let at1 = deformed_angle(a1, k);
    let s_closed = order_parameter(k);
    let mut v = Values::default();
    v.num("lambda1", l1)
        .num("lambda2", l2)
        .num("k_val", k)
        .num("ln_k", p.ln_k)
        .num("p_zero", orientation_density(0.0, k))
        .num("p_half", orientation_density(FRAC_PI_2, k))
        .num("a_11", a[0][0])
        .num("q_11", a[0][0] - 0.5)
        .num("s_val", s_closed)
        .num("at_half", at1);

    // Over the deformed angle: the layer at 0 has width 1/k, at u = -ln k.
    let lk = [-p.ln_k.abs(), p.ln_k.abs()];
    let deformed = |g: &dyn Fn(f64, f64) -> f64| {
        2.0 * quad_tan(|s, c| g(s, c) * orientation_density(s.atan2(c), k), &lk)
    };
    let norm = deformed(&|_, _| 1.0);
    let cos2 = deformed(&|_, c| c * c);
    let sin2 = deformed(&|s, _| s * s);
    let cos2t = deformed(&|s, c| (c - s) * (c + s));
    let a11_ref = FRAC_2_PI
        * quad_tan(
            |s, c| {
                let m2 = l1 * l1 * c * c + l2 * l2 * s * s;
                l1 * l1 * c * c / m2
            },
            &lk,
        );
    let frac = quad(|t| orientation_density(t, k), 0.0, at1, 8);
    let checks = vec![
        Check::rel(
            r"$\int\tilde P\,d\tilde\alpha = 1$",
            1.0,
            norm,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$\langle\cos^2\tilde\alpha\rangle = k/(k+1)$",
            k / (k + 1.0),
            cos2,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$\langle\sin^2\tilde\alpha\rangle = 1/(k+1) = (1-S)/2$",
            1.0 / (k + 1.0),
            sin2,
            ROUNDING,
            "rounding",
        ),
        Check::abs(
            r"$\langle\cos 2\tilde\alpha\rangle = S$",
            s_closed,
            cos2t,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"$A_{11}$ by $\frac{2}{\pi}\int_0^{\pi/2}\lambda_1^2\cos^2\alpha/\lvert m\rvert^2\,d\alpha$",
            a[0][0],
            a11_ref,
            ROUNDING,
            "rounding",
        ),
        Check::rel(
            r"fibers in $[0, \tilde\alpha(0.5)]$: $\int\tilde P = 0.5/\pi$",
            a1 * FRAC_1_PI,
            frac,
            ROUNDING,
            "rounding",
        ),
        Check::abs(
            r"$S$ of the solver, $\tanh(\ln k/2)$",
            s_closed,
            p.s,
            ROUNDING,
            "rounding",
        ),
    ];
    Ok(Eval { values: v, checks })
}
