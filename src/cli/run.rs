//! `seebeseen run`: nominal and mitigated closed-loop runs of every encounter in a file
//! (docs/simulation.md, "CLI: `seebeseen run`"). Writes `encounters.csv` (one row per encounter,
//! nominal `nom_*` and mitigated `mit_*` side by side), `failures.csv` and `summary.json` into
//! `--out`, all or nothing ([`write_outputs`]): a failed run never leaves a mix of old and new
//! files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use seebeseen::io::with_path;
use seebeseen::metrics::{BootstrapConfig, RiskRatioReport, WellClearThresholds, evaluate};
use seebeseen::sweep::{EncounterOutcome, RunResult, SweepResult, run_all};
use serde_json::{Value, json};

use super::scenario::{Built, Scenario, build_config, load_encounters};

/// Arguments of `seebeseen run`.
#[derive(Debug, clap::Args, serde::Serialize)]
pub struct Args {
    /// The scenario.
    #[command(flatten)]
    #[serde(flatten)]
    scenario: Scenario,
    /// Bootstrap resamples for the confidence intervals.
    #[arg(long, default_value_t = 1000)]
    resamples: usize,
    /// Worker threads (0 = all cores).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "NaN".to_string(), |v| v.to_string())
}

const RUN_COLUMNS: &[&str] = &[
    "nmac",
    "hmd_ft",
    "vmd_ft",
    "tca_s",
    "min_slant_ft",
    "lowc",
    "t_wcv_s",
    "dt_wcv_s",
    "t_first_alert_s",
    "t_maneuver_s",
    "own_acquired",
    "own_t_acq_s",
    "own_range_at_acq_ft",
    "own_t_first_maneuver_s",
    "int_acquired",
    "int_t_acq_s",
    "int_range_at_acq_ft",
    "int_t_first_maneuver_s",
];

fn run_fields(r: &RunResult, out: &mut String) {
    let c = &r.outcome.common;
    let w = &r.outcome.well_clear;
    let a = &r.outcome.alerts;
    let _ = write!(
        out,
        ",{},{},{},{},{},{},{},{},{},{}",
        u8::from(c.nmac),
        c.hmd_ft,
        c.vmd_ft,
        c.tca_s,
        c.min_slant_ft,
        u8::from(w.lowc),
        opt(w.t_wcv_s),
        w.dt_wcv_s,
        opt(a.t_first_alert_s),
        opt(a.t_maneuver_s)
    );
    for q in &r.acquisition {
        let _ = write!(
            out,
            ",{},{},{},{}",
            u8::from(q.acquired),
            opt(q.t_acquisitions_s.first().copied()),
            opt(q.first_geometry.map(|g| g.range_ft)),
            opt(q.t_first_maneuver_s)
        );
    }
}

fn encounters_csv(outcomes: &[EncounterOutcome]) -> String {
    let mut s = String::from("id,weight");
    for p in ["nom", "mit"] {
        for c in RUN_COLUMNS {
            let _ = write!(s, ",{p}_{c}");
        }
    }
    s.push('\n');
    for o in outcomes {
        let _ = write!(s, "{},{}", o.id, o.weight);
        run_fields(&o.nominal, &mut s);
        run_fields(&o.mitigated, &mut s);
        s.push('\n');
    }
    s
}

fn report_json(r: Result<RiskRatioReport, seebeseen::metrics::RiskRatioError>) -> Value {
    match r {
        Err(e) => json!({ "error": e.to_string() }),
        Ok(r) => json!({
            "ratio": r.estimate.ratio,
            "unresolved": r.estimate.unresolved,
            "induced": r.estimate.induced,
            "sigma": r.estimate.sigma,
            "unweighted_ratio": r.estimate.unweighted_ratio,
            "count_mitigated": r.estimate.count_mitigated,
            "count_nominal": r.estimate.count_nominal,
            "count_both": r.estimate.count_both,
            "count_induced": r.estimate.count_induced,
            "ci_lo": r.ci.lo,
            "ci_hi": r.ci.hi,
            "ci_level": r.ci.level,
            "ci_resamples_used": r.ci.resamples_used,
            "warnings": r.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
        }),
    }
}

