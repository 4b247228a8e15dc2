//! `fibernet stress`, `fibernet shear`, `fibernet extension`: general deformation gradients in
//! two and three dimensions.

use super::output::{self, Format};
use super::{LawArgs, UserError, parse_positive};
use clap::Args;
use fibernet::{Dim, Rheometer, RheometerPoint, StressState};
use serde_json::{Map, Value};

/// `fibernet stress`.
#[derive(Args, Debug)]
pub struct StressArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Dimension of the network: 2 (circle) or 3 (sphere).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
    dim: u32,
    /// The deformation gradient, rows separated by ';', entries by ',': "F11,F12;F21,F22"
    /// (3 x 3 with --dim 3).
    #[arg(long, allow_hyphen_values = true)]
    deformation: String,
    /// Also print the tangent dP_iJ/dF_kL of the first Piola stress (the Hessian of W for the
    /// virial kernel); JSON key `tangent`, nested as [i][J][k][L].
    #[arg(long)]
    tangent: bool,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

/// `fibernet shear` and `fibernet extension`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("point").required(true).args(["gamma", "sweep"])))]
pub struct RheometerArgs {
    #[command(flatten)]
    law: LawArgs,
    /// Dimension of the network: 2 (circle) or 3 (sphere).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=3))]
    dim: u32,
    /// The deformation parameter (shear: any finite number; extension: a stretch > 0).
    #[arg(long, value_parser = super::parse_f64, allow_negative_numbers = true)]
    gamma: Option<f64>,
    /// Sweep of N points: gamma = G i/N (shear) or 1 + (G - 1) i/N (extension), i = 1..N.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1_000_000), requires = "max_gamma")]
    sweep: Option<u32>,
    /// Largest gamma of a sweep (> 0).
    #[arg(long = "max-gamma", value_parser = parse_positive, allow_negative_numbers = true)]
    max_gamma: Option<f64>,
    /// Output format.
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Print one JSON document (same as --format json).
    #[arg(long, conflicts_with = "format")]
    json: bool,
}

fn dim_of(d: u32) -> Dim {
    if d == 3 { Dim::Three } else { Dim::Two }
}

/// "a,b;c,d" as rows of numbers, `n` x `n`.
fn parse_matrix(text: &str, n: usize) -> Result<Vec<Vec<f64>>, UserError> {
    let shape = if n == 2 {
        "\"F11,F12;F21,F22\""
    } else {
        "\"F11,F12,F13;F21,F22,F23;F31,F32,F33\""
    };
    let bad = |why: String| {
        UserError(format!(
            "--deformation must be {n} x {n} as {shape} (--dim {n}): {why}"
        ))
    };
    let rows: Vec<&str> = text.split(';').collect();
    if rows.len() != n {
        return Err(bad(format!("got {} rows", rows.len())));
    }
    let mut m = Vec::with_capacity(n);
    for (i, r) in rows.iter().enumerate() {
        let vals: Vec<&str> = r.split(',').collect();
        if vals.len() != n {
            return Err(bad(format!("row {} has {} entries", i + 1, vals.len())));
        }
        let mut row = Vec::with_capacity(n);
        for v in vals {
            let x: f64 = v
                .trim()
                .parse()
                .map_err(|_| bad(format!("'{}' is not a number", v.trim())))?;
            if !x.is_finite() {
                return Err(bad(format!("'{}' is not finite", v.trim())));
            }
            row.push(x);
        }
        m.push(row);
    }
    Ok(m)
}

fn matrix_lines(name: &str, m: &[Vec<f64>]) -> String {
    let mut s = String::new();
    for (i, row) in m.iter().enumerate() {
        let label = if i == 0 { name } else { "" };
        let cells: Vec<String> = row.iter().map(|x| format!("{x:>24.16e}")).collect();
        s.push_str(&format!("{label:<22}{}\n", cells.join(" ")));
    }
    s
}

fn render_state(st: &StressState) -> String {
    let mut s = String::new();
    s.push_str(&format!("{:<22}{}\n", "dim", st.dim));
    s.push_str(&matrix_lines("deformation F", &st.deformation));
    s.push_str(&format!("{:<22}{:.16e}\n", "J = det F", st.j));
    s.push_str(&format!("{:<22}{:.16e}\n", "energy W", st.energy));
    s.push_str(&matrix_lines("piola P = dW/dF", &st.piola));
    s.push_str(&matrix_lines("cauchy sigma", &st.cauchy));
    s.push_str(&matrix_lines(
        "principal stretches",
        std::slice::from_ref(&st.principal_stretches),
    ));
    s.push_str(&matrix_lines(
        "principal cauchy",
        std::slice::from_ref(&st.principal_cauchy),
    ));
    s.push_str(&format!("{:<22}{:.16e}\n", "buckled fraction fb", st.fb));
    s.push_str(
        "# stresses in units of rho0 c0 (fiber density times the small-strain fiber stiffness; \
         saenopy's law: times k); W per reference area (2D) or volume (3D)\n",
    );
    s
}

