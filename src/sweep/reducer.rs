//! One run's 10 Hz records reduced to its outcome ([`Reducer`]: [`RunTracker`] for the
//! ownship flags and separation, one [`AcquisitionTracker`] per observer), and the nominal
//! run of an encounter with the separation snapshots that let runs on its track skip the
//! separation part until they leave it (≈ 28 % of a study's instructions).

use crate::metrics::{
    AcquisitionStep, AcquisitionTracker, RunOutcome, RunTracker, SeparationTracker, TrackSample, WellClearThresholds,
};
use crate::sim::{
    NominalTrack, ObserverStep, RunSummary, STEPS_PER_TICK, SimConfig, SimEncounter, SimError, StepRecord, StepSink,
    Surveillance, TrackStep,
};

use super::RunResult;

/// The metrics sample of aircraft `i` at a step.
pub fn track_sample(r: &StepRecord, i: usize) -> TrackSample {
    let a = &r.aircraft[i];
    surveillance_sample(r.t_s, &Surveillance { state: a.state, rates: a.rates })
}

/// The metrics sample of one aircraft's surveillance at `t_s` (true position, state-rate
/// velocity).
fn surveillance_sample(t_s: f64, s: &Surveillance) -> TrackSample {
    TrackSample {
        t_s,
        n_ft: s.state.n_ft,
        e_ft: s.state.e_ft,
        h_ft: s.state.h_ft,
        vn_ftps: s.rates.n_dot_ftps,
        ve_ftps: s.rates.e_dot_ftps,
        vh_ftps: s.rates.h_dot_ftps,
    }
}

/// Both aircraft's metrics samples at step `n` of a nominal track.
fn track_samples(track: &NominalTrack, n: usize) -> [TrackSample; 2] {
    let t_s = n as f64 * crate::dynamics::DT_S;
    let s = track.step_states(n);
    [surveillance_sample(t_s, &s[0]), surveillance_sample(t_s, &s[1])]
}

/// Reduces the records of one run: [`RunTracker`] (ownship flags) and one
/// [`AcquisitionTracker`] per observer. With a nominal run whose separation snapshots apply
/// (same well-clear thresholds), the steps on the track step only the flags and the
/// observers; the separation part is restored from the nominal snapshot when the run leaves
/// the track (or at the end), which is bit-identical (same samples, same arithmetic).
pub(super) struct Reducer<'a> {
    tracker: RunTracker,
    acq: [AcquisitionTracker; 2],
    /// Some record had a ManeuverFlag set (either aircraft).
    maneuvered: bool,
    /// The nominal run with usable snapshots.
    nominal: Option<&'a NominalRun>,
    /// Records 0 … pending − 1 came from the track and their separation is not stepped yet.
    pending: usize,
}

impl<'a> Reducer<'a> {
    pub(super) fn new(thresholds: WellClearThresholds, nominal: Option<&'a NominalRun>) -> Self {
        Reducer {
            tracker: RunTracker::new(thresholds),
            acq: [AcquisitionTracker::new(), AcquisitionTracker::new()],
            maneuvered: false,
            nominal: nominal.filter(|n| n.thresholds == thresholds),
            pending: 0,
        }
    }

    /// Applies the separation of the pending track records: the snapshot before record 10k
    /// (10k ≤ pending) plus the records 10k … pending − 1 from the track.
    fn catch_up(&mut self) {
        let Some(nom) = self.nominal.filter(|_| self.pending > 0) else { return };
        let k = (self.pending / STEPS_PER_TICK).min(nom.separation.len() - 1);
        let mut sep = nom.separation[k].clone();
        for n in k * STEPS_PER_TICK..self.pending {
            let [o, i] = track_samples(&nom.track, n);
            sep.step(&o, &i);
        }
        self.tracker.set_separation(sep);
        self.pending = 0;
    }

