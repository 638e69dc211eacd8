//! Cost per view of the exact and raster projection on the committed c172 and b738 meshes
//! (`models/`), over the views of a 30° grid (the views `tools/scripts/py_baseline.py`
//! uses). Run: `cargo bench -p seebeseen-tools --bench project`. Per-triangle cost =
//! per-view time / triangle count (printed at start).

use std::path::Path;

use seebeseen_tools::mesh::{self, LoadOptions, Mesh};
use seebeseen_tools::project::{Method, Prepared, RasterSettings, projected_area};

fn main() {
    for icao in ["c172", "b738"] {
        if let Some(m) = load(icao) {
            eprintln!("{icao}: {} triangles, {} views", m.triangles.len(), views().len());
        }
    }
    divan::main();
}

fn load(icao: &str) -> Option<Mesh> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../models/{icao}.obj"));
    mesh::load(&p, &LoadOptions::default()).ok().map(|l| l.mesh)
}

fn views() -> Vec<(f64, f64)> {
    (-3..=3).flat_map(|j| (0..12).map(move |i| (30.0 * i as f64, 30.0 * j as f64))).collect()
}

fn run(bencher: divan::Bencher, icao: &str, method: Method) {
    let Some(m) = load(icao) else {
        eprintln!("models/{icao}.obj missing: skipped");
        return;
    };
    let m = Prepared::new(m);
    let vs = views();
    bencher
        .counter(divan::counter::ItemsCount::new(vs.len()))
        .bench(|| vs.iter().map(|&(az, el)| projected_area(&m, az, el, method).a_ft2).sum::<f64>());
}

#[divan::bench(args = ["c172", "b738"], sample_count = 3, sample_size = 1)]
fn exact_grid30(bencher: divan::Bencher, icao: &str) {
    run(bencher, icao, Method::Exact);
}

#[divan::bench(args = ["c172", "b738"], sample_count = 5, sample_size = 1)]
fn raster_default_grid30(bencher: divan::Bencher, icao: &str) {
    run(bencher, icao, Method::default());
}

#[divan::bench(args = ["c172", "b738"], sample_count = 5, sample_size = 1)]
fn raster_256x4_grid30(bencher: divan::Bencher, icao: &str) {
    run(bencher, icao, Method::Raster(RasterSettings { resolution_px: 256, subsamples: 4 }));
}
