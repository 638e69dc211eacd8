//! What every flight of an encounter shares, on the closed loop ([`super::closed_loop`]) and
//! on the dedicated nominal loop of the track ([`super::track`]): the tick rate, the DEGAS
//! StopConditions cylinder and its latch (spec `avoidance.md` §1), the finiteness and trigger
//! checks, the observers' look pose and the per-run summary.

use crate::acquisition::AcquisitionEvent;
use crate::dynamics::{AircraftState, StateRates};
use crate::look::Kinematics;
use crate::math::Attitude;
use crate::pilot::Trigger;

use super::SimError;
use super::config::{SimConfig, TriggerMode};

/// Steps per 1 Hz tick.
pub const STEPS_PER_TICK: usize = 10;
/// StopConditions range, ft (5 nmi, DEGAS units).
pub const STOP_RANGE_FT: f64 = 5.0 * crate::units::degas::FT_PER_NMI;
/// StopConditions altitude difference, ft.
pub const STOP_DH_FT: f64 = 5000.0;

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

/// DEGAS StopConditions: the aircraft are inside the 5 nmi / 5000 ft cylinder.
#[inline]
pub(super) fn inside_stop_cylinder(s0: &AircraftState, s1: &AircraftState) -> bool {
    let (dn, de) = (s1.n_ft - s0.n_ft, s1.e_ft - s0.e_ft);
    dn * dn + de * de < STOP_RANGE_FT * STOP_RANGE_FT && (s1.h_ft - s0.h_ft).abs() < STOP_DH_FT
}

/// The latched StopConditions rule: a run ends at the first step outside the cylinder after
/// it has been inside once (shared by the general loop and the dedicated nominal loop).
#[derive(Debug, Clone, Default)]
pub(super) struct StopLatch {
    latched: bool,
}

impl StopLatch {
    /// Whether the run stops at a step whose cylinder flag is `inside`.
    #[inline]
    pub(super) fn stops_at(&mut self, inside: bool) -> bool {
        let stop = self.latched && !inside;
        self.latched |= inside;
        stop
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
        _ => Err(SimError::Config("sim trigger mode and pilot trigger differ".into())),
    }
}
