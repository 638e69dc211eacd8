//! Horizontal (ground) speed bands (avoidance.md §6.3): accelerate at horizontal_accel to
//! gs ± k·step (τ = step/accel), then constant; values clipped to [min_hs, max_hs].

use super::Family;
use super::core::{Kinematic, Query, monotone_all_free, monotone_any_free, monotone_runs, speed_interval, speed_steps};
use crate::daa::config::Config;
use crate::daa::state::TrafficState;
use crate::daa::vect::Vect3;

/// The ground-speed family for one ownship state.
#[derive(Debug, Clone)]
pub struct HorizontalSpeed {
    own: TrafficState,
    gs: f64,
    accel: f64,
    step: f64,
    min: f64,
    max: f64,
}

impl HorizontalSpeed {
    /// Builds the family from the configuration.
    pub fn new(cfg: &Config, own: &TrafficState) -> Self {
        Self {
            own: *own,
            gs: own.v.gs(),
            accel: cfg.horizontal_accel,
            step: cfg.step_hs,
            min: cfg.min_hs,
            max: cfg.max_hs,
        }
    }

    fn with_gs(&self, gs: f64) -> Vect3 {
        let v = self.own.v;
        if self.gs > 0.0 { Vect3::new(v.x * gs / self.gs, v.y * gs / self.gs, v.z) } else { Vect3::new(0.0, gs, v.z) }
    }
}

impl Kinematic for HorizontalSpeed {
    fn tstep(&self) -> f64 {
        if self.accel > 0.0 { self.step / self.accel } else { 0.0 }
    }
    fn max_steps(&self, up: bool) -> i64 {
        speed_steps(if up { self.max - self.gs } else { self.gs - self.min }, self.step)
    }
    fn trajectory(&self, t: f64, up: bool) -> TrafficState {
        let a = if up { self.accel } else { -self.accel };
        let d = self.gs * t + 0.5 * a * t * t;
        let (ux, uy) = if self.gs > 0.0 { (self.own.v.x / self.gs, self.own.v.y / self.gs) } else { (0.0, 1.0) };
        let s = self.own.s;
        TrafficState {
            s: Vect3::new(s.x + ux * d, s.y + uy * d, s.z + self.own.v.z * t),
            v: self.with_gs(self.gs + a * t),
        }
    }
    fn instantaneous(&self, k: i64, up: bool) -> TrafficState {
        let dk = if up { k as f64 } else { -(k as f64) };
        TrafficState { s: self.own.s, v: self.with_gs(self.gs + dk * self.step) }
    }
}

impl Family for HorizontalSpeed {
    fn index_range(&self) -> (i64, i64) {
        (-self.max_steps(false), self.max_steps(true))
    }
    fn none_runs(&self, q: &Query) -> Vec<(i64, i64)> {
        monotone_runs(self, q)
    }
    fn certainly_free(&self, q: &Query) -> bool {
        // The maneuver keeps the vertical path, so no vertical loss means no loss at all.
        let (s, v) = self.own.relative_to(q.intr);
        q.rec.is_none() && !q.det.vertical_loss_possible(s, v, q.t)
    }
    fn any_free(&self, q: &Query) -> bool {
        monotone_any_free(self, q)
    }
    fn all_free(&self, q: &Query) -> bool {
        monotone_all_free(self, q)
    }
    fn to_real(&self, lo: i64, hi: i64) -> Vec<(f64, f64)> {
        speed_interval(self.gs, self.step, lo, hi, self.domain())
    }
    fn domain(&self) -> (f64, f64) {
        (self.min, self.max)
    }
    fn own_val(&self) -> f64 {
        self.gs
    }
    fn circular(&self) -> bool {
        false
    }
    fn recovery_enabled(&self, cfg: &Config) -> bool {
        cfg.recovery_hs
    }
}
