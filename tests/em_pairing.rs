//! `encounters.md` §3 and §6 (c), (d): weight vectors, generated sets meet their constraints,
//! the weighted HMD histogram is flat over the proposal, determinism across counts, threads, shards.

use std::path::PathBuf;

use crate::util::reference;
use seebeseen::dynamics::{PointMass, fly};
use seebeseen::encounter::{Bins, EllipticArgument, EncounterConfig, Shard, hmd_weight, vrelnorm_ftps};
use seebeseen::units::encounter::KT_PER_FTPS;

#[test]
fn weight_test_vectors_of_spec_3_6() {
    let Some(p) = reference::path("degas-oracles/em-pairing-example/metadata.csv") else { return };
    let mut rdr = csv::Reader::from_path(p).unwrap();
    let h = rdr.headers().unwrap().clone();
    let col = |n: &str| h.iter().position(|x| x == n).unwrap();
    let hmd = Bins::new(
        &[-18240.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 18240.0],
        &[1.0 / 1.5, 1.0 / 1.25, 1.0, 1.0, 1.0 / 1.25, 1.0 / 1.5],
    )
    .unwrap();
    let vmd =
        Bins::new(&[-1500.0, -500.0, -100.0, 0.0, 100.0, 500.0, 1500.0], &[0.5, 1.0 / 1.5, 1.0, 1.0, 1.0 / 1.5, 0.5])
            .unwrap();
    // d = 0 except the ownship of encounter 4 (README §4 table).
    let d_own = [0.0, 0.0, 0.0, -4.617601435639244, 0.0];
    let exact_expected = [103.937, 174.726, 190.111, 73.973, 27.828];
    for (i, rec) in rdr.records().enumerate() {
        let r = rec.unwrap();
        let f = |n: &str| r[col(n)].parse::<f64>().unwrap();
        let hz = |kt: f64, d: f64| ((kt / KT_PER_FTPS).powi(2) - d * d).max(0.1).sqrt();
        let (v1, v2) = (hz(f("ownSpeedAtTCA_kt"), d_own[i]), hz(f("intSpeedAtTCA_kt"), 0.0));
        let hw = hmd_weight(&hmd, f("hmd"), 10.0 * 6076.115);
        let vw = 1.0 / vmd.acceptance(vmd.bin(f("vmd")).unwrap());
        let compat = vrelnorm_ftps(v1, v2, d_own[i], 0.0, EllipticArgument::Compat) * hw * vw;
        assert!((compat - f("w")).abs() < 1e-9 * f("w"), "encounter {}: {compat} vs {}", i + 1, f("w"));
        let exact = vrelnorm_ftps(v1, v2, d_own[i], 0.0, EllipticArgument::Exact) * hw * vw;
        assert!((exact - exact_expected[i]).abs() < 1e-3, "encounter {} exact {exact}", i + 1);
    }
}

fn configs_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/encounters")
}

fn fixed_wing() -> Option<seebeseen::encounter::Generator> {
    let models = reference::path("em-model-manned-bayes/model")?;
    let p = configs_dir().join("fixed-wing.toml");
    let cfg = EncounterConfig::read(&p).unwrap_or_else(|e| panic!("{e}"));
    Some(cfg.resolve(&p, &[models], None).unwrap_or_else(|e| panic!("{e}")))
}

