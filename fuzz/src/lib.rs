//! Fuzz entry points, one per parser of user input (docs/hardening.md). Each takes arbitrary
//! bytes and must return without panicking, hanging or allocating without bound; errors are fine.
//! The stable replay tests (`tests/bad_input_replay.rs`, `tools/tests/bad_input.rs`) feed the
//! corpora and regressions through the same public APIs.

use std::path::{Path, PathBuf};

use seebeseen::daa::{conf_file, daa_file};
use seebeseen::encounter::{BayesSampler, DbnSemantics, EncounterConfig, EncounterModel, ZeroColumnPolicy};
use seebeseen::tables::{AirframeLibrary, AreaPack, degas_csv};
use seebeseen_tools::mesh::{LoadOptions, parse_bytes};

fn text(data: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// A per-process scratch file (tmpfs when available) for the path-only readers.
fn scratch(ext: &str) -> PathBuf {
    let dir = if Path::new("/dev/shm").is_dir() { PathBuf::from("/dev/shm") } else { std::env::temp_dir() };
    dir.join(format!("seebeseen-fuzz-{}.{ext}", std::process::id()))
}

/// OBJ mesh: parse, convert, validate.
pub fn obj(data: &[u8]) {
    let _ = parse_bytes(data, Path::new("fuzz.obj"), &LoadOptions::default());
}

/// STL mesh (ASCII or binary): parse, convert, validate.
pub fn stl(data: &[u8]) {
    let _ = parse_bytes(data, Path::new("fuzz.stl"), &LoadOptions::default());
}

/// Airframe catalogue TOML.
pub fn catalog(data: &[u8]) {
    let _ = seebeseen_tools::airframe::catalog::parse(&text(data), Path::new("fuzz.toml"));
}

/// DEGAS-format area CSV; a parsed table is also written back.
pub fn degas_csv(data: &[u8]) {
    if let Ok(t) = degas_csv::parse(&text(data), Path::new("fuzz.csv")) {
        let _ = degas_csv::to_string(&t);
    }
}

/// `areas.bin` pack, raw and through the airframe library.
pub fn area_pack(data: &[u8]) {
    if let Ok(p) = AreaPack::from_bytes(data) {
        let _ = p.to_bytes();
    }
    let _ = AirframeLibrary::from_pack_bytes(data, "fuzz");
}

/// em-model-manned-bayes model file; a valid model is also turned into a sampler and sampled.
pub fn model_file(data: &[u8]) {
    let Ok(m) = EncounterModel::parse(&text(data), Path::new("fuzz.txt")) else { return };
    let layers = m.variable("\"L\"").map_or(0, |l| m.initial.r[l]);
    let layers_ft = (0..layers).map(|k| [500.0 * k as f64, 500.0 * (k + 1) as f64]).collect();
    let Ok(s) = BayesSampler::new(m, 1, 1, layers_ft, DbnSemantics::Markov, ZeroColumnPolicy::FirstBin) else {
        return;
    };
    let mut rng = seebeseen::rng::stream(1, 1, seebeseen::rng::Purpose("fuzz/model"));
    let _ = s.sample(&mut rng, 20);
}

/// DAIDALUS `.conf`.
pub fn daa_conf(data: &[u8]) {
    let _ = conf_file::parse(&text(data), Path::new("fuzz.conf"));
}

/// DAIDALUS `.daa` scenario.
pub fn daa_file(data: &[u8]) {
    let _ = daa_file::parse(&text(data), Path::new("fuzz.daa"));
}

/// Encounter JSON Lines file; every record's script is built.
pub fn encounter_jsonl(data: &[u8]) {
    let p = scratch("jsonl");
    if std::fs::write(&p, data).is_err() {
        return;
    }
    if let Ok((_, records)) = seebeseen::encounter::read_encounter_file(&p) {
        for r in &records {
            for a in &r.aircraft {
                let _ = a.initial_state();
                let _ = a.script();
            }
        }
    }
}

/// DEGAS scripted-encounter JSON; every aircraft's script is built.
pub fn scripted_json(data: &[u8]) {
    let p = scratch("json");
    if std::fs::write(&p, data).is_err() {
        return;
    }
    if let Ok(list) = seebeseen::encounter::read_scripted(&p) {
        for e in &list {
            for a in &e.aircraft {
                let _ = a.initial_state();
                let _ = a.script();
            }
        }
    }
}

/// Encounter-generation config TOML: parse, then validate (model files are not found).
pub fn encounter_toml(data: &[u8]) {
    let path = Path::new("/nonexistent/fuzz.toml");
    if let Ok(c) = EncounterConfig::from_toml(&text(data), path) {
        if let Ok(g) = c.resolve(path, &[], None) {
            builtin_samples(&g);
        }
    }
}

/// One aircraft from each built-in (drone or synthetic) model of a resolved set: the validated
/// parameters must sample without panicking or hanging.
pub fn builtin_samples(g: &seebeseen::encounter::Generator) {
    let mut rng = seebeseen::rng::stream(1, 1, seebeseen::rng::Purpose("fuzz/encounter"));
    for m in g.models().iter().filter(|m| m.is_drone() || m.is_synthetic()) {
        let _ = m.sample(&mut rng, g.pairing().duration_s);
    }
}

/// Study experiment file (TOML): parse, validate, normalise (all defaults filled in), expand the grid.
pub fn experiment_toml(data: &[u8]) {
    if let Ok(e) = seebeseen::study::Experiment::parse(&text(data), Path::new("/nonexistent/exp.toml")) {
        let n = e.normalised();
        let airframes = vec![["c172".to_string(), "c172".to_string()]; n.encounter_sets.len()];
        let roles: Vec<_> = n.encounter_sets.iter().map(|s| s.roles.unwrap_or_default()).collect();
        let _ = seebeseen::study::expand(&n, &airframes, &roles);
    }
}
