//! Parser and validator for the em-model-manned-bayes text format (spec `encounters.md` §1.1).
//!
//! Ten sections (`# labels_initial`, `# G_initial`, `# r_initial`, `# N_initial`,
//! `# labels_transition`, `# G_transition`, `# r_transition`, `# N_transition`, `# boundaries`,
//! `# resample_rates`), each exactly once. Counts are one line per network: for each child
//! variable an r × q block, column-major (child fastest), parent configurations with the first
//! parent fastest. The transition counts cover only the variables after the initial ones (the
//! `(t+1)` variables). A boundaries line `*` means categorical (no edges).

mod assemble;
mod fields;
mod sections;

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

type Res<T> = Result<T, Located<ModelFileError>>;

impl EncounterModel {
    /// Reads and validates a model file.
    pub fn read(path: &Path) -> Res<Self> {
        let bytes =
            std::fs::read(path).map_err(|e| Located::new(Location::file(path), ModelFileError::Io(e.to_string())))?;
        Self::from_bytes(&bytes, path)
    }

    /// Parses and validates the bytes of a model file (`path` labels errors only); `sha256`
    /// is the hash of `bytes`. Used for the copies embedded in the binary.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Res<Self> {
        let text = String::from_utf8_lossy(bytes);
        let mut m = Self::parse(&text, path)?;
        m.sha256 = crate::io::sha256_hex(bytes);
        Ok(m)
    }

    /// Parses model text; `path` is used in error locations only.
    pub fn parse(text: &str, path: &Path) -> Res<Self> {
        let sections = sections::split(text, path)?;
        assemble::assemble(&sections, path)
    }

    /// Index of the initial variable with this label (quotes included, e.g. `"\"L\""`).
    pub fn variable(&self, label: &str) -> Option<usize> {
        self.initial.labels.iter().position(|l| l == label)
    }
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
