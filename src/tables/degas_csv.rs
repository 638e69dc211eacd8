//! The DEGAS table format: header `az_deg,el_deg,a_ft`, el-major rows, LF endings.
//!
//! Reading accepts any grid step dividing 90° (inferred from the second row), CRLF endings
//! and a trailing newline; it checks the exact (az, el) sequence. Writing uses 8 decimals for
//! the angles (as DEGAS) and 3 for the area (DEGAS writes integers; sub-ft² precision matters
//! for small types).

use std::fmt::Write as _;
use std::path::Path;

use super::{AreaTable, AzElGrid, TableError};
use crate::io::{Located, Location};

/// The header line.
pub const HEADER: &str = "az_deg,el_deg,a_ft";

/// Angle tolerance when matching row angles to the grid, degrees.
const ANGLE_TOL_DEG: f64 = 1e-6;

/// Parses a DEGAS-format table. `source` names the file in errors.
pub fn parse(text: &str, source: &Path) -> Result<AreaTable, Located<TableError>> {
    let loc = |line: usize| Location::file(source).at_line(line);
    let mut lines = text.lines().enumerate().map(|(k, l)| (k + 1, l.trim_end_matches('\r')));
    let (_, header) =
        lines.next().ok_or_else(|| Located::new(loc(1), TableError::BadHeader { found: String::new() }))?;
    if header.trim() != HEADER {
        return Err(Located::new(loc(1), TableError::BadHeader { found: header.to_string() }));
    }
    let mut rows: Vec<(usize, [f64; 3])> = Vec::with_capacity(325);
    for (n, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != 3 {
            return Err(Located::new(loc(n), TableError::FieldCount { found: fields.len() }));
        }
        let mut v = [0.0; 3];
        for (k, (f, name)) in fields.iter().zip(["az_deg", "el_deg", "a_ft"]).enumerate() {
            let x: f64 = f
                .trim()
                .parse()
                .map_err(|_| Located::new(loc(n).with_field(name), TableError::NotANumber { text: f.to_string() }))?;
            if !x.is_finite() {
                return Err(Located::new(loc(n).with_field(name), TableError::NonFinite { value: x }));
            }
            v[k] = x;
        }
        if v[2] <= 0.0 {
            return Err(Located::new(loc(n).with_field("a_ft"), TableError::NonPositiveArea { value: v[2] }));
        }
        rows.push((n, v));
        // A 1° grid has 65,341 rows; anything far beyond is not a table.
        if rows.len() > 361 * 181 {
            return Err(Located::new(
                loc(n),
                TableError::RowCount { found: rows.len(), expected: 361 * 181, step_deg: 1 },
            ));
        }
    }
    let step = match rows.get(1) {
        Some((n, v)) => {
            let s = v[0];
            let step = s.round();
            if (s - step).abs() > ANGLE_TOL_DEG || step < 1.0 || 90.0 % step != 0.0 {
                return Err(Located::new(loc(*n).with_field("az_deg"), TableError::GridStep { step_deg: s }));
            }
            step as u32
        }
        None => {
            return Err(Located::new(
                loc(rows.first().map_or(2, |r| r.0)),
                TableError::RowCount { found: rows.len(), expected: 325, step_deg: 15 },
            ));
        }
    };
    let grid = AzElGrid::new(step).map_err(|e| Located::new(Location::file(source), e))?;
    let last_line = rows.last().map_or(1, |r| r.0);
    if rows.len() != grid.len() {
        return Err(Located::new(
            loc(last_line),
            TableError::RowCount { found: rows.len(), expected: grid.len(), step_deg: step },
        ));
    }
    for ((n, v), (az, el)) in rows.iter().zip(grid.cells()) {
        for (k, (want, name)) in [(az, "az_deg"), (el, "el_deg")].into_iter().enumerate() {
            if (v[k] - want).abs() > ANGLE_TOL_DEG {
                return Err(Located::new(
                    loc(*n).with_field(name),
                    TableError::UnexpectedAngle { found: v[k], expected: want },
                ));
            }
        }
    }
    let values: Vec<f64> = rows.iter().map(|(_, v)| v[2]).collect();
    AreaTable::new(grid, values).map_err(|e| {
        // Point seam errors at the az = 360 row of the offending elevation.
        let line = match &e {
            TableError::SeamMismatch { el_deg, .. } => {
                let j = ((el_deg + 90.0) / f64::from(step)).round() as usize;
                rows[grid.index(grid.n_az() - 1, j)].0
            }
            _ => last_line,
        };
        Located::new(loc(line).with_field("a_ft"), e)
    })
}

/// Reads and parses a DEGAS-format table file.
pub fn read(path: &Path) -> Result<AreaTable, Box<dyn std::error::Error + Send + Sync>> {
    let text = std::fs::read_to_string(path).map_err(|e| crate::io::with_path(e, path))?;
    Ok(parse(&text, path)?)
}

/// Writes a table in the DEGAS layout (header, LF endings, trailing newline).
pub fn to_string(table: &AreaTable) -> String {
    let g = table.grid();
    let mut s = String::with_capacity(32 * g.len() + HEADER.len() + 1);
    s.push_str(HEADER);
    s.push('\n');
    for ((az, el), a) in g.cells().zip(table.values_ft2()) {
        let _ = writeln!(s, "{az:.8},{el:.8},{a:.3}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> AreaTable {
        let g = AzElGrid::default();
        let v = g
            .cells()
            .map(|(az, el)| 100.0 + el.abs() + if az == 360.0 { 0.0 } else { (az % 180.0) / 10.0 })
            .collect::<Vec<_>>();
        // Make the seam consistent.
        let mut v = v;
        for j in 0..g.n_el() {
            v[g.index(24, j)] = v[g.index(0, j)];
        }
        AreaTable::new(g, v).unwrap()
    }

    fn err(text: &str) -> String {
        parse(text, Path::new("x.csv")).unwrap_err().to_string()
    }

    #[test]
    fn round_trip() {
        let t = sample();
        let s = to_string(&t);
        assert_eq!(parse(&s, Path::new("x.csv")).unwrap(), t);
        assert_eq!(parse(&s.replace('\n', "\r\n"), Path::new("x.csv")).unwrap(), t);
    }

    #[test]
    fn located_errors() {
        let s = to_string(&sample());
        assert_eq!(err("az,el,a\n"), "x.csv: line 1: bad header \"az,el,a\" (expected \"az_deg,el_deg,a_ft\")");
        let neg = s.replacen("0.00000000,-75.00000000,175.000", "0.00000000,-75.00000000,-3.2", 1);
        assert_eq!(err(&neg), "x.csv: line 27: field a_ft: non-positive area -3.2 (expected > 0 ft²)");
        let nan = s.replacen("15.00000000,-90.00000000,191.500", "15.00000000,-90.00000000,abc", 1);
        assert!(err(&nan).starts_with("x.csv: line 3: field a_ft: not a number: \"abc\""), "{}", err(&nan));
        let short: String = s.lines().take(300).map(|l| format!("{l}\n")).collect();
        assert_eq!(err(&short), "x.csv: line 300: 299 data rows (expected 325 for a 15 deg grid)");
        let swapped = s.replacen("30.00000000,-90.00000000", "45.00000000,-90.00000000", 1);
        assert!(
            err(&swapped).contains("line 4: field az_deg: angle 45 deg out of order (expected 30 deg"),
            "{}",
            err(&swapped)
        );
        assert!(err("az_deg,el_deg,a_ft\n1,2\n").contains("line 2: 2 fields (expected 3"));
        assert!(err("").contains("line 1: bad header"));
    }
}
