//! `seebeseen acquire`: printed P (spec V2, V3) and error messages.

use std::process::Command;

use crate::util::reference;

fn acquire(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seebeseen")).arg("acquire").args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn p_line(stdout: &str) -> f64 {
    let line = stdout.lines().find(|l| l.starts_with("p_acq ")).unwrap_or_else(|| panic!("no p_acq in {stdout}"));
    line[6..].parse().unwrap()
}

#[test]
fn acquire_prints_v2_and_v3_values() {
    let (code, out, err) = acquire(&["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("p_acq 0.057232\n"), "{out}");
    let (_, out, _) = acquire(&["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12", "--pilots", "both"]);
    assert!((p_line(&out) - 0.11119).abs() < 1e-5, "{out}");
    let (_, out, _) = acquire(&[
        "--area-ft2",
        "110",
        "--closing-kt",
        "200",
        "--tau-s",
        "12",
        "--visual-range-nmi",
        "5",
        "--beta",
        "17000",
    ]);
    assert!(out.contains("p_acq 0.412016\n"), "{out}");
    // V1: no attenuation, no RLIM.
    let (_, out, _) = acquire(&[
        "--area-ft2",
        "35",
        "--closing-kt",
        "100",
        "--tau-s",
        "12",
        "--visual-range-nmi",
        "inf",
        "--dlim-arcmin",
        "0",
    ]);
    assert!((p_line(&out) - 0.82458).abs() < 1e-5, "{out}");
    // Starting inside RLIM lowers P.
    let (_, out, _) = acquire(&["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12", "--start-nmi", "2"]);
    assert!(p_line(&out) < 0.057232);
}

#[test]
fn acquire_curve_csv() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.csv");
    let (code, out, err) = acquire(&[
        "--area-ft2",
        "110",
        "--closing-kt",
        "200",
        "--tau-s",
        "12",
        "--visual-range-nmi",
        "5",
        "--curve",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("tau_s,range_ft,cumulative_hazard,p_acq"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    let last = rows.last().unwrap();
    assert_eq!(last[0], 12.0);
    assert!((last[3] - p_line(&out)).abs() < 1e-6);
    // Monotone in time to go; first row at RLIM (τ = 5 nmi / 200 kt = 90 s) has P = 0.
    assert!((rows[0][0] - 90.0).abs() < 1e-3 && rows[0][3] == 0.0);
    assert!(rows.windows(2).all(|w| w[1][3] >= w[0][3]));
    let near_60 = rows.iter().find(|r| (r[0] - 60.0).abs() < 1e-6).unwrap();
    assert!((near_60[3] - 0.00832).abs() < 1e-4);
}

#[test]
fn acquire_with_degas_target_table() {
    let Some(dir) = reference::path("degas-target-area") else { return };
    let d = dir.to_str().unwrap();
    let (code, out, err) = acquire(&[
        "--target",
        "c172",
        "--area-tables",
        d,
        "--closing-kt",
        "200",
        "--tau-s",
        "12",
        "--visual-range-nmi",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("a_ft2 110.000\n"), "{out}");
    assert!(out.contains("p_acq 0.412016\n"), "{out}");
    let (code, _, err) = acquire(&["--target", "c17x", "--area-tables", d, "--closing-kt", "200", "--tau-s", "12"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("seebeseen: unknown aircraft type \"c17x\"") && err.contains("c172"), "{err}");
}

/// The built-in `degas` tables need no file: the same head-on area and P as the reference table.
#[test]
fn acquire_with_the_built_in_degas_tables() {
    let args = ["--target", "c172", "--area-source", "degas", "--closing-kt", "200", "--tau-s", "12"];
    let (code, out, err) = acquire(&[&args[..], &["--visual-range-nmi", "5"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("a_ft2 110.000\n"), "{out}");
    assert!(out.contains("p_acq 0.412016\n"), "{out}");
    let (code, _, err) = acquire(&[&args[..], &["--area-tables", "x"]].concat());
    assert_eq!(code, 2, "--area-source and --area-tables conflict: {err}");
}

#[test]
fn acquire_rejects_bad_input() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12", "--beta=-1"],
            "beta_per_sr_s = -1 is out of range",
        ),
        (
            &["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12", "--visual-range-nmi", "0"],
            "visual_range_nmi = 0",
        ),
        (&["--area-ft2=-3", "--closing-kt", "380", "--tau-s", "12"], "--area-ft2 -3: expected a finite number > 0"),
        (&["--area-ft2", "35", "--closing-kt", "NaN", "--tau-s", "12"], "--closing-kt NaN"),
        (
            &["--area-ft2", "35", "--closing-kt", "380", "--tau-s", "12", "--curve", "x.pdf"],
            "expected a file name ending in .csv or .png",
        ),
    ];
    for (args, want) in cases {
        let (code, out, err) = acquire(args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert!(err.starts_with("seebeseen: ") && err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn acquire_with_builtin_tables() {
    let Ok(lib) = seebeseen::tables::AirframeLibrary::builtin() else { return };
    let front = lib.get("c172").unwrap().at(0, 6);
    let (code, out, err) = acquire(&["--target", "c172", "--closing-kt", "200", "--tau-s", "12"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with(&format!("a_ft2 {front:.3}\n")), "{out}");
    let (code, _, err) = acquire(&["--target", "c17z", "--closing-kt", "200", "--tau-s", "12"]);
    assert_eq!(code, 2);
    assert!(err.contains("<embedded areas.bin>") && err.contains("c172"), "{err}");
}
