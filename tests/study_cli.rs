//! `seebeseen sweep` / `merge` / `study` from the command line (docs/cluster.md, "The contract"): a
//! real SIGKILL mid-run followed by a rerun gives the files of an uninterrupted run; shard
//! arguments and bad experiments fail with exit code 2 and one clear message.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::study::{daa_conf, results_tree, small_toml};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_seebeseen"));
    c.env_remove("SLURM_ARRAY_TASK_ID").env_remove("SLURM_ARRAY_TASK_COUNT");
    c
}

fn chunk_files(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("chunks"))
        .map(|d| d.filter_map(Result::ok).filter(|e| e.file_name().to_string_lossy().ends_with(".txt")).count())
        .unwrap_or(0)
}

#[test]
fn a_killed_sweep_resumes_to_the_uninterrupted_result() {
    let Some(daa) = daa_conf() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp = tmp.path().join("exp.toml");
    std::fs::write(&exp, small_toml(&daa, 40, 4)).unwrap();
    let full = tmp.path().join("full");
    let st = bin()
        .args(["sweep", exp.to_str().unwrap(), "--out", full.to_str().unwrap(), "--quiet", "--no-report"])
        .status()
        .unwrap();
    assert!(st.success());
    let killed = tmp.path().join("killed");
    let mut child = bin()
        .args(["sweep", exp.to_str().unwrap(), "--out", killed.to_str().unwrap(), "--threads", "1", "--quiet"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while chunk_files(&killed) < 3 && t0.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let done = chunk_files(&killed);
    assert!((3..20).contains(&done), "killed after {done} of 20 chunks");
    assert!(!killed.join("configurations.csv").exists(), "killed before the results were written");
    let out = bin()
        .args(["sweep", exp.to_str().unwrap(), "--out", killed.to_str().unwrap(), "--quiet", "--no-report"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains(&format!("({} chunks computed, {done} reused)", 20 - done)), "{msg}");
    assert_eq!(results_tree(&full), results_tree(&killed));
    // No temporary files are left behind by the kill.
    let leftovers: Vec<_> = std::fs::read_dir(killed.join("chunks"))
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !n.ends_with(".txt") && n != "plan.json")
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    println!("killed after {done} of 20 chunks; the rerun computed the other {}", 20 - done);
}

#[test]
fn cli_shards_merge_and_errors() {
    let Some(daa) = daa_conf() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let exp = tmp.path().join("exp.toml");
    std::fs::write(&exp, small_toml(&daa, 6, 4)).unwrap();
    let out = tmp.path().join("out");
    let run = |args: &[&str], env: &[(&str, &str)]| {
        let mut c = bin();
        c.args(args);
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    };
    let (e, o) = (exp.to_str().unwrap(), out.to_str().unwrap());
    // Shard 0 from the flag, shard 1 from the Slurm variables.
    assert!(run(&["sweep", e, "--out", o, "--shard", "0/2", "--quiet", "--no-report"], &[]).status.success());
    let slurm = [("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_COUNT", "2")];
    let r = run(&["sweep", e, "--out", o, "--quiet", "--no-report"], &slurm);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(out.join("shard-1-of-2/chunks/fw-5-6.txt").exists());
    assert!(run(&["merge", o, "--no-report"], &[]).status.success());
    let whole = tmp.path().join("whole");
    assert!(run(&["sweep", e, "--out", whole.to_str().unwrap(), "--quiet", "--no-report"], &[]).status.success());
    assert_eq!(results_tree(&out), results_tree(&whole));
    // Errors: exit code 2, one message.
    let r = run(&["sweep", e, "--out", o, "--shard", "2/2"], &[]);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&r.stderr).trim(),
        "seebeseen: --shard 2/2: expected I/N with 0 ≤ I < N (0-based shard index, shard count ≥ 1)"
    );
    let bad = tmp.path().join("bad.toml");
    std::fs::write(&bad, small_toml(&daa, 6, 4).replace("beta_per_sr_s = 17000.0", "beta = 17000.0")).unwrap();
    let r = run(&["sweep", bad.to_str().unwrap(), "--out", o], &[]);
    assert_eq!(r.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&r.stderr);
    assert!(
        msg.starts_with(&format!(
            "seebeseen: {}: line 8: unknown key `beta`; did you mean `beta_per_sr_s`?",
            bad.display()
        )),
        "{msg}"
    );
    let r = run(&["study", "--quick", "--encounters-per-set", "0", "--out", o], &[]);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&r.stderr).trim(),
        "seebeseen: --encounters-per-set 0: expected at least 1 encounter per set"
    );
}

