//! The network energy `E(x) = sum_f L0_f U(e_f)`, its gradient (the nodal forces) and its exact
//! sparse Hessian over the free degrees of freedom (docs/NETWORK.md §4, MODEL.md §9), and the
//! sparse Cholesky factorization (faer's `Llt`) of that Hessian.
//!
//! Per fiber, with `d = x_j - x_i`, `l = |d|`, `n = d/l`, `e = l/L0 - 1`: the force on `x_j` is
//! `T(e) n` and the Hessian block on `(x_i, x_j)` is `[K, -K; -K, K]` with
//! `K = (T'(e)/L0) n n^T + (T/l)(I - n n^T)`. `T` and `T'` come from the law's branch by the
//! sign of `e`, `T'` by a dual number (exact).

use super::graph::Network;
use crate::error::FiberError;
use crate::law::FiberLaw;
use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::LltError;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use num_dual::Dual64;

/// Tension `T(e)`, stiffness `T'(e)` and energy `U(e)` of `law` at strain `e` (branch by the sign
/// of `e`; `e = 0` is taut).
#[inline]
pub fn fiber_response<L: FiberLaw>(law: &L, e: f64) -> (f64, f64, f64) {
    let d = Dual64::new(e, 1.0);
    let t = if e < 0.0 {
        law.buckled_tension(d)
    } else {
        law.taut_tension(d)
    };
    (t.re, t.eps, law.energy(e))
}

/// Which degrees of freedom (`2 i + c` for node `i`, component `c`) are prescribed.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// `fixed[2 i + c]`: component `c` of node `i` is prescribed.
    pub fixed: Vec<bool>,
}

/// The sparsity pattern of the free-free Hessian (upper triangle, CSC), the place of every
/// fiber's block entries in it, and its symbolic Cholesky factorization (computed once).
pub struct System {
    /// Free index of every degree of freedom (`u32::MAX` for a prescribed one).
    free_of: Vec<u32>,
    n_free: usize,
    symbolic: SymbolicSparseColMat<usize>,
    llt_symbolic: SymbolicLlt<usize>,
    /// For each fiber, the value slots of the 10 upper-triangle entries of its 4 x 4 block
    /// (`u32::MAX` where a dof is prescribed).
    slots: Vec<[u32; 10]>,
    diag: Vec<usize>,
}

/// The (row, column) pairs of the upper triangle of a 4 x 4 block, in slot order.
const PAIRS: [(usize, usize); 10] = [
    (0, 0),
    (0, 1),
    (0, 2),
    (0, 3),
    (1, 1),
    (1, 2),
    (1, 3),
    (2, 2),
    (2, 3),
    (3, 3),
];

/// One evaluation of the energy, the forces and (optionally) the Hessian.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// `E(x)`.
    pub energy: f64,
    /// `dE/dx` for every degree of freedom (prescribed ones hold the reactions).
    pub gradient: Vec<f64>,
    /// Largest `|T|` over the fibers.
    pub max_tension: f64,
    /// The rounding level of `energy`: `8 eps (|E| + sum_f L0 |T_f| (1 + |e_f|))` (each strain
    /// `l/L0 - 1` carries a rounding error of about `eps (1 + e)`, which moves `L0 U` by `L0 T`
    /// times it). Energy differences below it are noise.
    pub energy_noise: f64,
    /// The rounding level of each nodal force component: `16 eps sum_f (T'_f (|x_i| + |x_j|)/L0
    /// |n_c| + |T_f|)` over the fibers at the node (a coordinate of size `|x|` is known to
    /// `eps |x|`, which moves a fiber force by `T'/L0` times it, along the fiber). Forces below
    /// it cannot be resolved; at small strain, or along very stiff fibers near the lock, it can
    /// exceed `1e-10 max |T|`.
    pub force_noise: Vec<f64>,
    /// Hessian values in the pattern's order (empty if not asked for).
    pub hessian: Vec<f64>,
}

