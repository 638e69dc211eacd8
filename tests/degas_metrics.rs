//! CommonMetrics, well-clear and alert outcome fields recomputed from the recorded DEGAS
//! integration-test trajectories and flags, against `outcome.json` and `flags_10hz.csv`
//! (avoidance.md §5.1–5.3).

use crate::oracle_csv::Table;
use crate::util::reference;
use seebeseen::metrics::*;

fn track(t: &Table, prefix: &str) -> Vec<TrackSample> {
    let c = |s: &str| t.col(&format!("{prefix}_{s}"));
    let (time, n, e, h) = (t.col("time_s"), c("north_ft"), c("east_ft"), c("up_ft"));
    let (vn, ve, vh) = (c("Ndot_ftps"), c("Edot_ftps"), c("hdot_ftps"));
    (0..time.len())
        .map(|i| TrackSample {
            t_s: time[i],
            n_ft: n[i],
            e_ft: e[i],
            h_ft: h[i],
            vn_ftps: vn[i],
            ve_ftps: ve[i],
            vh_ftps: vh[i],
        })
        .collect()
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

fn check_common(m: &CommonMetrics, want: &serde_json::Value, run: &str) {
    println!("{run}: {m:?}");
    assert_eq!(m.nmac, num(&want["nmac"]) == 1.0, "{run} nmac");
    let close = |got: f64, key: &str, tol: f64| {
        let w = num(&want[key]);
        assert!((got - w).abs() <= tol, "{run} {key}: {got} vs {w} (Δ {:e})", got - w);
    };
    // Distances bit for bit; times to 1e-9 s (time_s is k·0.1 in double precision and
    // outcome.json may round it).
    close(m.hmd_ft, "hmd_ft", 0.0);
    close(m.vmd_ft, "vmd_ft", 0.0);
    close(m.tca_s, "tca", 1e-9);
    close(m.hmd_mhd_ft, "hmd_mhd_ft", 0.0);
    close(m.vmd_mhd_ft, "vmd_mhd_ft", 0.0);
    close(m.tca_mhd_s, "tca_mhd", 1e-9);
    close(m.min_hsep_ft, "min_hsep_ft", 0.0);
    close(m.min_vsep_ft, "min_vsep_ft", 0.0);
    close(m.min_slant_ft, "min_slantRange_ft", 0.0);
    close(m.tend_s, "Tend", 1e-9);
}

#[test]
fn common_metrics_reproduce_outcome_json() {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let outcome: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("outcome.json")).unwrap()).unwrap();
    for (file, run) in [("mitigated_trajectories.csv", "mitigated"), ("nominal_trajectories.csv", "nominal")] {
        let t = Table::read(&dir.join(file));
        let m = common_metrics(&track(&t, "own"), &track(&t, "int"));
        check_common(&m, &outcome[run], run);
    }
    // The headline numbers (docs/pilot-and-metrics.md, "Oracle results").
    let t = Table::read(&dir.join("mitigated_trajectories.csv"));
    let m = common_metrics(&track(&t, "own"), &track(&t, "int"));
    assert_eq!(format!("{:.4} {:.4} {:.1}", m.hmd_ft, m.vmd_ft, m.tca_s), "3571.3988 11.2056 142.4");
}

#[test]
fn well_clear_flags_reproduce_flags_10hz() {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let cases = [
        ("nominal_trajectories.csv", "nom_wcv", WellClearThresholds::DEFAULT, 601, Some(108.1), 60.0),
        ("mitigated_trajectories.csv", "mit_wcv", WellClearThresholds::NONCOOP, 0, None, 0.0),
    ];
    for (file, col, th, steps, first, dt) in cases {
        let t = Table::read(&dir.join(file));
        let (own, int) = (track(&t, "own"), track(&t, "int"));
        let want = flags.col(col);
        let mut tr = WellClearTracker::new(th);
        for (i, (o, x)) in own.iter().zip(&int).enumerate() {
            assert_eq!(tr.step(o, x), want[i] == 1.0, "{col} at step {i}");
        }
        let w = tr.finish();
        assert_eq!(w.wcv_steps, steps);
        assert_eq!(w.t_wcv_s.map(|x| (x * 10.0).round() / 10.0), first);
        assert!((w.dt_wcv_s - dt).abs() < 1e-9);
        assert_eq!(w.lowc, steps > 0);
    }
    // README: with the default thresholds the mitigated run would have 432 violating samples.
    let t = Table::read(&dir.join("mitigated_trajectories.csv"));
    let (own, int) = (track(&t, "own"), track(&t, "int"));
    let n = own.iter().zip(&int).filter(|(o, x)| is_wcv(o, x, &WellClearThresholds::DEFAULT)).count();
    assert_eq!(n, 432);
}

#[test]
fn alert_outcome_reproduces_outcome_json() {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let b = |c: &str| flags.col(c).iter().map(|&x| x == 1.0).collect::<Vec<_>>();
    let o = alert_outcome(&flags.col("time_s"), &b("mit_avoid_flag"), &b("mit_man_flag"));
    assert!(o.alert && o.maneuver);
    assert_eq!(o.num_alerts, 1);
    assert_eq!((o.t_first_alert_s, o.t_last_alert_s, o.t_maneuver_s), (Some(78.0), Some(78.0), Some(97.0)));
}

#[test]
fn run_tracker_gives_the_mitigated_outcome() {
    let Some(dir) = reference::path("degas-oracles/integration-test") else { return };
    let t = Table::read(&dir.join("mitigated_trajectories.csv"));
    let flags = Table::read(&dir.join("flags_10hz.csv"));
    let (own, int) = (track(&t, "own"), track(&t, "int"));
    let (avoid, man) = (flags.col("mit_avoid_flag"), flags.col("mit_man_flag"));
    let mut r = RunTracker::new(WellClearThresholds::NONCOOP);
    for i in 0..own.len() {
        r.step(&own[i], &int[i], avoid[i] == 1.0, man[i] == 1.0);
    }
    let o = r.finish();
    assert_eq!((o.common.hmd_ft, o.common.vmd_ft, o.common.nmac), (3571.3988336669745, 11.205574669240036, false));
    assert_eq!((o.alerts.t_first_alert_s, o.alerts.t_maneuver_s, o.alerts.num_alerts), (Some(78.0), Some(97.0), 1));
    assert_eq!((o.well_clear.t_wcv_s, o.well_clear.dt_wcv_s, o.well_clear.lowc), (None, 0.0, false));
}
