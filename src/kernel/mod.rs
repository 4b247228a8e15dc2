//! The orientation averages of the model: the stress integrals of a diagonal deformation, the
//! strain energy, the tangent stiffness, for any [`FiberLaw`](crate::FiberLaw) and either
//! [`Kernel`], over the circle (2D, [`stress`]) and the sphere (3D, [`sphere`]); the stress of a
//! general deformation gradient in either dimension ([`general`], [`Dim`]).

pub mod discrete;
pub mod general;
pub mod sphere;
pub mod stress;

pub use general::Dim;
pub use stress::Kernel;
