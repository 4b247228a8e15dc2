//! Stretch thinning in 3D (issue 12): `F = diag(lz, 1, lx)`, `y` held, `lx` from
//! `sigma_xx = 0`. Against the mpmath reference of tools/ref_uniaxial_held.py
//! (tests/data/uniaxial_held_reference.json: 20 digits, the sphere about the stretch axis, an
//! independent quadrature), the material-linear limit of MODEL.md §10 (`nu = 1/3`,
//! `E = 8/45`, `sigma_yy/e = 2/45`) with its rate, the equilibrium through the general-F
//! stress, the AD tangents against central differences, the Carlson `S3` against the
//! axisymmetric closed form, and the refusal in 2D. The collapse stretch (`held_collapse`)
//! against tools/ref_held_collapse.py (tests/data/held_collapse.json, 30 digits) and, for linear
//! fibers, the closed form `AGM(1, lz_c) = 3 pi/4`; `lx -> 0` linearly at the collapse (the rate);
//! the refusal beyond it.

mod common;
use common::{AD_FD_RTOL, load, num, rel};
use fibernet::kernel::Kernel;
use fibernet::kernel::general::stress_state;
use fibernet::kernel::sphere::principal_both;
use fibernet::problems::uniaxial_sphere::{
    HeldPoint, held_collapse, order_s3, order_s3_general, solve_held_sphere, sweep_held_sphere,
};
use fibernet::{
    AnyLaw, Dim, FiberError, LinearLaw, Model, PaperLaw, SaenopyLaw, Stretch, SweepOptions,
};

/// Records in `worst` the largest relative error of the named quantities of `h` against the
/// reference record `r` (a NaN counts as the worst).
fn see_held(worst: &mut (f64, String), h: &HeldPoint, r: &serde_json::Value, names: &[&str]) {
    let p = &h.point;
    for &name in names {
        let got = match name {
            "lambda_x" => p.lambda_x,
            "nu" => p.nu,
            "sigma_zz" => p.sigma_zz,
            "sigma_yy" => h.sigma_yy,
            "fb" => p.fb,
            "s3" => p.s,
            other => panic!("quantity {other}"),
        };
        let err = rel(got, num(r, name).unwrap());
        if err > worst.0 || err.is_nan() {
            *worst = (err, format!("{name} {r}: {got}"));
        }
    }
}

