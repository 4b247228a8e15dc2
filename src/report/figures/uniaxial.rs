//! The figures of section 3 (uniaxial stretch): fig:constitutive, fig:P, fig:results_k,
//! fig:poisson, fig:geometrical, fig:stiffness.

use super::plot::{Axis, Band, Curve, Legend, Plot, Stroke};
use super::{
    EPS_STARS, ETAS, FigureError, LINEAR_LABEL, Manifest, eps_label, eta_label, write_all,
};
use crate::analytic::small_strain::{e0_zz, nu_c};
use crate::kinematics::orientation_density;
use crate::problems::uniaxial::{UniaxialPoint, sweep_uniaxial};
use crate::{FiberLaw, Kernel, PaperLaw};
use plotters::style::RGBColor;
use std::f64::consts::FRAC_PI_2;
use std::path::Path;

/// `eps*` of the panels that fix it, and the stretch scale of the material-linear reference.
const EPS_FIXED: f64 = 0.3;
/// `eta` of the panels that fix it.
const ETA_FIXED: f64 = 0.05;
/// Points per uniaxial sweep (denser near both ends of `(0, 1)`).
const SWEEP: usize = 120;
/// Anisotropies of fig:P.
const KS: [f64; 5] = [1.0, 1.5, 2.0, 3.0, 5.0];

const X_LABEL: &str = "(λ_z − 1)/ε*";

/// One equilibrium path: a legend label, a stroke, and the sweep with its stretch scale.
struct Path1 {
    label: String,
    stroke: Stroke,
    scale: f64,
    points: Vec<UniaxialPoint>,
}

impl Path1 {
    fn solve(
        law: PaperLaw,
        scale: f64,
        label: String,
        stroke: Stroke,
    ) -> Result<Self, FigureError> {
        Ok(Self {
            label,
            stroke,
            scale,
            points: sweep_uniaxial(&law, Kernel::Virial, SWEEP, scale)?,
        })
    }

    /// The curve `f(point, X)`, with `X = (lz - 1)/scale`.
    fn curve(&self, f: impl Fn(&UniaxialPoint, f64) -> (f64, f64)) -> Curve {
        let pts = self
            .points
            .iter()
            .map(|p| f(p, p.strain / self.scale))
            .collect();
        Curve::new(self.label.clone(), self.stroke, pts)
    }
}

/// Paths for a family of laws, with the material-linear reference last.
fn family(laws: &[(PaperLaw, String)]) -> Result<Vec<Path1>, FigureError> {
    let mut out = laws
        .iter()
        .enumerate()
        .map(|(i, (law, label))| {
            Path1::solve(*law, law.eps_star(), label.clone(), Stroke::Solid(i))
        })
        .collect::<Result<Vec<_>, _>>()?;
    out.push(Path1::solve(
        PaperLaw::material_linear(),
        EPS_FIXED,
        LINEAR_LABEL.into(),
        Stroke::Dashed,
    )?);
    Ok(out)
}

fn panel(
    file: &str,
    title: &str,
    x: Axis,
    y: Axis,
    legend: Legend,
    paths: &[Path1],
    f: impl Fn(&UniaxialPoint, f64) -> (f64, f64) + Copy,
) -> Plot {
    let mut p = Plot::new(file, title, x, y, legend);
    for path in paths {
        p.curve(path.curve(f));
    }
    p
}

