//! A drone's DAA surveillance sensor (docs/simulation.md "Drone DAA"): what the
//! drone's DAIDALUS sees of the intruder, [`SensorModel`], with its presets [`SensorPreset`],
//! and the 1 Hz track it produces, [`SensorTrack`].
//!
//! The loop's DAIDALUS runs at the 1 Hz ticks, so the sensor measures there too. A tick j is a
//! measurement tick when an update time u·P (u = 0, 1, …; P the update period) falls in
//! (j − 1, j] (every tick for P ≤ 1 s). The measurement detects the intruder when, at tick j,
//!
//! - the slant range is ≤ the detection range, and
//! - the azimuth off the drone's heading is within ±`field_of_regard_az_deg` and the elevation
//!   above the drone's horizontal within ±`field_of_regard_el_deg`.
//!
//! A measurement reaches the DAA `latency_s` after it is taken, so at tick k the DAA uses the
//! newest measurement tick j with j + L ≤ k (latency acts in whole ticks, rounded up). If that
//! measurement detected the intruder, the DAA gets its state extrapolated at its measured
//! velocity to tick k (position + velocity·(k − j)); otherwise it has no track (no coasting).

use crate::acquisition::limits::Rule;
use crate::acquisition::named_choice;
use crate::units::degas::FT_PER_NMI;

use super::surveillance::Surveillance;

/// A named sensor: `none`, `adsb`, `radar` (config key `sensor`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SensorPreset {
    /// No surveillance: the DAA never sees the intruder (a drone without DAA).
    None,
    /// ADS-B In against an ADS-B Out intruder: unlimited range and field of regard.
    Adsb,
    /// A small airborne radar (assumed values; see [`SensorModel::preset`]).
    #[default]
    Radar,
}

named_choice!(SensorPreset { None => "none", Adsb => "adsb", Radar => "radar" });

/// What the drone's DAA sees of the intruder (module documentation). Angles are half-widths
/// about the drone's heading and horizontal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorModel {
    /// Detection range, nmi (≥ 0; `inf` = unlimited; 0 = sees nothing).
    pub range_nmi: f64,
    /// Field of regard, azimuth half-width off the heading, deg (0–180).
    pub field_of_regard_az_deg: f64,
    /// Field of regard, elevation half-width off the horizontal, deg (0–90).
    pub field_of_regard_el_deg: f64,
    /// Update period, s (> 0, finite; ≤ 1 s = every tick).
    pub update_period_s: f64,
    /// Latency from measurement to the DAA, s (≥ 0, finite; whole ticks, rounded up).
    pub latency_s: f64,
}

/// Values that replace a preset's ([`SensorModel::preset_with`]; `None` keeps the preset's): the
/// experiment's `[drone_daa]` keys and the `--sensor-*` flags.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SensorOverrides {
    /// Detection range, nmi.
    pub range_nmi: Option<f64>,
    /// Field of regard, azimuth half-width, deg.
    pub field_of_regard_az_deg: Option<f64>,
    /// Field of regard, elevation half-width, deg.
    pub field_of_regard_el_deg: Option<f64>,
    /// Update period, s.
    pub update_period_s: Option<f64>,
    /// Latency, s.
    pub latency_s: Option<f64>,
}

impl SensorModel {
    /// The preset's values with the given overrides (not yet validated).
    pub fn preset_with(p: SensorPreset, o: &SensorOverrides) -> Self {
        let d = Self::preset(p);
        SensorModel {
            range_nmi: o.range_nmi.unwrap_or(d.range_nmi),
            field_of_regard_az_deg: o.field_of_regard_az_deg.unwrap_or(d.field_of_regard_az_deg),
            field_of_regard_el_deg: o.field_of_regard_el_deg.unwrap_or(d.field_of_regard_el_deg),
            update_period_s: o.update_period_s.unwrap_or(d.update_period_s),
            latency_s: o.latency_s.unwrap_or(d.latency_s),
        }
    }

