//! Documented derivations (`fibernet derive TOPIC`): every closed form and asymptotic law of the
//! toolkit written out as a careful appendix would, in Markdown with LaTeX, with the numbers
//! evaluated at one law (the command line) or at several (the committed documents, one per topic,
//! the parameter sets as the columns of its tables), and a closing **Cross-check** in which every
//! closed form meets an independent numerical value within a stated tolerance.
//!
//! Each topic is a template, `templates/<topic>.md`, whose named placeholders (`{nu_c}`) are filled
//! with values the library computes (the topic's module calls the library function that computes a
//! number; it does not recompute it), printed at a fixed number of significant digits. A law
//! outside what a topic covers is refused with a one-line [`FiberError`] that says why.
//!
//! Sources: `docs/NUMERICS.md`, `docs/MODEL.md` and the paper's equation labels (`eq:nu0_transcendental`
//! and so on). [`topics`] lists the topics, [`derive()`] renders one at one law,
//! [`derive_checked`] also returns its checks, [`write_all`] writes the documents committed under
//! `docs/derivations/` (see [`paper_sets`]).
//!
//! ```
//! use fibernet::{Kernel, PaperLaw, report::derive::{derive, derive_checked}};
//! let law = PaperLaw::new(0.05, 0.3).unwrap();
//! let md = derive("small-strain", &law, Kernel::Virial).unwrap();
//! assert!(md.contains("eq:nu0_transcendental") && md.contains("Cross-check"));
//! assert!(derive_checked("small-strain", &law, Kernel::Virial).unwrap().passes());
//! assert!(derive("no-such-topic", &PaperLaw::material_linear(), Kernel::Virial).is_err());
//! ```

mod cell_ode;
mod crossover;
mod density;
mod doc;
mod e0_zz;
mod energy;
mod eta_laws;
mod far_field;
mod kernels;
mod linear_moduli;
mod lock;
mod near_lock;
mod orientation;
mod series;
mod small_strain;
mod sphere_cell;
mod sphere_small_strain;

use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use doc::{Values, check_table, eps_tex, kernel_name, num, tex_num};
use std::path::{Path, PathBuf};

pub use doc::Check;

/// One derivation topic: its name (the CLI's `fibernet derive NAME`) and a one-line title.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TopicInfo {
    /// Name, as given to [`derive()`] and `fibernet derive`.
    pub name: &'static str,
    /// One-line title.
    pub title: &'static str,
}

/// What a topic computes at one law: the values of its template's placeholders and its checks.
pub(crate) struct Eval {
    pub(crate) values: Values,
    pub(crate) checks: Vec<Check>,
}

type Evaluate = fn(&PaperLaw, Kernel) -> Result<Eval, FiberError>;

struct Topic {
    info: TopicInfo,
    template: &'static str,
    evaluate: Evaluate,
}

macro_rules! topic {
    ($name:literal, $title:literal, $module:ident) => {
        Topic {
            info: TopicInfo {
                name: $name,
                title: $title,
            },
            template: include_str!(concat!("templates/", $name, ".md")),
            evaluate: $module::evaluate,
        }
    };
}

