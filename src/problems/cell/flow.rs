//! The cell's autonomous flow in `s = ln(R/Rc)` (module docs of [`super`]): the local stresses
//! and their partial derivatives, the right-hand side, its variational extension, the state at
//! one radius, and the boundary condition as an event function along the flow.

use super::{CellLoad, CellPoint};
use crate::Number;
use crate::asymptotic::far_field::{FarFieldCurve, far_field_curve};
use crate::error::FiberError;
use crate::kernel::general::Dim;
use crate::kernel::sphere::axisymmetric_stress;
use crate::kernel::stress::{Kernel, stress};
use crate::kinematics::Deformation;
use crate::law::FiberLaw;
use crate::numeric::ode::{self, OdeEnd, OdeRhs, OdeTolerance, Stop, Trajectory};
use nalgebra::{Const, U1};
use num_dual::{Dual64, DualVec};

/// Stresses and the partial derivatives the ODE needs, at strains `(ep, er)`.
pub(super) struct Local<D> {
    pub srr: D,
    pub spp: D,
    pub srr_lr: D,
    pub srr_lp: D,
    pub spp_lp: D,
}

/// The flow of one law and kernel in one dimension: the sheet (2D, `Sigma` the Cauchy stress of
/// `diag(lr, lp)`) or the sphere (3D, `Sigma` the Cauchy stress of `diag(lr, lt, lt)`, `lp` then
/// standing for both tangential stretches).
pub(super) struct Flow<'a, L> {
    pub law: &'a L,
    pub kernel: Kernel,
    pub dim: Dim,
}

impl<L: FiberLaw> Clone for Flow<'_, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<L: FiberLaw> Copy for Flow<'_, L> {}

impl<'a, L: FiberLaw> Flow<'a, L> {
    /// The flow in `dim` dimensions.
    pub fn new_in(law: &'a L, kernel: Kernel, dim: Dim) -> Self {
        Self { law, kernel, dim }
    }

    /// Stresses and partial derivatives at `(ep, er)`, from one kernel evaluation on duals.
    pub fn local<D: Number>(&self, ep: D, er: D) -> Result<Local<D>, FiberError> {
        type V<D> = DualVec<D, Const<2>>;
        let r = V::<D>::from_re(er).derivative(0);
        let p = V::<D>::from_re(ep).derivative(1);
        let (s11, s22) = match self.dim {
            Dim::Two => {
                let st = stress(self.law, self.kernel, &Deformation::from_strains(r, p))?;
                (st.s11, st.s22)
            }
            Dim::Three => {
                // sigma_i = l_i^2 I_i / J, J = lr lt^2 (kernel::sphere): sigma_rr = lr I_a/lt^2,
                // sigma_tt = I_t/lr.
                let [ia, it, _] = axisymmetric_stress(self.law, self.kernel, r, p)?;
                let (lr, lt) = (r + 1.0, p + 1.0);
                (ia * lr / (lt * lt), it / lr)
            }
        };
        let g = |d: V<D>| {
            let v = d.eps.unwrap_generic(Const::<2>, U1);
            (d.re, v[0], v[1])
        };
        let (srr, srr_lr, srr_lp) = g(s11);
        let (spp, _, spp_lp) = g(s22);
        Ok(Local {
            srr,
            spp,
            srr_lr,
            srr_lp,
            spp_lp,
        })
    }

    /// Right-hand side `(dep/ds, der/ds)` of the autonomous system; the hoop term carries the
    /// number of tangential directions, `d - 1` (1 on the sheet, 2 on the sphere).
    pub fn rhs<D: Number>(&self, ep: D, er: D) -> Result<[D; 2], FiberError> {
        let l = self.local(ep, er)?;
        let lr = er + 1.0;
        let lp = ep + 1.0;
        let dep = er - ep;
        let tangential = (self.dim.n() - 1) as f64;
        let der = (-(lr * (l.srr - l.spp) * tangential) / lp - l.srr_lp * dep) / l.srr_lr;
        Ok([dep, der])
    }

    /// The state at one radius `r = R/Rc`.
    pub fn point(&self, r: f64, ep: f64, er: f64) -> Result<CellPoint, FiberError> {
        let l = self.local(ep, er)?;
        let (alpha0, fb) = match self.dim {
            Dim::Two => {
                let a0 = Deformation::from_strains(er, ep).crossover();
                (a0, crate::kinematics::buckled_fraction(a0))
            }
            Dim::Three => super::sphere::crossover(self.law, self.kernel, er, ep)?,
        };
        Ok(CellPoint {
            dim: self.dim,
            fb,
            r,
            ep,
            er,
            sigma_rr: l.srr,
            sigma_pp: l.spp,
            c_rr: l.srr_lr,
            c_pp: l.spp_lp,
            alpha0,
        })
    }

    /// The far-field invariant curve `er = n eps + h eps^2` of the flow (2D:
    /// `asymptotic::far_field`; 3D: `n3` with the curvature from the sphere kernel).
    ///
    /// # Errors
    /// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`.
    pub fn far_field_curve(&self) -> Result<FarFieldCurve, FiberError> {
        match self.dim {
            Dim::Two => far_field_curve(self.law, self.kernel),
            Dim::Three => super::sphere::far_field_curve(self),
        }
    }

