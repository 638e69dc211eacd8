//! The two aircraft of one closed-loop run: initial states and nominal scripts.

use crate::dynamics::{AircraftState, ControlScript, ScriptRow};
use crate::encounter::{AircraftRecord, EncounterRecord, ScriptedEncounter};
use crate::math::Real;

use super::SimError;

/// One aircraft: initial state and nominal event script.
#[derive(Debug, Clone, PartialEq)]
pub struct SimAircraft {
    /// State at t = 0.
    pub initial: AircraftState,
    /// Nominal script `[t_s, dh_ftps, dpsi_radps, dv_ftps2]` (zero-order hold).
    pub script: ControlScript,
}

/// An encounter ready to fly: id, stop time, [ownship, intruder].
#[derive(Debug, Clone, PartialEq)]
pub struct SimEncounter {
    /// Encounter id (keys the random streams).
    pub id: u64,
    /// Simulated duration, s (`runTime_s`).
    pub run_time_s: Real,
    /// Ownship (0) and intruder (1).
    pub aircraft: [SimAircraft; 2],
}

fn aircraft(id: u64, r: &AircraftRecord) -> Result<SimAircraft, SimError> {
    let script = r.script().map_err(|e| SimError::Encounter { id, reason: format!("{} script: {e}", r.role) })?;
    Ok(SimAircraft { initial: r.initial_state(), script })
}

impl SimEncounter {
    /// From the two aircraft records of an encounter file entry.
    pub fn from_records(id: u64, run_time_s: Real, records: &[AircraftRecord]) -> Result<Self, SimError> {
        let [own, int] = records else {
            return Err(SimError::Encounter { id, reason: format!("{} aircraft (expected 2)", records.len()) });
        };
        if !(run_time_s.is_finite() && run_time_s >= 0.0) {
            return Err(SimError::Encounter { id, reason: format!("run time {run_time_s} s (expected ≥ 0)") });
        }
        Ok(SimEncounter { id, run_time_s, aircraft: [aircraft(id, own)?, aircraft(id, int)?] })
    }

    /// From a generated encounter record (`encounters.md` file format).
    pub fn from_record(r: &EncounterRecord) -> Result<Self, SimError> {
        Self::from_records(r.id, r.run_time_s, &r.aircraft)
    }

    /// From a DEGAS scripted encounter (`integration-test/encounter.json`).
    pub fn from_scripted(e: &ScriptedEncounter) -> Result<Self, SimError> {
        Self::from_records(e.id, e.run_time_s, &e.aircraft)
    }

    /// Number of 0.1 s steps (`round(run_time / dt)`).
    pub fn steps(&self) -> usize {
        (self.run_time_s / crate::dynamics::DT_S).round() as usize
    }
}

/// The script row in force at `t_s` (zero-order hold, same 1e-9 s tolerance as the dynamics).
pub fn row_at(script: &ControlScript, t_s: Real) -> ScriptRow {
    let rows = script.rows();
    let k = rows.partition_point(|r| r.t_s <= t_s + 1e-9);
    rows[k.saturating_sub(1)]
}
