//! One configuration → [`SimConfig`]: the typed parameters of a mitigated run ([`Scenario`]),
//! their validation by each parameter's own rule, and the one construction of the closed loop
//! used by the study and by `seebeseen run` (with [`area_lookup`] and [`load_daa_config`]).

use std::path::Path;
use std::sync::Arc;

use super::StudyError;
use super::experiment::Experiment;
use super::grid::Configuration;
use super::sets::resolve_path;
use crate::acquisition::limits::{self, OutOfRange};
use crate::acquisition::{Draw, Fov, HazardParams, ObserverConfig, PostAcquisition, ScanPreset};
use crate::daa::Config as DaaConfig;
use crate::daa::builtin::BUILTIN_NONCOOP_LABEL;
use crate::daa::conf_file::{self, ConfError, ConfFileError};
use crate::io::{Located, Location};
use crate::look::{AreaLookup, PoleRows};
use crate::pilot::PilotMode;
use crate::sim::{DaaEquipment, DelayReference, Role, See, SimConfig, TriggerMode};
use crate::tables::{AirframeLibrary, LibraryError};

/// The parameters of one mitigated run (the scenario part of a [`Configuration`], or the
/// flags of `seebeseen run`).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// R, nmi ([`limits::VISUAL_RANGE_NMI`]).
    pub visual_range_nmi: f64,
    /// β, sr⁻¹·s⁻¹ ([`limits::BETA_PER_SR_S`]).
    pub beta_per_sr_s: f64,
    /// Alerted-search β, sr⁻¹·s⁻¹ ([`limits::BETA_ALERTED_PER_SR_S`]): a responding pilot
    /// searches with it from its first DAIDALUS alert on. `None`: β never switches (the study).
    pub beta_alerted_per_sr_s: Option<f64>,
    /// Scan.
    pub scan: ScanPreset,
    /// Field of view of the left seat (right seat mirrored).
    pub fov: Fov,
    /// Response delay after acquisition, s ([`SimConfig::RESPONSE_DELAY_S`]).
    pub delay_s: f64,
    /// What `delay_s` is counted to.
    pub delay_reference: DelayReference,
    /// Pilot-model mode.
    pub pilot: PilotMode,
    /// Who sees and maneuvers.
    pub see: See,
    /// After acquisition.
    pub post_acquisition: PostAcquisition,
    /// How each step's acquisition is drawn.
    pub acquisition_draw: Draw,
    /// Visual (the study) or DAIDALUS-alert trigger.
    pub trigger: TriggerMode,
    /// Run seed (pilot and acquisition streams).
    pub seed: u64,
    /// [ownship, intruder] roles.
    pub roles: [Role; 2],
    /// The DAA of an aircraft with the `daa` role (required by it).
    pub drone: Option<DaaEquipment>,
}

impl Scenario {
    /// The scenario of a grid configuration (visual trigger, no alerted search).
    pub fn of(c: &Configuration, seed: u64) -> Self {
        Scenario {
            visual_range_nmi: c.visual_range_nmi,
            beta_per_sr_s: c.beta_per_sr_s,
            beta_alerted_per_sr_s: None,
            scan: c.scan,
            fov: c.fov,
            delay_s: c.delay_s,
            delay_reference: c.delay_reference,
            pilot: c.pilot,
            see: c.see,
            post_acquisition: c.post_acquisition,
            acquisition_draw: c.acquisition_draw,
            trigger: TriggerMode::Visual,
            seed,
            roles: c.roles,
            drone: None,
        }
    }

    /// The scenario of a grid configuration whose drones have the DAA `base` with the
    /// configuration's sensor range and delay (where it sets them).
    pub fn of_with_drone(c: &Configuration, seed: u64, base: &DaaEquipment) -> Self {
        let mut drone = base.clone();
        if let Some(r) = c.sensor_range_nmi {
            drone.sensor.range_nmi = r;
        }
        if let Some(d) = c.daa_delay_s {
            drone.delay_s = d;
        }
        Scenario { drone: Some(drone), ..Scenario::of(c, seed) }
    }

    /// Checks R, β, the alerted β and the delay by their rules (the first value out of range).
    pub fn validate(&self) -> Result<(), OutOfRange> {
        limits::VISUAL_RANGE_NMI.check(self.visual_range_nmi)?;
        limits::BETA_PER_SR_S.check(self.beta_per_sr_s)?;
        if let Some(b) = self.beta_alerted_per_sr_s {
            limits::BETA_ALERTED_PER_SR_S.check(b)?;
        }
        SimConfig::RESPONSE_DELAY_S.check(self.delay_s)?;
        if let Some(d) = &self.drone {
            d.validate()?;
        }
        Ok(())
    }

