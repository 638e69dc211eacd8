//! Horizontal direction bands (avoidance.md §6.3): coordinated turn at ω (turn_rate, or
//! g·tanφ/gs from bank_angle) for k·τ seconds (τ = step/ω), then straight; ±180° in 1° steps.

use super::Family;
use super::core::{Kinematic, Query, monotone_all_free, monotone_any_free, monotone_any_pair, monotone_runs};
use crate::daa::config::Config;
use crate::daa::si;
use crate::daa::state::TrafficState;
use crate::daa::vect::Vect3;
use std::f64::consts::TAU;

/// The direction family for one ownship state.
#[derive(Debug, Clone)]
pub struct HorizontalDirection {
    own: TrafficState,
    omega: f64,
    step: f64,
    max_left: i64,
    max_right: i64,
    trk: f64,
    /// Turn states at j·τ, j = 0…max, for the left and right side.
    cache: [Vec<TrafficState>; 2],
}

impl HorizontalDirection {
    /// Builds the family from the configuration (turn rate, bank angle, step, left/right range).
    pub fn new(cfg: &Config, own: &TrafficState) -> Self {
        let gs = own.v.gs();
        let omega = if cfg.turn_rate > 0.0 {
            cfg.turn_rate
        } else if cfg.bank_angle > 0.0 && gs > 0.0 {
            si::G * cfg.bank_angle.tan() / gs
        } else {
            0.0
        };
        let steps = |range: f64| ((range / cfg.step_hdir).ceil() as i64).max(0);
        let trk = own.v.trk().rem_euclid(TAU);
        let mut f = Self {
            own: *own,
            omega,
            step: cfg.step_hdir,
            max_left: steps(cfg.left_hdir),
            max_right: steps(cfg.right_hdir),
            trk,
            cache: [Vec::new(), Vec::new()],
        };
        if f.omega > 0.0 {
            let ts = f.tstep();
            TURN_TRIG.with_borrow_mut(|table| {
                let key = (f.omega.to_bits(), ts.to_bits(), f.max_left, f.max_right);
                if table.as_ref().is_none_or(|t| t.key != key) {
                    *table = Some(TurnTrig::new(key, f.omega, ts));
                }
                if let Some(t) = table.as_ref() {
                    f.cache = [false, true].map(|right| {
                        let sc = &t.sin_cos[usize::from(right)];
                        sc.iter().enumerate().map(|(j, &(sn, cs))| f.turn_state(j as f64 * ts, right, sn, cs)).collect()
                    });
                }
            });
        }
        f
    }
}

/// sin/cos of the turn angle ω·(j·τ) of every index step, per side: with a turn rate the
/// angles depend only on (ω, τ, range), so a thread computes them once per configuration
/// instead of once per evaluation (the values are those `sin_cos` gives for the same
/// arguments, so the states are bit-identical).
struct TurnTrig {
    key: (u64, u64, i64, i64),
    /// [left, right]: (sin, cos) of (±ω)·(j·τ), j = 0…max.
    sin_cos: [Vec<(f64, f64)>; 2],
}

impl TurnTrig {
    fn new(key: (u64, u64, i64, i64), omega: f64, ts: f64) -> Self {
        let side = |w: f64, max: i64| (0..=max).map(|j| (w * (j as f64 * ts)).sin_cos()).collect();
        Self { key, sin_cos: [side(-omega, key.2), side(omega, key.3)] }
    }
}

thread_local! {
    static TURN_TRIG: std::cell::RefCell<Option<TurnTrig>> = const { std::cell::RefCell::new(None) };
}

/// Turns velocity `v` by `a` rad clockwise (compass sense) in the horizontal plane.
fn rotate(v: Vect3, a: f64) -> Vect3 {
    let (sn, cs) = a.sin_cos();
    Vect3::new(v.x * cs + v.y * sn, -v.x * sn + v.y * cs, v.z)
}

