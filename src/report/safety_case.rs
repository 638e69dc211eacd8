//! The study's safety-case arithmetic (avoidance.md §5.5), computed from the configurations of a
//! results directory, never typed in:
//!
//! - crewed–crewed: P(MAC | nominal NMAC) = RR × P(MAC | NMAC), with P(MAC | NMAC) = 0.025
//!   ([`P_MAC_GIVEN_NMAC`], stated by the study, §5.5); its 95 % CI is the RR CI × 0.025;
//! - drone–crewed: the ASTM F3442 risk-ratio requirement 0.30 ([`ASTM_F3442_MAX_RISK_RATIO`], §5.5)
//!   times the drone–crewed factors [0.001, 0.0006] ([`DRONE_CREWED_FACTORS`], stated by the study
//!   for its drone–crewed comparison) gives the P(MAC) bounds 0.30 × [0.001, 0.0006];
//! - the comparison at the VFR visibility minimum R = 3 nmi ([`VFR_MIN_VISUAL_RANGE_NMI`], the
//!   study's value), per configuration: does see-and-avoid meet RR ≤ 0.30 (upper CI bound), and is
//!   its P(MAC) at or below each drone bound; plus the RR span over all configurations with
//!   R ≥ 3 nmi (the study reports [0.004, 0.24], §5.5, a plausibility range).

use super::results::ConfigurationRow;
pub use crate::metrics::{ASTM_F3442_MAX_RISK_RATIO, P_MAC_GIVEN_NMAC};

/// Drone–crewed factors multiplying the ASTM F3442 requirement ("0.30 × [0.001, 0.0006]", the
/// study's drone–crewed comparison). They play the role of P(MAC | NMAC) for a small drone meeting
/// a crewed aircraft; avoidance.md §5.5 does not list them (docs/report.md, "What the report
/// contains").
pub const DRONE_CREWED_FACTORS: [f64; 2] = [0.001, 0.0006];

/// VFR visibility minimum used by the study for the comparison, nmi (avoidance.md §5.5).
pub const VFR_MIN_VISUAL_RANGE_NMI: f64 = 3.0;

/// The constants of the arithmetic (defaults = the study's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetyConstants {
    /// P(MAC | NMAC), crewed–crewed (0.025).
    pub p_mac_given_nmac: f64,
    /// ASTM F3442 maximum risk ratio (0.30).
    pub max_risk_ratio: f64,
    /// Drone–crewed factors ([0.001, 0.0006]).
    pub drone_factors: [f64; 2],
    /// Visual range of the comparison, nmi (3).
    pub vfr_min_nmi: f64,
}

impl Default for SafetyConstants {
    fn default() -> Self {
        SafetyConstants {
            p_mac_given_nmac: P_MAC_GIVEN_NMAC,
            max_risk_ratio: ASTM_F3442_MAX_RISK_RATIO,
            drone_factors: DRONE_CREWED_FACTORS,
            vfr_min_nmi: VFR_MIN_VISUAL_RANGE_NMI,
        }
    }
}

impl SafetyConstants {
    /// The drone–crewed P(MAC) bounds: max RR × each factor (0.30 × [0.001, 0.0006]).
    pub fn drone_p_mac(&self) -> [f64; 2] {
        [self.max_risk_ratio * self.drone_factors[0], self.max_risk_ratio * self.drone_factors[1]]
    }
}

/// One configuration at the comparison visual range.
#[derive(Debug, Clone, PartialEq)]
pub struct SafetyRow {
    /// Configuration id.
    pub config_id: String,
    /// Encounter set.
    pub encounter_set: String,
    /// Area-table source.
    pub area_source: String,
    /// Scan model.
    pub scan: String,
    /// β, sr⁻¹·s⁻¹.
    pub beta_per_sr_s: f64,
    /// Risk ratio and its 95 % CI (lo, hi).
    pub rr: (f64, f64, f64),
    /// P(MAC | nominal NMAC) = RR × P(MAC|NMAC) and its CI (lo, hi).
    pub p_mac: (f64, f64, f64),
    /// RR CI upper bound ≤ the ASTM F3442 maximum (false when undefined).
    pub meets_rr_requirement: bool,
    /// P(MAC) ≤ each drone–crewed bound (point estimate; false when undefined).
    pub within_drone_bound: [bool; 2],
}

/// The safety-case section of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct SafetyCaseSummary {
    /// Constants used.
    pub constants: SafetyConstants,
    /// The drone–crewed P(MAC) bounds 0.30 × factors.
    pub drone_p_mac: [f64; 2],
    /// Configurations at R = `vfr_min_nmi`, in file order.
    pub rows: Vec<SafetyRow>,
    /// (min, max) finite RR over configurations with R ≥ `vfr_min_nmi` (None when there are none).
    pub rr_span_at_or_above_vfr: Option<(f64, f64)>,
    /// Why rows are missing, if they are.
    pub note: Option<String>,
}

