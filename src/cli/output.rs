//! Formatting of results. Every result type of the library derives `serde::Serialize` with the
//! command line's keys; JSON is that serialization (full precision, `null` for a value a double
//! cannot hold, its logarithm beside it), and CSV and tables are read off the same JSON values.

use clap::ValueEnum;
use serde::Serialize;
use serde_json::{Map, Value};

/// Output formats.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum Format {
    /// A readable table.
    Table,
    /// Comma-separated values with a header.
    Csv,
    /// One JSON document.
    Json,
}

/// The serialization of a result, as an ordered map of keys to values.
pub fn to_map<T: Serialize>(x: &T) -> Map<String, Value> {
    match serde_json::to_value(x).expect("results serialize") {
        Value::Object(m) => m,
        other => {
            let mut m = Map::new();
            m.insert("value".into(), other);
            m
        }
    }
}

/// Pretty JSON with a final newline.
pub fn json<T: Serialize>(x: &T) -> String {
    let mut s = serde_json::to_string_pretty(x).expect("results serialize");
    s.push('\n');
    s
}

/// `{"<key>": [ ... ]}`.
pub fn json_list<T: Serialize>(key: &str, xs: &[T]) -> String {
    let mut m = Map::new();
    m.insert(
        key.into(),
        Value::Array(xs.iter().map(|x| Value::Object(to_map(x))).collect()),
    );
    json(&Value::Object(m))
}

fn cell(v: &Value) -> String {
    match v {
        Value::Number(n) => format!("{:.9e}", n.as_f64().unwrap_or(f64::NAN)),
        Value::Null => "null".into(),
        other => other.to_string(),
    }
}

/// A number at full precision (shortest round trip), in exponent form outside `[1e-5, 1e16)`
/// so that `1e-320` does not print as 320 digits.
fn full(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn csv_cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        other => other.to_string(),
    }
}

/// The scalar entries of a map (nested objects and arrays are left to their own tables).
fn scalars(m: &Map<String, Value>) -> Vec<(&String, &Value)> {
    m.iter()
        .filter(|(_, v)| !v.is_object() && !v.is_array())
        .collect()
}

/// One result as `key  value` lines, full precision.
pub fn table_one(m: &Map<String, Value>) -> String {
    let rows = scalars(m);
    let w = rows.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    let mut s = String::new();
    for (k, v) in rows {
        let text = match v {
            Value::Number(n) => full(n.as_f64().unwrap_or(f64::NAN)),
            other => cell(other),
        };
        s.push_str(&format!("{k:<w$}  {text}\n"));
    }
    s
}

/// Rows of results with the same keys, as CSV (every scalar column) or a table (the columns
/// `keep` accepts).
pub fn rows(ms: &[Map<String, Value>], f: Format, keep: impl Fn(&str) -> bool) -> String {
    let header: Vec<&String> = ms
        .first()
        .map(|m| scalars(m).into_iter().map(|(k, _)| k).collect())
        .unwrap_or_default();
    match f {
        Format::Csv | Format::Json => {
            let mut s = header
                .iter()
                .map(|h| h.as_str())
                .collect::<Vec<_>>()
                .join(",");
            s.push('\n');
            for m in ms {
                let row: Vec<String> = header.iter().map(|h| csv_cell(&m[h.as_str()])).collect();
                s.push_str(&row.join(","));
                s.push('\n');
            }
            s
        }
        Format::Table => {
            let cols: Vec<&String> = header.into_iter().filter(|h| keep(h)).collect();
            let w = 16;
            let mut s = String::new();
            for h in &cols {
                s.push_str(&format!("{h:>w$} "));
            }
            s.push('\n');
            for m in ms {
                for h in &cols {
                    s.push_str(&format!("{:>w$} ", cell(&m[h.as_str()])));
                }
                s.push('\n');
            }
            s
        }
    }
}

/// The columns of an object of equal-length arrays (the cell's `fields`), as row maps.
pub fn columns_to_rows(cols: &Map<String, Value>) -> Vec<Map<String, Value>> {
    let n = cols
        .values()
        .filter_map(Value::as_array)
        .map(Vec::len)
        .max()
        .unwrap_or(0);
    (0..n)
        .map(|i| {
            cols.iter()
                .map(|(k, v)| (k.clone(), v.get(i).cloned().unwrap_or(Value::Null)))
                .collect()
        })
        .collect()
}

