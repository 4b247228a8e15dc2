//! The spherical cell (issue 12): the far-field exponent `n3(eta)` against its mpmath reference
//! and its `eta -> 0`, `eta -> 1` laws with their rates; the kernel's flow against the septic;
//! the spherical cell against the linear-elastic sphere, against an independent solver
//! (`tools/ref_sphere_cell.py`), the finite sphere, traction control and bad input.

mod common;
use common::rel;
use fibernet::analytic::sphere_far_field as ff3;
use fibernet::problems::cell::{
    CellLoad, CellOptions, CellSolution, Outer, solve_cell_in, traction_curve_in,
};
use fibernet::{Dim, FiberError, Kernel, LinearLaw, PaperLaw};

fn sphere(law: &PaperLaw, load: CellLoad, outer: Outer, opts: &CellOptions) -> CellSolution {
    solve_cell_in(law, Kernel::Virial, Dim::Three, load, outer, opts).unwrap()
}

/// `tools/ref_sphere_far_field.py` (mpmath, 40 digits; quadrature of the linearized stress over
/// the sphere and a root of the equilibrium in `n`, independent of the septic): `(eta, n3,
/// fb_far)`.
const N3_REF: [(f64, f64, f64); 10] = [
    (1.0, 2.0, 0.57735026918962576451),
    (0.99, 1.9935670738973038203, 0.57797027508386355014),
    (0.9, 1.9339708232602660909, 0.58381077290493691594),
    (0.5, 1.6180339887498948482, 0.6180339887498948482),
    (0.3, 1.4054966032916441694, 0.64475931617100734946),
    (0.1, 1.0973248260306523321, 0.69050551435266774711),
    (0.05, 0.98127251180659972298, 0.71044079717134471797),
    (0.01, 0.85526876729082425106, 0.73416991392542224454),
    (1e-3, 0.81861383054969135979, 0.74153175744716961366),
    (1e-6, 0.81423391999836006532, 0.74242631819419844991),
];
/// `n3` at `eta = 1e-30` from the same script: the limit `n3(0)` to its digits.
const N3_ZERO_REF: f64 = 0.81422949995311174503;

#[test]
fn n3_against_mpmath_reference() {
    for (eta, n3, fb) in N3_REF {
        let got = ff3::exponent(eta).unwrap();
        assert!(rel(got, n3) < 4e-15, "eta {eta}: {got} vs {n3}");
        assert!(rel(ff3::fb_far(eta).unwrap(), fb) < 4e-15);
        // The cone: tan^2 alpha0 = n3.
        assert!(rel(ff3::alpha0_far(eta).unwrap().tan().powi(2), n3) < 1e-14);
    }
    assert!(rel(ff3::exponent_at_zero_eta(), N3_ZERO_REF) < 4e-15);
    assert!(rel(ff3::exponent(1e-30).unwrap(), N3_ZERO_REF) < 4e-15);
}

#[test]
fn n3_exact_values() {
    // eta = 1: the linear-elastic sphere u ~ R^-2, exactly; eta = 1/2: the golden ratio.
    assert_eq!(ff3::exponent(1.0).unwrap(), 2.0);
    let phi = 0.5 * (1.0 + 5f64.sqrt());
    assert!(rel(ff3::exponent(0.5).unwrap(), phi) < 4e-16);
    assert!(rel(ff3::fb_far(1.0).unwrap(), 1.0 / 3f64.sqrt()) < 4e-16);
}

#[test]
fn septic_root_is_unique() {
    // A sign scan of P(c) over c in (0, 1): exactly one sign change for every eta.
    for eta in [
        1e-12, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.5, 0.8, 0.95, 0.999, 1.0,
    ] {
        let mut changes = 0;
        let mut prev = ff3::far_field_residual(eta, 0.0);
        for i in 1..=20_000 {
            let v = ff3::far_field_residual(eta, i as f64 / 20_000.0);
            if (v > 0.0) != (prev > 0.0) {
                changes += 1;
            }
            prev = v;
        }
        assert_eq!(changes, 1, "eta {eta}");
    }
}

