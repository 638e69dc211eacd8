//! Bad-input catalogue (docs/hardening.md "Bad-input catalogue"): one case per class of bad input for every entry point of the
//! root crate (area tables CSV / bin, model files, encounter configs and files, DAIDALUS
//! `.conf` / `.daa`, CLI flags). Each case asserts the exact error text, which names the file
//! and the line and/or field (or the flag). Meshes and the airframe catalogue are in
//! `tools/tests/bad_input.rs`. `SEEBESEEN_HARDENING_TABLE=FILE` writes the markdown table of
//! docs/hardening.md from these cases.

use std::fmt::Display;
use std::path::Path;
use std::process::Command;

use seebeseen::daa::{conf_file, daa_file};
use seebeseen::encounter::{EncounterConfig, EncounterModel, read_encounter_file, read_scripted};
use seebeseen::tables::{AirframeLibrary, AreaPack, AzElGrid, PackedTable, degas_csv};

/// One catalogue case: `run` gets a fresh directory and returns the rendered error;
/// `expected` is the exact message with `{d}` standing for that directory.
struct Case {
    class: &'static str,
    entry: &'static str,
    expected: &'static str,
    run: fn(&Path) -> String,
}

fn err<T, E: Display>(r: Result<T, E>) -> String {
    match r {
        Ok(_) => "<accepted: no error>".into(),
        Err(e) => e.to_string(),
    }
}

fn write(d: &Path, name: &str, text: impl AsRef<[u8]>) -> std::path::PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A valid 90° DEGAS table (5 × 3 cells), rows el-major.
fn table90(area: impl Fn(usize) -> String) -> String {
    let mut s = String::from("az_deg,el_deg,a_ft\n");
    let mut k = 0;
    for el in [-90, 0, 90] {
        for az in [0, 90, 180, 270, 360] {
            s += &format!("{az}.0,{el}.0,{}\n", area(k));
            k += 1;
        }
    }
    s
}

fn csv(d: &Path, text: &str) -> String {
    err(degas_csv::read(&write(d, "c172.csv", text)))
}

fn pack_bytes(icao: &str) -> Vec<u8> {
    let g = AzElGrid::new(90).unwrap();
    let mut p = AreaPack::new("areagen test", g);
    p.insert(PackedTable {
        icao: icao.into(),
        source_mesh_sha256: "ab".repeat(32),
        method: "exact".into(),
        a_ft2: vec![10.0; g.len()],
    })
    .unwrap();
    p.to_bytes()
}

fn pack(d: &Path, bytes: &[u8]) -> String {
    err(AirframeLibrary::from_path(&write(d, "areas.bin", bytes)))
}

/// A valid two-variable model (same layout as the unit tests' tiny model).
const MODEL: &str = "# labels_initial\n\"A\", \"B\"\n# G_initial\n0 1\n0 0\n# r_initial\n2 3\n# N_initial\n3 1 1 0 0 2 0 0\n\
# labels_transition\n\"A\", \"B(t)\", \"B(t+1)\"\n# G_transition\n0 0 0\n0 0 1\n0 0 0\n# r_transition\n2 3 3\n\
# N_transition\n1 0 0 0 1 0 0 0 0\n# boundaries\n*\n-1 -0.5 0.5 1\n# resample_rates\n0 0.1\n";

/// A committed fuzz regression input.
fn regression(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/regressions").join(rel)).unwrap()
}

fn model(d: &Path, text: &str) -> String {
    err(EncounterModel::read(&write(d, "m.txt", text)))
}

/// A valid encounter config on the built-in synthetic aircraft model.
const CONFIG: &str = "name = \"t\"\nduration_s = 220\nt_cpa_s = 180\nmin_initial_range_nmi = 3.5\n\
hmd_edges_ft = [-2000.0, -500.0, 500.0, 2000.0]\nhmd_proportions = [1.0, 1.0, 1.0]\n\
vmd_edges_ft = [-450.0, -100.0, 100.0, 450.0]\nvmd_proportions = [1.0, 1.0, 1.0]\n\
[ownship]\nmodel = \"synthetic\"\nclass = \"fwse\"\nmin_alt_ft = 200.0\nmax_alt_ft = 4000.0\n\
[intruder]\nmodel = \"synthetic\"\nclass = \"fwse\"\n";

fn config(d: &Path, text: &str) -> String {
    let p = write(d, "enc.toml", text);
    match EncounterConfig::read(&p) {
        Err(e) => e.to_string(),
        Ok(c) => err(c.resolve(&p, &[d.to_path_buf()], Some(d))),
    }
}

/// [`CONFIG`] with a drone ownship whose `[ownship.drone]` section holds `section`.
fn drone(d: &Path, section: &str) -> String {
    let text = CONFIG
        .replacen("model = \"synthetic\"", "model = \"drone\"", 1)
        .replace("[intruder]", &format!("[ownship.drone]\n{section}\n[intruder]"));
    config(d, &text)
}

const HEADER: &str = r#"{"format":"seebeseen-encounters","version":1,"synthetic":true,"set_name":"t","seed":1,"count":1,"shard":null,"models":[],"config":null,"generator":"test"}"#;