    /// The far-field starting strain of the infinite medium, for a load of linear size
    /// `u_scale` and the decay exponent `n`. On the sheet: the linear strain at
    /// `R/Rc = far_start`. On the sphere the start is no farther out than needed: at
    /// `far_start`, or closer, where the linear strain is `1e-6` (but beyond `10 r_max`); and
    /// the strain at most `1e-5` of the law's scale of nonlinearity. The start's error,
    /// `O(eps^3)` on the second-order curve, is then below `1e-12` of the strain, and shrinks
    /// inward as `R^(2 n3 - 1)` (NUMERICS.md §12); the far-field segment, which costs most of
    /// the steps, is some 40% shorter than from `1e5`.
    pub fn far_start_strain(&self, u_scale: f64, n: f64, opts: &super::CellOptions) -> f64 {
        let at = |r: f64| u_scale * r.powf(-(n + 1.0));
        match self.dim {
            Dim::Two => at(opts.far_start),
            Dim::Three => {
                let r_strain = (u_scale / 1e-6).powf(1.0 / (n + 1.0));
                let r0 = opts.far_start.min(r_strain.max(10.0 * opts.r_max));
                at(r0).min(1e-5 * super::sphere::nonlinear_scale(self.law))
            }
        }
    }

    /// The small-strain modes about the far-field cone: the decay exponent `n` and the gap
    /// `q + n` to the second mode `R^q` (`q = n` on the sheet, `n3 - 1` on the sphere).
    ///
    /// # Errors
    /// [`FiberError::EtaOutOfRange`] for a law whose stiffness ratio is outside `(0, 1]`.
    pub fn linear_modes(&self) -> Result<(f64, f64), FiberError> {
        let eta = self.law.stiffness_ratio();
        Ok(match self.dim {
            Dim::Two => {
                let n = crate::analytic::far_field::exponent(eta)?;
                (n, 2.0 * n)
            }
            Dim::Three => {
                let n = crate::analytic::sphere_far_field::exponent(eta)?;
                (
                    n,
                    n + crate::analytic::sphere_far_field::second_exponent(eta)?,
                )
            }
        })
    }

    /// The cell condition as an event function, negative before the load is reached.
    pub fn event_value(&self, load: CellLoad, y: [f64; 2]) -> Result<f64, FiberError> {
        Ok(match load {
            CellLoad::Contraction(u) => -y[0] - u,
            CellLoad::Traction(t) => self.local(y[0], y[1])?.srr - t,
        })
    }

    /// Derivative of the event function along the flow, `dg/ds`.
    pub fn event_rate(&self, load: CellLoad, y: [f64; 2]) -> Result<f64, FiberError> {
        let [dep, der] = self.rhs(y[0], y[1])?;
        Ok(match load {
            CellLoad::Contraction(_) => -dep,
            CellLoad::Traction(_) => {
                let l = self.local(y[0], y[1])?;
                l.srr_lr * der + l.srr_lp * dep
            }
        })
    }

    /// Integrate the 2-state flow from `s0` toward `s1`, keeping every accepted step; `stop`
    /// may end it early.
    pub fn trajectory(
        &self,
        s0: f64,
        s1: f64,
        y0: [f64; 2],
        rtol: f64,
        stop: Option<Stop<'_, 2>>,
    ) -> Result<(Trajectory<2>, OdeEnd), FiberError> {
        let tol = OdeTolerance { rtol, atol: 1e-300 };
        ode::integrate(self, s0, s1, y0, tol, stop)
    }

    /// The state at `s1` of the 2-state flow started at `(s0, y0)`.
    ///
    /// # Errors
    /// The model's error where the flow fails on the way, or [`FiberError::NoConvergence`].
    pub fn flow_to(
        &self,
        s0: f64,
        s1: f64,
        y0: [f64; 2],
        rtol: f64,
    ) -> Result<[f64; 2], FiberError> {
        // A component may start at exactly 0 (the bounded disc's outer edge).
        let atol = rtol * 1e-3 * y0[0].abs().max(y0[1].abs());
        let (traj, end) = ode::integrate(self, s0, s1, y0, OdeTolerance { rtol, atol }, None)?;
        finish(traj, end)
    }

    /// The 4-state flow (state and its derivative in the starting slope) from `(s0, y0)` to `s1`.
    ///
    /// # Errors
    /// As [`Flow::flow_to`].
    pub fn variational_to(
        &self,
        s0: f64,
        s1: f64,
        y0: [f64; 4],
        atol: f64,
        rtol: f64,
    ) -> Result<[f64; 4], FiberError> {
        let (traj, end) = ode::integrate(self, s0, s1, y0, OdeTolerance { rtol, atol }, None)?;
        finish(traj, end)
    }
}

fn finish<const N: usize>(traj: Trajectory<N>, end: OdeEnd) -> Result<[f64; N], FiberError> {
    match end {
        OdeEnd::Reached => traj
            .last()
            .map(|(_, y)| y)
            .ok_or(FiberError::NoConvergence {
                solver: "cell ODE",
                reason: "no output".into(),
            }),
        OdeEnd::Failed(e) => Err(e),
        OdeEnd::Stopped => Err(FiberError::NoConvergence {
            solver: "cell ODE",
            reason: "integration stopped early".into(),
        }),
    }
}

impl<L: FiberLaw> OdeRhs<2> for Flow<'_, L> {
    fn rhs(&self, y: &[f64; 2]) -> Result<[f64; 2], FiberError> {
        Flow::rhs(self, y[0], y[1])
    }
}

/// The flow with its variational equation `(ep, er, dep/dsigma, der/dsigma)`: the
/// Jacobian-vector product of the right-hand side by one dual number.
impl<L: FiberLaw> OdeRhs<4> for Flow<'_, L> {
    fn rhs(&self, y: &[f64; 4]) -> Result<[f64; 4], FiberError> {
        let [a, b] = Flow::rhs(self, Dual64::new(y[0], y[2]), Dual64::new(y[1], y[3]))?;
        Ok([a.re, b.re, a.eps, b.eps])
    }
}
