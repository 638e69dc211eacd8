//! The experiment file (TOML, unit-suffixed keys, unknown keys rejected): seed, encounter sets,
//! area-table sources, fixed parameters and axes. [`Experiment::parse`] checks everything that
//! can be checked without loading files, so a bad file fails before any work starts; the
//! errors name the file, the line, the key and what was expected. [`Experiment::normalised`]
//! fills in every default; its TOML text is what `DIR/experiment.toml` holds and what the
//! experiment hash is computed over.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::StudyError;
use crate::io::Location;

/// Default bootstrap resamples B (avoidance.md §5.4: B ≥ 1000).
pub const DEFAULT_RESAMPLES: usize = 1000;
/// Default checkpoint size, encounters per chunk.
pub const DEFAULT_CHUNK: u64 = 1000;
/// The built-in area-table source name (the tables embedded in the binary).
pub const BUILTIN_AREA_SOURCE: &str = "seebeseen";

/// Scan names (`acquisition::Scan::from_name`): a pattern with an optional mode suffix.
pub const SCANS: &[&str] = crate::acquisition::SCAN_NAMES;
/// Field-of-view names: the study's (120/80/15/17 deg), DEGAS's (110/90/35/20), unlimited.
pub const FOVS: &[&str] = &["study", "degas", "unlimited"];
/// Pilot-model modes.
pub const PILOTS: &[&str] = &["stochastic", "deterministic"];
/// Who sees and maneuvers.
pub const SEES: &[&str] = &["none", "own", "int", "both"];
/// Behaviour after acquisition.
pub const POSTS: &[&str] = &["latch", "track-while-in-fov"];
/// Acquisition draws: the correct per-step draw, or the DEGAS cumulative-probability quirk
/// (`acquisition::Draw`, sensitivity runs only).
pub const DRAWS: &[&str] = &["per-step", "degas-cumulative"];
/// Default acquisition draw. Left out of the normalised `[fixed]` when not given, so
/// experiments written before the key existed keep their hash.
pub const DEFAULT_DRAW: &str = "per-step";

/// How a set's encounters are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GeneratorKind {
    /// Built-in synthetic aircraft model on the set's geometry (no files; labelled synthetic).
    Synthetic,
    /// MIT LL em-model-manned-bayes model files (found in `model_dir`).
    MitLl,
}

/// One `[[encounter_set]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetSpec {
    /// Set name (e.g. "fixed-wing"); the `encounter_set` column.
    pub name: String,
    /// Slug prefix of its configuration ids (default: the name), `[a-z0-9_-]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub short: Option<String>,
    /// `synthetic` or `mit-ll`.
    pub generator: GeneratorKind,
    /// Geometry config: built-in `fixed-wing` / `rotary-wing` (configs/encounters/) or a TOML path
    /// (relative to the experiment file).
    pub encounter_config: String,
    /// Encounters in the set (ids 1..=count).
    pub count: u64,
    /// `mit-ll`: directory (or file) holding the model files (relative to the experiment file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_dir: Option<String>,
    /// Ownship airframe (ICAO); default from the class (c172 fixed-wing, r22 rotorcraft).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<String>,
    /// Intruder airframe (ICAO); default as for the ownship.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<String>,
}

/// One `[[area_source]]`: a DEGAS-format table directory (or CSV / areas.bin) under a name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaSourceSpec {
    /// Name used by the `area_source` axis (not `seebeseen`, which is built in).
    pub name: String,
    /// Path (relative to the experiment file).
    pub path: String,
}

/// Single-valued parameters (`[fixed]`); every key may instead be an axis.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fixed {
    /// Meteorological visual range R, nmi (> 0). Default 3 (the VFR minimum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub visual_range_nmi: Option<f64>,
    /// Search effectiveness β, sr⁻¹·s⁻¹ (≥ 0). Default 17000.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_per_sr_s: Option<f64>,
    /// Scan pattern (`none|uniform|weighted`). Default weighted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scan: Option<String>,
    /// Field of view (`study|degas|unlimited`). Default study.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<String>,
    /// Delay from acquisition to the pilot trigger, s (≥ 0). Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_s: Option<f64>,
    /// Ownship airframe for every set (overrides the class default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<String>,
    /// Intruder airframe for every set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<String>,
    /// Area-table source name. Default `seebeseen`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area_source: Option<String>,
    /// Pilot model (`stochastic|deterministic`). Default stochastic.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pilot: Option<String>,
    /// Who sees and maneuvers (`none|own|int|both`). Default both.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub see: Option<String>,
    /// After acquisition (`latch|track-while-in-fov`). Default latch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub post_acquisition: Option<String>,
    /// Acquisition draw (`per-step|degas-cumulative`). Default per-step (the correct one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acquisition_draw: Option<String>,
}

