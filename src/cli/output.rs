//! Formatting of results: JSON (full precision, `null` for values a double cannot hold, with their
//! logarithm beside them), CSV and readable tables.

use clap::ValueEnum;
use fibernet::problems::cell::CellSolution;
use fibernet::problems::uniaxial::UniaxialPoint;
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

/// An ordered record of named values.
#[derive(Debug, Clone, Default)]
pub struct Record {
    fields: Vec<(&'static str, Value)>,
}

fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

impl Record {
    pub fn new() -> Self {
        Self::default()
    }

    /// A finite number (anything else becomes `null`).
    pub fn num(&mut self, key: &'static str, v: f64) {
        self.fields.push((key, number(v)));
    }

    /// A value with its logarithm: `null` when the value overflowed to `inf` or underflowed below
    /// the normal range while its logarithm is finite.
    pub fn num_logged(&mut self, key: &'static str, v: f64, ln: f64) {
        let representable =
            v.is_finite() && (v == 0.0 && ln == f64::NEG_INFINITY || v.abs() >= f64::MIN_POSITIVE);
        self.fields.push((
            key,
            if representable {
                number(v)
            } else {
                Value::Null
            },
        ));
    }

    pub fn opt(&mut self, key: &'static str, v: Option<f64>) {
        self.fields.push((key, v.map_or(Value::Null, number)));
    }

    pub fn to_value(&self) -> Value {
        let mut m = Map::new();
        for (k, v) in &self.fields {
            m.insert((*k).to_string(), v.clone());
        }
        Value::Object(m)
    }

    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(&self.to_value()).expect("json");
        s.push('\n');
        s
    }

    pub fn to_table(&self) -> String {
        let w = self.fields.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
        let mut s = String::new();
        for (k, v) in &self.fields {
            let text = match v {
                Value::Number(n) => format!("{}", n.as_f64().unwrap_or(f64::NAN)),
                other => cell(other),
            };
            s.push_str(&format!("{k:<w$}  {text}\n"));
        }
        s
    }
}

fn cell(v: &Value) -> String {
    match v {
        Value::Number(n) => {
            let x = n.as_f64().unwrap_or(f64::NAN);
            format!("{x:.9e}")
        }
        Value::Null => "null".into(),
        other => other.to_string(),
    }
}

fn csv_cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        other => other.to_string(),
    }
}

/// One record in the given format.
pub fn render_one(r: &Record, f: Format) -> String {
    match f {
        Format::Json => r.to_json(),
        Format::Table => r.to_table(),
        Format::Csv => render_many(std::slice::from_ref(r), Format::Csv, ""),
    }
}

/// Columns left out of sweep tables.
const TABLE_SKIP: [&str; 2] = ["alpha0", "e_zz"];

/// Many records of the same keys: `{"<key>": [...]}` in JSON, rows in CSV and tables.
pub fn render_many(rs: &[Record], f: Format, key: &str) -> String {
    let header: Vec<&str> = rs
        .first()
        .map(|r| r.fields.iter().map(|(k, _)| *k).collect())
        .unwrap_or_default();
    match f {
        Format::Json => {
            let mut m = Map::new();
            m.insert(
                key.to_string(),
                Value::Array(rs.iter().map(Record::to_value).collect()),
            );
            let mut s = serde_json::to_string_pretty(&Value::Object(m)).expect("json");
            s.push('\n');
            s
        }
        Format::Csv => {
            let mut s = header.join(",");
            s.push('\n');
            for r in rs {
                let row: Vec<String> = r.fields.iter().map(|(_, v)| csv_cell(v)).collect();
                s.push_str(&row.join(","));
                s.push('\n');
            }
            s
        }
        Format::Table => {
            // A readable subset of the columns (CSV and JSON carry them all).
            let keep: Vec<usize> = header
                .iter()
                .enumerate()
                .filter(|(_, h)| !h.starts_with("ln_") && !TABLE_SKIP.contains(h))
                .map(|(i, _)| i)
                .collect();
            let w = 16;
            let mut s = String::new();
            for &i in &keep {
                s.push_str(&format!("{:>w$} ", header[i]));
            }
            s.push('\n');
            for r in rs {
                for &i in &keep {
                    s.push_str(&format!("{:>w$} ", cell(&r.fields[i].1)));
                }
                s.push('\n');
            }
            s
        }
    }
}

