//! One encounter's trace (`trace.csv`, docs/simulation.md "CLI: `seebeseen trace`", 10 Hz, nominal
//! rows then mitigated rows) as a two-panel PNG: plan view (east ft → x, north ft → y, equal scale)
//! with both tracks, and altitude (ft) vs time (s). Nominal runs dashed, mitigated solid; ownship
//! blue, intruder vermillion; markers at each pilot's first acquisition, each aircraft's first
//! DAIDALUS alert and first maneuver (mitigated run) and the closest point of approach of each
//! run.

use std::path::Path;

use super::plot::{Chart, Figure, LegendCorner, LineKind, Marker, PlotError, XyChart, XySeries, write_png};
use super::results::{ResultsError, ResultsErrorKind, Table};
use crate::io::{Located, Location};

/// Errors of [`write`].
#[derive(Debug, thiserror::Error)]
pub enum TracePlotError {
    /// `trace.csv` is missing or malformed.
    #[error(transparent)]
    Trace(#[from] ResultsError),
    /// Drawing or writing failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// One row of `trace.csv` (positions ft, NED north/east, h up; t s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TraceRow {
    /// `true` for the mitigated run.
    pub mitigated: bool,
    /// Time, s.
    pub t_s: f64,
    /// Ownship (north, east, altitude), ft.
    pub own_neh_ft: [f64; 3],
    /// Intruder (north, east, altitude), ft.
    pub int_neh_ft: [f64; 3],
    /// Slant range, ft.
    pub range_ft: f64,
    /// Ownship pilot has acquired the intruder.
    pub own_acquired: bool,
    /// Intruder pilot has acquired the ownship.
    pub int_acquired: bool,
    /// Ownship flies an avoidance maneuver.
    pub own_maneuvering: bool,
    /// Intruder flies an avoidance maneuver.
    pub int_maneuvering: bool,
    /// Ownship's filtered DAIDALUS alert is above 0 (a drone's: on its sensor's track); false
    /// when the file has no `own_alerting` column.
    pub own_alerting: bool,
    /// Intruder's, as `own_alerting`.
    pub int_alerting: bool,
}

/// Reads `trace.csv` (columns by name; `run` ∈ {nominal, mitigated}; `own_alerting` and
/// `int_alerting` optional).
pub fn read(trace_csv: &Path) -> Result<Vec<TraceRow>, ResultsError> {
    let t = Table::read(trace_csv)?;
    let names = [
        "run",
        "t_s",
        "own_n_ft",
        "own_e_ft",
        "own_h_ft",
        "int_n_ft",
        "int_e_ft",
        "int_h_ft",
        "range_ft",
        "own_acquired",
        "int_acquired",
        "own_maneuvering",
        "int_maneuvering",
    ];
    let c: Vec<usize> = names.iter().map(|n| t.col(n)).collect::<Result<_, _>>()?;
    let alerting = [t.col("own_alerting").ok(), t.col("int_alerting").ok()];
    let mut out = Vec::with_capacity(t.rows.len());
    for (line, row) in &t.rows {
        let l = *line;
        let mitigated = match row[c[0]].trim() {
            "nominal" => false,
            "mitigated" => true,
            v => {
                let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "nominal or mitigated" };
                return Err(Located::new(Location::file(trace_csv).at_line(l).with_field("run"), kind));
            }
        };
        let f = |k: usize| t.f64_at(l, row, c[k]);
        out.push(TraceRow {
            mitigated,
            t_s: f(1)?,
            own_neh_ft: [f(2)?, f(3)?, f(4)?],
            int_neh_ft: [f(5)?, f(6)?, f(7)?],
            range_ft: f(8)?,
            own_acquired: t.bool_at(l, row, c[9])?,
            int_acquired: t.bool_at(l, row, c[10])?,
            own_maneuvering: t.bool_at(l, row, c[11])?,
            int_maneuvering: t.bool_at(l, row, c[12])?,
            own_alerting: alerting[0].map_or(Ok(false), |k| t.bool_at(l, row, k))?,
            int_alerting: alerting[1].map_or(Ok(false), |k| t.bool_at(l, row, k))?,
        });
    }
    Ok(out)
}

/// Expands (lo, hi) about its centre so that span_x / span_y = `aspect` (equal scale).
fn equal_scale(x: (f64, f64), y: (f64, f64), aspect: f64) -> ((f64, f64), (f64, f64)) {
    let (sx, sy) = (x.1 - x.0, y.1 - y.0);
    let (cx, cy) = ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0);
    let (sx, sy) = if sx / sy > aspect { (sx, sx / aspect) } else { (sy * aspect, sy) };
    ((cx - sx / 2.0, cx + sx / 2.0), (cy - sy / 2.0, cy + sy / 2.0))
}

/// Writes the trace figure of `trace_csv` to `png` (1500 × 700 px, atomically).
pub fn write(trace_csv: &Path, png: &Path) -> Result<(), TracePlotError> {
    let rows = read(trace_csv)?;
    let figure = figure(&rows, &trace_csv.display().to_string());
    write_png(&figure, png)?;
    Ok(())
}

