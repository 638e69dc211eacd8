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
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendCoord, DrawingErrorKind};

/// The embedded font (DejaVu Sans 2.37, Bitstream Vera licence).
pub static FONT_TTF: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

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
    #[error("{}: {source}", path.display())]
    Io {
        /// Output file.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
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
    /// Points (x, y); non-finite points are skipped (a line breaks there).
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

const TITLE_PX: u32 = 22;
const LABEL_PX: u32 = 17;
const TICK_PX: u32 = 15;

fn color_of(index: Option<usize>) -> RGBColor {
    index.map_or(GREY, |i| PALETTE[i % PALETTE.len()])
}

fn draw_err<E: std::fmt::Debug>(what: &str) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError::Draw { what: what.to_string(), message: format!("{e:?}") }
}

/// Renders `figure` to PNG bytes (8-bit RGB).
pub fn png_bytes(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let (w, h) = figure.size_px;
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    {
        let root = super::text::GlyphFixBackend(BitMapBackend::with_buffer(&mut buf, (w, h))).into_drawing_area();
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
    crate::io::atomic_write(path, &bytes).map_err(|source| PlotError::Io { path: path.to_path_buf(), source })
}

/// Writes `figure` as SVG to `path` (atomically).
pub fn write_svg(figure: &Figure, path: &Path) -> Result<(), PlotError> {
    let text = svg_string(figure)?;
    crate::io::atomic_write(path, text.as_bytes()).map_err(|source| PlotError::Io { path: path.to_path_buf(), source })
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
            Chart::Bars(b) => draw_bars(cell, b)?,
            Chart::Xy(x) => draw_xy(cell, x)?,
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
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

fn draw_bars<'a, DB: DrawingBackend + 'a>(area: &'a DrawingArea<DB, Shift>, chart: &BarChart) -> Result<(), PlotError> {
    let what = chart.title.as_str();
    let n = chart.categories.len().max(1);
    let mut all = vec![0.0];
    for s in &chart.series {
        all.extend(s.values.iter().copied());
        all.extend(s.ci.iter().flatten().flat_map(|&(lo, hi)| [lo, hi]));
    }
    let (lo, hi) = padded_range(all, 0.0);
    // Headroom for the legend above the tallest whisker.
    let span = (hi - lo).max(f64::MIN_POSITIVE);
    let y_range = (if lo < 0.0 { lo - 0.05 * span } else { 0.0 }, hi + 0.30 * span);
    let x_label_area = if chart.groups.is_empty() { 56 } else { 82 };
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, (FONT_FAMILY, TITLE_PX))
        .margin(12)
        .x_label_area_size(x_label_area)
        .y_label_area_size(78)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), y_range.0..y_range.1)
        .map_err(draw_err(what))?;
    let y_span = y_range.1 - y_range.0;
    let y_fmt = |v: &f64| tick_label(*v, y_span);
    let x_fmt = |_: &f64| String::new();
    ctx.configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .y_desc(chart.y_label.as_str())
        .label_style((FONT_FAMILY, TICK_PX))
        .axis_desc_style((FONT_FAMILY, LABEL_PX))
        .y_labels(10)
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()
        .map_err(draw_err(what))?;
    if y_range.0 < 0.0 {
        ctx.draw_series(std::iter::once(PathElement::new(vec![(-0.5, 0.0), (n as f64 - 0.5, 0.0)], BLACK)))
            .map_err(draw_err(what))?;
    }
    let k = chart.series.len().max(1) as f64;
    let slot = 0.8 / k;
    for (j, s) in chart.series.iter().enumerate() {
        let color = color_of(Some(j));
        let x0 = |i: usize| i as f64 - 0.4 + j as f64 * slot;
        let bars = s
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| Rectangle::new([(x0(i) + 0.06 * slot, 0.0), (x0(i) + 0.94 * slot, v)], color.filled()));
        ctx.draw_series(bars)
            .map_err(draw_err(what))?
            .label(s.name.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], color.filled()));
        let mut whiskers = Vec::new();
        for (i, ci) in s.ci.iter().enumerate() {
            let Some((lo, hi)) = *ci else { continue };
            if !(lo.is_finite() && hi.is_finite()) {
                continue;
            }
            let xc = x0(i) + 0.5 * slot;
            let cap = 0.22 * slot;
            let style = BLACK.stroke_width(1);
            whiskers.push(PathElement::new(vec![(xc, lo), (xc, hi)], style));
            whiskers.push(PathElement::new(vec![(xc - cap, lo), (xc + cap, lo)], style));
            whiskers.push(PathElement::new(vec![(xc - cap, hi), (xc + cap, hi)], style));
        }
        ctx.draw_series(whiskers).map_err(draw_err(what))?;
    }
    // Category labels, group labels and separators, placed in pixels under the axis.
    let base = area.get_base_pixel();
    let to_local = |(x, y): (i32, i32)| (x - base.0, y - base.1);
    let tick_style = TextStyle::from((FONT_FAMILY, TICK_PX).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    let y_axis = y_range.0;
    for (i, label) in chart.categories.iter().enumerate() {
        let (px, py) = to_local(ctx.backend_coord(&(i as f64, y_axis)));
        area.draw(&Text::new(label.clone(), (px, py + 6), tick_style.clone())).map_err(draw_err(what))?;
    }
    let group_style = TextStyle::from((FONT_FAMILY, LABEL_PX).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    for g in &chart.groups {
        if g.end <= g.start {
            continue;
        }
        let mid = (g.start as f64 + g.end as f64 - 1.0) / 2.0;
        let (px, py) = to_local(ctx.backend_coord(&(mid, y_axis)));
        area.draw(&Text::new(g.label.clone(), (px, py + 28), group_style.clone())).map_err(draw_err(what))?;
        if g.start > 0 {
            let (sx, sy) = to_local(ctx.backend_coord(&(g.start as f64 - 0.5, y_axis)));
            area.draw(&PathElement::new(vec![(sx, sy), (sx, sy + 44)], GREY)).map_err(draw_err(what))?;
            let top = ctx.backend_coord(&(g.start as f64 - 0.5, y_range.1));
            let (tx, ty) = to_local(top);
            area.draw(&PathElement::new(vec![(tx, ty), (tx, sy)], RGBColor(200, 200, 200))).map_err(draw_err(what))?;
        }
    }
    let (cx, cy) = to_local(ctx.backend_coord(&((n as f64 - 1.0) / 2.0, y_axis)));
    let desc_y = cy + if chart.groups.is_empty() { 28 } else { 52 };
    area.draw(&Text::new(chart.x_label.clone(), (cx, desc_y), group_style)).map_err(draw_err(what))?;
    if !chart.series.is_empty() {
        ctx.configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT_FAMILY, TICK_PX))
            .background_style(WHITE.mix(0.9))
            .border_style(GREY)
            .draw()
            .map_err(draw_err(what))?;
    }
    Ok(())
}

