//! `seebeseen run` end to end: the DEGAS integration encounter through the CLI with the
//! reference configuration (daa-alert, deterministic, ownship only) reproduces the oracle
//! outcome in `encounters.csv`; bad input gives one clear error and exit code 2.

use std::process::Command;

use crate::util::reference;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).arg("run").args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn run_cli_reproduces_the_integration_outcome() {
    let Some(dir) = reference::dir() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let enc = dir.join("degas-oracles/integration-test/encounter.json");
    let conf = dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf");
    let tables = dir.join("degas-target-area");
    let (code, out, err) = run(&[
        "--encounters",
        enc.to_str().unwrap(),
        "--daa-config",
        conf.to_str().unwrap(),
        "--area-tables",
        tables.to_str().unwrap(),
        "--trigger",
        "daa-alert",
        "--pilot",
        "deterministic",
        "--see",
        "own",
        "--resamples",
        "10",
        "--out",
        tmp.path().to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    // One encounter without a nominal NMAC: the ratio is undefined and says so.
    assert!(out.contains("no nominal events"), "{out}");
    let csv = std::fs::read_to_string(tmp.path().join("encounters.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let get = |c: &str| row[header.iter().position(|h| *h == c).unwrap()].parse::<f64>().unwrap();
    assert!((get("nom_hmd_ft") - 684.544092690859).abs() < 1e-6);
    assert!((get("mit_hmd_ft") - 3571.3988336669745).abs() < 1e-3);
    assert!((get("mit_vmd_ft") - 11.205574669240036).abs() < 1e-3);
    assert_eq!(get("mit_tca_s"), 142.4);
    assert_eq!(get("mit_t_first_alert_s"), 78.0);
    assert_eq!(get("mit_t_maneuver_s"), 97.0);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["encounters"], 1);
    assert_eq!(summary["failed"], 0);
    assert_eq!(summary["config"]["see"], "own");
}

#[test]
fn run_cli_rejects_an_unknown_airframe() {
    let Some(dir) = reference::dir() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let enc = dir.join("degas-oracles/integration-test/encounter.json");
    let conf = dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf");
    let tables = dir.join("degas-target-area");
    let (code, _, err) = run(&[
        "--encounters",
        enc.to_str().unwrap(),
        "--daa-config",
        conf.to_str().unwrap(),
        "--area-tables",
        tables.to_str().unwrap(),
        "--ownship",
        "zz99",
        "--out",
        tmp.path().to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.starts_with("seebeseen: ") && err.contains("zz99"), "{err}");
    assert!(!tmp.path().join("summary.json").exists());
}
