//! The results directory (docs/study.md, "Results directory"): per-encounter rows,
//! per-configuration ratios recomputed from them, `configurations.csv`,
//! `encounters/<config_id>.csv`, `failures.csv`, `manifest.json`. Numbers are Rust `{}` of f64
//! (shortest round-trip form), `NaN` when undefined; booleans 0/1. Everything here is
//! deterministic.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::StudyError;
use super::grid::Configuration;
use super::rows::{
    CONFIGURATION_COLUMNS, ConfigurationRow, ENCOUNTER_COLUMNS, EncounterRow, FAILURE_COLUMNS, RowError, from_lines,
    header, to_line,
};
use crate::io::atomic_write;
use crate::metrics::{BootstrapConfig, PairedOutcome, RunOutcome, bootstrap_split_ci, risk_ratio};
use crate::rng::{fnv1a64, splitmix64};
use crate::sweep::RunResult;

/// One encounter set as run (manifest entry).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SetPlan {
    /// Set name.
    pub name: String,
    /// Id prefix.
    pub short: String,
    /// `synthetic` or `mit-ll`.
    pub source: String,
    /// Model files (name, sha256).
    pub model_files: Vec<(String, String)>,
    /// Model files taken from the copies embedded in the binary (names; empty when every model
    /// file was read from disk, and for synthetic sets).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub embedded_models: Vec<String>,
    /// Encounters (ids 1..=count).
    pub count: u64,
    /// sha256 of the resolved encounter config.
    pub config_sha256: String,
}

/// Everything the final files need besides the rows (`chunks/plan.json`; identical in every
/// shard of one experiment).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// sha256 of the normalised experiment TOML.
    pub experiment_sha256: String,
    /// Experiment seed.
    pub seed: u64,
    /// Bootstrap resamples.
    pub bootstrap_resamples: usize,
    /// Encounters per chunk.
    pub chunk_encounters: u64,
    /// Sets.
    pub sets: Vec<SetPlan>,
    /// Area sources (name, label).
    pub area_sources: Vec<(String, String)>,
    /// Where each airframe's table came from, per area source: name → designator → origin
    /// (CSV file, pack or `builtin:seebeseen` / `builtin:degas`); manifest `airframe_tables`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub airframe_tables: BTreeMap<String, BTreeMap<String, String>>,
    /// DAIDALUS configuration label (`builtin:noncoop` or the file).
    pub daa_config: String,
    /// The drones' DAIDALUS configuration label (`builtin:do365a#2`), when a set has a `daa`
    /// role.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drone_daa_config: Option<String>,
    /// The grid.
    pub configurations: Vec<Configuration>,
}

impl Plan {
    /// Indices (into `configurations`) of the configurations of set `s`, in plan order.
    pub fn configs_of(&self, s: usize) -> Vec<usize> {
        (0..self.configurations.len()).filter(|&k| self.configurations[k].set == s).collect()
    }
}

fn opt(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::NAN)
}

/// One `encounters/<config_id>.csv` row ([`EncounterRow`]).
pub fn encounter_row(id: u64, weight: f64, nominal: &RunOutcome, mitigated: &RunResult) -> EncounterRow {
    let (n, m) = (&nominal.common, &mitigated.outcome.common);
    let [own, int] = &mitigated.acquisition;
    EncounterRow {
        encounter_id: id,
        weight,
        nom_nmac: n.nmac,
        mit_nmac: m.nmac,
        nom_hmd_ft: n.hmd_ft,
        nom_vmd_ft: n.vmd_ft,
        nom_tca_s: n.tca_s,
        mit_hmd_ft: m.hmd_ft,
        mit_vmd_ft: m.vmd_ft,
        mit_tca_s: m.tca_s,
        nom_lowc: nominal.well_clear.lowc,
        mit_lowc: mitigated.outcome.well_clear.lowc,
        own_acquired: own.acquired,
        own_t_acq_s: opt(own.t_acquisitions_s.first().copied()),
        int_acquired: int.acquired,
        int_t_acq_s: opt(int.t_acquisitions_s.first().copied()),
        own_t_maneuver_s: opt(own.t_first_maneuver_s),
        int_t_maneuver_s: opt(int.t_first_maneuver_s),
    }
}

