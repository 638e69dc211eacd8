//! Spec `visual-acquisition.md` §5: V1, V2, V3 (closed form, stepped midpoint rule, Monte
//! Carlo), V5, V6 with the DEGAS c172 table, V7 through the airframe library.

use crate::util::reference;
use seebeseen::acquisition::closed_form::{head_on_hazard, head_on_hazard_raw};
use seebeseen::acquisition::{AcquisitionProcess, Hazard, HazardParams, ObserverConfig, ObserverStreams};
use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
use seebeseen::math::{Attitude, Vec3};
use seebeseen::tables::AirframeLibrary;
use seebeseen::units::visual::{FT_PER_NMI, FTPS_PER_KT};

fn p_of(lam: f64) -> f64 {
    -(-lam).exp_m1()
}

fn hazard(r_nmi: f64, dlim_arcmin: f64) -> Hazard {
    Hazard::new(HazardParams { visual_range_nmi: r_nmi, dlim_arcmin, ..Default::default() }).unwrap()
}

#[test]
fn v1_pure_inverse_square() {
    // Λ = β·A/(v²·τ), β 17000, A 35 ft², no R, no RLIM, start at ∞.
    let rows: [(f64, [f64; 3]); 5] = [
        (100.0, [0.82458, 0.64807, 0.50154]),
        (200.0, [0.35283, 0.22978, 0.15975]),
        (310.0, [0.16566, 0.10298, 0.06989]),
        (380.0, [0.11356, 0.06977, 0.04707]),
        (500.0, [0.06725, 0.04091, 0.02746]),
    ];
    let lam12 = [1.74056, 0.43514, 0.18112, 0.12054, 0.06962];
    let h = hazard(f64::INFINITY, 0.0);
    for ((v_kt, ps), l12) in rows.iter().zip(lam12) {
        let v = v_kt * FTPS_PER_KT;
        for (tau, want) in [12.0, 20.0, 30.0].iter().zip(ps) {
            let lam = head_on_hazard(&h, 17000.0, 35.0, v, f64::INFINITY, v * tau);
            assert!((lam - 17000.0 * 35.0 / (v * v * tau)).abs() < 1e-12 * lam);
            assert!((p_of(lam) - want).abs() < 1e-4 * 0.5, "v {v_kt} τ {tau}: {}", p_of(lam));
            if *tau == 12.0 {
                assert!((lam - l12).abs() < 1e-5, "Λ {lam} vs {l12}");
            }
        }
        // Λ ∝ 1/v² at fixed τ, linear in β and A.
        let base = head_on_hazard(&h, 17000.0, 35.0, v, f64::INFINITY, v * 12.0);
        let twice_v = head_on_hazard(&h, 17000.0, 35.0, 2.0 * v, f64::INFINITY, 2.0 * v * 12.0);
        assert!((base / twice_v - 4.0).abs() < 1e-12);
        assert!((head_on_hazard(&h, 8500.0, 35.0, v, f64::INFINITY, v * 12.0) - base / 2.0).abs() < 1e-14);
        assert!((head_on_hazard(&h, 17000.0, 70.0, v, f64::INFINITY, v * 12.0) - 2.0 * base).abs() < 1e-14);
    }
}

#[test]
fn v2_atc151_nominal() {
    let (a, beta) = (35.0, 17000.0);
    for (v_kt, p_inv, p_rlim, p_att, p_full) in
        [(380.0, 0.11356, 0.07699, 0.06831, 0.05723), (310.0, 0.16566, 0.12328, 0.10850, 0.09549)]
    {
        let v = v_kt * FTPS_PER_KT;
        let r_end = v * 12.0;
        let no_r = hazard(f64::INFINITY, 1.0);
        let full = hazard(20.0, 1.0);
        assert!((no_r.rlim_ft(a) - 22_949.4).abs() < 0.05);
        let inv = head_on_hazard_raw(beta * a, 0.0, v, f64::INFINITY, r_end);
        let rlim_only = head_on_hazard(&no_r, beta, a, v, f64::INFINITY, r_end);
        // "R = 20 nmi, no RLIM": attenuation from r = ∞ (no cutoff, no R cap).
        let att = head_on_hazard_raw(beta * a, full.k_per_ft(), v, f64::INFINITY, r_end);
        let lam_full = head_on_hazard(&full, beta, a, v, f64::INFINITY, r_end);
        for (got, want, what) in [
            (inv, p_inv, "no attenuation"),
            (rlim_only, p_rlim, "RLIM only"),
            (att, p_att, "R only"),
            (lam_full, p_full, "full"),
        ] {
            assert!((p_of(got) - want).abs() < 1e-4, "{v_kt} kt {what}: {} vs {want}", p_of(got));
        }
        if v_kt == 380.0 {
            assert!((lam_full - 0.058935).abs() < 1e-6, "quadrature value {lam_full}");
            assert!((r_end / FT_PER_NMI - 1.2667).abs() < 1e-4);
            let two = head_on_hazard(&full, 2.0 * beta, a, v, f64::INFINITY, r_end);
            assert!((p_of(two) - 0.11119).abs() < 1e-4);
        }
    }
}

