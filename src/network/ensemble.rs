//! Ensembles over seeds (docs/NETWORK.md §11): runs in parallel across seeds (rayon), and the
//! mean and standard error of every number of their JSON (`{"mean": .., "sem": ..}`).

use super::cell::{NetworkCell, NetworkCellOptions, network_cell};
use super::generate::{GenerateOptions, generate};
use super::uniaxial::{NetworkSweep, NetworkUniaxialOptions, network_uniaxial};
use crate::error::FiberError;
use crate::law::FiberLaw;
use rayon::prelude::*;
use serde::Serialize;
use serde_json::{Map, Value, json};
use std::sync::atomic::{AtomicUsize, Ordering};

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

/// Runs `run(seed)` for every seed of `seeds` in parallel across seeds (rayon, in the current
/// thread pool), the results in the order of `seeds`. Each run depends on its seed alone, so the
/// results do not depend on the number of threads (`tests/network_cell.rs` checks it bit for bit).
///
/// # Errors
/// The error of a failing run (of one of them, if several fail).
pub fn run_seeds<T: Send>(
    seeds: &[u64],
    run: impl Fn(u64) -> Result<T, FiberError> + Sync,
) -> Result<Vec<T>, FiberError> {
    seeds.par_iter().map(|&s| run(s)).collect()
}

/// The runs of an ensemble over seeds and their summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ensemble<T> {
    /// The seeds, in the order of `runs`.
    pub seeds: Vec<u64>,
    /// One result per seed.
    pub runs: Vec<T>,
    /// [`ensemble_summary`] of the runs' JSON: every number as `{"mean", "sem"}`.
    pub summary: Value,
}

fn summarize<T: Serialize>(seeds: &[u64], runs: Vec<T>) -> Result<Ensemble<T>, FiberError> {
    let values = runs
        .iter()
        .map(serde_json::to_value)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|_| FiberError::NotANumber {
            at: "the ensemble's runs (not serializable)",
        })?;
    Ok(Ensemble {
        seeds: seeds.to_vec(),
        runs,
        summary: ensemble_summary(&values),
    })
}

/// A counter of finished seeds that calls `progress(done, total)` as each one ends.
fn counted<'a>(
    total: usize,
    progress: &'a (impl Fn(usize, usize) + Sync),
) -> impl Fn() + Sync + 'a {
    let done = AtomicUsize::new(0);
    move || {
        let d = done.fetch_add(1, Ordering::SeqCst) + 1;
        progress(d, total);
    }
}

/// Uniaxial sweeps of networks generated from `generation` with each of `seeds` (its own seed
/// replaced), in parallel across seeds; `progress(seeds done, seeds)`.
///
/// # Errors
/// As [`generate`] and [`network_uniaxial`].
pub fn uniaxial_ensemble<L: FiberLaw + Sync>(
    generation: &GenerateOptions,
    seeds: &[u64],
    law: &L,
    opts: &NetworkUniaxialOptions,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<Ensemble<NetworkSweep>, FiberError> {
    let tick = counted(seeds.len(), &progress);
    let runs = run_seeds(seeds, |seed| {
        let net = generate(&GenerateOptions {
            seed,
            ..*generation
        })?;
        let sweep = network_uniaxial(&net, law, opts, |_, _| {})?;
        tick();
        Ok(sweep)
    })?;
    summarize(seeds, runs)
}

/// Cell contractions of networks generated from `generation` with each of `seeds`, in parallel
/// across seeds; `progress(seeds done, seeds)`.
///
/// # Errors
/// As [`generate`] and [`network_cell`].
pub fn cell_ensemble<L: FiberLaw + Sync>(
    generation: &GenerateOptions,
    seeds: &[u64],
    law: &L,
    opts: &NetworkCellOptions,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<Ensemble<NetworkCell>, FiberError> {
    let tick = counted(seeds.len(), &progress);
    let runs = run_seeds(seeds, |seed| {
        let net = generate(&GenerateOptions {
            seed,
            ..*generation
        })?;
        let cell = network_cell(&net, law, opts, |_, _| {})?;
        tick();
        Ok(cell)
    })?;
    summarize(seeds, runs)
}
