//! The section "Drone DAA requirement" as HTML (`report.html`) and Markdown (`summary.md`).

use std::fmt::Write as _;

use super::{DroneRequirement, DroneRow, Threshold};
use crate::report::figures::{FigureFile, num};
use crate::report::markup::{ci, escape, figure_html, prob, ratio};

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

/// A threshold of `t` as shown: "not met" when no value run meets it; at the grid's end a
/// bound (`≤ 0.5 nmi`, `≥ 15 s`), and a zero range as "no DAA surveillance".
fn value(t: &Threshold, v: Option<f64>, unit: &str) -> String {
    let range = unit == "nmi";
    match v {
        None => "not met in the grid".into(),
        Some(v) if range && v == 0.0 => "0 nmi (no DAA surveillance)".into(),
        Some(v) if v == t.grid_edge => format!("{} {} {unit} (grid end)", if range { "≤" } else { "≥" }, num(v)),
        Some(v) => format!("{} {unit}", num(v)),
    }
}

fn criterion(c: &str) -> &'static str {
    if c == "astm" { "RR ≤ limit" } else { "P(MAC) ≤ see and be seen" }
}

/// The paragraph stating the constants and the rules.
fn intro(d: &DroneRequirement) -> String {
    let c = &d.constants;
    format!(
        "Drone configurations (an aircraft with the <code>daa</code> role) against their see-and-be-seen \
         baseline: the crewed–crewed configuration with the same intruder airframe, R, β and scan. \
         (a) ASTM F3442: RR ≤ {rr}. (b) See-and-be-seen equivalence: RR × P(MAC|NMAC)<sub>drone</sub> ≤ \
         RR<sub>sbs</sub> × {pc}, with P(MAC|NMAC)<sub>drone</sub> = {p0} (the larger of {p0} and {p1}). Each is judged by \
         the point estimates and by the 95 % bounds (drone upper bound against baseline lower bound); \
         the thresholds are the smallest sensor range and the largest delay run that pass (at the \
         grid's end only a bound: the requirement may lie beyond it).",
        rr = c.rr_limit,
        pc = c.p_mac_given_nmac_crewed,
        p0 = c.p_mac_given_nmac_drone[0].max(c.p_mac_given_nmac_drone[1]),
        p1 = c.p_mac_given_nmac_drone[0].min(c.p_mac_given_nmac_drone[1]),
    )
}

/// The two requirement tables: (title, element id, thresholds, unit of the held value, unit of
/// the threshold).
fn threshold_tables(
    d: &DroneRequirement,
) -> [(&'static str, &'static str, &[Threshold], &'static str, &'static str); 2] {
    [
        ("Smallest sensor range", "drone-smallest-range", &d.smallest_range, "s delay", "nmi"),
        ("Largest response delay", "drone-largest-delay", &d.largest_delay, "nmi range", "s"),
    ]
}

/// Header of a requirement table; its cells are [`threshold_cells`].
const THRESHOLD_HEAD: [&str; 6] = ["set", "drone", "at", "criterion", "by point estimate", "by 95 % bounds"];
/// Left-aligned (text) columns of a requirement table.
const THRESHOLD_TEXT: [bool; 6] = [true, true, false, true, false, false];

fn threshold_cells(t: &Threshold, at_unit: &str, unit: &str) -> Vec<String> {
    vec![
        t.encounter_set.clone(),
        t.drone.clone(),
        format!("{} {at_unit}", num(t.at)),
        criterion(t.criterion).into(),
        value(t, t.by_point, unit),
        value(t, t.by_bounds, unit),
    ]
}

/// Header of the per-configuration table (the drone scalars name the P(MAC) columns); its
/// cells are [`configuration_cells`].
fn configuration_head(d: &DroneRequirement) -> Vec<String> {
    let [q0, q1] = d.constants.p_mac_given_nmac_drone;
    [
        "configuration",
        "drone",
        "crewed",
        "sensor range (nmi)",
        "delay (s)",
        "RR",
        "RR 95 % CI",
        "unresolved (CI)",
        "induced (CI)",
        &format!("P(MAC), {q0}"),
        &format!("P(MAC), {q1}"),
        "baseline",
        "baseline RR (CI)",
        "baseline P(MAC)",
        "(a) point / bounds",
        "(b) point / bounds",
    ]
    .map(String::from)
    .to_vec()
}

