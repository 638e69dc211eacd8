//! One aircraft's DAIDALUS call at a 1 Hz tick (avoidance.md §2.1–2.4): perfect surveillance,
//! a fresh evaluation, the DEGAS code mapping and `processGuidance`.

use crate::daa::guidance::{degas_codes, process, to_units};
use crate::daa::{Config, Evaluation, TrafficState, UserState, si};
use crate::pilot::Guidance;
use crate::units::degas::{FT_PER_NMI, FTPS_PER_KT};

use super::surveillance::Surveillance;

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

/// The alerter-1 evaluation of `own` against `intr` (a fresh state, ownship at the origin)
/// and the ownship's user state; `None` when the configuration has no alerter 1.
pub(super) fn pair_evaluation<'a>(
    cfg: &'a Config,
    own: &Surveillance,
    intr: &Surveillance,
) -> Option<(Evaluation<'a>, UserState)> {
    let (o, i) = user_states(own, intr);
    let e = Evaluation::new(cfg, 1, TrafficState::from_user(&o), TrafficState::from_user(&i)).ok()?;
    Some((e, o))
}

/// The ownship's track from its user state, deg in [0, 360).
fn track_deg(o: &UserState) -> f64 {
    o.vx_kt.atan2(o.vy_kt).to_degrees().rem_euclid(360.0)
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
    let (e, o) = pair_evaluation(cfg, own, intr)?;
    let alert = u8::try_from(e.alert_level()).unwrap_or(u8::MAX);
    if !with_guidance {
        return Some((alert, None));
    }
    let hd = e.hdir_bands();
    let al = e.alt_bands();
    let trk_deg = track_deg(&o);
    let codes = degas_codes(&to_units(&hd.bands, si::DEG), &to_units(&al.bands, si::FT), trk_deg, o.sz_ft);
    let g = process(&codes, single_dir_recovery, hd.preferred_up);
    Some((alert, Guidance::from_flat(&g).ok()))
}

/// The processed guidance G_k alone (what `evaluate(.., true, ..)` returns, without the alert
/// level). `None` when the configuration has no alerter 1 or G is malformed.
pub fn guidance(cfg: &Config, own: &Surveillance, intr: &Surveillance, single_dir_recovery: bool) -> Option<Guidance> {
    let (e, o) = pair_evaluation(cfg, own, intr)?;
    let hd = e.hdir_bands();
    let al = e.alt_bands();
    let trk_deg = track_deg(&o);
    let codes = degas_codes(&to_units(&hd.bands, si::DEG), &to_units(&al.bands, si::FT), trk_deg, o.sz_ft);
    let g = process(&codes, single_dir_recovery, hd.preferred_up);
    Guidance::from_flat(&g).ok()
}

/// The guidance of one tick in two stages: the direction bands first, the altitude bands only
/// when they can matter (bit-identical to [`guidance`] wherever it is used; see
/// [`StagedGuidance::heading_only`]).
pub struct StagedGuidance<'a> {
    e: Evaluation<'a>,
    hd: crate::daa::bands::FamilyBands,
    trk_deg: f64,
    own_alt_ft: f64,
    single_dir_recovery: bool,
}

/// Stage one of [`guidance`]: the evaluation and its direction bands. `None` when the
/// configuration has no alerter 1.
pub fn staged_guidance<'a>(
    cfg: &'a Config,
    own: &Surveillance,
    intr: &Surveillance,
    single_dir_recovery: bool,
) -> Option<StagedGuidance<'a>> {
    let (e, o) = pair_evaluation(cfg, own, intr)?;
    let hd = e.hdir_bands();
    let trk_deg = track_deg(&o);
    Some(StagedGuidance { e, hd, trk_deg, own_alt_ft: o.sz_ft, single_dir_recovery })
}