#[test]
fn n3_rates_near_one_and_zero() {
    // eta -> 1: n3 = 2 - (10 sqrt 3/27)(1 - eta) + O((1 - eta)^2): the error of the law falls
    // fourfold per halving of 1 - eta.
    let err1 =
        |d: f64| (ff3::exponent(1.0 - d).unwrap() - ff3::exponent_eta_near_one(1.0 - d)).abs();
    for d in [1e-2, 4e-3, 1e-3] {
        let r = err1(d) / err1(d / 2.0);
        assert!((r - 4.0).abs() < 0.05, "1 - eta = {d}: ratio {r}");
    }
    // eta -> 0: n3 = n3(0) + n3'(0) eta + O(eta^2), n3(0) from the mpmath reference.
    let err0 = |e: f64| (ff3::exponent(e).unwrap() - ff3::exponent_small_eta(e)).abs();
    for e in [2e-3, 1e-3, 5e-4] {
        let r = err0(e) / err0(e / 2.0);
        assert!((r - 4.0).abs() < 0.1, "eta = {e}: ratio {r}");
    }
    // The slope against the reference's finite difference at eta = 1e-6.
    let slope_ref = (N3_REF[9].1 - N3_ZERO_REF) / 1e-6;
    assert!(rel(ff3::exponent_slope_at_zero_eta(), slope_ref) < 1e-5);
    // n3 > 1/2 for every eta: the decaying ray is the unique decaying solution (module docs).
    assert!(ff3::exponent_at_zero_eta() > 0.5);
}

#[test]
fn kernel_flow_reproduces_the_septic() {
    // G(0) = -n3 (n3 + 1) from the sphere kernel's flow on the far-field curve: the derivation of
    // the septic (small-strain moments, equilibrium with its factor 2) against the full kernel.
    for eta in [0.05, 0.3, 0.7, 1.0] {
        let law = PaperLaw::new(eta, 0.3).unwrap();
        // The curve is what the infinite-medium solver starts on; its n is the septic's.
        let sol = sphere(
            &law,
            CellLoad::Contraction(1e-3),
            Outer::Infinite,
            &CellOptions {
                points: 3,
                r_max: 1000.0,
                ..CellOptions::default()
            },
        );
        let n3 = ff3::exponent(eta).unwrap();
        assert_eq!(sol.n.unwrap(), n3);
        // The local exponent tends to n3 far out.
        let le = sol.fields.local_exponent[2];
        assert!((le - n3).abs() < 1e-5, "eta {eta}: {le} vs {n3}");
    }
}

#[test]
fn linear_elastic_sphere_at_small_load() {
    // Material-linear, small contraction: u = -uc (R/Rc)^-2, sigma_rr(Rc) = 4 mu uc with
    // mu = 1/15 (MODEL.md §10), rho/rho0 - 1 = O(uc^2) (first order vanishes at n3 = 2).
    let uc = 1e-7;
    let s = solve_cell_in(
        &LinearLaw,
        Kernel::Virial,
        Dim::Three,
        CellLoad::Contraction(uc),
        Outer::Infinite,
        &CellOptions {
            points: 5,
            r_max: 10.0,
            ..CellOptions::default()
        },
    )
    .unwrap();
    assert!(rel(s.traction, 4.0 * uc / 15.0) < 1e-6, "{}", s.traction);
    assert!(rel(s.lambda_r_c() - 1.0, 2.0 * uc) < 1e-6);
    assert!(rel(s.amplitude.unwrap(), uc) < 1e-6);
    for (r, u) in s.fields.r.iter().zip(&s.fields.u) {
        assert!(rel(*u, -uc / (r * r)) < 1e-6, "R {r}: {u}");
    }
    assert!(s.fields.rho_excess[0].abs() < 1e2 * uc * uc);
    // S3 ~ (2/5)(k - 1) at small strain.
    let k1 = s.fields.k[0] - 1.0;
    assert!(rel(s.fields.s[0], 0.4 * k1) < 1e-5);
}

