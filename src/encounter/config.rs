//! Encounter-set configuration (TOML, unit-suffixed keys; `docs/encounters.md`) and its
//! resolution into a [`Generator`] (models loaded, sha256 checked, bins validated).

use std::path::{Path, PathBuf};

use super::aircraft::AircraftModel;
use super::bayes::{BayesSampler, DbnSemantics, ZeroColumnPolicy};
use super::embedded::{EMBEDDED_MODELS, embedded_label, embedded_model};
use super::filter::{AircraftFilter, FilterMode};
use super::format::ModelProvenance;
use super::generate::Generator;
use super::model_file::EncounterModel;
use super::pairing::{PairingConfig, TcaCheck};
use super::screen::VmdScreen;
use super::synthetic::SyntheticModel;
use super::weight::{Bins, EllipticArgument};
use crate::io::{Located, Location};
use crate::math::Real;
use crate::units::encounter::FT_PER_NMI;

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
    /// Model file name (searched in `--model` paths and next to the config), or `"synthetic"`.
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

    /// True when both roles use the synthetic model.
    pub fn is_synthetic(&self) -> bool {
        self.ownship.model == SYNTHETIC || self.intruder.model == SYNTHETIC
    }

    /// Validates and loads the models: `model_paths` are files (matched by file name) or
    /// directories searched for the configured names; `config_dir` is searched last.
    pub fn resolve(
        &self,
        path: &Path,
        model_paths: &[PathBuf],
        config_dir: Option<&Path>,
    ) -> Result<Generator, Located<ConfigError>> {
        let bad =
            |key: &str, msg: String| Located::new(Location::file(path).with_field(key), ConfigError::Invalid(msg));
        if self.duration_s == 0 || self.t_cpa_s == 0 || self.t_cpa_s >= self.duration_s || self.duration_s > 3600 {
            return Err(bad(
                "t_cpa_s",
                format!(
                    "t_cpa_s {} / duration_s {} (expected 0 < t_cpa_s < duration_s ≤ 3600)",
                    self.t_cpa_s, self.duration_s
                ),
            ));
        }
        let hmd = Bins::new(&self.hmd_edges_ft, &self.hmd_proportions).map_err(|m| bad("hmd_edges_ft", m))?;
        let vmd = Bins::new(&self.vmd_edges_ft, &self.vmd_proportions).map_err(|m| bad("vmd_edges_ft", m))?;
        let max_hmd_ft = self.max_hmd_nmi * FT_PER_NMI;
        if max_hmd_ft.is_nan() || max_hmd_ft <= 0.0 || self.hmd_edges_ft.iter().any(|e| e.abs() > max_hmd_ft) {
            return Err(bad(
                "max_hmd_nmi",
                format!("{} nmi (expected > 0 and covering the HMD edges)", self.max_hmd_nmi),
            ));
        }
        if self.min_initial_range_nmi.is_nan() || self.min_initial_range_nmi < 0.0 {
            return Err(bad("min_initial_range_nmi", format!("{} (expected ≥ 0 nmi)", self.min_initial_range_nmi)));
        }
        for (k, v) in [
            ("hmd_tolerance_ft", self.hmd_tolerance_ft),
            ("vmd_tolerance_ft", self.vmd_tolerance_ft),
            ("tca_margin_s", self.tca_margin_s),
        ] {
            if v.is_nan() || v < 0.0 {
                return Err(bad(k, format!("{v} (expected ≥ 0)")));
            }
        }
        if self.max_trials == 0 {
            return Err(bad("max_trials", "0 (expected ≥ 1)".into()));
        }
        let mut models = Vec::new();
        let mut filters = Vec::new();
        let mut provenance = Vec::new();
        for (role, ac) in [("ownship", &self.ownship), ("intruder", &self.intruder)] {
            let key = |k: &str| format!("{role}.{k}");
            let f =
                AircraftFilter { alt_ft: [ac.min_alt_ft, ac.max_alt_ft], speed_kt: [ac.min_speed_kt, ac.max_speed_kt] };
            for (k, r) in [("min_alt_ft", f.alt_ft), ("min_speed_kt", f.speed_kt)] {
                if let [Some(lo), Some(hi)] = r {
                    if lo.is_nan() || hi.is_nan() || lo > hi {
                        return Err(bad(&key(k), format!("range [{lo}, {hi}] is empty: no encounter can pass")));
                    }
                }
            }
            if ac.model == SYNTHETIC {
                if ac.quantize_alt_500 {
                    return Err(bad(
                        &key("quantize_alt_500"),
                        "true with the synthetic model (expected false: quantisation applies to model files only)"
                            .into(),
                    ));
                }
                let s = ac.synthetic.clone().unwrap_or_default();
                s.validate().map_err(|m| bad(&key("synthetic"), m))?;
                models.push(AircraftModel::Synthetic(s));
                provenance.push(ModelProvenance {
                    role: role.into(),
                    class: ac.class.clone(),
                    file: "builtin-synthetic".into(),
                    sha256: String::new(),
                    embedded: false,
                });
            } else {
                let found = find_model(&ac.model, model_paths, config_dir)
                    .map_err(|e| Located::new(Location::file(path).with_field(key("model")), e))?;
                let (model, file, embedded) = match found {
                    Found::File(p) => (EncounterModel::read(&p), p, false),
                    Found::Embedded(bytes) => {
                        let label = PathBuf::from(embedded_label(&ac.model));
                        (EncounterModel::from_bytes(bytes, &label), label, true)
                    }
                };
                let model = model.map_err(|e| {
                    Located::new(Location::file(path).with_field(key("model")), ConfigError::Model(Box::new(e)))
                })?;
                if let Some(pin) = &ac.model_sha256 {
                    if !pin.eq_ignore_ascii_case(&model.sha256) {
                        return Err(Located::new(
                            Location::file(path).with_field(key("model_sha256")),
                            ConfigError::Checksum(format!(
                                "{}: sha256 {} differs from the pinned {pin}",
                                file.display(),
                                model.sha256
                            )),
                        ));
                    }
                }
                provenance.push(ModelProvenance {
                    role: role.into(),
                    class: ac.class.clone(),
                    file: ac.model.clone(),
                    sha256: model.sha256.clone(),
                    embedded,
                });
                let s = BayesSampler::new(
                    model,
                    ac.preset_g,
                    ac.preset_a,
                    ac.alt_layers_ft.clone(),
                    ac.dbn,
                    ac.zero_column,
                )
                .map_err(|e| bad(&key("model"), e.to_string()))?
                .with_quantized_altitude(ac.quantize_alt_500);
                models.push(AircraftModel::Bayes(Box::new(s)));
            }
            filters.push(f);
        }
        let pairing = PairingConfig {
            duration_s: self.duration_s,
            t_cpa_s: self.t_cpa_s,
            hmd,
            vmd,
            max_hmd_ft,
            min_r0_ft: self.min_initial_range_nmi * FT_PER_NMI,
            filters: [filters[0], filters[1]],
            filter_mode: self.filter_mode,
            hmd_tolerance_ft: self.hmd_tolerance_ft,
            vmd_tolerance_ft: self.vmd_tolerance_ft,
            elliptic: self.elliptic,
            tca_check: self.tca_check,
            tca_margin_s: self.tca_margin_s,
            max_trials: self.max_trials,
            vmd_screen: self.vmd_screen,
        };
        let mut it = models.into_iter();
        let (Some(m0), Some(m1)) = (it.next(), it.next()) else {
            return Err(bad("ownship", "internal: two models expected".into()));
        };
        let echo = serde_json::to_value(self).unwrap_or(serde_json::Value::Null);
        let name = if self.is_synthetic() && !self.name.contains("synthetic") {
            format!("{} (synthetic)", self.name)
        } else {
            self.name.clone()
        };
        Ok(Generator::new(
            name,
            pairing,
            [m0, m1],
            [self.ownship.class.clone(), self.intruder.class.clone()],
            provenance,
            echo,
        ))
    }
}

