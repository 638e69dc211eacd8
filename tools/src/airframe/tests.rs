//! Catalogue ↔ mesh consistency over all committed types (issue item 7/10).
//! The small UAS are among them (docs/airframes.md, "Small uncrewed aircraft").

use std::collections::HashMap;
use std::path::PathBuf;

use super::regen::{BOX_TOLERANCE, PLANFORM_TOLERANCE};
use super::{GearState, catalog, generate, measure, write_obj};

fn models_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../models")
}

fn committed() -> catalog::Catalog {
    catalog::read(&models_dir().join("catalog.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// The small uncrewed types appended after the 177 DEGAS target-area types.
const SMALL_UAS: [&str; 3] = ["mavic3", "m300", "scaneagl"];

#[test]
fn catalogue_has_the_177_degas_types_in_dataset_order_then_the_small_uas() {
    let cat = committed();
    assert_eq!(cat.aircraft.len(), 177 + SMALL_UAS.len());
    let (degas, uas) = cat.aircraft.split_at(177);
    assert_eq!(uas.iter().map(|e| e.icao.as_str()).collect::<Vec<_>>(), SMALL_UAS);
    assert!(uas.iter().all(|e| e.is_multirotor() || e.is_small_fixed_wing()));
    assert!(degas.iter().all(|e| !e.is_multirotor() && !e.is_small_fixed_wing()));
    let reference = std::env::var_os("SEEBESEEN_REFERENCE")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/reference"))
        .join("aircraft-dimensions/dimensions.csv");
    let Ok(text) = std::fs::read_to_string(&reference) else {
        assert!(std::env::var("CI").is_err(), "reference {} missing under CI", reference.display());
        eprintln!("skipping order check: {} not found (set SEEBESEEN_REFERENCE)", reference.display());
        return;
    };
    let icaos: Vec<&str> = text.lines().skip(1).filter_map(|l| l.split(',').next()).collect();
    let ours: Vec<&str> = degas.iter().map(|e| e.icao.as_str()).collect();
    assert_eq!(ours, icaos);
}

#[test]
fn every_mesh_matches_its_catalogue_entry() {
    let cat = committed();
    let mut worst = [0f64; 4];
    for e in &cat.aircraft {
        let c = measure(e);
        let d = c.deviations();
        assert!(c.worst_box() <= BOX_TOLERANCE, "{}: box deviation {:?} (span, length, height)", e.icao, c);
        assert!(d[3].abs() <= PLANFORM_TOLERANCE, "{}: wing planform {:?}", e.icao, c.planform_ft2);
        for (w, x) in worst.iter_mut().zip(d) {
            *w = w.max(x.abs());
        }
    }
    eprintln!(
        "worst |deviation| span {:.4}, length {:.4}, height {:.4}, planform {:.4}",
        worst[0], worst[1], worst[2], worst[3]
    );
}

#[test]
fn committed_obj_files_equal_the_generator_output() {
    let cat = committed();
    for e in &cat.aircraft {
        let path = models_dir().join(format!("{}.obj", e.icao));
        let on_disk = std::fs::read_to_string(&path).unwrap_or_else(|err| panic!("{}: {err}", path.display()));
        let fresh = write_obj(&generate(e, GearState::Flight));
        assert!(fresh.starts_with(super::regen::GENERATED_MARKER));
        assert!(
            on_disk == fresh,
            "{} differs from the generator output; run `areagen models {}`",
            path.display(),
            e.icao
        );
    }
}

#[test]
fn every_part_is_a_closed_surface_and_finite() {
    let cat = committed();
    for e in &cat.aircraft {
        for gear in [GearState::Flight, GearState::Extended] {
            let af = generate(e, gear);
            assert!(!af.parts.is_empty());
            for p in &af.parts {
                let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
                for t in &p.mesh.triangles {
                    for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                        *edges.entry((a.min(b), a.max(b))).or_default() += 1;
                    }
                }
                assert!(
                    !edges.is_empty() && edges.values().all(|&n| n == 2),
                    "{} part {} is not closed",
                    e.icao,
                    p.name
                );
                assert!(
                    p.mesh.vertices_ft.iter().all(|v| v.coords.iter().all(|c| c.is_finite())),
                    "{} {}",
                    e.icao,
                    p.name
                );
            }
        }
    }
}

#[test]
fn generation_is_deterministic_and_retracted_gear_only_removes_parts() {
    let cat = committed();
    for e in cat.aircraft.iter().step_by(7) {
        assert_eq!(write_obj(&generate(e, GearState::Flight)), write_obj(&generate(e, GearState::Flight)));
        let flight = generate(e, GearState::Flight);
        let ext = generate(e, GearState::Extended);
        assert!(flight.parts.len() <= ext.parts.len());
        if e.landing_gear.value != catalog::LandingGear::Retractable {
            assert_eq!(flight.parts.len(), ext.parts.len(), "{}", e.icao);
        }
    }
}

#[test]
fn rotorcraft_have_blades_not_discs_and_special_types_have_their_parts() {
    let cat = committed();
    let get = |icao: &str| generate(cat.aircraft.iter().find(|e| e.icao == icao).unwrap(), GearState::Flight);
    let names = |icao: &str| get(icao).parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
    let uh1 = names("uh1");
    assert_eq!(uh1.iter().filter(|n| n.starts_with("main_rotor_blade")).count(), 2);
    assert!(uh1.iter().any(|n| n.starts_with("tail_rotor_blade")) && uh1.iter().any(|n| n.starts_with("skid")));
    let h47 = names("h47");
    assert_eq!(h47.iter().filter(|n| n.contains("main_rotor")).count(), 6);
    assert!(names("ec35").contains(&"fenestron".to_string()));
    assert!(!names("md60").iter().any(|n| n.contains("tail_rotor")));
    let v22 = names("v22");
    assert_eq!(v22.iter().filter(|n| n.starts_with("proprotor")).count(), 6);
    let b2 = names("b2");
    assert!(!b2.iter().any(|n| n.contains("fin") || n.contains("tailplane")));
    assert!(names("c172").iter().any(|n| n.starts_with("wing_strut")));
    assert!(names("c172").iter().any(|n| n.starts_with("nose_wheel")));
    assert!(!names("b738").iter().any(|n| n.contains("wheel")), "retractable gear is retracted in flight");
    assert_eq!(names("b744").iter().filter(|n| n.starts_with("nacelle")).count(), 4);
    assert_eq!(names("b52").iter().filter(|n| n.starts_with("nacelle")).count(), 8);
    assert!(names("e2").contains(&"rotodome".to_string()));
    // Small UAS: every rotor's blades (never discs), pods, arms and legs; the pusher wing has
    // its wingtip fins and no gear.
    for (icao, skids) in [("mavic3", false), ("m300", true)] {
        let n = names(icao);
        let count = |p: &str| n.iter().filter(|x| x.starts_with(p)).count();
        assert_eq!((count("rotor_"), count("motor_"), count("arm_"), count("leg_")), (8, 4, 4, 4), "{icao}");
        assert_eq!(count("skid_"), if skids { 2 } else { 0 }, "{icao}");
        let af = get(icao);
        assert_eq!(af.parts.iter().filter(|p| p.role == super::Role::MainRotor).count(), 8);
        assert_eq!(af.rotor_hubs_ft.len(), 4);
    }
    let se = names("scaneagl");
    assert!(se.contains(&"fin_left".to_string()) && se.contains(&"fin_right".to_string()));
    assert_eq!(se.iter().filter(|n| n.starts_with("propeller_blade")).count(), 2);
    assert!(!se.iter().any(|n| n.contains("wheel") || n.contains("tailplane") || n.contains("leg")));
}

#[test]
fn small_uas_meet_the_manufacturer_figures() {
    // DJI: Mavic 3 347.5 × 283 × 107.7 mm, diagonal 380.1 mm, 9.4 in propellers; Matrice 300 RTK
    // 810 × 670 × 430 mm, 895 mm, 21 in (all without propellers). Insitu: ScanEagle span 3.11 m,
    // length 1.55 m.
    let cat = committed();
    let mm = |v: f64| v / 304.8;
    for (icao, box_mm, wheelbase_mm, rotor_in) in
        [("mavic3", [347.5, 283.0, 107.7], 380.1, 9.4), ("m300", [810.0, 670.0, 430.0], 895.0, 21.0)]
    {
        let c = measure(cat.aircraft.iter().find(|e| e.icao == icao).unwrap());
        eprintln!("{c:?}");
        let [l, w, h] = box_mm.map(mm);
        for ((got, _), want) in [(c.length_ft, l), (c.span_ft, w), (c.height_ft, h)] {
            assert!((got / want - 1.0).abs() < 0.01, "{icao}: {got} ft vs {want} ft");
        }
        let [wheelbase, rotor] = c.multirotor_ft.unwrap();
        assert!((wheelbase.0 / mm(wheelbase_mm) - 1.0).abs() < 1e-3, "{icao} wheelbase {wheelbase:?}");
        // Blade-tip corners lie half a chord off the radius: ≤ 0.2 % beyond.
        assert!((rotor.0 / (rotor_in / 12.0) - 1.0).abs() < 3e-3, "{icao} rotor {rotor:?}");
    }
    let c = measure(cat.aircraft.iter().find(|e| e.icao == "scaneagl").unwrap());
    eprintln!("{c:?}");
    assert!((c.span_ft.0 / mm(3110.0) - 1.0).abs() < 0.01 && (c.length_ft.0 / mm(1550.0) - 1.0).abs() < 0.01, "{c:?}");
    assert!((c.planform_ft2.unwrap().0 - 9.04).abs() < 0.01, "{c:?}");
}

#[test]
fn c172_proportions_are_plausible() {
    // Published: wing 174 ft², horizontal tail ≈ 34 ft², fin ≈ 18 ft², propeller 75 in.
    let cat = committed();
    let e = cat.aircraft.iter().find(|e| e.icao == "c172").unwrap();
    let af = generate(e, GearState::Flight);
    let tail = super::check::planform_ft2(&af, super::Role::Other);
    let wing = super::check::planform_ft2(&af, super::Role::Wing);
    assert!((wing - 174.0).abs() < 0.5, "{wing}");
    // Everything else seen from above without overlap removal: fuselage, tailplane, struts,
    // gear, propeller; the union with the wing (exact projection) is 240-270 ft².
    assert!(tail > 60.0 && tail < 140.0, "{tail}");
}

#[test]
fn regenerate_writes_checks_and_rejects_unknown_types() {
    let cat = committed();
    let dir = tempfile::tempdir().unwrap();
    let types = vec!["c172".to_string(), "uh1".to_string()];
    let out = super::regen::regenerate(&cat, dir.path(), &types, true, false).unwrap();
    assert_eq!(out.stale.len(), 2, "check mode reports missing files and writes nothing");
    assert!(!dir.path().join("c172.obj").exists());
    let out = super::regen::regenerate(&cat, dir.path(), &types, false, false).unwrap();
    assert_eq!((out.written.len(), out.consistency.len()), (2, 2));
    assert!(out.inconsistent().is_empty());
    let out = super::regen::regenerate(&cat, dir.path(), &types, true, false).unwrap();
    assert_eq!((out.unchanged.len(), out.stale.len()), (2, 0));
    let stale = format!("{}\n", super::regen::GENERATED_MARKER);
    std::fs::write(dir.path().join("c172.obj"), stale).unwrap();
    std::fs::write(dir.path().join("uh1.obj"), "# user mesh\n").unwrap();
    let out = super::regen::regenerate(&cat, dir.path(), &types, true, false).unwrap();
    assert_eq!((out.stale.len(), out.foreign.len()), (1, 1));
    let out = super::regen::regenerate(&cat, dir.path(), &types, false, false).unwrap();
    assert_eq!((out.written.len(), out.foreign.len()), (1, 1), "a user mesh is not overwritten");
    assert_eq!(std::fs::read_to_string(dir.path().join("uh1.obj")).unwrap(), "# user mesh\n");
    let out = super::regen::regenerate(&cat, dir.path(), &types, false, true).unwrap();
    assert_eq!(out.written.len(), 1, "--force overwrites it");
    let err = super::regen::regenerate(&cat, dir.path(), &["zz99".to_string()], false, false).unwrap_err();
    assert!(err.to_string().contains("\"zz99\" is not in the catalogue"), "{err}");
}

#[test]
fn catalogue_file_errors_name_the_file() {
    let err = catalog::read(std::path::Path::new("/nonexistent/catalog.toml")).unwrap_err();
    assert!(err.to_string().contains("/nonexistent/catalog.toml"), "{err}");
}

mod robustness {
    use super::super::{GearState, catalog, generate};
    use super::committed;
    use proptest::prelude::*;

    fn finite(e: &catalog::Entry) -> bool {
        let af = generate(e, GearState::Extended);
        af.parts.iter().all(|p| p.mesh.vertices_ft.iter().all(|v| v.coords.iter().all(|c| c.is_finite())))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        /// Any entry that passes validation generates without panicking and with finite vertices.
        #[test]
        fn valid_entries_generate_finite_meshes(
            which in 0usize..180,
            len in 0.5f64..400.0,
            span in 0.5f64..400.0,
            aspect in 1.0f64..40.0,
            width in 0.05f64..40.0,
            height in 0.2f64..100.0,
            rotor in 0.5f64..120.0,
        ) {
            let cat = committed();
            let mut e = cat.aircraft[which].clone();
            e.length_ft.value = len;
            e.height_ft.value = height;
            e.fuselage_width_ft.value = width;
            e.fuselage_height_ft.value = width * 1.1;
            if let Some(s) = e.wingspan_ft.as_mut() { s.value = span; }
            if let Some(a) = e.wing_area_ft2.as_mut() { a.value = span * span / aspect; }
            if let Some(d) = e.rotor_diameter_ft.as_mut() { d.value = rotor; }
            if let Some(f) = e.fuselage_length_ft.as_mut() { f.value = 0.8 * len; }
            prop_assert!(finite(&e), "{}", e.icao);
        }
    }
}

/// A proptest case that once produced NaN vertices: an m20p 0.5 ft long with a 148 ft span and
/// a square wing, whose nose propeller (sized from the wing area) put the fuselage front behind
/// its rear.
#[test]
fn an_outsized_nose_propeller_keeps_the_fuselage_finite() {
    let cat = committed();
    let mut e = cat.aircraft.iter().find(|a| a.icao == "m20p").unwrap().clone();
    let span = 147.84985475249528;
    e.length_ft.value = 0.5;
    e.height_ft.value = 0.2;
    e.fuselage_width_ft.value = 0.05;
    e.fuselage_height_ft.value = 0.055;
    e.wingspan_ft.as_mut().unwrap().value = span;
    e.wing_area_ft2.as_mut().unwrap().value = span * span;
    if let Some(f) = e.fuselage_length_ft.as_mut() {
        f.value = 0.4;
    }
    let af = super::generate(&e, super::GearState::Extended);
    for p in &af.parts {
        assert!(p.mesh.vertices_ft.iter().all(|v| v.coords.iter().all(|c| c.is_finite())), "part {}", p.name);
    }
}
