//! The section "Drone DAA requirement" (docs/report.md; paper §VI, equations 2–3): what DAA a drone
//! needs for its risk to be no worse than see and be seen.
//!
//! A drone configuration is one with a `daa` role. Its **baseline** is the crewed–crewed
//! configuration (no `daa` role) with the same intruder airframe, R, β and scan: the
//! see-and-be-seen result of the same crewed class under the same conditions. Per drone
//! configuration:
//!
//! - RR (unresolved, induced, total) with its 95 % CIs;
//! - P(MAC | nominal NMAC) = RR × P(MAC|NMAC)_drone for each of the two drone scalars
//!   (default 0.001 and 0.0006), against the baseline's RR_sbs × P(MAC|NMAC)_crewed (0.025);
//! - (a) ASTM F3442: RR ≤ 0.30; (b) see-and-be-seen equivalence: RR × P_drone ≤ RR_sbs × P_crewed,
//!   with the conservative (larger) drone scalar.
//!
//! Each criterion is judged twice: by the point estimates and by the 95 % bounds (the drone's
//! upper bound against the baseline's lower bound). The requirement per (set, drone type,
//! delay) is the smallest sensor range that meets it, and per (set, drone type, range) the
//! largest delay that meets it; "by the bounds" is the requirement with its uncertainty.

use std::path::Path;

use crate::study::experiment::RequirementSpec;
use crate::study::rows::ConfigurationRow;

use super::figures::{FigureFile, distinct, sorted_values};
use super::plot::{Chart, Figure, LegendCorner, Marker, PlotError, XyChart, XySeries, write_png, write_svg};

mod render;

pub use render::{html, markdown};

/// File stem of the figure.
pub const FIGURE_ID: &str = "drone-rr-vs-sensor-range";

/// The baseline of drone configurations: a crewed–crewed configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Baseline {
    /// Its configuration id.
    pub config_id: String,
    /// RR and its 95 % CI.
    pub rr: (f64, f64, f64),
    /// P(MAC | nominal NMAC) = RR × P(MAC|NMAC)_crewed, point and CI.
    pub p_mac: (f64, f64, f64),
}

/// One drone configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct DroneRow {
    /// Configuration id.
    pub config_id: String,
    /// Encounter set.
    pub encounter_set: String,
    /// Drone airframe (the aircraft with the `daa` role).
    pub drone: String,
    /// Crewed airframe.
    pub crewed: String,
    /// Sensor range, nmi.
    pub sensor_range_nmi: f64,
    /// Remote-pilot delay, s.
    pub daa_delay_s: f64,
    /// RR, CI.
    pub rr: (f64, f64, f64),
    /// Unresolved part, CI.
    pub unresolved: (f64, f64, f64),
    /// Induced part, CI.
    pub induced: (f64, f64, f64),
    /// P(MAC | nominal NMAC) per drone scalar [high, low]: point and CI.
    pub p_mac: [(f64, f64, f64); 2],
    /// Its baseline, if the results hold one.
    pub baseline: Option<Baseline>,
    /// (a) RR ≤ limit: [by the point estimate, by the upper bound].
    pub meets_astm: [bool; 2],
    /// (b) P(MAC) ≤ baseline P(MAC) with the larger drone scalar: [point, bounds]; false
    /// without a baseline.
    pub meets_sbs: [bool; 2],
}

/// A requirement found in the results: a threshold with and without the uncertainty.
#[derive(Debug, Clone, PartialEq)]
pub struct Threshold {
    /// Encounter set.
    pub encounter_set: String,
    /// Drone airframe.
    pub drone: String,
    /// The parameter held fixed: the delay (s) for a range requirement, the range (nmi) for a
    /// delay requirement.
    pub at: f64,
    /// Criterion: `"astm"` or `"sbs"`.
    pub criterion: &'static str,
    /// The value meeting it by the point estimates (`None`: no value run meets it).
    pub by_point: Option<f64>,
    /// The value meeting it by the 95 % bounds.
    pub by_bounds: Option<f64>,
    /// The grid's end on the easy side: the smallest range run (a range requirement) or the
    /// largest delay run (a delay requirement). A threshold there is only a bound: the true
    /// requirement may lie beyond the grid.
    pub grid_edge: f64,
}

