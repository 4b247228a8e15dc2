//! The figures of section 4 (contracting cell): fig:cell_fields, fig:cell_fixed, fig:cell_order,
//! fig:cell_modulus.

use super::plot::{Axis, Curve, Legend, Plot, Stroke};
use super::{
    CONTRACTIONS, EPS_STARS, ETAS, FigureError, LINEAR_LABEL, Manifest, eps_label, eta_label,
    write_all,
};
use crate::analytic::far_field::exponent;
use crate::problems::cell::{
    CellFields, CellLoad, CellOptions, CellSolution, Outer, solve_cell, traction_curve,
};
use crate::{FiberError, Kernel, PaperLaw};
use std::path::Path;

/// `uc/Rc`, `eps*` and `eta` where a caption fixes them.
const UC_FIXED: f64 = 0.3;
const EPS_FIXED: f64 = 0.3;
const ETA_FIXED: f64 = 0.05;
/// Outer radius of the bounded disc of fig:cell_fixed, `R_out/Rc`.
const R_OUT: f64 = 55.0;
/// Field samples, log-spaced over `R/Rc` in `[1, R_FAR]`.
const POINTS: usize = 240;
const R_FAR: f64 = 1000.0;
/// Farthest `R/Rc` of the field panels other than fig:cell_fields (a).
const R_SHOW: f64 = 100.0;

const R_LABEL: &str = "R/R_c";

/// One solved cell: a legend label, a stroke, the solution.
struct Solved {
    label: String,
    stroke: Stroke,
    law: PaperLaw,
    sol: CellSolution,
}

impl Solved {
    /// The curve `f(fields, i)` over the field samples.
    fn curve(&self, f: impl Fn(&CellFields, usize) -> (f64, f64)) -> Curve {
        let fl = &self.sol.fields;
        let pts = (0..fl.r.len()).map(|i| f(fl, i)).collect();
        Curve::new(self.label.clone(), self.stroke, pts)
    }
}

fn solve(
    law: PaperLaw,
    uc: f64,
    outer: Outer,
    label: String,
    stroke: Stroke,
) -> Result<Solved, FigureError> {
    let opts = CellOptions {
        points: POINTS,
        r_max: R_FAR,
        ..CellOptions::default()
    };
    let sol = solve_cell(
        &law,
        Kernel::Virial,
        CellLoad::Contraction(uc),
        outer,
        &opts,
    )?;
    Ok(Solved {
        label,
        stroke,
        law,
        sol,
    })
}

