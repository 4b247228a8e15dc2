//! # fibernet
//!
//! The affine statistical model of planar fiber networks of Haimov, Koren, Lesman, Selinger and
//! Shokef (*Micromechanical statistical model links induced nematic order to mechanical response in
//! fiber networks*), made precise in `SPEC.md`: every fiber direction maps affinely under the
//! deformation, every fiber follows a law that buckles in compression (stiffness ratio `eta`) and
//! stiffens toward a limiting strain `eps*`, and the stress is an orientation integral of fiber
//! tensions.
//!
//! * [`analytic`]: closed forms (kinematics, orientation tensor, small-strain limits, lock limits).
//! * [`numeric`]: quadrature, Carlson integrals, root finding, the stress kernel, the uniaxial
//!   equilibrium.
//! * [`asymptotic`]: limits the numeric solvers start from.
//! * [`figures`]: the SVG panels of the paper's sections 3 and 4 (`fibernet figures`).
//! * [`derive`](mod@derive): derivations with numbers and cross-checks (`fibernet derive`).
//!
//! Every function of the model is generic over [`Number`] (num-dual's dual numbers and `f64`), so
//! the same code gives values and exact derivatives.
//!
//! ```
//! use fibernet::{PaperLaw, numeric::uniaxial::{solve_uniaxial, UniaxialInput}, Kernel};
//! let law = PaperLaw::new(0.05, 0.3).unwrap();
//! let p = solve_uniaxial(&law, Kernel::Virial, UniaxialInput::Reduced(0.999)).unwrap();
//! approx::assert_relative_eq!(p.lambda_x, 1.122320911e-19, max_relative = 1e-9);
//! ```
#![warn(missing_docs)]

pub mod analytic;
pub mod asymptotic;
pub mod derive;
pub mod error;
pub mod figures;
pub mod law;
pub mod numeric;

pub use error::FiberError;
pub use law::{FiberLaw, LinearLaw, PaperLaw};
pub use numeric::stress::{Deformation, Kernel};

use num_dual::DualNum;

/// The scalar types the model is written for: `f64` and num-dual's dual numbers over `f64`.
pub trait Number: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> Number for T {}

/// The README's Rust examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
