//! The command line of issue 12: `stress`, `shear`, `extension`, `uniaxial --dim 3`,
//! `--law saenopy` (INTERFACE.md keys; one-line errors, exit code 2, nothing on stdout).

mod common;
use serde_json::Value;

use common::run_cli as run;

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "stderr: {err}");
    serde_json::from_str(&out).expect("one JSON document")
}

fn refused(args: &[&str], needle: &str) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?} printed {out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains(needle), "{args:?}: {err}");
}

const COLLAGEN: [&str; 10] = [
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
];

#[test]
fn stress_keys_and_values() {
    let v = json(&[
        "stress",
        "--dim",
        "3",
        "--deformation",
        "1.15,0,0;0,0.95,0;0,0,0.8",
        "--eta",
        "0.05",
        "--eps-star",
        "0.3",
        "--json",
    ]);
    for k in ["energy", "piola", "cauchy", "principal_stretches", "fb"] {
        assert!(v.get(k).is_some(), "key {k}");
    }
    // tools/ref_sphere.py, general case (0.15, -0.05, -0.2): W = 0.002590107787565882066844918.
    let w = v["energy"].as_f64().unwrap();
    assert!(
        (w / 0.002590107787565882066844918 - 1.0).abs() < 1e-12,
        "{w}"
    );
    assert_eq!(v["cauchy"].as_array().unwrap().len(), 3);
    let v = json(&[
        "stress",
        "--deformation",
        "1.05,0.3;0.02,0.9",
        "--eta",
        "0.2",
        "--eps-star",
        "0.5",
        "--json",
    ]);
    assert_eq!(v["piola"].as_array().unwrap().len(), 2);
    let (code, out, _) = run(&["stress", "--deformation", "1.1,0;0,0.9", "--law", "linear"]);
    assert_eq!(code, 0);
    assert!(out.contains("piola") && out.contains("cauchy"));
}

/// `--tangent`: the key `tangent` nested [i][J][k][L] beside the stress keys, and its table; at
/// `F = I` with the linear law the material-linear moments `A_xxxx = 3/15`, `A_xxyy = 1/15`
/// (docs/MODEL.md §10).
#[test]
fn stress_tangent() {
    let v = json(&[
        "stress",
        "--dim",
        "3",
        "--deformation",
        "1,0,0;0,1,0;0,0,1",
        "--law",
        "linear",
        "--tangent",
        "--json",
    ]);
    let t = &v["tangent"];
    assert_eq!(t.as_array().unwrap().len(), 3);
    assert_eq!(t[0][0][0].as_array().unwrap().len(), 3);
    assert!((t[0][0][0][0].as_f64().unwrap() - 0.2).abs() < 1e-14);
    assert!((t[0][0][1][1].as_f64().unwrap() - 1.0 / 15.0).abs() < 1e-14);
    assert!(v.get("piola").is_some() && v.get("energy").is_some());
    let v = json(&[
        "stress",
        "--deformation",
        "1.1,0;0,0.9",
        "--law",
        "linear",
        "--json",
    ]);
    assert!(v.get("tangent").is_none(), "only on request");
    let (code, out, _) = run(&[
        "stress",
        "--deformation",
        "1.1,0.05;0,0.9",
        "--eta",
        "0.1",
        "--eps-star",
        "0.4",
        "--tangent",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("tangent A = dP_iJ/dF_kL"));
    assert_eq!(out.lines().filter(|l| l.starts_with("iJ = ")).count(), 4);
}

#[test]
fn rheometers_and_saenopy() {
    let mut a = vec!["shear", "--dim", "3", "--gamma", "0.1", "--json"];
    a.extend_from_slice(&COLLAGEN);
    let v = json(&a);
    for k in ["gamma", "energy", "dw_dgamma", "cauchy"] {
        assert!(v.get(k).is_some(), "key {k}");
    }
    let mut a = vec![
        "extension",
        "--dim",
        "3",
        "--sweep",
        "3",
        "--max-gamma",
        "1.2",
        "--json",
    ];
    a.extend_from_slice(&COLLAGEN);
    let v = json(&a);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 3);
    assert!(pts[2]["dw_dgamma"].as_f64().unwrap() > pts[0]["dw_dgamma"].as_f64().unwrap());
    let mut a = vec!["uniaxial", "--stretch", "1.1", "--json"];
    a.extend_from_slice(&COLLAGEN);
    assert!(json(&a)["nu"].as_f64().unwrap() > 1.0);
    let mut a = vec!["uniaxial", "--dim", "3", "--stretch", "1.1", "--json"];
    a.extend_from_slice(&COLLAGEN);
    assert!(json(&a)["nu"].as_f64().unwrap() > 1.0);
    let mut a = vec!["limits", "--json"];
    a.extend_from_slice(&COLLAGEN);
    assert_eq!(json(&a)["eta"].as_f64().unwrap(), 1.0);
}

#[test]
fn one_line_errors() {
    refused(
        &[
            "stress",
            "--deformation",
            "1,0;0,1",
            "--dim",
            "3",
            "--law",
            "linear",
        ],
        "--deformation",
    );
    refused(
        &["stress", "--deformation", "1,0;0,-1", "--law", "linear"],
        "det F > 0",
    );
    refused(
        &["stress", "--deformation", "1,x;0,1", "--law", "linear"],
        "not a number",
    );
    refused(
        &[
            "stress",
            "--deformation",
            "1.4,0;0,1",
            "--eta",
            "0.1",
            "--eps-star",
            "0.3",
        ],
        "lock",
    );
    refused(
        &[
            "uniaxial",
            "--stretch",
            "1.1",
            "--law",
            "saenopy",
            "--k",
            "-1",
        ],
        "--k",
    );
    refused(
        &["uniaxial", "--stretch", "1.1", "--law", "saenopy"],
        "--k is required",
    );
    refused(
        &[
            "uniaxial",
            "--stretch",
            "1.1",
            "--law",
            "saenopy",
            "--k",
            "1",
            "--d0",
            "0",
        ],
        "--d0",
    );
    refused(
        &[
            "uniaxial",
            "--stretch",
            "1.1",
            "--law",
            "saenopy",
            "--k",
            "1",
            "--lambda-s",
            "0.1",
        ],
        "lambda_s and ds",
    );
    refused(
        &[
            "uniaxial",
            "--stretch",
            "1.1",
            "--law",
            "saenopy",
            "--k",
            "1",
            "--eta",
            "0.5",
        ],
        "drop --eta",
    );
    refused(
        &["uniaxial", "--stretch", "1.1", "--eta", "0.5", "--k", "1"],
        "--law saenopy",
    );
    refused(
        &["derive", "energy", "--law", "saenopy", "--k", "1"],
        "not available",
    );
    refused(&["extension", "--gamma", "0", "--law", "linear"], "--gamma");
}
