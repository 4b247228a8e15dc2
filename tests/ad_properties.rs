//! Property tests: derivatives by dual numbers agree with central differences (issue 2, item 8),
//! and the virial stress is the derivative of the strain energy (MODEL.md §3), an independent check
//! of the stress kernel.

mod common;
use common::{AD_FD_RTOL, rel};
use fibernet::analytic::small_strain;
use fibernet::kernel::stress::{energy_density, stress, tangent_stiffness};
use fibernet::kinematics::Deformation;
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, LinearLaw, PaperLaw};
use num_dual::{Dual64, first_derivative};
use proptest::prelude::*;

fn s11_s22(law: &PaperLaw, kernel: Kernel, l1: f64, l2: f64) -> (f64, f64) {
    let s = stress(law, kernel, &Deformation::from_stretches(l1, l2)).unwrap();
    (s.s11, s.s22)
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    #[test]
    fn tangent_stiffness_matches_central_differences(
        eta in 0.02f64..1.0,
        es in 0.2f64..2.0,
        x1 in 0.02f64..0.95,
        l2 in 0.3f64..1.15,
        unit in any::<bool>(),
    ) {
        let law = PaperLaw::new(eta, es).unwrap();
        let kernel = if unit { Kernel::Unit } else { Kernel::Virial };
        let l1 = 1.0 + es * x1;
        prop_assume!(l2 < 1.0 + es * 0.95);
        let c = tangent_stiffness(&law, kernel, l1, l2).unwrap();
        let h = 1e-6;
        let (a, b) = s11_s22(&law, kernel, l1 + h, l2);
        let (a2, b2) = s11_s22(&law, kernel, l1 - h, l2);
        let (p, q) = s11_s22(&law, kernel, l1, l2 + h);
        let (p2, q2) = s11_s22(&law, kernel, l1, l2 - h);
        let fd = [[(a - a2) / (2.0 * h), (p - p2) / (2.0 * h)], [(b - b2) / (2.0 * h), (q - q2) / (2.0 * h)]];
        let scale = c.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..2 {
            for j in 0..2 {
                prop_assert!((c[i][j] - fd[i][j]).abs() <= AD_FD_RTOL * scale,
                    "C[{i}][{j}] = {} vs fd {}", c[i][j], fd[i][j]);
            }
        }
    }

    #[test]
    fn virial_stress_is_energy_gradient(
        eta in 0.02f64..1.0,
        es in 0.2f64..2.0,
        x1 in 0.0f64..0.9,
        l2 in 0.55f64..1.1,
    ) {
        // Sigma_11 = (dW/dl1)/l2 and Sigma_22 = (dW/dl2)/l1 with W = (2/pi) int U (MODEL.md §3).
        let law = PaperLaw::new(eta, es).unwrap();
        let l1 = 1.0 + es * x1;
        prop_assume!(l2 < l1 && (l1 - 1.0).abs() > 1e-3);
        let (_, dw1) = first_derivative(|x: Dual64| energy_density(&law, &Deformation::from_stretches(x, Dual64::from(l2))).unwrap(), l1);
        let (_, dw2) = first_derivative(|y: Dual64| energy_density(&law, &Deformation::from_stretches(Dual64::from(l1), y)).unwrap(), l2);
        let (s11, s22) = s11_s22(&law, Kernel::Virial, l1, l2);
        let scale = s11.abs().max(s22.abs());
        prop_assert!((dw1 / l2 - s11).abs() <= 1e-10 * scale, "{} vs {}", dw1 / l2, s11);
        prop_assert!((dw2 / l1 - s22).abs() <= 1e-10 * scale, "{} vs {}", dw2 / l1, s22);
    }

    #[test]
    fn uniaxial_tangent_matches_path_differences(
        eta in 0.02f64..1.0,
        es in 0.2f64..2.0,
        x in 0.02f64..0.97,
    ) {
        let law = PaperLaw::new(eta, es).unwrap();
        let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        let h = 1e-6 * es;
        let sp = solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(es * x + h)).unwrap();
        let sm = solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(es * x - h)).unwrap();
        let fd = (sp.sigma_zz - sm.sigma_zz) / (2.0 * h);
        prop_assert!(rel(p.e_tangent, fd) < 1e-5, "{} vs {}", p.e_tangent, fd);
        let fdx = (sp.ln_lambda_x - sm.ln_lambda_x) / (2.0 * h);
        prop_assert!(rel(p.dln_lambda_x, fdx) < 1e-5, "{} vs {}", p.dln_lambda_x, fdx);
    }

    #[test]
    fn lateral_derivative_matches_differences_in_every_branch(
        eta in 0.02f64..1.0,
        es in 0.2f64..2.0,
        x1 in 0.05f64..0.999,
        ln_l2 in -40.0f64..-0.01,
    ) {
        // d I_22 / d ln l2 by Dual64 (the uniaxial Newton derivative) in all three buckled-side
        // branches: quadrature (l2/l1 >= 1/2), Carlson closed form, logarithmic limit (< 1e-9).
        let law = PaperLaw::new(eta, es).unwrap();
        let e1 = es * x1;
        let r = fibernet::kernel::stress::reduced_integrals(
            &law,
            Kernel::Virial,
            &Deformation::from_strain_and_log_stretch(Dual64::from(e1), Dual64::new(ln_l2, 1.0)),
        )
        .unwrap();
        let f = |x: f64| {
            fibernet::kernel::stress::reduced_integrals(&law, Kernel::Virial, &Deformation::from_strain_and_log_stretch(e1, x))
                .unwrap()
                .i22
        };
        let h = 1e-5;
        let fd = (f(ln_l2 + h) - f(ln_l2 - h)) / (2.0 * h);
        prop_assert!(r.i22.eps.is_finite());
        prop_assert!((r.i22.eps - fd).abs() <= 1e-6 * fd.abs().max(1e-3), "{} vs {fd}", r.i22.eps);
    }

    #[test]
    fn small_strain_derivatives_in_eta(eta in 0.01f64..0.99) {
        // d nu_c/d eta, d E0/d eta by implicit differentiation vs central differences.
        let h = 1e-6;
        let (_, d) = first_derivative(|e: Dual64| small_strain::nu_c(e).unwrap(), eta);
        let fd = (small_strain::nu_c(eta + h).unwrap() - small_strain::nu_c(eta - h).unwrap()) / (2.0 * h);
        prop_assert!(rel(d, fd) < 1e-6);
        let (_, d) = first_derivative(|e: Dual64| small_strain::e0_zz(e).unwrap(), eta);
        let fd = (small_strain::e0_zz(eta + h).unwrap() - small_strain::e0_zz(eta - h).unwrap()) / (2.0 * h);
        prop_assert!(rel(d, fd) < 1e-6);
    }
}

#[test]
fn linear_law_type_and_paper_linear_law_agree() {
    // The integrals must not depend on which implementation of FiberLaw they are handed.
    for (e1, e2) in [(0.1, -0.05), (0.5, -0.4), (0.01, 0.02), (-0.1, -0.3)] {
        let a = stress(
            &PaperLaw::material_linear(),
            Kernel::Virial,
            &Deformation::from_strains(e1, e2),
        )
        .unwrap();
        let b = stress(
            &LinearLaw,
            Kernel::Virial,
            &Deformation::from_strains(e1, e2),
        )
        .unwrap();
        assert!(rel(a.s11, b.s11) < 1e-15 && rel(a.s22, b.s22) < 1e-15);
    }
}
