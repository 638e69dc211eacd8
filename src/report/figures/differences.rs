//! Figures 6 and 7: differences of risk ratios with 95 % bootstrap whiskers.
//!
//! - Figure 6, RR(weighted) − RR(uniform) per set: both configurations fly the same encounters
//!   (and share the nominal runs), so the encounters are resampled jointly
//!   ([`Pairing::SameEncounters`], aligned by encounter id).
//! - Figure 7, RR(fixed-wing) − RR(rotary-wing) per scan: independent sets, resampled
//!   independently ([`Pairing::Independent`]).
//!
//! The intervals need the per-encounter files; when one is missing or unreadable the bar is
//! drawn without a whisker and a note says why.

use std::collections::HashMap;
use std::rc::Rc;

use super::super::plot::{BarChart, BarSeries, Chart, Figure, PlotError};
use super::super::results::{ConfigurationRow, EncounterRow, ResultsDir, ResultsError};
use super::{BAR_SIZE, Grid, ValueRow, Writer, X_GRID_LABEL, find, slug};
use crate::metrics::{BootstrapConfig, DifferenceError, PairedOutcome, Pairing, ratio_difference};
use crate::study::bootstrap_seed;

/// Resamples of the difference intervals (avoidance.md §5.4: B ≥ 1000).
const RESAMPLES: usize = 1000;

/// Per-encounter rows by configuration id, read once.
struct Encounters<'r> {
    results: &'r ResultsDir,
    cache: HashMap<String, Result<Rc<[EncounterRow]>, Rc<ResultsError>>>,
}

impl Encounters<'_> {
    fn of(&mut self, config_id: &str) -> Result<Rc<[EncounterRow]>, NoWhisker> {
        let results = self.results;
        self.cache
            .entry(config_id.to_string())
            .or_insert_with(|| results.encounters(config_id).map(Rc::from).map_err(Rc::new))
            .clone()
            .map_err(NoWhisker::Encounters)
    }
}

/// Why a difference bar has no whisker (the report's note).
#[derive(Debug, thiserror::Error)]
enum NoWhisker {
    /// A per-encounter file is missing or unreadable (its message names the file).
    #[error("{0}")]
    Encounters(Rc<ResultsError>),
    /// The bootstrap has no interval.
    #[error("{minuend} − {subtrahend}: {error}")]
    Bootstrap {
        /// Configuration of RR(a).
        minuend: String,
        /// Configuration of RR(b).
        subtrahend: String,
        /// Why (in the message, not the `source()`).
        error: DifferenceError,
    },
}

/// NMAC indicators of rows.
fn nmac(rows: &[EncounterRow]) -> Vec<PairedOutcome> {
    rows.iter().map(|r| PairedOutcome { weight: r.weight, mitigated: r.mit_nmac, nominal: r.nom_nmac }).collect()
}

/// The rows of `a` and `b` with an encounter id present in both, in `a`'s order.
fn aligned(a: &[EncounterRow], b: &[EncounterRow]) -> (Vec<EncounterRow>, Vec<EncounterRow>) {
    let by_id: HashMap<u64, &EncounterRow> = b.iter().map(|r| (r.encounter_id, r)).collect();
    a.iter().filter_map(|r| by_id.get(&r.encounter_id).map(|s| (*r, **s))).unzip()
}

/// The (lo, hi) interval of RR(a) − RR(b), or a note on why there is none.
fn interval(
    enc: &mut Encounters<'_>,
    seed: u64,
    a: &ConfigurationRow,
    b: &ConfigurationRow,
    pairing: Pairing,
) -> Result<(f64, f64), NoWhisker> {
    let (ra, rb) = (enc.of(&a.config_id)?, enc.of(&b.config_id)?);
    let (pa, pb) = match pairing {
        Pairing::SameEncounters => {
            let (x, y) = aligned(&ra, &rb);
            (nmac(&x), nmac(&y))
        }
        Pairing::Independent => (nmac(&ra), nmac(&rb)),
    };
    let cfg = BootstrapConfig {
        resamples: RESAMPLES,
        seed: bootstrap_seed(seed, &format!("{}-minus-{}", a.config_id, b.config_id)),
        ..Default::default()
    };
    let d = ratio_difference(&pa, &pb, pairing, &cfg).map_err(|error| NoWhisker::Bootstrap {
        minuend: a.config_id.clone(),
        subtrahend: b.config_id.clone(),
        error,
    })?;
    Ok((d.ci.lo, d.ci.hi))
}