/// Multi-valued parameters (`[axes]`): the grid is their Cartesian product per set.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axes {
    /// R values, nmi.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub visual_range_nmi: Option<Vec<f64>>,
    /// β values, sr⁻¹·s⁻¹.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta_per_sr_s: Option<Vec<f64>>,
    /// Scan patterns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scan: Option<Vec<String>>,
    /// Fields of view.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<Vec<String>>,
    /// Response delays, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delay_s: Option<Vec<f64>>,
    /// Ownship airframes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ownship: Option<Vec<String>>,
    /// Intruder airframes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intruder: Option<Vec<String>>,
    /// Area-table sources.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area_source: Option<Vec<String>>,
    /// Pilot modes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pilot: Option<Vec<String>>,
    /// Who sees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub see: Option<Vec<String>>,
    /// Post-acquisition behaviours.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub post_acquisition: Option<Vec<String>>,
    /// Acquisition draws.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acquisition_draw: Option<Vec<String>>,
    /// Subset of the declared encounter sets (default: all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub encounter_set: Option<Vec<String>>,
}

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
}

fn default_resamples() -> usize {
    DEFAULT_RESAMPLES
}
fn default_chunk() -> u64 {
    DEFAULT_CHUNK
}

/// Levenshtein distance (for "did you mean" suggestions).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            cur.push((prev[j] + usize::from(ca != *cb)).min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The closest expected key: a unit-suffixed extension of `found` or within edit distance 3.
fn suggest<'a>(found: &str, expected: &[&'a str]) -> Option<&'a str> {
    if let Some(e) = expected.iter().find(|e| e.starts_with(found) || found.starts_with(*e)) {
        return Some(e);
    }
    expected.iter().map(|e| (distance(found, e), *e)).filter(|(d, _)| *d <= 3).min().map(|(_, e)| e)
}

/// Rewrites serde's "unknown field `x`, expected one of `a`, `b`" into a message with a suggestion.
fn unknown_key_message(msg: &str) -> String {
    let Some(rest) = msg.strip_prefix("unknown field `") else { return msg.to_string() };
    let Some((found, tail)) = rest.split_once('`') else { return msg.to_string() };
    let expected: Vec<&str> = tail.split('`').skip(1).step_by(2).collect();
    let list = expected.iter().map(|e| format!("`{e}`")).collect::<Vec<_>>().join(", ");
    match suggest(found, &expected) {
        Some(s) => {
            format!("unknown key `{found}`; did you mean `{s}`? (keys carry their unit; expected one of {list})")
        }
        None => format!("unknown key `{found}` (expected one of {list})"),
    }
}

/// 1-based line of `key = …` inside `[section]` (the `nth` table of that name for arrays of
/// tables; `""` = top level), if found.
pub(crate) fn line_of(text: &str, section: &str, nth: usize, key: &str) -> Option<usize> {
    let mut current = String::new();
    let mut seen = 0usize;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(h) = line.strip_prefix('[') {
            current = h.trim_start_matches('[').split(']').next().unwrap_or("").trim().to_string();
            if current == section {
                seen += 1;
            }
            continue;
        }
        let in_section = current == section && (section.is_empty() || seen == nth + 1);
        if in_section {
            if let Some(rest) = line.strip_prefix(key) {
                if rest.trim_start().starts_with('=') {
                    return Some(i + 1);
                }
            }
        }
    }
    None
}

/// (key, `[fixed]` value, `[axes]` values) of a numeric parameter.
type NumberParam<'a> = (&'static str, Option<f64>, Option<&'a Vec<f64>>);
/// (key, `[fixed]` value, `[axes]` values) of a named parameter.
type NameParam<'a> = (&'static str, &'a Option<String>, &'a Option<Vec<String>>);

/// Validation context: file, text, and the error constructor.
struct Check<'a> {
    path: &'a Path,
    text: &'a str,
}

