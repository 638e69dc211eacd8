//! Silhouette images: one view, or a six-view contact sheet at a common scale.

use image::{GrayImage, Luma};

use crate::mesh::Mesh;
use crate::project::ViewBasis;
use crate::project::raster::Coverage;

/// Sub-samples per pixel side for anti-aliasing.
const SUB: usize = 4;

/// Renders the silhouette seen from (az_deg, el_deg) into a `size_px` × `size_px` image
/// (white background, black silhouette, grey = partial coverage), at a scale where the
/// mesh's bounding sphere fills the image. Image up = ∂b/∂el (body up for el = 0 views).
pub fn silhouette(mesh: &Mesh, az_deg: f64, el_deg: f64, size_px: u32) -> GrayImage {
    let basis = ViewBasis::new(az_deg, el_deg);
    let pts = basis.project(mesh);
    let (center, radius) = bounding_sphere(mesh);
    let c = [center.dot(&basis.right), center.dot(&basis.up)];
    let n = size_px.max(8) as usize * SUB;
    let h = 2.05 * radius / n as f64;
    let origin = [c[0] - h * n as f64 / 2.0, c[1] - h * n as f64 / 2.0];
    let cov = Coverage::rasterize_in_frame(&pts, &mesh.triangles, origin, h, n, n);
    let size = size_px.max(8);
    GrayImage::from_fn(size, size, |x, y| {
        let (x, y) = (x as usize, (size - 1 - y) as usize);
        let mut k = 0;
        for dj in 0..SUB {
            for di in 0..SUB {
                k += usize::from(cov.get(x * SUB + di, y * SUB + dj));
            }
        }
        Luma([(255 - 255 * k / (SUB * SUB)) as u8])
    })
}

/// The six principal views, in sheet order (row 1: front, right side, top; row 2: rear,
/// left side, bottom), as (label, az_deg, el_deg).
pub const SHEET_VIEWS: [(&str, f64, f64); 6] = [
    ("front", 0.0, 0.0),
    ("right", 90.0, 0.0),
    ("top", 0.0, 90.0),
    ("rear", 180.0, 0.0),
    ("left", 270.0, 0.0),
    ("bottom", 0.0, -90.0),
];

/// A 3 × 2 contact sheet of [`SHEET_VIEWS`], each tile `tile_px` square, common scale,
/// separated by 2 px grey lines.
pub fn contact_sheet(mesh: &Mesh, tile_px: u32) -> GrayImage {
    let gap = 2;
    let mut sheet = GrayImage::from_pixel(3 * tile_px + 2 * gap, 2 * tile_px + gap, Luma([160]));
    for (k, (_, az, el)) in SHEET_VIEWS.iter().enumerate() {
        let tile = silhouette(mesh, *az, *el, tile_px);
        let (ox, oy) = ((k as u32 % 3) * (tile_px + gap), (k as u32 / 3) * (tile_px + gap));
        for (x, y, p) in tile.enumerate_pixels() {
            sheet.put_pixel(ox + x, oy + y, *p);
        }
    }
    sheet
}

/// Centre of the bounding box and the largest distance of a vertex from it, ft.
fn bounding_sphere(mesh: &Mesh) -> (seebeseen::math::Vec3, f64) {
    let Some((lo, hi)) = mesh.bounds_ft() else { return (seebeseen::math::Vec3::zeros(), 1.0) };
    let c = (lo.coords + hi.coords) / 2.0;
    let r = mesh.vertices_ft.iter().map(|p| (p.coords - c).norm()).fold(0.0, f64::max);
    (c, r.max(1e-9))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::project::testmesh::cuboid;

    #[test]
    fn box_silhouette_darkness_matches_area() {
        let m = cuboid([-4.0, -2.0, -1.0], [4.0, 2.0, 1.0]);
        let img = silhouette(&m, 0.0, 90.0, 200);
        let dark: f64 = img.pixels().map(|p| f64::from(255 - p[0]) / 255.0).sum();
        // Pixel side = 2.05 r / 200 with r = √21.
        let px = 2.05 * 21f64.sqrt() / 200.0;
        assert!((dark * px * px / 32.0 - 1.0).abs() < 0.02, "{}", dark * px * px);
        let sheet = contact_sheet(&m, 64);
        assert_eq!(sheet.dimensions(), (3 * 64 + 4, 2 * 64 + 2));
    }
}
