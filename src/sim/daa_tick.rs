//! One aircraft's DAIDALUS call at a 1 Hz tick (avoidance.md §2.1–2.4): perfect surveillance,
//! a fresh evaluation, the DEGAS code mapping and `processGuidance`.

use crate::daa::detector::Detector;
use crate::daa::guidance::{degas_codes, process, to_units};
use crate::daa::{Config, Evaluation, TrafficState, UserState, si};
use crate::pilot::{Guidance, GuidanceSource};
use crate::units::degas::{FT_PER_NMI, FTPS_PER_KT};

use super::alert_window::AlertWindow;
use super::surveillance::Surveillance;
use std::cell::OnceCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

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
fn pair_evaluation<'a>(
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

/// The two guidance stages of one aircraft at one tick of a nominal track, computed at most
/// once and shared by every run on the track that reaches the tick before diverging from it
/// (the guidance then depends only on the nominal states and the DAIDALUS configuration, which
/// [`super::NominalTrack::check`] ties to the track; `singleDirRecovery` is always off in
/// the loop). Thread-safe; empty until a run asks.
#[derive(Debug, Clone, Default)]
pub struct GuidanceMemo {
    heading_only: OnceLock<Option<Box<Guidance>>>,
    full: OnceLock<Option<Box<Guidance>>>,
    /// [`Evaluation::hdir_computes_recovery`] of the tick.
    computes_recovery: OnceLock<bool>,
}

/// The exact inputs of one loop DAIDALUS call: the bit patterns of both aircraft's positions
/// and state-rate velocities (own first), a superset of what [`user_states`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) struct DaaKey([u64; 12]);

impl DaaKey {
    /// The key of a call with ownship `own` and intruder `intr`.
    pub(super) fn of(own: &Surveillance, intr: &Surveillance) -> Self {
        let f = |s: &Surveillance| {
            [
                s.state.n_ft.to_bits(),
                s.state.e_ft.to_bits(),
                s.state.h_ft.to_bits(),
                s.rates.n_dot_ftps.to_bits(),
                s.rates.e_dot_ftps.to_bits(),
                s.rates.h_dot_ftps.to_bits(),
            ]
        };
        let (a, b) = (f(own), f(intr));
        DaaKey([a[0], a[1], a[2], a[3], a[4], a[5], b[0], b[1], b[2], b[3], b[4], b[5]])
    }
}

/// The DAIDALUS answers for one [`DaaKey`]: the alert level of [`evaluate`] (no prefilter;
/// `None`: no alerter 1) and the two guidance stages.
#[derive(Debug, Default)]
pub(super) struct KeyedMemo {
    alert: OnceLock<Option<u8>>,
    /// The guidance stages (as on the nominal track).
    pub(super) guidance: GuidanceMemo,
}

impl KeyedMemo {
    /// The alert level of `evaluate(cfg, own, intr, false, false)`, computed once.
    pub(super) fn alert(&self, cfg: &Config, own: &Surveillance, intr: &Surveillance) -> Option<u8> {
        *self.alert.get_or_init(|| evaluate(cfg, own, intr, false, false).map(|(a, _)| a))
    }
}

/// DAIDALUS answers of the runs that left a nominal track, keyed by their exact inputs and
/// shared by every run on the track (all configurations of an encounter). The alert and the
/// guidance are pure functions of the DAIDALUS configuration (tied to the track by
/// [`super::NominalTrack::check`]) and of the two surveillance states, so a run that reaches
/// the same states as an earlier one (e.g. two configurations whose pilots were triggered at the
/// same tick) reuses its answers bit for bit. Thread-safe (the lock is held only for the lookup).
#[derive(Debug, Default)]
pub(super) struct DaaCache {
    map: Mutex<HashMap<DaaKey, Arc<KeyedMemo>>>,
}

impl DaaCache {
    /// The memo of these inputs (created empty on first use).
    pub(super) fn entry(&self, own: &Surveillance, intr: &Surveillance) -> Arc<KeyedMemo> {
        let key = DaaKey::of(own, intr);
        // A poisoned lock only means another run panicked while inserting: the map is intact.
        let mut map = self.map.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        map.entry(key).or_default().clone()
    }

    /// Number of distinct inputs seen.
    #[cfg(test)]
    pub(super) fn len(&self) -> usize {
        self.map.lock().unwrap_or_else(std::sync::PoisonError::into_inner).len()
    }
}

