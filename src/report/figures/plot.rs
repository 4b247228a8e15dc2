//! The plotting layer of the figure generator: a small description of one panel ([`Plot`]:
//! title, caption, axes, curves, shaded bands, marked points, data points with error bars) and
//! its rendering to one SVG document with plotters.
//!
//! Layout: the title and the caption (the parameters) sit in a band of their own above the
//! chart, so no tick label can reach them; the legend is drawn here, not by plotters (whose text
//! widths count bytes, so Greek letters come out twice as wide), at the first of a few places
//! inside the chart that hides least of the curves and none of the marks and data points. Texts
//! are written in a small markup (`_{..}` subscript, `^{..}` superscript) that becomes shifted
//! `tspan`s.
//!
//! Every curve becomes exactly one `<polyline class="curve">` (plotters' SVG backend emits one
//! polyline per path), and every legend entry of a curve one `<polyline class="legend-sample">`;
//! a marked point is a `<circle>` without a class (a filled dot), and the marks' legend sample
//! one more; a data point ([`Points`]) is a `<circle class="point">` or a closed
//! `<polyline class="point">` triangle, its error bar up to two `<polyline class="errorbar">`,
//! its series' legend sample one element of `class="point-sample"`; the axis lines and ticks are
//! the remaining polylines. Dashed and dotted strokes are written as one
//! polyline with a `stroke-dasharray` attribute: plotters' own dashed series cut a curve into one
//! polyline per dash, which would make the file larger and the curve count unreadable. Curves are
//! drawn in a marker colour and the colour is rewritten afterwards (see [`Stroke`]).
//!
//! Values that an axis cannot show (non-finite, or not positive on a log axis) break a curve, and
//! a curve is clipped to the axis box; of the pieces left, the longest is drawn (the curves of the
//! paper's figures leave the box at most once, at a divergence).

use super::{FigureError, Manifest};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Width and height of every panel as displayed, in SVG user units (pixels).
const SIZE: (u32, u32) = (640, 470);
/// plotters rounds coordinates to whole pixels; the panel is drawn on a canvas `K` times larger
/// (so coordinates have a third of a pixel's resolution) and displayed at [`SIZE`] through the
/// `viewBox`. Every length below is in displayed pixels and multiplied by `K`.
const K: u32 = 3;

/// Colours of the solid curves, in order (Okabe–Ito, colour-blind safe; black is left for the
/// material-linear reference).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 60, 30),
];

/// Marker colours of the patterned strokes, rewritten after rendering.
const DASHED_MARK: RGBColor = RGBColor(1, 1, 1);
const DOTTED_MARK: RGBColor = RGBColor(2, 2, 2);
const DASHED_SVG: (&str, &str) = (
    "stroke=\"#010101\"",
    "stroke=\"#000000\" stroke-dasharray=\"27,15\"",
);
const DOTTED_SVG: (&str, &str) = (
    "stroke=\"#020202\"",
    "stroke=\"#444444\" stroke-linecap=\"round\" stroke-dasharray=\"1,14\"",
);
const DASHDOT_MARK: RGBColor = RGBColor(4, 4, 4);
const DASHDOT_SVG: (&str, &str) = (
    "stroke=\"#040404\"",
    "stroke=\"#000000\" stroke-dasharray=\"30,12,4,12\"",
);

/// Marker colour of a [`Stroke::Guide`] of palette colour `i`.
fn guide_mark(i: usize) -> RGBColor {
    RGBColor(3, 0, (i % PALETTE.len()) as u8)
}

/// Marker colours of the point series of ink index `i` ([`Ink::index`]): the markers, their
/// legend sample and their error bars, rewritten after rendering into a `class` (`point`,
/// `point-sample`, `errorbar`) and the ink's colour.
fn point_mark(i: u8) -> RGBColor {
    RGBColor(5, 0, i)
}
fn sample_mark(i: u8) -> RGBColor {
    RGBColor(6, 0, i)
}
fn bar_mark(i: u8) -> RGBColor {
    RGBColor(7, 0, i)
}
/// Stroke widths of the point markers and of the error bars (canvas units; neither is a curve's
/// or a legend sample's width, so [`CURVE_SVG`] and [`LEGEND_SVG`] leave them alone).
const POINT_WIDTH: u32 = 5;
const BAR_WIDTH: u32 = 4;

/// The rewrites of the patterned strokes' marker colours: `(marker attribute, SVG attributes)`.
fn stroke_rewrites() -> Vec<(String, String)> {
    let hex = |c: RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    let mut out: Vec<(String, String)> = [DASHED_SVG, DOTTED_SVG, DASHDOT_SVG]
        .iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .collect();
    for ink in (0..PALETTE.len()).map(Ink::Palette).chain([Ink::Black]) {
        let i = ink.index();
        for (mark, class) in [
            (point_mark(i), "point"),
            (sample_mark(i), "point-sample"),
            (bar_mark(i), "errorbar"),
        ] {
            out.push((
                format!("stroke=\"{}\"", hex(mark)),
                format!("class=\"{class}\" stroke=\"{}\"", hex(ink.color())),
            ));
        }
    }
    for (i, &c) in PALETTE.iter().enumerate() {
        out.push((
            format!("stroke=\"{}\"", hex(guide_mark(i))),
            format!(
                "stroke=\"{}\" stroke-linecap=\"round\" stroke-dasharray=\"1,12\"",
                hex(c)
            ),
        ));
    }
    out
}