/// Builds the two-panel trace figure.
pub fn figure(rows: &[TraceRow], source: &str) -> Figure {
    let mut plan = Vec::new();
    let mut alt = Vec::new();
    let mut events_plan: [Vec<(f64, f64)>; 4] = Default::default();
    let mut events_alt: [Vec<(f64, f64)>; 4] = Default::default();
    for mitigated in [false, true] {
        let run: Vec<&TraceRow> = rows.iter().filter(|r| r.mitigated == mitigated).collect();
        if run.is_empty() {
            continue;
        }
        let line = if mitigated { LineKind::Solid } else { LineKind::Dashed };
        let tag = if mitigated { "mitigated" } else { "nominal" };
        for (k, who) in ["ownship", "intruder"].iter().enumerate() {
            let pos = |r: &TraceRow| if k == 0 { r.own_neh_ft } else { r.int_neh_ft };
            let series = |points: Vec<(f64, f64)>| XySeries {
                name: format!("{who} {tag}"),
                points,
                line,
                marker: Marker::None,
                color: Some(k),
            };
            plan.push(series(run.iter().map(|r| (pos(r)[1], pos(r)[0])).collect()));
            alt.push(series(run.iter().map(|r| (r.t_s, pos(r)[2])).collect()));
            let acquired = |r: &TraceRow| if k == 0 { r.own_acquired } else { r.int_acquired };
            let maneuver = |r: &TraceRow| if k == 0 { r.own_maneuvering } else { r.int_maneuvering };
            let alerting = |r: &TraceRow| if k == 0 { r.own_alerting } else { r.int_alerting };
            // Acquisition is shared by both runs until the first maneuver: mark it on the nominal
            // run only when the mitigated run is absent.
            let has_mitigated = rows.iter().any(|r| r.mitigated);
            if mitigated || !has_mitigated {
                if let Some(r) = run.iter().find(|r| acquired(r)) {
                    events_plan[0].push((pos(r)[1], pos(r)[0]));
                    events_alt[0].push((r.t_s, pos(r)[2]));
                }
            }
            if mitigated {
                for (e, hit) in [(1, &maneuver as &dyn Fn(&TraceRow) -> bool), (3, &alerting)] {
                    if let Some(r) = run.iter().find(|r| hit(r)) {
                        events_plan[e].push((pos(r)[1], pos(r)[0]));
                        events_alt[e].push((r.t_s, pos(r)[2]));
                    }
                }
            }
        }
        if let Some(cpa) =
            run.iter().filter(|r| r.range_ft.is_finite()).min_by(|a, b| a.range_ft.total_cmp(&b.range_ft))
        {
            for p in [cpa.own_neh_ft, cpa.int_neh_ft] {
                events_plan[2].push((p[1], p[0]));
                events_alt[2].push((cpa.t_s, p[2]));
            }
        }
    }
    let markers = [
        ("first acquisition", Marker::Triangle, 2),
        ("first maneuver", Marker::Square, 3),
        ("CPA", Marker::Cross, 7),
        ("first alert", Marker::Circle, 4),
    ];
    for (k, (name, marker, color)) in markers.iter().enumerate() {
        plan.push(XySeries::scatter(*name, std::mem::take(&mut events_plan[k]), *marker, *color));
        alt.push(XySeries::scatter(*name, std::mem::take(&mut events_alt[k]), *marker, *color));
    }
    let xs = plan.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = plan.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (x_range, y_range) =
        equal_scale(super::plot::padded_range(xs, 0.05), super::plot::padded_range(ys, 0.05), 1.15);
    let panels = vec![
        Chart::Xy(XyChart {
            title: "plan view".into(),
            x_label: "east (ft)".into(),
            y_label: "north (ft)".into(),
            series: plan,
            x_range: Some(x_range),
            y_range: Some(y_range),
            legend: LegendCorner::UpperLeft,
        }),
        Chart::Xy(XyChart {
            title: "altitude".into(),
            x_label: "time (s)".into(),
            y_label: "altitude (ft)".into(),
            series: alt,
            x_range: None,
            y_range: None,
            legend: LegendCorner::UpperLeft,
        }),
    ];
    Figure { title: format!("Encounter trace: {source}"), panels, cols: 2, size_px: (1500, 700) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_scale_keeps_the_centre_and_sets_the_aspect() {
        let ((x0, x1), (y0, y1)) = equal_scale((0.0, 10.0), (0.0, 100.0), 2.0);
        assert!(((x1 - x0) / (y1 - y0) - 2.0).abs() < 1e-12);
        assert!(((x0 + x1) / 2.0 - 5.0).abs() < 1e-12 && ((y0 + y1) / 2.0 - 50.0).abs() < 1e-12);
        assert_eq!((y0, y1), (0.0, 100.0));
    }
}
