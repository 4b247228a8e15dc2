//! The stress of a general deformation gradient `F` in two or three dimensions (one code path,
//! the dimension a parameter; MODEL.md §10).
//!
//! An isotropic network's averages depend on the principal stretches only. With
//! `C - I = F^T F - I = H + H^T + H^T H`, `H = F - I` (formed without cancellation, so strains of
//! `1e-10` keep their digits), the eigen-decomposition `C - I = Q diag(E_i) Q^T` gives the
//! principal strains `e_i = E_i/(1 + sqrt(1 + E_i))` and the principal frame `Q`. The kernel of the
//! dimension gives `W` and `I_i = <T n_i^2/|m|^p>` (circle: [`crate::kernel::stress`]; sphere:
//! [`crate::kernel::sphere`]); then
//!
//! ```text
//! S = Q diag(I_i) Q^T        (second Piola–Kirchhoff stress; = 2 dW/dC for the virial kernel)
//! P = F S                    (first Piola stress; = dW/dF for the virial kernel)
//! sigma = (1/J) P F^T        (Cauchy stress), J = det F
//! ```
//!
//! For the unit-direction kernel `P` is defined by the same formula (`J sigma F^-T`); it is not
//! the derivative of `W` (that kernel derives from no energy). All stresses in units of
//! `rho0 c0` (2D: per reference area; 3D: per reference volume).

use crate::Number;
use crate::error::FiberError;
use crate::kernel::sphere;
use crate::kernel::stress::{Kernel, energy_density, reduced_integrals};
use crate::kinematics::{Deformation, buckled_fraction};
use crate::law::FiberLaw;
use nalgebra::{DMatrix, Matrix2, Matrix3};
use std::f64::consts::FRAC_2_PI;

/// The dimension of the network: fibers isotropic on the unit circle or the unit sphere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub enum Dim {
    /// Planar networks (the paper's model).
    #[default]
    Two,
    /// Three-dimensional networks.
    Three,
}

impl Dim {
    /// 2 or 3.
    pub fn n(self) -> usize {
        match self {
            Dim::Two => 2,
            Dim::Three => 3,
        }
    }

    /// The dimension of `n` (2 or 3).
    ///
    /// # Errors
    /// [`FiberError::OutOfRange`] for any other number.
    pub fn from_n(n: usize) -> Result<Self, FiberError> {
        match n {
            2 => Ok(Dim::Two),
            3 => Ok(Dim::Three),
            _ => Err(FiberError::OutOfRange {
                name: "dim",
                range: "{2, 3}",
                value: n as f64,
            }),
        }
    }
}

/// The orientation averages of principal strains `e` (length 2 or 3, any order, by dimension):
/// `(W, [I_i], fb)` (module docs).
///
/// # Errors
/// As [`crate::kernel::stress::reduced_integrals`] (2D) or [`sphere::principal`] (3D).
pub fn principal_averages<L: FiberLaw, D: Number>(
    law: &L,
    kernel: Kernel,
    e: &[D],
) -> Result<(D, Vec<D>, D), FiberError> {
    match e.len() {
        2 => {
            let def = Deformation::from_strains(e[0], e[1]);
            let r = reduced_integrals(law, kernel, &def)?;
            let w = energy_density(law, &def)?;
            let a0 = if e[0].re() >= e[1].re() {
                def.crossover()
            } else {
                Deformation::from_strains(e[1], e[0]).crossover()
            };
            Ok((
                w,
                vec![r.i11 * FRAC_2_PI, r.i22 * FRAC_2_PI],
                buckled_fraction(a0),
            ))
        }
        3 => {
            let s = sphere::principal(law, kernel, [e[0], e[1], e[2]])?;
            Ok((s.energy, s.i.to_vec(), s.fb))
        }
        n => Err(FiberError::OutOfRange {
            name: "dim",
            range: "{2, 3}",
            value: n as f64,
        }),
    }
}

/// The state of stress of one deformation gradient (`fibernet stress`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StressState {
    /// 2 or 3.
    pub dim: usize,
    /// The deformation gradient, row-major.
    pub deformation: Vec<Vec<f64>>,
    /// `J = det F`.
    pub j: f64,
    /// Energy density `W = <U(|F n| - 1)>`.
    pub energy: f64,
    /// First Piola stress `P = F S` (`dW/dF` for the virial kernel), row-major.
    pub piola: Vec<Vec<f64>>,
    /// Cauchy stress `(1/J) P F^T`, row-major.
    pub cauchy: Vec<Vec<f64>>,
    /// Principal stretches (square roots of the eigenvalues of `F^T F`), largest first.
    pub principal_stretches: Vec<f64>,
    /// Principal Cauchy stresses `l_i^2 I_i / J`, in the order of `principal_stretches`.
    pub principal_cauchy: Vec<f64>,
    /// Buckled fraction of the fiber directions.
    pub fb: f64,
}