const TOPICS: [Topic; 16] = [
    topic!(
        "orientation",
        "Deformed orientation density P(at) and the nematic tensor Q, order S (eq:Palpha, eq:Q2D, eq:S2D)",
        orientation
    ),
    topic!(
        "density",
        "Density ratio rho/rho0 and its relation to S (eq:densityratio, eq:Srho, eq:rho_small)",
        density
    ),
    topic!(
        "crossover",
        "Crossover angle a0 and buckled fraction fb (eq:astar, eq:buckledfrac), tan^2 a0 = E1/(-E2)",
        crossover
    ),
    topic!(
        "small-strain",
        "Small-strain Poisson ratio nu_c: A, B, cone-split moduli (eq:A, eq:B, eq:nu0_transcendental)",
        small_strain
    ),
    topic!(
        "e0-zz",
        "Small-strain modulus E0_zz(eta) in closed form",
        e0_zz
    ),
    topic!(
        "linear-moduli",
        "Material-linear constants (eq:Ctensor, eq:lame, eq:nu0lin, eq:E0lin)",
        linear_moduli
    ),
    topic!(
        "energy",
        "The virial stress as the derivative of the energy, Sigma_11 = (dW/dl1)/l2 (eq:Sxx)",
        energy
    ),
    topic!(
        "kernels",
        "The virial and unit stress kernels, and why the paper's quoted cell values need the unit one",
        kernels
    ),
    topic!(
        "lock",
        "Limits at the lock: nu -> 1/eps*, fb -> 1 - (2/pi) arccos(1/(1+eps*)) (eq:nuinf)",
        lock
    ),
    topic!(
        "far-field",
        "Far field of the cell: exponent n, decay laws, invariant-curve curvature h (eq:ff_beta)",
        far_field
    ),
    topic!(
        "cell-ode",
        "The cell ODE (eq:cell_ode), the tangent moduli and the far-field plateau of C_rr - C_pp",
        cell_ode
    ),
    topic!(
        "eta-laws",
        "Laws of nu_c, E0_zz and n as eta -> 0 and eta -> 1",
        eta_laws
    ),
    topic!(
        "near-lock",
        "Near-lock law ln lx = -C delta^(-1/2) + D",
        near_lock
    ),
    topic!(
        "series",
        "Small-stretch Taylor series of nu, lx, rho, E_zz to order 6",
        series
    ),
    topic!(
        "sphere-cell",
        "The spherical cell: its ODE, the far-field septic for n3(eta), decay and eta laws",
        sphere_cell
    ),
    topic!(
        "sphere-small-strain",
        "Three dimensions: the crossover cone's quintic, nu_c, E0_zz, the material-linear limit, eta laws",
        sphere_small_strain
    ),
];

/// The message of the error for an unknown topic (it lists the topics).
const UNKNOWN_TOPIC: &str = "unknown derivation topic; the topics are orientation, density, \
     crossover, small-strain, e0-zz, linear-moduli, energy, kernels, lock, far-field, cell-ode, eta-laws, near-lock, series, sphere-cell, sphere-small-strain";

/// The derivation topics, in the order of the documentation index.
///
/// ```
/// let names: Vec<&str> = fibernet::report::derive::topics().map(|t| t.name).collect();
/// assert!(names.contains(&"far-field"));
/// ```
pub fn topics() -> impl Iterator<Item = TopicInfo> {
    TOPICS.iter().map(|t| t.info)
}

fn find(topic: &str) -> Result<&'static Topic, FiberError> {
    TOPICS
        .iter()
        .find(|t| t.info.name == topic)
        .ok_or(FiberError::Unsupported {
            what: UNKNOWN_TOPIC,
        })
}

/// A rendered derivation: its Markdown and the cross-checks it prints (of every law evaluated).
#[derive(Debug, Clone)]
pub struct Derivation {
    /// The Markdown document.
    pub text: String,
    /// The cross-checks, in the order printed.
    pub checks: Vec<Check>,
}

impl Derivation {
    /// Whether every cross-check passes.
    pub fn passes(&self) -> bool {
        self.checks.iter().all(Check::passes)
    }
}

/// Render the derivation `topic` (one of [`topics`]) at `law` and `kernel` as a Markdown
/// document with LaTeX, ending with its **Cross-check** table.
///
/// # Errors
/// [`FiberError::Unsupported`] for an unknown topic (the message lists the topics) or a law the
/// topic does not cover (the message says why: the lock limits need a finite `eps*`, ...); an
/// error of a solver the cross-check needs is passed on.
pub fn derive(topic: &str, law: &PaperLaw, kernel: Kernel) -> Result<String, FiberError> {
    derive_checked(topic, law, kernel).map(|d| d.text)
}

/// [`derive()`], with the cross-checks as values (so that a caller can assert that they pass).
///
/// # Errors
/// As [`derive()`].
pub fn derive_checked(
    topic: &str,
    law: &PaperLaw,
    kernel: Kernel,
) -> Result<Derivation, FiberError> {
    let t = find(topic)?;
    let law = doc::opaque(*law);
    let kernel = doc::opaque(kernel);
    let eval = (t.evaluate)(&law, kernel)?;
    let head = format!(
        "> Evaluated at $\\eta = {}$, $\\varepsilon^\\ast = {}$, kernel: {}. Generated by \
         `fibernet derive {}` (`fibernet::report::derive::derive`).",
        tex_num(law.eta()),
        eps_tex(&law),
        kernel_name(kernel),
        t.info.name
    );
    let column = format!(
        "$\\eta = {}$, $\\varepsilon^\\ast = {}$",
        tex_num(law.eta()),
        eps_tex(&law)
    );
    render(t, &head, &[("", column, eval)])
}

