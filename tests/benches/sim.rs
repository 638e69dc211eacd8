//! Closed-loop speed (docs/simulation.md, "Speed"): `cargo bench --bench sim`.
//!
//! Inputs (no files needed): the built-in synthetic fixed-wing set (`EncounterConfig::
//! builtin_synthetic`, seed 1, 220 s encounters), the built-in noncoop DAIDALUS configuration,
//! the c172 area table of the built-in library for both aircraft (a uniform 150 ft² table when
//! the library is not embedded). The study setting: both pilots see, stochastic pilot, visual
//! trigger, R 3 nmi, β 8500, weighted scan, study FOV, 10 s delay.
//!
//! * `sweep` (1 / 2 threads): `sweep::run_all` (nominal + mitigated per encounter, shared
//!   nominal track) — encounters/s.
//! * `sweep_unshared` (2 threads): both runs flown from scratch (`run_encounter_unshared`).
//! * `study_loop` (1 / 2 threads): per encounter one `run_nominal` + 32 configurations
//!   (R {2,3,4,5} nmi × β {4250,8500,12500,17000} × scan {none, weighted}) of `run_mitigated` —
//!   encounters/s, each encounter counting once with its 32 configurations.
//! * breakdown on one thread: `nominal_dynamics` (both aircraft, no observers, no DAIDALUS),
//!   `nominal_observers` (+ two Andrews observers), `nominal_track` (dynamics + looks + raw
//!   alerts of both aircraft), `mitigated_scratch` (the full mitigated loop), `mitigated_on_track`
//!   (the mitigated run reusing the track).
//! * drone against crewed on the same encounters: `sweep_drone` (1 / 2 threads, as `sweep`) and
//!   `mitigated_drone_scratch` (as `mitigated_scratch`) with the ownship a `mavic3` drone with
//!   the default DAA (`builtin:do365a` alerter 2, radar sensor 2 nmi, remote pilot 10 s) and
//!   the intruder a crewed pilot looking at the drone's table.

use std::path::Path;
use std::sync::Arc;

use divan::counter::ItemsCount;
use seebeseen::acquisition::{HazardParams, ObserverConfig, Scan};
use seebeseen::daa::Config as DaaConfig;
use seebeseen::encounter::EncounterConfig;
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::metrics::WellClearThresholds;
use seebeseen::pilot::{PilotConfig, PilotParams, Trigger};
use seebeseen::sim::{
    DaaEquipment, NominalTrack, Role, RunMode, RunPlan, See, SensorModel, SensorPreset, SimConfig, SimEncounter,
    StepRecord, TriggerMode, VisualSetup, run, run_planned,
};
use seebeseen::sweep::{WeightedEncounter, run_all, run_encounter_unshared, run_mitigated, run_nominal};
use seebeseen::tables::{AirframeLibrary, AreaTable, AzElGrid};

const N: usize = 100;

fn main() {
    divan::main();
}

fn area() -> Arc<AreaLookup> {
    area_of("c172", 150.0)
}

/// The built-in table of `icao`, or a uniform table of `fallback_ft2` without the library.
fn area_of(icao: &str, fallback_ft2: f64) -> Arc<AreaLookup> {
    match AirframeLibrary::builtin().ok().and_then(|lib| lib.get(icao).ok().cloned()) {
        Some(t) => Arc::new(AreaLookup::new(&t, PoleRows::RowMean)),
        None => {
            let g = AzElGrid::default();
            let t = AreaTable::new(g, g.cells().map(|_| fallback_ft2).collect()).expect("table");
            Arc::new(AreaLookup::new(&t, PoleRows::RowMean))
        }
    }
}

fn study_config(r_nmi: f64, beta: f64, scan: &str, visual: bool) -> SimConfig {
    let mut cfg = SimConfig::degas_integration_test(Arc::new(DaaConfig::builtin_noncoop()));
    cfg.pilot = PilotConfig::new(PilotParams::stochastic()).with_trigger(Trigger::Visual);
    cfg.trigger = TriggerMode::Visual;
    cfg.see = See::Both;
    cfg.seed = 1;
    if visual {
        let observer = ObserverConfig {
            hazard: HazardParams { beta_per_sr_s: beta, visual_range_nmi: r_nmi, ..Default::default() },
            scan: Scan::from_names(scan, "expected", 2.0).expect("scan"),
            ..ObserverConfig::default()
        };
        let a = area();
        cfg.visual = [
            Some(VisualSetup { observer: observer.clone(), target_area: a.clone() }),
            Some(VisualSetup { observer, target_area: a }),
        ];
    }
    cfg
}

/// [`study_config`] with the ownship a `mavic3` drone with the default DAA and the intruder
/// a crewed pilot who looks at the drone.
fn drone_config() -> SimConfig {
    let mut cfg = study_config(3.0, 8500.0, "weighted", true);
    let daa = DaaConfig::builtin_do365a().with_only_alerter(2).expect("alerter 2");
    cfg.roles = [Role::Daa, Role::Pilot];
    cfg.drone = Some(Arc::new(DaaEquipment::remote_pilot(Arc::new(daa), SensorModel::preset(SensorPreset::Radar))));
    cfg.visual[0] = None;
    if let Some(v) = cfg.visual[1].as_mut() {
        v.target_area = area_of("mavic3", 0.3);
    }
    cfg
}

fn encounters() -> Vec<WeightedEncounter> {
    let g = EncounterConfig::builtin_synthetic().resolve(Path::new("builtin"), &[], None).expect("synthetic");
    let (records, _) = g.generate(1, 1..=N as u64, &|| {}).expect("generate");
    records
        .iter()
        .map(|r| WeightedEncounter { encounter: SimEncounter::from_record(r).expect("encounter"), weight: r.weight })
        .collect()
}

