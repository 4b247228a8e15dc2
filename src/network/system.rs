//! The network energy `E(x) = sum_f L0_f U(e_f)`, its gradient (the nodal forces) and its exact
//! sparse Hessian over the free degrees of freedom (docs/NETWORK.md §4), and the
//! sparse Cholesky factorization (faer's `Llt`) of that Hessian.
//!
//! Per fiber, with `d = x_j - x_i`, `l = |d|`, `n = d/l`, `e = l/L0 - 1`: the force on `x_j` is
//! `T(e) n` and the Hessian block on `(x_i, x_j)` is `[K, -K; -K, K]` with
//! `K = (T'(e)/L0) n n^T + (T/l)(I - n n^T)`. `T` and `T'` come from the law's branch by the
//! sign of `e`, `T'` by a dual number (exact).

use super::graph::Network;
use crate::error::FiberError;
use crate::law::FiberLaw;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltError;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par, Side};
use num_dual::Dual64;
use std::sync::{Arc, Mutex};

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

/// Length of a fiber vector `d`, `sqrt(d_x^2 + d_y^2)`: coordinates are bounded by the domain
/// (at most a few thousand fiber lengths), so the squares neither overflow nor underflow for
/// any fiber longer than `1e-150`, and this is several times cheaper than `hypot`.
#[inline]
pub fn length(d: [f64; 2]) -> f64 {
    (d[0] * d[0] + d[1] * d[1]).sqrt()
}

/// The Z-order (Morton) key of a point with non-negative coordinates, on a grid of cells of
/// one mean fiber length: nodes sorted by it are numbered cell by cell along a space-filling
/// curve, so the fibers of a node reach nearby numbers.
pub fn morton(x: f64, y: f64) -> u64 {
    let spread = |v: f64| {
        let mut v = (v as u64).min(u32::MAX as u64);
        v = (v | (v << 16)) & 0x0000_FFFF_0000_FFFF;
        v = (v | (v << 8)) & 0x00FF_00FF_00FF_00FF;
        v = (v | (v << 4)) & 0x0F0F_0F0F_0F0F_0F0F;
        v = (v | (v << 2)) & 0x3333_3333_3333_3333;
        (v | (v << 1)) & 0x5555_5555_5555_5555
    };
    spread(x) | (spread(y) << 1)
}

/// The fill-reducing ordering of the Hessian's Cholesky factorization.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Ordering {
    /// faer's approximate minimum degree.
    Amd,
    /// Geometric nested dissection of the node graph ([`super::ordering`]), the default.
    #[default]
    NestedDissection,
}

