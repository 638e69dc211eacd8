//! Paired nominal / mitigated runs over an encounter set (avoidance.md §5): each encounter is flown
//! twice with [`crate::sim::run`] ([`RunMode::Nominal`] and [`RunMode::Mitigated`]), the 10 Hz
//! records are reduced on the fly by [`crate::metrics::RunTracker`] (ownship flags) and one
//! [`AcquisitionTracker`] per observer, and the paired indicators feed [`crate::metrics::evaluate`]
//! (risk ratio, LoWC ratio).
//!
//! Encounters run in parallel with rayon; every random stream is keyed by (seed, encounter id,
//! aircraft, purpose), so the results do not depend on the thread count. An encounter that fails
//! (non-finite state, observer error) is recorded as an [`EncounterFailure`] with its id and
//! reason, excluded from the ratios and counted — never dropped silently.

use rayon::prelude::*;

use crate::metrics::{
    AcquisitionOutcome, AcquisitionStep, AcquisitionTracker, PairedOutcome, RunOutcome, RunTracker, SeparationTracker,
    TrackSample, WellClearThresholds,
};
use crate::sim::{
    NominalTrack, ObserverStep, RunMode, RunSummary, STEPS_PER_TICK, SimConfig, SimEncounter, SimError, StepRecord,
    StepSink, Surveillance, TrackStep, resume_nominal_on_track, run, run_mitigated_on_track_forking, run_on_track_with,
};

/// One encounter with its importance weight.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightedEncounter {
    /// The encounter.
    pub encounter: SimEncounter,
    /// Importance weight (unnormalised).
    pub weight: f64,
}

/// The outcome of one run with the per-observer acquisition fields.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Separation, well-clear and ownship alert/maneuver fields.
    pub outcome: RunOutcome,
    /// Per observer [ownship, intruder] (empty outcome when no visual model is configured).
    pub acquisition: [AcquisitionOutcome; 2],
    /// Loop facts (steps, early stop, decisions).
    pub summary: RunSummary,
}

/// Both runs of one encounter.
#[derive(Debug, Clone, PartialEq)]
pub struct EncounterOutcome {
    /// Encounter id.
    pub id: u64,
    /// Importance weight.
    pub weight: f64,
    /// Operator disabled.
    pub nominal: RunResult,
    /// Operator enabled per the configuration.
    pub mitigated: RunResult,
}

/// A failed encounter: excluded from the ratios, counted and reported.
#[derive(Debug, Clone, PartialEq)]
pub struct EncounterFailure {
    /// Encounter id.
    pub id: u64,
    /// Why.
    pub reason: String,
}

/// All encounters of a sweep, in input order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweepResult {
    /// Successful encounters.
    pub outcomes: Vec<EncounterOutcome>,
    /// Failed encounters.
    pub failures: Vec<EncounterFailure>,
}

impl SweepResult {
    /// NMAC indicators paired per encounter (for [`crate::metrics::evaluate`]).
    pub fn nmac_pairs(&self) -> Vec<PairedOutcome> {
        self.outcomes
            .iter()
            .map(|o| PairedOutcome {
                weight: o.weight,
                mitigated: o.mitigated.outcome.common.nmac,
                nominal: o.nominal.outcome.common.nmac,
            })
            .collect()
    }

