//! Encounter sets of an experiment: the built-in geometry configs, the class-default airframes
//! and the resolution of a `[[encounter_set]]` into its generator and provenance
//! ([`resolve_set`]).

use std::path::{Path, PathBuf};

use super::StudyError;
use super::experiment::{GeneratorKind, SetSpec};
use crate::encounter::{
    AircraftConfig, ConfigError, DRONE_PROVENANCE, EncounterConfig, Generator, SYNTHETIC, SyntheticModel,
};
use crate::io::Located;

/// Default airframe of fixed-wing classes (anything without "rotor" or "drone").
pub const DEFAULT_FIXED_WING: &str = "c172";
/// Default airframe of rotorcraft classes (Robinson R22, a light helicopter).
pub const DEFAULT_ROTORCRAFT: &str = "r22";
/// Default airframe of drone classes (DJI Mavic 3, a small quadcopter).
pub const DEFAULT_DRONE: &str = "mavic3";

/// Built-in geometry configs (`configs/encounters/`), by name.
pub const BUILTIN_ENCOUNTER_CONFIGS: &[(&str, &str)] = &[
    ("fixed-wing", include_str!("../../configs/encounters/fixed-wing.toml")),
    ("rotary-wing", include_str!("../../configs/encounters/rotary-wing.toml")),
    ("fixed-wing-low", include_str!("../../configs/encounters/fixed-wing-low.toml")),
    ("rotary-wing-low", include_str!("../../configs/encounters/rotary-wing-low.toml")),
    ("rotary-wing-fw-ownship", include_str!("../../configs/encounters/rotary-wing-fw-ownship.toml")),
    ("drone-fwse", include_str!("../../configs/encounters/drone-fwse.toml")),
    ("drone-rotorcraft", include_str!("../../configs/encounters/drone-rotorcraft.toml")),
];

/// The airframe implied by an encounter class: `mavic3` when the class names a drone, `r22`
/// when it names a rotorcraft, else `c172`.
pub fn default_airframe(class: &str) -> &'static str {
    let class = class.to_ascii_lowercase();
    if is_drone_class(&class) {
        DEFAULT_DRONE
    } else if class.contains("rotor") {
        DEFAULT_ROTORCRAFT
    } else {
        DEFAULT_FIXED_WING
    }
}

/// True for an encounter-record class that names a drone (contains "drone", any case).
pub fn is_drone_class(class: &str) -> bool {
    class.to_ascii_lowercase().contains("drone")
}

/// Source of one role: `drone` (built-in drone model), `synthetic` (built-in synthetic model)
/// or `mit-ll` (an em-model-manned-bayes model file).
pub fn role_source(ac: &AircraftConfig) -> &'static str {
    if ac.is_drone() {
        "drone"
    } else if ac.model == SYNTHETIC {
        "synthetic"
    } else {
        "mit-ll"
    }
}

/// A set's source label: the one role source when both roles share it (`mit-ll`,
/// `synthetic`), else `<ownship>/<intruder>` (e.g. `drone/mit-ll`: drone-model ownship, MIT LL
/// intruder; `drone/synthetic` under `--synthetic`).
pub fn source_label(cfg: &EncounterConfig) -> String {
    let (own, int) = (role_source(&cfg.ownship), role_source(&cfg.intruder));
    if own == int { own.to_string() } else { format!("{own}/{int}") }
}

/// True when a source label ([`source_label`]) has a synthetic role (not study-grade).
pub fn source_is_synthetic(label: &str) -> bool {
    label.split('/').any(|s| s == "synthetic")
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
    /// Source label ([`source_label`]): `mit-ll`, `synthetic`, or per role `drone/mit-ll`,
    /// `drone/synthetic`.
    pub source: String,
    /// Model files (name, sha256); empty for synthetic sets.
    pub model_files: Vec<(String, String)>,
    /// Names of the model files taken from the copies embedded in the binary (none on disk).
    pub embedded_models: Vec<String>,
    /// sha256 of the resolved encounter config (JSON echo).
    pub config_sha256: String,
    /// Default [ownship, intruder] airframes (the set's keys or the class defaults).
    pub airframes: [String; 2],
    /// Whether [ownship, intruder] fly the built-in drone model.
    pub drone: [bool; 2],
}

impl ResolvedSet {
    /// True when aircraft `aircraft` (0 = ownship, 1 = intruder) flies the drone model (the
    /// closed loop gives it a DAA role by default); false for any other index.
    pub fn flies_drone(&self, aircraft: usize) -> bool {
        self.drone.get(aircraft).copied().unwrap_or(false)
    }
}

/// A path from the experiment file, relative to its directory.
pub fn resolve_path(base: &Path, p: &str) -> PathBuf {
    let p = Path::new(p);
    if p.is_absolute() { p.to_path_buf() } else { base.join(p) }
}

/// The synthetic aircraft model of a role: the default model, or a slower, more agile one
/// for rotorcraft classes (speed 65–120 kt, turns up to 6 °/s, ±800 ft/min). Its initial
/// height band is cut to the role's altitude filter when the two overlap (the drone sets'
/// 200–1200 ft crewed roles), so that the whole-encounter filter does not reject most draws.
fn synthetic_for(ac: &AircraftConfig) -> SyntheticModel {
    let mut m = if default_airframe(&ac.class) == DEFAULT_ROTORCRAFT {
        SyntheticModel {
            speed_kt: [65.0, 120.0],
            alt_ft: [500.0, 3000.0],
            max_turn_deg_s: 6.0,
            max_vs_fpm: 800.0,
            ..SyntheticModel::default()
        }
    } else {
        SyntheticModel::default()
    };
    let lo = ac.min_alt_ft.map_or(m.alt_ft[0], |f| f.max(m.alt_ft[0]));
    let hi = ac.max_alt_ft.map_or(m.alt_ft[1], |f| f.min(m.alt_ft[1]));
    if lo <= hi {
        m.alt_ft = [lo, hi];
    }
    m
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
            // A drone role keeps the drone model (it is built in, not a model file); only the
            // roles drawn from model files become synthetic.
            for ac in [&mut cfg.ownship, &mut cfg.intruder].into_iter().filter(|ac| !ac.is_drone()) {
                ac.model = SYNTHETIC.into();
                ac.model_sha256 = None;
                ac.synthetic = Some(synthetic_for(ac));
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
        GeneratorKind::MitLl => header
            .models
            .iter()
            .filter(|m| m.file != DRONE_PROVENANCE)
            .map(|m| (m.file.clone(), m.sha256.clone()))
            .collect(),
    };
    let mut embedded_models: Vec<String> =
        header.models.iter().filter(|m| m.embedded).map(|m| m.file.clone()).collect();
    embedded_models.dedup();
    let own = spec.ownship.clone().unwrap_or_else(|| default_airframe(&cfg.ownship.class).to_string());
    let int = spec.intruder.clone().unwrap_or_else(|| default_airframe(&cfg.intruder.class).to_string());
    Ok(ResolvedSet {
        generator,
        source: source_label(&cfg),
        model_files,
        embedded_models,
        config_sha256: crate::io::sha256_hex(echo.as_bytes()),
        airframes: [own, int],
        drone: [cfg.flies_drone(0), cfg.flies_drone(1)],
    })
}
