//! All per-run outcome fields in one tracker: CommonMetrics (§5.1), well clear (§5.2) and the
//! alert / maneuver fields (§5.3), stepped once per 10 Hz step.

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

/// Steps the three trackers together.
#[derive(Debug, Clone)]
pub struct RunTracker {
    common: CommonMetricsTracker,
    well_clear: WellClearTracker,
    alerts: AlertTracker,
}

impl RunTracker {
    /// A tracker with these well-clear thresholds.
    pub fn new(thresholds: WellClearThresholds) -> Self {
        RunTracker {
            common: CommonMetricsTracker::new(),
            well_clear: WellClearTracker::new(thresholds),
            alerts: AlertTracker::new(),
        }
    }

    /// One 10 Hz step: both true states and the ownship AvoidFlag / ManeuverFlag the dynamics
    /// see at this step.
    pub fn step(&mut self, own: &TrackSample, int: &TrackSample, avoid: bool, maneuver: bool) {
        self.common.step(own, int);
        self.well_clear.step(own, int);
        self.alerts.step(own.t_s, avoid, maneuver);
    }

    /// The outcome so far.
    pub fn finish(&self) -> RunOutcome {
        RunOutcome { common: self.common.finish(), well_clear: self.well_clear.finish(), alerts: self.alerts.finish() }
    }
}
