//! Encounter sets of an experiment: the built-in geometry configs, the class-default airframes
//! and the resolution of a `[[encounter_set]]` into its generator and provenance
//! ([`resolve_set`]).

use std::path::{Path, PathBuf};

use super::StudyError;
use super::experiment::{GeneratorKind, SetSpec};
use crate::encounter::{ConfigError, EncounterConfig, Generator, SYNTHETIC, SyntheticModel};
use crate::io::Located;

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

/// Why an encounter set cannot be set up (the cause of [`StudyError::EncounterSet`]).
#[derive(Debug, thiserror::Error)]
pub enum SetError {
    /// Its encounter config is unreadable, invalid or names missing model files.
    #[error(transparent)]
    Config(#[from] Located<ConfigError>),
    /// Its `model_dir` does not exist.
    #[error("model_dir {}: no such directory or file (expected the em-model-manned-bayes model folder)", .0.display())]
    MissingModelDir(PathBuf),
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
    let fail = |source: SetError| StudyError::EncounterSet {
        experiment: exp_path.to_path_buf(),
        set: spec.name.clone(),
        source: Box::new(source),
    };
    let (mut cfg, cfg_path, cfg_dir) =
        match BUILTIN_ENCOUNTER_CONFIGS.iter().find(|(n, _)| *n == spec.encounter_config.as_str()) {
            Some((n, text)) => {
                let p = PathBuf::from(format!("<built-in configs/encounters/{n}.toml>"));
                (EncounterConfig::from_toml(text, &p).map_err(|e| fail(e.into()))?, p, None)
            }
            None => {
                let p = resolve_path(base, &spec.encounter_config);
                let c = EncounterConfig::read(&p).map_err(|e| fail(e.into()))?;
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
                    return Err(fail(SetError::MissingModelDir(p)));
                }
                model_paths.push(p);
            }
        }
    }
    let generator = cfg.resolve(&cfg_path, &model_paths, cfg_dir.as_deref()).map_err(|e| fail(e.into()))?;
    let echo = serde_json::to_string(&cfg).map_err(StudyError::Json)?;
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
