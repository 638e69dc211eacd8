//! Parsers of the individual section values (spec `encounters.md` §1.1): labels, numbers,
//! bin counts, 0/1 adjacency, count tables with parent strides, the topological order and the
//! temporal map. Each returns a located error naming the value that is wrong.

use super::{CountTable, ModelFileError, Res};
use crate::io::{Located, Location};
use crate::math::Real;

/// Comma-separated labels, trimmed, quotes and backslashes kept.
pub(super) fn split_labels(line: &str) -> Vec<String> {
    line.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect()
}

/// Whitespace-separated finite numbers.
pub(super) fn parse_reals(text: &str, loc: &Location) -> Res<Vec<Real>> {
    text.split_whitespace()
        .enumerate()
        .map(|(i, t)| match t.parse::<Real>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(Located::new(loc.clone(), ModelFileError::NotNumeric { index: i + 1, token: t.to_string() })),
        })
        .collect()
}

/// One positive integer bin count per label.
pub(super) fn parse_bins(
    line: &(usize, String),
    n: usize,
    loc: &dyn Fn(usize, &str) -> Location,
    name: &str,
) -> Res<Vec<usize>> {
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

/// n×n 0/1 adjacency (row = parent, column = child) → parents per variable, ascending.
pub(super) fn parse_adjacency(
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
pub(super) fn topological_order(parents: &[Vec<usize>]) -> Option<Vec<usize>> {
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

/// The one-line count vector → one column-major r × q table per variable from `first` on.
pub(super) fn parse_counts(
    line: &(usize, String),
    parents: &[Vec<usize>],
    r: &[usize],
    first: usize,
    loc: &dyn Fn(usize, &str) -> Location,
    name: &str,
) -> Res<Vec<Option<CountTable>>> {
    let l = loc(line.0, name);
    // Checked: huge bin counts with many parents must be an error, not an overflow.
    let size = |v: usize| parents[v].iter().try_fold(r[v], |acc, &p| acc.checked_mul(r[p]));
    let expected = (first..r.len()).try_fold(0usize, |acc, v| size(v).and_then(|s| acc.checked_add(s)));
    let Some(expected) = expected else {
        let why = "the count tables implied by G and r have more than 2^64 values (bins or parents far too many)";
        return Err(Located::new(l, ModelFileError::Inconsistent(why.into())));
    };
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

/// Pairs (index of `x(t)`, index of `x(t+1)`) among the transition labels.
pub(super) fn temporal_map(labels: &[String]) -> Vec<(usize, usize)> {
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
