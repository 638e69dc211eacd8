//! `report.html`: one self-contained file (figures inline as base64 PNG, CSS inline, no external
//! requests) with the provenance, the safety-case numbers, every figure, the per-configuration
//! table, the failures and the experiment as run. A small inline script marks
//! `<html data-images-ok="yes" data-images="k/n">` once every figure has decoded, which the
//! headless-Chromium check (`scripts/check-report.sh`) reads from the dumped DOM.

use std::fmt::Write as _;

use super::drone_requirement::DroneRequirement;
use super::figures::{FigureFile, FigureSet, ValueTable, num};
use super::markup::{ci, escape, figure_html, prob, ratio};
use super::paper_gap::{self, PaperGap};
use super::results::ResultsDir;
use super::safety_case::SafetyCaseSummary;

const STYLE: &str = "body{font-family:'DejaVu Sans',Verdana,sans-serif;max-width:1560px;margin:1.5em auto;\
padding:0 1em;color:#222}h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}\
table{border-collapse:collapse;font-size:.85em;margin:.6em 0}th,td{border:1px solid #ccc;padding:.25em .5em;\
text-align:right}th{background:#f2f2f2}td.t,th.t{text-align:left}figure{margin:1.2em 0}img{max-width:100%;height:auto;\
border:1px solid #eee}figcaption{font-size:.9em;color:#444;max-width:1100px}.banner{background:#fff3cd;\
border:1px solid #e0c36a;padding:.6em 1em;font-weight:bold}.ok{color:#067d3c}.no{color:#b00020}\
pre{background:#f7f7f7;padding:.8em;overflow-x:auto;font-size:.85em}";

const SCRIPT: &str = "window.addEventListener('load',function(){var im=document.images,k=0;\
for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)k++;}\
var d=document.documentElement;d.setAttribute('data-images',k+'/'+im.length);\
d.setAttribute('data-images-ok',(k===im.length&&k>0)?'yes':'no');});";

fn yes_no(b: bool) -> &'static str {
    if b { "<span class=\"ok\">yes</span>" } else { "<span class=\"no\">no</span>" }
}

