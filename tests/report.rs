//! `seebeseen::report` end to end on a synthetic results directory (docs/study.md, "Results
//! directory") written by this test: every figure exists and decodes to its size, report.html
//! embeds every figure and the tables, summary.md and the safety-case numbers come from the written
//! values, bad input is named by file, line and column, missing axes skip figures with a note.

use std::fmt::Write as _;
use std::path::Path;

mod paper_gap;

use rand::{Rng, SeedableRng};
use seebeseen::report::{self, ReportError};

const CONFIG_HEADER: &str = "config_id,encounter_set,area_source,ownship,intruder,visual_range_nmi,beta_per_sr_s,\
scan,fov,delay_s,pilot,see,n_encounters,n_failed,n_nominal_nmac,n_mitigated_nmac,rr,rr_unresolved,rr_induced,\
rr_sigma,rr_ci_lo,rr_ci_hi,unresolved_ci_lo,unresolved_ci_hi,induced_ci_lo,induced_ci_hi,lowc_ratio,p_acq_own,\
p_acq_int,extra_axis";
const ENC_HEADER: &str = "encounter_id,weight,nom_nmac,mit_nmac,nom_hmd_ft,nom_vmd_ft,nom_tca_s,mit_hmd_ft,\
mit_vmd_ft,mit_tca_s,nom_lowc,mit_lowc,own_acquired,own_t_acq_s,int_acquired,int_t_acq_s,own_t_maneuver_s,\
int_t_maneuver_s";

/// Plausible made-up risk ratio: falls with R and β, weighted scan slightly worse, rotorcraft lower.
fn made_up_rr(set: &str, scan: &str, r_nmi: f64, beta: f64) -> f64 {
    let base = 0.45 * (-(r_nmi - 2.0) * 0.45).exp() * (4250.0 / beta).powf(0.7);
    let scan_f = if scan == "weighted" { 1.15 } else { 1.0 };
    let set_f = if set == "rotary-wing" { 0.8 } else { 1.0 };
    base * scan_f * set_f + 0.004
}

/// Writes a results directory: `sets` × R {2..5} × β {4250..17000} × `scans`, `n` encounters each.
pub fn write_synthetic_results(dir: &Path, sets: &[&str], scans: &[&str], n: usize) {
    std::fs::create_dir_all(dir.join("encounters")).unwrap();
    let mut cfg = format!("{CONFIG_HEADER}\n");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for set in sets {
        for scan in scans {
            for r in [2.0, 3.0, 4.0, 5.0] {
                for beta in [4250.0, 8500.0, 12500.0, 17000.0] {
                    let id = format!("{}-{scan}-r{r}-b{beta}", &set[..2]);
                    let rr = made_up_rr(set, scan, r, beta);
                    let induced = 0.12 * rr;
                    let unresolved = rr - induced;
                    let mut enc = format!("{ENC_HEADER}\n");
                    let (mut n_nom, mut n_mit) = (0, 0);
                    let p_acq = 1.0 - (-(r / 2.0) * (beta / 8500.0).sqrt()).exp();
                    for e in 0..n {
                        let w: f64 = rng.random_range(1.0..50.0);
                        let nom = rng.random_bool(0.3);
                        let mit =
                            (nom && rng.random_bool(unresolved / rr * rr.min(1.0))) || (!nom && rng.random_bool(0.01));
                        n_nom += usize::from(nom);
                        n_mit += usize::from(mit);
                        let tca = rng.random_range(60.0..120.0);
                        let acq = rng.random_bool(p_acq);
                        let lead = rng.random_range(0.0..(12.0 * r * (beta / 4250.0).powf(0.3)));
                        let (hmd, vmd) = if nom {
                            (rng.random_range(0.0..500.0), rng.random_range(-100.0..100.0))
                        } else {
                            (rng.random_range(500.0..3000.0), rng.random_range(-600.0..600.0))
                        };
                        let (mh, mv) = if mit {
                            (rng.random_range(0.0..500.0), rng.random_range(-100.0..100.0))
                        } else {
                            (rng.random_range(500.0..2000.0), rng.random_range(-400.0..400.0))
                        };
                        let t_acq = if acq { tca - lead } else { f64::NAN };
                        let t_man = if acq { t_acq + 10.0 } else { f64::NAN };
                        writeln!(
                            enc,
                            "{e},{w},{},{},{hmd},{vmd},{tca},{mh},{mv},{},0,0,{},{t_acq},0,NaN,{t_man},NaN",
                            u8::from(nom),
                            u8::from(mit),
                            tca + 0.5,
                            u8::from(acq)
                        )
                        .unwrap();
                    }
                    std::fs::write(dir.join("encounters").join(format!("{id}.csv")), enc).unwrap();
                    let ci = |v: f64| (0.8 * v, 1.2 * v);
                    let (lo, hi) = ci(rr);
                    let (ulo, uhi) = ci(unresolved);
                    let (ilo, ihi) = ci(induced);
                    writeln!(
                        cfg,
                        "{id},{set},seebeseen,c172,c172,{r},{beta},{scan},study,10,stochastic,both,{n},0,\
                         {n_nom},{n_mit},{rr},{unresolved},{induced},{},{lo},{hi},{ulo},{uhi},{ilo},{ihi},{},{p_acq},\
                         {},x",
                        0.1 * rr,
                        1.5 * rr,
                        0.9 * p_acq
                    )
                    .unwrap();
                }
            }
        }
    }
    std::fs::write(dir.join("configurations.csv"), cfg).unwrap();
    let sets_json: Vec<String> = sets
        .iter()
        .map(|s| {
            format!(r#"{{"name":"{s}","source":"synthetic","model_files":[],"count":{n},"config_sha256":"ab12"}}"#)
        })
        .collect();
    let manifest = format!(
        r#"{{"tool":"seebeseen","version":"0.1.0","experiment_sha256":"deadbeef","seed":42,
            "encounter_sets":[{}],"area_sources":[{{"name":"seebeseen","label":"built-in tables"}}],
            "configurations":{},"nominal_runs":{},"failures":1}}"#,
        sets_json.join(","),
        sets.len() * scans.len() * 16,
        sets.len() * n
    );
    std::fs::write(dir.join("manifest.json"), manifest).unwrap();
    std::fs::write(dir.join("failures.csv"), "config_id,encounter_id,reason\nfi-uniform-r2-b4250,3,diverged\n")
        .unwrap();
    std::fs::write(dir.join("experiment.toml"), "[study]\nseed = 42\n").unwrap();
    std::fs::write(dir.join("timing.json"), r#"{"wall_s":1.5,"threads":2}"#).unwrap();
}