/// One series of differences `minuend − subtrahend` over the grid, with whiskers.
struct Difference<'a> {
    name: String,
    minuend: Vec<&'a ConfigurationRow>,
    subtrahend: Vec<&'a ConfigurationRow>,
}

fn series(
    w: &mut Writer,
    results: &ResultsDir,
    grid: &Grid,
    pairing: Pairing,
    diffs: Vec<Difference<'_>>,
) -> Vec<BarSeries> {
    let seed = results.manifest.seed.parse::<u64>().unwrap_or(0);
    let mut enc = Encounters { results, cache: HashMap::new() };
    let mut skipped: Vec<String> = Vec::new();
    let out = diffs
        .into_iter()
        .map(|d| {
            let (mut values, mut ci) = (Vec::new(), Vec::new());
            for r in &grid.rs {
                for b in &grid.betas {
                    let (x, y) = (find(&d.minuend, *r, *b), find(&d.subtrahend, *r, *b));
                    let (Some(x), Some(y)) = (x, y) else {
                        values.push(f64::NAN);
                        ci.push(None);
                        continue;
                    };
                    values.push(x.rr - y.rr);
                    let both_defined = x.rr.is_finite() && y.rr.is_finite();
                    ci.push(match interval(&mut enc, seed, x, y, pairing) {
                        Ok(lh) if both_defined => Some(lh),
                        Ok(_) => None,
                        Err(e) => {
                            let m = e.to_string();
                            if !skipped.contains(&m) {
                                skipped.push(m);
                            }
                            None
                        }
                    });
                }
            }
            BarSeries { name: d.name, values, ci }
        })
        .collect();
    for m in skipped {
        w.set.notes.push(format!("difference whisker skipped: {m}"));
    }
    out
}

/// The value rows of `series` over `grid` (categories ordered by R, then β).
fn value_rows(grid: &Grid, series: &[BarSeries]) -> Vec<ValueRow> {
    let cells = grid.rs.iter().flat_map(|r| grid.betas.iter().map(move |b| (*r, *b)));
    cells
        .enumerate()
        .map(|(j, (r, b))| ValueRow {
            visual_range_nmi: r,
            beta_per_sr_s: b,
            cells: series.iter().map(|s| (s.values[j], s.ci[j])).collect(),
        })
        .collect()
}

/// What a difference figure shows.
struct Spec {
    id: String,
    title: String,
    y_label: String,
    caption: String,
    pairing: Pairing,
}

/// The bars of `diffs` over the (R, β) grid of `base`, with whiskers, PNG/SVG and the numbers.
fn write_difference_figure(
    w: &mut Writer,
    results: &ResultsDir,
    base: &[&ConfigurationRow],
    spec: Spec,
    diffs: Vec<Difference<'_>>,
) -> Result<(), PlotError> {
    let grid = Grid::of(base);
    let series = series(w, results, &grid, spec.pairing, diffs);
    let (names, rows) = (series.iter().map(|s| s.name.clone()).collect(), value_rows(&grid, &series));
    let chart = BarChart {
        title: spec.title.clone(),
        categories: grid.categories(),
        groups: grid.groups(),
        x_label: X_GRID_LABEL.into(),
        y_label: spec.y_label,
        series,
    };
    let figure = Figure::single(Chart::Bars(chart), BAR_SIZE);
    w.write_with_values(spec.id, spec.title, spec.caption, figure, names, rows)
}

/// The configurations of `base` in `set` with `scan`.
fn of<'a>(base: &[&'a ConfigurationRow], set: &str, scan: &str) -> Vec<&'a ConfigurationRow> {
    base.iter().copied().filter(|c| c.encounter_set == set && c.scan.name() == scan).collect()
}

