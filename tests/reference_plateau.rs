//! The far-field plateau of the tangent moduli, `C_rr - C_pp -> (1 - eta) sin(2 a0)/pi`
//! (`tan^2 a0 = n`; docs/derivations/cell-ode.md step 4), against `tools/ref_plateau.py`
//! (mpmath, 50 digits: the far-field crossover from quadrature moments and the moduli by central
//! differences of its own stress quadrature on the far-field ray `(1 + n eps, 1 - eps)`).
//! Checked: the plateau value, the library's moduli on the ray at each `eps`, and the rate of
//! approach, `C_rr - C_pp - plateau = O(eps)`, in the script's data and in the library's.

mod common;
use common::{load, num};
use fibernet::analytic::far_field::alpha0_far;
use fibernet::kernel::stress::stress;
use fibernet::{Deformation, Kernel, PaperLaw};
use num_dual::DualSVec64;

/// `(C_rr, C_pp)` at the strains `(er, ep)` by dual numbers in the strains themselves (a stretch
/// `1 - 1e-8` would round the strain at 1e-8 relative).
fn moduli(law: &PaperLaw, kernel: Kernel, er: f64, ep: f64) -> (f64, f64) {
    type D2 = DualSVec64<2>;
    let x = D2::from_re(er).derivative(0);
    let y = D2::from_re(ep).derivative(1);
    let s = stress(law, kernel, &Deformation::from_strains(x, y)).unwrap();
    let a = s
        .s11
        .eps
        .unwrap_generic(nalgebra::Const::<2>, nalgebra::Const::<1>);
    let b = s
        .s22
        .eps
        .unwrap_generic(nalgebra::Const::<2>, nalgebra::Const::<1>);
    (a[0], b[1])
}

#[test]
fn plateau_and_moduli_on_the_far_field_ray_match_mpmath() {
    let data = load("plateau_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 8, "4 laws x 2 kernels in tools/ref_plateau.py");
    for c in cases {
        let kernel = match c["kernel"].as_str().unwrap() {
            "unit" => Kernel::Unit,
            _ => Kernel::Virial,
        };
        let eta = num(c, "eta").unwrap();
        let eps_star = num(c, "eps_star").unwrap();
        let law = PaperLaw::new(eta, eps_star).unwrap();
        // The plateau in closed form from the library's far-field crossover.
        let a0: f64 = alpha0_far(eta).unwrap();
        let plateau = (1.0 - eta) * (2.0 * a0).sin() / std::f64::consts::PI;
        let want = num(c, "plateau").unwrap();
        assert!(
            (plateau - want).abs() < 1e-15,
            "eta {eta}: plateau {plateau} vs {want}"
        );
        let n = a0.tan().powi(2);
        let rows = c["ray"].as_array().unwrap();
        let mut rates = Vec::new();
        for r in rows {
            let eps = num(r, "eps").unwrap();
            let (crr, cpp) = moduli(&law, kernel, n * eps, -eps);
            let (mrr, mpp) = (num(r, "c_rr").unwrap(), num(r, "c_pp").unwrap());
            let scale = mrr.abs() + mpp.abs();
            assert!(
                (crr - mrr).abs() < 1e-13 * scale && (cpp - mpp).abs() < 1e-13 * scale,
                "{kernel:?} eta {eta} eps* {eps_star} eps {eps}: C_rr {crr} vs {mrr}, C_pp {cpp} vs {mpp}"
            );
            let d = num(r, "diff").unwrap();
            // The rate, from the script's data and from the library's moduli.
            rates.push(((d - want) / eps, (crr - cpp - plateau) / eps));
        }
        // (diff - plateau)/eps converges as eps -> 0 (an O(eps) approach): successive decades
        // change it less and less, and it stays O(1).
        for k in 0..2 {
            let q: Vec<f64> = rates
                .iter()
                .map(|r| if k == 0 { r.0 } else { r.1 })
                .collect();
            assert!(
                q.iter().all(|x| x.abs() < 10.0),
                "{kernel:?} eta {eta} eps* {eps_star}: (C_rr - C_pp - plateau)/eps = {q:?}"
            );
            let steps: Vec<f64> = q.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
            for w in steps.windows(2) {
                assert!(
                    w[1] < 0.5 * w[0] + 1e-6,
                    "{kernel:?} eta {eta} eps* {eps_star}: (C_rr - C_pp - plateau)/eps = {q:?}"
                );
            }
        }
    }
}
