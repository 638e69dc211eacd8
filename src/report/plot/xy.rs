//! Lines (solid / dashed, broken at NaN) and markers on linear axes, with legend glyphs that
//! show each series' line and marker.

use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

use super::{
    FONT_FAMILY, GREY, LABEL_PX, LineKind, Marker, PlotError, TICK_PX, TITLE_PX, XyChart, color_of, draw_err,
    finite_runs, padded_range, tick_label,
};

pub(super) fn draw_xy<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    chart: &XyChart,
) -> Result<(), PlotError> {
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
        if s.points.is_empty() && named {
            // A legend-only entry: one legend row, nothing drawn.
            let (line, marker) = (s.line, s.marker);
            ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                .map_err(draw_err(what))?
                .label(s.name.as_str())
                .legend(move |(x, y)| legend_glyph(x, y, color, line, marker));
            any_legend = true;
            continue;
        }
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