#[test]
fn points_match_reference() {
    let data = load("uniaxial_held_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 5);
    let mut worst = (0.0f64, String::new());
    for c in cases {
        let law: AnyLaw = PaperLaw::new(
            num(c, "eta").unwrap(),
            num(c, "eps_star").unwrap_or(f64::INFINITY),
        )
        .unwrap()
        .into();
        let v = num(c, "value").unwrap();
        let input = if c["input"] == "reduced" {
            Stretch::Reduced(v)
        } else {
            Stretch::Strain(v)
        };
        let h =
            solve_held_sphere(&law, Kernel::Virial, input).unwrap_or_else(|e| panic!("{c}: {e}"));
        let p = &h.point;
        see_held(
            &mut worst,
            &h,
            c,
            &["lambda_x", "nu", "sigma_zz", "sigma_yy", "fb", "s3"],
        );
        // The taut wedge about the held axis: fb = 1 - 2 alpha0/pi.
        assert!((p.fb - (1.0 - 2.0 * p.alpha0 / std::f64::consts::PI)).abs() < 1e-14);
    }
    eprintln!("WORST {:e} {}", worst.0, worst.1);
    assert!(worst.0 < 1e-12, "{:e} {}", worst.0, worst.1);
}

#[test]
fn material_linear_limit_and_rate() {
    // lambda = mu = 1/15: sigma_xx = lambda (e_z + e_x) + 2 mu e_x = 0 gives e_x = -e_z/3
    // (nu = 1/3), sigma_zz = (lambda + 2 mu) e_z + lambda e_x = (8/45) e_z,
    // sigma_yy = lambda (e_z + e_x) = (2/45) e_z. The deviation is linear in the strain (halving
    // the strain halves it).
    let p = |e: f64| solve_held_sphere(&LinearLaw, Kernel::Virial, Stretch::Strain(e)).unwrap();
    let (a, b) = (p(1e-3), p(5e-4));
    for (name, va, vb, want) in [
        ("nu", a.point.nu, b.point.nu, 1.0 / 3.0),
        ("e_zz", a.point.e_zz, b.point.e_zz, 8.0 / 45.0),
        (
            "sigma_yy/e",
            a.sigma_yy / 1e-3,
            b.sigma_yy / 5e-4,
            2.0 / 45.0,
        ),
    ] {
        let (da, db) = (va - want, vb - want);
        assert!(
            da.abs() < 1e-3 && rel(da / db, 2.0) < 2e-2,
            "{name}: {da} {db}"
        );
    }
    let t = p(1e-7);
    assert!(rel(t.point.nu, 1.0 / 3.0) < 1e-6);
    assert!(rel(t.point.e_tangent, 8.0 / 45.0) < 1e-6);
    assert!(rel(t.dsigma_yy, 2.0 / 45.0) < 1e-6);
}

#[test]
fn x_is_traction_free_and_tangents_are_exact() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for x in [0.2, 0.7] {
        let h = solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        let p = &h.point;
        let f = vec![
            vec![p.stretch, 0.0, 0.0],
            vec![0.0, 1.0, 0.0],
            vec![0.0, 0.0, p.lambda_x],
        ];
        let st = stress_state(&law, Kernel::Virial, &f).unwrap();
        assert!(rel(st.cauchy[0][0], p.sigma_zz) < 1e-12);
        assert!(rel(st.cauchy[1][1], h.sigma_yy) < 1e-12);
        assert!(
            (st.cauchy[2][2] / st.cauchy[0][0]).abs() < 1e-13,
            "{:e}",
            st.cauchy[2][2]
        );
        let d = 1e-6;
        let s = |e: f64| solve_held_sphere(&law, Kernel::Virial, Stretch::Strain(e)).unwrap();
        let (up, dn) = (s(p.strain + d), s(p.strain - d));
        let fd = (up.point.sigma_zz - dn.point.sigma_zz) / (2.0 * d);
        assert!(
            rel(p.e_tangent, fd) < AD_FD_RTOL,
            "AD {} vs FD {fd}",
            p.e_tangent
        );
        let fd = (up.sigma_yy - dn.sigma_yy) / (2.0 * d);
        assert!(
            rel(h.dsigma_yy, fd) < AD_FD_RTOL,
            "AD {} vs FD {fd}",
            h.dsigma_yy
        );
        let fd = (up.point.ln_lambda_x - dn.point.ln_lambda_x) / (2.0 * d);
        assert!(rel(p.dln_lambda_x, fd) < AD_FD_RTOL);
    }
}

#[test]
fn carlson_s3_joins_the_axisymmetric_closed_form() {
    for (lz, lx) in [
        (1.3, 0.8),
        (1.0 + 1e-9, 1.0 - 1e-9),
        (1.1, 1e-3),
        (0.9, 1.2),
        (1.05, 0.97),
    ] {
        let (a, b) = (order_s3_general([lz, lx, lx]), order_s3(lz, lx));
        assert!((a - b).abs() < 1e-14, "({lz}, {lx}): {a} vs {b}");
    }
    assert!(order_s3_general([1.0, 1.0, 1.0]).abs() < 1e-15);
}

#[test]
fn sweep_and_refusals() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    // To X = 0.8 (0.8 eps*), below the collapse at X = 0.9097 (NUMERICS.md §11).
    let pts = sweep_held_sphere(&law, Kernel::Virial, 6, 0.24).unwrap();
    assert_eq!(pts.len(), 6);
    for w in pts.windows(2) {
        assert!(w[1].point.lambda_x < w[0].point.lambda_x);
        assert!(w[1].point.sigma_zz > w[0].point.sigma_zz && w[1].sigma_yy > w[0].sigma_yy);
    }
    let model = Model::new(AnyLaw::from(law)).unwrap();
    assert!(matches!(
        model.uniaxial_held(Dim::Two, Stretch::Reduced(0.5)),
        Err(FiberError::Unsupported { .. })
    ));
    let opts = SweepOptions {
        points: 3,
        max_strain: Some(0.24),
    };
    assert!(matches!(
        model.sweep_held(Dim::Two, &opts),
        Err(FiberError::Unsupported { .. })
    ));
    assert_eq!(model.sweep_held(Dim::Three, &opts).unwrap().len(), 3);
}