const AIRCRAFT: &str = r#"{"role":"ownship","v_ftps":170.0,"n_ft":0.0,"e_ft":0.0,"h_ft":3000.0,"heading_rad":0.0,"pitch_rad":0.0,"bank_rad":0.0,"a_ftpss":0.0,"updates":[[0.0,0.0,0.0,0.0]]}"#;

fn jsonl(d: &Path, text: &str) -> String {
    err(read_encounter_file(&write(d, "e.jsonl", text)))
}

fn scripted(d: &Path, text: &str) -> String {
    err(read_scripted(&write(d, "s.json", text)))
}

fn conf(d: &Path, text: &str) -> String {
    err(conf_file::read(&write(d, "x.conf", text)))
}

const DAA_HEAD: &str = "NAME sx sy sz vx vy vz time\n[none] [nmi] [nmi] [ft] [knot] [knot] [fpm] [s]\n";

fn daa(d: &Path, text: &str) -> String {
    err(daa_file::read(&write(d, "s.daa", text)))
}

/// Runs the binary; returns its stderr (the one `seebeseen: …` line) or a marker on success.
fn cli(d: &Path, args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).current_dir(d).args(args).output().unwrap();
    if out.status.success() {
        return "<accepted: exit 0>".into();
    }
    let e = String::from_utf8_lossy(&out.stderr);
    // Keep the first line only: clap adds usage lines after its message.
    e.lines().find(|l| !l.trim().is_empty()).unwrap_or("").trim_end().to_string()
}

/// `seebeseen run` on one generated synthetic encounter, with `extra` flags.
fn run_cli(d: &Path, extra: &[&str]) -> String {
    let enc = d.join("e.jsonl");
    let made = cli(d, &["encounters", "generate", "--count", "1", "--threads", "1", "--out", enc.to_str().unwrap()]);
    assert_eq!(made, "<accepted: exit 0>");
    let c = write(d, "x.conf", "lookahead_time = 120 [s]\n");
    let mut args =
        vec!["run", "--encounters", enc.to_str().unwrap(), "--daa-config", c.to_str().unwrap(), "--out", "out"];
    args.extend_from_slice(extra);
    cli(d, &args)
}

/// `seebeseen run` with a drone ownship (`--own-role daa`) and `extra` flags.
fn drone_cli(d: &Path, extra: &[&str]) -> String {
    let mut args = vec!["--own-role", "daa"];
    args.extend_from_slice(extra);
    run_cli(d, &args)
}

/// A minimal drone experiment with `[drone_daa]` body `drone` and set keys `set`, parsed.
fn drone_experiment(d: &Path, drone: &str, set: &str) -> String {
    let text = format!(
        "name = \"x\"\nseed = 1\n[drone_daa]\n{drone}\n[[encounter_set]]\nname = \"d\"\ngenerator = \"synthetic\"\n\
         encounter_config = \"fixed-wing\"\ncount = 2\n{set}\n"
    );
    let p = write(d, "exp.toml", text.as_bytes());
    err(seebeseen::study::experiment::Experiment::read(&p))
}

/// A one-encounter sweep of c172 against c172 with the tables of `d` as source `mine`
/// (`over`: the `over` line, or nothing).
fn experiment(d: &Path, over: &str) -> String {
    format!(
        "name = \"t\"\nseed = 1\n[fixed]\narea_source = \"mine\"\n[[encounter_set]]\nname = \"fw\"\ngenerator = \"synthetic\"\n\
encounter_config = \"fixed-wing\"\ncount = 1\n[[area_source]]\nname = \"mine\"\npath = \"{}\"\n{over}",
        d.display()
    )
}

