//! Triangle meshes in the aircraft body frame: load, convert, validate.
//!
//! A [`Mesh`] holds vertices in **feet** in the body frame (x toward the nose, y toward the
//! right wing, z down) and triangles as vertex-index triples. [`load`] reads OBJ (tobj,
//! n-gons fan-triangulated) or STL (ASCII/binary), converts the declared [`LengthUnit`] and
//! [`AxisMap`] into this frame, optionally rescales to a span or length ([`Rescale`]), and
//! validates ([`validate`]): empty meshes, NaN/inf vertices, out-of-range indices and
//! implausible sizes are errors naming file and line/element ([`MeshError`] in
//! [`seebeseen::io::Located`]); degenerate triangles are counted in the [`MeshReport`].
//!
//! Options come from the command line and, for anything not given there, from a sidecar
//! `<mesh stem>.toml` next to the mesh ([`Sidecar`]: `unit = "m"`, `axes = "+x,-y,-z"`,
//! `span_ft = 36.1` or `length_ft = 27.2`).
//!
//! ```
//! use seebeseen_tools::mesh::{parse_bytes, LoadOptions, LengthUnit};
//! let obj = b"v 0 0 0\nv 120 0 0\nv 0 120 0\nv 0 0 120\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
//! let opts = LoadOptions { unit: Some(LengthUnit::In), ..Default::default() };
//! let loaded = parse_bytes(obj, std::path::Path::new("t.obj"), &opts).unwrap();
//! assert_eq!(loaded.mesh.bounds_ft().unwrap().1.x, 10.0);
//! ```

mod error;
mod frame;
mod obj;
mod stl;
mod validate;

use std::path::Path;

pub use error::MeshError;
pub use frame::{AxisMap, LengthUnit, Rescale, rescale, to_body_ft};
pub use obj::parse_obj;
use seebeseen::io::{Located, Location};
pub use stl::parse_stl;
pub use validate::{MAX_EXTENT_FT, MIN_EXTENT_FT, MeshReport, validate};

use nalgebra::Point3;

/// A triangle mesh in the body frame, lengths in ft.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions, ft, body frame.
    pub vertices_ft: Vec<Point3<f64>>,
    /// Triangles as indices into `vertices_ft` (counter-clockwise seen from outside when the
    /// mesh is closed and oriented; projection does not depend on orientation).
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Axis-aligned bounding box (min, max) in ft, or `None` for an empty mesh.
    pub fn bounds_ft(&self) -> Option<(Point3<f64>, Point3<f64>)> {
        let first = *self.vertices_ft.first()?;
        Some(self.vertices_ft.iter().fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p))))
    }

    /// Appends another mesh (indices shifted).
    pub fn append(&mut self, other: &Mesh) {
        let base = self.vertices_ft.len() as u32;
        self.vertices_ft.extend_from_slice(&other.vertices_ft);
        self.triangles.extend(other.triangles.iter().map(|t| [t[0] + base, t[1] + base, t[2] + base]));
    }
}

/// How to interpret a mesh file. `None` fields fall back to the sidecar, then to the default
/// (ft, identity axes, no rescale).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LoadOptions {
    /// Length unit of the file's numbers.
    pub unit: Option<LengthUnit>,
    /// Body axes in terms of file axes (`"+x,-y,-z"`).
    pub axes: Option<AxisMap>,
    /// Uniform rescale after conversion.
    pub rescale: Option<Rescale>,
}

/// Sidecar file `<mesh stem>.toml` beside a mesh: the same options as [`LoadOptions`].
#[derive(Debug, Clone, Default, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    /// `m`, `ft`, `cm` or `in`.
    pub unit: Option<LengthUnit>,
    /// Axis mapping, e.g. `"+x,-y,-z"`.
    pub axes: Option<String>,
    /// Rescale so the y extent is this many ft.
    pub span_ft: Option<f64>,
    /// Rescale so the x extent is this many ft.
    pub length_ft: Option<f64>,
}

impl Sidecar {
    /// Reads the sidecar of `mesh_path` if it exists.
    pub fn for_mesh(mesh_path: &Path) -> Result<Option<Self>, Located<MeshError>> {
        let path = mesh_path.with_extension("toml");
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(Located::new(Location::file(&path), MeshError::Io(e.to_string()))),
        };
        let car: Sidecar = toml::from_str(&text)
            .map_err(|e| Located::new(Location::file(&path), MeshError::Sidecar(e.message().to_string())))?;
        if car.span_ft.is_some() && car.length_ft.is_some() {
            let e = MeshError::Sidecar("give span_ft or length_ft, not both".into());
            return Err(Located::new(Location::file(&path), e));
        }
        Ok(Some(car))
    }

    /// Fills the unset fields of `opts` from this sidecar.
    pub fn fill(&self, opts: &mut LoadOptions, path: &Path) -> Result<(), Located<MeshError>> {
        let loc = || Location::file(path.with_extension("toml"));
        if opts.unit.is_none() {
            opts.unit = self.unit;
        }
        if opts.axes.is_none()
            && let Some(a) = &self.axes
        {
            opts.axes = Some(a.parse().map_err(|e| Located::new(loc().with_field("axes"), e))?);
        }
        if opts.rescale.is_none() {
            opts.rescale = self.span_ft.map(Rescale::SpanFt).or(self.length_ft.map(Rescale::LengthFt));
        }
        Ok(())
    }
}

