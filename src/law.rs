//! Single-fiber laws behind one trait (MODEL.md §1, eq:cell_T and eq:stiffness_2D).
//!
//! A fiber law gives the tension `T(e)/c0` of a fiber at engineering strain `e = |F n| - 1`,
//! separately on the buckled branch (`e < 0`) and the taut branch (`e >= 0`): the stress integrals
//! split at the crossover angle and call each branch on its own side, so no branch is ever chosen
//! by the sign of a rounded strain. Every method is generic over num-dual's dual numbers, so one
//! code path gives values, tangent moduli, Jacobians and Taylor coefficients.
//!
//! Laws provided: [`PaperLaw`] (buckling ratio `eta` and strain stiffening toward `eps*`; with
//! `eps* = inf` it is the bilinear law, with `eta = 1` as well the material-linear one) and
//! [`LinearLaw`] (the material-linear reference as a type of its own, which shows how other laws
//! plug in), and [`SaenopyLaw`] (saenopy's semi-affine fiber material: exponential buckling,
//! a linear range, exponential stiffening). [`Law`] and [`AnyLaw`] choose among them at run time.

use crate::Number;
use crate::error::FiberError;

/// A limiting strain at which a law's taut tension diverges as a double pole,
/// `T(e) ~ residue/(strain - e)^2` as `e -> strain`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Lock {
    /// The limiting strain `eps*`.
    pub strain: f64,
    /// The strength `R` of the double pole (it sets the near-lock law of uniaxial stretch,
    /// the near-lock law in `asymptotic::near_lock`).
    pub residue: f64,
}

/// A single-fiber tension law `T(e)/c0`.
///
/// A law supplies what only it knows, in forms that stay regular at zero strain: the ratio
/// `T(e)/e` on each branch (so that nothing divides `0/0` when the model expands about the
/// reference state with a series variable whose value is zero), its strain energy, and an
/// optional lock. Everything else — the tensions, the stresses, the small-strain stiffnesses, the
/// series, the far field — the model builds from these. Every method is generic over num-dual's
/// dual numbers, so one code path gives values, tangent moduli, Jacobians and Taylor coefficients;
/// for the small-stretch series the ratios are called with a `Taylor` argument whose value is `0`
/// and must then give its derivatives there (a law whose ratio is `expm1(x)/x` must sum a series
/// near `x = 0`, not divide).
///
/// The branches are evaluated separately: the stress integrals split at the crossover angle and
/// call each branch on its own side, so no branch is ever chosen by the sign of a rounded strain.
///
/// ```
/// use fibernet::{FiberLaw, Number};
/// /// T = e + e^3 when taut, T = 0.1 e when buckled.
/// struct Cubic;
/// impl FiberLaw for Cubic {
///     fn taut_ratio<D: Number>(&self, e: D, _gap: Option<D>) -> D { e * e + 1.0 }
///     fn buckled_ratio<D: Number>(&self, _e: D) -> D { D::from(0.1) }
///     fn energy<D: Number>(&self, e: D) -> D {
///         if e.re() < 0.0 { e * e * 0.05 } else { e * e * 0.5 + e.powi(4) * 0.25 }
///     }
/// }
/// assert_eq!(Cubic.small_strain_stiffness(), (1.0, 0.1));
/// assert_eq!(Cubic.taut_tension(2.0), 10.0);
/// ```
pub trait FiberLaw {
    /// `T(e)/e` on the taut branch, `e >= 0`, regular at `e = 0` (its value there is the
    /// small-strain stiffness `c(0+)`). `gap` is `eps* - e` for a law with a [`Lock`], formed by
    /// the caller without cancellation (use it in place of `eps* - e`); `None` otherwise.
    fn taut_ratio<D: Number>(&self, e: D, gap: Option<D>) -> D;

    /// `T(e)/e` on the buckled branch, `-1 < e <= 0`, regular at `e = 0` (its value there is
    /// `c(0-)`).
    fn buckled_ratio<D: Number>(&self, e: D) -> D;

    /// Strain energy `U(e) = int_0^e T` per `c0`, on both branches (by the sign of `e`).
    fn energy<D: Number>(&self, e: D) -> D;

    /// [`FiberLaw::energy`] on the taut branch with the distance `gap = eps* - e` to the lock
    /// given without cancellation (as for [`FiberLaw::taut_ratio`]); near the lock the energy
    /// grows like `1/gap` and a gap formed by subtraction would make it noisy. The default
    /// ignores `gap`.
    fn energy_with_gap<D: Number>(&self, e: D, gap: Option<D>) -> D {
        let _ = gap;
        self.energy(e)
    }

