//! The section's numbers as CSV under `figures/` (for re-plotting), raw f64 text (`{}`; empty
//! when undefined):
//!
//! - `paper-gap-effects.csv`: one row per cell of every comparison;
//! - `paper-gap-factors.csv`: one row per comparison (mean over the cells at R ≥ 3 nmi);
//! - `paper-gap-combinations.csv`: one row per combination with its range and findings.

use std::path::{Path, PathBuf};

use super::super::ReportError;
use super::super::results::ResultsDir;
use super::PaperGap;
use super::levels::scan_with_reading;
use super::tables::{inside_text, verdicts_text};

fn f(v: f64) -> String {
    if v.is_finite() { v.to_string() } else { String::new() }
}

fn ci(c: Option<(f64, f64)>) -> [String; 2] {
    c.map_or([String::new(), String::new()], |(l, h)| [f(l), f(h)])
}

fn text(rows: &[Vec<String>]) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        // Writing to memory cannot fail.
        let _ = w.write_record(r);
    }
    w.into_inner().unwrap_or_default()
}

fn row(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Writes the three files into `dir` (atomically); returns their paths.
pub fn write(gap: &PaperGap, results: &ResultsDir, dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let rows = &results.configurations;
    let mut effects = vec![row(&[
        "factor",
        "from_level",
        "to_level",
        "bootstrap",
        "config_from",
        "config_to",
        "encounter_set_from",
        "encounter_set_to",
        "area_source_from",
        "area_source_to",
        "scan_from",
        "scan_to",
        "scan_reading_from",
        "scan_reading_to",
        "acquisition_draw_from",
        "acquisition_draw_to",
        "visual_range_nmi",
        "beta_per_sr_s",
        "rr_from",
        "rr_to",
        "delta",
        "ci_lo",
        "ci_hi",
    ])];
    let mut factors = vec![row(&[
        "factor",
        "from_level",
        "to_level",
        "bootstrap",
        "cells_r3",
        "mean_delta_r3",
        "ci_lo",
        "ci_hi",
        "min_delta_r3",
        "max_delta_r3",
        "cells_ci_excluding_0_r3",
    ])];
    for e in &gap.effects {
        let c = &e.comparison;
        let boot = if c.paired { "paired" } else { "independent" };
        for x in &e.cells {
            let (a, b) = (&rows[x.from], &rows[x.to]);
            let mut r = vec![
                c.factor.clone(),
                c.from.clone(),
                c.to.clone(),
                boot.into(),
                a.config_id.clone(),
                b.config_id.clone(),
            ];
            r.extend([a.encounter_set.clone(), b.encounter_set.clone(), a.area_source.clone(), b.area_source.clone()]);
            r.extend([
                a.scan.to_string(),
                b.scan.to_string(),
                scan_with_reading(a.scan.name()),
                scan_with_reading(b.scan.name()),
            ]);
            r.extend([
                a.draw().to_string(),
                b.draw().to_string(),
                f(a.visual_range_nmi),
                f(a.beta_per_sr_s),
                f(a.rr),
                f(b.rr),
                f(x.delta),
            ]);
            r.extend(ci(x.ci));
            effects.push(r);
        }
        let m = e.mean_r3;
        let mut r = vec![c.factor.clone(), c.from.clone(), c.to.clone(), boot.into()];
        r.push(m.map_or(0, |m| m.cells).to_string());
        r.push(m.map_or(String::new(), |m| f(m.value)));
        r.extend(ci(m.and_then(|m| m.ci)));
        r.extend(e.span_r3.map_or([String::new(), String::new()], |(l, h)| [f(l), f(h)]));
        r.push(e.excluding_zero_r3.to_string());
        factors.push(r);
    }
    let mut combos = vec![row(&[
        "encounter_set",
        "airframes",
        "area_source",
        "acquisition_draw",
        "scan",
        "scan_reading",
        "other",
        "cells_r3",
        "cells_inside_r3",
        "inside",
        "rr_min_r3",
        "rr_max_r3",
        "distance_to_paper",
        "closest",
        "falls_with_r",
        "beta_matters_more_at_small_r",
        "weighted_dwell_raises_rr",
        "rotorcraft_below_fixed_wing",
        "falls_with_r_detail",
        "beta_matters_more_at_small_r_detail",
        "weighted_dwell_raises_rr_detail",
        "rotorcraft_below_fixed_wing_detail",
    ])];
    for (k, c) in gap.combinations.iter().enumerate() {
        let mut r = vec![
            c.set.clone(),
            c.airframes.clone(),
            c.area.clone(),
            c.draw.clone(),
            c.scan.clone(),
            scan_with_reading(&c.scan),
            c.other.clone(),
        ];
        r.extend([c.cells_r3.0.to_string(), c.cells_r3.1.to_string(), inside_text(c)]);
        r.extend(c.range_r3.map_or([String::new(), String::new()], |(l, h)| [f(l), f(h)]));
        r.push(f(c.distance));
        r.push(u8::from(gap.findings.closest == Some(k)).to_string());
        for v in &c.findings {
            let words: Vec<&str> = v.iter().map(|x| x.status.word()).collect();
            let all_same = words.iter().all(|w| *w == words[0]);
            r.push(if all_same { words[0].to_string() } else { "mixed".into() });
        }
        r.extend(c.findings.iter().map(|v| verdicts_text(v)));
        combos.push(r);
    }
    let mut out = Vec::new();
    for (name, rows) in
        [("paper-gap-effects.csv", effects), ("paper-gap-factors.csv", factors), ("paper-gap-combinations.csv", combos)]
    {
        let path = dir.join(name);
        crate::io::atomic_write(&path, &text(&rows)).map_err(|error| ReportError::Io { path: path.clone(), error })?;
        out.push(path);
    }
    Ok(out)
}
