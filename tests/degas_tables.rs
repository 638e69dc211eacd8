//! The 177 DEGAS tables load with our reader and pass spec V7.

use crate::util::reference;
use seebeseen::tables::degas_csv;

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
