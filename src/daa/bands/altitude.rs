//! Altitude bands (avoidance.md §6.3): for each target altitude min_alt + k·step, a level-out
//! maneuver — ramp at vertical_accel to ±vertical_rate (or the faster current speed towards
//! the target), climb or descend, ramp back to level at the target. Loss of separation is
//! sampled every 1 s on the ramps; the constant-rate phase and the final level line are
//! straight lines and are checked by conflict detection (back-projected to t = 0) until T.

use super::{Family, Query};
use crate::daa::config::Config;
use crate::daa::state::TrafficState;
use crate::daa::vect::Vect3;

/// Level-out profile in the vertical (signed accelerations, times from t = 0 in s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelOut {
    z0: f64,
    v0: f64,
    a1: f64,
    t1: f64,
    t2: f64,
    a2: f64,
    t3: f64,
    /// The profile has a constant-rate phase: until t2 it equals the unbounded climb/descent.
    plateau: bool,
}

impl LevelOut {
    /// Profile from altitude `z0` (m) and vertical speed `v0` (m/s) to `target` (m) with climb
    /// rate `rate` (m/s, > 0) and acceleration `accel` (m/s², > 0).
    pub fn new(z0: f64, v0: f64, target: f64, rate: f64, accel: f64) -> Self {
        let s = target - z0;
        let dir = if s >= 0.0 { 1.0 } else { -1.0 };
        // Already moving towards the target faster than `rate`: keep the current speed.
        let rate = rate.max(dir * v0);
        let c = dir * rate;
        let a1 = if c >= v0 { accel } else { -accel };
        let t1 = (c - v0) / a1;
        let s1 = v0 * t1 + 0.5 * a1 * t1 * t1;
        let s3 = dir * c * c / (2.0 * accel);
        let a2 = -dir * accel;
        let tc = (s - s1 - s3) / c;
        if tc >= 0.0 {
            let t2 = t1 + tc;
            return Self { z0, v0, a1, t1, t2, a2, t3: t2 + rate / accel, plateau: true };
        }
        let u0 = dir * v0;
        if u0 <= 0.0 || s.abs() >= u0 * u0 / (2.0 * accel) {
            // Accelerate towards the target to a peak, then decelerate to level.
            let up = ((2.0 * accel * s.abs() + v0 * v0) / 2.0).sqrt();
            let t1 = (up - u0) / accel;
            Self { z0, v0, a1: dir * accel, t1, t2: t1, a2, t3: t1 + up / accel, plateau: false }
        } else {
            // Too fast to stop at the target: decelerate through zero to a reverse peak, then
            // accelerate back to level at the target.
            let up = ((u0 * u0 - 2.0 * accel * s.abs()) / 2.0).max(0.0).sqrt();
            let t1 = (u0 + up) / accel;
            Self { z0, v0, a1: -dir * accel, t1, t2: t1, a2: dir * accel, t3: t1 + up / accel, plateau: false }
        }
    }

    /// Time at which the aircraft is level, s.
    pub fn t_level(&self) -> f64 {
        self.t3
    }

    /// (altitude m, vertical speed m/s) at time `t` s.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let p1 = t.min(self.t1);
        let mut z = self.z0 + self.v0 * p1 + 0.5 * self.a1 * p1 * p1;
        let vp = self.v0 + self.a1 * self.t1;
        if t <= self.t1 {
            return (z, self.v0 + self.a1 * t);
        }
        let p2 = t.min(self.t2) - self.t1;
        z += vp * p2;
        if t <= self.t2 {
            return (z, vp);
        }
        let p3 = t.min(self.t3) - self.t2;
        z += vp * p3 + 0.5 * self.a2 * p3 * p3;
        if t <= self.t3 { (z, vp + self.a2 * p3) } else { (z, 0.0) }
    }
}

/// The altitude family for one ownship state.
#[derive(Debug, Clone)]
pub struct Altitude {
    own: TrafficState,
    rate: f64,
    accel: f64,
    step: f64,
    min: f64,
    max: f64,
    maxk: i64,
}

impl Altitude {
    /// Builds the family from the configuration.
    pub fn new(cfg: &Config, own: &TrafficState) -> Self {
        let maxk = (((cfg.max_alt - cfg.min_alt) / cfg.step_alt).floor() as i64).max(0);
        Self {
            own: *own,
            rate: cfg.vertical_rate,
            accel: cfg.vertical_accel,
            step: cfg.step_alt,
            min: cfg.min_alt,
            max: cfg.max_alt,
            maxk,
        }
    }

    /// Target altitude of index `k`, m.
    fn target(&self, k: i64) -> f64 {
        self.min + k as f64 * self.step
    }