impl HorizontalDirection {
    /// Any turn keeps the ownship within gs·t of its start, so it stays farther than the
    /// detector's horizontal reach from the intruder when
    /// min over t ∈ [0, T] of f(t) = |s_own − s_int(t)| − gs·t exceeds it.
    ///
    /// f is convex, so a golden-section search keeps a minimiser in its bracket [a, b]; f is
    /// Lipschitz with L = |v_int| + gs, so min f ≥ f(m) − L·(b − a)/2 at the midpoint m. The
    /// test uses that lower bound (with a relative margin for rounding): a sound filter.
    fn out_of_reach(&self, q: &Query) -> bool {
        const INV_PHI: f64 = 0.618_033_988_749_894_9;
        let gs = self.own.v.gs();
        let vi = q.intr.v.h();
        let reach = q.det.horizontal_reach(gs + vi.norm());
        let d0 = (self.own.s - q.intr.s).h();
        let f = |t: f64| d0.linear(vi, -t).norm() - gs * t;
        let (mut a, mut b) = (0.0, q.t);
        let (mut x1, mut x2) = (b - INV_PHI * (b - a), a + INV_PHI * (b - a));
        let (mut f1, mut f2) = (f(x1), f(x2));
        for _ in 0..24 {
            if f1 <= f2 {
                (b, x2, f2) = (x2, x1, f1);
                x1 = b - INV_PHI * (b - a);
                f1 = f(x1);
            } else {
                (a, x1, f1) = (x1, x2, f2);
                x2 = a + INV_PHI * (b - a);
                f2 = f(x2);
            }
        }
        let lipschitz = vi.norm() + gs;
        let fmin = f(0.5 * (a + b)) - lipschitz * 0.5 * (b - a);
        fmin > reach * (1.0 + 1e-9) + 1e-6
    }
}

impl HorizontalDirection {
    /// State after turning for `t` s towards `right`, given (sin, cos) of the turn angle ±ω·t
    /// (the velocity is rotated by the same angle).
    fn turn_state(&self, t: f64, right: bool, sn: f64, cs: f64) -> TrafficState {
        let w = if right { self.omega } else { -self.omega };
        let (s, v) = (self.own.s, self.own.v);
        let pos =
            Vect3::new(s.x + (v.x * sn + v.y * (1.0 - cs)) / w, s.y + (v.y * sn - v.x * (1.0 - cs)) / w, s.z + v.z * t);
        TrafficState { s: pos, v: Vect3::new(v.x * cs + v.y * sn, -v.x * sn + v.y * cs, v.z) }
    }
}

impl Kinematic for HorizontalDirection {
    fn tstep(&self) -> f64 {
        if self.omega > 0.0 { self.step / self.omega } else { 0.0 }
    }
    fn max_steps(&self, right: bool) -> i64 {
        if right { self.max_right } else { self.max_left }
    }
    fn trajectory(&self, t: f64, right: bool) -> TrafficState {
        let w = if right { self.omega } else { -self.omega };
        let (sn, cs) = (w * t).sin_cos();
        self.turn_state(t, right, sn, cs)
    }
    fn step_state(&self, j: i64, right: bool) -> TrafficState {
        match self.cache[usize::from(right)].get(j as usize) {
            Some(s) => *s,
            None => self.trajectory(j as f64 * self.tstep(), right),
        }
    }
    fn instantaneous(&self, k: i64, right: bool) -> TrafficState {
        let a = if right { k as f64 * self.step } else { -(k as f64) * self.step };
        TrafficState { s: self.own.s, v: rotate(self.own.v, a) }
    }
}

