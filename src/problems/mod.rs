//! The boundary-value problems of the model, solved to full precision.
//!
//! * [`uniaxial`]: stretch with traction-free sides (one point, sweeps to the lock).
//! * [`uniaxial_sphere`]: the same in three dimensions (fibers on the sphere).
//! * [`cell`]: a contracting cell in an infinite sheet or a bounded disc.

pub mod cell;
pub mod uniaxial;
pub mod uniaxial_sphere;
