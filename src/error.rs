//! Typed errors of the library.
//!
//! One `#[non_exhaustive]` enum, [`FiberError`], with a variant per kind of bad input or failed
//! solve. Every variant names the offending quantity and its valid range, so that the command line
//! can print it as one line.

use thiserror::Error;

/// Everything that can go wrong in `fibernet`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FiberError {
    /// A parameter was NaN or infinite where a finite number is required.
    #[error("{name} must be a finite number, got {value}")]
    NotFinite {
        /// Name of the parameter.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// The buckling stiffness ratio is outside `(0, 1]`.
    #[error("eta must be in (0, 1], got {eta}")]
    EtaOutOfRange {
        /// The rejected value.
        eta: f64,
    },
    /// The limiting strain is not positive (or NaN).
    #[error("eps_star must be > 0 (or inf), got {eps_star}")]
    EpsStarOutOfRange {
        /// The rejected value.
        eps_star: f64,
    },
    /// A stretch is not positive.
    #[error("{name} must be > 0, got {value}")]
    NonPositiveStretch {
        /// Name of the stretch.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A fiber reaches (or passes) its locking strain `eps*`.
    #[error("stretch {stretch} is at or beyond the lock 1 + eps* = {lock}")]
    BeyondLock {
        /// The largest principal stretch.
        stretch: f64,
        /// The locking stretch `1 + eps*`.
        lock: f64,
    },
    /// A uniaxial stretch outside `(1, 1 + eps*)`.
    #[error("stretch must be in (1, {upper}), got {stretch}")]
    StretchOutOfRange {
        /// The rejected stretch.
        stretch: f64,
        /// The upper end of the valid range (`1 + eps*`, or infinity).
        upper: f64,
    },
    /// A reduced stretch outside `(0, 1)`, or one given for a law without a lock.
    #[error(
        "reduced stretch (lz - 1)/eps* must be in (0, 1) and needs a finite eps*, got {reduced}"
    )]
    ReducedOutOfRange {
        /// The rejected value.
        reduced: f64,
    },
    /// A generic argument outside its valid range.
    #[error("{name} must be in {range}, got {value}")]
    OutOfRange {
        /// Name of the argument.
        name: &'static str,
        /// The valid range, in words.
        range: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// This combination is outside what the implementation supports.
    #[error("unsupported: {what}")]
    Unsupported {
        /// What was asked for.
        what: &'static str,
    },
    /// A fiber law failed its check (`law::check_law`, run when a model is built).
    #[error("invalid fiber law: {what}")]
    InvalidLaw {
        /// What is wrong with it.
        what: String,
    },
    /// A NaN reached a result: a bug or a law that is not regular where the model needs it.
    #[error("NaN in {at} (is the law regular there?)")]
    NotANumber {
        /// Where it arose (the quantity).
        at: &'static str,
    },
    /// Stretch thinning (`F = diag(lz, 1, lx)`, virial kernel) has no equilibrium at this axial
    /// stretch: beyond the collapse stretch no free lateral stretch `lx > 0` balances the normal
    /// stress (`lx -> 0` there; `problems::uniaxial_sphere::held_collapse`).
    #[error(
        "stretch thinning has no equilibrium at lz = {stretch}: the free lateral stretch reaches 0 at the collapse stretch lz_c = {collapse}{reduced_note} (virial kernel; fibers along the held direction cannot be relieved)"
    )]
    HeldCollapse {
        /// The axial stretch asked for.
        stretch: f64,
        /// The collapse stretch `lz_c`.
        collapse: f64,
        /// `", reduced (lz_c - 1)/eps* = X"` for a law with a lock, else empty.
        reduced_note: String,
    },
    /// A root finder or shooting method failed; the message says why.
    #[error("no convergence in {solver}: {reason}")]
    NoConvergence {
        /// Which solver.
        solver: &'static str,
        /// Why it stopped.
        reason: String,
    },
    /// A network file is not a `fibernet-network/1` JSON document (unreadable, not JSON, wrong
    /// `format`, a key missing or of the wrong type).
    #[error("network file: {reason}")]
    NetworkFormat {
        /// What is wrong, in words.
        reason: String,
    },
    /// A fiber names a node that does not exist.
    #[error("network: fiber {fiber} names node {node}, but there are {nodes} nodes (0-based)")]
    FiberNodeIndex {
        /// The fiber (0-based).
        fiber: usize,
        /// The node index it names.
        node: i64,
        /// The number of nodes.
        nodes: usize,
    },
    /// A node has a non-finite coordinate.
    #[error("network: node {node} has a non-finite coordinate")]
    NonFiniteNode {
        /// The node (0-based).
        node: usize,
    },
    /// A fiber joins a node to itself or two nodes at the same place, or its rest length is not
    /// finite and positive.
    #[error(
        "network: fiber {fiber} has zero length (or a rest length that is not finite and > 0: {length})"
    )]
    ZeroLengthFiber {
        /// The fiber (0-based).
        fiber: usize,
        /// Its (rest) length.
        length: f64,
    },
    /// Two fibers join the same pair of nodes.
    #[error("network: fiber {fiber} duplicates fiber {first} (same two nodes)")]
    DuplicateFiber {
        /// The later fiber (0-based).
        fiber: usize,
        /// The first fiber with the same nodes.
        first: usize,
    },
    /// A group the problem needs is missing or empty, or names a node that does not exist.
    #[error("network: group \"{group}\" {what}")]
    NetworkGroup {
        /// The group (`bottom`, `top`, `inner`, `outer`).
        group: String,
        /// What is wrong with it.
        what: String,
    },
    /// No connected component of the network joins the two grips (or boundaries) of the problem.
    #[error("network: no connected component joins group \"{from}\" to group \"{to}\"")]
    NotSpanning {
        /// One group.
        from: String,
        /// The other group.
        to: String,
    },
    /// A pool of worker threads could not be started.
    #[error("cannot start {threads} threads: {reason}")]
    Threads {
        /// How many were asked for.
        threads: usize,
        /// The operating system's reason.
        reason: String,
    },
    /// The discrete network's equilibrium solver failed at a load step of a contracting cell.
    #[error(
        "network cell solve failed at load step {step} (contraction {contraction}): {reason}; largest free force / largest tension = {residual:.3e}"
    )]
    NetworkCellSolve {
        /// The load step (1-based).
        step: usize,
        /// The cell contraction `uc/Rc` being sought.
        contraction: f64,
        /// The relative residual when it stopped.
        residual: f64,
        /// Why it stopped.
        reason: String,
    },
    /// The discrete network's equilibrium solver failed at a load step.
    #[error(
        "network solve failed at load step {step} (stretch {stretch}): {reason}; largest free force / largest tension = {residual:.3e}"
    )]
    NetworkSolve {
        /// The load step (1-based; 0 is the reference state).
        step: usize,
        /// The grip stretch being sought.
        stretch: f64,
        /// The relative residual when it stopped.
        residual: f64,
        /// Why it stopped.
        reason: String,
    },
}

/// `Ok(x)` for a number that is not NaN, [`FiberError::NotANumber`] naming `at` otherwise.
///
/// # Errors
/// As described.
pub fn not_nan(x: f64, at: &'static str) -> Result<f64, FiberError> {
    if x.is_nan() {
        Err(FiberError::NotANumber { at })
    } else {
        Ok(x)
    }
}

/// A number as `%.6g` would print it, for the reasons inside errors (a load of `1e300` is not a
/// 301-digit decimal). The same rule as the command line's messages.
pub(crate) fn g6(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    let trim = |t: &str| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t.to_string()
        }
    };
    if (-4..6).contains(&e) {
        let decimals = (5 - e).max(0) as usize;
        trim(&format!("{x:.decimals$}"))
    } else {
        let t = format!("{x:.5e}");
        let (m, ex) = t.split_once('e').unwrap_or((&t, "0"));
        format!("{}e{ex}", trim(m))
    }
}
