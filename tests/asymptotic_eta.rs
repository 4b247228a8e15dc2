//! The eta -> 0 and eta -> 1 laws (MODEL.md §7, issue 3 item 3) against the Newton solutions, with
//! the rate of the next term. Laws derived in docs/derivations/eta-laws.md.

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

/// Below `SMALL_ETA` the closed forms are the corrected `eta -> 0` laws. Just above it the root
/// finders still work, and agree with the laws to rounding (the laws' error is `O(eta^(4/5))`,
/// `1e-23` there); below it every `eta` down to the smallest double gives finite, ordered values
/// (the root finder failed for a third of the etas in `[1e-300, 1e-233]`).
#[test]
fn tiny_eta_uses_the_exact_laws() {
    use fibernet::analytic::eta_laws::{SMALL_ETA, alpha0_c_small_eta, n_small_eta};
    use fibernet::analytic::{far_field, small_strain};
    for eta in [SMALL_ETA * 1.5, SMALL_ETA * 10.0, SMALL_ETA * 1e3] {
        let a = small_strain::alpha0_c(eta).unwrap();
        assert!(
            (a / alpha0_c_small_eta(eta) - 1.0).abs() < 4e-15,
            "alpha0_c at {eta:e}"
        );
        let n = far_field::exponent(eta).unwrap();
        assert!((n / n_small_eta(eta) - 1.0).abs() < 1e-14, "n at {eta:e}");
    }
    let mut prev: Option<(f64, f64, f64)> = None;
    for k in 0..=60 {
        // eta from 5e-324 up to 1e-30, log-spaced.
        let eta = (f64::from_bits(1).ln()
            + (SMALL_ETA.ln() - f64::from_bits(1).ln()) * k as f64 / 60.0)
            .exp();
        let eta = eta.max(f64::from_bits(1));
        let lim = fibernet::analytic::limits::limits(&fibernet::PaperLaw::new(eta, 0.3).unwrap())
            .unwrap();
        assert!(
            lim.nu_c.is_finite() && lim.n > 0.0 && lim.e0_zz > 0.0,
            "eta {eta:e}: {lim:?}"
        );
        if let Some((nu, n, e0)) = prev {
            assert!(
                lim.nu_c < nu && lim.n > n && lim.e0_zz > e0,
                "not monotonic at {eta:e}"
            );
        }
        prev = Some((lim.nu_c, lim.n, lim.e0_zz));
    }
}
