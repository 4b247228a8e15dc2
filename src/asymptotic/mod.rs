//! Asymptotic laws that the numeric solvers start from.
//!
//! * [`small_strain`]: the small-stretch start `lx = 1 - nu_c (lz - 1)` of the uniaxial sweeps.

pub mod small_strain;