impl Check<'_> {
    fn err(&self, section: &str, nth: usize, key: &str, message: String) -> StudyError {
        let mut loc = Location::file(self.path);
        loc.line = line_of(self.text, section, nth, key);
        let field = if section.is_empty() {
            key.to_string()
        } else if section == "encounter_set" || section == "area_source" {
            format!("{section}[{nth}].{key}")
        } else {
            format!("{section}.{key}")
        };
        StudyError::Invalid { location: loc.with_field(field), message }
    }
}

fn check_number(key: &str, v: f64) -> Result<(), String> {
    let ok = v.is_finite()
        && match key {
            "visual_range_nmi" => v > 0.0,
            _ => v >= 0.0,
        };
    if ok {
        return Ok(());
    }
    Err(match key {
        "visual_range_nmi" => format!("{v} (expected a finite visual range > 0 nmi)"),
        "beta_per_sr_s" => format!("{v} (expected a finite search effectiveness ≥ 0 sr⁻¹·s⁻¹)"),
        _ => format!("{v} (expected a finite delay ≥ 0 s)"),
    })
}

fn check_name(key: &str, v: &str) -> Result<(), String> {
    let allowed: &[&str] = match key {
        "scan" => SCANS,
        "fov" => FOVS,
        "pilot" => PILOTS,
        "see" => SEES,
        "post_acquisition" => POSTS,
        "acquisition_draw" => DRAWS,
        _ => {
            return if v.trim().is_empty() {
                Err("empty name (expected an ICAO designator or a name)".into())
            } else {
                Ok(())
            };
        }
    };
    if allowed.contains(&v) { Ok(()) } else { Err(format!("`{v}` (expected one of {})", allowed.join(", "))) }
}

fn slug_ok(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_')
}

