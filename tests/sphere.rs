//! The orientation averages over the sphere (3D) and saenopy's law in 2D and 3D against the
//! independent mpmath reference of tools/ref_sphere.py (tests/data/sphere_reference.json:
//! tanh-sinh at 30 digits, validated at 40 digits with Gauss–Legendre), to 1e-12 relative,
//! near the lock included (issue 12); the material-linear constants of MODEL.md §10
//! (lambda = mu = 1/15); AD derivatives against central differences.

// Components of the kernel's outputs and of the reference are compared index by index.
#![allow(clippy::needless_range_loop)]

mod common;
use common::{AD_FD_RTOL, STRESS_RTOL, load, num, rel};
use fibernet::kernel::Kernel;
use fibernet::kernel::general::{Dim, Rheometer, principal_averages, rheometer, stress_state};
use fibernet::kernel::sphere::{axisymmetric, principal};
use fibernet::{AnyLaw, FiberError, LinearLaw, PaperLaw, SaenopyLaw};
use num_dual::{Dual64, first_derivative};
use serde_json::Value;

fn law_of(c: &Value) -> AnyLaw {
    match c["law"].as_str().unwrap() {
        "paper" => AnyLaw::Paper(
            PaperLaw::new(
                num(c, "eta").unwrap(),
                num(c, "eps_star").unwrap_or(f64::INFINITY),
            )
            .unwrap(),
        ),
        "saenopy" => AnyLaw::Saenopy(
            SaenopyLaw::new(
                num(c, "k").unwrap(),
                num(c, "d0"),
                num(c, "lambda_s"),
                num(c, "ds"),
            )
            .unwrap(),
        ),
        l => panic!("law {l}"),
    }
}

fn kernel_of(c: &Value) -> Kernel {
    match c["kernel"].as_str().unwrap() {
        "virial" => Kernel::Virial,
        "unit" => Kernel::Unit,
        k => panic!("kernel {k}"),
    }
}

fn strs(c: &Value, key: &str) -> Vec<f64> {
    c[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().parse().unwrap())
        .collect()
}

fn cases(kind: &str) -> Vec<Value> {
    let data = load("sphere_reference.json");
    data["cases"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["kind"] == kind)
        .cloned()
        .collect()
}

/// Worst relative error over the cases, with a description of the worst.
struct Worst(f64, String);

impl Worst {
    fn see(&mut self, err: f64, what: impl FnOnce() -> String) {
        if err > self.0 || err.is_nan() {
            self.0 = err;
            self.1 = what();
        }
    }
    fn check(&self, tol: f64) {
        eprintln!("WORST {:e} {}", self.0, self.1);
        assert!(
            self.0 <= tol,
            "worst relative error {:e}: {}",
            self.0,
            self.1
        );
    }
}

#[test]
fn axisymmetric_averages_match_reference() {
    let cs = cases("axisymmetric");
    assert!(cs.len() >= 30, "{} cases", cs.len());
    let mut worst = Worst(0.0, String::new());
    for c in &cs {
        let law = law_of(c);
        let (ea, et) = (num(c, "ea").unwrap(), num(c, "et").unwrap());
        let r = axisymmetric(&law, kernel_of(c), ea, et).unwrap();
        // The stresses relative to the larger of the two (one may pass through zero).
        let scale = num(c, "i_axis")
            .unwrap()
            .abs()
            .max(num(c, "i_trans").unwrap().abs());
        for (name, got, want, s) in [
            (
                "energy",
                r.energy,
                num(c, "energy").unwrap(),
                num(c, "energy").unwrap().abs(),
            ),
            ("i_axis", r.i[0], num(c, "i_axis").unwrap(), scale),
            ("i_trans", r.i[1], num(c, "i_trans").unwrap(), scale),
            ("fb", r.fb, num(c, "fb").unwrap(), 1.0),
        ] {
            let err = ((got - want) / s).abs();
            worst.see(err, || format!("{name} {c}: {got:e} vs {want:e}"));
        }
        assert_eq!(r.i[1], r.i[2]);
    }
    worst.check(STRESS_RTOL);
}