/// A loaded, converted and validated mesh with its provenance.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedMesh {
    /// Body frame, ft.
    pub mesh: Mesh,
    /// Counts and size checks.
    pub report: MeshReport,
    /// SHA-256 (hex) of the file bytes.
    pub sha256: String,
}

/// Reads a mesh file (`.obj` or `.stl`), applying `opts` then its sidecar, converting into
/// the body frame in ft and validating it.
pub fn load(path: &Path, opts: &LoadOptions) -> Result<LoadedMesh, Located<MeshError>> {
    let bytes = std::fs::read(path).map_err(|e| Located::new(Location::file(path), MeshError::Io(e.to_string())))?;
    let mut opts = opts.clone();
    if let Some(car) = Sidecar::for_mesh(path)? {
        car.fill(&mut opts, path)?;
    }
    parse_bytes(&bytes, path, &opts)
}

/// Parses mesh bytes named `path` (format from its extension) with fully resolved options
/// (no sidecar lookup), converts and validates.
pub fn parse_bytes(bytes: &[u8], path: &Path, opts: &LoadOptions) -> Result<LoadedMesh, Located<MeshError>> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let raw = match ext.as_str() {
        "obj" => {
            let text = std::str::from_utf8(bytes).map_err(|_| {
                let e = MeshError::Malformed { text: "<non-UTF-8 data>".into(), expected: "a text OBJ file" };
                Located::new(Location::file(path), e)
            })?;
            parse_obj(text, path)?
        }
        "stl" => parse_stl(bytes, path)?,
        _ => return Err(Located::new(Location::file(path), MeshError::UnsupportedFormat { ext })),
    };
    let unit = opts.unit.unwrap_or_default();
    let points: Vec<[f64; 3]> = raw.vertices_ft.iter().map(|p| [p.x, p.y, p.z]).collect();
    let mut mesh =
        Mesh { vertices_ft: to_body_ft(&points, unit, opts.axes.unwrap_or_default()), triangles: raw.triangles };
    // Size plausibility is judged in the declared unit, before any rescale.
    let report = validate(&mesh, unit).map_err(|e| Located::new(Location::file(path), e))?;
    if let Some(r) = opts.rescale {
        rescale(&mut mesh, r).map_err(|e| Located::new(Location::file(path), e))?;
    }
    Ok(LoadedMesh { mesh, report, sha256: seebeseen::io::sha256_hex(bytes) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_and_append() {
        let mut a = Mesh {
            vertices_ft: vec![Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 2.0, -3.0), Point3::new(0.5, 0.0, 1.0)],
            triangles: vec![[0, 1, 2]],
        };
        let b = a.clone();
        a.append(&b);
        assert_eq!(a.triangles[1], [3, 4, 5]);
        let (lo, hi) = a.bounds_ft().unwrap();
        assert_eq!((lo.z, hi.y), (-3.0, 2.0));
        assert!(Mesh::default().bounds_ft().is_none());
    }

    #[test]
    fn load_applies_unit_axes_sidecar_and_rejects_bad_files() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("box.obj");
        // A 10 m × 4 m × 2 m slab with y left, z up.
        let obj = "v 0 0 0\nv 10 0 0\nv 10 4 0\nv 0 4 0\nv 0 0 2\nf 1 2 3 4\nf 1 2 5\n";
        std::fs::write(&p, obj).unwrap();
        std::fs::write(dir.path().join("box.toml"), "unit = \"m\"\naxes = \"+x,-y,-z\"\n").unwrap();
        let l = load(&p, &LoadOptions::default()).unwrap();
        let (lo, hi) = l.mesh.bounds_ft().unwrap();
        assert!((hi.x - 10.0 / 0.3048).abs() < 1e-9 && (lo.y + 4.0 / 0.3048).abs() < 1e-9);
        assert!((lo.z + 2.0 / 0.3048).abs() < 1e-9);
        assert_eq!(l.report.triangles, 3);
        // Flags win over the sidecar.
        let o = LoadOptions { unit: Some(LengthUnit::Ft), rescale: Some(Rescale::SpanFt(20.0)), ..Default::default() };
        let l = load(&p, &o).unwrap();
        let (lo, hi) = l.mesh.bounds_ft().unwrap();
        assert!((hi.y - lo.y - 20.0).abs() < 1e-9);
        std::fs::write(dir.path().join("box.toml"), "unit = \"yd\"\n").unwrap();
        let e = load(&p, &LoadOptions::default()).unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}: sidecar:", dir.path().join("box.toml").display())), "{e}");
        std::fs::remove_file(dir.path().join("box.toml")).unwrap();
        let o = LoadOptions { unit: Some(LengthUnit::In), ..Default::default() };
        let e = load(&p, &o).unwrap_err().to_string();
        assert!(e.contains("implausible size") && e.contains("wrong --unit"), "{e}");
        std::fs::write(&p, "# nothing\n").unwrap();
        assert!(load(&p, &LoadOptions::default()).unwrap_err().to_string().contains("empty mesh"));
        let e = load(&dir.path().join("x.ply"), &LoadOptions::default()).unwrap_err().to_string();
        assert!(e.contains("cannot read"), "{e}");
        let q = dir.path().join("x.ply");
        std::fs::write(&q, "ply").unwrap();
        assert!(load(&q, &LoadOptions::default()).unwrap_err().to_string().contains("unsupported mesh format"));
    }
}
