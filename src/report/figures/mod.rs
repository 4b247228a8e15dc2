//! The figures of the paper's sections 3 (uniaxial stretch) and 4 (contracting cell), and of the
//! three-dimensional model, one SVG file per panel (`fibernet figures`).
//!
//! Files are named after the figure's `\label` and the panel: `fig-poisson-a.svg` is panel (a) of
//! `fig:poisson`, `fig-constitutive.svg` the single-panel `fig:constitutive`. The parameter sets
//! are the captions' (`uc/Rc = 0.3`, `eps* = 0.3`, `eta = 0.05` where a caption fixes them); the
//! varied ones are [`ETAS`], [`EPS_STARS`] and [`CONTRACTIONS`]. The material-linear reference
//! (`eta = 1`, `eps* = inf`) is the dashed black curve; in the uniaxial panels its stretch is
//! rescaled by `eps* = 0.3`, as the paper does. Stresses use the printed (virial) kernel; the
//! panels whose name ends in `-unit` redraw the cell panels behind the paper's quoted
//! cell-boundary values with the unit kernel (docs/MODEL.md §3) and mark those values.
//!
//! Every panel has a title (what it shows) and a caption under it (the law, the load, the kernel
//! where the result depends on it); sub- and superscripts are drawn as SVG `tspan`s.
//!
//! Beside the paper's 34 panels ([`render_all`]), [`render_3d`] writes 14 panels of the
//! three-dimensional model (docs/MODEL.md §10–12): the far-field exponent `n3(eta)` beside the
//! sheet's `n(eta)` and the spherical cell's profiles (`fig-sphere-exponent.svg`,
//! `fig-sphere-cell-*.svg`, [`render_sphere`]); 3D uniaxial stretch (`nu`, `S3`, `rho`, `fb`
//! against the reduced stretch, `fig-sphere-uniaxial-*.svg`), stretch thinning beside free sides
//! (`fig-sphere-held-nu.svg`) and saenopy's collagen law in simple shear and extension, 3D and
//! 2D, with the normal stresses of shear (`fig-saenopy-shear.svg`, `fig-saenopy-shear-normal.svg`,
//! `fig-saenopy-extension.svg`) ([`render_threed`]).
//! `fibernet figures --out DIR` writes both groups, the paper's first; `--set paper` or
//! `--set 3d` writes one.
//!
//! ```no_run
//! use std::path::Path;
//! let written = fibernet::report::figures::render_all(Path::new("docs/figures"))?;
//! assert_eq!(written.len(), 34);
//! let three_d = fibernet::report::figures::render_3d(Path::new("docs/figures"))?;
//! assert_eq!(three_d.len(), 14);
//! # Ok::<(), fibernet::report::figures::FigureError>(())
//! ```

mod cell;
pub mod network;
mod plot;
mod sphere;
mod threed;
mod uniaxial;

use crate::FiberError;
use std::path::Path;
use thiserror::Error;

pub use cell::render_cell;
pub use sphere::render_sphere;
pub use threed::render_threed;
pub use uniaxial::render_uniaxial;

/// Buckling ratios of the panels that vary `eta` (with `eps* = 0.3`).
pub const ETAS: [f64; 6] = [0.01, 0.05, 0.1, 0.2, 0.5, 1.0];
/// Limiting strains of the panels that vary `eps*` (with `eta = 0.05`).
pub const EPS_STARS: [f64; 4] = [0.2, 0.3, 0.5, 1.0];
/// Cell contractions `uc/Rc` of fig:cell_fields (f) (with `eta = 0.05`, `eps* = 0.3`).
pub const CONTRACTIONS: [f64; 4] = [0.1, 0.2, 0.3, 0.4];

/// Why a figure could not be made.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum FigureError {
    /// A model computation behind a figure failed.
    #[error(transparent)]
    Model(#[from] FiberError),
    /// Creating the output folder or writing a file failed.
    #[error("cannot write a figure: {0}")]
    Io(#[from] std::io::Error),
    /// plotters could not lay out or draw a panel.
    #[error("cannot draw a figure: {0}")]
    Plot(String),
}

/// What was written for one panel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Manifest {
    /// File name inside the output folder, e.g. `fig-poisson-a.svg`.
    pub file: String,
    /// What the panel shows, printed above it (plain text: sub- and superscripts written
    /// inline, e.g. `E0zz` for the drawn `E⁰_zz`).
    pub title: String,
    /// The parameters the panel is drawn for (law, load, kernel), printed under the title
    /// (plain text, as `title`).
    pub caption: String,
    /// Number of curves drawn (each one `<polyline class="curve">` in the file).
    pub series: usize,
    /// Number of curves with a legend entry (each with one `<polyline class="legend-sample">`).
    pub legend_entries: usize,
    /// Number of marked points (each one `<circle>` without a class; all of them share one
    /// legend entry, whose sample is one more `<circle>`).
    pub marks: usize,
    /// Number of data points drawn (each one element of `class="point"`: a `<circle>` or a
    /// closed `<polyline>` triangle; its error bar, if visible, `<polyline class="errorbar">`).
    pub points: usize,
    /// Number of point series with a legend entry (each one element of `class="point-sample"`).
    pub point_entries: usize,
}