    /// LoWC indicators paired per encounter.
    pub fn lowc_pairs(&self) -> Vec<PairedOutcome> {
        self.outcomes
            .iter()
            .map(|o| PairedOutcome {
                weight: o.weight,
                mitigated: o.mitigated.outcome.well_clear.lowc,
                nominal: o.nominal.outcome.well_clear.lowc,
            })
            .collect()
    }
}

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
struct Reducer<'a> {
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
    fn new(thresholds: WellClearThresholds, nominal: Option<&'a NominalRun>) -> Self {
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

    /// The reducer of the nominal run (same thresholds and nominal run) after the steps
    /// 0 … n of this run, when this run reduced them all on the track: the observer trackers
    /// are this run's (the observers and their maneuver flags, all false on the track, are
    /// the same), the flags part is fresh (the nominal run has no alerts and no maneuvers; on
    /// the track the separation part is restored from the nominal snapshots). `None` when
    /// some step was not reduced on the track (then the nominal run must be replayed).
    fn nominal_fork(&self, n: usize) -> Option<Reducer<'a>> {
        let nominal = self.nominal.filter(|_| self.pending == n + 1 && !self.maneuvered)?;
        Some(Reducer {
            tracker: RunTracker::new(nominal.thresholds),
            acq: self.acq.clone(),
            maneuvered: false,
            nominal: Some(nominal),
            pending: n + 1,
        })
    }

    fn finish(mut self, summary: RunSummary) -> (RunResult, bool) {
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

    fn track_step(&mut self, track: &NominalTrack, s: &TrackStep<'_>) {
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

/// A [`Reducer`] that also keeps, when its run leaves the track, the nominal run's reducer of
/// that step ([`Reducer::nominal_fork`]).
struct ForkingReducer<'a> {
    red: Reducer<'a>,
    nominal: Option<Reducer<'a>>,
}

impl StepSink for ForkingReducer<'_> {
    fn step(&mut self, r: &StepRecord) {
        self.red.step(r);
    }

    fn track_step(&mut self, track: &NominalTrack, s: &TrackStep<'_>) {
        self.red.track_step(track, s);
    }

    fn leave_track(&mut self, n: usize) {
        self.nominal = self.red.nominal_fork(n);
    }
}

/// One run reduced to its outcome (flown from scratch).
pub fn run_metrics(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    thresholds: WellClearThresholds,
) -> Result<RunResult, SimError> {
    let mut red = Reducer::new(thresholds, None);
    let summary = run(cfg, enc, mode, |r: &StepRecord| red.step(r))?;
    Ok(red.finish(summary).0)
}

/// The configuration-independent nominal run of one encounter (docs/simulation.md, "Nominal
/// sharing"): the nominal track ([`NominalTrack`]: states, observer geometry, raw alerts of both
/// aircraft) and its observer-free outcome. It depends only on the encounter, the dynamics, the
/// DAIDALUS configuration, StopConditions and the well-clear thresholds — not on R, β, scan, FOV,
/// delay, pilot, `see` or airframe areas — so one nominal run serves every configuration of a study
/// that shares those.
#[derive(Debug, Clone)]
pub struct NominalRun {
    track: NominalTrack,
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
/// dynamics, the DAIDALUS configuration, `daa_prefilter` and `stop_conditions`; its visual, pilot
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

/// The run on the track and whether any aircraft maneuvered in it.
fn run_on(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    nominal: &NominalRun,
    thresholds: WellClearThresholds,
) -> Result<(RunResult, bool), SimError> {
    let mut red = Reducer::new(thresholds, Some(nominal));
    let summary = run_on_track_with(cfg, enc, mode, &nominal.track, &mut red)?;
    Ok(red.finish(summary))
}

/// The nominal run of `cfg` with its observers (what would have been seen), replayed on the
/// stored track: equals `run_metrics(cfg, enc, RunMode::Nominal, thresholds)` exactly.
pub fn nominal_result(
    cfg: &SimConfig,
    enc: &SimEncounter,
    nominal: &NominalRun,
    thresholds: WellClearThresholds,
) -> Result<RunResult, SimError> {
    run_on(cfg, enc, RunMode::Nominal, nominal, thresholds).map(|r| r.0)
}

/// The mitigated run of `cfg` (docs/simulation.md, "Nominal sharing"): equals
/// `run_metrics(cfg, enc, RunMode::Mitigated, thresholds)` (and so the mitigated result of
/// [`run_encounter`]) exactly. Until the first step flown with a pilot command the stored
/// nominal states, observer geometry and raw alerts are reused, so only the observers, alert
/// filters and pilots run; if nobody maneuvers, nothing is re-flown.
///
/// Errors: those of [`crate::sim::run`], and [`SimError::Config`] when `nominal` belongs to
/// another encounter or was flown with other dynamics / DAIDALUS parameters.
pub fn run_mitigated(
    cfg: &SimConfig,
    enc: &SimEncounter,
    nominal: &NominalRun,
    thresholds: WellClearThresholds,
) -> Result<RunResult, SimError> {
    run_on(cfg, enc, RunMode::Mitigated, nominal, thresholds).map(|r| r.0)
}

/// Nominal and mitigated runs of one encounter (one shared nominal track).
pub fn run_encounter(
    cfg: &SimConfig,
    enc: &WeightedEncounter,
    thresholds: WellClearThresholds,
) -> Result<EncounterOutcome, SimError> {
    run_encounter_via(cfg, enc, thresholds).map(|(o, _)| o)
}

/// How [`run_encounter`] obtained the nominal run with observers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum NominalVia {
    /// Nobody maneuvered: the mitigated run's observers are the nominal run's.
    Reused,
    /// Resumed where the mitigated run left the track.
    Resumed,
    /// Replayed on the whole track.
    Replayed,
}