    /// The limiting strain and the strength of its double pole, if the law has a lock.
    fn lock(&self) -> Option<Lock> {
        None
    }

    /// `Some(eta)` when the buckled branch is exactly linear, `T = eta e`: the stress kernel then
    /// integrates the buckled side in closed form (Carlson's elliptic integrals), which stays
    /// exact at any anisotropy. `None` (the default) means quadrature there.
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        None
    }

    /// The same kind of law with its strain scale multiplied by `factor`: the law `T_f` with
    /// `T_f(e) = factor T(e/factor)` (for a law with a lock, the lock strain times `factor`, the
    /// stiffnesses unchanged). At strains far below one, where the kinematics is linear, a
    /// deformation of the law `T` with strains `e` has the stresses of the law `T_f` at strains
    /// `factor e`, divided by `factor`: the uniaxial solver uses that to answer strains below the
    /// range its kernel resolves. `None` (the default) when the law cannot be rescaled.
    fn rescaled(&self, factor: f64) -> Option<Self>
    where
        Self: Sized,
    {
        let _ = factor;
        None
    }

    /// A strain `e_s > 0` on the taut branch at which the law changes form (its stiffness has a
    /// kink there, its tension a jump in curvature), if any. The stress integrals split at the
    /// fiber direction with that strain, as they split at the crossover, so that every piece is
    /// smooth. `None` (the default) for a law that is smooth on the whole taut branch.
    fn taut_kink(&self) -> Option<f64> {
        None
    }

    /// Whether the stress integrals must refine their panels adaptively for this law (a law with
    /// exponential layers in strain, narrower than the fixed rules resolve, such as
    /// [`SaenopyLaw`]). `false` (the default) keeps the fixed, mapped rules that the paper's law
    /// was tuned on.
    fn adaptive_quadrature(&self) -> bool {
        false
    }

    /// Tension on the taut branch, `e >= 0`: `e` times [`FiberLaw::taut_ratio`].
    fn taut_tension<D: Number>(&self, e: D) -> D {
        let gap = self.lock().map(|l| -e + l.strain);
        e * self.taut_ratio(e, gap)
    }

    /// Tension on the buckled branch, `e < 0`: `e` times [`FiberLaw::buckled_ratio`].
    fn buckled_tension<D: Number>(&self, e: D) -> D {
        e * self.buckled_ratio(e)
    }

    /// Tension at a strain of either sign.
    fn tension(&self, e: f64) -> f64 {
        if e < 0.0 {
            self.buckled_tension(e)
        } else {
            self.taut_tension(e)
        }
    }

    /// The limiting strain `eps*`, if any.
    fn lock_strain(&self) -> Option<f64> {
        self.lock().map(|l| l.strain)
    }

    /// The strength `R` of the double pole at the lock, if any.
    fn lock_residue(&self) -> Option<f64> {
        self.lock().map(|l| l.residue)
    }

    /// The buckling ratio `eta = c(0-)/c(0+)`, which alone sets the small-strain closed forms
    /// (`nu_c`, the far-field exponent `n`).
    fn stiffness_ratio(&self) -> f64 {
        let (taut, buckled) = self.small_strain_stiffness();
        buckled / taut
    }

    /// Small-strain stiffnesses `(c(0+), c(0-))`, the ratios `T/e` of the two branches at `e = 0`.
    fn small_strain_stiffness(&self) -> (f64, f64) {
        let gap = self.lock().map(|l| l.strain);
        (self.taut_ratio(0.0, gap), self.buckled_ratio(0.0))
    }
}

