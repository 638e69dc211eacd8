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

/// Runs the integration encounter with the DEGAS reference setting plus `extra` and checks the
/// oracle outcome; returns summary.json.
fn check_integration_outcome(enc: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    let tmp = tempfile::tempdir().unwrap();
    let mut args = vec![
        "--encounters",
        enc.to_str().unwrap(),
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
    ];
    args.extend_from_slice(extra);
    let (code, out, err) = run(&args);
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
    summary
}

#[test]
fn run_cli_reproduces_the_integration_outcome() {
    let Some(dir) = reference::dir() else { return };
    let enc = dir.join("degas-oracles/integration-test/encounter.json");
    let conf = dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf");
    let tables = dir.join("degas-target-area");
    let extra = ["--daa-config", conf.to_str().unwrap(), "--area-tables", tables.to_str().unwrap()];
    let summary = check_integration_outcome(&enc, &extra);
    assert_eq!(summary["daa_config"], conf.display().to_string());
}

/// `--area-source degas` selects the built-in DEGAS tables (named in summary.json). The
/// alert-triggered integration outcome itself does not depend on the areas.
#[test]
fn run_cli_selects_the_built_in_degas_tables() {
    let Some(enc) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let summary = check_integration_outcome(&enc, &["--area-source", "degas"]);
    assert_eq!(summary["area_tables"], "<embedded area_tables/degas>");
    assert_eq!(summary["config"]["area_source"], "degas");
}

#[test]
fn run_cli_defaults_to_the_builtin_daa_configuration() {
    let Some(enc) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let summary = check_integration_outcome(&enc, &[]);
    assert_eq!(summary["daa_config"], "builtin:noncoop");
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

fn trace(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).arg("trace").args(args).output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into())
}

#[test]
fn trace_cli_writes_both_runs_at_10_hz() {
    let Some(enc) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let list = seebeseen::encounter::read_scripted(&enc).unwrap();
    let id = list[0].id.to_string();
    let tmp = tempfile::tempdir().unwrap();
    let base = ["--encounters", enc.to_str().unwrap(), "--trigger", "daa-alert", "--pilot", "deterministic"];
    let mut args = base.to_vec();
    args.extend(["--see", "own", "--id", &id, "--out", tmp.path().to_str().unwrap()]);
    let (code, err) = trace(&args);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(tmp.path().join("trace.csv")).unwrap();
    // The PNG (plan view + altitude) decodes at a real size.
    let png = image::open(tmp.path().join("trace.png")).unwrap();
    assert!(png.width() >= 600 && png.height() >= 300, "{}x{}", png.width(), png.height());
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert_eq!(
        header,
        "run,t_s,own_n_ft,own_e_ft,own_h_ft,own_psi_deg,int_n_ft,int_e_ft,int_h_ft,int_psi_deg,range_ft,\
         own_in_view,int_in_view,own_acquired,int_acquired,own_maneuvering,int_maneuvering,own_alerting,int_alerting"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let nominal = rows.iter().filter(|r| r[0] == "nominal").count();
    let mitigated: Vec<_> = rows.iter().filter(|r| r[0] == "mitigated").collect();
    assert_eq!((nominal, mitigated.len()), (1801, 1801));
    // Nominal rows first, 10 Hz; the ownship maneuvers from 97.0 s (the oracle's tManeuver).
    assert!(rows[..1801].iter().all(|r| r[0] == "nominal" && r[15] == "0"));
    let first = mitigated.iter().find(|r| r[15] == "1").unwrap();
    assert_eq!(first[1], "97.0");
    assert_eq!(mitigated[10][1], "1.0");
    for r in &rows {
        let psi: f64 = r[5].parse().unwrap();
        assert!((0.0..360.0).contains(&psi));
    }
    // An unknown id names the id range.
    let mut args = base.to_vec();
    args.extend(["--id", "999", "--out", tmp.path().to_str().unwrap()]);
    let (code, err) = trace(&args);
    assert_eq!(code, 2);
    assert!(err.contains("no encounter with id 999") && err.contains("ids"), "{err}");
}

#[test]
fn run_cli_rejects_a_bad_field_of_view() {
    let Some(enc) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let tmp = tempfile::tempdir().unwrap();
    for (fov, want) in
        [("120,80,15", "3 values"), ("120,80,15,x", "DOWN \"x\" is not a number"), ("200,80,15,17", "LEFT 200")]
    {
        let (code, _, err) =
            run(&["--encounters", enc.to_str().unwrap(), "--fov", fov, "--out", tmp.path().to_str().unwrap()]);
        assert_eq!(code, 2, "{fov}");
        assert!(err.contains(want) && err.contains("LEFT,RIGHT,UP,DOWN"), "{fov}: {err}");
    }
}

#[test]
fn run_cli_alerted_search_switches_beta_after_the_alert() {
    let Some(enc) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let tmp = tempfile::tempdir().unwrap();
    let (code, _, err) = run(&[
        "--encounters",
        enc.to_str().unwrap(),
        "--see",
        "own",
        "--beta",
        "0",
        "--beta-alerted",
        "40000",
        "--visual-range-nmi",
        "10",
        "--resamples",
        "10",
        "--out",
        tmp.path().to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(tmp.path().join("encounters.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let get = |c: &str| row[header.iter().position(|h| *h == c).unwrap()].parse::<f64>().unwrap();
    // β = 0 before any alert: the nominal pilot (no DAIDALUS) never acquires; the equipped
    // ownship acquires only after its first alert (AvoidFlag at 78 s, alert tick 77 s).
    assert_eq!(get("nom_own_acquired"), 0.0);
    assert_eq!(get("mit_t_first_alert_s"), 78.0);
    assert_eq!(get("mit_own_acquired"), 1.0);
    assert!(get("mit_own_t_acq_s") > 77.0, "{}", get("mit_own_t_acq_s"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["config"]["beta_alerted_per_sr_s"], 40000.0);
}
