//! The Piola tangent `A_iJkL = dP_iJ/dF_kL` (`kernel::general::piola_tangent`, dual numbers on
//! the principal strains and the fully symmetric `2 dS/dC`) against independent references:
//! - the material-linear closed form at `F = I`, `A = <n_i n_J n_k n_L>` =
//!   `(d_iJ d_kL + d_ik d_JL + d_iL d_Jk)/8` on the circle and `/15` on the sphere
//!   (docs/MODEL.md §10; the moments of the isotropic distribution);
//! - central differences of `P(F)` from `stress_state` (Richardson-extrapolated, error
//!   `O(h^4)`) at random deformation gradients in 2D and 3D, for the paper's law (near the lock
//!   included), saenopy's law and the unit kernel, and at repeated principal stretches (rotated
//!   axisymmetric `F`), where the principal frame is not unique;
//! - the major symmetry `A_iJkL = A_kLiJ` of the virial kernel's Hessian of `W`.

#![allow(clippy::needless_range_loop)] // tensor index loops

use fibernet::kernel::Kernel;
use fibernet::kernel::general::{piola_tangent, stress_state};
use fibernet::{FiberLaw, LinearLaw, PaperLaw, SaenopyLaw};
use proptest::prelude::*;

type Tensor = Vec<Vec<Vec<Vec<f64>>>>;

/// Rotation matrices: 2D by `a`, 3D by the Euler angles `(a, b, c)` (z-y-z).
fn rotation(n: usize, a: f64, b: f64, c: f64) -> Vec<Vec<f64>> {
    let rz = |t: f64| {
        vec![
            vec![t.cos(), -t.sin(), 0.0],
            vec![t.sin(), t.cos(), 0.0],
            vec![0.0, 0.0, 1.0],
        ]
    };
    if n == 2 {
        return vec![vec![a.cos(), -a.sin()], vec![a.sin(), a.cos()]];
    }
    let ry = vec![
        vec![b.cos(), 0.0, b.sin()],
        vec![0.0, 1.0, 0.0],
        vec![-b.sin(), 0.0, b.cos()],
    ];
    mul(&mul(&rz(a), &ry), &rz(c))
}

fn mul(x: &[Vec<f64>], y: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = x.len();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (0..n).map(|k| x[i][k] * y[k][j]).sum())
                .collect()
        })
        .collect()
}

/// `F = R1 diag(l) R2`.
fn gradient(l: &[f64], r1: &[Vec<f64>], r2: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = l.len();
    let d: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| if i == j { l[i] } else { 0.0 }).collect())
        .collect();
    mul(&mul(r1, &d), r2)
}

fn piola<L: FiberLaw>(law: &L, kernel: Kernel, f: &[Vec<f64>]) -> Vec<Vec<f64>> {
    stress_state(law, kernel, f).unwrap().piola
}

/// `dP/dF` by central differences with steps `h` and `h/2`, Richardson-extrapolated.
fn central<L: FiberLaw>(law: &L, kernel: Kernel, f: &[Vec<f64>], h: f64) -> Tensor {
    let n = f.len();
    let mut a = vec![vec![vec![vec![0.0; n]; n]; n]; n];
    for k in 0..n {
        for l in 0..n {
            let diff = |s: f64| {
                let (mut fp, mut fm) = (f.to_vec(), f.to_vec());
                fp[k][l] += s;
                fm[k][l] -= s;
                let (pp, pm) = (piola(law, kernel, &fp), piola(law, kernel, &fm));
                (0..n)
                    .map(|i| (0..n).map(|j| (pp[i][j] - pm[i][j]) / (2.0 * s)).collect())
                    .collect::<Vec<Vec<f64>>>()
            };
            let (d1, d2) = (diff(h), diff(0.5 * h));
            for i in 0..n {
                for j in 0..n {
                    a[i][j][k][l] = (4.0 * d2[i][j] - d1[i][j]) / 3.0;
                }
            }
        }
    }
    a
}

fn max_abs(t: &Tensor) -> f64 {
    t.iter()
        .flatten()
        .flatten()
        .flatten()
        .fold(0.0, |m, v| m.max(v.abs()))
}

/// `max |A - B| / max |B|`.
fn rel_diff(a: &Tensor, b: &Tensor) -> f64 {
    let d: f64 = a
        .iter()
        .flatten()
        .flatten()
        .flatten()
        .zip(b.iter().flatten().flatten().flatten())
        .fold(0.0, |m, (x, y)| m.max((x - y).abs()));
    d / max_abs(b)
}

fn major_asymmetry(a: &Tensor) -> f64 {
    let n = a.len();
    let mut m: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                for l in 0..n {
                    m = m.max((a[i][j][k][l] - a[k][l][i][j]).abs());
                }
            }
        }
    }
    m / max_abs(a)
}

