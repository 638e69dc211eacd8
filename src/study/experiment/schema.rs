//! The experiment file's tables and keys (`docs/study.md`): every key carries its unit, unknown
//! keys are rejected (`deny_unknown_fields`), named parameters are typed (their spellings are
//! the types' `FromStr`/`Display`), and [`Fixed::defaults`] holds every default.

use serde::{Deserialize, Serialize};

use crate::acquisition::{Draw, Fov, PostAcquisition, ScanPreset, limits};
use crate::pilot::PilotMode;
use crate::sim::{
    DaaEquipment, DaaResponse, DelayReference, Role, See, SensorModel, SensorOverrides, SensorPreset, SimConfig,
};

/// Default bootstrap resamples B (avoidance.md §5.4: B ≥ 1000).
pub const DEFAULT_RESAMPLES: usize = 1000;
/// Default checkpoint size, encounters per chunk.
pub const DEFAULT_CHUNK: u64 = 1000;
/// The built-in area-table source name (the tables embedded in the binary).
pub const BUILTIN_AREA_SOURCE: &str = "seebeseen";
/// The second built-in area source: the DEGAS tables (`area_tables/degas/`, embedded; the
/// study paper's own). A declared `[[area_source]]` of this name replaces it.
pub const DEGAS_AREA_SOURCE: &str = "degas";

/// What the tables of an `[[area_source]]` layer over (its `over` key): a type at `path`
/// overrides the same type of the built-in set, every other type comes from that set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AreaBase {
    /// The built-in `seebeseen` tables (`area_tables/areas.bin`).
    Seebeseen,
    /// The built-in DEGAS tables (`area_tables/degas/`).
    Degas,
    /// Nothing: only the tables at `path` (a type missing there is an error).
    #[serde(rename = "none")]
    PathOnly,
}

/// How a set's encounters are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GeneratorKind {
    /// Built-in synthetic aircraft model on the set's geometry (no files; labelled synthetic).
    Synthetic,
    /// MIT LL em-model-manned-bayes model files (found in `model_dir`).
    MitLl,
}

/// One `[[encounter_set]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetSpec {
    /// Set name (e.g. "fixed-wing"); the `encounter_set` column.
    pub name: String,
    /// Slug prefix of its configuration ids (default: the name), `[a-z0-9_-]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub short: Option<String>,
    /// `synthetic` or `mit-ll`.
    pub generator: GeneratorKind,
    /// Geometry config: built-in `fixed-wing` / `rotary-wing` (configs/encounters/) or a TOML path
    /// (relative to the experiment file).
    pub encounter_config: String,
    /// Encounters in the set (ids 1..=count).
    pub count: u64,
    /// `mit-ll`: directory (or file) holding the model files (relative to the experiment file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_dir: Option<String>,
    /// Ownship airframe (ICAO); default from the class (c172 fixed-wing, r22 rotorcraft).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<String>,
    /// Intruder airframe (ICAO); default as for the ownship.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<String>,
    /// [ownship, intruder] roles (`pilot|daa|off`); default: `daa` for an aircraft that flies
    /// the drone model of the encounter config, else `pilot`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roles: Option<[Role; 2]>,
    /// This set's own axes (`[encounter_set.axes]`): each replaces the experiment's value of
    /// that parameter for this set (e.g. drone types and sensor ranges for a drone set only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<Axes>,
}

/// `[drone_daa]`: the DAA of every aircraft with the `daa` role (docs/study.md, "Drone DAA").
/// The swept parts, `sensor_range_nmi` and `daa_delay_s`, are parameters.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DroneDaaSpec {
    /// DAIDALUS configuration: a built-in label or a `.conf` path. Default `builtin:do365a`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub daa_config: Option<String>,
    /// Its alerter (1-based). Default 2 (DO-365A's DWC Phase II: 1500 ft, 450 ft, no τ).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alerter: Option<usize>,
    /// Filtered alert level that starts the response (1–3). Default 2 (corrective).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alert_level: Option<u8>,
    /// `remote-pilot` (the configuration's pilot model after `daa_delay_s`) or `automatic`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub response: Option<DaaResponse>,
    /// Sensor preset (`none|adsb|radar`), the defaults of the keys below. Default radar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor: Option<SensorPreset>,
    /// Field of regard, azimuth half-width off the heading, deg (0–180).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field_of_regard_az_deg: Option<f64>,
    /// Field of regard, elevation half-width, deg (0–90).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field_of_regard_el_deg: Option<f64>,
    /// Sensor update period, s (> 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub update_period_s: Option<f64>,
    /// Sensor latency, s (≥ 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latency_s: Option<f64>,
}