impl Clone for DaaCache {
    /// An empty cache (answers are recomputed on demand, so the clone behaves identically).
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// The staged guidance of one tick ([`StagedGuidance`]), evaluated lazily and, on a nominal
/// track, through its [`GuidanceMemo`]: bit-identical to computing it afresh.
pub struct TickGuidance<'a> {
    cfg: &'a Config,
    own: &'a Surveillance,
    intr: &'a Surveillance,
    single_dir_recovery: bool,
    memo: Option<&'a GuidanceMemo>,
    staged: OnceCell<Option<StagedGuidance<'a>>>,
}

impl<'a> TickGuidance<'a> {
    /// `None` when the configuration has no alerter 1 (as [`staged_guidance`]). `memo`: the
    /// track's memo of this (tick, aircraft), only while the run equals the nominal track.
    pub fn new(
        cfg: &'a Config,
        own: &'a Surveillance,
        intr: &'a Surveillance,
        single_dir_recovery: bool,
        memo: Option<&'a GuidanceMemo>,
    ) -> Option<Self> {
        cfg.alerter(1)?;
        Some(Self { cfg, own, intr, single_dir_recovery, memo, staged: OnceCell::new() })
    }

    fn staged(&self) -> Option<&StagedGuidance<'a>> {
        self.staged.get_or_init(|| staged_guidance(self.cfg, self.own, self.intr, self.single_dir_recovery)).as_ref()
    }

    /// Whether the direction bands of this tick hold recovery bands
    /// ([`Evaluation::hdir_computes_recovery`]; false without alerter 1).
    fn computes_recovery(&self) -> bool {
        let fresh = || pair_evaluation(self.cfg, self.own, self.intr).is_some_and(|(e, _)| e.hdir_computes_recovery());
        match self.memo {
            Some(m) => *m.computes_recovery.get_or_init(fresh),
            None => fresh(),
        }
    }

    /// [`StagedGuidance::heading_only`].
    pub fn heading_only(&self) -> Option<Guidance> {
        let fresh = || self.staged().and_then(StagedGuidance::heading_only);
        match self.memo {
            Some(m) => m.heading_only.get_or_init(|| fresh().map(Box::new)).as_deref().cloned(),
            None => fresh(),
        }
    }

    /// [`StagedGuidance::full`].
    pub fn full(&self) -> Option<Guidance> {
        let fresh = || self.staged().and_then(StagedGuidance::full);
        match self.memo {
            Some(m) => m.full.get_or_init(|| fresh().map(Box::new)).as_deref().cloned(),
            None => fresh(),
        }
    }
}

