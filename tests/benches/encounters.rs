//! Encounter-generation throughput (docs/encounters.md, "Performance"): accepted encounters per
//! second for the fixed-wing set from the real fwse model file, plus the 10 Hz dynamics step.
//!
//! Run: `cargo bench --bench encounters` (needs the reference model folder: `SEEBESEEN_REFERENCE`
//! or `../shared/reference`). Uses rayon's global pool (all cores).

use std::path::PathBuf;

use divan::counter::ItemsCount;
use seebeseen::dynamics::{AircraftState, Command, PointMass};
use seebeseen::encounter::{EncounterConfig, Generator};

fn main() {
    divan::main();
}

fn generator() -> Option<Generator> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let reference =
        std::env::var_os("SEEBESEEN_REFERENCE").map(PathBuf::from).unwrap_or_else(|| root.join("../shared/reference"));
    let models = reference.join("em-model-manned-bayes/model");
    if !models.is_dir() {
        eprintln!("skipping: no model folder at {}", models.display());
        return None;
    }
    let p = root.join("configs/encounters/fixed-wing.toml");
    let cfg = EncounterConfig::read(&p).ok()?;
    cfg.resolve(&p, &[models], None).ok()
}

/// 200 accepted fixed-wing encounters per iteration (ids differ per iteration).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn fixed_wing_200_encounters(bencher: divan::Bencher) {
    let Some(g) = generator() else { return };
    let mut first = 1u64;
    bencher.counter(ItemsCount::new(200usize)).bench_local(|| {
        let ids = first..=first + 199;
        first += 200;
        divan::black_box(g.generate(1, ids, &|| {}).map(|r| r.0.len()).unwrap_or(0))
    });
}

/// One em-core Euler step in a banked climbing turn.
#[divan::bench]
fn dynamics_step(bencher: divan::Bencher) {
    let m = PointMass::em_core();
    let c = Command::scripted(5.0, 0.05, 0.1);
    let mut s = AircraftState { v_ftps: 150.0, h_ft: 1000.0, ..AircraftState::default() };
    bencher.counter(ItemsCount::new(1usize)).bench_local(|| {
        m.step(&mut s, divan::black_box(&c));
        if s.v_ftps > 1000.0 {
            s.v_ftps = 150.0;
        }
    });
}
