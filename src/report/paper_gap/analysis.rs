//! [`analyse`]: the comparisons, their effects, the combinations and the numbers of the
//! findings box, from a results directory.

use super::super::results::ResultsDir;
use super::combos::{Combination, Inside, combinations, rr_at_paper_r};
use super::comparisons;
use super::effects::{Effect, effect};
use super::levels::{self, DEFAULT_AREA, DEFAULT_DRAW, DEFAULT_SCAN, Space};
use super::replicates;
use super::{MODEL_FACTORS, PAPER_MIN_R_NMI, min_max};

/// The numbers of the findings box.
#[derive(Debug, Clone, PartialEq)]
pub struct FindingsBox {
    /// The default model's levels: (draw, area source, scan).
    pub default_levels: (String, String, String),
    /// Its configurations (indices into the results' configurations).
    pub default_members: Vec<usize>,
    /// Its sets.
    pub default_sets: Vec<String>,
    /// RR min and max at R ≥ 3 nmi, and the mean, over its cells with a defined RR.
    pub default_range: Option<(f64, f64, f64)>,
    /// Cells behind `default_range`.
    pub default_cells: usize,
    /// The combination closest to the paper's range (index into [`PaperGap::combinations`]).
    pub closest: Option<usize>,
    /// Combinations with every cell at R ≥ 3 nmi inside the paper's range.
    pub all_inside: usize,
    /// The factor switch with the most negative mean Δ at R ≥ 3 nmi (index into
    /// [`PaperGap::effects`]), when one lowers RR.
    pub explains: Option<usize>,
    /// That switch applied to the default model alone: (its cells at R ≥ 3 nmi, mean RR before,
    /// mean RR after).
    pub explains_in_default: Option<(usize, f64, f64)>,
    /// Draw, area source or pairing are absent: the paper-gap sweep measures them.
    pub factors_missing: bool,
}

/// The section's results.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperGap {
    /// Every comparison with its cells and summary (factors first, then the Fig. 7 one).
    pub effects: Vec<Effect>,
    /// Factors absent from the results.
    pub absent: Vec<comparisons::Absent>,
    /// Every combination of levels.
    pub combinations: Vec<Combination>,
    /// The box.
    pub findings: FindingsBox,
    /// Intervals that could not be computed, and why.
    pub notes: Vec<String>,
    /// Configurations whose per-encounter file was read.
    pub files_read: usize,
}

/// The default scan: `none` when present, else the first of `uniform`, `weighted`, then the
/// others in order of appearance.
fn default_scan(scans: &[String]) -> String {
    if scans.iter().any(|s| s == DEFAULT_SCAN) {
        return DEFAULT_SCAN.into();
    }
    let pref = ["uniform", "weighted"];
    pref.iter().find(|p| scans.iter().any(|s| s == *p)).map(|p| p.to_string()).unwrap_or_else(|| scans[0].clone())
}

fn preferred(levels: &[String], default: &str) -> String {
    if levels.iter().any(|l| l == default) { default.to_string() } else { levels[0].clone() }
}

/// Computes the section from a results directory.
pub fn analyse(results: &ResultsDir) -> PaperGap {
    let space = Space::of(&results.configurations);
    let (comparisons, absent) = comparisons::comparisons(&space);
    let reps = replicates::replicate(results, &space);
    let effects: Vec<Effect> = comparisons.into_iter().map(|c| effect(&space, c, &reps)).collect();
    let combinations = combinations(&space, &effects, &reps);
    let level = |name: &str, default: &str| preferred(&space.levels(space.col(name)), default);
    let default_levels = (
        level(levels::ACQUISITION_DRAW, DEFAULT_DRAW),
        level(levels::AREA_SOURCE, DEFAULT_AREA),
        default_scan(&space.levels(space.col(levels::SCAN))),
    );
    let (d, a, s) = &default_levels;
    let default_members: Vec<usize> = combinations
        .iter()
        .filter(|c| &c.draw == d && &c.area == a && &c.scan == s)
        .flat_map(|c| c.members.iter().copied())
        .collect();
    let default_sets =
        super::super::figures::distinct(default_members.iter().map(|&i| space.rows[i].encounter_set.clone()));
    let r3 = rr_at_paper_r(&space, &default_members);
    let default_range = min_max(r3.iter().copied()).map(|(lo, hi)| (lo, hi, r3.iter().sum::<f64>() / r3.len() as f64));
    let closest = (0..combinations.len()).filter(|&k| combinations[k].distance.is_finite()).min_by(|&x, &y| {
        let (a, b) = (&combinations[x], &combinations[y]);
        a.distance.total_cmp(&b.distance).then(b.cells_r3.1.cmp(&a.cells_r3.1)).then(x.cmp(&y))
    });
    let all_inside = combinations.iter().filter(|c| c.inside() == Inside::All).count();
    let explains = (0..effects.len())
        .filter(|&k| effects[k].comparison.is_factor)
        .filter_map(|k| effects[k].mean_r3.map(|m| (k, m.value)))
        .filter(|(_, v)| *v < 0.0)
        .min_by(|x, y| x.1.total_cmp(&y.1))
        .map(|(k, _)| k);
    let explains_in_default = explains.and_then(|k| {
        let cells: Vec<(f64, f64)> = effects[k]
            .cells
            .iter()
            .filter(|c| default_members.contains(&c.from) && c.delta.is_finite())
            .map(|c| (space.rows[c.from], space.rows[c.to]))
            .filter(|(a, _)| a.visual_range_nmi >= PAPER_MIN_R_NMI)
            .map(|(a, b)| (a.rr, b.rr))
            .collect();
        let n = cells.len() as f64;
        (!cells.is_empty()).then(|| {
            (cells.len(), cells.iter().map(|c| c.0).sum::<f64>() / n, cells.iter().map(|c| c.1).sum::<f64>() / n)
        })
    });
    let factors_missing = absent.iter().any(|a| MODEL_FACTORS.contains(&a.factor.as_str()));
    let findings = FindingsBox {
        default_levels,
        default_members,
        default_sets,
        default_range,
        default_cells: r3.len(),
        closest,
        all_inside,
        explains,
        explains_in_default,
        factors_missing,
    };
    PaperGap { effects, absent, combinations, findings, notes: reps.notes, files_read: reps.files_read }
}
