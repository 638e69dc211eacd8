//! UAS Pilot Model R6.1 (MIT LL DEGAS heuristic operator model) as an exact discrete 1 Hz state
//! machine, plus the DEGAS command formatter (avoidance.md §3, §1 step 6).
//!
//! Inputs per tick ([`PilotInput`]): own true state (ψ rad unwrapped, h ft, ḣ ft/s), the filtered
//! DAIDALUS alert level f (the pilot sees L = f + 1), the processed guidance [`Guidance`]
//! (271 heading cells −135°…+135° around the rounded track, 6 (altitude ft, level) pairs), a
//! valid flag and, for the `visual` trigger, the trigger time. Output ([`PilotOutput`]): the held
//! ManeuverFlag and the turn / altitude maneuvers; [`CommandFormatter`] turns them into the
//! 20-element [`AircraftCommand`] bus (turn rate ≤ 3°/s, vertical rate ≤ 500 ft/min).
//!
//! Timing: ticks at t = k s. The 10 Hz dynamics see tick k's outputs during [k+1, k+2) s
//! ([`held_tick`]); this is the caller's job (the closed loop), not the model's.
//!
//! Modes: [`PilotParams::deterministic`] (`noBufferMode` optional) and [`PilotParams::stochastic`].
//! Random streams: [`PilotKey`] (seed, encounter, aircraft) × purpose via `crate::rng`; the
//! MATLAB streams are not reproduced bit for bit (§3.7), the distributions are.
//!
//! Departures from DEGAS, each restorable with a [`PilotQuirks`] switch (all off by default;
//! [`PilotQuirks::degas`] = upstream): documented `turnK_alt` 5.47 instead of 6.21; two-sided
//! heading wrap; descend scan by level only, ignoring altitude cells of 0; persistent (not
//! re-seeded) decision streams; a decision at t = 0 is released.
//!
//! Triggers ([`Trigger`]): `DaaAlert` (DEGAS reference: L ≥ 2, then the model's own initial,
//! coordination and execution delays) and `Visual` (the study: trigger time = acquisition +
//! response delay, set by the caller; the model's own delays are zero so latency is counted once).
//!
//! ```
//! use seebeseen::pilot::*;
//! let cfg = PilotConfig::degas_integration_test();
//! let mut pilot = PilotModel::new(cfg.clone(), PilotKey { seed: 1, encounter_id: 8, aircraft: 0 });
//! let mut fmt = CommandFormatter::new();
//! let g = Guidance::default();
//! let own = OwnState { psi_rad: 0.0, h_ft: 622.6, dh_ftps: 0.0 };
//! for k in 0..30 {
//!     let level = if k >= 5 { 2 } else { 0 }; // corrective from t = 5 s
//!     let inp = PilotInput { t_s: k as f64, own, daa_alert_level: level, guidance: &g, valid: true,
//!                            visual_trigger_s: None };
//!     let out = pilot.tick(&inp);
//!     let _cmd = fmt.format(&cfg, &out, &own, &AircraftCommand::nominal_script(0.0, 0.0, 0.0), 0.0);
//! }
//! // Corrective: decision at 5 + 16 = 21 s, released at 24 s (§3.2).
//! assert_eq!(pilot.decisions(), 1);
//! assert_eq!(pilot.last_decision_s(), Some(21.0));
//! assert!(pilot.output().maneuver_flag);
//! ```

mod choice;
mod command;
mod config;
mod draws;
mod guidance;
mod mode;
mod model;
mod own_state;

pub use choice::{AltitudeManeuver, TurnManeuver, choose_minimum};
pub use command::{AircraftCommand, CommandFormatter, held_tick};
pub use config::{DelayDist, DelayParams, GammaOffset, PilotConfig, PilotParams, PilotQuirks, Trigger};
pub use draws::PilotKey;
pub use guidance::{ALT_PAIRS, AltitudePair, CENTER_CELL, G_LEN, Guidance, GuidanceError, HEADING_CELLS};
pub use mode::PilotMode;
pub use model::{DrawnDelays, GivenGuidance, GuidanceSource, PilotInput, PilotModel, PilotOutput};
pub use own_state::OwnState;

#[cfg(test)]
mod tests;
