//! Built-in DAIDALUS v2.0.1 configurations (avoidance.md §2.2, §6.4), so a run needs no `.conf`
//! file on a fresh machine.
//!
//! [`Config::builtin_noncoop`] is the DEGAS `setDaidalusToNoncoop` build: the v2.0.1 defaults,
//! `set_Buffered_WC_DO_365(true)` (CA bands on, corrective region MID, minimum vertical recovery
//! 450 ft) and the noncoop setters (minimum altitude 0 ft, recovery stability 3 s, minimum
//! horizontal recovery 0.55002 nmi, CA factor 0.1), with one three-level WCV_TAUMOD alerter
//! `DEGAS` (DTHR 0.55002 nmi, TTHR = TCOA = 0 s):
//!
//! | level | region | ZTHR | alerting / early alerting time |
//! |---|---|---|---|
//! | 1 preventive | NONE | 750 ft | 60 / 75 s |
//! | 2 corrective | MID | 450 ft | 60 / 75 s |
//! | 3 warning | NEAR | 450 ft | 30 / 55 s |
//!
//! It equals, parameter for parameter, `DEGAS_noncoop.conf` of the DAIDALUS v2.0.1 reference
//! set read with [`super::conf_file::read`] (integration test `daa_builtin`).
//!
//! [`Config::builtin_do365a`] is the RTCA DO-365A configuration without SUM of the same
//! reference set (`DO_365A_no_SUM.conf`), a drone detect-and-avoid configuration: hysteresis
//! 5 s, persistence 4 s, 2-of-4 alerting, DTA, and two WCV_TAUMOD alerters, `DWC_Phase_I`
//! (DTHR 0.66 nmi, TTHR 35 s) and `DWC_Phase_II` (DTHR 1500 ft, TTHR 0 s):
//!
//! | alerter | level | region | ZTHR | alerting / early alerting time |
//! |---|---|---|---|---|
//! | Phase I | 1 | NONE | 700 ft | 55 / 75 s |
//! | Phase I | 2 | MID | 450 ft | 55 / 75 s |
//! | Phase I | 3 | NEAR | 450 ft | 25 / 55 s |
//! | Phase II | 1–3 | NONE, MID, NEAR | 450 ft | 45 / 75 s |

use super::config::{AlertLevel, Alerter, Config};
use super::detector::{Detector, WcvKind, WcvTable};
use super::region::Region;
use super::si;

/// Label of [`Config::builtin_noncoop`] in run summaries.
pub const BUILTIN_NONCOOP_LABEL: &str = "builtin:noncoop";

/// DEGAS noncoop horizontal threshold (DTHR, minimum horizontal recovery), nmi.
pub const NONCOOP_DTHR_NMI: f64 = 0.55002;

/// Label of [`Config::builtin_do365a`] in run summaries.
pub const BUILTIN_DO365A_LABEL: &str = "builtin:do365a";

/// Every built-in label ([`Config::builtin_named`]).
pub const BUILTIN_LABELS: [&str; 2] = [BUILTIN_NONCOOP_LABEL, BUILTIN_DO365A_LABEL];

/// A WCV_TAUMOD alert level without spreads: DTHR in m, ZTHR in ft, TTHR in s (TCOA 0),
/// (alerting, early alerting) time in s.
fn taumod_level(dthr_m: f64, zthr_ft: f64, tthr_s: f64, times_s: (f64, f64), region: Region) -> AlertLevel {
    AlertLevel {
        detector: Detector::Wcv(WcvKind::Taumod, WcvTable { dthr_m, zthr_m: zthr_ft * si::FT, tthr_s, tcoa_s: 0.0 }),
        alerting_time_s: times_s.0,
        early_alerting_time_s: times_s.1,
        region,
        spreads: [0.0; 4],
    }
}

