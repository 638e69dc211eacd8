//! Encounter files (JSON Lines, `docs/encounters.md`) and the DEGAS scripted-encounter layout.
//!
//! An encounter file is UTF-8 JSON Lines: line 1 is a [`FileHeader`] (`"format":
//! "seebeseen-encounters"`, `"version"`), every further line one [`EncounterRecord`]. The
//! aircraft entries use the DEGAS scripted-encounter keys (`v_ftps`, `n_ft`, `e_ft`, `h_ft`,
//! `heading_rad`, `pitch_rad`, `bank_rad`, `a_ftpss`, `updates` rows
//! `[t_s, dh_ftps, dpsi_radps, dv_ftps2]`), so one reader serves both.

use std::io::{BufRead, Write};
use std::path::Path;

use super::drone::DRONE_PROVENANCE;
use super::shard::Shard;
use crate::dynamics::{AircraftState, ControlScript, ScriptError, ScriptRow};
use crate::io::{Located, Location};
use crate::math::Real;

/// Format name in the header line.
pub const FORMAT_NAME: &str = "seebeseen-encounters";
/// Newest format version this build reads and the one it writes.
/// Version 2 writes the header's `shard` as `{"index": I, "count": N}` (0-based); version 1
/// wrote `[i, n]` (1-based), still read (converted to 0-based).
pub const FORMAT_VERSION: u32 = 2;

/// What was wrong with an encounter file.
#[derive(Debug, thiserror::Error)]
pub enum FormatError {
    /// I/O failure.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// JSON that does not match the expected layout.
    #[error("invalid JSON: {0}")]
    Json(String),
    /// The header names another format.
    #[error("not a seebeseen encounter file (header format {found:?}, expected {FORMAT_NAME:?})")]
    NotEncounterFile {
        /// The header's `format` value.
        found: String,
    },
    /// The file was written by a newer seebeseen.
    #[error("encounter file version {found} is newer than this build supports (≤ {FORMAT_VERSION}); upgrade seebeseen")]
    NewerVersion {
        /// The header's `version`.
        found: u32,
    },
    /// The file has no header line.
    #[error("empty file (expected a header line)")]
    Empty,
    /// An aircraft entry is not usable.
    #[error("{0}")]
    Aircraft(String),
    /// An encounter does not have exactly one ownship and one intruder.
    #[error("expected 2 aircraft (ownship, intruder), found {0}")]
    AircraftCount(usize),
    /// A control script is invalid.
    #[error("updates: {0}")]
    Script(ScriptError),
}

impl From<ScriptError> for FormatError {
    fn from(e: ScriptError) -> Self {
        Self::Script(e)
    }
}

/// Header line of an encounter file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FileHeader {
    /// Always [`FORMAT_NAME`].
    pub format: String,
    /// Format version ([`FORMAT_VERSION`] when written by this build).
    pub version: u32,
    /// True when the encounters come from the built-in synthetic generator, not an MIT LL model.
    pub synthetic: bool,
    /// Name of the encounter set (config `name`), suffixed "(synthetic)" for synthetic sets.
    pub set_name: String,
    /// Run seed.
    pub seed: u64,
    /// Total number of encounters of the set (ids 1..=count).
    pub count: u64,
    /// The shard this file holds (`{"index": I, "count": N}`, 0-based; version-1 `[i, n]`
    /// 1-based pairs are converted on read), else `null` for the whole set.
    pub shard: Option<Shard>,
    /// Model provenance per role.
    pub models: Vec<ModelProvenance>,
    /// The resolved generator configuration (echo, for reproducibility).
    pub config: serde_json::Value,
    /// seebeseen version that wrote the file.
    pub generator: String,
}

impl FileHeader {
    /// True when aircraft `aircraft` (0 = ownship, 1 = intruder) of this file was drawn from
    /// the built-in drone model (its provenance `file` is [`DRONE_PROVENANCE`]).
    pub fn flies_drone(&self, aircraft: usize) -> bool {
        let role = ["ownship", "intruder"].get(aircraft);
        self.models.iter().any(|m| Some(&m.role.as_str()) == role && m.file == DRONE_PROVENANCE)
    }
}

/// Which model an aircraft role was drawn from.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModelProvenance {
    /// "ownship" or "intruder".
    pub role: String,
    /// Aircraft class label (e.g. "fwse", "rotorcraft", "synthetic").
    pub class: String,
    /// Model file name, or "builtin-synthetic" / "builtin-drone" for the built-in models.
    pub file: String,
    /// sha256 of the model file (empty for the built-in models).
    pub sha256: String,
    /// True when the model was the copy embedded in the binary (no file of that name was
    /// found on disk; `models/encounter/SOURCE.md`). Written only when true.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub embedded: bool,
}

