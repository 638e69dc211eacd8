//! Reader of a study results directory (contracts §2): `manifest.json`, `configurations.csv`,
//! `encounters/<config_id>.csv`, `failures.csv`, `experiment.toml`, `timing.json`.
//!
//! Columns are found by header name, so column order does not matter and unknown columns
//! (extra sweep axes after `see`) are kept as text in [`ConfigurationRow::extra`]. Numbers are
//! Rust `f64` syntax (`NaN` = undefined); booleans 0/1. Every error names the file, the 1-based
//! line and the column.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::io::{Located, Location};

/// What was wrong in a results file.
#[derive(Debug, thiserror::Error)]
pub enum ResultsErrorKind {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(#[source] std::io::Error),
    /// A required column is missing from the header.
    #[error("missing column (expected header with {0})")]
    MissingColumn(String),
    /// A value does not parse.
    #[error("{value:?} is not {expected}")]
    BadValue {
        /// The text found.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// A row has fewer fields than the header.
    #[error("row has {found} fields, header has {expected}")]
    ShortRow {
        /// Fields in the row.
        found: usize,
        /// Fields in the header.
        expected: usize,
    },
    /// CSV syntax error.
    #[error("CSV: {0}")]
    Csv(String),
    /// JSON syntax or schema error.
    #[error("JSON: {0}")]
    Json(String),
    /// The file has no data rows.
    #[error("no configurations (expected at least one data row)")]
    Empty,
}

/// A located results-file error.
pub type ResultsError = Located<ResultsErrorKind>;

fn err(path: &Path, line: Option<usize>, field: Option<&str>, kind: ResultsErrorKind) -> ResultsError {
    let mut loc = Location::file(path);
    loc.line = line;
    loc.field = field.map(str::to_string);
    Located::new(loc, kind)
}

/// One encounter set of the manifest.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EncounterSetInfo {
    /// Set name (e.g. `fixed-wing`).
    pub name: String,
    /// `synthetic` (built-in generator) or `mit-ll` (model files).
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
    /// `true` when any encounter set comes from the built-in generator.
    pub fn any_synthetic(&self) -> bool {
        self.encounter_sets.iter().any(|s| s.source == "synthetic")
    }
}

/// One row of `configurations.csv`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ConfigurationRow {
    /// Stable slug.
    pub config_id: String,
    /// Encounter set name.
    pub encounter_set: String,
    /// Area-table source name.
    pub area_source: String,
    /// Ownship airframe.
    pub ownship: String,
    /// Intruder airframe.
    pub intruder: String,
    /// Meteorological visual range R, nmi.
    pub visual_range_nmi: f64,
    /// Search effectiveness β, sr⁻¹·s⁻¹.
    pub beta_per_sr_s: f64,
    /// Scan model (`uniform` / `weighted`).
    pub scan: String,
    /// Field-of-view model.
    pub fov: String,
    /// Delay from acquisition to maneuver, s.
    pub delay_s: f64,
    /// Pilot mode.
    pub pilot: String,
    /// Who sees and responds.
    pub see: String,
    /// Encounters run.
    pub n_encounters: f64,
    /// Failed encounters.
    pub n_failed: f64,
    /// Nominal NMACs (count).
    pub n_nominal_nmac: f64,
    /// Mitigated NMACs (count).
    pub n_mitigated_nmac: f64,
    /// Risk ratio (weighted).
    pub rr: f64,
    /// Unresolved part of RR.
    pub rr_unresolved: f64,
    /// Induced part of RR.
    pub rr_induced: f64,
    /// Analytic σ of RR.
    pub rr_sigma: f64,
    /// 95 % CI of RR, low.
    pub rr_ci_lo: f64,
    /// 95 % CI of RR, high.
    pub rr_ci_hi: f64,
    /// 95 % CI of the unresolved part, low.
    pub unresolved_ci_lo: f64,
    /// 95 % CI of the unresolved part, high.
    pub unresolved_ci_hi: f64,
    /// 95 % CI of the induced part, low.
    pub induced_ci_lo: f64,
    /// 95 % CI of the induced part, high.
    pub induced_ci_hi: f64,
    /// LoWC ratio.
    pub lowc_ratio: f64,
    /// Weighted P(ownship pilot acquires before nominal TCA).
    pub p_acq_own: f64,
    /// Weighted P(intruder pilot acquires before nominal TCA).
    pub p_acq_int: f64,
    /// Unknown columns (extra axes), header → value.
    pub extra: BTreeMap<String, String>,
}

