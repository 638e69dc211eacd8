//! The section as text: the findings-box lines, the tables (factors, combinations, findings,
//! cells) and the provenance rows, shared by the HTML and Markdown writers so both say the same.
//! Text in backticks is code (the HTML writer turns it into `<code>`).

use super::super::figures::{distinct, num};
use super::super::markup::ratio;
use super::super::results::{ConfigurationRow, ResultsDir};
use super::combos::{Combination, Inside, Verdict, mean_text};
use super::effects::Effect;
use super::levels::scan_with_reading;
use super::replicates::RESAMPLES;
use super::{PAPER, PAPER_GAP_SWEEP, PAPER_MIN_R_NMI, PAPER_RR, PaperGap};

/// A table: HTML id, header, rows of text cells.
pub struct TextTable {
    /// HTML id (`paper-gap-factors`, …).
    pub id: &'static str,
    /// Column headers.
    pub header: Vec<String>,
    /// Rows.
    pub rows: Vec<Vec<String>>,
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// `a` or `a → b`.
fn arrow(a: &str, b: &str) -> String {
    if a == b { a.to_string() } else { format!("{a} → {b}") }
}

fn paper_range() -> String {
    format!("[{}, {}]", PAPER_RR.0, PAPER_RR.1)
}

/// The lines of the findings box: (label, sentence).
pub fn box_lines(gap: &PaperGap, results: &ResultsDir) -> Vec<(String, String)> {
    let f = &gap.findings;
    let (draw, area, scan) = &f.default_levels;
    let r = num(PAPER_MIN_R_NMI);
    let mut out = Vec::new();
    let no_none = if scan != super::levels::DEFAULT_SCAN { "; scan none is not in these results" } else { "" };
    let levels = format!(
        "{draw} draw, {area} area tables, scan {}{no_none}; sets {}",
        scan_with_reading(scan),
        if f.default_sets.is_empty() { "none".into() } else { f.default_sets.join(", ") }
    );
    let default = match f.default_range {
        Some((lo, hi, mean)) => format!(
            "RR at R ≥ {r} nmi from {} to {} (mean {}, {} configurations; {levels}).",
            ratio(lo),
            ratio(hi),
            ratio(mean),
            f.default_cells
        ),
        None => format!("no configuration with a defined RR at R ≥ {r} nmi ({levels})."),
    };
    out.push(("Our default model".into(), default));
    out.push(("The paper".into(), format!("RR in {} at R ≥ {r} nmi ({PAPER}).", paper_range())));
    if let Some((lo, hi, mean)) = f.default_range {
        let text = if lo > PAPER_RR.1 {
            format!(
                "our default's lowest RR at R ≥ {r} nmi is {:.3} above the paper's highest ({:.1}× it); its mean is \
                 {:.1}× the paper's highest.",
                lo - PAPER_RR.1,
                lo / PAPER_RR.1,
                mean / PAPER_RR.1
            )
        } else if hi < PAPER_RR.0 {
            format!("our default's highest RR at R ≥ {r} nmi is {:.4} below the paper's lowest.", PAPER_RR.0 - hi)
        } else {
            format!("the ranges overlap on [{}, {}].", ratio(lo.max(PAPER_RR.0)), ratio(hi.min(PAPER_RR.1)))
        };
        out.push(("Difference".into(), text));
    }
    let closest = match f.closest.map(|k| &gap.combinations[k]) {
        Some(c) => format!(
            "{}: RR at R ≥ {r} nmi from {} to {}, {} of {} configurations inside {} (combinations entirely \
             inside: {}).",
            combination_label(c),
            c.range_r3.map_or("–".into(), |x| ratio(x.0)),
            c.range_r3.map_or("–".into(), |x| ratio(x.1)),
            c.cells_r3.1,
            c.cells_r3.0,
            paper_range(),
            f.all_inside
        ),
        None => format!("no combination has a configuration at R ≥ {r} nmi."),
    };
    out.push(("Closest to the paper".into(), closest));
    let explains = match f.explains.map(|k| &gap.effects[k]) {
        Some(e) => {
            let m = e.mean_r3.as_ref().map_or(String::new(), |m| mean_text(m.value, m.ci));
            let n = e.mean_r3.map_or(0, |m| m.cells);
            let (lo, hi) = e.span_r3.unwrap_or((f64::NAN, f64::NAN));
            let alone = f.explains_in_default.map_or(String::new(), |(k, a, b)| {
                format!(
                    " Switched alone in our default model: mean RR from {} to {} over its {k} cells.",
                    ratio(a),
                    ratio(b)
                )
            });
            let of = if f.factors_missing { " (of the factors in these results)" } else { "" };
            format!(
                "{} {}{of}: mean ΔRR {m} over {n} cells at R ≥ {r} nmi (min {lo:+.4}, max {hi:+.4}; {}).{alone}",
                e.comparison.factor,
                arrow(&e.comparison.from, &e.comparison.to),
                bootstrap_word(e)
            )
        }
        None => "no factor switch in these results lowers RR.".into(),
    };
    out.push(("Explains most of the gap".into(), explains));
    if f.factors_missing {
        let names: Vec<&str> = gap.absent.iter().map(|a| a.factor.as_str()).collect();
        out.push((
            "Not measured here".into(),
            format!("{}. `{PAPER_GAP_SWEEP}` measures the factors.", names.join(", ")),
        ));
    }
    if results.manifest.any_synthetic() {
        out.push(("Encounters".into(), "synthetic (built-in generator): the numbers show the method.".into()));
    }
    out
}

fn bootstrap_word(e: &Effect) -> &'static str {
    if e.comparison.paired { "paired bootstrap" } else { "independent bootstrap" }
}

