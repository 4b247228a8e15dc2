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
    /// A root finder or shooting method failed; the message says why.
    #[error("no convergence in {solver}: {reason}")]
    NoConvergence {
        /// Which solver.
        solver: &'static str,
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
