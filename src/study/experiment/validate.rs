//! Validation of an experiment before any work (`Experiment::validate`): names, counts, id
//! prefixes, value ranges with units (the parameters' own rules, `acquisition::limits` and
//! `SimConfig::RESPONSE_DELAY_S`), axes (non-empty, distinct, known names) and contradictory
//! settings (a key both in `[fixed]` and `[axes]`, per-set airframes beside global ones, model
//! files for a synthetic set). Named choices (scan, fov, pilot, …) are typed, so parsing has
//! already checked their spelling. Every error names the file, the line, the key and what was
//! expected.

use std::fmt::Display;
use std::path::Path;

use super::Experiment;
use super::keys::line_of;
use super::schema::{Axes, BUILTIN_AREA_SOURCE, DEGAS_AREA_SOURCE, Fixed, GeneratorKind};
use crate::acquisition::limits::{self, Rule};
use crate::io::Location;
use crate::sim::{DaaEquipment, SensorModel, SimConfig};
use crate::study::StudyError;

/// One parameter: its key, `[fixed]` value and `[axes]` values.
struct Param<'a, T> {
    key: &'static str,
    fixed: Option<&'a T>,
    axis: Option<&'a Vec<T>>,
}

/// The `[fixed]`-like and `[axes]`-like tables of one parameter check.
struct Tables {
    fixed: Table,
    axes: Table,
}

/// Validation context: file, text, and the error constructor.
struct Check<'a> {
    path: &'a Path,
    text: &'a str,
}

/// Where a table's keys are: its header (`fixed`, `encounter_set.axes`), which table of that
/// header (for the line) and the prefix of its qualified keys (`fixed`, `encounter_set[2].axes`).
#[derive(Clone)]
struct Table {
    header: &'static str,
    nth: usize,
    prefix: String,
}

impl Table {
    fn named(header: &'static str) -> Self {
        Table { header, nth: 0, prefix: header.to_string() }
    }
}

impl Check<'_> {
    fn err(&self, section: &str, nth: usize, key: &str, message: String) -> StudyError {
        let field = if section.is_empty() {
            key.to_string()
        } else if section == "encounter_set" || section == "area_source" {
            format!("{section}[{nth}].{key}")
        } else {
            format!("{section}.{key}")
        };
        self.err_in(section, nth, field, key, message)
    }

    fn err_at(&self, t: &Table, key: &str, message: String) -> StudyError {
        self.err_in(t.header, t.nth, format!("{}.{key}", t.prefix), key, message)
    }

    fn err_in(&self, header: &str, nth: usize, field: String, key: &str, message: String) -> StudyError {
        let mut loc = Location::file(self.path);
        loc.line = line_of(self.text, header, nth, key);
        StudyError::Invalid { location: loc.with_field(field), message }
    }
}

/// `v` by `rule`, as an experiment message says it.
fn check_number(rule: Rule, v: f64) -> Result<(), String> {
    rule.check(v).map(|_| ()).map_err(|e| format!("{v} (expected {})", e.expected))
}

/// An airframe or area-source name: not empty.
fn check_name(v: &str) -> Result<(), String> {
    if v.trim().is_empty() { Err("empty name (expected an ICAO designator or a name)".into()) } else { Ok(()) }
}