    fn state(&self, p: &LevelOut, t: f64) -> TrafficState {
        let (z, vz) = p.at(t);
        let (s, v) = (self.own.s, self.own.v);
        TrafficState { s: Vect3::new(s.x + v.x * t, s.y + v.y * t, z), v: Vect3::new(v.x, v.y, vz) }
    }

    /// Loss at the 1 s sample `j` of the profile `p`.
    fn sample_hits(&self, p: &LevelOut, j: f64, q: &Query) -> bool {
        let o = self.state(p, j);
        let it = q.intr.linear(j);
        let (rs, rv) = (o.s - it.s, o.v - it.v);
        if j < q.b { q.rec.is_some_and(|r| r.violation(rs, rv)) } else { q.det.violation(rs, rv) }
    }

    /// First lossy sample time along the unbounded climb (`up`) or descent within [0, T], or ∞.
    fn common_first_los(&self, up: bool, q: &Query) -> f64 {
        let (s, v) = (self.own.s, self.own.v);
        let far = if up { s.z + 1e7 } else { s.z - 1e7 };
        let p = LevelOut::new(s.z, v.z, far, self.rate, self.accel);
        let mut j = 0.0;
        while j <= q.t && j < p.t1 {
            if self.sample_hits(&p, j, q) {
                return j;
            }
            j += 1.0;
        }
        f64::INFINITY
    }

    /// Is the level-out to `target` conflict-free? Reuses the common-prefix first loss of each side (`pre`, lazily filled).
    fn free_with(&self, target: f64, q: &Query, pre: &mut [Option<f64>; 2]) -> bool {
        let Query { det, rec, b, t, intr } = *q;
        let (s, v) = (self.own.s, self.own.v);
        if self.rate <= 0.0 || self.accel <= 0.0 {
            let own = TrafficState { s: Vect3::new(s.x, s.y, target), v: Vect3::new(v.x, v.y, 0.0) };
            let (rs, rv) = own.relative_to(intr);
            return !(rec.is_some_and(|r| r.conflict(rs, rv, 0.0, b)) || det.conflict(rs, rv, b, t));
        }
        let p = LevelOut::new(s.z, v.z, target, self.rate, self.accel);
        let tl = p.t_level();
        let mut j = 0.0;
        if p.plateau {
            // The first ramp (samples before t1) is common to every target on this side.
            let side = usize::from(target >= s.z);
            let first = *pre[side].get_or_insert_with(|| self.common_first_los(side == 1, q));
            if first < p.t1 && first <= t {
                return false;
            }
            // The constant-rate phase [t1, t2] is a straight line: conflict detection on it.
            let o = self.state(&p, p.t1);
            let s0 = o.s.linear(o.v, -p.t1);
            let (rs, rv) = (s0 - intr.s, o.v - intr.v);
            let (lo, hi) = (b.max(p.t1), t.min(p.t2));
            if lo < hi && det.conflict(rs, rv, lo, hi) {
                return false;
            }
            if let Some(r) = rec {
                let hi_r = b.min(p.t2);
                if p.t1 < hi_r && r.conflict(rs, rv, p.t1, hi_r) {
                    return false;
                }
            }
            j = p.t2.ceil();
        }
        while j < tl && j <= t {
            if self.sample_hits(&p, j, q) {
                return false;
            }
            j += 1.0;
        }
        if tl > t {
            return true;
        }
        let o = self.state(&p, tl);
        let s0 = o.s.linear(o.v, -tl);
        let (rs, rv) = ((s0 - intr.s), (o.v - intr.v));
        if let Some(r) = rec {
            if tl <= b && r.conflict(rs, rv, tl, b) {
                return false;
            }
        }
        let lo = b.max(tl);
        lo > t || !det.conflict(rs, rv, lo, t)
    }
}

impl Altitude {
    /// Altitude change beyond which the level-off cannot start before `t` (m): such targets
    /// share the trajectory over [0, t] with the unbounded climb (or descent).
    fn reach(&self, t: f64) -> f64 {
        self.rate * t + self.rate * self.rate / self.accel.max(1e-9) + self.own.v.z.abs() * t + self.step
    }

    /// True as soon as a target is free (`want` = true) or not free (`want` = false).
    fn scan_until(&self, q: &Query, want: bool) -> bool {
        let z0 = self.own.s.z;
        let reach = self.reach(q.t);
        let lo_far = self.min;
        let hi_far = self.target(self.maxk);
        let mut pre: [Option<f64>; 2] = [None, None];
        if (z0 - lo_far) > reach && self.free_with(lo_far, q, &mut pre) == want {
            return true;
        }
        if (hi_far - z0) > reach && self.free_with(hi_far, q, &mut pre) == want {
            return true;
        }
        // The targets within reach ([`Altitude::far_blocks`]).
        let (below, above) = self.far_blocks(z0, reach);
        (below..above).any(|k| self.free_with(self.target(k), q, &mut pre) == want)
    }
}