#[test]
fn cli_held_adds_keys_and_refuses_2d() {
    let bin = env!("CARGO_BIN_EXE_fibernet");
    let run = |args: &[&str]| std::process::Command::new(bin).args(args).output().unwrap();
    let base = [
        "uniaxial",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--reduced",
        "0.5",
        "--json",
    ];
    let free = run(&[&base[..], &["--dim", "3"]].concat());
    let held = run(&[&base[..], &["--dim", "3", "--lateral", "held"]].concat());
    assert!(free.status.success() && held.status.success());
    let f: serde_json::Value = serde_json::from_slice(&free.stdout).unwrap();
    let h: serde_json::Value = serde_json::from_slice(&held.stdout).unwrap();
    for k in f.as_object().unwrap().keys() {
        assert!(h.get(k).is_some(), "held output lacks {k}");
    }
    for k in ["lambda_y", "sigma_yy", "dsigma_yy"] {
        assert!(h.get(k).is_some(), "{k}");
    }
    let two = run(&[&base[..], &["--lateral", "held"]].concat());
    assert!(!two.status.success());
    let err = String::from_utf8_lossy(&two.stderr);
    assert!(
        err.contains("two dimensions") && err.contains("extension"),
        "{err}"
    );
}

/// Gauss's arithmetic-geometric mean (the closed form of the linear law's collapse).
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..60 {
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        if an == a && bn == b {
            break;
        }
        (a, b) = (an, bn);
    }
    a
}

fn law_of(c: &serde_json::Value) -> AnyLaw {
    match c["law"].as_str().unwrap() {
        "paper" => PaperLaw::new(
            num(c, "eta").unwrap(),
            num(c, "eps_star").unwrap_or(f64::INFINITY),
        )
        .unwrap()
        .into(),
        "linear" => PaperLaw::material_linear().into(),
        "saenopy" => SaenopyLaw::new(
            num(c, "k").unwrap(),
            num(c, "d0"),
            num(c, "lambda_s"),
            num(c, "ds"),
        )
        .unwrap()
        .into(),
        other => panic!("law {other}"),
    }
}

#[test]
fn collapse_stretch_matches_reference_and_closed_form() {
    let data = load("held_collapse.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(!cases.is_empty());
    for c in cases {
        let law = law_of(c);
        let got = held_collapse(&law, Kernel::Virial).unwrap().unwrap();
        let want = num(c, "lz_c").unwrap();
        assert!(
            rel(got.stretch, want) < 1e-14,
            "{c}: {} vs {want}",
            got.stretch
        );
        assert!((got.stretch - 1.0 - got.strain).abs() <= f64::EPSILON * got.stretch);
        if let Some(x) = num(c, "reduced_c") {
            assert!(rel(got.reduced.unwrap(), x) < 1e-13, "{c}");
        }
    }
    // Linear fibers: I_x(lz, 0) = 1/3 - pi/(4 AGM(1, lz)).
    let lin = held_collapse(&PaperLaw::material_linear(), Kernel::Virial)
        .unwrap()
        .unwrap();
    let g = agm(1.0, lin.stretch);
    assert!(rel(g, 0.75 * std::f64::consts::PI) < 4e-16, "AGM {g}");
    // The unit kernel has no collapse.
    assert!(
        held_collapse(&PaperLaw::new(0.05, 0.3).unwrap(), Kernel::Unit)
            .unwrap()
            .is_none()
    );
}

/// `lx -> 0` linearly as `lz -> lz_c`: the ratio `lx/(lz_c - lz)` converges, its change shrinking
/// tenfold with each decade of `lz_c - lz` (an `O(lz_c - lz)` correction).
#[test]
fn lateral_stretch_vanishes_linearly_at_the_collapse() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let c = held_collapse(&law, Kernel::Virial).unwrap().unwrap();
    let ratio = |d: f64| {
        let p = solve_held_sphere(&law, Kernel::Virial, Stretch::Strain(c.strain - d)).unwrap();
        p.point.lambda_x / d
    };
    let r: Vec<f64> = [1e-3, 1e-4, 1e-5].iter().map(|&d| ratio(d)).collect();
    let (d1, d2) = ((r[1] - r[0]).abs(), (r[2] - r[1]).abs());
    assert!(d2 < 0.2 * d1, "ratios {r:?}");
    assert!(r[2] > 1.0 && r[2] < 100.0, "slope {}", r[2]);
}

