//! The report section "Against the paper" on a results directory fabricated with known
//! per-encounter rows: the factor effects equal the hand-computed ΔRR, the intervals contain
//! them, the "inside the paper's range" flags and each finding's verdict are those the
//! fabricated data imply, absent factors are named, the findings box opens both files.

use std::fmt::Write as _;
use std::path::Path;

use seebeseen::report::paper_gap::{self, combos::Inside, combos::Status};
use seebeseen::report::{self, ResultsDir};

const CONFIG_HEADER: &str = "config_id,encounter_set,area_source,ownship,intruder,visual_range_nmi,beta_per_sr_s,\
scan,fov,delay_s,pilot,see,post_acquisition,n_encounters,n_failed,n_nominal_nmac,n_mitigated_nmac,rr,rr_unresolved,\
rr_induced,rr_sigma,rr_ci_lo,rr_ci_hi,unresolved_ci_lo,unresolved_ci_hi,induced_ci_lo,induced_ci_hi,lowc_ratio,\
p_acq_own,p_acq_int,acquisition_draw";
const ENC_HEADER: &str = "encounter_id,weight,nom_nmac,mit_nmac,nom_hmd_ft,nom_vmd_ft,nom_tca_s,mit_hmd_ft,\
mit_vmd_ft,mit_tca_s,nom_lowc,mit_lowc,own_acquired,own_t_acq_s,int_acquired,int_t_acq_s,own_t_maneuver_s,\
int_t_maneuver_s";

/// Encounters per set; the first `NOMINAL` have a nominal NMAC.
const N: usize = 400;
const NOMINAL: usize = 200;
const SETS: [(&str, &str, &str); 3] =
    [("fixed-wing", "c172", "c172"), ("rotary-wing", "r22", "r22"), ("rotary-wing-fw-ownship", "c172", "r22")];
const SCANS: [&str; 4] = ["none", "uniform", "weighted", "weighted-mean-preserving"];
const RS: [f64; 3] = [2.0, 3.0, 5.0];
const BETAS: [f64; 2] = [4250.0, 17000.0];

/// The designed mitigation probability: per-step 0.85 falling with R, β gain growing with R;
/// DEGAS draw 0.2 falling with R, β gain shrinking with R; weighted ×1.1, mean-preserving ×0.95,
/// DEGAS tables ×0.9, rotorcraft ×0.8, fixed-wing ownship vs rotorcraft ×0.9.
fn p_mit(set: &str, area: &str, draw: &str, scan: &str, r: f64, beta: f64) -> f64 {
    let hi = beta > 5000.0;
    let base = if draw == "per-step" {
        0.85 - 0.05 * (r - 2.0) - if hi { 0.05 + 0.03 * (r - 2.0) } else { 0.0 }
    } else {
        0.2 - 0.04 * (r - 2.0) - if hi { 0.1 - 0.02 * (r - 2.0) } else { 0.0 }
    };
    let scan_f = match scan {
        "weighted" => 1.1,
        "weighted-mean-preserving" => 0.95,
        _ => 1.0,
    };
    let area_f = if area == "degas" { 0.9 } else { 1.0 };
    let set_f = match set {
        "rotary-wing" => 0.8,
        "rotary-wing-fw-ownship" => 0.9,
        _ => 1.0,
    };
    base * scan_f * area_f * set_f
}

fn weight(i: usize) -> f64 {
    1.0 + (i % 3) as f64
}

/// Encounter i (0-based) of a configuration with mitigation probability p: (nominal, mitigated).
/// Nominal NMACs are mitigated when their fixed uniform u_i = (73 i mod 200)/200 is below p; the
/// weighted scan adds 4 induced NMACs.
fn outcome(i: usize, p: f64, scan: &str) -> (bool, bool) {
    if i < NOMINAL {
        (true, (((i * 73) % NOMINAL) as f64 / NOMINAL as f64) < p)
    } else {
        (false, scan == "weighted" && i >= N - 4)
    }
}

/// RR of a configuration, summed in encounter order.
fn rr(p: f64, scan: &str) -> f64 {
    let (mut m, mut n) = (0.0, 0.0);
    for i in 0..N {
        let (nom, mit) = outcome(i, p, scan);
        if mit {
            m += weight(i);
        }
        if nom {
            n += weight(i);
        }
    }
    m / n
}

