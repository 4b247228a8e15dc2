//! Closed-form limits against tools/ref_limits.py (mpmath, 50 digits; quadrature of the defining
//! integrals, and the numerical limit of the full problem; tests/data/limits_reference.json).

mod common;
use common::{LIMITS_RTOL, load, num, rel};
use fibernet::PaperLaw;
use fibernet::analytic::limits::limits;
use fibernet::analytic::{far_field, small_strain};
use std::f64::consts::PI;

#[test]
fn small_strain_and_far_field_limits_match_reference() {
    let data = load("limits_reference.json");
    for c in data["small_strain"].as_array().unwrap() {
        let eta = num(c, "eta").unwrap();
        let l = limits(&PaperLaw::new(eta, 0.3).unwrap()).unwrap();
        for (name, got) in [
            ("nu_c", l.nu_c),
            ("alpha0_c", l.alpha0_c),
            ("fb_small", l.fb_small),
            ("e0_zz", l.e0_zz),
            ("n", l.n),
            ("alpha0_far", l.alpha0_far),
            ("fb_far", l.fb_far),
        ] {
            let want = num(c, name).unwrap();
            assert!(
                rel(got, want) < LIMITS_RTOL,
                "eta {eta} {name}: {got} vs {want}"
            );
        }
        let rs = num(c, "rho_slope").unwrap();
        assert!(
            (l.rho_slope - rs).abs() < LIMITS_RTOL * (1.0 + rs.abs()),
            "eta {eta} rho_slope"
        );
    }
}

#[test]
fn issue_3_limits_example() {
    // Issue 3: `fibernet limits --eta 0.05 --json` gives n = 0.2825975479665 and
    // nu_c = 1.519528867683 (13 digits).
    let l = limits(&PaperLaw::bilinear(0.05).unwrap()).unwrap();
    assert!(rel(l.n, 0.2825975479665) < 5e-13);
    assert!(rel(l.nu_c, 1.519528867683) < 5e-13);
}

#[test]
fn eta_where_nu_c_is_one() {
    let data = load("limits_reference.json");
    let want = num(&data, "eta_nu_c_equals_1").unwrap();
    assert!(rel((4.0 - PI) / (4.0 + PI), want) < 1e-15);
    assert!(rel(small_strain::nu_c(want).unwrap(), 1.0) < 1e-14);
}

#[test]
fn extreme_eta_tables() {
    let data = load("limits_reference.json");
    for c in data["eta_small"].as_array().unwrap() {
        let eta = num(c, "eta").unwrap();
        assert!(
            rel(small_strain::nu_c(eta).unwrap(), num(c, "nu_c").unwrap()) < LIMITS_RTOL,
            "eta {eta}"
        );
        assert!(
            rel(far_field::exponent(eta).unwrap(), num(c, "n").unwrap()) < LIMITS_RTOL,
            "eta {eta}"
        );
    }
    for c in data["eta_near_1"].as_array().unwrap() {
        let eta = 1.0 - num(c, "one_minus_eta").unwrap();
        assert!(
            rel(small_strain::nu_c(eta).unwrap(), num(c, "nu_c").unwrap()) < LIMITS_RTOL,
            "eta {eta}"
        );
        assert!(
            rel(far_field::exponent(eta).unwrap(), num(c, "n").unwrap()) < LIMITS_RTOL,
            "eta {eta}"
        );
        assert!(
            rel(small_strain::e0_zz(eta).unwrap(), num(c, "e0_zz").unwrap()) < LIMITS_RTOL,
            "eta {eta}"
        );
    }
}