#[test]
fn beyond_the_collapse_is_refused_and_sweeps_end_there() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let c = held_collapse(&law, Kernel::Virial).unwrap().unwrap();
    for e in [c.strain * (1.0 + 1e-9), 0.95 * 0.3, 0.999 * 0.3] {
        match solve_held_sphere(&law, Kernel::Virial, Stretch::Strain(e)) {
            Err(FiberError::HeldCollapse { collapse, .. }) => assert_eq!(collapse, c.stretch),
            other => panic!("strain {e}: {other:?}"),
        }
    }
    let msg = solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(0.95))
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("collapse stretch") && msg.contains("reduced"),
        "{msg}"
    );
    // The default sweep (no max_strain) ends just below the collapse; all its points solve.
    let model = Model::new(AnyLaw::from(law)).unwrap();
    let opts = SweepOptions {
        points: 12,
        max_strain: None,
    };
    let pts = model.sweep_held(Dim::Three, &opts).unwrap();
    let last = pts.last().unwrap().point;
    assert!(last.stretch < c.stretch && last.stretch > 1.0 + 0.99 * c.strain);
    assert!(last.lambda_x < 0.05 && last.lambda_x > 0.0);
    // An explicit max_strain beyond the collapse is refused, not clipped.
    let beyond = SweepOptions {
        points: 4,
        max_strain: Some(0.29),
    };
    assert!(matches!(
        model.sweep_held(Dim::Three, &beyond),
        Err(FiberError::HeldCollapse { .. })
    ));
    // Linear fibers (no lock): the default sweep also ends at the collapse.
    let lin = Model::new(AnyLaw::from(PaperLaw::material_linear())).unwrap();
    let pts = lin.sweep_held(Dim::Three, &opts).unwrap();
    assert!(pts.last().unwrap().point.stretch < 4.3088047073290070);
}

/// Held points and refusals at `X = 0.999, 0.99999, 0.9999999` for `eta = 0.5, 0.9`: eta 0.5
/// answers at 0.999 and refuses the other two with its collapse stretch (at
/// `X_c = 1 - 1.45e-5`, within the bracket the refusals imply); eta 0.9 answers all three (its
/// collapse is at `X = 1 - 8.8e-9`), with `lx` decreasing, `Sigma_zz` growing like `1/gap`, and
/// the equilibrium `I_x = 0` checked through the general-F stress (an independent path: the
/// deformation gradient's eigen-decomposition, then `principal`). Before, `X = 0.99999` failed
/// in the collapse's quadrature ("more than 20000 panels").
#[test]
fn near_lock_points_and_refusals() {
    let law = PaperLaw::new(0.5, 0.3).unwrap();
    let c = held_collapse(&law, Kernel::Virial).unwrap().unwrap();
    let xc = c.reduced.unwrap();
    assert!(xc > 0.999 && xc < 0.99999, "{xc}");
    let p = solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(0.999)).unwrap();
    assert!(p.point.lambda_x > 0.1 && p.point.lambda_x < 0.5);
    for x in [0.99999, 0.9999999] {
        match solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(x)) {
            Err(FiberError::HeldCollapse { collapse, .. }) => assert_eq!(collapse, c.stretch),
            other => panic!("X = {x}: {other:?}"),
        }
    }
    // Just below the collapse a point solves, with a small lateral stretch.
    let below = solve_held_sphere(&law, Kernel::Virial, Stretch::Strain(c.strain - 1e-9)).unwrap();
    assert!(below.point.lambda_x < 1e-2, "{}", below.point.lambda_x);
    let law = PaperLaw::new(0.9, 0.3).unwrap();
    let c9 = held_collapse(&law, Kernel::Virial).unwrap().unwrap();
    assert!(c9.reduced.unwrap() > 0.9999999 && c9.reduced.unwrap() < 1.0);
    let mut prev: Option<(f64, f64, f64)> = None;
    for x in [0.999, 0.99999, 0.9999999] {
        let h = solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(x)).unwrap();
        let p = h.point;
        let gap = 0.3 - 0.3 * x;
        let f = vec![
            vec![p.stretch, 0.0, 0.0],
            vec![0.0, 1.0, 0.0],
            vec![0.0, 0.0, p.lambda_x],
        ];
        let s = stress_state(&law, Kernel::Virial, &f).unwrap();
        assert!(
            s.cauchy[2][2].abs() < 1e-12 * s.cauchy[0][0].abs(),
            "X = {x}: sigma_xx {:e}",
            s.cauchy[2][2]
        );
        if let Some((lx, sz, g)) = prev {
            assert!(p.lambda_x < lx);
            // Sigma_zz = lz I_z/lx with I_z ~ 1/gap and lx falling: two decades of gap give
            // 50 to 500 times the stress (measured 185 and 316).
            let growth = p.sigma_zz / sz * gap / g;
            assert!(growth > 0.5 && growth < 5.0, "X = {x}: {growth}");
        }
        prev = Some((p.lambda_x, p.sigma_zz, gap));
    }
}

