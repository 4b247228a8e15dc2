//! The orientation averages of the model: the stress integrals of a diagonal deformation, the
//! strain energy, the tangent stiffness, for any [`FiberLaw`](crate::FiberLaw) and either
//! [`Kernel`] (see [`stress`]).

pub mod discrete;
pub mod stress;

pub use stress::Kernel;
