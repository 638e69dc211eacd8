//! Scenario alerting with DAIDALUS hysteresis (avoidance.md §6.2) and the DaidalusAlerting
//! CSV layout of the reference scenario outputs (`reference/daidalus-v2.0.1/README.md`,
//! `scenarios/`): one `Daidalus`-like state per scenario, fed in time order.
//!
//! Per intruder: the raw level uses early_alerting_time for the level last output; then
//! M-of-N (a level passes when at least M of the last N raw values reach it), and persistence
//! (a lower value is held until persistence_time has passed since the output last rose). The state resets when time goes back or jumps by more than hysteresis_time.

use std::collections::{BTreeMap, VecDeque};

use super::config::{Alerter, Config};
use super::daa_file::DaaRow;
use super::detector::{Detector, WcvKind, dcpa, tcpa};
use super::si;
use super::state::TrafficState;

/// Per-intruder hysteresis state.
#[derive(Debug, Clone, Default)]
pub struct Hysteresis {
    last_time: Option<f64>,
    window: VecDeque<usize>,
    out: usize,
    out_time: f64,
}

impl Hysteresis {
    /// The last output level (0 before any step).
    pub fn last(&self) -> usize {
        self.out
    }

    /// Applies M-of-N and persistence to raw level `raw` at time `t_s`.
    pub fn step(&mut self, cfg: &Config, raw: usize, t_s: f64) -> usize {
        let reset = match self.last_time {
            None => true,
            Some(lt) => t_s < lt || t_s - lt > cfg.hysteresis_time.max(0.0) + 1e-9,
        };
        if reset {
            *self = Hysteresis::default();
        }
        self.last_time = Some(t_s);
        let (m, n) = (cfg.alerting_m.max(0) as usize, cfg.alerting_n.max(0) as usize);
        let mofn = if m > 0 && n >= m && !reset {
            self.window.push_back(raw);
            while self.window.len() > n {
                self.window.pop_front();
            }
            let top = self.window.iter().copied().max().unwrap_or(0);
            (0..=top).rev().find(|&l| self.window.iter().filter(|&&x| x >= l).count() >= m).unwrap_or(0)
        } else {
            if m > 0 && n >= m {
                self.window.push_back(raw);
            }
            if reset && m > 1 { 0 } else { raw }
        };
        if mofn >= self.out {
            if mofn > self.out {
                self.out_time = t_s;
            }
            self.out = mofn;
        } else if t_s - self.out_time >= cfg.persistence_time {
            self.out = mofn;
            self.out_time = t_s;
        }
        self.out
    }
}

/// Raw alert level with early alerting time for level `early` (1-based; 0 = none).
pub fn raw_alert(cfg: &Config, alerter: &Alerter, s: super::vect::Vect3, v: super::vect::Vect3, early: usize) -> usize {
    for (i, l) in alerter.levels.iter().enumerate().rev() {
        let t = if i + 1 == early && cfg.hysteresis_time > 0.0 { l.early_alerting_time_s } else { l.alerting_time_s };
        if l.detector.conflict_detection(s, v, 0.0, cfg.lookahead_time).conflict_before(t.min(cfg.lookahead_time)) {
            return i + 1;
        }
    }
    0
}

/// Formats a double as DaidalusAlerting does with 6 decimals (trailing zeros removed,
/// at least one decimal).
pub fn fmt6(x: f64) -> String {
    let mut s = format!("{x:.6}");
    while s.ends_with('0') && !s.ends_with(".0") {
        s.pop();
    }
    if s == "-0.0" { "0.0".into() } else { s }
}

/// The header and units lines of the DaidalusAlerting CSV for `levels` alert levels.
pub fn csv_header(levels: usize) -> String {
    let mut h = String::from(" Time, Ownship, Traffic, Alerter, Alert Level");
    let mut u = String::from("[s],,,,");
    for i in 1..=levels {
        h.push_str(&format!(", Time to Volume of Alert({i})"));
        u.push_str(", [s]");
    }
    h.push_str(", Horizontal Separation, Vertical Separation, Horizontal Closure Rate, Vertical Closure Rate, Projected HMD, Projected VMD, Projected TCPA, Projected DCPA, Projected TCOA, Projected TAUMOD (WCV*)\n");
    u.push_str(", [nmi], [ft], [knot], [fpm], [nmi], [ft], [s], [nmi], [s], [s]\n");
    h + &u
}

