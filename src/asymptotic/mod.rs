//! Asymptotic laws that the numeric solvers start from.
//!
//! * [`eta_laws`]: `nu_c`, `E0_zz` and `n` as `eta -> 0` and `eta -> 1`.
//! * [`far_field`]: the invariant far-field curve of the cell beyond the power law.
//! * [`near_lock`]: `ln lx = -C delta^(-1/2) + D` as `lz -> 1 + eps*`.
//! * [`series`]: Taylor series of `nu`, `lambda_x`, `rho`, `E_zz` about `lz = 1`, to any order.
//! * [`small_strain`]: the small-stretch start `lx = 1 - nu_c (lz - 1)` of the uniaxial sweeps.

pub mod far_field;
pub mod near_lock;
pub mod series;
pub mod small_strain;