/// Cells for a family of laws at one contraction, with the material-linear reference last.
fn family(laws: &[(PaperLaw, String)], outer: Outer) -> Result<Vec<Solved>, FigureError> {
    let mut out = laws
        .iter()
        .enumerate()
        .map(|(i, (law, label))| solve(*law, UC_FIXED, outer, label.clone(), Stroke::Solid(i)))
        .collect::<Result<Vec<_>, _>>()?;
    out.push(solve(
        PaperLaw::material_linear(),
        UC_FIXED,
        outer,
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
    cells: &[Solved],
    f: impl Fn(&CellFields, usize) -> (f64, f64) + Copy,
) -> Plot {
    let mut p = Plot::new(file, title, x, y, legend);
    for c in cells {
        p.curve(c.curve(f));
    }
    p
}

/// The traction–contraction curve of one law over `(0, 0.4]`, stopped before a fiber locks.
fn traction(law: &PaperLaw) -> Result<Vec<(f64, f64)>, FigureError> {
    let mut ucs: Vec<f64> = (1..=40).map(|i| 0.01 * i as f64).collect();
    loop {
        match traction_curve(law, Kernel::Virial, &ucs, &CellOptions::default()) {
            Ok(sols) => {
                let mut pts = vec![(0.0, 0.0)];
                pts.extend(sols.iter().map(|s| (s.contraction, s.traction)));
                return Ok(pts);
            }
            Err(FiberError::BeyondLock { .. }) if ucs.len() > 2 => {
                ucs.pop();
            }
            Err(e) => return Err(e.into()),
        }
    }
}

/// fig:cell_fields (a): `|u|/Rc` on log-log axes for `eta = 0.05`, `eta = 1` and the
/// material-linear sheet, with the far-field slopes `-n` of the first and the last.
fn displacement(cells: &[Solved]) -> Result<Plot, FigureError> {
    let mut p = Plot::new(
        "fig-cell_fields-a.svg",
        "fig:cell_fields (a) — displacement |u_r|/R_c, u_c/R_c = 0.3, ε* = 0.3",
        Axis::log(R_LABEL, 1.0, R_FAR),
        Axis::log("|u_r|/R_c", 1e-4, 0.5),
        Legend::LowerLeft,
    );
    let shown = |c: &&Solved| c.law.eta() == ETA_FIXED || c.law.eta() == 1.0;
    for c in cells.iter().filter(shown) {
        p.curve(c.curve(|f, i| (f.r[i], f.u[i].abs())));
    }
    // Slope guides, drawn at half the far-field asymptote so that they stay visible.
    for c in cells.iter().filter(shown) {
        let is_guide = c.stroke == Stroke::Dashed || c.law.eta() == ETA_FIXED;
        if let (true, Some(n), Some(a)) = (is_guide, c.sol.n, c.sol.amplitude) {
            let label = if c.stroke == Stroke::Dashed {
                format!("slope −{n:.2} (linear)")
            } else {
                format!("slope −{n:.2} ({})", c.label)
            };
            let pts = [10.0, R_FAR]
                .iter()
                .map(|&r| (r, 0.5 * a * r.powf(-n)))
                .collect();
            p.curve(Curve::new(label, Stroke::Dotted, pts));
        }
    }
    Ok(p)
}

/// fig:cell_fields (b): the far-field exponent `n(eta)`, with its `eta -> 0` law.
fn exponent_panel() -> Result<Plot, FigureError> {
    let mut p = Plot::new(
        "fig-cell_fields-b.svg",
        "fig:cell_fields (b) — far-field exponent n(η)",
        Axis::log("η", 0.001, 1.0),
        Axis::lin("n", 0.0, 1.05),
        Legend::UpperLeft,
    );
    let etas: Vec<f64> = (0..=150)
        .map(|i| 10f64.powf(-3.0 + 3.0 * i as f64 / 150.0))
        .collect();
    let pts = etas
        .iter()
        .map(|&eta| Ok((eta, exponent(eta)?)))
        .collect::<Result<Vec<_>, FigureError>>()?;
    p.curve(Curve::new("n(η)", Stroke::Solid(0), pts));
    let asym = etas
        .iter()
        .map(|&eta| (eta, crate::analytic::eta_laws::n_small_eta(eta)))
        .collect();
    p.curve(Curve::new(
        "b*²(1 + 2b*²/7), b*⁵ = 15πη/64 (η → 0)",
        Stroke::Dotted,
        asym,
    ));
    Ok(p)
}

/// Build every panel of section 4.
fn plots() -> Result<Vec<Plot>, FigureError> {
    let eta_laws = ETAS
        .iter()
        .map(|&eta| Ok((PaperLaw::new(eta, EPS_FIXED)?, eta_label(eta))))
        .collect::<Result<Vec<_>, FigureError>>()?;
    let eps_laws = EPS_STARS
        .iter()
        .map(|&es| Ok((PaperLaw::new(ETA_FIXED, es)?, eps_label(es))))
        .collect::<Result<Vec<_>, FigureError>>()?;
    let by_eta = family(&eta_laws, Outer::Infinite)?;
    let by_eps = family(&eps_laws, Outer::Infinite)?;
    let fixed = family(&eta_laws, Outer::Fixed(R_OUT))?;
    let base = PaperLaw::new(ETA_FIXED, EPS_FIXED)?;
    let mut by_uc = CONTRACTIONS
        .iter()
        .enumerate()
        .map(|(i, &uc)| {
            solve(
                base,
                uc,
                Outer::Infinite,
                format!("u_c/R_c = {uc}"),
                Stroke::Solid(i),
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    by_uc.push(solve(
        PaperLaw::material_linear(),
        UC_FIXED,
        Outer::Infinite,
        format!("{LINEAR_LABEL}, u_c/R_c = {UC_FIXED}"),
        Stroke::Dashed,
    )?);

    let r = || Axis::log(R_LABEL, 1.0, R_SHOW);
    let k = || Axis::lin_auto("k = λ_r/λ_φ");
    let dc = |f: &CellFields, i: usize| f.c_rr[i] - f.c_pp[i];
    let dc_label = "C_rr − C_φφ";

    let mut out = vec![displacement(&by_eta)?, exponent_panel()?];

    let mut tr = Plot::new(
        "fig-cell_fields-c.svg",
        "fig:cell_fields (c) — boundary traction, ε* = 0.3",
        Axis::lin("u_c/R_c", 0.0, 0.4),
        Axis::lin_auto("Σ_rr(R_c)/ρ₀c₀"),
        Legend::UpperLeft,
    );
    for c in &by_eta {
        tr.curve(Curve::new(c.label.clone(), c.stroke, traction(&c.law)?));
    }
    out.push(tr);

    out.push(panel(
        "fig-cell_fields-d.svg",
        "fig:cell_fields (d) — anisotropy k, ε* = 0.3, u_c/R_c = 0.3",
        r(),
        k(),
        Legend::UpperRight,
        &by_eta,
        |f, i| (f.r[i], f.k[i]),
    ));
    out.push(panel(
        "fig-cell_fields-e.svg",
        "fig:cell_fields (e) — anisotropy k, η = 0.05, u_c/R_c = 0.3",
        r(),
        k(),
        Legend::UpperRight,
        &by_eps,
        |f, i| (f.r[i], f.k[i]),
    ));
    out.push(panel(
        "fig-cell_fields-f.svg",
        "fig:cell_fields (f) — anisotropy k, η = 0.05, ε* = 0.3",
        r(),
        k(),
        Legend::UpperRight,
        &by_uc,
        |f, i| (f.r[i], f.k[i]),
    ));
    out.push(panel(
        "fig-cell_fixed-a.svg",
        "fig:cell_fixed (a) — |u_r|/R_c, disc fixed at 55 R_c, u_c/R_c = 0.3, ε* = 0.3",
        Axis::log(R_LABEL, 1.0, R_OUT),
        Axis::log("|u_r|/R_c", 1e-3, 0.5),
        Legend::LowerLeft,
        &fixed,
        |f, i| (f.r[i], f.u[i].abs()),
    ));
    out.push(panel(
        "fig-cell_fixed-b.svg",
        "fig:cell_fixed (b) — anisotropy k, disc fixed at 55 R_c, u_c/R_c = 0.3, ε* = 0.3",
        Axis::log(R_LABEL, 1.0, R_OUT),
        k(),
        Legend::UpperRight,
        &fixed,
        |f, i| (f.r[i], f.k[i]),
    ));
    out.push(panel(
        "fig-cell_order-a.svg",
        "fig:cell_order (a) — nematic order S, u_c/R_c = 0.3, ε* = 0.3",
        r(),
        Axis::log_auto("S"),
        Legend::LowerLeft,
        &by_eta,
        |f, i| (f.r[i], f.s[i]),
    ));
    out.push(panel(
        "fig-cell_order-b.svg",
        "fig:cell_order (b) — density excess ρ/ρ₀ − 1",
        r(),
        Axis::log_auto("ρ/ρ₀ − 1"),
        Legend::LowerLeft,
        &by_eta,
        |f, i| (f.r[i], f.rho_excess[i]),
    ));
    out.push(panel(
        "fig-cell_order-c.svg",
        "fig:cell_order (c) — buckled fraction f_b",
        r(),
        Axis::lin("f_b", 0.0, 1.0),
        Legend::LowerRight,
        &by_eta,
        |f, i| (f.r[i], f.fb[i]),
    ));
    out.push(panel(
        "fig-cell_order-d.svg",
        "fig:cell_order (d) — density ratio vs order, traced in R",
        Axis::lin_auto("S"),
        Axis::lin_auto("ρ/ρ₀"),
        Legend::UpperLeft,
        &by_eta,
        |f, i| (f.s[i], f.rho[i]),
    ));
    out.push(panel(
        "fig-cell_modulus-a.svg",
        "fig:cell_modulus (a) — moduli difference, ε* = 0.3, u_c/R_c = 0.3",
        r(),
        Axis::lin_auto(dc_label),
        Legend::UpperRight,
        &by_eta,
        move |f, i| (f.r[i], dc(f, i)),
    ));
    out.push(panel(
        "fig-cell_modulus-b.svg",
        "fig:cell_modulus (b) — moduli difference, η = 0.05, u_c/R_c = 0.3",
        r(),
        Axis::lin_auto(dc_label),
        Legend::UpperRight,
        &by_eps,
        move |f, i| (f.r[i], dc(f, i)),
    ));
    out.push(panel(
        "fig-cell_modulus-c.svg",
        "fig:cell_modulus (c) — moduli difference vs order, ε* = 0.3",
        Axis::lin_auto("S"),
        Axis::lin_auto(dc_label),
        Legend::UpperLeft,
        &by_eta,
        move |f, i| (f.s[i], dc(f, i)),
    ));
    out.push(panel(
        "fig-cell_modulus-d.svg",
        "fig:cell_modulus (d) — moduli difference vs order, η = 0.05",
        Axis::lin_auto("S"),
        Axis::lin_auto(dc_label),
        Legend::UpperLeft,
        &by_eps,
        move |f, i| (f.s[i], dc(f, i)),
    ));
    Ok(out)
}

/// Render the panels of section 4 into `dir`: fig:cell_fields (a–f), fig:cell_fixed (a, b),
/// fig:cell_order (a–d) and fig:cell_modulus (a–d).
///
/// # Errors
/// As [`super::render_all`].
pub fn render_cell(dir: &Path) -> Result<Vec<Manifest>, FigureError> {
    std::fs::create_dir_all(dir)?;
    write_all(dir, &plots()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The small-eta guide of the n(eta) panel is the library's law: at the smallest eta drawn
    /// it is within 1 % of n (the earlier form `(3 pi eta/16)^(2/5)`, drawn before, is 8.5 % low).
    #[test]
    fn exponent_panel_draws_the_right_small_eta_law() {
        let p = exponent_panel().unwrap();
        let (n, guide) = (&p.curves[0].points, &p.curves[1].points);
        let (eta, g) = guide[0];
        assert_eq!(n[0].0, eta);
        assert!((g / n[0].1 - 1.0).abs() < 0.01, "guide {g} vs n {}", n[0].1);
        assert_eq!(g, crate::analytic::eta_laws::n_small_eta(eta));
    }
}
