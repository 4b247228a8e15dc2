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