impl Config {
    /// The study's non-cooperative DAIDALUS v2.0.1 configuration (DEGAS `setDaidalusToNoncoop`,
    /// avoidance.md §2.2); see the module documentation for the parameter table. SI units, like
    /// every [`Config`]; the arithmetic (value × unit factor) is the `.conf` reader's, so the
    /// result is bit-identical to reading `DEGAS_noncoop.conf`.
    pub fn builtin_noncoop() -> Self {
        let level = |z_ft, alerting_time_s, early_alerting_time_s, region| {
            taumod_level(NONCOOP_DTHR_NMI * si::NMI, z_ft, 0.0, (alerting_time_s, early_alerting_time_s), region)
        };
        Config {
            min_alt: 0.0 * si::FT,
            min_horizontal_recovery: NONCOOP_DTHR_NMI * si::NMI,
            min_vertical_recovery: 450.0 * si::FT,
            ca_bands: true,
            ca_factor: 0.1,
            recovery_stability_time: 3.0,
            turn_rate: 3.0 * si::DEG,
            vertical_rate: 500.0 * si::FPM,
            corrective_region: Region::Mid,
            alerters: vec![Alerter {
                name: "DEGAS".into(),
                levels: vec![
                    level(750.0, 60.0, 75.0, Region::None),
                    level(450.0, 60.0, 75.0, Region::Mid),
                    level(450.0, 30.0, 55.0, Region::Near),
                ],
            }],
            ..Config::default()
        }
    }
}

impl Config {
    /// The built-in configuration with this label (one of [`BUILTIN_LABELS`]), if any.
    pub fn builtin_named(label: &str) -> Option<Self> {
        match label {
            BUILTIN_NONCOOP_LABEL => Some(Self::builtin_noncoop()),
            BUILTIN_DO365A_LABEL => Some(Self::builtin_do365a()),
            _ => None,
        }
    }

    /// The DO-365A (no SUM) DAIDALUS v2.0.1 configuration of the reference set; see the module
    /// documentation. Bit-identical to reading `DO_365A_no_SUM.conf`.
    pub fn builtin_do365a() -> Self {
        let level = taumod_level;
        let (phase_1, phase_2) = (0.66 * si::NMI, 1500.0 * si::FT);
        Config {
            min_horizontal_recovery: 0.66 * si::NMI,
            min_vertical_recovery: 450.0 * si::FT,
            ca_bands: true,
            hysteresis_time: 5.0,
            persistence_time: 4.0,
            bands_persistence: true,
            persistence_preferred_hdir: 15.0 * si::DEG,
            persistence_preferred_hs: 100.0 * si::KNOT,
            persistence_preferred_vs: 250.0 * si::FPM,
            persistence_preferred_alt: 250.0 * si::FT,
            alerting_m: 2,
            alerting_n: 4,
            h_pos_z_score: 1.5,
            h_vel_z_score_min: 0.5,
            h_vel_z_score_max: 1.0,
            h_vel_z_distance: 5.0 * si::NMI,
            v_pos_z_score: 0.75,
            v_vel_z_score: 1.5,
            dta_radius: 4.2 * si::NMI,
            dta_height: 2000.0 * si::FT,
            dta_alerter: 2,
            ownship_centric_alerting: false,
            corrective_region: Region::Mid,
            alerters: vec![
                Alerter {
                    name: "DWC_Phase_I".into(),
                    levels: vec![
                        level(phase_1, 700.0, 35.0, (55.0, 75.0), Region::None),
                        level(phase_1, 450.0, 35.0, (55.0, 75.0), Region::Mid),
                        level(phase_1, 450.0, 35.0, (25.0, 55.0), Region::Near),
                    ],
                },
                Alerter {
                    name: "DWC_Phase_II".into(),
                    levels: vec![
                        level(phase_2, 450.0, 0.0, (45.0, 75.0), Region::None),
                        level(phase_2, 450.0, 0.0, (45.0, 75.0), Region::Mid),
                        level(phase_2, 450.0, 0.0, (45.0, 75.0), Region::Near),
                    ],
                },
            ],
            ..Config::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noncoop_thresholds_in_si() {
        let c = Config::builtin_noncoop();
        let a = c.alerter(1).expect("alerter 1");
        assert_eq!(a.levels.len(), 3);
        // 0.55002 nmi = 1018.637 m = 3342 ft (avoidance.md §2.2).
        let Detector::Wcv(WcvKind::Taumod, t) = a.levels[0].detector else { panic!("TAUMOD") };
        assert!((t.dthr_m - 1018.63704).abs() < 1e-5, "{}", t.dthr_m);
        assert!((t.dthr_m / si::FT - 3342.0).abs() < 0.5);
        assert!((t.zthr_m - 228.6).abs() < 1e-9);
        assert_eq!(c.corrective_region, Region::Mid);
        assert_eq!(c.min_alt, 0.0);
        assert!(c.ca_bands);
    }
}
