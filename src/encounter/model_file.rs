//! Parser and validator for the em-model-manned-bayes text format (spec `encounters.md` §1.1).
//!
//! Ten sections (`# labels_initial`, `# G_initial`, `# r_initial`, `# N_initial`,
//! `# labels_transition`, `# G_transition`, `# r_transition`, `# N_transition`, `# boundaries`,
//! `# resample_rates`), each exactly once. Counts are one line per network: for each child
//! variable an r × q block, column-major (child fastest), parent configurations with the first
//! parent fastest. The transition counts cover only the variables after the initial ones (the
//! `(t+1)` variables). A boundaries line `*` means categorical (no edges).

use std::path::{Path, PathBuf};

use crate::io::{Located, Location};
use crate::math::Real;

/// What is wrong with a model file. Wrapped in [`Located`] (file, line, section).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelFileError {
    /// The file could not be read.
    #[error("cannot read model file: {0}")]
    Io(String),
    /// A `# name` line with an unknown name.
    #[error(
        "unknown section `{0}` (expected one of labels_initial, G_initial, r_initial, N_initial, labels_transition, G_transition, r_transition, N_transition, boundaries, resample_rates)"
    )]
    UnknownSection(String),
    /// A section appears twice.
    #[error("section `{0}` appears twice (expected exactly once)")]
    DuplicateSection(String),
    /// A required section is absent.
    #[error("missing section `{0}` (expected all 10 sections)")]
    MissingSection(String),
    /// Data before the first section header.
    #[error("data before the first `# section` line")]
    DataOutsideSection,
    /// Wrong number of lines in a section.
    #[error("{found} data lines (expected {expected})")]
    LineCount {
        /// Lines present.
        found: usize,
        /// Lines expected.
        expected: usize,
    },
    /// Wrong number of values.
    #[error("{found} values (expected {expected}{why})")]
    ValueCount {
        /// Values present.
        found: usize,
        /// Values expected.
        expected: usize,
        /// Where the expectation comes from.
        why: String,
    },
    /// A token is not a number.
    #[error("value {index}: `{token}` is not a number")]
    NotNumeric {
        /// 1-based token index on the line.
        index: usize,
        /// The token.
        token: String,
    },
    /// A number is outside its allowed range.
    #[error("value {index}: {value} (expected {expected})")]
    OutOfRange {
        /// 1-based token index.
        index: usize,
        /// The value.
        value: Real,
        /// The allowed range.
        expected: String,
    },
    /// Structure (labels, G, r) is inconsistent.
    #[error("{0}")]
    Inconsistent(String),
}

const SECTIONS: [&str; 10] = [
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

/// Count table of one child variable.
#[derive(Debug, Clone, PartialEq)]
pub struct CountTable {
    /// Parents (0-based variable indices, ascending).
    pub parents: Vec<usize>,
    /// Stride of each parent in the column index (first parent fastest).
    pub strides: Vec<usize>,
    /// Bins of the child.
    pub r: usize,
    /// Number of parent configurations q = Π r_p.
    pub q: usize,
    /// Counts, r × q column-major.
    pub counts: Vec<Real>,
    /// Per-column cumulative sums of `counts` (same layout), for inverse-CDF sampling.
    pub cumulative: Vec<Real>,
}

impl CountTable {
    /// 0-based column for the parents' 0-based bins, read from `state` (indexed by variable).
    pub fn column(&self, state: &[usize]) -> usize {
        self.parents.iter().zip(&self.strides).map(|(&p, &s)| state[p] * s).sum()
    }

    /// Counts of column `j`.
    pub fn column_counts(&self, j: usize) -> &[Real] {
        &self.counts[j * self.r..(j + 1) * self.r]
    }

    /// Cumulative counts of column `j`.
    pub fn column_cumulative(&self, j: usize) -> &[Real] {
        &self.cumulative[j * self.r..(j + 1) * self.r]
    }

    /// Number of all-zero columns.
    pub fn zero_columns(&self) -> usize {
        (0..self.q).filter(|&j| self.column_cumulative(j)[self.r - 1] == 0.0).count()
    }
}

/// One Bayesian network (initial or transition).
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    /// Labels, quotes and backslashes kept literally (`"\dot v"`).
    pub labels: Vec<String>,
    /// Bins per variable.
    pub r: Vec<usize>,
    /// Parents per variable (0-based, ascending).
    pub parents: Vec<Vec<usize>>,
    /// Topological order (stable: smallest index first among ready variables).
    pub order: Vec<usize>,
    /// Count table per variable (`None` for transition variables without counts).
    pub tables: Vec<Option<CountTable>>,
}

