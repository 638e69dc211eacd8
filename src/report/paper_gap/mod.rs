//! The report section "Against the paper" and the findings box that opens the report: how far
//! the results are from the risk ratios of Underhill, Maki, Gill and Weinert
//! (arXiv:2307.05502: RR in [0.004, 0.24] at R ≥ 3 nmi), and which factor explains the gap.
//! Computed from a results directory only (`configurations.csv` for the point values, the NMAC
//! columns of `encounters/<id>.csv` for the intervals).
//!
//! - [`levels`]: the parameter table, the scan readings, the airframe roles of the sets;
//! - [`comparisons`]: the factor switches present (acquisition draw, area source, weighted vs
//!   uniform dwell per scan reading, encounter pairing) and the Fig. 7 comparison, as matched
//!   pairs of configurations; the absent factors;
//! - [`replicates`]: one shared resample per encounter set → replicated RR per configuration;
//! - [`effects`]: Δ per cell with a paired (same set) or independent (two sets) interval, the
//!   mean Δ at R ≥ 3 nmi with the interval of the mean;
//! - [`combos`]: every combination of levels, its RR range at R ≥ 3 nmi against the paper's,
//!   and the paper's four qualitative findings under it;
//! - [`tables`]: the section as text tables; [`render`] / [`markdown`]: HTML and Markdown;
//!   [`files`]: the CSV files under `figures/`.
//!
//! [`analyse`] runs them all into a [`PaperGap`]. Every number of the section is shown with the
//! area source and scan (reading) it comes from.

mod analysis;
pub mod combos;
pub mod comparisons;
pub mod effects;
pub mod files;
pub mod levels;
pub mod markdown;
pub mod render;
pub mod replicates;
pub mod tables;

pub use analysis::{FindingsBox, PaperGap, analyse};

/// The paper's risk-ratio range at R ≥ [`PAPER_MIN_R_NMI`] (Underhill et al., arXiv:2307.05502).
pub const PAPER_RR: (f64, f64) = (0.004, 0.24);
/// The visual range from which the paper's range applies, nmi.
pub const PAPER_MIN_R_NMI: f64 = 3.0;
/// The command that measures the factors.
pub const PAPER_GAP_SWEEP: &str = "seebeseen sweep configs/paper-gap.toml --out DIR";
/// The factors beyond the scan that [`PAPER_GAP_SWEEP`] adds to the study's grid.
pub const MODEL_FACTORS: [&str; 3] = ["acquisition_draw", "area_source", "pairing"];
/// Citation of the paper.
pub const PAPER: &str = "Underhill, Maki, Gill, Weinert, arXiv:2307.05502";

/// (min, max) of `xs`; `None` when there are none.
fn min_max(xs: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    xs.into_iter().fold(None, |acc, x| Some(acc.map_or((x, x), |(lo, hi): (f64, f64)| (lo.min(x), hi.max(x)))))
}
