//! Documents made from the library's own values: derivations with their cross-checks
//! ([`derive`](mod@derive)) and the paper's figures ([`figures`], feature `figures`).

pub mod derive;
#[cfg(feature = "figures")]
pub mod figures;
