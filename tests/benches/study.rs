//! Study sweep speed (docs/study.md, "Measured speed"): `cargo bench --bench study`.
//!
//! The embedded 64-configuration study grid (`configs/study.toml`, built-in tables and DAIDALUS
//! configuration) with the sets switched to the built-in synthetic generator, as in the earlier
//! records (the study's default sets use the MIT LL models), and 20 encounters per set, run into a fresh directory
//! per sample, on 1 and 2 worker threads: generation, one nominal run per encounter, 32
//! mitigated runs per encounter, chunk files, ratios with 1000 bootstrap resamples, all files.
//! The full-size numbers (1k / 10k encounters per set) come from `seebeseen study
//! --encounters-per-set N --threads T` (timing.json); see docs/study.md.

use std::path::Path;

use seebeseen::study::{Experiment, GeneratorKind, STUDY_TOML, prepare};

fn main() {
    divan::main();
}

#[divan::bench(args = [1, 2], sample_count = 3, sample_size = 1)]
fn study_grid_20_encounters_per_set(bencher: divan::Bencher, threads: usize) {
    let mut exp = Experiment::parse(STUDY_TOML, Path::new("configs/study.toml")).expect("study grid");
    for s in &mut exp.encounter_sets {
        s.count = 20;
        s.generator = GeneratorKind::Synthetic;
    }
    let prepared = prepare(&exp, Path::new("./study.toml")).expect("built-in inputs");
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
    bencher.bench_local(|| {
        let dir = tempfile::tempdir().expect("temporary directory");
        pool.install(|| prepared.run(dir.path(), None, &|_| {})).expect("sweep")
    });
}
