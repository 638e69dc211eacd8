//! Weighted risk ratio and LoWC ratio against the DEGAS `sample_results` oracle (10 000
//! encounters; avoidance.md §5.4, degas-oracles README §3).

use crate::oracle_csv::Table;
use crate::util::reference;
use seebeseen::metrics::*;

fn pairs(t: &Table, field: &str) -> Vec<PairedOutcome> {
    let (w, m, n) = (t.col("weight"), t.col(&format!("mit_{field}")), t.col(&format!("nom_{field}")));
    (0..w.len()).map(|i| PairedOutcome { weight: w[i], mitigated: m[i] == 1.0, nominal: n[i] == 1.0 }).collect()
}

/// Six-decimal agreement, as the oracle states its values.
fn six(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() < 5e-7, "{what}: {got:.9} vs {want}");
}

fn sample() -> Option<Table> {
    reference::path("degas-oracles/risk-ratio-sample/sample_results.csv").map(|p| Table::read(&p))
}

#[test]
fn nmac_risk_ratio_matches_sample_results() {
    let Some(t) = sample() else { return };
    let e = risk_ratio(&pairs(&t, "nmac")).unwrap();
    println!("{e:?}");
    assert_eq!((e.count_mitigated, e.count_nominal, e.count_both, e.count_induced), (68, 575, 62, 6));
    assert_eq!(e.encounters, 10_000);
    assert!((e.sum_weight - 7_306_428.63).abs() < 0.01);
    six(e.ratio, 0.126765, "RR");
    six(e.unresolved, 0.103831, "unresolved");
    six(e.induced, 0.022934, "induced");
    six(e.sigma, 0.017423, "sigma");
    assert!((e.unresolved + e.induced - e.ratio).abs() < 1e-15);
    assert!((e.unweighted_ratio - 0.11826).abs() < 5e-6);
    assert!((e.p_mitigated - 3.113753e-4).abs() < 5e-11);
    assert!((e.p_nominal - 2.456317e-3).abs() < 5e-10);
}

#[test]
fn lowc_ratio_matches_sample_results() {
    let Some(t) = sample() else { return };
    let e = risk_ratio(&pairs(&t, "wcv")).unwrap();
    assert_eq!((e.count_mitigated, e.count_nominal, e.count_induced), (1598, 3444, 37));
    six(e.ratio, 0.414920, "LoWC ratio");
    six(e.induced, 0.025464, "LoWC induced");
    six(e.unresolved, 0.389456, "LoWC unresolved");
}

#[test]
fn lowc_rule_matches_every_sample_row() {
    // §5.2: wcv = (tWcv exists ∧ dtWcv ≥ 1 s) on all 20 000 rows.
    let Some(t) = sample() else { return };
    for run in ["mit", "nom"] {
        let (wcv, tw, dt) =
            (t.col(&format!("{run}_wcv")), t.col(&format!("{run}_tWcv")), t.col(&format!("{run}_dtWcv")));
        for i in 0..wcv.len() {
            let first = (!tw[i].is_nan()).then_some(tw[i]);
            assert_eq!(is_lowc(first, dt[i]), wcv[i] == 1.0, "{run} row {}", i + 1);
        }
    }
}

#[test]
fn bootstrap_interval_is_plausible_and_reproducible() {
    let Some(t) = sample() else { return };
    let p = pairs(&t, "nmac");
    let cfg = BootstrapConfig::default();
    let r = evaluate(&p, &cfg).unwrap();
    println!("RR {:.6} CI [{:.6}, {:.6}] z0 {:.4}", r.estimate.ratio, r.ci.lo, r.ci.hi, r.ci.z0);
    assert_eq!((r.ci.resamples_used, r.ci.resamples_dropped), (1000, 0));
    // README §3: a plain percentile bootstrap (2000 resamples) gives roughly [0.097, 0.161];
    // the bias-corrected interval of 1000 resamples lies within ±0.01 of it.
    assert!((r.ci.lo - 0.097).abs() < 0.01 && (r.ci.hi - 0.161).abs() < 0.01, "{:?}", r.ci);
    assert!(r.ci.lo < r.estimate.ratio && r.estimate.ratio < r.ci.hi);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    // Same seed → identical interval; another seed → a different one.
    assert_eq!(bootstrap_ci(&p, &cfg).unwrap(), r.ci);
    assert_ne!(bootstrap_ci(&p, &BootstrapConfig { seed: 1, ..cfg }).unwrap().lo, r.ci.lo);
    // Safety case at the estimate: P(MAC) per nominal NMAC = RR × 0.025.
    let s = SafetyCase::default();
    assert!((s.p_mac_per_nominal_nmac(r.estimate.ratio) - 0.126765 * 0.025).abs() < 2e-8);
    assert!(s.meets_requirement(&r), "upper bound {} ≤ 0.30", r.ci.hi);
}