/// Check a law once, where a model is built: finite positive small-strain stiffnesses with the
/// buckled one not above the taut one (the ratio `eta` in `(0, 1]` that the closed forms cover),
/// a positive finite lock strain and a residue `>= 0` (it underflows to 0 for a tiny `eps*` and
/// overflows for a huge one), and finite tensions and energies on a probe of
/// strains (of the right sign, or zero where they underflow). A law that fails is refused here with the reason, instead of giving NaN later.
///
/// # Errors
/// [`FiberError::InvalidLaw`] naming what is wrong.
pub fn check_law<L: FiberLaw>(law: &L) -> Result<(), FiberError> {
    let bad = |what: String| Err(FiberError::InvalidLaw { what });
    let (taut, buckled) = law.small_strain_stiffness();
    if !(taut.is_finite() && taut > 0.0) {
        return bad(format!(
            "c(0+) = T/e at e = 0+ must be finite and > 0, got {taut:.6e}"
        ));
    }
    if !(buckled.is_finite() && buckled > 0.0 && buckled <= taut) {
        return bad(format!(
            "c(0-) = T/e at e = 0- must be in (0, c(0+)] = (0, {taut:.6e}], got {buckled:.6e}"
        ));
    }
    if let Some(lock) = law.lock()
        && !(lock.strain.is_finite() && lock.strain > 0.0 && lock.residue >= 0.0)
    {
        return bad(format!(
            "the lock needs a finite strain > 0 and a residue >= 0, got {:.6e} and {:.6e}",
            lock.strain, lock.residue
        ));
    }
    let top = law.lock_strain().unwrap_or(1.0).min(1.0);
    for f in [-0.9f64, -0.5, -0.1, -1e-8] {
        let (t, u) = (law.buckled_tension(f), law.energy(f));
        if !(t.is_finite() && u.is_finite() && t <= 0.0 && u >= 0.0) {
            return bad(format!(
                "buckled branch at e = {f}: T = {t:.6e}, U = {u:.6e}"
            ));
        }
    }
    for f in [1e-8f64, 0.1, 0.5, 0.9] {
        let e = f * top;
        let (t, u) = (law.taut_tension(e), law.energy(e));
        if !(t.is_finite() && u.is_finite() && t >= 0.0 && u >= 0.0) {
            return bad(format!(
                "taut branch at e = {e:.6e}: T = {t:.6e}, U = {u:.6e}"
            ));
        }
    }
    Ok(())
}

/// The coefficients `1/(2k + 3)`, `k = 0..18`, of the paper law's energy series in
/// `w = u/(2 - u)` (see [`PaperLaw`]'s `energy`).
const PAPER_ENERGY_SERIES: [f64; 18] = {
    let mut c = [0.0; 18];
    let mut k = 0;
    while k < 18 {
        c[k] = 1.0 / (2.0 * k as f64 + 3.0);
        k += 1;
    }
    c
};

/// The paper's law (eq:cell_T): `T = eta e` for `e < 0`, `T = e/(1 - e/eps*)^2` for
/// `0 <= e < eps*`.
///
/// `eps* = inf` removes the stiffening (the bilinear law); `eta = 1, eps* = inf` is the
/// material-linear reference.
///
/// ```
/// use fibernet::{FiberLaw, PaperLaw};
/// let law = PaperLaw::new(0.05, 0.3).unwrap();
/// approx::assert_relative_eq!(law.buckled_tension(-0.1), -0.005, max_relative = 1e-15);
/// approx::assert_relative_eq!(law.taut_tension(0.15), 0.6, max_relative = 1e-15);
/// assert!(PaperLaw::new(0.0, 0.3).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PaperLaw {
    eta: f64,
    eps_star: f64,
}

impl PaperLaw {
    /// A law with buckling ratio `eta` in `(0, 1]` and limiting strain `eps_star > 0` (may be
    /// `f64::INFINITY`).
    ///
    /// # Errors
    /// [`FiberError::EtaOutOfRange`] for NaN or `eta` outside `(0, 1]`;
    /// [`FiberError::EpsStarOutOfRange`] for NaN or `eps_star <= 0`.
    pub fn new(eta: f64, eps_star: f64) -> Result<Self, FiberError> {
        if eta.is_nan() || eta <= 0.0 || eta > 1.0 {
            return Err(FiberError::EtaOutOfRange { eta });
        }
        if eps_star.is_nan() || eps_star <= 0.0 {
            return Err(FiberError::EpsStarOutOfRange { eps_star });
        }
        Ok(Self { eta, eps_star })
    }

    /// The bilinear law (`eps* = inf`).
    ///
    /// # Errors
    /// As [`PaperLaw::new`].
    pub fn bilinear(eta: f64) -> Result<Self, FiberError> {
        Self::new(eta, f64::INFINITY)
    }

    /// The material-linear reference, `eta = 1, eps* = inf`.
    pub fn material_linear() -> Self {
        Self {
            eta: 1.0,
            eps_star: f64::INFINITY,
        }
    }

    /// Buckling stiffness ratio `eta`.
    pub fn eta(&self) -> f64 {
        self.eta
    }

    /// Limiting strain `eps*` (`inf` for no stiffening).
    pub fn eps_star(&self) -> f64 {
        self.eps_star
    }
}

impl FiberLaw for PaperLaw {
    #[inline]
    fn taut_ratio<D: Number>(&self, e: D, gap: Option<D>) -> D {
        if self.eps_star.is_infinite() {
            return D::one();
        }
        // T/e = 1/(1 - e/eps*)^2 = (eps*/gap)^2.
        let g = gap.unwrap_or_else(|| -e + self.eps_star) / self.eps_star;
        (g * g).recip()
    }

    #[inline]
    fn buckled_ratio<D: Number>(&self, _e: D) -> D {
        D::from(self.eta)
    }

