//! A user's area tables layer over a built-in set (docs/study.md, "Area tables: layering and
//! provenance"): in `run` / `trace` (`--area-tables DIR` over `--area-source`, or alone with
//! `--area-tables-only`) and in `sweep` / `study` (`[[area_source]]` with `over`), with the
//! origin of each airframe's table in `summary.json` and the manifest.
//!
//! The user table is `tests/data/glid.csv`: `areagen build --mesh tests/data/glid.obj --out
//! out` (a 50 ft span box-and-wing glider, raster 512×4, 15° grid), committed so the root
//! tests need no tools binary; [`areagen_rebuilds_the_committed_glider_table`] checks it when
//! `areagen` has been built beside `seebeseen`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use seebeseen::study::Experiment;
use seebeseen::tables::{AirframeLibrary, AreaTable, degas_csv};
use serde_json::{Value, json};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

fn bin(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_seebeseen"));
    c.current_dir(dir).env_remove("SLURM_ARRAY_TASK_ID").env_remove("SLURM_ARRAY_TASK_COUNT");
    c
}

/// Runs `seebeseen ARGS` in `dir`: (exit code, stderr).
fn seebeseen(dir: &Path, args: &[&str]) -> (i32, String) {
    let out = bin(dir).args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// `DIR/out/` with the glider table, and `DIR/e.jsonl` with `count` synthetic encounters.
fn setup(count: u32) -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::create_dir(tmp.path().join("out")).unwrap();
    std::fs::copy(data("glid.csv"), tmp.path().join("out/glid.csv")).unwrap();
    let n = count.to_string();
    let (code, err) =
        seebeseen(tmp.path(), &["encounters", "generate", "--count", &n, "--threads", "1", "--out", "e.jsonl"]);
    assert_eq!(code, 0, "{err}");
    tmp
}

/// `seebeseen run` on `DIR/e.jsonl` into `DIR/<run>`; its summary.json.
fn run(dir: &Path, name: &str, extra: &[&str]) -> Value {
    let mut args = vec!["run", "--encounters", "e.jsonl", "--threads", "1", "--resamples", "10", "--out", name];
    args.extend_from_slice(extra);
    let (code, err) = seebeseen(dir, &args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_slice(&std::fs::read(dir.join(name).join("summary.json")).unwrap()).unwrap()
}

/// Column `col` of `DIR/<run>/encounters.csv`, one value per encounter.
fn column(dir: &Path, name: &str, col: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(dir.join(name).join("encounters.csv")).unwrap();
    let mut lines = text.lines();
    let k = lines.next().unwrap().split(',').position(|c| c == col).unwrap();
    lines.map(|l| l.split(',').nth(k).unwrap().parse().unwrap()).collect()
}

/// The issue's new-user case: a table built for a new type flies against a built-in one.
#[test]
fn run_layers_a_user_table_over_the_built_in_set() {
    let tmp = setup(3);
    let d = tmp.path();
    let s = run(d, "run", &["--area-tables", "out", "--ownship", "glid", "--intruder", "c172"]);
    assert_eq!(s["ownship_type"], "glid");
    assert_eq!(s["area_tables"], "out layered over <embedded areas.bin>");
    assert_eq!(s["airframe_tables"], json!({"glid": "out/glid.csv", "c172": "builtin:seebeseen"}));
    assert_eq!(s["succeeded"], 3);
    // Over the DEGAS tables: the same glider, the DEGAS c172.
    let s =
        run(d, "degas", &["--area-source", "degas", "--area-tables", "out", "--ownship", "glid", "--intruder", "c172"]);
    assert_eq!(s["area_tables"], "out layered over <embedded area_tables/degas>");
    assert_eq!(s["airframe_tables"], json!({"glid": "out/glid.csv", "c172": "builtin:degas"}));
    // Without --area-tables the origins are the built-in ones.
    let s = run(d, "plain", &["--ownship", "c172", "--intruder", "r22"]);
    assert_eq!(s["airframe_tables"], json!({"c172": "builtin:seebeseen", "r22": "builtin:seebeseen"}));
}

/// `--area-tables-only` is the behaviour before layering: the directory alone.
#[test]
fn area_tables_only_uses_the_directory_alone() {
    let tmp = setup(1);
    let d = tmp.path();
    let args = ["run", "--encounters", "e.jsonl", "--area-tables", "out", "--ownship", "glid", "--intruder", "c172"];
    let (code, err) = seebeseen(d, &[&args[..], &["--area-tables-only", "--out", "x"]].concat());
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "seebeseen: airframe c172: unknown aircraft type \"c172\" in out (no close match; designators are ICAO codes such as c172, b738, p28a)\n"
    );
    assert!(!d.join("x/summary.json").exists());
    let s = run(d, "only", &["--area-tables", "out", "--area-tables-only", "--ownship", "glid", "--intruder", "glid"]);
    assert_eq!(s["area_tables"], "out");
    assert_eq!(s["airframe_tables"], json!({"glid": "out/glid.csv"}));
    assert_eq!(s["config"]["area_tables_only"], true);
}

