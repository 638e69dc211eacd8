//! All per-run outcome fields in one tracker: CommonMetrics (§5.1), well clear (§5.2) and the
//! alert / maneuver fields (§5.3), stepped once per 10 Hz step.
//!
//! The separation part ([`SeparationTracker`]: CommonMetrics and well clear) depends on the two
//! true tracks only, the alert part on the flags only, so they can be stepped separately: a run
//! that equals a recorded track up to some step can start its separation part from a snapshot
//! of that track's tracker and step only the flags until then (bit-identical: same arithmetic
//! on the same samples).

use super::common::{CommonMetrics, CommonMetricsTracker, TrackSample};
use super::events::{AlertOutcome, AlertTracker};
use super::well_clear::{WellClearOutcome, WellClearThresholds, WellClearTracker};

/// The outcome of one run (nominal or mitigated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOutcome {
    /// Separation metrics and NMAC.
    pub common: CommonMetrics,
    /// Well-clear metric.
    pub well_clear: WellClearOutcome,
    /// Ownship alert and maneuver fields.
    pub alerts: AlertOutcome,
}

/// CommonMetrics (§5.1) and well clear (§5.2) stepped together: the part of a run's outcome
/// that depends only on the two true tracks (positions ft, state-rate velocities ft/s).
#[derive(Debug, Clone)]
pub struct SeparationTracker {
    common: CommonMetricsTracker,
    well_clear: WellClearTracker,
}

impl SeparationTracker {
    /// A tracker before the first step, with these well-clear thresholds.
    pub fn new(thresholds: WellClearThresholds) -> Self {
        SeparationTracker { common: CommonMetricsTracker::new(), well_clear: WellClearTracker::new(thresholds) }
    }

    /// One 10 Hz step with both true states at the same time `own.t_s`.
    #[inline]
    pub fn step(&mut self, own: &TrackSample, int: &TrackSample) {
        self.common.step(own, int);
        self.well_clear.step(own, int);
    }

    /// CommonMetrics so far.
    pub fn common(&self) -> CommonMetrics {
        self.common.finish()
    }

    /// Well-clear outcome so far.
    pub fn well_clear(&self) -> WellClearOutcome {
        self.well_clear.finish()
    }
}

/// Steps the three trackers together.
#[derive(Debug, Clone)]
pub struct RunTracker {
    separation: SeparationTracker,
    alerts: AlertTracker,
}

impl RunTracker {
    /// A tracker with these well-clear thresholds.
    pub fn new(thresholds: WellClearThresholds) -> Self {
        RunTracker { separation: SeparationTracker::new(thresholds), alerts: AlertTracker::new() }
    }

    /// One 10 Hz step: both true states and the ownship AvoidFlag / ManeuverFlag the dynamics
    /// see at this step.
    #[inline]
    pub fn step(&mut self, own: &TrackSample, int: &TrackSample, avoid: bool, maneuver: bool) {
        self.separation.step(own, int);
        self.alerts.step(own.t_s, avoid, maneuver);
    }

    /// The alert / maneuver half of [`RunTracker::step`] alone (the separation part is then
    /// supplied by [`RunTracker::set_separation`] for the same steps).
    #[inline]
    pub fn step_flags(&mut self, t_s: f64, avoid: bool, maneuver: bool) {
        self.alerts.step(t_s, avoid, maneuver);
    }

    /// The separation part so far.
    pub fn separation(&self) -> &SeparationTracker {
        &self.separation
    }

    /// Replaces the separation part, e.g. by a snapshot of a track that equals this run's over
    /// the steps seen so far.
    pub fn set_separation(&mut self, separation: SeparationTracker) {
        self.separation = separation;
    }

    /// The outcome so far.
    pub fn finish(&self) -> RunOutcome {
        RunOutcome {
            common: self.separation.common(),
            well_clear: self.separation.well_clear(),
            alerts: self.alerts.finish(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t_s: f64, n_ft: f64, vn_ftps: f64) -> TrackSample {
        TrackSample { t_s, n_ft, h_ft: 1000.0, vn_ftps, ..Default::default() }
    }

    /// Flags stepped alone + the separation snapshot of the same samples = stepping both.
    #[test]
    fn split_stepping_equals_joint_stepping() {
        let own: Vec<TrackSample> = (0..50).map(|k| at(f64::from(k) * 0.1, f64::from(k) * 20.0, 200.0)).collect();
        let int: Vec<TrackSample> =
            (0..50).map(|k| at(f64::from(k) * 0.1, 6000.0 - f64::from(k) * 20.0, -200.0)).collect();
        let avoid = |k: usize| (10..20).contains(&k) || k > 30;
        let mut joint = RunTracker::new(WellClearThresholds::DEFAULT);
        let mut split = RunTracker::new(WellClearThresholds::DEFAULT);
        let mut sep = SeparationTracker::new(WellClearThresholds::DEFAULT);
        for k in 0..50 {
            joint.step(&own[k], &int[k], avoid(k), k > 40);
            if k < 25 {
                sep.step(&own[k], &int[k]);
                split.step_flags(own[k].t_s, avoid(k), k > 40);
            } else {
                if k == 25 {
                    split.set_separation(sep.clone());
                }
                split.step(&own[k], &int[k], avoid(k), k > 40);
            }
        }
        assert_eq!(split.finish(), joint.finish());
        assert!(joint.finish().well_clear.t_wcv_s.is_some());
    }
}
