//! Encounter-set configuration: the TOML schema (unit-suffixed keys; `docs/encounters.md`), its
//! parsing and the built-in synthetic set. [`super::resolve`] turns a configuration into a
//! generator.

use std::path::Path;

use super::bayes::{DbnSemantics, ZeroColumnPolicy};
use super::drone::{DRONE, DroneModel};
use super::filter::FilterMode;
use super::pairing::TcaCheck;
use super::screen::VmdScreen;
use super::synthetic::SyntheticModel;
use super::weight::EllipticArgument;
use crate::io::{Located, Location};
use crate::math::Real;

/// A configuration problem (wrapped in [`Located`] with the file and key).
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// TOML syntax or schema error.
    #[error("{0}")]
    Toml(String),
    /// A value out of range or inconsistent.
    #[error("{0}")]
    Invalid(String),
    /// A model file could not be found.
    #[error("model file {name:?} not found (looked in: {looked}); pass --model PATH or run `seebeseen models fetch`")]
    ModelNotFound {
        /// The configured file name.
        name: String,
        /// Places searched.
        looked: String,
    },
    /// A model file has another checksum than the config pins.
    #[error("{0}")]
    Checksum(String),
    /// A model file failed to parse.
    #[error(transparent)]
    Model(Box<Located<super::model_file::ModelFileError>>),
}

/// One aircraft role.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AircraftConfig {
    /// Model file name (searched in `--model` paths and next to the config), `"synthetic"` or
    /// `"drone"` (the built-in models).
    pub model: String,
    /// Pinned sha256 of the model file (optional).
    #[serde(default)]
    pub model_sha256: Option<String>,
    /// Aircraft class label written to the encounter file.
    pub class: String,
    /// Preset geographic domain G (1-based; tool default 1 = CONUS).
    #[serde(default = "one")]
    pub preset_g: usize,
    /// Preset airspace class A (1-based; tool default 4 = other).
    #[serde(default = "four")]
    pub preset_a: usize,
    /// Altitude range per layer L, ft AGL (tool `altLayers`).
    #[serde(default = "default_layers")]
    pub alt_layers_ft: Vec<[Real; 2]>,
    /// Filter: minimum height, ft AGL.
    #[serde(default)]
    pub min_alt_ft: Option<Real>,
    /// Filter: maximum height, ft AGL.
    #[serde(default)]
    pub max_alt_ft: Option<Real>,
    /// Filter: minimum speed, kt.
    #[serde(default)]
    pub min_speed_kt: Option<Real>,
    /// Filter: maximum speed, kt.
    #[serde(default)]
    pub max_speed_kt: Option<Real>,
    /// Dynamic-network semantics ("markov" or "head-compat").
    #[serde(default)]
    pub dbn: DbnSemantics,
    /// All-zero count column policy ("redraw", "first-bin", "hold").
    #[serde(default)]
    pub zero_column: ZeroColumnPolicy,
    /// Round the initial height of level aircraft (initial ḣ = 0) to 500 ft, ties (remainder
    /// = 250 ft) down (spec §1.7 step 2; the tool's `quantize…Alt500`, off by default).
    /// Model files only.
    #[serde(default, skip_serializing_if = "is_false")]
    pub quantize_alt_500: bool,
    /// Parameters of the synthetic model (used when `model = "synthetic"`).
    #[serde(default)]
    pub synthetic: Option<SyntheticModel>,
    /// Parameters of the drone model (used when `model = "drone"`; default [`DroneModel::default`]).
    /// Not written when absent, so the echo (and hash) of the other configs is unchanged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drone: Option<DroneModel>,
}

impl AircraftConfig {
    /// True when this role flies the built-in drone model.
    pub fn is_drone(&self) -> bool {
        self.model == DRONE
    }
}

