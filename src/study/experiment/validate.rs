//! Validation of an experiment before any work (`Experiment::validate`): names, counts, id
//! prefixes, value ranges with units, axes (non-empty, distinct, known names) and contradictory
//! settings (a key both in `[fixed]` and `[axes]`, per-set airframes beside global ones, model
//! files for a synthetic set). Every error names the file, the line, the key and what was expected.

use std::path::Path;

use super::Experiment;
use super::keys::line_of;
use super::schema::{
    BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE, DELAY_REFERENCES, DRAWS, FOVS, GeneratorKind, PILOTS, POSTS, SCANS, SEES,
};
use crate::io::Location;
use crate::study::StudyError;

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
        "delay_reference" => DELAY_REFERENCES,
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
        let names: [NameParam<'_>; 10] = [
            ("scan", &f.scan, &a.scan),
            ("fov", &f.fov, &a.fov),
            ("ownship", &f.ownship, &a.ownship),
            ("intruder", &f.intruder, &a.intruder),
            ("area_source", &f.area_source, &a.area_source),
            ("pilot", &f.pilot, &a.pilot),
            ("see", &f.see, &a.see),
            ("post_acquisition", &f.post_acquisition, &a.post_acquisition),
            ("acquisition_draw", &f.acquisition_draw, &a.acquisition_draw),
            ("delay_reference", &f.delay_reference, &a.delay_reference),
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
                if k == "area_source"
                    && v != BUILTIN_AREA_SOURCE
                    && v != DEGAS_AREA_SOURCE
                    && !self.area_sources.iter().any(|s| s.name == v)
                {
                    return Err(format!(
                        "`{v}` is not a declared area source (expected `{BUILTIN_AREA_SOURCE}`, `{DEGAS_AREA_SOURCE}` or a [[area_source]] name)"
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
}
