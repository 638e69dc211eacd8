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
//! one tick, [`DelayReference`]; the model's own delays are zero). With [`TrackLoss::HoldLastManeuver`] the pilot block is disabled while the track is
//! lost, so the last commanded maneuver is flown until re-acquisition. [`See`] selects who
//! responds. The nominal run ([`RunMode::Nominal`]) is the same loop with the operator
//! disabled; a mitigated run with `See::None` equals it exactly.
//!
//! Output: a [`StepRecord`] per 10 Hz step to a caller-supplied sink (metrics are computed
//! downstream, e.g. the metrics `RunTracker` in the sweep module) and a [`RunSummary`].
//! DEGAS StopConditions (5 nmi / 5000 ft cylinder, latched) end a run early when enabled.
//!
//! Reuse ([`NominalTrack`], [`run_on_track`]): the nominal track (states, observer looks, raw
//! alerts of both aircraft) is configuration-independent; a run on it is bit-identical to
//! [`run`] but takes states, looks and alerts from the track until the first maneuver. The raw
//! alert is skipped exactly when [`AlertWindow`] rules out every level, and the altitude bands
//! are computed only at deciding ticks ([`StagedGuidance`]). Steps on the track reach a
//! [`StepSink`] as [`TrackStep`]s (no state copies; the default rebuilds the full record). The
//! track also holds what its runs share: the guidance per tick before divergence, the DAIDALUS
//! answers after divergence keyed by their exact inputs and the StopConditions flags, so the
//! configurations of an encounter compute each of them once. A target's area is looked up only
//! within the visual range ([`crate::acquisition::AcquisitionProcess::step_with`]).

mod alert_window;
mod closed_loop;
mod config;
mod daa_tick;
mod encounter;
mod flight;
mod surveillance;
mod track;

pub use alert_window::AlertWindow;
pub use closed_loop::{
    AircraftStep, ObserverStep, RunMode, StepRecord, StepSink, TrackFork, TrackStep, resume_nominal_on_track, run,
    run_mitigated_on_track_forking, run_on_track, run_on_track_with, to_dynamics,
};
pub use config::{DelayReference, RATE_TRANSITION_S, See, SimConfig, TrackLoss, TriggerMode, VisualSetup};
pub use daa_tick::{
    StagedGuidance, alert_impossible, evaluate, guidance, max_horizontal_threshold_ft, raw_alert, staged_guidance,
    user_states,
};
pub use encounter::{SimAircraft, SimEncounter, row_at};
pub use flight::{RunSummary, STEPS_PER_TICK, STOP_DH_FT, STOP_RANGE_FT};
pub use surveillance::Surveillance;
pub use track::NominalTrack;

/// Why a run could not be completed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// Inconsistent configuration.
    #[error("simulation configuration: {0}")]
    Config(String),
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
        reason: String,
    },
}
