//! HTML of the findings box (`<div id="findings-box">`, the first element of the page body) and
//! of the section `<h2 id="against-the-paper">`.

use std::fmt::Write as _;

use super::super::markup::escape;
use super::super::results::ResultsDir;
use super::tables::{self, TextTable};
use super::{PAPER_GAP_SWEEP, PaperGap};

/// CSS of the box.
pub const STYLE: &str = ".findings{background:#eef5fb;border:1px solid #7aa7cc;padding:.4em 1.2em;margin:1em 0}\
.findings h2{border:none;margin:.4em 0;font-size:1.25em}.findings li{margin:.25em 0}";

/// Escapes `s` and turns `code` spans into `<code>`.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (k, part) in escape(s).split('`').enumerate() {
        if k % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            out.push_str(part);
        }
    }
    out
}

fn table(h: &mut String, t: &TextTable) {
    let _ = write!(h, "<table id=\"{}\">\n<tr>", t.id);
    for c in &t.header {
        let _ = write!(h, "<th class=\"t\">{}</th>", escape(c));
    }
    h.push_str("</tr>\n");
    for r in &t.rows {
        h.push_str("<tr>");
        for c in r {
            let _ = write!(h, "<td class=\"t\">{}</td>", escape(c));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
}

/// The findings box.
pub fn findings_box(h: &mut String, gap: &PaperGap, results: &ResultsDir) {
    h.push_str("<div class=\"findings\" id=\"findings-box\">\n<h2>Findings: against the paper</h2>\n<ul>\n");
    for (label, text) in tables::box_lines(gap, results) {
        let _ = writeln!(h, "<li><b>{}:</b> {}</li>", escape(&label), inline(&text));
    }
    h.push_str("</ul>\n<p>Details: <a href=\"#against-the-paper\">Against the paper</a>.</p>\n</div>\n");
}

/// The section.
pub fn section(h: &mut String, gap: &PaperGap, results: &ResultsDir) {
    let _ = writeln!(
        h,
        "<h2 id=\"against-the-paper\">Against the paper</h2>\n<p>Each factor switches one parameter from the \
         model's default level to an alternative; ΔRR = RR(alternative) − RR(default) per cell (all other \
         parameters equal). Configurations of one encounter set fly the same encounters, so their intervals are \
         paired (one resample of the set's encounters for every configuration); the set comparisons resample the \
         two sets independently (as Figure 7). The mean over the cells at R ≥ 3 nmi has the interval of that \
         mean (every cell evaluated on the same resamples). Intervals: 95 % bias-corrected percentile bootstrap. \
         Numbers: <a href=\"figures/paper-gap-factors.csv\">factors</a>, \
         <a href=\"figures/paper-gap-effects.csv\">cells</a>, \
         <a href=\"figures/paper-gap-combinations.csv\">combinations</a> (CSV).</p>"
    );
    h.push_str("<h3>Effect of each factor on RR</h3>\n");
    if gap.effects.is_empty() {
        let _ = writeln!(
            h,
            "<p>No factor has two levels in these results; <code>{}</code> measures them.</p>",
            escape(PAPER_GAP_SWEEP)
        );
    } else {
        table(h, &tables::factor_table(gap, results));
    }
    if !gap.absent.is_empty() {
        h.push_str("<p>Absent from these results:</p>\n<ul id=\"paper-gap-absent\">\n");
        for a in &gap.absent {
            let _ = writeln!(h, "<li>{}</li>", escape(&a.to_string()));
        }
        h.push_str("</ul>\n");
    }
    h.push_str("<h3>Combinations against the paper's range</h3>\n");
    table(h, &tables::combination_table(gap));
    h.push_str(
        "<h3>The paper's findings under each combination</h3>\n<p>RR falls with R: RR(largest R) &lt; RR(smallest R) \
         at every β. β matters more at small R: RR(β min) − RR(β max) is larger at the smallest R than at the \
         largest. Weighted dwell raises RR: the mean over the combination's cells of RR(weighted) − RR(uniform) \
         of its scan reading is &gt; 0 (paired interval). Rotorcraft below fixed-wing: the mean of RR(this set) − \
         RR(fixed-wing set) is &lt; 0 (independent interval). The first two use point estimates.</p>\n",
    );
    table(h, &tables::findings_table(gap));
    let cells = tables::cell_table(gap, results);
    if !cells.rows.is_empty() {
        let _ = writeln!(h, "<details><summary>Every cell ({} rows)</summary>", cells.rows.len());
        table(h, &cells);
        h.push_str("</details>\n");
    }
    if !gap.notes.is_empty() {
        h.push_str("<ul id=\"paper-gap-notes\">\n");
        for n in &gap.notes {
            let _ = writeln!(h, "<li>{}</li>", escape(n));
        }
        h.push_str("</ul>\n");
    }
}
