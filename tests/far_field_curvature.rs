//! The far-field curvature `h` (`eps_r = n eps + h eps^2` on the invariant curve of the cell,
//! `eps = |u|/R`): its closed form (`analytic::far_field::curvature`, derived in
//! `docs/derivations/far-field.md` steps 12 to 16 and, symbolically, by
//! `tools/derive_far_field_h.py`) against the dual-number expansion of the full stress kernel
//! (`asymptotic::far_field::far_field_curve`), and its limits with their rates.

use fibernet::analytic::far_field::{curvature, curvature_w_taut_closed, curvature_w_total_closed};
use fibernet::asymptotic::far_field::{curvature_closed_form, far_field_curve};
use fibernet::{Kernel, PaperLaw};

const KERNELS: [Kernel; 2] = [Kernel::Virial, Kernel::Unit];

fn both(eta: f64, eps_star: f64, kernel: Kernel) -> (f64, f64, f64) {
    let law = PaperLaw::new(eta, eps_star).unwrap();
    let dual = far_field_curve(&law, kernel).unwrap();
    let closed = curvature_closed_form(&law, kernel).unwrap();
    assert_eq!(dual.n, closed.n);
    (closed.h, dual.h, closed.n)
}

#[test]
fn closed_form_matches_the_kernel_expansion_at_many_laws() {
    // 49 etas log-spaced over [1e-12, 1] (and eta = 1 itself), five eps* (down to 1e-12, where
    // h ~ -1e12), both kernels.
    let mut worst: f64 = 0.0;
    let mut count = 0;
    for i in 0..=48 {
        let eta = 10f64.powf(-12.0 * (1.0 - i as f64 / 48.0));
        for eps_star in [f64::INFINITY, 10.0, 0.3, 0.05, 1e-12] {
            for kernel in KERNELS {
                let (hc, hd, n) = both(eta, eps_star, kernel);
                // Relative to the scale of the terms of h: |h| or n/6 (h -> -n/6 as eta -> 0).
                let err = (hc - hd).abs() / hd.abs().max(n / 6.0);
                worst = worst.max(err);
                count += 1;
                assert!(
                    err < 1e-12,
                    "eta {eta:e} eps* {eps_star} {kernel:?}: closed {hc:e} vs kernel {hd:e} ({err:e})"
                );
            }
        }
    }
    assert_eq!(count, 49 * 5 * 2);
    eprintln!("worst relative difference over {count} laws: {worst:e}");
}

#[test]
fn at_eta_one_the_closed_form_is_elementary() {
    // n = 1, a0 = pi/4: h = (2p - 3)/3 - (2 tau/3)(1/2 + 2/(3 pi)), tau = 2/eps* (derivation step
    // 15; tools/derive_far_field_h.py prints it). The linear case of the issue: h = -1/3.
    let (h, hd, _) = both(1.0, f64::INFINITY, Kernel::Virial);
    assert!((h + 1.0 / 3.0).abs() < 1e-15, "{h}");
    assert!((hd + 1.0 / 3.0).abs() < 1e-14, "{hd}");
    for (kernel, p) in [(Kernel::Virial, 1.0), (Kernel::Unit, 2.0)] {
        for eps_star in [f64::INFINITY, 1.0, 0.3] {
            let tau = 2.0 / eps_star;
            let want = (2.0 * p - 3.0) / 3.0
                - 2.0 * tau / 3.0 * (0.5 + 2.0 / (3.0 * std::f64::consts::PI));
            let (hc, hd, _) = both(1.0, eps_star, kernel);
            assert!(
                (hc - want).abs() < 1e-14,
                "{kernel:?} {eps_star}: {hc} vs {want}"
            );
            assert!(
                (hd - want).abs() < 1e-13,
                "{kernel:?} {eps_star}: {hd} vs {want}"
            );
        }
    }
}

#[test]
fn the_w_integrals_agree_with_their_closed_forms() {
    for eta in [1.0, 0.5, 0.12, 0.05, 0.01] {
        let c = curvature(eta, 1.0, 0.0, 0.0).unwrap();
        let wt = curvature_w_taut_closed(c.n, c.alpha0);
        // The closed w_t cancels to (8/15) a0^5 from terms of size 3 a0/8: its rounding is
        // ~ 1e-16 a0 against w_t itself.
        assert!(
            (c.w_taut - wt).abs() < 4e-16 * c.alpha0 + 1e-15 * wt,
            "eta {eta}: {} vs {wt}",
            c.w_taut
        );
        let total = curvature_w_total_closed(c.n);
        assert!(
            (c.w_taut + c.w_buckled - total).abs() < 1e-15 * total,
            "eta {eta}: {} vs {total}",
            c.w_taut + c.w_buckled
        );
    }
}

#[test]
fn h_tends_to_minus_n_over_six_as_eta_vanishes_at_rate_n() {
    // h = -n/6 + c2 n^2 + ...: only the taut wedge's geometric term C_rrpp ~ (2/pi) a0^3/3
    // survives (derivation step 16). The remainder (h/n + 1/6) is O(n) (assert its bound) and
    // (h/n + 1/6)/n converges (assert that successive decades of eta change it less and less).
    for kernel in KERNELS {
        for eps_star in [f64::INFINITY, 1.0] {
            let mut ratios = Vec::new();
            for k in [4, 6, 8, 10, 12, 14] {
                let eta = 10f64.powi(-k);
                let (hc, hd, n) = both(eta, eps_star, kernel);
                for h in [hc, hd] {
                    let rem = h / n + 1.0 / 6.0;
                    assert!(
                        rem.abs() < 2.0 * n,
                        "{kernel:?} eps* {eps_star} eta {eta:e}: h/n + 1/6 = {rem:e}, n = {n:e}"
                    );
                }
                ratios.push((hc / n + 1.0 / 6.0) / n);
            }
            let steps: Vec<f64> = ratios.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
            for w in steps.windows(2) {
                assert!(
                    w[1] <= 0.6 * w[0] + 1e-9,
                    "{kernel:?} eps* {eps_star}: (h/n + 1/6)/n does not settle: {ratios:?}"
                );
            }
        }
    }
}

#[test]
fn h_approaches_its_eta_one_value_linearly() {
    // h(eta) = h(1) + h1 (1 - eta) + O((1 - eta)^2): the difference quotient converges with an
    // error that falls tenfold per decade of 1 - eta (assert that), for both routes.
    for kernel in KERNELS {
        for eps_star in [f64::INFINITY, 0.3] {
            let h1 = both(1.0, eps_star, kernel).0;
            for route in 0..2 {
                let q: Vec<f64> = [1e-1, 1e-2, 1e-3, 1e-4]
                    .iter()
                    .map(|d| {
                        let (hc, hd, _) = both(1.0 - d, eps_star, kernel);
                        ([hc, hd][route] - h1) / d
                    })
                    .collect();
                let steps: Vec<f64> = q.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
                for w in steps.windows(2) {
                    assert!(
                        w[1] < 0.2 * w[0] + 1e-8,
                        "{kernel:?} eps* {eps_star}: (h - h(1))/(1 - eta) = {q:?}"
                    );
                }
            }
        }
    }
}