/// (set, area, draw, scan, R, β) of every configuration, in file order.
fn grid() -> Vec<(usize, &'static str, &'static str, &'static str, f64, f64)> {
    let mut out = Vec::new();
    for s in 0..SETS.len() {
        for area in ["seebeseen", "degas"] {
            for draw in ["per-step", "degas-cumulative"] {
                for scan in SCANS {
                    for r in RS {
                        for b in BETAS {
                            out.push((s, area, draw, scan, r, b));
                        }
                    }
                }
            }
        }
    }
    out
}

fn config_id(s: usize, area: &str, draw: &str, scan: &str, r: f64, b: f64) -> String {
    format!("s{s}-{area}-{draw}-{scan}-r{r}-b{b}")
}

fn rr_of(s: usize, area: &str, draw: &str, scan: &str, r: f64, b: f64) -> f64 {
    rr(p_mit(SETS[s].0, area, draw, scan, r, b), scan)
}

/// Writes the fabricated results directory (288 configurations, 400 encounters each).
fn write_factor_results(dir: &Path) {
    std::fs::create_dir_all(dir.join("encounters")).unwrap();
    let mut cfg = format!("{CONFIG_HEADER}\n");
    for (s, area, draw, scan, r, b) in grid() {
        let (set, own, int) = SETS[s];
        let id = config_id(s, area, draw, scan, r, b);
        let p = p_mit(set, area, draw, scan, r, b);
        let mut enc = format!("{ENC_HEADER}\n");
        let mut n_mit = 0;
        for i in 0..N {
            let (nom, mit) = outcome(i, p, scan);
            n_mit += usize::from(mit);
            writeln!(
                enc,
                "{},{},{},{},0,0,100,0,0,100,0,0,0,NaN,0,NaN,NaN,NaN",
                i + 1,
                weight(i),
                u8::from(nom),
                u8::from(mit)
            )
            .unwrap();
        }
        std::fs::write(dir.join("encounters").join(format!("{id}.csv")), enc).unwrap();
        let rr = rr(p, scan);
        writeln!(
            cfg,
            "{id},{set},{area},{own},{int},{r},{b},{scan},study,10,stochastic,both,track-while-in-fov,{N},0,{NOMINAL},\
             {n_mit},{rr},{rr},0,0.01,{},{},0,1,0,0,0,0.5,0.5,{draw}",
            rr - 0.05,
            rr + 0.05
        )
        .unwrap();
    }
    std::fs::write(dir.join("configurations.csv"), cfg).unwrap();
    let sets: Vec<String> = SETS
        .iter()
        .map(|(s, ..)| {
            format!(r#"{{"name":"{s}","source":"synthetic","model_files":[],"count":{N},"config_sha256":"ab"}}"#)
        })
        .collect();
    let manifest = format!(
        r#"{{"tool":"seebeseen","version":"0.1.0","experiment_sha256":"beef","seed":5,"encounter_sets":[{}],
            "area_sources":[{{"name":"degas","label":"/ref/degas-target-area"}},{{"name":"seebeseen","label":"built-in"}}],
            "configurations":288,"nominal_runs":1200,"failures":0}}"#,
        sets.join(",")
    );
    std::fs::write(dir.join("manifest.json"), manifest).unwrap();
}

