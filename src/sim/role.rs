//! Per-aircraft roles in the closed loop (docs/simulation.md "Drone DAA"): who decides to maneuver and on what cue.
//! A crewed [`Role::Pilot`] follows the configuration's trigger (visual acquisition in the
//! study); a drone with [`Role::Daa`] responds to its own DAIDALUS alerts through its sensor
//! ([`DaaEquipment`]); [`Role::Off`] never responds.

use std::sync::Arc;

use crate::acquisition::limits::Rule;
use crate::acquisition::named_choice;
use crate::daa::Config as DaaConfig;

use super::sensor::SensorModel;

/// One aircraft's role (`roles = ["daa", "pilot"]` in an experiment, `--own-role`/`--int-role`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Role {
    /// A crewed pilot: `SimConfig::trigger` (the visual trigger in the study).
    #[default]
    Pilot,
    /// A drone's detect and avoid: `SimConfig::drone` (DAIDALUS through a sensor, then a remote
    /// pilot's delay or an automatic response).
    Daa,
    /// Never responds (the aircraft flies its script).
    Off,
}

named_choice!(Role { Pilot => "pilot", Daa => "daa", Off => "off" });

/// How a drone responds to a DAA alert.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DaaResponse {
    /// A remote pilot: the configuration's pilot model chooses the maneuver, `delay_s` after
    /// the alert.
    #[default]
    RemotePilot,
    /// An automatic response: the deterministic pilot model, from the alert's tick on
    /// (`delay_s` is not used).
    Automatic,
}

named_choice!(DaaResponse { RemotePilot => "remote-pilot", Automatic => "automatic" });

/// The DAA of every aircraft with [`Role::Daa`].
#[derive(Debug, Clone, PartialEq)]
pub struct DaaEquipment {
    /// DAIDALUS configuration; its alerter 1 is evaluated (choose another with
    /// [`DaaConfig::with_only_alerter`]).
    pub daa: Arc<DaaConfig>,
    /// What the DAA sees of the intruder.
    pub sensor: SensorModel,
    /// Remote pilot or automatic.
    pub response: DaaResponse,
    /// Remote pilot: delay from the alert to the first change in the commanded dynamics, s
    /// (counted as `SimConfig::delay_reference` counts the visual delay).
    pub delay_s: f64,
    /// The filtered alert level that starts the response (2 = corrective; the alert filter
    /// suppresses preventive alerts, 1).
    pub alert_level: u8,
}

impl DaaEquipment {
    /// Default filtered alert level that starts the response: corrective.
    pub const DEFAULT_ALERT_LEVEL: u8 = 2;
    /// Default remote-pilot delay, s (an assumption: the order of DO-365's 5 s pilot response
    /// plus the command link).
    pub const DEFAULT_DELAY_S: f64 = 10.0;

    /// Delay rule: finite, ≥ 0 s (key `daa_delay_s`).
    pub const DELAY_S: Rule = Rule::new("daa_delay_s", "a finite delay ≥ 0 s", |v| v.is_finite() && v >= 0.0);
    /// Alert-level rule: 1, 2 or 3 (key `alert_level`).
    pub const ALERT_LEVEL: Rule =
        Rule::new("alert_level", "an alert level 1, 2 or 3", |v| v == 1.0 || v == 2.0 || v == 3.0);

    /// A remote-pilot DAA with `daa`, `sensor` and the defaults above.
    pub fn remote_pilot(daa: Arc<DaaConfig>, sensor: SensorModel) -> Self {
        DaaEquipment {
            daa,
            sensor,
            response: DaaResponse::RemotePilot,
            delay_s: Self::DEFAULT_DELAY_S,
            alert_level: Self::DEFAULT_ALERT_LEVEL,
        }
    }

    /// Checks the sensor, the delay and the alert level by their rules.
    pub fn validate(&self) -> Result<(), crate::acquisition::limits::OutOfRange> {
        self.sensor.validate()?;
        Self::DELAY_S.check(self.delay_s)?;
        Self::ALERT_LEVEL.check(f64::from(self.alert_level))?;
        Ok(())
    }

    /// The delay the response uses: `delay_s` for a remote pilot, 0 for an automatic one.
    pub fn response_delay_s(&self) -> f64 {
        match self.response {
            DaaResponse::RemotePilot => self.delay_s,
            DaaResponse::Automatic => 0.0,
        }
    }
}