    fn energy<D: Number>(&self, e: D) -> D {
        if e.re() < 0.0 {
            return e * e * (0.5 * self.eta);
        }
        if self.eps_star.is_infinite() {
            return e * e * 0.5;
        }
        // U = eps*^2 (u/(1-u) + ln(1-u)), u = e/eps*. The two terms cancel to u^2/2 at small u
        // (by a factor 9 still at u = 0.2, 3 at u = 0.5). There, with w = u/(2 - u) (so
        // 1 - u = (1 - w)/(1 + w), ln(1 - u) = -2 atanh w):
        // U = 2 eps*^2 w^2 (1/(1 - w) - w sum_k w^(2k)/(2k + 3)), whose bracket is
        // 1 + 2w/3 + ..., without cancellation; w <= 1/3 for u < 1/2. docs/MODEL.md §1.
        let u = e / self.eps_star;
        let es2 = self.eps_star * self.eps_star;
        if u.re() < 0.5 {
            // Terms until w^(2 terms + 1) < 1e-17: the network solver evaluates this once per
            // fiber and iteration, and a short sum in w^2 is a short dependency chain.
            let terms = match u.re() {
                x if x < 5e-3 => 3,
                x if x < 0.03 => 5,
                x if x < 0.1 => 7,
                x if x < 0.2 => 9,
                x if x < 0.35 => 13,
                _ => 18,
            };
            let q = e / (-u + 2.0);
            let w = u / (-u + 2.0);
            let w2 = w * w;
            let mut acc = D::zero();
            for c in PAPER_ENERGY_SERIES[..terms].iter().rev() {
                acc = acc * w2 + *c;
            }
            // eps*^2 w^2 = q^2 with q = e/(2 - u): eps*^2 overflows for eps* above 1e154.
            return q * q * ((-w + 1.0).recip() - w * acc) * 2.0;
        }
        let one_minus = -u + 1.0;
        (u / one_minus + (-u).ln_1p()) * es2
    }

    fn energy_with_gap<D: Number>(&self, e: D, gap: Option<D>) -> D {
        match gap {
            // U = eps*^2 (u/(1 - u) + ln(1 - u)) with 1 - u = gap/eps*: eps*^2 (e/gap + ln(gap/eps*)).
            Some(g) if self.eps_star.is_finite() && e.re() >= 0.2 * self.eps_star => {
                (e / g + (g / self.eps_star).ln()) * (self.eps_star * self.eps_star)
            }
            _ => self.energy(e),
        }
    }

    fn lock(&self) -> Option<Lock> {
        // T = e eps*^2/(eps* - e)^2 -> eps*^3/(eps* - e)^2.
        self.eps_star.is_finite().then(|| Lock {
            strain: self.eps_star,
            residue: self.eps_star.powi(3),
        })
    }

    fn buckled_linear_stiffness(&self) -> Option<f64> {
        Some(self.eta)
    }

    fn rescaled(&self, factor: f64) -> Option<Self> {
        // f T(e/f) = e/(1 - e/(f eps*))^2: the same eta with the lock at f eps*.
        PaperLaw::new(self.eta, self.eps_star * factor).ok()
    }
}

/// The material-linear law `T = e` on both branches, as a separate implementation of
/// [`FiberLaw`]. It gives the same numbers as `PaperLaw::material_linear()`; tests use the pair
/// to check that the integrals do not depend on which law type they are handed.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct LinearLaw;

impl FiberLaw for LinearLaw {
    #[inline]
    fn taut_ratio<D: Number>(&self, _e: D, _gap: Option<D>) -> D {
        D::one()
    }
    #[inline]
    fn buckled_ratio<D: Number>(&self, _e: D) -> D {
        D::one()
    }
    fn energy<D: Number>(&self, e: D) -> D {
        e * e * 0.5
    }
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        Some(1.0)
    }
    fn rescaled(&self, _factor: f64) -> Option<Self> {
        Some(LinearLaw)
    }
}

/// `sum_{j>=0} x^j/(j + m)!` by Horner, for `|x| <= 1/2` (26 terms reach far below the double
/// rounding): `m = 1` is `expm1(x)/x`, `m = 2` is `(expm1(x) - x)/x^2`, both regular at `x = 0`
/// (a `Taylor` argument of value zero gets its derivatives there).
fn exp_series<D: Number>(x: D, m: usize) -> D {
    let mut fact = 1.0f64;
    for j in 1..=m {
        fact *= j as f64;
    }
    let mut coef = [0.0f64; 26];
    for (j, c) in coef.iter_mut().enumerate() {
        if j > 0 {
            fact *= (j + m) as f64;
        }
        *c = 1.0 / fact;
    }
    let mut acc = D::zero();
    for c in coef.iter().rev() {
        acc = acc * x + *c;
    }
    acc
}

