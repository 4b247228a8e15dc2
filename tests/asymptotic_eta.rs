//! The eta -> 0 and eta -> 1 laws (MODEL.md §7, issue 3 item 3) against the Newton solutions, with
//! the rate of the next term. Laws derived in docs/derivations/eta-laws--paper.md.

mod common;
use common::loglog_slope;
use fibernet::analytic::eta_laws as law;
use fibernet::analytic::{far_field, small_strain};

fn etas_small() -> Vec<f64> {
    (4..=10).map(|k| 10f64.powi(-k)).collect()
}

#[test]
fn nu_c_small_eta_law_and_its_correction() {
    // Leading: relative error ~ (8/21) a*^2 ~ eta^(2/5). With the -8/21 correction the absolute
    // error is O(a*^2) ~ eta^(2/5) while nu_c itself grows like eta^(-2/5): relative O(eta^(4/5)).
    let etas = etas_small();
    let lead: Vec<f64> = etas
        .iter()
        .map(|&e| small_strain::nu_c(e).unwrap() / law::nu_c_small_eta_leading(e) - 1.0)
        .collect();
    let corr: Vec<f64> = etas
        .iter()
        .map(|&e| small_strain::nu_c(e).unwrap() / law::nu_c_small_eta(e) - 1.0)
        .collect();
    let s1 = loglog_slope(&etas, &lead);
    let s2 = loglog_slope(&etas, &corr);
    assert!((s1 - 0.4).abs() < 0.02, "leading slope {s1}");
    assert!((s2 - 0.8).abs() < 0.05, "corrected slope {s2}");
    // The constant of the correction: nu_c - a*^-2 -> -8/21.
    let e = 1e-12;
    assert!(
        (small_strain::nu_c(e).unwrap() - law::nu_c_small_eta_leading(e) + 8.0 / 21.0).abs() < 1e-3
    );
}

#[test]
fn n_small_eta_law_and_its_correction() {
    let etas = etas_small();
    let lead: Vec<f64> = etas
        .iter()
        .map(|&e| far_field::exponent(e).unwrap() / law::n_small_eta_leading(e) - 1.0)
        .collect();
    let corr: Vec<f64> = etas
        .iter()
        .map(|&e| far_field::exponent(e).unwrap() / law::n_small_eta(e) - 1.0)
        .collect();
    let s1 = loglog_slope(&etas, &lead);
    let s2 = loglog_slope(&etas, &corr);
    assert!((s1 - 0.4).abs() < 0.02, "leading slope {s1}");
    assert!((s2 - 0.8).abs() < 0.05, "corrected slope {s2}");
    // The earlier form (3 pi eta/16)^(2/5) (docs/MODEL.md §7) misses the leading coefficient: its ratio to n tends to
    // (4/5)^(2/5), not 1.
    let e = 1e-12;
    let r = law::n_small_eta_spec_form(e) / far_field::exponent(e).unwrap();
    assert!((r - 0.8f64.powf(0.4)).abs() < 1e-3, "{r}");
}

#[test]
fn laws_near_eta_one_are_first_order() {
    let d: Vec<f64> = (3..=8).map(|k| 10f64.powf(-0.5 * k as f64)).collect();
    let err = |f: &dyn Fn(f64) -> f64, g: &dyn Fn(f64) -> f64| -> Vec<f64> {
        d.iter().map(|&x| f(1.0 - x) - g(1.0 - x)).collect()
    };
    for (name, e) in [
        (
            "nu_c",
            err(&|x| small_strain::nu_c(x).unwrap(), &law::nu_c_near_one),
        ),
        (
            "e0_zz",
            err(&|x| small_strain::e0_zz(x).unwrap(), &law::e0_zz_near_one),
        ),
        (
            "n",
            err(&|x| far_field::exponent(x).unwrap(), &law::n_near_one),
        ),
    ] {
        let slope = loglog_slope(&d, &e);
        assert!((slope - 2.0).abs() < 0.03, "{name}: slope {slope}");
    }
}
