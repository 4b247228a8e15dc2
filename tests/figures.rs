//! `fibernet::figures`: every panel of the paper's sections 3 and 4 is written, is well-formed
//! SVG, and holds the curves the library says it drew, inside the picture.

use fibernet::report::figures::{FigureError, Manifest, render_all};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The panels of the paper's sections 3 and 4, by figure label and panel.
const EXPECTED: [&str; 30] = [
    "fig-constitutive.svg",
    "fig-P.svg",
    "fig-results_k-a.svg",
    "fig-results_k-b.svg",
    "fig-poisson-a.svg",
    "fig-poisson-b.svg",
    "fig-poisson-c.svg",
    "fig-geometrical-a.svg",
    "fig-geometrical-b.svg",
    "fig-geometrical-c.svg",
    "fig-geometrical-d.svg",
    "fig-stiffness-a.svg",
    "fig-stiffness-b.svg",
    "fig-stiffness-c.svg",
    "fig-cell_fields-a.svg",
    "fig-cell_fields-b.svg",
    "fig-cell_fields-c.svg",
    "fig-cell_fields-d.svg",
    "fig-cell_fields-e.svg",
    "fig-cell_fields-f.svg",
    "fig-cell_fixed-a.svg",
    "fig-cell_fixed-b.svg",
    "fig-cell_order-a.svg",
    "fig-cell_order-b.svg",
    "fig-cell_order-c.svg",
    "fig-cell_order-d.svg",
    "fig-cell_modulus-a.svg",
    "fig-cell_modulus-b.svg",
    "fig-cell_modulus-c.svg",
    "fig-cell_modulus-d.svg",
];