/// A parsed encounter model file.
#[derive(Debug, Clone, PartialEq)]
pub struct EncounterModel {
    /// Source path.
    pub path: PathBuf,
    /// sha256 of the file bytes.
    pub sha256: String,
    /// Initial network (n variables).
    pub initial: Network,
    /// Transition network (n + number of dynamic variables).
    pub transition: Network,
    /// Bin edges per initial variable (empty = categorical).
    pub boundaries: Vec<Vec<Real>>,
    /// Within-bin resample probability per second per initial variable.
    pub resample_rates: Vec<Real>,
    /// Zero bin per initial variable (edge_b < 0 < edge_{b+1}), 0-based.
    pub zero_bins: Vec<Option<usize>>,
    /// Pairs (transition index of `x(t)`, transition index of `x(t+1)`), 0-based.
    pub temporal_map: Vec<(usize, usize)>,
}

struct Section {
    header_line: usize,
    lines: Vec<(usize, String)>,
}

type Res<T> = Result<T, Located<ModelFileError>>;

impl EncounterModel {
    /// Reads and validates a model file.
    pub fn read(path: &Path) -> Res<Self> {
        let bytes =
            std::fs::read(path).map_err(|e| Located::new(Location::file(path), ModelFileError::Io(e.to_string())))?;
        let text = String::from_utf8_lossy(&bytes);
        let mut m = Self::parse(&text, path)?;
        m.sha256 = crate::io::sha256_hex(&bytes);
        Ok(m)
    }

    /// Parses model text; `path` is used in error locations only.
    pub fn parse(text: &str, path: &Path) -> Res<Self> {
        let loc = |line: usize, field: &str| Location::file(path).at_line(line).with_field(field);
        let err = |line: usize, field: &str, e: ModelFileError| Located::new(loc(line, field), e);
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
                ModelFileError::Inconsistent(format!(
                    "{m} transition labels (expected more than the {n} initial ones)"
                )),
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
                ModelFileError::OutOfRange {
                    index: k + 1,
                    value: rates[k],
                    expected: "a probability in [0, 1]".into(),
                },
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
        Ok(Self {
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

    /// Index of the initial variable with this label (quotes included, e.g. `"\"L\""`).
    pub fn variable(&self, label: &str) -> Option<usize> {
        self.initial.labels.iter().position(|l| l == label)
    }
}

fn split_labels(line: &str) -> Vec<String> {
    line.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect()
}

fn parse_reals(text: &str, loc: &Location) -> Res<Vec<Real>> {
    text.split_whitespace()
        .enumerate()
        .map(|(i, t)| match t.parse::<Real>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(Located::new(loc.clone(), ModelFileError::NotNumeric { index: i + 1, token: t.to_string() })),
        })
        .collect()
}

fn parse_bins(line: &(usize, String), n: usize, loc: &dyn Fn(usize, &str) -> Location, name: &str) -> Res<Vec<usize>> {
    let l = loc(line.0, name);
    let v = parse_reals(&line.1, &l)?;
    if v.len() != n {
        return Err(Located::new(
            l,
            ModelFileError::ValueCount { found: v.len(), expected: n, why: " bin counts, one per label".into() },
        ));
    }
    v.iter()
        .enumerate()
        .map(|(i, &x)| {
            if x >= 1.0 && x.fract() == 0.0 && x < 1e6 {
                Ok(x as usize)
            } else {
                Err(Located::new(
                    l.clone(),
                    ModelFileError::OutOfRange { index: i + 1, value: x, expected: "a positive integer".into() },
                ))
            }
        })
        .collect()
}

fn parse_adjacency(
    lines: &[(usize, String)],
    n: usize,
    loc: &dyn Fn(usize, &str) -> Location,
    name: &str,
) -> Res<Vec<Vec<usize>>> {
    let mut parents = vec![Vec::new(); n];
    for (row, (ln, text)) in lines.iter().enumerate() {
        let l = loc(*ln, name);
        let v = parse_reals(text, &l)?;
        if v.len() != n {
            return Err(Located::new(
                l,
                ModelFileError::ValueCount { found: v.len(), expected: n, why: " adjacency entries".into() },
            ));
        }
        for (col, &x) in v.iter().enumerate() {
            if x == 1.0 {
                parents[col].push(row);
            } else if x != 0.0 {
                return Err(Located::new(
                    l,
                    ModelFileError::OutOfRange { index: col + 1, value: x, expected: "0 or 1".into() },
                ));
            }
        }
    }
    Ok(parents)
}

/// Kahn's algorithm, always taking the smallest ready index (MATLAB `toposort` 'stable').
fn topological_order(parents: &[Vec<usize>]) -> Option<Vec<usize>> {
    let n = parents.len();
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n).find(|&v| !done[v] && parents[v].iter().all(|&p| done[p]))?;
        done[next] = true;
        order.push(next);
    }
    Some(order)
}

