//! `avoidance.md` §4: integrating `encounter.json`'s scripts reproduces DEGAS's nominal run.

use crate::util::reference;
use seebeseen::dynamics::{PointMass, fly};
use seebeseen::encounter::read_scripted;

#[test]
fn nominal_trajectories_reproduced_to_1e_6_ft() {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let enc = read_scripted(&dir.join("encounter.json")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(enc.len(), 1);
    let mut rdr = csv::Reader::from_path(dir.join("nominal_trajectories.csv")).unwrap();
    let headers = rdr.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    let rows: Vec<Vec<f64>> =
        rdr.records().map(|r| r.unwrap().iter().map(|x| x.parse::<f64>().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 1801);
    let model = PointMass::degas_basic();
    let mut worst = 0.0f64;
    for (k, prefix) in ["own_", "int_"].iter().enumerate() {
        let a = &enc[0].aircraft[k];
        let mut track = Vec::new();
        fly(&model, &a.initial_state(), &a.script().unwrap(), 1800, &mut track);
        let cols = ["north_ft", "east_ft", "up_ft", "speed_ftps", "psi_rad", "theta_rad", "phi_rad"]
            .map(|c| col(&format!("{prefix}{c}")));
        for (n, s) in track.iter().enumerate() {
            let got = [s.n_ft, s.e_ft, s.h_ft, s.v_ftps, s.psi_rad, s.theta_rad, s.phi_rad];
            for (g, c) in got.iter().zip(cols) {
                let err = (g - rows[n][c]).abs();
                worst = worst.max(err);
                assert!(err <= 1e-6, "{prefix} sample {n} column {}: {g} vs {}", headers.get(c).unwrap(), rows[n][c]);
            }
        }
    }
    eprintln!("degas nominal dynamics: worst abs error {worst:e}");
}

#[test]
fn unit_test_encounters_read_and_fly() {
    let Some(p) = reference::path("degas-oracles/unit-test-encounters/encounters.json") else { return };
    let enc = read_scripted(&p).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(enc.len(), 100);
    assert_eq!(enc[0].id, 1);
    assert!(enc.iter().all(|e| e.run_time_s == 180.0 && e.aircraft[0].n_ft == 0.0 && e.aircraft[0].e_ft == 0.0));
    // Encounter 8 is the integration-test encounter (README §1).
    let Some(it) = reference::path("degas-oracles/integration-test/encounter.json") else { return };
    let one = read_scripted(&it).unwrap();
    assert_eq!(one[0].aircraft, enc[7].aircraft);
    let mut track = Vec::new();
    for e in &enc {
        for a in &e.aircraft {
            fly(&PointMass::degas_basic(), &a.initial_state(), &a.script().unwrap(), 1800, &mut track);
            assert!(track.iter().all(|s| s.n_ft.is_finite() && s.h_ft.is_finite()));
        }
    }
}
