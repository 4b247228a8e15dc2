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
use fibernet::kernel::sphere::{axisymmetric, principal, principal_stretches};
use fibernet::{AnyLaw, FiberError, LinearLaw, PaperLaw, SaenopyLaw};
use num_dual::{Dual64, DualNum, first_derivative};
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
    // Five ordinary cases, five with a transverse lock (tools/ref_sphere.py --only-lock).
    let cs = cases("general");
    assert!(cs.len() >= 10, "{} cases", cs.len());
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
            if c.get("method").is_some() {
                // A transverse lock (the pole's component dominates): each component to itself.
                let err = rel(r.i[k], want[k]);
                eprintln!("transverse lock {:?} i[{k}]: {err:.1e}", e);
                worst.see(err, || {
                    format!("i[{k}] itself {c}: {} vs {}", r.i[k], want[k])
                });
            }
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

#[test]
fn tiny_stretches_match_reference() {
    // Stretch thinning F = diag(lz, 1, lx) and others with one tiny stretch (down to 1e-200,
    // given as stretches), and the free uniaxial diag(lz, lx, lx) at a tiny lx, against
    // tools/ref_sphere.py (thin, axi_thin: methods with the axis singularity mapped away,
    // independent of the kernel's closed form). Where the strain l - 1 is exact in double the
    // strain entry point `principal` is checked too.
    let cs = cases("stretches");
    assert!(cs.len() >= 9, "{} cases", cs.len());
    let mut worst = Worst(0.0, String::new());
    for c in &cs {
        let law = law_of(c);
        let l = strs(c, "stretches");
        let l = [l[0], l[1], l[2]];
        let want = strs(c, "i");
        let scale = want.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let mut check = |r: fibernet::kernel::sphere::SphereAverages<f64>, how: &str| {
            worst.see(rel(r.energy, num(c, "energy").unwrap()), || {
                format!("{how} energy {c}")
            });
            worst.see((r.fb - num(c, "fb").unwrap()).abs(), || {
                format!("{how} fb {c}")
            });
            for k in 0..3 {
                worst.see(((r.i[k] - want[k]) / scale).abs(), || {
                    format!("{how} i[{k}] {c}: {} vs {}", r.i[k], want[k])
                });
            }
        };
        let r = principal_stretches(&law, Kernel::Virial, l).unwrap();
        check(r, "stretches");
        // The strain entry where l - 1 carries the stretch exactly (at lx = 1e-8 it moves lx by
        // 1e-8 of itself, and the log-divergent I_x with it).
        if l.iter().all(|&x| (x - 1.0) + 1.0 == x) {
            check(
                principal(&law, Kernel::Virial, l.map(|x| x - 1.0)).unwrap(),
                "strains",
            );
        }
    }
    worst.check(STRESS_RTOL);
}

#[test]
fn tiny_stretch_answers_and_converges_to_its_limit() {
    // One stretch in [1e-300, 0.05], the others moderate, up to the lock (X = 0.999): an answer
    // (about 1e-4 s, 1e-3 s at X = 0.999: benches/sphere.rs measures the speed), finite, and I_x(lx) approaching I_x(0) linearly (|I(lx) - I(1e-300)| <= C lx, virial kernel).
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for lz in [1.0001, 1.1, 1.272, 1.0 + 0.3 * 0.999] {
        for ly in [1.0, 0.9, 1.1, f64::NAN] {
            let at = |lx: f64| {
                let ly = if ly.is_nan() { lx } else { ly };
                let r = principal_stretches(&law, Kernel::Virial, [lz, ly, lx]).unwrap();
                assert!(r.energy.is_finite() && r.i.iter().all(|x| x.is_finite()));
                r
            };
            let lim = at(1e-300);
            for lx in [0.05, 1e-3, 1e-6, 1e-12, 1e-100] {
                let r = at(lx);
                if !ly.is_nan() {
                    let norm = lim.i.iter().fold(0.0f64, |a, b| a.max(b.abs()));
                    let d = (r.i[2] - lim.i[2]).abs() / norm;
                    assert!(d <= 10.0 * lx + 1e-13, "{lz} {ly} {lx}: {d:e}");
                }
            }
        }
    }
}

#[test]
fn tiny_stretch_dual_derivatives_match_central_differences() {
    // The held solver's derivatives: d/dx with lx = exp(x) and d/dlz of (I_z, I_y, I_x) by Dual64
    // through principal_stretches, against central differences (x = ln lx).
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for (lz, lx) in [(1.272, 1e-3), (1.272, 1e-8), (1.2, 1e-12)] {
        let x0 = f64::ln(lx);
        let f = |lz: f64, x: f64| {
            principal_stretches(&law, Kernel::Virial, [lz, 1.0, x.exp()]).unwrap()
        };
        for k in 0..3 {
            let (_, dx) = first_derivative(
                |x: Dual64| {
                    principal_stretches(
                        &law,
                        Kernel::Virial,
                        [Dual64::from(lz), Dual64::from(1.0), x.exp()],
                    )
                    .unwrap()
                    .i[k]
                },
                x0,
            );
            let h = 1e-3;
            let fd = (f(lz, x0 + h).i[k] - f(lz, x0 - h).i[k]) / (2.0 * h);
            let scale = f(lz, x0).i.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            assert!(
                (dx - fd).abs() <= 1e-6 * scale + 1e-6 * fd.abs(),
                "dI_{k}/dx at {lz} {lx}: AD {dx:e} vs FD {fd:e}"
            );
            let (_, dz) = first_derivative(
                |z: Dual64| {
                    principal_stretches(
                        &law,
                        Kernel::Virial,
                        [z, Dual64::from(1.0), Dual64::from(lx)],
                    )
                    .unwrap()
                    .i[k]
                },
                lz,
            );
            let h = 1e-5;
            let fd = (f(lz + h, x0).i[k] - f(lz - h, x0).i[k]) / (2.0 * h);
            assert!(
                rel(dz, fd) < AD_FD_RTOL || (dz - fd).abs() < 1e-8,
                "dI_{k}/dlz at {lz} {lx}: AD {dz:e} vs FD {fd:e}"
            );
        }
    }
}

#[test]
fn unit_kernel_refuses_a_vanishing_stretch() {
    // Its averages diverge logarithmically as a stretch vanishes: a typed error.
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for l in [
        [1.272, 1.0, 1e-6],
        [1.272, 1.0, 1e-300],
        [1.272, 1e-13, 1e-13],
    ] {
        let r = principal_stretches(&law, Kernel::Unit, l);
        assert!(
            matches!(
                r,
                Err(FiberError::OutOfRange {
                    name: "stretch",
                    ..
                })
            ),
            "{r:?}"
        );
    }
    // Above the floor it answers.
    assert!(principal_stretches(&law, Kernel::Unit, [1.272, 1.0, 1e-3]).is_ok());
    assert!(principal_stretches(&law, Kernel::Unit, [1.272, 1e-10, 1e-10]).is_ok());
}
