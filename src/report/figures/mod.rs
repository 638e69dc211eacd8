//! The study's figures (docs/report.md, "What the report contains") from a results directory, as
//! PNG and SVG:
//!
//! - Figures 2–5: per encounter set × scan (× area source when several), grouped bars of the
//!   unresolved, induced and total risk ratio for every (R, β), with 95 % CI whiskers;
//! - Figure 6: increase in RR with weighted vs uniform scan (RR_weighted − RR_uniform), per set;
//! - Figure 7: fixed-wing minus rotary-wing RR (first set minus second), per scan;
//! - P(acquisition) vs time to nominal CPA, weighted: per R at a fixed β and per β at a fixed R;
//! - HMD/VMD scatter of nominal and mitigated NMACs with the NMAC boundary (500 ft, 100 ft).
//!
//! Missing axes (one set, one scan, no R = 3 nmi, no per-encounter file) skip the figures that
//! need them and add a note; nothing here panics on a results directory.

use std::path::{Path, PathBuf};

use super::plot::{BarChart, BarSeries, CategoryGroup, Chart, Figure, PlotError, write_png, write_svg};
use super::results::{ConfigurationRow, EncounterRow, ResultsDir};

mod curves;
mod differences;

pub use curves::acquisition_curve;
use curves::{acquisition_figure, scatter_figure};
use differences::{figure_6, figure_7};

/// A figure written to disk.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureFile {
    /// File stem, e.g. `fig2-rr-fixed-wing-uniform`.
    pub id: String,
    /// Title.
    pub title: String,
    /// One-sentence caption (what is plotted, units).
    pub caption: String,
    /// PNG path.
    pub png: PathBuf,
    /// SVG path.
    pub svg: PathBuf,
    /// Size in pixels.
    pub size_px: (u32, u32),
    /// The plotted numbers, for figures whose values are not in the configurations table
    /// (Figures 6 and 7); also written as `<id>.csv` next to the PNG.
    pub values: Option<ValueTable>,
}

/// Plotted values with their intervals: one row per (R, β) cell, one column per series.
#[derive(Debug, Clone, PartialEq)]
pub struct ValueTable {
    /// Series names (columns).
    pub series: Vec<String>,
    /// Per cell: R (nmi), β (sr⁻¹ s⁻¹), and per series the value with its 95 % interval.
    pub rows: Vec<ValueRow>,
    /// Path of the CSV copy.
    pub csv: PathBuf,
}

/// One (R, β) cell of a [`ValueTable`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValueRow {
    /// Visual range, nmi.
    pub visual_range_nmi: f64,
    /// Search effectiveness, sr⁻¹ s⁻¹.
    pub beta_per_sr_s: f64,
    /// Per series: value and (lo, hi) interval (NaN value: no such configuration).
    pub cells: Vec<(f64, Option<(f64, f64)>)>,
}

impl ValueTable {
    /// The CSV text: `visual_range_nmi,beta_per_sr_s,series,value,ci_lo,ci_hi` (empty interval
    /// fields when there is none).
    pub fn to_csv(&self) -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        let mut rows =
            vec![["visual_range_nmi", "beta_per_sr_s", "series", "value", "ci_lo", "ci_hi"].map(String::from)];
        for r in &self.rows {
            for (name, (v, ci)) in self.series.iter().zip(&r.cells) {
                let (lo, hi) = ci.map_or((String::new(), String::new()), |(l, h)| (l.to_string(), h.to_string()));
                rows.push([
                    r.visual_range_nmi.to_string(),
                    r.beta_per_sr_s.to_string(),
                    name.clone(),
                    v.to_string(),
                    lo,
                    hi,
                ]);
            }
        }
        // Writing to memory cannot fail; the records all have six fields.
        for row in &rows {
            let _ = w.write_record(row);
        }
        w.into_inner().ok().and_then(|b| String::from_utf8(b).ok()).unwrap_or_default()
    }
}

/// All figures plus notes on the ones skipped.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FigureSet {
    /// Figures in report order.
    pub figures: Vec<FigureFile>,
    /// Skipped figures and why.
    pub notes: Vec<String>,
}

/// Distinct values in order of first appearance.
pub(super) fn distinct<T: PartialEq + Clone>(it: impl IntoIterator<Item = T>) -> Vec<T> {
    let mut out: Vec<T> = Vec::new();
    for v in it {
        if !out.contains(&v) {
            out.push(v);
        }
    }
    out
}