/// `n` values log-spaced over `[lo, hi]`.
fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// fig:constitutive, the single-fiber law `T(e)/c0` for several `eta` at `eps* = 0.3`.
fn constitutive() -> Result<Plot, FigureError> {
    let (lo, hi) = (-0.3, 0.2);
    let grid: Vec<f64> = (0..=260)
        .map(|i| lo + (hi - lo) * i as f64 / 260.0)
        .collect();
    let mut p = Plot::new(
        "fig-constitutive.svg",
        "fig:constitutive — single-fiber tension, ε* = 0.3 (taut branch common to all η)",
        Axis::lin("fiber strain ε_f", lo, hi),
        Axis::lin("T(ε_f)/c₀", -0.35, 2.0),
        Legend::UpperLeft,
    );
    p.bands.push(Band {
        x0: lo,
        x1: 0.0,
        color: RGBColor(40, 90, 220),
    });
    p.bands.push(Band {
        x0: 0.0,
        x1: hi,
        color: RGBColor(220, 40, 40),
    });
    let tension = |law: &PaperLaw, e: f64| {
        if e >= 0.0 {
            law.taut_tension(e)
        } else {
            law.buckled_tension(e)
        }
    };
    for (i, &eta) in ETAS.iter().enumerate() {
        let law = PaperLaw::new(eta, EPS_FIXED)?;
        let pts = grid.iter().map(|&e| (e, tension(&law, e))).collect();
        p.curve(Curve::new(eta_label(eta), Stroke::Solid(i), pts));
    }
    let lin = PaperLaw::material_linear();
    let pts = grid.iter().map(|&e| (e, tension(&lin, e))).collect();
    p.curve(Curve::new(LINEAR_LABEL, Stroke::Dashed, pts));
    Ok(p)
}

/// fig:P, the deformed orientation density `P(at)` (eq:Palpha) for several `k`.
fn orientation() -> Plot {
    let mut p = Plot::new(
        "fig-P.svg",
        "fig:P — orientation density P̃(α̃) for several k",
        Axis::lin("α̃ (rad)", -FRAC_PI_2, FRAC_PI_2),
        Axis::lin("P̃(α̃)", 0.0, 1.75),
        Legend::UpperRight,
    );
    for (i, &k) in KS.iter().enumerate() {
        let pts = (0..=300)
            .map(|j| {
                let at = -FRAC_PI_2 + std::f64::consts::PI * j as f64 / 300.0;
                (at, orientation_density(at, k))
            })
            .collect();
        p.curve(Curve::new(format!("k = {k}"), Stroke::Solid(i), pts));
    }
    p
}

/// The closed-form panels against `eta`: fig:poisson (c) and fig:stiffness (c).
fn against_eta(
    file: &str,
    title: &str,
    y: Axis,
    label: &str,
    f: fn(f64) -> Result<f64, crate::FiberError>,
) -> Result<Plot, FigureError> {
    let mut p = Plot::new(
        file,
        title,
        Axis::log("η", 0.01, 1.0),
        y,
        Legend::UpperRight,
    );
    let pts = log_grid(0.01, 1.0, 121)
        .into_iter()
        .map(|eta| Ok((eta, f(eta)?)))
        .collect::<Result<Vec<_>, FigureError>>()?;
    p.curve(Curve::new(label, Stroke::Solid(0), pts));
    p.curve(Curve::new(
        "material-linear 1/3",
        Stroke::Dotted,
        vec![(0.01, 1.0 / 3.0), (1.0, 1.0 / 3.0)],
    ));
    Ok(p)
}