fn to_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A checked deformation gradient with its principal frame: `C - I = Q diag(E_i) Q^T`, and the
/// principal strains `e_i = E_i/(1 + sqrt(1 + E_i))` in the order of `Q`'s columns.
struct Frame {
    fm: DMatrix<f64>,
    j: f64,
    strains: Vec<f64>,
    q: DMatrix<f64>,
}

/// `F` checked (2 x 2 or 3 x 3, finite, `det F > 0`) and its principal frame (module docs).
fn principal_frame(f: &[Vec<f64>]) -> Result<Frame, FiberError> {
    let n = f.len();
    if !(n == 2 || n == 3) || f.iter().any(|r| r.len() != n) {
        return Err(FiberError::OutOfRange {
            name: "deformation",
            range: "a 2 x 2 or 3 x 3 matrix",
            value: n as f64,
        });
    }
    if let Some(v) = f.iter().flatten().find(|v| !v.is_finite()) {
        return Err(FiberError::NotFinite {
            name: "deformation",
            value: *v,
        });
    }
    let fm = DMatrix::from_fn(n, n, |i, j| f[i][j]);
    let j = fm.determinant();
    if j.is_nan() || j <= 0.0 {
        return Err(FiberError::OutOfRange {
            name: "deformation",
            range: "matrices with det F > 0",
            value: j,
        });
    }
    let h = &fm - DMatrix::identity(n, n);
    let big = &h + h.transpose() + h.transpose() * &h; // C - I
    let (vals, q) = if n == 2 {
        let m = Matrix2::from_fn(|i, k| big[(i, k)]);
        let eig = m.symmetric_eigen();
        (
            eig.eigenvalues.iter().copied().collect::<Vec<_>>(),
            DMatrix::from_fn(2, 2, |i, k| eig.eigenvectors[(i, k)]),
        )
    } else {
        let m = Matrix3::from_fn(|i, k| big[(i, k)]);
        let eig = m.symmetric_eigen();
        (
            eig.eigenvalues.iter().copied().collect::<Vec<_>>(),
            DMatrix::from_fn(3, 3, |i, k| eig.eigenvectors[(i, k)]),
        )
    };
    // Principal strains e = E/(1 + sqrt(1 + E)); E >= -1 up to rounding (det F > 0).
    let strains: Vec<f64> = vals
        .iter()
        .map(|&e_big| e_big / (1.0 + (1.0 + e_big).max(0.0).sqrt()))
        .collect();
    Ok(Frame { fm, j, strains, q })
}

/// The stress of a deformation gradient `F` (2 x 2 or 3 x 3, row-major), the dimension given by
/// its size.
///
/// ```
/// use fibernet::{LinearLaw, kernel::{Kernel, general::stress_state}};
/// // Material-linear 3D small shear: sigma_xy = 2 mu eps_xy = gamma/15 (mu = 1/15).
/// let g = 1e-7;
/// let s = stress_state(&LinearLaw, Kernel::Virial, &[vec![1.0, g, 0.0], vec![0.0, 1.0, 0.0], vec![0.0, 0.0, 1.0]]).unwrap();
/// approx::assert_relative_eq!(s.cauchy[0][1], g / 15.0, max_relative = 1e-6);
/// ```
///
/// # Errors
/// [`FiberError::OutOfRange`] for a matrix that is not 2 x 2 or 3 x 3 or has `det F <= 0`;
/// [`FiberError::NotFinite`] for a non-finite entry; the kernel's errors (the lock, ...).
pub fn stress_state<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    f: &[Vec<f64>],
) -> Result<StressState, FiberError> {
    let n = f.len();
    let Frame { fm, j, strains, q } = principal_frame(f)?;
    let (w, i, fb) = principal_averages(law, kernel, &strains)?;
    let s = &q * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(i.clone())) * q.transpose();
    let p = &fm * &s;
    let sigma = &p * fm.transpose() / j;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| strains[b].total_cmp(&strains[a]));
    let principal_stretches = order.iter().map(|&k| 1.0 + strains[k]).collect();
    let principal_cauchy = order
        .iter()
        .map(|&k| (1.0 + strains[k]).powi(2) * i[k] / j)
        .collect();
    let state = StressState {
        dim: n,
        deformation: f.to_vec(),
        j,
        energy: w,
        piola: to_rows(&p),
        cauchy: to_rows(&sigma),
        principal_stretches,
        principal_cauchy,
        fb,
    };
    if state.piola.iter().flatten().any(|v| v.is_nan()) || w.is_nan() || fb.is_nan() {
        return Err(FiberError::NotANumber { at: "the stress" });
    }
    Ok(state)
}