/// The nested-dissection order of the free degrees of freedom of `net` (`free_of` as in
/// [`System`]): the node graph of the nodes with a free component, dissected by position.
fn dissection_order(net: &Network, free_of: &[u32]) -> Vec<usize> {
    let n = net.nodes().len();
    let is_free = |i: usize| free_of[2 * i] != u32::MAX || free_of[2 * i + 1] != u32::MAX;
    let mut local = vec![usize::MAX; n];
    let mut nodes = Vec::new();
    for (i, l) in local.iter_mut().enumerate() {
        if is_free(i) {
            *l = nodes.len();
            nodes.push(i);
        }
    }
    let mut count = vec![0usize; nodes.len() + 1];
    for &[i, j] in net.fibers() {
        if local[i] != usize::MAX && local[j] != usize::MAX {
            count[local[i] + 1] += 1;
            count[local[j] + 1] += 1;
        }
    }
    for k in 0..nodes.len() {
        count[k + 1] += count[k];
    }
    let mut fill = count.clone();
    let mut adj = vec![0usize; count[nodes.len()]];
    for &[i, j] in net.fibers() {
        let (a, b) = (local[i], local[j]);
        if a != usize::MAX && b != usize::MAX {
            adj[fill[a]] = b;
            fill[a] += 1;
            adj[fill[b]] = a;
            fill[b] += 1;
        }
    }
    let pos: Vec<[f64; 2]> = nodes.iter().map(|&i| net.nodes()[i]).collect();
    let order: Vec<usize> = super::ordering::nested_dissection(&pos, &count, &adj)
        .into_iter()
        .map(|k| nodes[k])
        .collect();
    super::ordering::dof_order(&order, free_of)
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
    llt_symbolic: Arc<SymbolicCholesky<usize>>,
    /// For each fiber, the value slots of the 10 upper-triangle entries of its 4 x 4 block
    /// (`u32::MAX` where a dof is prescribed).
    slots: Vec<[u32; 10]>,
    /// For each fiber, whether its 4 degrees of freedom are all free (no slot is `u32::MAX`).
    interior: Vec<bool>,
    /// For each fiber, whether the slots of its off-diagonal node block (`PAIRS` entries
    /// [`OFF_BLOCK`]) receive no other contribution: [`System::evaluate_into`] then stores
    /// them instead of adding, and they need no zeroing (with no duplicate fibers, every fiber).
    stores: Vec<bool>,
    /// The slots some fiber adds into (the node-diagonal blocks, any off-diagonal block of a
    /// duplicated fiber, the diagonal of a free dof without fibers): the only ones zeroed
    /// before an assembly into a reused buffer (a few per node, against about 26 per node in all).
    accumulated: Vec<u32>,
    diag: Vec<usize>,
    /// `1/L0` of every fiber.
    inv_rest: Vec<f64>,
    /// The largest number of fibers at one node.
    max_degree: usize,
    /// The value buffer of a dropped [`Factor`], for the next factorization: tens of
    /// megabytes at the paper's cell size, whose fresh pages cost about a third as much again
    /// as the factorization (page faults, system time) when allocated anew every time.
    spare: Arc<Mutex<Option<Vec<f64>>>>,
}

/// The factor `16 eps` of the force rounding level ([`System::force_noise`]).
const FORCE_NOISE: f64 = 16.0 * f64::EPSILON;

