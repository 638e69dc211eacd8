//! The NMAC columns of `encounters/<config_id>.csv` only (`encounter_id`, `weight`, `nom_nmac`,
//! `mit_nmac`, found by header name), for the report sections that bootstrap hundreds of
//! configurations: a row is split only up to the last of these columns and its weight is
//! parsed only when it carries an NMAC, so a 10,000-row file costs one pass over its bytes
//! (the full-row reader [`super::read_encounters`] parses all 18 fields). A file with a quote
//! character goes through the full CSV reader instead. Errors name the file, line and column.

use std::path::Path;

use super::{ResultsError, ResultsErrorKind, err, read_encounters};

/// One encounter of a configuration with a nominal or mitigated NMAC.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NmacEvent {
    /// Encounter id.
    pub encounter_id: u64,
    /// Importance weight (finite, ≥ 0).
    pub weight: f64,
    /// NMAC in the mitigated run.
    pub mitigated: bool,
    /// NMAC in the nominal run.
    pub nominal: bool,
}

/// The NMAC outcomes of one configuration.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NmacOutcomes {
    /// Every encounter id of the file, in file order.
    pub ids: Vec<u64>,
    /// The rows with an NMAC in either run, in file order.
    pub events: Vec<NmacEvent>,
}

const COLUMNS: [&str; 4] = ["encounter_id", "weight", "nom_nmac", "mit_nmac"];

fn bad(path: &Path, line: usize, col: &str, value: &[u8], expected: &'static str) -> ResultsError {
    let kind = ResultsErrorKind::BadValue { value: String::from_utf8_lossy(value).into_owned(), expected };
    err(path, Some(line), Some(col), kind)
}

fn flag(path: &Path, line: usize, col: &str, v: &[u8]) -> Result<bool, ResultsError> {
    match v {
        b"0" | b"false" => Ok(false),
        b"1" | b"true" => Ok(true),
        _ => Err(bad(path, line, col, v, "a boolean 0 or 1")),
    }
}

fn text(v: &[u8]) -> &str {
    std::str::from_utf8(v).unwrap_or("")
}

/// Reads the NMAC outcomes of one per-encounter file (see the module doc).
pub fn read_nmac_outcomes(path: &Path) -> Result<NmacOutcomes, ResultsError> {
    let bytes = std::fs::read(path).map_err(|e| err(path, None, None, ResultsErrorKind::Io(e)))?;
    if bytes.contains(&b'"') {
        return Ok(from_rows(&read_encounters(path)?));
    }
    let mut lines = bytes.split(|&b| b == b'\n').enumerate().map(|(i, l)| (i + 1, l.trim_ascii()));
    let header: Vec<&[u8]> =
        lines.next().map(|(_, h)| h.split(|&b| b == b',').map(<[u8]>::trim_ascii).collect()).unwrap_or_default();
    let mut at = [0usize; 4];
    for (k, name) in COLUMNS.iter().enumerate() {
        at[k] = header
            .iter()
            .position(|h| *h == name.as_bytes())
            .ok_or_else(|| err(path, Some(1), Some(name), ResultsErrorKind::MissingColumn((*name).into())))?;
    }
    let last = at.iter().copied().max().unwrap_or(0);
    let mut fields: Vec<&[u8]> = Vec::with_capacity(last + 1);
    let mut out = NmacOutcomes::default();
    for (line, l) in lines {
        if l.is_empty() {
            continue;
        }
        fields.clear();
        fields.extend(l.splitn(last + 2, |&b| b == b',').take(last + 1).map(<[u8]>::trim_ascii));
        if fields.len() <= last {
            let found = l.split(|&b| b == b',').count();
            return Err(err(path, Some(line), None, ResultsErrorKind::ShortRow { found, expected: header.len() }));
        }
        let id_text = fields[at[0]];
        let id: u64 =
            text(id_text).parse().map_err(|_| bad(path, line, COLUMNS[0], id_text, "a non-negative integer"))?;
        let nominal = flag(path, line, COLUMNS[2], fields[at[2]])?;
        let mitigated = flag(path, line, COLUMNS[3], fields[at[3]])?;
        out.ids.push(id);
        if nominal || mitigated {
            let w_text = fields[at[1]];
            let weight: f64 = text(w_text)
                .parse()
                .ok()
                .filter(|w: &f64| w.is_finite() && *w >= 0.0)
                .ok_or_else(|| bad(path, line, COLUMNS[1], w_text, "a finite weight ≥ 0"))?;
            out.events.push(NmacEvent { encounter_id: id, weight, mitigated, nominal });
        }
    }
    Ok(out)
}

fn from_rows(rows: &[super::EncounterRow]) -> NmacOutcomes {
    NmacOutcomes {
        ids: rows.iter().map(|r| r.encounter_id).collect(),
        events: rows
            .iter()
            .filter(|r| r.nom_nmac || r.mit_nmac)
            .map(|r| NmacEvent {
                encounter_id: r.encounter_id,
                weight: r.weight,
                mitigated: r.mit_nmac,
                nominal: r.nom_nmac,
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_nmac_columns_by_name_and_locates_errors() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("e.csv");
        std::fs::write(&p, "weight,encounter_id,x,mit_nmac,nom_nmac\n2.5,7,a,0,1\n1,8,b,0,0\r\n3,9,c,1,0\n\n").unwrap();
        let o = read_nmac_outcomes(&p).unwrap();
        assert_eq!(o.ids, [7, 8, 9]);
        let ev = |encounter_id, weight, mitigated, nominal| NmacEvent { encounter_id, weight, mitigated, nominal };
        assert_eq!(o.events, [ev(7, 2.5, false, true), ev(9, 3.0, true, false)]);
        std::fs::write(&p, "encounter_id,weight,nom_nmac,mit_nmac\n1,2,1,yes\n").unwrap();
        let e = read_nmac_outcomes(&p).unwrap_err().to_string();
        assert!(e.contains("line 2: field mit_nmac") && e.contains("\"yes\""), "{e}");
        std::fs::write(&p, "encounter_id,weight,nom_nmac,mit_nmac\n1,-2,1,0\n").unwrap();
        assert!(read_nmac_outcomes(&p).unwrap_err().to_string().contains("field weight"));
        std::fs::write(&p, "encounter_id,weight,nom_nmac\n1,2,1\n").unwrap();
        assert!(read_nmac_outcomes(&p).unwrap_err().to_string().contains("line 1: field mit_nmac: missing column"));
        std::fs::write(&p, "encounter_id,weight,nom_nmac,mit_nmac\n1,2\n").unwrap();
        assert!(read_nmac_outcomes(&p).unwrap_err().to_string().contains("line 2"));
    }
}
