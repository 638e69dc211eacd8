//! Reader of DAIDALUS `.conf` files (avoidance.md §6.4–6.5): `key = value [unit]` lines, `#`
//! comments. Absent keys keep the v2.0.1 defaults of [`Config::default`]; unknown keys, unknown
//! or mismatched units and malformed values are errors naming the file, line and key.

use std::collections::BTreeMap;
use std::path::Path;

use super::config::{AlertLevel, Alerter, Config};
use super::detector::{Detector, WcvKind, WcvTable};
use super::region::Region;
use super::si;
use crate::io::{Located, Location};

/// What is wrong with a `.conf` entry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ConfError {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(String),
    /// A line is not `key = value [unit]`.
    #[error("malformed line {0:?} (expected `key = value [unit]`)")]
    Syntax(String),
    /// The key is not a DAIDALUS v2.0.1 parameter.
    #[error("unknown key (not a DAIDALUS v2.0.1 parameter or a key of a declared alerter)")]
    UnknownKey,
    /// The unit is unknown or of the wrong dimension.
    #[error("unit [{unit}] is not a {expected} unit (expected one of {allowed})")]
    Unit {
        /// Unit as written.
        unit: String,
        /// Expected dimension.
        expected: &'static str,
        /// Accepted spellings.
        allowed: &'static str,
    },
    /// The value does not parse.
    #[error("value {value:?} is not {expected}")]
    Value {
        /// Value as written.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// A declared alerter misses a required key.
    #[error("missing key (required by alerter `{0}`)")]
    Missing(String),
    /// A declared alerter has no `<name>_alert_1_*` keys.
    #[error(
        "alerter `{0}` has no alert levels (expected at least {0}_alert_1_detector, {0}_alert_1_alerting_time and {0}_alert_1_region)"
    )]
    NoLevels(String),
    /// A `builtin:` label that names no built-in configuration.
    #[error(
        "unknown built-in DAIDALUS configuration (--daa-config or daa_config: expected {} or a .conf file)",
        super::builtin::BUILTIN_LABELS.join(", ")
    )]
    UnknownBuiltin,
    /// A detector class other than WCV_TAUMOD, WCV_TCPA, WCV_TEP, CDCylinder/CD3D.
    #[error("unsupported detector class {0:?} (supported: WCV_TAUMOD, WCV_TCPA, WCV_TEP, CDCylinder, CD3D)")]
    Detector(String),
}

/// A located `.conf` error.
pub type ConfFileError = Located<ConfError>;

#[derive(Clone, Copy)]
enum Dim {
    Length,
    Speed,
    Time,
    Angle,
    Accel,
    TurnRate,
    Unitless,
}

impl Dim {
    fn factor(self, unit: &str) -> Result<f64, ConfError> {
        let f = match (self, unit) {
            (Dim::Length, "m") => 1.0,
            (Dim::Length, "ft") => si::FT,
            (Dim::Length, "nmi" | "NM") => si::NMI,
            (Dim::Length, "km") => 1000.0,
            (Dim::Speed, "m/s") => 1.0,
            (Dim::Speed, "knot" | "kn" | "kts" | "kt") => si::KNOT,
            (Dim::Speed, "fpm" | "ft/min") => si::FPM,
            (Dim::Speed, "ft/s") => si::FT,
            (Dim::Time, "s") => 1.0,
            (Dim::Time, "min") => 60.0,
            (Dim::Time, "ms") => 1e-3,
            (Dim::Time, "h" | "hr") => 3600.0,
            (Dim::Angle, "deg") => si::DEG,
            (Dim::Angle, "rad") => 1.0,
            (Dim::Accel, "m/s^2") => 1.0,
            (Dim::Accel, "G") => si::G,
            (Dim::Accel, "ft/s^2") => si::FT,
            (Dim::TurnRate, "deg/s") => si::DEG,
            (Dim::TurnRate, "rad/s") => 1.0,
            (_, "" | "unitless" | "unspecified") => 1.0,
            _ => {
                let (expected, allowed) = self.names();
                return Err(ConfError::Unit { unit: unit.to_string(), expected, allowed });
            }
        };
        Ok(f)
    }