    /// The preset's values. Sources and assumptions:
    ///
    /// | preset | range | field of regard | update | latency | basis |
    /// |---|---|---|---|---|---|
    /// | `none` | 0 | – | 1 s | 0 s | no DAA surveillance |
    /// | `adsb` | unlimited | ±180° × ±90° | 1 s | 0 s | ADS-B Out broadcasts position about twice a second (DO-260B); latency is assumed compensated (14 CFR 91.227) |
    /// | `radar` | 2 nmi | ±110° × ±15° | 1 s | 1 s | field of regard and update period of RTCA DO-366's air-to-air radar; range and latency are **assumptions** for a small drone's radar against a light aircraft |
    pub fn preset(p: SensorPreset) -> Self {
        match p {
            SensorPreset::None => SensorModel {
                range_nmi: 0.0,
                field_of_regard_az_deg: 180.0,
                field_of_regard_el_deg: 90.0,
                update_period_s: 1.0,
                latency_s: 0.0,
            },
            SensorPreset::Adsb => SensorModel {
                range_nmi: f64::INFINITY,
                field_of_regard_az_deg: 180.0,
                field_of_regard_el_deg: 90.0,
                update_period_s: 1.0,
                latency_s: 0.0,
            },
            SensorPreset::Radar => SensorModel {
                range_nmi: 2.0,
                field_of_regard_az_deg: 110.0,
                field_of_regard_el_deg: 15.0,
                update_period_s: 1.0,
                latency_s: 1.0,
            },
        }
    }

    /// An ideal sensor: unlimited range and field of regard, every tick, no latency.
    pub fn ideal() -> Self {
        SensorModel::preset(SensorPreset::Adsb)
    }

    /// Detection range rule: ≥ 0 nmi, `inf` allowed.
    pub const RANGE_NMI: Rule = Rule::new("sensor_range_nmi", "a range ≥ 0 nmi, inf for unlimited", |v| v >= 0.0);
    /// Azimuth half-width rule: 0–180°.
    pub const AZ_DEG: Rule =
        Rule::new("field_of_regard_az_deg", "a half-width in [0, 180] deg", |v| (0.0..=180.0).contains(&v));
    /// Elevation half-width rule: 0–90°.
    pub const EL_DEG: Rule =
        Rule::new("field_of_regard_el_deg", "a half-width in [0, 90] deg", |v| (0.0..=90.0).contains(&v));
    /// Update period rule: finite, > 0 s.
    pub const UPDATE_PERIOD_S: Rule =
        Rule::new("update_period_s", "a finite period > 0 s", |v| v.is_finite() && v > 0.0);
    /// Latency rule: finite, ≥ 0 s.
    pub const LATENCY_S: Rule = Rule::new("latency_s", "a finite latency ≥ 0 s", |v| v.is_finite() && v >= 0.0);

    /// Checks every value by its rule (the first one out of range).
    pub fn validate(&self) -> Result<(), crate::acquisition::limits::OutOfRange> {
        Self::RANGE_NMI.check(self.range_nmi)?;
        Self::AZ_DEG.check(self.field_of_regard_az_deg)?;
        Self::EL_DEG.check(self.field_of_regard_el_deg)?;
        Self::UPDATE_PERIOD_S.check(self.update_period_s)?;
        Self::LATENCY_S.check(self.latency_s)?;
        Ok(())
    }

    /// Whether tick j is a measurement tick: an update time u·P lies in (j − 1, j].
    fn measures_at(&self, j: usize) -> bool {
        let p = self.update_period_s;
        j == 0 || p <= 1.0 || (j as f64 / p).floor() > ((j - 1) as f64 / p).floor()
    }

    /// Whether `own` detects `other` (range and field of regard, module documentation).
    pub fn detects(&self, own: &Surveillance, other: &Surveillance) -> bool {
        let (dn, de, dh) =
            (other.state.n_ft - own.state.n_ft, other.state.e_ft - own.state.e_ft, other.state.h_ft - own.state.h_ft);
        let horizontal_ft = dn.hypot(de);
        if horizontal_ft.hypot(dh) > self.range_nmi * FT_PER_NMI {
            return false;
        }
        let off_heading = (de.atan2(dn) - own.state.psi_rad).to_degrees();
        let az = (off_heading + 180.0).rem_euclid(360.0) - 180.0;
        let el = dh.atan2(horizontal_ft).to_degrees();
        az.abs() <= self.field_of_regard_az_deg && el.abs() <= self.field_of_regard_el_deg
    }
}

/// The sensor's track of the intruder over one run: the measurements taken so far.
#[derive(Debug, Clone)]
pub struct SensorTrack {
    model: SensorModel,
    /// Per measurement tick j (in order): j and the intruder, if detected.
    measured: Vec<(usize, Option<Surveillance>)>,
}

impl SensorTrack {
    /// An empty track of `model`.
    pub fn new(model: SensorModel) -> Self {
        SensorTrack { model, measured: Vec::new() }
    }

