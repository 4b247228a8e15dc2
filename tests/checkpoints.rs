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

/// Below `SERIES_STRAIN` a point comes from the small-stretch series: at reduced stretches down
/// to the smallest doubles it gives the small-strain limits (closed forms of `analytic`), and
/// across the threshold it agrees with the solver.
#[test]
fn tiny_strains_give_the_small_strain_limits() {
    use fibernet::problems::uniaxial::SERIES_STRAIN;
    use fibernet::{Model, PaperLaw, Stretch};
    for (eta, es) in [(0.5, 0.3), (0.05, 0.3), (0.5, 1.0), (1.0, 0.3)] {
        let m = Model::new(PaperLaw::new(eta, es).unwrap()).unwrap();
        let lim = m.limits().unwrap();
        for x in [1e-120, 1e-300, 1e-310, 1e-320] {
            let p = m.uniaxial(Stretch::Reduced(x)).unwrap();
            let what = format!("eta {eta} eps* {es} X {x:e}");
            assert!((p.nu / lim.nu_c - 1.0).abs() < 1e-14, "{what}: nu {}", p.nu);
            assert!(
                (p.fb / lim.fb_small - 1.0).abs() < 1e-14,
                "{what}: fb {}",
                p.fb
            );
            assert!(
                (p.e_zz / lim.e0_zz - 1.0).abs() < 1e-13,
                "{what}: e_zz {}",
                p.e_zz
            );
            assert!((p.e_tangent / lim.e0_zz - 1.0).abs() < 1e-13, "{what}");
            assert!(p.ln_sigma_zz.is_finite() && p.ln_lambda_x < 0.0, "{what}");
        }
        // A reduced stretch whose strain rounds to zero is refused, not answered at lz = 1.
        let r = m.uniaxial(Stretch::Reduced(5e-324));
        assert_eq!(r.is_err(), es * 5e-324 == 0.0, "{r:?}");
        // Continuity across the threshold: the solver just above, the series just below.
        let above = m.uniaxial(Stretch::Strain(SERIES_STRAIN * 1.0001)).unwrap();
        let below = m.uniaxial(Stretch::Strain(SERIES_STRAIN * 0.9999)).unwrap();
        assert!((above.nu / below.nu - 1.0).abs() < 1e-13);
        assert!((above.e_zz / below.e_zz - 1.0).abs() < 1e-12);
        assert!((above.alpha0 / below.alpha0 - 1.0).abs() < 1e-13);
    }
}
