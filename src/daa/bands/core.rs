//! Family-independent kinematic band search (avoidance.md §6.3, "Per-direction search").
//!
//! For a monotone family (direction, horizontal speed, vertical speed) the ownship follows a
//! maneuvering trajectory; target index k is reached at time k·τ. Per side:
//! 1. first-loss index: the first k with a violation at k·τ (conflict detector within [B, T],
//!    recovery detector within [0, B]) caps the search;
//! 2. below the cap, k is conflict-free iff the post-maneuver straight line, back-projected to
//!    a virtual start at t = 0, has no conflict over [max(B, kτ), T] and no recovery-detector
//!    conflict over [max(0, kτ), B];
//! 3. maximal conflict-free runs become integer intervals (left indices negated).

use crate::daa::detector::Detector;
use crate::daa::state::TrafficState;

/// A monotone maneuver family: trajectory of the ownship while it maneuvers.
pub trait Kinematic {
    /// Time per index step τ, s (0 = instantaneous maneuvers).
    fn tstep(&self) -> f64;
    /// Number of index steps on the right/up (`true`) or left/down (`false`) side.
    fn max_steps(&self, right: bool) -> i64;
    /// Ownship state after maneuvering for `t` s towards the right/up side.
    fn trajectory(&self, t: f64, right: bool) -> TrafficState;
    /// Ownship state at index time `j`·τ (families may cache these).
    fn step_state(&self, j: i64, right: bool) -> TrafficState {
        self.trajectory(j as f64 * self.tstep(), right)
    }
    /// Ownship state with the value changed instantly by `k` steps (instantaneous variant).
    fn instantaneous(&self, k: i64, right: bool) -> TrafficState;
}

/// One band query: conflict detector `det` over [b, t], optional recovery detector `rec` over
/// [0, b], against intruder `intr` (linear).
#[derive(Debug, Clone, Copy)]
pub struct Query<'a> {
    /// Conflict detector.
    pub det: &'a Detector,
    /// Recovery detector.
    pub rec: Option<&'a Detector>,
    /// Start of the conflict window, s.
    pub b: f64,
    /// End of the conflict window, s.
    pub t: f64,
    /// Intruder state.
    pub intr: &'a TrafficState,
}

/// Index steps of a speed family (horizontal or vertical speed) from its current value to a
/// bound `range` away.
pub(super) fn speed_steps(range: f64, step: f64) -> i64 {
    ((range / step).ceil() as i64).max(0)
}

/// The values of a speed family's index run [lo, hi] (value `v0 + k·step` at index k),
/// clipped to its domain [min, max]; empty when nothing is left.
pub(super) fn speed_interval(v0: f64, step: f64, lo: i64, hi: i64, (min, max): (f64, f64)) -> Vec<(f64, f64)> {
    let a = (v0 + lo as f64 * step).max(min);
    let b = (v0 + hi as f64 * step).min(max);
    if a < b { vec![(a, b)] } else { Vec::new() }
}

fn violates(det: &Detector, own: &TrafficState, intr: &TrafficState, t: f64) -> bool {
    let it = intr.linear(t);
    det.violation(own.s - it.s, own.v - it.v)
}

/// Step 1 as a per-index test: the first-loss index is the first `j` that violates at its own
/// time j·τ — the recovery detector for j·τ ≤ B (j ≤ ⌊B/τ⌋), the conflict detector for
/// B ≤ j·τ ≤ T (⌈B/τ⌉ ≤ j ≤ ⌊T/τ⌋). The two index ranges meet at most at one index, where a
/// recovery violation comes first, so scanning both in one ascending pass finds the same index
/// as scanning the recovery range and then the conflict range below its first loss.
#[derive(Debug, Clone, Copy)]
struct LossScan {
    ts: f64,
    /// Last index of the recovery range (−1 without a recovery detector).
    rec_hi: i64,
    /// Conflict range.
    det_lo: i64,
    det_hi: i64,
}

impl LossScan {
    /// `None` for instantaneous maneuvers (τ = 0: no first-loss cap).
    fn new<K: Kinematic>(k: &K, max: i64, q: &Query) -> Option<Self> {
        let ts = k.tstep();
        if ts <= 0.0 {
            return None;
        }
        let rec_hi = if q.rec.is_some() { ((q.b / ts).floor() as i64).min(max) } else { -1 };
        let det_lo = ((q.b / ts).ceil() as i64).max(0);
        let det_hi = ((q.t / ts).floor() as i64).min(max);
        Some(Self { ts, rec_hi, det_lo, det_hi })
    }
}

/// One side's scan of a query: the per-index tests of steps 1 and 2, in ascending index
/// order.
struct SideScan<'a, K> {
    k: &'a K,
    right: bool,
    q: &'a Query<'a>,
    loss: Option<LossScan>,
}