const V3: [(f64, f64); 8] = [
    (120.0, 0.0),
    (90.0, 0.0),
    (60.0, 0.00832),
    (45.0, 0.02448),
    (30.0, 0.07637),
    (20.0, 0.18265),
    (12.0, 0.41202),
    (5.0, 0.86807),
];

fn v3_config() -> ObserverConfig {
    ObserverConfig { hazard: HazardParams { visual_range_nmi: 5.0, ..Default::default() }, ..ObserverConfig::default() }
}

#[test]
fn v3_time_series_closed_form() {
    let h = hazard(5.0, 1.0);
    let v = 200.0 * FTPS_PER_KT;
    assert_eq!(h.rlim_ft(110.0), 5.0 * FT_PER_NMI);
    for (tau, want) in V3 {
        let p = p_of(head_on_hazard(&h, 17000.0, 110.0, v, f64::INFINITY, v * tau));
        assert!((p - want).abs() < 1e-4, "τ {tau}: {p} vs {want}");
    }
    let p1 = p_of(head_on_hazard(&h, 17000.0, 110.0, v, f64::INFINITY, v * 1.0));
    assert!((p1 - 1.0).abs() < 1e-5);
}

/// Midpoint looks of the V3 approach: τ from 200 s to 12 s in 0.1 s steps.
fn v3_looks() -> Vec<Look> {
    let v = 200.0 * FTPS_PER_KT;
    (0..1880).map(|k| Look::head_on(v * (200.0 - 0.1 * k as f64 - 0.05), v)).collect()
}

#[test]
fn v3_stepped_midpoint_rule() {
    let mut obs = AcquisitionProcess::new(&v3_config(), -200.0, ObserverStreams::keyed(0, 0, 0)).unwrap();
    for l in v3_looks() {
        obs.step(&l, 110.0).unwrap();
    }
    assert!((obs.t_s() + 12.0).abs() < 1e-9);
    let p = p_of(obs.cumulative_hazard());
    // Spec: midpoint 0.412012 vs exact 0.412016.
    assert!((p - 0.412012).abs() < 1.5e-6, "midpoint P {p}");
}

