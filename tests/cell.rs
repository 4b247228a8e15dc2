//! The contracting cell (issue 4): MODEL.md §8 checkpoints, the paper's quoted values with the unit
//! kernel, independence of the far-field start, the far-field laws with their rates, the bounded
//! disc, traction control, and bad input.

mod common;
use common::{loglog_slope, rel};
use fibernet::analytic::far_field;
use fibernet::asymptotic::far_field::far_field_curve;
use fibernet::problems::cell::{
    CellLoad, CellOptions, CellSolution, Outer, solve_cell, traction_curve,
};
use fibernet::{FiberError, Kernel, PaperLaw};

fn infinite(law: &PaperLaw, kernel: Kernel, uc: f64, opts: &CellOptions) -> CellSolution {
    solve_cell(
        law,
        kernel,
        CellLoad::Contraction(uc),
        Outer::Infinite,
        opts,
    )
    .unwrap()
}

#[test]
fn spec_checkpoints_printed_stress() {
    // MODEL.md §3/§8: uc/Rc = 0.3, eps* = 0.3: k(Rc) = 1.5187 (eta 0.05), 1.6419 (eta 1);
    // material-linear 1.8205, lambda_r(Rc) = 1.2743.
    let o = CellOptions::default();
    let k = |eta, es| infinite(&PaperLaw::new(eta, es).unwrap(), Kernel::Virial, 0.3, &o).k_c();
    assert!((k(0.05, 0.3) - 1.5187).abs() < 5e-5);
    assert!((k(1.0, 0.3) - 1.6419).abs() < 5e-5);
    let lin = infinite(&PaperLaw::material_linear(), Kernel::Virial, 0.3, &o);
    assert!((lin.k_c() - 1.8205).abs() < 5e-5);
    assert!((lin.lambda_r_c() - 1.2743).abs() < 5e-5);
}

#[test]
fn issue_example_eleven_digits() {
    // Issue 4: k_c = 1.51869942209 (11 digits), n = 0.282597547967.
    let s = infinite(
        &PaperLaw::new(0.05, 0.3).unwrap(),
        Kernel::Virial,
        0.3,
        &CellOptions::default(),
    );
    assert!(rel(s.k_c(), 1.51869942209) < 1e-10, "{}", s.k_c());
    assert!(rel(s.n.unwrap(), 0.282597547967) < 5e-12);
}

#[test]
fn unit_kernel_reproduces_paper_quotes() {
    // Paper, section "Local Isotropic Contraction": lambda_r(Rc) = 1.07 (eta 0.05), 1.33
    // (material-linear); S(Rc) = 0.21, 0.31; k(Rc) = 1.53, 1.66 (eta 1, eps* 0.3), 1.90;
    // rho(Rc) = 1.33, 1.07. k and rho follow from the rounded lambda_r (MODEL.md §3, issue 4): from
    // lambda_r = 1.07, lambda_phi = 0.7 they are 1.5286 and 1.3351, which the paper prints as 1.53
    // and 1.33, so they are compared within the slack of a two-decimal quote (0.006).
    let o = CellOptions::default();
    let round2 = |x: f64| (x * 100.0).round() / 100.0;
    let buck = infinite(&PaperLaw::new(0.05, 0.3).unwrap(), Kernel::Unit, 0.3, &o);
    let lin = infinite(&PaperLaw::material_linear(), Kernel::Unit, 0.3, &o);
    let mid = infinite(&PaperLaw::new(1.0, 0.3).unwrap(), Kernel::Unit, 0.3, &o);
    for (sol, lr, s, k, rho) in [
        (&buck, 1.07, 0.21, 1.53, 1.33),
        (&lin, 1.33, 0.31, 1.90, 1.07),
    ] {
        assert_eq!(round2(sol.lambda_r_c()), lr);
        assert_eq!(round2(sol.s_c()), s);
        let lp = sol.lambda_phi_c();
        assert!((lr / lp - k).abs() < 6e-3, "k {} vs {k}", lr / lp);
        assert!(
            (1.0 / (lr * lp) - rho).abs() < 6e-3,
            "rho {} vs {rho}",
            1.0 / (lr * lp)
        );
    }
    assert_eq!(round2(mid.k_c()), 1.66);
}

