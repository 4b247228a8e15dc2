//! Figures of the three-dimensional model (issue 12, docs/MODEL.md §10, §12): traction-free
//! uniaxial stretch of a network with its fiber directions on the sphere (`nu`, `S3`, `rho`, `fb`
//! against the reduced stretch, for the [`ETAS`] at `eps* = 0.3` and the material-linear
//! reference), stretch thinning (one lateral direction held) beside free uniaxial stretch, and the
//! shear and extension stress-strain curves of saenopy's semi-affine fiber law at the collagen
//! parameters of saenopy's documentation. Written by [`render_threed`].

use super::plot::{Axis, Curve, Ink, Legend, Marker, Marks, Plot, Points, Stroke};
use super::{ETAS, FigureError, LINEAR_LABEL, Manifest, eta_label, kernel_name, write_all};
use crate::kernel::general::{Dim, Rheometer, RheometerPoint, rheometer};
use crate::problems::uniaxial::UniaxialPoint;
use crate::problems::uniaxial_sphere::{held_collapse, sweep_held_sphere, sweep_uniaxial_sphere};
use crate::{Kernel, PaperLaw, SaenopyLaw};
use std::path::Path;

/// `eps*` of the uniaxial panels, and the stretch scale of the material-linear reference.
const EPS: f64 = 0.3;
/// Points per uniaxial sweep (denser near both ends of `(0, 1)`).
const SWEEP: usize = 120;
/// The kernel of every solve (saenopy's stress is the derivative of its energy: the virial one).
const KERNEL: Kernel = Kernel::Virial;
const X_LABEL: &str = "(λ_{z} − 1)/ε*";
/// The buckling ratios of the stretch-thinning panel.
const HELD_ETAS: [f64; 3] = [0.05, 0.2, 0.5];

/// saenopy's collagen parameters, `SemiAffineFiberMaterial(1645, 0.0008, 0.0075, 0.033)`: the
/// material of the relaxation and regularization examples of saenopy's documentation
/// (`docs/relaxation.py`, `docs/regularization.py` of rgerum/saenopy), the 1.2 mg/ml collagen gel of
/// Steinwachs et al. (Nat. Methods 2016), named `collagen12` in jointforces' `materials.py`.
pub(crate) const SAENOPY_COLLAGEN: (f64, f64, f64, f64) = (1645.0, 0.0008, 0.0075, 0.033);
/// The parameters as the captions print them.
const SAENOPY_CAPTION: &str =
    "saenopy's collagen parameters: k = 1645 Pa, d_{0} = 0.0008, λ_{s} = 0.0075, d_{s} = 0.033";

fn collagen() -> Result<SaenopyLaw, FigureError> {
    let (k, d0, ls, ds) = SAENOPY_COLLAGEN;
    Ok(SaenopyLaw::new(k, Some(d0), Some(ls), Some(ds))?)
}

/// One 3D equilibrium path: a legend label, a stroke, and the points with their stretch scale.
struct Path3 {
    label: String,
    stroke: Stroke,
    scale: f64,
    points: Vec<UniaxialPoint>,
}

impl Path3 {
    fn curve(&self, f: impl Fn(&UniaxialPoint) -> f64) -> Curve {
        let pts = self
            .points
            .iter()
            .map(|p| (p.strain / self.scale, f(p)))
            .collect();
        Curve::new(self.label.clone(), self.stroke, pts)
    }
}

/// The laws of the uniaxial panels: each of [`ETAS`] at `eps* = 0.3` (solid), then the
/// material-linear reference (dashed, stretch scale 0.3).
fn laws() -> Result<Vec<(String, Stroke, PaperLaw, f64)>, FigureError> {
    let mut out = ETAS
        .iter()
        .enumerate()
        .map(|(i, &e)| Ok((eta_label(e), Stroke::Solid(i), PaperLaw::new(e, EPS)?, EPS)))
        .collect::<Result<Vec<_>, FigureError>>()?;
    out.push((
        LINEAR_LABEL.into(),
        Stroke::Dashed,
        PaperLaw::material_linear(),
        EPS,
    ));
    Ok(out)
}

fn free_paths() -> Result<Vec<Path3>, FigureError> {
    laws()?
        .into_iter()
        .map(|(label, stroke, law, scale)| {
            Ok(Path3 {
                label,
                stroke,
                scale,
                points: sweep_uniaxial_sphere(&law, KERNEL, SWEEP, scale)?,
            })
        })
        .collect()
}

