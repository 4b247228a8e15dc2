//! saenopy's semi-affine fiber law (`fibernet::SaenopyLaw`) against the package's own
//! definitions, transcribed from `saenopy/materials.py` (rgerum/saenopy,
//! `SemiAffineFiberMaterial.force` and `.energy`):
//!
//! ```text
//! buckling (x < 0):      force  = k d_0 exp(x/d_0) - d_0 k
//!                        energy = k d_0^2 exp(x/d_0) - k d_0 x - k d_0^2
//! linear (else):         force  = k x,   energy = 0.5 k x^2
//! stretching (lambda_s <= x):
//!                        force  = k lambda_s - d_s k + d_s k exp((x - lambda_s)/d_s)
//!                        energy = -0.5 lambda_s^2 k + d_s k lambda_s - d_s^2 k
//!                                 + d_s^2 k exp((x - lambda_s)/d_s) - d_s k x + lambda_s k x
//! stiffness: k exp(x/d_0) (x < 0), k, k exp((x - lambda_s)/d_s) (x > lambda_s)
//! ```
//!
//! The literal forms are evaluated here in double precision at strains where they do not
//! cancel; fibernet's forms (`expm1`, series near the branch starts) must agree to 1e-13. The
//! stiffness is the AD derivative of the tension, the tension that of the energy. And saenopy's
//! `W(F)`, the mean of the energy over a set of directions, converges to fibernet's orientation
//! average as the set grows (a Fibonacci lattice on the sphere, error falling like `1/N`).

mod common;
use common::rel;
use fibernet::kernel::Kernel;
use fibernet::kernel::sphere::principal;
use fibernet::{FiberError, FiberLaw, SaenopyLaw};
use num_dual::{Dual64, first_derivative};

/// saenopy's documented collagen parameters (its docs and examples:
/// `SemiAffineFiberMaterial(1645, 0.0008, 0.0075, 0.033)`).
fn collagen() -> SaenopyLaw {
    SaenopyLaw::new(1645.0, Some(0.0008), Some(0.0075), Some(0.033)).unwrap()
}

/// saenopy's force and energy, literally.
fn saenopy_force_energy(k: f64, d0: f64, ls: f64, ds: f64, x: f64) -> (f64, f64) {
    if x < 0.0 {
        (
            k * d0 * (x / d0).exp() - d0 * k,
            k * d0 * d0 * (x / d0).exp() - k * d0 * x - k * d0 * d0,
        )
    } else if x < ls {
        (k * x, 0.5 * k * x * x)
    } else {
        let d2k = ds * ds * k;
        (
            k * ls - ds * k + ds * k * ((x - ls) / ds).exp(),
            -0.5 * ls * ls * k + ds * k * ls - d2k + d2k * ((x - ls) / ds).exp() - ds * k * x
                + ls * k * x,
        )
    }
}

#[test]
fn tension_and_energy_are_saenopys() {
    let law = collagen();
    let (k, d0, ls, ds) = (1645.0, 0.0008, 0.0075, 0.033);
    // Strains where the literal forms do not cancel badly (away from the starts of the branches).
    for x in [
        -0.5, -0.05, -0.004, -0.002, 0.001, 0.005, 0.02, 0.1, 0.3, 0.6, 1.0,
    ] {
        let (t, u) = saenopy_force_energy(k, d0, ls, ds, x);
        let tt = law.tension(x);
        let uu = law.energy(x);
        assert!(rel(tt, t) < 1e-13, "T({x}) = {tt} vs saenopy {t}");
        assert!(rel(uu, u) < 1e-12, "U({x}) = {uu} vs saenopy {u}");
    }
    // Without d0: linear compression; without lambda_s, ds: no stiffening.
    let lin = SaenopyLaw::new(3.0, None, None, None).unwrap();
    assert_eq!(lin.tension(-0.3), 3.0 * -0.3);
    assert_eq!(lin.tension(0.8), 3.0 * 0.8);
    assert!(rel(lin.energy(-0.3), 1.5 * 0.09) < 1e-15);
    assert_eq!(lin.buckled_linear_stiffness(), Some(3.0));
}

