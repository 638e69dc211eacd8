//! Reading the numeric oracle CSV files (one header line, numbers, `NaN` for missing) by column name.

use std::collections::HashMap;
use std::path::Path;

/// A numeric CSV table: columns by header name.
pub struct Table {
    /// Header name → column index.
    pub index: HashMap<String, usize>,
    /// Rows of numbers.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// Reads `path`, panicking with the file, line and field on malformed data (test helper).
    pub fn read(path: &Path) -> Table {
        let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let headers = r.headers().unwrap().clone();
        let index = headers.iter().enumerate().map(|(i, h)| (h.to_string(), i)).collect();
        let rows = r
            .records()
            .enumerate()
            .map(|(line, rec)| {
                let rec = rec.unwrap_or_else(|e| panic!("{}: line {}: {e}", path.display(), line + 2));
                rec.iter()
                    .enumerate()
                    .map(|(i, v)| {
                        v.parse::<f64>().unwrap_or_else(|e| {
                            panic!("{}: line {}: field {}: {v:?}: {e}", path.display(), line + 2, &headers[i])
                        })
                    })
                    .collect()
            })
            .collect();
        Table { index, rows }
    }

    /// Column `name` as a vector.
    pub fn col(&self, name: &str) -> Vec<f64> {
        let i = *self.index.get(name).unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }
}