/// `expm1(x)/x`, regular at `x = 0`.
fn expm1_over_x<D: Number>(x: D) -> D {
    if x.re().abs() <= 0.5 {
        exp_series(x, 1)
    } else {
        x.exp_m1() / x
    }
}

/// `expm1(x) - x`, without cancellation at small `x`.
fn expm1_minus_x<D: Number>(x: D) -> D {
    if x.re().abs() <= 0.5 {
        x * x * exp_series(x, 2)
    } else {
        x.exp_m1() - x
    }
}

/// saenopy's semi-affine fiber material (`saenopy.materials.SemiAffineFiberMaterial`): a
/// stiffness `c(e) = k exp(e/d0)` for `e < 0` (buckling), `k` for `0 <= e < lambda_s`, and
/// `k exp((e - lambda_s)/d_s)` for `e >= lambda_s` (strain stiffening); the tension is the integral
/// of the stiffness from `e = 0` and the energy the integral of the tension:
///
/// ```text
/// T = k d0 (exp(e/d0) - 1)                          e < 0
/// T = k e                                           0 <= e < lambda_s
/// T = k lambda_s + k d_s (exp((e - lambda_s)/d_s) - 1)   e >= lambda_s
/// U = k d0^2 (exp(e/d0) - 1 - e/d0),   k e^2/2,
///     k lambda_s^2/2 + k lambda_s (e - lambda_s) + k d_s^2 (exp(u) - 1 - u),  u = (e - lambda_s)/d_s.
/// ```
///
/// `d0` absent: linear compression (`c = k` for `e < 0`); `lambda_s`, `d_s` absent: no
/// stiffening. As in saenopy, the stiffening needs both. The law has no lock; its small-strain
/// stiffnesses are both `k`, so its buckling ratio `eta = c(0-)/c(0+)` is 1 and its small-strain
/// closed forms are the material-linear ones (times `k`). Stresses are in units of the fiber
/// density (`k` carries the stiffness).
///
/// ```
/// use fibernet::{FiberLaw, SaenopyLaw};
/// // saenopy's documented collagen parameters.
/// let law = SaenopyLaw::new(1645.0, Some(0.0008), Some(0.0075), Some(0.033)).unwrap();
/// approx::assert_relative_eq!(law.taut_tension(0.005), 1645.0 * 0.005, max_relative = 1e-15);
/// // Deep in compression a fiber holds the constant force -k d0.
/// approx::assert_relative_eq!(law.buckled_tension(-0.5), -1645.0 * 0.0008, max_relative = 1e-15);
/// assert!(SaenopyLaw::new(-1.0, None, None, None).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SaenopyLaw {
    k: f64,
    d0: Option<f64>,
    lambda_s: Option<f64>,
    ds: Option<f64>,
}

impl SaenopyLaw {
    /// The law with linear stiffness `k > 0`, buckling decay `d0 > 0` (`None`: linear
    /// compression) and the stiffening onset `lambda_s >= 0` with its scale `ds > 0` (both or
    /// neither; `None`: no stiffening).
    ///
    /// # Errors
    /// [`FiberError::OutOfRange`] naming `k`, `d0`, `lambda_s` or `ds` when it is NaN, infinite or
    /// out of its range, or when the stiffening
    /// overflows a double at unit strain (`(1 - lambda_s)/ds` above 700, or `k` so large that the
    /// tension at unit strain does); [`FiberError::InvalidLaw`] when only one of `lambda_s`, `ds`
    /// is given.
    pub fn new(
        k: f64,
        d0: Option<f64>,
        lambda_s: Option<f64>,
        ds: Option<f64>,
    ) -> Result<Self, FiberError> {
        let bad = |name, range, value| Err(FiberError::OutOfRange { name, range, value });
        if !(k.is_finite() && k > 0.0) {
            return bad("k", "(0, inf): the linear fiber stiffness", k);
        }
        if let Some(d) = d0
            && !(d.is_finite() && d > 0.0)
        {
            return bad("d0", "(0, inf), or omitted for linear compression", d);
        }
        match (lambda_s, ds) {
            (Some(l), _) if !(l.is_finite() && l >= 0.0) => {
                return bad("lambda_s", "[0, inf), given together with ds", l);
            }
            (_, Some(d)) if !(d.is_finite() && d > 0.0) => {
                return bad("ds", "(0, inf), given together with lambda_s", d);
            }
            (Some(_), None) | (None, Some(_)) => {
                return Err(FiberError::InvalidLaw {
                    what: "saenopy's stiffening needs both lambda_s and ds (or neither)".into(),
                });
            }
            (Some(l), Some(d)) if (1.0 - l) / d > 700.0 => {
                return bad(
                    "ds",
                    "(0, inf) with (1 - lambda_s)/ds <= 700 (the stiffening exp((e - lambda_s)/ds) must stay a double up to unit strain)",
                    d,
                );
            }
            _ => {}
        }
        let law = Self {
            k,
            d0,
            lambda_s,
            ds,
        };
        let t1 = law.taut_tension(1.0f64);
        let u1 = law.energy(1.0f64);
        if !(t1.is_finite() && u1.is_finite()) {
            return bad(
                "k",
                "(0, inf) with the tension and energy at unit strain finite doubles",
                k,
            );
        }
        Ok(law)
    }

