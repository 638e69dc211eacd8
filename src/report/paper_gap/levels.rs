//! What the configurations vary: the parameter table of the results ([`Space`]), the scan
//! readings ([`READINGS`]) and the airframe roles of the encounter sets ([`SetRole`]).

use super::super::figures::num;
use super::super::results::ConfigurationRow;

/// The model's acquisition draw (an empty `acquisition_draw` cell predates the column and
/// means this).
pub const DEFAULT_DRAW: &str = "per-step";
/// The model's area tables.
pub const DEFAULT_AREA: &str = "seebeseen";
/// The model's scan (the experiment default is `weighted`; the model without a scan pattern
/// applies the whole-FOV rate, `none`).
pub const DEFAULT_SCAN: &str = "none";

/// A scan reading (spec §1.3): how the weighted dwell pattern enters the acquisition rate, and
/// the scan level that is its uniform counterpart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reading {
    /// Name used in the tables.
    pub name: &'static str,
    /// Its uniform-dwell level.
    pub uniform: &'static str,
    /// Its weighted-dwell level.
    pub weighted: &'static str,
}

/// The readings whose "weighted vs uniform" switch is a factor (the paper's Fig. 6 question).
/// `none` is the uniform level of the mean-preserving (w_i/w̄) and max (w_i/max w) readings:
/// with equal weights both give a rate factor 1 everywhere.
pub const READINGS: [Reading; 4] = [
    Reading { name: "expected-value", uniform: "uniform", weighted: "weighted" },
    Reading { name: "mean-preserving", uniform: "none", weighted: "weighted-mean-preserving" },
    Reading { name: "max", uniform: "none", weighted: "weighted-max" },
    Reading { name: "gaze", uniform: "uniform-gaze", weighted: "weighted-gaze" },
];

/// The reading of a scan level, for the tables: `weighted (expected-value)`, `none (whole-FOV
/// rate)`.
pub fn scan_with_reading(scan: &str) -> String {
    let reading = match scan {
        "none" => "whole-FOV rate",
        "uniform" | "weighted" => "expected-value",
        "weighted-mean-preserving" => "mean-preserving",
        "weighted-max" => "max",
        "uniform-gaze" | "weighted-gaze" => "gaze",
        _ => "unknown reading",
    };
    format!("{scan} ({reading})")
}

/// Rotorcraft designators of `models/catalog.toml` (`class = "rotor"`; a test checks the list
/// against the file). Every other airframe counts as fixed-wing.
pub const ROTORCRAFT_ICAO: &[&str] = &[
    "a109", "as32", "as50", "as55", "as65", "b06", "b206", "b222", "b412", "b427", "bk17", "ec20", "ec35", "ec45",
    "h47", "h500", "h53s", "h60", "h64", "huco", "md60", "mi2", "mi24", "mi28", "r22", "s360", "s65c", "uh1",
];

/// Is `icao` a rotorcraft (`None` when the column is empty)?
fn is_rotorcraft(icao: &str) -> Option<bool> {
    let l = icao.trim().to_ascii_lowercase();
    (!l.is_empty()).then(|| ROTORCRAFT_ICAO.contains(&l.as_str()))
}

/// Does a set name say rotorcraft (the fallback when the airframe columns are empty)?
fn name_says_rotorcraft(set: &str) -> bool {
    let l = set.to_ascii_lowercase();
    l.contains("rotor") || l.contains("rotary") || l.contains("heli")
}

/// Who meets whom in an encounter set: (ownship is a rotorcraft, intruder is a rotorcraft).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SetRole {
    /// Ownship is a rotorcraft.
    pub own_rotor: bool,
    /// Intruder is a rotorcraft.
    pub int_rotor: bool,
}

impl SetRole {
    /// Fixed-wing meets fixed-wing (the paper's fixed-wing set).
    pub fn fixed_wing(&self) -> bool {
        !self.own_rotor && !self.int_rotor
    }
    /// A rotorcraft takes part.
    pub fn any_rotor(&self) -> bool {
        self.own_rotor || self.int_rotor
    }
    /// Label for the tables.
    pub fn label(&self) -> &'static str {
        match (self.own_rotor, self.int_rotor) {
            (false, false) => "fixed-wing vs fixed-wing",
            (true, true) => "rotorcraft vs rotorcraft",
            (false, true) => "fixed-wing ownship vs rotorcraft intruder",
            (true, false) => "rotorcraft ownship vs fixed-wing intruder",
        }
    }
}

