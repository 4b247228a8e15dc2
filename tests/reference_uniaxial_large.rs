//! Uniaxial points at large axial stretch (laws without a lock) against
//! `tools/ref_uniaxial_large.py` (mpmath, 40 digits, its own quadrature and root finder). Before
//! the taut side graded its panels toward the branch point of `|m|` near `a0`, these were off by
//! 4e-4 (unit kernel) and 1.5e-5 relative (virial) at `lz = 1000`, and by 6e-9 at `lz = 100`.
//! The script integrates in its own variable (`tan(pi/2 - a) = (l2/l1) sinh u`, no branch point
//! near the real axis) where the library grades Gauss-Legendre panels in the angle and uses
//! Carlson's `R_D` on the buckled side.

mod common;
use common::{load, num, rel};
use fibernet::{Kernel, Law, Model, PaperLaw, Stretch};

#[test]
fn large_stretch_points_match_mpmath() {
    let data = load("uniaxial_large_reference.json");
    let cases = data["cases"].as_array().unwrap();
    // The four cases of the script, among them the virial kernel at lz = 100 (lx = e^-146.8,
    // far below the smallest double; the solver works with ln lx alone).
    let mut seen: Vec<(String, f64)> = Vec::new();
    for c in cases {
        let kernel = match c["kernel"].as_str().unwrap() {
            "unit" => Kernel::Unit,
            _ => Kernel::Virial,
        };
        let eta = num(c, "eta").unwrap();
        let lz = num(c, "stretch").unwrap();
        let m = Model::new(Law::Paper(PaperLaw::bilinear(eta).unwrap()))
            .unwrap()
            .with_kernel(kernel);
        seen.push((c["kernel"].as_str().unwrap().to_string(), lz));
        let p = m.uniaxial(Stretch::Axial(lz)).unwrap();
        let x = num(c, "ln_lambda_x").unwrap();
        let ls = num(c, "ln_sigma_zz").unwrap();
        assert!(
            rel(p.ln_lambda_x, x) < 1e-13,
            "{kernel:?} eta {eta} lz {lz}: ln lx {} vs {x}",
            p.ln_lambda_x
        );
        assert!(
            (p.ln_sigma_zz - ls).abs() < 1e-12,
            "{kernel:?} eta {eta} lz {lz}: ln Sigma_zz {} vs {ls}",
            p.ln_sigma_zz
        );
    }
    for (kernel, lz) in [
        ("unit", 1000.0),
        ("virial", 30.0),
        ("unit", 100.0),
        ("virial", 100.0),
    ] {
        assert!(
            seen.iter().any(|(k, l)| k == kernel && *l == lz),
            "missing case {kernel} lz = {lz} in uniaxial_large_reference.json: {seen:?}"
        );
    }
}
