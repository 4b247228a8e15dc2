//! Numerical methods: quadrature and Carlson integrals, a safeguarded root finder, the stress
//! kernel (SPEC §3) and the uniaxial equilibrium (SPEC §4).

pub mod cell;
pub mod quadrature;
pub mod roots;
pub mod stress;
pub mod taylor;
pub mod uniaxial;