/// Default alerter of the drone's DAIDALUS configuration (DO-365A's DWC Phase II).
pub const DEFAULT_DRONE_ALERTER: usize = 2;
/// Default DAIDALUS configuration of the drone.
pub const DEFAULT_DRONE_DAA_CONFIG: &str = "builtin:do365a";

impl DroneDaaSpec {
    /// Every default filled in (the preset's sensor values where not given).
    pub fn normalised(&self) -> DroneDaaSpec {
        let preset = self.sensor_model();
        DroneDaaSpec {
            daa_config: Some(self.daa_config.clone().unwrap_or_else(|| DEFAULT_DRONE_DAA_CONFIG.into())),
            alerter: Some(self.alerter.unwrap_or(DEFAULT_DRONE_ALERTER)),
            alert_level: Some(self.alert_level.unwrap_or(DaaEquipment::DEFAULT_ALERT_LEVEL)),
            response: Some(self.response.unwrap_or_default()),
            sensor: Some(self.sensor.unwrap_or_default()),
            field_of_regard_az_deg: Some(self.field_of_regard_az_deg.unwrap_or(preset.field_of_regard_az_deg)),
            field_of_regard_el_deg: Some(self.field_of_regard_el_deg.unwrap_or(preset.field_of_regard_el_deg)),
            update_period_s: Some(self.update_period_s.unwrap_or(preset.update_period_s)),
            latency_s: Some(self.latency_s.unwrap_or(preset.latency_s)),
        }
    }

    /// The sensor: the preset's values overridden by the keys given (range: the preset's).
    pub fn sensor_model(&self) -> SensorModel {
        let overrides = SensorOverrides {
            range_nmi: None,
            field_of_regard_az_deg: self.field_of_regard_az_deg,
            field_of_regard_el_deg: self.field_of_regard_el_deg,
            update_period_s: self.update_period_s,
            latency_s: self.latency_s,
        };
        SensorModel::preset_with(self.sensor.unwrap_or_default(), &overrides)
    }
}

/// `[requirement]`: the constants of the drone requirement (paper §VI, equations 2–3), used by
/// the report's "Drone DAA requirement" section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RequirementSpec {
    /// ASTM F3442's NMAC risk-ratio limit (0.30).
    #[serde(default = "default_rr_limit")]
    pub rr_limit: f64,
    /// P(MAC | NMAC) of two crewed aircraft (0.025, the study).
    #[serde(default = "default_p_crewed")]
    pub p_mac_given_nmac_crewed: f64,
    /// P(MAC | NMAC) of a small drone against a crewed aircraft, [high, low] (0.001, 0.0006).
    #[serde(default = "default_p_drone")]
    pub p_mac_given_nmac_drone: [f64; 2],
}

fn default_rr_limit() -> f64 {
    0.30
}
fn default_p_crewed() -> f64 {
    0.025
}
fn default_p_drone() -> [f64; 2] {
    [0.001, 0.0006]
}

impl Default for RequirementSpec {
    fn default() -> Self {
        RequirementSpec {
            rr_limit: default_rr_limit(),
            p_mac_given_nmac_crewed: default_p_crewed(),
            p_mac_given_nmac_drone: default_p_drone(),
        }
    }
}

