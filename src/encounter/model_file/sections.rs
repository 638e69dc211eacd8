//! Splitting a model file into its ten `# name` sections (spec `encounters.md` §1.1): every
//! section exactly once, data lines kept with their 1-based line numbers, CRLF accepted.

use std::path::Path;

use super::{ModelFileError, Res};
use crate::io::{Located, Location};

/// The section names, in file order.
pub(super) const SECTIONS: [&str; 10] = [
    "labels_initial",
    "G_initial",
    "r_initial",
    "N_initial",
    "labels_transition",
    "G_transition",
    "r_transition",
    "N_transition",
    "boundaries",
    "resample_rates",
];

/// One section: the line of its `# name` header and its non-empty data lines.
pub(super) struct Section {
    /// 1-based line of the header.
    pub header_line: usize,
    /// (1-based line, trimmed text) of each data line.
    pub lines: Vec<(usize, String)>,
}

/// The ten sections of `text` in [`SECTIONS`] order; `path` is used in error locations only.
pub(super) fn split(text: &str, path: &Path) -> Res<Vec<Section>> {
    let err = |line: usize, field: &str, e: ModelFileError| {
        Located::new(Location::file(path).at_line(line).with_field(field), e)
    };
    let mut sections: Vec<Option<Section>> = (0..10).map(|_| None).collect();
    let mut current: Option<usize> = None;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.trim_end_matches('\r').trim();
        if let Some(name) = line.strip_prefix('#') {
            let name = name.trim();
            let k = SECTIONS
                .iter()
                .position(|s| *s == name)
                .ok_or_else(|| err(n, name, ModelFileError::UnknownSection(name.to_string())))?;
            if sections[k].is_some() {
                return Err(err(n, name, ModelFileError::DuplicateSection(name.to_string())));
            }
            sections[k] = Some(Section { header_line: n, lines: Vec::new() });
            current = Some(k);
        } else if !line.is_empty() {
            let k = current.ok_or_else(|| err(n, "-", ModelFileError::DataOutsideSection))?;
            if let Some(s) = sections[k].as_mut() {
                s.lines.push((n, line.to_string()));
            }
        }
    }
    let mut secs = Vec::with_capacity(10);
    for (k, s) in sections.into_iter().enumerate() {
        let s = s.ok_or_else(|| {
            Located::new(
                Location::file(path).with_field(SECTIONS[k]),
                ModelFileError::MissingSection(SECTIONS[k].into()),
            )
        })?;
        secs.push(s);
    }
    Ok(secs)
}
