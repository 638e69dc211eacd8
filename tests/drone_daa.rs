//! A drone's detect and avoid in the closed loop (docs/simulation.md "Drone DAA"):
//! per-aircraft roles, the sensor model and the remote-pilot / automatic response. Runs on
//! built-in synthetic encounters (aircraft 0 plays the drone: the loop's behaviour, not the
//! drone's trajectory model, is under test), so it needs no reference data.
//!
//! - the shared nominal track gives the same result as flying from scratch for drone
//!   configurations (the sensor's inputs go through the track's keyed cache);
//! - a drone without DAA (sensor `none`) against a pilot who never sees it gives RR = 1 exactly;
//! - an ideal DAA (unlimited range and field of regard, every second, no latency, automatic
//!   response) gives an RR far below ASTM F3442's 0.30;
//! - the RR falls with sensor range (within the sampling error).

use std::path::Path;
use std::sync::Arc;

use seebeseen::acquisition::{HazardParams, ObserverConfig};
use seebeseen::daa::Config as DaaConfig;
use seebeseen::encounter::EncounterConfig;
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::metrics::{PairedOutcome, WellClearThresholds, risk_ratio};
use seebeseen::sim::{
    DaaEquipment, DaaResponse, Role, See, SensorModel, SensorPreset, SimConfig, SimEncounter, SimError,
};
use seebeseen::sweep::{WeightedEncounter, run_encounter, run_encounter_unshared};
use seebeseen::tables::{AreaTable, AzElGrid};

fn synthetic(seed: u64, n: u64) -> Vec<WeightedEncounter> {
    let g = EncounterConfig::builtin_synthetic().resolve(Path::new("builtin"), &[], None).unwrap();
    let (records, _) = g.generate(seed, 1..=n, &|| {}).unwrap();
    records
        .iter()
        .map(|r| WeightedEncounter { encounter: SimEncounter::from_record(r).unwrap(), weight: r.weight })
        .collect()
}

fn area(a_ft2: f64) -> Arc<AreaLookup> {
    let g = AzElGrid::default();
    Arc::new(AreaLookup::new(&AreaTable::new(g, g.cells().map(|_| a_ft2).collect()).unwrap(), PoleRows::RowMean))
}

/// The drone's DAIDALUS: DO-365A's DWC Phase II alerter.
fn drone_daa() -> Arc<DaaConfig> {
    Arc::new(DaaConfig::builtin_do365a().with_only_alerter(2).expect("Phase II alerter"))
}

/// Aircraft 0 a drone with `sensor` and `response`, aircraft 1 a crewed pilot with β (area of
/// the drone 2 ft²); the study's see-and-avoid setup otherwise.
fn drone_config(sensor: SensorModel, response: DaaResponse, delay_s: f64, beta: f64) -> SimConfig {
    let observer = ObserverConfig {
        hazard: HazardParams { beta_per_sr_s: beta, visual_range_nmi: 5.0, ..Default::default() },
        ..ObserverConfig::default()
    };
    let mut cfg = SimConfig::see_and_avoid(Arc::new(DaaConfig::builtin_noncoop()), observer, [area(2.0), area(150.0)]);
    cfg.roles = [Role::Daa, Role::Pilot];
    cfg.visual[0] = None;
    let mut eq = DaaEquipment::remote_pilot(drone_daa(), sensor);
    eq.response = response;
    eq.delay_s = delay_s;
    cfg.drone = Some(Arc::new(eq));
    cfg.seed = 7;
    cfg
}

/// (RR, σ of RR, NMACs in the nominal runs) over `encs`.
fn rr(cfg: &SimConfig, encs: &[WeightedEncounter]) -> (f64, f64, usize) {
    let th = WellClearThresholds::DEFAULT;
    let pairs: Vec<PairedOutcome> = encs
        .iter()
        .map(|e| {
            let o = run_encounter(cfg, e, th).expect("run");
            PairedOutcome {
                weight: o.weight,
                mitigated: o.mitigated.outcome.common.nmac,
                nominal: o.nominal.outcome.common.nmac,
            }
        })
        .collect();
    let r = risk_ratio(&pairs).expect("some NMACs");
    (r.ratio, r.sigma, r.count_nominal)
}

