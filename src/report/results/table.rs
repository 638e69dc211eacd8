//! Header-indexed CSV table with located parse errors (shared by the results and trace readers).

use std::path::{Path, PathBuf};

use super::{ResultsError, ResultsErrorKind, err};

/// A header-indexed CSV table.
pub(crate) struct Table {
    pub(crate) path: PathBuf,
    pub(crate) header: Vec<String>,
    /// (1-based line, fields).
    pub(crate) rows: Vec<(usize, Vec<String>)>,
}

/// A CSV file's header and records (fields trimmed), each with its 1-based line; rows shorter
/// than the header are an error. Errors name the file and the line.
pub(crate) fn read_records(path: &Path) -> Result<(csv::StringRecord, Vec<(usize, csv::StringRecord)>), ResultsError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, None, None, ResultsErrorKind::Io(e)))?;
    let mut rdr =
        csv::ReaderBuilder::new().has_headers(true).flexible(true).trim(csv::Trim::All).from_reader(text.as_bytes());
    let header = rdr.headers().map_err(|e| err(path, Some(1), None, ResultsErrorKind::Csv(e)))?.clone();
    let mut rows = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line() as usize);
            err(path, line, None, ResultsErrorKind::Csv(e))
        })?;
        let line = rec.position().map_or(0, |p| p.line() as usize);
        if rec.len() < header.len() {
            let kind = ResultsErrorKind::ShortRow { found: rec.len(), expected: header.len() };
            return Err(err(path, Some(line), None, kind));
        }
        rows.push((line, rec));
    }
    Ok((header, rows))
}

impl Table {
    pub(crate) fn read(path: &Path) -> Result<Self, ResultsError> {
        let (header, records) = read_records(path)?;
        let header = header.iter().map(str::to_string).collect();
        let rows = records.into_iter().map(|(line, rec)| (line, rec.iter().map(str::to_string).collect())).collect();
        Ok(Table { path: path.to_path_buf(), header, rows })
    }

    pub(crate) fn col(&self, name: &str) -> Result<usize, ResultsError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| err(&self.path, Some(1), Some(name), ResultsErrorKind::MissingColumn(name.into())))
    }

    pub(crate) fn f64_at(&self, line: usize, row: &[String], col: usize) -> Result<f64, ResultsError> {
        let v = row[col].trim();
        v.parse::<f64>().map_err(|_| {
            let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "a number (f64, NaN allowed)" };
            err(&self.path, Some(line), Some(&self.header[col]), kind)
        })
    }

    pub(crate) fn bool_at(&self, line: usize, row: &[String], col: usize) -> Result<bool, ResultsError> {
        match row[col].trim() {
            "0" | "false" => Ok(false),
            "1" | "true" => Ok(true),
            v => {
                let kind = ResultsErrorKind::BadValue { value: v.into(), expected: "a boolean 0 or 1" };
                Err(err(&self.path, Some(line), Some(&self.header[col]), kind))
            }
        }
    }
}
