//! Closed-form results of the model.
//!
//! * [`kinematics`]: MODEL.md §2 — deformed orientation density, nematic tensor, density ratio,
//!   crossover angle, buckled fraction, Poisson ratio, orientation tensor (appendix app:order).
//! * [`small_strain`]: the moment integrals `A(a0)`, `B(a0)`, `C(a0)` (eq:A, eq:B), the small-strain
//!   Poisson ratio `nu_c` (eq:nu0_transcendental), `E0_zz(eta)` in closed form, the material-linear
//!   constants (eq:Ctensor, eq:lame, eq:nu0lin, eq:E0lin).
//! * [`far_field`]: the far-field exponent `n(eta)` of the cell (eq:ff_beta) and the decay laws.
//! * [`limits`]: every limit of one law at once (`fibernet limits`).
//! * [`lock`]: limits at the stiffening lock (eq:nuinf and the buckled fraction there).
//! * [`sphere`]: the 3D small-strain closed forms (`nu_c`, `E0_zz`, a quintic in `cos alpha0`).
//! * [`sphere_far_field`]: the spherical cell's far-field exponent `n3(eta)` (a septic in
//!   `cos alpha0`), its cone, decay laws, eta laws; the 3D lock.
//! * [`sphere_limits`]: every 3D limit of one law (`fibernet limits --dim 3`).
//! * [`sphere_eta_laws`]: the 3D material-linear constants and the `eta -> 0`, `eta -> 1` laws.

pub mod eta_laws;
pub mod far_field;
pub mod limits;
pub mod lock;
pub mod small_strain;
pub mod sphere;
pub mod sphere_eta_laws;
pub mod sphere_far_field;
pub mod sphere_limits;
