//! Topic `eta-laws`: the `eta -> 0` and `eta -> 1` laws of `nu_c`, `E0_zz` and `n` (NUMERICS §6),
//! with the rates at which the numerics approach them.

use super::Eval;
use super::doc::{Check, Values, num, opaque, rate, tex_num};
use crate::analytic::eta_laws as el;
use crate::analytic::{far_field, small_strain};
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;

type Exact = fn(f64) -> Result<f64, FiberError>;
type Approx = fn(f64) -> f64;

/// One law against its Newton solution at two points: the remainders (within `10 x^power`) and
/// the observed power of the remainder (within 0.05 of `power`).
fn family(
    checks: &mut Vec<Check>,
    name: &str,
    exact: Exact,
    law: Approx,
    etas: [f64; 2],
    near_one: bool,
    power: f64,
) -> Result<(), FiberError> {
    let x = |e: f64| if near_one { 1.0 - e } else { e };
    let mut d = [0.0; 2];
    for (i, &e) in etas.iter().enumerate() {
        let want = exact(e)?;
        d[i] = want - law(e);
        checks.push(Check::abs(
            &format!(r"{name}, $\eta = {}$", tex_num(e)),
            law(e),
            want,
            10.0 * x(e).powf(power),
            &format!(
                r"$O({}^{{{}}})$",
                if near_one { r"(1-\eta)" } else { r"\eta" },
                num(power)
            ),
        ));
    }
    checks.push(Check::abs(
        &format!(r"{name}: observed power of the remainder"),
        power,
        rate(x(etas[0]), d[0], x(etas[1]), d[1]),
        0.05,
        "the next term",
    ));
    Ok(())
}

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let _ = kernel; // small-strain laws: the same for both kernels
    let eta = law.eta();
    let nu = small_strain::nu_c(eta)?;
    let n = far_field::exponent(eta)?;
    let e0 = small_strain::e0_zz(eta)?;
    let ratio_spec = opaque(0.8f64).powf(0.4);
    let mut v = Values::default();
    v.num("nu_c", nu)
        .num("a_star", el::a_star(eta))
        .num("nu_lead", el::nu_c_small_eta_leading(eta))
        .num("nu_small", el::nu_c_small_eta(eta))
        .num("nu_one", el::nu_c_near_one(eta))
        .num("n_val", n)
        .num("b_star2", el::b_star2(eta))
        .num("n_small", el::n_small_eta(eta))
        .num("n_spec", el::n_small_eta_spec_form(eta))
        .num("n_one", el::n_near_one(eta))
        .num("e0_zz", e0)
        .num("e0_lead", el::e0_zz_small_eta_leading(eta))
        .num("e0_small", el::e0_zz_small_eta(eta))
        .num("e0_one", el::e0_zz_near_one(eta))
        .tex("ratio_spec", ratio_spec);

    let small = [opaque(1e-8), opaque(1e-6)];
    let near = [opaque(0.9), opaque(0.99)];
    let nu_f: Exact = small_strain::nu_c;
    let n_f: Exact = far_field::exponent;
    let e0_f: Exact = small_strain::e0_zz;
    let mut checks = Vec::new();
    let c = &mut checks;
    family(
        c,
        r"$\nu_c$ vs $a_\ast^{-2} - 8/21$",
        nu_f,
        el::nu_c_small_eta,
        small,
        false,
        0.4,
    )?;
    family(
        c,
        r"$n$ vs $b_\ast^2$",
        n_f,
        el::n_small_eta_leading,
        small,
        false,
        0.8,
    )?;
    family(
        c,
        r"$n$ vs $b_\ast^2(1 + 2b_\ast^2/7)$",
        n_f,
        el::n_small_eta,
        small,
        false,
        1.2,
    )?;
    family(
        c,
        r"$E^0_{zz}$ vs $4a_\ast/(3\pi)$",
        e0_f,
        el::e0_zz_small_eta_leading,
        small,
        false,
        0.6,
    )?;
    family(
        c,
        r"$E^0_{zz}$ vs $(4a_\ast/(3\pi))(1 - 10a_\ast^2/21)$",
        e0_f,
        el::e0_zz_small_eta,
        small,
        false,
        1.0,
    )?;
    family(
        c,
        r"$\nu_c$ vs near-one law",
        nu_f,
        el::nu_c_near_one,
        near,
        true,
        2.0,
    )?;
    family(
        c,
        r"$E^0_{zz}$ vs near-one law",
        e0_f,
        el::e0_zz_near_one,
        near,
        true,
        2.0,
    )?;
    family(
        c,
        r"$n$ vs near-one law",
        n_f,
        el::n_near_one,
        near,
        true,
        2.0,
    )?;
    let e = small[0];
    let a2 = el::a_star(e).powi(2);
    let b2 = el::b_star2(e);
    checks.extend([
        Check::abs(
            &format!(
                r"$a_\ast^{{-2}} - \nu_c$ at $\eta = {}$ vs $8/21$",
                tex_num(e)
            ),
            8.0 / 21.0,
            el::nu_c_small_eta_leading(e) - small_strain::nu_c(e)?,
            10.0 * a2,
            r"$O(a_\ast^2)$",
        ),
        Check::abs(
            r"$(3\pi\eta/16)^{2/5}/n$ vs $(4/5)^{2/5}$",
            ratio_spec,
            el::n_small_eta_spec_form(e) / far_field::exponent(e)?,
            10.0 * b2,
            r"$O(b_\ast^2)$",
        ),
        Check::abs(
            r"$b_\ast^2/n$ vs 1",
            1.0,
            el::n_small_eta_leading(e) / far_field::exponent(e)?,
            10.0 * b2,
            r"$O(b_\ast^2)$",
        ),
        Check::abs(
            r"$(E^0_{zz}/(4a_\ast/3\pi) - 1)/a_\ast^2$ vs $-10/21$",
            -10.0 / 21.0,
            (small_strain::e0_zz(e)? / el::e0_zz_small_eta_leading(e) - 1.0) / a2,
            10.0 * a2,
            r"$O(a_\ast^2)$",
        ),
    ]);
    Ok(Eval { values: v, checks })
}