/// The role of each configuration's set: from the `ownship` / `intruder` columns (rotorcraft =
/// a designator of [`ROTORCRAFT_ICAO`]); an empty column falls back to the set name (contains
/// `rotor`, `rotary` or `heli`).
pub fn role_of(c: &ConfigurationRow) -> SetRole {
    let by_name = name_says_rotorcraft(&c.encounter_set);
    SetRole {
        own_rotor: is_rotorcraft(&c.ownship).unwrap_or(by_name),
        int_rotor: is_rotorcraft(&c.intruder).unwrap_or(by_name),
    }
}

/// Encounter-set column.
pub const ENCOUNTER_SET: &str = "encounter_set";
/// Area-source column.
pub const AREA_SOURCE: &str = "area_source";
/// Scan column.
pub const SCAN: &str = "scan";
/// Acquisition-draw column.
pub const ACQUISITION_DRAW: &str = "acquisition_draw";
/// Visual range column (a condition).
pub const VISUAL_RANGE: &str = "visual_range_nmi";
/// β column (a condition).
pub const BETA: &str = "beta_per_sr_s";
/// The known parameter columns of a configuration, in table order (R and β are the conditions).
const FIXED_NAMES: [&str; 13] = [
    ENCOUNTER_SET,
    AREA_SOURCE,
    "ownship",
    "intruder",
    VISUAL_RANGE,
    BETA,
    SCAN,
    "fov",
    "delay_s",
    "pilot",
    "see",
    "post_acquisition",
    ACQUISITION_DRAW,
];

/// The configurations as a table of parameter values (text; numbers in the report's `num`
/// form; an empty draw = `per-step`), unknown columns (extra axes) after the known ones.
pub struct Space<'r> {
    /// The configurations, in file order.
    pub rows: Vec<&'r ConfigurationRow>,
    /// Column names.
    pub names: Vec<String>,
    /// Per configuration, the values in `names` order.
    pub values: Vec<Vec<String>>,
}

impl<'r> Space<'r> {
    /// The table of `configs`.
    pub fn of(configs: &'r [ConfigurationRow]) -> Self {
        let extras: Vec<String> = configs.first().map(|c| c.extra.keys().cloned().collect()).unwrap_or_default();
        let mut names: Vec<String> = FIXED_NAMES.iter().map(|s| s.to_string()).collect();
        names.extend(extras.iter().cloned());
        let values = configs
            .iter()
            .map(|c| {
                let draw = c.draw();
                let mut v = vec![
                    c.encounter_set.clone(),
                    c.area_source.clone(),
                    c.ownship.clone(),
                    c.intruder.clone(),
                    num(c.visual_range_nmi),
                    num(c.beta_per_sr_s),
                    c.scan.to_string(),
                    c.fov.to_string(),
                    num(c.delay_s),
                    c.pilot.to_string(),
                    c.see.to_string(),
                    c.post_acquisition.unwrap_or_default().to_string(),
                    draw.to_string(),
                ];
                v.extend(extras.iter().map(|k| c.extra.get(k).cloned().unwrap_or_default()));
                v
            })
            .collect();
        Space { rows: configs.iter().collect(), names, values }
    }

    /// Index of column `name` (one of the names above; panics on an unknown name, a bug).
    pub fn col(&self, name: &str) -> usize {
        self.names.iter().position(|n| n == name).unwrap_or_else(|| unreachable!("no column {name}"))
    }

    /// Value of configuration `i` in column `col`.
    pub fn value(&self, i: usize, col: usize) -> &str {
        &self.values[i][col]
    }

    /// Distinct values of a column in order of first appearance.
    pub fn levels(&self, col: usize) -> Vec<String> {
        super::super::figures::distinct(self.values.iter().map(|v| v[col].clone()))
    }

    /// The values of configuration `i` except the columns `skip` (configurations with equal
    /// keys differ only in `skip`).
    pub fn key(&self, i: usize, skip: &[usize]) -> Vec<&str> {
        self.values[i].iter().enumerate().filter(|(k, _)| !skip.contains(k)).map(|(_, v)| v.as_str()).collect()
    }

    /// Columns other than set, area, scan, draw, R and β that take ≥ 2 values.
    pub fn other_varying(&self) -> Vec<usize> {
        let fixed = [ENCOUNTER_SET, AREA_SOURCE, SCAN, ACQUISITION_DRAW, VISUAL_RANGE, BETA, "ownship", "intruder"];
        (0..self.names.len())
            .filter(|&k| !fixed.contains(&self.names[k].as_str()) && self.levels(k).len() >= 2)
            .collect()
    }
}
