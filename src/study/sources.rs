//! The area-table sources of an experiment (`seebeseen`, `degas`, declared `[[area_source]]`s,
//! each layered over its `over` set) with a cache of lookups by (source, airframe) and the
//! origin of every table used.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use super::StudyError;
use super::experiment::{AreaBase, BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE, Experiment};
use super::grid::Configuration;
use super::scenario::area_lookup;
use super::sets::resolve_path;
use crate::look::AreaLookup;
use crate::tables::{AirframeLibrary, LibraryError};

/// Area-table libraries by source name, with a cache of lookups by (source, airframe).
#[derive(Debug, Default)]
pub struct AreaSources {
    libs: BTreeMap<String, AirframeLibrary>,
    lookups: BTreeMap<(String, String), Arc<AreaLookup>>,
}

/// The built-in set a declared source layers over (`None`: only its own tables).
fn base_library(base: AreaBase) -> Result<Option<AirframeLibrary>, LibraryError> {
    match base {
        AreaBase::Seebeseen => AirframeLibrary::builtin().map(Some),
        AreaBase::Degas => AirframeLibrary::builtin_degas().map(Some),
        AreaBase::PathOnly => Ok(None),
    }
}

impl AreaSources {
    /// Loads every source named by the grid: `seebeseen` (built in), a declared
    /// `[[area_source]]` (its tables layered over its `over` set), or else `degas` (built in;
    /// parsed per airframe on first lookup).
    pub fn load(exp: &Experiment, configs: &[Configuration], base: &Path) -> Result<Self, StudyError> {
        let mut s = AreaSources::default();
        for c in configs {
            if s.libs.contains_key(&c.area_source) {
                continue;
            }
            let declared = exp.area_sources.iter().find(|a| a.name == c.area_source);
            let lib = if c.area_source == BUILTIN_AREA_SOURCE {
                AirframeLibrary::builtin()
            } else if let Some(spec) = declared {
                AirframeLibrary::from_path(&resolve_path(base, &spec.path)).and_then(|top| {
                    Ok(match base_library(spec.base())? {
                        Some(below) => top.layered_over(below),
                        None => top,
                    })
                })
            } else if c.area_source == DEGAS_AREA_SOURCE {
                AirframeLibrary::builtin_degas()
            } else {
                return Err(StudyError::UndeclaredAreaSource { name: c.area_source.clone() });
            };
            let lib =
                lib.map_err(|source| StudyError::AreaSource { name: c.area_source.clone(), source: Box::new(source) })?;
            s.libs.insert(c.area_source.clone(), lib);
        }
        Ok(s)
    }

    /// Source labels, by name.
    pub fn labels(&self) -> Vec<(String, String)> {
        self.libs.iter().map(|(n, l)| (n.clone(), l.source_label().to_string())).collect()
    }

    /// Where each table looked up so far came from: source name → airframe → origin (CSV
    /// file, pack or `builtin:…`; [`AirframeLibrary::origin`]).
    pub fn origins(&self) -> BTreeMap<String, BTreeMap<String, String>> {
        let mut out: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
        for (source, airframe) in self.lookups.keys() {
            if let Some(origin) = self.libs.get(source).and_then(|l| l.origin(airframe)) {
                out.entry(source.clone()).or_default().insert(airframe.trim().to_ascii_lowercase(), origin.to_string());
            }
        }
        out
    }

    /// The (cached) lookup of `airframe` in `source`.
    pub fn lookup(&mut self, source: &str, airframe: &str) -> Result<Arc<AreaLookup>, StudyError> {
        let key = (source.to_string(), airframe.to_string());
        if let Some(l) = self.lookups.get(&key) {
            return Ok(l.clone());
        }
        let lib = self.libs.get(source).ok_or_else(|| StudyError::UndeclaredAreaSource { name: source.to_string() })?;
        let l = area_lookup(lib, airframe)
            .map_err(|e| StudyError::AreaSource { name: source.to_string(), source: Box::new(e) })?;
        self.lookups.insert(key, l.clone());
        Ok(l)
    }
}
