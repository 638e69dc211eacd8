//! Markdown of the findings box (a block quote right under the title of `summary.md`) and of
//! the section `## Against the paper` (the per-cell table only as its CSV).

use std::fmt::Write as _;

use super::super::results::ResultsDir;
use super::PaperGap;
use super::tables::{self, TextTable};

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn table(s: &mut String, t: &TextTable) {
    let _ = writeln!(s, "| {} |", t.header.iter().map(|c| cell(c)).collect::<Vec<_>>().join(" | "));
    let _ = writeln!(s, "|{}", "---|".repeat(t.header.len()));
    for r in &t.rows {
        let _ = writeln!(s, "| {} |", r.iter().map(|c| cell(c)).collect::<Vec<_>>().join(" | "));
    }
    s.push('\n');
}

/// The findings box.
pub fn findings_box(s: &mut String, gap: &PaperGap, results: &ResultsDir) {
    s.push_str("> **Findings: against the paper**\n>\n");
    for (label, text) in tables::box_lines(gap, results) {
        let _ = writeln!(s, "> - **{label}:** {text}");
    }
    s.push('\n');
}

/// The section.
pub fn section(s: &mut String, gap: &PaperGap, results: &ResultsDir) {
    s.push_str(
        "## Against the paper\n\nΔRR = RR(alternative) − RR(default level) per cell, all other parameters equal; \
         paired bootstrap within a set, independent across sets; the mean over the cells at R ≥ 3 nmi with the \
         interval of that mean (95 %, bias-corrected percentile). Every cell: \
         [figures/paper-gap-effects.csv](figures/paper-gap-effects.csv); also \
         [factors](figures/paper-gap-factors.csv), [combinations](figures/paper-gap-combinations.csv).\n\n",
    );
    if !gap.effects.is_empty() {
        table(s, &tables::factor_table(gap, results));
    }
    for a in &gap.absent {
        let _ = writeln!(s, "- absent: {a}");
    }
    if !gap.absent.is_empty() {
        s.push('\n');
    }
    s.push_str("### Combinations against the paper's range\n\n");
    table(s, &tables::combination_table(gap));
    s.push_str("### The paper's findings under each combination\n\n");
    table(s, &tables::findings_table(gap));
    for n in &gap.notes {
        let _ = writeln!(s, "- note: {n}");
    }
}
