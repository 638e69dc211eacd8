//! What a run reports: one [`StepRecord`] per 10 Hz step, handed to a [`StepSink`] in order.
//! Outcome metrics are computed downstream from these records (the sweep's reducer).

use crate::dynamics::{AircraftState, StateRates};

use super::track::NominalTrack;

/// One observer's facts at a step (the interval ending at this step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObserverStep {
    /// The target was in the field of view of a searching seat.
    pub in_view: bool,
    /// The target was within RLIM.
    pub inside_rlim: bool,
    /// An acquisition (first or re-acquisition) happened in this interval.
    pub acquired_now: bool,
    /// The target is tracked after this interval.
    pub tracking: bool,
    /// Slant range at the interval midpoint, ft.
    pub range_ft: f64,
    /// Bearing of the target in the observer's body frame, deg (right positive).
    pub bearing_deg: f64,
    /// Elevation of the target in the observer's body frame, deg (up positive).
    pub elevation_deg: f64,
}

/// One aircraft at one 10 Hz step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AircraftStep {
    /// True state y(n).
    pub state: AircraftState,
    /// State rates f(y(n−1)) (velocity = backward difference; at n = 0 the rates at the IC).
    pub rates: StateRates,
    /// AvoidFlag the dynamics see (filtered level > 0, delayed 1 s).
    pub avoid_flag: bool,
    /// ManeuverFlag the dynamics see (delayed 1 s).
    pub maneuver_flag: bool,
    /// The visual observer of the other aircraft, when configured.
    pub observer: Option<ObserverStep>,
}

/// One 10 Hz step of the run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepRecord {
    /// Step index n.
    pub n: usize,
    /// t = n·0.1 s.
    pub t_s: f64,
    /// [ownship, intruder].
    pub aircraft: [AircraftStep; 2],
}

/// A step of a run on a nominal track whose states are still the track's (no pilot command
/// flown yet): only the flags and the observer facts are the run's own; states and rates are
/// `track.step_states(n)`.
#[derive(Debug, Clone, Copy)]
pub struct TrackStep {
    /// Step index n.
    pub n: usize,
    /// t = n·0.1 s.
    pub t_s: f64,
    /// AvoidFlag the dynamics see, [ownship, intruder].
    pub avoid_flag: [bool; 2],
    /// ManeuverFlag the dynamics see, [ownship, intruder].
    pub maneuver_flag: [bool; 2],
    /// The visual observers, [ownship, intruder].
    pub observer: [Option<ObserverStep>; 2],
}

impl TrackStep {
    /// The full record of this step (states and rates from `track`).
    pub fn record(&self, track: &NominalTrack) -> StepRecord {
        let s = track.step_states(self.n);
        let a = |i: usize| AircraftStep {
            state: s[i].state,
            rates: s[i].rates,
            avoid_flag: self.avoid_flag[i],
            maneuver_flag: self.maneuver_flag[i],
            observer: self.observer[i],
        };
        StepRecord { n: self.n, t_s: self.t_s, aircraft: [a(0), a(1)] }
    }
}

/// The consumer of a run's 10 Hz steps, in order n = 0, 1, …. Every `FnMut(&StepRecord)` is
/// one. A run on a nominal track reports the steps whose states are the track's through
/// [`StepSink::track_step`] (always a prefix of the run), the rest through
/// [`StepSink::step`]; the default `track_step` builds the full record, so every sink sees
/// the same records as from a run flown from scratch.
pub trait StepSink {
    /// One step with everything.
    fn step(&mut self, r: &StepRecord);

    /// One step of a run on `track` whose states and rates are the track's step `s.n`.
    fn track_step(&mut self, track: &NominalTrack, s: &TrackStep) {
        self.step(&s.record(track));
    }
}

impl<F: FnMut(&StepRecord)> StepSink for F {
    fn step(&mut self, r: &StepRecord) {
        self(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{RunMode, SimConfig, run};
    use std::sync::Arc;

    /// A track step's record carries the track's states and the step's own flags and
    /// observer facts, and a closure sink receives it as a full record.
    #[test]
    fn a_track_step_is_the_full_record_of_the_track_states() {
        let cfg = SimConfig::degas_integration_test(Arc::new(crate::daa::Config::builtin_noncoop()));
        let enc = crate::sim::tests::synthetic_encounters(3, 1..=1).remove(0);
        let track = NominalTrack::fly(&cfg, &enc).expect("track");
        let mut flown = Vec::new();
        run(&cfg, &enc, RunMode::Nominal, |r: &StepRecord| flown.push(*r)).expect("run");
        let seen = ObserverStep { in_view: true, range_ft: 1234.5, ..Default::default() };
        let s = TrackStep {
            n: 25,
            t_s: 2.5,
            avoid_flag: [true, false],
            maneuver_flag: [false, true],
            observer: [Some(seen), None],
        };
        let mut got = Vec::new();
        (|r: &StepRecord| got.push(*r)).track_step(&track, &s);
        let r = got[0];
        assert_eq!((r.n, r.t_s), (25, 2.5));
        for i in 0..2 {
            assert_eq!(
                (r.aircraft[i].state, r.aircraft[i].rates),
                (flown[25].aircraft[i].state, flown[25].aircraft[i].rates)
            );
            assert_eq!(r.aircraft[i].avoid_flag, i == 0);
            assert_eq!(r.aircraft[i].maneuver_flag, i == 1);
        }
        assert_eq!(r.aircraft[0].observer, Some(seen));
        assert_eq!(r.aircraft[1].observer, None);
    }
}