/// The numbers of a difference figure: R, β, then per series "value [lo, hi]".
fn value_table(h: &mut String, id: &str, v: &ValueTable) {
    let _ = write!(
        h,
        "<details><summary>Numbers of this figure (also <a href=\"figures/{}.csv\">CSV</a>)</summary>\n\
         <table class=\"values\" data-values=\"{}\"><tr><th>R (nmi)</th><th>β (sr⁻¹ s⁻¹)</th>",
        escape(id),
        escape(id)
    );
    for s in &v.series {
        let _ = write!(h, "<th>{} [95 % CI]</th>", escape(s));
    }
    h.push_str("</tr>\n");
    for r in &v.rows {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td>", num(r.visual_range_nmi), num(r.beta_per_sr_s));
        for (x, ci) in &r.cells {
            let cell = match (x.is_finite(), ci) {
                (false, _) => "–".to_string(),
                (true, Some((lo, hi))) => format!("{x:.4} [{lo:.4}, {hi:.4}]"),
                (true, None) => format!("{x:.4}"),
            };
            let _ = write!(h, "<td>{cell}</td>");
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table></details>\n");
}

/// Renders the report page. `pngs` are the figure PNG bytes in `figures` order.
pub fn render(
    results: &ResultsDir,
    figures: &FigureSet,
    pngs: &[Vec<u8>],
    safety: &SafetyCaseSummary,
    gap: &PaperGap,
    drone: Option<(&DroneRequirement, &FigureFile, &[u8])>,
) -> String {
    let m = &results.manifest;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>seebeseen study report</title>\n\
         <style>{STYLE}{}</style>\n</head>\n<body>\n<h1>See and be seen: study report</h1>\n",
        paper_gap::render::STYLE
    );
    paper_gap::render::findings_box(&mut h, gap, results);
    if m.any_synthetic() {
        h.push_str(
            "<p class=\"banner\" id=\"synthetic-banner\">Synthetic encounters: at least one encounter set comes from \
             the built-in generator, not from the MIT LL encounter model files. Numbers show the method, not \
             study-grade results (rerun without <code>--synthetic</code>, or with <code>generator = \"mit-ll\"</code>).</p>\n",
        );
    }
    // Provenance.
    h.push_str("<h2 id=\"provenance\">Provenance</h2>\n<table id=\"provenance-table\">\n");
    let mut kv = |k: &str, v: String| {
        let _ = writeln!(h, "<tr><th class=\"t\">{}</th><td class=\"t\">{}</td></tr>", escape(k), escape(&v));
    };
    kv("tool", format!("{} {}", m.tool, m.version));
    kv("experiment SHA-256", m.experiment_sha256.clone());
    kv("seed", m.seed.clone());
    kv("configurations", results.configurations.len().to_string());
    kv("nominal runs", m.nominal_runs.map_or("–".into(), |n| n.to_string()));
    kv("failed runs", m.failures.unwrap_or(results.failures.len() as u64).to_string());
    for a in &m.area_sources {
        kv("area tables", format!("{}: {}", a.name, a.label));
    }
    for (k, v) in paper_gap::tables::provenance(gap, results) {
        kv(&k, v);
    }
    h.push_str("</table>\n<table id=\"encounter-sets\">\n<tr><th class=\"t\">encounter set</th><th class=\"t\">source</th>\
                <th>encounters</th><th class=\"t\">model files (SHA-256)</th><th class=\"t\">config SHA-256</th></tr>\n");
    for s in &m.encounter_sets {
        let files = if s.model_files.is_empty() {
            "built-in generator".to_string()
        } else {
            s.model_files.iter().map(|(p, d)| format!("{} ({})", escape(p), escape(d))).collect::<Vec<_>>().join("<br>")
        };
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td>{}</td><td class=\"t\">{files}</td>\
             <td class=\"t\">{}</td></tr>",
            escape(&s.name),
            escape(&s.source),
            s.count,
            escape(&s.config_sha256)
        );
    }
    h.push_str("</table>\n");
    if let Some(t) = &results.timing_json {
        let _ = writeln!(h, "<p>Timing (<code>timing.json</code>, not deterministic):</p><pre>{}</pre>", escape(t));
    }
    safety_section(&mut h, safety);
    if let Some((d, fig, png)) = drone {
        super::drone_requirement::html(&mut h, d, fig, png);
    }
    paper_gap::render::section(&mut h, gap, results);
    // Figures.
    h.push_str("<h2 id=\"figures\">Figures</h2>\n");
    for (f, png) in figures.figures.iter().zip(pngs) {
        let _ = writeln!(h, "{}", figure_html(&f.id, &f.title, &f.caption, f.size_px, png));
        if let Some(v) = &f.values {
            value_table(&mut h, &f.id, v);
        }
    }
    if !figures.notes.is_empty() {
        h.push_str("<h3>Figures not drawn</h3>\n<ul id=\"figure-notes\">\n");
        for n in &figures.notes {
            let _ = writeln!(h, "<li>{}</li>", escape(n));
        }
        h.push_str("</ul>\n");
    }
    configurations_section(&mut h, results);
    failures_section(&mut h, results);
    if let Some(toml) = &results.experiment_toml {
        let _ = writeln!(h, "<h2 id=\"experiment\">Experiment as run</h2>\n<pre>{}</pre>", escape(toml));
    }
    let _ = write!(h, "<script>{SCRIPT}</script>\n</body>\n</html>\n");
    h
}

fn safety_section(h: &mut String, s: &SafetyCaseSummary) {
    let c = &s.constants;
    let _ = writeln!(
        h,
        "<h2 id=\"safety-case\">Safety case</h2>\n<p>Crewed–crewed: P(MAC | nominal NMAC) = RR × P(MAC | NMAC) = \
         RR × {p}. Drone–crewed (ASTM F3442): risk-ratio requirement {rr} × [{d0}, {d1}] = [{q0}, {q1}]. \
         Comparison at the VFR visibility minimum R = {r} nmi.</p>",
        p = c.p_mac_given_nmac,
        rr = c.max_risk_ratio,
        d0 = c.drone_factors[0],
        d1 = c.drone_factors[1],
        q0 = prob(s.drone_p_mac[0]),
        q1 = prob(s.drone_p_mac[1]),
        r = num(c.vfr_min_nmi)
    );
    if let Some((lo, hi)) = s.rr_span_at_or_above_vfr {
        let _ = writeln!(
            h,
            "<p id=\"rr-span\">Risk ratios at R ≥ {} nmi span [{}, {}] (the study reports [0.004, 0.24]).</p>",
            num(c.vfr_min_nmi),
            ratio(lo),
            ratio(hi)
        );
    }
    if let Some(n) = &s.note {
        let _ = writeln!(h, "<p>{}</p>", escape(n));
        return;
    }
    let _ = writeln!(
        h,
        "<table id=\"safety-table\">\n<tr><th class=\"t\">configuration</th><th class=\"t\">set</th><th class=\"t\">scan</th>\
         <th>β (sr⁻¹ s⁻¹)</th><th>RR</th><th>RR 95 % CI</th><th>RR CI hi ≤ {rr}</th><th>P(MAC | nominal NMAC)</th>\
         <th>P(MAC) 95 % CI</th><th>≤ {q0}</th><th>≤ {q1}</th></tr>",
        rr = c.max_risk_ratio,
        q0 = prob(s.drone_p_mac[0]),
        q1 = prob(s.drone_p_mac[1])
    );
    for r in &s.rows {
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>[{}, {}]</td><td>{}</td><td>{}</td></tr>",
            escape(&r.config_id),
            escape(&r.encounter_set),
            escape(&r.scan),
            num(r.beta_per_sr_s),
            ratio(r.rr.0),
            ci(r.rr.1, r.rr.2),
            yes_no(r.meets_rr_requirement),
            prob(r.p_mac.0),
            prob(r.p_mac.1),
            prob(r.p_mac.2),
            yes_no(r.within_drone_bound[0]),
            yes_no(r.within_drone_bound[1])
        );
    }
    h.push_str("</table>\n");
}

