//! Orthographic silhouette area of a mesh seen from a view direction (spec `visual-acquisition.md`
//! §3.2).
//!
//! * [`view_direction_body`]: (az_deg, el_deg) → unit vector **from the target toward the
//!   viewer** in the target body frame (x nose, y right wing, z down):
//!   b = (cos el · cos az, cos el · sin az, −sin el), the convention of
//!   [`seebeseen::tables::VIEW_CONVENTION`] (az clockwise from the nose toward the right wing,
//!   el > 0 when the viewer is above the wing plane).
//! * [`ViewBasis`]: the image plane ⟂ b with `up` = ∂b/∂el and `right` = −b × up, so an
//!   el = 0 view has the body's up (−z) up, and a nose-on view shows the right wing on the
//!   viewer's left.
//! * [`exact`]: area of the union of the projected triangles by polygon overlay (i_overlay,
//!   integer engine; ground truth, relative error ≲ 1e-6).
//! * [`raster`]: scan conversion into a coverage bitmap with sub-pixel samples; area =
//!   covered fraction × frame area, with a discretisation error bound.
//!
//! ```
//! use seebeseen_tools::project::{view_direction_body, Method};
//! let b = view_direction_body(90.0, 0.0);
//! assert!((b.y - 1.0).abs() < 1e-12); // az 90: viewer off the right wing
//! assert_eq!(Method::default().name(), "raster:512x4");
//! ```

pub mod bound;
mod cull;
pub mod exact;
pub mod raster;

pub use cull::Prepared;

use seebeseen::math::Vec3;

use crate::mesh::Mesh;

/// Unit vector from the target toward the viewer, body frame:
/// b = (cos el · cos az, cos el · sin az, −sin el).
pub fn view_direction_body(az_deg: f64, el_deg: f64) -> Vec3 {
    let (az, el) = (az_deg.to_radians(), el_deg.to_radians());
    Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), -el.sin())
}

/// Orthonormal image-plane basis for a view: `d` toward the viewer, `up` = ∂d/∂el,
/// `right` = −d × up (right-handed camera looking along −d).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewBasis {
    /// Toward the viewer (body frame, unit).
    pub d: Vec3,
    /// Image right (body frame, unit).
    pub right: Vec3,
    /// Image up (body frame, unit).
    pub up: Vec3,
}

impl ViewBasis {
    /// The basis of view (az_deg, el_deg); well defined at el = ±90 too.
    pub fn new(az_deg: f64, el_deg: f64) -> Self {
        let (az, el) = (az_deg.to_radians(), el_deg.to_radians());
        let d = view_direction_body(az_deg, el_deg);
        let up = Vec3::new(-el.sin() * az.cos(), -el.sin() * az.sin(), -el.cos());
        let right = (-d).cross(&up);
        Self { d, right, up }
    }

    /// A basis for an arbitrary (non-zero) direction toward the viewer.
    pub fn from_direction(d: Vec3) -> Self {
        let (az, el) = seebeseen::math::az_el_deg(&d);
        Self::new(az, el)
    }

    /// Orthographic projection of the mesh vertices onto (right, up), ft.
    pub fn project(&self, mesh: &Mesh) -> Vec<[f64; 2]> {
        mesh.vertices_ft.iter().map(|p| [p.coords.dot(&self.right), p.coords.dot(&self.up)]).collect()
    }
}

/// Settings of the rasteriser: `resolution_px` pixels across the larger side of the
/// projected bounding box, each sampled `subsamples` × `subsamples` times.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RasterSettings {
    /// Pixels across the larger side of the silhouette's bounding box (default 512).
    pub resolution_px: u32,
    /// Samples per pixel side (default 4, i.e. 16 samples per pixel).
    pub subsamples: u32,
}

impl Default for RasterSettings {
    fn default() -> Self {
        Self { resolution_px: 512, subsamples: 4 }
    }
}

/// Projection method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Polygon union (ground truth).
    Exact,
    /// Coverage bitmap (production default: within 0.3 % of exact on every cell of every
    /// table at a fraction of the cost; see `docs/area-tables.md`).
    Raster(RasterSettings),
}

impl Default for Method {
    fn default() -> Self {
        Method::Raster(RasterSettings::default())
    }
}

impl Method {
    /// Name stored in table metadata: `exact` or `raster:<px>x<sub>`.
    pub fn name(&self) -> String {
        match self {
            Method::Exact => "exact".into(),
            Method::Raster(s) => format!("raster:{}x{}", s.resolution_px, s.subsamples),
        }
    }
}

/// A projected area with its error bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaEstimate {
    /// Silhouette area, ft².
    pub a_ft2: f64,
    /// Bound on |a_ft2 − true area| from discretisation, ft² (≈ 0 for exact).
    pub bound_ft2: f64,
}

