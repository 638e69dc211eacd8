//! Chart helpers with one house style: grouped bars with CI whiskers, lines and scatter, drawn
//! by the same code into a PNG (RGB bitmap, encoded with `image`) or an SVG string, both
//! written atomically.
//!
//! Text uses the embedded DejaVu Sans (`assets/fonts/DejaVuSans.ttf`, Bitstream Vera licence
//! in `assets/fonts/LICENSE-DejaVu.txt`) through plotters' `ab_glyph` backend, so rendering needs
//! no system font and no fontconfig. SVG text is emitted as `<text font-family="sans-serif">`.
//!
//! Non-finite values (NaN for undefined ratios) are skipped, never drawn; an empty chart still
//! renders its axes so a figure file always exists.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::text::GlyphFixBackend;

mod bars;
mod xy;

pub use super::text::FONT_TTF;

/// Font family name under which [`FONT_TTF`] is registered with plotters.
pub const FONT_FAMILY: &str = "sans-serif";

/// Okabe–Ito colour-blind-safe palette (Okabe & Ito 2008), used in series order.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(230, 159, 0),   // orange
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(240, 228, 66),  // yellow
    RGBColor(0, 0, 0),       // black
];

/// Neutral grey for reference lines and separators.
pub const GREY: RGBColor = RGBColor(120, 120, 120);

/// Errors while drawing or writing a figure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The embedded font could not be parsed (a corrupted build).
    #[error("the embedded font assets/fonts/DejaVuSans.ttf could not be parsed")]
    Font,
    /// The drawing backend failed.
    #[error("drawing {what}: {message}")]
    Draw {
        /// Figure title.
        what: String,
        /// Backend message.
        message: String,
    },
    /// Writing the file failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// Output file.
        path: PathBuf,
        /// Cause (in the message, not the `source()`).
        error: std::io::Error,
    },
}

/// Registers the embedded font once per process.
pub fn ensure_font() -> Result<(), PlotError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE.get_or_init(|| plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_TTF).is_ok());
    if ok { Ok(()) } else { Err(PlotError::Font) }
}

/// One set of bars (one colour) across all categories of a [`BarChart`].
#[derive(Debug, Clone, PartialEq)]
pub struct BarSeries {
    /// Legend entry.
    pub name: String,
    /// Bar height per category (NaN = no bar).
    pub values: Vec<f64>,
    /// Confidence interval (lo, hi) per category, drawn as a whisker; `None` or NaN = none.
    pub ci: Vec<Option<(f64, f64)>>,
}

/// A labelled run of consecutive categories (second row of x labels, e.g. "R = 3 nmi").
#[derive(Debug, Clone, PartialEq)]
pub struct CategoryGroup {
    /// Label under the run.
    pub label: String,
    /// First category index.
    pub start: usize,
    /// One past the last category index.
    pub end: usize,
}

/// Grouped bar chart: for every category one bar per series, side by side.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    /// Title above the plotting area.
    pub title: String,
    /// Category labels (first row under the axis).
    pub categories: Vec<String>,
    /// Optional second row of labels over runs of categories.
    pub groups: Vec<CategoryGroup>,
    /// Axis title under the labels (with units).
    pub x_label: String,
    /// Axis title of the values (with units).
    pub y_label: String,
    /// Series, one colour each (palette order).
    pub series: Vec<BarSeries>,
}

/// Line style of an [`XySeries`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    /// No line (scatter).
    None,
    /// Solid line.
    Solid,
    /// Dashed line.
    Dashed,
}

/// Marker drawn at every point of an [`XySeries`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// No marker.
    None,
    /// Filled circle.
    Circle,
    /// Diagonal cross.
    Cross,
    /// Filled triangle.
    Triangle,
    /// Filled square.
    Square,
}

/// One series of an [`XyChart`].
#[derive(Debug, Clone, PartialEq)]
pub struct XySeries {
    /// Legend entry (empty = not in the legend).
    pub name: String,
    /// Points (x, y); non-finite points are skipped (a line breaks there). None with a name:
    /// a legend-only entry.
    pub points: Vec<(f64, f64)>,
    /// Line style.
    pub line: LineKind,
    /// Marker style.
    pub marker: Marker,
    /// Palette index ([`PALETTE`], modulo its length); `None` = grey.
    pub color: Option<usize>,
}