impl Experiment {
    /// Parses and validates an experiment text (`path` is used in messages only).
    pub fn parse(text: &str, path: &Path) -> Result<Self, StudyError> {
        let exp: Experiment = toml::from_str(text).map_err(|e| {
            let mut loc = Location::file(path);
            loc.line = e.span().map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            StudyError::Invalid { location: loc, message: unknown_key_message(e.message()) }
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

    /// Every check that needs no file: names, counts, axes, ranges, contradictions.
    pub fn validate(&self, text: &str, path: &Path) -> Result<(), StudyError> {
        let c = Check { path, text };
        if self.name.trim().is_empty() {
            return Err(c.err("", 0, "name", "empty (expected an experiment name)".into()));
        }
        if self.bootstrap_resamples == 0 {
            return Err(c.err(
                "",
                0,
                "bootstrap_resamples",
                "0 (expected ≥ 1; 1000 or more for study-grade CIs)".into(),
            ));
        }
        if self.chunk_encounters == 0 {
            return Err(c.err("", 0, "chunk_encounters", "0 (expected ≥ 1 encounters per checkpoint)".into()));
        }
        if self.encounter_sets.is_empty() {
            return Err(c.err("", 0, "encounter_set", "no [[encounter_set]] declared (expected at least one)".into()));
        }
        for (i, s) in self.encounter_sets.iter().enumerate() {
            if s.name.trim().is_empty() {
                return Err(c.err("encounter_set", i, "name", "empty (expected a set name)".into()));
            }
            if self.encounter_sets[..i].iter().any(|o| o.name == s.name) {
                return Err(c.err("encounter_set", i, "name", format!("duplicate set name `{}`", s.name)));
            }
            let short = self.short(i);
            if !slug_ok(short) {
                return Err(c.err(
                    "encounter_set",
                    i,
                    if s.short.is_some() { "short" } else { "name" },
                    format!("`{short}` is not a valid id prefix (expected lowercase letters, digits, - or _)"),
                ));
            }
            if (0..i).any(|j| self.short(j) == short) {
                return Err(c.err("encounter_set", i, "short", format!("duplicate id prefix `{short}`")));
            }
            if s.count == 0 || s.count > 1_000_000_000 {
                return Err(c.err("encounter_set", i, "count", format!("{} (expected 1 ..= 1e9 encounters)", s.count)));
            }
            if s.encounter_config.trim().is_empty() {
                return Err(c.err(
                    "encounter_set",
                    i,
                    "encounter_config",
                    "empty (expected `fixed-wing`, `rotary-wing` or a TOML path)".into(),
                ));
            }
            if s.generator == GeneratorKind::Synthetic && s.model_dir.is_some() {
                return Err(c.err(
                    "encounter_set",
                    i,
                    "model_dir",
                    "given for a synthetic set (contradictory: model files are used only with generator = \"mit-ll\")"
                        .into(),
                ));
            }
            for (k, v) in [("ownship", &s.ownship), ("intruder", &s.intruder)] {
                if let Some(v) = v {
                    check_name(k, v).map_err(|m| c.err("encounter_set", i, k, m))?;
                    let global = if k == "ownship" {
                        self.fixed.ownship.is_some() || self.axes.ownship.is_some()
                    } else {
                        self.fixed.intruder.is_some() || self.axes.intruder.is_some()
                    };
                    if global {
                        return Err(c.err(
                            "encounter_set",
                            i,
                            k,
                            format!("`{k}` is set here and in [fixed] or [axes] (contradictory: set it in one place)"),
                        ));
                    }
                }
            }
        }
        for (i, a) in self.area_sources.iter().enumerate() {
            if a.name == BUILTIN_AREA_SOURCE || !slug_ok(&a.name) {
                return Err(c.err(
                    "area_source",
                    i,
                    "name",
                    format!("`{}` (expected a lowercase name other than the built-in `{BUILTIN_AREA_SOURCE}`)", a.name),
                ));
            }
            if self.area_sources[..i].iter().any(|o| o.name == a.name) {
                return Err(c.err("area_source", i, "name", format!("duplicate area source `{}`", a.name)));
            }
            if a.path.trim().is_empty() {
                return Err(c.err(
                    "area_source",
                    i,
                    "path",
                    "empty (expected a table directory, CSV or areas.bin)".into(),
                ));
            }
        }
        self.validate_parameters(&c)
    }

    fn validate_parameters(&self, c: &Check<'_>) -> Result<(), StudyError> {
        let f = &self.fixed;
        let a = &self.axes;
        let numbers: [NumberParam<'_>; 3] = [
            ("visual_range_nmi", f.visual_range_nmi, a.visual_range_nmi.as_ref()),
            ("beta_per_sr_s", f.beta_per_sr_s, a.beta_per_sr_s.as_ref()),
            ("delay_s", f.delay_s, a.delay_s.as_ref()),
        ];
        for (k, fv, av) in numbers {
            if fv.is_some() && av.is_some() {
                return Err(c.err(
                    "axes",
                    0,
                    k,
                    format!("`{k}` is set in both [fixed] and [axes] (contradictory: keep one)"),
                ));
            }
            if let Some(v) = fv {
                check_number(k, v).map_err(|m| c.err("fixed", 0, k, m))?;
            }
            if let Some(vs) = av {
                if vs.is_empty() {
                    return Err(c.err("axes", 0, k, "empty axis (expected at least one value)".into()));
                }
                for (i, v) in vs.iter().enumerate() {
                    check_number(k, *v).map_err(|m| c.err("axes", 0, k, m))?;
                    if vs[..i].contains(v) {
                        return Err(c.err("axes", 0, k, format!("duplicate value {v} (expected distinct values)")));
                    }
                }
            }
        }
        let names: [NameParam<'_>; 9] = [
            ("scan", &f.scan, &a.scan),
            ("fov", &f.fov, &a.fov),
            ("ownship", &f.ownship, &a.ownship),
            ("intruder", &f.intruder, &a.intruder),
            ("area_source", &f.area_source, &a.area_source),
            ("pilot", &f.pilot, &a.pilot),
            ("see", &f.see, &a.see),
            ("post_acquisition", &f.post_acquisition, &a.post_acquisition),
            ("acquisition_draw", &f.acquisition_draw, &a.acquisition_draw),
        ];
        for (k, fv, av) in names {
            if fv.is_some() && av.is_some() {
                return Err(c.err(
                    "axes",
                    0,
                    k,
                    format!("`{k}` is set in both [fixed] and [axes] (contradictory: keep one)"),
                ));
            }
            let check = |v: &str| -> Result<(), String> {
                check_name(k, v)?;
                if k == "area_source" && v != BUILTIN_AREA_SOURCE && !self.area_sources.iter().any(|s| s.name == v) {
                    return Err(format!(
                        "`{v}` is not a declared area source (expected `{BUILTIN_AREA_SOURCE}` or a [[area_source]] name)"
                    ));
                }
                Ok(())
            };
            if let Some(v) = fv {
                check(v).map_err(|m| c.err("fixed", 0, k, m))?;
            }
            if let Some(vs) = av {
                if vs.is_empty() {
                    return Err(c.err("axes", 0, k, "empty axis (expected at least one value)".into()));
                }
                for (i, v) in vs.iter().enumerate() {
                    check(v).map_err(|m| c.err("axes", 0, k, m))?;
                    if vs[..i].contains(v) {
                        return Err(c.err("axes", 0, k, format!("duplicate value `{v}` (expected distinct values)")));
                    }
                }
            }
        }
        if let Some(sets) = &a.encounter_set {
            if sets.is_empty() {
                return Err(c.err("axes", 0, "encounter_set", "empty axis (expected at least one set name)".into()));
            }
            for (i, s) in sets.iter().enumerate() {
                if !self.encounter_sets.iter().any(|e| &e.name == s) {
                    return Err(c.err(
                        "axes",
                        0,
                        "encounter_set",
                        format!("`{s}` is not a declared [[encounter_set]] name"),
                    ));
                }
                if sets[..i].contains(s) {
                    return Err(c.err("axes", 0, "encounter_set", format!("duplicate value `{s}`")));
                }
            }
        }
        Ok(())
    }

    /// The id prefix of set `i` (its `short`, else its name).
    pub fn short(&self, i: usize) -> &str {
        let s = &self.encounter_sets[i];
        s.short.as_deref().unwrap_or(&s.name)
    }

    /// Every default filled in: `[fixed]` holds each parameter that is not an axis.
    pub fn normalised(&self) -> Experiment {
        let mut e = self.clone();
        let (f, a) = (&mut e.fixed, &e.axes);
        let fill_num = |v: &mut Option<f64>, axis: bool, d: f64| {
            if !axis && v.is_none() {
                *v = Some(d);
            }
        };
        fill_num(&mut f.visual_range_nmi, a.visual_range_nmi.is_some(), 3.0);
        fill_num(&mut f.beta_per_sr_s, a.beta_per_sr_s.is_some(), 17000.0);
        fill_num(&mut f.delay_s, a.delay_s.is_some(), 10.0);
        let fill = |v: &mut Option<String>, axis: bool, d: &str| {
            if !axis && v.is_none() {
                *v = Some(d.to_string());
            }
        };
        fill(&mut f.scan, a.scan.is_some(), "weighted");
        fill(&mut f.fov, a.fov.is_some(), "study");
        fill(&mut f.area_source, a.area_source.is_some(), BUILTIN_AREA_SOURCE);
        fill(&mut f.pilot, a.pilot.is_some(), "stochastic");
        fill(&mut f.see, a.see.is_some(), "both");
        fill(&mut f.post_acquisition, a.post_acquisition.is_some(), "latch");
        e
    }

    /// The normalised TOML text (`DIR/experiment.toml`).
    pub fn to_toml(&self) -> Result<String, StudyError> {
        let body = toml::to_string(&self.normalised())
            .map_err(|e| StudyError::Setup(format!("cannot serialise the experiment: {e}")))?;
        Ok(format!("# seebeseen experiment (normalised: every default filled in)\n{body}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_prefer_the_unit_suffixed_key() {
        assert_eq!(suggest("visual_range", &["beta_per_sr_s", "visual_range_nmi"]), Some("visual_range_nmi"));
        assert_eq!(suggest("beta", &["visual_range_nmi", "beta_per_sr_s"]), Some("beta_per_sr_s"));
        assert_eq!(suggest("delay", &["delay_s"]), Some("delay_s"));
        assert_eq!(suggest("zzzzzzzz", &["delay_s"]), None);
        assert_eq!(distance("kitten", "sitting"), 3);
    }

    #[test]
    fn line_of_finds_keys_in_sections() {
        let t = "name = \"x\"\n[axes]\nscan = []\n[[encounter_set]]\ncount = 1\n[[encounter_set]]\ncount = 2\n";
        assert_eq!(line_of(t, "", 0, "name"), Some(1));
        assert_eq!(line_of(t, "axes", 0, "scan"), Some(3));
        assert_eq!(line_of(t, "encounter_set", 1, "count"), Some(7));
        assert_eq!(line_of(t, "fixed", 0, "scan"), None);
    }
}
