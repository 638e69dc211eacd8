//! Study sweeps (docs/study.md): an experiment file → a grid of configurations → paired nominal /
//! mitigated runs over deterministic encounter sets → the results directory of docs/study.md
//! "Results directory" (`configurations.csv`, `encounters/<config_id>.csv`, `failures.csv`,
//! `manifest.json`, `experiment.toml`, `timing.json`).
//!
//! - [`experiment`]: the TOML schema (unit-suffixed keys, unknown keys rejected with a
//!   suggestion), validation before any work, normalisation and the experiment hash.
//! - [`grid`]: axes → [`Configuration`]s with stable slug ids (`fw-r3-b8500-weighted`).
//! - [`scenario`]: a configuration → [`crate::sim::SimConfig`] (typed parameters, validated by
//!   their own rules); the DAIDALUS configuration.
//! - [`sets`]: encounter sets → generators; [`sources`]: area-table sources and lookups.
//! - [`runner`]: the encounter-major loop. Each encounter is generated from (seed, id), flown
//!   once nominal and once mitigated per configuration of its set; rayon over encounters;
//!   checkpoint chunks (atomic) so a rerun resumes; shards `I/N` run contiguous id ranges.
//! - [`workdir`]: claiming a results (or shard) directory, assembling its chunks, `timing.json`.
//! - [`merge`]: shard directories → the same files as an unsharded run, byte for byte.
//! - [`rows`]: the results-row schema (column names + row types) shared with `report::results`.
//!
//! All configurations share the seed, so they see the same encounters and the same pilot and
//! acquisition random numbers (common random numbers): differences between configurations are
//! not blurred by sampling noise. The bootstrap of configuration c is keyed by (seed, c's id).
//! Spec: `avoidance.md` §5.4 (ratios), `encounters.md` (sets); docs: `docs/study.md`.

pub mod chunks;
pub mod experiment;
pub mod grid;
pub mod merge;
pub mod results;
pub mod rows;
pub mod runner;
pub mod scenario;
pub mod sets;
pub mod sources;
pub mod workdir;

pub use experiment::{AreaSourceSpec, Axes, Experiment, Fixed, GeneratorKind, SetSpec};
pub use grid::{Configuration, expand};
pub use merge::{MergeStats, merge};
pub use results::{Plan, bootstrap_seed};
pub use rows::{CONFIGURATION_COLUMNS, ConfigurationRow, ENCOUNTER_COLUMNS, EncounterRow, RowError};
pub use runner::{Prepared, prepare};
pub use scenario::Scenario;
pub use sets::{SetError, default_airframe, is_drone_class};
pub use workdir::{RunStats, work_dir};

use std::path::PathBuf;

use crate::acquisition::limits::OutOfRange;
use crate::daa::conf_file::ConfFileError;
use crate::io::Location;
use crate::tables::LibraryError;

/// The study's experiment (`configs/study.toml`), embedded for `seebeseen study`.
pub const STUDY_TOML: &str = include_str!("../../configs/study.toml");

/// Encounters per set of the `--quick` preset (same grid).
pub const QUICK_ENCOUNTERS_PER_SET: u64 = 200;

/// Why a study cannot run. A variant with a cause keeps it as its
/// [`source`](std::error::Error::source) and does not repeat it in its message (`crate::io`).
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A bad experiment file, directory or checkpoint, with its location.
    #[error("{location}: {message}")]
    Invalid {
        /// File, line, key.
        location: Location,
        /// What is wrong and what was expected.
        message: String,
    },
    /// An encounter set could not be set up (config, model files).
    #[error("{}: encounter set `{set}`", experiment.display())]
    EncounterSet {
        /// The experiment file.
        experiment: PathBuf,
        /// The set's name.
        set: String,
        /// Why.
        source: Box<SetError>,
    },
    /// An area-table source could not be loaded, or lacks an airframe.
    #[error("area source `{name}`")]
    AreaSource {
        /// Source name.
        name: String,
        /// Why.
        source: Box<LibraryError>,
    },
    /// A grid names an area source that is neither built in nor declared.
    #[error("area source `{name}` is not declared")]
    UndeclaredAreaSource {
        /// Source name.
        name: String,
    },
    /// The DAIDALUS configuration file could not be read.
    #[error("daa_config")]
    DaaConfig(#[source] Box<ConfFileError>),
    /// A configuration's parameter is out of range.
    #[error("configuration {id}")]
    Configuration {
        /// Configuration id.
        id: String,
        /// The parameter.
        source: OutOfRange,
    },
    /// A configuration's results row could not be written or read back.
    #[error("configuration {id}")]
    Row {
        /// Configuration id.
        id: String,
        /// Why.
        source: Box<RowError>,
    },
    /// The normalised experiment could not be serialised to TOML.
    #[error("cannot serialise the experiment")]
    Toml(#[source] toml::ser::Error),
    /// A results file (manifest, plan, timings) could not be serialised to JSON.
    #[error("{0}")]
    Json(serde_json::Error),
    /// Writing results.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}
