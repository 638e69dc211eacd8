//! The Andrews hazard: λ = β_eff·VIS·VDF·A/r²·exp(−2.996·r/R) for r ≤ RLIM, else 0, with
//! RLIM = min(1.1284·√A/δ, R) (spec `visual-acquisition.md` §1.1, §1.2).

use super::{AcquisitionError, limits};
use crate::math::Real;
use crate::units::visual::FT_PER_NMI;

/// −ln(0.05): the Koschmieder 5 % contrast threshold, so transmission at r = R is 0.05.
pub const KOSCHMIEDER: Real = 2.996;
/// 2/√π as ATC-151 Module 7 writes it (4 decimals): RLIM is where a disc of area A
/// subtends δ. The spec's V5 values use 1.1284, not the exact 1.128379….
#[allow(clippy::approx_constant)]
pub const RLIM_FACTOR: Real = 1.1284;
/// Radians per arc-minute (π/10800).
pub const RAD_PER_ARCMIN: Real = std::f64::consts::PI / 10800.0;

/// Parameters of the rate equation, as given (units in the names).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HazardParams {
    /// Search effectiveness β before any alert, sr⁻¹·s⁻¹ (ATC-151 BET0; study {4250, 8500,
    /// 12500, 17000}). ≥ 0. Default 17000.
    pub beta_per_sr_s: Real,
    /// β after the alert event (ATC-151 BET1), sr⁻¹·s⁻¹, ≥ 0. `None` = unchanged (the study
    /// does not switch). Default `None`.
    pub beta_alerted_per_sr_s: Option<Real>,
    /// Meteorological visual range R, nmi, > 0 (`inf` allowed: no attenuation, no R cap).
    /// Default 20 (ATC-151); the study uses {2, 3, 4, 5}.
    pub visual_range_nmi: Real,
    /// Resolution limit DLIM, arc-minutes, ≥ 0 (0 = no resolution cutoff). Default 1.
    pub dlim_arcmin: Real,
    /// DEGAS visibility multiplier VIS in [0, 1]. Default 1.
    pub vis: Real,
    /// DEGAS visual-degradation multiplier VDF in [0, 1]. Default 1.
    pub vdf: Real,
}

impl Default for HazardParams {
    fn default() -> Self {
        Self {
            beta_per_sr_s: limits::DEFAULT_BETA_PER_SR_S,
            beta_alerted_per_sr_s: None,
            visual_range_nmi: limits::DEFAULT_VISUAL_RANGE_NMI,
            dlim_arcmin: limits::DEFAULT_DLIM_ARCMIN,
            vis: 1.0,
            vdf: 1.0,
        }
    }
}

/// A validated rate model with its constants precomputed (units converted once).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hazard {
    params: HazardParams,
    /// VIS·VDF.
    gain: Real,
    /// 2.996/R, per ft (0 when R = ∞).
    k_per_ft: Real,
    /// R, ft.
    visual_range_ft: Real,
    /// 1.1284/δ, per rad (∞ when DLIM = 0).
    rlim_per_sqrt_ft2: Real,
}

fn check(field: &'static str, value: Real, ok: bool, expected: &'static str) -> Result<(), AcquisitionError> {
    if value.is_nan() || !ok { Err(AcquisitionError::OutOfRange { field, value, expected }) } else { Ok(()) }
}

impl Hazard {
    /// Validates `params`: β, alerted β, R and DLIM by their [`limits`] rules (R = ∞
    /// allowed), VIS and VDF in [0, 1].
    pub fn new(params: HazardParams) -> Result<Self, AcquisitionError> {
        let p = params;
        limits::BETA_PER_SR_S.check(p.beta_per_sr_s)?;
        if let Some(b) = p.beta_alerted_per_sr_s {
            limits::BETA_ALERTED_PER_SR_S.check(b)?;
        }
        limits::VISUAL_RANGE_NMI.check(p.visual_range_nmi)?;
        limits::DLIM_ARCMIN.check(p.dlim_arcmin)?;
        check("vis", p.vis, (0.0..=1.0).contains(&p.vis), "VIS in [0, 1]")?;
        check("vdf", p.vdf, (0.0..=1.0).contains(&p.vdf), "VDF in [0, 1]")?;
        let visual_range_ft = p.visual_range_nmi * FT_PER_NMI;
        let delta_rad = p.dlim_arcmin * RAD_PER_ARCMIN;
        Ok(Self {
            params,
            gain: p.vis * p.vdf,
            k_per_ft: if visual_range_ft.is_finite() { KOSCHMIEDER / visual_range_ft } else { 0.0 },
            visual_range_ft,
            rlim_per_sqrt_ft2: if delta_rad > 0.0 { RLIM_FACTOR / delta_rad } else { Real::INFINITY },
        })
    }

    /// The parameters.
    pub fn params(&self) -> &HazardParams {
        &self.params
    }

    /// β before (`alerted = false`) or after the alert event, sr⁻¹·s⁻¹.
    #[inline]
    pub fn beta_per_sr_s(&self, alerted: bool) -> Real {
        match (alerted, self.params.beta_alerted_per_sr_s) {
            (true, Some(b)) => b,
            _ => self.params.beta_per_sr_s,
        }
    }