fn parse_counts(
    line: &(usize, String),
    parents: &[Vec<usize>],
    r: &[usize],
    first: usize,
    loc: &dyn Fn(usize, &str) -> Location,
    name: &str,
) -> Res<Vec<Option<CountTable>>> {
    let l = loc(line.0, name);
    let expected: usize = (first..r.len()).map(|v| r[v] * parents[v].iter().map(|&p| r[p]).product::<usize>()).sum();
    let values = parse_reals(&line.1, &l)?;
    if values.len() != expected {
        return Err(Located::new(
            l,
            ModelFileError::ValueCount {
                found: values.len(),
                expected,
                why: format!(" = Σ r_i·q_i over variables {}..{} from G and r", first + 1, r.len()),
            },
        ));
    }
    if let Some(k) = values.iter().position(|&x| x < 0.0) {
        return Err(Located::new(
            l,
            ModelFileError::OutOfRange { index: k + 1, value: values[k], expected: "a count ≥ 0".into() },
        ));
    }
    let mut tables = vec![None; r.len()];
    let mut off = 0;
    for v in first..r.len() {
        let ps = parents[v].clone();
        let mut strides = Vec::with_capacity(ps.len());
        let mut q = 1;
        for &p in &ps {
            strides.push(q);
            q *= r[p];
        }
        let counts = values[off..off + r[v] * q].to_vec();
        let mut cumulative = counts.clone();
        for col in cumulative.chunks_exact_mut(r[v]) {
            for i in 1..col.len() {
                col[i] += col[i - 1];
            }
        }
        off += r[v] * q;
        tables[v] = Some(CountTable { parents: ps, strides, r: r[v], q, counts, cumulative });
    }
    Ok(tables)
}

fn temporal_map(labels: &[String]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (i, l) in labels.iter().enumerate() {
        if l.contains("(t)") {
            let target = l.replace("(t)", "(t+1)");
            if let Some(j) = labels.iter().position(|x| *x == target) {
                out.push((i, j));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tiny two-variable model: A (2 bins) → B (2 bins), one dynamic variable B.
    pub(crate) const TINY: &str = "# labels_initial\n\"A\", \"B\"\n# G_initial\n0 1\n0 0\n# r_initial\n2 3\n# N_initial\n3 1 1 0 0 2 0 0\n# labels_transition\n\"A\", \"B(t)\", \"B(t+1)\"\n# G_transition\n0 0 0\n0 0 1\n0 0 0\n# r_transition\n2 3 3\n# N_transition\n1 0 0 0 1 0 0 0 0\n# boundaries\n*\n-1 -0.5 0.5 1\n# resample_rates\n0 0.1\n";

    fn parse(text: &str) -> Res<EncounterModel> {
        EncounterModel::parse(text, Path::new("tiny.txt"))
    }

    #[test]
    fn tiny_model_layout() {
        let m = parse(TINY).unwrap();
        let b = m.initial.tables[1].as_ref().unwrap();
        assert_eq!((b.r, b.q), (3, 2));
        assert_eq!(b.column_counts(0), &[1.0, 0.0, 0.0]);
        assert_eq!(b.column_counts(1), &[2.0, 0.0, 0.0]);
        assert_eq!(m.zero_bins, vec![None, Some(1)]);
        assert_eq!(m.temporal_map, vec![(1, 2)]);
        let t = m.transition.tables[2].as_ref().unwrap();
        assert_eq!(t.zero_columns(), 1);
        assert!(m.transition.tables[0].is_none());
    }

    #[test]
    fn errors_are_located() {
        let e = parse(&TINY.replace("3 1 1 0 0 2 0 0", "3 1 1 0 0 2 0")).unwrap_err();
        assert_eq!(e.location.line, Some(9));
        assert!(e.to_string().contains("7 values (expected 8"), "{e}");
        let e = parse(&TINY.replace("3 1 1 0", "3 x 1 0")).unwrap_err();
        assert!(e.to_string().contains("value 2: `x` is not a number"), "{e}");
        let e = parse(&TINY.replace("# resample_rates\n0 0.1\n", "")).unwrap_err();
        assert!(e.to_string().contains("missing section `resample_rates`"), "{e}");
        let e = parse(&format!("{TINY}# extra\n1\n")).unwrap_err();
        assert!(e.to_string().contains("unknown section `extra`"), "{e}");
        let e = parse(&TINY.replace("# r_transition\n2 3 3", "# r_transition\n2 4 3")).unwrap_err();
        assert!(e.to_string().contains("differ from r_initial"), "{e}");
        let e = parse(&TINY.replace("# G_initial\n0 1\n0 0", "# G_initial\n0 1\n1 0")).unwrap_err();
        assert!(e.to_string().contains("cycle"), "{e}");
        let e = parse(&TINY.replace("-1 -0.5 0.5 1", "-1 0.5 1")).unwrap_err();
        assert!(e.to_string().contains("edges for \"B\" with r = 3"), "{e}");
        let e = parse(&TINY.replace("\n", "\r\n")).map(|m| m.zero_bins);
        assert_eq!(e.unwrap(), vec![None, Some(1)]);
    }
}