/// Re-flies a record and checks R(0) ≥ 3.5 nmi, the whole-encounter filters and the outcome.
#[test]
fn em_pairing_enforces_3p5_nmi_and_filters() {
    let Some(g) = fixed_wing() else { return };
    let (recs, rej) = g.generate(7, 1..=120, &|| {}).unwrap();
    eprintln!("fixed-wing: 120 encounters, {} trials, rejections {rej:?}", recs.iter().map(|r| r.trials).sum::<u64>());
    let m = PointMass::em_core();
    let mut tracks = [Vec::new(), Vec::new()];
    for r in &recs {
        for (a, track) in r.aircraft.iter().zip(tracks.iter_mut()) {
            fly(&m, &a.initial_state(), &a.script().unwrap(), 2200, track);
            for s in track.iter() {
                assert!((200.0..=4000.0).contains(&s.h_ft), "id {} alt {}", r.id, s.h_ft);
                assert!((60.0..=250.0).contains(&(s.v_ftps * KT_PER_FTPS)), "id {} speed", r.id);
            }
        }
        let range = |n: usize| (tracks[1][n].n_ft - tracks[0][n].n_ft).hypot(tracks[1][n].e_ft - tracks[0][n].e_ft);
        assert!(range(0) >= 3.5 * 6076.115, "id {}: R(0) {} ft", r.id, range(0));
        assert!((range(0) - r.outcome.r0_ft).abs() < 1e-6);
        let (n_min, hmd) = (0..=2200).map(|n| (n, range(n))).min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert!((hmd - r.outcome.hmd_ft).abs() < 1e-6, "re-flown hmd {hmd} vs {}", r.outcome.hmd_ft);
        assert!((hmd - r.hmd_sampled_ft.abs()).abs() < 500.0);
        assert!(n_min as f64 * 0.1 >= 179.0);
        // §3.4–3.5 geometry at tCPA: ownship heading north, intruder at the sampled relative
        // heading, relative position = hmd ⟂ the horizontal relative velocity.
        let (o, i) = (&tracks[0][1800], &tracks[1][1800]);
        let wrap = |a: f64| seebeseen::math::wrap_rad_pi(a);
        assert!(wrap(o.psi_rad).abs() < 1e-9, "ownship heading at tCPA {}", o.psi_rad);
        assert!(wrap(i.psi_rad - r.intruder_heading_rad).abs() < 1e-9);
        let hv = |s: &seebeseen::dynamics::AircraftState| {
            let h = (s.v_ftps.powi(2) - (s.v_ftps * s.theta_rad.sin()).powi(2)).max(0.1).sqrt();
            (h * s.psi_rad.cos(), h * s.psi_rad.sin())
        };
        let (vo, vi) = (hv(o), hv(i));
        let (vr, dp) = ((vi.0 - vo.0, vi.1 - vo.1), (i.n_ft - o.n_ft, i.e_ft - o.e_ft));
        let cross = (dp.0 * vr.1 - dp.1 * vr.0) / vr.0.hypot(vr.1);
        assert!((cross - r.hmd_sampled_ft).abs() < 1e-6, "signed CPA offset {cross} vs {}", r.hmd_sampled_ft);
        assert!((dp.0 * vr.0 + dp.1 * vr.1).abs() < 1e-6 * vr.0.hypot(vr.1) * (1.0 + dp.0.hypot(dp.1)));
        assert!(r.vmd_sampled_ft.abs() < 450.0 && r.weight > 0.0);
        assert_eq!(r.aircraft[0].class.as_deref(), Some("fwse"));
        assert!(r.aircraft[0].n_ft == 0.0 && r.aircraft[0].e_ft == 0.0);
    }
}

#[test]
fn determinism_across_counts_threads_and_shards() {
    let Some(g) = fixed_wing() else { return };
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let (all, _) = pool(2).install(|| g.generate(3, 1..=24, &|| {})).unwrap();
    let (one_thread, _) = pool(1).install(|| g.generate(3, 1..=24, &|| {})).unwrap();
    assert_eq!(all, one_thread);
    let mut sharded = Vec::new();
    for i in 0..5 {
        sharded.extend(g.generate(3, Shard::new(i, 5).unwrap().ids(24), &|| {}).unwrap().0);
    }
    assert_eq!(all, sharded);
    // A larger count keeps the first encounters unchanged.
    let (more, _) = g.generate(3, 1..=30, &|| {}).unwrap();
    assert_eq!(all[..], more[..24]);
    assert_ne!(g.generate(4, 1..=1, &|| {}).unwrap().0[0], all[0]);
}

#[test]
fn weighted_hmd_histogram_is_flat_over_the_proposal() {
    // Synthetic aircraft (fast) with a strongly non-uniform proposal: 1 : 6 : 1 bin masses.
    let mut cfg = EncounterConfig::builtin_synthetic();
    cfg.hmd_proportions = vec![1.0, 6.0, 1.0];
    let g = cfg.resolve(std::path::Path::new("<builtin>"), &[], None).unwrap();
    let (recs, _) = g.generate(1, 1..=4000, &|| {}).unwrap();
    let bins = 8;
    let mut w = vec![0.0; bins];
    let mut n = vec![0usize; bins];
    for r in &recs {
        let i = (((r.hmd_sampled_ft + 2000.0) / 4000.0) * bins as f64) as usize;
        w[i.min(bins - 1)] += r.hmd_weight;
        n[i.min(bins - 1)] += 1;
    }
    let total: f64 = w.iter().sum();
    for i in 0..bins {
        let frac = w[i] / total;
        // Relative standard error of a bin ≈ 1/√n_i.
        let tol = 4.0 / (n[i] as f64).sqrt() / bins as f64;
        assert!((frac - 1.0 / bins as f64).abs() < tol + 0.005, "bin {i}: {frac} (n {})", n[i]);
    }
    // The raw counts are far from flat (proposal 1:6:1), so the test has power.
    assert!(n[3] > 3 * n[0]);
    assert!(recs.iter().all(|r| r.outcome.r0_ft >= 3.5 * 6076.115));
}

#[test]
fn rotary_wing_set_generates_with_its_filters() {
    let Some(models) = reference::path("em-model-manned-bayes/model") else { return };
    let p = configs_dir().join("rotary-wing.toml");
    let g = EncounterConfig::read(&p).unwrap().resolve(&p, &[models], None).unwrap_or_else(|e| panic!("{e}"));
    let (recs, rej) = g.generate(5, 1..=40, &|| {}).unwrap();
    eprintln!("rotary-wing: 40 encounters, rejections {rej:?}");
    for r in &recs {
        assert!(r.aircraft.iter().all(|a| a.class.as_deref() == Some("rotorcraft")));
        assert!(
            r.aircraft
                .iter()
                .all(|a| (60.0..=250.0).contains(&(a.v_ftps * KT_PER_FTPS)) && (200.0..=4000.0).contains(&a.h_ft))
        );
        assert!(r.outcome.r0_ft >= 3.5 * 6076.115 && r.vmd_sampled_ft.abs() < 450.0);
    }
}

