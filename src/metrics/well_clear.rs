//! The DEGAS well-clear metric (avoidance.md §5.2): per-step WCV on true states and the
//! encounter-level loss of well clear (LoWC requires ≥ 1 s between first and last WCV).

use super::common::TrackSample;

/// Well-clear thresholds (§5.2 table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WellClearThresholds {
    /// τ*, modified-tau threshold, s.
    pub tau_s: f64,
    /// HMD*, projected horizontal miss-distance threshold, ft.
    pub hmd_ft: f64,
    /// DMOD, distance modifier, ft.
    pub dmod_ft: f64,
    /// ZTHR, vertical threshold, ft.
    pub zthr_ft: f64,
    /// TCOA, time-to-co-altitude threshold, s.
    pub tcoa_s: f64,
}

impl WellClearThresholds {
    /// DEGAS default (DO-365 style): τ* 35 s, HMD* = DMOD = 4000 ft, ZTHR 450 ft, TCOA 0.
    pub const DEFAULT: WellClearThresholds =
        WellClearThresholds { tau_s: 35.0, hmd_ft: 4000.0, dmod_ft: 4000.0, zthr_ft: 450.0, tcoa_s: 0.0 };
    /// `setWellClearToNoncoop`: τ* 0 s, HMD* = DMOD = 2200 ft, ZTHR 450 ft, TCOA 0.
    pub const NONCOOP: WellClearThresholds =
        WellClearThresholds { tau_s: 0.0, hmd_ft: 2200.0, dmod_ft: 2200.0, zthr_ft: 450.0, tcoa_s: 0.0 };
}

impl Default for WellClearThresholds {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Well-clear violation at one instant, s = intruder − own, v likewise:
/// WCV = [ |Δh| ≤ ZTHR ∨ 0 ≤ tcoa ≤ TCOA ] ∧ [ HMD_p ≤ HMD* ∧ 0 ≤ τmod ≤ τ* ], with
/// τmod = ∞ (ṙ ≥ 0 ∧ r ≥ DMOD), −(r² − DMOD²)/(r ṙ) (r > DMOD), else 0;
/// t_cpa = −(s_h·v_h)/max(|v_h|², 1e-9); HMD_p = |s_h + v_h t_cpa| if t_cpa > 0, else −∞;
/// tcoa = −Δh/Δḣ (∞ if Δḣ = 0).
pub fn is_wcv(own: &TrackSample, int: &TrackSample, th: &WellClearThresholds) -> bool {
    let (sx, sy, sz) = (int.n_ft - own.n_ft, int.e_ft - own.e_ft, int.h_ft - own.h_ft);
    let (vx, vy, vz) = (int.vn_ftps - own.vn_ftps, int.ve_ftps - own.ve_ftps, int.vh_ftps - own.vh_ftps);
    // The vertical test first: most steps fail it, and the horizontal one costs a square
    // root and divisions (the conjunction is the same either way).
    let tcoa = if vz == 0.0 { f64::INFINITY } else { -sz / vz };
    let vertical = sz.abs() <= th.zthr_ft || (0.0..=th.tcoa_s).contains(&tcoa);
    if !vertical {
        return false;
    }
    let r = (sx * sx + sy * sy).sqrt();
    let r_dot = if r > 0.0 { (sx * vx + sy * vy) / r } else { 0.0 };
    let tau_mod = if r_dot >= 0.0 && r >= th.dmod_ft {
        f64::INFINITY
    } else if r > th.dmod_ft {
        -(r * r - th.dmod_ft * th.dmod_ft) / (r * r_dot)
    } else {
        0.0
    };
    let t_cpa = -(sx * vx + sy * vy) / (vx * vx + vy * vy).max(1e-9);
    let hmd_p = if t_cpa > 0.0 {
        let (px, py) = (sx + vx * t_cpa, sy + vy * t_cpa);
        (px * px + py * py).sqrt()
    } else {
        f64::NEG_INFINITY
    };
    hmd_p <= th.hmd_ft && (0.0..=th.tau_s).contains(&tau_mod)
}

/// Encounter-level well-clear outcome (§5.2): first WCV time, duration, LoWC.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WellClearOutcome {
    /// First WCV time, s (`None` = never).
    pub t_wcv_s: Option<f64>,
    /// Last − first WCV time, s (0 when none).
    pub dt_wcv_s: f64,
    /// Loss of well clear: a WCV exists and dt ≥ 1 s.
    pub lowc: bool,
    /// Number of WCV steps.
    pub wcv_steps: usize,
}

