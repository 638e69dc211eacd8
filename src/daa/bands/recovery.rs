//! Recovery bands (avoidance.md §6.3, "Recovery bands"): when the corrective (or a more severe)
//! region is saturated, find the earliest time B from which some maneuver avoids the
//! corrective detector over [B, T] while staying out of the recovery cylinder over [0, B].
//!
//! 1. Bands against the NMAC cylinder over [0, T]; saturated → recovery not available.
//! 2. Recovery cylinder (min_horizontal_recovery, min_vertical_recovery). If no maneuver is free
//!    even at B = T and CA bands are on, shrink both by (1 − ca_factor) (n-factor + 1), not below
//!    the NMAC cylinder, and retry.
//! 3. Bisection on B (tolerance 0.5 s) between red 0 and green T; recovery time
//!    = min(T, B_green + recovery_stability_time); the bands are recomputed there.

use super::{Family, Query};
use crate::daa::config::Config;
use crate::daa::detector::Detector;
use crate::daa::state::TrafficState;

/// Recovery information of one family (SI: s, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecoveryInfo {
    /// Time to recovery, s: NaN = not computed, −∞ = not available.
    pub time_s: f64,
    /// Number of CA-factor shrinks (−1 = not computed).
    pub nfactor: i64,
    /// Horizontal size of the recovery cylinder used, m (NaN / −∞ as `time_s`).
    pub h_dist_m: f64,
    /// Vertical size of the recovery cylinder used, m.
    pub v_dist_m: f64,
}

impl RecoveryInfo {
    /// Recovery bands were not computed.
    pub const NONE: Self = Self { time_s: f64::NAN, nfactor: -1, h_dist_m: f64::NAN, v_dist_m: f64::NAN };
}

/// True when the conflict-free values form a non-degenerate real interval (single indices
/// and values clipped away do not count, as in the band intervals themselves).
fn has_free<F: Family>(f: &F, q: &Query) -> bool {
    f.any_free_interval(q)
}

/// Runs the recovery search; returns the information and the recovery none runs (if any).
pub fn compute<F: Family>(
    f: &F,
    cfg: &Config,
    det: &Detector,
    intr: &TrafficState,
) -> (RecoveryInfo, Option<Vec<(i64, i64)>>) {
    let t = cfg.lookahead_time;
    let nmac = Detector::Cylinder { d_m: cfg.horizontal_nmac, h_m: cfg.vertical_nmac };
    let unavailable = |n: i64| RecoveryInfo {
        time_s: f64::NEG_INFINITY,
        nfactor: n,
        h_dist_m: f64::NEG_INFINITY,
        v_dist_m: f64::NEG_INFINITY,
    };
    if !has_free(f, &Query { det: &nmac, rec: None, b: 0.0, t, intr }) {
        return (unavailable(0), None);
    }
    let mut d = if cfg.min_horizontal_recovery > 0.0 { cfg.min_horizontal_recovery } else { cfg.horizontal_nmac };
    let mut h = if cfg.min_vertical_recovery > 0.0 { cfg.min_vertical_recovery } else { cfg.vertical_nmac };
    let mut nfactor = 0;
    loop {
        let rec = Detector::Cylinder { d_m: d, h_m: h };
        if has_free(f, &Query { det, rec: Some(&rec), b: t, t, intr }) {
            let (mut red, mut green) = (0.0, t);
            while green - red > 0.5 {
                let pivot = 0.5 * (red + green);
                if !f.any_free_interval(&Query { det, rec: Some(&rec), b: pivot, t, intr }) {
                    red = pivot;
                } else {
                    green = pivot;
                }
            }
            let time = t.min(green + cfg.recovery_stability_time);
            let runs = f.none_runs(&Query { det, rec: Some(&rec), b: time, t, intr });
            let info = RecoveryInfo { time_s: time, nfactor, h_dist_m: d, v_dist_m: h };
            return (info, if runs.is_empty() { None } else { Some(runs) });
        }
        if !cfg.ca_bands || (d <= cfg.horizontal_nmac && h <= cfg.vertical_nmac) {
            return (unavailable(nfactor), None);
        }
        d = cfg.horizontal_nmac.max(d * (1.0 - cfg.ca_factor));
        h = cfg.vertical_nmac.max(h * (1.0 - cfg.ca_factor));
        nfactor += 1;
    }
}