pub(super) fn figure_6(
    w: &mut Writer,
    results: &ResultsDir,
    base: &[&ConfigurationRow],
    sets: &[String],
    scans: &[String],
) -> Result<(), PlotError> {
    if !(scans.iter().any(|s| s == "uniform") && scans.iter().any(|s| s == "weighted")) {
        w.set.notes.push("Figure 6 (weighted vs uniform scan) skipped: the sweep needs both scan models.".into());
        return Ok(());
    }
    let diffs = sets
        .iter()
        .map(|set| Difference {
            name: set.clone(),
            minuend: of(base, set, "weighted"),
            subtrahend: of(base, set, "uniform"),
        })
        .collect();
    let spec = Spec {
        id: "fig6-rr-increase-weighted-vs-uniform".into(),
        title: "Increase in risk ratio with weighted vs uniform scan".into(),
        y_label: "RR(weighted) − RR(uniform)".into(),
        caption: format!(
            "RR(weighted scan) − RR(uniform scan) per (R, β) and encounter set; positive = the weighted scan is \
             worse. Whiskers: 95 % bias-corrected bootstrap interval of the difference, {RESAMPLES} resamples of \
             the encounters drawn jointly for both scans (same encounters, shared nominal runs)."
        ),
        pairing: Pairing::SameEncounters,
    };
    write_difference_figure(w, results, base, spec, diffs)
}

/// The (minuend, subtrahend) sets of Figure 7: the fixed-wing and rotary-wing sets by name when
/// present, else the first two.
fn figure_7_sets(sets: &[String]) -> Option<(String, String)> {
    let fw = sets.iter().find(|s| s.to_lowercase().contains("fixed"));
    let rw = sets.iter().find(|s| {
        let l = s.to_lowercase();
        l.contains("rotor") || l.contains("rotary") || l.contains("heli")
    });
    match (fw, rw) {
        (Some(a), Some(b)) if a != b => Some((a.clone(), b.clone())),
        _ if sets.len() >= 2 => Some((sets[0].clone(), sets[1].clone())),
        _ => None,
    }
}

pub(super) fn figure_7(
    w: &mut Writer,
    results: &ResultsDir,
    base: &[&ConfigurationRow],
    sets: &[String],
    scans: &[String],
) -> Result<(), PlotError> {
    let Some((a, b)) = figure_7_sets(sets) else {
        w.set.notes.push("Figure 7 (fixed-wing minus rotary-wing) skipped: the sweep has one encounter set.".into());
        return Ok(());
    };
    let diffs = scans
        .iter()
        .map(|scan| Difference {
            name: format!("{scan} scan"),
            minuend: of(base, &a, scan),
            subtrahend: of(base, &b, scan),
        })
        .collect();
    let spec = Spec {
        id: format!("fig7-rr-difference-{}-minus-{}", slug(&a), slug(&b)),
        title: format!("Risk ratio difference: {a} minus {b}"),
        y_label: format!("RR({a}) − RR({b})"),
        caption: format!(
            "RR({a}) − RR({b}) per (R, β), one series per scan model. Whiskers: 95 % bias-corrected bootstrap \
             interval of the difference, {RESAMPLES} resamples, the two sets resampled independently."
        ),
        pairing: Pairing::Independent,
    };
    write_difference_figure(w, results, base, spec, diffs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_7_prefers_fixed_wing_minus_rotary_wing() {
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert_eq!(
            figure_7_sets(&s(&["rotary-wing", "fixed-wing"])),
            Some(("fixed-wing".into(), "rotary-wing".into()))
        );
        assert_eq!(figure_7_sets(&s(&["a", "b"])), Some(("a".into(), "b".into())));
        assert_eq!(figure_7_sets(&s(&["a"])), None);
    }

    #[test]
    fn alignment_keeps_the_encounters_of_both_files() {
        let row = |id: u64, w: f64| EncounterRow { encounter_id: id, weight: w, ..Default::default() };
        let (x, y) = aligned(&[row(1, 1.0), row(2, 2.0), row(4, 4.0)], &[row(4, 4.5), row(1, 1.5), row(3, 3.0)]);
        assert_eq!(x.iter().map(|r| r.encounter_id).collect::<Vec<_>>(), vec![1, 4]);
        assert_eq!(y.iter().map(|r| r.weight).collect::<Vec<_>>(), vec![1.5, 4.5]);
    }
}