    fn names(self) -> (&'static str, &'static str) {
        match self {
            Dim::Length => ("length", "m, ft, nmi, km"),
            Dim::Speed => ("speed", "m/s, knot, fpm, ft/s"),
            Dim::Time => ("time", "s, min, ms, h"),
            Dim::Angle => ("angle", "deg, rad"),
            Dim::Accel => ("acceleration", "m/s^2, G, ft/s^2"),
            Dim::TurnRate => ("turn-rate", "deg/s, rad/s"),
            Dim::Unitless => ("dimensionless", "unitless (or none)"),
        }
    }
}

struct Entry {
    line: usize,
    key: String,
    value: String,
    unit: String,
}

impl Entry {
    fn real(&self, dim: Dim) -> Result<f64, ConfError> {
        let v: f64 =
            self.value.parse().map_err(|_| ConfError::Value { value: self.value.clone(), expected: "a number" })?;
        if !v.is_finite() {
            return Err(ConfError::Value { value: self.value.clone(), expected: "a finite number" });
        }
        Ok(v * dim.factor(&self.unit)?)
    }
    fn boolean(&self) -> Result<bool, ConfError> {
        match self.value.to_ascii_lowercase().as_str() {
            "true" => Ok(true),
            "false" => Ok(false),
            _ => Err(ConfError::Value { value: self.value.clone(), expected: "true or false" }),
        }
    }
    fn int(&self) -> Result<i64, ConfError> {
        self.value.parse().map_err(|_| ConfError::Value { value: self.value.clone(), expected: "an integer" })
    }
    fn region(&self) -> Result<Region, ConfError> {
        Region::parse(&self.value)
            .ok_or_else(|| ConfError::Value { value: self.value.clone(), expected: "a region (NONE, FAR, MID, NEAR)" })
    }
}

/// One line of a `.conf` file.
enum Line {
    /// Empty or a `#` comment.
    Blank,
    /// `key = value [unit]` (unit empty when absent).
    Setting { key: String, value: String, unit: String },
    /// Anything else: no `=`, or a unit bracket left open.
    Malformed,
}

fn split_line(raw: &str) -> Line {
    let line = raw.trim();
    if line.is_empty() || line.starts_with('#') {
        return Line::Blank;
    }
    let Some((key, rest)) = line.split_once('=') else { return Line::Malformed };
    let rest = rest.trim();
    let (value, unit) = match rest.find('[') {
        Some(i) => {
            let Some(unit) = rest[i + 1..].trim_end().strip_suffix(']') else { return Line::Malformed };
            (rest[..i].trim(), unit.trim())
        }
        None => (rest, ""),
    };
    Line::Setting { key: key.trim().to_string(), value: value.to_string(), unit: unit.to_string() }
}

/// Reads a `.conf` file.
pub fn read(path: &Path) -> Result<Config, ConfFileError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Located::new(Location::file(path), ConfError::Io(e.to_string())))?;
    parse(&text, path)
}