/// Render every panel of the paper's sections 3 and 4 into `dir` (created if missing).
///
/// Returns one [`Manifest`] per file written, in the paper's order: fig:constitutive, fig:P,
/// fig:results_k, fig:poisson, fig:geometrical, fig:stiffness, then fig:cell_fields,
/// fig:cell_fixed, fig:cell_order, fig:cell_modulus.
///
/// # Errors
/// [`FigureError::Io`] if the folder or a file cannot be written; [`FigureError::Model`] if a solve
/// behind a figure fails; [`FigureError::Plot`] if plotters fails.
pub fn render_all(dir: &Path) -> Result<Vec<Manifest>, FigureError> {
    let mut out = render_uniaxial(dir)?;
    out.extend(render_cell(dir)?);
    Ok(out)
}

/// The groups of panels [`render_set`] writes (`fibernet figures --set`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FigureSet {
    /// The paper's panels and the network diagnostics, then the three-dimensional ones.
    #[default]
    All,
    /// The paper's sections 3 and 4 ([`render_all`], 34 panels with the network simulation
    /// points) and the network diagnostics figure ([`network::render_network`], 3 panels).
    Paper,
    /// The three-dimensional model ([`render_3d`], 14 panels).
    ThreeD,
}

/// Render the panels of `set` into `dir` (created if missing), in the order of [`FigureSet`]'s
/// description: what `fibernet figures --set` writes.
///
/// # Errors
/// As [`render_all`].
pub fn render_set(dir: &Path, set: FigureSet) -> Result<Vec<Manifest>, FigureError> {
    let mut out = Vec::new();
    if set != FigureSet::ThreeD {
        out.extend(render_all(dir)?);
        out.extend(network::render_network(dir)?);
    }
    if set != FigureSet::Paper {
        out.extend(render_3d(dir)?);
    }
    Ok(out)
}

/// Render every three-dimensional panel (not in the paper) into `dir` (created if missing).
///
/// Returns one [`Manifest`] per file, in this order: the spherical cell ([`render_sphere`]:
/// `fig-sphere-exponent.svg`, `fig-sphere-cell-{u,k,s3,rho,fb,exponent}.svg`), then 3D uniaxial
/// stretch, stretch thinning and saenopy's law in shear and extension ([`render_threed`]:
/// `fig-sphere-uniaxial-{nu,s3,rho,fb}.svg`, `fig-sphere-held-nu.svg`, `fig-saenopy-shear.svg`,
/// `fig-saenopy-shear-normal.svg`, `fig-saenopy-extension.svg`).
///
/// # Errors
/// As [`render_all`].
pub fn render_3d(dir: &Path) -> Result<Vec<Manifest>, FigureError> {
    let mut out = render_sphere(dir)?;
    out.extend(render_threed(dir)?);
    Ok(out)
}

/// Render a batch of panels into `dir`.
fn write_all(dir: &Path, plots: &[plot::Plot]) -> Result<Vec<Manifest>, FigureError> {
    std::fs::create_dir_all(dir)?;
    plots
        .iter()
        .map(|p| {
            let (svg, m) = plot::render(p)?;
            std::fs::write(dir.join(&m.file), svg)?;
            Ok(m)
        })
        .collect()
}

/// Legend label of a buckling ratio.
fn eta_label(eta: f64) -> String {
    format!("η = {eta}")
}

/// Legend label of a limiting strain.
fn eps_label(eps: f64) -> String {
    format!("ε* = {eps}")
}

/// Legend label of the material-linear reference.
const LINEAR_LABEL: &str = "linear (η = 1, ε* = ∞)";

/// The kernel as the captions name it.
fn kernel_name(kernel: crate::Kernel) -> &'static str {
    match kernel {
        crate::Kernel::Virial => "virial kernel T m m/|m|",
        crate::Kernel::Unit => "unit kernel T m m/|m|^{2}",
    }
}