/// Computes the safety-case numbers from the configurations.
pub fn safety_case(configs: &[ConfigurationRow], c: SafetyConstants) -> SafetyCaseSummary {
    let drone = c.drone_p_mac();
    let near = |r: f64| (r - c.vfr_min_nmi).abs() <= 1e-9 * c.vfr_min_nmi.max(1.0);
    let rows: Vec<SafetyRow> = configs
        .iter()
        .filter(|r| near(r.visual_range_nmi))
        .map(|r| {
            let p = r.rr * c.p_mac_given_nmac;
            SafetyRow {
                config_id: r.config_id.clone(),
                encounter_set: r.encounter_set.clone(),
                area_source: r.area_source.clone(),
                scan: r.scan.to_string(),
                beta_per_sr_s: r.beta_per_sr_s,
                rr: (r.rr, r.rr_ci_lo, r.rr_ci_hi),
                p_mac: (p, r.rr_ci_lo * c.p_mac_given_nmac, r.rr_ci_hi * c.p_mac_given_nmac),
                meets_rr_requirement: r.rr_ci_hi.is_finite() && r.rr_ci_hi <= c.max_risk_ratio,
                within_drone_bound: [p.is_finite() && p <= drone[0], p.is_finite() && p <= drone[1]],
            }
        })
        .collect();
    let mut span: Option<(f64, f64)> = None;
    for r in configs.iter().filter(|r| r.visual_range_nmi >= c.vfr_min_nmi - 1e-9 && r.rr.is_finite()) {
        span = Some(span.map_or((r.rr, r.rr), |(lo, hi)| (lo.min(r.rr), hi.max(r.rr))));
    }
    let note = rows.is_empty().then(|| {
        format!(
            "no configuration has visual_range_nmi = {}; the VFR-minimum comparison needs R = {} nmi in the sweep",
            c.vfr_min_nmi, c.vfr_min_nmi
        )
    });
    SafetyCaseSummary { constants: c, drone_p_mac: drone, rows, rr_span_at_or_above_vfr: span, note }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(id: &str, r_nmi: f64, rr: f64, lo: f64, hi: f64) -> ConfigurationRow {
        ConfigurationRow {
            config_id: id.into(),
            encounter_set: "fixed-wing".into(),
            scan: "weighted".parse().expect("scan"),
            visual_range_nmi: r_nmi,
            beta_per_sr_s: 8500.0,
            rr,
            rr_ci_lo: lo,
            rr_ci_hi: hi,
            ..Default::default()
        }
    }

    #[test]
    fn drone_bounds_are_0p30_times_the_factors() {
        let d = SafetyConstants::default().drone_p_mac();
        assert!((d[0] - 0.0003).abs() < 1e-15, "{d:?}");
        assert!((d[1] - 0.00018).abs() < 1e-15, "{d:?}");
    }

    #[test]
    fn p_mac_is_rr_times_0p025_at_the_vfr_minimum_only() {
        let rows = [row("a", 2.0, 0.5, 0.4, 0.6), row("b", 3.0, 0.2, 0.1, 0.28), row("c", 3.0, 0.004, 0.002, 0.006)];
        let s = safety_case(&rows, SafetyConstants::default());
        assert_eq!(s.rows.len(), 2);
        let b = &s.rows[0];
        assert_eq!(b.config_id, "b");
        assert!((b.p_mac.0 - 0.005).abs() < 1e-15);
        assert!((b.p_mac.1 - 0.0025).abs() < 1e-15);
        assert!((b.p_mac.2 - 0.007).abs() < 1e-15);
        assert!(b.meets_rr_requirement, "CI hi 0.28 ≤ 0.30");
        assert_eq!(b.within_drone_bound, [false, false], "0.005 > 0.0003");
        let c = &s.rows[1];
        assert!((c.p_mac.0 - 1e-4).abs() < 1e-17);
        assert_eq!(c.within_drone_bound, [true, true], "1e-4 ≤ 1.8e-4 ≤ 3e-4");
        assert_eq!(s.rr_span_at_or_above_vfr, Some((0.004, 0.2)));
        assert!(s.note.is_none());
    }

    #[test]
    fn requirement_uses_the_upper_ci_bound_and_nan_never_passes() {
        let rows = [row("a", 3.0, 0.25, 0.2, 0.31), row("b", 3.0, f64::NAN, f64::NAN, f64::NAN)];
        let s = safety_case(&rows, SafetyConstants::default());
        assert!(!s.rows[0].meets_rr_requirement, "point 0.25 passes but CI hi 0.31 does not");
        assert!(!s.rows[1].meets_rr_requirement);
        assert_eq!(s.rows[1].within_drone_bound, [false, false]);
        assert_eq!(s.rr_span_at_or_above_vfr, Some((0.25, 0.25)));
    }

    #[test]
    fn missing_vfr_minimum_gives_a_note() {
        let s = safety_case(&[row("a", 2.0, 0.5, 0.4, 0.6)], SafetyConstants::default());
        assert!(s.rows.is_empty() && s.rr_span_at_or_above_vfr.is_none());
        assert!(s.note.as_deref().is_some_and(|n| n.contains("visual_range_nmi = 3")));
    }
}
