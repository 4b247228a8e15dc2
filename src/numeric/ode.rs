//! The one wrapper around the ODE integrator (Dormand–Prince 8(5,3), `ode_solvers::Dop853`).
//!
//! A right-hand side is an [`OdeRhs`]: a function of the state that may fail with a typed
//! [`FiberError`] (a fiber reaching its lock, a stretch reaching zero). The integrator's callback
//! cannot return an error, so the wrapper stores the first one, stops the integration at the next
//! step and hands the error back to the caller as the `Err` of [`integrate`]: no error is turned
//! into a string or lost inside the callback.

use crate::error::FiberError;
use ode_solvers::{Dop853, OutputType, SVector, System};
use std::cell::RefCell;

/// An autonomous first-order system `dy/ds = f(y)` with `N` states.
pub trait OdeRhs<const N: usize> {
    /// `f(y)`.
    ///
    /// # Errors
    /// Whatever the model reports at this state; it stops the integration and is returned by
    /// [`integrate`].
    fn rhs(&self, y: &[f64; N]) -> Result<[f64; N], FiberError>;
}

/// Tolerances of one integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdeTolerance {
    /// Relative tolerance per step.
    pub rtol: f64,
    /// Absolute tolerance per step.
    pub atol: f64,
}

/// The accepted steps of one integration: `s[i]` and the state `y[i]` there (the first entry is
/// the start).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory<const N: usize> {
    /// The independent variable at each accepted step.
    pub s: Vec<f64>,
    /// The state at each accepted step.
    pub y: Vec<[f64; N]>,
}

impl<const N: usize> Trajectory<N> {
    /// The last accepted `(s, y)`.
    pub fn last(&self) -> Option<(f64, [f64; N])> {
        Some((*self.s.last()?, *self.y.last()?))
    }
}

/// A predicate on the state, checked after every accepted step, that ends the integration.
pub type Stop<'a, const N: usize> = Box<dyn FnMut(&[f64; N]) -> bool + 'a>;

struct Adapter<'a, R, const N: usize> {
    rhs: &'a R,
    error: &'a RefCell<Option<FiberError>>,
    stop: Option<Stop<'a, N>>,
}

impl<R: OdeRhs<N>, const N: usize> System<f64, SVector<f64, N>> for Adapter<'_, R, N> {
    fn system(&self, _s: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        let state: [f64; N] = std::array::from_fn(|i| y[i]);
        match self.rhs.rhs(&state) {
            Ok(f) => {
                for i in 0..N {
                    dy[i] = f[i];
                }
            }
            Err(e) => {
                let mut slot = self.error.borrow_mut();
                if slot.is_none() {
                    *slot = Some(e);
                }
                dy.fill(0.0);
            }
        }
    }

    fn solout(&mut self, _s: f64, y: &SVector<f64, N>, _dy: &SVector<f64, N>) -> bool {
        if self.error.borrow().is_some() {
            return true;
        }
        match self.stop.as_mut() {
            Some(f) => f(&std::array::from_fn(|i| y[i])),
            None => false,
        }
    }
}

/// How an integration ended.
#[derive(Debug, Clone, PartialEq)]
pub enum OdeEnd {
    /// It reached `s1`.
    Reached,
    /// The stop predicate ended it.
    Stopped,
    /// The right-hand side failed at a trial state (the error is the model's); the trajectory
    /// holds the steps accepted before.
    Failed(FiberError),
}

/// The step budget of one integration. The cell's flows take at most a few hundred steps
/// (about 400 for a disc of radius `1e12`); an integration that needs more is near a
/// singularity it cannot resolve in time, and is refused within a fraction of a second instead.
pub const MAX_STEPS: u32 = 800;

/// Integrate `dy/ds = f(y)` from `(s0, y0)` toward `s1` (either direction), returning every
/// accepted step and how the integration ended.
///
/// # Errors
/// [`FiberError::NoConvergence`] when the integrator itself gives up (step size underflow);
/// [`FiberError::Unsupported`] beyond the step budget [`MAX_STEPS`]; errors of the right-hand side are not errors here but [`OdeEnd::Failed`], so that
/// the caller decides what they mean (the bounded-disc shooting treats a locked fiber as "past
/// the load").
pub fn integrate<R: OdeRhs<N>, const N: usize>(
    rhs: &R,
    s0: f64,
    s1: f64,
    y0: [f64; N],
    tol: OdeTolerance,
    stop: Option<Stop<'_, N>>,
) -> Result<(Trajectory<N>, OdeEnd), FiberError> {
    let error = RefCell::new(None);
    let adapter = Adapter {
        rhs,
        error: &error,
        stop,
    };
    // The defaults of `Dop853::new` (safety 0.9, beta 0, step factors in [1/3, 6], no step
    // bound, the initial step chosen by the solver, stiffness test every 1000 steps), with the
    // step budget `MAX_STEPS` in place of 100000.
    let mut solver = Dop853::from_param(
        adapter,
        s0,
        s1,
        0.0,
        SVector::<f64, N>::from(y0),
        tol.rtol,
        tol.atol,
        0.9,
        0.0,
        0.333,
        6.0,
        s1 - s0,
        0.0,
        MAX_STEPS,
        1000,
        OutputType::Sparse,
    );
    let res = solver.integrate();
    let (xs, ys) = solver.results().get();
    let traj = Trajectory {
        s: xs.clone(),
        y: ys.iter().map(|v| std::array::from_fn(|i| v[i])).collect(),
    };
    let end_s = traj.s.last().copied().unwrap_or(s0);
    let reached = (end_s - s1).abs() <= 1e-12 * (1.0 + s1.abs());
    if let Some(e) = error.borrow_mut().take() {
        return Ok((traj, OdeEnd::Failed(e)));
    }
    if let Err(e) = res {
        if let ode_solvers::dop_shared::IntegrationError::MaxNumStepReached { .. } = e {
            // Not a failure to converge that a caller may take for "past the load": the
            // problem is out of reach at this tolerance, and the whole solve is refused.
            return Err(FiberError::Unsupported {
                what: "a solution that the ODE integrator cannot follow within its step budget \
                       (MAX_STEPS = 800): a deformation too extreme at the tolerance, such as a \
                       hoop stretch near 0 at the cell",
            });
        }
        return Err(FiberError::NoConvergence {
            solver: "ODE integrator",
            reason: e.to_string(),
        });
    }
    Ok((
        traj,
        if reached {
            OdeEnd::Reached
        } else {
            OdeEnd::Stopped
        },
    ))
}