/// One aircraft: initial conditions and control script (DEGAS scripted-encounter keys).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AircraftRecord {
    /// "ownship" or "intruder".
    pub role: String,
    /// Aircraft class (absent in DEGAS files).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub class: Option<String>,
    /// Initial speed along the flight path, ft/s.
    pub v_ftps: Real,
    /// Initial north position, ft.
    pub n_ft: Real,
    /// Initial east position, ft.
    pub e_ft: Real,
    /// Initial height (up, AGL), ft.
    pub h_ft: Real,
    /// Initial heading, rad, clockwise from north.
    pub heading_rad: Real,
    /// Initial pitch, rad.
    pub pitch_rad: Real,
    /// Initial bank, rad.
    pub bank_rad: Real,
    /// Initial longitudinal acceleration, ft/s² (informational; the script drives the dynamics).
    pub a_ftpss: Real,
    /// Rows `[t_s, dh_ftps, dpsi_radps, dv_ftps2]`, zero-order hold.
    pub updates: Vec<[Real; 4]>,
}

impl AircraftRecord {
    /// Initial state for [`crate::dynamics`].
    pub fn initial_state(&self) -> AircraftState {
        AircraftState {
            v_ftps: self.v_ftps,
            n_ft: self.n_ft,
            e_ft: self.e_ft,
            h_ft: self.h_ft,
            psi_rad: self.heading_rad,
            theta_rad: self.pitch_rad,
            phi_rad: self.bank_rad,
        }
    }

    /// The validated control script.
    pub fn script(&self) -> Result<ControlScript, ScriptError> {
        ControlScript::new(
            self.updates
                .iter()
                .map(|r| ScriptRow { t_s: r[0], dh_ftps: r[1], dpsi_radps: r[2], dv_ftps2: r[3] })
                .collect(),
        )
    }

    /// A record from an initial state and script.
    pub fn from_state(
        role: &str,
        class: Option<String>,
        s: &AircraftState,
        a_ftpss: Real,
        script: &ControlScript,
    ) -> Self {
        Self {
            role: role.to_string(),
            class,
            v_ftps: s.v_ftps,
            n_ft: s.n_ft,
            e_ft: s.e_ft,
            h_ft: s.h_ft,
            heading_rad: s.psi_rad,
            pitch_rad: s.theta_rad,
            bank_rad: s.phi_rad,
            a_ftpss,
            updates: script.rows().iter().map(|r| [r.t_s, r.dh_ftps, r.dpsi_radps, r.dv_ftps2]).collect(),
        }
    }

    fn check(&self) -> Result<(), FormatError> {
        let v = [self.v_ftps, self.n_ft, self.e_ft, self.h_ft, self.heading_rad, self.pitch_rad, self.bank_rad];
        if !v.iter().all(|x| x.is_finite()) {
            return Err(FormatError::Aircraft(format!("{}: non-finite initial condition", self.role)));
        }
        if self.v_ftps <= 0.0 {
            return Err(FormatError::Aircraft(format!("{}: v_ftps {} (expected > 0 ft/s)", self.role, self.v_ftps)));
        }
        self.script()?;
        Ok(())
    }
}

/// Nominal outcome measured on the generated 10 Hz tracks.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Outcome {
    /// Minimum horizontal distance over the 10 Hz samples, ft.
    pub hmd_ft: Real,
    /// |Δh| at that sample, ft.
    pub vmd_ft: Real,
    /// Time of that sample, s.
    pub tca_s: Real,
    /// Initial horizontal range R(0), ft.
    pub r0_ft: Real,
    /// Some sample has horizontal < 500 ft and vertical < 100 ft.
    pub nmac: bool,
}

/// One generated encounter.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EncounterRecord {
    /// Encounter id (1-based).
    pub id: u64,
    /// Run seed (the encounter is a function of (seed, id) and the config).
    pub seed: u64,
    /// Importance weight `w = vrelnorm·hmd_weight·vmd_weight` (unnormalised).
    pub weight: Real,
    /// Relative-flux factor `4·√A·E(m)`, ft/s (`encounters.md` §3.6).
    pub vrelnorm_ftps: Real,
    /// HMD factor: target density / proposal density.
    pub hmd_weight: Real,
    /// VMD factor `1/a_i`.
    pub vmd_weight: Real,
    /// Sampled signed HMD, ft.
    pub hmd_sampled_ft: Real,
    /// Nominal VMD at tCPA, intruder − ownship, ft.
    pub vmd_sampled_ft: Real,
    /// Intruder heading at tCPA relative to the ownship's, rad.
    pub intruder_heading_rad: Real,
    /// Trials until acceptance (≥ 1).
    pub trials: u64,
    /// Encounter duration, s.
    pub run_time_s: Real,
    /// Designed time of closest approach, s.
    pub t_cpa_s: Real,
    /// Ownship then intruder.
    pub aircraft: Vec<AircraftRecord>,
    /// Nominal outcome.
    pub outcome: Outcome,
}

