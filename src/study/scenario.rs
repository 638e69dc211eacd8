//! One configuration → [`SimConfig`] (`seebeseen run` builds its closed loop through
//! [`Scenario::observer`] and [`Scenario::sim_config_with`] too, with [`area_lookup`] and
//! [`load_daa_config`]: one construction for both), and the
//! resolution of an experiment's files: encounter-set generators, area-table libraries with a
//! cache of lookups, the DAIDALUS configuration.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::StudyError;
use super::experiment::{BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE, Experiment, GeneratorKind, SetSpec};
use super::grid::Configuration;
use crate::acquisition::{Draw, FieldOfView, HazardParams, ObserverConfig, PostAcquisition, Scan};
use crate::daa::Config as DaaConfig;
use crate::daa::builtin::BUILTIN_NONCOOP_LABEL;
use crate::daa::conf_file::{self, ConfFileError};
use crate::encounter::{EncounterConfig, Generator, SYNTHETIC, SyntheticModel};
use crate::look::{AreaLookup, PoleRows};
use crate::pilot::PilotParams;
use crate::sim::{DelayReference, See, SimConfig, TriggerMode};
use crate::tables::{AirframeLibrary, LibraryError};

/// Default airframe of fixed-wing classes (anything without "rotor").
pub const DEFAULT_FIXED_WING: &str = "c172";
/// Default airframe of rotorcraft classes (Robinson R22, a light helicopter).
pub const DEFAULT_ROTORCRAFT: &str = "r22";

/// Built-in geometry configs (`configs/encounters/`), by name.
pub const BUILTIN_ENCOUNTER_CONFIGS: &[(&str, &str)] = &[
    ("fixed-wing", include_str!("../../configs/encounters/fixed-wing.toml")),
    ("rotary-wing", include_str!("../../configs/encounters/rotary-wing.toml")),
    ("rotary-wing-fw-ownship", include_str!("../../configs/encounters/rotary-wing-fw-ownship.toml")),
];

/// The airframe implied by an encounter class (`c172`, or `r22` when the class names a rotorcraft).
pub fn default_airframe(class: &str) -> &'static str {
    if class.to_ascii_lowercase().contains("rotor") { DEFAULT_ROTORCRAFT } else { DEFAULT_FIXED_WING }
}

/// The parameters of one mitigated run (the scenario part of a [`Configuration`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// R, nmi (> 0).
    pub visual_range_nmi: f64,
    /// β, sr⁻¹·s⁻¹ (≥ 0).
    pub beta_per_sr_s: f64,
    /// One of `acquisition::SCAN_NAMES` (`weighted` = expected-value mode).
    pub scan: String,
    /// `study|degas|unlimited`.
    pub fov: String,
    /// Response delay after acquisition, s.
    pub delay_s: f64,
    /// `maneuver|pilot-output`: what `delay_s` is counted to.
    pub delay_reference: String,
    /// `stochastic|deterministic`.
    pub pilot: String,
    /// `none|own|int|both`.
    pub see: String,
    /// `latch|track-while-in-fov`.
    pub post_acquisition: String,
    /// `per-step|degas-cumulative`.
    pub acquisition_draw: String,
    /// Visual (the study) or DAIDALUS-alert trigger.
    pub trigger: TriggerMode,
    /// Run seed (pilot and acquisition streams).
    pub seed: u64,
}

impl Scenario {
    /// The scenario of a grid configuration (visual trigger).
    pub fn of(c: &Configuration, seed: u64) -> Self {
        Scenario {
            visual_range_nmi: c.visual_range_nmi,
            beta_per_sr_s: c.beta_per_sr_s,
            scan: c.scan.clone(),
            fov: c.fov.clone(),
            delay_s: c.delay_s,
            delay_reference: c.delay_reference.clone(),
            pilot: c.pilot.clone(),
            see: c.see.clone(),
            post_acquisition: c.post_acquisition.clone(),
            acquisition_draw: c.acquisition_draw.clone(),
            trigger: TriggerMode::Visual,
            seed,
        }
    }

