//! Vertical speed bands (avoidance.md §6.3): accelerate at vertical_accel to vs ± k·step
//! (τ = step/accel), then constant; values clipped to [min_vs, max_vs].

use super::Family;
use super::core::{Kinematic, Query, monotone_all_free, monotone_any_free, monotone_runs, speed_interval, speed_steps};
use crate::daa::config::Config;
use crate::daa::state::TrafficState;
use crate::daa::vect::Vect3;

/// The vertical-speed family for one ownship state.
#[derive(Debug, Clone)]
pub struct VerticalSpeed {
    own: TrafficState,
    accel: f64,
    step: f64,
    min: f64,
    max: f64,
}

impl VerticalSpeed {
    /// Builds the family from the configuration.
    pub fn new(cfg: &Config, own: &TrafficState) -> Self {
        Self { own: *own, accel: cfg.vertical_accel, step: cfg.step_vs, min: cfg.min_vs, max: cfg.max_vs }
    }
}

impl Kinematic for VerticalSpeed {
    fn tstep(&self) -> f64 {
        if self.accel > 0.0 { self.step / self.accel } else { 0.0 }
    }
    fn max_steps(&self, up: bool) -> i64 {
        let vz = self.own.v.z;
        speed_steps(if up { self.max - vz } else { vz - self.min }, self.step)
    }
    fn trajectory(&self, t: f64, up: bool) -> TrafficState {
        let a = if up { self.accel } else { -self.accel };
        let (s, v) = (self.own.s, self.own.v);
        TrafficState {
            s: Vect3::new(s.x + v.x * t, s.y + v.y * t, s.z + v.z * t + 0.5 * a * t * t),
            v: Vect3::new(v.x, v.y, v.z + a * t),
        }
    }
    fn instantaneous(&self, k: i64, up: bool) -> TrafficState {
        let dk = if up { k as f64 } else { -(k as f64) };
        let v = self.own.v;
        TrafficState { s: self.own.s, v: Vect3::new(v.x, v.y, v.z + dk * self.step) }
    }
}

impl Family for VerticalSpeed {
    fn index_range(&self) -> (i64, i64) {
        (-self.max_steps(false), self.max_steps(true))
    }
    fn none_runs(&self, q: &Query) -> Vec<(i64, i64)> {
        monotone_runs(self, q)
    }
    fn certainly_free(&self, q: &Query) -> bool {
        // The maneuver keeps the horizontal path, so no horizontal loss means no loss at all.
        let (s, v) = self.own.relative_to(q.intr);
        q.rec.is_none() && !q.det.horizontal_loss_possible(s, v, q.t)
    }
    fn any_free(&self, q: &Query) -> bool {
        monotone_any_free(self, q)
    }
    fn all_free(&self, q: &Query) -> bool {
        monotone_all_free(self, q)
    }
    fn to_real(&self, lo: i64, hi: i64) -> Vec<(f64, f64)> {
        speed_interval(self.own.v.z, self.step, lo, hi, self.domain())
    }
    fn domain(&self) -> (f64, f64) {
        (self.min, self.max)
    }
    fn own_val(&self) -> f64 {
        self.own.v.z
    }
    fn circular(&self) -> bool {
        false
    }
    fn recovery_enabled(&self, cfg: &Config) -> bool {
        cfg.recovery_vs
    }
}