/// A user `c172.csv` overrides the built-in c172: the provenance says so, and a c172 shrunk to
/// 10⁻⁴ of its area (0.011–0.043 ft², a 0.1–0.2 ft square: under 1 arcmin beyond 700 ft, below
/// the detection limit) is never acquired, where the built-in one is in most encounters.
#[test]
fn a_user_table_overrides_the_built_in_type_of_the_same_name() {
    let tmp = setup(20);
    let d = tmp.path();
    let c172 = AirframeLibrary::builtin().unwrap().get("c172").unwrap().clone();
    let tiny = AreaTable::new(c172.grid(), c172.values_ft2().iter().map(|a| 1e-4 * a).collect()).unwrap();
    std::fs::write(d.join("out/c172.csv"), degas_csv::to_string(&tiny)).unwrap();
    let pair = ["--ownship", "c172", "--intruder", "c172"];
    let base = run(d, "base", &pair);
    let over = run(d, "over", &[&pair[..], &["--area-tables", "out"]].concat());
    assert_eq!(base["airframe_tables"], json!({"c172": "builtin:seebeseen"}));
    assert_eq!(over["airframe_tables"], json!({"c172": "out/c172.csv"}));
    let acquired = |run: &str| column(d, run, "nom_own_acquired").iter().sum::<f64>();
    let (a, b) = (acquired("base"), acquired("over"));
    eprintln!("nominal own acquisitions of 20: built-in c172 {a}, 1e-4 × c172 {b}");
    assert!(a >= 10.0, "built-in c172 acquired in {a} of 20 encounters");
    assert_eq!(b, 0.0, "the tiny user c172 was acquired");
}

