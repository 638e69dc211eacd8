//! Integration checks of the committed meshes and tables (docs/area-tables.md, "Tests"):
//! * regenerating `area_tables/` from `models/` reproduces every file byte for byte;
//! * the production raster tables are within 0.3 % of the exact reference on every cell of
//!   every table (`tools/tests/data/exact15/areas.bin`, made by
//!   `areagen build --all --method exact --no-csv --out tools/tests/data/exact15`), whose
//!   mesh hashes must match the meshes and whose values are spot-checked by recomputation;
//! * A(d) = A(−d) for every committed mesh (exact reference, all cells), and back-face culling
//!   agrees with the union of all triangles;
//! * Cauchy's formula on the convex hulls of committed meshes;
//! * the small UAS (mavic3, m300, scaneagl): principal views against the closed-form estimates
//!   from their catalogue dimensions, and the sphere mean of each table against its mesh and
//!   its convex hull's surface / 4.
//!
//! Without meshes in `models/` the checks skip with a message, except under `CI=true`.

use std::path::{Path, PathBuf};

use seebeseen::tables::{AreaPack, AzElGrid, degas_csv};
use seebeseen_tools::build::tables::{self, BuiltTable, MeshJob};
use seebeseen_tools::mesh::{LoadedMesh, Mesh};
use seebeseen_tools::project::{Method, Prepared, projected_area, projected_area_all};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Jobs and meshes of `models/`, or `None` (skip) when there are none outside CI.
fn models() -> Option<(Vec<MeshJob>, Vec<LoadedMesh>)> {
    match tables::jobs_in_dir(&root().join("models")) {
        Ok(jobs) => {
            let meshes = tables::load_all(&jobs).expect("committed meshes load");
            Some((jobs, meshes))
        }
        Err(e) => {
            assert!(std::env::var("CI").map(|v| v != "true").unwrap_or(true), "CI=true needs models/: {e}");
            eprintln!("skipping: {e}");
            None
        }
    }
}

fn exact_reference() -> AreaPack {
    let p = root().join("tools/tests/data/exact15/areas.bin");
    AreaPack::from_bytes(&std::fs::read(&p).expect("exact reference pack present")).expect("valid pack")
}

fn production(jobs: &[MeshJob], meshes: &[LoadedMesh]) -> Vec<BuiltTable> {
    tables::build_tables(jobs, meshes, AzElGrid::default(), Method::default(), &|| {}).expect("tables build")
}

#[test]
fn committed_tables_regenerate_byte_for_byte_and_match_exact() {
    let Some((jobs, meshes)) = models() else { return };
    let built = production(&jobs, &meshes);
    let dir = tempfile::tempdir().unwrap();
    tables::write_outputs(dir.path(), &built, AzElGrid::default(), tables::WriteMode { csv: true, merge: false })
        .unwrap();
    let committed = root().join("area_tables");
    for b in &built {
        let name = format!("{}.csv", b.packed.icao);
        let ours = std::fs::read(dir.path().join(&name)).unwrap();
        let theirs = std::fs::read(committed.join(&name)).unwrap_or_default();
        assert!(ours == theirs, "area_tables/{name} is stale: rerun the README build command");
        assert_eq!(degas_csv::to_string(&b.table).into_bytes(), ours);
    }
    let bin = std::fs::read(committed.join("areas.bin")).unwrap_or_default();
    assert!(std::fs::read(dir.path().join("areas.bin")).unwrap() == bin, "area_tables/areas.bin is stale");

    // Raster within 0.3 % of exact on every cell of every table, and within its reported
    // bound (plus the 0.001 ft² rounding of both tables and the exact lattice error).
    let exact = exact_reference();
    assert_eq!(exact.tables.len(), built.len(), "exact reference has a different set of types");
    let mut worst = (0.0f64, String::new());
    let (mut worst_bound, mut tightest) = ((0.0f64, String::new()), f64::INFINITY);
    let mut cells = 0usize;
    for (b, l) in built.iter().zip(&meshes) {
        let (t, p) = &exact.tables[&b.packed.icao];
        assert_eq!(p.source_mesh_sha256, l.sha256, "{}: exact reference is stale (mesh changed)", b.packed.icao);
        assert_eq!(p.method, "exact");
        for (k, ((r, e), bound)) in b.table.values_ft2().iter().zip(t.values_ft2()).zip(&b.bound_ft2).enumerate() {
            // Relative deviation beyond one 0.001 ft² rounding step (a 0.12 ft² drone view
            // rounds to 0.8 % steps).
            let dev = ((r - e).abs() - 1e-3).max(0.0) / e;
            if dev > worst.0 {
                worst = (dev, format!("{} cell {k}: raster {r} vs exact {e}", b.packed.icao));
            }
            let err = (r - e).abs();
            assert!(
                err <= bound + 1e-3 + 1e-6 * e,
                "{} cell {k}: |raster {r} − exact {e}| = {err} exceeds the bound {bound}",
                b.packed.icao
            );
            if bound / e > worst_bound.0 {
                worst_bound = (bound / e, format!("{} cell {k}: bound {bound} on {e}", b.packed.icao));
            }
            if err > 2e-3 {
                tightest = tightest.min(bound / err);
            }
            cells += 1;
        }
    }
    assert_eq!(built.len(), 180, "the 177 DEGAS types and the 3 small UAS");
    assert_eq!(cells, 180 * 325, "every cell of the 180 tables");
    eprintln!("worst raster deviation from exact beyond one rounding step: {:.4} % ({})", 100.0 * worst.0, worst.1);
    eprintln!(
        "worst relative bound: {:.4} % ({}); smallest bound / error: {tightest:.1}",
        100.0 * worst_bound.0,
        worst_bound.1
    );
    assert!(worst.0 <= 3e-3, "raster deviates {:.4} % > 0.3 %: {}", 100.0 * worst.0, worst.1);
}