impl EncounterRecord {
    fn check(&self) -> Result<(), FormatError> {
        if self.aircraft.len() != 2 {
            return Err(FormatError::AircraftCount(self.aircraft.len()));
        }
        self.aircraft.iter().try_for_each(AircraftRecord::check)
    }
}

/// Writes a header and records as JSON Lines to `out`.
pub fn write_jsonl(out: &mut impl Write, header: &FileHeader, records: &[EncounterRecord]) -> std::io::Result<()> {
    serde_json::to_writer(&mut *out, header)?;
    out.write_all(b"\n")?;
    for r in records {
        serde_json::to_writer(&mut *out, r)?;
        out.write_all(b"\n")?;
    }
    Ok(())
}

/// Reads an encounter file, checking format name, version and every record (errors name the line).
pub fn read_encounter_file(path: &Path) -> Result<(FileHeader, Vec<EncounterRecord>), Located<FormatError>> {
    let at = |line: usize, e: FormatError| Located::new(Location::file(path).at_line(line), e);
    let f = std::fs::File::open(path).map_err(|e| Located::new(Location::file(path), e.into()))?;
    let mut lines = std::io::BufReader::new(f).lines();
    let first = lines.next().ok_or_else(|| at(1, FormatError::Empty))?.map_err(|e| at(1, e.into()))?;
    let v: serde_json::Value = serde_json::from_str(&first).map_err(|e| at(1, FormatError::Json(e.to_string())))?;
    let format = v.get("format").and_then(|f| f.as_str()).unwrap_or("").to_string();
    if format != FORMAT_NAME {
        return Err(at(1, FormatError::NotEncounterFile { found: format }));
    }
    let version = v.get("version").and_then(|x| x.as_u64()).unwrap_or(0) as u32;
    if version > FORMAT_VERSION {
        return Err(at(1, FormatError::NewerVersion { found: version }));
    }
    let header: FileHeader = serde_json::from_value(v).map_err(|e| at(1, FormatError::Json(e.to_string())))?;
    let mut records = Vec::new();
    for (i, line) in lines.enumerate() {
        let n = i + 2;
        let line = line.map_err(|e| at(n, e.into()))?;
        if line.trim().is_empty() {
            continue;
        }
        let r: EncounterRecord = serde_json::from_str(&line).map_err(|e| at(n, FormatError::Json(e.to_string())))?;
        r.check().map_err(|e| at(n, e))?;
        records.push(r);
    }
    Ok((header, records))
}

/// A DEGAS scripted encounter (`integration-test/encounter.json` / `unit-test-encounters`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ScriptedEncounter {
    /// Encounter id.
    pub id: u64,
    /// Simulated duration, s.
    #[serde(rename = "runTime_s")]
    pub run_time_s: Real,
    /// Encounter-model altitude layer carried by the source object (may be null).
    #[serde(rename = "altLayer", default)]
    pub alt_layer: Option<u32>,
    /// Ownship then intruder.
    pub aircraft: Vec<AircraftRecord>,
}

#[derive(serde::Deserialize)]
#[serde(untagged)]
enum ScriptedFile {
    Many { encounters: Vec<ScriptedEncounter> },
    One(ScriptedEncounter),
}

/// Reads a DEGAS scripted-encounter JSON file: either one encounter object or
/// `{"count": N, "encounters": [...]}`. Every aircraft entry and script is validated.
pub fn read_scripted(path: &Path) -> Result<Vec<ScriptedEncounter>, Located<FormatError>> {
    let loc = || Location::file(path);
    let text = std::fs::read_to_string(path).map_err(|e| Located::new(loc(), e.into()))?;
    let parsed: ScriptedFile = serde_json::from_str(&text).map_err(|e| {
        Located::new(loc().at_line(e.line()), FormatError::Json(format!("{e} (expected a DEGAS scripted encounter)")))
    })?;
    let list = match parsed {
        ScriptedFile::Many { encounters } => encounters,
        ScriptedFile::One(e) => vec![e],
    };
    for e in &list {
        let field = format!("encounter {}", e.id);
        if e.aircraft.len() != 2 {
            return Err(Located::new(loc().with_field(field), FormatError::AircraftCount(e.aircraft.len())));
        }
        for a in &e.aircraft {
            a.check().map_err(|k| Located::new(loc().with_field(field.clone()), k))?;
        }
    }
    Ok(list)
}
