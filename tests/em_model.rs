//! `encounters.md` §1.1–1.3 and §6 (a), (b): the em-model-manned-bayes files parse with the
//! documented layout, and the initial network reproduces P(L | G = 1, A = 4).

use crate::util::reference;
use seebeseen::encounter::{BayesSampler, DbnSemantics, EncounterModel, ZeroColumnPolicy};
use seebeseen::rng::{Purpose, substream};

fn model(name: &str) -> Option<EncounterModel> {
    let p = reference::path(&format!("em-model-manned-bayes/model/{name}"))?;
    Some(EncounterModel::read(&p).unwrap_or_else(|e| panic!("{e}")))
}

fn layers() -> Vec<[f64; 2]> {
    vec![[50.0, 500.0], [500.0, 1200.0], [1200.0, 3000.0], [3000.0, 5000.0]]
}

#[test]
fn count_lengths_and_quoted_columns() {
    for (name, g, sha) in [
        (
            "uncor_1200only_fwse_v1p2.txt",
            [504656544.0, 38562.0, 607856.0, 31862.0, 1722288.0],
            "a40e47d0cd0735055017f572036bba4fa30cc44b54a5eda256416d891b465786",
        ),
        (
            "uncor_1200only_fwme_v1p2.txt",
            [18596200.0, 42753.0, 131292.0, 8779.0, 105496.0],
            "2ba522ede4a10aa7b007b9ee8fbb6c4da2325578881c662e3f7b76c0cb30c3cf",
        ),
        (
            "uncor_1200only_rotorcraft_v1p2.txt",
            [37663495.0, 54573.0, 28722.0, 1840.0, 196282.0],
            "8556f14eab7117592439d4ed8c6e9551def98ef57aa62f1155772a447b75b34c",
        ),
    ] {
        let Some(m) = model(name) else { return };
        assert_eq!(m.sha256, sha);
        let n_init: usize = m.initial.tables.iter().flatten().map(|t| t.counts.len()).sum();
        let n_trans: usize = m.transition.tables.iter().flatten().map(|t| t.counts.len()).sum();
        assert_eq!((n_init, n_trans), (183_145, 74_480), "{name}");
        assert_eq!(m.initial.r, vec![5, 4, 4, 8, 5, 7, 7]);
        assert_eq!(m.transition.r, vec![5, 4, 4, 8, 5, 7, 7, 5, 7, 7]);
        assert_eq!(m.initial.tables[0].as_ref().unwrap().column_counts(0), &g, "{name} G column");
        assert_eq!(m.initial.order, (0..7).collect::<Vec<_>>());
        assert_eq!(m.temporal_map, vec![(4, 7), (5, 8), (6, 9)]);
        assert_eq!(m.zero_bins, vec![None, None, None, None, Some(2), Some(3), Some(3)]);
        // Transition parents (§1.1), 0-based: L, v, vdot, hdot, psidot / A, L, vdot, hdot, psidot / L, v, vdot, psidot.
        assert_eq!(m.transition.parents[7], vec![2, 3, 4, 5, 6]);
        assert_eq!(m.transition.parents[8], vec![1, 2, 4, 5, 6]);
        assert_eq!(m.transition.parents[9], vec![2, 3, 4, 6]);
        assert_eq!(m.initial.labels[6], "\"\\dot \\psi\"");
        assert_eq!(m.boundaries[0], Vec::<f64>::new());
        assert_eq!(m.boundaries[5], vec![-2000.0, -1250.0, -750.0, -250.0, 250.0, 750.0, 1250.0, 2000.0]);
    }
    let Some(fwse) = model("uncor_1200only_fwse_v1p2.txt") else { return };
    let a = fwse.initial.tables[1].as_ref().unwrap();
    assert_eq!(a.column_counts(0), &[595912.0, 1012864.0, 34885874.0, 468161894.0]);
    // L | G = 1, A = 4 sums to N(A = 4 | G = 1).
    let l = fwse.initial.tables[2].as_ref().unwrap();
    let col = l.column(&[0, 3, 0, 0, 0, 0, 0]);
    assert_eq!(l.column_counts(col).iter().sum::<f64>(), 468161894.0);
    assert_eq!(fwse.initial.tables[6].as_ref().unwrap().zero_columns(), 18_009);
    assert_eq!(fwse.resample_rates, vec![0.0, 0.0, 0.0131618, 0.0170719, 0.0630269, 0.0557412, 0.116801]);
    let Some(rotor) = model("uncor_1200only_rotorcraft_v1p2.txt") else { return };
    assert_eq!(
        rotor.initial.tables[1].as_ref().unwrap().column_counts(0),
        &[245663.0, 310346.0, 4891906.0, 32215580.0]
    );
}