#[test]
fn exact_reference_spot_checks_and_antipodal_symmetry() {
    let Some((jobs, meshes)) = models() else { return };
    let exact = exact_reference();
    let g = AzElGrid::default();
    let n_az = g.n_az() - 1;
    for (k, (job, l)) in jobs.iter().zip(&meshes).enumerate() {
        let t = exact.get(&job.icao).expect("type in exact reference");
        // A(az, el) = A(az + 180, −el), every cell (exact up to 0.001 ft² rounding + lattice).
        for j in 0..g.n_el() {
            for i in 0..n_az {
                let (a, b) = (t.at(i, j), t.at((i + n_az / 2) % n_az, g.n_el() - 1 - j));
                assert!((a - b).abs() <= 2e-3 + 1e-6 * a, "{} ({i}, {j}): {a} vs {b}", job.icao);
            }
        }
        // Recompute two cells per type (rotating through the grid) with the exact method.
        let prepared = Prepared::new(l.mesh.clone());
        for c in [(7 * k) % (n_az * g.n_el()), (7 * k + 151) % (n_az * g.n_el())] {
            let (i, j) = (c % n_az, c / n_az);
            let a = projected_area(&prepared, g.az_deg(i), g.el_deg(j), Method::Exact).a_ft2;
            let want = t.at(i, j);
            assert!((seebeseen::tables::quantize_area_ft2(a) - want).abs() <= 1e-3, "{} cell ({i}, {j})", job.icao);
        }
        // Back-face culling changes nothing: one cell per type against the union of all triangles.
        let c = (13 * k + 40) % (n_az * g.n_el());
        let (i, j) = (c % n_az, c / n_az);
        let all = projected_area_all(&l.mesh, g.az_deg(i), g.el_deg(j), Method::Exact).a_ft2;
        assert!((all - t.at(i, j)).abs() <= 1e-3 + 1e-6 * all, "{} culled vs all at ({i}, {j})", job.icao);
    }
}

/// Convex hull (parry3d) of a mesh's vertices as a mesh.
fn hull(mesh: &Mesh) -> Mesh {
    let pts: Vec<parry3d::math::Point<f32>> =
        mesh.vertices_ft.iter().map(|p| parry3d::math::Point::new(p.x as f32, p.y as f32, p.z as f32)).collect();
    let (v, t) = parry3d::transformation::convex_hull(&pts);
    Mesh {
        vertices_ft: v.iter().map(|p| nalgebra::Point3::new(f64::from(p.x), f64::from(p.y), f64::from(p.z))).collect(),
        triangles: t,
    }
}

fn surface_ft2(m: &Mesh) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.vertices_ft[i as usize]);
            0.5 * (b - a).cross(&(c - a)).norm()
        })
        .sum()
}

/// Mean projected area over the sphere by midpoint quadrature (5° cells, cos(el) weights),
/// exact method, ft².
fn sphere_mean_ft2(mesh: Mesh) -> f64 {
    let p = Prepared::new(mesh);
    let (mut sum, mut wsum) = (0.0, 0.0);
    for j in 0..36 {
        let el = -87.5 + 5.0 * j as f64;
        let w = el.to_radians().cos();
        for i in 0..72 {
            sum += w * projected_area(&p, 2.5 + 5.0 * i as f64, el, Method::Exact).a_ft2;
            wsum += w;
        }
    }
    sum / wsum
}