#[test]
fn factor_effects_ranges_and_findings_follow_the_fabricated_rows() {
    let tmp = tempfile::tempdir().unwrap();
    write_factor_results(tmp.path());
    let results = ResultsDir::read(tmp.path()).unwrap();
    let t0 = std::time::Instant::now();
    let gap = paper_gap::analyse(&results);
    eprintln!("paper_gap::analyse of 288 configurations × {N} encounters: {:.3} s", t0.elapsed().as_secs_f64());
    let ids: Vec<&str> = results.configurations.iter().map(|c| c.config_id.as_str()).collect();
    let idx = |s, a, d, sc, r, b| ids.iter().position(|x| *x == config_id(s, a, d, sc, r, b)).unwrap();
    let effect = |factor: &str, to: &str| {
        gap.effects.iter().find(|e| e.comparison.factor == factor && e.comparison.to == to).unwrap_or_else(|| {
            panic!("no {factor} → {to} in {:?}", gap.effects.iter().map(|e| &e.comparison.factor).collect::<Vec<_>>())
        })
    };
    // Draw: every cell is matched (144 pairs), the cell Δ is the hand-computed ΔRR exactly and
    // its paired interval contains it.
    let draw = effect("acquisition_draw", "degas-cumulative");
    assert_eq!((draw.comparison.from.as_str(), draw.comparison.paired), ("per-step", true));
    assert_eq!(draw.cells.len(), 144);
    let (from, to) = (
        idx(0, "seebeseen", "per-step", "none", 3.0, 4250.0),
        idx(0, "seebeseen", "degas-cumulative", "none", 3.0, 4250.0),
    );
    let cell = draw.cells.iter().find(|c| c.from == from && c.to == to).unwrap();
    let want = rr_of(0, "seebeseen", "degas-cumulative", "none", 3.0, 4250.0)
        - rr_of(0, "seebeseen", "per-step", "none", 3.0, 4250.0);
    assert_eq!(cell.delta, want);
    let (lo, hi) = cell.ci.unwrap();
    assert!(lo <= want && want <= hi && hi - lo < 0.2, "[{lo}, {hi}] around {want}");
    // The mean over the cells at R ≥ 3 nmi: 96 cells, the mean of the hand-computed Δ (1e-12),
    // its interval contains it, min/max are the extreme cells.
    let mut deltas = Vec::new();
    for (s, a, d, sc, r, b) in grid().into_iter().filter(|g| g.2 == "per-step" && g.4 >= 3.0) {
        deltas.push(rr_of(s, a, "degas-cumulative", sc, r, b) - rr_of(s, a, d, sc, r, b));
    }
    let mean = deltas.iter().sum::<f64>() / deltas.len() as f64;
    let m = draw.mean_r3.unwrap();
    assert_eq!(m.cells, 96);
    assert!((m.value - mean).abs() < 1e-12, "{} vs {mean}", m.value);
    let (mlo, mhi) = m.ci.unwrap();
    assert!(mlo < mean && mean < mhi && mhi < 0.0, "[{mlo}, {mhi}] around {mean}");
    let span = draw.span_r3.unwrap();
    assert_eq!(span, deltas.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &d| (l.min(d), h.max(d))));
    // Area source lowers RR a little; pairing (r22 vs r22 → c172 vs r22) raises it, independently.
    let area = effect("area_source", "degas");
    assert_eq!(area.comparison.from, "seebeseen");
    assert!(area.mean_r3.unwrap().value < 0.0 && area.mean_r3.unwrap().value > mean);
    let pairing = effect("pairing", "rotary-wing-fw-ownship");
    assert_eq!((pairing.comparison.from.as_str(), pairing.comparison.paired), ("rotary-wing", false));
    assert_eq!(pairing.cells.len(), 96);
    assert!(pairing.mean_r3.unwrap().value > 0.0);
    // Scan readings: expected-value (uniform → weighted) raises RR, mean-preserving lowers it;
    // the max and gaze readings are absent, and named.
    assert!(effect("scan (expected-value reading)", "weighted").mean_r3.unwrap().value > 0.0);
    assert!(effect("scan (mean-preserving reading)", "weighted-mean-preserving").mean_r3.unwrap().value < 0.0);
    assert!(
        gap.absent.iter().any(|a| a.to_string().starts_with("scan (max reading): needs scans none and weighted-max")),
        "{:?}",
        gap.absent
    );
    assert!(gap.absent.iter().any(|a| a.to_string().starts_with("scan (gaze reading)")));
    assert!(!gap.absent.iter().any(|a| a.factor == "acquisition_draw" || a.factor == "pairing"));
    // Fig. 7 comparisons: fixed-wing → each rotorcraft set, independent.
    assert_eq!(gap.effects.iter().filter(|e| e.comparison.factor == "rotorcraft vs fixed-wing").count(), 2);
    // Combinations: 48, per-step never inside [0.004, 0.24] at R ≥ 3 nmi, the DEGAS draw always.
    assert_eq!(gap.combinations.len(), 48);
    for c in &gap.combinations {
        let want = if c.draw == "per-step" { Inside::None } else { Inside::All };
        assert_eq!(c.inside(), want, "{} {} {} {}", c.set, c.area, c.draw, c.scan);
        assert_eq!(c.cells_r3.0, 4);
        let s = SETS.iter().position(|x| x.0 == c.set).unwrap();
        let r3: Vec<f64> = RS
            .iter()
            .filter(|r| **r >= 3.0)
            .flat_map(|&r| BETAS.map(|b| rr_of(s, &c.area, &c.draw, &c.scan, r, b)))
            .collect();
        let (lo, hi) = c.range_r3.unwrap();
        assert_eq!((lo, hi), r3.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x))));
        // Findings: RR falls with R everywhere; β matters more at small R only with the DEGAS
        // draw; weighted dwell raises RR under the expected-value reading, lowers it under the
        // mean-preserving one; rotorcraft below fixed-wing for both rotorcraft sets.
        assert_eq!(c.findings[0][0].status, Status::Holds, "{:?}", c.findings[0]);
        let f2 = if c.draw == "per-step" { Status::Fails } else { Status::Holds };
        assert_eq!(c.findings[1][0].status, f2, "{:?}", c.findings[1]);
        let f3: Vec<(Option<&str>, Status)> = c.findings[2].iter().map(|v| (v.label.as_deref(), v.status)).collect();
        let want3 = match c.scan.as_str() {
            "uniform" | "weighted" => vec![(Some("expected-value reading"), Status::Holds)],
            _ => vec![(Some("mean-preserving reading"), Status::Fails)],
        };
        assert_eq!(f3, want3);
        if c.scan == "weighted" {
            assert!(c.findings[2][0].detail.contains("CI excludes 0"), "{}", c.findings[2][0].detail);
        }
        let f4 = if c.set == "fixed-wing" { Status::NotTestable } else { Status::Holds };
        assert_eq!(c.findings[3][0].status, f4, "{:?}", c.findings[3]);
    }
    // The box: default = per-step, seebeseen, scan none over the three sets; the closest
    // combination uses the DEGAS draw; the draw explains most of the gap.
    let f = &gap.findings;
    assert_eq!(f.default_levels, ("per-step".into(), "seebeseen".into(), "none".into()));
    let default_r3: Vec<f64> = (0..3)
        .flat_map(|s| {
            [3.0, 5.0].into_iter().flat_map(move |r| BETAS.map(|b| rr_of(s, "seebeseen", "per-step", "none", r, b)))
        })
        .collect();
    let (lo, hi, _) = f.default_range.unwrap();
    assert_eq!((lo, hi), default_r3.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x))));
    assert_eq!(gap.combinations[f.closest.unwrap()].draw, "degas-cumulative");
    assert_eq!(f.all_inside, 24);
    assert_eq!(gap.effects[f.explains.unwrap()].comparison.factor, "acquisition_draw");
    assert!(!f.factors_missing && gap.notes.is_empty(), "{:?}", gap.notes);
}