/// Acquired before the nominal TCA (NaN times compare false).
fn before_tca(t_s: f64, r: &EncounterRow) -> bool {
    t_s < r.nom_tca_s
}

/// The bootstrap seed of a configuration: keyed by the experiment seed and the configuration
/// id only (never by shard or thread).
pub fn bootstrap_seed(seed: u64, config_id: &str) -> u64 {
    splitmix64(seed ^ fnv1a64(config_id.as_bytes()))
}

/// A `configurations.csv` row from the configuration's encounter rows (CSV lines).
fn configuration_row(
    plan: &Plan,
    c: &Configuration,
    rows: &[String],
    n_failed: usize,
) -> Result<ConfigurationRow, RowError> {
    let columns = header(ENCOUNTER_COLUMNS);
    let facts: Vec<EncounterRow> = from_lines(rows, &columns)?;
    let pairs = |m: fn(&EncounterRow) -> bool, n: fn(&EncounterRow) -> bool| -> Vec<PairedOutcome> {
        facts.iter().map(|f| PairedOutcome { weight: f.weight, mitigated: m(f), nominal: n(f) }).collect()
    };
    let nmac = pairs(|f| f.mit_nmac, |f| f.nom_nmac);
    let boot = BootstrapConfig {
        resamples: plan.bootstrap_resamples,
        seed: bootstrap_seed(plan.seed, &c.id),
        ..Default::default()
    };
    let est = risk_ratio(&nmac).ok();
    let nan = (f64::NAN, f64::NAN);
    let [(rr_lo, rr_hi), (un_lo, un_hi), (in_lo, in_hi)] = match est {
        Some(_) => bootstrap_split_ci(&nmac, &boot)
            .map_or([nan; 3], |s| [s.ratio, s.unresolved, s.induced].map(|ci| (ci.lo, ci.hi))),
        None => [nan; 3],
    };
    let lowc = risk_ratio(&pairs(|f| f.mit_lowc, |f| f.nom_lowc)).map_or(f64::NAN, |e| e.ratio);
    let sw: f64 = facts.iter().map(|f| f.weight).sum();
    let p_acq = |sel: fn(&EncounterRow) -> bool| {
        if sw > 0.0 { facts.iter().filter(|f| sel(f)).map(|f| f.weight).sum::<f64>() / sw } else { f64::NAN }
    };
    // `+ 0.0` turns the −0 of empty f64 sums into 0.
    let g = |f: fn(&crate::metrics::RatioEstimate) -> f64| est.as_ref().map_or(f64::NAN, f) + 0.0;
    let count = |sel: fn(&EncounterRow) -> bool| facts.iter().filter(|f| sel(f)).count() as f64;
    Ok(ConfigurationRow {
        config_id: c.id.clone(),
        encounter_set: c.encounter_set.clone(),
        area_source: c.area_source.clone(),
        ownship: c.ownship.clone(),
        intruder: c.intruder.clone(),
        visual_range_nmi: c.visual_range_nmi,
        beta_per_sr_s: c.beta_per_sr_s,
        scan: c.scan,
        fov: c.fov,
        delay_s: c.delay_s,
        pilot: c.pilot,
        see: c.see,
        post_acquisition: Some(c.post_acquisition),
        n_encounters: facts.len() as f64,
        n_failed: n_failed as f64,
        n_nominal_nmac: count(|f| f.nom_nmac),
        n_mitigated_nmac: count(|f| f.mit_nmac),
        rr: g(|e| e.ratio),
        rr_unresolved: g(|e| e.unresolved),
        rr_induced: g(|e| e.induced),
        rr_sigma: g(|e| e.sigma),
        rr_ci_lo: rr_lo + 0.0,
        rr_ci_hi: rr_hi + 0.0,
        unresolved_ci_lo: un_lo + 0.0,
        unresolved_ci_hi: un_hi + 0.0,
        induced_ci_lo: in_lo + 0.0,
        induced_ci_hi: in_hi + 0.0,
        lowc_ratio: lowc + 0.0,
        p_acq_own: p_acq(|f| before_tca(f.own_t_acq_s, f)) + 0.0,
        p_acq_int: p_acq(|f| before_tca(f.int_t_acq_s, f)) + 0.0,
        acquisition_draw: Some(c.acquisition_draw),
        delay_reference: Some(c.delay_reference),
        own_role: Some(c.roles[0]),
        int_role: Some(c.roles[1]),
        sensor_range_nmi: c.sensor_range_nmi,
        daa_delay_s: c.daa_delay_s,
        extra: Default::default(),
    })
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() }
}

