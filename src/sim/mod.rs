//! The closed-loop encounter simulation (avoidance.md §1; docs/simulation.md).
//!
//! Both aircraft are integrated with the shared point-mass model ([`crate::dynamics`]) at
//! dt = 0.1 s. At every 1 Hz tick t = k s each responding aircraft runs, on perfect
//! surveillance (position y(10k), velocity f(y(10k − 1))):
//!
//! 1. a fresh DAIDALUS evaluation ([`crate::daa`], alerter 1) → raw alert a_k and, once the
//!    pilot has been triggered, the processed 283-element guidance G_k (§2.3–2.4);
//! 2. the DEGAS alert filter (preventive suppression, 2-of-4, 4-sample downgrade hold; §2.4)
//!    → filtered level f_k, AvoidFlag = f_k > 0;
//! 3. the pilot model R6.1 ([`crate::pilot`]) and the command formatter (§3.8).
//!
//! The dynamics see tick k's outputs during [k+1, k+2) s (the Simulink slow→fast rate
//! transition, §1 step 6); before 1 s they see zeros. An aircraft flies its pilot command while
//! its (delayed) ManeuverFlag is set, else its nominal script.
//!
//! Triggers ([`TriggerMode`]): `DaaAlert` (the DEGAS reference: filtered alert + the model's
//! delays) and `Visual` (the study: an Andrews observer per aircraft, [`crate::acquisition`];
//! the dynamics change `response_delay_s` (default 10 s) after the first acquisition, within
//! one tick, [`DelayReference`]; the model's own delays are zero). With
//! [`TrackLoss::HoldLastManeuver`] the pilot block is disabled while the track is lost, so the
//! last commanded maneuver is flown until re-acquisition. [`See`] selects who responds. The
//! nominal run ([`RunMode::Nominal`]) is the same loop with the operator disabled; a mitigated
//! run with `See::None` equals it exactly. DEGAS StopConditions ([`stop`]) end a run early
//! when enabled.
//!
//! Files, in the order of the loop: [`driver`] (the loop and its [`RunPlan`]s), [`agent`]
//! (one aircraft's tick and observer), [`fly_ahead`] (the dynamics), [`records`] (what the
//! sink receives), [`stop`]; the reuse of the nominal track: [`track`] and [`daa_memo`].

mod agent;
mod config;
mod daa_memo;
mod daa_tick;
mod driver;
mod encounter;
mod flight;
mod fly_ahead;
mod records;
mod role;
mod sensor;
mod stop;
mod surveillance;
mod track;

pub use agent::to_dynamics;
pub use config::{DelayReference, RATE_TRANSITION_S, See, SimConfig, TrackLoss, TriggerMode, VisualSetup};
pub use daa_memo::{GuidanceMemo, TickGuidance};
pub use daa_tick::{StagedGuidance, evaluate, guidance, staged_guidance, user_states};
pub use driver::{ClosedLoop, RunMode, RunPlan, run, run_planned};
pub use encounter::{SimAircraft, SimEncounter, row_at};
pub use flight::{RunSummary, STEPS_PER_TICK};
pub use records::{AircraftStep, ObserverStep, StepRecord, StepSink, TrackStep};
pub use role::{DaaEquipment, DaaResponse, Role};
pub use sensor::{SensorModel, SensorOverrides, SensorPreset, SensorTrack};
pub use stop::{STOP_DH_FT, STOP_RANGE_FT};
pub use surveillance::Surveillance;
pub use track::NominalTrack;

use crate::acquisition::AcquisitionError;