/// Curves are drawn `2K` wide and legend samples `2K + 1` (axes and ticks are polylines `K`
/// wide); the widths are rewritten into a `class` (and legend samples back to `2K`), so that a
/// reader of the file can tell the curves from the axes.
const CURVE_WIDTH: u32 = 2 * K;
const LEGEND_WIDTH: u32 = 2 * K + 1;
const CURVE_SVG: (&str, &str) = (
    "stroke-width=\"6\" points=",
    "class=\"curve\" stroke-width=\"6\" points=",
);
const LEGEND_SVG: (&str, &str) = (
    "stroke-width=\"7\" points=",
    "class=\"legend-sample\" stroke-width=\"6\" points=",
);

/// Font size of the legend labels (plotters' size; the SVG's `font-size` is `K/1.24` times it).
const LEGEND_FONT: u32 = 14;

/// The SVG font size of the legend labels, in canvas units.
fn legend_font_size() -> f64 {
    f64::from(LEGEND_FONT * K) / 1.24
}

/// Estimated width of a markup text in units of its font size: about 0.6 em per character of
/// a sans-serif face, scripts at [`SCRIPT_SIZE`] (plotters' own estimate counts bytes, which makes
/// Greek letters twice as wide).
pub(crate) fn text_width_em(markup: &str) -> f64 {
    let plain = plain_text(markup).chars().count() as f64;
    let scripts: usize = markup
        .split(['_', '^'])
        .skip(1)
        .filter_map(|s| s.strip_prefix('{').and_then(|s| s.split_once('}')))
        .map(|(inner, _)| inner.chars().count())
        .sum();
    0.6 * (plain - (1.0 - SCRIPT_SIZE) * scripts as f64)
}

/// Radius of a data point's marker, in displayed pixels.
const MARK_RADIUS: u32 = 5;
/// Radius of a quoted value's dot ([`Marks`]), in displayed pixels.
const DOT_RADIUS: u32 = 4;

/// Height of the band above the chart that holds the title and the caption, in displayed pixels.
const HEAD: u32 = 50;

/// The XML declaration put in front of every file (the labels are UTF-8).
const XML_HEADER: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Scale {
    Linear,
    Log,
}

/// One axis: its label, scale and range (`None`: fitted to the data, with a margin).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axis {
    pub label: String,
    pub scale: Scale,
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// A linear axis over a fixed range.
    pub fn lin(label: &str, lo: f64, hi: f64) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Linear,
            range: Some((lo, hi)),
        }
    }

    /// A logarithmic axis over a fixed range.
    pub fn log(label: &str, lo: f64, hi: f64) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Log,
            range: Some((lo, hi)),
        }
    }

    /// A linear axis fitted to the data.
    pub fn lin_auto(label: &str) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Linear,
            range: None,
        }
    }

    /// A logarithmic axis fitted to the data.
    pub fn log_auto(label: &str) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Log,
            range: None,
        }
    }

    fn to_axis(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        match self.scale {
            Scale::Linear => Some(v),
            Scale::Log => (v > 0.0).then(|| v.log10()),
        }
    }

    fn value_at(&self, t: f64) -> f64 {
        match self.scale {
            Scale::Linear => t,
            Scale::Log => 10f64.powf(t),
        }
    }
}

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Stroke {
    /// Solid, the `i`-th colour of the palette.
    Solid(usize),
    /// Black dashed: the material-linear reference.
    Dashed,
    /// Grey dotted: guides (limits, asymptotes).
    Dotted,
    /// Dotted in the `i`-th colour of the palette: a guide that belongs to the curve of that colour.
    Guide(usize),
    /// Black dash-dotted: a second kind of guide, told apart from [`Stroke::Dotted`].
    DashDot,
}

impl Stroke {
    /// The plotters style, with a marker width ([`CURVE_SVG`], [`LEGEND_SVG`]).
    fn style(self, width: u32) -> ShapeStyle {
        let color = match self {
            Stroke::Solid(i) => PALETTE[i % PALETTE.len()],
            Stroke::Dashed => DASHED_MARK,
            Stroke::Dotted => DOTTED_MARK,
            Stroke::Guide(i) => guide_mark(i),
            Stroke::DashDot => DASHDOT_MARK,
        };
        ShapeStyle {
            color: color.to_rgba(),
            filled: false,
            stroke_width: width,
        }
    }
}

/// One curve: points in data coordinates, an optional legend label, a stroke.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    pub label: Option<String>,
    pub points: Vec<(f64, f64)>,
    pub stroke: Stroke,
}

impl Curve {
    pub fn new(label: impl Into<String>, stroke: Stroke, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: Some(label.into()),
            points,
            stroke,
        }
    }
}

/// A shaded vertical band `x0 <= x <= x1` behind the curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Band {
    pub x0: f64,
    pub x1: f64,
    pub color: RGBColor,
}