impl XySeries {
    /// A solid line in palette colour `color`.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        XySeries { name: name.into(), points, line: LineKind::Solid, marker: Marker::None, color: Some(color) }
    }
    /// Markers only in palette colour `color`.
    pub fn scatter(name: impl Into<String>, points: Vec<(f64, f64)>, marker: Marker, color: usize) -> Self {
        XySeries { name: name.into(), points, line: LineKind::None, marker, color: Some(color) }
    }
    /// A dashed grey reference line (not in the legend unless named).
    pub fn reference(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        XySeries { name: name.into(), points, line: LineKind::Dashed, marker: Marker::None, color: None }
    }
}

/// Line / scatter chart on linear axes.
#[derive(Debug, Clone, PartialEq)]
pub struct XyChart {
    /// Title above the plotting area.
    pub title: String,
    /// x axis title (with units).
    pub x_label: String,
    /// y axis title (with units).
    pub y_label: String,
    /// Series in drawing order.
    pub series: Vec<XySeries>,
    /// Fixed x range; `None` = data range with 5 % padding.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` = data range with 5 % padding.
    pub y_range: Option<(f64, f64)>,
    /// Legend corner.
    pub legend: LegendCorner,
}

/// Where the legend box sits inside the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendCorner {
    /// Upper left.
    UpperLeft,
    /// Upper right.
    UpperRight,
    /// Lower left.
    LowerLeft,
    /// Lower right.
    LowerRight,
}

impl LegendCorner {
    fn position(self) -> SeriesLabelPosition {
        match self {
            LegendCorner::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendCorner::UpperRight => SeriesLabelPosition::UpperRight,
            LegendCorner::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendCorner::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
}

/// A chart of either kind.
#[derive(Debug, Clone, PartialEq)]
pub enum Chart {
    /// Grouped bars.
    Bars(BarChart),
    /// Lines and scatter.
    Xy(XyChart),
}

/// A figure: one or more charts laid out in `cols` columns, with an optional overall title.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Overall title (empty = none; single charts carry their own title).
    pub title: String,
    /// Panels, row-major.
    pub panels: Vec<Chart>,
    /// Number of columns (≥ 1).
    pub cols: usize,
    /// Size in pixels (width, height); the SVG uses the same user units.
    pub size_px: (u32, u32),
}

impl Figure {
    /// A figure with one chart.
    pub fn single(chart: Chart, size_px: (u32, u32)) -> Self {
        Figure { title: String::new(), panels: vec![chart], cols: 1, size_px }
    }
}

pub(super) const TITLE_PX: u32 = 22;
pub(super) const LABEL_PX: u32 = 17;
pub(super) const TICK_PX: u32 = 15;

pub(super) fn color_of(index: Option<usize>) -> RGBColor {
    index.map_or(GREY, |i| PALETTE[i % PALETTE.len()])
}

pub(super) fn draw_err<E: std::fmt::Debug>(what: &str) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError::Draw { what: what.to_string(), message: format!("{e:?}") }
}

/// Renders `figure` to PNG bytes (8-bit RGB).
pub fn png_bytes(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let (w, h) = figure.size_px;
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    {
        let root = GlyphFixBackend(BitMapBackend::with_buffer(&mut buf, (w, h))).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_err(&figure_name(figure)))?;
    }
    let mut out = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new(&mut out);
    image::ImageEncoder::write_image(encoder, &buf, w, h, image::ExtendedColorType::Rgb8)
        .map_err(|e| PlotError::Draw { what: figure_name(figure), message: e.to_string() })?;
    Ok(out)
}

/// Renders `figure` to an SVG document.
pub fn svg_string(figure: &Figure) -> Result<String, PlotError> {
    ensure_font()?;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, figure.size_px).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_err(&figure_name(figure)))?;
    }
    Ok(out)
}

/// Writes `figure` as PNG to `path` (atomically).
pub fn write_png(figure: &Figure, path: &Path) -> Result<(), PlotError> {
    let bytes = png_bytes(figure)?;
    crate::io::atomic_write(path, &bytes).map_err(|error| PlotError::Io { path: path.to_path_buf(), error })
}

/// Writes `figure` as SVG to `path` (atomically).
pub fn write_svg(figure: &Figure, path: &Path) -> Result<(), PlotError> {
    let text = svg_string(figure)?;
    crate::io::atomic_write(path, text.as_bytes()).map_err(|error| PlotError::Io { path: path.to_path_buf(), error })
}