/// The tangent as an `n^2 x n^2` table: row `(i, J)`, column `(k, L)`.
fn render_tangent(t: &[Vec<Vec<Vec<f64>>>]) -> String {
    const AX: [&str; 3] = ["x", "y", "z"];
    let n = t.len();
    let mut s = String::from("# tangent A = dP_iJ/dF_kL: row iJ, column kL\n");
    let head: Vec<String> = (0..n * n)
        .map(|c| format!("{:>24}", format!("kL = {}{}", AX[c / n], AX[c % n])))
        .collect();
    s.push_str(&format!("{:<22}{}\n", "", head.join(" ")));
    for r in 0..n * n {
        let (i, jj) = (r / n, r % n);
        let cells: Vec<String> = (0..n * n)
            .map(|c| format!("{:>24.16e}", t[i][jj][c / n][c % n]))
            .collect();
        s.push_str(&format!(
            "{:<22}{}\n",
            format!("iJ = {}{}", AX[i], AX[jj]),
            cells.join(" ")
        ));
    }
    s
}

/// `fibernet stress`.
pub fn stress(args: StressArgs, out: &mut String) -> Result<(), UserError> {
    let model = args.law.model()?;
    let f = parse_matrix(&args.deformation, args.dim as usize)?;
    let st = model.stress_state(&f)?;
    let tangent = if args.tangent {
        Some(model.piola_tangent(&f)?)
    } else {
        None
    };
    if args.json {
        let mut doc = serde_json::to_value(&st).map_err(|e| UserError(e.to_string()))?;
        if let (Some(t), Value::Object(m)) = (&tangent, &mut doc) {
            m.insert("tangent".into(), serde_json::json!(t));
        }
        out.push_str(&output::json(&doc));
    } else {
        out.push_str(&render_state(&st));
        if let Some(t) = &tangent {
            out.push_str(&render_tangent(t));
        }
    }
    Ok(())
}

/// A rheometer point as a flat row (matrices flattened as `cauchy_xy` ...).
fn flat(p: &RheometerPoint) -> Map<String, Value> {
    const AX: [&str; 3] = ["x", "y", "z"];
    let mut m = Map::new();
    m.insert("gamma".into(), p.gamma.into());
    m.insert("energy".into(), p.energy.into());
    m.insert("dw_dgamma".into(), p.dw_dgamma.into());
    for (name, mat) in [("cauchy", &p.cauchy), ("piola", &p.piola)] {
        for (i, row) in mat.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if name == "cauchy" && j < i {
                    continue; // symmetric
                }
                m.insert(format!("{name}_{}{}", AX[i], AX[j]), (*v).into());
            }
        }
    }
    m.insert("fb".into(), p.fb.into());
    m
}

/// `fibernet shear`, `fibernet extension`.
pub fn rheometer(args: RheometerArgs, kind: Rheometer, out: &mut String) -> Result<(), UserError> {
    let model = args.law.model()?;
    let dim = dim_of(args.dim);
    let format = if args.json {
        Format::Json
    } else {
        args.format.unwrap_or(Format::Table)
    };
    let gammas: Vec<f64> = match (args.gamma, args.sweep, args.max_gamma) {
        (Some(g), _, _) => vec![g],
        (None, Some(n), Some(g)) => (1..=n)
            .map(|i| {
                let t = i as f64 / n as f64;
                match kind {
                    Rheometer::Shear => g * t,
                    Rheometer::Extension => 1.0 + (g - 1.0) * t,
                }
            })
            .collect(),
        _ => unreachable!("clap requires --gamma or --sweep with --max-gamma"),
    };
    let pts = gammas
        .iter()
        .map(|&g| model.rheometer(dim, kind, g))
        .collect::<Result<Vec<_>, _>>()?;
    if args.gamma.is_some() {
        out.push_str(&match format {
            Format::Json => output::json(&pts[0]),
            f => output::rows(&[flat(&pts[0])], f, |_| true),
        });
        return Ok(());
    }
    out.push_str(&match format {
        Format::Json => output::json_list("points", &pts),
        f => output::rows(&pts.iter().map(flat).collect::<Vec<_>>(), f, |_| true),
    });
    Ok(())
}