/// Build every panel of section 3.
fn plots() -> Result<Vec<Plot>, FigureError> {
    let by_eta = family(
        &ETAS
            .iter()
            .map(|&eta| Ok((PaperLaw::new(eta, EPS_FIXED)?, eta_label(eta))))
            .collect::<Result<Vec<_>, FigureError>>()?,
    )?;
    let by_eps = family(
        &EPS_STARS
            .iter()
            .map(|&es| Ok((PaperLaw::new(ETA_FIXED, es)?, eps_label(es))))
            .collect::<Result<Vec<_>, FigureError>>()?,
    )?;
    let x = || Axis::lin(X_LABEL, 0.0, 1.0);
    let k_axis = || Axis::log("k = λ_z/λ_x", 1.0, 1e6);
    let rho_axis = || Axis::lin("ρ/ρ₀", 0.8, 3.0);
    let e_axis = || Axis::log("E_zz/ρ₀c₀", 0.1, 1e5);
    let mut out = vec![constitutive()?, orientation()];
    out.push(panel(
        "fig-results_k-a.svg",
        "fig:results_k (a) — anisotropy k, η = 0.05",
        x(),
        k_axis(),
        Legend::UpperLeft,
        &by_eps,
        |p, x| (x, p.k),
    ));
    out.push(panel(
        "fig-results_k-b.svg",
        "fig:results_k (b) — anisotropy k, ε* = 0.3",
        x(),
        k_axis(),
        Legend::UpperLeft,
        &by_eta,
        |p, x| (x, p.k),
    ));
    out.push(panel(
        "fig-poisson-a.svg",
        "fig:poisson (a) — Poisson ratio, η = 0.05",
        x(),
        Axis::lin("ν", 0.0, 5.5),
        Legend::UpperLeft,
        &by_eps,
        |p, x| (x, p.nu),
    ));
    out.push(panel(
        "fig-poisson-b.svg",
        "fig:poisson (b) — Poisson ratio, ε* = 0.3",
        x(),
        Axis::lin("ν", 0.0, 7.0),
        Legend::UpperLeft,
        &by_eta,
        |p, x| (x, p.nu),
    ));
    out.push(against_eta(
        "fig-poisson-c.svg",
        "fig:poisson (c) — small-stretch Poisson ratio ν_c(η)",
        Axis::lin("ν_c", 0.0, 3.6),
        "ν_c(η)",
        nu_c::<f64>,
    )?);
    out.push(panel(
        "fig-geometrical-a.svg",
        "fig:geometrical (a) — nematic order S, ε* = 0.3",
        x(),
        Axis::lin("S", 0.0, 1.0),
        Legend::UpperLeft,
        &by_eta,
        |p, x| (x, p.s),
    ));
    out.push(panel(
        "fig-geometrical-b.svg",
        "fig:geometrical (b) — density ratio, ε* = 0.3",
        x(),
        rho_axis(),
        Legend::UpperLeft,
        &by_eta,
        |p, x| (x, p.rho),
    ));
    out.push(panel(
        "fig-geometrical-c.svg",
        "fig:geometrical (c) — buckled fraction f_b, ε* = 0.3",
        x(),
        Axis::lin("f_b", 0.25, 1.0),
        Legend::UpperRight,
        &by_eta,
        |p, x| (x, p.fb),
    ));
    out.push(panel(
        "fig-geometrical-d.svg",
        "fig:geometrical (d) — density ratio vs order, ε* = 0.3",
        Axis::lin("S", 0.0, 1.0),
        rho_axis(),
        Legend::UpperLeft,
        &by_eta,
        |p, _| (p.s, p.rho),
    ));
    out.push(panel(
        "fig-stiffness-a.svg",
        "fig:stiffness (a) — axial modulus E_zz, ε* = 0.3",
        x(),
        e_axis(),
        Legend::UpperLeft,
        &by_eta,
        |p, x| (x, p.e_zz),
    ));
    out.push(panel(
        "fig-stiffness-b.svg",
        "fig:stiffness (b) — axial modulus vs order, ε* = 0.3",
        Axis::lin("S", 0.0, 1.0),
        e_axis(),
        Legend::UpperLeft,
        &by_eta,
        |p, _| (p.s, p.e_zz),
    ));
    out.push(against_eta(
        "fig-stiffness-c.svg",
        "fig:stiffness (c) — small-stretch modulus E⁰_zz(η)",
        Axis::lin("E⁰_zz/ρ₀c₀", 0.0, 0.4),
        "E⁰_zz(η)",
        e0_zz::<f64>,
    )?);
    Ok(out)
}

/// Render the panels of section 3 into `dir`: fig:constitutive, fig:P, fig:results_k (a, b),
/// fig:poisson (a–c), fig:geometrical (a–d) and fig:stiffness (a–c).
///
/// # Errors
/// As [`super::render_all`].
pub fn render_uniaxial(dir: &Path) -> Result<Vec<Manifest>, FigureError> {
    std::fs::create_dir_all(dir)?;
    write_all(dir, &plots()?)
}
