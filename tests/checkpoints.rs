//! The public checkpoints of MODEL.md §8 and the limits of MODEL.md §4, with their rates of approach.
//! Sources: docs/MODEL.md §4 and §8 (from the paper), and closed forms stated there.

mod common;
use approx::assert_relative_eq;
use common::loglog_slope;
use fibernet::analytic::{far_field, lock, small_strain};
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, PaperLaw};
use std::f64::consts::{FRAC_2_PI, PI};

#[test]
fn material_linear_limits() {
    // MODEL.md §8: nu_c(1) = 1/3, E0_zz(1) = 1/3, n(1) = 1.
    assert_relative_eq!(
        small_strain::nu_c(1.0).unwrap(),
        1.0 / 3.0,
        max_relative = 1e-15
    );
    assert_relative_eq!(
        small_strain::e0_zz(1.0).unwrap(),
        1.0 / 3.0,
        max_relative = 1e-15
    );
    assert_relative_eq!(far_field::exponent(1.0).unwrap(), 1.0, max_relative = 1e-15);
}

#[test]
fn far_field_exponent_at_paper_eta() {
    // MODEL.md §8: n(0.05) ~ 0.28 (paper), 0.2826 (MODEL.md §6).
    let n: f64 = far_field::exponent(0.05).unwrap();
    assert!((n - 0.2826).abs() < 5e-5, "n(0.05) = {n}");
}

#[test]
fn nu_c_crosses_one_near_0_1202() {
    // MODEL.md §8: nu_c = 1 near eta = 0.12 (0.1202 in MODEL.md §4). At nu_c = 1, a0 = pi/4 and
    // eq:nu0_transcendental is linear in eta: eta = (4 - pi)/(4 + pi).
    let eta_star = (4.0 - PI) / (4.0 + PI);
    assert!((eta_star - 0.1202).abs() < 5e-5);
    assert_relative_eq!(
        small_strain::nu_c(eta_star).unwrap(),
        1.0,
        max_relative = 1e-14
    );
    assert!(small_strain::nu_c(eta_star * 0.99).unwrap() > 1.0);
    assert!(small_strain::nu_c(eta_star * 1.01).unwrap() < 1.0);
}

#[test]
fn uniaxial_lambda_x_near_lock_public_values() {
    // MODEL.md §4: eta = 0.05, eps* = 0.3: lx = 0.1025 at X = 0.9, 7.06e-6 at 0.99, 1.12e-19 at 0.999;
    // issue 2: 1.122320911e-19 (10 significant digits).
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let lx = |x| {
        solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(x))
            .unwrap()
            .lambda_x
    };
    assert!((lx(0.9) - 0.1025).abs() < 5e-5);
    assert!((lx(0.99) / 7.06e-6 - 1.0).abs() < 1e-3);
    assert!((lx(0.999) / 1.122320911e-19 - 1.0).abs() < 5e-10);
}

#[test]
fn nu_approaches_nu_c_linearly() {
    // MODEL.md §4: nu -> nu_c as lz -> 1, error O(lz - 1) (issue 2, item 8): slope 1 on a log-log fit
    // over two decades. The O(e) coefficient comes from the stiffening (T = e + 2 e^2/eps* + ...):
    // without it (bilinear law, eps* = inf) it vanishes and the error is O(e^2), as the
    // independent series of tools/ref_limits.py confirm (tests/series_reference.rs).
    for (eta, es, rate) in [
        (0.05, 0.3, 1.0),
        (0.5, f64::INFINITY, 2.0),
        (1.0, 1.0, 1.0),
        (1.0, f64::INFINITY, 2.0),
    ] {
        let law = PaperLaw::new(eta, es).unwrap();
        let nu_c = small_strain::nu_c(eta).unwrap();
        let es_: Vec<f64> = (0..9)
            .map(|k| 1e-3 * 10f64.powf(-0.25 * k as f64))
            .collect();
        let errs: Vec<f64> = es_
            .iter()
            .map(|&e| {
                solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(e))
                    .unwrap()
                    .nu
                    - nu_c
            })
            .collect();
        let slope = loglog_slope(&es_, &errs);
        assert!((slope - rate).abs() < 0.02, "eta {eta}: slope {slope}");
    }
}

#[test]
fn nu_and_fb_approach_lock_limits_linearly() {
    // MODEL.md §4: nu -> 1/eps* and fb -> 1 - (2/pi) arccos(1/(1+eps*)) as lz -> 1 + eps*.
    // Since lx vanishes faster than any power, nu - 1/eps* = delta/(e1 eps*) - lx/e1 ~
    // delta/eps*^2 and fb - fb_lock ~ (2/pi) delta/(L sqrt(L^2 - 1)), L = 1 + eps*: both O(delta).
    for (eta, es) in [(0.05, 0.3), (0.5, 1.0)] {
        let law = PaperLaw::new(eta, es).unwrap();
        let nu_lock = lock::nu_lock(es).unwrap();
        let fb_lock = lock::fb_lock(es).unwrap();
        let big_l: f64 = 1.0 + es;
        let deltas: Vec<f64> = (0..6)
            .map(|k| es * 1e-3 * 10f64.powf(-0.5 * k as f64))
            .collect();
        let mut nu_err = vec![];
        let mut fb_err = vec![];
        for &d in &deltas {
            let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(1.0 - d / es)).unwrap();
            nu_err.push(p.nu - nu_lock);
            fb_err.push(p.fb - fb_lock);
            assert_relative_eq!(
                (p.nu - nu_lock) / d,
                1.0 / (es * (es - d)),
                max_relative = 1e-6
            );
        }
        assert!((loglog_slope(&deltas, &nu_err) - 1.0).abs() < 1e-3);
        assert!((loglog_slope(&deltas, &fb_err) - 1.0).abs() < 1e-2);
        let coef = FRAC_2_PI / (big_l * (big_l * big_l - 1.0).sqrt());
        let last = deltas.len() - 1;
        assert_relative_eq!(fb_err[last] / deltas[last], coef, max_relative = 1e-3);
    }
}
