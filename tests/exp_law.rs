//! A law written by a user through the public trait only: exponential stiffening,
//! `T = e0 (exp(e/e0) - 1)` taut and `T = eta e` buckled. Uniaxial points, the small-stretch
//! series, the far-field curve and the cell, each against the independent mpmath reference
//! `tools/ref_exp_law.py` (`tests/data/exp_law_reference.json`: stress integrals by adaptive
//! Gauss–Legendre at 40 digits, series by polynomial extrapolation of exact solves, the cell by
//! Chebyshev collocation with Newton on all nodes).

use fibernet::{CellLoad, CellOptions, FiberLaw, Kernel, Model, Number, Outer, Stretch};
use serde_json::Value;

/// The user's law: only the three required methods (and, in [`LinearBuckled`], the optional
/// hint that the buckled branch is linear).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ExpLaw {
    eta: f64,
    e0: f64,
}

/// `sum_{k>=0} x^k / (k + m)!` by Horner, for `|x| < 1/2` (26 terms reach 1e-40).
fn exp_series<D: Number>(x: D, m: usize) -> D {
    let mut coef = [0.0f64; 26];
    let mut f = 1.0;
    for j in 1..=m {
        f *= j as f64;
    }
    for (k, c) in coef.iter_mut().enumerate() {
        if k > 0 {
            f *= (k + m) as f64;
        }
        *c = 1.0 / f;
    }
    let mut acc = D::zero();
    for c in coef.iter().rev() {
        acc = acc * x + *c;
    }
    acc
}

impl FiberLaw for ExpLaw {
    fn taut_ratio<D: Number>(&self, e: D, _gap: Option<D>) -> D {
        // T/e = expm1(x)/x, x = e/e0: a series near x = 0 (a Taylor argument has value 0 there).
        let x = e / self.e0;
        if x.re().abs() < 0.5 {
            exp_series(x, 1)
        } else {
            x.exp_m1() / x
        }
    }
    fn buckled_ratio<D: Number>(&self, _e: D) -> D {
        D::from(self.eta)
    }
    fn energy<D: Number>(&self, e: D) -> D {
        if e.re() < 0.0 {
            return e * e * (0.5 * self.eta);
        }
        // U = e0^2 (expm1(x) - x) = e0^2 x^2 sum x^k/(k+2)!.
        let x = e / self.e0;
        let e02 = self.e0 * self.e0;
        if x.re().abs() < 0.5 {
            x * x * exp_series(x, 2) * e02
        } else {
            (x.exp_m1() - x) * e02
        }
    }
}

/// The same law with the buckled branch declared linear (closed-form buckled side).
#[derive(Debug, Clone, Copy, PartialEq)]
struct LinearBuckled(ExpLaw);

impl FiberLaw for LinearBuckled {
    fn taut_ratio<D: Number>(&self, e: D, gap: Option<D>) -> D {
        self.0.taut_ratio(e, gap)
    }
    fn buckled_ratio<D: Number>(&self, e: D) -> D {
        self.0.buckled_ratio(e)
    }
    fn energy<D: Number>(&self, e: D) -> D {
        self.0.energy(e)
    }
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        Some(self.0.eta)
    }
}

fn reference() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/exp_law_reference.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().unwrap(),
        other => other.as_f64().unwrap(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn laws(r: &Value) -> Vec<(ExpLaw, &Value)> {
    r["laws"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                ExpLaw {
                    eta: num(&l["eta"]),
                    e0: num(&l["e0"]),
                },
                l,
            )
        })
        .collect()
}

fn kernel(name: &str) -> Kernel {
    match name {
        "virial" => Kernel::Virial,
        "unit" => Kernel::Unit,
        k => panic!("kernel {k}"),
    }
}

