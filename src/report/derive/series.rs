//! Topic `series`: the small-stretch Taylor series of `nu`, `lx`, `rho`, `E_zz`
//! (`asymptotic::series::small_stretch_series`).

use super::Eval;
use super::doc::{Check, Values, num, opaque, tex_num};
use crate::analytic::small_strain::{e0_zz, nu_c};
use crate::asymptotic::series::small_stretch_series;
use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::problems::uniaxial::{Stretch, solve_uniaxial};

const ORDER: usize = 6;

const NAMES: [[&str; 7]; 4] = [
    ["nu_0", "nu_1", "nu_2", "nu_3", "nu_4", "nu_5", "nu_6"],
    ["lx_0", "lx_1", "lx_2", "lx_3", "lx_4", "lx_5", "lx_6"],
    [
        "rho_0", "rho_1", "rho_2", "rho_3", "rho_4", "rho_5", "rho_6",
    ],
    ["ez_0", "ez_1", "ez_2", "ez_3", "ez_4", "ez_5", "ez_6"],
];

fn horner(c: &[f64], e: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * e + k)
}

pub(crate) fn evaluate(law: &PaperLaw, kernel: Kernel) -> Result<Eval, FiberError> {
    let eta = law.eta();
    let s = small_stretch_series(law, kernel, ORDER)?;
    let s8 = small_stretch_series(law, kernel, 8)?;
    let finite = |x: &crate::asymptotic::series::SmallStretchSeries| {
        x.nu.iter()
            .chain(&x.lambda_x)
            .chain(&x.rho)
            .chain(&x.e_zz)
            .all(|c| c.is_finite())
    };
    if !(finite(&s) && finite(&s8)) {
        return Err(FiberError::Unsupported {
            what: "the series document needs coefficients in the double range, which this \
                   law's leave (they grow like nu_c^k; see `fibernet series`)",
        });
    }
    let nuc = nu_c(eta)?;
    let nu0 = s.nu[0];
    let mut v = Values::default();
    for (q, coeffs) in [&s.nu, &s.lambda_x, &s.rho, &s.e_zz].iter().enumerate() {
        for j in 0..=ORDER {
            // The natural size of the j-th coefficient is (1 + nu_c)^j; a coefficient that
            // vanishes (nu_1 of the linear law) prints as its rounding bound.
            v.resid(NAMES[q][j], coeffs[j], (1.0 + nu0.abs()).powi(j as i32 + 1));
        }
    }
    let cap = (0.1 * law.eps_star()).min(0.1 / (1.0 + nuc));
    let strains: Vec<f64> = [opaque(1e-3), opaque(1e-2), opaque(2e-2)]
        .iter()
        .map(|&e: &f64| e.min(cap))
        .collect();
    v.resid("id_nu", nu0 - nuc, nuc)
        .resid("id_e", s.e_zz[0] - e0_zz(eta)?, s.e_zz[0])
        .resid("id_rho1", s.rho[1] - (nu0 - 1.0), 1.0 + nu0)
        .resid(
            "id_rho2",
            s.rho[2] - (s.nu[1] + nu0 * nu0 - nu0 + 1.0),
            1.0 + s.nu[1].abs() + nu0 * nu0,
        )
        .resid("id_lx", s.lambda_x[1] + nu0, nu0)
        .text(
            "strains",
            strains
                .iter()
                .map(|&e| format!("`{}`", num(e)))
                .collect::<Vec<_>>()
                .join(", "),
        );
    let mut checks = Vec::new();
    for &e in &strains {
        let p = solve_uniaxial(law, kernel, Stretch::Strain(e))?;
        let tail = |c: &[f64]| (c[7] * e.powi(7)).abs() + (c[8] * e.powi(8)).abs();
        for (name, coeffs, c8, value, round) in [
            (
                r"$\nu$",
                &s.nu,
                &s8.nu,
                p.nu,
                1e-14 / e * p.nu.abs().max(1.0),
            ),
            (
                r"$E_{zz}$",
                &s.e_zz,
                &s8.e_zz,
                p.e_zz,
                1e-14 / e * p.e_zz.abs(),
            ),
            (r"$\rho/\rho_0$", &s.rho, &s8.rho, p.rho, 1e-14 * p.rho),
        ] {
            checks.push(Check::abs(
                &format!(r"{name} at $e = {}$", tex_num(e)),
                horner(coeffs, e),
                value,
                3.0 * tail(c8) + round,
                "next two terms, rounding",
            ));
        }
    }
    for j in [0, 3, ORDER] {
        checks.push(Check::rel(
            &format!(r"$\nu_{j}$ of the order-8 series"),
            s.nu[j],
            s8.nu[j],
            1e-10,
            "rounding",
        ));
    }
    Ok(Eval { values: v, checks })
}