#[test]
fn material_linear_at_identity_is_the_fourth_moment() {
    for (n, denom) in [(2usize, 8.0), (3, 15.0)] {
        let id: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect())
            .collect();
        let a = piola_tangent(&LinearLaw, Kernel::Virial, &id).unwrap();
        let dl = |i: usize, j: usize| f64::from(u8::from(i == j));
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    for l in 0..n {
                        let want =
                            (dl(i, j) * dl(k, l) + dl(i, k) * dl(j, l) + dl(i, l) * dl(j, k))
                                / denom;
                        assert!(
                            (a[i][j][k][l] - want).abs() <= 1e-14,
                            "dim {n} A[{i}{j}{k}{l}] = {} != {want}",
                            a[i][j][k][l]
                        );
                    }
                }
            }
        }
    }
}

/// Rotated axisymmetric `F` (two equal principal stretches) and an isotropic one: the frame
/// of the equal pair is arbitrary; the tangent must not depend on it.
#[test]
fn repeated_principal_stretches_match_central_differences() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    let r1 = rotation(3, 0.3, 1.1, -0.4);
    let r2 = rotation(3, -0.7, 0.5, 0.2);
    for l in [
        [1.2, 0.9, 0.9],
        [0.95, 1.1, 1.1],
        [1.1, 1.1, 1.1],
        [0.9, 0.9, 0.9],
    ] {
        let f = gradient(&l, &r1, &r2);
        let a = piola_tangent(&law, Kernel::Virial, &f).unwrap();
        let c = central(&law, Kernel::Virial, &f, 1e-4);
        let e = rel_diff(&a, &c);
        assert!(e < 1e-8, "l = {l:?}: AD vs central differences {e:.2e}");
        assert!(major_asymmetry(&a) < 1e-12, "l = {l:?}");
    }
}

/// Near the lock the tangent grows like the law's stiffness; relative agreement still holds.
#[test]
fn near_the_lock_matches_central_differences() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for (n, l) in [(2usize, vec![1.297, 0.8]), (3, vec![1.297, 0.9, 0.8])] {
        let f = gradient(
            &l,
            &rotation(n, 0.4, 0.9, 0.1),
            &rotation(n, -0.2, 0.3, 1.0),
        );
        let a = piola_tangent(&law, Kernel::Virial, &f).unwrap();
        let c = central(&law, Kernel::Virial, &f, 2e-6);
        let e = rel_diff(&a, &c);
        assert!(e < 1e-7, "dim {n}: AD vs central differences {e:.2e}");
        assert!(max_abs(&a) > 1e3, "the lock's stiffness is seen");
    }
}

/// Central differences with step `1e-4` need every principal strain further than that from 0:
/// where one crosses 0 the crossover cone passes through a principal axis and `P` is less
/// smooth (at `e_1 = 7.8e-5` the `h = 1e-4` differences are off by `2e-6`, the `h = 1e-5` ones
/// agree with the dual numbers to `1e-10`).
fn clear_of_zero(l: &[f64]) -> bool {
    l.iter().all(|x| (x - 1.0).abs() > 1e-3)
}

fn check_random<L: FiberLaw>(law: &L, kernel: Kernel, l: &[f64], angles: [f64; 6], tol: f64) {
    let n = l.len();
    let f = gradient(
        l,
        &rotation(n, angles[0], angles[1], angles[2]),
        &rotation(n, angles[3], angles[4], angles[5]),
    );
    let a = piola_tangent(law, kernel, &f).unwrap();
    let c = central(law, kernel, &f, 1e-4);
    let e = rel_diff(&a, &c);
    assert!(e < tol, "l = {l:?}: AD vs central differences {e:.2e}");
    if kernel == Kernel::Virial {
        assert!(major_asymmetry(&a) < 1e-12, "l = {l:?}: major symmetry");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn paper_law_2d(l1 in 0.6f64..1.28, l2 in 0.6f64..1.28,
                    a in -3.0f64..3.0, b in -3.0f64..3.0) {
        prop_assume!(clear_of_zero(&[l1, l2]));
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        check_random(&law, Kernel::Virial, &[l1, l2], [a, 0.0, 0.0, b, 0.0, 0.0], 1e-8);
        check_random(&law, Kernel::Unit, &[l1, l2], [a, 0.0, 0.0, b, 0.0, 0.0], 1e-8);
    }

    #[test]
    fn paper_law_3d(l in prop::array::uniform3(0.6f64..1.28),
                    ang in prop::array::uniform6(-3.0f64..3.0)) {
        prop_assume!(clear_of_zero(&l));
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        check_random(&law, Kernel::Virial, &l, ang, 1e-8);
    }

    #[test]
    fn unit_kernel_3d(l in prop::array::uniform3(0.6f64..1.28),
                      ang in prop::array::uniform6(-3.0f64..3.0)) {
        prop_assume!(clear_of_zero(&l));
        let law = PaperLaw::new(0.2, 0.5).unwrap();
        check_random(&law, Kernel::Unit, &l, ang, 1e-8);
    }

    #[test]
    fn saenopy_law_3d(l in prop::array::uniform3(0.7f64..1.3),
                      ang in prop::array::uniform6(-3.0f64..3.0)) {
        prop_assume!(clear_of_zero(&l));
        let law = SaenopyLaw::new(1.0, Some(0.05), Some(0.1), Some(0.05)).unwrap();
        check_random(&law, Kernel::Virial, &l, ang, 1e-8);
    }
}
