//! The scenario flags shared by `seebeseen run` and `seebeseen trace` ([`Scenario`]): typed
//! values parsed by their types (`FromStr`, with the accepted names listed by `--help` and
//! in errors), numbers carrying their unit in the flag name (`--beta` stays an alias of
//! `--beta-per-sr-s`), and the one closed-loop construction ([`build_config`], through the
//! study's [`StudyScenario`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use seebeseen::acquisition::{Draw, Fov, PostAcquisition, ScanPreset, limits};
use seebeseen::encounter::{read_encounter_file, read_scripted};
use seebeseen::pilot::PilotMode;
use seebeseen::sim::{DelayReference, See, SimConfig, SimEncounter, TriggerMode};
use seebeseen::study::scenario::{Scenario as StudyScenario, area_lookup, load_daa_config};
use seebeseen::study::{default_airframe, is_drone_class};
use seebeseen::sweep::WeightedEncounter;
use seebeseen::tables::{AirframeLibrary, LibraryError};

use super::choice::choice;
use super::drone::DroneArgs;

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
    pub fn library(self) -> Result<AirframeLibrary, LibraryError> {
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
    /// Meteorological visual range R, nmi (> 0; `inf` = no attenuation and no R cap).
    #[arg(long, value_name = "R", default_value_t = limits::DEFAULT_VISUAL_RANGE_NMI)]
    visual_range_nmi: f64,
    /// Search effectiveness β per pilot, sr⁻¹·s⁻¹ (finite, ≥ 0).
    #[arg(long, visible_alias = "beta", value_name = "B", default_value_t = limits::DEFAULT_BETA_PER_SR_S)]
    beta_per_sr_s: f64,
    /// Alerted-search β, sr⁻¹·s⁻¹ (finite, ≥ 0): a responding pilot searches with it from its
    /// first DAIDALUS alert on (SimConfig::alerted_search). Default: off (β never switches).
    #[arg(long, visible_alias = "beta-alerted", value_name = "B")]
    beta_alerted_per_sr_s: Option<f64>,
    /// Scan: none, uniform or weighted (expected-value mode), or a pattern with a mode suffix:
    /// uniform-gaze, weighted-gaze (2 s fixations), weighted-mean-preserving, weighted-max.
    #[arg(long, value_name = "SCAN", default_value_t = ScanPreset::None, value_parser = choice::<ScanPreset>(ScanPreset::NAMES))]
    scan: ScanPreset,
    /// Acquisition draw: per-step (correct) or degas-cumulative (the DEGAS quirk of a fresh
    /// uniform against the cumulative probability; sensitivity runs only).
    #[arg(long, value_name = "DRAW", default_value_t = Draw::PerStep, value_parser = choice::<Draw>(Draw::NAMES))]
    acquisition_draw: Draw,
    /// Field of view of the left seat (right seat mirrored), degrees in the observer's body
    /// frame: LEFT,RIGHT (0–180) and UP,DOWN (0–90) of the nose, or a preset: study
    /// (120,80,15,17), degas (110,90,35,20), unlimited. Default: the study's.
    #[arg(long, value_name = "L,R,U,D", default_value = "120,80,15,17")]
    fov: Fov,
    /// Response delay after acquisition, s (finite, ≥ 0), counted to --delay-reference.
    #[arg(long, value_name = "S", default_value_t = SimConfig::DEFAULT_RESPONSE_DELAY_S)]
    delay_s: f64,
    /// What --delay-s is counted to: maneuver (acquisition → first change in the commanded
    /// dynamics, the study) or pilot-output (→ the pilot block's trigger tick, as DEGAS counts
    /// pilot delays; the dynamics follow one rate-transition second later).
    #[arg(long, value_name = "REF", default_value_t = DelayReference::Maneuver, value_parser = choice::<DelayReference>(DelayReference::NAMES))]
    delay_reference: DelayReference,
    /// Who sees and maneuvers: none (mitigated = nominal), own, int or both.
    #[arg(long, value_name = "WHO", default_value_t = See::Both, value_parser = choice::<See>(See::NAMES))]
    see: See,
    /// Pilot model mode: stochastic (R6.1 stochastic delays, updates and magnitudes; the study)
    /// or deterministic (R6.1 `noBufferMode`).
    #[arg(long, value_name = "MODE", default_value_t = PilotMode::Stochastic, value_parser = choice::<PilotMode>(PilotMode::NAMES))]
    pilot: PilotMode,
    /// Maneuver trigger: visual (acquisition + --delay-s, the study) or daa-alert (filtered
    /// DAIDALUS alert with the pilot model's own delays, DEGAS reference).
    #[arg(long, value_name = "TRIGGER", default_value_t = TriggerMode::Visual, value_parser = choice::<TriggerMode>(TriggerMode::NAMES))]
    trigger: TriggerMode,
    /// Keep the track only while the target is in the field of view (the study); default: latch.
    #[arg(long)]
    track_while_in_fov: bool,
    /// Area tables: a directory of <icao>.csv, one CSV or an areas.bin pack, layered over the
    /// built-in --area-source: a type in it overrides the built-in type of the same name, every
    /// other type comes from --area-source (summary.json `airframe_tables` says which).
    #[arg(long, value_name = "DIR")]
    area_tables: Option<PathBuf>,
    /// Use only the --area-tables tables, not layered over a built-in set (a type missing
    /// there is an error).
    #[arg(long, requires = "area_tables", conflicts_with = "area_source")]
    area_tables_only: bool,
    /// Built-in area tables: seebeseen (ours) or degas (the DEGAS tables); --area-tables
    /// layers over them.
    #[arg(long, value_enum, default_value_t = AreaSourceArg::Seebeseen)]
    area_source: AreaSourceArg,
    /// Run seed (pilot and acquisition streams, bootstrap).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Roles and the drone's DAA.
    #[command(flatten)]
    #[serde(flatten)]
    pub drone: DroneArgs,
}