#[test]
fn drone_runs_on_the_shared_track_equal_runs_from_scratch() {
    let th = WellClearThresholds::DEFAULT;
    let radar = SensorModel::preset(SensorPreset::Radar);
    let configs = [
        drone_config(radar, DaaResponse::RemotePilot, 10.0, 17000.0),
        drone_config(SensorModel::ideal(), DaaResponse::Automatic, 0.0, 17000.0),
        drone_config(SensorModel { update_period_s: 3.0, latency_s: 2.0, ..radar }, DaaResponse::RemotePilot, 5.0, 0.0),
        drone_config(SensorModel { range_nmi: 0.8, ..radar }, DaaResponse::RemotePilot, 15.0, 40000.0),
    ];
    let (mut maneuvered, mut quiet) = (0, 0);
    for e in &synthetic(3, 40) {
        for (c, cfg) in configs.iter().enumerate() {
            let got = run_encounter(cfg, e, th).expect("shared");
            let want = run_encounter_unshared(cfg, e, th).expect("scratch");
            assert_eq!(got, want, "encounter {} config {c}", e.encounter.id);
            if got.mitigated.outcome.alerts.maneuver { maneuvered += 1 } else { quiet += 1 }
        }
    }
    assert!(maneuvered > 20 && quiet > 10, "{maneuvered} runs maneuvered, {quiet} did not");
}

#[test]
fn no_daa_and_an_unseeing_pilot_give_rr_one_exactly() {
    let encs = synthetic(5, 300);
    let none = SensorModel::preset(SensorPreset::None);
    let (r, _, n) = rr(&drone_config(none, DaaResponse::RemotePilot, 10.0, 0.0), &encs);
    println!("sensor none, β = 0: RR = {r} over {n} nominal NMACs");
    assert!(n >= 10, "only {n} nominal NMACs");
    assert_eq!(r, 1.0);
    // The crewed aircraft switched off by its role, the drone by its sensor: the same.
    let mut off = drone_config(none, DaaResponse::RemotePilot, 10.0, 17000.0);
    off.roles[1] = Role::Off;
    assert_eq!(rr(&off, &encs).0, 1.0);
}

#[test]
fn an_ideal_daa_is_far_below_the_astm_limit_and_rr_falls_with_sensor_range() {
    let encs = synthetic(5, 600);
    let mut ideal = drone_config(SensorModel::ideal(), DaaResponse::Automatic, 0.0, 0.0);
    ideal.see = See::Own;
    let (r_ideal, s_ideal, n) = rr(&ideal, &encs);
    println!("ideal DAA (unlimited, no delay, automatic), drone only: RR = {r_ideal:.4} ± {s_ideal:.4} ({n} NMACs)");
    // DWC Phase II's small volume (1500 ft, 450 ft) leaves some late, induced NMACs here: the
    // synthetic "drone" flies at crewed speeds. Far below the limit means beyond 2 σ.
    assert!(r_ideal + 2.0 * s_ideal < 0.30, "ideal DAA RR {r_ideal} ± {s_ideal}");
    let radar = SensorModel::preset(SensorPreset::Radar);
    let mut last: Option<(f64, f64)> = None;
    for range_nmi in [0.25, 0.5, 1.0, 2.0, 4.0] {
        let mut cfg = drone_config(SensorModel { range_nmi, ..radar }, DaaResponse::RemotePilot, 5.0, 0.0);
        cfg.see = See::Own;
        let (r, s, _) = rr(&cfg, &encs);
        println!("sensor range {range_nmi} nmi, delay 5 s: RR = {r:.4} ± {s:.4}");
        if let Some((r0, s0)) = last {
            // Paired runs on the same encounters: allow 2 σ of the two estimates.
            assert!(r <= r0 + 2.0 * (s * s + s0 * s0).sqrt(), "RR rose from {r0} to {r} at {range_nmi} nmi");
        }
        last = Some((r, s));
    }
    let (r_far, _) = last.unwrap();
    assert!(r_far < 0.5, "4 nmi radar RR {r_far}");
}

#[test]
fn a_daa_role_without_equipment_is_an_error() {
    let mut cfg = drone_config(SensorModel::ideal(), DaaResponse::Automatic, 0.0, 0.0);
    cfg.drone = None;
    let e = &synthetic(1, 1)[0];
    let err = run_encounter(&cfg, e, WellClearThresholds::DEFAULT).unwrap_err();
    assert_eq!(err, SimError::NoDaaEquipment { aircraft: 0 });
}
