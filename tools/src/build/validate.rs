//! The Cessna 172 validation (docs/area-tables.md, "Cessna 172 validation"): our table against the
//! study's Table I, the DEGAS c172 table and the planform expected from published geometry.

use std::fmt::Write as _;

use seebeseen::tables::AreaTable;

/// Table I of the study being reproduced: (az_deg, el_deg, a_ft2) for the c172.
pub const STUDY_TABLE_I: [(f64, f64, f64); 10] = [
    (0.0, 0.0, 110.0),
    (0.0, -90.0, 430.0),
    (0.0, 90.0, 430.0),
    (0.0, -75.0, 407.0),
    (0.0, 75.0, 424.0),
    (0.0, -60.0, 363.0),
    (0.0, 60.0, 388.0),
    (60.0, 0.0, 143.0),
    (75.0, 0.0, 145.0),
    (90.0, 0.0, 118.0),
];

/// Physically expected top-view area of the C172 (wing 174 ft² + horizontal tail + exposed
/// fuselage; span 36.1 ft, length 27.2 ft), ft²: spec `visual-acquisition.md` §3.3.
pub const C172_TOP_EXPECTED_FT2: (f64, f64) = (240.0, 270.0);

/// Result of the validation.
#[derive(Debug, Clone, PartialEq)]
pub struct C172Validation {
    /// (az, el, ours, study, DEGAS) per Table I cell, ft².
    pub rows: Vec<(f64, f64, f64, f64, Option<f64>)>,
    /// Our top/bottom mean, ft².
    pub top_ft2: f64,
    /// True when our top view lies in [`C172_TOP_EXPECTED_FT2`].
    pub top_plausible: bool,
}

fn at_deg(t: &AreaTable, az: f64, el: f64) -> f64 {
    let s = f64::from(t.grid().step_deg());
    t.at((az / s) as usize, ((el + 90.0) / s) as usize)
}

/// Evaluates our table (any grid step dividing 15°) at the Table I cells.
pub fn validate_c172(ours: &AreaTable, degas: Option<&AreaTable>) -> C172Validation {
    let rows = STUDY_TABLE_I
        .iter()
        .map(|&(az, el, s)| (az, el, at_deg(ours, az, el), s, degas.map(|d| at_deg(d, az, el))))
        .collect();
    let top_ft2 = ours.top_mean_ft2();
    let (lo, hi) = C172_TOP_EXPECTED_FT2;
    C172Validation { rows, top_ft2, top_plausible: (lo..=hi).contains(&top_ft2) }
}

/// Text report of a validation.
pub fn format_validation(v: &C172Validation) -> String {
    let mut s = String::from("az_deg el_deg   ours_ft2  study_ft2  degas_ft2  ours/study\n");
    for (az, el, o, st, d) in &v.rows {
        let d = d.map_or("-".to_string(), |d| format!("{d:.0}"));
        let _ = writeln!(s, "{az:>6} {el:>6} {o:>10.1} {st:>10.0} {d:>10} {:>11.3}", o / st);
    }
    let (lo, hi) = C172_TOP_EXPECTED_FT2;
    let verdict = if v.top_plausible { "within" } else { "OUTSIDE" };
    let _ = writeln!(s, "top view (el = ±90 mean) {:.1} ft²: {verdict} the expected {lo}–{hi} ft²", v.top_ft2);
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use seebeseen::tables::AzElGrid;

    #[test]
    fn reads_table_i_cells() {
        let g = AzElGrid::default();
        let t = AreaTable::new(g, g.cells().map(|(az, el)| 100.0 + (az % 360.0) + el.abs()).collect()).unwrap();
        let v = validate_c172(&t, Some(&t));
        assert_eq!(v.rows[0].2, 100.0);
        assert_eq!(v.rows[1].2, 190.0);
        assert_eq!(v.rows[9].2, 190.0);
        assert!(!v.top_plausible);
        assert!(format_validation(&v).contains("OUTSIDE"));
    }
}