#[test]
fn stiffness_tension_energy_chain() {
    let law = collagen();
    let (k, d0, ls, ds) = (1645.0, 0.0008, 0.0075, 0.033);
    for x in [-0.3, -0.001, -1e-9, 1e-9, 0.004, 0.0075, 0.01, 0.2] {
        let (t, c) = first_derivative(
            |e: Dual64| {
                if e.re < 0.0 {
                    law.buckled_tension(e)
                } else {
                    law.taut_tension(e)
                }
            },
            x,
        );
        let (_, du) = first_derivative(|e: Dual64| law.energy(e), x);
        let stiff = if x < 0.0 {
            k * (x / d0).exp()
        } else if x < ls {
            k
        } else {
            k * ((x - ls) / ds).exp()
        };
        assert!(rel(c, stiff) < 1e-12, "c({x}) = {c} vs {stiff}");
        assert!(rel(du, t) < 1e-12, "U'({x}) = {du} vs T = {t}");
    }
    // Continuity at the branch starts (the literal forms cancel there; ours do not).
    assert!(rel(law.tension(ls), k * ls) < 1e-15);
    assert!(rel(law.energy(ls), 0.5 * k * ls * ls) < 1e-15);
    assert!(rel(law.buckled_tension(-1e-12), -k * 1e-12) < 1e-9);
    // Tiny d0 (saenopy's floor is 1e-30) and a huge k: finite and of the right sign.
    let tiny = SaenopyLaw::new(1e10, Some(1e-30), Some(0.0), Some(0.5)).unwrap();
    assert!(rel(tiny.tension(-0.1), -1e10 * 1e-30) < 1e-15);
    assert!(tiny.energy(-0.1f64) > 0.0 && tiny.energy(-0.1f64).is_finite());
    // lambda_s = 0: the stiffening starts at zero strain, c(0+) = k.
    assert_eq!(tiny.small_strain_stiffness(), (1e10, 1e10));
}

#[test]
fn parameters_are_checked() {
    let err = |r: Result<SaenopyLaw, FiberError>| match r {
        Err(FiberError::OutOfRange { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    assert_eq!(err(SaenopyLaw::new(0.0, None, None, None)), "k");
    assert_eq!(err(SaenopyLaw::new(f64::NAN, None, None, None)), "k");
    assert_eq!(err(SaenopyLaw::new(f64::INFINITY, None, None, None)), "k");
    assert_eq!(err(SaenopyLaw::new(1.0, Some(0.0), None, None)), "d0");
    assert_eq!(err(SaenopyLaw::new(1.0, Some(f64::NAN), None, None)), "d0");
    assert_eq!(
        err(SaenopyLaw::new(1.0, None, Some(-0.1), Some(0.1))),
        "lambda_s"
    );
    assert_eq!(err(SaenopyLaw::new(1.0, None, Some(0.1), Some(0.0))), "ds");
    // The stiffening would overflow a double before unit strain.
    assert_eq!(err(SaenopyLaw::new(1.0, None, Some(0.0), Some(1e-3))), "ds");
    assert_eq!(
        err(SaenopyLaw::new(1e306, None, Some(0.0), Some(0.01))),
        "k"
    );
    assert!(matches!(
        SaenopyLaw::new(1.0, None, Some(0.1), None),
        Err(FiberError::InvalidLaw { .. })
    ));
    assert!(fibernet::Model::new(collagen()).is_ok());
}

/// The mean of saenopy's energy over a Fibonacci lattice of `n` directions on the unit sphere.
fn lattice_mean(law: &SaenopyLaw, l: [f64; 3], n: usize) -> f64 {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let (k, d0, ls, ds) = (
        law.k(),
        law.d0().unwrap(),
        law.lambda_s().unwrap(),
        law.ds().unwrap(),
    );
    let mut sum = 0.0;
    for i in 0..n {
        let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
        let r = (1.0 - z * z).sqrt();
        let (s, c) = (golden * i as f64).sin_cos();
        let m = ((l[0] * r * c).powi(2) + (l[1] * r * s).powi(2) + (l[2] * z).powi(2)).sqrt();
        sum += saenopy_force_energy(k, d0, ls, ds, m - 1.0).1;
    }
    sum / n as f64
}

#[test]
fn mean_over_directions_converges_to_the_orientation_average() {
    let law = collagen();
    let l = [1.08, 0.97, 0.93];
    let w = principal(&law, Kernel::Virial, [l[0] - 1.0, l[1] - 1.0, l[2] - 1.0])
        .unwrap()
        .energy;
    let errs: Vec<f64> = [1000, 8000, 64000]
        .iter()
        .map(|&n| rel(lattice_mean(&law, l, n), w))
        .collect();
    eprintln!("lattice errors {errs:?}");
    // The error falls at least like 1/N (a factor 8 per step, allowing a margin of 2).
    assert!(
        errs[1] < errs[0] / 4.0 && errs[2] < errs[1] / 4.0,
        "{errs:?}"
    );
    assert!(errs[2] < 1e-5, "{errs:?}");
}
