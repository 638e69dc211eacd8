//! Aircraft state, commands and state rates (spec `avoidance.md` §4, `encounters.md` §1.8).

use crate::math::Real;
use crate::math::fast_trig::sin_cos;

/// Point-mass aircraft state `y = (v, N, E, h, ψ, θ, φ)`.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct AircraftState {
    /// Speed along the flight path, ft/s (airspeed, no wind).
    pub v_ftps: Real,
    /// North position, ft.
    pub n_ft: Real,
    /// East position, ft.
    pub e_ft: Real,
    /// Height (up), ft; AGL for the encounter models.
    pub h_ft: Real,
    /// Heading ψ, rad, clockwise from north, unwrapped.
    pub psi_rad: Real,
    /// Pitch θ (flight-path angle), rad, nose up positive.
    pub theta_rad: Real,
    /// Bank φ, rad, right wing down positive.
    pub phi_rad: Real,
}

impl AircraftState {
    /// Vertical speed `v·sin θ`, ft/s (the same sine as the point-mass rates,
    /// [`crate::math::fast_trig::sin_cos`]).
    pub fn vertical_speed_ftps(&self) -> Real {
        self.v_ftps * sin_cos(self.theta_rad).0
    }

    /// Horizontal speed `v·cos θ`, ft/s.
    pub fn horizontal_speed_ftps(&self) -> Real {
        self.v_ftps * sin_cos(self.theta_rad).1
    }
}

/// Vertical channel of a [`Command`] (DEGAS `dh_flag` / `ddh_flag` logic, `avoidance.md` §4 item 2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Vertical {
    /// Hold the current vertical rate (no flag, or both flags set).
    #[default]
    Hold,
    /// Track a vertical rate, ft/s (`dh_flag` only); clamped to ±`Limits::dh_max_ftps`.
    RateFtps(Real),
    /// Command a vertical acceleration, ft/s² (`ddh_flag` only).
    AccelFtps2(Real),
}

/// The commands the point-mass model uses.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Command {
    /// Vertical channel.
    pub vertical: Vertical,
    /// Longitudinal acceleration, ft/s² (0 when `dv_flag` is off).
    pub dv_ftps2: Real,
    /// Turn (heading) rate, rad/s, positive to the right (0 when `dpsi_flag` is off).
    pub dpsi_radps: Real,
}

impl Command {
    /// The nominal-script command: vertical rate ft/s, turn rate rad/s, acceleration ft/s².
    pub const fn scripted(dh_ftps: Real, dpsi_radps: Real, dv_ftps2: Real) -> Self {
        Self { vertical: Vertical::RateFtps(dh_ftps), dv_ftps2, dpsi_radps }
    }
}

/// State derivative `F(y, u)` (the DEGAS state-rate bus; surveillance reports `n/e/h_dot`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StateRates {
    /// dv/dt, ft/s².
    pub v_dot_ftps2: Real,
    /// dN/dt, ft/s.
    pub n_dot_ftps: Real,
    /// dE/dt, ft/s.
    pub e_dot_ftps: Real,
    /// dh/dt, ft/s.
    pub h_dot_ftps: Real,
    /// dψ/dt, rad/s.
    pub psi_dot_radps: Real,
    /// dθ/dt, rad/s.
    pub theta_dot_radps: Real,
    /// dφ/dt, rad/s.
    pub phi_dot_radps: Real,
}
