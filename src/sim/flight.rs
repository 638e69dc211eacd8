//! What the closed loop ([`super::driver`]) needs besides its steps: the tick rate, the
//! finiteness and trigger checks, the observers' look pose and the per-run summary.

use crate::acquisition::AcquisitionEvent;
use crate::dynamics::{AircraftState, StateRates};
use crate::look::Kinematics;
use crate::math::Attitude;
use crate::pilot::Trigger;

use super::SimError;
use super::config::{SimConfig, TriggerMode};

/// Steps per 1 Hz tick.
pub const STEPS_PER_TICK: usize = 10;

/// Per-run facts not in the step records.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    /// Steps recorded (n = 0 … steps − 1).
    pub steps: usize,
    /// Last recorded time, s.
    pub t_end_s: f64,
    /// StopConditions ended the run before `runTime_s`.
    pub stopped_early: bool,
    /// Acquisition events per observer.
    pub acquisitions: [Vec<AcquisitionEvent>; 2],
    /// Pilot decisions per aircraft.
    pub decisions: [u32; 2],
    /// First tick with a raw DAIDALUS alert > 0, per aircraft (s).
    pub t_first_raw_alert_s: [Option<f64>; 2],
}

/// A non-finite state is an error naming the first non-finite field (checked every step, so
/// the all-finite test is inline and the error is built out of line).
#[inline]
pub(super) fn check_finite(id: u64, t_s: f64, i: usize, s: &AircraftState) -> Result<(), SimError> {
    let all = [s.v_ftps, s.n_ft, s.e_ft, s.h_ft, s.psi_rad, s.theta_rad, s.phi_rad].iter().all(|v| v.is_finite());
    if all { Ok(()) } else { non_finite(id, t_s, i, s) }
}

#[cold]
#[inline(never)]
fn non_finite(id: u64, t_s: f64, i: usize, s: &AircraftState) -> Result<(), SimError> {
    let f = [
        ("v_ftps", s.v_ftps),
        ("n_ft", s.n_ft),
        ("e_ft", s.e_ft),
        ("h_ft", s.h_ft),
        ("psi_rad", s.psi_rad),
        ("theta_rad", s.theta_rad),
        ("phi_rad", s.phi_rad),
    ];
    match f.iter().find(|(_, v)| !v.is_finite()) {
        None => Ok(()),
        Some((field, value)) => Err(SimError::NonFinite { id, t_s, aircraft: i, field, value: *value }),
    }
}

/// Aircraft `s` with rates `r` as a rotation-free look state (`None` when non-finite).
#[inline]
pub(super) fn pose(s: &AircraftState, r: &StateRates) -> Option<Kinematics> {
    let att = Attitude { psi_rad: s.psi_rad, theta_rad: s.theta_rad, phi_rad: s.phi_rad };
    Kinematics::degas_enu(s.n_ft, s.e_ft, s.h_ft, r.n_dot_ftps, r.e_dot_ftps, r.h_dot_ftps, att).ok()
}

/// Errors unless the sim trigger mode and the pilot trigger agree.
pub(super) fn check_trigger(cfg: &SimConfig) -> Result<(), SimError> {
    match (cfg.trigger, cfg.pilot.trigger) {
        (TriggerMode::Visual, Trigger::Visual) | (TriggerMode::DaaAlert, Trigger::DaaAlert { .. }) => Ok(()),
        _ => Err(SimError::TriggerMismatch),
    }
}