/// Silhouette area of a prepared mesh seen from (az_deg, el_deg) with `method`; closed,
/// oriented parts contribute only their front faces (see [`Prepared`]).
pub fn projected_area(prepared: &Prepared, az_deg: f64, el_deg: f64, method: Method) -> AreaEstimate {
    let basis = ViewBasis::new(az_deg, el_deg);
    let tris = prepared.visible_triangles(&basis.d);
    let pts = basis.project(&prepared.mesh);
    match method {
        Method::Exact => exact::union_area(&pts, &tris),
        Method::Raster(s) => raster::Coverage::area(&pts, &tris, s),
    }
}

/// [`projected_area`] without culling: every triangle takes part (reference path for tests).
pub fn projected_area_all(mesh: &Mesh, az_deg: f64, el_deg: f64, method: Method) -> AreaEstimate {
    let pts = ViewBasis::new(az_deg, el_deg).project(mesh);
    match method {
        Method::Exact => exact::union_area(&pts, &mesh.triangles),
        Method::Raster(s) => raster::Coverage::area(&pts, &mesh.triangles, s),
    }
}

#[cfg(test)]
pub(crate) mod testmesh {
    //! Analytic test shapes.
    use nalgebra::Point3;

    use crate::mesh::Mesh;

    /// Axis-aligned box [lo, hi], 12 triangles, outward CCW.
    pub fn cuboid(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
        let v: Vec<Point3<f64>> = (0..8)
            .map(|k| {
                Point3::new(
                    if k & 1 == 0 { lo[0] } else { hi[0] },
                    if k & 2 == 0 { lo[1] } else { hi[1] },
                    if k & 4 == 0 { lo[2] } else { hi[2] },
                )
            })
            .collect();
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let triangles = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
        Mesh { vertices_ft: v, triangles }
    }

    /// UV sphere of radius r (n_lat × n_lon).
    pub fn sphere(r: f64, n_lat: u32, n_lon: u32) -> Mesh {
        let mut m = Mesh::default();
        for i in 0..=n_lat {
            let th = std::f64::consts::PI * f64::from(i) / f64::from(n_lat);
            // Exact poles, so the pole vertices weld and the mesh is closed.
            let st = if i == 0 || i == n_lat { 0.0 } else { th.sin() };
            for j in 0..n_lon {
                let ph = 2.0 * std::f64::consts::PI * f64::from(j) / f64::from(n_lon);
                m.vertices_ft.push(Point3::new(r * st * ph.cos(), r * st * ph.sin(), r * th.cos()));
            }
        }
        for i in 0..n_lat {
            for j in 0..n_lon {
                let a = i * n_lon + j;
                let b = i * n_lon + (j + 1) % n_lon;
                let (c, d) = (a + n_lon, b + n_lon);
                m.triangles.push([a, c, d]);
                m.triangles.push([a, d, b]);
            }
        }
        m
    }

    /// Closed cylinder of radius r along body x from 0 to len, n sides.
    pub fn cylinder(r: f64, len: f64, n: u32) -> Mesh {
        let mut m = Mesh::default();
        for end in [0.0, len] {
            for j in 0..n {
                let ph = 2.0 * std::f64::consts::PI * f64::from(j) / f64::from(n);
                m.vertices_ft.push(Point3::new(end, r * ph.cos(), r * ph.sin()));
            }
        }
        for j in 0..n {
            let k = (j + 1) % n;
            m.triangles.push([j, k, n + k]);
            m.triangles.push([j, n + k, n + j]);
            if j > 0 && k > 0 {
                m.triangles.push([0, k, j]);
                m.triangles.push([n, n + j, n + k]);
            }
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convention_matches_math_az_el() {
        for &(az, el) in &[(0.0, 0.0), (30.0, 20.0), (135.0, -45.0), (270.0, 60.0), (359.0, -89.0)] {
            let b = view_direction_body(az, el);
            let (a2, e2) = seebeseen::math::az_el_deg(&b);
            assert!((a2 - az).abs() < 1e-9 && (e2 - el).abs() < 1e-9, "{az} {el} -> {a2} {e2}");
        }
        // el = +90: viewer above (body −z).
        assert!((view_direction_body(0.0, 90.0).z + 1.0).abs() < 1e-12);
    }

    #[test]
    fn basis_is_orthonormal_and_oriented() {
        for &(az, el) in &[(0.0, 0.0), (10.0, 90.0), (200.0, -90.0), (77.0, 33.0)] {
            let b = ViewBasis::new(az, el);
            for (u, v) in [(b.d, b.up), (b.d, b.right), (b.up, b.right)] {
                assert!(u.dot(&v).abs() < 1e-12);
            }
            assert!((b.right.cross(&b.up) - b.d).norm() < 1e-12, "right × up = toward viewer");
        }
        let front = ViewBasis::new(0.0, 0.0);
        assert!((front.up.z + 1.0).abs() < 1e-12 && (front.right.y + 1.0).abs() < 1e-12);
    }
}
