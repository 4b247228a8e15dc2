//! Asymptotic laws that the numeric solvers start from.
//!
//! * [`far_field`]: the invariant far-field curve of the cell beyond the power law.
//! * [`small_strain`]: the small-stretch start `lx = 1 - nu_c (lz - 1)` of the uniaxial sweeps.

pub mod far_field;
pub mod small_strain;
