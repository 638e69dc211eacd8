//! Exact time-window prefilter for the 1 Hz raw DAIDALUS alert (avoidance.md §6.1–6.2).
//!
//! Level l of alerter 1 alerts iff its detector finds a violation at some t ∈ [0, T_l],
//! T_l = min(alerting time, lookahead), along the linear relative track s(t) = s + v·t. For
//! every well-clear detector (WCV_TAUMOD, WCV_TCPA, WCV_TEP) a violation at t needs
//! * horizontally: |s_h(t)| ≤ DTHR, or HMD ≤ DTHR and a time variable in [0, TTHR]; each
//!   time variable (τmod, t_cpa, t_entry) is ≥ the entry time into the DTHR circle (for τmod:
//!   τmod = t_in·(2 − t_in/t_cpa) ≥ t_in since t_in ≤ t_cpa), so |s_h(t')| ≤ DTHR for some
//!   t' ∈ [t, t + TTHR];
//! * vertically: |s_z(t)| ≤ ZTHR, or the time to co-altitude is in [0, TCOA], so
//!   |s_z(t')| ≤ ZTHR for some t' ∈ [t, t + TCOA].
//!
//! The cylinder detector is the case TTHR = TCOA = 0. With H and V the (whole-line) time
//! intervals where the horizontal and vertical distances are within DTHR and ZTHR, a violation
//! in [0, T_l] needs t ∈ [0, T_l] ∩ [H_lo − TTHR, H_hi] ∩ [V_lo − TCOA, V_hi]. When that set is
//! empty for every level (thresholds widened by 0.1 % + 1 ft, times by 0.5 s, against the
//! unit conversions and rounding of the DAIDALUS call) the raw alert is 0 without calling
//! DAIDALUS. Levels with non-zero spreads disable the filter.

use crate::daa::Config;
use crate::daa::detector::Detector;
use crate::daa::si;

use super::surveillance::Surveillance;

/// Relative threshold widening.
const REL_MARGIN: f64 = 1e-3;
/// Absolute threshold widening, ft.
const ABS_MARGIN_FT: f64 = 1.0;
/// Time widening, s.
const TIME_MARGIN_S: f64 = 0.5;

#[derive(Debug, Clone, Copy, PartialEq)]
struct LevelWindow {
    d_ft: f64,
    z_ft: f64,
    t_s: f64,
    tthr_s: f64,
    tcoa_s: f64,
}

/// The widened thresholds of every level of alerter 1.
#[derive(Debug, Clone, PartialEq)]
pub struct AlertWindow {
    levels: Vec<LevelWindow>,
}

impl AlertWindow {
    /// The filter for `cfg`'s alerter 1; `None` (no filtering) without alerter 1 or with
    /// non-zero spreads.
    pub fn new(cfg: &Config) -> Option<Self> {
        let alerter = cfg.alerter(1)?;
        let widen = |x_m: f64| x_m / si::FT * (1.0 + REL_MARGIN) + ABS_MARGIN_FT;
        let mut levels = Vec::with_capacity(alerter.levels.len());
        for l in &alerter.levels {
            if l.spreads.iter().any(|&s| s != 0.0) {
                return None;
            }
            let (d_m, z_m, tthr_s, tcoa_s) = match l.detector {
                Detector::Wcv(_, t) => (t.dthr_m, t.zthr_m, t.tthr_s, t.tcoa_s),
                Detector::Cylinder { d_m, h_m } => (d_m, h_m, 0.0, 0.0),
            };
            levels.push(LevelWindow {
                d_ft: widen(d_m),
                z_ft: widen(z_m),
                t_s: l.alerting_time_s.min(cfg.lookahead_time).max(0.0) + TIME_MARGIN_S,
                tthr_s: tthr_s.max(0.0) + TIME_MARGIN_S,
                tcoa_s: tcoa_s.max(0.0) + TIME_MARGIN_S,
            });
        }
        Some(AlertWindow { levels })
    }

    /// True when no level can alert for this pair (so the raw alert is 0). Conservative:
    /// false on any non-finite input.
    pub fn alert_impossible(&self, own: &Surveillance, intr: &Surveillance) -> bool {
        let (sx, sy, sz) =
            (intr.state.e_ft - own.state.e_ft, intr.state.n_ft - own.state.n_ft, intr.state.h_ft - own.state.h_ft);
        let (vx, vy, vz) = (
            intr.rates.e_dot_ftps - own.rates.e_dot_ftps,
            intr.rates.n_dot_ftps - own.rates.n_dot_ftps,
            intr.rates.h_dot_ftps - own.rates.h_dot_ftps,
        );
        if ![sx, sy, sz, vx, vy, vz].iter().all(|x| x.is_finite()) {
            return false;
        }
        self.levels.iter().all(|l| {
            let Some((h_lo, h_hi)) = within_circle(sx, sy, vx, vy, l.d_ft) else { return true };
            let Some((v_lo, v_hi)) = within_slab(sz, vz, l.z_ft) else { return true };
            let lo = (h_lo - l.tthr_s).max(v_lo - l.tcoa_s).max(-TIME_MARGIN_S);
            let hi = h_hi.min(v_hi).min(l.t_s);
            lo > hi
        })
    }
}

