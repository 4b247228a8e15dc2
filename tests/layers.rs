//! The layer rule of `docs/ARCHITECTURE.md`: a module of `src/` never names (`crate::...`) a
//! module of a layer above its own. This test reads every source file, so an upward import
//! fails CI the moment it is written.

use std::path::{Path, PathBuf};

/// The layers, lowest first; a module may use its own layer and those before it.
const LAYERS: &[&[&str]] = &[
    &["error", "law", "kinematics", "observables", "Number"],
    &["numeric"],
    &["kernel"],
    &["analytic"],
    &["asymptotic"],
    &["problems"],
    &["network"],
    &["model"],
    &["report"],
];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// Every source file of `src/` outside the crate root and the binary, as (path relative to
/// `src/`, its top-level module, its text). The crate root re-exports the façade; the binary's
/// CLI only uses `fibernet::`.
fn library_sources() -> Vec<(PathBuf, String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files
        .iter()
        .filter_map(|f| {
            let rel = f.strip_prefix(&src).unwrap().to_path_buf();
            let top = rel.components().next()?.as_os_str().to_string_lossy();
            let top = top.trim_end_matches(".rs").to_string();
            if matches!(top.as_str(), "lib" | "main" | "cli") {
                return None;
            }
            Some((rel, top, std::fs::read_to_string(f).unwrap()))
        })
        .collect()
}

/// The top-level modules named by `crate::NAME` in `text` (doc comments included: a doc link
/// upward is an upward dependency of the reader's model too).
fn named_modules(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + 7..];
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.push(name);
        }
    }
    out
}

#[test]
fn no_module_imports_from_a_layer_above_it() {
    let mut violations = Vec::new();
    let mut checked = 0;
    for (rel, top, text) in library_sources() {
        let own = layer_of(&top).unwrap_or_else(|| {
            panic!(
                "{} is in no layer: add it to LAYERS and ARCHITECTURE.md",
                rel.display()
            )
        });
        for m in named_modules(&text) {
            checked += 1;
            match layer_of(&m) {
                Some(l) if l > own => violations.push(format!(
                    "{} (layer {own}) names crate::{m} (layer {l})",
                    rel.display()
                )),
                Some(_) => {}
                // Re-exports at the crate root (crate::FiberLaw, crate::Model, ...) count as
                // the module that defines them.
                None => match root_reexport_layer(&m) {
                    Some(l) if l > own => violations.push(format!(
                        "{} (layer {own}) names crate::{m} (layer {l})",
                        rel.display()
                    )),
                    Some(_) => {}
                    None => violations.push(format!(
                        "{} names crate::{m}, which is in no layer",
                        rel.display()
                    )),
                },
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} crate:: paths found: is the scan broken?"
    );
    assert!(
        violations.is_empty(),
        "upward imports:\n{}",
        violations.join("\n")
    );
}

/// The layer of a name re-exported at the crate root.
fn root_reexport_layer(name: &str) -> Option<usize> {
    let module = match name {
        "FiberError" => "error",
        "FiberLaw" | "Law" | "LinearLaw" | "Lock" | "PaperLaw" => "law",
        "Deformation" => "kinematics",
        "Observables" => "observables",
        "Kernel" => "kernel",
        "Limits" => "analytic",
        "FarFieldCurve" | "SmallStretchSeries" => "asymptotic",
        "CellFields" | "CellPoint" | "CellSolution" | "UniaxialPoint" => "problems",
        "Cell" | "CellLoad" | "CellOptions" | "Model" | "Outer" | "Stretch" | "SweepOptions" => {
            "model"
        }
        _ => return None,
    };
    layer_of(module)
}

/// Within a layer too, the top-level modules form no cycle (`law` may use `error`, then `error`
/// must not name `law`).
#[test]
fn top_level_modules_form_no_cycle() {
    use std::collections::{BTreeMap, BTreeSet};
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (_, top, text) in library_sources() {
        let deps = graph.entry(top.clone()).or_default();
        for m in named_modules(&text) {
            if m != top && layer_of(&m).is_some() && m != "Number" {
                deps.insert(m);
            }
        }
    }
    // Depth-first search for a back edge.
    fn visit(
        u: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(u.to_string(), 1);
        path.push(u.to_string());
        for v in graph.get(u).into_iter().flatten() {
            match state.get(v.as_str()) {
                Some(1) => {
                    let i = path.iter().position(|p| p == v).unwrap();
                    let mut cycle = path[i..].to_vec();
                    cycle.push(v.clone());
                    return Some(cycle);
                }
                Some(_) => {}
                None => {
                    if let Some(c) = visit(v, graph, state, path) {
                        return Some(c);
                    }
                }
            }
        }
        path.pop();
        state.insert(u.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for u in graph.keys() {
        if !state.contains_key(u.as_str())
            && let Some(c) = visit(u, &graph, &mut state, &mut Vec::new())
        {
            panic!("modules import each other in a circle: {}", c.join(" -> "));
        }
    }
}

#[test]
fn the_scan_sees_an_upward_import() {
    // The checker itself: a kernel file naming the problems layer is caught.
    let names = named_modules("use crate::problems::uniaxial::solve_uniaxial;");
    assert_eq!(names, ["problems"]);
    assert!(layer_of("problems").unwrap() > layer_of("kernel").unwrap());
}
