//! Traction-free uniaxial stretch in 3D (issue 12): against the mpmath reference of
//! tools/ref_uniaxial_sphere.py (tests/data/uniaxial_sphere_reference.json, 30 digits), the
//! material-linear limit of MODEL.md §10 (`nu = 1/4`, `E = 1/6`) with its rate, the equilibrium
//! (`sigma_xx = 0`) through the general-F stress, the AD path tangent against central
//! differences, and the S3 closed form against quadrature.

mod common;
use common::{AD_FD_RTOL, load, num, rel};
use fibernet::kernel::Kernel;
use fibernet::kernel::general::stress_state;
use fibernet::problems::uniaxial_sphere::{order_s3, solve_uniaxial_sphere, sweep_uniaxial_sphere};
use fibernet::{AnyLaw, Dim, FiberError, LinearLaw, Model, PaperLaw, SaenopyLaw, Stretch};

fn law_of(c: &serde_json::Value) -> AnyLaw {
    match c["law"].as_str().unwrap() {
        "paper" => PaperLaw::new(
            num(c, "eta").unwrap(),
            num(c, "eps_star").unwrap_or(f64::INFINITY),
        )
        .unwrap()
        .into(),
        _ => SaenopyLaw::new(
            num(c, "k").unwrap(),
            num(c, "d0"),
            num(c, "lambda_s"),
            num(c, "ds"),
        )
        .unwrap()
        .into(),
    }
}

#[test]
fn points_match_reference() {
    let data = load("uniaxial_sphere_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 8);
    let mut worst = (0.0f64, String::new());
    for c in cases {
        let law = law_of(c);
        let v = num(c, "value").unwrap();
        let input = if c["input"] == "reduced" {
            Stretch::Reduced(v)
        } else {
            Stretch::Strain(v)
        };
        let p = solve_uniaxial_sphere(&law, Kernel::Virial, input)
            .unwrap_or_else(|e| panic!("{c}: {e}"));
        for (name, got, key) in [
            ("lambda_x", p.lambda_x, "lambda_x"),
            ("nu", p.nu, "nu"),
            ("sigma_zz", p.sigma_zz, "sigma_zz"),
            ("s3", p.s, "s3"),
        ] {
            let err = rel(got, num(c, key).unwrap());
            if err > worst.0 {
                worst = (err, format!("{name} {c}: {got}"));
            }
        }
    }
    eprintln!("WORST {:e} {}", worst.0, worst.1);
    assert!(worst.0 < 1e-11, "{:e} {}", worst.0, worst.1);
}

#[test]
fn material_linear_limit_and_rate() {
    // nu = lambda/(2(lambda + mu)) = 1/4, E = mu(3 lambda + 2 mu)/(lambda + mu) = 1/6 with
    // lambda = mu = 1/15; the deviation is linear in the strain (rate asserted: halving the
    // strain halves it).
    let p = |e: f64| solve_uniaxial_sphere(&LinearLaw, Kernel::Virial, Stretch::Strain(e)).unwrap();
    let (a, b) = (p(1e-3), p(5e-4));
    let (da, db) = (a.nu - 0.25, b.nu - 0.25);
    assert!(da.abs() < 1e-3 && rel(da / db, 2.0) < 1e-2, "{da} {db}");
    let (ea, eb) = (a.e_zz - 1.0 / 6.0, b.e_zz - 1.0 / 6.0);
    assert!(ea.abs() < 1e-3 && rel(ea / eb, 2.0) < 1e-2, "{ea} {eb}");
    let t = p(1e-7);
    assert!(rel(t.nu, 0.25) < 1e-6 && rel(t.e_zz, 1.0 / 6.0) < 1e-6);
    assert!(rel(t.e_tangent, 1.0 / 6.0) < 1e-6);
    // The paper's law at small strain has eta = c(0-)/c(0+) < 1: nu above the linear 1/4.
    let q = solve_uniaxial_sphere(
        &PaperLaw::new(0.05, 0.3).unwrap(),
        Kernel::Virial,
        Stretch::Strain(1e-6),
    )
    .unwrap();
    assert!(q.nu > 0.25);
}

#[test]
fn sides_are_traction_free_and_tangent_is_exact() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for x in [0.1, 0.5, 0.9] {
        let p = solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        let f = vec![
            vec![p.stretch, 0.0, 0.0],
            vec![0.0, p.lambda_x, 0.0],
            vec![0.0, 0.0, p.lambda_x],
        ];
        let st = stress_state(&law, Kernel::Virial, &f).unwrap();
        assert!(rel(st.cauchy[0][0], p.sigma_zz) < 1e-12);
        assert!(
            (st.cauchy[1][1] / st.cauchy[0][0]).abs() < 1e-13,
            "{:e}",
            st.cauchy[1][1]
        );
        // dSigma_zz/dlz along the path, by central differences of solved points.
        let h = 1e-6;
        let s = |e: f64| {
            solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Strain(e))
                .unwrap()
                .sigma_zz
        };
        let fd = (s(p.strain + h) - s(p.strain - h)) / (2.0 * h);
        assert!(
            rel(p.e_tangent, fd) < AD_FD_RTOL,
            "AD {} vs FD {fd}",
            p.e_tangent
        );
    }
}