#[rustfmt::skip]
fn cases() -> Vec<Case> {
    vec![
        // ---- DEGAS-format area tables (CSV)
        Case { class: "empty file", entry: "area table CSV",
            expected: "{d}/c172.csv: line 1: bad header \"\" (expected \"az_deg,el_deg,a_ft\")",
            run: |d| csv(d, "") },
        Case { class: "wrong units in the header (m² instead of ft²)", entry: "area table CSV",
            expected: "{d}/c172.csv: line 1: bad header \"az_deg,el_deg,a_m2\" (expected \"az_deg,el_deg,a_ft\")",
            run: |d| csv(d, &table90(|_| "10".into()).replace("a_ft", "a_m2")) },
        Case { class: "truncated file (rows missing)", entry: "area table CSV",
            expected: "{d}/c172.csv: line 8: 7 data rows (expected 15 for a 90 deg grid)",
            run: |d| csv(d, &table90(|_| "10".into()).lines().take(8).collect::<Vec<_>>().join("\n")) },
        Case { class: "NaN value", entry: "area table CSV",
            expected: "{d}/c172.csv: line 4: field a_ft: non-finite value NaN (expected a finite number)",
            run: |d| csv(d, &table90(|k| if k == 2 { "NaN".into() } else { "10".into() })) },
        Case { class: "infinite value", entry: "area table CSV",
            expected: "{d}/c172.csv: line 2: field el_deg: non-finite value -inf (expected a finite number)",
            run: |d| csv(d, &table90(|_| "10".into()).replacen("0.0,-90.0", "0.0,-inf", 1)) },
        Case { class: "negative area", entry: "area table CSV",
            expected: "{d}/c172.csv: line 6: field a_ft: non-positive area -3 (expected > 0 ft²)",
            run: |d| csv(d, &table90(|k| if k == 4 { "-3".into() } else { "10".into() })) },
        Case { class: "not a number", entry: "area table CSV",
            expected: "{d}/c172.csv: line 3: field a_ft: not a number: \"ten\" (expected a decimal number)",
            run: |d| csv(d, &table90(|k| if k == 1 { "ten".into() } else { "10".into() })) },
        Case { class: "wrong field count", entry: "area table CSV",
            expected: "{d}/c172.csv: line 3: 4 fields (expected 3: az_deg,el_deg,a_ft)",
            run: |d| csv(d, &table90(|k| if k == 1 { "10,7".into() } else { "10".into() })) },
        Case { class: "grid step that does not divide 90°", entry: "area table CSV",
            expected: "{d}/c172.csv: line 3: field az_deg: grid step 7 deg does not divide 90 (expected e.g. 1, 5 or 15)",
            run: |d| csv(d, "az_deg,el_deg,a_ft\n0,-90,1\n7,-90,1\n") },
        Case { class: "rows out of order", entry: "area table CSV",
            expected: "{d}/c172.csv: line 4: field az_deg: angle 270 deg out of order (expected 180 deg: el-major rows, az 0..360 inner, el -90..90 outer)",
            run: |d| csv(d, &table90(|_| "10".into()).replacen("180.0,-90.0", "270.0,-90.0", 1)) },
        Case { class: "az = 0° / 360° seam mismatch", entry: "area table CSV",
            expected: "{d}/c172.csv: line 11: field a_ft: ",
            run: |d| csv(d, &table90(|k| if k == 9 { "11".into() } else { "10".into() })) },
        // ---- area pack (areas.bin) and the airframe library
        Case { class: "not a pack (wrong magic)", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: not a seebeseen area pack (bad magic bytes; expected a file written by `areagen build`)",
            run: |d| pack(d, b"PK\x03\x04 zip") },
        Case { class: "wrong format version", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: area pack format version 7 is not supported (this build reads version 1); regenerate it with `areagen build`",
            run: |d| { let mut b = pack_bytes("c172"); b[8] = 7; pack(d, &b) } },
        Case { class: "truncated pack", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: corrupt area pack payload: ",
            run: |d| { let b = pack_bytes("c172"); pack(d, &b[..b.len() - 9]) } },
        Case { class: "huge count in the header (table count 2^62)", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: corrupt area pack payload: ",
            run: |d| {
                let b = pack_bytes("c172");
                // payload: tool, grid step, unit, convention, then the table count (varint 1).
                let mut h = b[..12].to_vec();
                let tool = "areagen test";
                h.push(tool.len() as u8); h.extend_from_slice(tool.as_bytes()); h.push(90);
                h.push(3); h.extend_from_slice(b"ft2"); h.push(1); h.push(b'x');
                h.push(253); h.extend_from_slice(&(1u64 << 62).to_le_bytes());
                pack(d, &h)
            } },
        Case { class: "trailing bytes", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: corrupt area pack payload: 3 trailing bytes after the payload",
            run: |d| { let mut b = pack_bytes("c172"); b.extend_from_slice(b"xyz"); pack(d, &b) } },
        Case { class: "bad type designator", entry: "--area-tables areas.bin",
            expected: "{d}/areas.bin: bad type designator \"C-172\" (expected 1-8 lower-case letters or digits)",
            run: |d| {
                let mut b = pack_bytes("c172");
                let at = b.windows(4).position(|w| w == b"c172").unwrap();
                drop(b.splice(at - 1..at + 4, [5u8, b'C', b'-', b'1', b'7', b'2']));
                pack(d, &b)
            } },
        Case { class: "missing aircraft type", entry: "--area-tables DIR --area-tables-only, --ownship",
            expected: "unknown aircraft type \"c17z\" in {d} (did you mean c172?)",
            run: |d| { write(d, "c172.csv", table90(|_| "10".into())); err(AirframeLibrary::from_path(d).unwrap().get("c17z")) } },
        Case { class: "directory without tables", entry: "--area-tables DIR",
            expected: "{d}: no area tables found (expected files named <icao>.csv in the DEGAS format)",
            run: |d| { write(d, "notes.txt", "x"); err(AirframeLibrary::from_path(d)) } },
        Case { class: "type in neither layer (user tables over the built-in set)", entry: "run --area-tables DIR --ownship",
            expected: "seebeseen: airframe zz99: unknown aircraft type \"zz99\" in {d} layered over <embedded areas.bin> (did you mean be99?)",
            run: |d| { write(d, "glid.csv", table90(|_| "10".into())); run_cli(d, &["--area-tables", d.to_str().unwrap(), "--ownship", "zz99"]) } },
        Case { class: "built-in type missing from the directory used alone", entry: "run --area-tables-only",
            expected: "seebeseen: airframe c172: unknown aircraft type \"c172\" in {d} (no close match; designators are ICAO codes such as c172, b738, p28a)",
            run: |d| { write(d, "glid.csv", table90(|_| "10".into())); run_cli(d, &["--area-tables", d.to_str().unwrap(), "--area-tables-only", "--ownship", "glid"]) } },
        Case { class: "directory alone and a built-in set to layer over", entry: "run --area-tables-only --area-source",
            expected: "error: the argument '--area-tables-only' cannot be used with '--area-source <AREA_SOURCE>'",
            run: |d| run_cli(d, &["--area-tables", "t", "--area-tables-only", "--area-source", "degas"]) },
        Case { class: "unknown layering base", entry: "experiment [[area_source]] over",
            expected: "{d}/exp.toml: line 13: field area_source[0].over: unknown variant `ours`, expected one of `seebeseen`, `degas`, `none`",
            run: |d| err(seebeseen::study::Experiment::read(&write(d, "exp.toml", experiment(d, "over = \"ours\"\n")))) },
        Case { class: "type missing from a declared source used alone", entry: "experiment [[area_source]] over = \"none\"",
            expected: "seebeseen: area source `mine`: unknown aircraft type \"c172\" in {d} (no close match; designators are ICAO codes such as c172, b738, p28a)",
            run: |d| {
                write(d, "glid.csv", table90(|_| "10".into()));
                let e = write(d, "exp.toml", experiment(d, "over = \"none\"\n"));
                cli(d, &["sweep", e.to_str().unwrap(), "--out", "o", "--quiet", "--no-report"])
            } },
        // ---- em-model-manned-bayes model files
        Case { class: "missing section", entry: "model file",
            expected: "{d}/m.txt: field resample_rates: missing section `resample_rates` (expected all 10 sections)",
            run: |d| model(d, MODEL.split("# resample_rates").next().unwrap()) },
        Case { class: "unknown section", entry: "model file",
            expected: "{d}/m.txt: line 25: field extra: unknown section `extra` (expected one of labels_initial, G_initial, r_initial, N_initial, labels_transition, G_transition, r_transition, N_transition, boundaries, resample_rates)",
            run: |d| model(d, &format!("{MODEL}# extra\n1\n")) },
        Case { class: "duplicate section", entry: "model file",
            expected: "{d}/m.txt: line 25: field r_initial: section `r_initial` appears twice (expected exactly once)",
            run: |d| model(d, &format!("{MODEL}# r_initial\n2 3\n")) },
        Case { class: "data before the first section", entry: "model file",
            expected: "{d}/m.txt: line 1: field -: data before the first `# section` line",
            run: |d| model(d, &format!("1 2 3\n{MODEL}")) },
        Case { class: "truncated count line", entry: "model file",
            expected: "{d}/m.txt: line 9: field N_initial: 7 values (expected 8 = Σ r_i·q_i over variables 1..2 from G and r)",
            run: |d| model(d, &MODEL.replace("3 1 1 0 0 2 0 0", "3 1 1 0 0 2 0")) },
        Case { class: "non-numeric count", entry: "model file",
            expected: "{d}/m.txt: line 9: field N_initial: value 2: `x` is not a number",
            run: |d| model(d, &MODEL.replace("3 1 1 0", "3 x 1 0")) },
        Case { class: "negative count", entry: "model file",
            expected: "{d}/m.txt: line 9: field N_initial: value 3: -1 (expected a count ≥ 0)",
            run: |d| model(d, &MODEL.replace("3 1 1 0", "3 1 -1 0")) },
        Case { class: "NaN in bin edges", entry: "model file",
            expected: "{d}/m.txt: line 22: field boundaries: value 2: `NaN` is not a number",
            run: |d| model(d, &MODEL.replace("-1 -0.5 0.5 1", "-1 NaN 0.5 1")) },
        Case { class: "cycle in the network", entry: "model file",
            expected: "{d}/m.txt: line 3: field G_initial: G_initial has a cycle",
            run: |d| model(d, &MODEL.replace("# G_initial\n0 1\n0 0", "# G_initial\n0 1\n1 0")) },
        Case { class: "huge bin count", entry: "model file",
            expected: "{d}/m.txt: line 7: field r_initial: value 2: 1000000000 (expected a positive integer)",
            run: |d| model(d, &MODEL.replace("# r_initial\n2 3", "# r_initial\n2 1000000000")) },
        Case { class: "huge counts (table size overflows)", entry: "model file",
            expected: "{d}/m.txt: line 12: field N_initial: the count tables implied by G and r have more than 2^64 values (bins or parents far too many)",
            run: |d| model(d, &regression("model_file/count-size-overflow.txt")) },
        Case { class: "probability out of range", entry: "model file",
            expected: "{d}/m.txt: line 24: field resample_rates: value 2: 1.5 (expected a probability in [0, 1])",
            run: |d| model(d, &MODEL.replace("0 0.1\n", "0 1.5\n")) },
        // ---- encounter-generation configs (TOML)
        Case { class: "unknown key", entry: "encounter config",
            expected: "{d}/enc.toml: line 2: unknown field `duration_min`, expected one of ",
            run: |d| config(d, &CONFIG.replace("duration_s", "duration_min")) },
        Case { class: "wrong type", entry: "encounter config",
            expected: "{d}/enc.toml: line 3: invalid type: string \"180 s\", expected u32",
            run: |d| config(d, &CONFIG.replace("t_cpa_s = 180", "t_cpa_s = \"180 s\"")) },
        Case { class: "contradictory times (t_cpa_s ≥ duration_s)", entry: "encounter config",
            expected: "{d}/enc.toml: field t_cpa_s: t_cpa_s 250 / duration_s 220 (expected 0 < t_cpa_s < duration_s ≤ 3600)",
            run: |d| config(d, &CONFIG.replace("t_cpa_s = 180", "t_cpa_s = 250")) },
        Case { class: "empty altitude window", entry: "encounter config",
            expected: "{d}/enc.toml: field ownship.min_alt_ft: range [5000, 4000] is empty: no encounter can pass",
            run: |d| config(d, &CONFIG.replace("min_alt_ft = 200.0", "min_alt_ft = 5000.0")) },
        Case { class: "NaN parameter", entry: "encounter config",
            expected: "{d}/enc.toml: field max_hmd_nmi: NaN nmi (expected > 0 and covering the HMD edges)",
            run: |d| config(d, &CONFIG.replace("min_initial_range_nmi", "max_hmd_nmi = nan\nmin_initial_range_nmi")) },
        Case { class: "missing model file", entry: "encounter config",
            expected: "{d}/enc.toml: field ownship.model: model file \"uncor_nothere.txt\" not found",
            run: |d| config(d, &CONFIG.replacen("model = \"synthetic\"", "model = \"uncor_nothere.txt\"", 1)) },
        Case { class: "missing required key", entry: "encounter config",
            expected: "{d}/enc.toml: line 1: missing field `name`",
            run: |d| config(d, &CONFIG.replace("name = \"t\"\n", "")) },
        Case { class: "drone speed range reversed", entry: "encounter config ([ownship.drone])",
            expected: "{d}/enc.toml: field ownship.drone.speed_kt: [60.0, 20.0] (expected finite kt with 1.007 < lo ≤ hi < 661: the point-mass speed limits)",
            run: |d| drone(d, "speed_kt = [60.0, 20.0]") },
        Case { class: "negative drone probability", entry: "encounter config ([ownship.drone])",
            expected: "{d}/enc.toml: field ownship.drone.p_turn_per_s: -0.1 (expected a probability in [0, 1])",
            run: |d| drone(d, "p_turn_per_s = -0.1") },
        Case { class: "non-finite drone value", entry: "encounter config ([ownship.drone])",
            expected: "{d}/enc.toml: field ownship.drone.turn_rate_deg_s: [3.0, inf] (expected finite deg/s with 0 ≤ lo ≤ hi)",
            run: |d| drone(d, "turn_rate_deg_s = [3.0, inf]") },
        Case { class: "unknown drone key", entry: "encounter config ([ownship.drone])",
            expected: "{d}/enc.toml: line 15: unknown field `speed_kts`, expected one of `speed_kt`, `alt_ft`, `hover_fraction`, `p_turn_per_s`, `turn_rate_deg_s`, `turn_duration_s`, `p_climb_per_s`, `vs_fpm`, `climb_duration_s`",
            run: |d| drone(d, "speed_kts = [20.0, 60.0]") },
        Case { class: "drone section without the drone model", entry: "encounter config ([intruder.drone])",
            expected: "{d}/enc.toml: field intruder.drone: section given with model = \"synthetic\" (expected model = \"drone\", or no [intruder.drone])",
            run: |d| config(d, &format!("{CONFIG}[intruder.drone]\nspeed_kt = [20.0, 60.0]\n")) },
        // ---- encounter files (JSONL) and DEGAS scripted encounters
        Case { class: "empty file", entry: "encounter file (JSONL)",
            expected: "{d}/e.jsonl: line 1: empty file (expected a header line)",
            run: |d| jsonl(d, "") },
        Case { class: "wrong file kind", entry: "encounter file (JSONL)",
            expected: "{d}/e.jsonl: line 1: not a seebeseen encounter file (header format \"geojson\", expected \"seebeseen-encounters\")",
            run: |d| jsonl(d, &HEADER.replace("seebeseen-encounters", "geojson")) },
        Case { class: "newer format version", entry: "encounter file (JSONL)",
            expected: "{d}/e.jsonl: line 1: encounter file version 9 is newer than this build supports (≤ 2); upgrade seebeseen",
            run: |d| jsonl(d, &HEADER.replace("\"version\":1", "\"version\":9")) },
        Case { class: "truncated record", entry: "encounter file (JSONL)",
            expected: "{d}/e.jsonl: line 2: invalid JSON: EOF while parsing",
            run: |d| jsonl(d, &format!("{HEADER}\n{{\"id\":1,\"seed\":1,\"weight\":1.0,\"vrelno")) },
        Case { class: "number out of range (1e999)", entry: "scripted encounter (JSON)",
            expected: "{d}/s.json: line 1: invalid JSON: number out of range at line 1 column ",
            run: |d| scripted(d, &format!("{{\"id\":1,\"runTime_s\":1e999,\"aircraft\":[{AIRCRAFT},{AIRCRAFT}]}}")) },
        Case { class: "wrong aircraft count", entry: "scripted encounter (JSON)",
            expected: "{d}/s.json: field encounter 1: expected 2 aircraft (ownship, intruder), found 1",
            run: |d| scripted(d, &format!("{{\"id\":1,\"runTime_s\":60,\"aircraft\":[{AIRCRAFT}]}}")) },
        Case { class: "script times going backwards", entry: "scripted encounter (JSON)",
            expected: "{d}/s.json: field encounter 1: updates: row 2: time 5 s is before the previous row's 10 s (expected non-decreasing times)",
            run: |d| {
                let bad = AIRCRAFT.replace("[[0.0,0.0,0.0,0.0]]", "[[0.0,0.0,0.0,0.0],[10,0,0,0],[5,0,0,0]]");
                scripted(d, &format!("{{\"id\":1,\"runTime_s\":60,\"aircraft\":[{bad},{AIRCRAFT}]}}"))
            } },
        Case { class: "empty control script", entry: "scripted encounter (JSON)",
            expected: "{d}/s.json: field encounter 1: updates: control script is empty (expected at least the row at t = 0 s)",
            run: |d| {
                let bad = AIRCRAFT.replace("[[0.0,0.0,0.0,0.0]]", "[]");
                scripted(d, &format!("{{\"id\":1,\"runTime_s\":60,\"aircraft\":[{bad},{AIRCRAFT}]}}"))
            } },
        // ---- DAIDALUS .conf
        Case { class: "unknown key", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 1: field lookahead: unknown key (not a DAIDALUS v2.0.1 parameter or a key of a declared alerter)",
            run: |d| conf(d, "lookahead = 180 [s]\n") },
        Case { class: "wrong unit", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 2: field turn_rate: unit [knot] is not a turn-rate unit",
            run: |d| conf(d, "# units\nturn_rate = 3 [knot]\n") },
        Case { class: "malformed line", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 1: malformed line \"lookahead_time 180\" (expected `key = value [unit]`)",
            run: |d| conf(d, "lookahead_time 180\n") },
        Case { class: "NaN value", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 1: field lookahead_time: value \"NaN\" is not ",
            run: |d| conf(d, "lookahead_time = NaN [s]\n") },
        Case { class: "bad boolean", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 1: field ca_bands: value \"maybe\" is not true or false",
            run: |d| conf(d, "ca_bands = maybe\n") },
        Case { class: "alerter with missing keys", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: field A_alert_1_detector: missing key (required by alerter `A`)",
            run: |d| conf(d, "alerters = A\nA_alert_1_region = NEAR\n") },
        Case { class: "alerter without alert levels", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 2: field alerters: alerter `B` has no alert levels (expected at least B_alert_1_detector, B_alert_1_alerting_time and B_alert_1_region)",
            run: |d| conf(d, "lookahead_time = 180 [s]\nalerters = B\nB_det_1_WCV_DTHR = 1 [nmi]\n") },
        Case { class: "unsupported detector", entry: "DAIDALUS .conf",
            expected: "{d}/x.conf: line 9: field A_load_core_detection_det_1: unsupported detector class \"gov.nasa.larcfm.ACCoRD.TCAS3D\" (supported: WCV_TAUMOD, WCV_TCPA, WCV_TEP, CDCylinder, CD3D)",
            run: |d| conf(d, "alerters = A\nA_alert_1_region = NEAR\nA_alert_1_alerting_time = 30 [s]\nA_alert_1_detector = det_1\nA_det_1_WCV_DTHR = 1 [nmi]\nA_det_1_WCV_ZTHR = 450 [ft]\nA_det_1_WCV_TTHR = 35 [s]\nA_det_1_WCV_TCOA = 0 [s]\nA_load_core_detection_det_1 = gov.nasa.larcfm.ACCoRD.TCAS3D\n") },
        // ---- DAIDALUS .daa
        Case { class: "missing units line", entry: "DAIDALUS .daa",
            expected: "{d}/s.daa: line 1: missing units line (expected column names on line 1 and [units] on line 2)",
            run: |d| daa(d, "NAME sx sy sz vx vy vz time\n") },
        Case { class: "missing column", entry: "DAIDALUS .daa",
            expected: "{d}/s.daa: line 1: missing column vz (expected vx vy vz)",
            run: |d| daa(d, "NAME sx sy sz vx vy time\n[none] [nmi] [nmi] [ft] [knot] [knot] [s]\n") },
        Case { class: "wrong unit", entry: "DAIDALUS .daa",
            expected: "{d}/s.daa: line 2: field sz: unit [kg] is not a length unit",
            run: |d| daa(d, &DAA_HEAD.replace("[ft]", "[kg]")) },
        Case { class: "wrong field count", entry: "DAIDALUS .daa",
            expected: "{d}/s.daa: line 3: 7 fields, expected 8",
            run: |d| daa(d, &format!("{DAA_HEAD}own 0 0 1000 0 100 0\n")) },
        Case { class: "infinite value", entry: "DAIDALUS .daa",
            expected: "{d}/s.daa: line 3: field vy: value \"inf\" is not a finite number",
            run: |d| daa(d, &format!("{DAA_HEAD}own 0 0 1000 0 inf 0 0\n")) },
        // ---- CLI flags
        Case { class: "zero count", entry: "encounters generate --count",
            expected: "seebeseen: --count 0: expected at least 1 encounter",
            run: |d| cli(d, &["encounters", "generate", "--count", "0", "--out", "x.jsonl"]) },
        Case { class: "shard index out of range", entry: "encounters generate --shard",
            expected: "seebeseen: --shard 4/4: expected I/N with 0 ≤ I < N (0-based shard index, shard count ≥ 1)",
            run: |d| cli(d, &["encounters", "generate", "--count", "4", "--shard", "4/4", "--out", "x.jsonl"]) },
        Case { class: "negative visual range", entry: "run --visual-range-nmi",
            expected: "seebeseen: --visual-range-nmi -1: expected R > 0 nmi, inf for no attenuation",
            run: |d| run_cli(d, &["--visual-range-nmi=-1"]) },
        Case { class: "NaN search effectiveness (old flag name, an alias)", entry: "run --beta",
            expected: "seebeseen: --beta-per-sr-s NaN: expected finite β ≥ 0 sr⁻¹·s⁻¹",
            run: |d| run_cli(d, &["--beta", "NaN"]) },
        Case { class: "infinite search effectiveness", entry: "run --beta-per-sr-s",
            expected: "seebeseen: --beta-per-sr-s inf: expected finite β ≥ 0 sr⁻¹·s⁻¹",
            run: |d| run_cli(d, &["--beta-per-sr-s", "inf"]) },
        Case { class: "negative alerted search effectiveness", entry: "run --beta-alerted-per-sr-s",
            expected: "seebeseen: --beta-alerted-per-sr-s -1: expected finite β ≥ 0 sr⁻¹·s⁻¹",
            run: |d| run_cli(d, &["--beta-alerted-per-sr-s=-1"]) },
        Case { class: "negative response delay", entry: "run --delay-s",
            expected: "seebeseen: --delay-s -2: expected a finite delay ≥ 0 s",
            run: |d| run_cli(d, &["--delay-s=-2"]) },
        Case { class: "unknown scan pattern", entry: "run --scan",
            expected: "error: invalid value 'diagonal' for '--scan <SCAN>'",
            run: |d| run_cli(d, &["--scan", "diagonal"]) },
        Case { class: "field of view with three angles", entry: "run --fov",
            expected: "error: invalid value '120,80,15' for '--fov <L,R,U,D>': `120,80,15`: 3 values (expected study, degas, unlimited or four numbers LEFT,RIGHT,UP,DOWN in degrees (left and right 0–180, up and down 0–90), e.g. 120,80,15,17)",
            run: |d| run_cli(d, &["--fov", "120,80,15"]) },
        Case { class: "unknown built-in DAIDALUS configuration", entry: "run --daa-config",
            expected: "seebeseen: builtin:nope: unknown built-in DAIDALUS configuration (--daa-config or daa_config: expected builtin:noncoop, builtin:do365a or a .conf file)",
            run: |d| {
                let e = d.join("e.jsonl");
                cli(d, &["encounters", "generate", "--count", "1", "--threads", "1", "--out", e.to_str().unwrap()]);
                cli(d, &["run", "--encounters", e.to_str().unwrap(), "--daa-config", "builtin:nope", "--out", "out"])
            } },
        // ---- drone DAA (roles, sensor, response)
        Case { class: "unknown sensor preset", entry: "run --sensor",
            expected: "error: invalid value 'sonar' for '--sensor <PRESET>'",
            run: |d| drone_cli(d, &["--sensor", "sonar"]) },
        Case { class: "negative sensor range", entry: "run --sensor-range-nmi",
            expected: "seebeseen: --sensor-range-nmi -1: expected a range ≥ 0 nmi, inf for unlimited",
            run: |d| drone_cli(d, &["--sensor-range-nmi=-1"]) },
        Case { class: "non-finite drone response delay", entry: "run --daa-delay-s",
            expected: "seebeseen: --daa-delay-s inf: expected a finite delay ≥ 0 s",
            run: |d| drone_cli(d, &["--daa-delay-s", "inf"]) },
        Case { class: "negative sensor update period", entry: "run --update-period-s",
            expected: "seebeseen: --update-period-s -1: expected a finite period > 0 s",
            run: |d| drone_cli(d, &["--update-period-s=-1"]) },
        Case { class: "role that names no trigger", entry: "run --own-role",
            expected: "error: invalid value 'drone' for '--own-role <ROLE>'",
            run: |d| run_cli(d, &["--own-role", "drone"]) },
        Case { class: "drone type without an area table", entry: "run --ownship",
            expected: "seebeseen: airframe mavic9: unknown aircraft type \"mavic9\"",
            run: |d| drone_cli(d, &["--ownship", "mavic9"]) },
        Case { class: "unknown sensor preset", entry: "experiment [drone_daa]",
            expected: "{d}/exp.toml: line 4: field drone_daa.sensor: `sonar` (expected one of none, adsb, radar)",
            run: |d| drone_experiment(d, "sensor = \"sonar\"", "") },
        Case { class: "non-finite sensor update period", entry: "experiment [drone_daa]",
            expected: "{d}/exp.toml: line 4: field drone_daa.update_period_s: NaN (expected a finite period > 0 s)",
            run: |d| drone_experiment(d, "update_period_s = nan", "") },
        Case { class: "negative sensor latency", entry: "experiment [drone_daa]",
            expected: "{d}/exp.toml: line 4: field drone_daa.latency_s: -1 (expected a finite latency ≥ 0 s)",
            run: |d| drone_experiment(d, "latency_s = -1.0", "") },
        Case { class: "negative sensor range axis", entry: "experiment [encounter_set.axes]",
            expected: "{d}/exp.toml: line 12: field encounter_set[0].axes.sensor_range_nmi: -0.5 (expected a range ≥ 0 nmi, inf for unlimited)",
            run: |d| drone_experiment(d, "", "roles = [\"daa\", \"pilot\"]\n[encounter_set.axes]\nsensor_range_nmi = [1.0, -0.5]") },
        Case { class: "non-finite drone response delay", entry: "experiment [fixed]",
            expected: "{d}/exp.toml: line 11: field fixed.daa_delay_s: inf (expected a finite delay ≥ 0 s)",
            run: |d| drone_experiment(d, "", "[fixed]\ndaa_delay_s = inf") },
        Case { class: "role that names no trigger", entry: "experiment roles",
            expected: "{d}/exp.toml: line 10: field encounter_set[0].roles: `drone` (expected one of pilot, daa, off)",
            run: |d| drone_experiment(d, "", "roles = [\"drone\", \"pilot\"]") },
        Case { class: "encounter file without encounters", entry: "run --encounters",
            expected: "seebeseen: {d}/e.jsonl: no encounters",
            run: |d| { let e = write(d, "e.jsonl", format!("{HEADER}\n")); cli(d, &["run", "--encounters", e.to_str().unwrap(), "--daa-config", "x.conf", "--out", "out"]) } },
        Case { class: "missing encounter file", entry: "run --encounters",
            expected: "seebeseen: {d}/missing.jsonl: No such file or directory (os error 2)",
            run: |d| cli(d, &["run", "--encounters", d.join("missing.jsonl").to_str().unwrap(), "--out", "out"]) },
        Case { class: "header without a required key", entry: "run --encounters",
            expected: "seebeseen: {d}/e.jsonl: line 1: invalid JSON: missing field `synthetic`",
            run: |d| { let e = write(d, "e.jsonl", format!("{}\n", HEADER.replace("\"synthetic\":true,", ""))); cli(d, &["run", "--encounters", e.to_str().unwrap(), "--out", "out"]) } },
        Case { class: "unknown target type", entry: "acquire --target",
            expected: "seebeseen: unknown aircraft type \"zz99\" in <embedded areas.bin> (did you mean be99?)",
            run: |d| cli(d, &["acquire", "--target", "zz99", "--closing-kt", "200", "--tau-s", "12"]) },
        Case { class: "unparsable number", entry: "acquire --visual-range-nmi",
            expected: "error: invalid value '3nmi' for '--visual-range-nmi <R>': invalid float literal",
            run: |d| cli(d, &["acquire", "--area-ft2", "10", "--closing-kt", "200", "--tau-s", "12", "--visual-range-nmi", "3nmi"]) },
    ]
}

