//! DaidalusAlerting scenario outputs (`reference/daidalus-v2.0.1/scenarios/*_DO_365A_no_SUM.csv`,
//! issue 5 item 7): one stateful run per scenario (hysteresis, persistence, 2-of-4 M-of-N).
//! Alert levels must be identical; numeric columns are compared to the printed precision
//! (exact text) and within 1e-4 relative; both rates are printed.

use seebeseen::daa::{alerting, conf_file, daa_file};

use crate::util::reference;

#[test]
fn scenario_alerting_matches_daidalus_alerting() {
    let Some(dir) = reference::path("daidalus-v2.0.1") else { return };
    let cfg = conf_file::read(&dir.join("DO_365A_no_SUM.conf")).unwrap();
    for name in ["H1", "H0_0_120", "C0_0_120", "C1_0_120"] {
        let rows = daa_file::read(&dir.join(format!("scenarios/{name}.daa"))).unwrap();
        let ours = alerting::alerting_csv(&cfg, &rows);
        let want = std::fs::read_to_string(dir.join(format!("scenarios/{name}_DO_365A_no_SUM.csv"))).unwrap();
        let split = |l: &str| l.split(',').map(|s| s.trim().to_string()).collect::<Vec<_>>();
        let (ol, wl): (Vec<_>, Vec<_>) = (ours.lines().map(split).collect(), want.lines().map(split).collect());
        assert_eq!(ol.len(), wl.len(), "{name}: row count");
        assert_eq!(ol[0], wl[0], "{name}: header");
        let (mut exact, mut close, mut n) = (0, 0, 0);
        for (o, w) in ol.iter().zip(&wl).skip(2) {
            assert_eq!(o.len(), w.len());
            assert_eq!(o[..5], w[..5], "{name}: time/names/alerter/alert level at t = {}", w[0]);
            for (a, b) in o.iter().zip(w).skip(5) {
                n += 1;
                if a == b {
                    exact += 1;
                    close += 1;
                } else if let (Ok(x), Ok(y)) = (a.parse::<f64>(), b.parse::<f64>()) {
                    if (x - y).abs() <= 1e-4 * y.abs().max(1.0) {
                        close += 1;
                    }
                }
            }
        }
        println!(
            "{name}: alert levels identical ({} rows); numeric cells exact {exact}/{n}, within 1e-4 {close}/{n}",
            ol.len() - 2
        );
        assert!(close as f64 >= 0.999 * n as f64, "{name}: {close}/{n} numeric cells within 1e-4");
    }
}