    /// The closed-loop configuration: DAIDALUS `daa`, the ownship observes `intruder_area` and
    /// the intruder observes `ownship_area`.
    pub fn sim_config(
        &self,
        daa: Arc<DaaConfig>,
        ownship_area: Arc<AreaLookup>,
        intruder_area: Arc<AreaLookup>,
    ) -> Result<SimConfig, StudyError> {
        let fov = match self.fov.as_str() {
            "study" => FieldOfView::default(),
            "degas" => FieldOfView::DEGAS,
            "unlimited" => FieldOfView::UNLIMITED,
            f => return Err(StudyError::Setup(format!("fov `{f}` (expected study, degas or unlimited)"))),
        };
        self.sim_config_with(daa, self.observer(fov)?, ownship_area, intruder_area)
    }

    /// The observer of both pilots with field of view `fov` (hazard R and β, scan,
    /// post-acquisition behaviour, draw); shared by the study and `seebeseen run`.
    pub fn observer(&self, fov: FieldOfView) -> Result<ObserverConfig, StudyError> {
        let bad = |m: String| StudyError::Setup(m);
        let post = match self.post_acquisition.as_str() {
            "latch" => PostAcquisition::Latch,
            "track-while-in-fov" => PostAcquisition::TrackWhileInFov,
            p => return Err(bad(format!("post_acquisition `{p}` (expected latch or track-while-in-fov)"))),
        };
        let draw = match self.acquisition_draw.as_str() {
            "per-step" => Draw::PerStep,
            "degas-cumulative" => Draw::DegasCumulative,
            d => return Err(bad(format!("acquisition_draw `{d}` (expected per-step or degas-cumulative)"))),
        };
        Ok(ObserverConfig {
            hazard: HazardParams {
                beta_per_sr_s: self.beta_per_sr_s,
                visual_range_nmi: self.visual_range_nmi,
                ..Default::default()
            },
            fov,
            scan: Scan::from_name(&self.scan, 2.0).map_err(|e| bad(e.to_string()))?,
            post,
            draw,
            ..ObserverConfig::default()
        })
    }

    /// The closed-loop configuration with an explicit `observer` (see [`Scenario::observer`]):
    /// pilot mode, trigger, who sees, delay and seed from the scenario.
    pub fn sim_config_with(
        &self,
        daa: Arc<DaaConfig>,
        observer: ObserverConfig,
        ownship_area: Arc<AreaLookup>,
        intruder_area: Arc<AreaLookup>,
    ) -> Result<SimConfig, StudyError> {
        let bad = |m: String| StudyError::Setup(m);
        let params = match self.pilot.as_str() {
            "stochastic" => PilotParams::stochastic(),
            "deterministic" => PilotParams::deterministic(true),
            p => return Err(bad(format!("pilot `{p}` (expected stochastic or deterministic)"))),
        };
        let see = See::parse(&self.see)
            .ok_or_else(|| bad(format!("see `{}` (expected none, own, int or both)", self.see)))?;
        if !(self.delay_s.is_finite() && self.delay_s >= 0.0) {
            return Err(bad(format!("delay_s {} (expected a finite delay ≥ 0 s)", self.delay_s)));
        }
        let delay_reference = match self.delay_reference.as_str() {
            "maneuver" => DelayReference::Maneuver,
            "pilot-output" => DelayReference::PilotOutput,
            d => return Err(bad(format!("delay_reference `{d}` (expected maneuver or pilot-output)"))),
        };
        let cfg = SimConfig::see_and_avoid(
            daa,
            params,
            self.trigger,
            see,
            self.delay_s,
            self.seed,
            observer,
            [ownship_area, intruder_area],
        );
        Ok(SimConfig { delay_reference, ..cfg })
    }
}

/// The area lookup of `airframe` in `lib` (pole rows: row mean): the one construction used by
/// the study and `seebeseen run`.
pub fn area_lookup(lib: &AirframeLibrary, airframe: &str) -> Result<Arc<AreaLookup>, LibraryError> {
    Ok(Arc::new(AreaLookup::new(lib.get(airframe)?, PoleRows::RowMean)))
}