impl<'a, K: Kinematic> SideScan<'a, K> {
    fn new(k: &'a K, right: bool, q: &'a Query<'a>) -> Self {
        Self { k, right, q, loss: LossScan::new(k, k.max_steps(right), q) }
    }

    /// Number of index steps of the side.
    fn max(&self) -> i64 {
        self.k.max_steps(self.right)
    }

    /// Whether index `j` is the first-loss index ([`LossScan`]; false for instantaneous
    /// maneuvers).
    #[inline(always)]
    fn loses_at(&self, j: i64) -> bool {
        let Some(scan) = self.loss else { return false };
        let (k, right, Query { det, rec, intr, .. }) = (self.k, self.right, *self.q);
        let t = j as f64 * scan.ts;
        let at = |d: &Detector| violates(d, &k.step_state(j, right), intr, t);
        if let Some(rec) = rec {
            if j <= scan.rec_hi && at(rec) {
                return true;
            }
        }
        scan.det_lo <= j && j <= scan.det_hi && at(det)
    }

    /// Step 2: is index `j` conflict-free?
    #[inline(always)]
    fn conflict_free(&self, j: i64) -> bool {
        let (k, right, Query { det, rec, b, t, intr }) = (self.k, self.right, *self.q);
        let ts = k.tstep();
        let tsk = if ts > 0.0 { j as f64 * ts } else { 0.0 };
        // Virtual start: the post-maneuver straight line projected back to t = 0.
        let own = if ts > 0.0 { k.step_state(j, right) } else { k.instantaneous(j, right) };
        let (s, v) = (own.s.linear(own.v, -tsk) - intr.s, own.v - intr.v);
        if let Some(rec) = rec {
            let lo = tsk.max(0.0);
            if lo <= b && rec.conflict(s, v, lo, b) {
                return false;
            }
        }
        let lo = b.max(tsk);
        lo > t || !det.conflict(s, v, lo, t)
    }
}

/// `stop`: return as soon as an index is (`Some(true)`) or is not (`Some(false)`) free; the
/// runs are then partial and only their emptiness / fullness is meaningful.
fn side_runs<K: Kinematic>(tests: &SideScan<K>, stop: Option<bool>) -> Vec<(i64, i64)> {
    let max = tests.max();
    // The first-loss cap is found on the way (see [`LossScan`]), so an early exit skips the
    // loss tests beyond it; only the all-free test needs it first (any loss: not all free).
    let lazy_cap = stop != Some(false);
    if !lazy_cap && (0..=max).any(|j| tests.loses_at(j)) {
        return Vec::new();
    }
    let mut runs = Vec::new();
    let mut start: Option<i64> = None;
    let mut cap = max + 1;
    for j in 0..=max {
        if lazy_cap && tests.loses_at(j) {
            cap = j;
            break;
        }
        let free = tests.conflict_free(j);
        if stop == Some(free) {
            return if free { vec![(j, j)] } else { Vec::new() };
        }
        if free {
            start.get_or_insert(j);
        } else if let Some(d) = start.take() {
            runs.push((d, j - 1));
        }
    }
    if let Some(d) = start {
        runs.push((d, cap - 1));
    }
    runs
}

/// Both sides' runs merged in ascending order (left indices negated).
fn merge_sides(left: Vec<(i64, i64)>, right: Vec<(i64, i64)>) -> Vec<(i64, i64)> {
    let mut out: Vec<(i64, i64)> = left.iter().rev().map(|&(a, b)| (-b, -a)).collect();
    for r in right {
        match out.last_mut() {
            Some(last) if last.1 >= r.0 - 1 && last.1 >= 0 && r.0 == 0 => last.1 = last.1.max(r.1),
            _ => out.push(r),
        }
    }
    out
}

/// Conflict-free index runs of both sides, merged in ascending order (left indices negated).
pub fn monotone_runs<K: Kinematic>(k: &K, q: &Query) -> Vec<(i64, i64)> {
    merge_sides(side_runs(&SideScan::new(k, false, q), None), side_runs(&SideScan::new(k, true, q), None))
}

/// True when some index is conflict-free (early exit).
pub fn monotone_any_free<K: Kinematic>(k: &K, q: &Query) -> bool {
    !side_runs(&SideScan::new(k, true, q), Some(true)).is_empty()
        || !side_runs(&SideScan::new(k, false, q), Some(true)).is_empty()
}

/// True when every index is conflict-free (early exit).
pub fn monotone_all_free<K: Kinematic>(k: &K, q: &Query) -> bool {
    let full = |right: bool| {
        let r = side_runs(&SideScan::new(k, right, q), Some(false));
        r.len() == 1 && r[0] == (0, k.max_steps(right))
    };
    full(true) && full(false)
}