fn draw_xy<'a, DB: DrawingBackend + 'a>(area: &'a DrawingArea<DB, Shift>, chart: &XyChart) -> Result<(), PlotError> {
    let what = chart.title.as_str();
    let xs = chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (x0, x1) = chart.x_range.unwrap_or_else(|| padded_range(xs, 0.03));
    let (y0, y1) = chart.y_range.unwrap_or_else(|| padded_range(ys, 0.05));
    let mut ctx = ChartBuilder::on(area)
        .caption(&chart.title, (FONT_FAMILY, TITLE_PX))
        .margin(12)
        .x_label_area_size(56)
        .y_label_area_size(78)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(draw_err(what))?;
    let (xs, ys) = (x1 - x0, y1 - y0);
    let x_fmt = |v: &f64| tick_label(*v, xs);
    let y_fmt = |v: &f64| tick_label(*v, ys);
    ctx.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .x_labels(8)
        .y_labels(8)
        .label_style((FONT_FAMILY, TICK_PX))
        .axis_desc_style((FONT_FAMILY, LABEL_PX))
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(220, 220, 220))
        .draw()
        .map_err(draw_err(what))?;
    let mut any_legend = false;
    for s in &chart.series {
        let color = color_of(s.color);
        let width = if s.color.is_some() { 2 } else { 1 };
        let style = color.stroke_width(width);
        let runs = finite_runs(&s.points);
        let mut legend_drawn = false;
        let named = !s.name.is_empty();
        match s.line {
            LineKind::None => {}
            LineKind::Solid | LineKind::Dashed => {
                for run in &runs {
                    let ann = if s.line == LineKind::Solid {
                        ctx.draw_series(LineSeries::new(run.iter().copied(), style)).map_err(draw_err(what))?
                    } else {
                        ctx.draw_series(DashedLineSeries::new(run.iter().copied(), 8, 5, style))
                            .map_err(draw_err(what))?
                    };
                    if named && !legend_drawn {
                        let (line, marker) = (s.line, s.marker);
                        ann.label(s.name.as_str()).legend(move |(x, y)| legend_glyph(x, y, color, line, marker));
                        legend_drawn = true;
                    }
                }
            }
        }
        if s.marker != Marker::None {
            let pts: Vec<(f64, f64)> = runs.iter().flatten().copied().collect();
            let it = pts.iter().copied();
            let ann = match s.marker {
                Marker::Circle | Marker::None => ctx.draw_series(it.map(|p| Circle::new(p, 4, color.filled()))),
                Marker::Cross => ctx.draw_series(it.map(|p| Cross::new(p, 5, color.stroke_width(2)))),
                Marker::Triangle => ctx.draw_series(it.map(|p| TriangleMarker::new(p, 6, color.filled()))),
                Marker::Square => ctx
                    .draw_series(it.map(|p| EmptyElement::at(p) + Rectangle::new([(-4, -4), (4, 4)], color.filled()))),
            }
            .map_err(draw_err(what))?;
            if named && !legend_drawn {
                let marker = s.marker;
                ann.label(s.name.as_str()).legend(move |(x, y)| legend_glyph(x, y, color, LineKind::None, marker));
                legend_drawn = true;
            }
        }
        any_legend |= legend_drawn;
    }
    if any_legend {
        ctx.configure_series_labels()
            .position(chart.legend.position())
            .label_font((FONT_FAMILY, TICK_PX))
            .background_style(WHITE.mix(0.9))
            .border_style(GREY)
            .draw()
            .map_err(draw_err(what))?;
    }
    Ok(())
}

