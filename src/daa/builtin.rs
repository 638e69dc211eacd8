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

use super::config::{AlertLevel, Alerter, Config};
use super::detector::{Detector, WcvKind, WcvTable};
use super::region::Region;
use super::si;

/// Label of [`Config::builtin_noncoop`] in run summaries.
pub const BUILTIN_NONCOOP_LABEL: &str = "builtin:noncoop";

/// DEGAS noncoop horizontal threshold (DTHR, minimum horizontal recovery), nmi.
pub const NONCOOP_DTHR_NMI: f64 = 0.55002;

impl Config {
    /// The study's non-cooperative DAIDALUS v2.0.1 configuration (DEGAS `setDaidalusToNoncoop`,
    /// avoidance.md §2.2); see the module documentation for the parameter table. SI units, like
    /// every [`Config`]; the arithmetic (value × unit factor) is the `.conf` reader's, so the
    /// result is bit-identical to reading `DEGAS_noncoop.conf`.
    pub fn builtin_noncoop() -> Self {
        let table = |z_ft: f64| WcvTable {
            dthr_m: NONCOOP_DTHR_NMI * si::NMI,
            zthr_m: z_ft * si::FT,
            tthr_s: 0.0,
            tcoa_s: 0.0,
        };
        let level = |z_ft, alerting_time_s, early_alerting_time_s, region| AlertLevel {
            detector: Detector::Wcv(WcvKind::Taumod, table(z_ft)),
            alerting_time_s,
            early_alerting_time_s,
            region,
            spreads: [0.0; 4],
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
