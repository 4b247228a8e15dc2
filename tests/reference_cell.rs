//! The cell solver against the independent reference of tools/ref_cell.py (Chebyshev collocation
//! in s = ln(R/Rc) with Newton on all nodal values, mpmath at 30 digits, infinite sheet truncated
//! at 1e10 Rc with the power-law Robin condition; tests/data/cell_reference.json). Issue 4, item 6:
//! k(Rc), lambda_r(Rc) and the traction to 1e-9, every field value to 1e-8.

mod common;
use common::{load, num, nums, rel};
use fibernet::problems::cell::{CellLoad, CellOptions, Outer, solve_cell};
use fibernet::{Kernel, PaperLaw};

#[test]
fn cell_boundary_values_and_fields_match_reference() {
    let data = load("cell_reference.json");
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 10);
    let mut worst_b = (0.0f64, String::new());
    let mut worst_f = (0.0f64, String::new());
    for c in cases {
        let eta = num(c, "eta").unwrap();
        let es = num(c, "eps_star").unwrap_or(f64::INFINITY);
        let law = PaperLaw::new(eta, es).unwrap();
        let kernel = match c["kernel"].as_str().unwrap() {
            "unit" => Kernel::Unit,
            _ => Kernel::Virial,
        };
        let outer = num(c, "outer").map_or(Outer::Infinite, Outer::Fixed);
        let uc = num(c, "contraction").unwrap();
        let sol = solve_cell(
            &law,
            kernel,
            CellLoad::Contraction(uc),
            outer,
            &CellOptions::default(),
        )
        .unwrap();
        let tag = format!("eta {eta} eps* {es} {kernel:?} {outer:?} uc {uc}");
        for (name, got) in [
            ("k_c", sol.k_c()),
            ("lambda_r_c", sol.lambda_r_c()),
            ("traction", sol.traction),
        ] {
            let e = rel(got, num(c, name).unwrap());
            if e > worst_b.0 {
                worst_b = (e, format!("{tag} {name}"));
            }
        }
        if let Some(n) = num(c, "n") {
            assert!(rel(sol.n.unwrap(), n) < 1e-14, "{tag}: n");
        }
        let fc = &c["fields"];
        let radii = nums(fc, "r");
        let f = sol.fields_at(&law, kernel, &radii).unwrap();
        for (name, got) in [
            ("u", &f.u),
            ("lambda_r", &f.lambda_r),
            ("k", &f.k),
            ("sigma_rr", &f.sigma_rr),
            ("sigma_pp", &f.sigma_pp),
        ] {
            let want = nums(fc, name);
            for (i, (&g, &w)) in got.iter().zip(&want).enumerate() {
                // u vanishes at the fixed rim: compare it absolutely there.
                let e = if w.abs() < 1e-12 {
                    (g - w).abs()
                } else {
                    rel(g, w)
                };
                if e > worst_f.0 {
                    worst_f = (e, format!("{tag} {name} at R = {}", radii[i]));
                }
            }
        }
    }
    eprintln!(
        "WORST boundary {:e} ({}), field {:e} ({})",
        worst_b.0, worst_b.1, worst_f.0, worst_f.1
    );
    assert!(worst_b.0 < 1e-9, "boundary: {:e} {}", worst_b.0, worst_b.1);
    assert!(worst_f.0 < 1e-8, "fields: {:e} {}", worst_f.0, worst_f.1);
}