/// [`run_encounter`] and the way it took.
fn run_encounter_via(
    cfg: &SimConfig,
    enc: &WeightedEncounter,
    thresholds: WellClearThresholds,
) -> Result<(EncounterOutcome, NominalVia), SimError> {
    let e = &enc.encounter;
    if !(enc.weight.is_finite() && enc.weight >= 0.0) {
        return Err(SimError::Encounter { id: e.id, reason: format!("weight {} (expected finite ≥ 0)", enc.weight) });
    }
    let nom = run_nominal(cfg, e, thresholds)?;
    let mut red = ForkingReducer { red: Reducer::new(thresholds, Some(&nom)), nominal: None };
    let (summary, fork) = run_mitigated_on_track_forking(cfg, e, &nom.track, &mut red)?;
    // The nominal run with observers equals the mitigated one until the latter leaves the
    // track: it resumes from there (`resume_nominal_on_track`) with the reducer the nominal
    // run had by then.
    let resume = fork.zip(red.nominal);
    let (mitigated, maneuvered) = red.red.finish(summary);
    // Nobody maneuvered: the mitigated run replayed the nominal track with the same observers
    // (same geometry, same streams), so the nominal run's observer outcome is the same; only
    // the DAIDALUS / pilot facts of the loop summary differ (not part of the nominal run).
    // (Not with alerted search: DAIDALUS alerts may have changed the mitigated observers.)
    let (nominal, via) = if !maneuvered && !cfg.alerted_search && mitigated.summary.steps == nom.track.len() {
        let t = nom.track.summary();
        let r = RunResult {
            outcome: nom.outcome,
            acquisition: mitigated.acquisition.clone(),
            summary: RunSummary {
                steps: t.steps,
                t_end_s: t.t_end_s,
                stopped_early: t.stopped_early,
                acquisitions: mitigated.summary.acquisitions.clone(),
                decisions: [0, 0],
                t_first_raw_alert_s: [None, None],
            },
        };
        (r, NominalVia::Reused)
    } else if let Some((f, mut red)) = resume {
        let summary = resume_nominal_on_track(cfg, e, &nom.track, f, &mut red)?;
        (red.finish(summary).0, NominalVia::Resumed)
    } else {
        (nominal_result(cfg, e, &nom, thresholds)?, NominalVia::Replayed)
    };
    Ok((EncounterOutcome { id: e.id, weight: enc.weight, nominal, mitigated }, via))
}