/// One row of `encounters/<config_id>.csv` (times in s from encounter start, NaN = no event).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EncounterRow {
    /// Encounter id.
    pub encounter_id: u64,
    /// Importance weight.
    pub weight: f64,
    /// Nominal NMAC.
    pub nom_nmac: bool,
    /// Mitigated NMAC.
    pub mit_nmac: bool,
    /// Nominal HMD, ft.
    pub nom_hmd_ft: f64,
    /// Nominal VMD, ft.
    pub nom_vmd_ft: f64,
    /// Nominal TCA, s.
    pub nom_tca_s: f64,
    /// Mitigated HMD, ft.
    pub mit_hmd_ft: f64,
    /// Mitigated VMD, ft.
    pub mit_vmd_ft: f64,
    /// Mitigated TCA, s.
    pub mit_tca_s: f64,
    /// Ownship acquired the intruder.
    pub own_acquired: bool,
    /// Ownship acquisition time, s.
    pub own_t_acq_s: f64,
    /// Intruder acquired the ownship.
    pub int_acquired: bool,
    /// Intruder acquisition time, s.
    pub int_t_acq_s: f64,
}

/// One row of `failures.csv`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FailureRow {
    /// Configuration.
    pub config_id: String,
    /// Encounter id.
    pub encounter_id: String,
    /// Why the run failed.
    pub reason: String,
}

/// A results directory read into memory (except the per-encounter files, read on demand).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ResultsDir {
    /// The directory.
    pub dir: PathBuf,
    /// `manifest.json`.
    pub manifest: Manifest,
    /// `experiment.toml` text (None when absent).
    pub experiment_toml: Option<String>,
    /// `timing.json` as pretty text (None when absent).
    pub timing_json: Option<String>,
    /// `configurations.csv` rows in file order.
    pub configurations: Vec<ConfigurationRow>,
    /// `failures.csv` rows (empty when absent).
    pub failures: Vec<FailureRow>,
}

/// A header-indexed CSV table.
pub(crate) struct Table {
    pub(crate) path: PathBuf,
    pub(crate) header: Vec<String>,
    /// (1-based line, fields).
    pub(crate) rows: Vec<(usize, Vec<String>)>,
}

impl Table {
    pub(crate) fn read(path: &Path) -> Result<Self, ResultsError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, None, None, ResultsErrorKind::Io(e)))?;
        let mut rdr = csv::ReaderBuilder::new().has_headers(true).flexible(true).from_reader(text.as_bytes());
        let header = rdr
            .headers()
            .map_err(|e| err(path, Some(1), None, ResultsErrorKind::Csv(e.to_string())))?
            .iter()
            .map(|h| h.trim().to_string())
            .collect::<Vec<_>>();
        let mut rows = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| {
                let line = e.position().map(|p| p.line() as usize);
                err(path, line, None, ResultsErrorKind::Csv(e.to_string()))
            })?;
            let line = rec.position().map_or(0, |p| p.line() as usize);
            if rec.len() < header.len() {
                let kind = ResultsErrorKind::ShortRow { found: rec.len(), expected: header.len() };
                return Err(err(path, Some(line), None, kind));
            }
            rows.push((line, rec.iter().map(str::to_string).collect()));
        }
        Ok(Table { path: path.to_path_buf(), header, rows })
    }

    pub(crate) fn col(&self, name: &str) -> Result<usize, ResultsError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| err(&self.path, Some(1), Some(name), ResultsErrorKind::MissingColumn(name.into())))
    }

    pub(crate) fn f64_at(&self, line: usize, row: &[String], col: usize) -> Result<f64, ResultsError> {
        let v = row[col].trim();
        v.parse::<f64>().map_err(|_| {
            let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "a number (f64, NaN allowed)" };
            err(&self.path, Some(line), Some(&self.header[col]), kind)
        })
    }

    pub(crate) fn bool_at(&self, line: usize, row: &[String], col: usize) -> Result<bool, ResultsError> {
        match row[col].trim() {
            "0" | "false" => Ok(false),
            "1" | "true" => Ok(true),
            v => {
                let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "a boolean 0 or 1" };
                Err(err(&self.path, Some(line), Some(&self.header[col]), kind))
            }
        }
    }

    pub(crate) fn u64_at(&self, line: usize, row: &[String], col: usize) -> Result<u64, ResultsError> {
        let v = row[col].trim();
        v.parse::<u64>().map_err(|_| {
            let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "a non-negative integer" };
            err(&self.path, Some(line), Some(&self.header[col]), kind)
        })
    }
}