/// The tangent of the first Piola stress, `A[i][J][k][L] = dP_iJ/dF_kL`, of a deformation
/// gradient `F` (2 x 2 or 3 x 3, row-major): the linearization a finite-element code needs
/// (`fibernet stress --tangent`).
///
/// With `S = <h(|m|) n n^T>`, `h = T/|m|^p`, `m = F n` (the stress of either kernel),
/// `dS_IJ/dC_KL = <h'(|m|) n_I n_J n_K n_L/(2 |m|)>`, so `D = 2 dS/dC` is fully symmetric in its
/// four indices, and
///
/// ```text
/// A_iJkL = delta_ik S_JL + F_iI F_kK D_IJKL.
/// ```
///
/// In the principal frame `Q` the only non-zero components of `D` are those whose indices pair
/// up (the average is even in every `n_a`), and all of them, `D_aabb = D_abab = D_abba`, equal
/// `<h'/|m| n_a^2 n_b^2> = 2 dI_a/dC_bb = (dI_a/de_b)/l_b`: the principal derivatives of the
/// averages `I_a` by dual numbers (one evaluation per principal strain), exact also where
/// principal stretches coincide (no `(I_a - I_b)/(C_aa - C_bb)` quotient is formed). Then
/// `D_IJKL = Q_Ia Q_Jb Q_Kc Q_Ld D'_abcd`. For the virial kernel `A` is the Hessian of `W`
/// (`A_iJkL = A_kLiJ`); for the unit kernel it is the derivative of its `P`.
///
/// ```
/// use fibernet::{LinearLaw, kernel::{Kernel, general::piola_tangent}};
/// // Material-linear 3D at F = I: A_iJkL = <n_i n_J n_k n_L> = (1/15)(d d + d d + d d).
/// let id = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0], vec![0.0, 0.0, 1.0]];
/// let a = piola_tangent(&LinearLaw, Kernel::Virial, &id).unwrap();
/// approx::assert_relative_eq!(a[0][0][0][0], 3.0 / 15.0, max_relative = 1e-12);
/// approx::assert_relative_eq!(a[0][0][1][1], 1.0 / 15.0, max_relative = 1e-12);
/// approx::assert_relative_eq!(a[0][1][0][1], 1.0 / 15.0, max_relative = 1e-12);
/// ```
///
/// At `F = I` a law whose stiffness jumps at zero strain (`eta < 1`) has no derivative (every
/// fiber sits at its kink: `P` has only directional derivatives there); the values returned at
/// `F = I` are then not a derivative of `P`.
///
/// # Errors
/// As [`stress_state`].
#[allow(clippy::needless_range_loop)] // tensor index loops
pub fn piola_tangent<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    f: &[Vec<f64>],
) -> Result<Vec<Vec<Vec<Vec<f64>>>>, FiberError> {
    let Frame {
        fm,
        j: _,
        strains,
        q,
    } = principal_frame(f)?;
    let n = strains.len();
    // d[a][b] = (dI_a/de_b)/l_b; the plain averages from the first evaluation.
    let mut d = vec![vec![0.0; n]; n];
    let mut ii = vec![0.0; n];
    for b in 0..n {
        let e = seeded(&strains, b);
        let (_, i, _) = principal_averages(law, kernel, &e)?;
        for a in 0..n {
            d[a][b] = i[a].eps / (1.0 + strains[b]);
            ii[a] = i[a].re;
        }
    }
    // D' in the principal frame, then rotated: D_IJKL = Q_Ia Q_Jb Q_Kc Q_Ld D'_abcd.
    let dp = |a: usize, b: usize, c: usize, e: usize| -> f64 {
        if a == b && c == e {
            d[a][c]
        } else if (a == c && b == e) || (a == e && b == c) {
            d[a][b]
        } else {
            0.0
        }
    };
    let mut big = vec![vec![vec![vec![0.0; n]; n]; n]; n];
    for (i1, i2, i3, i4) in quads(n) {
        let mut v = 0.0;
        for (a, b, c, e) in quads(n) {
            let w = dp(a, b, c, e);
            if w != 0.0 {
                v += q[(i1, a)] * q[(i2, b)] * q[(i3, c)] * q[(i4, e)] * w;
            }
        }
        big[i1][i2][i3][i4] = v;
    }
    let s = &q * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(ii)) * q.transpose();
    // FD_iJkL = F_iI F_kK D_IJKL.
    let mut a = vec![vec![vec![vec![0.0; n]; n]; n]; n];
    for (i, jj, k, l) in quads(n) {
        let mut v = if i == k { s[(jj, l)] } else { 0.0 };
        for ci in 0..n {
            for ck in 0..n {
                v += fm[(i, ci)] * fm[(k, ck)] * big[ci][jj][ck][l];
            }
        }
        a[i][jj][k][l] = v;
    }
    if a.iter().flatten().flatten().flatten().any(|v| v.is_nan()) {
        return Err(FiberError::NotANumber {
            at: "the stress tangent",
        });
    }
    Ok(a)
}