/// Left-aligned (text) columns of the per-configuration table.
const CONFIGURATION_TEXT: [bool; 16] =
    [true, true, true, false, false, false, false, false, false, false, false, true, false, false, false, false];

fn configuration_cells(r: &DroneRow) -> Vec<String> {
    let (base_id, base_rr, base_p) = r.baseline.as_ref().map_or(("–".into(), "–".into(), "–".into()), |b| {
        (
            b.config_id.clone(),
            format!("{} {}", ratio(b.rr.0), ci(b.rr.1, b.rr.2)),
            format!("{} {}", prob(b.p_mac.0), ci(b.p_mac.1, b.p_mac.2)),
        )
    });
    let with_ci = |v: (f64, f64, f64)| format!("{} {}", ratio(v.0), ci(v.1, v.2));
    let both = |m: [bool; 2]| format!("{} / {}", yes_no(m[0]), yes_no(m[1]));
    vec![
        r.config_id.clone(),
        r.drone.clone(),
        r.crewed.clone(),
        num(r.sensor_range_nmi),
        num(r.daa_delay_s),
        ratio(r.rr.0),
        ci(r.rr.1, r.rr.2),
        with_ci(r.unresolved),
        with_ci(r.induced),
        prob(r.p_mac[0].0),
        prob(r.p_mac[1].0),
        base_id,
        base_rr,
        base_p,
        both(r.meets_astm),
        both(r.meets_sbs),
    ]
}

/// An HTML table row: `th` or `td` cells, escaped, text columns left-aligned.
fn html_row(h: &mut String, cell: &str, cells: &[String], text: &[bool]) {
    h.push_str("<tr>");
    for (c, &t) in cells.iter().zip(text) {
        let class = if t { " class=\"t\"" } else { "" };
        let _ = write!(h, "<{cell}{class}>{}</{cell}>", escape(c));
    }
    h.push_str("</tr>\n");
}

/// A Markdown table row.
fn md_row(s: &mut String, cells: &[String]) {
    let _ = writeln!(s, "| {} |", cells.join(" | "));
}

/// A Markdown header and its rule.
fn md_head(s: &mut String, cells: &[String]) {
    md_row(s, cells);
    let _ = writeln!(s, "|{}", "---|".repeat(cells.len()));
}

/// The HTML section, with the figure `fig` (its PNG bytes embedded).
pub fn html(h: &mut String, d: &DroneRequirement, fig: &FigureFile, png: &[u8]) {
    let _ = writeln!(h, "<h2 id=\"drone-requirement\">Drone DAA requirement</h2>\n<p>{}</p>", intro(d));
    let head = THRESHOLD_HEAD.map(String::from);
    for (title, id, ts, at_unit, unit) in threshold_tables(d) {
        let _ = writeln!(h, "<h3>{title}</h3>\n<table id=\"{id}\">");
        html_row(h, "th", &head, &THRESHOLD_TEXT);
        for t in ts {
            html_row(h, "td", &threshold_cells(t, at_unit, unit), &THRESHOLD_TEXT);
        }
        h.push_str("</table>\n");
    }
    let _ = writeln!(h, "{}", figure_html(&fig.id, &fig.title, &fig.caption, fig.size_px, png));
    h.push_str("<table id=\"drone-requirement-table\">\n");
    html_row(h, "th", &configuration_head(d), &CONFIGURATION_TEXT);
    for r in &d.rows {
        html_row(h, "td", &configuration_cells(r), &CONFIGURATION_TEXT);
    }
    h.push_str("</table>\n");
}

/// The Markdown section (figure linked by its path relative to the results directory), with
/// the tables of the HTML section.
pub fn markdown(s: &mut String, d: &DroneRequirement, fig: &FigureFile) {
    let intro = intro(d).replace("<code>", "`").replace("</code>", "`").replace("<sub>", "_").replace("</sub>", "");
    let _ = writeln!(s, "\n## Drone DAA requirement\n\n{intro}\n");
    for (title, _, ts, at_unit, unit) in threshold_tables(d) {
        let _ = writeln!(s, "### {title}\n");
        md_head(s, &THRESHOLD_HEAD.map(String::from));
        for t in ts {
            md_row(s, &threshold_cells(t, at_unit, unit));
        }
        s.push('\n');
    }
    let _ = writeln!(s, "![{}](figures/{}.png)\n", fig.title, fig.id);
    md_head(s, &configuration_head(d));
    for r in &d.rows {
        md_row(s, &configuration_cells(r));
    }
    s.push('\n');
}
