//! Building tables: meshes × grid views → [`AreaTable`]s, CSV files and `areas.bin`.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use seebeseen::io::Located;
use seebeseen::tables::{AreaPack, AreaTable, AzElGrid, PackedTable, TableError, degas_csv, quantize_area_ft2};

use crate::mesh::{self, LoadOptions, LoadedMesh, MeshError};
use crate::project::{Method, Prepared, projected_area};

/// One mesh to tabulate.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshJob {
    /// Table name: lower-case ICAO designator (file stem by default).
    pub icao: String,
    /// Mesh file.
    pub path: PathBuf,
    /// Unit, axes, rescale (sidecar fills what is unset).
    pub options: LoadOptions,
}

/// Errors of a build.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// A mesh failed to load.
    #[error(transparent)]
    Mesh(#[from] Located<MeshError>),
    /// A table could not be formed (e.g. a view with zero area, a bad designator).
    #[error("{icao}: {error}")]
    Table {
        /// Type designator.
        icao: String,
        /// What (in the message, not the `source()`).
        error: TableError,
    },
    /// Listing, reading or writing files failed.
    #[error("{path}: {error}")]
    Io {
        /// File or directory.
        path: PathBuf,
        /// The I/O error (in the message, not the `source()`).
        error: std::io::Error,
    },
    /// Two tables cannot be compared (`areagen compare`).
    #[error("{path}: {message}")]
    Incomparable {
        /// Our table.
        path: PathBuf,
        /// Why (e.g. grid steps that do not divide).
        message: String,
    },
    /// A DEGAS-format table is malformed.
    #[error(transparent)]
    Csv(#[from] Located<TableError>),
    /// No meshes matched.
    #[error("no meshes found: {0}")]
    NoMeshes(String),
}

/// Jobs for every `*.obj` / `*.stl` in `dir`, sorted by designator.
pub fn jobs_in_dir(dir: &Path) -> Result<Vec<MeshJob>, BuildError> {
    let io = |error: std::io::Error| BuildError::Io { path: dir.to_path_buf(), error };
    let mut jobs = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(io)? {
        let path = entry.map_err(io)?.path();
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        if matches!(ext.as_deref(), Some("obj" | "stl"))
            && let Some(stem) = path.file_stem().and_then(|s| s.to_str())
        {
            jobs.push(MeshJob { icao: stem.to_ascii_lowercase(), path, options: LoadOptions::default() });
        }
    }
    jobs.sort_by(|a, b| a.icao.cmp(&b.icao));
    if jobs.is_empty() {
        return Err(BuildError::NoMeshes(format!("no .obj or .stl files in {}", dir.display())));
    }
    Ok(jobs)
}

/// Jobs for the named types in `dir` (`<icao>.obj`, else `<icao>.stl`).
pub fn jobs_for_types(dir: &Path, types: &[String]) -> Result<Vec<MeshJob>, BuildError> {
    types
        .iter()
        .map(|t| {
            let icao = t.to_ascii_lowercase();
            let obj = dir.join(format!("{icao}.obj"));
            let path = if obj.exists() { obj } else { dir.join(format!("{icao}.stl")) };
            if !path.exists() {
                return Err(BuildError::NoMeshes(format!("no {icao}.obj or {icao}.stl in {}", dir.display())));
            }
            Ok(MeshJob { icao, path, options: LoadOptions::default() })
        })
        .collect()
}

/// A computed table with its provenance.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltTable {
    /// Table, ft², quantized to 0.001 ft².
    pub table: AreaTable,
    /// Provenance for the pack.
    pub packed: PackedTable,
    /// Per-cell bound on |area − silhouette area| from discretisation, ft², grid order
    /// like the table (before the 0.001 ft² quantization).
    pub bound_ft2: Vec<f64>,
    /// Largest per-view discretisation bound relative to the view's area.
    pub max_rel_bound: f64,
    /// Mesh counts.
    pub report: mesh::MeshReport,
}

/// Loads all meshes (in parallel) and reports the first error in job order.
pub fn load_all(jobs: &[MeshJob]) -> Result<Vec<LoadedMesh>, BuildError> {
    let loaded: Vec<_> = jobs.par_iter().map(|j| mesh::load(&j.path, &j.options)).collect();
    loaded.into_iter().map(|r| r.map_err(BuildError::from)).collect()
}