/// Everything the section shows.
#[derive(Debug, Clone, PartialEq)]
pub struct DroneRequirement {
    /// The constants (from `[requirement]`, else the defaults).
    pub constants: RequirementSpec,
    /// Drone configurations in file order.
    pub rows: Vec<DroneRow>,
    /// Smallest sensor range per (set, drone, delay) and criterion, nmi.
    pub smallest_range: Vec<Threshold>,
    /// Largest delay per (set, drone, range) and criterion, s.
    pub largest_delay: Vec<Threshold>,
}

/// The section's numbers; `None` when no configuration has a `daa` role.
pub fn analyse(configs: &[ConfigurationRow], constants: RequirementSpec) -> Option<DroneRequirement> {
    let c = &constants;
    let triple = |v: f64, lo: f64, hi: f64| (v, lo, hi);
    let rows: Vec<DroneRow> = configs
        .iter()
        .filter(|r| r.has_daa())
        .map(|r| {
            let (drone, crewed) = if r.drone_is_ownship() {
                (r.ownship.clone(), r.intruder.clone())
            } else {
                (r.intruder.clone(), r.ownship.clone())
            };
            let baseline = configs
                .iter()
                .find(|b| {
                    !b.has_daa()
                        && b.intruder == crewed
                        && b.visual_range_nmi == r.visual_range_nmi
                        && b.beta_per_sr_s == r.beta_per_sr_s
                        && b.scan == r.scan
                })
                .map(|b| Baseline {
                    config_id: b.config_id.clone(),
                    rr: triple(b.rr, b.rr_ci_lo, b.rr_ci_hi),
                    p_mac: (
                        b.rr * c.p_mac_given_nmac_crewed,
                        b.rr_ci_lo * c.p_mac_given_nmac_crewed,
                        b.rr_ci_hi * c.p_mac_given_nmac_crewed,
                    ),
                });
            let p = c.p_mac_given_nmac_drone;
            let p_mac = p.map(|q| (r.rr * q, r.rr_ci_lo * q, r.rr_ci_hi * q));
            let high = p[0].max(p[1]);
            let meets_sbs =
                baseline.as_ref().map_or([false; 2], |b| [r.rr * high <= b.p_mac.0, r.rr_ci_hi * high <= b.p_mac.1]);
            DroneRow {
                config_id: r.config_id.clone(),
                encounter_set: r.encounter_set.clone(),
                drone,
                crewed,
                sensor_range_nmi: r.sensor_range_nmi.unwrap_or(f64::NAN),
                daa_delay_s: r.daa_delay_s.unwrap_or(f64::NAN),
                rr: triple(r.rr, r.rr_ci_lo, r.rr_ci_hi),
                unresolved: triple(r.rr_unresolved, r.unresolved_ci_lo, r.unresolved_ci_hi),
                induced: triple(r.rr_induced, r.induced_ci_lo, r.induced_ci_hi),
                p_mac,
                baseline,
                meets_astm: [r.rr <= c.rr_limit, r.rr_ci_hi <= c.rr_limit],
                meets_sbs,
            }
        })
        .collect();
    if rows.is_empty() {
        return None;
    }
    let (smallest_range, largest_delay) = thresholds(&rows);
    Some(DroneRequirement { constants, rows, smallest_range, largest_delay })
}

/// Whether a row meets a criterion: [by the point estimate, by the bounds].
type Meets = fn(&DroneRow) -> [bool; 2];

/// A row's value of a grid parameter (sensor range, nmi, or delay, s).
type Key = fn(&DroneRow) -> f64;

/// One requirement search: hold `held`, and per value of it find the extreme of `varied` that
/// meets the criterion (`largest`: the largest, else the smallest).
struct Search {
    held: Key,
    varied: Key,
    largest: bool,
}