/// Where the legend goes first; it moves to another corner or edge of the chart when that hides
/// less of the curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Legend {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

/// Points marked on a panel (filled black dots, one legend entry for all of them): values
/// quoted in the paper drawn beside the computed curves, or special points of the curves (the
/// collapse of stretch thinning); the hollow markers are data points, [`Points`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Marks {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// The shape of a point series' markers (the paper's: circles for `z = 8`, triangles for
/// `z = 12`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Marker {
    /// A hollow circle (one `<circle class="point">`).
    Circle,
    /// A hollow upward triangle (one closed `<polyline class="point">`).
    Triangle,
}

/// Colour of a point series: black, or the `i`-th colour of the palette (to tie points to the
/// curve of that colour).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Ink {
    Black,
    Palette(usize),
}

impl Ink {
    fn index(self) -> u8 {
        match self {
            Ink::Black => 9,
            Ink::Palette(i) => (i % PALETTE.len()) as u8,
        }
    }

    fn color(self) -> RGBColor {
        match self {
            Ink::Black => BLACK,
            Ink::Palette(i) => PALETTE[i % PALETTE.len()],
        }
    }
}

/// A series of data points with vertical error bars (`(x, y, e)`: the bar spans `y - e` to
/// `y + e`; `e = 0` draws no bar), drawn as hollow markers; one legend entry when labelled.
/// Points outside the axis box are not drawn; a bar is cut at the box and left out inside the
/// marker (so a bar shorter than the marker's radius is not visible).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Points {
    pub label: Option<String>,
    pub marker: Marker,
    pub ink: Ink,
    pub points: Vec<(f64, f64, f64)>,
}

/// One panel.
///
/// Texts (title, caption, axis and legend labels) are written in a small markup: `_{...}` is a
/// subscript and `^{...}` a superscript, drawn as SVG `tspan`s shifted off the baseline (see
/// [`rich_text`]).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Plot {
    /// File name, `fig-<label>[-<panel>].svg`.
    pub file: String,
    /// What the panel shows, printed above it.
    pub title: String,
    /// The parameters it is drawn for (law, load, kernel), printed under the title.
    pub caption: String,
    pub x: Axis,
    pub y: Axis,
    pub curves: Vec<Curve>,
    pub bands: Vec<Band>,
    pub marks: Option<Marks>,
    /// Data points with error bars, drawn over the curves and the marks.
    pub points: Vec<Points>,
    pub legend: Legend,
}

impl Plot {
    pub fn new(file: &str, title: &str, caption: &str, x: Axis, y: Axis, legend: Legend) -> Self {
        Self {
            file: file.into(),
            title: title.into(),
            caption: caption.into(),
            x,
            y,
            curves: Vec::new(),
            bands: Vec::new(),
            marks: None,
            points: Vec::new(),
            legend,
        }
    }

    pub fn curve(&mut self, c: Curve) -> &mut Self {
        self.curves.push(c);
        self
    }
}

/// Offsets of a subscript and of a superscript from the baseline, and the scripts' size, in
/// units of the font size of the text they are in.
const SUB_SHIFT: f64 = 0.25;
const SUP_SHIFT: f64 = -0.38;
const SCRIPT_SIZE: f64 = 0.72;