fn study_configs() -> Vec<SimConfig> {
    let mut out = Vec::new();
    for r in [2.0, 3.0, 4.0, 5.0] {
        for beta in [4250.0, 8500.0, 12500.0, 17000.0] {
            for scan in ["none", "weighted"] {
                out.push(study_config(r, beta, scan, true));
            }
        }
    }
    out
}

fn fly_all(cfg: &SimConfig, encs: &[WeightedEncounter], mode: RunMode) -> usize {
    encs.iter().map(|e| run(cfg, &e.encounter, mode, |r| _ = divan::black_box(r)).map_or(0, |s| s.steps)).sum()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool")
}

#[divan::bench(args = [1, 2], sample_count = 5)]
fn sweep(b: divan::Bencher, threads: usize) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    let pool = pool(threads);
    b.counter(ItemsCount::new(N))
        .bench(|| pool.install(|| run_all(&cfg, &encs, WellClearThresholds::DEFAULT, || {})).outcomes.len());
}

#[divan::bench(sample_count = 5)]
fn sweep_unshared(b: divan::Bencher) {
    use rayon::prelude::*;
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    let pool = pool(2);
    b.counter(ItemsCount::new(N)).bench(|| {
        pool.install(|| {
            encs.par_iter().filter(|e| run_encounter_unshared(&cfg, e, WellClearThresholds::DEFAULT).is_ok()).count()
        })
    });
}

#[divan::bench(args = [1, 2], sample_count = 3)]
fn study_loop(b: divan::Bencher, threads: usize) {
    use rayon::prelude::*;
    let (cfgs, encs) = (study_configs(), encounters());
    let th = WellClearThresholds::DEFAULT;
    let pool = pool(threads);
    b.counter(ItemsCount::new(N)).bench(|| {
        pool.install(|| {
            encs.par_iter()
                .map(|e| {
                    let Ok(nom) = run_nominal(&cfgs[0], &e.encounter, th) else { return 0 };
                    cfgs.iter().filter(|c| run_mitigated(c, &e.encounter, &nom, th).is_ok()).count()
                })
                .sum::<usize>()
        })
    });
}

#[divan::bench(sample_count = 5)]
fn nominal_dynamics(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", false), encounters());
    b.counter(ItemsCount::new(N)).bench(|| fly_all(&cfg, &encs, RunMode::Nominal));
}

#[divan::bench(sample_count = 5)]
fn nominal_observers(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    b.counter(ItemsCount::new(N)).bench(|| fly_all(&cfg, &encs, RunMode::Nominal));
}

#[divan::bench(sample_count = 5)]
fn nominal_track(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    b.counter(ItemsCount::new(N)).bench(|| {
        encs.iter().filter_map(|e| NominalTrack::fly(&cfg, &e.encounter).ok()).map(|t| t.len()).sum::<usize>()
    });
}

#[divan::bench(sample_count = 5)]
fn mitigated_scratch(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    b.counter(ItemsCount::new(N)).bench(|| fly_all(&cfg, &encs, RunMode::Mitigated));
}

/// Flies every encounter mitigated on its track; the total of steps flown.
fn mitigated_steps(cfg: &SimConfig, encs: &[WeightedEncounter], tracks: &[NominalTrack]) -> usize {
    encs.iter()
        .zip(tracks)
        .map(|(e, t)| {
            run_planned(cfg, &e.encounter, RunMode::Mitigated, RunPlan::OnTrack(t), &mut |r: &StepRecord| {
                _ = divan::black_box(r)
            })
            .map_or(0, |s| s.steps)
        })
        .sum()
}

#[divan::bench(sample_count = 5)]
fn mitigated_on_track(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    let tracks: Vec<NominalTrack> =
        encs.iter().map(|e| NominalTrack::fly(&cfg, &e.encounter).expect("track")).collect();
    b.counter(ItemsCount::new(N)).bench(|| mitigated_steps(&cfg, &encs, &tracks));
}

/// `mitigated_on_track` on fresh clones of the tracks (cloned outside the timing): a clone
/// starts with empty DAIDALUS / area caches, so no sample reuses the answers of an earlier
/// sample (in `mitigated_on_track` every sample after the first replays cached answers).
#[divan::bench(sample_count = 5)]
fn mitigated_on_fresh_track(b: divan::Bencher) {
    let (cfg, encs) = (study_config(3.0, 8500.0, "weighted", true), encounters());
    let tracks: Vec<NominalTrack> =
        encs.iter().map(|e| NominalTrack::fly(&cfg, &e.encounter).expect("track")).collect();
    b.counter(ItemsCount::new(N))
        .with_inputs(|| tracks.clone())
        .bench_local_values(|tracks| mitigated_steps(&cfg, &encs, &tracks));
}

#[divan::bench(args = [1, 2], sample_count = 5)]
fn sweep_drone(b: divan::Bencher, threads: usize) {
    let (cfg, encs) = (drone_config(), encounters());
    let pool = pool(threads);
    b.counter(ItemsCount::new(N))
        .bench(|| pool.install(|| run_all(&cfg, &encs, WellClearThresholds::DEFAULT, || {})).outcomes.len());
}

#[divan::bench(sample_count = 5)]
fn mitigated_drone_scratch(b: divan::Bencher) {
    let (cfg, encs) = (drone_config(), encounters());
    b.counter(ItemsCount::new(N)).bench(|| fly_all(&cfg, &encs, RunMode::Mitigated));
}