/// [`run_encounter`] without the shared nominal track: both runs flown from scratch with
/// [`run_metrics`] (the reference the shared path is tested against).
pub fn run_encounter_unshared(
    cfg: &SimConfig,
    enc: &WeightedEncounter,
    thresholds: WellClearThresholds,
) -> Result<EncounterOutcome, SimError> {
    let e = &enc.encounter;
    if !(enc.weight.is_finite() && enc.weight >= 0.0) {
        return Err(SimError::Encounter { id: e.id, reason: format!("weight {} (expected finite ≥ 0)", enc.weight) });
    }
    Ok(EncounterOutcome {
        id: e.id,
        weight: enc.weight,
        nominal: run_metrics(cfg, e, RunMode::Nominal, thresholds)?,
        mitigated: run_metrics(cfg, e, RunMode::Mitigated, thresholds)?,
    })
}

/// All encounters in parallel (current rayon pool); `progress` is called once per finished
/// encounter. Results keep the input order.
pub fn run_all(
    cfg: &SimConfig,
    encounters: &[WeightedEncounter],
    thresholds: WellClearThresholds,
    progress: impl Fn() + Sync,
) -> SweepResult {
    let results: Vec<Result<EncounterOutcome, EncounterFailure>> = encounters
        .par_iter()
        .map(|e| {
            let r = run_encounter(cfg, e, thresholds)
                .map_err(|err| EncounterFailure { id: e.encounter.id, reason: err.to_string() });
            progress();
            r
        })
        .collect();
    let mut out = SweepResult::default();
    for r in results {
        match r {
            Ok(o) => out.outcomes.push(o),
            Err(f) => out.failures.push(f),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::acquisition::{HazardParams, ObserverConfig, Scan};
    use crate::pilot::{PilotConfig, PilotParams, Trigger};
    use crate::sim::{See, TriggerMode, VisualSetup};
    use std::sync::Arc;

    /// Every encounter with a maneuver resumes its nominal run from the fork (none replays
    /// the whole track), and the result equals the replayed one.
    #[test]
    fn maneuvering_encounters_resume_the_nominal_run() {
        let g = crate::encounter::EncounterConfig::builtin_synthetic()
            .resolve(std::path::Path::new("builtin"), &[], None)
            .expect("builtin set");
        let (records, _) = g.generate(1, 1..=40, &|| {}).expect("generated");
        let grid = crate::tables::AzElGrid::default();
        let table = crate::tables::AreaTable::new(grid, grid.cells().map(|_| 150.0).collect()).expect("table");
        let area = Arc::new(crate::look::AreaLookup::new(&table, crate::look::PoleRows::RowMean));
        let mut cfg = SimConfig::degas_integration_test(Arc::new(crate::daa::Config::builtin_noncoop()));
        cfg.pilot = PilotConfig::new(PilotParams::stochastic()).with_trigger(Trigger::Visual);
        cfg.trigger = TriggerMode::Visual;
        cfg.see = See::Both;
        let observer = ObserverConfig {
            hazard: HazardParams { beta_per_sr_s: 8500.0, visual_range_nmi: 3.0, ..Default::default() },
            scan: Scan::from_names("weighted", "expected", 2.0).expect("scan"),
            ..ObserverConfig::default()
        };
        cfg.visual = [0, 1].map(|_| Some(VisualSetup { observer: observer.clone(), target_area: area.clone() }));
        let th = WellClearThresholds::DEFAULT;
        let mut resumed = 0;
        for r in &records {
            let w = WeightedEncounter { encounter: SimEncounter::from_record(r).expect("encounter"), weight: 1.0 };
            let (got, via) = run_encounter_via(&cfg, &w, th).expect("run");
            assert_ne!(via, NominalVia::Replayed, "encounter {}", r.id);
            if via == NominalVia::Resumed {
                resumed += 1;
                let nom = run_nominal(&cfg, &w.encounter, th).expect("nominal");
                assert_eq!(got.nominal, nominal_result(&cfg, &w.encounter, &nom, th).expect("replay"), "{}", r.id);
            }
        }
        assert!(resumed >= 10, "{resumed} of {} resumed", records.len());
    }
}
