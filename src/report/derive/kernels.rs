//! Topic `kernels`: the virial and unit-direction stress kernels (MODEL.md §3), why they share the
//! small-strain results, and why the paper's quoted cell values need the unit kernel.

use super::Eval;
use super::doc::{Check, Values, num, opaque};
use crate::error::FiberError;
use crate::kernel::stress::{Kernel, tangent_stiffness};
use crate::law::PaperLaw;
use crate::problems::cell::{CellLoad, CellOptions, CellSolution, Outer, solve_cell};
use std::sync::OnceLock;

fn cell(law: &PaperLaw, kernel: Kernel, uc: f64) -> Result<CellSolution, FiberError> {
    let opts = CellOptions {
        points: 1,
        r_max: 1.0,
        ..Default::default()
    };
    solve_cell(
        law,
        kernel,
        CellLoad::Contraction(uc),
        Outer::Infinite,
        &opts,
    )
}

/// `(lambda_r, k, S)` at the cell of the paper's three cases, unit then virial kernel.
type Cases = [[[f64; 3]; 2]; 3];

fn paper_cases() -> Result<&'static Cases, FiberError> {
    static CASES: OnceLock<Result<Cases, String>> = OnceLock::new();
    CASES
        .get_or_init(|| {
            let laws = [
                PaperLaw::new(0.05, 0.3).map_err(|e| e.to_string())?,
                PaperLaw::new(1.0, 0.3).map_err(|e| e.to_string())?,
                PaperLaw::material_linear(),
            ];
            let mut out = [[[0.0; 3]; 2]; 3];
            for (i, law) in laws.iter().enumerate() {
                for (j, kernel) in [Kernel::Unit, Kernel::Virial].into_iter().enumerate() {
                    let c = cell(law, kernel, opaque(0.3)).map_err(|e| e.to_string())?;
                    out[i][j] = [c.lambda_r_c(), c.k_c(), c.s_c()];
                }
            }
            Ok(out)
        })
        .as_ref()
        .map_err(|_| FiberError::NoConvergence {
            solver: "the paper's cells of topic kernels",
            reason: "a cell solve failed".into(),
        })
}

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let _ = kernel; // the topic compares both kernels
    let uc = opaque(0.3_f64).min(0.1 * law.eps_star());
    let cv = cell(law, Kernel::Virial, uc)?;
    let cu = cell(law, Kernel::Unit, uc)?;
    let h = opaque(1e-9_f64).min(1e-5 * law.eps_star());
    let two = |a: f64, b: f64| format!("`{}`, `{}`", num(a), num(b));
    let mut v = Values::default();
    v.num("u_c", uc)
        .text("lr_both", two(cv.lambda_r_c(), cu.lambda_r_c()))
        .text("k_both", two(cv.k_c(), cu.k_c()))
        .text("s_both", two(cv.s_c(), cu.s_c()))
        .text("t_both", two(cv.traction, cu.traction));
    let mut checks = Vec::new();
    if h >= 1e-13 {
        let tv = tangent_stiffness(law, Kernel::Virial, 1.0 + h, 1.0 - h)?;
        let tu = tangent_stiffness(law, Kernel::Unit, 1.0 + h, 1.0 - h)?;
        v.text("c_both", two(tv[0][0], tu[0][0]));
        checks.push(Check::rel(
            r"$C_{1111}$: unit vs virial kernel (step 2)",
            tv[0][0],
            tu[0][0],
            100.0 * h + 1e-12,
            r"$O(h)$",
        ));
    } else {
        v.text("c_both", "(not evaluated: $h < 10^{-13}$)");
    }
    let cases = paper_cases()?;
    let keys_k = [
        ["const_k1_u", "const_k1_v"],
        ["const_k2_u", "const_k2_v"],
        ["const_k3_u", "const_k3_v"],
    ];
    for i in 0..3 {
        v.num(keys_k[i][0], cases[i][0][1])
            .num(keys_k[i][1], cases[i][1][1]);
    }
    v.num("const_l1_u", cases[0][0][0])
        .num("const_l1_v", cases[0][1][0])
        .num("const_l3_u", cases[2][0][0])
        .num("const_l3_v", cases[2][1][0])
        .num("const_s1_u", cases[0][0][2])
        .num("const_s1_v", cases[0][1][2])
        .num("const_s3_u", cases[2][0][2])
        .num("const_s3_v", cases[2][1][2]);
    // The paper quotes lambda_r(Rc) to two decimals and k, S as they follow from that rounded
    // lambda_r (k = lambda_r/lambda_phi, lambda_phi = 0.7): their tolerances are the intervals
    // that lambda_r +- 0.005 implies.
    let tol_l = 0.005;
    let tol_k = tol_l / 0.7;
    let tol_s = |k: f64| 2.0 * tol_k / ((k + 1.0) * (k + 1.0)) + 0.005;
    let q = |name: &str, want: f64, got: f64, tol: f64, why: &str| {
        Check::abs(name, want, got, tol, why)
    };
    let why_l = "the quoted rounding";
    let why_k = r"$\pm0.005/\lambda_\phi$ from the quoted $\lambda_r$";
    let why_s = r"that $k$ interval, and $\pm0.005$";
    checks.extend([
        q(
            r"unit: $\lambda_r(R_c)$, $\eta = 0.05$ (paper: 1.07)",
            1.07,
            cases[0][0][0],
            tol_l,
            why_l,
        ),
        q(
            r"unit: $\lambda_r(R_c)$, material-linear (paper: 1.33)",
            1.33,
            cases[2][0][0],
            tol_l,
            why_l,
        ),
        q(
            r"unit: $k(R_c)$, $\eta = 0.05$, $\varepsilon^\ast = 0.3$ (paper: 1.53)",
            1.53,
            cases[0][0][1],
            tol_k,
            why_k,
        ),
        q(
            r"unit: $k(R_c)$, $\eta = 1$, $\varepsilon^\ast = 0.3$ (paper: 1.66)",
            1.66,
            cases[1][0][1],
            tol_k,
            why_k,
        ),
        q(
            r"unit: $k(R_c)$, material-linear (paper: 1.90)",
            1.90,
            cases[2][0][1],
            tol_k,
            why_k,
        ),
        q(
            r"unit: $S(R_c)$, $\eta = 0.05$ (paper: 0.21)",
            0.21,
            cases[0][0][2],
            tol_s(1.53),
            why_s,
        ),
        q(
            r"unit: $S(R_c)$, material-linear (paper: 0.31)",
            0.31,
            cases[2][0][2],
            tol_s(1.9),
            why_s,
        ),
    ]);
    for (i, want) in [1.5187, 1.6419, 1.8205].into_iter().enumerate() {
        checks.push(Check::abs(
            &format!(r"virial: $k(R_c)$, case {} vs `tools/ref_cell.py`", i + 1),
            want,
            cases[i][1][1],
            5e-5,
            "its rounding",
        ));
    }
    Ok(Eval { values: v, checks })
}
