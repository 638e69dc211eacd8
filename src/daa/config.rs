//! DAIDALUS v2.0.1 parameters (avoidance.md §6.4, §6.5), held in SI units.
//!
//! [`Config::default`] is `new Daidalus()` of v2.0.1 (without an alerter); `.conf` files are
//! read by [`super::conf_file`], which starts from these defaults.

use super::detector::Detector;
use super::region::Region;
use super::si;

/// One alert level of an alerter (§6.2).
#[derive(Debug, Clone, PartialEq)]
pub struct AlertLevel {
    /// Conflict detector of this level.
    pub detector: Detector,
    /// Alerting time, s.
    pub alerting_time_s: f64,
    /// Early alerting time (≥ alerting time), s; used only with hysteresis.
    pub early_alerting_time_s: f64,
    /// Band region of this level.
    pub region: Region,
    /// Spreads (direction rad, speed m/s, vertical speed m/s, altitude m); 0 in every shipped
    /// configuration and not used by this implementation.
    pub spreads: [f64; 4],
}

/// An ordered list of alert levels; level i (1-based) is `levels[i − 1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Alerter {
    /// Alerter name (e.g. `DWC_Phase_I`).
    pub name: String,
    /// Levels in increasing severity.
    pub levels: Vec<AlertLevel>,
}

/// DAIDALUS parameters in SI units (m, s, rad, m/s, m/s²).
#[derive(Debug, Clone, PartialEq)]
#[allow(missing_docs)] // each field is the `.conf` key of the same name (avoidance.md §6.4)
pub struct Config {
    pub lookahead_time: f64,
    pub left_hdir: f64,
    pub right_hdir: f64,
    pub min_hs: f64,
    pub max_hs: f64,
    pub min_vs: f64,
    pub max_vs: f64,
    pub min_alt: f64,
    pub max_alt: f64,
    pub below_relative_hs: f64,
    pub above_relative_hs: f64,
    pub below_relative_vs: f64,
    pub above_relative_vs: f64,
    pub below_relative_alt: f64,
    pub above_relative_alt: f64,
    pub step_hdir: f64,
    pub step_hs: f64,
    pub step_vs: f64,
    pub step_alt: f64,
    pub horizontal_accel: f64,
    pub vertical_accel: f64,
    pub turn_rate: f64,
    pub bank_angle: f64,
    pub vertical_rate: f64,
    pub min_horizontal_recovery: f64,
    pub min_vertical_recovery: f64,
    pub recovery_hdir: bool,
    pub recovery_hs: bool,
    pub recovery_vs: bool,
    pub recovery_alt: bool,
    pub ca_bands: bool,
    pub ca_factor: f64,
    pub horizontal_nmac: f64,
    pub vertical_nmac: f64,
    pub recovery_stability_time: f64,
    pub hysteresis_time: f64,
    pub persistence_time: f64,
    pub bands_persistence: bool,
    pub persistence_preferred_hdir: f64,
    pub persistence_preferred_hs: f64,
    pub persistence_preferred_vs: f64,
    pub persistence_preferred_alt: f64,
    pub alerting_m: i64,
    pub alerting_n: i64,
    pub conflict_crit: bool,
    pub recovery_crit: bool,
    pub h_pos_z_score: f64,
    pub h_vel_z_score_min: f64,
    pub h_vel_z_score_max: f64,
    pub h_vel_z_distance: f64,
    pub v_pos_z_score: f64,
    pub v_vel_z_score: f64,
    pub contour_thr: f64,
    pub dta_logic: i64,
    pub dta_latitude: f64,
    pub dta_longitude: f64,
    pub dta_radius: f64,
    pub dta_height: f64,
    pub dta_alerter: i64,
    pub ownship_centric_alerting: bool,
    pub corrective_region: Region,
    pub alerters: Vec<Alerter>,
}

impl Default for Config {
    /// `new Daidalus()` of v2.0.1 (§6.4): no alerter, corrective region NEAR.
    fn default() -> Self {
        Self {
            lookahead_time: 180.0,
            left_hdir: 180.0 * si::DEG,
            right_hdir: 180.0 * si::DEG,
            min_hs: 10.0 * si::KNOT,
            max_hs: 700.0 * si::KNOT,
            min_vs: -6000.0 * si::FPM,
            max_vs: 6000.0 * si::FPM,
            min_alt: 100.0 * si::FT,
            max_alt: 50000.0 * si::FT,
            below_relative_hs: 0.0,
            above_relative_hs: 0.0,
            below_relative_vs: 0.0,
            above_relative_vs: 0.0,
            below_relative_alt: 0.0,
            above_relative_alt: 0.0,
            step_hdir: 1.0 * si::DEG,
            step_hs: 5.0 * si::KNOT,
            step_vs: 100.0 * si::FPM,
            step_alt: 100.0 * si::FT,
            horizontal_accel: 2.0,
            vertical_accel: 0.25 * si::G,
            turn_rate: 3.0 * si::DEG,
            bank_angle: 0.0,
            vertical_rate: 500.0 * si::FPM,
            min_horizontal_recovery: 0.0,
            min_vertical_recovery: 0.0,
            recovery_hdir: true,
            recovery_hs: true,
            recovery_vs: true,
            recovery_alt: true,
            ca_bands: false,
            ca_factor: 0.1,
            horizontal_nmac: 500.0 * si::FT,
            vertical_nmac: 100.0 * si::FT,
            recovery_stability_time: 3.0,
            hysteresis_time: 0.0,
            persistence_time: 0.0,
            bands_persistence: false,
            persistence_preferred_hdir: 0.0,
            persistence_preferred_hs: 0.0,
            persistence_preferred_vs: 0.0,
            persistence_preferred_alt: 0.0,
            alerting_m: 0,
            alerting_n: 0,
            conflict_crit: false,
            recovery_crit: false,
            h_pos_z_score: 0.0,
            h_vel_z_score_min: 0.0,
            h_vel_z_score_max: 0.0,
            h_vel_z_distance: 0.0,
            v_pos_z_score: 0.0,
            v_vel_z_score: 0.0,
            contour_thr: 180.0 * si::DEG,
            dta_logic: 0,
            dta_latitude: 0.0,
            dta_longitude: 0.0,
            dta_radius: 0.0,
            dta_height: 0.0,
            dta_alerter: 0,
            ownship_centric_alerting: true,
            corrective_region: Region::Near,
            alerters: Vec::new(),
        }
    }
}

impl Config {
    /// The alerter used for traffic with (1-based) alerter index `index` (DTA logic off).
    pub fn alerter(&self, index: usize) -> Option<&Alerter> {
        index.checked_sub(1).and_then(|i| self.alerters.get(i))
    }

    /// This configuration with alerter `index` (1-based) as its only alerter, so that an
    /// evaluation of alerter 1 (the closed loop's) uses it; DTA logic off, since its alerter
    /// index no longer holds. `None` when there is no such alerter.
    pub fn with_only_alerter(&self, index: usize) -> Option<Config> {
        let alerter = self.alerter(index)?.clone();
        Some(Config { alerters: vec![alerter], dta_logic: 0, dta_alerter: 0, ..self.clone() })
    }
}