impl Family for HorizontalDirection {
    fn index_range(&self) -> (i64, i64) {
        (-self.max_left, self.max_right)
    }
    fn none_runs(&self, q: &Query) -> Vec<(i64, i64)> {
        monotone_runs(self, q)
    }
    fn certainly_free(&self, q: &Query) -> bool {
        // The maneuver keeps the vertical path, so no vertical loss means no loss at all.
        let (s, v) = self.own.relative_to(q.intr);
        q.rec.is_none() && (!q.det.vertical_loss_possible(s, v, q.t) || self.out_of_reach(q))
    }
    fn any_free_interval(&self, q: &Query) -> bool {
        if self.max_left + self.max_right >= 2 {
            monotone_any_pair(self, q)
        } else {
            !super::none_set(self, &self.none_runs(q)).is_empty()
        }
    }
    fn any_free(&self, q: &Query) -> bool {
        monotone_any_free(self, q)
    }
    fn all_free(&self, q: &Query) -> bool {
        monotone_all_free(self, q)
    }
    fn runs_unless_all_free(&self, q: &Query) -> Option<Vec<(i64, i64)>> {
        // All free ⟺ both sides are one run from index 0 to their end (index 0 is the same
        // state on both sides), i.e. the merged runs are the whole range: one search, not two.
        let runs = monotone_runs(self, q);
        (runs != [(-self.max_left, self.max_right)]).then_some(runs)
    }
    fn to_real(&self, lo: i64, hi: i64) -> Vec<(f64, f64)> {
        let a = self.trk + lo as f64 * self.step;
        let b = self.trk + hi as f64 * self.step;
        if b - a >= TAU {
            return vec![(0.0, TAU)];
        }
        // Ends inside [0, 2π] are kept as computed (the current track stays exact).
        if a < 0.0 {
            if b <= 0.0 { vec![(a + TAU, b + TAU)] } else { vec![(0.0, b), (a + TAU, TAU)] }
        } else if b > TAU {
            if a >= TAU { vec![(a - TAU, b - TAU)] } else { vec![(0.0, b - TAU), (a, TAU)] }
        } else {
            vec![(a, b)]
        }
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, TAU)
    }
    fn own_val(&self) -> f64 {
        self.trk
    }
    fn circular(&self) -> bool {
        true
    }
    fn recovery_enabled(&self, cfg: &Config) -> bool {
        cfg.recovery_hdir
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::daa::bands::Query;
    use rand::{Rng, SeedableRng};

    /// The out-of-reach filter is sound (it never passes a geometry whose sampled minimum of
    /// f is within reach) and useful (it passes every geometry whose minimum clears the reach
    /// by 0.1 %).
    #[test]
    fn out_of_reach_is_sound_and_tight() {
        let (cfg, det, _) = super::super::noncoop_recovery_setup();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let (mut passed, mut clear) = (0, 0);
        for _ in 0..3000 {
            let mut v = || {
                let (gs, trk): (f64, f64) = (rng.random_range(0.0..120.0), rng.random_range(0.0..TAU));
                Vect3::new(gs * trk.sin(), gs * trk.cos(), 0.0)
            };
            let own = TrafficState { s: Vect3::new(0.0, 0.0, 1000.0), v: v() };
            let vi = v();
            let d = rng.random_range(0.0..40_000.0);
            let a: f64 = rng.random_range(0.0..TAU);
            let intr = TrafficState { s: Vect3::new(d * a.sin(), d * a.cos(), 1000.0), v: vi };
            let f = HorizontalDirection::new(&cfg, &own);
            let t = rng.random_range(1.0..200.0);
            let q = Query { det: &det, rec: None, b: 0.0, t, intr: &intr };
            let (gs, reach) = (own.v.gs(), det.horizontal_reach(own.v.gs() + vi.h().norm()));
            let d0 = (own.s - intr.s).h();
            let sampled = (0..=20_000)
                .map(|k| {
                    let tk = t * k as f64 / 20_000.0;
                    d0.linear(vi.h(), -tk).norm() - gs * tk
                })
                .fold(f64::INFINITY, f64::min);
            let out = f.out_of_reach(&q);
            assert!(!out || sampled > reach, "passed with sampled min {sampled} ≤ reach {reach}");
            if sampled > reach * 1.001 {
                clear += 1;
                assert!(out, "missed: sampled min {sampled}, reach {reach}, T {t}");
            }
            passed += usize::from(out);
        }
        assert!(clear > 300 && passed >= clear, "{passed} passed, {clear} clear");
    }
}