/// The caption of the uniaxial panels.
fn uniaxial_caption() -> String {
    format!(
        "sphere, ε* = {EPS}, η varied; dashed: linear, stretch rescaled by {EPS}; {}",
        kernel_name(KERNEL)
    )
}

/// The uniaxial panels: `nu`, `S3`, `rho`, `fb` against the reduced stretch.
fn uniaxial_panels() -> Result<Vec<Plot>, FigureError> {
    let paths = free_paths()?;
    let caption = uniaxial_caption();
    let x = || Axis::lin(X_LABEL, 0.0, 1.0);
    let panel =
        |file: &str, title: &str, y: Axis, legend: Legend, f: &dyn Fn(&UniaxialPoint) -> f64| {
            let mut p = Plot::new(file, title, &caption, x(), y, legend);
            for path in &paths {
                p.curve(path.curve(f));
            }
            p
        };
    let mut nu = panel(
        "fig-sphere-uniaxial-nu.svg",
        "3D uniaxial stretch: Poisson ratio ν = (1 − λ_{x})/(λ_{z} − 1)",
        Axis::lin("ν", 0.0, 5.5),
        Legend::UpperLeft,
        &|p| p.nu,
    );
    nu.curve(Curve::new(
        format!("lock: ν → 1/ε* = {:.3}", 1.0 / EPS),
        Stroke::Dotted,
        vec![(0.0, 1.0 / EPS), (1.0, 1.0 / EPS)],
    ));
    let s3 = panel(
        "fig-sphere-uniaxial-s3.svg",
        "3D uniaxial stretch: order S_{3} = ⟨P_{2}(cos θ̃)⟩ about the stretch axis",
        Axis::lin("S_{3}", 0.0, 1.0),
        Legend::UpperLeft,
        &|p| p.s,
    );
    let rho = panel(
        "fig-sphere-uniaxial-rho.svg",
        "3D uniaxial stretch: density ρ/ρ_{0} = 1/(λ_{z}λ_{x}^{2})",
        Axis::log("ρ/ρ_{0}", 0.5, 1e3),
        Legend::UpperLeft,
        &|p| p.rho,
    );
    let mut fb = panel(
        "fig-sphere-uniaxial-fb.svg",
        "3D uniaxial stretch: buckled fraction f_{b} = cos α_{0}",
        Axis::lin("f_{b}", 0.4, 1.3),
        Legend::LowerRight,
        &|p| p.fb,
    );
    let fb_lock = 1.0 / (1.0 + EPS);
    fb.curve(Curve::new(
        format!("lock: f_{{b}} → 1/(1 + ε*) = {fb_lock:.3}"),
        Stroke::Dotted,
        vec![(0.0, fb_lock), (1.0, fb_lock)],
    ));
    Ok(vec![nu, s3, rho, fb])
}

/// Stretch thinning (`y` held) beside free uniaxial stretch: `nu` against the reduced stretch.
/// Each held path ends where stretch thinning collapses (`lambda_x -> 0` at `lz_c`, beyond which
/// no equilibrium exists, MODEL.md §12; marked by a dot at `nu = 1/(lz_c - 1)`), or at the lock
/// when the collapse lies beyond it.
fn held_panel() -> Result<Plot, FigureError> {
    let mut p = Plot::new(
        "fig-sphere-held-nu.svg",
        "3D stretch thinning (y held, dotted) beside free sides (solid): ν",
        &format!(
            "sphere, ε* = {EPS}; held: up to the collapse λ_{{x}} → 0 (dot) or the lock; {}",
            kernel_name(KERNEL)
        ),
        Axis::lin(X_LABEL, 0.0, 1.0),
        Axis::lin("ν", 0.0, 4.0),
        Legend::UpperLeft,
    );
    let mut laws: Vec<(String, usize, PaperLaw)> = HELD_ETAS
        .iter()
        .map(|&e| {
            let colour = ETAS.iter().position(|&x| x == e).unwrap_or(0);
            Ok((eta_label(e), colour, PaperLaw::new(e, EPS)?))
        })
        .collect::<Result<_, FigureError>>()?;
    laws.push(("linear".into(), ETAS.len(), PaperLaw::material_linear()));
    let mut collapses = Vec::new();
    for (label, colour, law) in &laws {
        let free = sweep_uniaxial_sphere(law, KERNEL, SWEEP, EPS)?;
        // Up to the collapse where it comes before the panel's end (the lock, or for the
        // material-linear reference the stretch scale `EPS`), else to that end.
        let end = match held_collapse(law, KERNEL)? {
            Some(c) if c.strain < EPS => {
                collapses.push((c.strain / EPS, 1.0 / c.strain));
                c.strain
            }
            _ => EPS,
        };
        let held = sweep_held_sphere(law, KERNEL, SWEEP, end)?;
        p.curve(Curve::new(
            format!("{label}, free"),
            Stroke::Solid(*colour),
            free.iter().map(|q| (q.strain / EPS, q.nu)).collect(),
        ));
        p.curve(Curve::new(
            format!("{label}, y held"),
            Stroke::Guide(*colour),
            held.iter()
                .map(|q| (q.point.strain / EPS, q.point.nu))
                .collect(),
        ));
    }
    p.marks = Some(Marks {
        label: "collapse of stretch thinning: λ_{x} → 0".into(),
        points: collapses,
    });
    Ok(p)
}