/// Splits points into runs of finite points (a NaN breaks a line).
fn finite_runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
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

/// Legend glyph: a solid or dashed line segment and/or the marker shape, one element type for
/// every style (plotters' legend takes one element per series).
struct LegendGlyph {
    at: (i32, i32),
    paths: Vec<Vec<(i32, i32)>>,
    shape: Vec<(i32, i32)>,
    color: RGBColor,
}

impl<'b> PointCollection<'b, (i32, i32)> for &'b LegendGlyph {
    type Point = &'b (i32, i32);
    type IntoIter = std::iter::Once<&'b (i32, i32)>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<DB: DrawingBackend> Drawable<DB> for LegendGlyph {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _parent_dim: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        if let Some((x0, y0)) = pos.next() {
            let stroke = self.color.stroke_width(2);
            for p in &self.paths {
                backend.draw_path(p.iter().map(|&(x, y)| (x + x0, y + y0)), &stroke)?;
            }
            if !self.shape.is_empty() {
                backend.fill_polygon(self.shape.iter().map(|&(x, y)| (x + x0, y + y0)), &self.color.filled())?;
            }
        }
        Ok(())
    }
}

fn legend_glyph(x: i32, y: i32, color: RGBColor, line: LineKind, marker: Marker) -> LegendGlyph {
    let mut paths = match line {
        LineKind::None => vec![],
        LineKind::Solid => vec![vec![(0, 0), (18, 0)]],
        LineKind::Dashed => vec![vec![(0, 0), (6, 0)], vec![(11, 0), (18, 0)]],
    };
    if marker == Marker::Cross {
        paths.push(vec![(4, -4), (13, 5)]);
        paths.push(vec![(4, 5), (13, -4)]);
    }
    let shape: Vec<(i32, i32)> = match marker {
        Marker::None | Marker::Cross => vec![],
        Marker::Circle => (0..12)
            .map(|k| {
                let a = k as f64 * std::f64::consts::PI / 6.0;
                (9 + (4.5 * a.cos()).round() as i32, (4.5 * a.sin()).round() as i32)
            })
            .collect(),
        Marker::Triangle => vec![(9, -6), (14, 4), (4, 4)],
        Marker::Square => vec![(5, -4), (13, -4), (13, 4), (5, 4)],
    };
    LegendGlyph { at: (x, y), paths, shape, color }
}