    /// The observer of both pilots: hazard R and β (and alerted β), field of view, scan,
    /// post-acquisition behaviour, draw.
    pub fn observer(&self) -> ObserverConfig {
        ObserverConfig {
            hazard: HazardParams {
                beta_per_sr_s: self.beta_per_sr_s,
                beta_alerted_per_sr_s: self.beta_alerted_per_sr_s,
                visual_range_nmi: self.visual_range_nmi,
                ..Default::default()
            },
            fov: self.fov.field_of_view(),
            scan: self.scan.scan(),
            post: self.post_acquisition,
            draw: self.acquisition_draw,
            ..ObserverConfig::default()
        }
    }

    /// The validated closed-loop configuration: DAIDALUS `daa`, the ownship observes
    /// `intruder_area` and the intruder observes `ownship_area` (a drone with the `daa` role
    /// has no visual observer); pilot mode, trigger, who sees, delay, alerted search, seed,
    /// roles and the drone's DAA from the scenario.
    pub fn sim_config(
        &self,
        daa: Arc<DaaConfig>,
        ownship_area: Arc<AreaLookup>,
        intruder_area: Arc<AreaLookup>,
    ) -> Result<SimConfig, OutOfRange> {
        self.validate()?;
        let cfg = SimConfig::see_and_avoid(daa, self.observer(), [ownship_area, intruder_area])
            .with_pilot(self.pilot.params(), self.trigger);
        let mut visual = cfg.visual.clone();
        for (v, role) in visual.iter_mut().zip(self.roles) {
            if role == Role::Daa {
                *v = None;
            }
        }
        Ok(SimConfig {
            see: self.see,
            response_delay_s: self.delay_s,
            delay_reference: self.delay_reference,
            alerted_search: self.beta_alerted_per_sr_s.is_some(),
            seed: self.seed,
            roles: self.roles,
            drone: self.drone.clone().map(Arc::new),
            visual,
            ..cfg
        })
    }
}

/// The area lookup of `airframe` in `lib` (pole rows: row mean): the one construction used by
/// the study and `seebeseen run`.
pub fn area_lookup(lib: &AirframeLibrary, airframe: &str) -> Result<Arc<AreaLookup>, LibraryError> {
    Ok(Arc::new(AreaLookup::new(lib.get(airframe)?, PoleRows::RowMean)))
}

/// The DAIDALUS configuration and its label: the `.conf` file at `path`, a built-in one named
/// by its label (`builtin:noncoop`, `builtin:do365a`), or the built-in noncoop one (equal to
/// `DEGAS_noncoop.conf`) when `None`.
pub fn load_daa_config(path: Option<&Path>) -> Result<(Arc<DaaConfig>, String), ConfFileError> {
    if let Some(label) = path.and_then(Path::to_str).filter(|l| is_builtin_label(l)) {
        let c = DaaConfig::builtin_named(label)
            .ok_or_else(|| Located::new(Location::file(Path::new(label)), ConfError::UnknownBuiltin))?;
        return Ok((Arc::new(c), label.to_string()));
    }
    match path {
        Some(p) => Ok((Arc::new(conf_file::read(p)?), p.display().to_string())),
        None => Ok((Arc::new(DaaConfig::builtin_noncoop()), BUILTIN_NONCOOP_LABEL.to_string())),
    }
}

/// Whether a `daa_config` / `--daa-config` value names a built-in configuration rather than a
/// file (`builtin:…`; an unknown one is an error when loaded).
fn is_builtin_label(value: &str) -> bool {
    value.starts_with("builtin:")
}

/// The DAIDALUS configuration and its label: the file `daa_config` (relative to `base`), a
/// built-in label (`builtin:noncoop`, `builtin:do365a`), or the built-in noncoop one (equal to
/// `DEGAS_noncoop.conf`).
pub fn daa_config(exp: &Experiment, base: &Path) -> Result<(Arc<DaaConfig>, String), StudyError> {
    let path = exp
        .daa_config
        .as_deref()
        .map(|p| if is_builtin_label(p) { std::path::PathBuf::from(p) } else { resolve_path(base, p) });
    load_daa_config(path.as_deref()).map_err(|e| StudyError::DaaConfig(Box::new(e)))
}