/// Where a model file was found.
enum Found {
    File(PathBuf),
    Embedded(&'static [u8]),
}

/// Search order: an absolute `name`; the `--model` / `model_dir` paths (files matched by
/// file name, directories joined with `name`); the config's folder; `models/encounter/` (of
/// the working directory); the copy embedded in the binary (`super::embedded`).
fn find_model(name: &str, paths: &[PathBuf], config_dir: Option<&Path>) -> Result<Found, ConfigError> {
    let mut looked = Vec::new();
    let direct = Path::new(name);
    if direct.is_absolute() && direct.is_file() {
        return Ok(Found::File(direct.to_path_buf()));
    }
    let mut dirs: Vec<PathBuf> = Vec::new();
    for p in paths {
        if p.is_file() {
            if p.file_name().is_some_and(|f| Some(f) == direct.file_name()) {
                return Ok(Found::File(p.clone()));
            }
            looked.push(p.display().to_string());
        } else {
            dirs.push(p.clone());
        }
    }
    if let Some(d) = config_dir {
        dirs.push(d.to_path_buf());
    }
    dirs.push(PathBuf::from("models/encounter"));
    for d in dirs {
        let c = d.join(name);
        if c.is_file() {
            return Ok(Found::File(c));
        }
        looked.push(d.display().to_string());
    }
    if let Some(bytes) = embedded_model(name) {
        return Ok(Found::Embedded(bytes));
    }
    let names: Vec<&str> = EMBEDDED_MODELS.iter().map(|(n, _)| *n).collect();
    let looked = format!("{}; embedded in this build: {}", looked.join(", "), names.join(", "));
    Err(ConfigError::ModelNotFound { name: name.into(), looked })
}