    /// The linear stiffness `k`.
    pub fn k(&self) -> f64 {
        self.k
    }

    /// The buckling decay strain `d0` (`None`: linear compression).
    pub fn d0(&self) -> Option<f64> {
        self.d0
    }

    /// The strain `lambda_s` at which stiffening starts (`None`: no stiffening).
    pub fn lambda_s(&self) -> Option<f64> {
        self.lambda_s
    }

    /// The stiffening strain scale `d_s` (`None`: no stiffening).
    pub fn ds(&self) -> Option<f64> {
        self.ds
    }

    fn stiffening(&self) -> Option<(f64, f64)> {
        self.lambda_s.zip(self.ds)
    }
}

impl FiberLaw for SaenopyLaw {
    fn taut_ratio<D: Number>(&self, e: D, _gap: Option<D>) -> D {
        match self.stiffening() {
            Some((ls, ds)) if e.re() >= ls => {
                // T/e = k (lambda_s + ds expm1(u))/e; at lambda_s = 0 this is k expm1(e/ds)/(e/ds).
                if ls == 0.0 {
                    return expm1_over_x(e / ds) * self.k;
                }
                let u = (e - ls) / ds;
                (u.exp_m1() * ds + ls) / e * self.k
            }
            _ => D::from(self.k),
        }
    }

    fn buckled_ratio<D: Number>(&self, e: D) -> D {
        match self.d0 {
            // T/e = k d0 expm1(e/d0)/e = k expm1(x)/x, x = e/d0.
            Some(d0) => expm1_over_x(e / d0) * self.k,
            None => D::from(self.k),
        }
    }

    fn energy<D: Number>(&self, e: D) -> D {
        if e.re() < 0.0 {
            return match self.d0 {
                Some(d0) => expm1_minus_x(e / d0) * (self.k * d0 * d0),
                None => e * e * (0.5 * self.k),
            };
        }
        match self.stiffening() {
            Some((ls, ds)) if e.re() >= ls => {
                let u = (e - ls) / ds;
                ((e - ls) * ls + 0.5 * ls * ls) * self.k + expm1_minus_x(u) * (self.k * ds * ds)
            }
            _ => e * e * (0.5 * self.k),
        }
    }

    fn taut_tension<D: Number>(&self, e: D) -> D {
        // saenopy's form directly (its derivative is the stiffness without cancellation).
        match self.stiffening() {
            Some((ls, ds)) if e.re() >= ls => {
                ((e - ls) / ds).exp_m1() * (self.k * ds) + self.k * ls
            }
            _ => e * self.k,
        }
    }

    fn buckled_tension<D: Number>(&self, e: D) -> D {
        match self.d0 {
            Some(d0) => (e / d0).exp_m1() * (self.k * d0),
            None => e * self.k,
        }
    }

    fn taut_kink(&self) -> Option<f64> {
        self.stiffening().map(|(ls, _)| ls).filter(|&ls| ls > 0.0)
    }

    fn adaptive_quadrature(&self) -> bool {
        self.d0.is_some() || self.stiffening().is_some()
    }

    fn buckled_linear_stiffness(&self) -> Option<f64> {
        self.d0.is_none().then_some(self.k)
    }

    fn rescaled(&self, factor: f64) -> Option<Self> {
        // f T(e/f): every strain scale (d0, lambda_s, ds) times f, k unchanged.
        Self::new(
            self.k,
            self.d0.map(|d| d * factor),
            self.lambda_s.map(|l| l * factor),
            self.ds.map(|d| d * factor),
        )
        .ok()
    }
}

/// The provided laws, selectable at run time (the command line and the bindings build one from
/// their arguments). It is itself a [`FiberLaw`] that forwards to the law it holds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "law", rename_all = "snake_case")]
pub enum Law {
    /// [`PaperLaw`].
    Paper(PaperLaw),
    /// [`LinearLaw`].
    Linear(LinearLaw),
}