/// The held kernel itself at the lock's doorstep: `principal_both` at `F = diag(lz, 1, 1e-100)`
/// (the exact axial strain with the stretches) against the collapsed average `I_x(lz, 0)` of
/// tools/ref_held_near_lock.py (records `ix0`, mpmath at 24 digits checked at 30; the difference
/// between `lx = 1e-100` and `0` is `O(lx)`), at `X = 0.99999` (eta 0.5) and `X = 0.9999999`
/// (eta 0.9). With the gap formed by subtraction (before) the first was off by `5e-11`.
#[test]
fn held_kernel_near_lock_matches_collapsed_reference() {
    let data = load("held_near_lock.json");
    let recs: Vec<_> = data["records"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["kind"] == "ix0")
        .collect();
    assert!(!recs.is_empty());
    let mut worst = 0.0f64;
    for r in recs {
        let law = PaperLaw::new(num(r, "eta").unwrap(), 0.3).unwrap();
        let e1 = num(r, "e1").unwrap();
        let s = principal_both(
            &law,
            Kernel::Virial,
            [e1, 0.0, -1.0],
            [1.0 + e1, 1.0, 1e-100],
        )
        .unwrap();
        let err = rel(s.i[2], num(r, "ix0").unwrap());
        worst = worst.max(err);
        assert!(err < 1e-12, "{r}: {} ({err:e})", s.i[2]);
    }
    eprintln!("WORST held kernel near the lock {worst:e}");
}

/// A stiff buckled branch (`eta >= 0.5`, `eps* = 0.3`): the collapse lies within `1e-4` of the
/// lock, where the gap to the lock is the only precise measure. Against
/// tools/ref_held_near_lock.py (records `collapse`: mpmath located at 15 digits, polished at 20
/// and checked at 24, with the gap formed from its exact parts and a different variable and
/// rule from the library's): the gap `eps* - e_c` to `1e-16` absolute, i.e. within two
/// spacings (`5.6e-17`) of the doubles near `0.3` (measured: below one; with the root solver's
/// default tolerance, `4 eps`, it was `2.1e-16` at `eta = 0.9`), `lz_c` to `1e-15`. A record
/// without a root (its collapsed average still negative at the last double below the lock)
/// must be `None` here too.
#[test]
fn near_lock_collapse_matches_reference() {
    let data = load("held_near_lock.json");
    let recs: Vec<_> = data["records"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["kind"] == "collapse")
        .collect();
    assert!(recs.len() >= 3, "{} collapse records", recs.len());
    let mut worst = 0.0f64;
    for r in recs {
        let eta = num(r, "eta").unwrap();
        let law = PaperLaw::new(eta, 0.3).unwrap();
        let got = held_collapse(&law, Kernel::Virial).unwrap();
        let Some(delta_ref) = num(r, "delta_c") else {
            assert!(got.is_none(), "eta {eta}: {got:?}, the reference has none");
            continue;
        };
        let got = got.unwrap_or_else(|| panic!("eta {eta}: no collapse"));
        let delta = 0.3 - got.strain; // exact (Sterbenz)
        let abs_err = (delta - delta_ref).abs();
        eprintln!("eta {eta}: gap {delta:e}, reference {delta_ref:e}, error {abs_err:.2e}");
        worst = worst.max(abs_err);
        assert!(abs_err < 1e-16, "eta {eta}: gap {delta:e} vs {delta_ref:e}");
        assert!(
            rel(got.stretch, num(r, "lz_c").unwrap()) < 1e-15,
            "eta {eta}"
        );
    }
    eprintln!("WORST collapse gap error {worst:e}");
}

