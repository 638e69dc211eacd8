//! Per-aircraft see-and-avoid outcome fields: whether and when the pilot acquired the other
//! aircraft, the geometry at first acquisition, the time spent inside RLIM and in view before it,
//! and the first maneuver. Inputs are plain per-step facts supplied by the closed loop (the
//! acquisition model itself lives elsewhere).

/// What the closed loop knows about one observer at one 10 Hz step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AcquisitionStep {
    /// Time, s.
    pub t_s: f64,
    /// The other aircraft is within the acquisition range limit RLIM.
    pub inside_rlim: bool,
    /// The other aircraft is inside the observer's field of view (and not masked).
    pub in_view: bool,
    /// An acquisition event happens at this step (first or re-acquisition).
    pub acquired_now: bool,
    /// Range to the other aircraft, ft.
    pub range_ft: f64,
    /// Bearing of the other aircraft in the observer's body frame, deg (right positive).
    pub az_deg: f64,
    /// Elevation of the other aircraft in the observer's body frame, deg (up positive).
    pub el_deg: f64,
    /// The observer is maneuvering (its ManeuverFlag as seen by the dynamics).
    pub maneuvering: bool,
}

/// Geometry at an acquisition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AcquisitionGeometry {
    /// Range, ft.
    pub range_ft: f64,
    /// Body-frame azimuth, deg.
    pub az_deg: f64,
    /// Body-frame elevation, deg.
    pub el_deg: f64,
}

/// One observer's outcome.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AcquisitionOutcome {
    /// Acquired at least once.
    pub acquired: bool,
    /// Times of all acquisition events, s.
    pub t_acquisitions_s: Vec<f64>,
    /// Geometry at the first acquisition.
    pub first_geometry: Option<AcquisitionGeometry>,
    /// Time inside RLIM before the first acquisition (whole run if never acquired), s.
    pub time_in_rlim_before_s: f64,
    /// Time inside RLIM and in view before the first acquisition, s.
    pub time_in_view_before_s: f64,
    /// First time the observer maneuvers, s.
    pub t_first_maneuver_s: Option<f64>,
}

/// Incremental tracker. The interval (t_{n−1}, t_n] counts as inside RLIM / in view when the
/// condition holds at step n; intervals up to and including the first acquisition step count as
/// "before acquisition" (the first step counts 0 s).
#[derive(Debug, Clone, Default)]
pub struct AcquisitionTracker {
    prev_t_s: Option<f64>,
    out: AcquisitionOutcome,
}

impl AcquisitionTracker {
    /// A tracker before the first step.
    pub fn new() -> Self {
        Self::default()
    }

    /// One step.
    pub fn step(&mut self, s: &AcquisitionStep) {
        let dt = self.prev_t_s.map_or(0.0, |p| s.t_s - p);
        self.prev_t_s = Some(s.t_s);
        let o = &mut self.out;
        if !o.acquired && s.inside_rlim {
            o.time_in_rlim_before_s += dt;
            if s.in_view {
                o.time_in_view_before_s += dt;
            }
        }
        if s.acquired_now {
            if !o.acquired {
                o.first_geometry =
                    Some(AcquisitionGeometry { range_ft: s.range_ft, az_deg: s.az_deg, el_deg: s.el_deg });
            }
            o.acquired = true;
            o.t_acquisitions_s.push(s.t_s);
        }
        if s.maneuvering && o.t_first_maneuver_s.is_none() {
            o.t_first_maneuver_s = Some(s.t_s);
        }
    }

    /// The outcome so far.
    pub fn finish(&self) -> AcquisitionOutcome {
        self.out.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_before_acquisition_and_geometry() {
        let mut t = AcquisitionTracker::new();
        for k in 0..10 {
            let ts = f64::from(k) * 0.5;
            t.step(&AcquisitionStep {
                t_s: ts,
                inside_rlim: k >= 2,
                in_view: k >= 4,
                acquired_now: k == 6 || k == 9,
                range_ft: 1000.0 - ts,
                az_deg: 10.0,
                el_deg: -2.0,
                maneuvering: k >= 8,
            });
        }
        let o = t.finish();
        assert!(o.acquired);
        assert_eq!(o.t_acquisitions_s, vec![3.0, 4.5]);
        assert_eq!(o.first_geometry, Some(AcquisitionGeometry { range_ft: 997.0, az_deg: 10.0, el_deg: -2.0 }));
        // Intervals ending at steps 2..=6 (the acquisition step included) are inside RLIM:
        // 5 × 0.5 s; in view at steps 4..=6: 1.5 s.
        assert_eq!((o.time_in_rlim_before_s, o.time_in_view_before_s), (2.5, 1.5));
        assert_eq!(o.t_first_maneuver_s, Some(4.0));
    }
}