/// The symbols every topic shares, defined once at the head of each document (`docs/MODEL.md`
/// §1 to §4 state the model in the same notation).
const NOTATION: &str = r"**Notation** (every topic; `docs/MODEL.md` §1–§4). A fiber at the reference angle $\alpha$ from
axis 1 has the direction $\hat n = (\cos\alpha, \sin\alpha)$; the deformation $F = \mathrm{diag}(\lambda_1, \lambda_2)$
maps it to $m = F\hat n = (\lambda_1\cos\alpha, \lambda_2\sin\alpha)$, with the fiber strain $e = \lvert m\rvert - 1$ and
the tension $T(e)$ in units of the fiber stiffness $c_0$ (eq:cell_T: $\eta e$ buckled, $e/(1 - e/\varepsilon^\ast)^2$
taut). Principal strains $\varepsilon_i = \lambda_i - 1$ ($\varepsilon_{11}, \varepsilon_{22}$ at small strain,
$\varepsilon_r, \varepsilon_\phi$ for the cell), $E_i = \lambda_i^2 - 1$, $J = \lambda_1\lambda_2$. Stresses are in units of
$\rho_0 c_0$ ($\rho_0$ the fiber length per reference area):
$\Sigma_{ij} = \frac{1}{J}\frac{2}{\pi}\int_0^{\pi/2} T(e)\,m_im_j\,\lvert m\rvert^{-p}\,d\alpha$, with the kernel exponent
$p = 1$ (virial kernel) or $p = 2$ (unit kernel), i.e. $\Sigma_{11} = \frac{2}{\pi}\frac{\lambda_1}{\lambda_2}I_{11}$,
$\Sigma_{22} = \frac{2}{\pi}\frac{\lambda_2}{\lambda_1}I_{22}$ with the reduced integrals
$I_{11}, I_{22} = \int_0^{\pi/2} T(e)\,\{\cos^2\alpha, \sin^2\alpha\}\,\lvert m\rvert^{-p}\,d\alpha$. The crossover angle
$\alpha_0$ has $\lvert m(\alpha_0)\rvert = 1$ (taut for $\alpha < \alpha_0$; in the small-strain topics $\alpha_0$ is its
small-stretch limit $\operatorname{arccot}\sqrt{\nu_c}$, written $\alpha_{0c}$ where both appear, and in the far-field topics
$\arctan\sqrt n$); $f_b = 1 - 2\alpha_0/\pi$ is the buckled fraction,
$k = \lambda_1/\lambda_2$ the anisotropy, $S = (k-1)/(k+1)$ the nematic order, $\rho/\rho_0 = 1/J$ the density
ratio. In uniaxial stretch axis 1 is $z$: $\lambda_z = \lambda_1$, $\lambda_x = \lambda_2$, the Poisson ratio
$\nu = (1 - \lambda_x)/(\lambda_z - 1)$, the secant modulus $E_{zz} = \Sigma_{zz}/(\lambda_z - 1)$, their small-stretch
limits $\nu_c$ and $E^0_{zz}$, and the reduced stretch $X = (\lambda_z - 1)/\varepsilon^\ast$.

";

