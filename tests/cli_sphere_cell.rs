//! The command line of the spherical cell (issue 12): `cell --dim 3` with the 2D cell's keys
//! (`s3`/`s3_c` in place of `s`/`s_c`), `limits --dim 3`, every law, adversarial arguments (one
//! line on stderr, exit code 2, no panic, no NaN on stdout).

mod common;
use serde_json::Value;

use common::run_cli as run;

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: stderr: {err}");
    assert!(!out.contains("NaN") && !out.contains("nan"), "{out}");
    serde_json::from_str(&out).expect("one JSON document")
}

/// Either a solution without NaN, or a one-line refusal with exit code 2 (never a panic).
fn answered(args: &[&str]) -> Option<Value> {
    let (code, out, err) = run(args);
    match code {
        0 => {
            assert!(
                !out.contains("NaN") && !out.contains("nan"),
                "{args:?}: {out}"
            );
            Some(serde_json::from_str(&out).expect("one JSON document"))
        }
        2 => {
            assert!(out.is_empty(), "{args:?} printed {out}");
            assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
            assert!(!err.contains("panicked"), "{err}");
            None
        }
        c => panic!("{args:?}: exit code {c}: {err}"),
    }
}

fn keys(v: &Value) -> Vec<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

#[test]
fn cell_dim3_keys_parallel_to_2d() {
    let base = [
        "cell",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--contraction",
        "0.3",
        "--points",
        "5",
        "--json",
    ];
    let two = json(&base);
    let mut a3 = base.to_vec();
    a3.extend(["--dim", "3"]);
    let three = json(&a3);
    let swap = |k: &str| match k {
        "s_c" => "s3_c".to_string(),
        "s" => "s3".to_string(),
        k => k.to_string(),
    };
    let want: Vec<String> = keys(&two).iter().map(|k| swap(k)).collect();
    assert_eq!(keys(&three), want);
    let want_f: Vec<String> = keys(&two["fields"]).iter().map(|k| swap(k)).collect();
    assert_eq!(keys(&three["fields"]), want_f);
    // n is n3; the boundary is the load.
    let n = three["n"].as_f64().unwrap();
    assert!((n - 0.98127251180659972298).abs() < 1e-14, "{n}"); // tools/ref_sphere_far_field.py
    assert_eq!(three["contraction"].as_f64().unwrap(), 0.3);
    assert_eq!(three["fields"]["s3"].as_array().unwrap().len(), 5);
}