/// The plain text of a markup string (`_{zz}` becomes `zz`): the manifest's title and caption.
pub(crate) fn plain_text(markup: &str) -> String {
    let mut out = String::new();
    let mut rest = markup;
    while let Some(i) = rest.find(['_', '^']) {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        match (after.strip_prefix('{'), after.find('}')) {
            (Some(_), Some(close)) => {
                out.push_str(&after[1..close]);
                rest = &after[close + 1..];
            }
            _ => {
                out.push_str(&rest[i..i + 1]);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The body of one `<text>` element (already XML-escaped by plotters) with its markup turned
/// into `tspan`s: a script is a `tspan` of [`SCRIPT_SIZE`] shifted by `dy` (in user units, from
/// the element's font size `size`), and the text after it a `tspan` shifted back.
fn rich_body(body: &str, size: f64) -> String {
    let mut out = String::new();
    // Current offset from the baseline, in units of the font size.
    let mut shift = 0.0;
    let mut dy_to = |target: f64| {
        let dy = (target - shift) * size;
        shift = target;
        format!("{dy:.2}")
    };
    let mut rest = body.trim();
    while let Some(i) = rest.find(['_', '^']) {
        let after = &rest[i + 1..];
        let close = after.find('}');
        let (true, Some(close)) = (after.starts_with('{'), close) else {
            // Not markup: keep the character.
            out.push_str(&rest[..i + 1]);
            rest = after;
            continue;
        };
        let lead = &rest[..i];
        if !lead.is_empty() {
            if out.is_empty() {
                out.push_str(lead);
            } else {
                out.push_str(&format!("<tspan dy=\"{}\">{lead}</tspan>", dy_to(0.0)));
            }
        }
        let target = if rest[i..].starts_with('_') {
            SUB_SHIFT
        } else {
            SUP_SHIFT
        };
        out.push_str(&format!(
            "<tspan dy=\"{}\" font-size=\"{:.2}\">{}</tspan>",
            dy_to(target),
            SCRIPT_SIZE * size,
            &after[1..close]
        ));
        rest = &after[close + 1..];
    }
    if !rest.is_empty() {
        out.push_str(&format!("<tspan dy=\"{}\">{rest}</tspan>", dy_to(0.0)));
    }
    out
}

/// Every `<text>` element of an SVG document with its markup drawn as sub- and superscripts.
pub(crate) fn rich_text(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + svg.len() / 8);
    let mut rest = svg;
    while let Some(open) = rest.find("<text") {
        let Some(tag_end) = rest[open..].find('>').map(|e| e + open + 1) else {
            break;
        };
        let Some(close) = rest[tag_end..].find("</text>").map(|e| e + tag_end) else {
            break;
        };
        let tag = &rest[open..tag_end];
        let size = tag
            .split_once("font-size=\"")
            .and_then(|(_, v)| v.split('"').next())
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(16.0);
        let body = &rest[tag_end..close];
        if body.contains("_{") || body.contains("^{") {
            // Renderers drop the spaces at the ends of a tspan (no-break ones too) unless told.
            out.push_str(&rest[..tag_end - 1]);
            out.push_str(" xml:space=\"preserve\">");
            out.push_str(&rich_body(body, size));
        } else {
            out.push_str(&rest[..tag_end]);
            out.push_str(body);
        }
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

/// Axis range in axis coordinates (log10 for a log axis), fitted to the data if not given.
fn axis_range(axis: &Axis, values: impl Iterator<Item = f64>) -> Result<(f64, f64), FigureError> {
    if let Some((lo, hi)) = axis.range {
        return match (axis.to_axis(lo), axis.to_axis(hi)) {
            (Some(a), Some(b)) if a < b => Ok((a, b)),
            _ => Err(FigureError::Plot(format!(
                "bad range [{lo}, {hi}] for axis '{}'",
                axis.label
            ))),
        };
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for t in values.filter_map(|v| axis.to_axis(v)) {
        lo = lo.min(t);
        hi = hi.max(t);
    }
    if lo > hi {
        return Err(FigureError::Plot(format!(
            "no finite data for axis '{}'",
            axis.label
        )));
    }
    let pad = if hi > lo {
        0.04 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    Ok((lo - pad, hi + pad))
}

/// Clip the segment `p`–`q` to the box (Liang–Barsky); `None` if it misses the box.
fn clip_segment(
    p: (f64, f64),
    q: (f64, f64),
    xr: (f64, f64),
    yr: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-dx, p.0 - xr.0),
        (dx, xr.1 - p.0),
        (-dy, p.1 - yr.0),
        (dy, yr.1 - p.1),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return None;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    // The ends that are not cut are returned exactly: the caller compares them.
    let at = |t: f64| {
        if t <= 0.0 {
            p
        } else if t >= 1.0 {
            q
        } else {
            (p.0 + t * dx, p.1 + t * dy)
        }
    };
    (t0 <= t1).then(|| (at(t0), at(t1)))
}

/// The longest connected piece of a curve inside the box, in axis coordinates.
fn clip_curve(
    points: &[(f64, f64)],
    x: &Axis,
    y: &Axis,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Vec<(f64, f64)> {
    let mapped: Vec<Option<(f64, f64)>> = points
        .iter()
        .map(|&(a, b)| Some((x.to_axis(a)?, y.to_axis(b)?)))
        .collect();
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in mapped.windows(2) {
        let seg = match (w[0], w[1]) {
            (Some(p), Some(q)) => clip_segment(p, q, xr, yr),
            _ => None,
        };
        match seg {
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    if current.len() > 1 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
                // The segment left the box: the piece ends here.
                if w[1].is_some_and(|q| q != b) {
                    pieces.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() > 1 {
                    pieces.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        pieces.push(current);
    }
    pieces
        .into_iter()
        .max_by_key(|p| p.len())
        .unwrap_or_default()
}

/// `e` in Unicode superscript digits.
fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// `v` with at most `decimals` decimals, trailing zeros dropped.
fn decimal(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if s == "-0" {
        "0".into()
    } else {
        s.replace('-', "−")
    }
}

/// Tick label of a linear axis spanning `span`: decimals enough for steps of about `span/10`,
/// and `0` for the rounding noise of a tick at zero.
pub(crate) fn linear_tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span {
        return "0".into();
    }
    let decimals = (1.0 - (span / 10.0).log10().floor()).clamp(0.0, 12.0) as usize;
    decimal(v, decimals)
}

/// Tick positions of a log axis over `[lo, hi]`: `1, 2, 5` per decade over up to three decades,
/// every decade up to eight, every few decades beyond (at most about eight labels).
pub(crate) fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let mantissas: &[f64] = if decades <= 1.2 {
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    } else if decades <= 3.2 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    let step = if decades > 8.0 {
        (decades / 7.0).ceil() as i32
    } else {
        1
    };
    let (e0, e1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let mut out = Vec::new();
    for e in (e0..=e1).filter(|e| e.rem_euclid(step) == 0) {
        for m in mantissas {
            let v = m * 10f64.powi(e);
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                out.push(v);
            }
        }
    }
    out
}

/// Tick label of a log axis: decimals from `0.001` to `1000`, else `10ᵉ` or `m·10ᵉ`.
pub(crate) fn log_tick(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return format!("{v}");
    }
    if (0.00099..1000.5).contains(&v) {
        return decimal(v, 4);
    }
    let e = v.log10().floor() as i32;
    let m = v / 10f64.powi(e);
    // A power of ten up to the rounding of the tick value (m is in [1, 10) up to it too).
    if (m - 1.0).abs() < 1e-6 || (m - 10.0).abs() < 1e-5 {
        let e = if m > 5.0 { e + 1 } else { e };
        format!("10{}", superscript(e))
    } else {
        format!("{}·10{}", decimal(m, 2), superscript(e))
    }
}

fn plot_err<E: std::fmt::Display>(e: E) -> FigureError {
    FigureError::Plot(e.to_string())
}

/// Render a panel to an SVG document; returns the document and the manifest entry.
pub(crate) fn render(plot: &Plot) -> Result<(String, Manifest), FigureError> {
    let xr = axis_range(
        &plot.x,
        plot.curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.0))
            .chain(
                plot.points
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
            ),
    )?;
    // A fitted y axis fits the points that the x axis shows.
    let shown = |p: &&(f64, f64)| plot.x.to_axis(p.0).is_some_and(|t| t >= xr.0 && t <= xr.1);
    let shown3 = |p: &&(f64, f64, f64)| plot.x.to_axis(p.0).is_some_and(|t| t >= xr.0 && t <= xr.1);
    let yr = axis_range(
        &plot.y,
        plot.curves
            .iter()
            .flat_map(|c| c.points.iter().filter(shown).map(|p| p.1))
            .chain(plot.points.iter().flat_map(|s| {
                s.points
                    .iter()
                    .filter(shown3)
                    .flat_map(|p| [p.1 - p.2, p.1 + p.2])
            })),
    )?;
    // The points inside the axis box (those are drawn).
    let inside =
        |v: f64, axis: &Axis, r: (f64, f64)| axis.to_axis(v).is_some_and(|t| t >= r.0 && t <= r.1);
    let visible: Vec<Visible<'_>> = plot
        .points
        .iter()
        .map(|s| Visible {
            series: s,
            points: s
                .points
                .iter()
                .copied()
                .filter(|p| inside(p.0, &plot.x, xr) && inside(p.1, &plot.y, yr) && p.2 >= 0.0)
                .collect(),
        })
        .collect();
    // Curves in data coordinates, clipped; those with fewer than two points are not drawn.
    let clipped: Vec<Drawn<'_>> = plot
        .curves
        .iter()
        .map(|c| {
            let pts = clip_curve(&c.points, &plot.x, &plot.y, xr, yr)
                .into_iter()
                .map(|(a, b)| (plot.x.value_at(a), plot.y.value_at(b)))
                .collect::<Vec<_>>();
            Drawn {
                label: c.label.as_deref(),
                stroke: c.stroke,
                points: pts,
            }
        })
        .filter(|c| c.points.len() > 1)
        .collect();
    let (xlo, xhi) = (plot.x.value_at(xr.0), plot.x.value_at(xr.1));
    let (ylo, yhi) = (plot.y.value_at(yr.0), plot.y.value_at(yr.1));
    let mut svg = String::new();
    let log = |lo: f64, hi: f64| (lo..hi).log_scale().with_key_points(log_ticks(lo, hi));
    match (plot.x.scale, plot.y.scale) {
        (Scale::Linear, Scale::Linear) => {
            draw(plot, &clipped, &visible, &mut svg, xlo..xhi, ylo..yhi)?
        }
        (Scale::Linear, Scale::Log) => {
            draw(plot, &clipped, &visible, &mut svg, xlo..xhi, log(ylo, yhi))?
        }
        (Scale::Log, Scale::Linear) => {
            draw(plot, &clipped, &visible, &mut svg, log(xlo, xhi), ylo..yhi)?
        }
        (Scale::Log, Scale::Log) => draw(
            plot,
            &clipped,
            &visible,
            &mut svg,
            log(xlo, xhi),
            log(ylo, yhi),
        )?,
    }
    // Display the K-times canvas at SIZE (the viewBox keeps the canvas coordinates).
    let canvas = format!("<svg width=\"{}\" height=\"{}\"", SIZE.0 * K, SIZE.1 * K);
    let shown = format!("<svg width=\"{}\" height=\"{}\"", SIZE.0, SIZE.1);
    let mut svg = svg.replacen(&canvas, &shown, 1);
    for (marker, attrs) in stroke_rewrites() {
        svg = svg.replace(&marker, &attrs);
    }
    let svg = rich_text(
        &svg.replace(CURVE_SVG.0, CURVE_SVG.1)
            .replace(LEGEND_SVG.0, LEGEND_SVG.1),
    );
    let marks = plot.marks.as_ref().map_or(0, |m| m.points.len());
    let points = visible.iter().map(|v| v.points.len()).sum();
    let point_entries = visible.iter().filter(|v| v.series.label.is_some()).count();
    let manifest = Manifest {
        file: plot.file.clone(),
        title: plain_text(&plot.title),
        caption: plain_text(&plot.caption),
        series: clipped.len(),
        legend_entries: clipped.iter().filter(|c| c.label.is_some()).count(),
        marks,
        points,
        point_entries,
    };
    Ok((format!("{XML_HEADER}{svg}"), manifest))
}

/// A point series as drawn: the points inside the axis box.
struct Visible<'a> {
    series: &'a Points,
    points: Vec<(f64, f64, f64)>,
}

/// The vertices of a triangle marker centred at `c` (closed: the first repeated), in canvas
/// pixels.
fn triangle(c: (i32, i32)) -> Vec<(i32, i32)> {
    let r = f64::from(MARK_RADIUS * K) * 1.25;
    let (dx, dy) = ((0.866 * r).round() as i32, (0.5 * r).round() as i32);
    let top = (c.0, c.1 - r.round() as i32);
    vec![top, (c.0 - dx, c.1 + dy), (c.0 + dx, c.1 + dy), top]
}

/// How far a marker reaches above and below its centre, in canvas pixels.
fn marker_extent(m: Marker) -> (i32, i32) {
    let r = f64::from(MARK_RADIUS * K);
    match m {
        Marker::Circle => (r as i32, r as i32),
        Marker::Triangle => ((1.25 * r).round() as i32, (0.625 * r).round() as i32),
    }
}

/// A curve as drawn: clipped, in data coordinates.
struct Drawn<'a> {
    label: Option<&'a str>,
    stroke: Stroke,
    points: Vec<(f64, f64)>,
}

fn draw<XS, YS>(
    plot: &Plot,
    curves: &[Drawn<'_>],
    visible: &[Visible<'_>],
    out: &mut String,
    xs: XS,
    ys: YS,
) -> Result<(), FigureError>
where
    XS: AsRangedCoord<Value = f64>,
    YS: AsRangedCoord<Value = f64>,
    XS::CoordDescType: ValueFormatter<f64>,
    YS::CoordDescType: ValueFormatter<f64>,
{
    let font = |px: u32| ("sans-serif", f64::from(px * K));
    let root = SVGBackend::with_string(out, (SIZE.0 * K, SIZE.1 * K)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    // The title and the caption in a band of their own above the chart, so that no tick label
    // of the chart can reach them.
    let (head, body) = root.split_vertically(HEAD * K);
    let centre = (SIZE.0 * K / 2) as i32;
    let top = TextStyle::from(font(16)).pos(Pos::new(HPos::Center, VPos::Top));
    head.draw_text(&plot.title, &top, (centre, (8 * K) as i32))
        .map_err(plot_err)?;
    let sub = TextStyle::from(font(13))
        .color(&RGBColor(60, 60, 60))
        .pos(Pos::new(HPos::Center, VPos::Top));
    head.draw_text(&plot.caption, &sub, (centre, (31 * K) as i32))
        .map_err(plot_err)?;
    let mut chart = ChartBuilder::on(&body)
        .margin(14 * K)
        .x_label_area_size(52 * K)
        .y_label_area_size(72 * K)
        .build_cartesian_2d(xs, ys)
        .map_err(plot_err)?;
    let (xb, yb) = (chart.x_range(), chart.y_range());
    for b in &plot.bands {
        let (x0, x1) = (b.x0.max(xb.start), b.x1.min(xb.end));
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, yb.start), (x1, yb.end)],
                b.color.mix(0.13).filled(),
            )))
            .map_err(plot_err)?;
    }
    let tick = |axis: &Axis, span: f64| -> Box<dyn Fn(&f64) -> String> {
        match axis.scale {
            Scale::Linear => Box::new(move |v: &f64| linear_tick(*v, span)),
            Scale::Log => Box::new(|v: &f64| log_tick(*v)),
        }
    };
    let fx = tick(&plot.x, xb.end - xb.start);
    let fy = tick(&plot.y, yb.end - yb.start);
    chart
        .configure_mesh()
        .x_desc(plot.x.label.as_str())
        .y_desc(plot.y.label.as_str())
        .axis_desc_style(font(17))
        .label_style(font(14))
        .x_label_formatter(&*fx)
        .y_label_formatter(&*fy)
        .x_labels(8)
        .y_labels(8)
        .axis_style(BLACK.stroke_width(K))
        .set_all_tick_mark_size(5 * K)
        .bold_line_style(RGBColor(225, 225, 225).stroke_width(K))
        .light_line_style(TRANSPARENT)
        .draw()
        .map_err(plot_err)?;
    for c in curves {
        chart
            .draw_series(LineSeries::new(
                c.points.iter().copied(),
                c.stroke.style(CURVE_WIDTH),
            ))
            .map_err(plot_err)?;
    }
    let ring = BLACK.filled();
    if let Some(m) = &plot.marks {
        chart
            .draw_series(
                m.points
                    .iter()
                    .map(|&p| Circle::new(p, DOT_RADIUS * K, ring)),
            )
            .map_err(plot_err)?;
    }
    // The points: error bars (cut at the box, left out inside the marker), then the markers.
    let k = K as i32;
    let cap = 4 * k;
    let mut hidden: Vec<(i32, i32, u32)> = Vec::new();
    for v in visible {
        let i = v.series.ink.index();
        let bar = ShapeStyle {
            color: bar_mark(i).to_rgba(),
            filled: false,
            stroke_width: BAR_WIDTH,
        };
        let (up, down) = marker_extent(v.series.marker);
        for &(x, y, e) in &v.points {
            let c = chart.backend_coord(&(x, y));
            let lo = (y - e).max(yb.start);
            let hi = (y + e).min(yb.end);
            let p_lo = chart.backend_coord(&(x, lo));
            let p_hi = chart.backend_coord(&(x, hi));
            if p_lo.1 > c.1 + down {
                root.draw(&PathElement::new(
                    vec![
                        (c.0 - cap, p_lo.1),
                        (c.0 + cap, p_lo.1),
                        (c.0, p_lo.1),
                        (c.0, c.1 + down),
                    ],
                    bar,
                ))
                .map_err(plot_err)?;
                hidden.push((c.0, p_lo.1, 1000));
            }
            if p_hi.1 < c.1 - up {
                root.draw(&PathElement::new(
                    vec![
                        (c.0 - cap, p_hi.1),
                        (c.0 + cap, p_hi.1),
                        (c.0, p_hi.1),
                        (c.0, c.1 - up),
                    ],
                    bar,
                ))
                .map_err(plot_err)?;
                hidden.push((c.0, p_hi.1, 1000));
            }
        }
        let style = ShapeStyle {
            color: point_mark(i).to_rgba(),
            filled: false,
            stroke_width: POINT_WIDTH,
        };
        for &(x, y, _) in &v.points {
            let c = chart.backend_coord(&(x, y));
            draw_marker(&root, v.series.marker, c, style)?;
            hidden.push((c.0, c.1, 100_000));
        }
    }
    // The legend: the labelled curves, then the marks (one entry), then the labelled point
    // series.
    let mut entries: Vec<(&str, Sample)> = curves
        .iter()
        .filter_map(|c| c.label.map(|l| (l, Sample::Curve(c.stroke))))
        .collect();
    if let Some(m) = &plot.marks {
        entries.push((m.label.as_str(), Sample::Mark));
    }
    for v in visible {
        if let Some(l) = &v.series.label {
            entries.push((l.as_str(), Sample::Point(v.series.marker, v.series.ink)));
        }
    }
    if entries.is_empty() {
        root.present().map_err(plot_err)?;
        return Ok(());
    }
    let (row, sample, gap, pad) = (18 * k, 26 * k, 8 * k, 8 * k);
    let text_w = entries
        .iter()
        .map(|(l, _)| (text_width_em(l) * legend_font_size()).ceil() as i32)
        .max()
        .unwrap_or(0);
    let (w, h) = (
        pad + sample + gap + text_w + pad,
        5 * k + row * entries.len() as i32 + 5 * k,
    );
    // What the legend would hide: the drawn curves, sampled every few pixels, the marks and
    // the points (with their bars' ends, above).
    for c in curves {
        let px: Vec<(i32, i32)> = c.points.iter().map(|p| chart.backend_coord(p)).collect();
        for s in px.windows(2) {
            let (dx, dy) = (s[1].0 - s[0].0, s[1].1 - s[0].1);
            let steps = (dx.abs().max(dy.abs()) / (3 * k)).max(1);
            for j in 0..steps {
                hidden.push((s[0].0 + dx * j / steps, s[0].1 + dy * j / steps, 1));
            }
        }
        if let Some(&last) = px.last() {
            hidden.push((last.0, last.1, 1));
        }
    }
    if let Some(m) = &plot.marks {
        for p in &m.points {
            let (x, y) = chart.backend_coord(p);
            hidden.push((x, y, 100_000));
        }
    }
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let inset = 10 * k;
    let (left, right) = (xr.start + inset, xr.end - inset - w);
    let (top, bottom) = (yr.start + inset, yr.end - inset - h);
    let (mid_x, mid_y) = ((xr.start + xr.end - w) / 2, (yr.start + yr.end - h) / 2);
    let preferred = match plot.legend {
        Legend::UpperLeft => (left, top),
        Legend::UpperRight => (right, top),
        Legend::LowerLeft => (left, bottom),
        Legend::LowerRight => (right, bottom),
    };
    let candidates = [
        preferred,
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (mid_x, top),
        (mid_x, bottom),
        (right, mid_y),
        (left, mid_y),
    ];
    let margin = 4 * k;
    let cover = |&(bx, by): &(i32, i32)| -> u32 {
        hidden
            .iter()
            .filter(|&&(x, y, _)| {
                x >= bx - margin && x <= bx + w + margin && y >= by - margin && y <= by + h + margin
            })
            .map(|p| p.2)
            .sum()
    };
    // The first place that hides least (min_by_key keeps the first of equal ones).
    let (bx, by) = candidates
        .iter()
        .copied()
        .min_by_key(|c| cover(c))
        .unwrap_or(preferred);
    root.draw(&Rectangle::new(
        [(bx, by), (bx + w, by + h)],
        WHITE.mix(0.9).filled(),
    ))
    .map_err(plot_err)?;
    root.draw(&Rectangle::new(
        [(bx, by), (bx + w, by + h)],
        RGBColor(160, 160, 160).stroke_width(K),
    ))
    .map_err(plot_err)?;
    let label_style = TextStyle::from(font(LEGEND_FONT)).pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, stroke)) in entries.iter().enumerate() {
        let y = by + 5 * k + row * i as i32 + row / 2;
        let centre = (bx + pad + sample / 2, y);
        match stroke {
            Sample::Curve(s) => root
                .draw(&PathElement::new(
                    vec![(bx + pad, y), (bx + pad + sample, y)],
                    s.style(LEGEND_WIDTH),
                ))
                .map_err(plot_err)?,
            Sample::Mark => root
                .draw(&Circle::new(centre, DOT_RADIUS * K, ring))
                .map_err(plot_err)?,
            Sample::Point(m, ink) => {
                let style = ShapeStyle {
                    color: sample_mark(ink.index()).to_rgba(),
                    filled: false,
                    stroke_width: POINT_WIDTH,
                };
                // The triangle's centroid a little low, so that it sits on the text's line.
                let at = match m {
                    Marker::Circle => centre,
                    Marker::Triangle => (centre.0, centre.1 + 2 * k),
                };
                draw_marker(&root, *m, at, style)?;
            }
        }
        root.draw_text(label, &label_style, (bx + pad + sample + gap, y))
            .map_err(plot_err)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

/// What a legend entry shows.
enum Sample {
    Curve(Stroke),
    Mark,
    Point(Marker, Ink),
}

/// Draw one hollow marker centred at `c` (canvas pixels).
fn draw_marker<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    m: Marker,
    c: (i32, i32),
    style: ShapeStyle,
) -> Result<(), FigureError> {
    match m {
        Marker::Circle => root.draw(&Circle::new(c, MARK_RADIUS * K, style)),
        Marker::Triangle => root.draw(&PathElement::new(triangle(c), style)),
    }
    .map_err(plot_err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(linear_tick(0.30000000000000004, 1.0), "0.3");
        assert_eq!(linear_tick(-2.7756e-17, 0.5), "0");
        assert_eq!(linear_tick(-0.05, 0.5), "−0.05");
        assert_eq!(linear_tick(100.0, 400.0), "100");
        assert_eq!(log_tick(100.0), "100");
        assert_eq!(log_tick(0.01), "0.01");
        assert_eq!(log_tick(1e4 * (1.0 + 1e-12)), "10⁴");
        assert_eq!(log_tick(9.999999999e5), "10⁶");
        assert_eq!(log_tick(2e-5), "2·10⁻⁵");
        assert_eq!(log_tick(0.002), "0.002");
    }

    #[test]
    fn markup_becomes_shifted_tspans() {
        assert_eq!(plain_text("E^{0}_{zz}/ρ_{0}c_{0}"), "E0zz/ρ0c0");
        assert_eq!(plain_text("a_b ^ c"), "a_b ^ c");
        // Sub then super then back to the baseline: the shifts add up to zero.
        let body = rich_body("E^{0}_{zz}/ρ", 10.0);
        assert_eq!(
            body,
            "E<tspan dy=\"-3.80\" font-size=\"7.20\">0</tspan>\
             <tspan dy=\"6.30\" font-size=\"7.20\">zz</tspan>\
             <tspan dy=\"-2.50\">/ρ</tspan>"
        );
        let svg = "<text font-size=\"10\">\nR_{c}\n</text><text font-size=\"10\">\nx\n</text>";
        assert_eq!(
            rich_text(svg),
            "<text font-size=\"10\" xml:space=\"preserve\">R<tspan dy=\"2.50\" font-size=\"7.20\">c</tspan></text>\
             <text font-size=\"10\">\nx\n</text>"
        );
        // Scripts count at their size: 3 characters and 2 scripts.
        assert!((text_width_em("R_{cc}") - 0.6 * (1.0 + 2.0 * SCRIPT_SIZE)).abs() < 1e-12);
    }

    #[test]
    fn log_ticks_fit_the_range() {
        assert_eq!(
            log_ticks(0.01, 1.0),
            vec![0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
        );
        assert_eq!(log_ticks(1.0, 1e6).len(), 7);
        assert!(log_ticks(1e-9, 1.0).len() <= 8);
    }

    #[test]
    fn clipping_keeps_the_piece_inside() {
        let x = Axis::lin("x", 0.0, 1.0);
        let y = Axis::lin("y", 0.0, 1.0);
        let pts = [(0.0, 0.0), (0.5, 0.5), (1.0, 2.0), (f64::NAN, 1.0)];
        let c = clip_curve(&pts, &x, &y, (0.0, 1.0), (0.0, 1.0));
        assert_eq!(c.len(), 3);
        let last = c[2];
        assert!((last.1 - 1.0).abs() < 1e-12 && (last.0 - 2.0 / 3.0).abs() < 1e-12);
    }
}
