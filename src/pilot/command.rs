//! DEGAS "Format Maneuver As AircraftCommand" (avoidance.md §3.8) and the slow→fast rate
//! transition of §1 step 6.

use super::config::PilotConfig;
use super::model::PilotOutput;
use super::own_state::OwnState;
use crate::units::{RAD_PER_DEG, S_PER_MIN};
use std::f64::consts::PI;

/// The DEGAS `AircraftCommands` bus (20 elements, bus order of `pilot_commands.csv`). A field is
/// used by the dynamics only when its flag is set (avoidance.md §4: dh, dv, dpsi, ddh).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AircraftCommand {
    /// Altitude command active.
    pub h_flag: bool,
    /// Altitude, ft.
    pub h_ft: f64,
    /// Speed command active.
    pub v_flag: bool,
    /// Speed, ft/s.
    pub v_ftps: f64,
    /// Bank command active.
    pub phi_flag: bool,
    /// Bank, rad.
    pub phi_rad: f64,
    /// Vertical-rate command active.
    pub dh_flag: bool,
    /// Vertical rate, ft/s (up positive).
    pub dh_ftps: f64,
    /// Longitudinal-acceleration command active.
    pub dv_flag: bool,
    /// Longitudinal acceleration, ft/s².
    pub dv_ftps2: f64,
    /// Turn-rate command active.
    pub dpsi_flag: bool,
    /// Turn rate, rad/s (clockwise positive).
    pub dpsi_radps: f64,
    /// Vertical-acceleration command active.
    pub ddh_flag: bool,
    /// Vertical acceleration, ft/s².
    pub ddh_ftps2: f64,
    /// Pitch command active.
    pub theta_flag: bool,
    /// Pitch, rad.
    pub theta_rad: f64,
    /// Down-acceleration command active.
    pub ddz_flag: bool,
    /// Down acceleration, ft/s².
    pub ddz_ftps2: f64,
    /// Heading command active.
    pub psi_flag: bool,
    /// Heading, rad.
    pub psi_rad: f64,
}

impl AircraftCommand {
    /// The nominal script command (zero-order-hold event values, §4): dh, dv and dpsi active.
    pub fn nominal_script(dh_ftps: f64, dpsi_radps: f64, dv_ftps2: f64) -> Self {
        AircraftCommand {
            dh_flag: true,
            dh_ftps,
            dv_flag: true,
            dv_ftps2,
            dpsi_flag: true,
            dpsi_radps,
            ..Default::default()
        }
    }

    /// The 20 bus elements in bus order, flags as 0/1 (the columns of `pilot_commands.csv`).
    pub fn to_bus(&self) -> [f64; 20] {
        let b = |f: bool| if f { 1.0 } else { 0.0 };
        [
            b(self.h_flag),
            self.h_ft,
            b(self.v_flag),
            self.v_ftps,
            b(self.phi_flag),
            self.phi_rad,
            b(self.dh_flag),
            self.dh_ftps,
            b(self.dv_flag),
            self.dv_ftps2,
            b(self.dpsi_flag),
            self.dpsi_radps,
            b(self.ddh_flag),
            self.ddh_ftps2,
            b(self.theta_flag),
            self.theta_rad,
            b(self.ddz_flag),
            self.ddz_ftps2,
            b(self.psi_flag),
            self.psi_rad,
        ]
    }
}

/// The 1 Hz command formatter of one aircraft (§3.8). Holds the previous command and flag.
#[derive(Debug, Clone, Default)]
pub struct CommandFormatter {
    prev: AircraftCommand,
    prev_flag: bool,
}

impl CommandFormatter {
    /// A formatter that has not yet produced a command.
    pub fn new() -> Self {
        Self::default()
    }