fn figure_name(figure: &Figure) -> String {
    if !figure.title.is_empty() {
        return figure.title.clone();
    }
    match figure.panels.first() {
        Some(Chart::Bars(b)) => b.title.clone(),
        Some(Chart::Xy(x)) => x.title.clone(),
        None => "empty figure".into(),
    }
}

/// Draws `figure` on any plotters backend.
pub fn draw_figure<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, figure: &Figure) -> Result<(), PlotError> {
    let name = figure_name(figure);
    root.fill(&WHITE).map_err(draw_err(&name))?;
    let area = if figure.title.is_empty() {
        root.clone()
    } else {
        root.titled(&figure.title, (FONT_FAMILY, TITLE_PX + 2).into_font().color(&BLACK)).map_err(draw_err(&name))?
    };
    let cols = figure.cols.max(1);
    let rows = figure.panels.len().div_ceil(cols).max(1);
    let cells = area.split_evenly((rows, cols));
    for (chart, cell) in figure.panels.iter().zip(cells.iter()) {
        match chart {
            Chart::Bars(b) => bars::draw_bars(cell, b)?,
            Chart::Xy(x) => xy::draw_xy(cell, x)?,
        }
    }
    Ok(())
}

/// (min, max) of the finite values, padded; (0, 1) when there are none.
pub fn padded_range(values: impl IntoIterator<Item = f64>, pad_frac: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        let d = if hi.abs() > 0.0 { hi.abs() * 0.1 } else { 1.0 };
        return (lo - d, hi + d);
    }
    let pad = (hi - lo) * pad_frac;
    (lo - pad, hi + pad)
}

/// Tick label with as few digits as the axis span needs.
pub fn tick_label(v: f64, span: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let decimals = if span >= 50.0 { 0 } else { (2.0 - span.log10().floor()).clamp(0.0, 6.0) as usize };
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    // A tick a rounding error away from zero (−1e-17) would print as "-0".
    if s == "-0" { "0".into() } else { s }
}

/// Splits points into runs of finite points (a NaN breaks a line).
pub(super) fn finite_runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            if let Some(last) = runs.last_mut() {
                last.push((x, y));
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_ticks_and_runs() {
        assert_eq!(padded_range([1.0, f64::NAN, 3.0], 0.5), (0.0, 4.0));
        assert_eq!(padded_range([f64::NAN], 0.1), (0.0, 1.0));
        let (lo, hi) = padded_range([2.0, 2.0], 0.1);
        assert!(lo < 2.0 && hi > 2.0, "a constant series still gets a span");
        assert_eq!(tick_label(0.25, 0.8), "0.25");
        assert_eq!(tick_label(12500.0, 20000.0), "12500");
        assert_eq!(tick_label(0.0, 1.0), "0");
        assert_eq!(tick_label(-1e-17, 0.4), "0");
        let runs = finite_runs(&[(0.0, 1.0), (1.0, f64::NAN), (2.0, 2.0), (3.0, 3.0)]);
        assert_eq!(runs, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
    }

    #[test]
    fn empty_and_nan_charts_render_in_both_formats() {
        let bars = Chart::Bars(BarChart {
            title: "t".into(),
            categories: vec!["a".into(), "b".into()],
            groups: vec![CategoryGroup { label: "g".into(), start: 0, end: 2 }],
            x_label: "x (s)".into(),
            y_label: "y (ft)".into(),
            series: vec![BarSeries {
                name: "s".into(),
                values: vec![f64::NAN, -0.5],
                ci: vec![None, Some((-0.7, f64::NAN))],
            }],
        });
        let xy = Chart::Xy(XyChart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![
                XySeries::line("none", vec![], 0),
                XySeries::scatter("nan", vec![(f64::NAN, 1.0)], Marker::Square, 1),
            ],
            x_range: None,
            y_range: None,
            legend: LegendCorner::LowerLeft,
        });
        let fig = Figure { title: "both".into(), panels: vec![bars, xy], cols: 2, size_px: (640, 320) };
        let png = png_bytes(&fig).unwrap();
        let img = image::load_from_memory(&png).unwrap();
        assert_eq!((img.width(), img.height()), (640, 320));
        let svg = svg_string(&fig).unwrap();
        assert!(svg.contains("<svg") && svg.contains("both") && svg.contains("<text"));
    }
}