    fn observers(&mut self, t_s: f64, obs: [&Option<ObserverStep>; 2], maneuver: [bool; 2]) {
        for (i, t) in self.acq.iter_mut().enumerate() {
            if let Some(o) = obs[i] {
                t.step(&AcquisitionStep {
                    t_s,
                    inside_rlim: o.inside_rlim,
                    in_view: o.in_view,
                    acquired_now: o.acquired_now,
                    range_ft: o.range_ft,
                    az_deg: o.bearing_deg,
                    el_deg: o.elevation_deg,
                    maneuvering: maneuver[i],
                });
            }
        }
    }

    /// The run's result and whether any aircraft maneuvered.
    pub(super) fn finish(mut self, summary: RunSummary) -> (RunResult, bool) {
        self.catch_up();
        let acquisition = [self.acq[0].finish(), self.acq[1].finish()];
        (RunResult { outcome: self.tracker.finish(), acquisition, summary }, self.maneuvered)
    }
}

impl StepSink for Reducer<'_> {
    fn step(&mut self, r: &StepRecord) {
        self.catch_up();
        let (own, int) = (track_sample(r, 0), track_sample(r, 1));
        let [a, b] = &r.aircraft;
        self.maneuvered |= a.maneuver_flag || b.maneuver_flag;
        self.tracker.step(&own, &int, a.avoid_flag, a.maneuver_flag);
        self.observers(r.t_s, [&a.observer, &b.observer], [a.maneuver_flag, b.maneuver_flag]);
    }

    fn track_step(&mut self, track: &NominalTrack, s: &TrackStep) {
        if self.nominal.is_none() || self.pending != s.n {
            self.catch_up();
            self.step(&s.record(track));
            return;
        }
        self.pending = s.n + 1;
        self.maneuvered |= s.maneuver_flag[0] || s.maneuver_flag[1];
        self.tracker.step_flags(s.t_s, s.avoid_flag[0], s.maneuver_flag[0]);
        self.observers(s.t_s, [&s.observer[0], &s.observer[1]], s.maneuver_flag);
    }
}

/// The configuration-independent nominal run of one encounter (docs/simulation.md, "Nominal
/// sharing"): the nominal track ([`NominalTrack`]: states, observer geometry, raw alerts of both
/// aircraft) and its observer-free outcome. It depends only on the encounter, the dynamics, the
/// DAIDALUS configuration, StopConditions and the well-clear thresholds — not on R, β, scan, FOV,
/// delay, pilot, `see` or airframe areas — so one nominal run serves every configuration of a study
/// that shares those.
#[derive(Debug, Clone)]
pub struct NominalRun {
    pub(super) track: NominalTrack,
    thresholds: WellClearThresholds,
    /// Separation tracker before record 10k, k = 0, 1, … (per 1 Hz tick of the track).
    separation: Vec<SeparationTracker>,
    /// Separation, well-clear and ownship alert fields of the nominal run (no alerts and no
    /// maneuvers: DAIDALUS is not part of the nominal run). Equals `run_encounter(..).nominal.outcome`.
    pub outcome: RunOutcome,
}

impl NominalRun {
    /// The nominal track.
    pub fn track(&self) -> &NominalTrack {
        &self.track
    }

    /// The well-clear thresholds of [`NominalRun::outcome`].
    pub fn thresholds(&self) -> WellClearThresholds {
        self.thresholds
    }
}

/// Flies the nominal run of `enc` once (docs/simulation.md, "Nominal sharing"). `cfg` supplies the
/// dynamics, the DAIDALUS configuration and `stop_conditions`; its visual, pilot
/// and response settings are not used.
pub fn run_nominal(
    cfg: &SimConfig,
    enc: &SimEncounter,
    thresholds: WellClearThresholds,
) -> Result<NominalRun, SimError> {
    let track = NominalTrack::fly(cfg, enc)?;
    let mut tracker = RunTracker::new(thresholds);
    let mut separation = Vec::with_capacity(track.len().div_ceil(STEPS_PER_TICK));
    for n in 0..track.len() {
        if n % STEPS_PER_TICK == 0 {
            separation.push(tracker.separation().clone());
        }
        let [o, i] = track_samples(&track, n);
        tracker.step(&o, &i, false, false);
    }
    Ok(NominalRun { track, thresholds, separation, outcome: tracker.finish() })
}