impl Law {
    /// Buckling ratio `c(0-)/c(0+)` ([`FiberLaw::stiffness_ratio`]).
    pub fn eta(&self) -> f64 {
        self.stiffness_ratio()
    }
    /// Limiting strain (`inf` without a lock).
    pub fn eps_star(&self) -> f64 {
        self.lock_strain().unwrap_or(f64::INFINITY)
    }
}

impl From<PaperLaw> for Law {
    fn from(l: PaperLaw) -> Self {
        Law::Paper(l)
    }
}

impl From<LinearLaw> for Law {
    fn from(l: LinearLaw) -> Self {
        Law::Linear(l)
    }
}

macro_rules! forward {
    ($self:ident, $l:ident => $e:expr) => {
        match $self {
            Law::Paper($l) => $e,
            Law::Linear($l) => $e,
        }
    };
}

impl FiberLaw for Law {
    #[inline]
    fn taut_ratio<D: Number>(&self, e: D, gap: Option<D>) -> D {
        forward!(self, l => l.taut_ratio(e, gap))
    }
    #[inline]
    fn buckled_ratio<D: Number>(&self, e: D) -> D {
        forward!(self, l => l.buckled_ratio(e))
    }
    fn energy<D: Number>(&self, e: D) -> D {
        forward!(self, l => l.energy(e))
    }
    fn energy_with_gap<D: Number>(&self, e: D, gap: Option<D>) -> D {
        forward!(self, l => l.energy_with_gap(e, gap))
    }
    fn lock(&self) -> Option<Lock> {
        forward!(self, l => l.lock())
    }
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        forward!(self, l => l.buckled_linear_stiffness())
    }
    fn rescaled(&self, factor: f64) -> Option<Self> {
        match self {
            Law::Paper(l) => l.rescaled(factor).map(Law::Paper),
            Law::Linear(l) => l.rescaled(factor).map(Law::Linear),
        }
    }
}

/// Every provided law, selectable at run time: those of [`Law`] and [`SaenopyLaw`]. The command
/// line builds its models on this enum. ([`Law`] keeps its two variants, so that code matching on
/// it exhaustively, such as the Python bindings, keeps compiling.)
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "law", rename_all = "snake_case")]
pub enum AnyLaw {
    /// [`PaperLaw`].
    Paper(PaperLaw),
    /// [`LinearLaw`].
    Linear(LinearLaw),
    /// [`SaenopyLaw`].
    Saenopy(SaenopyLaw),
}

impl AnyLaw {
    /// Buckling ratio `c(0-)/c(0+)` ([`FiberLaw::stiffness_ratio`]).
    pub fn eta(&self) -> f64 {
        self.stiffness_ratio()
    }
    /// Limiting strain (`inf` without a lock).
    pub fn eps_star(&self) -> f64 {
        self.lock_strain().unwrap_or(f64::INFINITY)
    }
}

impl From<Law> for AnyLaw {
    fn from(l: Law) -> Self {
        match l {
            Law::Paper(l) => AnyLaw::Paper(l),
            Law::Linear(l) => AnyLaw::Linear(l),
        }
    }
}

impl From<PaperLaw> for AnyLaw {
    fn from(l: PaperLaw) -> Self {
        AnyLaw::Paper(l)
    }
}

impl From<LinearLaw> for AnyLaw {
    fn from(l: LinearLaw) -> Self {
        AnyLaw::Linear(l)
    }
}

impl From<SaenopyLaw> for AnyLaw {
    fn from(l: SaenopyLaw) -> Self {
        AnyLaw::Saenopy(l)
    }
}

macro_rules! forward_any {
    ($self:ident, $l:ident => $e:expr) => {
        match $self {
            AnyLaw::Paper($l) => $e,
            AnyLaw::Linear($l) => $e,
            AnyLaw::Saenopy($l) => $e,
        }
    };
}