#[test]
fn finite_sphere_tends_to_infinite_medium() {
    let law = PaperLaw::new(0.3, 0.3).unwrap();
    let inf = sphere(
        &law,
        CellLoad::Contraction(0.2),
        Outer::Infinite,
        &CellOptions::default(),
    );
    let mut prev = f64::INFINITY;
    for r_out in [10.0, 100.0, 1000.0] {
        let fin = sphere(
            &law,
            CellLoad::Contraction(0.2),
            Outer::Fixed(r_out),
            &CellOptions::default(),
        );
        let d = (fin.traction - inf.traction).abs();
        assert!(d < prev, "R_out {r_out}: {d}");
        prev = d;
    }
    assert!(prev < 1e-3 * inf.traction);
}

#[test]
fn traction_control_inverts_contraction() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for outer in [Outer::Infinite, Outer::Fixed(20.0)] {
        let a = sphere(
            &law,
            CellLoad::Contraction(0.3),
            outer,
            &CellOptions::default(),
        );
        let b = sphere(
            &law,
            CellLoad::Traction(a.traction),
            outer,
            &CellOptions::default(),
        );
        assert!(
            rel(b.contraction, 0.3) < 1e-9,
            "{outer:?}: {}",
            b.contraction
        );
    }
    // The curve: one integration, the same points.
    let c = traction_curve_in(
        &law,
        Kernel::Virial,
        Dim::Three,
        &[0.1, 0.3],
        &CellOptions::default(),
    )
    .unwrap();
    let a = sphere(
        &law,
        CellLoad::Contraction(0.3),
        Outer::Infinite,
        &CellOptions::default(),
    );
    assert!(rel(c[1].traction, a.traction) < 1e-10);
}

#[test]
fn bad_input_is_refused() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let o = CellOptions::default();
    let run = |load, outer| solve_cell_in(&law, Kernel::Virial, Dim::Three, load, outer, &o);
    assert!(matches!(
        run(CellLoad::Contraction(1.0), Outer::Infinite),
        Err(FiberError::OutOfRange { .. })
    ));
    assert!(matches!(
        run(CellLoad::Contraction(0.3), Outer::Fixed(1.0)),
        Err(FiberError::OutOfRange { .. })
    ));
    assert!(matches!(
        run(CellLoad::Traction(-1.0), Outer::Infinite),
        Err(FiberError::OutOfRange { .. })
    ));
}

#[test]
fn lock_limits_in_3d() {
    // 3D uniaxial stretch toward the lock: fb = c0 with c0^2 = (1 - lx^2)/(lz^2 - lx^2) (so
    // fb -> 1/(1 + eps*) = analytic::sphere_far_field::fb_lock as lx -> 0), nu = (1 - lx)/(lz - 1)
    // -> 1/eps*. lx -> 0 only as a power of delta = 1 + eps* - lz: the taut average grows like
    // (R*/L^3) ln(1/delta), the buckled one like (eta/(2L)) ln(1/lx), so
    // d ln lx/d ln delta -> gamma = 2 eps*^3/(eta L^2) (MODEL.md §11): 0.639 here.
    use fibernet::Stretch;
    use fibernet::problems::uniaxial_sphere::solve_uniaxial_sphere;
    let (eta, es) = (0.05, 0.3);
    let law = PaperLaw::new(eta, es).unwrap();
    let fbl = ff3::fb_lock(es).unwrap();
    assert_eq!(fbl, 1.0 / 1.3);
    let gamma = 2.0 * es.powi(3) / (eta * (1.0 + es) * (1.0 + es));
    let mut pts = Vec::new();
    let mut prev = (f64::INFINITY, f64::INFINITY);
    for x in [0.99, 0.999, 0.9999, 0.99999] {
        let p = solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        let lz = 1.0 + es * x;
        let (lx, fb) = (p.lambda_x, p.fb);
        let c0 = ((1.0 - lx * lx) / ((lz - lx) * (lz + lx))).sqrt();
        assert!((fb - c0).abs() < 1e-12, "X {x}: fb {fb} vs c0 {c0}");
        let (dfb, dnu) = ((fb - fbl).abs(), (p.nu - 1.0 / es).abs());
        assert!(
            dfb < prev.0 && dnu < prev.1,
            "X {x}: lx {lx}, fb {fb}, nu {}",
            p.nu
        );
        prev = (dfb, dnu);
        pts.push(((es * (1.0 - x)).ln(), lx.ln()));
    }
    let slope = |i: usize| (pts[i + 1].1 - pts[i].1) / (pts[i + 1].0 - pts[i].0);
    let (s1, s2) = (slope(1), slope(2));
    // The slope approaches gamma, closer at the smaller gaps.
    assert!(
        (s2 - gamma).abs() < 0.1 * gamma,
        "slopes {s1}, {s2} vs {gamma}"
    );
    assert!(
        (s2 - gamma).abs() < (s1 - gamma).abs(),
        "slopes {s1}, {s2} vs {gamma}"
    );
}

