//! Point-mass aircraft dynamics at dt = 0.1 s, shared by encounter generation and the closed loop.
//!
//! * State ([`AircraftState`]): speed along the flight path `v_ftps`, DEGAS-style position
//!   `(n_ft, e_ft, h_ft)` (north, east, **up**), Euler attitude ψ (heading, clockwise from north,
//!   **not wrapped**), θ (flight-path pitch), φ (bank), rad.
//! * Commands ([`Command`]): vertical rate / vertical acceleration / hold, longitudinal
//!   acceleration, turn rate — the fields of the DEGAS `AircraftCommands` bus the dynamics use.
//! * Integrator ([`PointMass`]): explicit Euler, `y(n) = y(n−1) + dt·F(y(n−1), u(t_n))`, one
//!   function of the state and command ([`PointMass::rates`]) and a step that allocates nothing
//!   ([`PointMass::step`]). Two variants differ only in how the speed limits act
//!   ([`SpeedLimitMode`]):
//!   - [`PointMass::degas_basic`]: DEGAS `BasicAircraftDynamics` (spec `avoidance.md` §4) — the
//!     acceleration is clamped so that v stays in [v_min, v_max];
//!   - [`PointMass::em_core`]: em-core `run_dynamics_fast` (spec `encounters.md` §1.8) — the
//!     commanded acceleration is integrated and v is clamped to [v_min, v_max − 1e-6] afterwards.
//! * Scripts ([`ControlScript`]): the nominal event matrix `[t_s, dh_ftps, dpsi_radps, dv_ftps2]`
//!   as a zero-order hold (DEGAS `NominalTrajectory`); [`fly`] integrates a script.
//!
//! Departure from em-core: em-core advances its command index only on an exact float match of
//! the event time with `0.1·i`, which stalls on non-integer event times; here the schedule is a
//! zero-order hold with a 1e-9 s tolerance, identical for the integer-second scripts upstream
//! produces.
//!
//! ```
//! use seebeseen::dynamics::{AircraftState, ControlScript, PointMass, fly};
//! let ic = AircraftState { v_ftps: 165.0, h_ft: 600.0, ..AircraftState::default() };
//! let script = ControlScript::level();
//! let mut track = Vec::new();
//! fly(&PointMass::degas_basic(), &ic, &script, 1800, &mut track);
//! assert_eq!(track.len(), 1801);
//! assert!((track[1800].n_ft - 165.0 * 180.0).abs() < 1e-6);
//! ```

mod point_mass;
mod script;
mod state;

pub use point_mass::{DT_S, Limits, PointMass, SpeedLimitMode, TrigMemo};
pub use script::{ControlScript, ScriptCursor, ScriptError, ScriptRow, fly, fly_until};
pub use state::{AircraftState, Command, StateRates, Vertical};