fn is_default_screen(s: &VmdScreen) -> bool {
    *s == VmdScreen::default()
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn one() -> usize {
    1
}
fn four() -> usize {
    4
}
fn default_layers() -> Vec<[Real; 2]> {
    vec![[50.0, 500.0], [500.0, 1200.0], [1200.0, 3000.0], [3000.0, 5000.0]]
}

/// An encounter set.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncounterConfig {
    /// Set name.
    pub name: String,
    /// Duration T, s (integer).
    pub duration_s: u32,
    /// Designed CPA time, s (integer, < duration).
    pub t_cpa_s: u32,
    /// Minimum initial horizontal range, nmi (study: 3.5).
    pub min_initial_range_nmi: Real,
    /// Half-width of the nominal uniform HMD, nmi (tool: 10).
    #[serde(default = "ten")]
    pub max_hmd_nmi: Real,
    /// HMD proposal edges, signed ft.
    pub hmd_edges_ft: Vec<Real>,
    /// HMD proposal proportions per bin.
    pub hmd_proportions: Vec<Real>,
    /// VMD edges (intruder − ownship), ft.
    pub vmd_edges_ft: Vec<Real>,
    /// VMD proportions per bin (acceptance multipliers).
    pub vmd_proportions: Vec<Real>,
    /// "whole-encounter", "at-cpa" or "off".
    #[serde(default)]
    pub filter_mode: FilterMode,
    /// Mismatch tolerance on HMD, ft.
    #[serde(default = "five_hundred")]
    pub hmd_tolerance_ft: Real,
    /// Mismatch tolerance on VMD, ft.
    #[serde(default = "twenty")]
    pub vmd_tolerance_ft: Real,
    /// "seconds" or "index-compat".
    #[serde(default)]
    pub tca_check: TcaCheck,
    /// Margin of the seconds TCA check, s.
    #[serde(default = "one_f")]
    pub tca_margin_s: Real,
    /// "exact" (E(m = k²)) or "compat" (E(m = k)).
    #[serde(default)]
    pub elliptic: EllipticArgument,
    /// Trials per encounter before stopping with an error.
    #[serde(default = "max_trials")]
    pub max_trials: u64,
    /// Pre-flight VMD screen: "bounded" (default) or "off" (docs/encounters.md, Performance).
    #[serde(default, skip_serializing_if = "is_default_screen")]
    pub vmd_screen: VmdScreen,
    /// Ownship.
    pub ownship: AircraftConfig,
    /// Intruder.
    pub intruder: AircraftConfig,
}

fn ten() -> Real {
    10.0
}
fn five_hundred() -> Real {
    500.0
}
fn twenty() -> Real {
    20.0
}
fn one_f() -> Real {
    1.0
}
fn max_trials() -> u64 {
    20_000
}

/// The model name that selects the built-in synthetic model.
pub const SYNTHETIC: &str = "synthetic";

impl EncounterConfig {
    /// Parses TOML; errors carry the line of the offending key.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self, Located<ConfigError>> {
        toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let mut loc = Location::file(path);
            loc.line = line;
            Located::new(loc, ConfigError::Toml(e.message().to_string()))
        })
    }

    /// Reads a TOML file.
    pub fn read(path: &Path) -> Result<Self, Located<ConfigError>> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Located::new(Location::file(path), ConfigError::Invalid(format!("cannot read: {e}"))))?;
        Self::from_toml(&text, path)
    }

    /// The built-in synthetic set: the study's geometry (fixed-wing config) with the synthetic
    /// aircraft model for both roles. Needs no files; every output is labelled synthetic.
    pub fn builtin_synthetic() -> Self {
        let ac = |role: &str| AircraftConfig {
            model: SYNTHETIC.into(),
            model_sha256: None,
            class: format!("synthetic-{role}"),
            preset_g: 1,
            preset_a: 4,
            alt_layers_ft: default_layers(),
            min_alt_ft: Some(200.0),
            max_alt_ft: Some(4000.0),
            min_speed_kt: Some(60.0),
            max_speed_kt: Some(250.0),
            dbn: DbnSemantics::Markov,
            zero_column: ZeroColumnPolicy::Redraw,
            quantize_alt_500: false,
            synthetic: Some(SyntheticModel::default()),
            drone: None,
        };
        Self {
            name: "builtin-synthetic".into(),
            duration_s: 220,
            t_cpa_s: 180,
            min_initial_range_nmi: 3.5,
            max_hmd_nmi: 10.0,
            hmd_edges_ft: vec![-2000.0, -500.0, 500.0, 2000.0],
            hmd_proportions: vec![1.0, 1.0, 1.0],
            vmd_edges_ft: vec![-450.0, -100.0, 100.0, 450.0],
            vmd_proportions: vec![1.0, 1.0, 1.0],
            filter_mode: FilterMode::WholeEncounter,
            hmd_tolerance_ft: 500.0,
            vmd_tolerance_ft: 20.0,
            tca_check: TcaCheck::Seconds,
            tca_margin_s: 1.0,
            elliptic: EllipticArgument::Exact,
            max_trials: 20_000,
            vmd_screen: VmdScreen::Bounded,
            ownship: ac("ownship"),
            intruder: ac("intruder"),
        }
    }

    /// True when any role uses the synthetic model.
    pub fn is_synthetic(&self) -> bool {
        self.ownship.model == SYNTHETIC || self.intruder.model == SYNTHETIC
    }

    /// The role config of aircraft `aircraft` (0 = ownship, 1 = intruder, as in the encounter
    /// records); `None` for any other index.
    pub fn aircraft(&self, aircraft: usize) -> Option<&AircraftConfig> {
        [&self.ownship, &self.intruder].get(aircraft).copied()
    }

    /// True when aircraft `aircraft` (0 = ownship, 1 = intruder) flies the built-in drone model;
    /// false for any other index.
    pub fn flies_drone(&self, aircraft: usize) -> bool {
        self.aircraft(aircraft).is_some_and(AircraftConfig::is_drone)
    }
}
