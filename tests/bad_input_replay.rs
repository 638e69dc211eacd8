//! Replays every fuzz corpus and regression file of the root-crate targets (fuzz/corpus/<target>/,
//! fuzz/regressions/<target>/) through the same public parsers as the fuzz harnesses
//! (fuzz/src/lib.rs), on stable: no input may panic. Each file is also run as a few mutants
//! (bit flips, deletions, insertions, duplicated ranges, truncation, numbers replaced by extreme
//! values) from a seeded stream: the CI's short stable fuzz smoke
//! (`SEEBESEEN_FUZZ_MUTANTS` per file, default 4; 0 = replay only).

use std::path::{Path, PathBuf};

use seebeseen::daa::{conf_file, daa_file};
use seebeseen::encounter::{BayesSampler, DbnSemantics, EncounterConfig, EncounterModel, ZeroColumnPolicy};
use seebeseen::tables::{AirframeLibrary, AreaPack, degas_csv};

fn files(target: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut out = Vec::new();
    for kind in ["corpus", "regressions"] {
        if let Ok(rd) = std::fs::read_dir(root.join(kind).join(target)) {
            out.extend(rd.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()));
        }
    }
    out.sort();
    out
}

fn text(data: &[u8]) -> String {
    String::from_utf8_lossy(data).into_owned()
}

fn model_file(data: &[u8]) {
    let Ok(m) = EncounterModel::parse(&text(data), Path::new("fuzz.txt")) else { return };
    let layers = m.variable("\"L\"").map_or(0, |l| m.initial.r[l]);
    let layers_ft = (0..layers).map(|k| [500.0 * k as f64, 500.0 * (k + 1) as f64]).collect();
    let Ok(s) = BayesSampler::new(m, 1, 1, layers_ft, DbnSemantics::Markov, ZeroColumnPolicy::FirstBin) else {
        return;
    };
    let mut rng = seebeseen::rng::stream(1, 1, seebeseen::rng::Purpose("fuzz/model"));
    let _ = s.sample(&mut rng, 20);
}

/// Seeded mutants of one input (deterministic: keyed by the target and the file index).
fn mutants(target: &str, index: u64, bytes: &[u8], n: usize) -> Vec<Vec<u8>> {
    use rand::Rng;
    const EXTREMES: [&[u8]; 8] = [b"1e308", b"-1e308", b"NaN", b"inf", b"-0", b"0", b"18446744073709551616", b"1e-320"];
    let mut rng = seebeseen::rng::substream(
        7,
        index,
        seebeseen::rng::Purpose("fuzz/mutate"),
        seebeseen::rng::fnv1a64(target.as_bytes()),
    );
    (0..n)
        .map(|_| {
            let mut b = bytes.to_vec();
            for _ in 0..rng.random_range(1..=3) {
                let len = b.len();
                let at = if len == 0 { 0 } else { rng.random_range(0..len) };
                match rng.random_range(0..6) {
                    0 if len > 0 => b[at] ^= 1 << rng.random_range(0..8),
                    1 if len > 0 => {
                        let end = (at + rng.random_range(1..=16)).min(len);
                        b.drain(at..end);
                    }
                    2 => {
                        let extra: Vec<u8> = (0..rng.random_range(1..=8)).map(|_| rng.random()).collect();
                        b.splice(at..at, extra);
                    }
                    3 if len > 0 => {
                        let end = (at + rng.random_range(1..=64)).min(len);
                        let copy = b[at..end].to_vec();
                        b.splice(at..at, copy);
                    }
                    4 => b.truncate(at),
                    _ => {
                        // Replace the digit run at or after `at` by an extreme number.
                        if let Some(start) = b[at.min(len)..].iter().position(u8::is_ascii_digit).map(|k| k + at) {
                            let end =
                                b[start..].iter().position(|c| !c.is_ascii_digit()).map_or(b.len(), |k| k + start);
                            b.splice(start..end, EXTREMES[rng.random_range(0..EXTREMES.len())].iter().copied());
                        }
                    }
                }
            }
            b
        })
        .collect()
}

