//! Laws in the buckling ratio `eta` (MODEL.md §7), derived in `docs/derivations/eta-laws.md`.
//!
//! `eta -> 0` (the crossover angle `a` is small; expand eq:A, eq:B, eq:nu0_transcendental and the
//! far-field condition in `a`):
//!
//! ```text
//! nu_c = a*^-2 - 8/21 + O(a*^2),                a*^5 = 45 pi eta / 32,
//! n    = b*^2 (1 + (2/7) b*^2 + O(b*^4)),       b*^5 = 15 pi eta / 64,
//! E0_zz = (4 a*/(3 pi)) (1 - (10/21) a*^2 + O(a*^4))   (tools/ref_e0_small_eta.py).
//! ```
//!
//! The leading law for `nu_c` is `(45 pi eta/32)^(-2/5)` (docs/MODEL.md §7). For `n` the expansion
//! gives `(15 pi eta/64)^(2/5)`, not `(3 pi eta/16)^(2/5)` as once stated: the taut wedge contributes
//! `a^5/5` to `C_pppp` at the same order as the buckled fibers' `3 pi eta/16`, which the earlier
//! form leaves out (the tests check the rate of approach of both laws to the numerics).
//!
//! `eta -> 1` (first order in `1 - eta` about `a0 = pi/3` for `nu_c` and `a0 = pi/4` for `n`):
//!
//! ```text
//! nu_c = 1/3 + (1 - eta)/(sqrt(3) pi),
//! E0_zz = 1/3 - (1/9 - sqrt(3)/(6 pi)) (1 - eta),
//! n    = 1 - 4 (1 - eta)/(3 pi).
//! ```

use crate::Number;
use std::f64::consts::PI;

/// `a*^5 = 45 pi eta/32`: the leading small-strain crossover angle as `eta -> 0`.
pub fn a_star<D: Number>(eta: D) -> D {
    (eta * (45.0 * PI / 32.0)).powf(0.2)
}

/// `eta -> 0` leading law `nu_c ~ (45 pi eta/32)^(-2/5)` (MODEL.md §7).
pub fn nu_c_small_eta_leading(eta: f64) -> f64 {
    a_star(eta).powi(-2)
}

/// `eta -> 0` law with its first correction, `nu_c ~ (45 pi eta/32)^(-2/5) - 8/21`.
pub fn nu_c_small_eta(eta: f64) -> f64 {
    nu_c_small_eta_leading(eta) - 8.0 / 21.0
}

/// `eta -> 0` small-strain crossover angle with its first correction, `a = a*(1 - a*^2/7)`.
pub fn alpha0_c_small_eta<D: Number>(eta: D) -> D {
    let a = a_star(eta);
    a * (-(a * a) / 7.0 + 1.0)
}

/// `b*^2` with `b*^5 = 15 pi eta/64`: the leading far-field exponent as `eta -> 0`.
pub fn b_star2<D: Number>(eta: D) -> D {
    (eta * (15.0 * PI / 64.0)).powf(0.4)
}

/// `eta -> 0` leading law of the far-field exponent, `n ~ (15 pi eta/64)^(2/5)` (module docs).
pub fn n_small_eta_leading(eta: f64) -> f64 {
    b_star2(eta)
}

/// `eta -> 0` law of `n` with its first correction, `n ~ b*^2 (1 + 2 b*^2/7)`.
pub fn n_small_eta<D: Number>(eta: D) -> D {
    let b2 = b_star2(eta);
    b2 * (b2 * (2.0 / 7.0) + 1.0)
}

/// Below this `eta` the closed forms use the `eta -> 0` laws with their first corrections
/// instead of a root finder: their relative error is `O(eta^(4/5))`, below `1e-23` here (the
/// tests check the `4/5` rate and the agreement with the root finder across this point), while
/// the root finder's residual loses its sign to rounding below `eta ~ 1e-233`.
pub const SMALL_ETA: f64 = 1e-30;

/// The earlier, incorrect form of `n` as `eta -> 0`, `(3 pi eta/16)^(2/5)` (docs/MODEL.md §7), kept for comparison.
pub fn n_small_eta_spec_form(eta: f64) -> f64 {
    (3.0 * PI * eta / 16.0).powf(0.4)
}

/// `eta -> 0` leading law of the small-strain modulus, `E0_zz ~ 4 a*/(3 pi)` (`a*` of [`a_star`]):
/// the taut wedge of half-width `a ~ a*` carries the load (derivation: `docs/derivations/eta-laws.md`).
pub fn e0_zz_small_eta_leading(eta: f64) -> f64 {
    4.0 * a_star(eta) / (3.0 * PI)
}

/// `eta -> 0` law of `E0_zz` with its first correction, `(4 a*/(3 pi)) (1 - 10 a*^2/21)`; the
/// coefficient `-10/21` is confirmed at 60 digits by `tools/ref_e0_small_eta.py`.
pub fn e0_zz_small_eta(eta: f64) -> f64 {
    let a = a_star(eta);
    4.0 * a / (3.0 * PI) * (1.0 - 10.0 * a * a / 21.0)
}

/// `eta -> 1`: `nu_c = 1/3 + (1 - eta)/(sqrt(3) pi) + O((1-eta)^2)`.
pub fn nu_c_near_one(eta: f64) -> f64 {
    1.0 / 3.0 + (1.0 - eta) / (3f64.sqrt() * PI)
}

/// `eta -> 1`: the small-strain crossover angle `pi/3 - 3 (1 - eta)/(8 pi)`.
pub fn alpha0_c_near_one(eta: f64) -> f64 {
    PI / 3.0 - 3.0 * (1.0 - eta) / (8.0 * PI)
}

/// `eta -> 1`: `E0_zz = 1/3 - (1/9 - sqrt(3)/(6 pi)) (1 - eta) + O((1-eta)^2)`.
pub fn e0_zz_near_one(eta: f64) -> f64 {
    1.0 / 3.0 - (1.0 / 9.0 - 3f64.sqrt() / (6.0 * PI)) * (1.0 - eta)
}

/// `eta -> 1`: `n = 1 - 4 (1 - eta)/(3 pi) + O((1-eta)^2)`.
pub fn n_near_one(eta: f64) -> f64 {
    1.0 - 4.0 * (1.0 - eta) / (3.0 * PI)
}

/// `eta -> 1`: the far-field crossover angle `pi/4 - (1 - eta)/(3 pi)`.
pub fn alpha0_far_near_one(eta: f64) -> f64 {
    PI / 4.0 - (1.0 - eta) / (3.0 * PI)
}

/// The better of the two laws as a start for the `alpha0_c` Newton solve.
pub fn alpha0_c_start(eta: f64) -> f64 {
    if eta < 0.25 {
        alpha0_c_small_eta(eta)
    } else {
        alpha0_c_near_one(eta)
    }
}

/// The better of the two laws as a start for the `alpha0_far` Newton solve.
pub fn alpha0_far_start(eta: f64) -> f64 {
    if eta < 0.25 {
        n_small_eta(eta).sqrt().atan()
    } else {
        alpha0_far_near_one(eta)
    }
}