/// One `[[area_source]]`: a DEGAS-format table directory (or CSV / areas.bin) under a name,
/// layered over a built-in set ([`AreaSourceSpec::base`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaSourceSpec {
    /// Name used by the `area_source` axis (not `seebeseen`, which is built in; `degas`
    /// replaces the built-in DEGAS tables with the tables at `path`).
    pub name: String,
    /// Path (relative to the experiment file).
    pub path: String,
    /// What the tables at `path` layer over; default [`AreaSourceSpec::default_base`]. Left
    /// out of the normalised experiment when it is the default (so experiments written
    /// before the key existed keep their hash).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub over: Option<AreaBase>,
}

impl AreaSourceSpec {
    /// What the tables layer over: `over`, else [`AreaSourceSpec::default_base`].
    pub fn base(&self) -> AreaBase {
        self.over.unwrap_or_else(|| self.default_base())
    }

    /// The default of `over`: nothing for a declared `degas` (a whole DEGAS table set that
    /// replaces the built-in one, as before the key existed), the built-in `seebeseen` tables
    /// for any other name.
    pub fn default_base(&self) -> AreaBase {
        if self.name == DEGAS_AREA_SOURCE { AreaBase::PathOnly } else { AreaBase::Seebeseen }
    }
}

/// Single-valued parameters (`[fixed]`); every key may instead be an axis.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fixed {
    /// Meteorological visual range R, nmi (> 0, `inf` allowed). Default 3 (the VFR minimum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub visual_range_nmi: Option<f64>,
    /// Search effectiveness β, sr⁻¹·s⁻¹ (≥ 0). Default 17000.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_per_sr_s: Option<f64>,
    /// Scan (`acquisition::ScanPreset`). Default none (the whole field of view).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scan: Option<ScanPreset>,
    /// Field of view (`study|degas|unlimited` or `LEFT,RIGHT,UP,DOWN` degrees). Default study.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<Fov>,
    /// Response delay after acquisition, s (≥ 0), counted to `delay_reference`. Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_s: Option<f64>,
    /// What `delay_s` is counted to (`maneuver|pilot-output`). Default maneuver.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_reference: Option<DelayReference>,
    /// Ownship airframe for every set (overrides the class default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<String>,
    /// Intruder airframe for every set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<String>,
    /// Area-table source name: `seebeseen`, `degas` (both built in) or a declared
    /// `[[area_source]]`. Default `seebeseen`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area_source: Option<String>,
    /// Pilot model (`stochastic|deterministic`). Default stochastic.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pilot: Option<PilotMode>,
    /// Who sees and maneuvers (`none|own|int|both`). Default both.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub see: Option<See>,
    /// After acquisition (`latch|track-while-in-fov`). Default latch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub post_acquisition: Option<PostAcquisition>,
    /// Acquisition draw (`per-step|degas-cumulative`). Default per-step (the correct one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acquisition_draw: Option<Draw>,
    /// Drone DAA sensor detection range, nmi (≥ 0, `inf` allowed). Default: the `[drone_daa]`
    /// sensor preset's. Used by sets with a `daa` role only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_range_nmi: Option<f64>,
    /// Drone remote-pilot delay from the alert, s (≥ 0). Default 10. Sets with a `daa` role only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub daa_delay_s: Option<f64>,
}

/// Multi-valued parameters (`[axes]`): the grid is their Cartesian product per set.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axes {
    /// R values, nmi.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub visual_range_nmi: Option<Vec<f64>>,
    /// β values, sr⁻¹·s⁻¹.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_per_sr_s: Option<Vec<f64>>,
    /// Scan patterns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scan: Option<Vec<ScanPreset>>,
    /// Fields of view.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<Vec<Fov>>,
    /// Response delays, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_s: Option<Vec<f64>>,
    /// Delay references.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_reference: Option<Vec<DelayReference>>,
    /// Ownship airframes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<Vec<String>>,
    /// Intruder airframes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<Vec<String>>,
    /// Area-table sources.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area_source: Option<Vec<String>>,
    /// Pilot modes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pilot: Option<Vec<PilotMode>>,
    /// Who sees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub see: Option<Vec<See>>,
    /// Post-acquisition behaviours.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub post_acquisition: Option<Vec<PostAcquisition>>,
    /// Acquisition draws.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acquisition_draw: Option<Vec<Draw>>,
    /// Drone DAA sensor ranges, nmi.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_range_nmi: Option<Vec<f64>>,
    /// Drone remote-pilot delays, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub daa_delay_s: Option<Vec<f64>>,
    /// Subset of the declared encounter sets (default: all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub encounter_set: Option<Vec<String>>,
}

