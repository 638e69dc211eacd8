//! The section "Drone DAA requirement" as HTML (`report.html`) and Markdown (`summary.md`).

use std::fmt::Write as _;

use super::{DroneRequirement, Threshold};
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

fn threshold_rows(h: &mut String, ts: &[Threshold], at_unit: &str, unit: &str) {
    for t in ts {
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td>{} {at_unit}</td><td class=\"t\">{}</td>\
             <td>{}</td><td>{}</td></tr>",
            escape(&t.encounter_set),
            escape(&t.drone),
            num(t.at),
            criterion(t.criterion),
            value(t, t.by_point, unit),
            value(t, t.by_bounds, unit)
        );
    }
}

/// The HTML section, with the figure `fig` (its PNG bytes embedded).
pub fn html(h: &mut String, d: &DroneRequirement, fig: &FigureFile, png: &[u8]) {
    let _ = writeln!(h, "<h2 id=\"drone-requirement\">Drone DAA requirement</h2>\n<p>{}</p>", intro(d));
    let head = "<tr><th class=\"t\">set</th><th class=\"t\">drone</th><th>at</th><th class=\"t\">criterion</th>\
                <th>by point estimate</th><th>by 95 % bounds</th></tr>";
    let _ = writeln!(h, "<h3>Smallest sensor range</h3>\n<table id=\"drone-smallest-range\">\n{head}");
    threshold_rows(h, &d.smallest_range, "s delay", "nmi");
    let _ = writeln!(h, "</table>\n<h3>Largest response delay</h3>\n<table id=\"drone-largest-delay\">\n{head}");
    threshold_rows(h, &d.largest_delay, "nmi range", "s");
    h.push_str("</table>\n");
    let _ = writeln!(h, "{}", figure_html(&fig.id, &fig.title, &fig.caption, fig.size_px, png));
    let (q0, q1) = (d.constants.p_mac_given_nmac_drone[0], d.constants.p_mac_given_nmac_drone[1]);
    let _ = writeln!(
        h,
        "<table id=\"drone-requirement-table\">\n<tr><th class=\"t\">configuration</th><th class=\"t\">drone</th>\
         <th class=\"t\">crewed</th><th>sensor range (nmi)</th><th>delay (s)</th><th>RR</th><th>RR 95 % CI</th>\
         <th>unresolved (CI)</th><th>induced (CI)</th><th>P(MAC), {q0}</th><th>P(MAC), {q1}</th>\
         <th class=\"t\">baseline</th><th>baseline RR (CI)</th><th>baseline P(MAC)</th><th>(a) point / bounds</th>\
         <th>(b) point / bounds</th></tr>"
    );
    for r in &d.rows {
        let (base_id, base_rr, base_p) =
            r.baseline.as_ref().map_or(("–".to_string(), "–".into(), "–".into()), |b| {
                (
                    escape(&b.config_id),
                    format!("{} {}", ratio(b.rr.0), ci(b.rr.1, b.rr.2)),
                    format!("{} {}", prob(b.p_mac.0), ci(b.p_mac.1, b.p_mac.2)),
                )
            });
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{} {}</td><td>{} {}</td><td>{}</td><td>{}</td><td class=\"t\">{base_id}</td>\
             <td>{base_rr}</td><td>{base_p}</td><td>{} / {}</td><td>{} / {}</td></tr>",
            escape(&r.config_id),
            escape(&r.drone),
            escape(&r.crewed),
            num(r.sensor_range_nmi),
            num(r.daa_delay_s),
            ratio(r.rr.0),
            ci(r.rr.1, r.rr.2),
            ratio(r.unresolved.0),
            ci(r.unresolved.1, r.unresolved.2),
            ratio(r.induced.0),
            ci(r.induced.1, r.induced.2),
            prob(r.p_mac[0].0),
            prob(r.p_mac[1].0),
            yes_no(r.meets_astm[0]),
            yes_no(r.meets_astm[1]),
            yes_no(r.meets_sbs[0]),
            yes_no(r.meets_sbs[1]),
        );
    }
    h.push_str("</table>\n");
}

/// The Markdown section (figure linked by its path relative to the results directory).
pub fn markdown(s: &mut String, d: &DroneRequirement, fig: &FigureFile) {
    let intro = intro(d).replace("<code>", "`").replace("</code>", "`").replace("<sub>", "_").replace("</sub>", "");
    let _ = writeln!(s, "\n## Drone DAA requirement\n\n{intro}\n");
    for (title, ts, at_unit, unit) in [
        ("Smallest sensor range", &d.smallest_range, "s delay", "nmi"),
        ("Largest response delay", &d.largest_delay, "nmi range", "s"),
    ] {
        let _ = writeln!(s, "### {title}\n\n| set | drone | at | criterion | by point estimate | by 95 % bounds |");
        s.push_str("|---|---|---|---|---|---|\n");
        for t in ts {
            let _ = writeln!(
                s,
                "| {} | {} | {} {at_unit} | {} | {} | {} |",
                t.encounter_set,
                t.drone,
                num(t.at),
                criterion(t.criterion),
                value(t, t.by_point, unit),
                value(t, t.by_bounds, unit)
            );
        }
        s.push('\n');
    }
    let _ = writeln!(s, "![{}](figures/{}.png)\n", fig.title, fig.id);
    s.push_str(
        "| configuration | sensor range (nmi) | delay (s) | RR | RR 95 % CI | unresolved (CI) | induced (CI) | P(MAC) \
         | baseline RR | (a) | (b) |\n",
    );
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for r in &d.rows {
        let base =
            r.baseline.as_ref().map_or("–".to_string(), |b| format!("{} {}", ratio(b.rr.0), ci(b.rr.1, b.rr.2)));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} {} | {} {} | {} | {base} | {} / {} | {} / {} |",
            r.config_id,
            num(r.sensor_range_nmi),
            num(r.daa_delay_s),
            ratio(r.rr.0),
            ci(r.rr.1, r.rr.2),
            ratio(r.unresolved.0),
            ci(r.unresolved.1, r.unresolved.2),
            ratio(r.induced.0),
            ci(r.induced.1, r.induced.2),
            prob(r.p_mac[0].0),
            yes_no(r.meets_astm[0]),
            yes_no(r.meets_astm[1]),
            yes_no(r.meets_sbs[0]),
            yes_no(r.meets_sbs[1]),
        );
    }
    s.push('\n');
}