    /// Attenuation coefficient k = 2.996/R, per ft.
    pub fn k_per_ft(&self) -> Real {
        self.k_per_ft
    }

    /// Visual range R, ft (∞ allowed): RLIM never exceeds it.
    #[inline]
    pub fn visual_range_ft(&self) -> Real {
        self.visual_range_ft
    }

    /// RLIM = min(1.1284·√A/δ, R), ft, for area `a_ft2` (spec §1.2, V5).
    #[inline]
    pub fn rlim_ft(&self, a_ft2: Real) -> Real {
        (self.rlim_per_sqrt_ft2 * a_ft2.sqrt()).min(self.visual_range_ft)
    }

    /// λ = β_eff·VIS·VDF·A/r²·exp(−2.996·r/R) for r ≤ RLIM, else 0; s⁻¹.
    ///
    /// `beta_eff_per_sr_s` already includes crew, FOV and scan factors; `a_ft2` ft²,
    /// `range_ft` slant range ft. A zero β_eff gives exactly 0 (also at r = 0); r = 0 with
    /// β_eff > 0 gives +∞ (certain acquisition), never NaN.
    #[inline]
    pub fn rate_per_s(&self, beta_eff_per_sr_s: Real, a_ft2: Real, range_ft: Real) -> Real {
        self.rate_within_rlim(beta_eff_per_sr_s, a_ft2, range_ft, self.rlim_ft(a_ft2))
    }

    /// [`Hazard::rate_per_s`] with RLIM(A) already computed (`rlim_ft = self.rlim_ft(a_ft2)`).
    #[inline]
    pub fn rate_within_rlim(&self, beta_eff_per_sr_s: Real, a_ft2: Real, range_ft: Real, rlim_ft: Real) -> Real {
        if beta_eff_per_sr_s <= 0.0 || range_ft > rlim_ft {
            return 0.0;
        }
        beta_eff_per_sr_s * self.gain * a_ft2 / (range_ft * range_ft) * (-self.k_per_ft * range_ft).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn v5_rlim() {
        let h = Hazard::new(HazardParams { visual_range_nmi: Real::INFINITY, ..Default::default() }).unwrap();
        for (a, r) in [(25.0, 19_395.8), (35.0, 22_949.4), (110.0, 40_684.9), (430.0, 80_439.8), (5018.0, 274_790.9)] {
            assert!((h.rlim_ft(a) - r).abs() < 0.06, "A {a}: {}", h.rlim_ft(a));
        }
        assert!((h.rlim_ft(5018.0) / FT_PER_NMI - 45.22).abs() < 0.005);
        let capped = Hazard::new(HazardParams::default()).unwrap();
        assert_eq!(capped.rlim_ft(5018.0), 20.0 * FT_PER_NMI);
    }

    #[test]
    fn rate_is_linear_in_beta_and_area_and_cut_at_rlim() {
        let h = Hazard::new(HazardParams { visual_range_nmi: 5.0, ..Default::default() }).unwrap();
        let r = 10_000.0;
        let base = h.rate_per_s(17000.0, 110.0, r);
        let want = 17000.0 * 110.0 / (r * r) * (-2.996 * r / (5.0 * FT_PER_NMI)).exp();
        assert!((base - want).abs() < 1e-15 * want.max(1.0));
        assert!((h.rate_per_s(8500.0, 110.0, r) - base / 2.0).abs() < 1e-15);
        // Linear in A as long as RLIM does not bind.
        assert!((h.rate_per_s(17000.0, 220.0, r) - 2.0 * base).abs() < 1e-15);
        assert_eq!(h.rate_per_s(17000.0, 110.0, 5.0 * FT_PER_NMI + 1.0), 0.0);
        assert!(h.rate_per_s(17000.0, 110.0, 5.0 * FT_PER_NMI) > 0.0);
        assert_eq!(h.rate_per_s(0.0, 110.0, 0.0), 0.0);
        assert_eq!(h.rate_per_s(1.0, 110.0, 0.0), Real::INFINITY);
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        let e = |p: HazardParams| Hazard::new(p).unwrap_err().to_string();
        let d = HazardParams::default();
        assert_eq!(
            e(HazardParams { beta_per_sr_s: -1.0, ..d }),
            "beta_per_sr_s = -1 is out of range (expected finite β ≥ 0 sr⁻¹·s⁻¹)"
        );
        assert!(e(HazardParams { visual_range_nmi: 0.0, ..d }).starts_with("visual_range_nmi = 0 "));
        assert!(e(HazardParams { visual_range_nmi: -2.0, ..d }).contains("R > 0 nmi"));
        assert!(e(HazardParams { visual_range_nmi: f64::NAN, ..d }).starts_with("visual_range_nmi = NaN"));
        assert!(e(HazardParams { dlim_arcmin: -1.0, ..d }).starts_with("dlim_arcmin"));
        assert!(e(HazardParams { vis: 1.5, ..d }).starts_with("vis"));
        assert!(e(HazardParams { beta_alerted_per_sr_s: Some(f64::INFINITY), ..d }).starts_with("beta_alerted"));
        let h = Hazard::new(HazardParams { beta_alerted_per_sr_s: Some(14000.0), ..d }).unwrap();
        assert_eq!((h.beta_per_sr_s(false), h.beta_per_sr_s(true)), (17000.0, 14000.0));
    }
}
