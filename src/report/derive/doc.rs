//! What the topics share: the values a topic hands to its template, the cross-checks, the
//! template filler with named placeholders, number formatting at a fixed number of significant
//! digits, and the quadratures of the cross-checks.

use crate::error::FiberError;
use crate::kernel::stress::Kernel;
use crate::law::PaperLaw;
use crate::numeric::quadrature::gauss_legendre;
use crate::problems::uniaxial::{Stretch, UniaxialPoint, solve_uniaxial};

/// Significant digits of every number a document prints. Ten digits are far above what the
/// cross-checks resolve and far below the last bits of a double, so that the committed documents
/// do not depend on a machine's libm.
pub(crate) const DIGITS: usize = 10;

/// `x` at [`DIGITS`] significant digits, trailing zeros dropped: plain for `1e-4 <= |x| < 1e7`,
/// exponent form (`1.5e-12`) otherwise; `inf`, `-inf`, `NaN` as such.
pub(crate) fn num(x: f64) -> String {
    sig(x, DIGITS)
}

/// `x` at `digits` significant digits (see [`num`]).
pub(crate) fn sig(x: f64, digits: usize) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return "0".into();
    }
    let e = format!("{:.*e}", digits - 1, x);
    let (mant, exp) = e.split_once('e').expect("exponent form");
    let exp: i32 = exp.parse().expect("an integer exponent");
    let trim = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if (-4..7).contains(&exp) {
        let decimals = (digits as i32 - 1 - exp).max(0) as usize;
        trim(&format!("{:.*}", decimals, x))
    } else {
        format!("{}e{exp}", trim(mant))
    }
}

/// [`num`] for LaTeX math: the exponent form becomes `m\times10^{k}`.
pub(crate) fn tex_num(x: f64) -> String {
    let s = num(x);
    match s.split_once('e') {
        Some(("1", k)) => format!("10^{{{k}}}"),
        Some(("-1", k)) => format!("-10^{{{k}}}"),
        Some((m, k)) => format!("{m}\\times10^{{{k}}}"),
        None => s,
    }
}

/// The law's `eps*` in LaTeX: a number or `\infty`.
pub(crate) fn eps_tex(law: &PaperLaw) -> String {
    if law.eps_star().is_finite() {
        tex_num(law.eps_star())
    } else {
        r"\infty".into()
    }
}

/// The kernel in words.
pub(crate) fn kernel_name(kernel: Kernel) -> &'static str {
    match kernel {
        Kernel::Virial => r"virial, $T\,m_im_j/\lvert m\rvert$",
        Kernel::Unit => r"unit-direction, $T\,m_im_j/\lvert m\rvert^2$",
    }
}

/// One cross-check: a closed form against an independent numerical value, with the tolerance it
/// must meet and what sets that tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// What is compared (Markdown with LaTeX).
    pub quantity: String,
    /// The closed-form (or asymptotic) value.
    pub closed: f64,
    /// The numerical value.
    pub numeric: f64,
    /// The largest accepted `|numeric - closed|`.
    pub tolerance: f64,
    /// Whether [`Check::tolerance`] was given relative to `|closed|` (printed that way).
    pub relative: bool,
    /// What sets the size of the difference (rounding, a truncation order, ...).
    pub expected: String,
}

impl Check {
    /// A check with the tolerance `rtol |closed|`.
    pub(crate) fn rel(
        quantity: &str,
        closed: f64,
        numeric: f64,
        rtol: f64,
        expected: &str,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            closed,
            numeric,
            tolerance: rtol * closed.abs(),
            relative: true,
            expected: expected.into(),
        }
    }

    /// A check with the absolute tolerance `atol`.
    pub(crate) fn abs(
        quantity: &str,
        closed: f64,
        numeric: f64,
        atol: f64,
        expected: &str,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            closed,
            numeric,
            tolerance: atol,
            relative: false,
            expected: expected.into(),
        }
    }

    /// Whether the difference is within the tolerance (false for any NaN or infinity).
    pub fn passes(&self) -> bool {
        self.closed.is_finite()
            && self.numeric.is_finite()
            && (self.numeric - self.closed).abs() <= self.tolerance
    }

    /// The difference as printed: relative (to `|closed|`) or absolute, at two digits when it is
    /// resolved, and as a bound `< 1e-k` at the level of rounding, where its digits would depend
    /// on the machine.
    fn difference(&self) -> String {
        let d = self.numeric - self.closed;
        if !d.is_finite() {
            return num(d);
        }
        let x = if self.relative && self.closed != 0.0 {
            d / self.closed.abs()
        } else {
            d
        };
        let a = x.abs();
        if a < 1e-14 {
            return "< 1e-14".into();
        }
        if a < 1e-8 {
            let k = (-a.log10()).floor() as i32;
            return format!("< 1e-{k}");
        }
        sig(x, 2)
    }

    /// One row of a check table (optionally led by the set name).
    fn row(&self, set: Option<&str>) -> String {
        let tol = if self.relative && self.closed != 0.0 {
            sig(self.tolerance / self.closed.abs(), 1)
        } else {
            sig(self.tolerance, 1)
        };
        let lead = set.map(|s| format!("`{s}` | ")).unwrap_or_default();
        // A value far below an absolute tolerance is rounding noise: print its bound.
        let shown = |x: f64| {
            if !self.relative && x != 0.0 && x.abs() < 0.01 * self.tolerance {
                format!("< `{}`", sig(0.01 * self.tolerance, 1))
            } else {
                format!("`{}`", num(x))
            }
        };
        format!(
            "| {lead}{} | {} | {} | {} | {}{} | {} | {} |",
            self.quantity,
            shown(self.closed),
            shown(self.numeric),
            self.difference(),
            tol,
            if self.relative { " (rel.)" } else { "" },
            self.expected,
            if self.passes() { "yes" } else { "**no**" }
        )
    }
}

