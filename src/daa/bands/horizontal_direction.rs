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
        q.rec.is_none() && !q.det.vertical_loss_possible(s, v, q.t)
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