/// Times t (whole line) with |s + v·t| ≤ d, or `None` when never.
fn within_circle(sx: f64, sy: f64, vx: f64, vy: f64, d: f64) -> Option<(f64, f64)> {
    let a = vx * vx + vy * vy;
    let b = sx * vx + sy * vy;
    let c = sx * sx + sy * sy - d * d;
    if a == 0.0 {
        return (c <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let q = disc.sqrt();
    Some(((-b - q) / a, (-b + q) / a))
}

/// Times t (whole line) with |s + v·t| ≤ z, or `None` when never.
fn within_slab(s: f64, v: f64, z: f64) -> Option<(f64, f64)> {
    if v == 0.0 {
        return (s.abs() <= z).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let (t1, t2) = ((-z - s) / v, (z - s) / v);
    Some((t1.min(t2), t1.max(t2)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{AircraftState, StateRates};
    use crate::sim::daa_tick::evaluate;
    use rand::{Rng, SeedableRng};

    fn surv(n: f64, e: f64, h: f64, vn: f64, ve: f64, vh: f64) -> Surveillance {
        Surveillance {
            state: AircraftState {
                n_ft: n,
                e_ft: e,
                h_ft: h,
                v_ftps: (vn * vn + ve * ve).sqrt(),
                ..Default::default()
            },
            rates: StateRates { n_dot_ftps: vn, e_dot_ftps: ve, h_dot_ftps: vh, ..Default::default() },
        }
    }

    /// Random pairs, many of them converging within 0–120 s with small misses: whenever the
    /// window says impossible, DAIDALUS gives raw alert 0; and the filter does skip often.
    #[test]
    fn never_skips_an_alert() {
        let cfg = Config::builtin_noncoop();
        let w = AlertWindow::new(&cfg).expect("window");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let (mut skipped, mut alerts) = (0, 0);
        for _ in 0..20_000 {
            let vel = |rng: &mut rand_chacha::ChaCha8Rng| {
                let gs: f64 = rng.random_range(50.0..400.0);
                let trk: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                let vh = if rng.random::<f64>() < 0.5 { 0.0 } else { rng.random_range(-25.0..25.0) };
                (gs * trk.cos(), gs * trk.sin(), vh)
            };
            let (on, oe, oh) = vel(&mut rng);
            let (in_, ie, ih) = vel(&mut rng);
            let h0: f64 = rng.random_range(500.0..4000.0);
            let t: f64 = rng.random_range(0.0..120.0);
            let miss: f64 = rng.random_range(0.0..5000.0);
            let dz: f64 = rng.random_range(-1500.0..1500.0);
            let (rn, re) = (in_ - on, ie - oe);
            let rv = (rn * rn + re * re).sqrt().max(1.0);
            let (sn, se) = (-rn * t + miss * re / rv, -re * t - miss * rn / rv);
            let own = surv(0.0, 0.0, h0, on, oe, oh);
            let intr = surv(sn, se, h0 + dz - (ih - oh) * t * rng.random::<f64>(), in_, ie, ih);
            let (raw, _) = evaluate(&cfg, &own, &intr, false, false).expect("alerter");
            alerts += usize::from(raw > 0);
            if w.alert_impossible(&own, &intr) {
                skipped += 1;
                assert_eq!(raw, 0, "skipped an alert: {own:?} {intr:?}");
            }
        }
        assert!(skipped > 5_000 && alerts > 1_000, "skipped {skipped}, alerts {alerts}");
    }

    #[test]
    fn intervals() {
        assert_eq!(within_slab(100.0, -10.0, 50.0), Some((5.0, 15.0)));
        assert_eq!(within_slab(100.0, 0.0, 50.0), None);
        let (lo, hi) = within_circle(-1000.0, 0.0, 100.0, 0.0, 500.0).expect("crosses");
        assert!((lo - 5.0).abs() < 1e-12 && (hi - 15.0).abs() < 1e-12);
        assert_eq!(within_circle(0.0, 1000.0, 100.0, 0.0, 500.0), None);
    }
}