/// Parses `.conf` text; `path` is used in error locations.
pub fn parse(text: &str, path: &Path) -> Result<Config, ConfFileError> {
    let mut entries = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        match split_line(raw) {
            Line::Malformed => {
                return Err(Located::new(Location::file(path).at_line(i + 1), ConfError::Syntax(raw.to_string())));
            }
            Line::Blank => {}
            Line::Setting { key, value, unit } => entries.push(Entry { line: i + 1, key, value, unit }),
        }
    }
    let at = |e: &Entry| Location::file(path).at_line(e.line).with_field(e.key.clone());
    let mut c = Config::default();
    let alerters_entry = entries.iter().rev().find(|e| e.key == "alerters");
    let names: Vec<String> = alerters_entry
        .map(|e| e.value.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect())
        .unwrap_or_default();
    let mut alerter_keys: BTreeMap<String, BTreeMap<String, &Entry>> = BTreeMap::new();
    for e in &entries {
        let r = set_simple(&mut c, e);
        match r {
            Ok(true) => continue,
            Ok(false) => {}
            Err(k) => return Err(Located::new(at(e), k)),
        }
        let owner = names.iter().filter(|n| e.key.starts_with(&format!("{n}_"))).max_by_key(|n| n.len());
        match owner {
            Some(n) => {
                alerter_keys.entry(n.clone()).or_default().insert(e.key[n.len() + 1..].to_string(), e);
            }
            None => return Err(Located::new(at(e), ConfError::UnknownKey)),
        }
    }
    for n in &names {
        let keys = alerter_keys.remove(n).unwrap_or_default();
        let alerter = build_alerter(n, &keys, path)?;
        if alerter.levels.is_empty() {
            let loc = alerters_entry.map_or_else(|| Location::file(path), at);
            return Err(Located::new(loc, ConfError::NoLevels(n.clone())));
        }
        c.alerters.push(alerter);
    }
    Ok(c)
}

/// Sets a non-alerter key; `Ok(false)` when the key is not one.
fn set_simple(c: &mut Config, e: &Entry) -> Result<bool, ConfError> {
    use Dim::*;
    let real = |d: Dim| e.real(d);
    match e.key.as_str() {
        "lookahead_time" => c.lookahead_time = real(Time)?,
        "left_hdir" => c.left_hdir = real(Angle)?,
        "right_hdir" => c.right_hdir = real(Angle)?,
        "min_hs" => c.min_hs = real(Speed)?,
        "max_hs" => c.max_hs = real(Speed)?,
        "min_vs" => c.min_vs = real(Speed)?,
        "max_vs" => c.max_vs = real(Speed)?,
        "min_alt" => c.min_alt = real(Length)?,
        "max_alt" => c.max_alt = real(Length)?,
        "below_relative_hs" => c.below_relative_hs = real(Speed)?,
        "above_relative_hs" => c.above_relative_hs = real(Speed)?,
        "below_relative_vs" => c.below_relative_vs = real(Speed)?,
        "above_relative_vs" => c.above_relative_vs = real(Speed)?,
        "below_relative_alt" => c.below_relative_alt = real(Length)?,
        "above_relative_alt" => c.above_relative_alt = real(Length)?,
        "step_hdir" => c.step_hdir = real(Angle)?,
        "step_hs" => c.step_hs = real(Speed)?,
        "step_vs" => c.step_vs = real(Speed)?,
        "step_alt" => c.step_alt = real(Length)?,
        "horizontal_accel" => c.horizontal_accel = real(Accel)?,
        "vertical_accel" => c.vertical_accel = real(Accel)?,
        "turn_rate" => c.turn_rate = real(TurnRate)?,
        "bank_angle" => c.bank_angle = real(Angle)?,
        "vertical_rate" => c.vertical_rate = real(Speed)?,
        "min_horizontal_recovery" => c.min_horizontal_recovery = real(Length)?,
        "min_vertical_recovery" => c.min_vertical_recovery = real(Length)?,
        "recovery_hdir" => c.recovery_hdir = e.boolean()?,
        "recovery_hs" => c.recovery_hs = e.boolean()?,
        "recovery_vs" => c.recovery_vs = e.boolean()?,
        "recovery_alt" => c.recovery_alt = e.boolean()?,
        "ca_bands" => c.ca_bands = e.boolean()?,
        "ca_factor" => c.ca_factor = real(Unitless)?,
        "horizontal_nmac" => c.horizontal_nmac = real(Length)?,
        "vertical_nmac" => c.vertical_nmac = real(Length)?,
        "recovery_stability_time" => c.recovery_stability_time = real(Time)?,
        "hysteresis_time" => c.hysteresis_time = real(Time)?,
        "persistence_time" => c.persistence_time = real(Time)?,
        "bands_persistence" => c.bands_persistence = e.boolean()?,
        "persistence_preferred_hdir" => c.persistence_preferred_hdir = real(Angle)?,
        "persistence_preferred_hs" => c.persistence_preferred_hs = real(Speed)?,
        "persistence_preferred_vs" => c.persistence_preferred_vs = real(Speed)?,
        "persistence_preferred_alt" => c.persistence_preferred_alt = real(Length)?,
        "alerting_m" => c.alerting_m = e.int()?,
        "alerting_n" => c.alerting_n = e.int()?,
        "conflict_crit" => c.conflict_crit = e.boolean()?,
        "recovery_crit" => c.recovery_crit = e.boolean()?,
        "h_pos_z_score" => c.h_pos_z_score = real(Unitless)?,
        "h_vel_z_score_min" => c.h_vel_z_score_min = real(Unitless)?,
        "h_vel_z_score_max" => c.h_vel_z_score_max = real(Unitless)?,
        "h_vel_z_distance" => c.h_vel_z_distance = real(Length)?,
        "v_pos_z_score" => c.v_pos_z_score = real(Unitless)?,
        "v_vel_z_score" => c.v_vel_z_score = real(Unitless)?,
        "contour_thr" => c.contour_thr = real(Angle)?,
        "dta_logic" => c.dta_logic = e.int()?,
        "dta_latitude" => c.dta_latitude = real(Angle)?,
        "dta_longitude" => c.dta_longitude = real(Angle)?,
        "dta_radius" => c.dta_radius = real(Length)?,
        "dta_height" => c.dta_height = real(Length)?,
        "dta_alerter" => c.dta_alerter = e.int()?,
        "ownship_centric_alerting" => c.ownship_centric_alerting = e.boolean()?,
        "corrective_region" => c.corrective_region = e.region()?,
        "alerters" => {}
        _ => return Ok(false),
    }
    Ok(true)
}

