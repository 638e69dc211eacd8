//! The DAIDALUS answers a run shares with the other runs of its encounter: the guidance of
//! each nominal-track tick ([`GuidanceMemo`], ≈ 4 % of a study's instructions) and the
//! answers of runs that left the track, keyed by their exact inputs ([`DaaCache`], ≈ 12 %),
//! read through [`TickGuidance`], the pilot's lazy view of one tick's guidance. Every answer is
//! a pure function of the DAIDALUS configuration and the two surveillance states, so a
//! memoised answer is bit-identical to a fresh one.

use std::cell::OnceCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use crate::daa::Config;
use crate::pilot::{Guidance, GuidanceSource};

use super::daa_tick::{StagedGuidance, evaluate, pair_evaluation, staged_guidance};
use super::surveillance::Surveillance;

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
    use super::super::daa_tick::fixtures::{random_pair, surv};
    use super::super::daa_tick::guidance;
    use super::*;
    use rand::SeedableRng;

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