#[test]
fn trace_layers_the_same_way() {
    let tmp = setup(1);
    let args = ["trace", "--encounters", "e.jsonl", "--id", "1", "--area-tables", "out", "--ownship", "glid"];
    let (code, err) = seebeseen(tmp.path(), &[&args[..], &["--intruder", "c172", "--out", "t"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(tmp.path().join("t/trace.csv").exists());
    let (code, err) =
        seebeseen(tmp.path(), &[&args[..], &["--intruder", "c172", "--area-tables-only", "--out", "u"]].concat());
    assert_eq!(code, 2);
    assert!(
        err.starts_with("seebeseen: airframe c172: unknown aircraft type \"c172\" in out (no close match"),
        "{err}"
    );
}

/// A 2-encounter sweep of the glider against the built-in c172.
fn experiment(over: &str) -> String {
    format!(
        r#"name = "layering"
seed = 3
bootstrap_resamples = 10

[fixed]
area_source = "mine"
ownship = "glid"
intruder = "c172"

[[encounter_set]]
name = "fixed-wing"
short = "fw"
generator = "synthetic"
encounter_config = "fixed-wing"
count = 2

[[area_source]]
name = "mine"
path = "out"
{over}"#
    )
}

fn sweep(dir: &Path, text: &str, out: &str) -> (i32, String) {
    std::fs::write(dir.join(format!("{out}.toml")), text).unwrap();
    let exp = dir.join(format!("{out}.toml"));
    seebeseen(dir, &["sweep", exp.to_str().unwrap(), "--out", out, "--quiet", "--no-report"])
}

fn manifest(dir: &Path, out: &str) -> Value {
    serde_json::from_slice(&std::fs::read(dir.join(out).join("manifest.json")).unwrap()).unwrap()
}

#[test]
fn sweep_layers_a_declared_source_over_the_chosen_built_in_set() {
    let tmp = setup(1);
    let d = tmp.path();
    let glid = d.join("out/glid.csv").display().to_string();
    let (code, err) = sweep(d, &experiment(""), "over-ours");
    assert_eq!(code, 0, "{err}");
    let m = manifest(d, "over-ours");
    assert_eq!(m["airframe_tables"], json!({"mine": {"glid": glid, "c172": "builtin:seebeseen"}}));
    let label = format!("{} layered over <embedded areas.bin>", d.join("out").display());
    assert_eq!(m["area_sources"], json!([{"name": "mine", "label": label}]));
    let conf = std::fs::read_to_string(d.join("over-ours/configurations.csv")).unwrap();
    assert_eq!(conf.lines().count(), 2, "{conf}");
    let (code, err) = sweep(d, &experiment("over = \"degas\"\n"), "over-degas");
    assert_eq!(code, 0, "{err}");
    assert_eq!(manifest(d, "over-degas")["airframe_tables"], json!({"mine": {"glid": glid, "c172": "builtin:degas"}}));
    // `over = "none"`: the path alone, and the error names the source, the type and the path.
    let (code, err) = sweep(d, &experiment("over = \"none\"\n"), "alone");
    assert_eq!(code, 2);
    let want =
        format!("seebeseen: area source `mine`: unknown aircraft type \"c172\" in {}/out (no close match", d.display());
    assert!(err.starts_with(&want), "{err}");
}

/// `over` at its default is not written, so the hash of an experiment that predates the key is
/// unchanged; a non-default `over` is kept; normalising stays idempotent.
#[test]
fn the_default_over_keeps_the_experiment_hash() {
    let path = Path::new("exp.toml");
    let toml = |over: &str| Experiment::parse(&experiment(over), path).unwrap().to_toml().unwrap();
    let plain = toml("");
    assert_eq!(toml("over = \"seebeseen\"\n"), plain);
    assert!(!plain.contains("over"), "{plain}");
    for over in ["", "over = \"degas\"\n", "over = \"none\"\n"] {
        let once = toml(over);
        let twice = Experiment::parse(&once, path).unwrap().to_toml().unwrap();
        assert_eq!(once, twice, "normalising is idempotent");
        assert!(once.contains(over.trim()), "{once}");
    }
    // A declared `degas` keeps its old meaning: `over = "none"` is its default.
    let degas = |over: &str| {
        let text = experiment(over).replace("\"mine\"", "\"degas\"");
        Experiment::parse(&text, path).unwrap().to_toml().unwrap()
    };
    assert_eq!(degas("over = \"none\"\n"), degas(""));
    assert!(degas("over = \"seebeseen\"\n").contains("over = \"seebeseen\""));
}

/// `seebeseen study --area-tables DIR`: source `custom`, the user's c172 over our r22.
#[test]
fn study_area_tables_layer_over_ours() {
    let tmp = setup(1);
    let d = tmp.path();
    std::fs::rename(d.join("out/glid.csv"), d.join("out/c172.csv")).unwrap();
    let args = ["study", "--synthetic", "--encounters-per-set", "1", "--area-tables", "out", "--quiet", "--no-report"];
    let (code, err) = seebeseen(d, &[&args[..], &["--out", "s"]].concat());
    assert_eq!(code, 0, "{err}");
    let m = manifest(d, "s");
    let c172 = std::path::absolute(d.join("out/c172.csv")).unwrap().display().to_string();
    let want: BTreeMap<&str, &str> = BTreeMap::from([("c172", c172.as_str()), ("r22", "builtin:seebeseen")]);
    assert_eq!(m["airframe_tables"]["custom"], json!(want));
    assert_eq!(m["airframe_tables"]["seebeseen"], json!({"c172": "builtin:seebeseen", "r22": "builtin:seebeseen"}));
    let (code, err) = seebeseen(d, &[&args[..], &["--area-tables-only", "--out", "t"]].concat());
    assert_eq!(code, 2);
    assert!(err.contains("area source `custom`: unknown aircraft type \"r22\" in "), "{err}");
}

/// The committed glider table is what `areagen build` makes of the committed mesh (when the
/// tools binary has been built beside `seebeseen`, e.g. by `cargo test --workspace`).
#[test]
fn areagen_rebuilds_the_committed_glider_table() {
    let areagen = Path::new(env!("CARGO_BIN_EXE_seebeseen")).with_file_name("areagen");
    if !areagen.exists() {
        eprintln!("skipped: {} not built (cargo build --release -p seebeseen-tools)", areagen.display());
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let st = Command::new(&areagen)
        .args(["build", "--mesh", data("glid.obj").to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"])
        .status()
        .unwrap();
    assert!(st.success());
    assert_eq!(std::fs::read(out.join("glid.csv")).unwrap(), std::fs::read(data("glid.csv")).unwrap());
}
