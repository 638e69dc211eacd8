//! The one place that resolves the reference data folder.
//!
//! `SEEBESEEN_REFERENCE` overrides the default `../shared/reference` (relative to the
//! workspace root). When the data are missing, tests fail under `CI=true` and skip with a
//! printed reason elsewhere.

use std::path::PathBuf;

/// The reference folder, or `None` (after printing why) when it is missing outside CI.
///
/// # Panics
/// Under `CI=true` when the folder is missing: CI must have the reference data.
pub fn dir() -> Option<PathBuf> {
    let path = match std::env::var_os("SEEBESEEN_REFERENCE") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/reference"),
    };
    if path.is_dir() {
        return Some(path);
    }
    let ci = std::env::var("CI").map(|v| v == "true" || v == "1").unwrap_or(false);
    let msg = format!(
        "reference data not found at {} (set SEEBESEEN_REFERENCE to the shared/reference folder)",
        path.display()
    );
    if ci {
        panic!("{msg}; CI=true requires it");
    }
    eprintln!("skipping: {msg}");
    None
}

/// A sub-path of the reference folder, or `None` when the folder is missing outside CI.
pub fn path(rel: &str) -> Option<PathBuf> {
    dir().map(|d| d.join(rel))
}