fn configurations_section(h: &mut String, results: &ResultsDir) {
    h.push_str(
        "<h2 id=\"configurations\">Risk ratios per configuration</h2>\n<table id=\"configurations-table\">\n<tr>\
         <th class=\"t\">configuration</th><th class=\"t\">set</th><th class=\"t\">area tables</th><th class=\"t\">scan (reading)</th>\
         <th class=\"t\">draw</th>\
         <th>R (nmi)</th><th>β (sr⁻¹ s⁻¹)</th><th>encounters</th><th>failed</th><th>nominal NMACs</th>\
         <th>mitigated NMACs</th><th>RR</th><th>RR 95 % CI</th><th>σ</th><th>unresolved</th><th>unresolved CI</th>\
         <th>induced</th><th>induced CI</th><th>LoWC ratio</th><th>P(acq) own</th><th>P(acq) intruder</th></tr>\n",
    );
    for c in &results.configurations {
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td>\
             <td class=\"t\">{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&c.config_id),
            escape(&c.encounter_set),
            escape(&c.area_source),
            escape(&paper_gap::levels::scan_with_reading(c.scan.name())),
            escape(c.draw().name()),
            num(c.visual_range_nmi),
            num(c.beta_per_sr_s),
            num(c.n_encounters),
            num(c.n_failed),
            num(c.n_nominal_nmac),
            num(c.n_mitigated_nmac),
            ratio(c.rr),
            ci(c.rr_ci_lo, c.rr_ci_hi),
            ratio(c.rr_sigma),
            ratio(c.rr_unresolved),
            ci(c.unresolved_ci_lo, c.unresolved_ci_hi),
            ratio(c.rr_induced),
            ci(c.induced_ci_lo, c.induced_ci_hi),
            ratio(c.lowc_ratio),
            ratio(c.p_acq_own),
            ratio(c.p_acq_int)
        );
    }
    h.push_str("</table>\n");
    let first = results.configurations.first();
    if let Some(c) = first {
        let _ = writeln!(
            h,
            "<p>Other axes of the first configuration: ownship {}, intruder {}, FOV {}, delay {} s, pilot {}, \
             see {}.</p>",
            escape(&c.ownship),
            escape(&c.intruder),
            escape(&c.fov.to_string()),
            num(c.delay_s),
            escape(c.pilot.name()),
            escape(c.see.name())
        );
    }
}

fn failures_section(h: &mut String, results: &ResultsDir) {
    const SHOWN: usize = 50;
    let n = results.failures.len();
    let _ = writeln!(h, "<h2 id=\"failures\">Failures</h2>\n<p id=\"failure-count\">{n} failed runs.</p>");
    if n == 0 {
        return;
    }
    h.push_str(
        "<table id=\"failures-table\">\n<tr><th class=\"t\">configuration</th><th class=\"t\">encounter</th>\
         <th class=\"t\">reason</th></tr>\n",
    );
    for f in results.failures.iter().take(SHOWN) {
        let _ = writeln!(
            h,
            "<tr><td class=\"t\">{}</td><td class=\"t\">{}</td><td class=\"t\">{}</td></tr>",
            escape(&f.config_id),
            escape(&f.encounter_id),
            escape(&f.reason)
        );
    }
    h.push_str("</table>\n");
    if n > SHOWN {
        let _ = writeln!(h, "<p>… and {} more in <code>failures.csv</code>.</p>", n - SHOWN);
    }
}