impl Search {
    /// The thresholds of one (set, drone) group `of`, for every value of `held` and criterion.
    fn run(&self, of: &[&DroneRow], out: &mut Vec<Threshold>) {
        let criteria: [(&'static str, Meets); 2] = [("astm", |r| r.meets_astm), ("sbs", |r| r.meets_sbs)];
        let extreme = |vs: &mut dyn Iterator<Item = f64>| {
            if self.largest { vs.reduce(f64::max) } else { vs.reduce(f64::min) }
        };
        for (criterion, meets) in criteria {
            for held in sorted_values(of.iter().map(|r| (self.held)(r))) {
                let at: Vec<&DroneRow> = of.iter().copied().filter(|r| (self.held)(r) == held).collect();
                let pick = |which: usize| {
                    extreme(
                        &mut at.iter().filter(|r| meets(r)[which]).map(|r| (self.varied)(r)).filter(|v| !v.is_nan()),
                    )
                };
                out.push(Threshold {
                    encounter_set: of[0].encounter_set.clone(),
                    drone: of[0].drone.clone(),
                    at: held,
                    criterion,
                    by_point: pick(0),
                    by_bounds: pick(1),
                    grid_edge: extreme(&mut at.iter().map(|r| (self.varied)(r))).unwrap_or(f64::NAN),
                });
            }
        }
    }
}

/// The requirements: per (set, drone, delay) the smallest range, per (set, drone, range) the
/// largest delay, that meet each criterion (NaN comparisons never meet).
fn thresholds(rows: &[DroneRow]) -> (Vec<Threshold>, Vec<Threshold>) {
    let range = Search { held: |r| r.daa_delay_s, varied: |r| r.sensor_range_nmi, largest: false };
    let delay = Search { held: |r| r.sensor_range_nmi, varied: |r| r.daa_delay_s, largest: true };
    let (mut by_range, mut by_delay) = (Vec::new(), Vec::new());
    for (set, drone) in distinct(rows.iter().map(|r| (r.encounter_set.clone(), r.drone.clone()))) {
        let of: Vec<&DroneRow> = rows.iter().filter(|r| r.encounter_set == set && r.drone == drone).collect();
        range.run(&of, &mut by_range);
        delay.run(&of, &mut by_delay);
    }
    (by_range, by_delay)
}

/// The figure: per drone set, RR against sensor range, one line per (drone, delay), with the
/// ASTM limit and the baseline's RR band (its 95 % CI).
pub fn figure(req: &DroneRequirement) -> Figure {
    let sets = distinct(req.rows.iter().map(|r| r.encounter_set.clone()));
    let panels: Vec<Chart> = sets
        .iter()
        .map(|set| {
            let rows: Vec<&DroneRow> = req.rows.iter().filter(|r| &r.encounter_set == set).collect();
            let ranges = sorted_values(rows.iter().map(|r| r.sensor_range_nmi));
            let (x0, x1) = (ranges.first().copied().unwrap_or(0.0), ranges.last().copied().unwrap_or(1.0));
            let lines = distinct(rows.iter().map(|r| (r.drone.clone(), r.daa_delay_s.to_bits())));
            // Colour by delay, marker by drone: the drones' lines nearly coincide (the crewed
            // pilot seldom sees any of them in time), the delays' do not.
            let drones = distinct(rows.iter().map(|r| r.drone.clone()));
            let delays = distinct(rows.iter().map(|r| r.daa_delay_s.to_bits()));
            let markers = [Marker::Circle, Marker::Square, Marker::Triangle, Marker::Cross];
            let mut series: Vec<XySeries> = lines
                .iter()
                .map(|(drone, delay_bits)| {
                    let color = delays.iter().position(|d| d == delay_bits).unwrap_or(0);
                    let marker = markers[drones.iter().position(|d| d == drone).unwrap_or(0) % markers.len()];
                    let mut pts: Vec<(f64, f64)> = rows
                        .iter()
                        .filter(|r| &r.drone == drone && r.daa_delay_s.to_bits() == *delay_bits)
                        .map(|r| (r.sensor_range_nmi, r.rr.0))
                        .collect();
                    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                    let mut s = XySeries::line(String::new(), pts, color);
                    s.marker = marker;
                    s
                })
                .collect();
            // The legend names each colour and each marker once (legend-only entries).
            let hidden = Vec::new();
            for (k, bits) in delays.iter().enumerate() {
                series.push(XySeries::line(format!("delay {} s", f64::from_bits(*bits)), hidden.clone(), k));
            }
            for (k, drone) in drones.iter().enumerate() {
                series.push(XySeries::scatter(drone.clone(), hidden.clone(), markers[k % markers.len()], 7));
            }
            series.push(XySeries::reference(
                format!("ASTM F3442 RR = {}", req.constants.rr_limit),
                vec![(x0, req.constants.rr_limit), (x1, req.constants.rr_limit)],
            ));
            if let Some(b) = rows.iter().find_map(|r| r.baseline.as_ref()) {
                series.push(XySeries::reference(
                    format!("see and be seen RR 95 % CI ({})", b.config_id),
                    vec![(x0, b.rr.1), (x1, b.rr.1)],
                ));
                series.push(XySeries::reference(String::new(), vec![(x0, b.rr.2), (x1, b.rr.2)]));
            }
            Chart::Xy(XyChart {
                title: format!("Drone DAA: risk ratio vs sensor range, {set}"),
                x_label: "sensor detection range (nmi)".into(),
                y_label: "risk ratio".into(),
                series,
                x_range: None,
                y_range: Some((0.0, 1.05)),
                legend: LegendCorner::LowerLeft,
            })
        })
        .collect();
    let cols = panels.len().clamp(1, 2);
    let rows = panels.len().div_ceil(cols) as u32;
    Figure { title: String::new(), panels, cols, size_px: (700 * cols as u32, 480 * rows.max(1)) }
}

/// Writes the figure into `out_dir` (PNG and SVG); returns it and its PNG bytes.
pub fn write_figure(req: &DroneRequirement, out_dir: &Path) -> Result<(FigureFile, Vec<u8>), PlotError> {
    let fig = figure(req);
    let (png, svg) = (out_dir.join(format!("{FIGURE_ID}.png")), out_dir.join(format!("{FIGURE_ID}.svg")));
    write_png(&fig, &png)?;
    write_svg(&fig, &svg)?;
    let bytes = std::fs::read(&png).map_err(|error| PlotError::Io { path: png.clone(), error })?;
    let file = FigureFile {
        id: FIGURE_ID.into(),
        title: "Drone DAA: risk ratio against sensor range".into(),
        caption: format!(
            "NMAC risk ratio of the drone configurations against the DAA sensor's detection range (nmi), one \
             line per drone airframe (marker) and remote-pilot delay (colour); dashed: ASTM F3442's RR = {} and the 95 % CI of \
             the see-and-be-seen baseline (crewed–crewed, same intruder airframe, R, β, scan).",
            req.constants.rr_limit
        ),
        png,
        svg,
        size_px: fig.size_px,
        values: None,
    };
    Ok((file, bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(id: &str, daa: bool, range: f64, delay: f64, rr: f64, hi: f64) -> ConfigurationRow {
        ConfigurationRow {
            config_id: id.into(),
            encounter_set: if daa { "drone-fw".into() } else { "fixed-wing".into() },
            ownship: if daa { "mavic3".into() } else { "c172".into() },
            intruder: "c172".into(),
            visual_range_nmi: 3.0,
            beta_per_sr_s: 17000.0,
            rr,
            rr_ci_lo: rr * 0.5,
            rr_ci_hi: hi,
            own_role: (if daa { "daa" } else { "pilot" }).parse().ok(),
            int_role: "pilot".parse().ok(),
            sensor_range_nmi: daa.then_some(range),
            daa_delay_s: daa.then_some(delay),
            ..ConfigurationRow::default()
        }
    }

    #[test]
    fn thresholds_by_point_and_by_bounds() {
        let rows = vec![
            row("base", false, 0.0, 0.0, 0.1, 0.14),
            row("a", true, 0.5, 5.0, 0.6, 0.8),
            row("b", true, 1.0, 5.0, 0.25, 0.35),
            row("c", true, 2.0, 5.0, 0.1, 0.2),
            row("d", true, 2.0, 10.0, 0.4, 0.5),
        ];
        let req = analyse(&rows, RequirementSpec::default()).expect("drone rows");
        assert_eq!(req.rows.len(), 4);
        let b = req.rows[0].baseline.as_ref().expect("baseline");
        assert_eq!(b.config_id, "base");
        assert!((b.p_mac.0 - 0.0025).abs() < 1e-15);
        // (b): 0.6 × 0.001 = 6e-4 ≤ 2.5e-3 (point); 0.8 × 0.001 = 8e-4 ≤ 0.05 × 0.025 = 1.25e-3.
        assert_eq!(req.rows[0].meets_sbs, [true, true]);
        assert_eq!(req.rows[0].meets_astm, [false, false]);
        let astm_at_5 = req.smallest_range.iter().find(|t| t.criterion == "astm" && t.at == 5.0).unwrap();
        assert_eq!((astm_at_5.by_point, astm_at_5.by_bounds), (Some(1.0), Some(2.0)));
        let astm_at_10 = req.smallest_range.iter().find(|t| t.criterion == "astm" && t.at == 10.0).unwrap();
        assert_eq!((astm_at_10.by_point, astm_at_10.by_bounds), (None, None));
        let delay_at_2 = req.largest_delay.iter().find(|t| t.criterion == "astm" && t.at == 2.0).unwrap();
        assert_eq!((delay_at_2.by_point, delay_at_2.by_bounds), (Some(5.0), Some(5.0)));
        assert_eq!(figure(&req).panels.len(), 1);
        assert!(analyse(&rows[..1], RequirementSpec::default()).is_none());
    }
}