    /// Tick k (called once per tick, in order): measures when k is a measurement tick, then
    /// returns what the DAA sees of the intruder at k (`None`: no track).
    pub fn tick(&mut self, k: usize, own: &Surveillance, other: &Surveillance) -> Option<Surveillance> {
        if self.model.measures_at(k) {
            let seen = self.model.detects(own, other).then_some(*other);
            self.measured.push((k, seen));
        }
        let latency = self.model.latency_s;
        let (j, seen) = self.measured.iter().rev().find(|(j, _)| *j as f64 + latency <= k as f64)?;
        let mut s = (*seen)?;
        let age_s = (k - j) as f64;
        if age_s > 0.0 {
            s.state.n_ft += s.rates.n_dot_ftps * age_s;
            s.state.e_ft += s.rates.e_dot_ftps * age_s;
            s.state.h_ft += s.rates.h_dot_ftps * age_s;
        }
        Some(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{AircraftState, StateRates};

    fn at(n_ft: f64, e_ft: f64, h_ft: f64, n_dot_ftps: f64) -> Surveillance {
        Surveillance {
            state: AircraftState { n_ft, e_ft, h_ft, ..AircraftState::default() },
            rates: StateRates { n_dot_ftps, ..StateRates::default() },
        }
    }

    #[test]
    fn range_and_field_of_regard_gate_detection() {
        let radar = SensorModel::preset(SensorPreset::Radar);
        let own = at(0.0, 0.0, 1000.0, 0.0);
        assert!(radar.detects(&own, &at(1.9 * FT_PER_NMI, 0.0, 1000.0, 0.0)));
        assert!(!radar.detects(&own, &at(2.1 * FT_PER_NMI, 0.0, 1000.0, 0.0)), "beyond 2 nmi");
        // 120° off the nose (outside ±110°), inside range.
        let (s, c) = 120f64.to_radians().sin_cos();
        assert!(!radar.detects(&own, &at(c * 6000.0, s * 6000.0, 1000.0, 0.0)));
        // 20° above the horizon (outside ±15°).
        assert!(!radar.detects(&own, &at(5000.0, 0.0, 1000.0 + 5000.0 * 20f64.to_radians().tan(), 0.0)));
        assert!(!SensorModel::preset(SensorPreset::None).detects(&own, &at(10.0, 0.0, 1000.0, 0.0)));
        assert!(SensorModel::ideal().detects(&own, &at(-50.0 * FT_PER_NMI, 0.0, 9000.0, 0.0)));
    }

    /// With P = 2 s and L = 1 s the DAA sees the measurement of tick 2u from tick 2u + 1 on,
    /// extrapolated to the current tick.
    #[test]
    fn update_period_and_latency_delay_and_extrapolate() {
        let model = SensorModel { update_period_s: 2.0, latency_s: 1.0, ..SensorModel::ideal() };
        let mut t = SensorTrack::new(model);
        let own = at(0.0, 0.0, 1000.0, 0.0);
        let truth = |k: usize| at(10_000.0 - 100.0 * k as f64, 0.0, 1000.0, -100.0);
        assert_eq!(t.tick(0, &own, &truth(0)), None, "tick 0's measurement arrives at 1 s");
        let seen: Vec<f64> = (1..=5).map(|k| t.tick(k, &own, &truth(k)).expect("track").state.n_ft).collect();
        // Extrapolation at the measured velocity equals the truth for constant velocity.
        assert_eq!(seen, vec![9900.0, 9800.0, 9700.0, 9600.0, 9500.0]);
        assert_eq!(t.measured.iter().map(|m| m.0).collect::<Vec<_>>(), vec![0, 2, 4]);
    }

    #[test]
    fn a_lost_detection_drops_the_track() {
        let mut t = SensorTrack::new(SensorModel { range_nmi: 1.0, latency_s: 0.0, ..SensorModel::ideal() });
        let own = at(0.0, 0.0, 1000.0, 0.0);
        assert!(t.tick(0, &own, &at(3000.0, 0.0, 1000.0, 0.0)).is_some());
        assert!(t.tick(1, &own, &at(9000.0, 0.0, 1000.0, 0.0)).is_none(), "beyond 1 nmi, no coasting");
    }

    #[test]
    fn presets_obey_their_rules() {
        for p in [SensorPreset::None, SensorPreset::Adsb, SensorPreset::Radar] {
            SensorModel::preset(p).validate().expect("preset in range");
        }
        let bad = SensorModel { update_period_s: -1.0, ..SensorModel::ideal() };
        assert_eq!(bad.validate().unwrap_err().key, "update_period_s");
        let bad = SensorModel { latency_s: f64::NAN, ..SensorModel::ideal() };
        assert_eq!(bad.validate().unwrap_err().key, "latency_s");
        let bad = SensorModel { range_nmi: -0.5, ..SensorModel::ideal() };
        assert_eq!(bad.validate().unwrap_err().key, "sensor_range_nmi");
    }
}