#[test]
fn the_findings_box_opens_both_files_and_names_the_sources() {
    let tmp = tempfile::tempdir().unwrap();
    write_factor_results(tmp.path());
    let t0 = std::time::Instant::now();
    let files = report::write_report(tmp.path()).unwrap();
    eprintln!("write_report of 288 configurations: {:.3} s", t0.elapsed().as_secs_f64());
    let html = std::fs::read_to_string(&files.html).unwrap();
    let body = &html[html.find("<body>").unwrap()..];
    let first = body.find("<div").unwrap();
    assert!(body[first..].starts_with("<div class=\"findings\" id=\"findings-box\">"), "{}", &body[..200]);
    assert!(first < body.find("id=\"provenance\"").unwrap() && first < body.find("synthetic-banner").unwrap());
    let bx = &body[first..body.find("</div>").unwrap()];
    for want in [
        "Our default model",
        "The paper",
        "[0.004, 0.24]",
        "Closest to the paper",
        "Explains most of the gap:</b> acquisition_draw per-step → degas-cumulative",
    ] {
        assert!(bx.contains(want), "{want} not in {bx}");
    }
    for t in ["paper-gap-factors", "paper-gap-combinations", "paper-gap-findings", "paper-gap-cells"] {
        assert!(html.contains(&format!("<table id=\"{t}\">")), "{t}");
    }
    assert!(html.contains("<h2 id=\"against-the-paper\">Against the paper</h2>"));
    // Provenance names the area sources with their labels and every scan's reading.
    assert!(html.contains(
        "against the paper: area sources</th><td class=\"t\">seebeseen: built-in; degas: /ref/degas-target-area"
    ));
    assert!(html.contains("none (whole-FOV rate); uniform (expected-value); weighted (expected-value); weighted-mean-preserving (mean-preserving)"));
    let md = std::fs::read_to_string(&files.summary).unwrap();
    assert!(md.starts_with("# seebeseen study summary\n\n> **Findings: against the paper**\n"), "{}", &md[..200]);
    assert!(md.contains("## Against the paper") && md.contains("> - **Explains most of the gap:** acquisition_draw"));
    // CSVs: one row per cell, comparison and combination.
    let lines = |name: &str| std::fs::read_to_string(tmp.path().join("figures").join(name)).unwrap().lines().count();
    let cells: usize = [144, 144, 72, 72, 96, 96, 96].iter().sum();
    assert_eq!(lines("paper-gap-effects.csv"), 1 + cells);
    assert_eq!(lines("paper-gap-factors.csv"), 1 + 7);
    assert_eq!(lines("paper-gap-combinations.csv"), 1 + 48);
}

