//! Property tests over the whole accepted input range (issue 9): random laws (eta from 1e-300 to 1,
//! eps* from 1e-300 to 1e300 or none), both kernels, stretches from 1e-300 above one to the lock or
//! to the largest accepted strain. Every call must either answer or refuse with a typed error,
//! never panic; an answer has no NaN, every `null` of its JSON has its logarithm beside it, and its
//! outputs agree with each other: `nu = (1 - lx)/(lz - 1)`, `S = (k-1)/(k+1)`, and a cell's fields
//! meet its boundary values.

use fibernet::{
    CellLoad, CellOptions, FiberError, Kernel, Law, Model, Outer, PaperLaw, Stretch, UniaxialPoint,
};
mod common;
use proptest::prelude::*;

/// A number `10^x`.
fn pow10(x: f64) -> f64 {
    10f64.powf(x)
}

fn law_strategy() -> impl Strategy<Value = (f64, f64, bool)> {
    (
        -300.0f64..0.0,
        prop_oneof![(-300.0f64..300.0).prop_map(pow10), Just(f64::INFINITY)],
        any::<bool>(),
    )
        .prop_map(|(le, es, unit)| (pow10(le).min(1.0), es, unit))
}

fn model(eta: f64, es: f64, unit: bool) -> Model {
    let kernel = if unit { Kernel::Unit } else { Kernel::Virial };
    Model::new(Law::Paper(PaperLaw::new(eta, es).unwrap()))
        .unwrap()
        .with_kernel(kernel)
}

/// The refusals a caller may legitimately get at the edges of the range (each carries its
/// reason); a NaN (`NotANumber`) is not among them.
fn acceptable(e: &FiberError) -> bool {
    !matches!(e, FiberError::NotANumber { .. })
}

fn nulls_have_logs(v: &serde_json::Value) -> Result<(), String> {
    let m = v.as_object().unwrap();
    for (k, x) in m {
        if x.is_null() && k != "reduced" && k != "n" && k != "amplitude" {
            let ln = format!("ln_{k}");
            match m.get(&ln) {
                Some(l) if l.is_number() => {}
                _ => return Err(format!("{k} is null without a finite {ln}: {v}")),
            }
        }
    }
    Ok(())
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

fn check_point(p: &UniaxialPoint) -> Result<(), String> {
    // serde_json writes a NaN as null, so NaN is looked for in the fields themselves (below).
    let v = serde_json::to_value(p).unwrap();
    nulls_have_logs(&v)?;
    let fields = [
        p.stretch,
        p.strain,
        p.ln_lambda_x,
        p.ln_k,
        p.nu,
        p.s,
        p.ln_rho,
        p.fb,
        p.alpha0,
        p.ln_sigma_zz,
        p.ln_e_zz,
        p.ln_e_tangent,
    ];
    if fields.iter().any(|f| f.is_nan()) {
        return Err(format!("a NaN in {v}"));
    }
    // nu = (1 - lx)/(lz - 1) = -expm1(ln lx)/strain, with the strain carried exactly.
    let nu = -p.ln_lambda_x.exp_m1() / p.strain;
    if p.strain > 1e-290 && rel(nu, p.nu) > 1e-11 {
        return Err(format!("nu {} but (1 - lx)/(lz - 1) = {nu}", p.nu));
    }
    // S = (k - 1)/(k + 1) = tanh(ln k / 2).
    let s = (0.5 * p.ln_k).tanh();
    if rel(s, p.s) > 1e-12 && (s - p.s).abs() > 1e-300 {
        return Err(format!("S {} but tanh(ln k/2) = {s}", p.s));
    }
    // ln k = ln lz - ln lx.
    if rel(p.ln_k, p.strain.ln_1p() - p.ln_lambda_x) > 1e-12 {
        return Err(format!("ln k {} is not ln lz - ln lx", p.ln_k));
    }
    if !(0.0..=1.0).contains(&p.fb) || !(0.0..=1.0).contains(&p.s) {
        return Err(format!("fb {} or S {} outside [0, 1]", p.fb, p.s));
    }
    Ok(())
}

proptest! {
    #![proptest_config(common::proptest_config(300))]

    #[test]
    fn uniaxial_points_anywhere_answer_consistently_or_refuse(
        (eta, es, unit) in law_strategy(),
        lx in -300.0f64..0.0,
        near_lock in any::<bool>(),
        strain_exp in -300.0f64..15.0,
    ) {
        let m = model(eta, es, unit);
        let input = if es.is_finite() {
            let x = pow10(lx);
            Stretch::Reduced(if near_lock { (1.0 - x).min(1.0 - 1e-16) } else { x })
        } else {
            Stretch::Strain(pow10(strain_exp))
        };
        match m.uniaxial(input) {
            Ok(p) => prop_assert!(check_point(&p).is_ok(), "{:?} at eta {eta:e} eps* {es:e} unit {unit}: {}", input, check_point(&p).unwrap_err()),
            Err(e) => prop_assert!(acceptable(&e), "{e} at eta {eta:e} eps* {es:e}, {input:?}"),
        }
    }
}

proptest! {
    #![proptest_config(common::proptest_config(40))]

    #[test]
    fn cell_fields_meet_the_boundary_values(
        (eta, es, unit) in law_strategy(),
        lu in -300.0f64..-0.5,
        traction in any::<bool>(),
        disc in any::<bool>(),
    ) {
        let m = model(eta, es, unit);
        let size = pow10(lu);
        let load = if traction { CellLoad::Traction(size) } else { CellLoad::Contraction(size) };
        let outer = if disc { Outer::Fixed(55.0) } else { Outer::Infinite };
        let opts = CellOptions { points: 3, r_max: 10.0, ..CellOptions::default() };
        match m.cell(load, outer, &opts) {
            Ok(c) => {
                let f = &c.fields;
                prop_assert_eq!(f.r[0], 1.0);
                prop_assert!(rel(f.u[0], -c.contraction) < 1e-9, "u(1) {} vs contraction {}", f.u[0], c.contraction);
                prop_assert!(rel(f.sigma_rr[0], c.traction) < 1e-9, "sigma_rr(1) {} vs traction {}", f.sigma_rr[0], c.traction);
                prop_assert!(rel(f.s[0], c.s_c()) < 1e-9, "S(1) {} vs S_c {}", f.s[0], c.s_c());
                for x in f.u.iter().chain(&f.s).chain(&f.sigma_rr).chain(&f.fb) {
                    prop_assert!(!x.is_nan());
                }
                match load {
                    CellLoad::Contraction(u) => prop_assert_eq!(c.contraction, u),
                    CellLoad::Traction(t) => prop_assert!(rel(c.traction, t) < 1e-12),
                }
            }
            Err(e) => prop_assert!(acceptable(&e), "{e} at eta {eta:e} eps* {es:e}, {load:?} {outer:?}"),
        }
    }
}
