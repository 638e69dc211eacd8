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

use crate::metrics::{AcquisitionOutcome, PairedOutcome, RunOutcome, WellClearThresholds};
use crate::sim::{
    RunMode, RunPlan, RunSummary, SimConfig, SimEncounter, SimError, StepRecord, StepSink, run, run_planned,
};

mod reducer;

use reducer::Reducer;
pub use reducer::{NominalRun, run_nominal, track_sample};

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

/// The run on the track and whether any aircraft maneuvered in it.
fn run_on(
    cfg: &SimConfig,
    enc: &SimEncounter,
    mode: RunMode,
    nominal: &NominalRun,
    thresholds: WellClearThresholds,
) -> Result<(RunResult, bool), SimError> {
    let mut red = Reducer::new(thresholds, Some(nominal));
    let summary = run_planned(cfg, enc, mode, RunPlan::OnTrack(&nominal.track), &mut red)?;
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
/// Errors: those of [`crate::sim::run`], and [`SimError::TrackOfOtherEncounter`] or [`SimError::TrackOfOtherSetup`] when `nominal` belongs to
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
    let e = &enc.encounter;
    check_weight(enc)?;
    let nom = run_nominal(cfg, e, thresholds)?;
    let (mitigated, maneuvered) = run_on(cfg, e, RunMode::Mitigated, &nom, thresholds)?;
    // Nobody maneuvered: the mitigated run replayed the nominal track with the same observers
    // (same geometry, same streams), so the nominal run's observer outcome is the same; only
    // the DAIDALUS / pilot facts of the loop summary differ (not part of the nominal run).
    // (Not with alerted search: DAIDALUS alerts may have changed the mitigated observers.)
    let nominal = if !maneuvered && !cfg.alerted_search && mitigated.summary.steps == nom.track.len() {
        let t = nom.track.summary();
        RunResult {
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
        }
    } else {
        nominal_result(cfg, e, &nom, thresholds)?
    };
    Ok(EncounterOutcome { id: e.id, weight: enc.weight, nominal, mitigated })
}

/// Errors unless the weight is finite and ≥ 0.
fn check_weight(enc: &WeightedEncounter) -> Result<(), SimError> {
    let (id, w) = (enc.encounter.id, enc.weight);
    if w.is_finite() && w >= 0.0 {
        Ok(())
    } else {
        Err(SimError::Encounter { id, reason: format!("weight {w} (expected finite ≥ 0)") })
    }
}

/// [`run_encounter`] without the shared nominal track: both runs flown from scratch with
/// [`run_metrics`] (the reference the shared path is tested against).
pub fn run_encounter_unshared(
    cfg: &SimConfig,
    enc: &WeightedEncounter,
    thresholds: WellClearThresholds,
) -> Result<EncounterOutcome, SimError> {
    let e = &enc.encounter;
    check_weight(enc)?;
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
