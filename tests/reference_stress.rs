//! The stress kernel against the independent high-precision reference of tools/ref_stress.py
//! (mpmath, 40 digits, validated at 60; tests/data/stress_reference.json): relative error
//! <= 1e-12 in the ordinary range, near the lock, and for l2/l1 down to 1e-30 and below
//! (issue 2, item 4).

mod common;
use common::{STRESS_RTOL, load, num, rel};
use fibernet::PaperLaw;
use fibernet::kernel::stress::{Kernel, reduced_integrals, stress};
use fibernet::kinematics::Deformation;

#[test]
fn reduced_integrals_and_stresses_match_reference() {
    let data = load("stress_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() > 100, "reference has {} cases", cases.len());
    let mut worst = (0.0f64, String::new());
    for c in cases {
        let eta = num(c, "eta").unwrap();
        let es = num(c, "eps_star").unwrap_or(f64::INFINITY);
        let law = PaperLaw::new(eta, es).unwrap();
        let kernel = match c["kernel"].as_str().unwrap() {
            "virial" => Kernel::Virial,
            "unit" => Kernel::Unit,
            k => panic!("kernel {k}"),
        };
        let e1 = num(c, "e1").unwrap();
        let def = match (num(c, "e2"), num(c, "ln_l2")) {
            (Some(e2), _) => Deformation::from_strains(e1, e2),
            (None, Some(x)) => Deformation::from_strain_and_log_stretch(e1, x),
            _ => panic!("case without e2 or ln_l2"),
        };
        let r = reduced_integrals(&law, kernel, &def).unwrap();
        let i11 = num(c, "i11").unwrap();
        let i22 = num(c, "i22").unwrap();
        for (name, got, want) in [("i11", r.i11, i11), ("i22", r.i22, i22)] {
            let err = rel(got, want);
            if err > worst.0 {
                worst = (
                    err,
                    format!(
                        "{name} eta={eta} es={es} e1={e1} {:?} {:?}: {got} vs {want}",
                        num(c, "e2"),
                        num(c, "ln_l2")
                    ),
                );
            }
        }
        if let (Some(s11), Some(s22)) = (num(c, "sigma11"), num(c, "sigma22")) {
            let s = stress(&law, kernel, &def).unwrap();
            assert!(rel(s.s11, s11) < STRESS_RTOL, "sigma11 {} vs {s11}", s.s11);
            assert!(rel(s.s22, s22) < STRESS_RTOL, "sigma22 {} vs {s22}", s.s22);
        }
    }
    eprintln!("WORST {:e} {}", worst.0, worst.1);
    assert!(
        worst.0 < STRESS_RTOL,
        "worst relative error {:e}: {}",
        worst.0,
        worst.1
    );
}

#[test]
fn large_stretch_without_lock_matches_reference() {
    // tests/data/stress_large_reference.json (tools/ref_stress_large.py): the material-linear and
    // bilinear laws at l1 up to 10, where the branch point of |m| nears the taut interval.
    let data = load("stress_large_reference.json");
    let mut worst = (0.0f64, String::new());
    for c in data["cases"].as_array().unwrap() {
        let law = PaperLaw::new(num(c, "eta").unwrap(), f64::INFINITY).unwrap();
        let kernel = if c["kernel"] == "unit" {
            Kernel::Unit
        } else {
            Kernel::Virial
        };
        let e1 = num(c, "e1").unwrap();
        let def = match (num(c, "e2"), num(c, "ln_l2")) {
            (Some(e2), _) => Deformation::from_strains(e1, e2),
            (None, Some(x)) => Deformation::from_strain_and_log_stretch(e1, x),
            _ => unreachable!(),
        };
        let r = reduced_integrals(&law, kernel, &def).unwrap();
        for (name, got) in [("i11", r.i11), ("i22", r.i22)] {
            let e = rel(got, num(c, name).unwrap());
            if e > worst.0 {
                worst = (e, format!("{name} {c}"));
            }
        }
    }
    eprintln!("WORST large {:e} {}", worst.0, worst.1);
    assert!(worst.0 < STRESS_RTOL, "{:e} {}", worst.0, worst.1);
}