/// The readable columns of a uniaxial table (CSV and JSON carry them all). The table shows the
/// axial strain `lz - 1` rather than `lz`, which reads `1.0` at tiny strains.
pub fn uniaxial_table_column(key: &str) -> bool {
    !key.starts_with("ln_") && !matches!(key, "alpha0" | "e_zz" | "stretch" | "dln_lambda_x")
}

/// The line above a uniaxial table: the problem and the law it was solved for.
pub fn uniaxial_table_title(law: &fibernet::AnyLaw, kernel: fibernet::Kernel) -> String {
    let kernel = match kernel {
        fibernet::Kernel::Virial => "virial",
        fibernet::Kernel::Unit => "unit",
    };
    let (eta, es) = (law.eta(), law.eps_star());
    let law = if let fibernet::AnyLaw::Saenopy(l) = law {
        law_saenopy(l)
    } else if eta == 1.0 && es.is_infinite() {
        "linear law (eta = 1, eps* = inf)".to_string()
    } else {
        format!("paper law, eta = {eta}, eps* = {es}")
    };
    format!("# uniaxial stretch: {law}, {kernel} kernel\n")
}

/// saenopy's law in words, for a table's title line.
pub fn law_saenopy(l: &fibernet::SaenopyLaw) -> String {
    let opt = |x: Option<f64>| x.map_or("none".to_string(), |v| v.to_string());
    format!(
        "saenopy law, k = {}, d0 = {}, lambda_s = {}, ds = {}",
        l.k(),
        opt(l.d0()),
        opt(l.lambda_s()),
        opt(l.ds())
    )
}

/// The legend below a uniaxial table.
pub const UNIAXIAL_LEGEND: &str = "\
# strain    axial strain lz - 1 (lz: axial stretch)
# reduced   (lz - 1)/eps*, from 0 (unstretched) to 1 (the lock); null without a lock
# lambda_x  lateral stretch; k = lz/lambda_x; nu = (1 - lambda_x)/(lz - 1), the Poisson ratio
# s         nematic order (k - 1)/(k + 1); rho: density over the reference density
# fb        fraction of buckled fibers; sigma_zz: axial stress, e_tangent: d sigma_zz/d lz
# All quantities are dimensionless; stresses are in units of rho0 c0 (fiber density times the
# small-strain fiber stiffness). null: outside the double range (--json gives its logarithm).
";

/// A list of results in any format.
pub fn render_list<T: Serialize>(
    xs: &[T],
    f: Format,
    key: &str,
    keep: impl Fn(&str) -> bool,
) -> String {
    match f {
        Format::Json => json_list(key, xs),
        _ => rows(&xs.iter().map(to_map).collect::<Vec<_>>(), f, keep),
    }
}

/// One result in any format.
pub fn render_one<T: Serialize>(x: &T, f: Format) -> String {
    match f {
        Format::Json => json(x),
        Format::Table => table_one(&to_map(x)),
        Format::Csv => rows(&[to_map(x)], Format::Csv, |_| true),
    }
}

/// A cell solution: boundary values and the fields (a table of rows in CSV and table form).
pub fn render_cell<T: Serialize>(c: &T, f: Format) -> String {
    let m = to_map(c);
    let fields = m
        .get("fields")
        .and_then(Value::as_object)
        .map(columns_to_rows)
        .unwrap_or_default();
    match f {
        Format::Json => json(c),
        Format::Csv => rows(&fields, Format::Csv, |_| true),
        Format::Table => {
            let mut s = table_one(&m);
            if !fields.is_empty() {
                s.push('\n');
                s.push_str(&rows(&fields, Format::Table, |_| true));
            }
            s
        }
    }
}

/// Series coefficients: the JSON arrays, or a table by order.
pub fn render_series(s: &fibernet::SmallStretchSeries, as_json: bool) -> String {
    if as_json {
        return json(s);
    }
    let m = to_map(s);
    let names: Vec<&String> = m.keys().collect();
    let mut out = format!("{:>5}", "order");
    for k in &names {
        out.push_str(&format!(" {k:>24}"));
    }
    out.push('\n');
    for i in 0..s.nu.len() {
        out.push_str(&format!("{i:>5}"));
        for k in &names {
            let x = m[k.as_str()][i].as_f64().unwrap_or(f64::NAN);
            out.push_str(&format!(" {:>24}", format!("{x:.16e}")));
        }
        out.push('\n');
    }
    out
}
