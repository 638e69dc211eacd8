//! `models/catalog.toml`: the parametric description of every airframe type.
//!
//! Schema (version 1): a top-level `schema_version = 1` and one `[[aircraft]]` table per type.
//! Every figure is a table `{ value = …, source = "…" }`; the source is a label of
//! `aircraft-dimensions/SOURCE.md` (`faa-acd-2023`, `openap`, `published-spec`, …) or
//! `"estimate: <rule>"` for a gap filled by this project (`docs/airframes.md`). Units are in the
//! key names (ft, ft2, deg). Unknown keys are rejected; missing required keys are named.

use std::path::Path;

use seebeseen::io::{Located, Location};
use serde::Deserialize;

mod schema;
pub use schema::*;

/// The parsed catalogue.
#[derive(Debug, Clone, PartialEq)]
pub struct Catalog {
    /// Entries in file order.
    pub aircraft: Vec<Entry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CatalogFile {
    schema_version: u32,
    aircraft: Vec<Entry>,
}

/// What is wrong with a catalogue.
#[derive(Debug, thiserror::Error)]
pub enum CatalogError {
    /// The file could not be read.
    #[error("cannot read the catalogue: {0}")]
    Io(std::io::Error),
    /// TOML syntax or schema error (unknown key, missing key, wrong type).
    #[error("{entry}{message}")]
    Schema {
        /// `entry N (icao): ` prefix, or empty outside an entry.
        entry: String,
        /// The parser's message.
        message: String,
    },
    /// A value is out of range or a class-specific key is missing.
    #[error("entry {index} ({icao}): {problem}; expected {expected}")]
    Value {
        /// 1-based entry number.
        index: usize,
        /// Type designator.
        icao: String,
        /// What is wrong.
        problem: String,
        /// What was expected.
        expected: String,
    },
    /// Unsupported schema version.
    #[error("schema_version {found} is not supported; expected 1")]
    Version {
        /// Version in the file.
        found: u32,
    },
}

/// Catalogue error at its file, line and key.
pub type LocatedCatalogError = Located<CatalogError>;

/// Reads and validates a catalogue file.
pub fn read(path: &Path) -> Result<Catalog, Box<LocatedCatalogError>> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Box::new(Located::new(Location::file(path), CatalogError::Io(e))))?;
    parse(&text, path)
}

/// Parses and validates catalogue text; `path` only labels errors.
pub fn parse(text: &str, path: &Path) -> Result<Catalog, Box<LocatedCatalogError>> {
    let file: CatalogFile = toml::from_str(text).map_err(|e| {
        let offset = e.span().map_or(0, |s| s.start);
        let line = line_of(text, offset);
        let (entry, key) = entry_and_key_at(text, offset);
        let mut loc = Location::file(path).at_line(line);
        if let Some(k) = key {
            loc = loc.with_field(k);
        }
        Box::new(Located::new(loc, CatalogError::Schema { entry, message: e.message().trim().to_string() }))
    })?;
    if file.schema_version != 1 {
        let line = text.lines().position(|l| l.trim_start().starts_with("schema_version")).map_or(1, |i| i + 1);
        let loc = Location::file(path).at_line(line).with_field("schema_version");
        return Err(Box::new(Located::new(loc, CatalogError::Version { found: file.schema_version })));
    }
    let catalog = Catalog { aircraft: file.aircraft };
    if let Err((index, key, problem, expected)) = validate(&catalog) {
        let icao = catalog.aircraft[index].icao.clone();
        let line = key_line(text, index, &key);
        let loc = Location::file(path).at_line(line).with_field(key);
        return Err(Box::new(Located::new(loc, CatalogError::Value { index: index + 1, icao, problem, expected })));
    }
    Ok(catalog)
}

type Problem = (usize, String, String, String);

