//! The one default and the one validity rule of each acquisition parameter a user sets: the
//! visual range R, the search effectiveness β and its alerted value, and the resolution limit
//! DLIM. [`crate::acquisition::Hazard`], the experiment validator and the command-line flags
//! all check these [`Rule`]s; each front end only adds where the value came from.
//!
//! R: > 0 nmi, and `inf` is allowed everywhere (no attenuation and no R cap; spec
//! `visual-acquisition.md` §1.2 and its V5 vectors use it). NaN is never allowed.

use crate::math::Real;

/// A validity rule of one parameter: its key (with unit) and what is allowed.
#[derive(Debug, Clone, Copy)]
pub struct Rule {
    /// Config key (experiment key, `HazardParams` field).
    pub key: &'static str,
    /// What is allowed, as messages say it after "expected".
    pub expected: &'static str,
    ok: fn(Real) -> bool,
}

/// A value outside its [`Rule`].
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{key} = {value} is out of range (expected {expected})")]
pub struct OutOfRange {
    /// Config key.
    pub key: &'static str,
    /// The value.
    pub value: Real,
    /// What is allowed.
    pub expected: &'static str,
}

impl Rule {
    /// A rule; `ok` is never asked about NaN (always rejected).
    pub const fn new(key: &'static str, expected: &'static str, ok: fn(Real) -> bool) -> Self {
        Self { key, expected, ok }
    }

    /// Whether `value` is allowed.
    pub fn allows(&self, value: Real) -> bool {
        !value.is_nan() && (self.ok)(value)
    }

    /// `value` if allowed.
    pub fn check(&self, value: Real) -> Result<Real, OutOfRange> {
        if self.allows(value) { Ok(value) } else { Err(OutOfRange { key: self.key, value, expected: self.expected }) }
    }
}

/// Meteorological visual range R, nmi: > 0, `inf` allowed (no attenuation, no R cap).
pub const VISUAL_RANGE_NMI: Rule = Rule::new("visual_range_nmi", "R > 0 nmi, inf for no attenuation", |v| v > 0.0);
/// Search effectiveness β before any alert, sr⁻¹·s⁻¹: finite, ≥ 0.
pub const BETA_PER_SR_S: Rule =
    Rule::new("beta_per_sr_s", "finite β ≥ 0 sr⁻¹·s⁻¹", |v| v.is_finite() && v >= 0.0);
/// Alerted-search β, sr⁻¹·s⁻¹: finite, ≥ 0.
pub const BETA_ALERTED_PER_SR_S: Rule =
    Rule::new("beta_alerted_per_sr_s", "finite β ≥ 0 sr⁻¹·s⁻¹", |v| v.is_finite() && v >= 0.0);
/// Resolution limit DLIM, arc-minutes: finite, ≥ 0 (0 = no resolution cutoff).
pub const DLIM_ARCMIN: Rule = Rule::new("dlim_arcmin", "finite DLIM ≥ 0 arc-min", |v| v.is_finite() && v >= 0.0);

/// Default R, nmi: ATC-151's 20 nmi (`HazardParams`, `seebeseen run`, `seebeseen acquire`).
pub const DEFAULT_VISUAL_RANGE_NMI: Real = 20.0;
/// Default R of an experiment file, nmi: the 3 nmi VFR minimum (docs/study.md). Experiments
/// are normalised with it, so it is part of their hash.
pub const STUDY_VISUAL_RANGE_NMI: Real = 3.0;
/// Default β, sr⁻¹·s⁻¹ (ATC-151 BET0; the study's largest value). Everywhere.
pub const DEFAULT_BETA_PER_SR_S: Real = 17000.0;
/// Default DLIM, arc-minutes.
pub const DEFAULT_DLIM_ARCMIN: Real = 1.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn infinite_visual_range_is_allowed_and_nan_never() {
        assert!(VISUAL_RANGE_NMI.allows(Real::INFINITY) && VISUAL_RANGE_NMI.allows(1e-9));
        for v in [0.0, -1.0, Real::NAN] {
            assert!(!VISUAL_RANGE_NMI.allows(v), "{v}");
        }
        assert!(!BETA_PER_SR_S.allows(Real::INFINITY) && !BETA_PER_SR_S.allows(Real::NAN));
        assert!(BETA_PER_SR_S.allows(0.0) && !BETA_ALERTED_PER_SR_S.allows(-1.0));
        assert_eq!(
            BETA_PER_SR_S.check(-1.0).unwrap_err().to_string(),
            "beta_per_sr_s = -1 is out of range (expected finite β ≥ 0 sr⁻¹·s⁻¹)"
        );
    }
}