fn replay(target: &str, f: impl Fn(&Path, &[u8])) -> usize {
    let list = files(target);
    let n: usize = std::env::var("SEEBESEEN_FUZZ_MUTANTS").ok().and_then(|v| v.parse().ok()).unwrap_or(4);
    for (i, p) in list.iter().enumerate() {
        let bytes = std::fs::read(p).unwrap();
        f(p, &bytes);
        for m in mutants(target, i as u64, &bytes, n) {
            f(p, &m);
        }
    }
    list.len()
}

#[test]
fn fuzz_corpora_and_regressions_replay_without_panics() {
    let tmp = tempfile::tempdir().unwrap();
    let mut counts = Vec::new();
    counts.push(replay("degas_csv", |_, b| {
        if let Ok(t) = degas_csv::parse(&text(b), Path::new("fuzz.csv")) {
            let _ = degas_csv::to_string(&t);
        }
    }));
    counts.push(replay("area_pack", |_, b| {
        if let Ok(p) = AreaPack::from_bytes(b) {
            let _ = p.to_bytes();
        }
        let _ = AirframeLibrary::from_pack_bytes(b, "fuzz");
    }));
    counts.push(replay("model_file", |_, b| model_file(b)));
    counts.push(replay("daa_conf", |_, b| {
        let _ = conf_file::parse(&text(b), Path::new("fuzz.conf"));
    }));
    counts.push(replay("daa_file", |_, b| {
        let _ = daa_file::parse(&text(b), Path::new("fuzz.daa"));
    }));
    let scratch = tmp.path().join("f.jsonl");
    counts.push(replay("encounter_jsonl", |_, b| {
        std::fs::write(&scratch, b).unwrap();
        if let Ok((_, records)) = seebeseen::encounter::read_encounter_file(&scratch) {
            for a in records.iter().flat_map(|r| &r.aircraft) {
                let _ = (a.initial_state(), a.script());
            }
        }
    }));
    let scratch = tmp.path().join("f.json");
    counts.push(replay("scripted_json", |_, b| {
        std::fs::write(&scratch, b).unwrap();
        if let Ok(list) = seebeseen::encounter::read_scripted(&scratch) {
            for a in list.iter().flat_map(|e| &e.aircraft) {
                let _ = (a.initial_state(), a.script());
            }
        }
    }));
    counts.push(replay("encounter_toml", |_, b| {
        let path = Path::new("/nonexistent/fuzz.toml");
        if let Ok(c) = EncounterConfig::from_toml(&text(b), path) {
            // As the harness: one aircraft from each built-in (drone, synthetic) model.
            if let Ok(g) = c.resolve(path, &[], None) {
                let mut rng = seebeseen::rng::stream(1, 1, seebeseen::rng::Purpose("fuzz/encounter"));
                for m in g.models().iter().filter(|m| m.is_drone() || m.is_synthetic()) {
                    let _ = m.sample(&mut rng, g.pairing().duration_s);
                }
            }
        }
    }));
    counts.push(replay("experiment_toml", |_, b| {
        if let Ok(e) = seebeseen::study::Experiment::parse(&text(b), Path::new("/nonexistent/exp.toml")) {
            let n = e.normalised();
            let airframes = vec![["c172".to_string(), "c172".to_string()]; n.encounter_sets.len()];
            let roles: Vec<_> = n.encounter_sets.iter().map(|s| s.roles.unwrap_or_default()).collect();
            let _ = seebeseen::study::expand(&n, &airframes, &roles);
        }
    }));
    // Every target has at least its committed seeds.
    assert!(counts.iter().all(|&n| n >= 1), "corpus files per target: {counts:?}");
}

/// fuzz/regressions/model_file/sampler-label-index.txt: a sampler variable at index ≥ 7
/// without bin edges indexed the 7-entry label list out of bounds.
#[test]
fn sampler_names_the_variable_without_edges() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/regressions/model_file/sampler-label-index.txt");
    let m = EncounterModel::read(&p).unwrap();
    let e =
        BayesSampler::new(m, 1, 1, vec![[0.0, 500.0]], DbnSemantics::Markov, ZeroColumnPolicy::FirstBin).err().unwrap();
    assert_eq!(e.to_string(), "variable \"\\dot \\psi\" has no bin edges");
}