const TEXT_COLUMNS: [&str; 9] =
    ["config_id", "encounter_set", "area_source", "ownship", "intruder", "scan", "fov", "pilot", "see"];

impl ResultsDir {
    /// Reads `dir` (contracts §2). `manifest.json` and `configurations.csv` are required;
    /// `experiment.toml`, `timing.json` and `failures.csv` are optional.
    pub fn read(dir: &Path) -> Result<Self, ResultsError> {
        let manifest = read_manifest(&dir.join("manifest.json"))?;
        let configurations = read_configurations(&dir.join("configurations.csv"))?;
        let experiment_toml = std::fs::read_to_string(dir.join("experiment.toml")).ok();
        let timing_json = std::fs::read_to_string(dir.join("timing.json")).ok().map(|t| {
            serde_json::from_str::<serde_json::Value>(&t)
                .ok()
                .and_then(|v| serde_json::to_string_pretty(&v).ok())
                .unwrap_or(t)
        });
        let failures_path = dir.join("failures.csv");
        let failures = if failures_path.exists() { read_failures(&failures_path)? } else { Vec::new() };
        Ok(ResultsDir { dir: dir.to_path_buf(), manifest, experiment_toml, timing_json, configurations, failures })
    }

    /// Path of the per-encounter file of `config_id`.
    pub fn encounters_path(&self, config_id: &str) -> PathBuf {
        self.dir.join("encounters").join(format!("{config_id}.csv"))
    }

    /// Reads `encounters/<config_id>.csv`.
    pub fn encounters(&self, config_id: &str) -> Result<Vec<EncounterRow>, ResultsError> {
        read_encounters(&self.encounters_path(config_id))
    }
}