/// Held points from `X = 0.999` toward the lock, below their collapse (`eta = 0.9`:
/// `X_c = 1 - 8.8e-9`), against tools/ref_held_near_lock.py (records `point`: the 3D average
/// about the stretch axis, Gauss–Legendre in `phi`, tanh-sinh in `c` with geometric cuts toward
/// the lock and its gap formed from exact parts; mpmath at 20 digits checked at 24): `lambda_x`,
/// `nu`, `Sigma_zz`, `sigma_yy` and `fb` to 1e-12.
#[test]
fn near_lock_points_match_reference() {
    let data = load("held_near_lock.json");
    let recs: Vec<_> = data["records"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["kind"] == "point")
        .collect();
    assert!(recs.len() >= 2, "{} point records", recs.len());
    let mut worst = (0.0f64, String::new());
    for r in recs {
        let law = PaperLaw::new(num(r, "eta").unwrap(), 0.3).unwrap();
        let h = solve_held_sphere(&law, Kernel::Virial, Stretch::Reduced(num(r, "X").unwrap()))
            .unwrap_or_else(|e| panic!("{r}: {e}"));
        assert_eq!(
            h.point.strain,
            num(r, "e1").unwrap(),
            "the axial strain eps* X"
        );
        see_held(
            &mut worst,
            &h,
            r,
            &["lambda_x", "nu", "sigma_zz", "sigma_yy", "fb"],
        );
    }
    eprintln!("WORST held near the lock {:e} {}", worst.0, worst.1);
    assert!(worst.0 < 1e-12, "{:e} {}", worst.0, worst.1);
}

/// For a tiny `eta` the collapse comes at a tiny strain: the buckled fibers' collapsed stress,
/// `eta (1/3 - pi/4)`, is balanced by the taut cone about the stretch axis, whose contribution
/// grows like `(lz - 1)^(5/2)` (strain `lz - 1` times the cone's solid angle `(lz - 1)^(3/2)`),
/// so `lz_c - 1 ~ eta^(2/5)`. The local exponent between decades of `eta` approaches `2/5` at the
/// rate of the correction, `O(lz_c - 1)` (shrinking 10^(2/5)-fold per decade); down to
/// `eta = 1e-200`, whose collapse strain is near `1e-80` (`lz_c = 1` in doubles).
#[test]
fn tiny_eta_collapses_at_strain_eta_to_the_two_fifths() {
    let strain = |eta: f64| {
        held_collapse(&PaperLaw::new(eta, f64::INFINITY).unwrap(), Kernel::Virial)
            .unwrap()
            .unwrap()
            .strain
    };
    let etas = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12];
    let d: Vec<f64> = etas.iter().map(|&e| strain(e)).collect();
    let dev: Vec<f64> = d
        .windows(2)
        .map(|w| ((w[1] / w[0]).ln() / (1e-2f64).ln() - 0.4).abs())
        .collect();
    println!("strains {d:?}, |slope - 2/5| {dev:?}");
    for w in dev.windows(2) {
        assert!(w[1] < 0.5 * w[0], "{dev:?}");
    }
    assert!(dev[dev.len() - 1] < 1e-4, "{dev:?}");
    let tiny = strain(1e-200);
    let ratio = tiny / strain(1e-100) / 1e-40;
    assert!((ratio - 1.0).abs() < 1e-6, "{tiny:e}: {ratio}");
}
