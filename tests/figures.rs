//! `fibernet::figures`: every panel of the paper's sections 3 and 4 is written, is well-formed
//! SVG, and holds the curves the library says it drew, inside the picture; its texts (title,
//! caption with the parameters, axis labels, ticks, legend) do not overlap and have real
//! sub- and superscripts; the defects of issue 9 (clipped divergences, look-alike guides, a
//! doubly reduced stress label, the missing `nu_c = 1` point, the law cut before the lock, the
//! paper's quoted cell values) are checked panel by panel.

use fibernet::report::figures::{FigureError, Manifest, render_3d, render_all};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The panels of the paper's sections 3 and 4, by figure label and panel.
const EXPECTED: [&str; 34] = [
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
    "fig-cell_fields-d-unit.svg",
    "fig-cell_stretch-unit.svg",
    "fig-cell_fixed-a.svg",
    "fig-cell_fixed-b.svg",
    "fig-cell_order-a.svg",
    "fig-cell_order-b.svg",
    "fig-cell_order-c.svg",
    "fig-cell_order-d.svg",
    "fig-cell_order-a-unit.svg",
    "fig-cell_order-d-unit.svg",
    "fig-cell_modulus-a.svg",
    "fig-cell_modulus-b.svg",
    "fig-cell_modulus-c.svg",
    "fig-cell_modulus-d.svg",
];

