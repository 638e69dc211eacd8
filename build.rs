//! Embeds the data the binary needs so it runs from any directory:
//! * `area_tables/areas.bin` when it exists: sets `cfg(seebeseen_builtin_tables)` so
//!   `tables::AirframeLibrary::builtin()` can `include_bytes!` it. Without the file the build
//!   still works and `builtin()` returns a clear error.
//! * the DEGAS tables `area_tables/degas/<icao>.csv`: writes `$OUT_DIR/degas_tables.rs`, one
//!   `include_str!` per table (sorted by designator), for `AirframeLibrary::builtin_degas()`.
//!   The texts are parsed only when a table is looked up. Without the folder the list is empty
//!   and `builtin_degas()` returns a clear error.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(seebeseen_builtin_tables)");
    println!("cargo::rerun-if-changed=area_tables/areas.bin");
    println!("cargo::rerun-if-changed=area_tables/degas");
    println!("cargo::rerun-if-changed=build.rs");
    if Path::new("area_tables/areas.bin").is_file() {
        println!("cargo::rustc-cfg=seebeseen_builtin_tables");
    }
    let manifest_dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let degas = Path::new(&manifest_dir).join("area_tables/degas");
    let mut tables: Vec<(String, String)> = Vec::new();
    if let Ok(dir) = std::fs::read_dir(&degas) {
        for entry in dir.flatten() {
            let p = entry.path();
            let stem = p.file_stem().map(|s| s.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
            let is_csv = p.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
            // The same designator rule as `AirframeLibrary::from_dir` (skips `3ds_encmdl.csv`).
            let designator = !stem.is_empty()
                && stem.len() <= 8
                && stem.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit());
            if is_csv && designator && p.is_file() {
                tables.push((stem, p.to_string_lossy().into_owned()));
            }
        }
    }
    tables.sort();
    let mut out = String::from(
        "/// (designator, file name, CSV text) of every table in `area_tables/degas/`, sorted.\n\
         pub(super) static DEGAS_TABLES: &[(&str, &str, &str)] = &[\n",
    );
    for (icao, path) in &tables {
        let file = Path::new(path).file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        let _ = writeln!(out, "    ({icao:?}, {file:?}, include_str!({path:?})),");
    }
    out.push_str("];\n");
    let out_dir = std::env::var("OUT_DIR").unwrap_or_else(|_| ".".into());
    if let Err(e) = std::fs::write(Path::new(&out_dir).join("degas_tables.rs"), out) {
        panic!("writing $OUT_DIR/degas_tables.rs: {e}");
    }
}
