//! Mean and standard error over an ensemble of sweeps (seeds): every number of the steps'
//! JSON becomes `{"mean": .., "sem": ..}` (INTERFACE.md `--seeds`).

use serde_json::{Map, Value, json};

fn combine(values: &[&Value]) -> Value {
    match values.first() {
        Some(Value::Object(first)) => {
            let mut out = Map::new();
            for key in first.keys() {
                let items: Vec<&Value> = values.iter().filter_map(|v| v.get(key)).collect();
                if items.len() == values.len() {
                    out.insert(key.clone(), combine(&items));
                }
            }
            Value::Object(out)
        }
        Some(Value::Array(first)) => {
            let n = first.len();
            let cols: Vec<Value> = (0..n)
                .map(|i| {
                    let items: Vec<&Value> = values
                        .iter()
                        .filter_map(|v| v.as_array().and_then(|a| a.get(i)))
                        .collect();
                    combine(&items)
                })
                .collect();
            Value::Array(cols)
        }
        Some(Value::Number(_)) => {
            let xs: Vec<f64> = values.iter().filter_map(|v| v.as_f64()).collect();
            let m = xs.len() as f64;
            let mean = xs.iter().sum::<f64>() / m;
            let sem = if xs.len() > 1 {
                (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (m - 1.0) / m).sqrt()
            } else {
                0.0
            };
            json!({"mean": mean, "sem": sem})
        }
        Some(v) => (*v).clone(),
        None => Value::Null,
    }
}

/// The ensemble summary of `runs` (one JSON value per seed, of the same shape): objects and
/// arrays are walked in step, numbers become `{"mean", "sem"}` (standard error of the mean,
/// `0` for one run), anything else is taken from the first run.
///
/// ```
/// use fibernet::network::ensemble_summary;
/// let s = ensemble_summary(&[serde_json::json!({"k": 1.0}), serde_json::json!({"k": 3.0})]);
/// assert_eq!(s["k"]["mean"], 2.0);
/// assert_eq!(s["k"]["sem"], 1.0);
/// ```
pub fn ensemble_summary(runs: &[Value]) -> Value {
    let refs: Vec<&Value> = runs.iter().collect();
    combine(&refs)
}