fn png_size(path: &Path) -> (u32, u32) {
    let img = image::ImageReader::open(path).unwrap().with_guessed_format().unwrap().decode().unwrap();
    (img.width(), img.height())
}

#[test]
fn full_grid_report_has_every_figure_and_table() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    write_synthetic_results(dir, &["fixed-wing", "rotary-wing"], &["uniform", "weighted"], 120);
    let files = report::write_report(dir).unwrap();
    let ids: Vec<&str> = files.figures.iter().map(|f| f.id.as_str()).collect();
    // Figures 2–5, 6, 7, two acquisition curves and two scatters.
    assert_eq!(ids.len(), 10, "{ids:?}");
    for want in [
        "fig2-rr-fixed-wing-uniform",
        "fig3-rr-fixed-wing-weighted",
        "fig4-rr-rotary-wing-uniform",
        "fig5-rr-rotary-wing-weighted",
        "fig6-rr-increase-weighted-vs-uniform",
        "fig7-rr-difference-fixed-wing-minus-rotary-wing",
        "fig-pacq-fixed-wing",
        "fig-nmac-scatter-rotary-wing",
    ] {
        assert!(ids.contains(&want), "{want} missing from {ids:?}");
    }
    assert!(files.notes.is_empty(), "{:?}", files.notes);
    // Figures 6 and 7 carry their numbers (CSV + table): 16 (R, β) cells × 2 series, values from
    // the configuration rows, intervals from the per-encounter files around them.
    for (id, series, minuend, subtrahend) in [
        ("fig6-rr-increase-weighted-vs-uniform", "fixed-wing", ("fixed-wing", "weighted"), ("fixed-wing", "uniform")),
        (
            "fig7-rr-difference-fixed-wing-minus-rotary-wing",
            "weighted scan",
            ("fixed-wing", "weighted"),
            ("rotary-wing", "weighted"),
        ),
    ] {
        let f = files.figures.iter().find(|f| f.id == id).unwrap();
        let v = f.values.as_ref().unwrap_or_else(|| panic!("{id} has no values"));
        assert_eq!(v.rows.len(), 16, "{id}");
        let j = v.series.iter().position(|s| s == series).unwrap();
        let row = v.rows.iter().find(|r| r.visual_range_nmi == 3.0 && r.beta_per_sr_s == 8500.0).unwrap();
        let want = made_up_rr(minuend.0, minuend.1, 3.0, 8500.0) - made_up_rr(subtrahend.0, subtrahend.1, 3.0, 8500.0);
        assert!((row.cells[j].0 - want).abs() < 1e-12, "{id}: {} vs {want}", row.cells[j].0);
        let with_ci = v.rows.iter().flat_map(|r| &r.cells).filter(|(_, ci)| ci.is_some_and(|(l, h)| l <= h)).count();
        assert_eq!(with_ci, 32, "{id}: every cell has an interval");
        let csv = std::fs::read_to_string(&v.csv).unwrap();
        assert!(csv.starts_with("visual_range_nmi,beta_per_sr_s,series,value,ci_lo,ci_hi\n"), "{id}");
        assert_eq!(csv.lines().count(), 1 + 32, "{id}");
    }
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert_eq!(html.matches("<table class=\"values\" data-values=").count(), 2);
    for f in &files.figures {
        assert_eq!(png_size(&f.png), f.size_px, "{}", f.id);
        let svg = std::fs::read_to_string(&f.svg).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("</svg>") && svg.contains("<text"), "{}", f.id);
        assert!(html.contains(&format!("data-figure=\"{}\" src=\"data:image/png;base64,", f.id)), "{}", f.id);
    }
    assert_eq!(html.matches("<img ").count(), files.figures.len());
    for table in ["provenance-table", "encounter-sets", "safety-table", "configurations-table", "failures-table"] {
        assert!(html.contains(&format!("<table id=\"{table}\">")), "{table}");
    }
    assert!(html.contains("id=\"synthetic-banner\""));
    assert!(html.contains("1 failed runs"));
    assert_eq!(
        html.matches("<tr><td class=\"t\">fi-").count() + html.matches("<tr><td class=\"t\">ro-").count(),
        64 + 16 + 1
    );
    // Safety case from the written numbers: config fi-weighted-r3-b8500.
    let rr = made_up_rr("fixed-wing", "weighted", 3.0, 8500.0);
    let p_mac = format!("{:.3e}", rr * 0.025);
    let row_start = html.find("<tr><td class=\"t\">fi-weighted-r3-b8500</td>").unwrap();
    let row = &html[row_start..row_start + html[row_start..].find("</tr>").unwrap()];
    assert!(row.contains(&p_mac), "{p_mac} not in {row}");
    assert!(html.contains("[3.000e-4, 1.800e-4]"), "drone bounds 0.30 × [0.001, 0.0006]");
    let md = std::fs::read_to_string(&files.summary).unwrap();
    assert!(md.contains("Synthetic encounters") && md.contains(&p_mac) && md.contains("(figures/fig6-"));
    // The RR span at R ≥ 3 nmi is min/max of the written RRs.
    let mut rrs = Vec::new();
    for set in ["fixed-wing", "rotary-wing"] {
        for scan in ["uniform", "weighted"] {
            for r in [3.0, 4.0, 5.0] {
                for b in [4250.0, 8500.0, 12500.0, 17000.0] {
                    rrs.push(made_up_rr(set, scan, r, b));
                }
            }
        }
    }
    let (lo, hi) = rrs.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    assert!(html.contains(&format!("span [{lo:.4}, {hi:.4}]")), "span [{lo:.4}, {hi:.4}]");
}