/// `max_i max(|x_i|, |y_i|)`.
fn max_coordinate(x: &[[f64; 2]]) -> f64 {
    x.iter()
        .fold(0.0_f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
}

/// Fibers per block of [`System::evaluate`]'s three passes.
const BLOCK: usize = 128;

/// The entries of `PAIRS` in a fiber's off-diagonal node block, `(i, j)`: written by that
/// fiber alone (unless it is duplicated).
const OFF_BLOCK: [usize; 4] = [2, 3, 5, 6];
/// The other entries of `PAIRS` (the node-diagonal blocks `(i, i)` and `(j, j)`), summed over
/// the fibers at a node.
const ON_BLOCK: [usize; 6] = [0, 1, 4, 7, 8, 9];

/// The per-fiber values of one block of [`System::evaluate`]: the fiber vector, length and
/// strain (first pass), and `(T, T', U)` (second pass).
struct Block {
    d: [[f64; 2]; BLOCK],
    l: [f64; BLOCK],
    e: [f64; BLOCK],
    response: [(f64, f64, f64); BLOCK],
    /// The block's taut (`e >= 0`) and buckled fibers, for the law pass.
    taut: [u8; BLOCK],
    buckled: [u8; BLOCK],
}

impl Default for Block {
    fn default() -> Self {
        Self {
            d: [[0.0; 2]; BLOCK],
            l: [0.0; BLOCK],
            e: [0.0; BLOCK],
            response: [(0.0, 0.0, 0.0); BLOCK],
            taut: [0; BLOCK],
            buckled: [0; BLOCK],
        }
    }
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
///
/// `Default` is an empty evaluation, a buffer for [`System::evaluate_into`].
#[derive(Debug, Clone, Default)]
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
    /// An upper bound of every component of [`System::force_noise`] at this state:
    /// `16 eps d_max (max_f |T'_f/L0_f| 2 max_i |x_i| + max_f |T_f|)`, `d_max` the largest
    /// node degree. Two maxima in the fiber loop instead of the per-node sums, so the solver
    /// computes the per-component levels only once the forces are down to this bound.
    pub force_noise_bound: f64,
    /// Hessian values in the pattern's order (empty if not asked for).
    pub hessian: Vec<f64>,
}

impl System {
    /// The pattern for `net` with `constraints`.
    ///
    /// # Errors
    /// [`FiberError::NoConvergence`] if faer refuses the symbolic factorization (out of memory).
    pub fn new(net: &Network, constraints: &Constraints) -> Result<Self, FiberError> {
        Self::with_ordering(net, constraints, Ordering::default())
    }

    /// [`System::new`] with the fill-reducing `ordering` of the factorization.
    ///
    /// # Errors
    /// As [`System::new`].
    pub fn with_ordering(
        net: &Network,
        constraints: &Constraints,
        ordering: Ordering,
    ) -> Result<Self, FiberError> {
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
        let slots: Vec<[u32; 10]> = net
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
        let interior = slots
            .iter()
            .map(|s| s.iter().all(|&v| v != u32::MAX))
            .collect();
        let mut count = vec![0u32; row_idx.len()];
        for s in &slots {
            for &v in s.iter().filter(|&&v| v != u32::MAX) {
                count[v as usize] += 1;
            }
        }
        let stores: Vec<bool> = slots
            .iter()
            .map(|s| {
                OFF_BLOCK
                    .iter()
                    .all(|&q| s[q] == u32::MAX || count[s[q] as usize] == 1)
            })
            .collect();
        let mut stored = vec![false; row_idx.len()];
        for (s, _) in slots.iter().zip(&stores).filter(|(_, st)| **st) {
            for &q in &OFF_BLOCK {
                if s[q] != u32::MAX {
                    stored[s[q] as usize] = true;
                }
            }
        }
        let accumulated = (0..row_idx.len() as u32)
            .filter(|&v| !stored[v as usize])
            .collect();
        let diag = (0..n_free).map(|c| col_ptr[c + 1] - 1).collect();
        let symbolic = SymbolicSparseColMat::new_checked(n_free, n_free, col_ptr, None, row_idx);
        let fwd = match ordering {
            Ordering::Amd => None,
            Ordering::NestedDissection => Some(dissection_order(net, &free_of)),
        };
        let inv = fwd.as_ref().map(|fwd: &Vec<usize>| {
            let mut inv = vec![0usize; n_free];
            for (k, &d) in fwd.iter().enumerate() {
                inv[d] = k;
            }
            inv
        });
        let ord = match (&fwd, &inv) {
            (Some(fwd), Some(inv)) => {
                SymmetricOrdering::Custom(PermRef::new_checked(fwd, inv, n_free))
            }
            _ => SymmetricOrdering::Amd,
        };
        let llt_symbolic =
            factorize_symbolic_cholesky(symbolic.as_ref(), Side::Upper, ord, Default::default())
                .map_err(|e| FiberError::NoConvergence {
                    solver: "network Hessian (symbolic Cholesky)",
                    reason: format!("{e:?}"),
                })?;
        let llt_symbolic = Arc::new(llt_symbolic);
        Ok(Self {
            free_of,
            n_free,
            symbolic,
            llt_symbolic,
            slots,
            interior,
            stores,
            accumulated,
            diag,
            inv_rest: net.rest_lengths().iter().map(|l| l.recip()).collect(),
            max_degree: {
                let mut degree = vec![0usize; net.nodes().len()];
                for &[i, j] in net.fibers() {
                    degree[i] += 1;
                    degree[j] += 1;
                }
                degree.into_iter().max().unwrap_or(0)
            },
            spare: Arc::new(Mutex::new(None)),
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

    /// Number of stored entries of the Cholesky factor (8 bytes each).
    pub fn factor_nonzeros(&self) -> usize {
        self.llt_symbolic.len_val()
    }

    /// The flop count of one numeric factorization, `sum_j c_j^2` over the columns of the
    /// factor (`c_j` its entries in column `j`, the explicit zeros of relaxed supernodes
    /// included): deterministic, unlike a time.
    pub fn factor_flops(&self) -> f64 {
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
        match self.llt_symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(sn) => {
                let cp = sn.col_ptr();
                (0..sn.nrows())
                    .map(|j| ((cp[j + 1] - cp[j]) as f64).powi(2))
                    .sum()
            }
            SymbolicCholeskyRaw::Supernodal(sn) => {
                let (b, e) = (sn.supernode_begin(), sn.supernode_end());
                let rp = sn.col_ptr_for_row_idx();
                (0..sn.n_supernodes())
                    .map(|s| {
                        let w = e[s] - b[s];
                        let m = w + (rp[s + 1] - rp[s]);
                        (0..w).map(|k| ((m - k) as f64).powi(2)).sum::<f64>()
                    })
                    .sum()
            }
        }
    }

    /// Whether faer chose its supernodal (dense-block) factorization over the simplicial one.
    pub fn supernodal(&self) -> bool {
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
        matches!(self.llt_symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_))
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
        let mut out = Evaluation::default();
        self.evaluate_into(net, law, x, hessian, &mut out)?;
        Ok(out)
    }

    /// [`System::evaluate`] into `out`, reusing its gradient and Hessian storage: a solver that
    /// evaluates many states keeps one buffer, which is neither allocated nor cleared again
    /// (each entry of a fiber's off-diagonal node block is written by that fiber alone and is
    /// overwritten; only the node-diagonal entries, a few per node, are zeroed). Every value
    /// equals that of [`System::evaluate`]; without `hessian`, `out.hessian` is left empty. On
    /// an error `out` holds no meaningful values.
    ///
    /// # Errors
    /// As [`System::evaluate`].
    pub fn evaluate_into<L: FiberLaw>(
        &self,
        net: &Network,
        law: &L,
        x: &[[f64; 2]],
        hessian: bool,
        out: &mut Evaluation,
    ) -> Result<(), FiberError> {
        let lock = law.lock_strain();
        let mut energy = 0.0;
        let gradient = &mut out.gradient;
        gradient.clear();
        gradient.resize(2 * x.len(), 0.0);
        let mut max_tension: f64 = 0.0;
        let mut noise = 0.0;
        let mut max_stiffness: f64 = 0.0;
        let h = &mut out.hessian;
        if !hessian {
            h.clear();
        } else if h.len() == self.nonzeros() {
            // A reused buffer: the stored slots are overwritten below, the others start at 0.
            for &v in &self.accumulated {
                h[v as usize] = 0.0;
            }
        } else {
            h.clear();
            h.resize(self.nonzeros(), 0.0);
        }
        let fibers = net.fibers();
        let rest = net.rest_lengths();
        // Three passes over each block of fibers (geometry, law, assembly): the law's long
        // dependency chain (divisions, a series) of one fiber then overlaps with those of the
        // next ones, which a single loop body of some 250 instructions does not allow. Every
        // value, and the order of every sum, is that of one loop over the fibers.
        let mut blk = Block::default();
        for start in (0..fibers.len()).step_by(BLOCK) {
            let end = (start + BLOCK).min(fibers.len());
            let m = end - start;
            let fib = &fibers[start..end];
            let l0s = &rest[start..end];
            for k in 0..m {
                let [i, j] = fib[k];
                let d = [x[j][0] - x[i][0], x[j][1] - x[i][1]];
                let l = length(d);
                if l.is_nan() || l <= 0.0 {
                    return Err(FiberError::NotANumber {
                        at: "a fiber of zero current length",
                    });
                }
                let e = l / l0s[k] - 1.0;
                if let Some(es) = lock
                    && e >= es
                {
                    return Err(FiberError::BeyondLock {
                        stretch: 1.0 + e,
                        lock: 1.0 + es,
                    });
                }
                blk.d[k] = d;
                blk.l[k] = l;
                blk.e[k] = e;
            }
            // The law on the taut fibers, then on the buckled ones: the sign of the strain
            // alternates at random along the fibers of a mixed state, and one loop would
            // mispredict the branch between the law's two sides for about every other fiber.
            let (mut nt, mut nb) = (0, 0);
            for (k, &e) in blk.e[..m].iter().enumerate() {
                blk.taut[nt] = k as u8;
                blk.buckled[nb] = k as u8;
                let buckled = usize::from(e < 0.0);
                nt += 1 - buckled;
                nb += buckled;
            }
            for &k in blk.taut[..nt].iter().chain(&blk.buckled[..nb]) {
                let k = usize::from(k);
                blk.response[k] = fiber_response(law, blk.e[k]);
            }
            let inv_rest = &self.inv_rest[start..end];
            let slots = &self.slots[start..end];
            let interior = &self.interior[start..end];
            let stores = &self.stores[start..end];
            let (ls, es, ds, rs) = (&blk.l[..m], &blk.e[..m], &blk.d[..m], &blk.response[..m]);
            for k in 0..m {
                let [i, j] = fib[k];
                let (l0, l, e, d) = (l0s[k], ls[k], es[k], ds[k]);
                let (t, dt, u) = rs[k];
                energy += l0 * u;
                let t_abs = t.abs();
                max_tension = max_tension.max(t_abs);
                noise += l0 * t_abs * (1.0 + e.abs());
                let inv_l = l.recip();
                let n = [d[0] * inv_l, d[1] * inv_l];
                // `T'/L0`, the axial stiffness.
                let a = dt * inv_rest[k];
                max_stiffness = max_stiffness.max(a.abs());
                let g = [t * n[0], t * n[1]];
                gradient[2 * i] -= g[0];
                gradient[2 * j] += g[0];
                gradient[2 * i + 1] -= g[1];
                gradient[2 * j + 1] += g[1];
                if hessian {
                    let b = t * inv_l;
                    let (xx, xy, yy) = (n[0] * n[0], n[0] * n[1], n[1] * n[1]);
                    let kxx = a * xx + b * (1.0 - xx);
                    let kxy = (a - b) * xy;
                    let kyy = a * yy + b * (1.0 - yy);
                    // The 10 upper-triangle entries of `[K, -K; -K, K]` in `PAIRS` order.
                    let v = [kxx, kxy, -kxx, -kxy, kyy, -kxy, -kyy, kxx, kxy, kyy];
                    let s = &slots[k];
                    if interior[k] && stores[k] {
                        for q in ON_BLOCK {
                            h[s[q] as usize] += v[q];
                        }
                        for q in OFF_BLOCK {
                            h[s[q] as usize] = v[q];
                        }
                    } else {
                        for q in ON_BLOCK {
                            if s[q] != u32::MAX {
                                h[s[q] as usize] += v[q];
                            }
                        }
                        for q in OFF_BLOCK {
                            if s[q] != u32::MAX {
                                if stores[k] {
                                    h[s[q] as usize] = v[q];
                                } else {
                                    h[s[q] as usize] += v[q];
                                }
                            }
                        }
                    }
                }
            }
        }
        out.energy = energy;
        out.max_tension = max_tension;
        out.energy_noise = 8.0 * f64::EPSILON * (energy.abs() + noise);
        out.force_noise_bound = FORCE_NOISE
            * self.max_degree as f64
            * (max_stiffness * 2.0 * max_coordinate(x) + max_tension);
        Ok(())
    }

    /// The rounding level of each nodal force component at `x`: `16 eps sum_f (T'_f (|x_i| +
    /// |x_j|)/L0 |n_c| + |T_f|)` over the fibers at the node (a coordinate of size `|x|` is
    /// known to `eps |x|`, which moves a fiber force by `T'/L0` times it, along the fiber;
    /// `|x|` the larger component). Forces below it cannot be resolved; at small strain, or
    /// along very stiff fibers near the lock, it can exceed `1e-10 max |T|`. Never above
    /// [`Evaluation::force_noise_bound`].
    ///
    /// # Errors
    /// As [`System::evaluate`].
    pub fn force_noise<L: FiberLaw>(
        &self,
        net: &Network,
        law: &L,
        x: &[[f64; 2]],
    ) -> Result<Vec<f64>, FiberError> {
        let mut force_noise = vec![0.0; 2 * x.len()];
        for (f, &[i, j]) in net.fibers().iter().enumerate() {
            let d = [x[j][0] - x[i][0], x[j][1] - x[i][1]];
            let l = length(d);
            if l.is_nan() || l <= 0.0 {
                return Err(FiberError::NotANumber {
                    at: "a fiber of zero current length",
                });
            }
            let e = l / net.rest_lengths()[f] - 1.0;
            let (t, dt, _) = fiber_response(law, e);
            let a = (dt * self.inv_rest[f]).abs();
            let size = x[i][0].abs().max(x[i][1].abs()) + x[j][0].abs().max(x[j][1].abs());
            for c in 0..2 {
                let v = FORCE_NOISE * (a * size * (d[c] / l).abs() + t.abs());
                force_noise[2 * i + c] += v;
                force_noise[2 * j + c] += v;
            }
        }
        Ok(force_noise)
    }

    /// Energy alone at `x`, `+inf` where a fiber is at or beyond its lock (for line searches).
    pub fn energy<L: FiberLaw>(&self, net: &Network, law: &L, x: &[[f64; 2]]) -> f64 {
        let lock = law.lock_strain().unwrap_or(f64::INFINITY);
        let mut energy = 0.0;
        for (&[i, j], &l0) in net.fibers().iter().zip(net.rest_lengths()) {
            let l = length([x[j][0] - x[i][0], x[j][1] - x[i][1]]);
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
        let oom = |what: &str| FiberError::NoConvergence {
            solver: "network Hessian (Cholesky)",
            reason: format!("out of memory ({what})"),
        };
        let sym = &*self.llt_symbolic;
        let recycled = self.spare.lock().ok().and_then(|mut s| s.take());
        let mut values = match recycled {
            Some(v) if v.len() == sym.len_val() => v,
            _ => {
                let mut v = Vec::new();
                v.try_reserve_exact(sym.len_val())
                    .map_err(|_| oom("the factor"))?;
                v.resize(sym.len_val(), 0.0);
                v
            }
        };
        let scratch = sym.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default());
        let mut buf = MemBuffer::try_new(scratch).map_err(|_| oom("workspace"))?;
        match sym.factorize_numeric_llt(
            &mut values,
            mat,
            Side::Upper,
            Default::default(),
            Par::Seq,
            MemStack::new(&mut buf),
            Default::default(),
        ) {
            Ok(_) => Ok(Some(Factor {
                symbolic: Arc::clone(&self.llt_symbolic),
                values,
                spare: Arc::clone(&self.spare),
            })),
            Err(LltError::NonPositivePivot { .. }) => {
                if let Ok(mut s) = self.spare.lock() {
                    *s = Some(values);
                }
                Ok(None)
            }
        }
    }

    /// The number of eigenvalues of the Hessian `h` below `sigma` (Sylvester's law of inertia:
    /// the negative pivots of the `L D L^T` factorization of `H - sigma I`). With `H` known to
    /// be positive semi-definite up to rounding and `sigma` a small multiple of its largest
    /// diagonal, this counts its zero-energy modes (mechanisms).
    ///
    /// # Errors
    /// [`FiberError::NoConvergence`] if faer fails (out of memory, or an exactly zero pivot).
    pub fn eigenvalues_below(&self, h: &[f64], sigma: f64) -> Result<usize, FiberError> {
        use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
        let fail = |reason: String| FiberError::NoConvergence {
            solver: "network Hessian (inertia)",
            reason,
        };
        let mut vals = h.to_vec();
        for &s in &self.diag {
            vals[s] -= sigma;
        }
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &vals);
        let sym = &*self.llt_symbolic;
        let mut values = vec![0.0; sym.len_val()];
        let scratch = sym.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default());
        let mut buf = MemBuffer::try_new(scratch).map_err(|_| fail("out of memory".into()))?;
        sym.factorize_numeric_ldlt(
            &mut values,
            mat,
            Side::Upper,
            LdltRegularization::default(),
            Par::Seq,
            MemStack::new(&mut buf),
            Default::default(),
        )
        .map_err(|e| fail(format!("{e:?}")))?;
        let negative = factor_diagonal(sym, &values).filter(|&d| d < 0.0).count();
        Ok(negative)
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

/// The diagonal of a numeric factor with the structure `sym`: the first entry of each column
/// (simplicial), or the diagonal of each supernode's column-major block (supernodal).
fn factor_diagonal<'a>(
    sym: &'a SymbolicCholesky<usize>,
    values: &'a [f64],
) -> impl Iterator<Item = f64> + 'a {
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
    let slots: Vec<usize> = match sym.raw() {
        SymbolicCholeskyRaw::Simplicial(sn) => {
            let cp = sn.col_ptr();
            (0..sn.nrows()).map(|j| cp[j]).collect()
        }
        SymbolicCholeskyRaw::Supernodal(sn) => {
            let (b, e) = (sn.supernode_begin(), sn.supernode_end());
            let (rp, vp) = (sn.col_ptr_for_row_idx(), sn.col_ptr_for_val());
            let mut out = Vec::with_capacity(sn.nrows());
            for s in 0..sn.n_supernodes() {
                let w = e[s] - b[s];
                let m = w + (rp[s + 1] - rp[s]);
                out.extend((0..w).map(|k| vp[s] + k * m + k));
            }
            out
        }
    };
    slots.into_iter().map(move |k| values[k])
}

