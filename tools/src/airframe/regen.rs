//! `areagen models`: regenerate `models/<icao>.obj` from the catalogue, or check that the
//! committed files and the catalogue agree.

use std::path::{Path, PathBuf};

use super::check::{Consistency, measure};
use super::{Catalog, GearState, generate, write_obj};

/// Largest allowed relative bounding-box deviation (span, length, height).
pub const BOX_TOLERANCE: f64 = 0.02;
/// Largest allowed relative wing-planform deviation.
pub const PLANFORM_TOLERANCE: f64 = 0.05;

/// What `regenerate` did.
#[derive(Debug, Default)]
pub struct Outcome {
    /// Files written (new or changed).
    pub written: Vec<PathBuf>,
    /// Files already identical.
    pub unchanged: Vec<PathBuf>,
    /// Files missing or different from the generator output (check mode).
    pub stale: Vec<PathBuf>,
    /// User meshes (files not written by the generator), left untouched unless forced.
    pub foreign: Vec<PathBuf>,
    /// Consistency of each selected type.
    pub consistency: Vec<Consistency>,
}

impl Outcome {
    /// Types whose mesh deviates from the catalogue beyond the tolerances.
    pub fn inconsistent(&self) -> Vec<&Consistency> {
        self.consistency
            .iter()
            .filter(|c| c.worst_box() > BOX_TOLERANCE || c.deviations()[3].abs() > PLANFORM_TOLERANCE)
            .collect()
    }
}

/// Errors of `regenerate`.
#[derive(Debug, thiserror::Error)]
pub enum RegenError {
    /// A requested type is not in the catalogue.
    #[error("type {0:?} is not in the catalogue; expected one of its icao designators (e.g. c172, b738)")]
    UnknownType(String),
    /// Reading or writing a mesh failed.
    #[error("{path}: {source}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
}

/// First line of every generated OBJ file; files without it are user meshes.
pub const GENERATED_MARKER: &str = "# seebeseen parametric airframe";

/// Regenerates (or with `check_only`, compares) the meshes of `types` (all when empty) in
/// `out_dir`. Writes are atomic and skipped when the bytes are unchanged. A file that the
/// generator did not write (a user's real mesh) is left alone and listed in
/// [`Outcome::foreign`] unless `force` is set.
pub fn regenerate(
    catalog: &Catalog,
    out_dir: &Path,
    types: &[String],
    check_only: bool,
    force: bool,
) -> Result<Outcome, RegenError> {
    for t in types {
        if !catalog.aircraft.iter().any(|e| &e.icao == t) {
            return Err(RegenError::UnknownType(t.clone()));
        }
    }
    let mut out = Outcome::default();
    for e in catalog.aircraft.iter().filter(|e| types.is_empty() || types.contains(&e.icao)) {
        let text = write_obj(&generate(e, GearState::Flight));
        let path = out_dir.join(format!("{}.obj", e.icao));
        let existing = std::fs::read(&path).ok();
        let foreign = existing.as_ref().is_some_and(|b| !b.starts_with(GENERATED_MARKER.as_bytes()));
        if existing.as_deref() == Some(text.as_bytes()) {
            out.unchanged.push(path);
        } else if foreign && !force {
            out.foreign.push(path);
        } else if check_only {
            out.stale.push(path);
        } else {
            seebeseen::io::atomic_write(&path, text.as_bytes())
                .map_err(|source| RegenError::Io { path: path.clone(), source })?;
            out.written.push(path);
        }
        out.consistency.push(measure(e));
    }
    Ok(out)
}
