//! `seebeseen daa eval|alerting` end to end: output field names of the reference result object, and
//! located errors for bad `.conf`, input lines and `.daa` files.

use std::process::Command;

use crate::util::reference;

fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).args(args).output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn daa_eval_writes_reference_fields() {
    let Some(dir) = reference::path("daidalus-v2.0.1") else { return };
    let tmp = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(dir.join("vectors.jsonl")).unwrap();
    let first: Vec<&str> = text.lines().take(3).collect();
    let input = tmp.path().join("in.jsonl");
    std::fs::write(&input, first.join("\n") + "\n").unwrap();
    let out = tmp.path().join("out.jsonl");
    let conf = dir.join("DEGAS_noncoop.conf");
    let (ok, _, err) = run(&[
        "daa",
        "eval",
        "--conf",
        conf.to_str().unwrap(),
        "--input",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let got = std::fs::read_to_string(&out).unwrap();
    for (g, r) in got.lines().zip(&first) {
        let g: serde_json::Value = serde_json::from_str(g).unwrap();
        let r: serde_json::Value = serde_json::from_str(r).unwrap();
        let want = r["degas_noncoop"].as_object().unwrap();
        let have = g.as_object().unwrap();
        assert_eq!(have["id"], r["id"]);
        for k in want.keys() {
            assert!(have.contains_key(k), "missing field {k}");
        }
        assert_eq!(have["alert_level"], want["alert_level"]);
        assert_eq!(have["degas_heading_codes"], want["degas_heading_codes"]);
    }
}

#[test]
fn daa_bad_input_is_located() {
    let tmp = tempfile::tempdir().unwrap();
    let conf = tmp.path().join("bad.conf");
    std::fs::write(&conf, "# x\nlookahead_time = 180 [s]\nturn_rate = 3 [knot]\n").unwrap();
    let input = tmp.path().join("in.jsonl");
    std::fs::write(&input, "{}\n").unwrap();
    let out = tmp.path().join("o.jsonl");
    let (ok, _, err) = run(&[
        "daa",
        "eval",
        "--conf",
        conf.to_str().unwrap(),
        "--input",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(err.contains("bad.conf: line 3: field turn_rate: unit [knot] is not a turn-rate unit"), "{err}");

    std::fs::write(&conf, "alerters = A\nA_alert_1_region = NEAR\nA_alert_1_alerting_time = 30 [s]\nA_alert_1_detector = det_1\nA_det_1_WCV_DTHR = 1 [nmi]\nA_det_1_WCV_ZTHR = 450 [ft]\nA_det_1_WCV_TTHR = 35 [s]\nA_det_1_WCV_TCOA = 0 [s]\nA_load_core_detection_det_1 = gov.nasa.larcfm.ACCoRD.WCV_TAUMOD\n").unwrap();
    std::fs::write(&input, "{\"id\":0,\"own\":{\"sx_nmi\":0,\"sy_nmi\":0,\"sz_ft\":1000,\"vx_kt\":0,\"vy_kt\":100,\"vz_fpm\":0},\"intruder\":{\"sx_nmi\":1,\"sy_nmi\":0,\"sz_ft\":1000,\"vx_kt\":0,\"vy_kt\":100}}\n").unwrap();
    let (ok, _, err) = run(&[
        "daa",
        "eval",
        "--conf",
        conf.to_str().unwrap(),
        "--input",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(err.contains("in.jsonl: line 1: field intruder.vz_fpm: missing"), "{err}");
    assert!(!out.exists(), "no partial output on error");

    let daa = tmp.path().join("s.daa");
    std::fs::write(&daa, "NAME sx sy sz vx vy time\n[none] [nmi] [nmi] [ft] [knot] [knot] [s]\n").unwrap();
    let (ok, _, err) = run(&["daa", "alerting", "--conf", conf.to_str().unwrap(), daa.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("s.daa: line 1: missing column vz"), "{err}");
}