/// Runs `seebeseen run`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (encs, classes) = load_encounters(&args.scenario.encounters)?;
    let Built { cfg, own_type, int_type, daa_label, drone_label, area_label, area_origins } =
        build_config(&args.scenario, &classes)?;
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(args.threads).build()?;
    let bar = indicatif::ProgressBar::new(encs.len() as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} encounters, {per_sec}, eta {eta}")
    {
        bar.set_style(style);
    }
    let start = Instant::now();
    let result: SweepResult = pool.install(|| run_all(&cfg, &encs, WellClearThresholds::DEFAULT, || bar.inc(1)));
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    let boot = BootstrapConfig { resamples: args.resamples, seed: args.scenario.seed, ..Default::default() };
    let rr = report_json(evaluate(&result.nmac_pairs(), &boot));
    let lowc = report_json(evaluate(&result.lowc_pairs(), &boot));
    let mut failures = String::from("id,reason\n");
    for f in &result.failures {
        let _ = writeln!(failures, "{},\"{}\"", f.id, f.reason.replace('"', "'"));
    }
    let summary = json!({
        "tool": "seebeseen run",
        "version": env!("CARGO_PKG_VERSION"),
        "seed": args.scenario.seed,
        "config": serde_json::to_value(&args)?,
        "ownship_type": own_type,
        "intruder_type": int_type,
        "area_tables": area_label,
        "airframe_tables": area_origins,
        "daa_config": daa_label,
        "roles": cfg.roles.map(|r| r.to_string()),
        "drone_daa": cfg.drone.as_deref().map(|e| json!({
            "daa_config": drone_label,
            "alert_level": e.alert_level,
            "response": e.response.to_string(),
            "response_delay_s": e.response_delay_s(),
            "sensor_range_nmi": if e.sensor.range_nmi.is_finite() { json!(e.sensor.range_nmi) } else { json!("inf") },
            "field_of_regard_az_deg": e.sensor.field_of_regard_az_deg,
            "field_of_regard_el_deg": e.sensor.field_of_regard_el_deg,
            "update_period_s": e.sensor.update_period_s,
            "latency_s": e.sensor.latency_s,
        })),
        "encounters": encs.len(),
        "succeeded": result.outcomes.len(),
        "failed": result.failures.len(),
        "wall_time_s": secs,
        "encounters_per_s": encs.len() as f64 / secs.max(1e-9),
        "risk_ratio": rr,
        "lowc_ratio": lowc,
    });
    let summary_text = serde_json::to_string_pretty(&summary)?;
    write_outputs(
        &args.out,
        &[
            ("encounters.csv", encounters_csv(&result.outcomes).as_bytes()),
            ("failures.csv", failures.as_bytes()),
            ("summary.json", summary_text.as_bytes()),
        ],
    )?;
    eprintln!(
        "seebeseen: {} encounters ({} failed) in {secs:.2} s → {}",
        encs.len(),
        result.failures.len(),
        args.out.display()
    );
    if let Some(r) = summary["risk_ratio"]["ratio"].as_f64() {
        println!("risk ratio {r:.6}");
    } else {
        println!("risk ratio: {}", summary["risk_ratio"]["error"].as_str().unwrap_or("unavailable"));
    }
    Ok(())
}

/// Writes `files` (name, bytes) into `dir` all or nothing. Every file is first staged as a
/// hidden temporary `.NAME.tmp.PID` in `dir` (written and fsynced); a failure while staging
/// (disk full, I/O error, a directory in the way) removes the temporaries and leaves every
/// previous output untouched. Only when all are staged are they renamed over their targets:
/// those renames (same directory, no new space needed) are the commit point.
fn write_outputs(dir: &Path, files: &[(&str, &[u8])]) -> anyhow::Result<()> {
    use std::io::Write as _;
    let mut staged: Vec<(PathBuf, PathBuf)> = Vec::with_capacity(files.len());
    let mut stage = || -> anyhow::Result<()> {
        for (name, bytes) in files {
            let target = dir.join(name);
            if target.is_dir() {
                bail!("{}: is a directory (expected a file or nothing; remove it)", target.display());
            }
            let tmp = dir.join(format!(".{name}.tmp.{}", std::process::id()));
            staged.push((tmp.clone(), target.clone()));
            let mut f = std::fs::File::create(&tmp).map_err(|e| with_path(e, &target))?;
            f.write_all(bytes).and_then(|()| f.sync_all()).map_err(|e| with_path(e, &target))?;
        }
        Ok(())
    };
    if let Err(e) = stage() {
        for (tmp, _) in &staged {
            let _ = std::fs::remove_file(tmp);
        }
        return Err(e);
    }
    for (tmp, target) in &staged {
        std::fs::rename(tmp, target).map_err(|e| with_path(e, target))?;
    }
    Ok(())
}