/// Runs a scenario and returns the CSV text (header included).
pub fn alerting_csv(cfg: &Config, rows: &[DaaRow]) -> String {
    let mut out = csv_header(cfg.alerters.iter().map(|a| a.levels.len()).max().unwrap_or(0));
    let mut hyst: BTreeMap<String, Hysteresis> = BTreeMap::new();
    let mut i = 0;
    while i < rows.len() {
        let t = rows[i].time_s;
        let mut j = i + 1;
        while j < rows.len() && rows[j].time_s == t {
            j += 1;
        }
        let own_row = &rows[i];
        let (lat0, lon0) = match own_row.pos {
            super::daa_file::Position::LatLon { lat_rad, lon_rad, .. } => (lat_rad, lon_rad),
            super::daa_file::Position::Xyz(_) => (0.0, 0.0),
        };
        let own = TrafficState {
            s: own_row.pos.project(lat0, lon0),
            v: super::daa_file::project_velocity(&own_row.pos, own_row.vel, lat0, lon0),
        };
        for r in &rows[i + 1..j] {
            let intr = TrafficState {
                s: r.pos.project(lat0, lon0),
                v: super::daa_file::project_velocity(&r.pos, r.vel, lat0, lon0),
            };
            let idx = if cfg.ownship_centric_alerting { own_row.alerter } else { r.alerter };
            let Some(alerter) = cfg.alerter(idx.max(1)) else { continue };
            let (s, v) = own.relative_to(&intr);
            let h = hyst.entry(r.name.clone()).or_default();
            let raw = raw_alert(cfg, alerter, s, v, h.last());
            let level = h.step(cfg, raw, t);
            out.push_str(&format!("{}, {}, {}, {}, {}", fmt6(t), own_row.name, r.name, idx.max(1), level));
            for l in &alerter.levels {
                let cd = l.detector.conflict_detection(s, v, 0.0, cfg.lookahead_time);
                out.push_str(&if cd.conflict() { format!(", {}", fmt6(cd.time_in)) } else { ", infty".into() });
            }
            let (sh, vh) = (s.h(), v.h());
            let tla = cfg.lookahead_time;
            let tc = tcpa(sh, vh).max(0.0);
            let hmd = sh.linear(vh, tc.min(tla)).norm();
            let vmd = if v.z == 0.0 { s.z.abs() } else { (s.z + (-s.z / v.z).clamp(0.0, tla) * v.z).abs() };
            let tcoa = if v.z == 0.0 { if s.z == 0.0 { 0.0 } else { -1.0 } } else { -s.z / v.z };
            let dthr = alerter
                .levels
                .get(1)
                .and_then(|l| match l.detector {
                    Detector::Wcv(WcvKind::Taumod, t) => Some(t.dthr_m),
                    _ => None,
                })
                .unwrap_or(0.0);
            let taumod = super::detector::taumod(dthr, sh, vh);
            let _ = dcpa;
            out.push_str(&format!(
                ", {}, {}, {}, {}, {}, {}, {}, {}, {}, {}\n",
                fmt6(sh.norm() / si::NMI),
                fmt6(s.z.abs() / si::FT),
                fmt6(vh.norm() / si::KNOT),
                fmt6(v.z.abs() / si::FPM),
                fmt6(hmd / si::NMI),
                fmt6(vmd / si::FT),
                fmt6(tc),
                fmt6(sh.linear(vh, tc).norm() / si::NMI),
                if tcoa < 0.0 { String::new() } else { fmt6(tcoa) },
                if taumod <= 0.0 { String::new() } else { fmt6(taumod) },
            ));
        }
        i = j;
    }
    out
}
