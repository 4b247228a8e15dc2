//! Three-dimensional asymptotics of the small-strain closed forms (MODEL.md §10, NUMERICS.md
//! "3D eta laws"; derivation: `fibernet derive sphere-small-strain`): the material-linear limit
//! and the laws of `cos alpha0`, `nu_c` and `E0_zz` as `eta -> 0` and `eta -> 1`, from the
//! quintic of [`crate::analytic::sphere`],
//!
//! ```text
//! p(c) = 1 - 5 c^2 + (1 - eta) c^3 (5 - c^2) = 0,   nu_c = c^2/(1 - c^2),
//! E0_zz = [1/5 - c^2/3 + (2/15)(1 - eta) c^5]/(1 - c^2).
//! ```
//!
//! **`eta -> 0`.** At `eta = 0` the quintic has a triple root at `c = 1`:
//! `p = x^3 (5 - 5x + x^2) - eta c^3 (5 - c^2)` with `x = 1 - c`, and
//! `c^3 (5 - c^2) = 4 - 10 x + O(x^2)`. So `5 x^3 (1 - x) = 4 eta (1 - 5x/2)` to relative `O(x^2)`:
//! `x = x* (1 - x*/2) + O(x*^3)`, `x*^3 = 4 eta/5`. Then
//! `nu_c = (1 - x)^2/(x (2 - x)) = 1/(2x) - 3/4 + O(x) = 1/(2 x*) - 1/2 + O(x*)`, and the numerator
//! of `E0_zz` is `x^2 - (4/3) x^3 - (2/15) eta + ... = x^2 (1 - (3/2) x) + O(x^4)` over
//! `2x (1 - x/2)`: `E0_zz = x/2 - x^2/2 + O(x^3) = x*/2 - (3/4) x*^2 + O(x*^3)`. The remainders are
//! `O(eta^(1/3))` for `nu_c` and `O(eta)` for `E0_zz` (their rates are tested).
//!
//! **`eta -> 1`.** With `d = 1 - eta`, at `d = 0` the root is `c = 1/sqrt 5`; `p_c = -2 sqrt 5`,
//! `p_d = 24/(25 sqrt 5)`, so `dc/dd = 12/125`; `dnu/dc = 2c/(1 - c^2)^2 = 5 sqrt 5/8` gives
//! `nu_c = 1/4 + (3 sqrt 5/50) d`, and differentiating `E0_zz` (numerator `2/15`, denominator
//! `4/5` at `d = 0`) `E0_zz = 1/6 - (sqrt 5/150) d`, each `+ O(d^2)`.
//!
//! **Material-linear** (`eta = 1`, `T = e`): the small-strain stiffness is the fourth moment of the
//! directions, `C_ijkl = <n_i n_j n_k n_l> = (1/15)(d_ij d_kl + d_ik d_jl + d_il d_jk)`
//! (`<n_x^4> = 1/5`, `<n_x^2 n_y^2> = 1/15` on the sphere), so Lamé `lambda = mu = 1/15`,
//! `E = mu (3 lambda + 2 mu)/(lambda + mu) = 1/6`, `nu = lambda/(2 (lambda + mu)) = 1/4` (units
//! `rho0 c0`), in agreement with the quintic at `eta = 1` (`c0^2 = 1/5`).

/// The material-linear constants of a 3D network (module docs), in units of `rho0 c0`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MaterialLinear3 {
    /// `<n_x^4>` on the sphere, `1/5`.
    pub moment_xxxx: f64,
    /// `<n_x^2 n_y^2>`, `1/15`.
    pub moment_xxyy: f64,
    /// Lamé `lambda = <n_x^2 n_y^2>`.
    pub lambda: f64,
    /// Shear modulus `mu = <n_x^2 n_y^2>`.
    pub mu: f64,
    /// Young's modulus `mu (3 lambda + 2 mu)/(lambda + mu)`.
    pub young: f64,
    /// Poisson ratio `lambda/(2 (lambda + mu))`.
    pub poisson: f64,
}

/// The material-linear constants (module docs): `lambda = mu = 1/15`, `E = 1/6`, `nu = 1/4`.
///
/// ```
/// let m = fibernet::analytic::sphere_eta_laws::material_linear_3d();
/// assert_eq!((m.lambda, m.mu), (1.0 / 15.0, 1.0 / 15.0));
/// approx::assert_relative_eq!(m.young, 1.0 / 6.0, max_relative = 1e-15);
/// approx::assert_relative_eq!(m.poisson, 0.25, max_relative = 1e-15);
/// ```
pub fn material_linear_3d() -> MaterialLinear3 {
    // <n_x^4> = int_0^1 c^4 dc = 1/5; <n_x^2 n_y^2> = <c^2 (1 - c^2)>/2 (the phi average of
    // cos^2 phi), with int_0^1 c^2 (1 - c^2) dc = 1/3 - 1/5 = 2/15.
    let moment_xxxx = 1.0 / 5.0;
    let moment_xxyy = 0.5 * (2.0 / 15.0);
    let (lambda, mu) = (moment_xxyy, moment_xxyy);
    MaterialLinear3 {
        moment_xxxx,
        moment_xxyy,
        lambda,
        mu,
        young: mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu),
        poisson: lambda / (2.0 * (lambda + mu)),
    }
}

/// `x* = (4 eta/5)^(1/3)`, the leading `1 - cos alpha0` as `eta -> 0`.
pub fn x_star(eta: f64) -> f64 {
    (0.8 * eta).cbrt()
}

/// `cos alpha0 ~ 1 - x* (1 - x*/2)` as `eta -> 0`, remainder `O(x*^3)`.
pub fn cos_alpha0_small_eta(eta: f64) -> f64 {
    let x = x_star(eta);
    1.0 - x * (1.0 - 0.5 * x)
}

/// `nu_c ~ 1/(2 x*) - 1/2` as `eta -> 0`, remainder `O(x*) = O(eta^(1/3))`.
pub fn nu_c_small_eta(eta: f64) -> f64 {
    0.5 / x_star(eta) - 0.5
}

/// `E0_zz ~ x*/2 - (3/4) x*^2` as `eta -> 0`, remainder `O(x*^3) = O(eta)`.
pub fn e0_zz_small_eta(eta: f64) -> f64 {
    let x = x_star(eta);
    0.5 * x - 0.75 * x * x
}

/// `cos alpha0 ~ 1/sqrt 5 + (12/125)(1 - eta)` as `eta -> 1`, remainder `O((1 - eta)^2)`.
pub fn cos_alpha0_near_one(eta: f64) -> f64 {
    1.0 / 5f64.sqrt() + 12.0 / 125.0 * (1.0 - eta)
}

/// `nu_c ~ 1/4 + (3 sqrt 5/50)(1 - eta)` as `eta -> 1`, remainder `O((1 - eta)^2)`.
pub fn nu_c_near_one(eta: f64) -> f64 {
    0.25 + 3.0 * 5f64.sqrt() / 50.0 * (1.0 - eta)
}

/// `E0_zz ~ 1/6 - (sqrt 5/150)(1 - eta)` as `eta -> 1`, remainder `O((1 - eta)^2)`.
pub fn e0_zz_near_one(eta: f64) -> f64 {
    1.0 / 6.0 - 5f64.sqrt() / 150.0 * (1.0 - eta)
}