#[test]
fn altitude_layer_given_g1_a4_matches_spec() {
    for (name, expected) in [
        ("uncor_1200only_fwse_v1p2.txt", [0.036, 0.221, 0.492, 0.252]),
        ("uncor_1200only_rotorcraft_v1p2.txt", [0.177, 0.530, 0.256, 0.037]),
    ] {
        let Some(m) = model(name) else { return };
        // Exact conditional from the counts.
        let l = m.initial.tables[2].as_ref().unwrap();
        let col = l.column_counts(l.column(&[0, 3, 0, 0, 0, 0, 0]));
        let total: f64 = col.iter().sum();
        for k in 0..4 {
            assert!((col[k] / total - expected[k]).abs() < 5e-4, "{name} exact L={} {}", k + 1, col[k] / total);
        }
        // Sampled through the network with presets G = 1, A = 4.
        let s = BayesSampler::new(m, 1, 4, layers(), DbnSemantics::Markov, ZeroColumnPolicy::Redraw).unwrap();
        let n = 40_000;
        let mut hits = [0usize; 4];
        for i in 0..n {
            let x = s.sample_initial_bins(&mut substream(11, 1, Purpose("test/initial"), i)).unwrap();
            assert_eq!((x[0], x[1]), (0, 3));
            hits[x[2]] += 1;
        }
        for k in 0..4 {
            let p = hits[k] as f64 / n as f64;
            let sd = (expected[k] * (1.0 - expected[k]) / n as f64).sqrt();
            assert!((p - expected[k]).abs() < 4.0 * sd + 5e-4, "{name} L={}: {p} vs {}", k + 1, expected[k]);
        }
    }
}

#[test]
fn aircraft_samples_follow_section_1_7() {
    let Some(m) = model("uncor_1200only_fwse_v1p2.txt") else { return };
    let v_edges = m.boundaries[3].clone();
    let mut means = Vec::new();
    for dbn in [DbnSemantics::Markov, DbnSemantics::HeadCompat] {
        let s = BayesSampler::new(m.clone(), 1, 4, layers(), dbn, ZeroColumnPolicy::Redraw).unwrap();
        let mut changes = 0usize;
        for i in 0..300 {
            let a = s.sample(&mut substream(5, i, Purpose("test/aircraft"), 0), 220).unwrap();
            let kt = a.initial.v_ftps / 1.687_809_722_222_22;
            assert!(kt >= v_edges[0] && kt <= v_edges[8]);
            assert!((50.0..=5000.0).contains(&a.initial.h_ft));
            let rows = a.script.rows();
            assert_eq!(rows[0].t_s, 0.0);
            assert!(rows.windows(2).all(|w| w[1].t_s > w[0].t_s && w[1].t_s.fract() == 0.0 && w[1].t_s < 220.0));
            // Vertical rate below airspeed; pitch from the initial vertical rate.
            assert!(a.initial.v_ftps > rows[0].dh_ftps.abs());
            assert!((a.initial.theta_rad.sin() * a.initial.v_ftps - rows[0].dh_ftps).abs() < 1e-9);
            assert!(
                rows.iter()
                    .all(|r| r.dh_ftps.abs() <= 2000.0 / 60.0 && r.dpsi_radps.abs() <= 8f64.to_radians() + 1e-12)
            );
            changes += rows.len() - 1;
        }
        eprintln!("{dbn:?}: mean control rows after t = 0 per 220 s: {:.1}", changes as f64 / 300.0);
        means.push(changes as f64 / 300.0);
    }
    // §1.4: 11.5 (Markov) vs 23.8 (HEAD) mean bin changes per 220 s trajectory. A control row is
    // written in every second with a bin change or a within-bin resample of vdot/hdot/psidot
    // (§1.5, fwse rates 0.0630, 0.0557, 0.1168/s): P(resample second) = 1 − Π(1 − rate) = 0.2185, so
    // rows ≈ 219·0.2185 + (1 − 0.2185)·changes = 47.9 + 0.78·changes → 56.9 and 66.5.
    let p_res = 1.0 - (1.0 - 0.0630269) * (1.0 - 0.0557412) * (1.0 - 0.116801);
    let rows = |changes: f64| 219.0 * p_res + (1.0 - p_res) * changes;
    assert!((means[0] - rows(11.5)).abs() < 3.0, "Markov rows {} vs {}", means[0], rows(11.5));
    assert!((means[1] - rows(23.8)).abs() < 4.0, "HEAD-compat rows {} vs {}", means[1], rows(23.8));
}

/// §1.7 step 2: with quantisation on, level aircraft (initial ḣ = 0) start on a multiple of
/// 500 ft within 250 ft of the unquantised draw, everything else is unchanged (same stream).
#[test]
fn altitude_quantisation_applies_to_level_aircraft_only() {
    let Some(m) = model("uncor_1200only_fwse_v1p2.txt") else { return };
    let plain = BayesSampler::new(m, 1, 4, layers(), DbnSemantics::Markov, ZeroColumnPolicy::Redraw).unwrap();
    let quant = plain.clone().with_quantized_altitude(true);
    let (mut level, mut other) = (0, 0);
    for i in 0..400 {
        let a = plain.sample(&mut substream(5, i, Purpose("test/quantise"), 0), 60).unwrap();
        let b = quant.sample(&mut substream(5, i, Purpose("test/quantise"), 0), 60).unwrap();
        assert_eq!(a.script, b.script);
        if a.script.rows()[0].dh_ftps == 0.0 {
            level += 1;
            assert_eq!(b.initial.h_ft % 500.0, 0.0, "{}", b.initial.h_ft);
            assert!((b.initial.h_ft - a.initial.h_ft).abs() <= 250.0);
        } else {
            other += 1;
            assert_eq!(a.initial, b.initial);
        }
    }
    assert!(level > 50 && other > 50, "level {level}, climbing/descending {other}");
}
