//! `summary.md`: the headline numbers in Markdown (provenance, safety case at the VFR minimum,
//! RR per configuration, the figure files, notes).

use std::fmt::Write as _;

use super::drone_requirement::DroneRequirement;
use super::figures::FigureFile;
use super::figures::{FigureSet, num};
use super::markup::{ci, prob, ratio};
use super::paper_gap::{self, PaperGap};
use super::results::ResultsDir;
use super::safety_case::SafetyCaseSummary;

/// Renders `summary.md`. Figure paths are relative to the results directory.
pub fn render(
    results: &ResultsDir,
    figures: &FigureSet,
    safety: &SafetyCaseSummary,
    gap: &PaperGap,
    drone: Option<(&DroneRequirement, &FigureFile)>,
) -> String {
    let m = &results.manifest;
    let mut s = String::from("# seebeseen study summary\n\n");
    paper_gap::markdown::findings_box(&mut s, gap, results);
    if m.any_synthetic() {
        s.push_str(
            "> **Synthetic encounters**: at least one encounter set comes from the built-in generator, not the \
             MIT LL model files; the numbers show the method, not study-grade results.\n\n",
        );
    }
    let _ = writeln!(s, "- tool: {} {}", m.tool, m.version);
    let _ = writeln!(s, "- experiment SHA-256: `{}`; seed {}", m.experiment_sha256, m.seed);
    for e in &m.encounter_sets {
        let _ = writeln!(s, "- encounter set `{}`: {} encounters, source {}", e.name, e.count, e.source);
    }
    for a in &m.area_sources {
        let _ = writeln!(s, "- area tables `{}`: {}", a.name, a.label);
    }
    for (k, v) in paper_gap::tables::provenance(gap, results) {
        let _ = writeln!(s, "- {k}: {v}");
    }
    let _ = writeln!(
        s,
        "- {} configurations, {} failed runs\n",
        results.configurations.len(),
        m.failures.unwrap_or(results.failures.len() as u64)
    );
    let c = &safety.constants;
    let _ = writeln!(
        s,
        "## Safety case\n\nP(MAC | nominal NMAC) = RR × {} (crewed–crewed). ASTM F3442 (drone–crewed): {} × [{}, {}] \
         = [{}, {}]. Comparison at R = {} nmi.\n",
        c.p_mac_given_nmac,
        c.max_risk_ratio,
        c.drone_factors[0],
        c.drone_factors[1],
        prob(safety.drone_p_mac[0]),
        prob(safety.drone_p_mac[1]),
        num(c.vfr_min_nmi)
    );
    if let Some((lo, hi)) = safety.rr_span_at_or_above_vfr {
        let _ = writeln!(s, "RR at R ≥ {} nmi spans [{}, {}].\n", num(c.vfr_min_nmi), ratio(lo), ratio(hi));
    }
    if let Some(n) = &safety.note {
        let _ = writeln!(s, "{n}\n");
    } else {
        s.push_str("| configuration | scan | β | RR [95 % CI] | RR CI hi ≤ 0.30 | P(MAC) [95 % CI] |\n|---|---|---|---|---|---|\n");
        for r in &safety.rows {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} {} | {} | {} [{}, {}] |",
                r.config_id,
                r.scan,
                num(r.beta_per_sr_s),
                ratio(r.rr.0),
                ci(r.rr.1, r.rr.2),
                if r.meets_rr_requirement { "yes" } else { "no" },
                prob(r.p_mac.0),
                prob(r.p_mac.1),
                prob(r.p_mac.2)
            );
        }
        s.push('\n');
    }
    if let Some((d, fig)) = drone {
        super::drone_requirement::markdown(&mut s, d, fig);
    }
    paper_gap::markdown::section(&mut s, gap, results);
    s.push_str("## Risk ratios\n\n| configuration | nominal NMACs | mitigated NMACs | RR [95 % CI] | unresolved | induced |\n|---|---|---|---|---|---|\n");
    for r in &results.configurations {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} {} | {} | {} |",
            r.config_id,
            num(r.n_nominal_nmac),
            num(r.n_mitigated_nmac),
            ratio(r.rr),
            ci(r.rr_ci_lo, r.rr_ci_hi),
            ratio(r.rr_unresolved),
            ratio(r.rr_induced)
        );
    }
    s.push_str("\n## Figures\n\n");
    for f in &figures.figures {
        let _ = writeln!(s, "- [{}](figures/{}.png) ([SVG](figures/{}.svg))", f.title, f.id, f.id);
    }
    for n in &figures.notes {
        let _ = writeln!(s, "- note: {n}");
    }
    s
}