/// The pilot's view of one tick's guidance: the heading-recovery test from the heading-only
/// stage (its heading cells are the full G's when it answers; the full G otherwise), the
/// full G (default when malformed) for a decision — what the eager loop read: it ticked a
/// probe on the heading-only G and re-ticked on the full G when the probe decided.
impl GuidanceSource for TickGuidance<'_> {
    fn has_heading_recovery(&mut self) -> bool {
        // Without recovery bands no heading cell is a recovery cell (raw or processed:
        // `processGuidance` changes only recovery cells), and the test that the bands compute
        // none is much cheaper than the bands.
        let known = self.memo.is_some_and(|m| m.heading_only.get().is_some()) || self.staged.get().is_some();
        if !known && !self.computes_recovery() {
            return false;
        }
        match self.heading_only() {
            Some(g) => g.has_heading_recovery(),
            None => self.full().unwrap_or_default().has_heading_recovery(),
        }
    }

    fn guidance(&mut self) -> Guidance {
        self.full().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{AircraftState, StateRates};
    use rand::{Rng, SeedableRng};

    fn surv(n: f64, e: f64, h: f64, vn: f64, ve: f64, vh: f64) -> Surveillance {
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
    fn random_pair(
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

    /// The recovery pre-test: where it says the direction bands compute no recovery bands,
    /// they hold no recovery region and G no recovery cell; it is sharp (true wherever the
    /// bands hold a recovery region), and the pilot's answer through it equals G's.
    #[test]
    fn recovery_pretest_is_exact() {
        let cfg = Config::builtin_noncoop();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (mut without, mut with, mut recovery_cells) = (0, 0, 0);
        for case in 0..1500 {
            // A third of the cases close in (recovery needs every direction in conflict).
            let (own, intr) = if case % 3 == 0 {
                random_pair(&mut rng, 60.0, 15.0, 1500.0, 300.0)
            } else {
                random_pair(&mut rng, 60.0, 70.0, 4000.0, 600.0)
            };
            let (e, _) = pair_evaluation(&cfg, &own, &intr).expect("alerter 1");
            let pre = e.hdir_computes_recovery();
            let hd = e.hdir_bands();
            let has_region = hd.bands.iter().any(|b| b.region == crate::daa::Region::Recovery);
            let g = guidance(&cfg, &own, &intr, false).unwrap_or_default();
            if pre {
                with += 1;
            } else {
                without += 1;
                assert!(!has_region && !g.has_heading_recovery(), "case {case}: recovery without the pre-test");
                assert!(hd.recovery.time_s.is_nan(), "case {case}: recovery info without the pre-test");
            }
            assert!(!has_region || pre, "case {case}");
            recovery_cells += usize::from(g.has_heading_recovery());
            let mut tick = TickGuidance::new(&cfg, &own, &intr, false, None).expect("alerter 1");
            assert_eq!(tick.has_heading_recovery(), g.has_heading_recovery(), "case {case}");
        }
        assert!(
            without > 500 && with > 20 && recovery_cells > 10,
            "without {without}, with {with}, cells {recovery_cells}"
        );
    }

    /// Through a memo, both stages (and the recovery test) equal the fresh ones, for the run
    /// that fills the memo and for every later reader; the memo holds them after the first call.
    #[test]
    fn memoised_guidance_equals_fresh() {
        let cfg = Config::builtin_noncoop();
        let cases = [
            (surv(0.0, 0.0, 3000.0, 200.0, 0.0, 0.0), surv(8000.0, 300.0, 3100.0, -180.0, 0.0, 0.0)),
            (surv(0.0, 0.0, 3000.0, 200.0, 0.0, 0.0), surv(2500.0, 200.0, 3050.0, -180.0, 10.0, -5.0)),
            (surv(0.0, 0.0, 900.0, 150.0, 90.0, 8.0), surv(30000.0, -4000.0, 2900.0, -100.0, 0.0, 0.0)),
        ];
        for (own, intr) in &cases {
            let memo = GuidanceMemo::default();
            let fresh = TickGuidance::new(&cfg, own, intr, false, None).expect("alerter 1");
            let (want_h, want_f) = (fresh.heading_only(), fresh.full());
            assert_eq!(want_f, guidance(&cfg, own, intr, false));
            for _ in 0..2 {
                let t = TickGuidance::new(&cfg, own, intr, false, Some(&memo)).expect("alerter 1");
                assert_eq!((t.heading_only(), t.full()), (want_h.clone(), want_f.clone()));
            }
            assert!(memo.heading_only.get().is_some() && memo.full.get().is_some());
            // The recovery test through a fresh memo: the pre-test is memoised too.
            let want_rec = TickGuidance::new(&cfg, own, intr, false, None).expect("alerter 1").has_heading_recovery();
            let memo = GuidanceMemo::default();
            for _ in 0..2 {
                let mut t = TickGuidance::new(&cfg, own, intr, false, Some(&memo)).expect("alerter 1");
                assert_eq!(t.has_heading_recovery(), want_rec);
            }
            assert!(memo.computes_recovery.get().is_some());
        }
        let none = Config { alerters: Vec::new(), ..Config::builtin_noncoop() };
        assert!(TickGuidance::new(&none, &cases[0].0, &cases[0].1, false, None).is_none());
    }

    /// The keyed cache: equal inputs share one memo, whose answers equal the fresh ones;
    /// different inputs (one bit of one field) get their own.
    #[test]
    fn keyed_cache_answers_equal_fresh_ones() {
        let cfg = Config::builtin_noncoop();
        let cache = DaaCache::default();
        let own = surv(0.0, 0.0, 3000.0, 200.0, 0.0, 0.0);
        let intr = surv(2500.0, 200.0, 3050.0, -180.0, 10.0, -5.0);
        let mut moved = intr;
        moved.rates.h_dot_ftps = f64::from_bits(moved.rates.h_dot_ftps.to_bits() + 1);
        for (o, i) in [(&own, &intr), (&own, &moved), (&intr, &own)] {
            let want_alert = evaluate(&cfg, o, i, false, false).map(|(a, _)| a);
            let fresh = TickGuidance::new(&cfg, o, i, false, None).expect("alerter 1");
            let (want_h, want_f) = (fresh.heading_only(), fresh.full());
            for _ in 0..2 {
                let m = cache.entry(o, i);
                assert_eq!(m.alert(&cfg, o, i), want_alert);
                let t = TickGuidance::new(&cfg, o, i, false, Some(&m.guidance)).expect("alerter 1");
                assert_eq!((t.heading_only(), t.full()), (want_h.clone(), want_f.clone()));
            }
        }
        assert_eq!(cache.len(), 3);
        assert!(Arc::ptr_eq(&cache.entry(&own, &intr), &cache.entry(&own, &intr)));
        assert_eq!(cache.clone().len(), 0);
    }
}
