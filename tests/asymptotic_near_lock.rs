//! The near-lock law (issue 3, item 5) against the uniaxial solver: the relative error of the
//! leading law `ln k ~ C delta^(-1/2)` shrinks like delta^(1/2); with the constant D the absolute
//! error of ln k shrinks too (like delta^(1/2)), i.e. the relative error like delta.

mod common;
use common::loglog_slope;
use fibernet::asymptotic::near_lock::near_lock;
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, PaperLaw};

#[test]
fn near_lock_law_rates() {
    for (eta, es) in [(0.05, 0.3), (0.2, 1.0), (1.0, 0.3)] {
        let law = PaperLaw::new(eta, es).unwrap();
        let nl = near_lock(&law).unwrap();
        let deltas: Vec<f64> = (0..6)
            .map(|k| es * 1e-4 * 10f64.powf(-0.8 * k as f64))
            .collect();
        let (mut lead, mut full) = (vec![], vec![]);
        for &d in &deltas {
            let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(es - d)).unwrap();
            let lead_ln_k = (1.0 + es - d).ln() - nl.ln_lateral_leading(d);
            lead.push(lead_ln_k / p.ln_k - 1.0);
            full.push(nl.ln_k(d) - p.ln_k);
        }
        let s_lead = loglog_slope(&deltas, &lead);
        let s_full = loglog_slope(&deltas, &full);
        eprintln!(
            "eta {eta} eps* {es}: leading slope {s_lead:.3}, with constant slope {s_full:.3}, last errors {:.2e} {:.2e}",
            lead[5], full[5]
        );
        assert!(
            (s_lead - 0.5).abs() < 0.05,
            "eta {eta}: leading slope {s_lead} ({lead:?})"
        );
        assert!(
            s_full > 0.4,
            "eta {eta}: constant-term slope {s_full} ({full:?})"
        );
        assert!(
            full.last().unwrap().abs()
                < 1e-2 * lead.last().unwrap().abs() * nl.c / deltas[5].sqrt()
        );
    }
}

fn near_lock_reference() -> serde_json::Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/near_lock_reference.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn big(v: &serde_json::Value) -> f64 {
    v.as_str()
        .map_or_else(|| v.as_f64().unwrap(), |s| s.parse().unwrap())
}

/// `C` and `D` against `tools/ref_near_lock.py` (mpmath at 40 digits: `D` from its defining
/// quadrature, confirmed by extrapolating exact mpmath uniaxial solves to `delta -> 0`).
#[test]
fn near_lock_constants_match_mpmath() {
    let r = near_lock_reference();
    for l in r["laws"].as_array().unwrap() {
        let (eta, es) = (big(&l["eta"]), big(&l["eps_star"]));
        let nl = near_lock(&PaperLaw::new(eta, es).unwrap()).unwrap();
        let (c, d) = (big(&l["C"]), big(&l["D"]));
        assert!(((nl.c - c) / c).abs() < 1e-13, "C at {eta}, {es}");
        assert!(
            (nl.d - d).abs() < 1e-10 * d.abs().max(1.0),
            "D at {eta}, {es}: {} vs {d}",
            nl.d
        );
    }
}

/// The remainder `ln lx + C delta^(-1/2) - D` of the solver (at reduced stretches carried
/// exactly to the lock) vanishes like `delta^(1/2)`: exponent 0.50 +- 0.01. The solver's `ln lx`
/// also matches the mpmath records at `X = 1 - 10^-k`.
#[test]
fn near_lock_remainder_shrinks_like_sqrt_delta() {
    let r = near_lock_reference();
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let nl = near_lock(&law).unwrap();
    for rec in r["remainder_records"].as_array().unwrap() {
        // The records are at the double e1 = fl(0.3 X) with delta = 0.3 - e1 exactly, which is
        // what an axial strain given as e1 means (the gap 0.3 - e1 is formed exactly).
        let x = big(&rec["e1"]);
        let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(x)).unwrap();
        let want = big(&rec["ln_lx"]);
        assert!(
            ((p.ln_lambda_x - want) / want).abs() < 1e-13,
            "ln lx at e1 = {x}: {} vs {want}",
            p.ln_lambda_x
        );
    }
    let ks = [6.0, 7.0, 8.0, 9.0, 10.0, 11.0];
    let mut deltas = vec![];
    let mut rem = vec![];
    for k in ks {
        let x = 1.0 - 10f64.powf(-k);
        let delta = 0.3 * (1.0 - x);
        let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        deltas.push(delta);
        rem.push(p.ln_lambda_x + nl.c / delta.sqrt() - nl.d);
    }
    let slope = loglog_slope(&deltas, &rem);
    eprintln!("near-lock remainder exponent {slope:.4} ({rem:?})");
    assert!((slope - 0.5).abs() < 0.01, "exponent {slope}: {rem:?}");
}