#[test]
fn s3_closed_form_matches_quadrature() {
    for (lz, lx) in [
        (1.3, 0.8),
        (1.0 + 1e-9, 1.0 - 1e-9),
        (1.1, 1e-3),
        (0.9, 1.2),
        (1.05, 0.97),
    ] {
        let n = 200_000;
        let h = 1.0 / n as f64;
        let q: f64 = (0..n)
            .map(|i| {
                let c: f64 = (i as f64 + 0.5) * h;
                let ct2 = lz * lz * c * c / (lz * lz * c * c + lx * lx * (1.0 - c * c));
                (1.5 * ct2 - 0.5) * h
            })
            .sum();
        let s = order_s3(lz, lx);
        assert!((s - q).abs() < 1e-9, "S3({lz}, {lx}) = {s} vs {q}");
    }
}

#[test]
fn sweep_to_the_lock_and_errors() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let pts = sweep_uniaxial_sphere(&law, Kernel::Virial, 12, 0.3).unwrap();
    assert_eq!(pts.len(), 12);
    for w in pts.windows(2) {
        assert!(w[1].lambda_x < w[0].lambda_x && w[1].s > w[0].s && w[1].sigma_zz > w[0].sigma_zz);
    }
    let model = Model::new(AnyLaw::from(law)).unwrap();
    let p = model
        .uniaxial_in(Dim::Three, Stretch::Reduced(0.999))
        .unwrap();
    assert!(p.lambda_x > 0.0 && p.lambda_x < pts[11].lambda_x);
    assert!(matches!(
        model.uniaxial_in(Dim::Three, Stretch::Axial(1.3)),
        Err(FiberError::StretchOutOfRange { .. })
    ));
    assert!(matches!(
        model.uniaxial_in(Dim::Three, Stretch::Reduced(f64::NAN)),
        Err(FiberError::ReducedOutOfRange { .. })
    ));
}

#[test]
fn small_strain_closed_forms_match_the_solver() {
    // analytic::sphere: nu_c, E0_zz from the quintic 1 - 5 c0^2 + (1 - eta) c0^3 (5 - c0^2) = 0
    // (derivation in the module docs), against solved points at small strain, with the rate
    // (the deviation halves with the strain).
    use fibernet::analytic::sphere::{e0_zz, nu_c};
    for eta in [0.05, 0.3, 0.7, 1.0] {
        let law = PaperLaw::new(eta, f64::INFINITY).unwrap();
        let p = |e: f64| solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Strain(e)).unwrap();
        let (nu, e0) = (nu_c(eta).unwrap(), e0_zz(eta).unwrap());
        let (a, b) = (p(2e-4), p(1e-4));
        let (da, db) = (a.nu - nu, b.nu - nu);
        assert!(
            rel(da / db, 2.0) < 2e-2,
            "eta {eta}: nu deviations {da} {db}"
        );
        let (ea, eb) = (a.e_zz - e0, b.e_zz - e0);
        assert!(
            rel(ea / eb, 2.0) < 2e-2,
            "eta {eta}: E deviations {ea} {eb}"
        );
        let t = p(1e-8);
        assert!(rel(t.nu, nu) < 1e-6, "eta {eta}: {} vs {nu}", t.nu);
        assert!(rel(t.e_zz, e0) < 1e-6, "eta {eta}: {} vs {e0}", t.e_zz);
    }
    assert!(matches!(nu_c(0.0), Err(FiberError::EtaOutOfRange { .. })));
}