/// Writes the §2 files (except `experiment.toml`, `timing.json`) into `out` from the rows of
/// every configuration (`rows[k]` = configuration k's rows in id order) and the failures
/// (config id, encounter id, reason). Returns the number of failure rows.
pub fn write_results(
    out: &Path,
    plan: &Plan,
    rows: &[Vec<String>],
    failures: &[super::chunks::Failure],
    nominal_runs: u64,
) -> Result<usize, StudyError> {
    let enc_dir = out.join("encounters");
    std::fs::create_dir_all(&enc_dir).map_err(|e| crate::io::with_path(e, &enc_dir))?;
    let lines: Vec<Result<String, StudyError>> = plan
        .configurations
        .par_iter()
        .zip(rows.par_iter())
        .map(|(c, r)| {
            let n_failed = failures.iter().filter(|f| f.0 == c.id).count();
            configuration_row(plan, c, r, n_failed)
                .and_then(|row| to_line(&row))
                .map_err(|source| StudyError::Row { id: c.id.clone(), source: Box::new(source) })
        })
        .collect();
    let mut conf = format!("{CONFIGURATION_COLUMNS}\n");
    for l in lines {
        conf.push_str(&l?);
        conf.push('\n');
    }
    for (c, r) in plan.configurations.iter().zip(rows) {
        let mut s = String::with_capacity(ENCOUNTER_COLUMNS.len() + 1 + r.iter().map(|x| x.len() + 1).sum::<usize>());
        s.push_str(ENCOUNTER_COLUMNS);
        s.push('\n');
        for x in r {
            s.push_str(x);
            s.push('\n');
        }
        atomic_write(&enc_dir.join(format!("{}.csv", c.id)), s.as_bytes())?;
    }
    atomic_write(&out.join("configurations.csv"), conf.as_bytes())?;
    let mut fail = format!("{FAILURE_COLUMNS}\n");
    for (c, e, r) in failures {
        let _ = writeln!(fail, "{c},{e},{}", csv_field(r));
    }
    atomic_write(&out.join("failures.csv"), fail.as_bytes())?;
    let manifest = serde_json::json!({
        "tool": "seebeseen",
        "version": env!("CARGO_PKG_VERSION"),
        "experiment_sha256": plan.experiment_sha256,
        "seed": plan.seed,
        "bootstrap_resamples": plan.bootstrap_resamples,
        "encounter_sets": plan.sets.iter().map(|s| serde_json::json!({
            "name": s.name,
            "source": s.source,
            "model_files": s.model_files.iter().map(|(p, h)| serde_json::json!({
                "path": p,
                "sha256": h,
                "embedded": s.embedded_models.contains(p),
            })).collect::<Vec<_>>(),
            "count": s.count,
            "config_sha256": s.config_sha256,
        })).collect::<Vec<_>>(),
        "area_sources": plan.area_sources.iter().map(|(n, l)| serde_json::json!({"name": n, "label": l})).collect::<Vec<_>>(),
        "airframe_tables": plan.airframe_tables,
        "daa_config": plan.daa_config,
        "configurations": plan.configurations.len(),
        "nominal_runs": nominal_runs,
        "failures": failures.len(),
    });
    let text = serde_json::to_string_pretty(&manifest).map_err(StudyError::Json)?;
    atomic_write(&out.join("manifest.json"), format!("{text}\n").as_bytes())?;
    Ok(failures.len())
}