impl FiberLaw for AnyLaw {
    #[inline]
    fn taut_ratio<D: Number>(&self, e: D, gap: Option<D>) -> D {
        forward_any!(self, l => l.taut_ratio(e, gap))
    }
    #[inline]
    fn buckled_ratio<D: Number>(&self, e: D) -> D {
        forward_any!(self, l => l.buckled_ratio(e))
    }
    fn energy<D: Number>(&self, e: D) -> D {
        forward_any!(self, l => l.energy(e))
    }
    fn energy_with_gap<D: Number>(&self, e: D, gap: Option<D>) -> D {
        forward_any!(self, l => l.energy_with_gap(e, gap))
    }
    fn lock(&self) -> Option<Lock> {
        forward_any!(self, l => l.lock())
    }
    fn buckled_linear_stiffness(&self) -> Option<f64> {
        forward_any!(self, l => l.buckled_linear_stiffness())
    }
    fn taut_tension<D: Number>(&self, e: D) -> D {
        forward_any!(self, l => l.taut_tension(e))
    }
    fn buckled_tension<D: Number>(&self, e: D) -> D {
        forward_any!(self, l => l.buckled_tension(e))
    }
    fn taut_kink(&self) -> Option<f64> {
        forward_any!(self, l => l.taut_kink())
    }
    fn adaptive_quadrature(&self) -> bool {
        forward_any!(self, l => l.adaptive_quadrature())
    }
    fn rescaled(&self, factor: f64) -> Option<Self> {
        match self {
            AnyLaw::Paper(l) => l.rescaled(factor).map(AnyLaw::Paper),
            AnyLaw::Linear(l) => l.rescaled(factor).map(AnyLaw::Linear),
            AnyLaw::Saenopy(l) => l.rescaled(factor).map(AnyLaw::Saenopy),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual64, first_derivative};

    #[test]
    fn constructors_reject_bad_input() {
        assert!(matches!(
            PaperLaw::new(f64::NAN, 0.3),
            Err(FiberError::EtaOutOfRange { .. })
        ));
        assert!(matches!(
            PaperLaw::new(1.5, 0.3),
            Err(FiberError::EtaOutOfRange { eta }) if eta == 1.5
        ));
        assert!(matches!(
            PaperLaw::new(-0.1, 0.3),
            Err(FiberError::EtaOutOfRange { .. })
        ));
        assert!(matches!(
            PaperLaw::new(0.5, 0.0),
            Err(FiberError::EpsStarOutOfRange { eps_star }) if eps_star == 0.0
        ));
        assert!(matches!(
            PaperLaw::new(0.5, f64::NAN),
            Err(FiberError::EpsStarOutOfRange { .. })
        ));
        assert!(PaperLaw::new(1.0, f64::INFINITY).is_ok());
    }

    #[test]
    fn stiffness_matches_eq_stiffness_2d() {
        // c(e) = (1 + e/eps*)/(1 - e/eps*)^3 on the taut branch (eq:stiffness_2D), by AD.
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        for &e in &[0.0, 0.01, 0.1, 0.2, 0.29] {
            let (_, c) = first_derivative(|x: Dual64| law.taut_tension(x), e);
            let u: f64 = e / 0.3;
            let expected = (1.0 + u) / (1.0 - u).powi(3);
            approx::assert_relative_eq!(c, expected, max_relative = 1e-14);
        }
        let (_, c) = first_derivative(|x: Dual64| law.buckled_tension(x), -0.2);
        assert_eq!(c, 0.05);
    }

    #[test]
    fn energy_derivative_is_tension() {
        let law = PaperLaw::new(0.2, 0.5).unwrap();
        for &e in &[-0.3, -1e-3, 1e-6, 0.1, 0.4] {
            let (_, t) = first_derivative(|x: Dual64| law.energy(x), e);
            let expected = if e < 0.0 {
                law.buckled_tension(e)
            } else {
                law.taut_tension(e)
            };
            approx::assert_relative_eq!(t, expected, max_relative = 1e-12);
        }
    }

    #[test]
    fn ratios_agree_with_tensions() {
        let law = PaperLaw::new(0.05, 0.3).unwrap();
        let e: f64 = 0.123;
        approx::assert_relative_eq!(
            law.taut_ratio(e, Some(0.3 - e)) * e,
            law.taut_tension(e),
            max_relative = 1e-15
        );
        approx::assert_relative_eq!(
            law.taut_ratio(e, None) * e,
            e / (1.0 - e / 0.3).powi(2),
            max_relative = 1e-15
        );
        assert_eq!(law.buckled_ratio(-e), 0.05);
        assert_eq!(law.small_strain_stiffness(), (1.0, 0.05));
        assert_eq!(Law::from(law).taut_tension(e), law.taut_tension(e));
    }

    #[test]
    fn check_law_refuses_bad_laws() {
        struct Nan;
        impl FiberLaw for Nan {
            fn taut_ratio<D: Number>(&self, e: D, _gap: Option<D>) -> D {
                // expm1(e)/e without a series: 0/0 at e = 0.
                e.exp_m1() / e
            }
            fn buckled_ratio<D: Number>(&self, _e: D) -> D {
                D::from(0.5)
            }
            fn energy<D: Number>(&self, e: D) -> D {
                e * e
            }
        }
        assert!(matches!(
            check_law(&Nan),
            Err(FiberError::InvalidLaw { .. })
        ));
        assert!(check_law(&PaperLaw::new(0.05, 0.3).unwrap()).is_ok());
        assert!(check_law(&LinearLaw).is_ok());
    }
}