#[test]
fn far_field_start_does_not_matter() {
    // Issue 4: start radius 1e3 vs 1e5 Rc changes k(Rc) by less than 1e-10 relative.
    for (eta, es) in [(0.05, 0.3), (1.0, 0.3), (0.3, f64::INFINITY)] {
        let law = PaperLaw::new(eta, es).unwrap();
        let a = infinite(
            &law,
            Kernel::Virial,
            0.3,
            &CellOptions {
                far_start: 1e3,
                ..Default::default()
            },
        );
        let b = infinite(
            &law,
            Kernel::Virial,
            0.3,
            &CellOptions {
                far_start: 1e5,
                ..Default::default()
            },
        );
        assert!(
            rel(a.k_c(), b.k_c()) < 1e-10,
            "eta {eta}: {} vs {}",
            a.k_c(),
            b.k_c()
        );
        assert!(rel(a.traction, b.traction) < 1e-10);
    }
}

#[test]
fn local_exponent_tends_to_n_with_the_rate_of_the_curvature() {
    // -d ln|u|/d ln R = -er/ep = n + h eps + O(eps^2) on the invariant curve, eps = |u|/R:
    // the deviation from n decays like R^-(n+1), with prefactor h |u|/R.
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions {
        points: 41,
        r_max: 1000.0,
        ..Default::default()
    };
    let s = infinite(&law, Kernel::Virial, 0.3, &o);
    let c = far_field_curve(&law, Kernel::Virial).unwrap();
    let f = &s.fields;
    let n = s.n.unwrap();
    let (mut rs, mut devs) = (vec![], vec![]);
    for i in 0..f.r.len() {
        if f.r[i] >= 100.0 {
            let eps = -f.u[i] / f.r[i];
            let dev = f.local_exponent[i] - n;
            assert!(
                rel(dev, c.h * eps) < 2e-2 || (dev - c.h * eps).abs() < 1e-8,
                "R {}: {dev} vs {}",
                f.r[i],
                c.h * eps
            );
            rs.push(f.r[i]);
            devs.push(dev);
        }
    }
    let slope = loglog_slope(&rs, &devs);
    assert!((slope + (n + 1.0)).abs() < 0.02, "slope {slope}");
}

#[test]
fn decay_laws_of_order_and_density() {
    // eq:ff_k, eq:ff_rho: k - 1 ~ -(n+1) u/R, rho/rho0 - 1 ~ -(1-n) u/R; relative errors O(u/R).
    // At eta = 1 the first-order density excess vanishes and rho/rho0 - 1 ~ (n^2-n+1-h)(u/R)^2,
    // i.e. R^-4 (MODEL.md §6).
    for (eta, es) in [(0.05, 0.3), (1.0, 0.3), (1.0, f64::INFINITY)] {
        let law = PaperLaw::new(eta, es).unwrap();
        let c = far_field_curve(&law, Kernel::Virial).unwrap();
        let o = CellOptions {
            points: 31,
            r_max: 1000.0,
            ..Default::default()
        };
        let s = infinite(&law, Kernel::Virial, 0.3, &o);
        let f = &s.fields;
        let (mut rs, mut rho_ex) = (vec![], vec![]);
        for i in 0..f.r.len() {
            if f.r[i] < 100.0 {
                continue;
            }
            let eps = -f.u[i] / f.r[i];
            assert!(rel(f.k[i] - 1.0, c.anisotropy_excess(eps)) < 50.0 * eps * eps + 1e-9);
            assert!(
                rel(f.rho_excess[i], c.density_excess(eps)) < 50.0 * eps + 1e-9,
                "eta {eta} R {}",
                f.r[i]
            );
            rs.push(f.r[i]);
            rho_ex.push(f.rho_excess[i]);
        }
        let slope = loglog_slope(&rs, &rho_ex);
        let expected = if eta == 1.0 { -4.0 } else { -(c.n + 1.0) };
        assert!(
            (slope - expected).abs() < 0.02,
            "eta {eta}: slope {slope} vs {expected}"
        );
    }
    assert!((far_field::exponent(1.0).unwrap() - 1.0f64).abs() < 1e-15);
}

#[test]
fn traction_control_inverts_displacement_control() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions::default();
    let d = infinite(&law, Kernel::Virial, 0.25, &o);
    let t = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Traction(d.traction),
        Outer::Infinite,
        &o,
    )
    .unwrap();
    assert!(rel(t.contraction, 0.25) < 1e-11, "{}", t.contraction);
    let db = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Contraction(0.25),
        Outer::Fixed(55.0),
        &o,
    )
    .unwrap();
    let tb = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Traction(db.traction),
        Outer::Fixed(55.0),
        &o,
    )
    .unwrap();
    assert!(rel(tb.contraction, 0.25) < 1e-10, "{}", tb.contraction);
}

