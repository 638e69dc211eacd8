//! The experiment file's tables and keys (`docs/study.md`): every key carries its unit, unknown
//! keys are rejected (`deny_unknown_fields`), named parameters are typed (their spellings are
//! the types' `FromStr`/`Display`), and [`Fixed::defaults`] holds every default.

use serde::{Deserialize, Serialize};

use crate::acquisition::{Draw, Fov, PostAcquisition, ScanPreset, limits};
use crate::pilot::PilotMode;
use crate::sim::{DelayReference, See, SimConfig};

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
        }
    }
}