fn build_alerter(name: &str, keys: &BTreeMap<String, &Entry>, path: &Path) -> Result<Alerter, ConfFileError> {
    let loc = |e: &Entry| Location::file(path).at_line(e.line).with_field(e.key.clone());
    let missing = |k: String| Located::new(Location::file(path).with_field(k), ConfError::Missing(name.to_string()));
    let get = |k: &str| keys.get(k).copied();
    let mut levels = Vec::new();
    for n in 1.. {
        let pre = format!("alert_{n}_");
        if !keys.keys().any(|k| k.starts_with(&pre)) {
            break;
        }
        let req = |f: &str| get(&format!("{pre}{f}")).ok_or_else(|| missing(format!("{name}_{pre}{f}")));
        let e = req("detector")?;
        let detector = build_detector(name, &e.value, keys, path)?;
        let e_at = req("alerting_time")?;
        let alerting_time_s = e_at.real(Dim::Time).map_err(|k| Located::new(loc(e_at), k))?;
        let early_alerting_time_s = match get(&format!("{pre}early_alerting_time")) {
            Some(e) => e.real(Dim::Time).map_err(|k| Located::new(loc(e), k))?,
            None => alerting_time_s,
        };
        let e_r = req("region")?;
        let region = e_r.region().map_err(|k| Located::new(loc(e_r), k))?;
        let mut spreads = [0.0; 4];
        for (i, (f, d)) in [
            ("spread_hdir", Dim::Angle),
            ("spread_hs", Dim::Speed),
            ("spread_vs", Dim::Speed),
            ("spread_alt", Dim::Length),
        ]
        .into_iter()
        .enumerate()
        {
            if let Some(e) = get(&format!("{pre}{f}")) {
                spreads[i] = e.real(d).map_err(|k| Located::new(loc(e), k))?;
            }
        }
        levels.push(AlertLevel { detector, alerting_time_s, early_alerting_time_s, region, spreads });
    }
    // Every key of this alerter must have been meaningful.
    for (k, e) in keys {
        let ok = k.starts_with("alert_") || k.starts_with("load_core_detection_") || k.starts_with("det_");
        if !ok {
            return Err(Located::new(loc(e), ConfError::UnknownKey));
        }
    }
    Ok(Alerter { name: name.to_string(), levels })
}

