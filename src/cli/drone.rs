//! The drone flags of `seebeseen run` and `seebeseen trace` ([`DroneArgs`]): each aircraft's
//! role and the DAA of an aircraft with the `daa` role (DAIDALUS configuration and alerter,
//! sensor preset and overrides, response), the flags spelled as the experiment keys.

use std::path::PathBuf;

use seebeseen::sim::{DaaEquipment, DaaResponse, Role, SensorModel, SensorOverrides, SensorPreset};
use seebeseen::study::scenario::{DroneDaaError, load_drone_daa_config};

use super::choice::choice;

/// Default DAIDALUS configuration of the drone's DAA.
const DEFAULT_DRONE_DAA: &str = "builtin:do365a";

/// Roles and the drone's DAA.
#[derive(Debug, clap::Args, serde::Serialize)]
pub struct DroneArgs {
    /// Ownship role: pilot (crewed: --trigger), daa (a drone's detect and avoid), off.
    /// Default: daa when the encounter file's class for it is a drone, else pilot.
    #[arg(long, value_name = "ROLE", value_parser = choice::<Role>(Role::NAMES))]
    own_role: Option<Role>,
    /// Intruder role (as --own-role).
    #[arg(long, value_name = "ROLE", value_parser = choice::<Role>(Role::NAMES))]
    int_role: Option<Role>,
    /// The drone DAA's DAIDALUS configuration: a .conf file or a built-in label.
    #[arg(long, value_name = "FILE.conf", default_value = DEFAULT_DRONE_DAA)]
    drone_daa_config: PathBuf,
    /// Its alerter (1-based; 2 = DO-365A's DWC Phase II).
    #[arg(long, value_name = "N", default_value_t = 2)]
    drone_alerter: usize,
    /// Filtered alert level that starts the drone's response (2 = corrective).
    #[arg(long, value_name = "LEVEL", default_value_t = DaaEquipment::DEFAULT_ALERT_LEVEL)]
    alert_level: u8,
    /// Drone response: remote-pilot (after --daa-delay-s) or automatic.
    #[arg(long, value_name = "RESPONSE", default_value_t = DaaResponse::RemotePilot, value_parser = choice::<DaaResponse>(DaaResponse::NAMES))]
    daa_response: DaaResponse,
    /// Remote-pilot delay from the alert to the first change in the dynamics, s.
    #[arg(long, value_name = "S", default_value_t = DaaEquipment::DEFAULT_DELAY_S)]
    daa_delay_s: f64,
    /// Sensor preset (the defaults of the sensor flags below).
    #[arg(long, value_name = "PRESET", default_value_t = SensorPreset::Radar, value_parser = choice::<SensorPreset>(SensorPreset::NAMES))]
    sensor: SensorPreset,
    /// Sensor detection range, nmi (inf = unlimited). Default: the preset's.
    #[arg(long, value_name = "NMI")]
    sensor_range_nmi: Option<f64>,
    /// Field of regard, azimuth half-width off the heading, deg. Default: the preset's.
    #[arg(long, value_name = "DEG")]
    field_of_regard_az_deg: Option<f64>,
    /// Field of regard, elevation half-width, deg. Default: the preset's.
    #[arg(long, value_name = "DEG")]
    field_of_regard_el_deg: Option<f64>,
    /// Sensor update period, s. Default: the preset's.
    #[arg(long, value_name = "S")]
    update_period_s: Option<f64>,
    /// Sensor latency, s. Default: the preset's.
    #[arg(long, value_name = "S")]
    latency_s: Option<f64>,
}

impl DroneArgs {
    /// [ownship, intruder] roles: the flags, else `daa` for an aircraft that `drone` marks as
    /// flying a drone and `pilot` for the others.
    pub fn roles(&self, drone: [bool; 2]) -> [Role; 2] {
        let by_class = |i: usize| if drone[i] { Role::Daa } else { Role::Pilot };
        [self.own_role.unwrap_or_else(|| by_class(0)), self.int_role.unwrap_or_else(|| by_class(1))]
    }

    /// The sensor: the preset with the flags given.
    fn sensor_model(&self) -> SensorModel {
        let overrides = SensorOverrides {
            range_nmi: self.sensor_range_nmi,
            field_of_regard_az_deg: self.field_of_regard_az_deg,
            field_of_regard_el_deg: self.field_of_regard_el_deg,
            update_period_s: self.update_period_s,
            latency_s: self.latency_s,
        };
        SensorModel::preset_with(self.sensor, &overrides)
    }

    /// The drone's DAA and its configuration's label (`<config>#<alerter>`) when one of
    /// `roles` is `daa` (values checked later by the scenario's rules).
    pub fn equipment(&self, roles: [Role; 2]) -> anyhow::Result<Option<(DaaEquipment, String)>> {
        if !roles.contains(&Role::Daa) {
            return Ok(None);
        }
        let (daa, label) = load_drone_daa_config(&self.drone_daa_config, self.drone_alerter).map_err(|e| match e {
            DroneDaaError::Conf(e) => anyhow::Error::new(e),
            DroneDaaError::NoSuchAlerter { label, alerter, alerters } => {
                anyhow::anyhow!("--drone-alerter {alerter}: {label} has no such alerter (expected 1 ..= {alerters})")
            }
        })?;
        let equipment = DaaEquipment {
            daa,
            sensor: self.sensor_model(),
            response: self.daa_response,
            delay_s: self.daa_delay_s,
            alert_level: self.alert_level,
        };
        Ok(Some((equipment, label)))
    }
}
