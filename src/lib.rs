//! # fibernet
//!
//! The affine statistical model of planar fiber networks of Haimov, Koren, Lesman, Selinger and
//! Shokef (*Micromechanical statistical model links induced nematic order to mechanical response in
//! fiber networks*), stated in `docs/MODEL.md`: every fiber direction maps affinely under the
//! deformation, every fiber follows a law that buckles in compression (stiffness ratio `eta`) and
//! stiffens toward a limiting strain `eps*`, and the stress is an orientation integral of fiber
//! tensions.
//!
//! Start with [`Model`]: a law and a kernel, and every problem of the model as a method.
//!
//! ```
//! use fibernet::{Model, PaperLaw, Stretch};
//! let model = Model::new(PaperLaw::new(0.05, 0.3)?)?;
//! let p = model.uniaxial(Stretch::Reduced(0.999))?;
//! approx::assert_relative_eq!(p.lambda_x, 1.122320911e-19, max_relative = 1e-9);
//! # Ok::<(), fibernet::FiberError>(())
//! ```
//!
//! The layers, each using only those above it in this list (`docs/ARCHITECTURE.md`):
//!
//! * core: [`law`] (fiber laws), [`kinematics`] (deformations and the closed forms of the
//!   kinematics), [`observables`] (what a deformation is reported as), [`error`];
//! * [`numeric`]: quadrature, Carlson integrals, root finding, the ODE integrator;
//! * [`kernel`]: the stress integrals (orientation averages);
//! * [`analytic`]: closed forms (small strain, far field, lock, the eta laws);
//! * [`asymptotic`]: series, near-lock law, far-field curve — the starts of the solvers;
//! * [`problems`]: uniaxial stretch, the contracting cell;
//! * [`network`]: discrete fiber networks (generation, files, the sparse equilibrium solver);
//! * [`model`]: the façade;
//! * [`report`]: derivations and figures.
//!
//! Every function of the model is generic over [`Number`] (num-dual's dual numbers and `f64`), so
//! the same code gives values and exact derivatives.
#![warn(missing_docs)]

pub mod error;
pub mod kinematics;
pub mod law;
pub mod observables;

pub mod numeric;

pub mod kernel;

pub mod analytic;
pub mod asymptotic;

pub mod problems;

pub mod network;

pub mod model;

pub mod report;

pub use analytic::limits::Limits;
pub use asymptotic::far_field::FarFieldCurve;
pub use asymptotic::series::SmallStretchSeries;
pub use error::FiberError;
pub use kernel::general::{Rheometer, RheometerPoint, StressState};
pub use kernel::{Dim, Kernel};
pub use kinematics::Deformation;
pub use law::{AnyLaw, FiberLaw, Law, LinearLaw, Lock, PaperLaw, SaenopyLaw};
pub use model::{Cell, CellLoad, CellOptions, Model, Outer, Stretch, SweepOptions};
pub use observables::Observables;
pub use problems::cell::{CellFields, CellPoint, CellSolution};
pub use problems::uniaxial::UniaxialPoint;

use num_dual::DualNum;

/// The scalar types the model is written for: `f64` and num-dual's dual numbers over `f64`.
pub trait Number: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> Number for T {}

/// The README's Rust examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