/// Render `t` from the evaluations of one or more laws (`(set name, column head, evaluation)`).
fn render(t: &Topic, head: &str, evals: &[(&str, String, Eval)]) -> Result<Derivation, FiberError> {
    let mut laws = Vec::new();
    let mut checks = Vec::new();
    for (_, column, e) in evals {
        let mut v = e.values.clone();
        v.text("set", column.clone()).text("sep", "---");
        laws.push(v);
        checks.extend(e.checks.iter().cloned());
    }
    let sets: Vec<(&str, &[Check])> = evals
        .iter()
        .map(|(name, _, e)| (*name, e.checks.as_slice()))
        .collect();
    let table = check_table(&sets);
    for v in &mut laws {
        v.text("checks", table.clone());
    }
    let body = doc::fill(t.template, &laws)?;
    let mut text = format!(
        "# `{}`: {}\n\n{head}\n> Numbers are printed at {} significant digits; a \
         difference is *numerics minus closed form*, relative where the tolerance is, and shown as \
         a bound where it is at the level of rounding.\n\n",
        t.info.name,
        t.info.title,
        doc::DIGITS
    );
    text.push_str(NOTATION);
    text.push_str(body.trim_end());
    text.push('\n');
    Ok(Derivation { text, checks })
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

/// The file name of the committed document of one topic, `<topic>.md`.
pub fn file_name(topic: &str) -> String {
    format!("{topic}.md")
}

/// Render `topic` at every law of `sets` (virial kernel) as one document whose tables have a
/// column per set; a set the topic refuses is named with its reason instead.
///
/// # Errors
/// An unknown topic, a template defect, or a topic that refuses every set.
pub fn derive_sets(topic: &str, sets: &[(&str, PaperLaw)]) -> Result<Derivation, FiberError> {
    let t = find(topic)?;
    let mut evals = Vec::new();
    let mut refused = Vec::new();
    let mut last_err = None;
    for (name, law) in sets {
        let law = doc::opaque(*law);
        match (t.evaluate)(&law, doc::opaque(Kernel::Virial)) {
            Ok(e) => evals.push((*name, format!("`{name}`"), e)),
            Err(e) => {
                refused.push(format!("`{name}` ({e})"));
                last_err = Some(e);
            }
        }
    }
    if evals.is_empty() {
        return Err(last_err.unwrap_or(FiberError::Unsupported {
            what: "no parameter sets",
        }));
    }
    let mut head = format!(
        "> Evaluated at the parameter sets {} (kernel: {}); see [the index](README.md). Generated \
         by `fibernet::report::derive::write_all`; `fibernet derive {}` gives the same document at \
         any one law.",
        evals
            .iter()
            .map(|(n, _, _)| {
                let law = sets
                    .iter()
                    .find(|(m, _)| m == n)
                    .map(|(_, l)| *l)
                    .expect("a set");
                format!(
                    "`{n}` ($\\eta = {}$, $\\varepsilon^\\ast = {}$)",
                    tex_num(law.eta()),
                    eps_tex(&law)
                )
            })
            .collect::<Vec<_>>()
            .join(", "),
        kernel_name(Kernel::Virial),
        t.info.name
    );
    if !refused.is_empty() {
        head.push_str(&format!("\n> Not evaluated: {}.", refused.join("; ")));
    }
    render(t, &head, &evals)
}

/// Write every topic at the laws of `sets` into `dir` as `<topic>.md` (one document per topic,
/// the sets as table columns), and an index `README.md`; returns the paths written (the index
/// last). `docs/derivations/` holds the output for [`paper_sets`]; `tests/derivations.rs` checks
/// that it is what the code produces.
///
/// # Errors
/// I/O errors of creating `dir` or writing a file; a derivation error is returned as
/// [`std::io::ErrorKind::Other`].
pub fn write_all(dir: &Path, sets: &[(&str, PaperLaw)]) -> std::io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    for t in topics() {
        let d = derive_sets(t.name, sets).map_err(std::io::Error::other)?;
        let path = dir.join(file_name(t.name));
        std::fs::write(&path, d.text)?;
        written.push(path);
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
        "Every closed form and asymptotic law of `fibernet`, derived step by step, evaluated at \
         the parameter sets below (one column per set in each document's tables), and \
         cross-checked against the numerical solvers within stated tolerances. The documents are \
         generated by `fibernet::report::derive::write_all` from the templates in \
         `src/report/derive/templates/` (the same text as `fibernet derive TOPIC` at one law); do \
         not edit them by hand. `tests/derivations.rs` fails when they differ from what the code \
         produces; regenerate them with\n\n",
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
            num(law.eta()),
            num(law.eps_star())
        ));
    }
    s.push_str("\n## Topics\n\n| topic | title |\n|---|---|\n");
    for t in topics() {
        s.push_str(&format!(
            "| [`{}`]({}) | {} |\n",
            t.name,
            file_name(t.name),
            t.title
        ));
    }
    s
}
