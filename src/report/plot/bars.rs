//! Grouped bars with CI whiskers, two rows of category labels (category, group) drawn in pixels
//! under the axis, legend in the upper right above the tallest whisker.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{
    BarChart, FONT_FAMILY, GREY, LABEL_PX, PlotError, TICK_PX, TITLE_PX, color_of, draw_err, padded_range, tick_label,
};

pub(super) fn draw_bars<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    chart: &BarChart,
) -> Result<(), PlotError> {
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