/// Reads `configurations.csv`.
pub fn read_configurations(path: &Path) -> Result<Vec<ConfigurationRow>, ResultsError> {
    let t = Table::read(path)?;
    let text: Vec<usize> = TEXT_COLUMNS.iter().map(|c| t.col(c)).collect::<Result<_, _>>()?;
    const NUM: [&str; 20] = [
        "visual_range_nmi",
        "beta_per_sr_s",
        "delay_s",
        "n_encounters",
        "n_failed",
        "n_nominal_nmac",
        "n_mitigated_nmac",
        "rr",
        "rr_unresolved",
        "rr_induced",
        "rr_sigma",
        "rr_ci_lo",
        "rr_ci_hi",
        "unresolved_ci_lo",
        "unresolved_ci_hi",
        "induced_ci_lo",
        "induced_ci_hi",
        "lowc_ratio",
        "p_acq_own",
        "p_acq_int",
    ];
    let num: Vec<usize> = NUM.iter().map(|c| t.col(c)).collect::<Result<_, _>>()?;
    let known: Vec<usize> = text.iter().chain(num.iter()).copied().collect();
    let mut out = Vec::with_capacity(t.rows.len());
    for (line, row) in &t.rows {
        let s = |k: usize| row[text[k]].trim().to_string();
        let mut v = [0.0; 20];
        for (k, &c) in num.iter().enumerate() {
            v[k] = t.f64_at(*line, row, c)?;
        }
        let extra =
            (0..t.header.len()).filter(|c| !known.contains(c)).map(|c| (t.header[c].clone(), row[c].clone())).collect();
        out.push(ConfigurationRow {
            config_id: s(0),
            encounter_set: s(1),
            area_source: s(2),
            ownship: s(3),
            intruder: s(4),
            scan: s(5),
            fov: s(6),
            pilot: s(7),
            see: s(8),
            visual_range_nmi: v[0],
            beta_per_sr_s: v[1],
            delay_s: v[2],
            n_encounters: v[3],
            n_failed: v[4],
            n_nominal_nmac: v[5],
            n_mitigated_nmac: v[6],
            rr: v[7],
            rr_unresolved: v[8],
            rr_induced: v[9],
            rr_sigma: v[10],
            rr_ci_lo: v[11],
            rr_ci_hi: v[12],
            unresolved_ci_lo: v[13],
            unresolved_ci_hi: v[14],
            induced_ci_lo: v[15],
            induced_ci_hi: v[16],
            lowc_ratio: v[17],
            p_acq_own: v[18],
            p_acq_int: v[19],
            extra,
        });
    }
    if out.is_empty() {
        return Err(err(path, None, None, ResultsErrorKind::Empty));
    }
    Ok(out)
}

/// Reads one `encounters/<config_id>.csv`.
pub fn read_encounters(path: &Path) -> Result<Vec<EncounterRow>, ResultsError> {
    let t = Table::read(path)?;
    let names = [
        "encounter_id",
        "weight",
        "nom_nmac",
        "mit_nmac",
        "nom_hmd_ft",
        "nom_vmd_ft",
        "nom_tca_s",
        "mit_hmd_ft",
        "mit_vmd_ft",
        "mit_tca_s",
        "own_acquired",
        "own_t_acq_s",
        "int_acquired",
        "int_t_acq_s",
    ];
    let c: Vec<usize> = names.iter().map(|n| t.col(n)).collect::<Result<_, _>>()?;
    let mut out = Vec::with_capacity(t.rows.len());
    for (line, row) in &t.rows {
        let l = *line;
        out.push(EncounterRow {
            encounter_id: t.u64_at(l, row, c[0])?,
            weight: t.f64_at(l, row, c[1])?,
            nom_nmac: t.bool_at(l, row, c[2])?,
            mit_nmac: t.bool_at(l, row, c[3])?,
            nom_hmd_ft: t.f64_at(l, row, c[4])?,
            nom_vmd_ft: t.f64_at(l, row, c[5])?,
            nom_tca_s: t.f64_at(l, row, c[6])?,
            mit_hmd_ft: t.f64_at(l, row, c[7])?,
            mit_vmd_ft: t.f64_at(l, row, c[8])?,
            mit_tca_s: t.f64_at(l, row, c[9])?,
            own_acquired: t.bool_at(l, row, c[10])?,
            own_t_acq_s: t.f64_at(l, row, c[11])?,
            int_acquired: t.bool_at(l, row, c[12])?,
            int_t_acq_s: t.f64_at(l, row, c[13])?,
        });
    }
    Ok(out)
}

/// Reads `failures.csv`.
pub fn read_failures(path: &Path) -> Result<Vec<FailureRow>, ResultsError> {
    let t = Table::read(path)?;
    let (a, b, c) = (t.col("config_id")?, t.col("encounter_id")?, t.col("reason")?);
    Ok(t.rows
        .iter()
        .map(|(_, r)| FailureRow { config_id: r[a].clone(), encounter_id: r[b].clone(), reason: r[c].clone() })
        .collect())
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
