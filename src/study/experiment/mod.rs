//! The experiment file (TOML, unit-suffixed keys, unknown keys rejected): seed, encounter sets,
//! area-table sources, fixed parameters and axes. [`Experiment::parse`] checks everything that
//! can be checked without loading files, so a bad file fails before any work starts; the
//! errors name the file, the line, the key (for a bad value) and what was expected. [`Experiment::normalised`]
//! fills in every default; its TOML text is what `DIR/experiment.toml` holds and what the
//! experiment hash is computed over.
//!
//! One job per file:
//! - `schema`: the TOML tables and their keys (units, defaults, allowed names);
//! - `keys`: unknown-key suggestions and the line of a key (for located messages);
//! - `validate`: checks of names, counts, ranges, axes and contradictory settings;
//! - this file: the [`Experiment`] itself: parse, read, id prefixes, normalisation, TOML text.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::StudyError;
use crate::io::Location;

mod keys;
mod schema;
mod validate;

pub use schema::*;

/// A whole experiment file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Experiment name.
    pub name: String,
    /// Seed of encounter generation, pilot and acquisition streams (shared by all configurations:
    /// common random numbers) and of the bootstrap (keyed by seed and configuration id).
    pub seed: u64,
    /// Bootstrap resamples B (≥ 1, default 1000).
    #[serde(default = "default_resamples")]
    pub bootstrap_resamples: usize,
    /// Encounters per checkpoint chunk (≥ 1, default 1000).
    #[serde(default = "default_chunk")]
    pub chunk_encounters: u64,
    /// DAIDALUS v2.0.1 configuration file (relative to the experiment file); default: built in.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub daa_config: Option<String>,
    /// Single-valued parameters.
    #[serde(default)]
    pub fixed: Fixed,
    /// Axes.
    #[serde(default)]
    pub axes: Axes,
    /// Encounter sets.
    #[serde(default, rename = "encounter_set")]
    pub encounter_sets: Vec<SetSpec>,
    /// Named area-table sources beside the built-in `seebeseen`.
    #[serde(default, rename = "area_source", skip_serializing_if = "Vec::is_empty")]
    pub area_sources: Vec<AreaSourceSpec>,
    /// The DAA of aircraft with the `daa` role (default: [`DroneDaaSpec::default`] normalised).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drone_daa: Option<DroneDaaSpec>,
    /// Constants of the report's drone requirement (default: [`RequirementSpec::default`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub requirement: Option<RequirementSpec>,
}

fn default_resamples() -> usize {
    DEFAULT_RESAMPLES
}
fn default_chunk() -> u64 {
    DEFAULT_CHUNK
}

impl Experiment {
    /// Parses and validates an experiment text (`path` is used in messages only).
    pub fn parse(text: &str, path: &Path) -> Result<Self, StudyError> {
        let exp: Experiment = toml::from_str(text).map_err(|e| {
            let mut loc = Location::file(path);
            loc.line = e.span().map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            loc.field = e.span().and_then(|s| keys::field_at(text, s.start));
            StudyError::Invalid { location: loc, message: keys::unknown_key_message(e.message()) }
        })?;
        exp.validate(text, path)?;
        Ok(exp)
    }

    /// Reads, parses and validates an experiment file.
    pub fn read(path: &Path) -> Result<Self, StudyError> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::Invalid {
            location: Location::file(path),
            message: format!("cannot read the experiment file: {e}"),
        })?;
        Self::parse(&text, path)
    }

    /// The id prefix of set `i` (its `short`, else its name).
    pub fn short(&self, i: usize) -> &str {
        let s = &self.encounter_sets[i];
        s.short.as_deref().unwrap_or(&s.name)
    }

    /// Every default filled in: `[fixed]` holds each parameter that is not an axis, except
    /// `acquisition_draw`, `sensor_range_nmi` and `daa_delay_s` (left out when not given, so
    /// experiments written before the keys existed keep their hash; for the same reason an
    /// `[[area_source]]`'s `over` is left out when it is its default); a given `[drone_daa]`
    /// or `[requirement]` section is written whole.
    pub fn normalised(&self) -> Experiment {
        fn fill<T>(v: &mut Option<T>, axis: bool, default: Option<T>) {
            if !axis && v.is_none() {
                *v = default;
            }
        }
        let mut e = self.clone();
        let (f, a, d) = (&mut e.fixed, &e.axes, Fixed::defaults());
        fill(&mut f.visual_range_nmi, a.visual_range_nmi.is_some(), d.visual_range_nmi);
        fill(&mut f.beta_per_sr_s, a.beta_per_sr_s.is_some(), d.beta_per_sr_s);
        fill(&mut f.delay_s, a.delay_s.is_some(), d.delay_s);
        fill(&mut f.scan, a.scan.is_some(), d.scan);
        fill(&mut f.fov, a.fov.is_some(), d.fov);
        fill(&mut f.area_source, a.area_source.is_some(), d.area_source);
        fill(&mut f.pilot, a.pilot.is_some(), d.pilot);
        fill(&mut f.see, a.see.is_some(), d.see);
        fill(&mut f.post_acquisition, a.post_acquisition.is_some(), d.post_acquisition);
        fill(&mut f.delay_reference, a.delay_reference.is_some(), d.delay_reference);
        e.drone_daa = e.drone_daa.as_ref().map(DroneDaaSpec::normalised);
        for s in &mut e.area_sources {
            if s.over == Some(s.default_base()) {
                s.over = None;
            }
        }
        e
    }

    /// The `[drone_daa]` section with every default filled in.
    pub fn drone_daa(&self) -> DroneDaaSpec {
        self.drone_daa.clone().unwrap_or_default().normalised()
    }

    /// The `[requirement]` constants.
    pub fn requirement(&self) -> RequirementSpec {
        self.requirement.clone().unwrap_or_default()
    }

    /// The normalised TOML text (`DIR/experiment.toml`).
    pub fn to_toml(&self) -> Result<String, StudyError> {
        let body = toml::to_string(&self.normalised()).map_err(StudyError::Toml)?;
        Ok(format!("# seebeseen experiment (normalised: every default filled in)\n{body}"))
    }
}
