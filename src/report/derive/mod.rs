//! Documented derivations (`fibernet derive TOPIC`): every closed form and asymptotic law of the
//! toolkit written out as a careful appendix would, in Markdown with LaTeX, with the numbers
//! evaluated at a given law and a closing **Cross-check** against the numerical solvers.
//!
//! Each document has a title, the statement, the assumptions, the steps of the derivation (each an
//! equation with a sentence), a table of the numbers at the law (all the digits of an `f64`,
//! printed so that they parse back to the same double), and the cross-check: the closed form or
//! asymptotic value against the numerics, with the difference and the size it is expected to have.
//! The text is written by hand (one file per topic); only the numbers are filled in.
//!
//! Sources: `docs/NUMERICS.md`, `docs/MODEL.md` and the paper's equation labels (`eq:nu0_transcendental`
//! and so on). [`topics`] lists the topics, [`derive()`] renders one, [`write_all`] writes the set
//! committed under `docs/derivations/` (see [`paper_sets`]).
//!
//! ```
//! use fibernet::{Kernel, PaperLaw, report::derive::derive};
//! let md = derive("small-strain", &PaperLaw::new(0.05, 0.3).unwrap(), Kernel::Virial).unwrap();
//! assert!(md.contains("eq:nu0_transcendental") && md.contains("Cross-check"));
//! assert!(derive("no-such-topic", &PaperLaw::material_linear(), Kernel::Virial).is_err());
//! ```

mod crossover;
mod density;
mod doc;
mod e0_zz;
mod eta_laws;
mod far_field;
mod linear_moduli;
mod lock;
mod near_lock;
mod orientation;
mod series;
mod small_strain;

use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use std::path::{Path, PathBuf};

/// One derivation topic: its name (the CLI's `fibernet derive NAME`) and a one-line title.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TopicInfo {
    /// Name, as given to [`derive()`] and `fibernet derive`.
    pub name: &'static str,
    /// One-line title.
    pub title: &'static str,
}

const TOPICS: [TopicInfo; 11] = [
    TopicInfo {
        name: "orientation",
        title: "Deformed orientation density P(at) and the nematic tensor Q, order S (eq:Palpha, eq:Q2D, eq:S2D)",
    },
    TopicInfo {
        name: "density",
        title: "Density ratio rho/rho0 and its relation to S (eq:densityratio, eq:Srho, eq:rho_small)",
    },
    TopicInfo {
        name: "crossover",
        title: "Crossover angle a0 and buckled fraction fb (eq:astar, eq:buckledfrac), tan^2 a0 = E1/(-E2)",
    },
    TopicInfo {
        name: "small-strain",
        title: "Small-strain Poisson ratio nu_c: A, B, cone-split moduli (eq:A, eq:B, eq:nu0_transcendental)",
    },
    TopicInfo {
        name: "e0-zz",
        title: "Small-strain modulus E0_zz(eta) in closed form",
    },
    TopicInfo {
        name: "linear-moduli",
        title: "Material-linear constants (eq:Ctensor, eq:lame, eq:nu0lin, eq:E0lin)",
    },
    TopicInfo {
        name: "lock",
        title: "Limits at the lock: nu -> 1/eps*, fb -> 1 - (2/pi) arccos(1/(1+eps*)) (eq:nuinf)",
    },
    TopicInfo {
        name: "far-field",
        title: "Far field of the cell: exponent n, decay laws, invariant-curve curvature h (eq:ff_beta)",
    },
    TopicInfo {
        name: "eta-laws",
        title: "Laws of nu_c, E0_zz and n as eta -> 0 and eta -> 1",
    },
    TopicInfo {
        name: "near-lock",
        title: "Near-lock law ln lx = -C delta^(-1/2) + D",
    },
    TopicInfo {
        name: "series",
        title: "Small-stretch Taylor series of nu, lx, rho, E_zz to order 6",
    },
];

/// The message of the error for an unknown topic (it lists the topics).
const UNKNOWN_TOPIC: &str = "unknown derivation topic; the topics are orientation, density, \
     crossover, small-strain, e0-zz, linear-moduli, lock, far-field, eta-laws, near-lock, series";

/// The derivation topics, in the order of the documentation index.
///
/// ```
/// let names: Vec<&str> = fibernet::report::derive::topics().iter().map(|t| t.name).collect();
/// assert_eq!(names.len(), 11);
/// assert!(names.contains(&"far-field"));
/// ```
pub fn topics() -> &'static [TopicInfo] {
    &TOPICS
}

