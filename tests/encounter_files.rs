//! Encounter files, configs and the `encounters` CLI: round trips, located errors, bounded failure
//! on impossible configurations.

use std::path::{Path, PathBuf};
use std::process::Command;

use seebeseen::dynamics::{PointMass, fly};
use seebeseen::encounter::{EncounterConfig, Shard, read_encounter_file, write_jsonl};

fn builtin() -> EncounterConfig {
    EncounterConfig::builtin_synthetic()
}

#[test]
fn jsonl_round_trip_and_refly() {
    let g = builtin().resolve(Path::new("<builtin>"), &[], None).unwrap();
    let (recs, _) = g.generate(9, 1..=12, &|| {}).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("set.jsonl");
    let header = g.header(9, 12, None);
    assert!(header.synthetic && header.set_name.contains("synthetic"));
    let mut f = std::fs::File::create(&p).unwrap();
    write_jsonl(&mut f, &header, &recs).unwrap();
    drop(f);
    let (h2, r2) = read_encounter_file(&p).unwrap();
    assert_eq!(h2, header);
    assert_eq!(r2, recs);
    // The stored initial conditions + scripts re-fly to the stored outcome.
    for r in &r2 {
        let mut t = [Vec::new(), Vec::new()];
        for (a, track) in r.aircraft.iter().zip(t.iter_mut()) {
            fly(&PointMass::em_core(), &a.initial_state(), &a.script().unwrap(), 2200, track);
        }
        let hmd = (0..=2200)
            .map(|n| (t[1][n].n_ft - t[0][n].n_ft).hypot(t[1][n].e_ft - t[0][n].e_ft))
            .fold(f64::INFINITY, f64::min);
        assert!((hmd - r.outcome.hmd_ft).abs() < 1e-6);
        assert!((r.weight - r.vrelnorm_ftps * r.hmd_weight * r.vmd_weight).abs() < 1e-9 * r.weight);
    }
}

#[test]
fn newer_or_foreign_files_are_rejected_with_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.jsonl");
    std::fs::write(&p, "{\"format\":\"seebeseen-encounters\",\"version\":99}\n").unwrap();
    let e = read_encounter_file(&p).unwrap_err().to_string();
    assert!(e.contains("line 1") && e.contains("version 99 is newer"), "{e}");
    std::fs::write(&p, "{\"format\":\"other\",\"version\":1}\n").unwrap();
    assert!(read_encounter_file(&p).unwrap_err().to_string().contains("not a seebeseen encounter file"));
    let g = builtin().resolve(Path::new("<builtin>"), &[], None).unwrap();
    let (recs, _) = g.generate(1, 1..=1, &|| {}).unwrap();
    let mut text = Vec::new();
    write_jsonl(&mut text, &g.header(1, 1, None), &recs).unwrap();
    let text = String::from_utf8(text).unwrap().replace("\"updates\":[[0.0", "\"updates\":[[5.0,0,0,0],[0.0");
    std::fs::write(&p, text).unwrap();
    let e = read_encounter_file(&p).unwrap_err().to_string();
    assert!(e.contains("line 2") && e.contains("expected non-decreasing times"), "{e}");
}

#[test]
fn config_errors_name_file_and_key() {
    let p = Path::new("cfg.toml");
    let base = toml::to_string(&builtin()).unwrap();
    let e = EncounterConfig::from_toml(&format!("{base}\nbogus_ft = 3\n"), p).unwrap_err().to_string();
    assert!(e.starts_with("cfg.toml: line") && e.contains("bogus_ft"), "{e}");
    let mut c = builtin();
    c.t_cpa_s = 300;
    assert!(c.resolve(p, &[], None).unwrap_err().to_string().contains("field t_cpa_s"));
    let mut c = builtin();
    c.ownship.min_alt_ft = Some(5000.0);
    let e = c.resolve(p, &[], None).unwrap_err().to_string();
    assert!(e.contains("ownship.min_alt_ft") && e.contains("no encounter can pass"), "{e}");
    let mut c = builtin();
    c.vmd_edges_ft = vec![100.0, -100.0];
    assert!(c.resolve(p, &[], None).unwrap_err().to_string().contains("vmd_edges_ft"));
    let mut c = builtin();
    c.intruder.model = "no_such_model.txt".into();
    let e = c.resolve(p, &[PathBuf::from("/nonexistent")], None).unwrap_err().to_string();
    assert!(e.contains("intruder.model") && e.contains("not found"), "{e}");
}

