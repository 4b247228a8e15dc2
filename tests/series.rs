//! The small-stretch series (issue 3, item 4 and 7): coefficients against the independent
//! high-precision computation of tools/ref_limits.py (polynomial extrapolation of full solutions
//! at 80+ digits), and the rate at which the truncated series approaches the numerical nu(e).

mod common;
use common::{load, loglog_slope, nums};
use fibernet::asymptotic::series::small_stretch_series;
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, PaperLaw};

#[test]
fn coefficients_match_reference() {
    let data = load("limits_reference.json");
    for c in data["series"].as_array().unwrap() {
        let eta = c["eta"].as_f64().unwrap();
        let es = c["eps_star"].as_f64().unwrap_or(f64::INFINITY);
        let law = PaperLaw::new(eta, es).unwrap();
        let s = small_stretch_series(&law, Kernel::Virial, 6).unwrap();
        for (name, got) in [
            ("nu", &s.nu),
            ("lambda_x", &s.lambda_x),
            ("rho", &s.rho),
            ("e_zz", &s.e_zz),
        ] {
            let want = nums(c, name);
            let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for k in 0..=6 {
                // Issue 3: 1e-10 relative at orders 1-3; we hold every order to 1e-11 of the
                // largest coefficient (some coefficients are exactly 0 for eps* = inf).
                let tol = if k <= 3 { 1e-12 } else { 1e-11 };
                assert!(
                    (got[k] - want[k]).abs() <= tol * want[k].abs().max(1e-3 * scale),
                    "eta {eta} eps* {es} {name}[{k}]: {} vs {}",
                    got[k],
                    want[k]
                );
            }
        }
    }
}

#[test]
fn truncation_error_has_order_n_plus_one() {
    // |nu(e) - sum_{k<=N} nu_k e^k| = O(e^(N+1)): slope N+1 on a log-log fit over a decade of e.
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let s = small_stretch_series(&law, Kernel::Virial, 8).unwrap();
    let es: Vec<f64> = (0..6).map(|k| 1e-2 * 10f64.powf(-0.2 * k as f64)).collect();
    let nus: Vec<f64> = es
        .iter()
        .map(|&e| {
            solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(e))
                .unwrap()
                .nu
        })
        .collect();
    for n in 1..=4usize {
        let errs: Vec<f64> = es
            .iter()
            .zip(&nus)
            .map(|(&e, &nu)| nu - (0..=n).map(|k| s.nu[k] * e.powi(k as i32)).sum::<f64>())
            .collect();
        let slope = loglog_slope(&es, &errs);
        assert!(
            (slope - (n as f64 + 1.0)).abs() < 0.1,
            "order {n}: slope {slope} ({errs:?})"
        );
    }
}

#[test]
fn series_rejects_bad_order() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    assert!(small_stretch_series(&law, Kernel::Virial, 0).is_err());
    assert!(small_stretch_series(&law, Kernel::Virial, 25).is_err());
    let s = small_stretch_series(&law, Kernel::Virial, 24).unwrap();
    assert_eq!(s.nu.len(), 25);
    // Orders computed in different internal precisions agree where they overlap.
    let s6 = small_stretch_series(&law, Kernel::Virial, 6).unwrap();
    for k in 0..=6 {
        assert!((s.nu[k] - s6.nu[k]).abs() <= 1e-12 * s6.nu[k].abs());
    }
}