/// A Cholesky factorization of the (shifted) free Hessian. Dropping it hands its value buffer
/// back to its [`System`] for the next factorization.
pub struct Factor {
    symbolic: Arc<SymbolicCholesky<usize>>,
    values: Vec<f64>,
    spare: Arc<Mutex<Option<Vec<f64>>>>,
}

impl Drop for Factor {
    fn drop(&mut self) {
        if let Ok(mut s) = self.spare.lock()
            && s.is_none()
        {
            *s = Some(std::mem::take(&mut self.values));
        }
    }
}

impl Factor {
    /// How many pivots `L_jj^2` are below `threshold` (a tiny pivot of a positive definite
    /// factorization bounds the smallest eigenvalue from above: the zero-energy modes).
    pub fn small_pivots(&self, threshold: f64) -> usize {
        factor_diagonal(&self.symbolic, &self.values)
            .filter(|&l| l * l < threshold)
            .count()
    }

    /// Solve `(H + shift I) y = b`.
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let mut rhs = faer::Mat::from_fn(b.len(), 1, |i, _| b[i]);
        let llt = LltRef::new(&self.symbolic, &self.values);
        let scratch = self.symbolic.solve_in_place_scratch::<f64>(1, Par::Seq);
        let mut buf = MemBuffer::new(scratch);
        llt.solve_in_place_with_conj(Conj::No, rhs.as_mut(), Par::Seq, MemStack::new(&mut buf));
        (0..b.len()).map(|i| rhs[(i, 0)]).collect()
    }
}
