//! Triangle meshes in the aircraft body frame.
//!
//! A [`Mesh`] holds vertices in **feet** in the body frame (x toward the nose, y toward the
//! right wing, z down) and triangles as vertex-index triples. Loaders convert declared units
//! and axis conventions into this frame; everything downstream (projection, rendering,
//! catalogue checks) assumes it.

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
}