/// The check table of one or more parameter sets.
pub(crate) fn check_table(sets: &[(&str, &[Check])]) -> String {
    let many = sets.len() > 1;
    let mut s = String::new();
    if many {
        s.push_str("| set ");
    }
    s.push_str(
        "| quantity | closed form | numerics | difference | tolerance | set by | passes |\n|",
    );
    if many {
        s.push_str("---|");
    }
    s.push_str("---|---|---|---|---|---|---|\n");
    for (name, checks) in sets {
        for c in *checks {
            s.push_str(&c.row(many.then_some(*name)));
            s.push('\n');
        }
    }
    s.pop();
    s
}

/// A residual that vanishes up to rounding (an identity evaluated), in a code span: its digits
/// would depend on the machine, so below `1e-12 scale` it prints as the bound `< 1e-k` relative
/// to `scale`.
pub(crate) fn resid(x: f64, scale: f64) -> String {
    let rel = x.abs() / scale.abs();
    if rel.is_finite() && rel < 1e-12 {
        let k = if rel < 1e-14 {
            14
        } else {
            (-rel.log10()).floor() as i32
        };
        let what = if scale.abs() == 1.0 {
            String::new()
        } else {
            format!(" × `{}`", num(scale.abs()))
        };
        return format!("< 1e-{k}{what}");
    }
    format!("`{}`", num(x))
}

/// The named values one topic hands to its template at one law, in order of insertion.
#[derive(Debug, Default, Clone)]
pub(crate) struct Values {
    entries: Vec<(&'static str, String)>,
}

impl Values {
    /// A number, printed by [`num`] in a code span.
    pub(crate) fn num(&mut self, name: &'static str, x: f64) -> &mut Self {
        self.text(name, format!("`{}`", num(x)))
    }

    /// A residual that vanishes up to rounding (an identity evaluated): its digits would depend on
    /// the machine, so below `1e-12 scale` it prints as the bound `< 1e-k` relative to `scale`.
    pub(crate) fn resid(&mut self, name: &'static str, x: f64, scale: f64) -> &mut Self {
        self.text(name, resid(x, scale))
    }

    /// A number for LaTeX math (no code span), printed by [`tex_num`].
    pub(crate) fn tex(&mut self, name: &'static str, x: f64) -> &mut Self {
        self.text(name, tex_num(x))
    }

    /// Text.
    pub(crate) fn text(&mut self, name: &'static str, s: impl Into<String>) -> &mut Self {
        // Short names such as `n` or `k` are LaTeX groups in the templates (`R^{n}`).
        debug_assert!(
            name.len() >= 3 || name.contains('_'),
            "placeholder name {name:?} is too short"
        );
        self.entries.push((name, s.into()));
        self
    }

    pub(crate) fn get(&self, name: &str) -> Option<&str> {
        self.entries
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }

    pub(crate) fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.entries.iter().map(|(n, _)| *n)
    }
}

/// Whether `name` is a placeholder name: a lower-case letter, then lower-case letters, digits
/// and underscores.
fn is_name(name: &str) -> bool {
    let mut c = name.chars();
    c.next().is_some_and(|f| f.is_ascii_lowercase())
        && c.all(|x| x.is_ascii_lowercase() || x.is_ascii_digit() || x == '_')
}