/// The INTERFACE.md keys of one uniaxial point (plus `ln_sigma_zz`, `ln_e_tangent`).
pub fn uniaxial_record(p: &UniaxialPoint) -> Record {
    let mut r = Record::new();
    r.num("stretch", p.stretch);
    r.opt("reduced", p.reduced);
    r.num_logged("lambda_x", p.lambda_x, p.ln_lambda_x);
    r.num("ln_lambda_x", p.ln_lambda_x);
    r.num_logged("k", p.k, p.ln_k);
    r.num("ln_k", p.ln_k);
    r.num("nu", p.nu);
    r.num("s", p.s);
    r.num_logged("rho", p.rho, p.ln_rho);
    r.num("ln_rho", p.ln_rho);
    r.num("fb", p.fb);
    r.num("alpha0", p.alpha0);
    r.num_logged("sigma_zz", p.sigma_zz, p.ln_sigma_zz);
    r.num("ln_sigma_zz", p.ln_sigma_zz);
    r.num_logged("e_zz", p.e_zz, p.ln_sigma_zz - p.strain.ln());
    r.num_logged("e_tangent", p.e_tangent, p.ln_e_tangent);
    r.num("ln_e_tangent", p.ln_e_tangent);
    r
}

/// The boundary values of a cell solution (INTERFACE.md `cell`, without `fields`).
pub fn cell_boundary_record(c: &CellSolution) -> Record {
    let mut r = Record::new();
    r.opt("n", c.n);
    r.num("lambda_r_c", c.lambda_r_c());
    r.num("lambda_phi_c", c.lambda_phi_c());
    r.num("k_c", c.k_c());
    r.num("s_c", c.s_c());
    r.num("rho_c", c.rho_c());
    r.num("fb_c", c.fb_c());
    r.num("traction", c.traction);
    r.num("contraction", c.contraction);
    r.opt("amplitude", c.amplitude);
    r
}

/// A cell solution: boundary values and the fields.
pub fn render_cell(c: &CellSolution, f: Format) -> String {
    let head = cell_boundary_record(c);
    let f_ = &c.fields;
    let cols: [(&'static str, &Vec<f64>); 15] = [
        ("r", &f_.r),
        ("u", &f_.u),
        ("lambda_r", &f_.lambda_r),
        ("lambda_phi", &f_.lambda_phi),
        ("k", &f_.k),
        ("s", &f_.s),
        ("rho", &f_.rho),
        ("rho_excess", &f_.rho_excess),
        ("fb", &f_.fb),
        ("alpha0", &f_.alpha0),
        ("sigma_rr", &f_.sigma_rr),
        ("sigma_pp", &f_.sigma_pp),
        ("c_rr", &f_.c_rr),
        ("c_pp", &f_.c_pp),
        ("local_exponent", &f_.local_exponent),
    ];
    let rows: Vec<Record> = (0..f_.r.len())
        .map(|i| {
            let mut r = Record::new();
            for (k, v) in &cols {
                r.num(k, v[i]);
            }
            r
        })
        .collect();
    match f {
        Format::Json => {
            let mut v = head.to_value();
            let mut fields = Map::new();
            for (k, col) in &cols {
                fields.insert(
                    (*k).to_string(),
                    Value::Array(col.iter().map(|&x| number(x)).collect()),
                );
            }
            v.as_object_mut()
                .expect("object")
                .insert("fields".into(), Value::Object(fields));
            let mut s = serde_json::to_string_pretty(&v).expect("json");
            s.push('\n');
            s
        }
        Format::Csv => render_many(&rows, Format::Csv, ""),
        Format::Table => {
            let mut s = head.to_table();
            if !rows.is_empty() {
                s.push('\n');
                s.push_str(&render_many(&rows, Format::Table, ""));
            }
            s
        }
    }
}

/// Series coefficients: JSON arrays `nu`, `lambda_x`, `rho`, `e_zz`, or a table by order.
pub fn render_series(s: &fibernet::asymptotic::series::SmallStretchSeries, json: bool) -> String {
    let cols: [(&str, &Vec<f64>); 4] = [
        ("nu", &s.nu),
        ("lambda_x", &s.lambda_x),
        ("rho", &s.rho),
        ("e_zz", &s.e_zz),
    ];
    if json {
        let mut m = Map::new();
        for (k, v) in cols {
            m.insert(
                k.to_string(),
                Value::Array(v.iter().map(|&x| number(x)).collect()),
            );
        }
        let mut out = serde_json::to_string_pretty(&Value::Object(m)).expect("json");
        out.push('\n');
        return out;
    }
    let mut out = format!(
        "{:>5} {:>24} {:>24} {:>24} {:>24}\n",
        "order", "nu", "lambda_x", "rho", "e_zz"
    );
    for k in 0..s.nu.len() {
        out.push_str(&format!(
            "{k:>5} {:>24} {:>24} {:>24} {:>24}\n",
            format!("{:.16e}", s.nu[k]),
            format!("{:.16e}", s.lambda_x[k]),
            format!("{:.16e}", s.rho[k]),
            format!("{:.16e}", s.e_zz[k])
        ));
    }
    out
}