/// The DAIDALUS configuration and its label: the `.conf` file at `path`, or the built-in noncoop
/// one (`builtin:noncoop`, equal to `DEGAS_noncoop.conf`) when `None`.
pub fn load_daa_config(path: Option<&Path>) -> Result<(Arc<DaaConfig>, String), ConfFileError> {
    match path {
        Some(p) => Ok((Arc::new(conf_file::read(p)?), p.display().to_string())),
        None => Ok((Arc::new(DaaConfig::builtin_noncoop()), BUILTIN_NONCOOP_LABEL.to_string())),
    }
}

/// A resolved encounter set.
#[derive(Debug, Clone)]
pub struct ResolvedSet {
    /// The generator (encounter `id` is a function of (seed, id, config) only).
    pub generator: Generator,
    /// `synthetic` or `mit-ll`.
    pub source: &'static str,
    /// Model files (name, sha256); empty for synthetic sets.
    pub model_files: Vec<(String, String)>,
    /// Names of the model files taken from the copies embedded in the binary (none on disk).
    pub embedded_models: Vec<String>,
    /// sha256 of the resolved encounter config (JSON echo).
    pub config_sha256: String,
    /// Default [ownship, intruder] airframes (the set's keys or the class defaults).
    pub airframes: [String; 2],
}

/// A path from the experiment file, relative to its directory.
pub fn resolve_path(base: &Path, p: &str) -> PathBuf {
    let p = Path::new(p);
    if p.is_absolute() { p.to_path_buf() } else { base.join(p) }
}

/// The synthetic aircraft model of a role: the default model, or a slower, more agile one
/// for rotorcraft classes (speed 65–120 kt, turns up to 6 °/s, ±800 ft/min).
fn synthetic_for(class: &str) -> SyntheticModel {
    if default_airframe(class) == DEFAULT_ROTORCRAFT {
        SyntheticModel {
            speed_kt: [65.0, 120.0],
            alt_ft: [500.0, 3000.0],
            max_turn_deg_s: 6.0,
            max_vs_fpm: 800.0,
            ..SyntheticModel::default()
        }
    } else {
        SyntheticModel::default()
    }
}

/// Resolves set `spec` (`exp_path` names the experiment in messages; `base` resolves paths).
pub fn resolve_set(spec: &SetSpec, exp_path: &Path, base: &Path) -> Result<ResolvedSet, StudyError> {
    let (mut cfg, cfg_path, cfg_dir) =
        match BUILTIN_ENCOUNTER_CONFIGS.iter().find(|(n, _)| *n == spec.encounter_config.as_str()) {
            Some((n, text)) => {
                let p = PathBuf::from(format!("<built-in configs/encounters/{n}.toml>"));
                (EncounterConfig::from_toml(text, &p).map_err(|e| StudyError::Setup(e.to_string()))?, p, None)
            }
            None => {
                let p = resolve_path(base, &spec.encounter_config);
                let c = EncounterConfig::read(&p).map_err(|e| {
                    StudyError::Setup(format!("{}: encounter set `{}`: {e}", exp_path.display(), spec.name))
                })?;
                let dir = p.parent().map(Path::to_path_buf);
                (c, p, dir)
            }
        };
    cfg.name = spec.name.clone();
    let mut model_paths = Vec::new();
    match spec.generator {
        GeneratorKind::Synthetic => {
            for ac in [&mut cfg.ownship, &mut cfg.intruder] {
                ac.model = SYNTHETIC.into();
                ac.model_sha256 = None;
                ac.synthetic = Some(synthetic_for(&ac.class));
            }
        }
        GeneratorKind::MitLl => {
            if let Some(d) = &spec.model_dir {
                let p = resolve_path(base, d);
                if !p.exists() {
                    return Err(StudyError::Setup(format!(
                        "{}: encounter set `{}`: model_dir {}: no such directory or file (expected the em-model-manned-bayes model folder)",
                        exp_path.display(),
                        spec.name,
                        p.display()
                    )));
                }
                model_paths.push(p);
            }
        }
    }
    let generator = cfg
        .resolve(&cfg_path, &model_paths, cfg_dir.as_deref())
        .map_err(|e| StudyError::Setup(format!("{}: encounter set `{}`: {e}", exp_path.display(), spec.name)))?;
    let echo = serde_json::to_string(&cfg).map_err(|e| StudyError::Setup(e.to_string()))?;
    let header = generator.header(0, spec.count, None);
    let model_files = match spec.generator {
        GeneratorKind::Synthetic => Vec::new(),
        GeneratorKind::MitLl => header.models.iter().map(|m| (m.file.clone(), m.sha256.clone())).collect(),
    };
    let mut embedded_models: Vec<String> =
        header.models.iter().filter(|m| m.embedded).map(|m| m.file.clone()).collect();
    embedded_models.dedup();
    let own = spec.ownship.clone().unwrap_or_else(|| default_airframe(&cfg.ownship.class).to_string());
    let int = spec.intruder.clone().unwrap_or_else(|| default_airframe(&cfg.intruder.class).to_string());
    Ok(ResolvedSet {
        generator,
        source: if spec.generator == GeneratorKind::Synthetic { "synthetic" } else { "mit-ll" },
        model_files,
        embedded_models,
        config_sha256: crate::io::sha256_hex(echo.as_bytes()),
        airframes: [own, int],
    })
}