#[test]
fn general_averages_match_reference() {
    let cs = cases("general");
    assert!(cs.len() >= 5);
    let mut worst = Worst(0.0, String::new());
    for c in &cs {
        let law = law_of(c);
        let e = strs(c, "strains");
        let r = principal(&law, kernel_of(c), [e[0], e[1], e[2]]).unwrap();
        let want = strs(c, "i");
        let scale = want.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        worst.see(rel(r.energy, num(c, "energy").unwrap()), || {
            format!("energy {c}")
        });
        worst.see((r.fb - num(c, "fb").unwrap()).abs(), || format!("fb {c}"));
        for k in 0..3 {
            worst.see(((r.i[k] - want[k]) / scale).abs(), || {
                format!("i[{k}] {c}: {} vs {}", r.i[k], want[k])
            });
        }
    }
    worst.check(STRESS_RTOL);
}

#[test]
fn saenopy_circle_matches_reference() {
    let cs = cases("circle");
    assert!(cs.len() >= 5);
    let mut worst = Worst(0.0, String::new());
    for c in &cs {
        let law = law_of(c);
        let e = strs(c, "strains");
        let (w, i, fb) = principal_averages(&law, kernel_of(c), &e).unwrap();
        let want = strs(c, "i");
        let scale = want[0].abs().max(want[1].abs());
        worst.see(rel(w, num(c, "energy").unwrap()), || {
            format!("energy {c}: {w}")
        });
        worst.see((fb - num(c, "fb").unwrap()).abs(), || format!("fb {c}"));
        for k in 0..2 {
            worst.see(((i[k] - want[k]) / scale).abs(), || {
                format!("i[{k}] {c}: {} vs {}", i[k], want[k])
            });
        }
    }
    worst.check(STRESS_RTOL);
}

#[test]
fn deformation_gradients_match_reference() {
    let cs = cases("gradient");
    assert!(cs.len() >= 4);
    let mut worst = Worst(0.0, String::new());
    for c in &cs {
        let law = law_of(c);
        let f: Vec<Vec<f64>> = c["deformation"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_str().unwrap().parse().unwrap())
                    .collect()
            })
            .collect();
        let st = stress_state(&law, Kernel::Virial, &f).unwrap();
        worst.see(rel(st.energy, num(c, "energy").unwrap()), || {
            format!("energy {c}")
        });
        worst.see((st.fb - num(c, "fb").unwrap()).abs(), || format!("fb {c}"));
        for key in ["piola", "cauchy"] {
            let want: Vec<Vec<f64>> = c[key]
                .as_array()
                .unwrap()
                .iter()
                .map(|r| {
                    r.as_array()
                        .unwrap()
                        .iter()
                        .map(|v| v.as_str().unwrap().parse().unwrap())
                        .collect()
                })
                .collect();
            let got = if key == "piola" {
                &st.piola
            } else {
                &st.cauchy
            };
            let scale = want.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
            for (gr, wr) in got.iter().zip(&want) {
                for (g, w) in gr.iter().zip(wr) {
                    worst.see(((g - w) / scale).abs(), || format!("{key} {c}: {g} vs {w}"));
                }
            }
        }
    }
    worst.check(STRESS_RTOL);
}

