//! One aircraft's DAIDALUS call at a 1 Hz tick (avoidance.md §2.1–2.4): perfect surveillance,
//! a fresh evaluation, the DEGAS code mapping and `processGuidance`.

use crate::daa::guidance::{degas_codes, process, to_units};
use crate::daa::{Config, Evaluation, TrafficState, UserState, si};
use crate::dynamics::{AircraftState, StateRates};
use crate::pilot::Guidance;
use crate::units::degas::{FT_PER_NMI, FTPS_PER_KT};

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