/// The three-dimensional panels (not in the paper), in the order `render_3d` writes them.
const EXPECTED_3D: [&str; 15] = [
    "fig-sphere-exponent.svg",
    "fig-sphere-cell-u.svg",
    "fig-sphere-cell-k.svg",
    "fig-sphere-cell-s3.svg",
    "fig-sphere-cell-rho.svg",
    "fig-sphere-cell-fb.svg",
    "fig-sphere-cell-exponent.svg",
    "fig-sphere-uniaxial-nu.svg",
    "fig-sphere-uniaxial-s3.svg",
    "fig-sphere-uniaxial-rho.svg",
    "fig-sphere-uniaxial-fb.svg",
    "fig-sphere-held-nu.svg",
    "fig-saenopy-shear.svg",
    "fig-saenopy-shear-normal.svg",
    "fig-saenopy-extension.svg",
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

/// One `<text>` element: its attributes and its runs (plain text, font size, baseline shift
/// relative to the element's baseline), the runs being the element's own text and its `tspan`s.
#[derive(Debug)]
struct Text {
    attrs: String,
    size: f64,
    runs: Vec<(String, f64, f64)>,
}

impl Text {
    /// The text as read, scripts inline.
    fn plain(&self) -> String {
        self.runs.iter().map(|r| r.0.as_str()).collect()
    }

    /// Whether some run is shifted off the baseline in a smaller font: a real sub- or
    /// superscript.
    fn has_script(&self) -> bool {
        self.runs.iter().any(|r| r.1 < self.size && r.2 != 0.0)
    }

    /// Estimated bounding box `(x0, y0, x1, y1)` in the document's coordinates: 0.62 em per
    /// character (the widest digits of a sans-serif face are 0.64 em, most letters narrower),
    /// ascent 0.76 em and descent 0.24 em about the baseline, the anchor and the `dy` of the
    /// element (plotters writes `0.76em`, `0.5ex`, `-0.5ex`; 1 ex taken as 0.5 em), scripts
    /// shifted, and a `rotate(270, x, y)` applied.
    fn bbox(&self) -> (f64, f64, f64, f64) {
        let num = |k: &str| attr(&self.attrs, k).and_then(|v| v.parse::<f64>().ok());
        let (x, y) = (num("x").unwrap(), num("y").unwrap());
        let fs = self.size;
        let dy = match attr(&self.attrs, "dy") {
            Some(v) if v.ends_with("em") => v.trim_end_matches("em").parse::<f64>().unwrap() * fs,
            Some(v) if v.ends_with("ex") => {
                v.trim_end_matches("ex").parse::<f64>().unwrap() * 0.5 * fs
            }
            Some(v) => v.parse::<f64>().unwrap(),
            None => 0.0,
        };
        let base = y + dy;
        let width: f64 = self
            .runs
            .iter()
            .map(|r| 0.62 * r.1 * r.0.chars().count() as f64)
            .sum();
        let top = self
            .runs
            .iter()
            .map(|r| r.2 - 0.76 * r.1)
            .fold(-0.76 * fs, f64::min);
        let bottom = self
            .runs
            .iter()
            .map(|r| r.2 + 0.24 * r.1)
            .fold(0.24 * fs, f64::max);
        let (x0, x1) = match attr(&self.attrs, "text-anchor") {
            Some("middle") => (x - width / 2.0, x + width / 2.0),
            Some("end") => (x - width, x),
            _ => (x, x + width),
        };
        let (y0, y1) = (base + top, base + bottom);
        match attr(&self.attrs, "transform") {
            None => (x0, y0, x1, y1),
            Some(t) if t.starts_with("rotate(270") => {
                // (px, py) -> (cx + (py - cy), cy - (px - cx)) about the anchor (x, y).
                (x + (y0 - y), y - (x1 - x), x + (y1 - y), y - (x0 - x))
            }
            Some(t) => panic!("unexpected transform {t}"),
        }
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// Every `<text>` element of a document.
fn texts(doc: &str) -> Vec<Text> {
    let mut out = Vec::new();
    let mut rest = doc;
    while let Some(open) = rest.find("<text") {
        let tag_end = rest[open..].find('>').unwrap() + open;
        let close = rest[tag_end..].find("</text>").unwrap() + tag_end;
        let attrs = rest[open + 5..tag_end].to_string();
        let size: f64 = attr(&attrs, "font-size").unwrap().parse().unwrap();
        let mut body = &rest[tag_end + 1..close];
        let mut runs = Vec::new();
        let mut shift = 0.0;
        while !body.is_empty() {
            match body.find("<tspan") {
                Some(0) => {
                    let t_end = body.find('>').unwrap();
                    let t_attrs = &body[6..t_end];
                    let t_close = body.find("</tspan>").unwrap();
                    shift += attr(t_attrs, "dy").map_or(0.0, |v| v.parse::<f64>().unwrap());
                    let fs = attr(t_attrs, "font-size").map_or(size, |v| v.parse().unwrap());
                    runs.push((unescape(&body[t_end + 1..t_close]), fs, shift));
                    body = &body[t_close + 8..];
                }
                next => {
                    let end = next.unwrap_or(body.len());
                    let t = body[..end].trim_matches('\n');
                    if !t.is_empty() {
                        runs.push((unescape(t), size, shift));
                    }
                    body = &body[end..];
                }
            }
        }
        out.push(Text { attrs, size, runs });
        rest = &rest[close + 7..];
    }
    out
}

/// A tick label as a number: decimals (with the minus sign `−`), `10ⁿ` and `m·10ⁿ`.
fn tick_value(label: &str) -> Option<f64> {
    let sup = |s: &str| -> Option<i32> {
        let digits: String = s
            .chars()
            .map(|c| match c {
                '⁻' => Some('-'),
                '⁰' => Some('0'),
                '¹' => Some('1'),
                '²' => Some('2'),
                '³' => Some('3'),
                '⁴' => Some('4'),
                '⁵' => Some('5'),
                '⁶' => Some('6'),
                '⁷' => Some('7'),
                '⁸' => Some('8'),
                '⁹' => Some('9'),
                _ => None,
            })
            .collect::<Option<String>>()?;
        digits.parse().ok()
    };
    let label = label.replace('−', "-");
    if let Ok(v) = label.parse::<f64>() {
        return Some(v);
    }
    let (m, e) = match label.split_once("·10") {
        Some((m, e)) => (m.parse::<f64>().ok()?, e),
        None => (1.0, label.strip_prefix("10")?),
    };
    Some(m * 10f64.powi(sup(e)?))
}

/// The tick values of the y axis (labels anchored at their end, left of the plot) and of the x
/// axis (centred labels below the plot that read as numbers).
fn ticks(ts: &[Text]) -> (Vec<f64>, Vec<f64>) {
    let anchored = |a: &str| {
        ts.iter()
            .filter(move |t| attr(&t.attrs, "text-anchor") == Some(a))
            .filter(|t| attr(&t.attrs, "transform").is_none())
            .filter_map(|t| tick_value(&t.plain()))
            .collect::<Vec<_>>()
    };
    (anchored("end"), anchored("middle"))
}

/// Whether two boxes overlap (touching is not overlapping).
fn overlap(a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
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
    let n_texts = doc.matches("<text").count();
    assert!(n_texts >= 8, "{}: {n_texts} texts", m.file);
    for bad in ["NaN", "inf<", ">inf"] {
        assert!(!doc.contains(bad), "{}: contains {bad}", m.file);
    }
    let ts = texts(&doc);
    let plain: Vec<String> = ts.iter().map(Text::plain).collect();
    assert!(plain.contains(&m.title), "{}: title {:?}", m.file, m.title);
    assert!(
        plain.contains(&m.caption),
        "{}: caption {:?}",
        m.file,
        m.caption
    );
    // The caption states parameters, not the figure's label; no text is markup left unread
    // (`λ_z`, `x^2`) or a label of the paper's source (`fig:...`).
    assert!(m.caption.len() > 20 && m.caption != m.title, "{}", m.file);
    for t in &plain {
        assert!(!t.contains("fig:"), "{}: text {t:?}", m.file);
        assert!(
            !t.contains(['_', '^']),
            "{}: unread markup in {t:?}",
            m.file
        );
    }
    // Real sub- or superscripts: every panel has at least one (R/R_c, λ_z, ρ_0, ν_c, ...).
    assert!(ts.iter().any(Text::has_script), "{}: no script", m.file);
    // No two texts overlap, and every text is inside the picture.
    let boxes: Vec<_> = ts.iter().map(Text::bbox).collect();
    for (i, a) in boxes.iter().enumerate() {
        assert!(
            a.0 >= view[0]
                && a.1 >= view[1]
                && a.2 <= view[0] + view[2]
                && a.3 <= view[1] + view[3],
            "{}: {:?} leaves the picture ({a:?})",
            m.file,
            plain[i]
        );
        for (j, b) in boxes.iter().enumerate().skip(i + 1) {
            assert!(
                !overlap(*a, *b),
                "{}: {:?} {a:?} overlaps {:?} {b:?}",
                m.file,
                plain[i],
                plain[j]
            );
        }
    }
    check_points(&elements, m);
    // Marked points: one circle each outside the legend box, and one legend sample inside it
    // (the data points' circles have a class, see `check_points`).
    let circles: Vec<(f64, f64)> = elements
        .iter()
        .filter(|e| e.name == "circle" && attr(&e.attrs, "class").is_none())
        .map(|e| {
            let n = |k| attr(&e.attrs, k).unwrap().parse::<f64>().unwrap();
            (n("cx"), n("cy"))
        })
        .collect();
    assert_eq!(
        circles.len(),
        m.marks + usize::from(m.marks > 0),
        "{}",
        m.file
    );
    if m.marks > 0 {
        let legend = elements
            .iter()
            .find(|e| e.name == "rect" && attr(&e.attrs, "opacity") == Some("0.9"))
            .unwrap_or_else(|| panic!("{}: no legend box", m.file));
        let n = |k| attr(&legend.attrs, k).unwrap().parse::<f64>().unwrap();
        let (x0, y0) = (n("x"), n("y"));
        let (x1, y1) = (x0 + n("width"), y0 + n("height"));
        let inside = circles
            .iter()
            .filter(|c| c.0 > x0 && c.0 < x1 && c.1 > y0 && c.1 < y1)
            .count();
        assert_eq!(inside, 1, "{}: marks hidden by the legend", m.file);
    }
}

/// The centre of a data-point marker: a circle's centre, a triangle's centroid.
fn marker_centre(e: &Element) -> (f64, f64) {
    let n = |k| attr(&e.attrs, k).unwrap().parse::<f64>().unwrap();
    if e.name == "circle" {
        return (n("cx"), n("cy"));
    }
    let xy: Vec<(f64, f64)> = attr(&e.attrs, "points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect();
    assert_eq!(xy.len(), 4, "a triangle is a closed polyline of 4 points");
    assert_eq!(xy[0], xy[3], "a triangle is closed");
    xy[..3]
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 / 3.0, a.1 + p.1 / 3.0))
}

/// Data points (network simulations): as many `class="point"` markers as the manifest counts,
/// none of them under the legend box, one `class="point-sample"` per labelled series inside it,
/// at most two error-bar pieces per point.
fn check_points(elements: &[Element], m: &Manifest) {
    let of = |c: &str| {
        elements
            .iter()
            .filter(|e| attr(&e.attrs, "class") == Some(c))
            .collect::<Vec<_>>()
    };
    let (points, samples, bars) = (of("point"), of("point-sample"), of("errorbar"));
    assert_eq!(points.len(), m.points, "{}: points in the file", m.file);
    assert_eq!(samples.len(), m.point_entries, "{}: point samples", m.file);
    assert!(
        bars.len() <= 2 * m.points,
        "{}: {} error bars",
        m.file,
        bars.len()
    );
    if m.points + m.point_entries == 0 {
        return;
    }
    let legend = elements
        .iter()
        .find(|e| e.name == "rect" && attr(&e.attrs, "opacity") == Some("0.9"))
        .unwrap_or_else(|| panic!("{}: no legend box", m.file));
    let n = |k| attr(&legend.attrs, k).unwrap().parse::<f64>().unwrap();
    let (x0, y0) = (n("x"), n("y"));
    let (x1, y1) = (x0 + n("width"), y0 + n("height"));
    let inside = |c: (f64, f64)| c.0 > x0 && c.0 < x1 && c.1 > y0 && c.1 < y1;
    for p in &points {
        let c = marker_centre(p);
        assert!(!inside(c), "{}: a point at {c:?} under the legend", m.file);
    }
    for p in &samples {
        assert!(
            inside(marker_centre(p)),
            "{}: a point sample outside the legend",
            m.file
        );
    }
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
    // fig:constitutive: six eta, the linear law and the lock.
    assert_eq!(series("fig-constitutive.svg"), 8);
    assert_eq!(series("fig-P.svg"), 5);
    assert_eq!(series("fig-results_k-a.svg"), 5);
    assert_eq!(series("fig-results_k-b.svg"), 7);
    assert_eq!(series("fig-poisson-c.svg"), 2);
    assert_eq!(series("fig-stiffness-c.svg"), 2);
    assert_eq!(series("fig-cell_fields-a.svg"), 5);
    assert_eq!(series("fig-cell_fields-f.svg"), 5);
    assert_eq!(series("fig-cell_modulus-d.svg"), 5);
    assert_eq!(series("fig-cell_fields-d-unit.svg"), 7);
    panel_checks(&tmp.0, &manifests);
}

#[test]
fn every_3d_panel_is_rendered_as_well_formed_svg() {
    let tmp = TempDir::new("figures-3d");
    let manifests = render_3d(&tmp.0).expect("render_3d");
    let names: Vec<&str> = manifests.iter().map(|m| m.file.as_str()).collect();
    assert_eq!(names, EXPECTED_3D);
    let on_disk: BTreeSet<String> = std::fs::read_dir(&tmp.0)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(on_disk, EXPECTED_3D.iter().map(|s| s.to_string()).collect());
    for m in &manifests {
        check_file(&tmp.0, m);
        // Every 3D panel names its kernel, or (n3, n) that it does not depend on one.
        assert!(m.caption.contains("kernel"), "{}: {:?}", m.file, m.caption);
        assert_eq!(m.legend_entries, m.series, "{}", m.file);
    }
    let series = |f: &str| manifests.iter().find(|m| m.file == f).unwrap().series;
    // n3, n and the two eta laws of n3.
    assert_eq!(series("fig-sphere-exponent.svg"), 4);
    // Six eta and the material-linear law; nu and fb with the lock's limit.
    for f in [
        "fig-sphere-cell-u.svg",
        "fig-sphere-uniaxial-s3.svg",
        "fig-sphere-uniaxial-rho.svg",
    ] {
        assert_eq!(series(f), 7, "{f}");
    }
    assert_eq!(series("fig-sphere-uniaxial-nu.svg"), 8);
    assert_eq!(series("fig-sphere-uniaxial-fb.svg"), 8);
    // Three eta and the linear law, free and held.
    assert_eq!(series("fig-sphere-held-nu.svg"), 8);
    // sigma_xx, sigma_yy, sigma_zz over sigma_xy for the collagen law and for linear fibers.
    assert_eq!(series("fig-saenopy-shear-normal.svg"), 6);
    // 3D and 2D curves and their linear-fiber lines.
    assert_eq!(series("fig-saenopy-shear.svg"), 4);
    assert_eq!(series("fig-saenopy-extension.svg"), 4);
    // The saenopy panels name the parameters of saenopy's documentation.
    for f in ["fig-saenopy-shear.svg", "fig-saenopy-extension.svg"] {
        let (_, ts, m) = panel(&tmp.0, &manifests, f);
        assert!(m.caption.contains("k = 1645 Pa"), "{}", m.caption);
        // Log axes over the strains saenopy's macrorheology example uses.
        let (y, x) = ticks(&ts);
        assert!(x.contains(&0.01) && x.contains(&0.1), "{f}: x ticks {x:?}");
        assert!(y.contains(&1.0) && y.contains(&10.0), "{f}: y ticks {y:?}");
    }
}

/// The file's texts and the manifest of one panel.
fn panel<'a>(
    dir: &Path,
    manifests: &'a [Manifest],
    file: &str,
) -> (String, Vec<Text>, &'a Manifest) {
    let doc = std::fs::read_to_string(dir.join(file)).unwrap();
    let ts = texts(&doc);
    (doc, ts, manifests.iter().find(|m| m.file == file).unwrap())
}

/// The defects of issue 9, panel by panel.
fn panel_checks(dir: &Path, manifests: &[Manifest]) {
    // Every panel whose numbers come from a stress names its kernel; the cell panels all do.
    for m in manifests {
        let solved = [
            "results_k",
            "poisson-a",
            "poisson-b",
            "geometrical",
            "stiffness-a",
        ]
        .iter()
        .any(|f| m.file.contains(f))
            || m.file.contains("stiffness-b")
            || m.file.starts_with("fig-cell");
        if solved {
            assert!(m.caption.contains("kernel"), "{}: {:?}", m.file, m.caption);
        }
        if m.file.ends_with("-unit.svg") {
            assert!(m.caption.contains("unit kernel"), "{}", m.file);
            assert!(
                m.marks >= 2,
                "{}: the paper's values are not marked",
                m.file
            );
        }
    }
    // fig:constitutive: the law is drawn up to its lock eps* = 0.3 (the x axis reaches it, the
    // lock is in the legend).
    let (_, ts, _) = panel(dir, manifests, "fig-constitutive.svg");
    let (_, x) = ticks(&ts);
    assert!(x.iter().any(|&v| v >= 0.3), "x ticks {x:?}");
    assert!(ts.iter().any(|t| t.plain().starts_with("lock")));
    // fig:geometrical (b), (d): the density diverges at the lock; log axes reach far beyond the
    // old clip at rho = 3.
    for f in ["fig-geometrical-b.svg", "fig-geometrical-d.svg"] {
        let (_, ts, _) = panel(dir, manifests, f);
        let (y, _) = ticks(&ts);
        let top = y.iter().copied().fold(0.0, f64::max);
        assert!(top >= 1000.0, "{f}: y ticks {y:?}");
        // Log: the ticks are spaced by ratios, not differences (1, 10, 100, ... or 1, 2, 5).
        assert!(
            y.contains(&1.0) && y.contains(&10.0) && y.contains(&100.0),
            "{f}: {y:?}"
        );
    }
    // fig:poisson (c): the point nu_c = 1 at eta = (4 - pi)/(4 + pi) is marked and named.
    let (_, ts, m) = panel(dir, manifests, "fig-poisson-c.svg");
    assert_eq!(m.marks, 1);
    let eta_one = (4.0 - std::f64::consts::PI) / (4.0 + std::f64::consts::PI);
    let named = format!("(4 − π)/(4 + π) = {eta_one:.4}");
    assert!(ts.iter().any(|t| t.plain().contains(&named)), "{named}");
    // fig:cell_fields (a): the two slope guides are stroked differently from each other and from
    // every curve.
    let (doc, _, m) = panel(dir, manifests, "fig-cell_fields-a.svg");
    let strokes: Vec<(String, Option<String>)> = parse(&doc)
        .unwrap()
        .iter()
        .filter(|e| e.name == "polyline" && attr(&e.attrs, "class") == Some("curve"))
        .map(|e| {
            (
                attr(&e.attrs, "stroke").unwrap().to_string(),
                attr(&e.attrs, "stroke-dasharray").map(str::to_string),
            )
        })
        .collect();
    assert_eq!(strokes.len(), m.series);
    for (i, a) in strokes.iter().enumerate() {
        for b in &strokes[i + 1..] {
            assert_ne!(a, b, "two curves of fig-cell_fields-a look alike");
        }
    }
    // fig:cell_fields (c): Sigma_rr is already reduced by rho0 c0; the label says it once.
    let (_, ts, _) = panel(dir, manifests, "fig-cell_fields-c.svg");
    let labels: Vec<String> = ts
        .iter()
        .filter(|t| attr(&t.attrs, "transform").is_some())
        .map(Text::plain)
        .collect();
    assert_eq!(labels, ["Σrr(Rc)"]);
    assert!(ts.iter().all(|t| !t.plain().contains("ρ0c0")));
}

/// The text checks catch what they are for: the title over the top tick label of the old
/// fig:constitutive (two elements copied from the file written before issue 9), a `λ_z` read
/// as markup left over, and a real subscript.
#[test]
fn the_text_checks_catch_the_old_defects() {
    let old = concat!(
        "<text x=\"960\" y=\"47\" dy=\"0.76em\" text-anchor=\"middle\" font-size=\"41.129\">\n",
        "fig:constitutive — single-fiber tension, ε* = 0.3 (taut branch common to all η)\n</text>",
        "<text x=\"228\" y=\"93\" dy=\"0.5ex\" text-anchor=\"end\" font-size=\"33.871\">\n2\n</text>",
        "<text x=\"42\" y=\"652\" dy=\"0.76em\" text-anchor=\"middle\" font-size=\"41.129\" ",
        "transform=\"rotate(270, 42, 652)\">\nT(ε_f)/c₀\n</text>",
    );
    let ts = texts(old);
    assert_eq!(ts.len(), 3);
    assert!(overlap(ts[0].bbox(), ts[1].bbox()));
    assert!(!overlap(ts[1].bbox(), ts[2].bbox()));
    assert!(ts[2].plain().contains('_') && !ts[2].has_script());
    // The rotated label stands upright on its anchor: narrow and tall.
    let b = ts[2].bbox();
    assert!(b.2 - b.0 < 50.0 && b.3 - b.1 > 200.0, "{b:?}");
    let new = "<text x=\"1\" y=\"50\" font-size=\"30\">R<tspan dy=\"7.5\" font-size=\"21.6\">c</tspan></text>";
    let t = &texts(new)[0];
    assert_eq!(t.plain(), "Rc");
    assert!(t.has_script());
    assert_eq!(tick_value("10⁻⁴"), Some(1e-4));
    assert_eq!(tick_value("2·10⁵"), Some(2e5));
    assert_eq!(tick_value("−0.05"), Some(-0.05));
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

/// The network simulation points (docs/data, embedded): every overlaid panel draws the points
/// the data files hold, `z = 8` circles and `z = 12` triangles, with error bars; the diagnostics
/// figure is well-formed and has every load step of both connectivities.
#[test]
fn network_points_are_drawn_on_the_papers_panels() {
    use fibernet::report::figures::network::data::Table;
    use fibernet::report::figures::network::{embedded, render_network};
    let data = |name: &str| {
        let (_, text) = embedded().into_iter().find(|(n, _)| *n == name).unwrap();
        Table::parse(name, text).unwrap()
    };
    let uni = data("network-uniaxial.csv");
    let small = data("network-poisson-small.csv");
    let hist = data("network-histogram.csv");
    let cell = data("network-cell.csv");
    // The sweep panels draw the steps at reduced stretch 0.1, 0.2, ... of every z.
    let tenths = uni
        .column("reduced")
        .unwrap()
        .iter()
        .filter(|x| ((*x * 10.0) - (*x * 10.0).round()).abs() < 1e-6)
        .count();
    assert!(tenths >= 16, "{tenths} sweep points");
    let bins = hist.meta_number("bins").unwrap() as usize;
    let tmp = TempDir::new("network-points");
    let manifests = render_all(&tmp.0).expect("render_all");
    let m = |f: &str| manifests.iter().find(|m| m.file == f).unwrap();
    for f in [
        "fig-results_k-a.svg",
        "fig-results_k-b.svg",
        "fig-poisson-a.svg",
        "fig-poisson-b.svg",
        "fig-geometrical-a.svg",
        "fig-geometrical-b.svg",
        "fig-geometrical-c.svg",
        "fig-geometrical-d.svg",
    ] {
        assert_eq!(m(f).points, tenths, "{f}");
        assert_eq!(m(f).point_entries, 2, "{f}: z = 8 and z = 12 in the legend");
    }
    assert_eq!(m("fig-poisson-c.svg").points, small.rows.len());
    // fig:P: five z = 12 histograms (one per curve), one legend entry for all.
    assert_eq!(m("fig-P.svg").points, 5 * bins);
    assert_eq!(m("fig-P.svg").point_entries, 1);
    for f in ["fig-cell_fixed-a.svg", "fig-cell_fixed-b.svg"] {
        assert_eq!(m(f).points, cell.rows.len(), "{f}");
        assert_eq!(
            m(f).point_entries,
            1,
            "{f}: z = 12 only, as the paper's caption"
        );
        // The paper's six eta, the linear law, the continuum disc of the network's size.
        assert_eq!(m(f).series, 8, "{f}");
    }
    // Circles for z = 8, triangles for z = 12.
    let doc = std::fs::read_to_string(tmp.0.join("fig-results_k-a.svg")).unwrap();
    let els = parse(&doc).unwrap();
    let shape = |name: &str| {
        els.iter()
            .filter(|e| e.name == name && attr(&e.attrs, "class") == Some("point"))
            .count()
    };
    assert_eq!(shape("circle"), tenths / 2);
    assert_eq!(shape("polyline"), tenths / 2);
    // The diagnostics figure.
    let diag = render_network(&tmp.0).expect("render_network");
    let names: Vec<&str> = diag.iter().map(|m| m.file.as_str()).collect();
    assert_eq!(
        names,
        [
            "fig-network-diagnostics-a.svg",
            "fig-network-diagnostics-b.svg",
            "fig-network-diagnostics-c.svg"
        ]
    );
    // Gamma's standard errors at small k are larger than the markers: bars are drawn.
    let doc = std::fs::read_to_string(tmp.0.join("fig-network-diagnostics-a.svg")).unwrap();
    assert!(doc.contains("class=\"errorbar\""));
    for d in &diag {
        check_file(&tmp.0, d);
        assert_eq!(d.points, uni.rows.len(), "{}", d.file);
        assert_eq!(d.point_entries, 2, "{}", d.file);
    }
}