impl Family for Altitude {
    fn index_range(&self) -> (i64, i64) {
        (0, self.maxk)
    }
    fn certainly_free(&self, q: &Query) -> bool {
        // The maneuver keeps the horizontal path, so no horizontal loss means no loss at all.
        let (s, v) = self.own.relative_to(q.intr);
        q.rec.is_none() && !q.det.horizontal_loss_possible(s, v, q.t)
    }
    fn any_free(&self, q: &Query) -> bool {
        self.scan_until(q, true)
    }
    fn all_free(&self, q: &Query) -> bool {
        !self.scan_until(q, false)
    }
    fn none_runs(&self, q: &Query) -> Vec<(i64, i64)> {
        self.free_runs(q, false)
    }
    fn any_free_interval(&self, q: &Query) -> bool {
        // The recovery search only asks whether a non-degenerate interval exists: stop at the
        // first run that makes one (same targets, same order, same answer as the full runs).
        !super::none_set(self, &self.free_runs(q, true)).is_empty()
    }
    fn to_real(&self, lo: i64, hi: i64) -> Vec<(f64, f64)> {
        let a = self.target(lo);
        let b = self.target(hi).min(self.max);
        if a < b { vec![(a, b)] } else { Vec::new() }
    }
    fn domain(&self) -> (f64, f64) {
        (self.min, self.max)
    }
    fn own_val(&self) -> f64 {
        self.own.s.z
    }
    fn circular(&self) -> bool {
        false
    }
    fn recovery_enabled(&self, cfg: &Config) -> bool {
        cfg.recovery_alt
    }
}

impl Altitude {
    /// Conflict-free target runs in ascending order. With `first_interval`, returns the first
    /// (partial) run as soon as it spans a non-degenerate altitude interval ([`Family::to_real`]
    /// non-empty), the only fact [`Family::any_free_interval`] needs; the interval only grows as
    /// the run extends, so the answer equals that of the full runs.
    ///
    /// Targets beyond [`Altitude::reach`] below (above) the ownship all take the answer of the
    /// lowest (lowest such) target, so those two blocks are handled whole: only the targets
    /// within reach are visited one by one.
    fn free_runs(&self, q: &Query, first_interval: bool) -> Vec<(i64, i64)> {
        let z0 = self.own.s.z;
        let reach = self.reach(q.t);
        let (below, above) = self.far_blocks(z0, reach);
        let mut pre: [Option<f64>; 2] = [None, None];
        let mut runs = RunBuilder { first_interval, start: None, runs: Vec::new() };
        for (lo, hi, far) in [(0, below - 1, true), (below, above - 1, false), (above, self.maxk, true)] {
            if lo > hi {
                continue;
            }
            if far {
                let ok = self.free_with(self.target(lo), q, &mut pre);
                if runs.block(self, lo, hi, ok) {
                    return runs.runs;
                }
                continue;
            }
            for k in lo..=hi {
                let ok = self.free_with(self.target(k), q, &mut pre);
                if runs.block(self, k, k, ok) {
                    return runs.runs;
                }
            }
        }
        runs.finish(self.maxk)
    }

    /// The two blocks of targets farther than `reach` from `z0`: targets `0..below` lie below
    /// it, targets `above..=maxk` above it (the test of every target, |target − z0| > reach, is
    /// monotone along the ascending targets on each side, so the boundaries are found from an
    /// estimate by local search).
    fn far_blocks(&self, z0: f64, reach: f64) -> (i64, i64) {
        let far = |k: i64| (self.target(k) - z0).abs() > reach;
        let is_below = |k: i64| far(k) && self.target(k) <= z0;
        let is_above = |k: i64| far(k) && self.target(k) > z0;
        let n = self.maxk + 1;
        let guess = |z: f64| (((z - self.min) / self.step).floor() as i64).clamp(0, n);
        let mut below = guess(z0 - reach);
        while below > 0 && !is_below(below - 1) {
            below -= 1;
        }
        while below < n && is_below(below) {
            below += 1;
        }
        let mut above = guess(z0 + reach).max(below);
        while above > below && is_above(above - 1) {
            above -= 1;
        }
        while above < n && !is_above(above) {
            above += 1;
        }
        (below, above)
    }
}

/// Accumulates conflict-free runs from blocks of consecutive targets with one answer.
struct RunBuilder {
    first_interval: bool,
    start: Option<i64>,
    runs: Vec<(i64, i64)>,
}