#[test]
fn without_the_factors_the_box_still_gives_both_ranges_and_the_sweep() {
    let tmp = tempfile::tempdir().unwrap();
    super::write_synthetic_results(tmp.path(), &["fixed-wing", "rotary-wing"], &["uniform", "weighted"], 60);
    let results = ResultsDir::read(tmp.path()).unwrap();
    let gap = paper_gap::analyse(&results);
    // Only the expected-value scan reading is a factor; draw, area and pairing are absent.
    let factors: Vec<&str> =
        gap.effects.iter().filter(|e| e.comparison.is_factor).map(|e| e.comparison.factor.as_str()).collect();
    assert_eq!(factors, ["scan (expected-value reading)"]);
    for a in ["acquisition_draw: one level (per-step)", "area_source: one level (seebeseen)", "pairing: needs"] {
        assert!(gap.absent.iter().any(|x| x.to_string().starts_with(a)), "{a} in {:?}", gap.absent);
    }
    assert!(gap.findings.factors_missing);
    // Default: per-step, seebeseen, the first scan present (uniform).
    assert_eq!(gap.findings.default_levels.2, "uniform");
    let files = report::write_report(tmp.path()).unwrap();
    let html = std::fs::read_to_string(&files.html).unwrap();
    let bx = &html[html.find("id=\"findings-box\"").unwrap()..];
    let bx = &bx[..bx.find("</div>").unwrap()];
    assert!(bx.contains("Our default model:</b> RR at R ≥ 3 nmi from"), "{bx}");
    assert!(bx.contains("<code>seebeseen sweep configs/paper-gap.toml --out DIR</code> measures the factors"), "{bx}");
    let md = std::fs::read_to_string(&files.summary).unwrap();
    assert!(md.contains("`seebeseen sweep configs/paper-gap.toml --out DIR` measures the factors"));
}

#[test]
fn rotorcraft_designators_match_the_catalogue() {
    let catalog = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("models/catalog.toml")).unwrap();
    let mut rotor = Vec::new();
    let mut icao = "";
    for line in catalog.lines() {
        if let Some(v) = line.strip_prefix("icao = ") {
            icao = v.trim_matches('"');
        }
        if line.trim() == "class = \"rotor\"" {
            rotor.push(icao.to_string());
        }
    }
    rotor.sort();
    assert_eq!(rotor, paper_gap::levels::ROTORCRAFT_ICAO);
}

