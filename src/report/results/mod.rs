//! Reader of a study results directory (docs/study.md, "Results directory"): `manifest.json`,
//! `configurations.csv`, `encounters/<config_id>.csv`, `failures.csv`, `experiment.toml`,
//! `timing.json`.
//!
//! The row types and column names are the study writer's ([`crate::study::rows`]): one schema,
//! so a renamed column fails here instead of silently breaking the report. Columns are found by
//! header name, so column order does not matter and unknown columns (extra sweep axes after
//! `see`) are kept as text in [`ConfigurationRow::extra`]. Numbers are
//! Rust `f64` syntax (`NaN` = undefined); booleans 0/1. Every error names the file, the 1-based
//! line and the column.

use std::path::{Path, PathBuf};

use crate::io::{Located, Location};
use crate::study::rows::{
    CONFIGURATION_COLUMNS, ENCOUNTER_COLUMNS, FAILURE_COLUMNS, OPTIONAL_CONFIGURATION_COLUMNS, from_record,
};
pub use crate::study::rows::{ConfigurationRow, EncounterRow};

mod manifest;
mod outcomes;
mod table;

pub use manifest::{AreaSourceInfo, EncounterSetInfo, Manifest, read_manifest};
pub use outcomes::{NmacEvent, NmacOutcomes, read_nmac_outcomes};
pub(crate) use table::Table;

/// What was wrong in a results file.
#[derive(Debug, thiserror::Error)]
pub enum ResultsErrorKind {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(std::io::Error),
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
    Csv(csv::Error),
    /// A value does not parse (the message names the value and what was expected).
    #[error("{0}")]
    Invalid(String),
    /// JSON syntax or schema error.
    #[error("JSON: {0}")]
    Json(String),
    /// The file has no data rows.
    #[error("no configurations (expected at least one data row)")]
    Empty,
}

/// A located results-file error.
pub type ResultsError = Located<ResultsErrorKind>;

pub(crate) fn err(path: &Path, line: Option<usize>, field: Option<&str>, kind: ResultsErrorKind) -> ResultsError {
    let mut loc = Location::file(path);
    loc.line = line;
    loc.field = field.map(str::to_string);
    Located::new(loc, kind)
}

/// One row of `failures.csv` (columns [`crate::study::rows::FAILURE_COLUMNS`]).
#[derive(Debug, Clone, PartialEq, Default, serde::Deserialize)]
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

impl ResultsDir {
    /// Reads `dir` (docs/study.md, "Results directory"). `manifest.json` and `configurations.csv`
    /// are required; `experiment.toml`, `timing.json` and `failures.csv` are optional.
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

/// Unknown columns of one row: (header, value).
type Extra = Vec<(String, String)>;

/// Reads a CSV file of `R` rows by header name (the shared schema of [`crate::study::rows`]):
/// every column of `columns` except `optional` must be present; unknown columns are returned as
/// (header, value) pairs per row. Errors name the file, the line and the column.
fn read_rows<R: serde::de::DeserializeOwned>(
    path: &Path,
    columns: &str,
    optional: &[&str],
) -> Result<Vec<(R, Extra)>, ResultsError> {
    let (header, records) = table::read_records(path)?;
    for c in columns.split(',').filter(|c| !optional.contains(c)) {
        if !header.iter().any(|h| h == c) {
            return Err(err(path, Some(1), Some(c), ResultsErrorKind::MissingColumn(c.into())));
        }
    }
    let known: Vec<&str> = columns.split(',').collect();
    let unknown: Vec<usize> = (0..header.len()).filter(|&i| !known.contains(&&header[i])).collect();
    let mut out = Vec::new();
    for (line, rec) in records {
        let row: R = from_record(&header, &rec)
            .map_err(|e| err(path, Some(line), e.field.as_deref(), ResultsErrorKind::Invalid(e.message)))?;
        out.push((row, unknown.iter().map(|&i| (header[i].to_string(), rec[i].to_string())).collect()));
    }
    Ok(out)
}

/// Reads `configurations.csv` (unknown columns go to [`ConfigurationRow::extra`]).
pub fn read_configurations(path: &Path) -> Result<Vec<ConfigurationRow>, ResultsError> {
    let rows = read_rows::<ConfigurationRow>(path, CONFIGURATION_COLUMNS, OPTIONAL_CONFIGURATION_COLUMNS)?;
    if rows.is_empty() {
        return Err(err(path, None, None, ResultsErrorKind::Empty));
    }
    Ok(rows.into_iter().map(|(row, extra)| ConfigurationRow { extra: extra.into_iter().collect(), ..row }).collect())
}

/// Reads one `encounters/<config_id>.csv`.
pub fn read_encounters(path: &Path) -> Result<Vec<EncounterRow>, ResultsError> {
    Ok(read_rows::<EncounterRow>(path, ENCOUNTER_COLUMNS, &[])?.into_iter().map(|(row, _)| row).collect())
}

/// Reads `failures.csv`.
pub fn read_failures(path: &Path) -> Result<Vec<FailureRow>, ResultsError> {
    Ok(read_rows::<FailureRow>(path, FAILURE_COLUMNS, &[])?.into_iter().map(|(row, _)| row).collect())
}