impl System {
    /// The pattern for `net` with `constraints`.
    ///
    /// # Errors
    /// [`FiberError::NoConvergence`] if faer refuses the symbolic factorization (out of memory).
    pub fn new(net: &Network, constraints: &Constraints) -> Result<Self, FiberError> {
        let ndof = 2 * net.nodes().len();
        let mut free_of = vec![u32::MAX; ndof];
        let mut n_free = 0usize;
        for (d, f) in free_of.iter_mut().enumerate() {
            if !constraints.fixed[d] {
                *f = n_free as u32;
                n_free += 1;
            }
        }
        let dofs = |&[i, j]: &[usize; 2]| [2 * i, 2 * i + 1, 2 * j, 2 * j + 1];
        // Rows of each column (upper triangle: row <= column).
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n_free];
        for (c, col) in cols.iter_mut().enumerate() {
            col.push(c);
        }
        for fib in net.fibers() {
            let a = dofs(fib).map(|d| free_of[d]);
            for &(p, q) in &PAIRS {
                if a[p] != u32::MAX && a[q] != u32::MAX {
                    let (r, c) = (a[p].min(a[q]) as usize, a[p].max(a[q]) as usize);
                    cols[c].push(r);
                }
            }
        }
        let mut col_ptr = Vec::with_capacity(n_free + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for col in &mut cols {
            col.sort_unstable();
            col.dedup();
            row_idx.extend_from_slice(col);
            col_ptr.push(row_idx.len());
        }
        let find = |r: usize, c: usize| -> u32 {
            let rows = &row_idx[col_ptr[c]..col_ptr[c + 1]];
            (col_ptr[c] + rows.binary_search(&r).unwrap_or(0)) as u32
        };
        let slots = net
            .fibers()
            .iter()
            .map(|fib| {
                let a = dofs(fib).map(|d| free_of[d]);
                let mut s = [u32::MAX; 10];
                for (k, &(p, q)) in PAIRS.iter().enumerate() {
                    if a[p] != u32::MAX && a[q] != u32::MAX {
                        s[k] = find(a[p].min(a[q]) as usize, a[p].max(a[q]) as usize);
                    }
                }
                s
            })
            .collect();
        let diag = (0..n_free).map(|c| col_ptr[c + 1] - 1).collect();
        let symbolic = SymbolicSparseColMat::new_checked(n_free, n_free, col_ptr, None, row_idx);
        let llt_symbolic = SymbolicLlt::try_new(symbolic.as_ref(), Side::Upper).map_err(|e| {
            FiberError::NoConvergence {
                solver: "network Hessian (symbolic Cholesky)",
                reason: format!("{e:?}"),
            }
        })?;
        Ok(Self {
            free_of,
            n_free,
            symbolic,
            llt_symbolic,
            slots,
            diag,
        })
    }

    /// Number of free degrees of freedom.
    pub fn free_count(&self) -> usize {
        self.n_free
    }

    /// Free index of degree of freedom `d`, if it is free.
    pub fn free_index(&self, d: usize) -> Option<usize> {
        let f = self.free_of[d];
        (f != u32::MAX).then_some(f as usize)
    }

    /// Number of stored Hessian entries (upper triangle).
    pub fn nonzeros(&self) -> usize {
        self.symbolic.row_idx().len()
    }

    /// Evaluate the energy, forces and (with `hessian`) the Hessian at positions `x`.
    ///
    /// # Errors
    /// [`FiberError::BeyondLock`] if a fiber is at or beyond its lock strain;
    /// [`FiberError::NotANumber`] for a fiber of zero current length.
    pub fn evaluate<L: FiberLaw>(
        &self,
        net: &Network,
        law: &L,
        x: &[[f64; 2]],
        hessian: bool,
    ) -> Result<Evaluation, FiberError> {
        let lock = law.lock_strain();
        let mut energy = 0.0;
        let mut gradient = vec![0.0; 2 * x.len()];
        let mut max_tension: f64 = 0.0;
        let mut noise = 0.0;
        let mut force_noise = vec![0.0; 2 * x.len()];
        let mut h = if hessian {
            vec![0.0; self.nonzeros()]
        } else {
            Vec::new()
        };
        for (f, (&[i, j], &l0)) in net.fibers().iter().zip(net.rest_lengths()).enumerate() {
            let d = [x[j][0] - x[i][0], x[j][1] - x[i][1]];
            let l = d[0].hypot(d[1]);
            if l.is_nan() || l <= 0.0 {
                return Err(FiberError::NotANumber {
                    at: "a fiber of zero current length",
                });
            }
            let e = l / l0 - 1.0;
            if let Some(es) = lock
                && e >= es
            {
                return Err(FiberError::BeyondLock {
                    stretch: 1.0 + e,
                    lock: 1.0 + es,
                });
            }
            let (t, dt, u) = fiber_response(law, e);
            energy += l0 * u;
            max_tension = max_tension.max(t.abs());
            noise += l0 * t.abs() * (1.0 + e.abs());
            let size = x[i][0].abs().max(x[i][1].abs()) + x[j][0].abs().max(x[j][1].abs());
            let n_abs = [(d[0] / l).abs(), (d[1] / l).abs()];
            for c in 0..2 {
                let v = 16.0 * f64::EPSILON * (dt.abs() * size / l0 * n_abs[c] + t.abs());
                force_noise[2 * i + c] += v;
                force_noise[2 * j + c] += v;
            }
            let n = [d[0] / l, d[1] / l];
            for c in 0..2 {
                gradient[2 * i + c] -= t * n[c];
                gradient[2 * j + c] += t * n[c];
            }
            if hessian {
                let (a, b) = (dt / l0, t / l);
                let k = [
                    [
                        a * n[0] * n[0] + b * (1.0 - n[0] * n[0]),
                        (a - b) * n[0] * n[1],
                    ],
                    [
                        (a - b) * n[0] * n[1],
                        a * n[1] * n[1] + b * (1.0 - n[1] * n[1]),
                    ],
                ];
                let s = &self.slots[f];
                for (q, &(p, r)) in PAIRS.iter().enumerate() {
                    if s[q] != u32::MAX {
                        let sign = if (p < 2) == (r < 2) { 1.0 } else { -1.0 };
                        h[s[q] as usize] += sign * k[p % 2][r % 2];
                    }
                }
            }
        }
        Ok(Evaluation {
            energy,
            gradient,
            max_tension,
            energy_noise: 8.0 * f64::EPSILON * (energy.abs() + noise),
            force_noise,
            hessian: h,
        })
    }