/// The stress of a rheometer curve: `sigma_xy` in shear, `sigma_xx` in extension.
fn rheometer_stress(p: &RheometerPoint, kind: Rheometer) -> f64 {
    match kind {
        Rheometer::Shear => p.cauchy[0][1],
        Rheometer::Extension => p.cauchy[0][0],
    }
}

/// Every how many strains of a rheometer curve `dW/dgamma` is marked.
const DW_EVERY: usize = 12;

/// Strains log-spaced over `[lo, hi]`.
fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The material-linear small-strain moduli (docs/MODEL.md §10): shear `mu` (3D `1/15`, 2D `1/8`)
/// and the constrained modulus `lambda + 2 mu` of extension (3D `1/5`, 2D `3/8`), times `k`.
fn linear_modulus(dim: Dim, kind: Rheometer) -> f64 {
    match (dim, kind) {
        (Dim::Three, Rheometer::Shear) => 1.0 / 15.0,
        (Dim::Two, Rheometer::Shear) => 1.0 / 8.0,
        (Dim::Three, Rheometer::Extension) => 1.0 / 5.0,
        (Dim::Two, Rheometer::Extension) => 3.0 / 8.0,
    }
}

/// Shear (`sigma_xy` against `gamma`) or extension (`sigma_xx` against `gamma - 1`) of saenopy's
/// collagen law, in 3D and 2D, with the material-linear lines `k mu gamma`, `k (lambda + 2 mu) e`.
fn rheometer_panel(kind: Rheometer) -> Result<Plot, FigureError> {
    let law = collagen()?;
    let k = SAENOPY_COLLAGEN.0;
    let (file, title, x_label, y_label, lo, hi, what) = match kind {
        Rheometer::Shear => (
            "fig-saenopy-shear.svg",
            "Simple shear F = I + γ e_{x}e_{y}: Cauchy shear stress σ_{xy}",
            "shear strain γ",
            "σ_{xy} (Pa)",
            0.005,
            0.3,
            "shear",
        ),
        Rheometer::Extension => (
            "fig-saenopy-extension.svg",
            "Extension F = diag(γ, 1, 1): Cauchy normal stress σ_{xx}",
            "strain γ − 1",
            "σ_{xx} (Pa)",
            0.001,
            0.17,
            "extension",
        ),
    };
    let strains = log_grid(lo, hi, 160);
    let at = |s: f64| match kind {
        Rheometer::Shear => s,
        Rheometer::Extension => 1.0 + s,
    };
    let mut p = Plot::new(
        file,
        title,
        &format!("{SAENOPY_CAPTION}; virial kernel"),
        Axis::log(x_label, lo, hi),
        Axis::log_auto(y_label),
        Legend::UpperLeft,
    );
    for (i, (dim, name)) in [(Dim::Three, "3D (sphere)"), (Dim::Two, "2D (circle)")]
        .into_iter()
        .enumerate()
    {
        let states = strains
            .iter()
            .map(|&s| Ok((s, rheometer(&law, KERNEL, dim, kind, at(s))?)))
            .collect::<Result<Vec<_>, FigureError>>()?;
        let pts = states
            .iter()
            .map(|(s, q)| (*s, rheometer_stress(q, kind)))
            .collect();
        p.curve(Curve::new(format!("{name}, {what}"), Stroke::Solid(i), pts));
        // `dW/dgamma`, the rheometer's work-conjugate stress (from the Piola stress, the curve
        // from the Cauchy one): in simple shear `J = 1` and `sigma_xy = P_xy`, in extension
        // `J = gamma` and `sigma_xx = P_xx`, so it falls on the Cauchy curve.
        let dw = states
            .iter()
            .step_by(DW_EVERY)
            .map(|(s, q)| (*s, q.dw_dgamma, 0.0))
            .collect();
        p.points.push(Points {
            label: Some(format!("{name}: dW/dγ")),
            marker: Marker::Circle,
            ink: Ink::Palette(i),
            points: dw,
        });
    }
    let (m3, m2) = (
        linear_modulus(Dim::Three, kind),
        linear_modulus(Dim::Two, kind),
    );
    let (n3, n2) = match kind {
        Rheometer::Shear => ("k γ/15", "k γ/8"),
        Rheometer::Extension => ("k (γ − 1)/5", "3k (γ − 1)/8"),
    };
    p.curve(Curve::new(
        format!("linear fibers, 3D: {n3}"),
        Stroke::Guide(0),
        vec![(lo, k * m3 * lo), (hi, k * m3 * hi)],
    ));
    p.curve(Curve::new(
        format!("linear fibers, 2D: {n2}"),
        Stroke::Guide(1),
        vec![(lo, k * m2 * lo), (hi, k * m2 * hi)],
    ));
    Ok(p)
}