#[test]
fn at_cpa_filter_mode_checks_only_the_closest_approach() {
    let mut cfg = EncounterConfig::builtin_synthetic();
    cfg.filter_mode = seebeseen::encounter::FilterMode::AtCpa;
    cfg.ownship.min_alt_ft = Some(2000.0);
    let g = cfg.resolve(std::path::Path::new("<builtin>"), &[], None).unwrap();
    let (recs, _) = g.generate(2, 1..=60, &|| {}).unwrap();
    let m = PointMass::em_core();
    let mut below_somewhere = false;
    for r in &recs {
        let a = &r.aircraft[0];
        let mut t = Vec::new();
        fly(&m, &a.initial_state(), &a.script().unwrap(), 2200, &mut t);
        let n = (r.outcome.tca_s * 10.0).round() as usize;
        assert!(t[n].h_ft >= 2000.0, "id {} ownship {} ft at TCA", r.id, t[n].h_ft);
        below_somewhere |= t.iter().any(|s| s.h_ft < 2000.0);
    }
    assert!(below_somewhere, "whole-encounter behaviour would never go below 2000 ft");
}

/// The pre-flight VMD screen (src/encounter/screen.rs) changes nothing: the same encounters
/// (records byte for byte, trial counts included) with the screen on and off, for both sets.
#[test]
fn vmd_screen_does_not_change_encounters() {
    let Some(models) = reference::path("em-model-manned-bayes/model") else { return };
    for (file, n) in [("fixed-wing.toml", 150u64), ("rotary-wing.toml", 60)] {
        let p = configs_dir().join(file);
        let mut cfg = EncounterConfig::read(&p).unwrap_or_else(|e| panic!("{e}"));
        let on = cfg.resolve(&p, std::slice::from_ref(&models), None).unwrap().generate(3, 1..=n, &|| {}).unwrap();
        cfg.vmd_screen = seebeseen::encounter::VmdScreen::Off;
        let off = cfg.resolve(&p, std::slice::from_ref(&models), None).unwrap().generate(3, 1..=n, &|| {}).unwrap();
        let json = |r: &Vec<seebeseen::encounter::EncounterRecord>| serde_json::to_string(r).unwrap();
        assert_eq!(json(&on.0), json(&off.0), "{file}");
        assert!(
            on.1.vmd > 0 && on.1.vmd + on.1.filter == off.1.vmd + off.1.filter,
            "{file}: {:?} vs {:?}",
            on.1,
            off.1
        );
    }
}

/// The empirical basis of the VMD screen's bound: on real fwse and rotorcraft aircraft flown
/// to tCPA = 180 s at ≥ 60 kt throughout (slower ones are never screened), the height error
/// of the commanded-rate prediction stays below the lag budget B + 10 ft (the screen uses
/// 3·B + 100 ft per aircraft pair).
#[test]
fn vmd_screen_lag_budget_bounds_the_height_error() {
    use seebeseen::encounter::{BayesSampler, DbnSemantics, EncounterModel, ZeroColumnPolicy, screen_script};
    use seebeseen::rng::{Purpose, substream};
    let layers = vec![[50.0, 500.0], [500.0, 1200.0], [1200.0, 3000.0], [3000.0, 5000.0]];
    for name in ["uncor_1200only_fwse_v1p2.txt", "uncor_1200only_rotorcraft_v1p2.txt"] {
        let Some(p) = reference::path(&format!("em-model-manned-bayes/model/{name}")) else { return };
        let m = EncounterModel::read(&p).unwrap();
        let s = BayesSampler::new(m, 1, 4, layers.clone(), DbnSemantics::Markov, ZeroColumnPolicy::Redraw).unwrap();
        let (mut worst, mut track, mut screened) = (0.0f64, Vec::new(), 0);
        for i in 0..1500 {
            let a = s.sample(&mut substream(21, i, Purpose("test/screen"), 0), 220).unwrap();
            let sc = screen_script(&a, None, 1800, 2200);
            fly(&PointMass::em_core(), &a.initial, &a.script, 1800, &mut track);
            let err = (track[1800].h_ft - sc.h_cpa_pred_ft).abs();
            if sc.lag_budget_ft.is_infinite() {
                continue; // slower than 60 kt before tCPA: never screened
            }
            screened += 1;
            let ratio = err / (sc.lag_budget_ft + 10.0);
            worst = worst.max(ratio);
        }
        eprintln!("{name}: {screened} of 1500 aircraft screenable, worst error / (B + 10 ft) = {worst:.3}");
        assert!(worst < 1.0 && screened > 500, "{name}: {worst}, {screened}");
    }
}
