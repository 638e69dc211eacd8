//! Figures and the self-contained study report (docs/report.md), from a results directory written
//! by the study runner (docs/study.md, "Results directory").
//!
//! - [`plot`]: chart helpers (grouped bars with CI whiskers, lines, scatter), one style, PNG and
//!   SVG from the same drawing code, the embedded DejaVu Sans font (no system fonts).
//! - [`results`]: reader of `manifest.json`, `configurations.csv`, `encounters/<id>.csv`,
//!   `failures.csv` with located errors (file, line, column).
//! - [`figures`]: the study's Figures 2–7, P(acquisition) vs time to CPA, HMD/VMD scatter.
//! - [`safety_case`]: P(MAC) = RR × P(MAC | NMAC) and the ASTM F3442 comparison at R = 3 nmi.
//! - [`paper_gap`]: the findings box and the section "Against the paper" (the factors behind the
//!   gap to the paper's RR range, with paired bootstrap intervals; combinations; findings).
//! - [`html`] / [`summary`]: `report.html` (self-contained) and `summary.md`.
//! - [`trace_plot`]: plan view and altitude of one encounter from `trace.csv` (docs/simulation.md,
//!   "CLI: `seebeseen trace`").
//!
//! [`write_report`] does all of it: `DIR/report.html`, `DIR/summary.md`, `DIR/figures/*.png|svg`,
//! every file written atomically.

use std::path::{Path, PathBuf};

pub mod drone_requirement;
pub mod figures;
pub mod html;
pub mod markup;
pub mod paper_gap;
pub mod plot;
pub mod results;
pub mod safety_case;
pub mod summary;
mod text;
pub mod trace_plot;

pub use figures::{FigureFile, FigureSet, ValueRow, ValueTable};
pub use plot::PlotError;
pub use results::{ResultsDir, ResultsError};
pub use safety_case::{SafetyCaseSummary, SafetyConstants, safety_case};

/// Errors of [`write_report`].
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The results directory is incomplete or malformed.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// Drawing or writing a figure failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Writing the report files failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// File.
        path: PathBuf,
        /// Cause (in the message, not the `source()`).
        error: std::io::Error,
    },
}

/// The files written by [`write_report`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReportFiles {
    /// `DIR/report.html`.
    pub html: PathBuf,
    /// `DIR/summary.md`.
    pub summary: PathBuf,
    /// The figures (`DIR/figures/`).
    pub figures: Vec<FigureFile>,
    /// Figures skipped and why.
    pub notes: Vec<String>,
}

/// Reads the results directory `dir` and writes `report.html`, `summary.md` and `figures/`
/// into it (atomically, file by file).
pub fn write_report(dir: &Path) -> Result<ReportFiles, ReportError> {
    let all = ResultsDir::read(dir)?;
    // The study's sections are about crewed–crewed see and be seen; drone configurations have
    // their own section.
    let results = ResultsDir {
        configurations: all.configurations.iter().filter(|c| !c.has_daa()).cloned().collect(),
        ..all.clone()
    };
    let figures = figures::write_figures(&results, &dir.join("figures"))?;
    let mut pngs = Vec::with_capacity(figures.figures.len());
    for f in &figures.figures {
        pngs.push(std::fs::read(&f.png).map_err(|error| ReportError::Io { path: f.png.clone(), error })?);
    }
    let safety = safety_case(&results.configurations, SafetyConstants::default());
    let gap = paper_gap::analyse(&results);
    paper_gap::files::write(&gap, &results, &dir.join("figures"))?;
    let constants = all
        .experiment_toml
        .as_deref()
        .and_then(|t| crate::study::experiment::Experiment::parse(t, &dir.join("experiment.toml")).ok())
        .map(|e| e.requirement())
        .unwrap_or_default();
    let drone = match drone_requirement::analyse(&all.configurations, constants) {
        Some(d) => {
            let (fig, png) = drone_requirement::write_figure(&d, &dir.join("figures"))?;
            Some((d, fig, png))
        }
        None => None,
    };
    let drone = drone.as_ref().map(|(d, f, p)| (d, f, p.as_slice()));
    let html_path = dir.join("report.html");
    let page = html::render(&all, &figures, &pngs, &safety, &gap, drone);
    crate::io::atomic_write(&html_path, page.as_bytes())
        .map_err(|error| ReportError::Io { path: html_path.clone(), error })?;
    let summary_path = dir.join("summary.md");
    let md = summary::render(&all, &figures, &safety, &gap, drone.map(|(d, f, _)| (d, f)));
    crate::io::atomic_write(&summary_path, md.as_bytes())
        .map_err(|error| ReportError::Io { path: summary_path.clone(), error })?;
    Ok(ReportFiles { html: html_path, summary: summary_path, figures: figures.figures, notes: figures.notes })
}