#[test]
fn one_set_one_scan_skips_figures_6_and_7_with_notes() {
    let tmp = tempfile::tempdir().unwrap();
    write_synthetic_results(tmp.path(), &["fixed-wing"], &["weighted"], 40);
    let files = report::write_report(tmp.path()).unwrap();
    let ids: Vec<&str> = files.figures.iter().map(|f| f.id.as_str()).collect();
    assert_eq!(ids, ["fig2-rr-fixed-wing-weighted", "fig-pacq-fixed-wing", "fig-nmac-scatter-fixed-wing"]);
    assert_eq!(files.notes.len(), 2, "{:?}", files.notes);
    let html = std::fs::read_to_string(&files.html).unwrap();
    assert!(html.contains("Figure 6 (weighted vs uniform scan) skipped") && html.contains("Figure 7"));
}

#[test]
fn bad_values_are_named_by_file_line_and_column() {
    let tmp = tempfile::tempdir().unwrap();
    write_synthetic_results(tmp.path(), &["fixed-wing"], &["weighted"], 5);
    let path = tmp.path().join("configurations.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    lines[3] = lines[3].replacen(",10,stochastic", ",ten,stochastic", 1);
    std::fs::write(&path, lines.join("\n")).unwrap();
    let e = report::write_report(tmp.path()).unwrap_err();
    assert!(matches!(e, ReportError::Results(_)));
    let msg = e.to_string();
    assert!(msg.contains("configurations.csv: line 4: field delay_s") && msg.contains("\"ten\""), "{msg}");
    // A missing column is named too.
    std::fs::write(&path, "config_id,encounter_set\nx,y\n").unwrap();
    let msg = report::write_report(tmp.path()).unwrap_err().to_string();
    assert!(msg.contains("configurations.csv: line 1: field area_source: missing column"), "{msg}");
    std::fs::remove_file(tmp.path().join("manifest.json")).unwrap();
    let msg = report::write_report(tmp.path()).unwrap_err().to_string();
    assert!(msg.contains("manifest.json") && msg.contains("cannot read"), "{msg}");
}

#[test]
fn missing_encounter_file_skips_its_curves_with_a_note() {
    let tmp = tempfile::tempdir().unwrap();
    write_synthetic_results(tmp.path(), &["fixed-wing"], &["weighted"], 5);
    std::fs::remove_file(tmp.path().join("encounters/fi-weighted-r3-b8500.csv")).unwrap();
    let files = report::write_report(tmp.path()).unwrap();
    assert!(files.notes.iter().any(|n| n.contains("fi-weighted-r3-b8500")), "{:?}", files.notes);
    assert!(files.figures.iter().any(|f| f.id == "fig-pacq-fixed-wing"), "other curves still drawn");
}

#[test]
fn trace_plot_writes_a_two_panel_png() {
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("trace.csv");
    let mut s = String::from(
        "run,t_s,own_n_ft,own_e_ft,own_h_ft,own_psi_deg,int_n_ft,int_e_ft,int_h_ft,int_psi_deg,range_ft,\
         own_in_view,int_in_view,own_acquired,int_acquired,own_maneuvering,int_maneuvering\n",
    );
    for run in ["nominal", "mitigated"] {
        for k in 0..=600 {
            let t = k as f64 * 0.1;
            let man = run == "mitigated" && t > 35.0;
            let own_e = if man { 60.0 * (t - 35.0).powi(2) / 2.0 } else { 0.0 };
            let (on, ie, inn) = (200.0 * t, 5000.0 - 90.0 * t, 12000.0 - 200.0 * t);
            let range = ((on - inn).powi(2) + (own_e - ie).powi(2)).sqrt();
            writeln!(
                s,
                "{run},{t},{on},{own_e},1000,0,{inn},{ie},{},180,{range},1,1,{},0,{},0",
                1100.0 - t,
                u8::from(t > 25.0),
                u8::from(man)
            )
            .unwrap();
        }
    }
    std::fs::write(&csv, s).unwrap();
    let png = tmp.path().join("trace.png");
    report::trace_plot::write(&csv, &png).unwrap();
    assert_eq!(png_size(&png), (1500, 700));
    if let Ok(keep) = std::env::var("SEEBESEEN_REPORT_PREVIEW") {
        std::fs::create_dir_all(&keep).unwrap();
        std::fs::copy(&png, Path::new(&keep).join("trace.png")).unwrap();
    }
    std::fs::write(&csv, "run,t_s\nsideways,0\n").unwrap();
    let msg = report::trace_plot::write(&csv, &png).unwrap_err().to_string();
    assert!(msg.contains("trace.csv: line 1: field own_n_ft: missing column"), "{msg}");
}

/// Writes a full synthetic results directory + report into `$SEEBESEEN_REPORT_PREVIEW` (for
/// `scripts/check-report.sh` and for looking at the figures). Run with `--ignored`.
#[test]
#[ignore = "writes into $SEEBESEEN_REPORT_PREVIEW; used by scripts/check-report.sh"]
fn write_preview_results_dir() {
    let Ok(dir) = std::env::var("SEEBESEEN_REPORT_PREVIEW") else {
        eprintln!("skipped: set SEEBESEEN_REPORT_PREVIEW=DIR to write the preview results directory");
        return;
    };
    let dir = Path::new(&dir);
    write_synthetic_results(dir, &["fixed-wing", "rotary-wing"], &["uniform", "weighted"], 300);
    let files = report::write_report(dir).unwrap();
    assert_eq!(files.figures.len(), 10, "{:?}", files.notes);
    println!("wrote {} ({} figures)", files.html.display(), files.figures.len());
}

#[test]
fn acquire_curve_png_and_report_cli() {
    let tmp = tempfile::tempdir().unwrap();
    let png = tmp.path().join("p.png");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seebeseen"))
        .args(["acquire", "--area-ft2", "110", "--closing-kt", "200", "--tau-s", "12", "--visual-range-nmi", "5"])
        .arg("--curve")
        .arg(&png)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(png_size(&png), (1000, 600));
    if let Ok(keep) = std::env::var("SEEBESEEN_REPORT_PREVIEW") {
        std::fs::copy(&png, Path::new(&keep).join("acquire-curve.png")).unwrap();
    }
    // `seebeseen report DIR` on a results directory, and its error on an empty one.
    let dir = tmp.path().join("results");
    write_synthetic_results(&dir, &["fixed-wing"], &["uniform", "weighted"], 20);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seebeseen")).arg("report").arg(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("report.html") && stdout.contains("5 figures"), "{stdout}");
    assert!(dir.join("figures/fig6-rr-increase-weighted-vs-uniform.svg").exists());
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seebeseen")).arg("report").arg(&empty).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("seebeseen: writing the report of ") && err.contains("manifest.json: cannot read"),
        "{err}"
    );
}