fn build_detector(
    name: &str,
    id: &str,
    keys: &BTreeMap<String, &Entry>,
    path: &Path,
) -> Result<Detector, ConfFileError> {
    let loc = |e: &Entry| Location::file(path).at_line(e.line).with_field(e.key.clone());
    let missing = |k: String| Located::new(Location::file(path).with_field(k), ConfError::Missing(name.to_string()));
    let class_key = format!("load_core_detection_{id}");
    let class_e = keys.get(&class_key).copied().ok_or_else(|| missing(format!("{name}_{class_key}")))?;
    let class = class_e.value.rsplit('.').next().unwrap_or("");
    let real = |p: &str, d: Dim| -> Result<f64, ConfFileError> {
        let k = format!("{id}_{p}");
        let e = keys.get(&k).copied().ok_or_else(|| missing(format!("{name}_{k}")))?;
        e.real(d).map_err(|kind| Located::new(loc(e), kind))
    };
    let kind = match class {
        "WCV_TAUMOD" => WcvKind::Taumod,
        "WCV_TCPA" => WcvKind::Tcpa,
        "WCV_TEP" => WcvKind::Tep,
        "CDCylinder" | "CD3D" => {
            return Ok(Detector::Cylinder { d_m: real("D", Dim::Length)?, h_m: real("H", Dim::Length)? });
        }
        _ => return Err(Located::new(loc(class_e), ConfError::Detector(class_e.value.clone()))),
    };
    Ok(Detector::Wcv(
        kind,
        WcvTable {
            dthr_m: real("WCV_DTHR", Dim::Length)?,
            zthr_m: real("WCV_ZTHR", Dim::Length)?,
            tthr_s: real("WCV_TTHR", Dim::Time)?,
            tcoa_s: real("WCV_TCOA", Dim::Time)?,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "turn_rate = 1.5 [deg/s]\nalerters = A\nA_alert_1_region = NEAR\n\
        A_alert_1_alerting_time = 30 [s]\nA_alert_1_detector = det_1\nA_det_1_WCV_DTHR = 1 [nmi]\n\
        A_det_1_WCV_ZTHR = 450 [ft]\nA_det_1_WCV_TTHR = 35 [s]\nA_det_1_WCV_TCOA = 0 [s]\n\
        A_load_core_detection_det_1 = gov.nasa.larcfm.ACCoRD.WCV_TAUMOD\n";

    #[test]
    fn reads_alerter_and_keeps_defaults() {
        let c = parse(MINI, Path::new("x.conf")).unwrap();
        assert!((c.turn_rate - 1.5 * si::DEG).abs() < 1e-15);
        assert_eq!(c.lookahead_time, 180.0);
        assert_eq!(c.alerters.len(), 1);
        let l = &c.alerters[0].levels[0];
        assert_eq!(l.region, Region::Near);
        assert_eq!(l.early_alerting_time_s, 30.0);
        assert!(matches!(l.detector, Detector::Wcv(WcvKind::Taumod, t) if t.dthr_m == 1852.0));
    }

    #[test]
    fn unknown_key_and_unit_are_located() {
        let e = parse("lookahead = 3 [s]\n", Path::new("x.conf")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.conf: line 1: field lookahead: unknown key (not a DAIDALUS v2.0.1 parameter or a key of a declared alerter)"
        );
        let e = parse("# c\nmin_alt = 3 [knot]\n", Path::new("x.conf")).unwrap_err();
        assert!(e.to_string().starts_with("x.conf: line 2: field min_alt: unit [knot] is not a length unit"), "{e}");
        let e = parse("ca_bands = maybe\n", Path::new("x.conf")).unwrap_err();
        assert!(e.to_string().contains("not true or false"));
    }
}