    /// Energy alone at `x`, `+inf` where a fiber is at or beyond its lock (for line searches).
    pub fn energy<L: FiberLaw>(&self, net: &Network, law: &L, x: &[[f64; 2]]) -> f64 {
        let lock = law.lock_strain().unwrap_or(f64::INFINITY);
        let mut energy = 0.0;
        for (&[i, j], &l0) in net.fibers().iter().zip(net.rest_lengths()) {
            let l = (x[j][0] - x[i][0]).hypot(x[j][1] - x[i][1]);
            let e = l / l0 - 1.0;
            if e.is_nan() || e >= lock || l.is_nan() || l <= 0.0 {
                return f64::INFINITY;
            }
            energy += l0 * law.energy(e);
        }
        energy
    }

    /// Largest diagonal entry of the Hessian values `h`.
    pub fn max_diagonal(&self, h: &[f64]) -> f64 {
        self.diag.iter().map(|&s| h[s].abs()).fold(0.0, f64::max)
    }

    /// The Cholesky factor of `H + shift I`, or `None` when a pivot is not positive.
    ///
    /// # Errors
    /// [`FiberError::NoConvergence`] if faer fails for another reason (out of memory).
    pub fn factor(&self, h: &[f64], shift: f64) -> Result<Option<Factor>, FiberError> {
        let shifted;
        let v: &[f64] = if shift != 0.0 {
            let mut vals = h.to_vec();
            for &s in &self.diag {
                vals[s] += shift;
            }
            shifted = vals;
            &shifted
        } else {
            h
        };
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), v);
        match Llt::try_new_with_symbolic(self.llt_symbolic.clone(), mat, Side::Upper) {
            Ok(llt) => Ok(Some(Factor { llt })),
            Err(LltError::Numeric(_)) => Ok(None),
            Err(e) => Err(FiberError::NoConvergence {
                solver: "network Hessian (Cholesky)",
                reason: format!("{e:?}"),
            }),
        }
    }

    /// `H x` for the Hessian values `h` (upper triangle stored) and a free vector `x`.
    pub fn hessian_times(&self, h: &[f64], x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n_free];
        let (cp, ri) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        for c in 0..self.n_free {
            for k in cp[c]..cp[c + 1] {
                let r = ri[k];
                y[r] += h[k] * x[c];
                if r != c {
                    y[c] += h[k] * x[r];
                }
            }
        }
        y
    }

    /// The free part of a full degree-of-freedom vector.
    pub fn gather(&self, full: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.n_free];
        for (d, &f) in self.free_of.iter().enumerate() {
            if f != u32::MAX {
                out[f as usize] = full[d];
            }
        }
        out
    }

    /// Add `alpha p` (a free vector) to the positions `x`.
    pub fn step(&self, x: &mut [[f64; 2]], p: &[f64], alpha: f64) {
        for (d, &f) in self.free_of.iter().enumerate() {
            if f != u32::MAX {
                x[d / 2][d % 2] += alpha * p[f as usize];
            }
        }
    }
}

/// A Cholesky factorization of the (shifted) free Hessian.
pub struct Factor {
    llt: Llt<usize, f64>,
}

impl Factor {
    /// Solve `(H + shift I) y = b`.
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let mut rhs = faer::Mat::from_fn(b.len(), 1, |i, _| b[i]);
        self.llt.solve_in_place(rhs.as_mut());
        (0..b.len()).map(|i| rhs[(i, 0)]).collect()
    }
}