/// The normal stresses of simple shear in 3D, `sigma_xx`, `sigma_yy`, `sigma_zz` over the shear
/// stress `sigma_xy`, for saenopy's collagen law (solid) and for linear fibers (dotted, the same
/// `k` and nothing else). Every isotropic elastic solid has `sigma_xx - sigma_yy = gamma
/// sigma_xy` (Rivlin's universal relation), and linear fibers have ratios of order `gamma`; the
/// buckling fibers give ratios of order one already at small strain. `sigma_yy > 0`: at a fixed
/// gap the network pulls the plates together, the negative normal force of fiber gels.
fn shear_normal_panel() -> Result<Plot, FigureError> {
    let (lo, hi) = (0.001, 0.3);
    let mut p = Plot::new(
        "fig-saenopy-shear-normal.svg",
        "Simple shear in 3D: normal stresses over the shear stress, σ_{ii}/σ_{xy}",
        "solid: saenopy's collagen law of the shear panel; dotted: linear fibers; virial kernel",
        Axis::log("shear strain γ", lo, hi),
        Axis::lin("σ_{ii}/σ_{xy}", 0.0, 1.4),
        Legend::UpperLeft,
    );
    let strains = log_grid(lo, hi, 160);
    let collagen = collagen()?;
    let linear = SaenopyLaw::new(SAENOPY_COLLAGEN.0, None, None, None)?;
    for (law, name, linear_law) in [(&collagen, "collagen", false), (&linear, "linear", true)] {
        let states = strains
            .iter()
            .map(|&g| {
                Ok((
                    g,
                    rheometer(law, KERNEL, Dim::Three, Rheometer::Shear, g)?.cauchy,
                ))
            })
            .collect::<Result<Vec<_>, FigureError>>()?;
        for (i, axis) in ["xx", "yy", "zz"].into_iter().enumerate() {
            let stroke = if linear_law {
                Stroke::Guide(i)
            } else {
                Stroke::Solid(i)
            };
            p.curve(Curve::new(
                format!("{name}: σ_{{{axis}}}/σ_{{xy}}"),
                stroke,
                states
                    .iter()
                    .map(|(g, c)| (*g, c[i][i] / c[0][1]))
                    .collect(),
            ));
        }
    }
    Ok(p)
}

/// Every 3D panel of this module, in order: the four uniaxial ones, stretch thinning, shear,
/// the normal stresses of shear, extension.
fn plots() -> Result<Vec<Plot>, FigureError> {
    let mut out = uniaxial_panels()?;
    out.push(held_panel()?);
    out.push(rheometer_panel(Rheometer::Shear)?);
    out.push(shear_normal_panel()?);
    out.push(rheometer_panel(Rheometer::Extension)?);
    Ok(out)
}