#[test]
fn cell_dim3_bounded_traction_curve_and_formats() {
    let v = json(&[
        "cell",
        "--dim",
        "3",
        "--eta",
        "0.5",
        "--contraction",
        "0.1",
        "--outer",
        "5",
        "--points",
        "3",
        "--json",
    ]);
    assert!(v["n"].is_null() && v["amplitude"].is_null());
    let u = v["fields"]["u"].as_array().unwrap();
    assert!(u.last().unwrap().as_f64().unwrap().abs() < 1e-12);
    let t = json(&[
        "cell",
        "--dim",
        "3",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--traction",
        "0.05",
        "--json",
    ]);
    assert!(t["contraction"].as_f64().unwrap() > 0.0);
    let c = json(&[
        "cell",
        "--dim",
        "3",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--curve",
        "4",
        "--json",
    ]);
    assert_eq!(c["points"].as_array().unwrap().len(), 4);
    for f in ["table", "csv"] {
        let (code, out, err) = run(&[
            "cell",
            "--dim",
            "3",
            "--eta",
            "0.3",
            "--contraction",
            "0.2",
            "--points",
            "4",
            "--format",
            f,
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("s3"), "{out}");
    }
}

#[test]
fn cell_dim3_every_law() {
    for law in [
        vec!["--law", "linear"],
        vec!["--law", "paper", "--eta", "0.2", "--eps-star", "0.5"],
        vec!["--law", "paper", "--eta", "0.2", "--kernel", "unit"],
        vec![
            "--law",
            "saenopy",
            "--k",
            "1645",
            "--d0",
            "0.0008",
            "--lambda-s",
            "0.0075",
            "--ds",
            "0.033",
        ],
        vec!["--law", "saenopy", "--k", "2"],
    ] {
        let mut a = vec![
            "cell",
            "--dim",
            "3",
            "--contraction",
            "0.1",
            "--points",
            "4",
            "--json",
        ];
        a.extend(law.iter());
        let v = answered(&a).unwrap_or_else(|| panic!("{a:?} refused"));
        assert!(v["k_c"].as_f64().unwrap() > 1.0, "{a:?}");
    }
}

#[test]
fn limits_dim3() {
    let v = json(&[
        "limits",
        "--dim",
        "3",
        "--eta",
        "1",
        "--eps-star",
        "0.3",
        "--json",
    ]);
    let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    assert!((f("nu_c") - 0.25).abs() < 1e-14);
    assert!((f("e0_zz") - 1.0 / 6.0).abs() < 1e-14);
    assert_eq!(f("n3"), 2.0);
    assert!((f("fb_far") - 1.0 / 3f64.sqrt()).abs() < 1e-15);
    assert!((f("nu_lock") - 1.0 / 0.3).abs() < 1e-14);
    assert!((f("fb_lock") - 1.0 / 1.3).abs() < 1e-15);
    for k in [
        "eta",
        "eps_star",
        "alpha0_c",
        "fb_small",
        "rho_slope",
        "alpha0_far",
    ] {
        assert!(v[k].is_number(), "{k}");
    }
    // Without a lock, no lock keys; saenopy's law is eta = 1.
    let s = json(&[
        "limits", "--dim", "3", "--law", "saenopy", "--k", "2", "--json",
    ]);
    assert!(s.get("nu_lock").is_none() && s.get("fb_lock").is_none());
    assert!((s["e0_zz"].as_f64().unwrap() - 2.0 / 6.0).abs() < 1e-14);
    let (code, out, _) = run(&["limits", "--dim", "3", "--eta", "0.5"]);
    assert_eq!(code, 0);
    assert!(out.contains("n3"));
}

/// `limits --dim 3` prints the collapse stretch of stretch thinning: against
/// tools/ref_held_collapse.py (tests/data/held_collapse.json, mpmath); none with the unit kernel.
#[test]
fn limits_dim3_prints_the_held_collapse() {
    let data = common::load("held_collapse.json");
    let case = |name: &str| {
        data["cases"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["case"] == name)
            .unwrap_or_else(|| panic!("{name}"))
            .clone()
    };
    let num = |c: &serde_json::Value, key: &str| common::num(c, key).unwrap();
    let paper = case("paper_0.05_0.3");
    let v = json(&[
        "limits",
        "--dim",
        "3",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--json",
    ]);
    let lz = v["held_collapse"].as_f64().unwrap();
    assert!((lz / num(&paper, "lz_c") - 1.0).abs() < 1e-14, "{lz}");
    let x = v["held_collapse_reduced"].as_f64().unwrap();
    assert!((x / num(&paper, "reduced_c") - 1.0).abs() < 1e-13, "{x}");
    let linear = json(&["limits", "--dim", "3", "--law", "linear", "--json"]);
    let lz = linear["held_collapse"].as_f64().unwrap();
    assert!(
        (lz / num(&case("linear"), "lz_c") - 1.0).abs() < 1e-14,
        "{lz}"
    );
    assert!(linear.get("held_collapse_reduced").is_none());
    let unit = json(&[
        "limits", "--dim", "3", "--eta", "0.05", "--kernel", "unit", "--json",
    ]);
    assert!(unit.get("held_collapse").is_none(), "{unit}");
    assert!(unit["n3"].is_number());
}

#[test]
fn adversarial_arguments() {
    let refuse = |args: &[&str]| assert!(answered(args).is_none(), "{args:?} was answered");
    refuse(&["cell", "--dim", "4", "--eta", "0.5", "--contraction", "0.1"]);
    refuse(&["limits", "--dim", "1", "--eta", "0.5"]);
    refuse(&["cell", "--dim", "3", "--eta", "0", "--contraction", "0.1"]);
    refuse(&["cell", "--dim", "3", "--eta", "0.5", "--contraction", "1"]);
    refuse(&[
        "cell",
        "--dim",
        "3",
        "--eta",
        "0.5",
        "--contraction",
        "0.1",
        "--outer",
        "1",
    ]);
    // Answered or refused cleanly, never a panic or NaN.
    for a in [
        vec!["--eta", "1e-300", "--contraction", "0.3"],
        vec![
            "--eta",
            "1e-12",
            "--eps-star",
            "1e-12",
            "--contraction",
            "1e-12",
        ],
        vec![
            "--eta",
            "0.5",
            "--eps-star",
            "1e300",
            "--contraction",
            "0.3",
        ],
        vec![
            "--eta",
            "0.5",
            "--eps-star",
            "0.3",
            "--contraction",
            "1e-300",
        ],
        vec![
            "--eta",
            "0.5",
            "--eps-star",
            "0.3",
            "--traction",
            "1e-300",
            "--points",
            "2",
        ],
        vec![
            "--eta",
            "0.5",
            "--eps-star",
            "0.3",
            "--contraction",
            "0.999",
        ],
        vec!["--eta", "0.5", "--contraction", "0.999999"],
        vec![
            "--eta",
            "0.5",
            "--eps-star",
            "0.3",
            "--contraction",
            "0.3",
            "--outer",
            "1.000001",
        ],
        vec!["--eta", "0.5", "--contraction", "0.5", "--outer", "1.01"],
        vec!["--eta", "0.05", "--eps-star", "0.3", "--traction", "1e6"],
        vec!["--eta", "0.5", "--contraction", "0.3", "--outer", "1e12"],
    ] {
        let mut args = vec!["cell", "--dim", "3", "--json", "--points", "3"];
        args.extend(a.iter());
        if let Some(v) = answered(&args) {
            assert!(
                v["k_c"].as_f64().unwrap_or(f64::NAN).is_finite() || v["k_c"].is_null(),
                "{args:?}"
            );
        }
    }
}