/// A fresh folder under the system's temporary directory, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        let dir =
            std::env::temp_dir().join(format!("fibernet-{tag}-{}-{nanos}", std::process::id()));
        Self(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// One element of a document: its name and its attribute text.
#[derive(Debug)]
struct Element {
    name: String,
    attrs: String,
}

/// Parse the markup minimally: the XML declaration, then tags that must nest and close, with a
/// single root `svg`. Returns every element opened, in order.
fn parse(doc: &str) -> Result<Vec<Element>, String> {
    let body = doc.trim();
    let body = match body.strip_prefix("<?xml") {
        Some(rest) => &rest[rest.find("?>").ok_or("unterminated XML declaration")? + 2..],
        None => body,
    };
    let body = body.trim_start();
    if !body.starts_with("<svg") {
        return Err("the root element is not <svg>".into());
    }
    if !body.ends_with("</svg>") {
        return Err("the document does not end with </svg>".into());
    }
    let mut stack: Vec<String> = Vec::new();
    let mut elements = Vec::new();
    let mut rest = body;
    let mut roots = 0;
    while let Some(start) = rest.find('<') {
        let text = &rest[..start];
        if text.contains('>') {
            return Err(format!("stray '>' in text {text:?}"));
        }
        if stack.is_empty() && !text.trim().is_empty() {
            return Err(format!("text outside the root: {text:?}"));
        }
        let end = rest[start..].find('>').ok_or("unterminated tag")? + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match stack.pop() {
                Some(open) if open == name.trim() => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
            continue;
        }
        if tag.contains('<') {
            return Err(format!("'<' inside tag {tag:?}"));
        }
        let closed = tag.ends_with('/');
        let tag = tag.trim_end_matches('/');
        let (name, attrs) = tag.split_once(char::is_whitespace).unwrap_or((tag, ""));
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric()) {
            return Err(format!("bad element name {name:?}"));
        }
        if attrs.matches('"').count() % 2 != 0 {
            return Err(format!("unbalanced quotes in <{name}>"));
        }
        if stack.is_empty() {
            roots += 1;
        }
        elements.push(Element {
            name: name.into(),
            attrs: attrs.into(),
        });
        if !closed {
            stack.push(name.into());
        }
    }
    if !rest.trim().is_empty() {
        return Err(format!("trailing text {rest:?}"));
    }
    if !stack.is_empty() {
        return Err(format!("unclosed elements {stack:?}"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(elements)
}

/// The value of attribute `key` in an element's attribute text.
fn attr<'a>(attrs: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!("{key}=\"");
    let mut from = 0;
    while let Some(i) = attrs[from..].find(&pat).map(|i| i + from) {
        let at_boundary = i == 0 || attrs[..i].ends_with(char::is_whitespace);
        let rest = &attrs[i + pat.len()..];
        if at_boundary {
            return rest.find('"').map(|e| &rest[..e]);
        }
        from = i + pat.len();
    }
    None
}

fn check_file(dir: &Path, m: &Manifest) {
    let path = dir.join(&m.file);
    let doc = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: cannot read: {e}", path.display()));
    let elements = parse(&doc).unwrap_or_else(|e| panic!("{}: not well-formed: {e}", m.file));
    let root = &elements[0];
    let view: Vec<f64> = attr(&root.attrs, "viewBox")
        .unwrap_or_else(|| panic!("{}: no viewBox", m.file))
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(view.len(), 4, "{}", m.file);
    let polylines: Vec<&Element> = elements.iter().filter(|e| e.name == "polyline").collect();
    let class = |c: &str| {
        polylines
            .iter()
            .filter(|e| attr(&e.attrs, "class") == Some(c))
            .copied()
            .collect::<Vec<_>>()
    };
    let curves = class("curve");
    let samples = class("legend-sample");
    assert!(m.series >= 1, "{}: no curve drawn", m.file);
    assert_eq!(curves.len(), m.series, "{}: curves in the file", m.file);
    assert_eq!(
        samples.len(),
        m.legend_entries,
        "{}: legend samples",
        m.file
    );
    assert!(m.legend_entries <= m.series, "{}", m.file);
    // Each curve has at least two points, all finite and inside the picture (clipped).
    for c in &curves {
        let pts = attr(&c.attrs, "points").unwrap();
        let xy: Vec<(f64, f64)> = pts
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert!(xy.len() >= 2, "{}: a curve of {} points", m.file, xy.len());
        for (x, y) in xy {
            assert!(
                x >= view[0] && x <= view[0] + view[2] && y >= view[1] && y <= view[1] + view[3],
                "{}: point ({x}, {y}) outside the picture",
                m.file
            );
        }
    }
    // Axis labels, tick labels, legend, caption: text with no NaN or inf in it.
    let texts = doc.matches("<text").count();
    assert!(texts >= 8, "{}: {texts} texts", m.file);
    for bad in ["NaN", "inf<", ">inf"] {
        assert!(!doc.contains(bad), "{}: contains {bad}", m.file);
    }
    assert!(
        doc.contains(&m.title.replace('&', "&amp;")),
        "{}: title",
        m.file
    );
}

#[test]
fn every_panel_is_rendered_as_well_formed_svg() {
    let tmp = TempDir::new("figures");
    let manifests = render_all(&tmp.0).expect("render_all");
    let names: Vec<&str> = manifests.iter().map(|m| m.file.as_str()).collect();
    assert_eq!(names, EXPECTED);
    let on_disk: BTreeSet<String> = std::fs::read_dir(&tmp.0)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(on_disk, EXPECTED.iter().map(|s| s.to_string()).collect());
    for m in &manifests {
        check_file(&tmp.0, m);
    }
    // Panels whose curve count is fixed by the captions' parameter sets (6 eta or 4 eps*, 4
    // contractions, and the material-linear reference).
    let series = |f: &str| manifests.iter().find(|m| m.file == f).unwrap().series;
    assert_eq!(series("fig-constitutive.svg"), 7);
    assert_eq!(series("fig-P.svg"), 5);
    assert_eq!(series("fig-results_k-a.svg"), 5);
    assert_eq!(series("fig-results_k-b.svg"), 7);
    assert_eq!(series("fig-poisson-c.svg"), 2);
    assert_eq!(series("fig-stiffness-c.svg"), 2);
    assert_eq!(series("fig-cell_fields-a.svg"), 5);
    assert_eq!(series("fig-cell_fields-f.svg"), 5);
    assert_eq!(series("fig-cell_modulus-d.svg"), 5);
}

#[test]
fn the_parser_rejects_broken_documents() {
    let good =
        "<?xml version=\"1.0\"?>\n<svg a=\"1\"><g><polyline points=\"1,2 3,4\"/></g></svg>\n";
    assert_eq!(parse(good).unwrap().len(), 3);
    for bad in [
        "<svg><g></svg>",
        "<svg></g></svg>",
        "<svg a=\"1></svg>",
        "<svg></svg><svg></svg>",
        "<svg>",
        "<g></g>",
    ] {
        assert!(parse(bad).is_err(), "accepted {bad:?}");
    }
}

#[test]
fn an_unwritable_folder_is_an_io_error() {
    let tmp = TempDir::new("figures-io");
    std::fs::create_dir_all(&tmp.0).unwrap();
    let file = tmp.0.join("not-a-folder");
    std::fs::write(&file, "x").unwrap();
    match fibernet::report::figures::render_uniaxial(&file) {
        Err(FigureError::Io(_)) => {}
        other => panic!("expected FigureError::Io, got {other:?}"),
    }
}