impl Scenario {
    /// The flags as a study scenario, validated by each parameter's rule (an error names the
    /// flag: `--beta-per-sr-s NaN: expected finite β ≥ 0 sr⁻¹·s⁻¹`), and the label of the
    /// drone's DAIDALUS configuration when an aircraft has the `daa` role. `drone[i]`:
    /// aircraft i flies a drone (its default role is `daa`).
    pub fn study_scenario(&self, drone: [bool; 2]) -> anyhow::Result<(StudyScenario, Option<String>)> {
        let roles = self.drone.roles(drone);
        let (equipment, drone_label) = self.drone.equipment(roles)?.unzip();
        let scenario = StudyScenario {
            visual_range_nmi: self.visual_range_nmi,
            beta_per_sr_s: self.beta_per_sr_s,
            beta_alerted_per_sr_s: self.beta_alerted_per_sr_s,
            scan: self.scan,
            fov: self.fov,
            delay_s: self.delay_s,
            delay_reference: self.delay_reference,
            pilot: self.pilot,
            see: self.see,
            post_acquisition: if self.track_while_in_fov {
                PostAcquisition::TrackWhileInFov
            } else {
                PostAcquisition::Latch
            },
            acquisition_draw: self.acquisition_draw,
            trigger: self.trigger,
            seed: self.seed,
            roles,
            drone: equipment,
        };
        if let Err(e) = scenario.validate() {
            // Every rule's key is its flag with `-` for `_`.
            bail!("--{} {}: expected {}", e.key.replace('_', "-"), e.value, e.expected);
        }
        Ok((scenario, drone_label))
    }

    /// The area tables: --area-tables layered over --area-source (or alone with
    /// --area-tables-only), else the built-in --area-source.
    fn area_library(&self) -> Result<AirframeLibrary, LibraryError> {
        match &self.area_tables {
            Some(p) if self.area_tables_only => AirframeLibrary::from_path(p),
            Some(p) => Ok(AirframeLibrary::from_path(p)?.layered_over(self.area_source.library()?)),
            None => self.area_source.library(),
        }
    }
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
    /// The drone DAA's configuration (`<config>#<alerter>`) when an aircraft has the `daa` role.
    pub drone_label: Option<String>,
    /// Area-table source (a layered set names every layer, top first).
    pub area_label: String,
    /// Where each airframe's table came from: designator → CSV file, pack or `builtin:…`
    /// ([`AirframeLibrary::origin`]).
    pub area_origins: BTreeMap<String, String>,
}

/// Builds the [`SimConfig`] of a scenario (airframe defaults from the file's classes).
pub fn build_config(sc: &Scenario, classes: &Classes) -> anyhow::Result<Built> {
    let class_of = |i: usize| classes.iter().find_map(|c| c[i].as_deref());
    let (scenario, drone_label) = sc.study_scenario([0, 1].map(|i| class_of(i).is_some_and(is_drone_class)))?;
    let own_type = sc.ownship.clone().unwrap_or_else(|| default_type(class_of(0)).to_string());
    let int_type = sc.intruder.clone().unwrap_or_else(|| default_type(class_of(1)).to_string());
    let (daa, daa_label) = load_daa_config(sc.daa_config.as_deref())?;
    let lib = sc.area_library()?;
    let lookup = |t: &str| area_lookup(&lib, t).with_context(|| format!("airframe {t}"));
    let int_area = lookup(&int_type)?;
    let cfg = scenario.sim_config(daa, lookup(&own_type)?, int_area)?;
    let area_origins = [&own_type, &int_type]
        .into_iter()
        .filter_map(|t| Some((t.trim().to_ascii_lowercase(), lib.origin(t)?.to_string())))
        .collect();
    let area_label = lib.source_label().to_string();
    Ok(Built { cfg, own_type, int_type, daa_label, drone_label, area_label, area_origins })
}
