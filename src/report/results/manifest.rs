//! `manifest.json` (docs/study.md, "Results directory"): unknown keys ignored, missing optional
//! keys default.

use std::path::Path;

use super::{ResultsError, ResultsErrorKind, err};

/// One encounter set of the manifest.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EncounterSetInfo {
    /// Set name (e.g. `fixed-wing`).
    pub name: String,
    /// `synthetic` (built-in generator), `mit-ll` (model files), or per role
    /// `<ownship>/<intruder>` such as `drone/mit-ll` (`study::sets::source_label`).
    pub source: String,
    /// Model files with their SHA-256.
    pub model_files: Vec<(String, String)>,
    /// Number of encounters.
    pub count: u64,
    /// Hash of the generation config.
    pub config_sha256: String,
}

/// One area-table source of the manifest.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AreaSourceInfo {
    /// Short name (`seebeseen`, `degas`, …).
    pub name: String,
    /// Human label (e.g. a path).
    pub label: String,
}

/// `manifest.json`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Manifest {
    /// Tool name.
    pub tool: String,
    /// Tool version.
    pub version: String,
    /// SHA-256 of the normalised experiment.
    pub experiment_sha256: String,
    /// Master seed (as text: it may exceed f64 precision).
    pub seed: String,
    /// Encounter sets.
    pub encounter_sets: Vec<EncounterSetInfo>,
    /// Area-table sources.
    pub area_sources: Vec<AreaSourceInfo>,
    /// Number of configurations.
    pub configurations: Option<u64>,
    /// Number of nominal runs.
    pub nominal_runs: Option<u64>,
    /// Number of failed runs.
    pub failures: Option<u64>,
}

impl Manifest {
    /// `true` when any role of any encounter set comes from the built-in synthetic generator.
    pub fn any_synthetic(&self) -> bool {
        self.encounter_sets.iter().any(|s| crate::study::sets::source_is_synthetic(&s.source))
    }
}

/// Reads `manifest.json` (unknown keys are ignored; missing optional keys are defaults).
pub fn read_manifest(path: &Path) -> Result<Manifest, ResultsError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, None, None, ResultsErrorKind::Io(e)))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| err(path, Some(e.line()), None, ResultsErrorKind::Json(e.to_string())))?;
    let Some(obj) = v.as_object() else {
        return Err(err(path, None, None, ResultsErrorKind::Json("expected a JSON object at the top level".into())));
    };
    let text_of = |v: Option<&serde_json::Value>| match v {
        Some(serde_json::Value::String(s)) => s.clone(),
        Some(serde_json::Value::Null) | None => String::new(),
        Some(other) => other.to_string(),
    };
    let u = |k: &str| obj.get(k).and_then(serde_json::Value::as_u64);
    let array = |k: &str| -> Result<Vec<serde_json::Value>, ResultsError> {
        match obj.get(k) {
            None | Some(serde_json::Value::Null) => Ok(Vec::new()),
            Some(serde_json::Value::Array(a)) => Ok(a.clone()),
            Some(_) => Err(err(path, None, Some(k), ResultsErrorKind::Json("expected an array".into()))),
        }
    };
    let encounter_sets = array("encounter_sets")?
        .iter()
        .map(|s| EncounterSetInfo {
            name: text_of(s.get("name")),
            source: text_of(s.get("source")),
            model_files: s
                .get("model_files")
                .and_then(serde_json::Value::as_array)
                .map(|files| files.iter().map(|f| (text_of(f.get("path")), text_of(f.get("sha256")))).collect())
                .unwrap_or_default(),
            count: s.get("count").and_then(serde_json::Value::as_u64).unwrap_or(0),
            config_sha256: text_of(s.get("config_sha256")),
        })
        .collect();
    let area_sources = array("area_sources")?
        .iter()
        .map(|s| AreaSourceInfo { name: text_of(s.get("name")), label: text_of(s.get("label")) })
        .collect();
    Ok(Manifest {
        tool: text_of(obj.get("tool")),
        version: text_of(obj.get("version")),
        experiment_sha256: text_of(obj.get("experiment_sha256")),
        seed: text_of(obj.get("seed")),
        encounter_sets,
        area_sources,
        configurations: u("configurations"),
        nominal_runs: u("nominal_runs"),
        failures: u("failures"),
    })
}
