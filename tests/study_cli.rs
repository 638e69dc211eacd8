//! `seebeseen sweep` / `merge` / `study` from the command line (issue 7 item 2, contracts §3):
//! a real SIGKILL mid-run followed by a rerun gives the files of an uninterrupted run; shard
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
    let st = bin().args(["sweep", exp.to_str().unwrap(), "--out", full.to_str().unwrap(), "--quiet"]).status().unwrap();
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
    assert!(run(&["sweep", e, "--out", o, "--shard", "0/2", "--quiet"], &[]).status.success());
    let r = run(&["sweep", e, "--out", o, "--quiet"], &[("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_COUNT", "2")]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(out.join("shard-1-of-2/chunks/fw-5-6.txt").exists());
    assert!(run(&["merge", o], &[]).status.success());
    let whole = tmp.path().join("whole");
    assert!(run(&["sweep", e, "--out", whole.to_str().unwrap(), "--quiet"], &[]).status.success());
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
