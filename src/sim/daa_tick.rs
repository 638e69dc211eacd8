//! One aircraft's DAIDALUS call at a 1 Hz tick (avoidance.md §2.1–2.4): perfect surveillance,
//! a fresh evaluation, the DEGAS code mapping and `processGuidance`.

use crate::daa::detector::Detector;
use crate::daa::guidance::{degas_codes, process, to_units};
use crate::daa::{Config, Evaluation, TrafficState, UserState, si};
use crate::dynamics::{AircraftState, StateRates};
use crate::pilot::Guidance;
use crate::units::degas::{FT_PER_NMI, FTPS_PER_KT};

use super::alert_window::AlertWindow;

/// Surveillance of one aircraft at step n: position y(n) and the state-rate velocity
/// f(y(n−1)) = (pos(n) − pos(n−1))/dt (§1 step 1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Surveillance {
    /// State at step n.
    pub state: AircraftState,
    /// State rates reported with it (velocity components used).
    pub rates: StateRates,
}

/// DAIDALUS user states (nmi, ft, kt, fpm; x East, y North), ownship at the origin (§2.1).
pub fn user_states(own: &Surveillance, intr: &Surveillance) -> (UserState, UserState) {
    let o = UserState {
        sx_nmi: 0.0,
        sy_nmi: 0.0,
        sz_ft: own.state.h_ft,
        vx_kt: own.rates.e_dot_ftps / FTPS_PER_KT,
        vy_kt: own.rates.n_dot_ftps / FTPS_PER_KT,
        vz_fpm: 60.0 * own.rates.h_dot_ftps,
    };
    let i = UserState {
        sx_nmi: (intr.state.e_ft - own.state.e_ft) / FT_PER_NMI,
        sy_nmi: (intr.state.n_ft - own.state.n_ft) / FT_PER_NMI,
        sz_ft: intr.state.h_ft,
        vx_kt: intr.rates.e_dot_ftps / FTPS_PER_KT,
        vy_kt: intr.rates.n_dot_ftps / FTPS_PER_KT,
        vz_fpm: 60.0 * intr.rates.h_dot_ftps,
    };
    (o, i)
}

/// Largest horizontal threshold (DTHR or cylinder radius) of alerter 1's levels, ft, when every
/// level is a detection-based WCV / cylinder detector without bands spreads; `None` otherwise.
pub fn max_horizontal_threshold_ft(cfg: &Config) -> Option<f64> {
    let alerter = cfg.alerter(1)?;
    let mut d_m: f64 = 0.0;
    for l in &alerter.levels {
        if l.spreads.iter().any(|&s| s != 0.0) {
            return None;
        }
        d_m = d_m.max(match l.detector {
            Detector::Wcv(_, t) => t.dthr_m,
            Detector::Cylinder { d_m, .. } => d_m,
        });
    }
    Some(d_m / si::FT)
}

/// Exact prefilter: every WCV (TAUMOD, TCPA, TEP) and cylinder test needs the projected
/// horizontal miss distance from some future instant ≤ DTHR, and along the linear relative track
/// that is never below the track's own minimum horizontal distance over t ≥ 0. If that minimum
/// exceeds every level's threshold (with a 0.1 % + 1 ft margin), no level can alert.
pub fn alert_impossible(own: &Surveillance, intr: &Surveillance, max_dthr_ft: f64) -> bool {
    let (sx, sy) = (intr.state.e_ft - own.state.e_ft, intr.state.n_ft - own.state.n_ft);
    let (vx, vy) = (intr.rates.e_dot_ftps - own.rates.e_dot_ftps, intr.rates.n_dot_ftps - own.rates.n_dot_ftps);
    let sv = sx * vx + sy * vy;
    let vv = vx * vx + vy * vy;
    let (mx, my) = if sv < 0.0 && vv > 0.0 {
        let t = -sv / vv;
        (sx + vx * t, sy + vy * t)
    } else {
        (sx, sy)
    };
    let limit = max_dthr_ft * 1.001 + 1.0;
    (mx * mx + my * my).is_finite() && mx * mx + my * my > limit * limit
}

/// Raw alert level a_k (alerter 1) and, when `with_guidance`, the processed guidance G_k.
/// `single_dir_recovery` is DEGAS's `singleDirRecovery` (§2.4 rule 3, default false).
/// `None` when the configuration has no alerter 1.
pub fn evaluate(
    cfg: &Config,
    own: &Surveillance,
    intr: &Surveillance,
    with_guidance: bool,
    single_dir_recovery: bool,
) -> Option<(u8, Option<Guidance>)> {
    let (o, i) = user_states(own, intr);
    let e = Evaluation::new(cfg, 1, TrafficState::from_user(&o), TrafficState::from_user(&i)).ok()?;
    let alert = u8::try_from(e.alert_level()).unwrap_or(u8::MAX);
    if !with_guidance {
        return Some((alert, None));
    }
    let hd = e.hdir_bands();
    let al = e.alt_bands();
    let trk_deg = o.vx_kt.atan2(o.vy_kt).to_degrees().rem_euclid(360.0);
    let codes = degas_codes(&to_units(&hd.bands, si::DEG), &to_units(&al.bands, si::FT), trk_deg, o.sz_ft);
    let g = process(&codes, single_dir_recovery, hd.preferred_up);
    Some((alert, Guidance::from_flat(&g).ok()))
}

/// Raw alert a_k of alerter 1 (no guidance), skipping the evaluation when the exact
/// time-window prefilter ([`AlertWindow`]) rules every level out. `None` when the configuration
/// has no alerter 1.
pub fn raw_alert(cfg: &Config, own: &Surveillance, intr: &Surveillance, window: Option<&AlertWindow>) -> Option<u8> {
    if window.is_some_and(|w| w.alert_impossible(own, intr)) {
        return Some(0);
    }
    evaluate(cfg, own, intr, false, false).map(|(a, _)| a)
}

/// The processed guidance G_k alone (what `evaluate(.., true, ..)` returns, without the alert
/// level). `None` when the configuration has no alerter 1 or G is malformed.
pub fn guidance(cfg: &Config, own: &Surveillance, intr: &Surveillance, single_dir_recovery: bool) -> Option<Guidance> {
    let (o, i) = user_states(own, intr);
    let e = Evaluation::new(cfg, 1, TrafficState::from_user(&o), TrafficState::from_user(&i)).ok()?;
    let hd = e.hdir_bands();
    let al = e.alt_bands();
    let trk_deg = o.vx_kt.atan2(o.vy_kt).to_degrees().rem_euclid(360.0);
    let codes = degas_codes(&to_units(&hd.bands, si::DEG), &to_units(&al.bands, si::FT), trk_deg, o.sz_ft);
    let g = process(&codes, single_dir_recovery, hd.preferred_up);
    Guidance::from_flat(&g).ok()
}