/// `set, area tables, draw, scan (reading), others`.
pub fn combination_label(c: &Combination) -> String {
    let other = if c.other.is_empty() { String::new() } else { format!(", {}", c.other) };
    format!("{}, {} area tables, {} draw, scan {}{other}", c.set, c.area, c.draw, scan_with_reading(&c.scan))
}

/// Distinct values of `f` over the configurations of an effect's cells at R ≥ 3 nmi, as
/// `a → b` for the switched parameter, else joined with commas.
fn levels_of(e: &Effect, rows: &[ConfigurationRow], f: fn(&ConfigurationRow) -> String) -> String {
    let cells = e.cells.iter().filter(|c| rows[c.from].visual_range_nmi >= PAPER_MIN_R_NMI);
    let (from, to): (Vec<String>, Vec<String>) = cells.map(|c| (f(&rows[c.from]), f(&rows[c.to]))).unzip();
    let (from, to) = (distinct(from), distinct(to));
    if from == to { from.join(", ") } else { format!("{} → {}", from.join(", "), to.join(", ")) }
}

/// Factor effects: one row per comparison.
pub fn factor_table(gap: &PaperGap, results: &ResultsDir) -> TextTable {
    let rows = &results.configurations;
    let header = strings(&[
        "factor",
        "from → to",
        "bootstrap",
        "area tables",
        "scan (reading)",
        "cells at R ≥ 3 nmi",
        "mean ΔRR [95 % CI]",
        "min ΔRR",
        "max ΔRR",
        "cells whose CI excludes 0",
    ]);
    let body = gap
        .effects
        .iter()
        .map(|e| {
            let c = &e.comparison;
            let (lo, hi) =
                e.span_r3.map_or(("–".into(), "–".into()), |(l, h)| (format!("{l:+.4}"), format!("{h:+.4}")));
            vec![
                c.factor.clone(),
                arrow(&c.from, &c.to),
                bootstrap_word(e).replace(" bootstrap", ""),
                levels_of(e, rows, |r| r.area_source.clone()),
                levels_of(e, rows, |r| scan_with_reading(r.scan.name())),
                e.mean_r3.map_or(0, |m| m.cells).to_string(),
                e.mean_r3.map_or("–".into(), |m| mean_text(m.value, m.ci)),
                lo,
                hi,
                e.excluding_zero_r3.to_string(),
            ]
        })
        .collect();
    TextTable { id: "paper-gap-factors", header, rows: body }
}

fn combo_cells(c: &Combination) -> Vec<String> {
    vec![
        format!("{} ({})", c.set, c.airframes),
        c.area.clone(),
        c.draw.clone(),
        scan_with_reading(&c.scan),
        c.other.clone(),
    ]
}

const COMBO_HEADER: [&str; 5] = ["set (airframes)", "area tables", "draw", "scan (reading)", "other"];

/// `all (8 of 8)`.
pub fn inside_text(c: &Combination) -> String {
    let (n, k) = c.cells_r3;
    match c.inside() {
        Inside::All => format!("all ({k} of {n})"),
        Inside::Some => format!("some ({k} of {n})"),
        Inside::None => format!("none (0 of {n})"),
        Inside::NotTestable => format!("not testable (no RR at R ≥ {} nmi)", num(PAPER_MIN_R_NMI)),
    }
}

