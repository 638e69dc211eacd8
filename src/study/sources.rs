//! The area-table sources of an experiment (`seebeseen`, `degas`, declared `[[area_source]]`s)
//! with a cache of lookups by (source, airframe).

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use super::StudyError;
use super::experiment::{BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE, Experiment};
use super::grid::Configuration;
use super::scenario::area_lookup;
use super::sets::resolve_path;
use crate::look::AreaLookup;
use crate::tables::AirframeLibrary;

/// Area-table libraries by source name, with a cache of lookups by (source, airframe).
#[derive(Debug, Default)]
pub struct AreaSources {
    libs: BTreeMap<String, AirframeLibrary>,
    lookups: BTreeMap<(String, String), Arc<AreaLookup>>,
}

impl AreaSources {
    /// Loads every source named by the grid: `seebeseen` (built in), a declared
    /// `[[area_source]]`, or else `degas` (built in; parsed per airframe on first lookup).
    pub fn load(exp: &Experiment, configs: &[Configuration], base: &Path) -> Result<Self, StudyError> {
        let mut s = AreaSources::default();
        for c in configs {
            if s.libs.contains_key(&c.area_source) {
                continue;
            }
            let declared = exp.area_sources.iter().find(|a| a.name == c.area_source);
            let lib = if c.area_source == BUILTIN_AREA_SOURCE {
                AirframeLibrary::builtin().map_err(|source| StudyError::AreaSource {
                    name: c.area_source.clone(),
                    source: Box::new(source),
                })?
            } else if let Some(spec) = declared {
                AirframeLibrary::from_path(&resolve_path(base, &spec.path))
                    .map_err(|source| StudyError::AreaSource { name: spec.name.clone(), source: Box::new(source) })?
            } else if c.area_source == DEGAS_AREA_SOURCE {
                AirframeLibrary::builtin_degas().map_err(|source| StudyError::AreaSource {
                    name: c.area_source.clone(),
                    source: Box::new(source),
                })?
            } else {
                return Err(StudyError::UndeclaredAreaSource { name: c.area_source.clone() });
            };
            s.libs.insert(c.area_source.clone(), lib);
        }
        Ok(s)
    }

    /// Source labels, by name.
    pub fn labels(&self) -> Vec<(String, String)> {
        self.libs.iter().map(|(n, l)| (n.clone(), l.source_label().to_string())).collect()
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