/// The DAA of the experiment's drones (`[drone_daa]`, every default filled in) and the label
/// of its DAIDALUS configuration (`label#alerter`): the configuration reduced to its chosen
/// alerter, the preset sensor with the section's overrides, the response and alert level;
/// range and delay are the defaults until a configuration sets them.
pub fn drone_equipment(exp: &Experiment, base: &Path) -> Result<(DaaEquipment, String), StudyError> {
    let d = exp.drone_daa();
    let source = d.daa_config.as_deref().unwrap_or(super::experiment::DEFAULT_DRONE_DAA_CONFIG);
    let path = if is_builtin_label(source) { std::path::PathBuf::from(source) } else { resolve_path(base, source) };
    let alerter = d.alerter.unwrap_or(super::experiment::DEFAULT_DRONE_ALERTER);
    let (daa, label) = load_drone_daa_config(&path, alerter).map_err(|e| match e {
        DroneDaaError::Conf(e) => StudyError::DaaConfig(Box::new(e)),
        DroneDaaError::NoSuchAlerter { label, alerters, .. } => StudyError::Invalid {
            location: Location::file(Path::new(&label)).with_field("drone_daa.alerter".to_string()),
            message: format!(
                "alerter {alerter} does not exist (expected 1 ..= {alerters}, the configuration's alerters)"
            ),
        },
    })?;
    let equipment = DaaEquipment {
        daa,
        sensor: d.sensor_model(),
        response: d.response.unwrap_or_default(),
        delay_s: DaaEquipment::DEFAULT_DELAY_S,
        alert_level: d.alert_level.unwrap_or(DaaEquipment::DEFAULT_ALERT_LEVEL),
    };
    Ok((equipment, label))
}

/// Why [`load_drone_daa_config`] failed.
#[derive(Debug)]
pub enum DroneDaaError {
    /// The configuration could not be loaded.
    Conf(ConfFileError),
    /// It has no alerter `alerter` (1-based; it has `alerters`).
    NoSuchAlerter {
        /// The configuration's label.
        label: String,
        /// The alerter asked for.
        alerter: usize,
        /// How many it has.
        alerters: usize,
    },
}

/// A drone DAA's DAIDALUS configuration: the file or built-in label `path` reduced to its
/// alerter `alerter` ([`DaaConfig::with_only_alerter`]), and its label `<config>#<alerter>`.
pub fn load_drone_daa_config(path: &Path, alerter: usize) -> Result<(Arc<DaaConfig>, String), DroneDaaError> {
    let (full, label) = load_daa_config(Some(path)).map_err(DroneDaaError::Conf)?;
    match full.with_only_alerter(alerter) {
        Some(daa) => Ok((Arc::new(daa), format!("{label}#{alerter}"))),
        None => Err(DroneDaaError::NoSuchAlerter { label, alerter, alerters: full.alerters.len() }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        Scenario {
            visual_range_nmi: 3.0,
            beta_per_sr_s: 8500.0,
            beta_alerted_per_sr_s: None,
            scan: ScanPreset::Weighted,
            fov: Fov::Study,
            delay_s: 10.0,
            delay_reference: DelayReference::Maneuver,
            pilot: PilotMode::Stochastic,
            see: See::Both,
            post_acquisition: PostAcquisition::TrackWhileInFov,
            acquisition_draw: Draw::PerStep,
            trigger: TriggerMode::Visual,
            seed: 1,
            roles: [Role::Pilot; 2],
            drone: None,
        }
    }

    #[test]
    fn the_study_fov_by_name_or_by_angles_is_one_observer() {
        let custom = Scenario { fov: "120,80,15,17".parse().unwrap(), ..scenario() };
        assert_eq!(custom.observer(), scenario().observer());
        assert_ne!(Scenario { fov: Fov::Degas, ..scenario() }.observer(), scenario().observer());
    }

    #[test]
    fn each_parameter_is_checked_by_its_rule() {
        assert!(Scenario { visual_range_nmi: f64::INFINITY, ..scenario() }.validate().is_ok());
        let key = |s: Scenario| s.validate().unwrap_err().key;
        assert_eq!(key(Scenario { visual_range_nmi: 0.0, ..scenario() }), "visual_range_nmi");
        assert_eq!(key(Scenario { beta_per_sr_s: f64::NAN, ..scenario() }), "beta_per_sr_s");
        assert_eq!(key(Scenario { beta_alerted_per_sr_s: Some(-1.0), ..scenario() }), "beta_alerted_per_sr_s");
        assert_eq!(key(Scenario { delay_s: f64::INFINITY, ..scenario() }), "delay_s");
    }
}