impl RunBuilder {
    /// Targets `lo..=hi` all have answer `ok`. Returns true when `first_interval` is met (the
    /// runs then hold that first partial run, ending at the first target that makes it).
    fn block(&mut self, f: &Altitude, lo: i64, hi: i64, ok: bool) -> bool {
        if !ok {
            if let Some(d) = self.start.take() {
                self.runs.push((d, lo - 1));
            }
            return false;
        }
        let d = *self.start.get_or_insert(lo);
        // The run's interval only grows with its end, so test the block's last target first.
        if self.first_interval && d < hi && !f.to_real(d, hi).is_empty() {
            let k = (lo.max(d + 1)..=hi).find(|&k| !f.to_real(d, k).is_empty()).unwrap_or(hi);
            self.runs = vec![(d, k)];
            return true;
        }
        false
    }

    fn finish(mut self, maxk: i64) -> Vec<(i64, i64)> {
        if let Some(d) = self.start {
            self.runs.push((d, maxk));
        }
        self.runs
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The runs target by target (every far target visited; the far answer taken once per side).
    fn runs_target_by_target(f: &Altitude, q: &Query) -> Vec<(i64, i64)> {
        let z0 = f.own.s.z;
        let reach = f.reach(q.t);
        let mut far: [Option<bool>; 2] = [None, None];
        let mut pre: [Option<f64>; 2] = [None, None];
        let (mut runs, mut start) = (Vec::new(), None);
        for k in 0..=f.maxk {
            let target = f.min + k as f64 * f.step;
            let ok = if (target - z0).abs() > reach {
                *far[usize::from(target > z0)].get_or_insert_with(|| f.free_with(target, q, &mut pre))
            } else {
                f.free_with(target, q, &mut pre)
            };
            if ok {
                start.get_or_insert(k);
            } else if let Some(d) = start.take() {
                runs.push((d, k - 1));
            }
        }
        if let Some(d) = start {
            runs.push((d, f.maxk));
        }
        runs
    }

    /// Block-wise runs equal the target-by-target runs, and the early-exit answers agree with
    /// them, for random ownship altitudes (near the floor and ceiling too) and intruders.
    #[test]
    fn block_runs_equal_target_by_target_runs() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(13);
        let (cfg, det, rec) = crate::daa::bands::noncoop_recovery_setup();
        let mut partial = 0;
        for case in 0..300 {
            let z0 = match case % 3 {
                0 => rng.random_range(0.0..200.0),
                1 => rng.random_range(14_000.0..15_300.0),
                _ => rng.random_range(200.0..3000.0),
            };
            let vz = if rng.random::<bool>() { 0.0 } else { rng.random_range(-8.0..8.0) };
            let own = TrafficState { s: Vect3::new(0.0, 0.0, z0), v: Vect3::new(60.0, 0.0, vz) };
            let intr = TrafficState {
                s: Vect3::new(
                    rng.random_range(1000.0..8000.0),
                    rng.random_range(-800.0..800.0),
                    z0 + rng.random_range(-300.0..300.0),
                ),
                v: Vect3::new(-60.0, 0.0, rng.random_range(-3.0..3.0)),
            };
            let f = Altitude::new(&cfg, &own);
            for (rec, b) in
                [(None, 0.0), (Some(&rec), rng.random_range(0.0..cfg.lookahead_time)), (Some(&rec), cfg.lookahead_time)]
            {
                let q = Query { det: &det, rec, b, t: cfg.lookahead_time, intr: &intr };
                let want = runs_target_by_target(&f, &q);
                assert_eq!(f.free_runs(&q, false), want, "case {case}");
                let interval = !super::super::none_set(&f, &want).is_empty();
                assert_eq!(f.any_free_interval(&q), interval, "case {case}");
                assert_eq!(f.any_free(&q), !want.is_empty(), "case {case}");
                assert_eq!(f.all_free(&q), want == [(0, f.maxk)], "case {case}");
                partial += usize::from(!want.is_empty() && want != [(0, f.maxk)]);
            }
        }
        assert!(partial > 100, "{partial} queries with partial runs");
    }

    #[test]
    fn level_out_reaches_target_level() {
        for (v0, target) in
            [(0.0, 300.0), (2.0, 300.0), (-3.0, 300.0), (0.0, -200.0), (1.0, 5.0), (7.0, 3.0), (-7.0, -3.0)]
        {
            let p = LevelOut::new(0.0, v0, target, 2.54, 2.4516625);
            let (z, vz) = p.at(p.t_level() + 1.0);
            assert!((z - target).abs() < 1e-9, "v0 {v0} target {target}: z {z}");
            assert_eq!(vz, 0.0);
            let (z0, v00) = p.at(0.0);
            assert_eq!((z0, v00), (0.0, v0));
        }
    }
}
