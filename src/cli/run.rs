//! `seebeseen run`: nominal and mitigated closed-loop runs of every encounter in a file
//! (docs/simulation.md, "CLI: `seebeseen run`"). Writes `encounters.csv` (one row per encounter,
//! nominal `nom_*` and mitigated `mit_*` side by side), `failures.csv` and `summary.json` into
//! `--out`, all or nothing ([`write_outputs`]): a failed run never leaves a mix of old and new
//! files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use clap::ValueEnum as _;
use seebeseen::acquisition::{FieldOfView, Scan};
use seebeseen::encounter::{read_encounter_file, read_scripted};
use seebeseen::io::with_path;
use seebeseen::metrics::{BootstrapConfig, RiskRatioReport, WellClearThresholds, evaluate};
use seebeseen::sim::{SimConfig, SimEncounter, TriggerMode};
use seebeseen::study::default_airframe;
use seebeseen::study::scenario::{Scenario as StudyScenario, area_lookup, load_daa_config};
use seebeseen::sweep::{EncounterOutcome, RunResult, SweepResult, WeightedEncounter, run_all};
use seebeseen::tables::AirframeLibrary;
use serde_json::{Value, json};

/// Pilot mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PilotMode {
    /// R6.1 stochastic delays, updates and magnitudes (the study).
    Stochastic,
    /// R6.1 deterministic mode (`noBufferMode`).
    Deterministic,
}

/// Trigger of the avoidance maneuver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TriggerArg {
    /// Visual acquisition + --delay-s (the study).
    Visual,
    /// Filtered DAIDALUS alert with the pilot model's own delays (DEGAS reference).
    DaaAlert,
}

/// How acquisitions are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DrawArg {
    /// Independent uniform per step against the step probability (correct).
    PerStep,
    /// Fresh uniform per step against the cumulative probability (DEGAS quirk Q22).
    DegasCumulative,
}

/// What the response delay is counted to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DelayReferenceArg {
    /// Acquisition → first change in the commanded dynamics, within [d, d + 1) s (the study).
    Maneuver,
    /// Acquisition → the pilot block's trigger tick, as DEGAS counts pilot delays; the
    /// dynamics follow one rate-transition second later.
    PilotOutput,
}

/// Who sees and responds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SeeArg {
    /// Nobody (mitigated = nominal).
    None,
    /// Ownship only.
    Own,
    /// Intruder only.
    Int,
    /// Both aircraft.
    Both,
}

/// A built-in area-table source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum AreaSourceArg {
    /// Our tables (`area_tables/areas.bin`, embedded).
    Seebeseen,
    /// The DEGAS tables (`area_tables/degas/`, embedded; the study paper's own).
    Degas,
}

impl AreaSourceArg {
    /// The library of this source.
    pub fn library(self) -> Result<AirframeLibrary, seebeseen::tables::LibraryError> {
        match self {
            AreaSourceArg::Seebeseen => AirframeLibrary::builtin(),
            AreaSourceArg::Degas => AirframeLibrary::builtin_degas(),
        }
    }
}