#[test]
fn material_linear_moduli_are_one_fifteenth() {
    // MODEL.md §10: C_ijkl = <n_i n_j n_k n_l>, lambda = mu = 1/15: sigma_1 = (3/15) e,
    // sigma_2 = sigma_3 = (1/15) e under a small strain e along axis 1.
    let e = 1e-8;
    let r = principal(&LinearLaw, Kernel::Virial, [e, 0.0, 0.0]).unwrap();
    assert!(rel(r.i[0] / e, 3.0 / 15.0) < 1e-7, "{}", r.i[0] / e);
    assert!(rel(r.i[1] / e, 1.0 / 15.0) < 1e-7, "{}", r.i[1] / e);
    assert!(rel(r.i[2] / e, 1.0 / 15.0) < 1e-7);
    // Energy (lambda/2) tr(eps)^2 + mu eps:eps = (3/30) e^2.
    assert!(
        rel(r.energy / (e * e), 0.1) < 1e-7,
        "{}",
        r.energy / (e * e)
    );
    // Shear: sigma_xy = 2 mu eps_xy = gamma/15.
    let g = 1e-6;
    let p = rheometer(&LinearLaw, Kernel::Virial, Dim::Three, Rheometer::Shear, g).unwrap();
    assert!(
        rel(p.cauchy[0][1] / g, 1.0 / 15.0) < 1e-5,
        "{}",
        p.cauchy[0][1] / g
    );
    // 2D: lambda = mu = 1/8.
    let p = rheometer(&LinearLaw, Kernel::Virial, Dim::Two, Rheometer::Shear, g).unwrap();
    assert!(
        rel(p.cauchy[0][1] / g, 1.0 / 8.0) < 1e-5,
        "{}",
        p.cauchy[0][1] / g
    );
}

#[test]
fn piola_is_the_energy_derivative() {
    // Virial kernel: dW/dl_i = l_i I_i, by AD through the sphere average, and against central
    // differences of W (general and axisymmetric; the paper's law and saenopy's).
    let laws: [AnyLaw; 2] = [
        PaperLaw::new(0.05, 0.3).unwrap().into(),
        SaenopyLaw::new(2.0, Some(0.05), Some(0.1), Some(0.2))
            .unwrap()
            .into(),
    ];
    for law in &laws {
        for e in [[0.15, -0.05, -0.2], [0.2, -0.1, -0.1], [0.1, 0.05, -0.15]] {
            let base = principal(law, Kernel::Virial, e).unwrap();
            for k in 0..3 {
                let (_, dw) = first_derivative(
                    |x: Dual64| {
                        let mut ed = [Dual64::from(e[0]), Dual64::from(e[1]), Dual64::from(e[2])];
                        ed[k] = x;
                        principal(law, Kernel::Virial, ed).unwrap().energy
                    },
                    e[k],
                );
                let want = (1.0 + e[k]) * base.i[k];
                assert!(
                    rel(dw, want) < 1e-11,
                    "AD dW/dl_{k} {dw} vs l I {want} at {e:?}"
                );
                let h = 1e-5;
                let w = |d: f64| {
                    let mut ee = e;
                    ee[k] += d;
                    principal(law, Kernel::Virial, ee).unwrap().energy
                };
                let fd = (w(h) - w(-h)) / (2.0 * h);
                assert!(rel(dw, fd) < AD_FD_RTOL, "AD {dw} vs FD {fd}");
            }
        }
    }
}

#[test]
fn tangent_by_ad_matches_central_differences() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let l = [1.2, 0.9, 0.85];
    let t = fibernet::kernel::general::principal_tangent(&law, Kernel::Virial, &l).unwrap();
    let sigma = |l: [f64; 3]| {
        let r = principal(&law, Kernel::Virial, [l[0] - 1.0, l[1] - 1.0, l[2] - 1.0]).unwrap();
        let j = l[0] * l[1] * l[2];
        [0, 1, 2].map(|i| l[i] * l[i] * r.i[i] / j)
    };
    let h = 1e-5;
    for jc in 0..3 {
        let (mut up, mut dn) = (l, l);
        up[jc] += h;
        dn[jc] -= h;
        let (a, b) = (sigma(up), sigma(dn));
        for i in 0..3 {
            let fd = (a[i] - b[i]) / (2.0 * h);
            assert!(
                (t[i][jc] - fd).abs() <= AD_FD_RTOL * fd.abs().max(1e-3),
                "dsigma_{i}/dl_{jc}: AD {} vs FD {fd}",
                t[i][jc]
            );
        }
    }
}