/// A real sweep with the factors (two synthetic sets, both draws, three scans, the DEGAS area
/// tables) at a tiny count, then its report: the section is computed from what the study wrote.
#[test]
fn a_real_sweep_with_the_factors_gets_the_section() {
    let Some(tables) = crate::util::reference::path("degas-target-area") else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp = tmp.path().join("gap.toml");
    std::fs::write(
        &exp,
        format!(
            "name = \"paper-gap smoke\"\nseed = 3\nbootstrap_resamples = 200\n\n[fixed]\nbeta_per_sr_s = 8500.0\n\
             post_acquisition = \"track-while-in-fov\"\n\n[axes]\nvisual_range_nmi = [3.0, 5.0]\n\
             scan = [\"uniform\", \"weighted\", \"weighted-mean-preserving\"]\n\
             acquisition_draw = [\"per-step\", \"degas-cumulative\"]\narea_source = [\"seebeseen\", \"degas\"]\n\n\
             [[area_source]]\nname = \"degas\"\npath = {:?}\n\n\
             [[encounter_set]]\nname = \"fixed-wing\"\nshort = \"fw\"\ngenerator = \"synthetic\"\n\
             encounter_config = \"fixed-wing\"\ncount = 60\n\n\
             [[encounter_set]]\nname = \"rotary-wing\"\nshort = \"rw\"\ngenerator = \"synthetic\"\n\
             encounter_config = \"rotary-wing\"\ncount = 60\n",
            tables.to_str().unwrap()
        ),
    )
    .unwrap();
    let out = tmp.path().join("out");
    let t0 = std::time::Instant::now();
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_seebeseen"))
        .arg("sweep")
        .arg(&exp)
        .arg("--out")
        .arg(&out)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    eprintln!("sweep + report of 48 configurations × 60 encounters: {:.1} s", t0.elapsed().as_secs_f64());
    let results = ResultsDir::read(&out).unwrap();
    assert_eq!(results.configurations.len(), 48);
    let gap = paper_gap::analyse(&results);
    let factors: Vec<&str> = gap.effects.iter().map(|e| e.comparison.factor.as_str()).collect();
    for f in ["acquisition_draw", "area_source", "scan (expected-value reading)", "rotorcraft vs fixed-wing"] {
        assert!(factors.contains(&f), "{f} not in {factors:?}");
    }
    // Paired draw cells: 2 sets × 2 areas × 3 scans × 2 R; every configuration read.
    let draw = gap.effects.iter().find(|e| e.comparison.factor == "acquisition_draw").unwrap();
    assert_eq!(draw.cells.len(), 24);
    assert_eq!(gap.files_read, 48);
    assert!(gap.absent.iter().any(|a| a.factor == "pairing"));
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("id=\"findings-box\"") && html.contains("<h2 id=\"against-the-paper\">"));
    assert!(html.contains("<table id=\"paper-gap-combinations\">"));
    assert!(out.join("figures/paper-gap-effects.csv").is_file());
}

/// Times the section on a results directory (`SEEBESEEN_PAPER_GAP_DIR=DIR`, e.g. a
/// 360-configuration × 10,000-encounter sweep); run with `--ignored --nocapture`.
#[test]
#[ignore = "times paper_gap::analyse on $SEEBESEEN_PAPER_GAP_DIR"]
fn time_the_section_on_a_results_dir() {
    let Ok(dir) = std::env::var("SEEBESEEN_PAPER_GAP_DIR") else {
        eprintln!("skipped: set SEEBESEEN_PAPER_GAP_DIR=DIR");
        return;
    };
    let results = ResultsDir::read(Path::new(&dir)).unwrap();
    let t0 = std::time::Instant::now();
    let gap = paper_gap::analyse(&results);
    let analyse_s = t0.elapsed().as_secs_f64();
    let mut html = String::new();
    paper_gap::render::findings_box(&mut html, &gap, &results);
    paper_gap::render::section(&mut html, &gap, &results);
    let mut md = String::new();
    paper_gap::markdown::section(&mut md, &gap, &results);
    let out = tempfile::tempdir().unwrap();
    paper_gap::files::write(&gap, &results, out.path()).unwrap();
    eprintln!(
        "{} configurations, {} files read: analyse {analyse_s:.2} s, total with HTML ({} kB), Markdown and CSV {:.2} s",
        results.configurations.len(),
        gap.files_read,
        html.len() / 1000,
        t0.elapsed().as_secs_f64()
    );
}