fn validate(catalog: &Catalog) -> Result<(), Problem> {
    let mut seen = std::collections::BTreeSet::new();
    for (i, e) in catalog.aircraft.iter().enumerate() {
        let err = |key: &str, problem: String, expected: &str| Err((i, key.to_string(), problem, expected.to_string()));
        let valid_icao = !e.icao.is_empty()
            && e.icao.len() <= 8
            && e.icao.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit());
        if !valid_icao {
            return err(
                "icao",
                format!("designator {:?} is not a file name", e.icao),
                "1-8 lower-case letters or digits",
            );
        }
        if !seen.insert(e.icao.clone()) {
            return err("icao", format!("designator {} appears twice", e.icao), "each type once");
        }
        let mut lengths: Vec<(&str, Option<f64>)> = vec![
            ("length_ft", Some(e.length_ft.value)),
            ("height_ft", Some(e.height_ft.value)),
            ("fuselage_width_ft", Some(e.fuselage_width_ft.value)),
            ("fuselage_height_ft", Some(e.fuselage_height_ft.value)),
        ];
        for (k, v) in [
            ("wingspan_ft", &e.wingspan_ft),
            ("fuselage_length_ft", &e.fuselage_length_ft),
            ("rotor_diameter_ft", &e.rotor_diameter_ft),
            ("wingspan_with_winglets_ft", &e.wingspan_with_winglets_ft),
            ("overall_span_ft", &e.overall_span_ft),
            ("tail_height_ft", &e.tail_height_ft),
            ("overall_height_ft", &e.overall_height_ft),
            ("rotodome_diameter_ft", &e.rotodome_diameter_ft),
            ("stub_wing_span_ft", &e.stub_wing_span_ft),
            ("diagonal_wheelbase_ft", &e.diagonal_wheelbase_ft),
        ] {
            lengths.push((k, v.as_ref().map(|s| s.value)));
        }
        for (k, v) in lengths {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0 && v < 2000.0)
            {
                return err(k, format!("value {v} is out of range"), "a finite length > 0 and < 2000 ft");
            }
        }
        if let Some(a) = &e.wing_area_ft2
            && !(a.value.is_finite() && a.value > 0.0 && a.value < 100_000.0)
        {
            return err(
                "wing_area_ft2",
                format!("value {} is out of range", a.value),
                "a finite area > 0 and < 100000 ft²",
            );
        }
        if e.num_engines.value == 0 || e.num_engines.value > 8 {
            return err("num_engines", format!("value {} is out of range", e.num_engines.value), "1 to 8");
        }
        if let Some((key, problem, expected)) = uas_problem(e) {
            return err(key, problem, expected);
        }
        if e.is_rotorcraft() || e.is_tiltrotor() || e.is_multirotor() {
            if e.rotor_diameter_ft.is_none() {
                return err(
                    "rotor_diameter_ft",
                    "missing".into(),
                    "a rotor diameter for rotorcraft, tiltrotors and multirotors",
                );
            }
            match &e.main_rotor_blades {
                None => {
                    return err(
                        "main_rotor_blades",
                        "missing".into(),
                        "a blade count for rotorcraft, tiltrotors and multirotors",
                    );
                }
                Some(b) if !(2..=8).contains(&b.value) => {
                    return err("main_rotor_blades", format!("value {} is out of range", b.value), "2 to 8 blades");
                }
                _ => {}
            }
        }
        if e.is_rotorcraft() || e.is_multirotor() {
            if e.fuselage_length_ft.is_none() {
                return err("fuselage_length_ft", "missing".into(), "a fuselage length for rotorcraft and multirotors");
            }
            if let Some((key, problem, expected)) = e.is_multirotor().then(|| multirotor_geometry_problem(e)).flatten()
            {
                return err(key, problem, &expected);
            }
            continue;
        }
        let Some(span) = &e.wingspan_ft else {
            return err("wingspan_ft", "missing".into(), "a wing span for fixed-wing types");
        };
        let Some(area) = &e.wing_area_ft2 else {
            return err("wing_area_ft2", "missing".into(), "a wing area for fixed-wing types");
        };
        let Some(sweep) = &e.wing_sweep_deg else {
            return err("wing_sweep_deg", "missing".into(), "a quarter-chord sweep for fixed-wing types");
        };
        match &e.wing_position {
            None => return err("wing_position", "missing".into(), "high, low or mid for fixed-wing types"),
            Some(p) if p.value == WingPosition::None => {
                return err("wing_position", "value none".into(), "high, low or mid for fixed-wing types");
            }
            _ => {}
        }
        if !(-40.0..=70.0).contains(&sweep.value) {
            return err("wing_sweep_deg", format!("value {} is out of range", sweep.value), "-40 to 70 deg");
        }
        let aspect = span.value * span.value / area.value;
        if !(1.0..=40.0).contains(&aspect) {
            return err(
                "wing_area_ft2",
                format!("aspect ratio span²/area = {aspect:.2} is implausible"),
                "1 to 40 (check span and area units)",
            );
        }
    }
    Ok(())
}

