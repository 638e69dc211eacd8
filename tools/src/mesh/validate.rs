//! Mesh validation: emptiness, finite vertices, index range, plausible size, degenerate count.

use super::{LengthUnit, Mesh, MeshError};

/// Smallest plausible largest extent of an aircraft mesh, ft (small UAS ≈ 3 ft).
pub const MIN_EXTENT_FT: f64 = 1.0;
/// Largest plausible largest extent, ft (the biggest airframes are ≈ 290 ft).
pub const MAX_EXTENT_FT: f64 = 1500.0;

/// What validation found in an accepted mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshReport {
    /// Vertex count.
    pub vertices: usize,
    /// Triangle count.
    pub triangles: usize,
    /// Triangles with repeated indices or area ≤ 1e-12 × extent² (harmless for silhouettes).
    pub degenerate_triangles: usize,
    /// Bounding-box extent (x, y, z), ft.
    pub extent_ft: [f64; 3],
}

/// Checks a body-frame mesh (ft) that was read in `unit`: at least one triangle, finite
/// vertices, indices in range, largest extent in [`MIN_EXTENT_FT`, `MAX_EXTENT_FT`].
pub fn validate(mesh: &Mesh, unit: LengthUnit) -> Result<MeshReport, MeshError> {
    let (nv, nt) = (mesh.vertices_ft.len(), mesh.triangles.len());
    if nv == 0 || nt == 0 {
        return Err(MeshError::Empty { vertices: nv, triangles: nt });
    }
    if let Some((index, p)) = mesh.vertices_ft.iter().enumerate().find(|(_, p)| !p.iter().all(|c| c.is_finite())) {
        return Err(MeshError::NonFiniteVertex { index, x: p.x, y: p.y, z: p.z });
    }
    if let Some(&i) = mesh.triangles.iter().flatten().find(|&&i| i as usize >= nv) {
        return Err(MeshError::IndexOutOfRange { index: i64::from(i) + 1, count: nv });
    }
    let (lo, hi) = mesh.bounds_ft().ok_or(MeshError::Empty { vertices: 0, triangles: nt })?;
    let extent_ft = [hi.x - lo.x, hi.y - lo.y, hi.z - lo.z];
    let largest = extent_ft.iter().cloned().fold(0.0, f64::max);
    if !(MIN_EXTENT_FT..=MAX_EXTENT_FT).contains(&largest) {
        return Err(MeshError::ImplausibleSize {
            extent_ft: largest,
            unit: unit.name(),
            min_ft: MIN_EXTENT_FT,
            max_ft: MAX_EXTENT_FT,
        });
    }
    let tiny = 1e-12 * largest * largest;
    let degenerate_triangles = mesh
        .triangles
        .iter()
        .filter(|t| {
            let [a, b, c] = t.map(|i| mesh.vertices_ft[i as usize]);
            t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || 0.5 * (b - a).cross(&(c - a)).norm() <= tiny
        })
        .count();
    Ok(MeshReport { vertices: nv, triangles: nt, degenerate_triangles, extent_ft })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    fn tri(scale: f64) -> Mesh {
        Mesh {
            vertices_ft: vec![Point3::origin(), Point3::new(scale, 0.0, 0.0), Point3::new(0.0, scale, 0.0)],
            triangles: vec![[0, 1, 2], [0, 0, 1], [0, 1, 1]],
        }
    }

    #[test]
    fn counts_degenerates_and_checks_size() {
        let r = validate(&tri(30.0), LengthUnit::Ft).unwrap();
        assert_eq!((r.vertices, r.triangles, r.degenerate_triangles), (3, 3, 2));
        assert_eq!(r.extent_ft, [30.0, 30.0, 0.0]);
        assert!(matches!(validate(&tri(0.01), LengthUnit::M), Err(MeshError::ImplausibleSize { .. })));
        assert!(matches!(validate(&tri(3000.0), LengthUnit::In), Err(MeshError::ImplausibleSize { .. })));
    }

    #[test]
    fn rejects_nan_and_bad_indices() {
        let mut m = tri(30.0);
        m.vertices_ft[1].y = f64::INFINITY;
        assert!(matches!(validate(&m, LengthUnit::Ft), Err(MeshError::NonFiniteVertex { index: 1, .. })));
        let mut m = tri(30.0);
        m.triangles.push([0, 1, 7]);
        assert_eq!(validate(&m, LengthUnit::Ft), Err(MeshError::IndexOutOfRange { index: 8, count: 3 }));
        assert!(matches!(validate(&Mesh::default(), LengthUnit::Ft), Err(MeshError::Empty { .. })));
    }
}
