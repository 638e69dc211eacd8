//! The 177 DEGAS tables load with our reader and pass spec V7; the committed copies
//! (`area_tables/degas/`, `models/encounter/`) and the built-in `degas` source equal the reference.

use crate::util::reference;
use seebeseen::tables::{AirframeLibrary, degas_csv};

#[test]
fn all_177_degas_tables_pass_v7() {
    let Some(dir) = reference::path("degas-target-area") else { return };
    let mut n = 0;
    let mut worst = 0.0f64;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        if p.extension().is_some_and(|e| e == "csv") && stem != "3ds_encmdl" {
            let t = degas_csv::read(&p).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(t.grid().len(), 325);
            worst = worst.max(t.antipodal_deviation());
            n += 1;
        }
    }
    assert_eq!(n, 177);
    // visual-acquisition.md V7: the worst per-table mean deviation is 0.97 %.
    assert!((worst - 0.009716).abs() < 1e-5, "worst antipodal deviation {worst}");
}

#[test]
fn degas_c172_principal_values() {
    let Some(p) = reference::path("degas-target-area/c172.csv") else { return };
    let t = degas_csv::read(&p).unwrap();
    assert_eq!(t.at(0, 6), 110.0); // front (0, 0)
    assert_eq!(t.at(6, 6), 118.0); // side (90, 0)
    assert_eq!(t.top_mean_ft2(), 430.0);
}

/// The committed copies (`area_tables/degas/`, `models/encounter/`) are byte-identical to the
/// reference data they were taken from, file for file.
#[test]
fn committed_degas_tables_and_model_files_equal_the_reference() {
    let Some(refdir) = reference::dir() else { return };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut n = 0;
    for e in std::fs::read_dir(refdir.join("degas-target-area")).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.ends_with(".csv") || name == "LICENSE" || name == "README.md" {
            let ours = std::fs::read(root.join("area_tables/degas").join(&name)).unwrap_or_default();
            assert!(ours == std::fs::read(&p).unwrap(), "area_tables/degas/{name} differs from the reference");
            n += 1;
        }
    }
    assert_eq!(n, 177 + 3, "177 tables, 3ds_encmdl.csv, LICENSE and README.md");
    let models = refdir.join("em-model-manned-bayes");
    for (ours, theirs) in [
        ("uncor_1200only_fwse_v1p2.txt", "model/uncor_1200only_fwse_v1p2.txt"),
        ("uncor_1200only_rotorcraft_v1p2.txt", "model/uncor_1200only_rotorcraft_v1p2.txt"),
        ("README.md", "model/README.md"),
        ("LICENSE", "LICENSE"),
    ] {
        let a = std::fs::read(root.join("models/encounter").join(ours)).unwrap_or_default();
        assert!(a == std::fs::read(models.join(theirs)).unwrap(), "models/encounter/{ours} differs from {theirs}");
    }
}

/// The built-in area source `degas` (embedded, parsed on first lookup) equals the tables read
/// from the reference folder: c172 and r22 (the study's airframes) and every other type.
#[test]
fn builtin_degas_tables_equal_the_reference_tables() {
    let Some(dir) = reference::path("degas-target-area") else { return };
    let builtin = AirframeLibrary::builtin_degas().unwrap();
    let from_dir = AirframeLibrary::from_dir(&dir).unwrap();
    for t in ["c172", "r22"] {
        assert_eq!(builtin.get(t).unwrap(), from_dir.get(t).unwrap(), "{t}");
    }
    assert_eq!(builtin.designators().collect::<Vec<_>>(), from_dir.designators().collect::<Vec<_>>());
    for t in from_dir.designators() {
        assert_eq!(builtin.get(t).unwrap(), from_dir.get(t).unwrap(), "{t}");
    }
    assert_eq!(builtin.len(), 177);
}
