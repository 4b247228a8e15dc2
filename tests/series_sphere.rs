//! The 3D small-stretch series (`series --dim 3`, issue 12): its first coefficients against the
//! closed forms of analytic::sphere (the quintic's `nu_c`, `E0_zz`), and the rate at which the
//! truncated series approaches the 3D uniaxial solver (`O(e^(N+1))` at order `N`).

mod common;
use common::{loglog_slope, rel};
use fibernet::analytic::sphere::{e0_zz, nu_c};
use fibernet::asymptotic::series::small_stretch_series_sphere;
use fibernet::problems::uniaxial_sphere::solve_uniaxial_sphere;
use fibernet::{Dim, Kernel, Model, PaperLaw, Stretch};

#[test]
fn first_coefficients_are_the_closed_forms() {
    for (eta, es) in [
        (0.05, 0.3),
        (0.3, f64::INFINITY),
        (0.7, 1.0),
        (1.0, f64::INFINITY),
    ] {
        let law = PaperLaw::new(eta, es).unwrap();
        for kernel in [Kernel::Virial, Kernel::Unit] {
            let s = small_stretch_series_sphere(&law, kernel, 3).unwrap();
            let (nu, e0) = (nu_c(eta).unwrap(), e0_zz(eta).unwrap());
            assert!(rel(s.nu[0], nu) < 1e-13, "eta {eta}: {} vs {nu}", s.nu[0]);
            assert!(
                rel(s.e_zz[0], e0) < 1e-13,
                "eta {eta}: {} vs {e0}",
                s.e_zz[0]
            );
            // lx = 1 - e nu, rho = 1/((1 + e) lx^2) = 1 + (2 nu_c - 1) e + ...
            assert_eq!(s.lambda_x[0], 1.0);
            assert!(rel(s.lambda_x[1], -nu) < 1e-13);
            assert!(rel(s.rho[1], 2.0 * nu - 1.0) < 1e-12);
        }
    }
}

#[test]
fn truncation_error_has_order_n_plus_one() {
    for law in [
        PaperLaw::new(0.05, 0.3).unwrap(),
        PaperLaw::new(0.5, 1.0).unwrap(),
    ] {
        let s = small_stretch_series_sphere(&law, Kernel::Virial, 8).unwrap();
        let es: Vec<f64> = (0..6).map(|k| 3e-2 * 10f64.powf(-0.2 * k as f64)).collect();
        let pts: Vec<_> = es
            .iter()
            .map(|&e| solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Strain(e)).unwrap())
            .collect();
        for n in 1..=4usize {
            let sum = |c: &[f64], e: f64| (0..=n).map(|k| c[k] * e.powi(k as i32)).sum::<f64>();
            for (name, errs) in [
                (
                    "nu",
                    es.iter()
                        .zip(&pts)
                        .map(|(&e, p)| p.nu - sum(&s.nu, e))
                        .collect::<Vec<_>>(),
                ),
                (
                    "e_zz",
                    es.iter()
                        .zip(&pts)
                        .map(|(&e, p)| p.e_zz - sum(&s.e_zz, e))
                        .collect(),
                ),
                (
                    "rho",
                    es.iter()
                        .zip(&pts)
                        .map(|(&e, p)| p.rho - sum(&s.rho, e))
                        .collect(),
                ),
            ] {
                // Points whose difference is above the solver's rounding (1e-13) only.
                let (xs, ys): (Vec<f64>, Vec<f64>) = es
                    .iter()
                    .zip(&errs)
                    .filter(|(_, d)| d.abs() > 1e-13)
                    .unzip();
                assert!(xs.len() >= 3, "{name} order {n}: {errs:?}");
                let slope = loglog_slope(&xs, &ys);
                assert!(
                    (slope - (n as f64 + 1.0)).abs() < 0.1,
                    "{name} order {n}: slope {slope} ({errs:?})"
                );
            }
        }
    }
}

#[test]
fn orders_agree_across_precisions_and_the_model_checks_them() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let s = small_stretch_series_sphere(&law, Kernel::Virial, 24).unwrap();
    let s6 = small_stretch_series_sphere(&law, Kernel::Virial, 6).unwrap();
    assert_eq!(s.nu.len(), 25);
    for k in 0..=6 {
        assert!((s.nu[k] - s6.nu[k]).abs() <= 1e-12 * s6.nu[k].abs());
    }
    assert!(small_stretch_series_sphere(&law, Kernel::Virial, 0).is_err());
    assert!(small_stretch_series_sphere(&law, Kernel::Virial, 25).is_err());
    let m = Model::new(law).unwrap();
    assert_eq!(
        m.series_in(Dim::Three, 4).unwrap(),
        small_stretch_series_sphere(&law, Kernel::Virial, 4).unwrap()
    );
    // The CLI.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fibernet"))
        .args([
            "series",
            "--dim",
            "3",
            "--eta",
            "0.05",
            "--eps-star",
            "0.3",
            "--order",
            "3",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(rel(v["nu"][0].as_f64().unwrap(), s.nu[0]) < 1e-15);
}