/// Sorted distinct finite numbers.
pub(super) fn sorted_values(it: impl IntoIterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = it.into_iter().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// Scans in display order: `uniform`, `weighted`, then others as they appear.
fn ordered_scans(configs: &[ConfigurationRow]) -> Vec<String> {
    let mut scans = distinct(configs.iter().map(|c| c.scan.to_string()));
    scans.sort_by_key(|s| match s.as_str() {
        "uniform" => 0,
        "weighted" => 1,
        _ => 2,
    });
    scans
}

/// A file-name-safe slug.
pub fn slug(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('-') {
            out.push('-');
        }
    }
    out.trim_matches('-').to_string()
}

/// Number formatting for labels: `4250`, `2.5`.
pub fn num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 { format!("{v:.0}") } else { format!("{v}") }
}

/// The (R, β) grid of a slice of configurations: categories ordered by R then β.
pub(super) struct Grid {
    pub(super) rs: Vec<f64>,
    pub(super) betas: Vec<f64>,
}

impl Grid {
    pub(super) fn of(rows: &[&ConfigurationRow]) -> Self {
        Grid {
            rs: sorted_values(rows.iter().map(|r| r.visual_range_nmi)),
            betas: sorted_values(rows.iter().map(|r| r.beta_per_sr_s)),
        }
    }
    fn len(&self) -> usize {
        self.rs.len() * self.betas.len()
    }
    fn categories(&self) -> Vec<String> {
        self.rs.iter().flat_map(|_| self.betas.iter().map(|b| num(*b))).collect()
    }
    fn groups(&self) -> Vec<CategoryGroup> {
        let nb = self.betas.len();
        self.rs
            .iter()
            .enumerate()
            .map(|(i, r)| CategoryGroup { label: format!("R = {} nmi", num(*r)), start: i * nb, end: (i + 1) * nb })
            .collect()
    }
    /// Per category, `f` of the first row at that (R, β) (NaN when none).
    fn values<'a>(&self, rows: &[&'a ConfigurationRow], f: impl Fn(&'a ConfigurationRow) -> f64) -> Vec<f64> {
        self.rs
            .iter()
            .flat_map(|r| self.betas.iter().map(move |b| (*r, *b)))
            .map(|(r, b)| find(rows, r, b).map_or(f64::NAN, &f))
            .collect()
    }
}

pub(super) fn find<'a>(rows: &[&'a ConfigurationRow], r: f64, b: f64) -> Option<&'a ConfigurationRow> {
    rows.iter().copied().find(|c| c.visual_range_nmi == r && c.beta_per_sr_s == b)
}

const X_GRID_LABEL: &str = "search effectiveness β (sr⁻¹ s⁻¹), grouped by visual range R";
const BAR_SIZE: (u32, u32) = (1500, 620);

fn ci_of(values: Vec<f64>, lo: Vec<f64>, hi: Vec<f64>) -> (Vec<f64>, Vec<Option<(f64, f64)>>) {
    let ci = lo.iter().zip(&hi).map(|(&l, &h)| (l.is_finite() && h.is_finite()).then_some((l, h))).collect();
    (values, ci)
}

pub(super) struct Writer<'a> {
    pub(super) dir: &'a Path,
    pub(super) set: FigureSet,
}

impl Writer<'_> {
    pub(super) fn write(
        &mut self,
        id: String,
        title: String,
        caption: String,
        figure: Figure,
    ) -> Result<(), PlotError> {
        let png = self.dir.join(format!("{id}.png"));
        let svg = self.dir.join(format!("{id}.svg"));
        write_png(&figure, &png)?;
        write_svg(&figure, &svg)?;
        self.set.figures.push(FigureFile { id, title, caption, png, svg, size_px: figure.size_px, values: None });
        Ok(())
    }

    /// [`Writer::write`] plus the plotted values as `<id>.csv` and in the [`FigureFile`].
    pub(super) fn write_with_values(
        &mut self,
        id: String,
        title: String,
        caption: String,
        figure: Figure,
        series: Vec<String>,
        rows: Vec<ValueRow>,
    ) -> Result<(), PlotError> {
        let csv = self.dir.join(format!("{id}.csv"));
        let table = ValueTable { series, rows, csv: csv.clone() };
        crate::io::atomic_write(&csv, table.to_csv().as_bytes())
            .map_err(|error| PlotError::Io { path: csv.clone(), error })?;
        self.write(id, title, caption, figure)?;
        if let Some(f) = self.set.figures.last_mut() {
            f.values = Some(table);
        }
        Ok(())
    }
}

