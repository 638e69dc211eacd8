//! DaidalusAlerting scenario outputs (`reference/daidalus-v2.0.1/scenarios/*_DO_365A_no_SUM.csv`,
//! avoidance.md §7.1): one stateful run per scenario (hysteresis, persistence, 2-of-4 M-of-N).
//! Every row must be identical as printed (6 decimals), except the one named rounding case below,
//! which must stay exactly as listed (docs/daa.md, "Scenario alerting").

use seebeseen::daa::{alerting, conf_file, daa_file};

use crate::util::reference;

/// Cells where the printed value differs: (scenario, time, column, ours, DAIDALUS). H0_0_120 at
/// t = 65 s: the closure rate is 299.99996750 kt to ~1e-12 relative, a tie at the 6th decimal
/// that the last bits of the lat/lon projection decide (docs/daa.md, mismatch class 3).
const KNOWN: [(&str, &str, &str, &str, &str); 1] =
    [("H0_0_120", "65.0", "Horizontal Closure Rate", "299.999968", "299.999967")];

#[test]
fn scenario_alerting_matches_daidalus_alerting() {
    let Some(dir) = reference::path("daidalus-v2.0.1") else { return };
    let cfg = conf_file::read(&dir.join("DO_365A_no_SUM.conf")).unwrap();
    let mut differ = Vec::new();
    for name in ["H1", "H0_0_120", "C0_0_120", "C1_0_120"] {
        let rows = daa_file::read(&dir.join(format!("scenarios/{name}.daa"))).unwrap();
        let ours = alerting::alerting_csv(&cfg, &rows);
        let want = std::fs::read_to_string(dir.join(format!("scenarios/{name}_DO_365A_no_SUM.csv"))).unwrap();
        let split = |l: &str| l.split(',').map(|s| s.trim().to_string()).collect::<Vec<_>>();
        let (ol, wl): (Vec<_>, Vec<_>) = (ours.lines().map(split).collect(), want.lines().map(split).collect());
        assert_eq!(ol.len(), wl.len(), "{name}: row count");
        assert_eq!(ol[..2], wl[..2], "{name}: header and units");
        let (mut exact, mut n) = (0, 0);
        for (o, w) in ol.iter().zip(&wl).skip(2) {
            assert_eq!(o.len(), w.len(), "{name}: field count at t = {}", w[0]);
            assert_eq!(o[..5], w[..5], "{name}: time/names/alerter/alert level at t = {}", w[0]);
            for (c, (a, b)) in o.iter().zip(w).enumerate().skip(5) {
                n += 1;
                if a == b {
                    exact += 1;
                } else {
                    let (x, y): (f64, f64) = (a.parse().unwrap(), b.parse().unwrap());
                    assert!((x - y).abs() <= 1.5e-6, "{name} t = {}: {} {a} vs {b}", w[0], wl[0][c]);
                    differ.push((name.to_string(), w[0].clone(), wl[0][c].clone(), a.clone(), b.clone()));
                }
            }
        }
        println!(
            "{name}: alert levels identical ({} rows); numeric cells identical as printed {exact}/{n}",
            ol.len() - 2
        );
    }
    let known: Vec<_> = KNOWN.iter().map(|k| (k.0.into(), k.1.into(), k.2.into(), k.3.into(), k.4.into())).collect();
    assert_eq!(differ, known, "cells that differ as printed (scenario, time, column, ours, DAIDALUS)");
}
