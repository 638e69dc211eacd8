//! Closed-loop speed (issue 6 "Performance"): `cargo bench --bench sim`.
//!
//! Inputs: the 100 DEGAS unit-test encounters (180 s each) and `DEGAS_noncoop.conf` from the
//! reference folder (`SEEBESEEN_REFERENCE`, default `../shared/reference`), c172 and r22 area
//! tables from `degas-target-area`. Each sample flies all 100 encounters.
//!
//! * `sweep_2_threads` — nominal + mitigated, both seeing, stochastic pilot, visual trigger,
//!   2 worker threads: encounters/s on 2 cores = 100 / time.
//! * breakdown on one thread: `nominal_dynamics` (both aircraft, no observers),
//!   `nominal_observers` (+ two Andrews observers), `mitigated_visual` (+ DAIDALUS alerting each
//!   tick for both aircraft, guidance after the trigger, pilot and formatter).

use std::path::PathBuf;
use std::sync::Arc;

use seebeseen::acquisition::ObserverConfig;
use seebeseen::daa::conf_file;
use seebeseen::encounter::read_scripted;
use seebeseen::look::{AreaLookup, PoleRows};
use seebeseen::metrics::WellClearThresholds;
use seebeseen::pilot::{PilotConfig, PilotParams, Trigger};
use seebeseen::sim::{RunMode, See, SimConfig, SimEncounter, TriggerMode, VisualSetup, run};
use seebeseen::sweep::{WeightedEncounter, run_all};
use seebeseen::tables::AirframeLibrary;

fn main() {
    divan::main();
}

fn reference() -> PathBuf {
    std::env::var_os("SEEBESEEN_REFERENCE")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/reference"))
}

fn setup(visual: bool) -> (SimConfig, Vec<WeightedEncounter>) {
    let dir = reference();
    let daa = conf_file::read(&dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf")).expect("reference DAIDALUS conf");
    let lib = AirframeLibrary::from_path(&dir.join("degas-target-area")).expect("reference area tables");
    let area = |t: &str| Arc::new(AreaLookup::new(lib.get(t).expect("table"), PoleRows::RowMean));
    let mut cfg = SimConfig::degas_integration_test(Arc::new(daa));
    cfg.pilot = PilotConfig::new(PilotParams::stochastic()).with_trigger(Trigger::Visual);
    cfg.trigger = TriggerMode::Visual;
    cfg.see = See::Both;
    cfg.seed = 1;
    if visual {
        cfg.visual = [
            Some(VisualSetup { observer: ObserverConfig::default(), target_area: area("c172") }),
            Some(VisualSetup { observer: ObserverConfig::default(), target_area: area("c172") }),
        ];
    }
    let list = read_scripted(&dir.join("degas-oracles/unit-test-encounters/encounters.json")).expect("encounters");
    let encs = list
        .iter()
        .map(|e| WeightedEncounter { encounter: SimEncounter::from_scripted(e).expect("encounter"), weight: 1.0 })
        .collect();
    (cfg, encs)
}

fn fly_all(cfg: &SimConfig, encs: &[WeightedEncounter], mode: RunMode) -> usize {
    let mut n = 0;
    for e in encs {
        n += run(cfg, &e.encounter, mode, |r| {
            divan::black_box(r);
        })
        .map_or(0, |s| s.steps);
    }
    n
}

#[divan::bench(sample_count = 10)]
fn sweep_2_threads(b: divan::Bencher) {
    let (cfg, encs) = setup(true);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("pool");
    b.bench(|| pool.install(|| run_all(&cfg, &encs, WellClearThresholds::DEFAULT, || {})).outcomes.len());
}

#[divan::bench(sample_count = 10)]
fn nominal_dynamics(b: divan::Bencher) {
    let (cfg, encs) = setup(false);
    b.bench(|| fly_all(&cfg, &encs, RunMode::Nominal));
}

#[divan::bench(sample_count = 10)]
fn nominal_observers(b: divan::Bencher) {
    let (cfg, encs) = setup(true);
    b.bench(|| fly_all(&cfg, &encs, RunMode::Nominal));
}

#[divan::bench(sample_count = 10)]
fn mitigated_visual(b: divan::Bencher) {
    let (cfg, encs) = setup(true);
    b.bench(|| fly_all(&cfg, &encs, RunMode::Mitigated));
}