/// Writes every figure the results allow into `out_dir` (created if needed).
pub fn write_figures(results: &ResultsDir, out_dir: &Path) -> Result<FigureSet, PlotError> {
    std::fs::create_dir_all(out_dir).map_err(|error| PlotError::Io { path: out_dir.to_path_buf(), error })?;
    let mut w = Writer { dir: out_dir, set: FigureSet::default() };
    let configs = &results.configurations;
    let sets = distinct(configs.iter().map(|c| c.encounter_set.clone()));
    let scans = ordered_scans(configs);
    let areas = distinct(configs.iter().map(|c| c.area_source.clone()));
    let draws = distinct(configs.iter().map(|c| c.draw().to_string()));
    // Figures 2–5 (numbered per variant), one per (area source, acquisition draw, set, scan).
    let mut duplicated = false;
    let variants: Vec<(&String, &String)> = areas.iter().flat_map(|a| draws.iter().map(move |d| (a, d))).collect();
    for (area, draw) in variants {
        let mut fig_no = 2;
        for set in &sets {
            for scan in &scans {
                let rows: Vec<&ConfigurationRow> = configs
                    .iter()
                    .filter(|c| {
                        &c.encounter_set == set
                            && c.scan.name() == scan.as_str()
                            && &c.area_source == area
                            && c.draw().name() == draw.as_str()
                    })
                    .collect();
                if rows.is_empty() {
                    continue;
                }
                let grid = Grid::of(&rows);
                duplicated |= rows.len() > grid.len();
                let (u, uci) = ci_of(
                    grid.values(&rows, |c| c.rr_unresolved),
                    grid.values(&rows, |c| c.unresolved_ci_lo),
                    grid.values(&rows, |c| c.unresolved_ci_hi),
                );
                let (i, ici) = ci_of(
                    grid.values(&rows, |c| c.rr_induced),
                    grid.values(&rows, |c| c.induced_ci_lo),
                    grid.values(&rows, |c| c.induced_ci_hi),
                );
                let (t, tci) = ci_of(
                    grid.values(&rows, |c| c.rr),
                    grid.values(&rows, |c| c.rr_ci_lo),
                    grid.values(&rows, |c| c.rr_ci_hi),
                );
                let area_part = if areas.len() > 1 { format!(", {area} area tables") } else { String::new() };
                let draw_part = if draws.len() > 1 { format!(", {draw} draw") } else { String::new() };
                let title = format!("Risk ratio: {set} encounters, {scan} scan{area_part}{draw_part}");
                let chart = BarChart {
                    title: title.clone(),
                    categories: grid.categories(),
                    groups: grid.groups(),
                    x_label: X_GRID_LABEL.into(),
                    y_label: "risk ratio".into(),
                    series: vec![
                        BarSeries { name: "unresolved".into(), values: u, ci: uci },
                        BarSeries { name: "induced".into(), values: i, ci: ici },
                        BarSeries { name: "total RR".into(), values: t, ci: tci },
                    ],
                };
                let area_id = if areas.len() > 1 { format!("-{}", slug(area)) } else { String::new() };
                let draw_id = if draws.len() > 1 { format!("-{}", slug(draw)) } else { String::new() };
                let id = format!("fig{fig_no}-rr-{}-{}{area_id}{draw_id}", slug(set), slug(scan));
                let caption = format!(
                    "Unresolved, induced and total risk ratio (RR = P(NMAC | see and avoid) / P(NMAC | nominal)) \
                     per (R, β) for the {set} set with {scan} scan; whiskers: 95 % bootstrap CI."
                );
                w.write(id, title, caption, Figure::single(Chart::Bars(chart), BAR_SIZE))?;
                fig_no += 1;
            }
        }
    }
    if duplicated {
        w.set.notes.push(
            "some (set, scan, R, β) cells hold several configurations (other axes vary): the bar figures show \
             the first of each; the table lists all."
                .into(),
        );
    }
    // Figures 6, 7 and the per-set figures use the first area source and the default draw.
    let area0 = areas.first().cloned().unwrap_or_default();
    let default_draw = ConfigurationRow::default().draw().to_string();
    let draw0 = if draws.contains(&default_draw) { default_draw } else { draws[0].clone() };
    let base: Vec<&ConfigurationRow> =
        configs.iter().filter(|c| c.area_source == area0 && c.draw().name() == draw0).collect();
    figure_6(&mut w, results, &base, &sets, &scans)?;
    figure_7(&mut w, results, &base, &sets, &scans)?;
    let pref_scan = if scans.iter().any(|s| s == "weighted") { "weighted".to_string() } else { scans[0].clone() };
    for set in &sets {
        let rows: Vec<&ConfigurationRow> =
            base.iter().copied().filter(|c| &c.encounter_set == set && c.scan.name() == pref_scan).collect();
        acquisition_figure(&mut w, results, set, &pref_scan, &rows)?;
        scatter_figure(&mut w, results, set, &pref_scan, &rows)?;
    }
    Ok(w.set)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_and_numbers() {
        assert_eq!(slug("Fixed Wing (MIT LL)"), "fixed-wing-mit-ll");
        assert_eq!(num(4250.0), "4250");
        assert_eq!(num(2.5), "2.5");
    }
}
