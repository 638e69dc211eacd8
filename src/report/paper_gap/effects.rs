//! The effect of each comparison on RR: per cell (a matched pair of configurations) Δ =
//! RR(to) − RR(from) with its bootstrap interval, and the summary over the cells at R ≥ 3 nmi:
//! the mean Δ with the interval of that mean (each replicate averages the replicated Δ of all
//! cells, the same resample for every cell of a set), the min and max Δ, and the number of
//! cells whose interval excludes 0. Point values are the `rr` column of `configurations.csv`;
//! intervals come from the per-encounter files ([`super::replicates`]).

use super::comparisons::Comparison;
use super::levels::Space;
use super::replicates::{Replicates, bootstrap};
use super::{PAPER_MIN_R_NMI, min_max};
use crate::metrics::replicate_interval;

/// One cell of a comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Baseline configuration (index into the [`Space`]).
    pub from: usize,
    /// Alternative configuration.
    pub to: usize,
    /// RR(to) − RR(from) (NaN when either RR is undefined).
    pub delta: f64,
    /// 95 % bias-corrected bootstrap interval of Δ.
    pub ci: Option<(f64, f64)>,
}

/// A mean of cell differences with its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mean {
    /// Mean Δ over the cells.
    pub value: f64,
    /// 95 % interval of the mean (None when some cell has no replicates).
    pub ci: Option<(f64, f64)>,
    /// Cells averaged.
    pub cells: usize,
}

/// A comparison with its cells and summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Effect {
    /// What is compared.
    pub comparison: Comparison,
    /// Every cell (all R), in pair order.
    pub cells: Vec<Cell>,
    /// Mean over the cells at R ≥ 3 nmi with a defined Δ (None when there are none).
    pub mean_r3: Option<Mean>,
    /// Min and max Δ over those cells.
    pub span_r3: Option<(f64, f64)>,
    /// Of those cells, how many have an interval that excludes 0.
    pub excluding_zero_r3: usize,
}

/// The mean Δ of `cells` (those with a finite Δ) and its interval from the replicates.
pub fn mean_of(cells: &[&Cell], reps: &Replicates) -> Option<Mean> {
    let cells: Vec<&&Cell> = cells.iter().filter(|c| c.delta.is_finite()).collect();
    if cells.is_empty() {
        return None;
    }
    let k = cells.len() as f64;
    let value = cells.iter().map(|c| c.delta).sum::<f64>() / k;
    let sides: Option<Vec<(&Vec<f64>, &Vec<f64>)>> =
        cells.iter().map(|c| reps.per_config[c.from].as_ref().zip(reps.per_config[c.to].as_ref())).collect();
    let ci = sides.and_then(|sides| {
        let cfg = bootstrap();
        let stats: Vec<f64> =
            (0..cfg.resamples).map(|b| sides.iter().map(|(f, t)| t[b] - f[b]).sum::<f64>() / k).collect();
        replicate_interval(&stats, value, &cfg).map(|i| (i.lo, i.hi))
    });
    Some(Mean { value, ci, cells: cells.len() })
}

/// Evaluates a comparison.
pub fn effect(space: &Space<'_>, comparison: Comparison, reps: &Replicates) -> Effect {
    let cfg = bootstrap();
    let cells: Vec<Cell> = comparison
        .pairs
        .iter()
        .map(|&(from, to)| {
            let delta = space.rows[to].rr - space.rows[from].rr;
            let ci = match (&reps.per_config[from], &reps.per_config[to]) {
                (Some(f), Some(t)) if delta.is_finite() => {
                    let stats: Vec<f64> = f.iter().zip(t).map(|(a, b)| b - a).collect();
                    replicate_interval(&stats, delta, &cfg).map(|i| (i.lo, i.hi))
                }
                _ => None,
            };
            Cell { from, to, delta, ci }
        })
        .collect();
    let at_r3: Vec<&Cell> = cells
        .iter()
        .filter(|c| space.rows[c.from].visual_range_nmi >= PAPER_MIN_R_NMI && c.delta.is_finite())
        .collect();
    let mean_r3 = mean_of(&at_r3, reps);
    let span_r3 = min_max(at_r3.iter().map(|c| c.delta));
    let excluding_zero_r3 = at_r3.iter().filter(|c| c.ci.is_some_and(|(lo, hi)| lo > 0.0 || hi < 0.0)).count();
    Effect { comparison, cells, mean_r3, span_r3, excluding_zero_r3 }
}
