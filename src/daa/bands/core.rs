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

fn violates(det: &Detector, own: &TrafficState, intr: &TrafficState, t: f64) -> bool {
    let it = intr.linear(t);
    det.violation(own.s - it.s, own.v - it.v)
}

/// Step 1 as a per-index test: the first-loss index is the first `j` that violates at its own
/// time j·τ — the recovery detector for j·τ ≤ B (j ≤ ⌊B/τ⌋), the conflict detector for
/// B ≤ j·τ ≤ T (⌈B/τ⌉ ≤ j ≤ ⌊T/τ⌋). The two index ranges meet at most at one index, where a
/// recovery violation comes first, so scanning both in one ascending pass finds the same index
/// as scanning the recovery range and then the conflict range below its first loss.
struct LossScan<'q> {
    q: &'q Query<'q>,
    ts: f64,
    /// Last index of the recovery range (−1 without a recovery detector).
    rec_hi: i64,
    /// Conflict range.
    det_lo: i64,
    det_hi: i64,
}

impl<'q> LossScan<'q> {
    fn new<K: Kinematic>(k: &K, max: i64, q: &'q Query<'q>) -> Self {
        let ts = k.tstep();
        let rec_hi = if q.rec.is_some() { ((q.b / ts).floor() as i64).min(max) } else { -1 };
        let det_lo = ((q.b / ts).ceil() as i64).max(0);
        let det_hi = ((q.t / ts).floor() as i64).min(max);
        Self { q, ts, rec_hi, det_lo, det_hi }
    }

    /// Whether index `j` (ascending scan) is the first-loss index.
    fn loses_at<K: Kinematic>(&self, k: &K, right: bool, j: i64) -> bool {
        let Query { det, rec, intr, .. } = *self.q;
        let t = j as f64 * self.ts;
        if let Some(rec) = rec {
            if j <= self.rec_hi && violates(rec, &k.step_state(j, right), intr, t) {
                return true;
            }
        }
        self.det_lo <= j && j <= self.det_hi && violates(det, &k.step_state(j, right), intr, t)
    }
}

/// First violating index (or `max + 1`) along the maneuver (step 1 above).
fn first_los<K: Kinematic>(k: &K, right: bool, max: i64, q: &Query) -> i64 {
    let scan = LossScan::new(k, max, q);
    (0..=max).find(|&j| scan.loses_at(k, right, j)).unwrap_or(max + 1)
}

/// Step 2: is index `j` (on side `right`) conflict-free?
fn conflict_free<K: Kinematic>(k: &K, right: bool, j: i64, q: &Query) -> bool {
    let Query { det, rec, b, t, intr } = *q;
    let ts = k.tstep();
    let (own, tsk) = if ts > 0.0 {
        let tsk = j as f64 * ts;
        (k.step_state(j, right), tsk)
    } else {
        (k.instantaneous(j, right), 0.0)
    };
    // Virtual start: the post-maneuver straight line projected back to t = 0.
    let s0 = own.s.linear(own.v, -tsk);
    let s = s0 - intr.s;
    let v = own.v - intr.v;
    if let Some(rec) = rec {
        let lo = tsk.max(0.0);
        if lo <= b && rec.conflict(s, v, lo, b) {
            return false;
        }
    }
    let lo = b.max(tsk);
    if lo > t {
        return true;
    }
    !det.conflict(s, v, lo, t)
}

/// `stop`: return as soon as an index is (`Some(true)`) or is not (`Some(false)`) free; the
/// runs are then partial and only their emptiness / fullness is meaningful.
fn side_runs<K: Kinematic>(k: &K, right: bool, q: &Query, stop: Option<bool>) -> Vec<(i64, i64)> {
    let max = k.max_steps(right);
    // The first-loss cap is found on the way (see [`LossScan`]), so an early exit skips the
    // loss tests beyond it; only the all-free test needs it first (any loss: not all free).
    let scan = if k.tstep() <= 0.0 {
        None
    } else if stop == Some(false) {
        if first_los(k, right, max, q) <= max {
            return Vec::new();
        }
        None
    } else {
        Some(LossScan::new(k, max, q))
    };
    let mut runs = Vec::new();
    let mut start: Option<i64> = None;
    let mut cap = max + 1;
    for j in 0..=max {
        if scan.as_ref().is_some_and(|s| s.loses_at(k, right, j)) {
            cap = j;
            break;
        }
        let free = conflict_free(k, right, j, q);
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

/// Conflict-free index runs of both sides, merged in ascending order (left indices negated).
pub fn monotone_runs<K: Kinematic>(k: &K, q: &Query) -> Vec<(i64, i64)> {
    let left = side_runs(k, false, q, None);
    let right = side_runs(k, true, q, None);
    let mut out: Vec<(i64, i64)> = left.iter().rev().map(|&(a, b)| (-b, -a)).collect();
    for r in right {
        match out.last_mut() {
            Some(last) if last.1 >= r.0 - 1 && last.1 >= 0 && r.0 == 0 => last.1 = last.1.max(r.1),
            _ => out.push(r),
        }
    }
    out
}

/// True when some index is conflict-free (early exit).
pub fn monotone_any_free<K: Kinematic>(k: &K, q: &Query) -> bool {
    !side_runs(k, true, q, Some(true)).is_empty() || !side_runs(k, false, q, Some(true)).is_empty()
}

/// True when every index is conflict-free (early exit).
pub fn monotone_all_free<K: Kinematic>(k: &K, q: &Query) -> bool {
    let full = |right: bool| {
        let r = side_runs(k, right, q, Some(false));
        r.len() == 1 && r[0] == (0, k.max_steps(right))
    };
    full(true) && full(false)
}

/// Scans one side until two adjacent free indices are found; returns (index 0 free, index 1
/// free, found a free pair).
fn side_pair<K: Kinematic>(k: &K, right: bool, q: &Query) -> (bool, bool, bool) {
    let max = k.max_steps(right);
    let scan = (k.tstep() > 0.0).then(|| LossScan::new(k, max, q));
    let (mut f0, mut f1, mut prev) = (false, false, false);
    for j in 0..=max {
        if scan.as_ref().is_some_and(|s| s.loses_at(k, right, j)) {
            break;
        }
        let free = conflict_free(k, right, j, q);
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
    let (r0, r1, rp) = side_pair(k, true, q);
    if rp {
        return true;
    }
    let (_, l1, lp) = side_pair(k, false, q);
    lp || (r0 && (r1 || l1))
}
