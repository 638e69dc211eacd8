//! Drone encounter sets (docs/encounters.md "Drone model", "Drone sets"): the `[role.drone]`
//! section's located errors, the geometry rules on generated drone encounters, determinism
//! across thread counts, hovering drones through the pairing, and the study's built-in names,
//! labels and default airframes.

use std::path::{Path, PathBuf};

use seebeseen::dynamics::{PointMass, fly};
use seebeseen::encounter::{EncounterConfig, Generator};
use seebeseen::study::GeneratorKind;
use seebeseen::study::experiment::SetSpec;
use seebeseen::study::sets::{resolve_set, source_is_synthetic};
use seebeseen::units::encounter::{FT_PER_NMI, KT_PER_FTPS};

fn config_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("configs/encounters").join(name)
}

/// A built-in drone set from its file (model files: the committed or embedded copies).
fn drone_set(name: &str, edit: impl Fn(&mut EncounterConfig)) -> Generator {
    let p = config_path(name);
    let mut cfg = EncounterConfig::read(&p).unwrap_or_else(|e| panic!("{e}"));
    edit(&mut cfg);
    cfg.resolve(&p, &[], p.parent()).unwrap_or_else(|e| panic!("{e}"))
}

/// The error of `drone-fwse.toml` with `from` replaced by `to` (parse or resolve).
fn error_of(from: &str, to: &str) -> String {
    let p = config_path("drone-fwse.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains(from), "{from:?} not in the config");
    let text = text.replacen(from, to, 1);
    let fake = Path::new("/x/drone.toml");
    match EncounterConfig::from_toml(&text, fake) {
        Err(e) => e.to_string(),
        Ok(c) => match c.resolve(fake, &[], p.parent()) {
            Err(e) => e.to_string(),
            Ok(_) => "<accepted>".into(),
        },
    }
}

#[test]
fn drone_section_errors_are_located() {
    let cases = [
        (
            "speed_kt = [20.0, 60.0]",
            "speed_kt = [60.0, 20.0]",
            "/x/drone.toml: field ownship.drone.speed_kt: [60.0, 20.0] (expected finite kt with 1.007 < lo ≤ hi < 661: the point-mass speed limits)",
        ),
        (
            "p_turn_per_s = 0.02",
            "p_turn_per_s = -0.02",
            "/x/drone.toml: field ownship.drone.p_turn_per_s: -0.02 (expected a probability in [0, 1])",
        ),
        (
            "alt_ft = [250.0, 1150.0]",
            "alt_ft = [250.0, inf]",
            "/x/drone.toml: field ownship.drone.alt_ft: [250.0, inf] (expected finite ft AGL with 0 ≤ lo ≤ hi)",
        ),
        (
            "hover_fraction = 0.0",
            "hover_fraction = nan",
            "/x/drone.toml: field ownship.drone.hover_fraction: NaN (expected a probability in [0, 1])",
        ),
        (
            "vs_fpm = [100.0, 500.0]",
            "vs_fpm = [100.0, 2500.0]",
            "/x/drone.toml: field ownship.drone.vs_fpm: [100.0, 2500.0] (expected finite ft/min with 0 ≤ lo ≤ hi < 2025, the minimum speed speed_kt[0])",
        ),
        (
            "turn_duration_s = [5, 30]",
            "turn_duration_s = [5.0, 30]",
            "/x/drone.toml: line 38: invalid type: floating point `5.0`, expected u32",
        ),
        (
            "p_climb_per_s = 0.01",
            "p_climb_per_min = 0.6",
            "/x/drone.toml: line 39: unknown field `p_climb_per_min`, expected one of `speed_kt`, `alt_ft`, `hover_fraction`, `p_turn_per_s`, `turn_rate_deg_s`, `turn_duration_s`, `p_climb_per_s`, `vs_fpm`, `climb_duration_s`",
        ),
        (
            "max_alt_ft = 1200.0              # open choice (as min_alt_ft)",
            "max_alt_ft = 1200.0\nmin_speed_kt = 61.0",
            "/x/drone.toml: field ownship.drone.speed_kt: [20.0, 60.0] (hover_fraction 0) lies outside the role's speed filter [61, -] kt: no drone can pass",
        ),
        (
            "[intruder]\nmodel = \"uncor_1200only_fwse_v1p2.txt\"",
            "[intruder.drone]\n[intruder]\nmodel = \"uncor_1200only_fwse_v1p2.txt\"",
            "/x/drone.toml: field intruder.drone: section given with model = \"uncor_1200only_fwse_v1p2.txt\" (expected model = \"drone\", or no [intruder.drone])",
        ),
    ];
    for (from, to, want) in cases {
        assert_eq!(error_of(from, to), want, "{to}");
    }
}

/// Re-flies every record at 10 Hz and checks the geometry rules; returns the drone speeds, kt.
fn check_geometry(recs: &[seebeseen::encounter::EncounterRecord], intruder_class: &str) -> Vec<f64> {
    let m = PointMass::em_core();
    let mut tracks = [Vec::new(), Vec::new()];
    let mut speeds = Vec::new();
    for r in recs {
        for (a, track) in r.aircraft.iter().zip(tracks.iter_mut()) {
            fly(&m, &a.initial_state(), &a.script().unwrap(), 2200, track);
            // Both aircraft inside the 200–1200 ft AGL band at all 2201 samples.
            assert!(track.iter().all(|s| (200.0..=1200.0).contains(&s.h_ft)), "id {}: left the band", r.id);
        }
        let own_kt = r.aircraft[0].v_ftps * KT_PER_FTPS;
        assert!((20.0..=60.0).contains(&own_kt), "id {}: drone {own_kt} kt", r.id);
        assert!(tracks[0].iter().all(|s| (s.v_ftps * KT_PER_FTPS - own_kt).abs() < 1e-9), "constant speed");
        assert!(tracks[1].iter().all(|s| (60.0..=250.0).contains(&(s.v_ftps * KT_PER_FTPS))), "intruder speed");
        speeds.push(own_kt);
        let range = |n: usize| (tracks[1][n].n_ft - tracks[0][n].n_ft).hypot(tracks[1][n].e_ft - tracks[0][n].e_ft);
        assert!(range(0) >= 3.5 * FT_PER_NMI, "id {}: R(0) {} ft", r.id, range(0));
        let (n_min, hmd) = (0..=2200).map(|n| (n, range(n))).min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        // CPA at 180 s (the 1 s margin of `tca_check = "seconds"`), HMD and VMD as sampled.
        assert!(n_min as f64 * 0.1 >= 179.0, "id {}: TCA {} s", r.id, n_min as f64 * 0.1);
        assert!((hmd - r.outcome.hmd_ft).abs() < 1e-6);
        assert!(r.hmd_sampled_ft.abs() <= 2000.0 && (hmd - r.hmd_sampled_ft.abs()).abs() < 500.0);
        let vmd = (tracks[1][n_min].h_ft - tracks[0][n_min].h_ft).abs();
        assert!((-450.0..450.0).contains(&r.vmd_sampled_ft) && (vmd - r.vmd_sampled_ft.abs()).abs() < 20.0);
        assert!(r.weight.is_finite() && r.weight > 0.0);
        assert_eq!(r.aircraft[0].class.as_deref(), Some("drone"));
        assert_eq!(r.aircraft[1].class.as_deref(), Some(intruder_class));
    }
    speeds
}

#[test]
fn drone_encounters_meet_the_geometry_rules() {
    let g = drone_set("drone-fwse.toml", |_| {});
    assert!(g.flies_drone(0) && !g.flies_drone(1) && !g.is_synthetic());
    let (recs, rej) = g.generate(11, 1..=100, &|| {}).unwrap();
    eprintln!("drone-fwse: 100 encounters, {} trials, {rej:?}", recs.iter().map(|r| r.trials).sum::<u64>());
    let speeds = check_geometry(&recs, "fwse");
    // Uniform on [20, 60] kt before selection; the R(0) rule favours faster drones but both
    // halves stay populated (100 draws).
    assert!(speeds.iter().filter(|&&v| v < 40.0).count() >= 25, "{speeds:?}");
    let header = g.header(11, 100, None);
    assert!(header.flies_drone(0) && !header.flies_drone(1) && !header.synthetic);
    assert_eq!(header.models[0].file, "builtin-drone");
}

#[test]
fn drone_rotorcraft_set_generates() {
    let g = drone_set("drone-rotorcraft.toml", |_| {});
    let (recs, _) = g.generate(2, 1..=30, &|| {}).unwrap();
    check_geometry(&recs, "rotorcraft");
}

#[test]
fn drone_sets_do_not_depend_on_the_thread_count() {
    let g = drone_set("drone-fwse.toml", |_| {});
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let (two, _) = pool(2).install(|| g.generate(5, 1..=16, &|| {})).unwrap();
    let (one, _) = pool(1).install(|| g.generate(5, 1..=16, &|| {})).unwrap();
    assert_eq!(one, two);
    let (other, _) = g.generate(6, 1..=16, &|| {}).unwrap();
    assert_ne!(one, other);
}

/// Hovering drones (speed = the 1.7 ft/s floor) pass the pairing: the flux-weighted heading is
/// then uniform and vrelnorm → 2π·v_int (docs/encounters.md "Hover").
#[test]
fn hovering_drones_pass_the_pairing() {
    let g = drone_set("drone-fwse.toml", |c| {
        if let Some(d) = c.ownship.drone.as_mut() {
            d.hover_fraction = 0.5;
        }
    });
    let (recs, _) = g.generate(3, 1..=40, &|| {}).unwrap();
    let hovering: Vec<_> = recs.iter().filter(|r| r.aircraft[0].v_ftps < 2.0).collect();
    assert!(hovering.len() >= 5, "{} hovering of 40", hovering.len());
    for r in hovering {
        assert_eq!(r.aircraft[0].updates.len(), 1);
        // v1 = 1.7 ft/s: 4·√A·E(k²) within 0.5 % of 2π·v2 (k² = 4·v1·v2/(v1 + v2)² ≤ 0.1).
        assert!(r.outcome.r0_ft >= 3.5 * FT_PER_NMI && r.weight.is_finite() && r.weight > 0.0);
        let v2 = {
            let int = &r.aircraft[1];
            let m = PointMass::em_core();
            let mut t = Vec::new();
            fly(&m, &int.initial_state(), &int.script().unwrap(), 1800, &mut t);
            let s = t[1800];
            (s.v_ftps.powi(2) - (s.v_ftps * s.theta_rad.sin()).powi(2)).max(0.1).sqrt()
        };
        let ratio = r.vrelnorm_ftps / (std::f64::consts::TAU * v2);
        assert!((ratio - 1.0).abs() < 0.05, "id {}: vrelnorm / 2πv2 = {ratio}", r.id);
    }
}

fn spec(config: &str, generator: GeneratorKind) -> SetSpec {
    SetSpec {
        name: config.into(),
        short: None,
        generator,
        encounter_config: config.into(),
        count: 10,
        model_dir: None,
        ownship: None,
        intruder: None,
        roles: None,
        axes: None,
    }
}

#[test]
fn study_knows_the_drone_sets() {
    let (exp, base) = (Path::new("/x/exp.toml"), Path::new("/x"));
    for (name, intruder) in [("drone-fwse", "c172"), ("drone-rotorcraft", "r22")] {
        let s = resolve_set(&spec(name, GeneratorKind::MitLl), exp, base).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.source, "drone/mit-ll");
        assert!(!source_is_synthetic(&s.source));
        assert_eq!(s.airframes, ["mavic3".to_string(), intruder.to_string()]);
        assert!(s.flies_drone(0) && !s.flies_drone(1) && !s.flies_drone(2));
        assert_eq!(s.model_files.len(), 1, "{:?}", s.model_files);
        // --synthetic: the drone keeps its model, the crewed role becomes synthetic.
        let syn = resolve_set(&spec(name, GeneratorKind::Synthetic), exp, base).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(syn.source, "drone/synthetic");
        assert!(source_is_synthetic(&syn.source) && syn.model_files.is_empty());
        assert!(syn.flies_drone(0) && syn.generator.is_synthetic());
        let (recs, _) = syn.generator.generate(1, 1..=5, &|| {}).unwrap();
        assert!(recs.iter().all(|r| r.aircraft[1].h_ft <= 1200.0 && r.aircraft[0].v_ftps * KT_PER_FTPS >= 20.0));
    }
    let fw = resolve_set(&spec("fixed-wing", GeneratorKind::MitLl), exp, base).unwrap();
    assert_eq!((fw.source.as_str(), fw.flies_drone(0)), ("mit-ll", false));
}