/// Render the derivation `topic` (one of [`topics`]) as a Markdown document with LaTeX, with the
/// numbers evaluated at `law` and `kernel` and a closing **Cross-check** section.
///
/// Combinations a derivation does not cover (the near-lock law with `eps* = inf` or with the unit
/// kernel, the lock limits without a lock) give a short document that says so and why; that is
/// not an error. A numerical solve that fails inside a cross-check is reported in the document.
///
/// # Errors
/// [`FiberError::Unsupported`] for an unknown topic (the message lists the topics); errors of the
/// closed forms are passed on (they do not occur for a valid [`PaperLaw`]).
pub fn derive(topic: &str, law: &PaperLaw, kernel: Kernel) -> Result<String, FiberError> {
    let info = TOPICS
        .iter()
        .find(|t| t.name == topic)
        .ok_or(FiberError::Unsupported {
            what: UNKNOWN_TOPIC,
        })?;
    // Opaque to the optimizer, so that debug and release builds print the same digits.
    let law = &doc::opaque(*law);
    let kernel = doc::opaque(kernel);
    let mut d = doc::Doc::new(info, law, kernel);
    match topic {
        "orientation" => orientation::render(&mut d, law, kernel)?,
        "density" => density::render(&mut d, law, kernel)?,
        "crossover" => crossover::render(&mut d, law, kernel)?,
        "small-strain" => small_strain::render(&mut d, law, kernel)?,
        "e0-zz" => e0_zz::render(&mut d, law, kernel)?,
        "linear-moduli" => linear_moduli::render(&mut d, law, kernel)?,
        "lock" => lock::render(&mut d, law, kernel)?,
        "far-field" => far_field::render(&mut d, law, kernel)?,
        "eta-laws" => eta_laws::render(&mut d, law, kernel)?,
        "near-lock" => near_lock::render(&mut d, law, kernel)?,
        "series" => series::render(&mut d, law, kernel)?,
        _ => unreachable!("every listed topic has a renderer"),
    }
    Ok(d.finish())
}

/// The parameter sets of the committed documents: `paper` (`eta = 0.05, eps* = 0.3`, the paper's
/// main case), `linear` (the material-linear reference `eta = 1, eps* = inf`) and `eta1`
/// (`eta = 1, eps* = 0.3`).
pub fn paper_sets() -> Vec<(&'static str, PaperLaw)> {
    vec![
        (
            "paper",
            PaperLaw::new(0.05, 0.3).expect("the paper's law is valid"),
        ),
        ("linear", PaperLaw::material_linear()),
        ("eta1", PaperLaw::new(1.0, 0.3).expect("eta = 1 is valid")),
    ]
}

/// The file name of one document, `<topic>--<set>.md`.
pub fn file_name(topic: &str, set: &str) -> String {
    format!("{topic}--{set}.md")
}

/// Write every topic for every named law of `sets` (virial kernel) into `dir` as
/// `<topic>--<set>.md`, and an index `README.md`; returns the paths written (the index last).
/// `docs/derivations/` holds the output for [`paper_sets`]; `tests/derivations.rs` checks that it
/// is what the code produces.
///
/// # Errors
/// I/O errors of creating `dir` or writing a file; a derivation error is returned as
/// [`std::io::ErrorKind::Other`].
pub fn write_all(dir: &Path, sets: &[(&str, PaperLaw)]) -> std::io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    for (set, law) in sets {
        for t in topics() {
            let text = derive(t.name, law, Kernel::Virial).map_err(std::io::Error::other)?;
            let path = dir.join(file_name(t.name, set));
            std::fs::write(&path, text)?;
            written.push(path);
        }
    }
    let path = dir.join("README.md");
    std::fs::write(&path, index(sets))?;
    written.push(path);
    Ok(written)
}

/// The index page of a set of documents.
fn index(sets: &[(&str, PaperLaw)]) -> String {
    let mut s = String::new();
    s.push_str("# Derivations\n\n");
    s.push_str(
        "Every closed form and asymptotic law of `fibernet`, derived step by step, evaluated at a \
         parameter set, and cross-checked against the numerical solvers. The documents are \
         generated by `fibernet::report::derive::write_all` (the same text as `fibernet derive TOPIC`) \
         with the virial kernel; do not edit them by hand. `tests/derivations.rs` fails when they \
         differ from what the code produces; regenerate them with\n\n",
    );
    s.push_str("```\nFIBERNET_REGENERATE=1 cargo test --release --test derivations\n```\n\n");
    s.push_str(
        "Sources: `docs/NUMERICS.md`, `docs/MODEL.md`, and the paper (equation labels such as \
         `eq:nu0_transcendental`).\n\n",
    );
    s.push_str(
        "## Parameter sets\n\n| set | $\\eta$ | $\\varepsilon^\\ast$ | |\n|---|---|---|---|\n",
    );
    for (set, law) in sets {
        let what = match (law.eta() == 1.0, law.eps_star().is_finite()) {
            (true, false) => "material-linear reference",
            (true, true) => "no buckling asymmetry, with stiffening",
            (false, true) => "buckling and stiffening",
            (false, false) => "bilinear (buckling, no stiffening)",
        };
        s.push_str(&format!(
            "| `{set}` | `{}` | `{}` | {what} |\n",
            doc::num(law.eta()),
            doc::num(law.eps_star())
        ));
    }
    s.push_str("\n## Topics\n\n| topic | title |");
    for (set, _) in sets {
        s.push_str(&format!(" `{set}` |"));
    }
    s.push_str("\n|---|---|");
    for _ in sets {
        s.push_str("---|");
    }
    s.push('\n');
    for t in topics() {
        s.push_str(&format!("| `{}` | {} |", t.name, t.title));
        for (set, _) in sets {
            let f = file_name(t.name, set);
            s.push_str(&format!(" [{set}]({f}) |"));
        }
        s.push('\n');
    }
    s
}
