//! The paper law's strain energy against an mpmath quadrature of its tension
//! (`tools/ref_paper_energy.py`, 50 digits; `tests/data/paper_energy_reference.json`), on both
//! sides of every switch of the code's series (docs/MODEL.md §1) and of its closed form.

use fibernet::{FiberLaw, PaperLaw};

#[test]
fn paper_energy_matches_a_quadrature_of_the_tension() {
    let data: serde_json::Value =
        serde_json::from_str(include_str!("data/paper_energy_reference.json")).unwrap();
    let mut worst: f64 = 0.0;
    for row in data["rows"].as_array().unwrap() {
        let es = row["eps_star"].as_f64().unwrap();
        let e = row["e"].as_f64().unwrap();
        let reference: f64 = row["energy"].as_str().unwrap().parse().unwrap();
        let law = PaperLaw::new(0.05, es).unwrap();
        let u: f64 = law.energy(e);
        let rel = (u - reference).abs() / reference;
        // Near the lock the closed form loses digits in 1 - u: that error is the strain's own
        // rounding, `eps/(1 - u)` relative to the singular part.
        let allowed = 4.0 * f64::EPSILON * (1.0 + (e / es) / (1.0 - e / es));
        assert!(
            rel <= allowed,
            "eps* = {es}, e = {e}: U = {u:e}, reference {reference:e}, relative {rel:e}"
        );
        worst = worst.max(rel);
    }
    println!("worst relative error {worst:e}");
}

#[test]
fn paper_energy_is_half_the_square_at_small_strain_and_eta_times_it_when_buckled() {
    // U = eps*^2 sum_k (k+1)/(k+2) u^(k+2) = e^2/2 (1 + 4u/3 + 3u^2/2 + O(u^3)): the leading
    // terms, and the remainder approaching its u^2 term at the O(u) rate.
    let law = PaperLaw::new(0.25, 0.3).unwrap();
    for &u in &[1e-2, 1e-3, 1e-4] {
        let e: f64 = u * 0.3;
        let rest = law.energy(e) / (0.5 * e * e) - 1.0 - 4.0 * u / 3.0;
        // The next term is 8u^3/5 (coefficient 2 (k+1)/(k+2) at k = 3).
        assert!((rest / (u * u) - 1.5).abs() < 2.0 * u, "u = {u}: {rest}");
    }
    let e: f64 = -0.1;
    assert_eq!(law.energy(e), 0.25 * e * e / 2.0);
}