/// Render the 3D uniaxial, stretch-thinning and saenopy rheometer panels into `dir` (created if
/// missing): `fig-sphere-uniaxial-{nu,s3,rho,fb}.svg`, `fig-sphere-held-nu.svg`,
/// `fig-saenopy-shear.svg`, `fig-saenopy-shear-normal.svg`, `fig-saenopy-extension.svg`.
///
/// # Errors
/// As [`super::render_all`].
pub fn render_threed(dir: &Path) -> Result<Vec<Manifest>, FigureError> {
    write_all(dir, &plots()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn find<'a>(plots: &'a [Plot], file: &str) -> &'a Plot {
        plots.iter().find(|p| p.file == file).unwrap()
    }

    fn curve<'a>(p: &'a Plot, label: &str) -> &'a Curve {
        p.curves
            .iter()
            .find(|c| c.label.as_deref() == Some(label))
            .unwrap_or_else(|| panic!("{}: no curve {label}", p.file))
    }

    /// The drawn data against the material-linear closed forms of docs/MODEL.md §10, §12
    /// (`nu = 1/4`, `fb = cos alpha0 = 1/sqrt 5`, `S3 -> 0`, `rho -> 1` at small strain; held:
    /// `nu = 1/3`; shear modulus `1/15`, constrained modulus `1/5`, in 2D `1/8`, `3/8`).
    #[test]
    fn the_drawn_data_meets_the_linear_limits() {
        let ps = plots().unwrap();
        assert_eq!(ps.len(), 8);
        for p in &ps {
            for c in &p.curves {
                assert!(c.points.len() >= 2, "{}", p.file);
                assert!(
                    c.points.iter().all(|q| q.0.is_finite() && q.1.is_finite()),
                    "{}: {:?}",
                    p.file,
                    c.label
                );
            }
        }
        let first = |file: &str, label: &str| curve(find(&ps, file), label).points[0];
        let nu = first("fig-sphere-uniaxial-nu.svg", LINEAR_LABEL);
        assert!(nu.0 < 1e-4 && (nu.1 - 0.25).abs() < 1e-4, "{nu:?}");
        let fb = first("fig-sphere-uniaxial-fb.svg", LINEAR_LABEL);
        assert!((fb.1 - 1.0 / 5f64.sqrt()).abs() < 1e-4, "{fb:?}");
        let s3 = first("fig-sphere-uniaxial-s3.svg", LINEAR_LABEL);
        assert!(s3.1.abs() < 1e-4, "{s3:?}");
        let rho = first("fig-sphere-uniaxial-rho.svg", LINEAR_LABEL);
        assert!((rho.1 - 1.0).abs() < 1e-4, "{rho:?}");
        let held = first("fig-sphere-held-nu.svg", "linear, y held");
        assert!((held.1 - 1.0 / 3.0).abs() < 1e-4, "{held:?}");
        let k = SAENOPY_COLLAGEN.0;
        // Shear at gamma = 0.005: the compressed half of the directions has buckled (d0 = 0.0008),
        // so the network is softer than the linear line. Extension at gamma - 1 = 0.001: no
        // direction is compressed and none is past lambda_s = 0.0075, so it is on the line.
        for (file, label, m, lo, hi) in [
            (
                "fig-saenopy-shear.svg",
                "3D (sphere), shear",
                1.0 / 15.0,
                0.3,
                0.95,
            ),
            (
                "fig-saenopy-shear.svg",
                "2D (circle), shear",
                1.0 / 8.0,
                0.3,
                0.95,
            ),
            (
                "fig-saenopy-extension.svg",
                "3D (sphere), extension",
                0.2,
                0.99,
                1.01,
            ),
            (
                "fig-saenopy-extension.svg",
                "2D (circle), extension",
                3.0 / 8.0,
                0.99,
                1.01,
            ),
        ] {
            let (g, s) = first(file, label);
            let ratio = s / (k * m * g);
            assert!(ratio > lo && ratio < hi, "{file} {label}: {ratio}");
        }
        // Strain stiffening: at the largest strain the secant modulus is far above the linear one.
        let last = *curve(find(&ps, "fig-saenopy-shear.svg"), "3D (sphere), shear")
            .points
            .last()
            .unwrap();
        assert!(last.1 / (k * last.0 / 15.0) > 3.0, "{last:?}");
    }

    /// The held panel: each `eta` of [`HELD_ETAS`] whose collapse comes before the lock ends at
    /// it (`X_c` from `held_collapse`, whose values tests/uniaxial_held.rs checks against
    /// tools/ref_held_collapse.py), its last point just below the dot `(X_c, 1/(lz_c - 1))`.
    #[test]
    fn held_paths_end_at_their_collapse() {
        let p = held_panel().unwrap();
        let marks = &p.marks.as_ref().unwrap().points;
        // eta = 0.05 (X_c = 0.9097), 0.2 (X_c = 0.9961) and 0.5 (X_c = 1 - 1.45e-5) collapse
        // before the lock; the linear reference (lz_c = 4.31, beyond the panel) does not.
        assert_eq!(marks.len(), 3, "{marks:?}");
        for (&(xc, nu_c), eta) in marks.iter().zip(HELD_ETAS) {
            let c = curve(&p, &format!("{}, y held", eta_label(eta)));
            let &(x, nu) = c.points.last().unwrap();
            assert!(x < xc && xc - x < 1e-4 * xc, "eta {eta}: {x} vs {xc}");
            // nu = (1 - lx)/(lz - 1) -> 1/(lz_c - 1) from below as lx -> 0 (linearly in
            // lz_c - lz). At the last point, 4e-5 X_c before the collapse, lx is 1e-3 or less
            // for eta = 0.05, 0.2; at eta = 0.5 that is farther than the collapse is from the
            // lock (1.45e-5), and lx is still 0.07 there.
            assert!(nu < nu_c, "eta {eta}: {nu} vs {nu_c}");
            if eta < 0.5 {
                assert!(nu / nu_c > 0.995, "eta {eta}: {nu} vs {nu_c}");
            }
        }
        assert!((marks[0].0 - 0.9097018094587623).abs() < 1e-12);
    }

    /// Rivlin's universal relation of simple shear, `sigma_xx - sigma_yy = gamma sigma_xy`, on
    /// every drawn point (both laws); the collagen ratios are of order one at small strain, the
    /// linear fibers' of order `gamma`.
    #[test]
    fn shear_normal_stresses_obey_the_universal_relation() {
        let p = shear_normal_panel().unwrap();
        for name in ["collagen", "linear"] {
            let xx = &curve(&p, &format!("{name}: σ_{{xx}}/σ_{{xy}}")).points;
            let yy = &curve(&p, &format!("{name}: σ_{{yy}}/σ_{{xy}}")).points;
            for (a, b) in xx.iter().zip(yy) {
                assert!(
                    (a.1 - b.1 - a.0).abs() < 1e-12 * (1.0 + a.1.abs()),
                    "{a:?} {b:?}"
                );
            }
            let small = xx[0];
            if name == "collagen" {
                assert!(small.1 > 0.1, "{small:?}");
            } else {
                assert!(small.1 < 3.0 * small.0, "{small:?}");
            }
        }
    }

    /// The `dW/dgamma` circles of the rheometer panels lie on the Cauchy curves (`sigma_xy = P_xy`
    /// in shear, `sigma_xx = P_xx` in extension: computed independently, by `rheometer`'s
    /// `dw_dgamma` and by its Cauchy stress).
    #[test]
    fn dw_dgamma_marks_lie_on_the_stress_curves() {
        for kind in [Rheometer::Shear, Rheometer::Extension] {
            let p = rheometer_panel(kind).unwrap();
            assert_eq!(p.points.len(), 2);
            for (pts, c) in p.points.iter().zip(&p.curves) {
                assert!(pts.points.len() >= 10);
                for (k, q) in pts.points.iter().enumerate() {
                    let on = c.points[k * DW_EVERY];
                    assert_eq!(on.0, q.0);
                    assert!(
                        (q.1 / on.1 - 1.0).abs() < 1e-13,
                        "{kind:?}: {q:?} vs {on:?}"
                    );
                }
            }
        }
    }

    /// A linear-fiber law in the rheometer: the small-strain stresses are the linear moduli of
    /// docs/MODEL.md §10 exactly (to the strain's first order).
    #[test]
    fn the_linear_moduli_of_the_guides() {
        let law = SaenopyLaw::new(1.0, None, None, None).unwrap();
        for dim in [Dim::Two, Dim::Three] {
            for kind in [Rheometer::Shear, Rheometer::Extension] {
                let g = 1e-6;
                let at = match kind {
                    Rheometer::Shear => g,
                    Rheometer::Extension => 1.0 + g,
                };
                let q = rheometer(&law, KERNEL, dim, kind, at).unwrap();
                let s = rheometer_stress(&q, kind) / g;
                let m = linear_modulus(dim, kind);
                assert!((s / m - 1.0).abs() < 1e-5, "{dim:?} {kind:?}: {s} vs {m}");
            }
        }
    }
}