/// Computes the table of every mesh on `grid` with `method`, in parallel over meshes ×
/// distinct views (az = 360 is copied from az = 0). `tick` is called once per view done.
pub fn build_tables(
    jobs: &[MeshJob],
    meshes: &[LoadedMesh],
    grid: AzElGrid,
    method: Method,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<BuiltTable>, BuildError> {
    let n_az = grid.n_az() - 1;
    let views: Vec<(usize, usize, usize)> =
        (0..meshes.len()).flat_map(|m| (0..grid.n_el()).flat_map(move |j| (0..n_az).map(move |i| (m, i, j)))).collect();
    let prepared: Vec<Prepared> = meshes.par_iter().map(|l| Prepared::new(l.mesh.clone())).collect();
    let results: Vec<(f64, f64)> = views
        .par_iter()
        .map(|&(m, i, j)| {
            let e = projected_area(&prepared[m], grid.az_deg(i), grid.el_deg(j), method);
            tick();
            (e.a_ft2, e.bound_ft2)
        })
        .collect();
    let per_mesh = n_az * grid.n_el();
    jobs.iter()
        .zip(meshes)
        .enumerate()
        .map(|(m, (job, loaded))| {
            let chunk = &results[m * per_mesh..(m + 1) * per_mesh];
            let mut a_ft2 = Vec::with_capacity(grid.len());
            let mut bound_ft2 = Vec::with_capacity(grid.len());
            for j in 0..grid.n_el() {
                for i in 0..grid.n_az() {
                    let (a, b) = chunk[j * n_az + i % n_az];
                    a_ft2.push(quantize_area_ft2(a));
                    bound_ft2.push(b);
                }
            }
            let max_rel_bound = chunk.iter().map(|&(a, b)| b / a).fold(0.0, f64::max);
            let table_err = |error| BuildError::Table { icao: job.icao.clone(), error };
            let table = AreaTable::new(grid, a_ft2.clone()).map_err(table_err)?;
            let packed = PackedTable {
                icao: job.icao.clone(),
                source_mesh_sha256: loaded.sha256.clone(),
                method: method.name(),
                a_ft2,
            };
            Ok(BuiltTable { table, packed, bound_ft2, max_rel_bound, report: loaded.report })
        })
        .collect()
}

/// What [`write_outputs`] writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WriteMode {
    /// Write `<icao>.csv` files (else only `areas.bin`).
    pub csv: bool,
    /// Keep the other types of an existing `areas.bin` with the same grid (else start a new
    /// pack holding exactly `built`, as `build --all` does).
    pub merge: bool,
}

/// Writes `<out>/<icao>.csv` for each table and `<out>/areas.bin` (see [`WriteMode`]). All
/// writes are atomic. Returns the pack written.
pub fn write_outputs(
    out: &Path,
    built: &[BuiltTable],
    grid: AzElGrid,
    mode: WriteMode,
) -> Result<AreaPack, BuildError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |error: std::io::Error| BuildError::Io { path, error }
    };
    std::fs::create_dir_all(out).map_err(io(out))?;
    let bin = out.join("areas.bin");
    let existing = if mode.merge { std::fs::read(&bin).ok() } else { None };
    let mut pack = match existing {
        Some(bytes) => match AreaPack::from_bytes(&bytes) {
            Ok(p) if p.grid == grid => p,
            _ => AreaPack::new(super::TOOL_VERSION, grid),
        },
        None => AreaPack::new(super::TOOL_VERSION, grid),
    };
    pack.tool = super::TOOL_VERSION.to_string();
    for b in built {
        if mode.csv {
            let path = out.join(format!("{}.csv", b.packed.icao));
            seebeseen::io::atomic_write(&path, degas_csv::to_string(&b.table).as_bytes()).map_err(io(&path))?;
        }
        pack.tables.remove(&b.packed.icao);
        pack.insert(b.packed.clone()).map_err(|error| BuildError::Table { icao: b.packed.icao.clone(), error })?;
    }
    seebeseen::io::atomic_write(&bin, &pack.to_bytes()).map_err(io(&bin))?;
    Ok(pack)
}

/// Reads a DEGAS-format table, locating errors.
pub fn read_csv(path: &Path) -> Result<AreaTable, BuildError> {
    let text = std::fs::read_to_string(path).map_err(|error| BuildError::Io { path: path.to_path_buf(), error })?;
    Ok(degas_csv::parse(&text, path)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::project::testmesh::cuboid;

    #[test]
    fn build_writes_deterministic_csv_and_pack() {
        let dir = tempfile::tempdir().unwrap();
        let m = cuboid([0.0, 0.0, 0.0], [10.0, 4.0, 2.0]);
        let mut obj = String::new();
        for p in &m.vertices_ft {
            obj += &format!("v {} {} {}\n", p.x, p.y, p.z);
        }
        for t in &m.triangles {
            obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        std::fs::write(dir.path().join("bx1.obj"), obj).unwrap();
        let jobs = jobs_in_dir(dir.path()).unwrap();
        let meshes = load_all(&jobs).unwrap();
        let grid = AzElGrid::new(30).unwrap();
        let built = build_tables(&jobs, &meshes, grid, Method::Exact, &|| {}).unwrap();
        let t = &built[0].table;
        // Box: a = |d_x|·8 + |d_y|·20 + |d_z|·40.
        for (k, (az, el)) in grid.cells().enumerate() {
            let d = crate::project::view_direction_body(az, el);
            let want = d.x.abs() * 8.0 + d.y.abs() * 20.0 + d.z.abs() * 40.0;
            assert!((t.values_ft2()[k] - want).abs() < 1.5e-3, "{az} {el}");
        }
        let out = dir.path().join("out");
        let pack = write_outputs(&out, &built, grid, WriteMode { csv: true, merge: true }).unwrap();
        let bytes = std::fs::read(out.join("areas.bin")).unwrap();
        assert_eq!(AreaPack::from_bytes(&bytes).unwrap(), pack);
        assert_eq!(read_csv(&out.join("bx1.csv")).unwrap(), *t);
        let csv = std::fs::read(out.join("bx1.csv")).unwrap();
        let again = build_tables(&jobs, &meshes, grid, Method::Exact, &|| {}).unwrap();
        write_outputs(&out, &again, grid, WriteMode { csv: true, merge: true }).unwrap();
        assert_eq!(std::fs::read(out.join("bx1.csv")).unwrap(), csv);
        assert_eq!(std::fs::read(out.join("areas.bin")).unwrap(), bytes);
        assert!(jobs_for_types(dir.path(), &["zz9".into()]).is_err());
    }
}