#[test]
fn v3_monte_carlo_agrees_with_closed_form() {
    // Steps before RLIM (τ > 90 s) have λ = 0 and draw nothing; skipping them keeps the
    // test fast without changing any draw. Runs are independent keyed streams, so the
    // parallel split does not change the result.
    use rayon::prelude::*;
    let all = v3_looks();
    let h = hazard(5.0, 1.0);
    let first = all.iter().position(|l| l.range_ft <= h.rlim_ft(110.0)).unwrap();
    let t0 = -200.0 + 0.1 * first as f64;
    let looks = &all[first..];
    let cfg = v3_config();
    let n = 100_000u64;
    let (hits, t_sum) = (0..n)
        .into_par_iter()
        .map(|id| {
            let mut obs = AcquisitionProcess::new(&cfg, t0, ObserverStreams::keyed(2026, id, 0)).unwrap();
            for l in looks {
                if obs.step(l, 110.0).unwrap().acquired {
                    return (1u64, obs.t_s());
                }
            }
            (0, 0.0)
        })
        .reduce(|| (0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    let exact = p_of(head_on_hazard(
        &hazard(5.0, 1.0),
        17000.0,
        110.0,
        200.0 * FTPS_PER_KT,
        f64::INFINITY,
        200.0 * FTPS_PER_KT * 12.0,
    ));
    assert!((exact - 0.412016).abs() < 1e-6);
    let p_hat = hits as f64 / n as f64;
    let sigma = (exact * (1.0 - exact) / n as f64).sqrt();
    assert!((p_hat - exact).abs() < 3.0 * sigma, "MC {p_hat} vs exact {exact} (3σ = {})", 3.0 * sigma);
    // Acquisitions happen inside RLIM (τ ≤ 90 s) and before τ = 12 s.
    let mean_t = t_sum / hits as f64;
    assert!(mean_t > -90.0 && mean_t < -12.0, "{mean_t}");
}

#[test]
fn v5_rlim() {
    let h = hazard(f64::INFINITY, 1.0);
    for (a, r) in [(25.0, 19_395.8), (35.0, 22_949.4), (110.0, 40_684.9), (430.0, 80_439.8), (5018.0, 274_790.9)] {
        assert!((h.rlim_ft(a) - r).abs() < 0.06, "A {a}: {}", h.rlim_ft(a));
    }
    assert_eq!(hazard(20.0, 1.0).rlim_ft(5018.0), 20.0 * FT_PER_NMI);
}

fn degas_library() -> Option<AirframeLibrary> {
    let dir = reference::path("degas-target-area")?;
    Some(AirframeLibrary::from_dir(&dir).unwrap_or_else(|e| panic!("{e}")))
}

#[test]
fn v6_body_frame_bilinear_lookup_c172() {
    let Some(lib) = degas_library() else { return };
    let c172 = AreaLookup::new(lib.get("c172").unwrap(), PoleRows::RowMean);
    assert!((c172.area_ft2(7.5, 7.5) - 154.0).abs() < 1e-12);
    let d = f64::to_radians;
    let cases: [(Attitude, Vec3, f64, f64, f64); 6] = [
        (Attitude::new(d(90.0), 0.0, 0.0), Vec3::new(6076.0, 0.0, -1000.0), 270.0, 9.346, 154.76),
        (Attitude::new(d(90.0), 0.0, d(30.0)), Vec3::new(6076.0, 0.0, -1000.0), 270.0, -20.654, 191.12),
        (Attitude::new(0.0, 0.0, 0.0), Vec3::new(6076.0, 0.0, 0.0), 0.0, 0.0, 110.0),
        (Attitude::new(d(180.0), 0.0, 0.0), Vec3::new(6076.0, 0.0, 0.0), 180.0, 0.0, 110.0),
        (Attitude::new(0.0, d(10.0), 0.0), Vec3::new(0.0, 6076.0, 0.0), 90.0, 0.0, 118.0),
        (Attitude::new(d(45.0), d(5.0), d(-20.0)), Vec3::new(3000.0, 3000.0, -2000.0), 7.187, 18.970, 210.42),
    ];
    for (att, own_ned_ft, az, el, a) in cases {
        let tgt = Pose::at(Vec3::zeros(), att).unwrap();
        let own = Pose::at(own_ned_ft, Attitude::default()).unwrap();
        let look = Look::between(&own, &tgt);
        let got_a = c172.area_ft2(look.view_az_deg, look.view_el_deg);
        let daz = (look.view_az_deg - az + 180.0).rem_euclid(360.0) - 180.0;
        assert!(daz.abs() < 5e-4 && (look.view_el_deg - el).abs() < 5e-4, "{look:?} vs ({az}, {el})");
        assert!((got_a - a).abs() < 5e-3, "A {got_a} vs {a}");
        // DEGAS ENU input gives the same look.
        let own_enu =
            Pose::degas_enu(own_ned_ft.x, own_ned_ft.y, -own_ned_ft.z, 0.0, 0.0, 0.0, Attitude::default()).unwrap();
        assert_eq!(Look::between(&own_enu, &tgt), look);
    }
}

#[test]
fn v7_degas_directory_loads_with_warnings_and_suggestions() {
    let Some(lib) = degas_library() else { return };
    assert_eq!(lib.len(), 177);
    // Worst DEGAS table deviation is 0.97 %: no table crosses the 1 % warning threshold.
    assert!(lib.warnings().is_empty(), "{:?}", lib.warnings());
    let e = lib.get("c173").unwrap_err().to_string();
    assert!(e.starts_with("unknown aircraft type \"c173\""), "{e}");
    assert!(e.contains("c172"), "{e}");
    assert_eq!(lib.get("B738").unwrap().at(0, 6), 1675.0);
}

#[test]
fn v8_degas_compat_c172() {
    use seebeseen::acquisition::degas_compat::{DegasParams, DegasState, block_step, nearest_row};
    let Some(lib) = degas_library() else { return };
    let c172 = lib.get("c172").unwrap();
    // §2.3 lookup vectors: L1 nearest, no wrap, first row wins ties.
    for (ths, thz, az, el, a) in [
        (7.4, 0.0, 0.0, 0.0, 110.0),
        (7.5, 7.5, 0.0, 0.0, 110.0),
        (-30.0, 0.0, 0.0, 0.0, 110.0),
        (-90.0, 0.0, 0.0, 0.0, 110.0),
        (359.0, 0.0, 360.0, 0.0, 110.0),
        (200.0, -50.0, 195.0, -45.0, 369.0),
        (270.0, -20.66, 270.0, -15.0, 167.0),
    ] {
        assert_eq!(nearest_row(c172, ths, thz), (az, el, a), "({ths}, {thz})");
    }
    // V8: ownship 150 kt north, intruder 110 kt south, head-on (RDOT 260 kt).
    let kt = FT_PER_NMI / 3600.0;
    let own = DegasState { n_dot_ftps: 150.0 * kt, ..Default::default() };
    let pacq = |rng_ft: f64, t2_s: f64| {
        let intr = DegasState { n_ft: rng_ft, n_dot_ftps: -110.0 * kt, ..Default::default() };
        let s = block_step(&intr, &own, c172, &DegasParams { t2_s, ..Default::default() });
        assert!((s.rdot_kt - 260.0).abs() < 1e-9);
        (s.pacq, s.rng2)
    };
    for r in [6076.0, 1000.0, 1.0] {
        assert_eq!(pacq(r, 0.0).0, 0.0);
    }
    assert!((pacq(0.1, 0.0).0 - 0.998889).abs() < 1e-6, "{}", pacq(0.1, 0.0).0);
    let (p20, rng2) = pacq(6076.0, 20.0);
    assert!(p20 == 0.0 && (rng2 - 876.0).abs() < 1e-9);
    let (p30, rng2) = pacq(6076.0, 30.0);
    assert!(p30 == 1.0 && (rng2 + 1724.0).abs() < 1e-9);
}

#[test]
fn builtin_tables_match_the_committed_pack() {
    let committed = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("area_tables/areas.bin");
    match AirframeLibrary::builtin() {
        Ok(lib) => {
            assert!(committed.is_file());
            let from_file = AirframeLibrary::from_path(&committed).unwrap();
            assert_eq!(lib.designators().collect::<Vec<_>>(), from_file.designators().collect::<Vec<_>>());
            assert!(!lib.is_empty());
            // The embedded pack holds exactly the numbers of the committed CSVs.
            let csvs = AirframeLibrary::from_dir(committed.parent().unwrap()).unwrap();
            for icao in lib.designators() {
                if let Ok(csv) = csvs.get(icao) {
                    assert_eq!(csv.values_ft2(), lib.get(icao).unwrap().values_ft2(), "{icao}");
                }
            }
            // The lookup works on every built-in table.
            let c172 = AreaLookup::new(lib.get("c172").unwrap(), PoleRows::RowMean);
            assert!(c172.head_on_ft2() > 0.0 && c172.area_ft2(7.187, 18.970) > c172.head_on_ft2());
        }
        Err(e) => {
            assert!(!committed.is_file(), "areas.bin exists but is not embedded: {e}");
            assert!(e.to_string().contains("no built-in area tables"));
        }
    }
}

mod look_symmetry {
    use proptest::prelude::*;
    use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
    use seebeseen::math::{Attitude, Mat3, Vec3};
    use seebeseen::tables::{AreaTable, AzElGrid};

    /// Left/right and antipodally symmetric (an orthographic silhouette of a symmetric body).
    fn symmetric() -> AreaLookup {
        let g = AzElGrid::default();
        let f = |az: f64, el: f64| {
            let (a, e) = (az.to_radians(), el.to_radians());
            120.0 + 300.0 * e.sin().powi(2) + 40.0 * a.sin().powi(2) * e.cos().powi(2)
        };
        AreaLookup::new(
            &AreaTable::new(g, g.cells().map(|(az, el)| f(az % 360.0, el)).collect()).unwrap(),
            PoleRows::RowMean,
        )
    }

    proptest! {
        #[test]
        fn mirrored_and_reversed_lines_of_sight_see_the_same_area(
            psi in -3.2f64..3.2, theta in -1.5f64..1.5, phi in -3.2f64..3.2,
            x in -3e4f64..3e4, y in -3e4f64..3e4, z in -5e3f64..5e3,
        ) {
            prop_assume!(x.hypot(y) > 100.0);
            let table = symmetric();
            let att = Attitude::new(psi, theta, phi);
            let tgt = Pose::at(Vec3::zeros(), att).unwrap();
            let c = att.ned_to_body();
            let l = Vec3::new(x, y, z);
            let area = |l: Vec3| {
                let look = Look::between(&Pose::at(l, Attitude::default()).unwrap(), &tgt);
                table.area_ft2(look.view_az_deg, look.view_el_deg)
            };
            // Reflection in the target's plane of symmetry (body x–z plane).
            let mirror = c.transpose() * Mat3::from_diagonal(&Vec3::new(1.0, -1.0, 1.0)) * c * l;
            prop_assert!((area(l) - area(mirror)).abs() < 1e-6, "{} vs {}", area(l), area(mirror));
            // Viewing from the opposite side: (az + 180, −el).
            prop_assert!((area(l) - area(-l)).abs() < 1e-6);
        }
    }
}