/// Combinations: RR range at R ≥ 3 nmi and whether it lies inside the paper's.
pub fn combination_table(gap: &PaperGap) -> TextTable {
    let mut header = strings(&COMBO_HEADER);
    header.extend(strings(&["RR min (R ≥ 3 nmi)", "RR max (R ≥ 3 nmi)", "inside [0.004, 0.24]", "closest"]));
    let rows = gap
        .combinations
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let mut r = combo_cells(c);
            r.push(c.range_r3.map_or("–".into(), |x| ratio(x.0)));
            r.push(c.range_r3.map_or("–".into(), |x| ratio(x.1)));
            r.push(inside_text(c));
            r.push(if gap.findings.closest == Some(k) { "closest".into() } else { String::new() });
            r
        })
        .collect();
    TextTable { id: "paper-gap-combinations", header, rows }
}

/// `label: holds: detail; …`.
pub fn verdicts_text(v: &[Verdict]) -> String {
    let one = |x: &Verdict| {
        let l = x.label.as_ref().map_or(String::new(), |l| format!("{l}: "));
        format!("{l}{}: {}", x.status.word(), x.detail)
    };
    v.iter().map(one).collect::<Vec<_>>().join("; ")
}

/// The paper's findings under each combination.
pub const FINDINGS: [&str; 4] = [
    "RR falls with R",
    "β matters more at small R",
    "weighted dwell raises RR (Fig. 6)",
    "rotorcraft below fixed-wing (Fig. 7)",
];

/// Findings: one row per combination, one column per finding.
pub fn findings_table(gap: &PaperGap) -> TextTable {
    let mut header = strings(&COMBO_HEADER);
    header.extend(strings(&FINDINGS));
    let rows = gap
        .combinations
        .iter()
        .map(|c| {
            let mut r = combo_cells(c);
            r.extend(c.findings.iter().map(|v| verdicts_text(v)));
            r
        })
        .collect();
    TextTable { id: "paper-gap-findings", header, rows }
}

/// Every cell of every comparison.
pub fn cell_table(gap: &PaperGap, results: &ResultsDir) -> TextTable {
    let rows = &results.configurations;
    let header = strings(&[
        "factor",
        "from → to",
        "set",
        "area tables",
        "scan (reading)",
        "draw",
        "R (nmi)",
        "β (sr⁻¹ s⁻¹)",
        "RR from",
        "RR to",
        "ΔRR [95 % CI]",
        "configurations",
    ]);
    let mut body = Vec::new();
    for e in &gap.effects {
        for c in &e.cells {
            let (a, b) = (&rows[c.from], &rows[c.to]);
            let delta = match c.ci {
                Some((lo, hi)) if c.delta.is_finite() => format!("{:+.4} [{lo:+.4}, {hi:+.4}]", c.delta),
                _ if c.delta.is_finite() => format!("{:+.4}", c.delta),
                _ => "–".into(),
            };
            body.push(vec![
                e.comparison.factor.clone(),
                arrow(&e.comparison.from, &e.comparison.to),
                arrow(&a.encounter_set, &b.encounter_set),
                arrow(&a.area_source, &b.area_source),
                arrow(&scan_with_reading(a.scan.name()), &scan_with_reading(b.scan.name())),
                arrow(a.draw().name(), b.draw().name()),
                num(a.visual_range_nmi),
                num(a.beta_per_sr_s),
                ratio(a.rr),
                ratio(b.rr),
                delta,
                arrow(&a.config_id, &b.config_id),
            ]);
        }
    }
    TextTable { id: "paper-gap-cells", header, rows: body }
}

/// Provenance rows of the section: inputs, area sources, scan readings, the paper.
pub fn provenance(gap: &PaperGap, results: &ResultsDir) -> Vec<(String, String)> {
    let configs = &results.configurations;
    let areas = distinct(configs.iter().map(|c| c.area_source.clone()));
    let labels: Vec<String> = areas
        .iter()
        .map(|a| {
            let label = results
                .manifest
                .area_sources
                .iter()
                .find(|s| &s.name == a)
                .map_or("(not in the manifest)", |s| s.label.as_str());
            format!("{a}: {label}")
        })
        .collect();
    let scans: Vec<String> = distinct(configs.iter().map(|c| scan_with_reading(c.scan.name())));
    vec![
        (
            "against the paper: inputs".into(),
            format!(
                "point values: the rr column of configurations.csv ({} configurations); intervals: the NMAC columns \
                 of encounters/<id>.csv ({} files read), {RESAMPLES} resamples per encounter set shared by its \
                 configurations, seed from the manifest seed and the set name",
                configs.len(),
                gap.files_read
            ),
        ),
        ("against the paper: area sources".into(), labels.join("; ")),
        ("against the paper: scan readings".into(), scans.join("; ")),
        (
            "against the paper: reference".into(),
            format!("{PAPER}: RR in {} at R ≥ {} nmi", paper_range(), num(PAPER_MIN_R_NMI)),
        ),
    ]
}