#[test]
fn bounded_disc_meets_its_outer_condition() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions {
        points: 21,
        r_max: 55.0,
        ..Default::default()
    };
    let s = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Contraction(0.3),
        Outer::Fixed(55.0),
        &o,
    )
    .unwrap();
    let f = &s.fields;
    assert!(rel(*f.r.last().unwrap(), 55.0) < 1e-14);
    assert!(
        f.u.last().unwrap().abs() < 1e-12,
        "u(R_out) = {}",
        f.u.last().unwrap()
    );
    assert!(rel(f.u[0], -0.3) < 1e-12);
    // The fixed rim stiffens the response: more traction than the infinite sheet.
    let inf = infinite(&law, Kernel::Virial, 0.3, &CellOptions::default());
    assert!(s.traction > inf.traction);
    assert!(s.n.is_none());
}

#[test]
fn traction_grows_superlinearly() {
    // Paper, Fig. cell_fields(c): Sigma_rr(Rc) grows superlinearly with uc.
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let us: Vec<f64> = (1..=20).map(|i| 0.3 * i as f64 / 20.0).collect();
    let curve = traction_curve(&law, Kernel::Virial, &us, &CellOptions::default()).unwrap();
    let ratios: Vec<f64> = curve.iter().map(|c| c.traction / c.contraction).collect();
    assert!(ratios.windows(2).all(|w| w[1] > w[0]));
    // Each curve point equals an individual solve.
    let single = infinite(&law, Kernel::Virial, us[7], &CellOptions::default());
    assert!(rel(curve[7].k_c(), single.k_c()) < 1e-12);
}

#[test]
fn bad_input_and_unreachable_loads() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions::default();
    for u in [0.0, 1.0, -0.1, f64::NAN] {
        assert!(matches!(
            solve_cell(
                &law,
                Kernel::Virial,
                CellLoad::Contraction(u),
                Outer::Infinite,
                &o
            ),
            Err(FiberError::OutOfRange {
                name: "contraction",
                ..
            })
        ));
    }
    assert!(matches!(
        solve_cell(
            &law,
            Kernel::Virial,
            CellLoad::Contraction(0.3),
            Outer::Fixed(1.0),
            &o
        ),
        Err(FiberError::OutOfRange { name: "outer", .. })
    ));
    assert!(matches!(
        solve_cell(
            &law,
            Kernel::Virial,
            CellLoad::Traction(-1.0),
            Outer::Infinite,
            &o
        ),
        Err(FiberError::OutOfRange {
            name: "traction",
            ..
        })
    ));
    // A traction no solution reaches: the radial fibers at the cell lock first.
    let r = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Traction(1e3),
        Outer::Infinite,
        &o,
    );
    assert!(
        matches!(
            r,
            Err(FiberError::BeyondLock { .. }) | Err(FiberError::NoConvergence { .. })
        ),
        "{r:?}"
    );
}

#[test]
fn tiny_loads_keep_a_tiny_locks_nonlinearity() {
    // eps* = 5.5e-112, far below the tiny-load threshold 1e-100: the answer at traction 5e-218
    // (scaled from 1e-100 with the law rescaled) must be the direct solve at 5e-130 (where
    // T/eps* ~ 1e-18: linear) scaled by 1e-88, on the disc and on the sheet, both kernels.
    // (Scaling without rescaling the law gave a contraction 1.5e-227, 13 500 times too small.)
    let law = PaperLaw::new(1.0, 5.5e-112).unwrap();
    let opts = CellOptions {
        points: 3,
        r_max: 10.0,
        ..CellOptions::default()
    };
    for kernel in [Kernel::Virial, Kernel::Unit] {
        for outer in [Outer::Fixed(55.0), Outer::Infinite] {
            let tiny = solve_cell(&law, kernel, CellLoad::Traction(5e-218), outer, &opts).unwrap();
            let direct =
                solve_cell(&law, kernel, CellLoad::Traction(5e-130), outer, &opts).unwrap();
            assert!(
                rel(tiny.contraction, direct.contraction * 1e-88) < 1e-12,
                "{kernel:?} {outer:?}: {} vs {}",
                tiny.contraction,
                direct.contraction * 1e-88
            );
            for (a, b) in tiny.fields.u.iter().zip(&direct.fields.u) {
                assert!(rel(*a, b * 1e-88) < 1e-10, "u {a} vs {}", b * 1e-88);
            }
            assert!(rel(tiny.fields.sigma_rr[0], 5e-218) < 1e-12);
            assert!(rel(tiny.fields.u[0], -tiny.contraction) < 1e-12);
        }
    }
}