const FWSE_SHA256: &str = "a40e47d0cd0735055017f572036bba4fa30cc44b54a5eda256416d891b465786";
const ROTORCRAFT_SHA256: &str = "8556f14eab7117592439d4ed8c6e9551def98ef57aa62f1155772a447b75b34c";

/// `seebeseen study` with no flag runs the MIT LL sets from the model files embedded in the
/// binary: run from an empty directory (no `models/` beside it), with no reference data.
#[test]
fn study_runs_the_64_configurations_with_built_in_inputs_only() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("study");
    let r = bin()
        .args(["study", "--encounters-per-set", "3", "--out", out.to_str().unwrap(), "--quiet"])
        .current_dir(tmp.path())
        .env("SEEBESEEN_REFERENCE", "/nonexistent")
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let conf = std::fs::read_to_string(out.join("configurations.csv")).unwrap();
    assert_eq!(conf.lines().count(), 1 + 64);
    assert!(
        conf.lines().nth(1).unwrap().starts_with("fw-r2-b4250-uniform,fixed-wing,seebeseen,c172,c172,2,4250,uniform,")
    );
    assert!(
        conf.lines()
            .last()
            .unwrap()
            .starts_with("rw-r5-b17000-weighted,rotary-wing,seebeseen,r22,r22,5,17000,weighted,")
    );
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["configurations"], 64);
    assert_eq!(m["daa_config"], "builtin:noncoop");
    for (set, file, sha) in
        [(0, "uncor_1200only_fwse_v1p2.txt", FWSE_SHA256), (1, "uncor_1200only_rotorcraft_v1p2.txt", ROTORCRAFT_SHA256)]
    {
        let s = &m["encounter_sets"][set];
        assert_eq!(s["source"], "mit-ll");
        assert_eq!(s["count"], 3);
        for role in 0..2 {
            assert_eq!(s["model_files"][role]["path"], file);
            assert_eq!(s["model_files"][role]["sha256"], sha);
            assert_eq!(s["model_files"][role]["embedded"], true, "no models/ beside the run: the embedded copy");
        }
    }
    assert_eq!(std::fs::read_dir(out.join("encounters")).unwrap().count(), 64);
    let exp = std::fs::read_to_string(out.join("experiment.toml")).unwrap();
    assert!(exp.contains("count = 3") && exp.contains("generator = \"mit-ll\""), "{exp}");
    // The report step ran (seebeseen::report::write_report).
    assert!(out.join("report.html").is_file() && out.join("summary.md").is_file());
    // A rerun reuses every chunk and accepts the report files in the directory.
    let r = bin()
        .args(["study", "--encounters-per-set", "3", "--out", out.to_str().unwrap(), "--quiet", "--no-report"])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stderr).contains("(0 chunks computed, 2 reused)"));
    // --synthetic: the built-in synthetic aircraft model, labelled synthetic, no model files.
    let syn = tmp.path().join("synthetic");
    let r = bin()
        .args(["study", "--synthetic", "--encounters-per-set", "3", "--out", syn.to_str().unwrap()])
        .args(["--quiet", "--no-report"])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(syn.join("manifest.json")).unwrap()).unwrap();
    for set in 0..2 {
        assert_eq!(m["encounter_sets"][set]["source"], "synthetic");
        assert_eq!(m["encounter_sets"][set]["model_files"], serde_json::json!([]));
    }
    let r = bin().args(["study", "--synthetic", "--model-dir", ".", "--out", "x"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2), "--synthetic and --model-dir conflict");
}

/// `seebeseen study --encounters-per-set 2 ARGS --out OUT` run in OUT's parent: the rows of
/// its `configurations.csv`, split at commas.
fn study_rows(args: &[&str], out: &Path) -> Vec<Vec<String>> {
    let r = bin()
        .args(["study", "--encounters-per-set", "2"])
        .args(args)
        .args(["--out", out.to_str().unwrap(), "--quiet", "--no-report"])
        .current_dir(out.parent().unwrap())
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let conf = std::fs::read_to_string(out.join("configurations.csv")).unwrap();
    conf.lines().skip(1).map(|l| l.split(',').map(String::from).collect()).collect()
}