/// `tools/ref_sphere_cell.py` (NumPy: nominal-stress equilibrium, 40-point Gauss-Legendre sides
/// of the cone, complex-step derivatives, RK4 on graded meshes with two Richardson
/// extrapolations, secant shooting): `(eta, eps*, load, outer, lambda_r(Rc), sigma_rr(Rc),
/// uc/Rc, u(2 Rc)/Rc)`; the infinite-medium cases at `eta = 0.5` and 1 (`n3 >= 1.6`, where the
/// interior value `u(2 Rc)` converges slowest) with `FINE=1` (the step levels halved).
const CELL_REF: [(f64, f64, CellLoad, Outer, [f64; 4]); 6] = [
    (
        0.05,
        0.3,
        CellLoad::Contraction(0.3),
        Outer::Infinite,
        [
            1.1656238917232382,
            0.09750455906677466,
            0.3,
            -0.1875082853022374,
        ],
    ),
    (
        0.5,
        0.3,
        CellLoad::Contraction(0.2),
        Outer::Infinite,
        [
            1.174002179038745,
            0.09796213139606466,
            0.2,
            -0.09165324240349632,
        ],
    ),
    (
        1.0,
        f64::INFINITY,
        CellLoad::Contraction(0.3),
        Outer::Infinite,
        [
            1.5176928512607868,
            0.1741629827295482,
            0.3,
            -0.08277896993998068,
        ],
    ),
    (
        0.05,
        0.3,
        CellLoad::Traction(0.05),
        Outer::Infinite,
        [
            1.1353032306514195,
            0.05,
            0.21376757787789621,
            -0.12736464340942066,
        ],
    ),
    (
        0.05,
        0.3,
        CellLoad::Contraction(0.3),
        Outer::Fixed(10.0),
        [
            1.1815860202772577,
            0.13415348338998911,
            0.3,
            -0.1725884027484745,
        ],
    ),
    (
        0.5,
        f64::INFINITY,
        CellLoad::Contraction(0.1),
        Outer::Fixed(5.0),
        [
            1.159629182084027,
            0.027814157337777094,
            0.1,
            -0.02999815881359867,
        ],
    ),
];

#[test]
fn spherical_cell_against_independent_solver() {
    let (mut worst, mut worst_u2) = (0.0f64, 0.0f64);
    for (eta, es, load, outer, want) in CELL_REF {
        let law = PaperLaw::new(eta, es).unwrap();
        let s = sphere(&law, load, outer, &CellOptions::default());
        let u2 = s.fields_at(&law, Kernel::Virial, &[2.0]).unwrap().u[0];
        let got = [s.lambda_r_c(), s.traction, s.contraction, u2];
        let errs: Vec<f64> = got.iter().zip(want).map(|(g, w)| rel(*g, w)).collect();
        let shown: Vec<String> = errs.iter().map(|e| format!("{e:.1e}")).collect();
        println!(
            "eta {eta}, eps* {es}, {load:?}, {outer:?}: {}",
            shown.join(", ")
        );
        worst = errs[..3].iter().fold(worst, |a, &b| a.max(b));
        worst_u2 = worst_u2.max(errs[3]);
    }
    println!("worst relative difference against tools/ref_sphere_cell.py: {worst:.1e}");
    assert!(worst < 1e-10);
    println!("worst for u(2 Rc): {worst_u2:.1e}");
    assert!(worst_u2 < 1e-10);
}