/// Keys that only the small uncrewed classes may use, and the layout those classes need:
/// `(key, problem, expected)` of the first violation.
fn uas_problem(e: &Entry) -> Option<(&'static str, String, &'static str)> {
    let uas = e.is_multirotor() || e.is_small_fixed_wing();
    if e.tail_type.value == TailType::WingtipFins && !e.is_small_fixed_wing() {
        return Some((
            "tail_type",
            "wingtip-fins outside class uas-fixed".into(),
            "wingtip fins only for class uas-fixed",
        ));
    }
    if e.engine_placement.value == EnginePlacement::Arms && !e.is_multirotor() {
        return Some(("engine_placement", "arms outside class uas-rotor".into(), "arms only for class uas-rotor"));
    }
    if e.landing_gear.value == LandingGear::None && !uas {
        return Some((
            "landing_gear",
            "none for a crewed class".into(),
            "no landing gear only for classes uas-rotor and uas-fixed",
        ));
    }
    if e.diagonal_wheelbase_ft.is_some() && !e.is_multirotor() {
        return Some((
            "diagonal_wheelbase_ft",
            "given outside class uas-rotor".into(),
            "a wheelbase only for multirotors",
        ));
    }
    if e.is_multirotor() {
        if e.num_engines.value != 4 {
            return Some(("num_engines", format!("{} rotors", e.num_engines.value), "4 (the quadcopter layout)"));
        }
        if e.engine_placement.value != EnginePlacement::Arms {
            return Some(("engine_placement", "not arms".into(), "arms for class uas-rotor"));
        }
        if e.tail_type.value != TailType::None {
            return Some(("tail_type", "not none".into(), "none for class uas-rotor"));
        }
        if !matches!(e.landing_gear.value, LandingGear::Fixed | LandingGear::Skids) {
            return Some((
                "landing_gear",
                "neither fixed nor skids".into(),
                "fixed (four legs) or skids for class uas-rotor",
            ));
        }
        if e.diagonal_wheelbase_ft.is_none() {
            return Some(("diagonal_wheelbase_ft", "missing".into(), "a diagonal wheelbase for class uas-rotor"));
        }
        if e.overall_span_ft.is_none() {
            return Some((
                "overall_span_ft",
                "missing".into(),
                "the unfolded width without propellers for class uas-rotor",
            ));
        }
    }
    if e.is_small_fixed_wing() {
        if !matches!(e.tail_type.value, TailType::WingtipFins | TailType::None) {
            return Some((
                "tail_type",
                "a tail this class does not build".into(),
                "wingtip-fins or none for class uas-fixed",
            ));
        }
        if e.landing_gear.value != LandingGear::None {
            return Some(("landing_gear", "not none".into(), "none for class uas-fixed"));
        }
        let pusher = e.engine_placement.value == EnginePlacement::FuselageRear
            && e.installation() == Some(EngineInstallation::PusherPropeller);
        if !pusher {
            return Some((
                "engine_placement",
                "not a pusher".into(),
                "fuselage-rear with engine_installation pusher-propeller for class uas-fixed",
            ));
        }
        if e.fuselage_height_ft.value >= e.height_ft.value {
            return Some(("height_ft", "not above the fuselage height".into(), "a height > fuselage_height_ft"));
        }
    }
    None
}