/// Why a run could not be completed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// `SimConfig::trigger` and the pilot model's trigger disagree.
    #[error("simulation configuration: sim trigger mode and pilot trigger differ")]
    TriggerMismatch,
    /// A responding aircraft with the visual trigger has no visual model.
    #[error("simulation configuration: visual trigger needs a visual model for aircraft {aircraft}")]
    MissingVisualModel {
        /// 0 = ownship, 1 = intruder.
        aircraft: usize,
    },
    /// The observer model of an aircraft was rejected.
    #[error("simulation configuration: aircraft {aircraft} observer: {reason}")]
    ObserverSetup {
        /// Observer aircraft.
        aircraft: usize,
        /// Why.
        reason: AcquisitionError,
    },
    /// An aircraft with the DAA role but no `SimConfig::drone` equipment.
    #[error("simulation configuration: aircraft {aircraft} has the daa role but no DAA equipment is configured")]
    NoDaaEquipment {
        /// 0 = ownship, 1 = intruder.
        aircraft: usize,
    },
    /// A responding aircraft needs DAIDALUS alerter 1.
    #[error("simulation configuration: DAIDALUS configuration has no alerter 1")]
    NoAlerter1,
    /// A nominal track used for another encounter.
    #[error("nominal track of encounter {track} used for encounter {encounter}")]
    TrackOfOtherEncounter {
        /// The track's encounter id.
        track: u64,
        /// The run's encounter id.
        encounter: u64,
    },
    /// A nominal track used with other dynamics or DAIDALUS parameters.
    #[error("nominal track of encounter {track} was flown with other dynamics or DAIDALUS parameters")]
    TrackOfOtherSetup {
        /// The track's encounter id.
        track: u64,
    },
    /// The encounter cannot be flown.
    #[error("encounter {id}: {reason}")]
    Encounter {
        /// Encounter id.
        id: u64,
        /// What is wrong.
        reason: String,
    },
    /// A state became non-finite (numerical failure).
    #[error("encounter {id}: non-finite {field} = {value} of aircraft {aircraft} at t = {t_s:.1} s")]
    NonFinite {
        /// Encounter id.
        id: u64,
        /// Time, s.
        t_s: f64,
        /// 0 = ownship, 1 = intruder.
        aircraft: usize,
        /// State field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// The acquisition model rejected a step.
    #[error("encounter {id}: observer of aircraft {aircraft} at t = {t_s:.1} s: {reason}")]
    Observer {
        /// Encounter id.
        id: u64,
        /// Time, s.
        t_s: f64,
        /// Observer aircraft.
        aircraft: usize,
        /// Acquisition error.
        reason: AcquisitionError,
    },
}

#[cfg(test)]
pub(crate) mod tests {
    use std::sync::Arc;

    use super::SimEncounter;
    use crate::look::{AreaLookup, Kinematics, Look, Pose};

    /// Encounters `ids` of the built-in synthetic set generated with `seed`, ready to fly.
    pub(crate) fn synthetic_encounters(seed: u64, ids: std::ops::RangeInclusive<u64>) -> Vec<SimEncounter> {
        let g = crate::encounter::EncounterConfig::builtin_synthetic()
            .resolve(std::path::Path::new("builtin"), &[], None)
            .expect("builtin set");
        let (records, _) = g.generate(seed, ids, &|| {}).expect("generated");
        records.iter().map(|r| SimEncounter::from_record(r).expect("encounter")).collect()
    }

    /// Both observers' looks over one step from the poses at its ends, one `Look::pair` at
    /// the midpoint poses (the scalar reference of the batched looks).
    pub(crate) fn scalar_looks(before: &[Option<Kinematics>; 2], after: &[Option<Kinematics>; 2]) -> [Option<Look>; 2] {
        let [Some(a0), Some(b0)] = before else { return [None, None] };
        let [Some(a1), Some(b1)] = after else { return [None, None] };
        let (ab, ba) = Look::pair(&Pose::midpoint_of(a0, a1), &Pose::midpoint_of(b0, b1));
        [Some(ab), Some(ba)]
    }

    /// A lookup with the same area in every direction, ft².
    pub(crate) fn flat_area(a_ft2: f64) -> Arc<AreaLookup> {
        let grid = crate::tables::AzElGrid::default();
        let table = crate::tables::AreaTable::new(grid, grid.cells().map(|_| a_ft2).collect()).expect("table");
        Arc::new(AreaLookup::new(&table, crate::look::PoleRows::RowMean))
    }
}
