//! Safety-case numbers from a risk ratio (avoidance.md §5.5): MAC probabilities via
//! P(MAC|NMAC) and the ASTM F3442 risk-ratio requirement.

use super::risk_ratio::RiskRatioReport;

/// P(MAC | NMAC) for crewed–crewed encounters stated by the study (§5.5).
pub const P_MAC_GIVEN_NMAC: f64 = 0.025;
/// ASTM F3442 risk-ratio requirement (§5.5): RR ≤ 0.30.
pub const ASTM_F3442_MAX_RISK_RATIO: f64 = 0.30;

/// Safety-case quantities derived from a risk ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetyCase {
    /// P(MAC | NMAC) used (default 0.025).
    pub p_mac_given_nmac: f64,
    /// Maximum acceptable risk ratio (default 0.30).
    pub max_risk_ratio: f64,
}

impl Default for SafetyCase {
    fn default() -> Self {
        SafetyCase { p_mac_given_nmac: P_MAC_GIVEN_NMAC, max_risk_ratio: ASTM_F3442_MAX_RISK_RATIO }
    }
}

impl SafetyCase {
    /// P(MAC) of an encounter that would be an NMAC without mitigation, once mitigated:
    /// RR × P(MAC|NMAC) (the P(MAC|NMAC) factor cancels in the ratio itself).
    pub fn p_mac_per_nominal_nmac(&self, risk_ratio: f64) -> f64 {
        risk_ratio * self.p_mac_given_nmac
    }

    /// P(MAC) per encounter: nominal P(NMAC) × RR × P(MAC|NMAC).
    pub fn p_mac_mitigated(&self, p_nmac_nominal: f64, risk_ratio: f64) -> f64 {
        p_nmac_nominal * risk_ratio * self.p_mac_given_nmac
    }

    /// P(MAC) per encounter without mitigation: P(NMAC) × P(MAC|NMAC).
    pub fn p_mac_nominal(&self, p_nmac_nominal: f64) -> f64 {
        p_nmac_nominal * self.p_mac_given_nmac
    }

    /// `true` when the upper confidence bound meets the requirement (RR_hi ≤ max).
    pub fn meets_requirement(&self, report: &RiskRatioReport) -> bool {
        report.ci.hi <= self.max_risk_ratio
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mac_probabilities_scale_by_p_mac_given_nmac() {
        let s = SafetyCase::default();
        assert!((s.p_mac_per_nominal_nmac(0.2) - 0.005).abs() < 1e-15);
        assert!((s.p_mac_mitigated(2e-3, 0.2) - 1e-5).abs() < 1e-18);
        assert!((s.p_mac_nominal(2e-3) - 5e-5).abs() < 1e-18);
    }
}