#[test]
fn impossible_configuration_stops_after_bounded_trials() {
    let mut c = builtin();
    // Synthetic aircraft start at 500–3500 ft; requiring ≥ 3900 ft everywhere is (almost surely) impossible.
    c.ownship.min_alt_ft = Some(3900.0);
    c.max_trials = 300;
    let g = c.resolve(Path::new("cfg.toml"), &[], None).unwrap();
    let e = g.generate(1, 1..=3, &|| {}).unwrap_err().to_string();
    assert!(e.contains("no trial accepted after 300 trials"), "{e}");
}

#[test]
fn cli_generate_stats_and_errors() {
    let exe = env!("CARGO_BIN_EXE_seebeseen");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.jsonl");
    let run = |args: &[&str]| Command::new(exe).args(args).output().unwrap();
    let o = run(&[
        "encounters",
        "generate",
        "--count",
        "10",
        "--seed",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--shard",
        "1/2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("SYNTHETIC"));
    let (h, r) = read_encounter_file(&out).unwrap();
    assert_eq!(h.shard, Some(Shard::new(1, 2).unwrap()));
    let text = std::fs::read_to_string(&out).unwrap();
    let first = text.lines().next().unwrap();
    assert!(first.contains(r#""version":2,"#) && first.contains(r#""shard":{"index":1,"count":2}"#), "{first}");
    assert_eq!(r.iter().map(|r| r.id).collect::<Vec<_>>(), (6..=10).collect::<Vec<_>>());
    let png_dir = dir.path().join("png");
    let o = run(&["encounters", "stats", out.to_str().unwrap(), "--png", png_dir.to_str().unwrap()]);
    assert!(std::fs::read(png_dir.join("hmd_sampled_ft.png")).unwrap().starts_with(b"\x89PNG"));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && text.contains("set: builtin-synthetic") && text.contains("histogram hmd_sampled_ft"),
        "{text}"
    );
    let o = run(&["encounters", "generate", "--count", "0", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("seebeseen: --count 0"));
    let o = run(&["encounters", "generate", "--count", "5", "--shard", "2/2", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&o.stderr).trim_end(),
        "seebeseen: --shard 2/2: expected I/N with 0 ≤ I < N (0-based shard index, shard count ≥ 1)"
    );
    // Shard 0/2 + shard 1/2 = the unsharded set; every shard records its 0-based shard.
    let whole = dir.path().join("whole.jsonl");
    let first = dir.path().join("first.jsonl");
    for (args, file) in [(vec![], &whole), (vec!["--shard", "0/2"], &first)] {
        let mut a = vec!["encounters", "generate", "--count", "10", "--seed", "2", "--out", file.to_str().unwrap()];
        a.extend(args);
        assert!(run(&a).status.success());
    }
    let (h0, mut r0) = read_encounter_file(&first).unwrap();
    let (hw, rw) = read_encounter_file(&whole).unwrap();
    assert_eq!((h0.shard, hw.shard), (Some(Shard::new(0, 2).unwrap()), None));
    r0.extend(r);
    assert_eq!(r0, rw);
}

/// Files written before format version 2 stored the shard 1-based as `[i, n]`: read as `I = i − 1`.
#[test]
fn version_1_headers_with_one_based_shards_are_converted() {
    let g = builtin().resolve(Path::new("<builtin>"), &[], None).unwrap();
    let (recs, _) = g.generate(4, 6..=10, &|| {}).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("v1.jsonl");
    let mut buf = Vec::new();
    write_jsonl(&mut buf, &g.header(4, 10, Some(Shard::new(1, 2).unwrap())), &recs).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let v1 = text.replacen(r#""version":2,"#, r#""version":1,"#, 1).replacen(
        r#""shard":{"index":1,"count":2}"#,
        r#""shard":[2,2]"#,
        1,
    );
    assert_ne!(v1, text);
    std::fs::write(&p, &v1).unwrap();
    let (h, r) = read_encounter_file(&p).unwrap();
    assert_eq!((h.version, h.shard, h.count), (1, Some(Shard::new(1, 2).unwrap()), 10));
    assert_eq!(r, recs);
    // A 1-based pair out of range is named.
    std::fs::write(&p, v1.replacen(r#""shard":[2,2]"#, r#""shard":[0,2]"#, 1)).unwrap();
    let e = read_encounter_file(&p).unwrap_err().to_string();
    assert_eq!(
        e,
        format!("{}: line 1: invalid JSON: version-1 shard [0, 2]: expected 1 ≤ i ≤ n (1-based)", p.display())
    );
}