/// Fill the named placeholders `{name}` of `template` from the values of one or more laws.
///
/// On a table line (one that starts with `|`) a placeholder stands for one cell per law: the
/// cells are joined by ` | `. Elsewhere, and for a name that starts with `const_` (a value that
/// does not depend on the law), it must have the same value at every law and is written once. A `{word}` whose
/// name no law defines is left as it is (it is LaTeX, such as `E^0_{zz}`), unless it contains an
/// underscore, which LaTeX groups in these templates never do: that is a missing value.
///
/// # Errors
/// [`FiberError::InvalidLaw`] (a defect of the template, named in the message) for a missing
/// value, a value no placeholder uses, or a prose placeholder that differs between laws.
pub(crate) fn fill(template: &str, laws: &[Values]) -> Result<String, FiberError> {
    let bad = |what: String| FiberError::InvalidLaw {
        what: format!("derivation template: {what}"),
    };
    let mut used: Vec<&str> = Vec::new();
    let mut out = String::with_capacity(template.len() * 2);
    for line in template.split_inclusive('\n') {
        let table = line.starts_with('|');
        let mut rest = line;
        while let Some(open) = rest.find('{') {
            out.push_str(&rest[..open]);
            let after = &rest[open + 1..];
            let Some(close) = after.find('}') else {
                out.push_str(&rest[open..]);
                rest = "";
                break;
            };
            let name = &after[..close];
            if !is_name(name) {
                out.push('{');
                rest = after;
                continue;
            }
            let cells: Vec<Option<&str>> = laws.iter().map(|v| v.get(name)).collect();
            if cells.iter().all(Option::is_none) {
                if name.contains('_') {
                    return Err(bad(format!("no value for {{{name}}}")));
                }
                out.push('{');
                rest = after;
                continue;
            }
            let cells: Vec<&str> = cells
                .into_iter()
                .map(|c| c.ok_or_else(|| bad(format!("{{{name}}} is missing at one law"))))
                .collect::<Result<_, _>>()?;
            if table && !name.starts_with("const_") {
                out.push_str(&cells.join(" | "));
            } else if cells.windows(2).all(|w| w[0] == w[1]) {
                out.push_str(cells[0]);
            } else {
                return Err(bad(format!(
                    "{{{name}}} differs between laws outside a table"
                )));
            }
            used.push(name);
            rest = &after[close + 1..];
        }
        out.push_str(rest);
    }
    for v in laws {
        for n in v.names() {
            if !used.contains(&n) {
                return Err(bad(format!("the value {{{n}}} is not used")));
            }
        }
    }
    Ok(out)
}

/// Composite Gauss–Legendre (32 nodes per panel, `panels` equal panels) of `f` over `[a, b]`.
pub(crate) fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let rule = gauss_legendre(32);
    let h = (b - a) / panels as f64;
    let half = 0.5 * h;
    let mut total = 0.0;
    for p in 0..panels {
        let mid = a + h * p as f64 + half;
        let mut s = 0.0;
        for &(x, w) in rule {
            s += w * f(mid + half * x);
        }
        total += half * s;
    }
    total
}

/// `int_0^{pi/2} f(s, c) da` with `s = sin a`, `c = cos a`, by the substitution `tan a = e^u`
/// (`da = s c du`) and composite Gauss–Legendre on unit panels in `u`. An integrand with a layer
/// of width `w` at `a = 0` or at `a = pi/2` (such as the deformed density at large `k`, whose layer
/// has width `1/k`) becomes a smooth bump at `u = ln w` or `-ln w` of unit width: `features` lists
/// the values of `u` that must lie inside the range, which extends 40 beyond them on both sides
/// (the tails are `O(e^-40)` for integrands bounded by their peak).
pub(crate) fn quad_tan(f: impl Fn(f64, f64) -> f64, features: &[f64]) -> f64 {
    let lo = features.iter().copied().fold(0.0_f64, f64::min) - 40.0;
    let hi = features.iter().copied().fold(0.0_f64, f64::max) + 40.0;
    let panels = (hi - lo).ceil() as usize;
    quad(
        |u| {
            // s = t/sqrt(1 + t^2), c = 1/sqrt(1 + t^2), t = e^u, without overflow.
            let (s, c) = if u > 0.0 {
                let r = (-u).exp();
                let q = (1.0 + r * r).sqrt();
                (1.0 / q, r / q)
            } else {
                let t = u.exp();
                let q = (1.0 + t * t).sqrt();
                (t / q, 1.0 / q)
            };
            f(s, c) * s * c
        },
        lo,
        hi,
        panels,
    )
}