/// Cauchy: the mean projected area of a convex body over all directions is its surface / 4.
/// Checked on the convex hulls of the c172 (with its validation), b738, r22, b2 and the three
/// small UAS, within 0.5 % (the 5° quadrature).
#[test]
fn cauchy_mean_projected_area_on_convex_hulls() {
    let Some((jobs, meshes)) = models() else { return };
    for want in ["c172", "b738", "r22", "b2", "mavic3", "m300", "scaneagl"] {
        let Some(k) = jobs.iter().position(|j| j.icao == want) else { continue };
        let h = hull(&meshes[k].mesh);
        let surface = surface_ft2(&h);
        let mean = sphere_mean_ft2(h);
        eprintln!("{want}: hull mean {mean:.4} ft², S/4 {:.4} ft², ratio {:.5}", surface / 4.0, mean / (surface / 4.0));
        assert!((mean / (surface / 4.0) - 1.0).abs() < 5e-3, "{want}: mean {mean} vs S/4 {}", surface / 4.0);
    }
}

/// The small-UAS validation (docs/area-tables.md, "Small uncrewed aircraft"), on the committed
/// tables: principal views within the band around the closed-form estimates from the
/// catalogue; and Cauchy on the table itself: its sphere mean (cos-weighted trapezoid rule on
/// the 15° grid) within 2 % of the mesh's exact 5° mean, and — the aircraft not being convex —
/// below its convex hull's surface / 4.
#[test]
fn small_uas_tables_match_their_catalogue_dimensions_and_cauchy() {
    use seebeseen_tools::airframe::catalog;
    use seebeseen_tools::build::validate_uas;
    let Some((jobs, meshes)) = models() else { return };
    let cat = catalog::read(&root().join("models/catalog.toml")).expect("catalogue");
    for icao in ["mavic3", "m300", "scaneagl"] {
        let entry = cat.aircraft.iter().find(|e| e.icao == icao).expect("in the catalogue");
        let table = tables::read_csv(&root().join(format!("area_tables/{icao}.csv"))).expect("committed table");
        let v = validate_uas::validate_uas(entry, &table).expect("a small UAS");
        eprint!("{}", validate_uas::format_uas_validation(&v));
        assert!(v.passes(), "{icao}: {v:?}");

        let g = table.grid();
        let n_az = g.n_az() - 1;
        let (mut sum, mut wsum) = (0.0, 0.0);
        for j in 0..g.n_el() {
            let el = g.el_deg(j).to_radians();
            let w = el.cos() * if j == 0 || j == g.n_el() - 1 { 0.5 } else { 1.0 };
            for i in 0..n_az {
                sum += w * table.at(i, j);
                wsum += w;
            }
        }
        let table_mean = sum / wsum;
        let k = jobs.iter().position(|j| j.icao == icao).expect("mesh");
        let mesh_mean = sphere_mean_ft2(meshes[k].mesh.clone());
        let hull_quarter = surface_ft2(&hull(&meshes[k].mesh)) / 4.0;
        eprintln!(
            "{icao}: table mean {table_mean:.4} ft², mesh mean {mesh_mean:.4} ft², hull S/4 {hull_quarter:.4} ft² (table / hull {:.3})",
            table_mean / hull_quarter
        );
        assert!((table_mean / mesh_mean - 1.0).abs() < 0.02, "{icao}: table mean {table_mean} vs mesh {mesh_mean}");
        assert!(mesh_mean < hull_quarter, "{icao}: a silhouette is never larger than its hull's");
    }
}

#[test]
fn cli_reports_bad_meshes_once_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nv 1 nan 0\nf 1 2 3\n").unwrap();
    let out = dir.path().join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_areagen"))
        .args(["build", "--quiet", "--mesh"])
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    let want = format!(
        "areagen: {}: line 3: vertex 2 has a non-finite coordinate (1, NaN, 0) (expected finite numbers)\n",
        bad.display()
    );
    assert_eq!(err, want);
    assert!(!out.exists(), "no partial output");
    // A good mesh in inches builds, with a table named by --name.
    let good = dir.path().join("good.obj");
    let m = seebeseen_tools::mesh::parse_bytes(
        b"v 0 0 0\nv 240 0 0\nv 0 240 0\nv 0 0 240\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n",
        Path::new("t.obj"),
        &Default::default(),
    )
    .unwrap();
    assert_eq!(m.report.triangles, 4);
    std::fs::write(&good, "v 0 0 0\nv 240 0 0\nv 0 240 0\nv 0 0 240\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n").unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_areagen"))
        .args(["build", "--quiet", "--unit", "in", "--method", "exact", "--name", "tet1", "--mesh"])
        .arg(&good)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let t = tables::read_csv(&out.join("tet1.csv")).unwrap();
    // Tetrahedron with 20 ft legs seen from +x: the triangle (0,0)-(20,0)-(0,20) in y/z, 200 ft².
    let g = AzElGrid::default();
    assert!((t.at(0, g.n_el() / 2) - 200.0).abs() < 2e-3);
    assert!(AreaPack::from_bytes(&std::fs::read(out.join("areas.bin")).unwrap()).unwrap().get("tet1").is_some());
}