/// Near the lock the lateral stretch falls far below `1e-12` (`3.6e-30` at `eta = 0.01`,
/// `X = 1 - 1e-10`). Against tools/ref_uniaxial_thin.py (tests/data/uniaxial_thin_reference.json:
/// mpmath at 30 digits checked at 36, in the variable `c = a sinh t` that opens the layer at
/// `c = 0`, with the lock gap formed from its exact parts): `lambda_x`, `nu`, `Sigma_zz`, `S3`
/// and `fb` to 1e-11, as the points above.
#[test]
fn thin_points_near_the_lock_match_reference() {
    let data = load("uniaxial_thin_reference.json");
    let recs = data["records"].as_array().unwrap();
    assert!(recs.len() >= 4);
    let mut worst = (0.0f64, String::new());
    let mut each = [0.0f64; 6];
    for c in recs {
        let law = law_of(c);
        let x = num(c, "value").unwrap();
        let p = solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Reduced(x))
            .unwrap_or_else(|e| panic!("{c}: {e}"));
        assert_eq!(p.strain, num(c, "e1").unwrap(), "the axial strain eps* X");
        for (q, (name, got)) in [
            ("lambda_x", p.lambda_x),
            ("ln_lambda_x", p.ln_lambda_x),
            ("nu", p.nu),
            ("sigma_zz", p.sigma_zz),
            ("s3", p.s),
            ("fb", p.fb),
        ]
        .into_iter()
        .enumerate()
        {
            let err = rel(got, num(c, name).unwrap());
            each[q] = each[q].max(err);
            if err > worst.0 || err.is_nan() {
                worst = (err, format!("{name} {c}: {got}"));
            }
        }
    }
    let each: Vec<String> = each.iter().map(|e| format!("{e:.1e}")).collect();
    eprintln!("WORST per quantity (lambda_x, ln lambda_x, nu, sigma_zz, s3, fb): {each:?}");
    eprintln!("WORST {:e} {}", worst.0, worst.1);
    assert!(worst.0 < 1e-11, "{:e} {}", worst.0, worst.1);
}

/// Below `lx = 1e-12` (issue 12): near the lock `lx ~ delta^gamma` with
/// `gamma = 2 eps*^3/(eta (1 + eps*)^2)` (MODEL.md §11, "The 3D lock"), so for `eta = 0.01`
/// (`gamma = 3.195`) `X = 1 - 1e-10` needs `lx = 3.6e-30`, which the solver refused before
/// (`LN_LX_MIN = ln 1e-12`). The local slope `d ln lx/d ln delta` between decades of the gap
/// approaches `gamma` (closed form, no reference needed), at both `eta = 0.01` and `0.05`,
/// with the difference shrinking by at least tenfold per two decades (the rate).
#[test]
fn lateral_stretch_below_1e_12_follows_the_lock_power_law() {
    for eta in [0.01, 0.05] {
        let law = PaperLaw::new(eta, 0.3).unwrap();
        let gamma = 2.0 * 0.3f64.powi(3) / (eta * 1.3f64.powi(2));
        let ln_lx = |k: i32| {
            let x = 1.0 - 10f64.powi(-k);
            let p = solve_uniaxial_sphere(&law, Kernel::Virial, Stretch::Reduced(x))
                .unwrap_or_else(|e| panic!("eta {eta}, X = 1 - 1e-{k}: {e}"));
            (p.ln_lambda_x, (0.3 - 0.3 * x).ln())
        };
        let pts: Vec<(f64, f64)> = [6, 8, 10, 12, 14].iter().map(|&k| ln_lx(k)).collect();
        let slopes: Vec<f64> = pts
            .windows(2)
            .map(|w| (w[1].0 - w[0].0) / (w[1].1 - w[0].1))
            .collect();
        let errs: Vec<f64> = slopes.iter().map(|s| (s - gamma).abs()).collect();
        for w in errs.windows(2) {
            assert!(w[1] < 0.1 * w[0] || w[1] < 1e-9, "eta {eta}: {errs:?}");
        }
        assert!(
            errs[3] < 1e-9,
            "eta {eta}: slopes {slopes:?}, gamma {gamma}"
        );
        if eta == 0.01 {
            assert!(pts[2].0 < (1e-20f64).ln(), "lx {}", pts[2].0.exp());
        }
    }
}
