//! The own aircraft's true state as the pilot reads it at a tick (spec `avoidance.md` §3.1):
//! the input of the maneuver choice ([`super::choice`]), the model ([`super::model`]) and
//! the command formatter ([`super::command`]).

/// The own true state the pilot reads at a tick (§3.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OwnState {
    /// Heading, rad, clockwise from north, **unwrapped** (as integrated by the dynamics).
    pub psi_rad: f64,
    /// Altitude, ft.
    pub h_ft: f64,
    /// Vertical rate, ft/s (up positive).
    pub dh_ftps: f64,
}