/// The multirotor box, wheelbase and body must fit together (`multirotor::Layout`): motor-pod
/// radius o from (L/2 − o)² + (W/2 − o)² = (D/2)² in (0, min(L, W)/4), the body inside the box.
fn multirotor_geometry_problem(e: &Entry) -> Option<(&'static str, String, String)> {
    let (l, w, h) = (e.length_ft.value, e.overall_span_ft.as_ref()?.value, e.height_ft.value);
    let d = e.diagonal_wheelbase_ft.as_ref()?.value;
    let (a, b) = (0.5 * l, 0.5 * w);
    let m = 0.5 * a.min(b);
    let (d_min, d_max) = (2.0 * ((a - m).powi(2) + (b - m).powi(2)).sqrt(), 2.0 * a.hypot(b));
    if !(d > d_min && d < d_max) {
        return Some((
            "diagonal_wheelbase_ft",
            format!("wheelbase {d} ft does not fit the {l} x {w} ft unfolded box"),
            format!("a wheelbase between {d_min:.4} and {d_max:.4} ft (motor pods inside the box)"),
        ));
    }
    let body = [
        ("fuselage_length_ft", e.fuselage_length_ft.as_ref().map_or(0.0, |f| f.value), l, "length_ft"),
        ("fuselage_width_ft", e.fuselage_width_ft.value, w, "overall_span_ft"),
        ("fuselage_height_ft", e.fuselage_height_ft.value, h, "height_ft"),
    ];
    for (key, v, limit, of) in body {
        if v >= limit {
            return Some((key, format!("body {v} ft is not inside the box"), format!("less than {of} = {limit} ft")));
        }
    }
    None
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

/// Byte offsets of each `[[aircraft]]` header.
fn entry_starts(text: &str) -> Vec<usize> {
    let mut starts = Vec::new();
    let mut pos = 0;
    for line in text.split_inclusive('\n') {
        if line.trim() == "[[aircraft]]" {
            starts.push(pos);
        }
        pos += line.len();
    }
    starts
}

fn icao_in(block: &str) -> Option<String> {
    block.lines().find_map(|l| {
        let (k, v) = l.split_once('=')?;
        (k.trim() == "icao").then(|| v.trim().trim_matches('"').to_string())
    })
}

fn entry_and_key_at(text: &str, offset: usize) -> (String, Option<String>) {
    let starts = entry_starts(text);
    let Some(idx) = starts.iter().rposition(|&s| s <= offset) else {
        return (String::new(), None);
    };
    let end = starts.get(idx + 1).copied().unwrap_or(text.len());
    let block = &text[starts[idx]..end];
    let icao = icao_in(block).unwrap_or_else(|| "?".into());
    let line_start = text[..offset.min(text.len())].rfind('\n').map_or(0, |p| p + 1);
    let line = text[line_start..].lines().next().unwrap_or("");
    let key = line.split_once('=').map(|(k, _)| k.trim().to_string()).filter(|k| !k.is_empty() && !k.contains(' '));
    (format!("entry {} ({icao}): ", idx + 1), key)
}

fn key_line(text: &str, index: usize, key: &str) -> usize {
    let starts = entry_starts(text);
    let Some(&start) = starts.get(index) else { return 1 };
    let end = starts.get(index + 1).copied().unwrap_or(text.len());
    let block = &text[start..end];
    let rel = block.lines().position(|l| l.split_once('=').is_some_and(|(k, _)| k.trim() == key)).unwrap_or(0);
    line_of(text, start) + rel
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"schema_version = 1

[[aircraft]]
icao = "c172"
class = "fwse"
manufacturer = "CESSNA"
model = "172"
confidence = "high"
engine_type = { value = "piston", source = "faa-acd-2023" }
num_engines = { value = 1, source = "faa-acd-2023" }
wingspan_ft = { value = 36.1, source = "faa-acd-2023" }
length_ft = { value = 27.2, source = "faa-acd-2023" }
height_ft = { value = 8.9, source = "faa-acd-2023" }
wing_area_ft2 = { value = 174.0, source = "published-spec" }
fuselage_width_ft = { value = 3.69, source = "estimate: rule" }
fuselage_height_ft = { value = 4.62, source = "estimate: rule" }
wing_sweep_deg = { value = 0.0, source = "published-spec" }
wing_position = { value = "high", source = "published-spec" }
tail_type = { value = "conventional", source = "published-spec" }
engine_placement = { value = "nose", source = "published-spec" }
landing_gear = { value = "fixed", source = "published-spec" }
"#;

    const DRONE: &str = r#"schema_version = 1

[[aircraft]]
icao = "mavic3"
class = "uas-rotor"
manufacturer = "DJI"
model = "Mavic 3"
confidence = "high"
engine_type = { value = "electric", source = "dji" }
num_engines = { value = 4, source = "dji" }
length_ft = { value = 1.1401, source = "dji" }
overall_span_ft = { value = 0.9285, source = "dji" }
height_ft = { value = 0.3533, source = "dji" }
diagonal_wheelbase_ft = { value = 1.2470, source = "dji" }
rotor_diameter_ft = { value = 0.7833, source = "dji" }
main_rotor_blades = { value = 2, source = "dji" }
fuselage_length_ft = { value = 0.7251, source = "dji" }
fuselage_width_ft = { value = 0.2369, source = "estimate: rule" }
fuselage_height_ft = { value = 0.2222, source = "estimate: rule" }
tail_type = { value = "none", source = "dji" }
engine_placement = { value = "arms", source = "dji" }
landing_gear = { value = "fixed", source = "dji" }
"#;

    #[test]
    fn multirotor_entries_are_checked_for_their_layout() {
        let c = parse(DRONE, Path::new("x.toml")).unwrap();
        assert!(c.aircraft[0].is_multirotor() && !c.aircraft[0].is_rotorcraft());
        // A wheelbase longer than the box diagonal leaves no room for the motor pods.
        let msg = err_of(&DRONE.replace("value = 1.2470", "value = 1.60"));
        assert!(msg.contains("line 14: field diagonal_wheelbase_ft: entry 1 (mavic3)"), "{msg}");
        assert!(msg.contains("does not fit the 1.1401 x 0.9285 ft unfolded box"), "{msg}");
        assert!(msg.contains("expected a wheelbase between 0.8199 and 1.4704 ft"), "{msg}");
        let msg = err_of(&DRONE.replace("value = 4, source", "value = 6, source"));
        assert!(msg.contains("field num_engines") && msg.contains("4 (the quadcopter layout)"), "{msg}");
        let msg = err_of(&DRONE.replace("diagonal_wheelbase_ft = { value = 1.2470, source = \"dji\" }\n", ""));
        assert!(msg.contains("diagonal_wheelbase_ft") && msg.contains("missing"), "{msg}");
        let msg = err_of(&DRONE.replace("value = 0.2222", "value = 0.5"));
        assert!(msg.contains("field fuselage_height_ft") && msg.contains("less than height_ft = 0.3533 ft"), "{msg}");
    }

    #[test]
    fn uas_only_keys_are_rejected_elsewhere() {
        let msg = err_of(&GOOD.replace("\"conventional\"", "\"wingtip-fins\""));
        assert!(msg.contains("field tail_type") && msg.contains("wingtip fins only for class uas-fixed"), "{msg}");
        let msg = err_of(&GOOD.replace("value = \"fixed\"", "value = \"none\""));
        assert!(
            msg.contains("field landing_gear") && msg.contains("only for classes uas-rotor and uas-fixed"),
            "{msg}"
        );
        let fixed_wing_drone = GOOD.replace("class = \"fwse\"", "class = \"uas-fixed\"");
        let msg = err_of(&fixed_wing_drone);
        assert!(msg.contains("field tail_type") && msg.contains("wingtip-fins or none for class uas-fixed"), "{msg}");
    }

    fn err_of(text: &str) -> String {
        parse(text, Path::new("models/catalog.toml")).unwrap_err().to_string()
    }

    #[test]
    fn parses_good_entry() {
        let c = parse(GOOD, Path::new("x.toml")).unwrap();
        assert_eq!(c.aircraft.len(), 1);
        let e = &c.aircraft[0];
        assert_eq!(e.wingspan_ft.as_ref().unwrap().value, 36.1);
        assert!(e.fuselage_width_ft.is_estimate());
        assert!(!e.length_ft.is_estimate());
        assert_eq!(e.tail_type.value, TailType::Conventional);
        assert_eq!(e.expected_span_ft(), 36.1);
    }

    #[test]
    fn unknown_key_names_entry_line_and_key() {
        let bad = GOOD.replace("confidence = \"high\"", "confidence = \"high\"\nwingspam_ft = 3");
        let msg = err_of(&bad);
        assert!(msg.contains("models/catalog.toml"), "{msg}");
        assert!(msg.contains("line 9"), "{msg}");
        assert!(msg.contains("entry 1 (c172)"), "{msg}");
        assert!(msg.contains("wingspam_ft"), "{msg}");
    }

    #[test]
    fn missing_key_is_named() {
        let bad = GOOD.replace("height_ft = { value = 8.9, source = \"faa-acd-2023\" }\n", "");
        let msg = err_of(&bad);
        assert!(msg.contains("entry 1 (c172)") && msg.contains("height_ft"), "{msg}");
    }

    #[test]
    fn bad_enum_and_missing_source() {
        let msg = err_of(&GOOD.replace("\"conventional\"", "\"canard\""));
        assert!(msg.contains("tail_type") && msg.contains("canard"), "{msg}");
        let msg = err_of(&GOOD.replace("{ value = 27.2, source = \"faa-acd-2023\" }", "{ value = 27.2 }"));
        assert!(msg.contains("length_ft") && msg.contains("source"), "{msg}");
    }

    #[test]
    fn out_of_range_value_names_key_and_expectation() {
        let msg = err_of(&GOOD.replace("value = 8.9", "value = -8.9"));
        assert!(msg.contains("line 13") && msg.contains("field height_ft"), "{msg}");
        assert!(msg.contains("entry 1 (c172)") && msg.contains("expected a finite length > 0"), "{msg}");
        let msg = err_of(&GOOD.replace("value = 174.0", "value = 1.74"));
        assert!(msg.contains("wing_area_ft2") && msg.contains("aspect ratio"), "{msg}");
    }

    #[test]
    fn class_specific_keys_required() {
        let msg = err_of(&GOOD.replace("wing_sweep_deg = { value = 0.0, source = \"published-spec\" }\n", ""));
        assert!(msg.contains("wing_sweep_deg") && msg.contains("missing"), "{msg}");
        let msg = err_of(&GOOD.replace("class = \"fwse\"", "class = \"rotor\""));
        assert!(msg.contains("rotor_diameter_ft") && msg.contains("missing"), "{msg}");
    }

    #[test]
    fn duplicate_and_version() {
        let twice = format!("{GOOD}{}", &GOOD[GOOD.find("[[aircraft]]").unwrap()..]);
        let msg = err_of(&twice);
        assert!(msg.contains("entry 2 (c172)") && msg.contains("twice"), "{msg}");
        let msg = err_of(&GOOD.replace("schema_version = 1", "schema_version = 7"));
        assert!(msg.contains("schema_version 7"), "{msg}");
    }
}
