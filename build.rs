//! Embeds `area_tables/areas.bin` when it exists: sets `cfg(seebeseen_builtin_tables)` so
//! `tables::AirframeLibrary::builtin()` can `include_bytes!` it. Without the file the build
//! still works and `builtin()` returns a clear error.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(seebeseen_builtin_tables)");
    println!("cargo::rerun-if-changed=area_tables/areas.bin");
    println!("cargo::rerun-if-changed=build.rs");
    if std::path::Path::new("area_tables/areas.bin").is_file() {
        println!("cargo::rustc-cfg=seebeseen_builtin_tables");
    }
}