/// The scenario flags shared by `seebeseen run` and `seebeseen trace`.
#[derive(Debug, clap::Args, serde::Serialize)]
pub struct Scenario {
    /// Encounter file: seebeseen JSONL (`seebeseen encounters generate`) or a DEGAS scripted
    /// encounter JSON (`*.json`, weight 1 each).
    #[arg(long, value_name = "FILE")]
    pub encounters: PathBuf,
    /// Ownship airframe (ICAO designator). Default: c172 for fixed-wing classes, r22 for rotorcraft.
    #[arg(long, value_name = "TYPE")]
    ownship: Option<String>,
    /// Intruder airframe (ICAO designator). Default as for --ownship.
    #[arg(long, value_name = "TYPE")]
    intruder: Option<String>,
    /// DAIDALUS v2.0.1 configuration file; default: the built-in DEGAS noncoop configuration
    /// (`builtin:noncoop`, equal to DEGAS_noncoop.conf).
    #[arg(long, value_name = "FILE.conf")]
    daa_config: Option<PathBuf>,
    /// Meteorological visual range R, nmi (> 0).
    #[arg(long, value_name = "R", default_value_t = 20.0)]
    visual_range_nmi: f64,
    /// Search effectiveness β per pilot, sr⁻¹·s⁻¹ (≥ 0).
    #[arg(long, value_name = "B", default_value_t = 17000.0)]
    beta: f64,
    /// Alerted-search β, sr⁻¹·s⁻¹ (≥ 0): a responding pilot searches with it from its first
    /// DAIDALUS alert on (SimConfig::alerted_search). Default: off (β never switches).
    #[arg(long, value_name = "B")]
    beta_alerted: Option<f64>,
    /// Scan: none, uniform or weighted (expected-value mode), or a pattern with a mode suffix:
    /// uniform-gaze, weighted-gaze (2 s fixations), weighted-mean-preserving, weighted-max.
    #[arg(long, value_name = "SCAN", default_value = "none")]
    scan: String,
    /// Acquisition draw: per-step (correct) or degas-cumulative (the DEGAS quirk of a fresh
    /// uniform against the cumulative probability; sensitivity runs only).
    #[arg(long, value_enum, default_value_t = DrawArg::PerStep)]
    acquisition_draw: DrawArg,
    /// Field of view of the left seat (right seat mirrored), degrees in the observer's body
    /// frame: LEFT,RIGHT (0–180) and UP,DOWN (0–90) of the nose. Default: the study's.
    #[arg(long, value_name = "L,R,U,D", default_value = "120,80,15,17")]
    fov: String,
    /// Response delay after acquisition, s (≥ 0), counted to --delay-reference.
    #[arg(long, value_name = "S", default_value_t = 10.0)]
    delay_s: f64,
    /// What --delay-s is counted to.
    #[arg(long, value_enum, default_value_t = DelayReferenceArg::Maneuver)]
    delay_reference: DelayReferenceArg,
    /// Who sees and maneuvers.
    #[arg(long, value_enum, default_value_t = SeeArg::Both)]
    see: SeeArg,
    /// Pilot model mode.
    #[arg(long, value_enum, default_value_t = PilotMode::Stochastic)]
    pilot: PilotMode,
    /// Maneuver trigger.
    #[arg(long, value_enum, default_value_t = TriggerArg::Visual)]
    trigger: TriggerArg,
    /// Keep the track only while the target is in the field of view (the study); default: latch.
    #[arg(long)]
    track_while_in_fov: bool,
    /// Area tables: a directory of <icao>.csv, one CSV or an areas.bin pack; default: the
    /// built-in --area-source.
    #[arg(long, value_name = "DIR")]
    area_tables: Option<PathBuf>,
    /// Built-in area tables: seebeseen (ours) or degas (the DEGAS tables).
    #[arg(long, value_enum, default_value_t = AreaSourceArg::Seebeseen, conflicts_with = "area_tables")]
    area_source: AreaSourceArg,
    /// Run seed (pilot and acquisition streams, bootstrap).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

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

/// `--fov LEFT,RIGHT,UP,DOWN` (degrees) → the field of view, validated.
pub fn parse_fov(text: &str) -> anyhow::Result<FieldOfView> {
    let expected = "expected four numbers LEFT,RIGHT,UP,DOWN in degrees (left and right 0–180, up and down 0–90), \
                    e.g. 120,80,15,17";
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [l, r, u, d] = parts[..] else {
        bail!("--fov {text:?}: {} values; {expected}", parts.len());
    };
    let num = |name: &str, v: &str, max: f64| -> anyhow::Result<f64> {
        let x: f64 =
            v.parse().map_err(|_| anyhow::anyhow!("--fov {text:?}: {name} {v:?} is not a number; {expected}"))?;
        if !(x.is_finite() && (0.0..=max).contains(&x)) {
            bail!("--fov {text:?}: {name} {x} is outside 0–{max}°; {expected}");
        }
        Ok(x)
    };
    let fov = FieldOfView {
        left_deg: num("LEFT", l, 180.0)?,
        right_deg: num("RIGHT", r, 180.0)?,
        up_deg: num("UP", u, 90.0)?,
        down_deg: num("DOWN", d, 90.0)?,
    };
    fov.validate().with_context(|| format!("--fov {text:?}"))?;
    Ok(fov)
}

/// Per encounter: the aircraft classes of the file (JSONL), `None` for scripted files.
pub type Classes = Vec<[Option<String>; 2]>;

/// Reads a JSONL or DEGAS scripted encounter file (non-empty).
pub fn load_encounters(path: &Path) -> anyhow::Result<(Vec<WeightedEncounter>, Classes)> {
    let scripted = path.extension().is_some_and(|e| e == "json");
    let mut encs = Vec::new();
    let mut classes = Vec::new();
    if scripted {
        for e in read_scripted(path)? {
            encs.push(WeightedEncounter { encounter: SimEncounter::from_scripted(&e)?, weight: 1.0 });
            classes.push([None, None]);
        }
    } else {
        let (_, records) = read_encounter_file(path)?;
        for r in &records {
            encs.push(WeightedEncounter { encounter: SimEncounter::from_record(r)?, weight: r.weight });
            classes.push([0, 1].map(|i| r.aircraft.get(i).and_then(|a| a.class.clone())));
        }
    }
    if encs.is_empty() {
        bail!("{}: no encounters", path.display());
    }
    Ok((encs, classes))
}

/// The class default airframe (c172 for fixed-wing and unknown classes, r22 for rotorcraft).
fn default_type(class: Option<&str>) -> &'static str {
    default_airframe(class.unwrap_or_default())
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

/// The closed-loop configuration of a scenario and its labels.
pub struct Built {
    /// The configuration.
    pub cfg: SimConfig,
    /// Ownship airframe.
    pub own_type: String,
    /// Intruder airframe.
    pub int_type: String,
    /// DAIDALUS configuration (`builtin:noncoop` or the file path).
    pub daa_label: String,
    /// Area-table source.
    pub area_label: String,
}

/// Builds the [`SimConfig`] of a scenario (airframe defaults from the file's classes).
pub fn build_config(sc: &Scenario, classes: &Classes) -> anyhow::Result<Built> {
    if !(sc.delay_s.is_finite() && sc.delay_s >= 0.0) {
        bail!("--delay-s {}: expected a finite number ≥ 0", sc.delay_s);
    }
    if sc.visual_range_nmi.is_nan() || sc.visual_range_nmi <= 0.0 {
        bail!("--visual-range-nmi {}: expected a number > 0 (nmi)", sc.visual_range_nmi);
    }
    if !(sc.beta.is_finite() && sc.beta >= 0.0) {
        bail!("--beta {}: expected a finite number ≥ 0 (per sr per s)", sc.beta);
    }
    let fov = parse_fov(&sc.fov)?;
    Scan::from_name(&sc.scan, 2.0).with_context(|| format!("--scan {:?}", sc.scan))?;
    let class_of = |i: usize| classes.iter().find_map(|c| c[i].as_deref());
    let own_type = sc.ownship.clone().unwrap_or_else(|| default_type(class_of(0)).to_string());
    let int_type = sc.intruder.clone().unwrap_or_else(|| default_type(class_of(1)).to_string());
    let (daa, daa_label) = load_daa_config(sc.daa_config.as_deref())?;
    let lib = match &sc.area_tables {
        Some(p) => AirframeLibrary::from_path(p)?,
        None => sc.area_source.library()?,
    };
    let lookup = |t: &str| area_lookup(&lib, t).with_context(|| format!("airframe {t}"));
    // The flags as a study scenario (the value names are the experiment-file names), so `run`
    // and `study` build their closed loop in one place.
    let name = |v: Option<clap::builder::PossibleValue>| v.map(|v| v.get_name().to_string()).unwrap_or_default();
    let scenario = StudyScenario {
        visual_range_nmi: sc.visual_range_nmi,
        beta_per_sr_s: sc.beta,
        scan: sc.scan.clone(),
        fov: sc.fov.clone(),
        delay_s: sc.delay_s,
        delay_reference: name(sc.delay_reference.to_possible_value()),
        pilot: name(sc.pilot.to_possible_value()),
        see: name(sc.see.to_possible_value()),
        post_acquisition: if sc.track_while_in_fov { "track-while-in-fov" } else { "latch" }.into(),
        acquisition_draw: name(sc.acquisition_draw.to_possible_value()),
        trigger: match sc.trigger {
            TriggerArg::Visual => TriggerMode::Visual,
            TriggerArg::DaaAlert => TriggerMode::DaaAlert,
        },
        seed: sc.seed,
    };
    let mut observer = scenario.observer(fov)?;
    // Alerted search (--beta-alerted): β switches after the first DAIDALUS alert.
    observer.hazard.beta_alerted_per_sr_s = sc.beta_alerted;
    let int_area = lookup(&int_type)?;
    let mut cfg = scenario.sim_config_with(daa, observer, lookup(&own_type)?, int_area)?;
    cfg.alerted_search = sc.beta_alerted.is_some();
    Ok(Built { cfg, own_type, int_type, daa_label, area_label: lib.source_label().to_string() })
}

/// Runs `seebeseen run`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let (encs, classes) = load_encounters(&args.scenario.encounters)?;
    let Built { cfg, own_type, int_type, daa_label, area_label } = build_config(&args.scenario, &classes)?;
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
        "daa_config": daa_label,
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