#[test]
fn nearly_axisymmetric_joins_axisymmetric() {
    // The general path (phi average) at stretches 1e-9 apart agrees with the one-integral path.
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let a = axisymmetric(&law, Kernel::Virial, 0.2, -0.1).unwrap();
    let g = principal(&law, Kernel::Virial, [0.2, -0.1, -0.1 + 1e-9]).unwrap();
    assert!(rel(g.energy, a.energy) < 1e-8);
    assert!(rel(g.i[0], a.i[0]) < 1e-8);
    assert!(rel(g.i[1] + g.i[2], 2.0 * a.i[1]) < 1e-8);
}

#[test]
fn zero_principal_strain_takes_the_adaptive_outer_average() {
    // Simple shear has a principal stretch exactly 1: the crossover cone touches the end of the
    // phi range, the trapezoidal rule stops converging spectrally, the adaptive panels take over.
    // Checked against the same deformation with the zero strain perturbed (a continuous limit).
    let law: AnyLaw = SaenopyLaw::new(1645.0, Some(0.0008), Some(0.0075), Some(0.033))
        .unwrap()
        .into();
    let z = principal(&law, Kernel::Virial, [0.05, 0.0, -0.04]).unwrap();
    let p = principal(&law, Kernel::Virial, [0.05, 1e-10, -0.04]).unwrap();
    assert!(
        rel(z.energy, p.energy) < 1e-7,
        "{} vs {}",
        z.energy,
        p.energy
    );
    assert!(rel(z.i[0], p.i[0]) < 1e-7);
    let s = rheometer(&law, Kernel::Virial, Dim::Three, Rheometer::Shear, 0.1).unwrap();
    assert!(s.dw_dgamma > 0.0 && s.energy > 0.0);
}

#[test]
fn bad_input_is_refused() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    assert!(matches!(
        axisymmetric(&law, Kernel::Virial, 0.3, -0.1),
        Err(FiberError::BeyondLock { .. })
    ));
    assert!(matches!(
        principal(&law, Kernel::Virial, [0.1, -1.0, 0.0]),
        Err(FiberError::NonPositiveStretch { .. })
    ));
    assert!(matches!(
        principal(&law, Kernel::Virial, [0.1, f64::NAN, 0.0]),
        Err(FiberError::NotFinite { .. })
    ));
    let f = vec![vec![1.0, 0.0], vec![0.0, -1.0]];
    assert!(matches!(
        stress_state(&law, Kernel::Virial, &f),
        Err(FiberError::OutOfRange {
            name: "deformation",
            ..
        })
    ));
    let f = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]];
    assert!(matches!(
        stress_state(&law, Kernel::Virial, &f),
        Err(FiberError::OutOfRange {
            name: "deformation",
            ..
        })
    ));
    assert!(matches!(
        rheometer(&law, Kernel::Virial, Dim::Three, Rheometer::Extension, 0.0),
        Err(FiberError::OutOfRange { name: "gamma", .. })
    ));
}

#[test]
fn tiny_and_huge_strains() {
    // Tiny strains keep their digits (strains carried, not stretches): linear response to 1e-7.
    let law = PaperLaw::new(0.05, f64::INFINITY).unwrap();
    for e in [1e-12, 1e-8] {
        let r = axisymmetric(&law, Kernel::Virial, e, 0.0).unwrap();
        assert!(rel(r.i[0] / e, 0.2) < 1e-6, "{}", r.i[0] / e);
    }
    // Large stretch without a lock: finite, taut fraction shrinking like 1/l.
    let r = axisymmetric(&law, Kernel::Virial, 1e3f64, -0.5).unwrap();
    assert!(r.energy.is_finite() && r.i[0] > 0.0);
    // fb = c0, c0^2 = -E_t/(E_a - E_t) (the buckled cone about the transverse plane).
    let (ea, et) = (1e3f64 * (1e3 + 2.0), -0.75);
    assert!(rel(r.fb, (-et / (ea - et)).sqrt()) < 1e-14, "{}", r.fb);
}