/// LoWC rule of §5.2 (checked on all 20 000 sample rows): WCV exists ∧ dt ≥ 1 s.
pub fn is_lowc(t_wcv_s: Option<f64>, dt_wcv_s: f64) -> bool {
    t_wcv_s.is_some() && dt_wcv_s >= 1.0
}

/// Incremental well-clear tracker: [`WellClearTracker::step`] every 10 Hz step.
#[derive(Debug, Clone, Default)]
pub struct WellClearTracker {
    thresholds: WellClearThresholds,
    first_s: Option<f64>,
    last_s: f64,
    steps: usize,
}

impl WellClearTracker {
    /// A tracker with these thresholds.
    pub fn new(thresholds: WellClearThresholds) -> Self {
        WellClearTracker { thresholds, first_s: None, last_s: 0.0, steps: 0 }
    }

    /// One step; returns the WCV flag at this instant.
    pub fn step(&mut self, own: &TrackSample, int: &TrackSample) -> bool {
        let v = is_wcv(own, int, &self.thresholds);
        if v {
            self.first_s.get_or_insert(own.t_s);
            self.last_s = own.t_s;
            self.steps += 1;
        }
        v
    }

    /// The outcome so far.
    pub fn finish(&self) -> WellClearOutcome {
        let dt = self.first_s.map_or(0.0, |f| self.last_s - f);
        WellClearOutcome { t_wcv_s: self.first_s, dt_wcv_s: dt, lowc: is_lowc(self.first_s, dt), wcv_steps: self.steps }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(n_ft: f64, e_ft: f64, h_ft: f64, vn_ftps: f64) -> TrackSample {
        TrackSample { n_ft, e_ft, h_ft, vn_ftps, ..Default::default() }
    }

    #[test]
    fn head_on_closing_inside_tau_is_wcv() {
        let own = s(0.0, 0.0, 1000.0, 100.0);
        // 10 000 ft ahead, closing at 200 ft/s: τmod = (1e8 − 1.6e7)/(1e4·200) = 42 s > 35.
        assert!(!is_wcv(&own, &s(10_000.0, 0.0, 1000.0, -100.0), &WellClearThresholds::DEFAULT));
        // 9000 ft: τmod = (8.1e7 − 1.6e7)/(9000·200) = 36.1 s; 8500 ft: 33.1 s → WCV.
        assert!(!is_wcv(&own, &s(9000.0, 0.0, 1000.0, -100.0), &WellClearThresholds::DEFAULT));
        assert!(is_wcv(&own, &s(8500.0, 0.0, 1000.0, -100.0), &WellClearThresholds::DEFAULT));
        // Same geometry 500 ft above: vertical test fails.
        assert!(!is_wcv(&own, &s(8500.0, 0.0, 1500.0, -100.0), &WellClearThresholds::DEFAULT));
        // Inside DMOD but diverging: τmod = 0, t_cpa ≤ 0 → HMD_p passes → WCV.
        assert!(is_wcv(&own, &s(3000.0, 0.0, 1000.0, 200.0), &WellClearThresholds::DEFAULT));
        assert!(!is_wcv(&own, &s(3000.0, 0.0, 1000.0, 200.0), &WellClearThresholds::NONCOOP));
    }

    #[test]
    fn lowc_needs_one_second() {
        assert!(!is_lowc(None, 0.0));
        assert!(!is_lowc(Some(10.0), 0.9));
        assert!(is_lowc(Some(10.0), 1.0));
    }
}