#[test]
fn uniaxial_points_match_the_reference() {
    let r = reference();
    let mut worst: f64 = 0.0;
    let mut count = 0;
    for (law, l) in laws(&r) {
        for p in l["uniaxial"].as_array().unwrap() {
            let k = kernel(p["kernel"].as_str().unwrap());
            let lz = num(&p["lz"]);
            // Both the closed-form buckled side and the default (quadrature) path.
            let a = Model::new(LinearBuckled(law)).unwrap().with_kernel(k);
            let b = Model::new(law).unwrap().with_kernel(k);
            for (which, res) in [
                ("closed form", a.uniaxial(Stretch::Axial(lz))),
                ("quadrature", b.uniaxial(Stretch::Axial(lz))),
            ] {
                let pt = res.unwrap_or_else(|e| panic!("{which} {law:?} {k:?} lz = {lz}: {e}"));
                let tol = 2e-12;
                let errs = [
                    rel(pt.ln_lambda_x, num(&p["ln_lambda_x"])),
                    rel(pt.sigma_zz, num(&p["sigma_zz"])),
                    rel(pt.nu, num(&p["nu"])),
                    rel(pt.alpha0, num(&p["alpha0"])),
                ];
                let e = errs.iter().cloned().fold(0.0, f64::max);
                assert!(e < tol, "{which} {law:?} {k:?} lz = {lz}: {errs:?}");
                worst = worst.max(e);
                count += 1;
            }
        }
    }
    assert_eq!(count, 40);
    eprintln!("exp law uniaxial: worst relative error {worst:.2e}");
}

#[test]
fn small_stretch_series_matches_the_reference() {
    let r = reference();
    for (law, l) in laws(&r) {
        let s = Model::new(law).unwrap().series(5).unwrap();
        let refs = &l["series"];
        for (i, v) in refs["nu"].as_array().unwrap().iter().enumerate() {
            assert!(
                rel(s.nu[i], num(v)) < 1e-11,
                "nu[{i}] {law:?}: {} vs {}",
                s.nu[i],
                num(v)
            );
        }
        // lambda_x = 1 + c1 e + c2 e^2 + ...: the reference lists c1..c5.
        for (i, v) in refs["lambda_x"].as_array().unwrap().iter().enumerate() {
            assert!(
                rel(s.lambda_x[i + 1], num(v)) < 1e-11,
                "lambda_x[{}] {law:?}",
                i + 1
            );
        }
        for (i, v) in refs["e_zz"].as_array().unwrap().iter().enumerate() {
            assert!(rel(s.e_zz[i], num(v)) < 1e-11, "e_zz[{i}] {law:?}");
        }
    }
}

#[test]
fn far_field_curve_matches_the_reference() {
    let r = reference();
    for (law, l) in laws(&r) {
        let f = Model::new(law).unwrap().far_field().unwrap();
        let refs = &l["far_field"];
        assert!(rel(f.n, num(&refs["n"])) < 1e-13, "n {law:?}");
        assert!(
            rel(f.h, num(&refs["h"])) < 1e-10,
            "h {law:?}: {} vs {}",
            f.h,
            num(&refs["h"])
        );
        assert!(rel(f.g0, num(&refs["G0"])) < 1e-12, "G0 {law:?}");
        let lim = Model::new(law).unwrap().limits().unwrap();
        assert!(rel(lim.n, num(&refs["n"])) < 1e-13);
    }
}

#[test]
fn cell_matches_the_reference() {
    let r = reference();
    for (law, l) in laws(&r) {
        let model = Model::new(LinearBuckled(law)).unwrap();
        for c in l["cell"].as_array().unwrap() {
            let uc = num(&c["contraction"]);
            let outer = match &c["outer"] {
                Value::Null => Outer::Infinite,
                v => Outer::Fixed(num(v)),
            };
            let sol = model
                .cell(CellLoad::Contraction(uc), outer, &CellOptions::default())
                .unwrap();
            let what = format!("{law:?} uc = {uc} {outer:?}");
            assert!(rel(sol.k_c(), num(&c["k_c"])) < 1e-11, "k_c {what}");
            assert!(
                rel(sol.lambda_r_c(), num(&c["lambda_r_c"])) < 1e-11,
                "lr {what}"
            );
            assert!(
                rel(sol.traction, num(&c["traction"])) < 1e-10,
                "traction {what}"
            );
            let radii: Vec<f64> = c["fields"]["r"]
                .as_array()
                .unwrap()
                .iter()
                .map(num)
                .collect();
            let fields = sol.fields_at(&radii).unwrap();
            for (i, v) in c["fields"]["u"].as_array().unwrap().iter().enumerate() {
                assert!(rel(fields.u[i], num(v)) < 1e-10, "u at {} {what}", radii[i]);
            }
            for (i, v) in c["fields"]["sigma_rr"]
                .as_array()
                .unwrap()
                .iter()
                .enumerate()
            {
                assert!(
                    rel(fields.sigma_rr[i], num(v)) < 1e-9,
                    "sigma_rr at {} {what}",
                    radii[i]
                );
            }
        }
    }
}