impl StagedGuidance<'_> {
    /// G without computing altitude bands (the six altitude levels read as 4, cells 0), or
    /// `None` when the raw heading codes hold a recovery cell. Otherwise its 271 heading cells
    /// equal those of the full G: `processGuidance` changes heading cells only when they hold
    /// recovery (rules 2–3, §2.4). So every pilot tick that makes no decision (the only reader
    /// of the altitude pairs) behaves identically with it. A malformed G gives the default.
    pub fn heading_only(&self) -> Option<Guidance> {
        let codes = degas_codes(&to_units(&self.hd.bands, si::DEG), &[], self.trk_deg, self.own_alt_ft);
        if codes.heading.contains(&1) {
            return None;
        }
        let g = process(&codes, self.single_dir_recovery, self.hd.preferred_up);
        Some(Guidance::from_flat(&g).unwrap_or_default())
    }

    /// The full G (= [`guidance`]).
    pub fn full(&self) -> Option<Guidance> {
        let al = self.e.alt_bands();
        let codes = degas_codes(
            &to_units(&self.hd.bands, si::DEG),
            &to_units(&al.bands, si::FT),
            self.trk_deg,
            self.own_alt_ft,
        );
        let g = process(&codes, self.single_dir_recovery, self.hd.preferred_up);
        Guidance::from_flat(&g).ok()
    }
}

/// Surveillance pairs for the DAIDALUS tests of this module and of [`super::daa_memo`].
#[cfg(test)]
pub(super) mod fixtures {
    use super::Surveillance;
    use crate::dynamics::{AircraftState, StateRates};
    use rand::Rng;

    pub(crate) fn surv(n: f64, e: f64, h: f64, vn: f64, ve: f64, vh: f64) -> Surveillance {
        let v = (vn * vn + ve * ve).sqrt();
        Surveillance {
            state: AircraftState { n_ft: n, e_ft: e, h_ft: h, v_ftps: v, psi_rad: ve.atan2(vn), ..Default::default() },
            rates: StateRates { n_dot_ftps: vn, e_dot_ftps: ve, h_dot_ftps: vh, ..Default::default() },
        }
    }

    /// A random converging pair: ground speeds in [`gs_min`, 300) ft/s on random tracks, the
    /// closest approach after t ∈ [0, `t_max`) s at a miss distance in [0, `miss_max`) ft,
    /// altitude 300–4000 ft, the intruder within ±`dh_max` ft; half the ownships climb or
    /// descend.
    pub(crate) fn random_pair(
        rng: &mut impl Rng,
        gs_min: f64,
        t_max: f64,
        miss_max: f64,
        dh_max: f64,
    ) -> (Surveillance, Surveillance) {
        let (gs_o, gs_i): (f64, f64) = (rng.random_range(gs_min..300.0), rng.random_range(gs_min..300.0));
        let (to, ti): (f64, f64) = (rng.random_range(0.0..6.3), rng.random_range(0.0..6.3));
        let (on, oe, in_, ie) = (gs_o * to.cos(), gs_o * to.sin(), gs_i * ti.cos(), gs_i * ti.sin());
        let t: f64 = rng.random_range(0.0..t_max);
        let miss: f64 = rng.random_range(0.0..miss_max);
        let (rn, re) = (in_ - on, ie - oe);
        let rv = (rn * rn + re * re).sqrt().max(1.0);
        let h0: f64 = rng.random_range(300.0..4000.0);
        let vh: f64 = if rng.random::<bool>() { 0.0 } else { rng.random_range(-15.0..15.0) };
        let own = surv(0.0, 0.0, h0, on, oe, vh);
        let (sn, se) = (-rn * t + miss * re / rv, -re * t - miss * rn / rv);
        let intr = surv(sn, se, h0 + rng.random_range(-dh_max..dh_max), in_, ie, 0.0);
        (own, intr)
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::random_pair;
    use super::*;
    use rand::SeedableRng;

    /// The staged guidance: `full` equals `guidance`; when `heading_only` answers, its heading
    /// cells (all a non-deciding pilot tick reads) equal the full G's.
    #[test]
    fn staged_guidance_is_exact() {
        let cfg = Config::builtin_noncoop();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let (mut staged, mut full_needed) = (0, 0);
        for _ in 0..600 {
            let (own, intr) = random_pair(&mut rng, 80.0, 70.0, 4000.0, 600.0);
            let want = guidance(&cfg, &own, &intr, false);
            let sg = staged_guidance(&cfg, &own, &intr, false).expect("alerter 1");
            assert_eq!(sg.full(), want);
            match sg.heading_only() {
                Some(h) => {
                    staged += 1;
                    let want = want.unwrap_or_default();
                    assert_eq!(h.heading_codes, want.heading_codes);
                    assert_eq!(h.has_heading_recovery(), want.has_heading_recovery());
                }
                None => full_needed += 1,
            }
        }
        assert!(staged > 100 && full_needed > 5, "staged {staged}, full {full_needed}");
    }
}