/// Area-table libraries by source name, with a cache of lookups by (source, airframe).
#[derive(Debug, Default)]
pub struct AreaSources {
    libs: BTreeMap<String, AirframeLibrary>,
    lookups: BTreeMap<(String, String), Arc<AreaLookup>>,
}

impl AreaSources {
    /// Loads every source named by the grid: `seebeseen` (built in), a declared
    /// `[[area_source]]`, or else `degas` (built in; parsed per airframe on first lookup).
    pub fn load(exp: &Experiment, configs: &[Configuration], base: &Path) -> Result<Self, StudyError> {
        let mut s = AreaSources::default();
        for c in configs {
            if s.libs.contains_key(&c.area_source) {
                continue;
            }
            let declared = exp.area_sources.iter().find(|a| a.name == c.area_source);
            let lib = if c.area_source == BUILTIN_AREA_SOURCE {
                AirframeLibrary::builtin().map_err(|e| StudyError::Setup(format!("built-in area tables: {e}")))?
            } else if let Some(spec) = declared {
                AirframeLibrary::from_path(&resolve_path(base, &spec.path))
                    .map_err(|e| StudyError::Setup(format!("area source `{}`: {e}", spec.name)))?
            } else if c.area_source == DEGAS_AREA_SOURCE {
                AirframeLibrary::builtin_degas()
                    .map_err(|e| StudyError::Setup(format!("built-in area source `degas`: {e}")))?
            } else {
                return Err(StudyError::Setup(format!("area source `{}` is not declared", c.area_source)));
            };
            s.libs.insert(c.area_source.clone(), lib);
        }
        Ok(s)
    }

    /// Source labels, by name.
    pub fn labels(&self) -> Vec<(String, String)> {
        self.libs.iter().map(|(n, l)| (n.clone(), l.source_label().to_string())).collect()
    }

    /// The (cached) lookup of `airframe` in `source`.
    pub fn lookup(&mut self, source: &str, airframe: &str) -> Result<Arc<AreaLookup>, StudyError> {
        let key = (source.to_string(), airframe.to_string());
        if let Some(l) = self.lookups.get(&key) {
            return Ok(l.clone());
        }
        let lib =
            self.libs.get(source).ok_or_else(|| StudyError::Setup(format!("area source `{source}` not loaded")))?;
        let l = area_lookup(lib, airframe).map_err(|e| StudyError::Setup(format!("area source `{source}`: {e}")))?;
        self.lookups.insert(key, l.clone());
        Ok(l)
    }
}

/// The DAIDALUS configuration and its label: the file `daa_config` (relative to `base`) or the
/// built-in noncoop one (`builtin:noncoop`, equal to `DEGAS_noncoop.conf`).
pub fn daa_config(exp: &Experiment, base: &Path) -> Result<(Arc<DaaConfig>, String), StudyError> {
    let path = exp.daa_config.as_ref().map(|p| resolve_path(base, p));
    load_daa_config(path.as_deref()).map_err(|e| StudyError::Setup(format!("daa_config: {e}")))
}
