//! Numerical methods with no physics in them: adaptive Gauss–Legendre panels over dual numbers
//! ([`adaptive`]), Gauss–Legendre rules and Carlson's elliptic
//! integrals ([`quadrature`]), a safeguarded Newton–bisection root finder over residuals generic in
//! the number type ([`roots`]), and the one wrapper around the ODE integrator that the cell solver
//! uses ([`ode`]).

pub mod adaptive;
pub mod ode;
pub mod quadrature;
pub mod roots;