impl Fixed {
    /// The default of every parameter (what an experiment that does not set it runs); no
    /// airframes (they default per set, from its classes).
    pub fn defaults() -> Fixed {
        Fixed {
            visual_range_nmi: Some(limits::STUDY_VISUAL_RANGE_NMI),
            beta_per_sr_s: Some(limits::DEFAULT_BETA_PER_SR_S),
            scan: Some(ScanPreset::default()),
            fov: Some(Fov::default()),
            delay_s: Some(SimConfig::DEFAULT_RESPONSE_DELAY_S),
            delay_reference: Some(DelayReference::default()),
            ownship: None,
            intruder: None,
            area_source: Some(BUILTIN_AREA_SOURCE.to_string()),
            pilot: Some(PilotMode::default()),
            see: Some(See::default()),
            post_acquisition: Some(PostAcquisition::default()),
            acquisition_draw: Some(Draw::default()),
            sensor_range_nmi: None,
            daa_delay_s: None,
        }
    }
}

impl Axes {
    /// The keys of the axes given.
    pub fn keys(&self) -> Vec<&'static str> {
        let given = [
            ("visual_range_nmi", self.visual_range_nmi.is_some()),
            ("beta_per_sr_s", self.beta_per_sr_s.is_some()),
            ("scan", self.scan.is_some()),
            ("fov", self.fov.is_some()),
            ("delay_s", self.delay_s.is_some()),
            ("delay_reference", self.delay_reference.is_some()),
            ("ownship", self.ownship.is_some()),
            ("intruder", self.intruder.is_some()),
            ("area_source", self.area_source.is_some()),
            ("pilot", self.pilot.is_some()),
            ("see", self.see.is_some()),
            ("post_acquisition", self.post_acquisition.is_some()),
            ("acquisition_draw", self.acquisition_draw.is_some()),
            ("sensor_range_nmi", self.sensor_range_nmi.is_some()),
            ("daa_delay_s", self.daa_delay_s.is_some()),
            ("encounter_set", self.encounter_set.is_some()),
        ];
        given.into_iter().filter(|(_, g)| *g).map(|(k, _)| k).collect()
    }

    /// These axes with `over`'s axes in their place where `over` has them (a set's axes).
    pub fn overlaid(&self, over: Option<&Axes>) -> Axes {
        let Some(o) = over else { return self.clone() };
        fn pick<T: Clone>(a: &Option<T>, b: &Option<T>) -> Option<T> {
            b.clone().or_else(|| a.clone())
        }
        Axes {
            visual_range_nmi: pick(&self.visual_range_nmi, &o.visual_range_nmi),
            beta_per_sr_s: pick(&self.beta_per_sr_s, &o.beta_per_sr_s),
            scan: pick(&self.scan, &o.scan),
            fov: pick(&self.fov, &o.fov),
            delay_s: pick(&self.delay_s, &o.delay_s),
            delay_reference: pick(&self.delay_reference, &o.delay_reference),
            ownship: pick(&self.ownship, &o.ownship),
            intruder: pick(&self.intruder, &o.intruder),
            area_source: pick(&self.area_source, &o.area_source),
            pilot: pick(&self.pilot, &o.pilot),
            see: pick(&self.see, &o.see),
            post_acquisition: pick(&self.post_acquisition, &o.post_acquisition),
            acquisition_draw: pick(&self.acquisition_draw, &o.acquisition_draw),
            sensor_range_nmi: pick(&self.sensor_range_nmi, &o.sensor_range_nmi),
            daa_delay_s: pick(&self.daa_delay_s, &o.daa_delay_s),
            encounter_set: self.encounter_set.clone(),
        }
    }
}