fn render(expected: &str, d: &Path) -> String {
    expected.replace("{d}", &d.display().to_string())
}

#[test]
fn every_bad_input_gives_the_catalogued_message() {
    let mut failures = Vec::new();
    let mut rows = Vec::new();
    for c in cases() {
        let d = tempfile::tempdir().unwrap();
        let got = (c.run)(d.path());
        let want = render(c.expected, d.path());
        if !got.starts_with(&want) {
            failures.push(format!("[{} / {}]\n  want: {want}\n  got:  {got}", c.entry, c.class));
        }
        rows.push(format!(
            "| {} | {} | `{}` |",
            c.class,
            c.entry,
            got.replace(&d.path().display().to_string(), "DIR").replace('|', "\\|")
        ));
    }
    if let Ok(p) = std::env::var("SEEBESEEN_HARDENING_TABLE") {
        let mut s = String::from("| case | entry point | message |\n|---|---|---|\n");
        s += &rows.join("\n");
        std::fs::write(p, s + "\n").unwrap();
    }
    assert!(failures.is_empty(), "{} of {} cases differ:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

/// The whole stderr of a failing `seebeseen` run (exit code 2).
fn stderr_of_failure(d: &Path, args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).current_dir(d).args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

/// Each cause is printed once: an error that embeds its cause in its message does not also
/// return it as `source()` (src/io.rs), so the `seebeseen: {e:#}` chain does not repeat it.
/// Before, the first message repeated "No such file or directory (os error 2)" three times and
/// the second "invalid JSON: missing field `synthetic`" twice.
#[test]
fn cli_errors_print_each_cause_once() {
    let d = tempfile::tempdir().unwrap();
    let missing = stderr_of_failure(d.path(), &["run", "--encounters", "/nonexistent.jsonl", "--out", "out"]);
    assert_eq!(missing, "seebeseen: /nonexistent.jsonl: No such file or directory (os error 2)\n");
    let e = write(d.path(), "e.jsonl", format!("{}\n", HEADER.replace("\"synthetic\":true,", "")));
    let bad_header = stderr_of_failure(d.path(), &["run", "--encounters", e.to_str().unwrap(), "--out", "out"]);
    assert_eq!(bad_header, format!("seebeseen: {}: line 1: invalid JSON: missing field `synthetic`\n", e.display()));
}

#[test]
fn the_catalogue_is_complete_and_every_message_is_located() {
    let cases = cases();
    assert!(cases.len() >= 40, "{} cases", cases.len());
    for c in &cases {
        // A file location (with line or field) or a named flag.
        let located = c.expected.starts_with("{d}")
            && (c.expected.contains(": line ")
                || c.expected.contains(": field ")
                || c.expected.starts_with("{d}/areas.bin: ")
                || c.expected.starts_with("{d}: "))
            || c.expected.contains("--")
            || c.expected.contains(" in {d}")
            || c.expected.starts_with("seebeseen: {d}/")
            || c.expected.contains("aircraft type");
        assert!(located, "{}: message names no location: {}", c.class, c.expected);
    }
}