/// `--area-source seebeseen,degas`: both built-in table sets side by side, no files needed.
#[test]
fn study_runs_the_built_in_degas_tables_beside_ours() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("areas");
    let rows = study_rows(&["--synthetic", "--area-source", "seebeseen,degas"], &out);
    assert_eq!(rows.len(), 128);
    assert_eq!(rows.iter().filter(|f| f[2] == "degas").count(), 64);
    assert_eq!(rows[32][0], "fw-area-degas-r2-b4250-uniform");
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["area_sources"][0], serde_json::json!({"name": "degas", "label": "<embedded area_tables/degas>"}));
    let r = bin().args(["study", "--area-source", "paper", "--out", "x"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
}

#[test]
fn area_source_sensitivity_runs_both_table_sets_side_by_side() {
    let Some(tables) = crate::util::reference::path("degas-target-area") else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("areas");
    let rows = study_rows(&["--area-tables", tables.to_str().unwrap()], &out);
    assert_eq!(rows.len(), 128);
    assert_eq!(rows.iter().filter(|f| f[2] == "seebeseen").count(), 64);
    assert_eq!(rows.iter().filter(|f| f[2] == "degas").count(), 64);
    assert_eq!(rows[0][0], "fw-area-seebeseen-r2-b4250-uniform");
    assert_eq!(rows[32][0], "fw-area-degas-r2-b4250-uniform");
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    let labels: Vec<&str> = m["area_sources"].as_array().unwrap().iter().map(|a| a["name"].as_str().unwrap()).collect();
    assert_eq!(labels, ["degas", "seebeseen"]);
}

#[test]
fn study_with_mit_ll_models_records_their_provenance() {
    let Some(models) = crate::util::reference::path("em-model-manned-bayes/model") else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("mitll");
    let r = bin()
        .args(["study", "--encounters-per-set", "2", "--model-dir", models.to_str().unwrap()])
        .args(["--out", out.to_str().unwrap(), "--quiet", "--no-report"])
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let m: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    let sets = m["encounter_sets"].as_array().unwrap();
    assert_eq!(sets[0]["source"], "mit-ll");
    assert_eq!(sets[0]["model_files"][0]["path"], "uncor_1200only_fwse_v1p2.txt");
    assert_eq!(sets[0]["model_files"][0]["sha256"], "a40e47d0cd0735055017f572036bba4fa30cc44b54a5eda256416d891b465786");
    assert_eq!(sets[1]["model_files"][1]["path"], "uncor_1200only_rotorcraft_v1p2.txt");
    assert_eq!(sets[1]["model_files"][1]["embedded"], false, "read from --model-dir");
    let conf = std::fs::read_to_string(out.join("configurations.csv")).unwrap();
    assert_eq!(conf.lines().count(), 65);
    // The results equal those of the embedded copies (same bytes, same sha256).
    let embedded = tmp.path().join("embedded");
    let r = bin()
        .args(["study", "--encounters-per-set", "2", "--out", embedded.to_str().unwrap(), "--quiet", "--no-report"])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert_eq!(std::fs::read(embedded.join("configurations.csv")).unwrap(), conf.as_bytes());
    // --model-dir overrides the embedded copy: a model file there with other bytes fails the
    // sha256 pin before any work, naming the file.
    let dir = tmp.path().join("models");
    std::fs::create_dir(&dir).unwrap();
    let mut text = std::fs::read(models.join("uncor_1200only_fwse_v1p2.txt")).unwrap();
    text.extend_from_slice(b"\n");
    std::fs::write(dir.join("uncor_1200only_fwse_v1p2.txt"), text).unwrap();
    let bad = tmp.path().join("bad");
    let r = bin()
        .args(["study", "--encounters-per-set", "2", "--model-dir", dir.to_str().unwrap()])
        .args(["--out", bad.to_str().unwrap(), "--quiet"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&r.stderr);
    assert!(
        msg.contains(&format!("{}: sha256 ", dir.join("uncor_1200only_fwse_v1p2.txt").display()))
            && msg.contains(&format!("differs from the pinned {FWSE_SHA256}")),
        "{msg}"
    );
    assert!(!bad.exists(), "nothing written");
    // A --model-dir that does not exist is an error, not a silent fallback.
    let r = bin()
        .args(["study", "--model-dir", tmp.path().join("nope").to_str().unwrap(), "--out", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&r.stderr);
    assert!(msg.contains("nope: no such directory"), "{msg}");
}
