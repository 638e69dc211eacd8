//! Errors of the mesh loaders, wrapped in [`seebeseen::io::Located`] (file, line, element).

/// What is wrong with a mesh file, its sidecar or the load options.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Io(String),
    /// The file extension is not a supported mesh format.
    #[error("unsupported mesh format {ext:?} (expected .obj or .stl)")]
    UnsupportedFormat {
        /// The extension found.
        ext: String,
    },
    /// The OBJ parser (tobj) rejected the file (its error in the message, not the `source()`).
    #[error("OBJ parse error: {0}")]
    Obj(tobj::LoadError),
    /// A record could not be parsed (STL, OBJ pre-scan).
    #[error("malformed record {text:?} (expected {expected})")]
    Malformed {
        /// The offending text.
        text: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The mesh has no triangles or no vertices.
    #[error("empty mesh: {vertices} vertices, {triangles} triangles (expected at least one triangle)")]
    Empty {
        /// Vertex count.
        vertices: usize,
        /// Triangle count.
        triangles: usize,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {index} has a non-finite coordinate ({x}, {y}, {z}) (expected finite numbers)")]
    NonFiniteVertex {
        /// 0-based vertex index.
        index: usize,
        /// Coordinates as read.
        x: f64,
        /// Coordinates as read.
        y: f64,
        /// Coordinates as read.
        z: f64,
    },
    /// A face refers to a vertex that does not exist.
    #[error("face refers to vertex {index} but the file has {count} vertices (expected 1..={count}, or -1..=-{count})")]
    IndexOutOfRange {
        /// The index as written in the file (1-based, or negative = relative).
        index: i64,
        /// Vertices defined so far.
        count: usize,
    },
    /// The mesh is far too small or too large for an aircraft in the declared unit.
    #[error(
        "implausible size: largest extent {extent_ft:.4} ft after reading the file in {unit} (expected {min_ft}..{max_ft} ft for an aircraft; wrong --unit?)"
    )]
    ImplausibleSize {
        /// Largest bounding-box extent, ft.
        extent_ft: f64,
        /// The declared unit.
        unit: &'static str,
        /// Smallest accepted extent, ft.
        min_ft: f64,
        /// Largest accepted extent, ft.
        max_ft: f64,
    },
    /// A unit name is not one of m, ft, cm, in.
    #[error("unknown length unit {0:?} (expected m, ft, cm or in)")]
    BadUnit(String),
    /// An axis mapping is malformed.
    #[error("bad axis mapping {text:?}: {why} (expected three signed axes such as \"+x,-y,-z\", each of x, y, z once)")]
    BadAxes {
        /// The text.
        text: String,
        /// What is wrong.
        why: &'static str,
    },
    /// A rescale target is not a positive finite length, or the mesh has zero extent along it.
    #[error("bad rescale target {value} ft (expected a positive length, and a mesh with non-zero extent along it)")]
    BadRescale {
        /// The requested length, ft.
        value: f64,
    },
    /// The sidecar TOML is malformed.
    #[error("sidecar: {0}")]
    Sidecar(String),
}