/// The principal strains as dual numbers, the derivative direction on strain `b`.
fn seeded(strains: &[f64], b: usize) -> Vec<num_dual::Dual64> {
    strains
        .iter()
        .enumerate()
        .map(|(k, &x)| {
            let x = num_dual::Dual64::from(x);
            if k == b { x.derivative() } else { x }
        })
        .collect()
}

/// Every index quadruple of an `n`-dimensional fourth-order tensor.
fn quads(n: usize) -> impl Iterator<Item = (usize, usize, usize, usize)> {
    (0..n * n * n * n).map(move |x| (x / (n * n * n), (x / (n * n)) % n, (x / n) % n, x % n))
}

/// A rheometer deformation of one parameter `gamma` (`fibernet shear`, `fibernet extension`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rheometer {
    /// Simple shear `F = I + gamma e_x e_y`.
    Shear,
    /// Extension `F = diag(gamma, 1, 1)` (2D: `diag(gamma, 1)`).
    Extension,
}

impl Rheometer {
    /// The deformation gradient at `gamma` in `dim` dimensions, row-major.
    pub fn gradient(self, dim: Dim, gamma: f64) -> Vec<Vec<f64>> {
        let n = dim.n();
        let mut f: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|k| if i == k { 1.0 } else { 0.0 }).collect())
            .collect();
        match self {
            Rheometer::Shear => f[0][1] = gamma,
            Rheometer::Extension => f[0][0] = gamma,
        }
        f
    }
}

/// One point of a rheometer curve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RheometerPoint {
    /// The deformation parameter.
    pub gamma: f64,
    /// `W(gamma)`.
    pub energy: f64,
    /// `dW/dgamma = P : dF/dgamma` (`P_xy` in shear, `P_xx` in extension).
    pub dw_dgamma: f64,
    /// The Cauchy stress, row-major.
    pub cauchy: Vec<Vec<f64>>,
    /// The first Piola stress, row-major.
    pub piola: Vec<Vec<f64>>,
    /// Principal stretches, largest first.
    pub principal_stretches: Vec<f64>,
    /// Buckled fraction.
    pub fb: f64,
}

/// Simple shear or extension at `gamma` (extension needs `gamma > 0`).
///
/// # Errors
/// As [`stress_state`].
pub fn rheometer<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    dim: Dim,
    kind: Rheometer,
    gamma: f64,
) -> Result<RheometerPoint, FiberError> {
    if !gamma.is_finite() {
        return Err(FiberError::NotFinite {
            name: "gamma",
            value: gamma,
        });
    }
    if kind == Rheometer::Extension && gamma <= 0.0 {
        return Err(FiberError::OutOfRange {
            name: "gamma",
            range: "(0, inf) for extension (a stretch)",
            value: gamma,
        });
    }
    let s = stress_state(law, kernel, &kind.gradient(dim, gamma))?;
    let dw = match kind {
        Rheometer::Shear => s.piola[0][1],
        Rheometer::Extension => s.piola[0][0],
    };
    Ok(RheometerPoint {
        gamma,
        energy: s.energy,
        dw_dgamma: dw,
        cauchy: s.cauchy,
        piola: s.piola,
        principal_stretches: s.principal_stretches,
        fb: s.fb,
    })
}

/// Principal tangent `d I_i / d e_j` and `d sigma_i / d l_j` are derived from these by the
/// chain rule; this gives `dsigma_i/dl_j` (principal Cauchy stresses against principal
/// stretches) by dual numbers, in 2D (2 x 2) or 3D (3 x 3).
///
/// # Errors
/// As [`principal_averages`].
#[allow(clippy::needless_range_loop)] // a column of the matrix per dual direction
pub fn principal_tangent<L: FiberLaw>(
    law: &L,
    kernel: Kernel,
    stretches: &[f64],
) -> Result<Vec<Vec<f64>>, FiberError> {
    use num_dual::Dual64;
    let n = stretches.len();
    let mut out = vec![vec![0.0; n]; n];
    for jcol in 0..n {
        let strains: Vec<f64> = stretches.iter().map(|l| l - 1.0).collect();
        let e = seeded(&strains, jcol);
        let (_, i, _) = principal_averages(law, kernel, &e)?;
        let jac: Dual64 = e.iter().fold(Dual64::from(1.0), |acc, &x| acc * (x + 1.0));
        for row in 0..n {
            let l = e[row] + 1.0;
            let s = l * l * i[row] / jac;
            out[row][jcol] = s.eps;
        }
    }
    Ok(out)
}