/// No check beyond parsing (typed choices).
fn none<T>(_: &T) -> Result<(), String> {
    Ok(())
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
                    check_name(v).map_err(|m| c.err("encounter_set", i, k, m))?;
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

    /// Checks one parameter: not both fixed and an axis, every value by `check`, axes
    /// non-empty and distinct (`quote`: values are names, written in backticks).
    fn check_param<T: PartialEq + Display>(
        c: &Check<'_>,
        at: &Tables,
        p: Param<'_, T>,
        quote: bool,
        check: impl Fn(&T) -> Result<(), String>,
    ) -> Result<(), StudyError> {
        let k = p.key;
        if p.fixed.is_some() && p.axis.is_some() {
            return Err(c.err_at(
                &at.axes,
                k,
                format!("`{k}` is set in both [fixed] and [axes] (contradictory: keep one)"),
            ));
        }
        if let Some(v) = p.fixed {
            check(v).map_err(|m| c.err_at(&at.fixed, k, m))?;
        }
        if let Some(vs) = p.axis {
            if vs.is_empty() {
                return Err(c.err_at(&at.axes, k, "empty axis (expected at least one value)".into()));
            }
            for (i, v) in vs.iter().enumerate() {
                check(v).map_err(|m| c.err_at(&at.axes, k, m))?;
                if vs[..i].contains(v) {
                    let v = if quote { format!("`{v}`") } else { v.to_string() };
                    return Err(c.err_at(&at.axes, k, format!("duplicate value {v} (expected distinct values)")));
                }
            }
        }
        Ok(())
    }

    /// The experiment's parameters, then each set's own axes.
    fn validate_parameters(&self, c: &Check<'_>) -> Result<(), StudyError> {
        let global = Tables { fixed: Table::named("fixed"), axes: Table::named("axes") };
        self.validate_table(c, &self.fixed, &self.axes, &global)?;
        let mut nth = 0;
        for (i, s) in self.encounter_sets.iter().enumerate() {
            let Some(own) = &s.axes else { continue };
            let axes = Table { header: "encounter_set.axes", nth, prefix: format!("encounter_set[{i}].axes") };
            nth += 1;
            if own.encounter_set.is_some() {
                let m = "`encounter_set` in a set's axes (expected it in [axes] only)".to_string();
                return Err(c.err_at(&axes, "encounter_set", m));
            }
            let both = |g: bool, o: bool, key: &str| (g && o).then(|| key.to_string());
            let clash = [
                both(s.ownship.is_some(), own.ownship.is_some(), "ownship"),
                both(s.intruder.is_some(), own.intruder.is_some(), "intruder"),
            ]
            .into_iter()
            .flatten()
            .chain(self.axes.keys().into_iter().filter(|k| own.keys().contains(k)).map(str::to_string))
            .next();
            if let Some(k) = clash {
                let m =
                    format!("`{k}` is set in this set's axes and for the set or in [axes] (contradictory: keep one)");
                return Err(c.err_at(&axes, &k, m));
            }
            // A set's axis replaces the [fixed] value for that set.
            let tables = Tables { fixed: Table::named("fixed"), axes };
            self.validate_table(c, &Fixed::default(), own, &tables)?;
        }
        self.validate_drone(c)
    }

    /// The `[drone_daa]` and `[requirement]` sections.
    fn validate_drone(&self, c: &Check<'_>) -> Result<(), StudyError> {
        if let Some(d) = &self.drone_daa {
            let t = Table::named("drone_daa");
            if d.daa_config.as_ref().is_some_and(|p| p.trim().is_empty()) {
                return Err(c.err_at(&t, "daa_config", "empty (expected a .conf path or builtin:do365a)".into()));
            }
            if d.alerter == Some(0) {
                return Err(c.err_at(&t, "alerter", "0 (expected a 1-based alerter index)".into()));
            }
            let sensor = [
                (SensorModel::AZ_DEG, d.field_of_regard_az_deg),
                (SensorModel::EL_DEG, d.field_of_regard_el_deg),
                (SensorModel::UPDATE_PERIOD_S, d.update_period_s),
                (SensorModel::LATENCY_S, d.latency_s),
                (DaaEquipment::ALERT_LEVEL, d.alert_level.map(f64::from)),
            ];
            for (rule, v) in sensor {
                if let Some(v) = v {
                    check_number(rule, v).map_err(|m| c.err_at(&t, rule.key, m))?;
                }
            }
        }
        if let Some(r) = &self.requirement {
            let t = Table::named("requirement");
            let probability = Rule::new("", "a probability in (0, 1]", |v| v > 0.0 && v <= 1.0);
            let values = [
                ("rr_limit", r.rr_limit),
                ("p_mac_given_nmac_crewed", r.p_mac_given_nmac_crewed),
                ("p_mac_given_nmac_drone", r.p_mac_given_nmac_drone[0]),
                ("p_mac_given_nmac_drone", r.p_mac_given_nmac_drone[1]),
            ];
            for (key, v) in values {
                check_number(probability, v).map_err(|m| c.err_at(&t, key, m))?;
            }
        }
        Ok(())
    }

    /// The parameters of one `[fixed]` and `[axes]` pair.
    fn validate_table(&self, c: &Check<'_>, f: &Fixed, a: &Axes, at: &Tables) -> Result<(), StudyError> {
        let numbers = [
            (limits::VISUAL_RANGE_NMI, &f.visual_range_nmi, &a.visual_range_nmi),
            (limits::BETA_PER_SR_S, &f.beta_per_sr_s, &a.beta_per_sr_s),
            (SimConfig::RESPONSE_DELAY_S, &f.delay_s, &a.delay_s),
            (SensorModel::RANGE_NMI, &f.sensor_range_nmi, &a.sensor_range_nmi),
            (DaaEquipment::DELAY_S, &f.daa_delay_s, &a.daa_delay_s),
        ];
        for (rule, fixed, axis) in numbers {
            let p = Param { key: rule.key, fixed: fixed.as_ref(), axis: axis.as_ref() };
            Self::check_param(c, at, p, false, |v| check_number(rule, *v))?;
        }
        Self::check_param(c, at, Param { key: "scan", fixed: f.scan.as_ref(), axis: a.scan.as_ref() }, true, none)?;
        Self::check_param(c, at, Param { key: "fov", fixed: f.fov.as_ref(), axis: a.fov.as_ref() }, true, none)?;
        let names = [("ownship", &f.ownship, &a.ownship), ("intruder", &f.intruder, &a.intruder)];
        for (key, fixed, axis) in names {
            let p = Param { key, fixed: fixed.as_ref(), axis: axis.as_ref() };
            Self::check_param(c, at, p, true, |v: &String| check_name(v))?;
        }
        let area = Param { key: "area_source", fixed: f.area_source.as_ref(), axis: a.area_source.as_ref() };
        Self::check_param(c, at, area, true, |v: &String| {
            check_name(v)?;
            if v != BUILTIN_AREA_SOURCE && v != DEGAS_AREA_SOURCE && !self.area_sources.iter().any(|s| &s.name == v) {
                return Err(format!(
                    "`{v}` is not a declared area source (expected `{BUILTIN_AREA_SOURCE}`, `{DEGAS_AREA_SOURCE}` or a [[area_source]] name)"
                ));
            }
            Ok(())
        })?;
        Self::check_param(c, at, Param { key: "pilot", fixed: f.pilot.as_ref(), axis: a.pilot.as_ref() }, true, none)?;
        Self::check_param(c, at, Param { key: "see", fixed: f.see.as_ref(), axis: a.see.as_ref() }, true, none)?;
        let post =
            Param { key: "post_acquisition", fixed: f.post_acquisition.as_ref(), axis: a.post_acquisition.as_ref() };
        Self::check_param(c, at, post, true, none)?;
        let draw =
            Param { key: "acquisition_draw", fixed: f.acquisition_draw.as_ref(), axis: a.acquisition_draw.as_ref() };
        Self::check_param(c, at, draw, true, none)?;
        let dref =
            Param { key: "delay_reference", fixed: f.delay_reference.as_ref(), axis: a.delay_reference.as_ref() };
        Self::check_param(c, at, dref, true, none)?;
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
