//! Assembling and cross-checking an [`EncounterModel`] from its sections (spec
//! `encounters.md` §1.1): label/bin/structure consistency between the initial and transition
//! networks, count lengths, edges, rates, zero bins and the temporal map.

use std::path::Path;

use super::fields::{
    parse_adjacency, parse_bins, parse_counts, parse_reals, split_labels, temporal_map, topological_order,
};
use super::sections::{SECTIONS, Section};
use super::{EncounterModel, ModelFileError, Network, Res};
use crate::io::{Located, Location};

/// Builds the model from the ten sections; `path` is used in locations only.
pub(super) fn assemble(secs: &[Section], path: &Path) -> Res<EncounterModel> {
    let loc = |line: usize, field: &str| Location::file(path).at_line(line).with_field(field);
    let err = |line: usize, field: &str, e: ModelFileError| Located::new(loc(line, field), e);
    let name = |k: usize| SECTIONS[k];
    let lines_exact = |k: usize, expected: usize| -> Res<()> {
        let s = &secs[k];
        if s.lines.len() != expected {
            return Err(err(s.header_line, name(k), ModelFileError::LineCount { found: s.lines.len(), expected }));
        }
        Ok(())
    };
    // Labels.
    lines_exact(0, 1)?;
    lines_exact(4, 1)?;
    let labels_i = split_labels(&secs[0].lines[0].1);
    let labels_t = split_labels(&secs[4].lines[0].1);
    let n = labels_i.len();
    let m = labels_t.len();
    if m <= n {
        return Err(err(
            secs[4].lines[0].0,
            name(4),
            ModelFileError::Inconsistent(format!("{m} transition labels (expected more than the {n} initial ones)")),
        ));
    }
    // Bins.
    lines_exact(2, 1)?;
    lines_exact(6, 1)?;
    let r_i = parse_bins(&secs[2].lines[0], n, &loc, name(2))?;
    let r_t = parse_bins(&secs[6].lines[0], m, &loc, name(6))?;
    if r_t[..n] != r_i[..] {
        return Err(err(
            secs[6].lines[0].0,
            name(6),
            ModelFileError::Inconsistent(format!("first {n} bins {:?} differ from r_initial {:?}", &r_t[..n], r_i)),
        ));
    }
    // Structure.
    lines_exact(1, n)?;
    lines_exact(5, m)?;
    let parents_i = parse_adjacency(&secs[1].lines, n, &loc, name(1))?;
    let parents_t = parse_adjacency(&secs[5].lines, m, &loc, name(5))?;
    let order_i = topological_order(&parents_i).ok_or_else(|| {
        err(secs[1].header_line, name(1), ModelFileError::Inconsistent("G_initial has a cycle".into()))
    })?;
    let order_t = topological_order(&parents_t).ok_or_else(|| {
        err(secs[5].header_line, name(5), ModelFileError::Inconsistent("G_transition has a cycle".into()))
    })?;
    // Counts.
    lines_exact(3, 1)?;
    lines_exact(7, 1)?;
    let tables_i = parse_counts(&secs[3].lines[0], &parents_i, &r_i, 0, &loc, name(3))?;
    let tables_t = parse_counts(&secs[7].lines[0], &parents_t, &r_t, n, &loc, name(7))?;
    // Boundaries.
    lines_exact(8, n)?;
    let mut boundaries = Vec::with_capacity(n);
    for (v, (ln, text)) in secs[8].lines.iter().enumerate() {
        let edges = if text == "*" { Vec::new() } else { parse_reals(text, &loc(*ln, name(8)))? };
        if !edges.is_empty() {
            if edges.len() != r_i[v] + 1 {
                return Err(err(
                    *ln,
                    name(8),
                    ModelFileError::ValueCount {
                        found: edges.len(),
                        expected: r_i[v] + 1,
                        why: format!(" edges for {} with r = {}", labels_i[v], r_i[v]),
                    },
                ));
            }
            if let Some(k) = edges.windows(2).position(|w| w[1] <= w[0]) {
                return Err(err(
                    *ln,
                    name(8),
                    ModelFileError::OutOfRange {
                        index: k + 2,
                        value: edges[k + 1],
                        expected: "increasing edges".into(),
                    },
                ));
            }
        }
        boundaries.push(edges);
    }
    // Resample rates.
    lines_exact(9, 1)?;
    let (ln, text) = &secs[9].lines[0];
    let rates = parse_reals(text, &loc(*ln, name(9)))?;
    if rates.len() != n {
        return Err(err(
            *ln,
            name(9),
            ModelFileError::ValueCount {
                found: rates.len(),
                expected: n,
                why: " rates, one per initial variable".into(),
            },
        ));
    }
    if let Some(k) = rates.iter().position(|x| !(0.0..=1.0).contains(x)) {
        return Err(err(
            *ln,
            name(9),
            ModelFileError::OutOfRange { index: k + 1, value: rates[k], expected: "a probability in [0, 1]".into() },
        ));
    }
    let zero_bins = boundaries.iter().map(|e| e.windows(2).position(|w| w[0] < 0.0 && 0.0 < w[1])).collect();
    let temporal_map = temporal_map(&labels_t);
    if temporal_map.len() != m - n {
        return Err(err(
            secs[4].lines[0].0,
            name(4),
            ModelFileError::Inconsistent(format!(
                "{} (t)/(t+1) label pairs (expected {} = transition − initial variables)",
                temporal_map.len(),
                m - n
            )),
        ));
    }
    Ok(EncounterModel {
        path: path.to_path_buf(),
        sha256: String::new(),
        initial: Network { labels: labels_i, r: r_i, parents: parents_i, order: order_i, tables: tables_i },
        transition: Network { labels: labels_t, r: r_t, parents: parents_t, order: order_t, tables: tables_t },
        boundaries,
        resample_rates: rates,
        zero_bins,
        temporal_map,
    })
}