/// Observed power `ln(d2/d1)/ln(x2/x1)` of a difference between two points.
pub(crate) fn rate(x1: f64, d1: f64, x2: f64, d2: f64) -> f64 {
    (d2.abs() / d1.abs()).ln() / (x2 / x1).ln()
}

/// An input the optimizer must not see as a constant. In release builds LLVM folds library calls
/// on literal arguments at compile time, with a rounding that may differ from the runtime
/// routine's; the documents are then computed the same way in every build.
pub(crate) fn opaque<T>(x: T) -> T {
    std::hint::black_box(x)
}

/// The sample deformation of the kinematic topics: the uniaxial equilibrium at the axial strain
/// `e = min(eps*/2, 1/(2 (1 + nu_c)))` (`0.15` in place of `eps*/2` without a lock), which keeps
/// `k` of order one at every law (at tiny `eta`, `nu_c` is huge and so is `k` at any fixed
/// strain). At `e = eps*/2` the reduced stretch `X = 0.5` is passed, exact.
pub(crate) fn sample_point(law: &PaperLaw, kernel: Kernel) -> Result<UniaxialPoint, FiberError> {
    let es = law.eps_star();
    let cap = 0.5 / (1.0 + crate::analytic::small_strain::nu_c(law.eta())?);
    let stretch = if es.is_finite() && 0.5 * es <= cap {
        Stretch::Reduced(opaque(0.5))
    } else if es.is_finite() {
        Stretch::Strain(cap)
    } else {
        Stretch::Strain(opaque(0.15_f64).min(cap))
    };
    solve_uniaxial(law, kernel, stretch)
}

/// The small axial strain of the small-stretch cross-checks: `1e-6`, or less where the law's own
/// scales are smaller (`1e-3 eps*`, `1e-3/nu_c`), so that the strain stays small against both.
pub(crate) fn small_strain_probe(law: &PaperLaw, nu_c: f64) -> f64 {
    1e-6_f64.min(1e-3 * law.eps_star()).min(1e-3 / nu_c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_significant_digits() {
        assert_eq!(num(1.0 / 3.0), "0.3333333333");
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-2.5e-12), "-2.5e-12");
        assert_eq!(num(44863.249553775684), "44863.24955");
        assert_eq!(num(1.2e300), "1.2e300");
        assert_eq!(num(0.00012345678901), "0.000123456789");
        assert_eq!(tex_num(1e-6), "10^{-6}");
        assert_eq!(sig(7.781082e-7, 2), "7.8e-7");
    }

    #[test]
    fn named_placeholders() {
        let mut a = Values::default();
        a.num("nu_c", 0.5).text("name", "x");
        let mut b = Values::default();
        b.num("nu_c", 2.0).text("name", "x");
        let t = "Law {name}: $E^0_{zz}$\n| $\\nu_c$ | {nu_c} |\n";
        assert_eq!(
            fill(t, &[a.clone(), b.clone()]).unwrap(),
            "Law x: $E^0_{zz}$\n| $\\nu_c$ | `0.5` | `2` |\n"
        );
        // A per-law value in prose, an unknown underscored name, an unused value: defects.
        assert!(fill("{nu_c}\n{name}", &[a.clone(), b]).is_err());
        assert!(fill("{nu_x} {nu_c} {name}", std::slice::from_ref(&a)).is_err());
        assert!(fill("{nu_c}", std::slice::from_ref(&a)).is_err());
    }

    #[test]
    fn tan_quadrature_resolves_thin_layers() {
        // int_0^{pi/2} w/(w^2 c^2 + s^2) da = pi/2 for every w (a layer of width w at a = 0).
        for w in [1.0_f64, 1e-3, 1e-9, 1e-100] {
            let v = quad_tan(|s, c| w / (w * w * c * c + s * s), &[w.ln()]);
            assert!((v - std::f64::consts::FRAC_PI_2).abs() < 1e-14, "{w}: {v}");
        }
    }

    #[test]
    fn differences_at_rounding_are_bounds() {
        let c = Check::rel("x", 1.0, 1.0 + 2.2e-16, 1e-12, "rounding");
        assert_eq!(c.difference(), "< 1e-14");
        assert!(c.passes());
        let c = Check::rel("x", 1.0, 1.0 + 3e-11, 1e-9, "");
        assert_eq!(c.difference(), "< 1e-10");
        let c = Check::rel("x", 1.0, 1.0 + 7.8e-7, 1e-5, "");
        assert_eq!(c.difference(), "7.8e-7");
        assert!(!Check::rel("x", 1.0, f64::NAN, 1.0, "").passes());
    }
}