/// Scans one side until two adjacent free indices are found; returns (index 0 free, index 1
/// free, found a free pair).
fn side_pair<K: Kinematic>(tests: &SideScan<K>) -> (bool, bool, bool) {
    let (mut f0, mut f1, mut prev) = (false, false, false);
    for j in 0..=tests.max() {
        if tests.loses_at(j) {
            break;
        }
        let free = tests.conflict_free(j);
        if j == 0 {
            f0 = free;
        } else if j == 1 {
            f1 = free;
        }
        if free && prev {
            return (f0, f1, true);
        }
        prev = free;
    }
    (f0, f1, false)
}

/// True when some run of at least two adjacent indices is free (a non-degenerate interval of
/// a direction family), with early exit.
pub fn monotone_any_pair<K: Kinematic>(k: &K, q: &Query) -> bool {
    let (r0, r1, rp) = side_pair(&SideScan::new(k, true, q));
    if rp {
        return true;
    }
    let (_, l1, lp) = side_pair(&SideScan::new(k, false, q));
    lp || (r0 && (r1 || l1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::daa::bands::horizontal_direction::HorizontalDirection;
    use crate::daa::vect::Vect3;
    use rand::{Rng, SeedableRng};

    /// A converging pair in SI (own at the origin): ground speeds 20–90 m/s, closest approach
    /// within 0–60 s at 0–600 m, intruder within ±150 m vertically, some vertical rates.
    fn random_pair(rng: &mut impl Rng) -> (TrafficState, TrafficState) {
        let (gs_o, gs_i): (f64, f64) = (rng.random_range(20.0..90.0), rng.random_range(20.0..90.0));
        let (to, ti): (f64, f64) = (rng.random_range(0.0..6.3), rng.random_range(0.0..6.3));
        let mut vz = || if rng.random::<bool>() { 0.0 } else { rng.random_range(-5.0..5.0) };
        let vo = Vect3::new(gs_o * to.sin(), gs_o * to.cos(), vz());
        let vi = Vect3::new(gs_i * ti.sin(), gs_i * ti.cos(), vz());
        let (t, miss, dz): (f64, f64, f64) =
            (rng.random_range(0.0..60.0), rng.random_range(0.0..600.0), rng.random_range(-150.0..150.0));
        // Relative motion rv; the intruder starts so that it passes `miss` m abeam after t s.
        let rv = vi - vo;
        let k = miss / rv.h().norm().max(1e-9);
        let si = Vect3::new(-rv.x * t - rv.y * k, -rv.y * t + rv.x * k, 1000.0 + dz - rv.z * t);
        (TrafficState { s: Vect3::new(0.0, 0.0, 1000.0), v: vo }, TrafficState { s: si, v: vi })
    }

    /// Step 1 as specified: the first recovery violation over j ≤ ⌊B/τ⌋, else the first
    /// conflict violation over ⌈B/τ⌉ ≤ j ≤ ⌊T/τ⌋ (or max + 1).
    fn two_pass_first_loss<K: Kinematic>(k: &K, right: bool, q: &Query) -> i64 {
        let (ts, max) = (k.tstep(), k.max_steps(right));
        let at = |det: &Detector, j: i64| violates(det, &k.step_state(j, right), q.intr, j as f64 * ts);
        let mut first = max + 1;
        if let Some(rec) = q.rec {
            if let Some(j) = (0..=((q.b / ts).floor() as i64).min(max)).find(|&j| at(rec, j)) {
                first = j;
            }
        }
        let (lo, hi) = (((q.b / ts).ceil() as i64).max(0), ((q.t / ts).floor() as i64).min(max).min(first - 1));
        (lo..=hi).find(|&j| at(q.det, j)).unwrap_or(first)
    }

    #[test]
    fn one_pass_first_loss_equals_two_passes() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        let (cfg, det, rec) = crate::daa::bands::noncoop_recovery_setup();
        let mut capped = 0;
        for _ in 0..300 {
            let (own, intr) = random_pair(&mut rng);
            let hd = HorizontalDirection::new(&cfg, &own);
            for b in [0.0, 20.0, 20.0 * hd.tstep(), rng.random_range(0.0..60.0), cfg.lookahead_time] {
                for rec in [None, Some(&rec)] {
                    let q = Query { det: &det, rec, b, t: cfg.lookahead_time, intr: &intr };
                    for right in [false, true] {
                        let tests = SideScan::new(&hd, right, &q);
                        let max = hd.max_steps(right);
                        let one = (0..=max).find(|&j| tests.loses_at(j)).unwrap_or(max + 1);
                        assert_eq!(one, two_pass_first_loss(&hd, right, &q), "B {b}");
                        capped += usize::from(one <= max);
                    }
                }
            }
        }
        assert!(capped > 100, "{capped} capped scans");
    }
}
