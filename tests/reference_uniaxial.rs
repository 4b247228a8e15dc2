//! Uniaxial equilibria against tools/ref_stress.py (mpmath, 40 digits;
//! tests/data/uniaxial_reference.json), from small stretch to X = 0.99999 where lx ~ 1e-202.

mod common;
use common::{UNIAXIAL_RTOL, load, num, rel};
use fibernet::problems::uniaxial::{Stretch, solve_uniaxial};
use fibernet::{Kernel, PaperLaw};

#[test]
fn uniaxial_points_match_reference() {
    let data = load("uniaxial_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() > 50);
    let mut worst: Vec<(f64, String)> = vec![];
    for c in cases {
        let eta = num(c, "eta").unwrap();
        let es = num(c, "eps_star").unwrap_or(f64::INFINITY);
        let law = PaperLaw::new(eta, es).unwrap();
        let e1 = num(c, "e1").unwrap();
        let p = solve_uniaxial(&law, Kernel::Virial, Stretch::Strain(e1)).unwrap();
        let checks = [
            ("ln_lx", p.ln_lambda_x, num(c, "ln_lx").unwrap()),
            ("nu", p.nu, num(c, "nu").unwrap()),
            ("ln_k", p.ln_k, num(c, "ln_k").unwrap()),
            ("alpha0", p.alpha0, num(c, "alpha0").unwrap()),
            ("fb", p.fb, num(c, "fb").unwrap()),
            ("ln_sigma_zz", p.ln_sigma_zz, num(c, "ln_sigma_zz").unwrap()),
            (
                "ln_e_tangent",
                p.ln_e_tangent,
                num(c, "ln_e_tangent").unwrap(),
            ),
        ];
        for (name, got, want) in checks {
            worst.push((
                rel(got, want),
                format!("{name} eta={eta} es={es} e1={e1}: {got} vs {want}"),
            ));
        }
        if let Some(lx) = num(c, "lx") {
            worst.push((
                rel(p.lambda_x, lx),
                format!("lx eta={eta} es={es} e1={e1}: {} vs {lx}", p.lambda_x),
            ));
        }
        if let Some(s) = num(c, "sigma_zz") {
            worst.push((
                rel(p.sigma_zz, s),
                format!("sigma_zz eta={eta} es={es} e1={e1}"),
            ));
        }
    }
    worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    eprintln!("WORST {:e} {}", worst[0].0, worst[0].1);
    assert!(
        worst[0].0 < UNIAXIAL_RTOL,
        "worst: {:e} {}",
        worst[0].0,
        worst[0].1
    );
}