    /// The command at tick t from the pilot outputs `out`, own true state at t, the nominal script
    /// command at t and the vertical rate of the parallel nominal ownship trajectory at t (ft/s,
    /// used for vertical maneuvers when `enable_vert_man` is off).
    ///
    /// - base = previous command if the previous tick's ManeuverFlag was set, else `nominal`;
    /// - turn: e = desired·(π/180) − ψ (wrapped, or the one-sided DEGAS wrap with the quirk),
    ///   dpsi = ω_max·clamp(e / settle, −1, 1) with ω_max = 3°/s, settle = 8°;
    /// - altitude (enable_vert_man): dh = ±v_max·clamp(|Δh| / 50 ft, 0, 1), + iff desired ≥ h,
    ///   v_max = 500 ft/min; otherwise dh = `nominal_dh_ftps`.
    pub fn format(
        &mut self,
        cfg: &PilotConfig,
        out: &PilotOutput,
        own: &OwnState,
        nominal: &AircraftCommand,
        nominal_dh_ftps: f64,
    ) -> AircraftCommand {
        let mut cmd = if self.prev_flag { self.prev } else { *nominal };
        if out.maneuver_flag {
            if let Some(turn) = &out.turn {
                // Conversions as x·(π/180): this reproduces the DEGAS commands bit for bit.
                let mut e = turn.desired_heading_deg * RAD_PER_DEG - own.psi_rad;
                if cfg.quirks.one_sided_heading_wrap {
                    if e.abs() > PI {
                        e += 2.0 * PI;
                    }
                } else if e.abs() > PI {
                    // Only out-of-range errors are wrapped, so in-range values stay bit-identical.
                    e = crate::math::wrap_rad_pi(e);
                }
                let rate = cfg.max_turn_rate_degps * RAD_PER_DEG;
                cmd.dpsi_flag = true;
                cmd.dpsi_radps = rate * (e / (cfg.turn_settle_deg * RAD_PER_DEG)).clamp(-1.0, 1.0);
            }
            if let Some(alt) = &out.altitude {
                cmd.dh_flag = true;
                cmd.dh_ftps = if cfg.enable_vert_man {
                    let dz = alt.desired_alt_ft - own.h_ft;
                    let sign = if alt.desired_alt_ft >= own.h_ft { 1.0 } else { -1.0 };
                    sign * cfg.max_vertical_rate_fpm / S_PER_MIN * (dz.abs() / cfg.climb_settle_ft).clamp(0.0, 1.0)
                } else {
                    nominal_dh_ftps
                };
            }
        }
        self.prev = cmd;
        self.prev_flag = out.maneuver_flag;
        cmd
    }
}

/// The slow→fast rate transition of avoidance.md §1 step 6: the 1 Hz tick whose outputs the
/// 10 Hz dynamics see at step n (t = n·0.1 s). Steps in [k+1, k+2) s see tick k; steps in [0, 1) s
/// see zeros (`None`). `steps_per_tick` = 10 for dt = 0.1 s.
pub fn held_tick(step_n: usize, steps_per_tick: usize) -> Option<usize> {
    (step_n / steps_per_tick).checked_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pilot::choice::TurnManeuver;

    #[test]
    fn rate_transition_delays_one_second() {
        assert_eq!(held_tick(0, 10), None);
        assert_eq!(held_tick(9, 10), None);
        assert_eq!(held_tick(10, 10), Some(0));
        assert_eq!(held_tick(979, 10), Some(96));
    }

    fn turn_to(deg: f64) -> PilotOutput {
        let t = TurnManeuver { t_s: 0.0, desired_heading_deg: deg, reference_heading_deg: 0.0, wc_level: 0 };
        PilotOutput { maneuver_flag: true, turn: Some(t), altitude: None }
    }

    #[test]
    fn turn_rate_law_and_wrap() {
        let cfg = PilotConfig::degas_integration_test();
        let nom = AircraftCommand::nominal_script(0.0, 0.0, 0.0);
        let own = OwnState { psi_rad: 0.0, h_ft: 1000.0, dh_ftps: 0.0 };
        let mut f = CommandFormatter::new();
        let c = f.format(&cfg, &turn_to(20.0), &own, &nom, 0.0);
        assert_eq!(c.dpsi_radps, 3.0 * RAD_PER_DEG);
        let c = f.format(&cfg, &turn_to(4.0), &own, &nom, 0.0);
        assert!((c.dpsi_radps - 1.5 * PI / 180.0).abs() < 1e-15);
        // Desired −170° from ψ = 175°: the short way is +15° (right). DEGAS one-sided wrap turns
        // −345°+360°: also right here; from ψ = −175° to desired 170° the DEGAS error is
        // 345° (> π) + 360° → full right, the short way is left.
        let own2 = OwnState { psi_rad: -175.0 * RAD_PER_DEG, ..own };
        let c = f.format(&cfg, &turn_to(170.0), &own2, &nom, 0.0);
        assert!(c.dpsi_radps < 0.0);
        let q = cfg.clone().with_quirks(crate::pilot::PilotQuirks::degas());
        let c = f.format(&q, &turn_to(170.0), &own2, &nom, 0.0);
        assert!(c.dpsi_radps > 0.0, "the DEGAS one-sided wrap turns the long way");
    }
}
