//! Paired nominal / mitigated runs over an encounter set (issue 6 scope 5, avoidance.md §5):
//! each encounter is flown twice with [`crate::sim::run`] ([`RunMode::Nominal`] and
//! [`RunMode::Mitigated`]), the 10 Hz records are reduced on the fly by
//! [`crate::metrics::RunTracker`] (ownship flags) and one [`AcquisitionTracker`] per observer,
//! and the paired indicators feed [`crate::metrics::evaluate`] (risk ratio, LoWC ratio).
//!
//! Encounters run in parallel with rayon; every random stream is keyed by (seed, encounter id,
//! aircraft, purpose), so the results do not depend on the thread count. An encounter that fails
//! (non-finite state, observer error) is recorded as an [`EncounterFailure`] with its id and
//! reason, excluded from the ratios and counted — never dropped silently.

use rayon::prelude::*;

use crate::metrics::{
    AcquisitionOutcome, AcquisitionStep, AcquisitionTracker, PairedOutcome, RunOutcome, RunTracker, TrackSample,
    WellClearThresholds,
};
use crate::sim::{RunMode, RunSummary, SimConfig, SimEncounter, SimError, StepRecord, run};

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
    TrackSample {
        t_s: r.t_s,
        n_ft: a.state.n_ft,
        e_ft: a.state.e_ft,
        h_ft: a.state.h_ft,
        vn_ftps: a.rates.n_dot_ftps,
        ve_ftps: a.rates.e_dot_ftps,
        vh_ftps: a.rates.h_dot_ftps,
    }
}

/// One run reduced to its outcome.
pub fn run_metrics(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    thresholds: WellClearThresholds,
) -> Result<RunResult, SimError> {
    let mut tracker = RunTracker::new(thresholds);
    let mut acq = [AcquisitionTracker::new(), AcquisitionTracker::new()];
    let summary = run(cfg, enc, mode, |r| {
        let (own, int) = (track_sample(r, 0), track_sample(r, 1));
        tracker.step(&own, &int, r.aircraft[0].avoid_flag, r.aircraft[0].maneuver_flag);
        for (i, t) in acq.iter_mut().enumerate() {
            if let Some(o) = r.aircraft[i].observer {
                t.step(&AcquisitionStep {
                    t_s: r.t_s,
                    inside_rlim: o.inside_rlim,
                    in_view: o.in_view,
                    acquired_now: o.acquired_now,
                    range_ft: o.range_ft,
                    az_deg: o.bearing_deg,
                    el_deg: o.elevation_deg,
                    maneuvering: r.aircraft[i].maneuver_flag,
                });
            }
        }
    })?;
    Ok(RunResult { outcome: tracker.finish(), acquisition: [acq[0].finish(), acq[1].finish()], summary })
}

/// Nominal and mitigated runs of one encounter.
pub fn run_encounter(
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
