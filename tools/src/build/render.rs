//! Silhouette images: one view, or a six-view contact sheet at a common scale with a label
//! strip above every tile (type designator, view name, az/el), drawn with ab_glyph from the
//! embedded DejaVu Sans (`assets/fonts/DejaVuSans.ttf`, licence beside it; no system fonts).

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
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

/// DejaVu Sans (Bitstream Vera licence, `assets/fonts/LICENSE-DejaVu.txt`), the font the
/// report's figures use too.
pub const FONT_TTF: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// Height of the label strip above each tile: 10 % of the tile, at least 14 px.
pub fn label_strip_px(tile_px: u32) -> u32 {
    (tile_px / 10).max(14)
}

/// A 3 × 2 contact sheet of [`SHEET_VIEWS`], each tile `tile_px` square, common scale,
/// separated by 2 px grey lines; above each tile a white strip of [`label_strip_px`] with
/// "`LABEL` view (az A°, el E°)", e.g. "C172 top (az 0°, el 90°)" (`label` upper-cased).
pub fn contact_sheet(mesh: &Mesh, tile_px: u32, label: &str) -> GrayImage {
    let gap = 2;
    let strip = label_strip_px(tile_px);
    let cell_h = strip + tile_px;
    let mut sheet = GrayImage::from_pixel(3 * tile_px + 2 * gap, 2 * cell_h + gap, Luma([160]));
    for (k, (view, az, el)) in SHEET_VIEWS.iter().enumerate() {
        let tile = silhouette(mesh, *az, *el, tile_px);
        let (ox, oy) = ((k as u32 % 3) * (tile_px + gap), (k as u32 / 3) * (cell_h + gap));
        for y in 0..strip {
            for x in 0..tile_px {
                sheet.put_pixel(ox + x, oy + y, Luma([255]));
            }
        }
        let text = format!("{} {view} (az {az}°, el {el}°)", label.to_uppercase());
        draw_text(&mut sheet, &text, [ox + strip / 4, oy], strip, tile_px - strip / 4);
        for (x, y, p) in tile.enumerate_pixels() {
            sheet.put_pixel(ox + x, oy + strip + y, *p);
        }
    }
    sheet
}

/// Draws `text` in black, anti-aliased, into the box at `top_left` of height `box_px` (font
/// size 70 % of it, baseline at 78 %) and at most `max_width_px` wide (the font shrinks to
/// fit). Returns the drawn width, px.
pub fn draw_text(img: &mut GrayImage, text: &str, top_left: [u32; 2], box_px: u32, max_width_px: u32) -> f32 {
    let Ok(font) = FontRef::try_from_slice(FONT_TTF) else { return 0.0 };
    let mut size = 0.7 * box_px as f32;
    let width = |size: f32| {
        let f = font.as_scaled(PxScale::from(size));
        let mut w = 0.0;
        let mut prev = None;
        for c in text.chars() {
            let id = f.glyph_id(c);
            w += prev.map_or(0.0, |p| f.kern(p, id)) + f.h_advance(id);
            prev = Some(id);
        }
        w
    };
    let w = width(size);
    if w > max_width_px as f32 && w > 0.0 {
        size *= max_width_px as f32 / w;
    }
    let scaled = font.as_scaled(PxScale::from(size));
    let baseline = top_left[1] as f32 + 0.78 * box_px as f32;
    let (mut x, mut prev) = (top_left[0] as f32, None);
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        x += prev.map_or(0.0, |p| scaled.kern(p, id));
        let glyph = id.with_scale_and_position(PxScale::from(size), point(x, baseline));
        x += scaled.h_advance(id);
        prev = Some(id);
        let Some(outline) = font.outline_glyph(glyph) else { continue };
        let b = outline.px_bounds();
        outline.draw(|gx, gy, cov| {
            let (px, py) = (b.min.x as i64 + i64::from(gx), b.min.y as i64 + i64::from(gy));
            if px >= 0 && py >= 0 && (px as u32) < img.width() && (py as u32) < img.height() {
                let p = img.get_pixel_mut(px as u32, py as u32);
                p[0] = (f32::from(p[0]) * (1.0 - cov.clamp(0.0, 1.0))).round() as u8;
            }
        });
    }
    x - top_left[0] as f32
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
        let sheet = contact_sheet(&m, 64, "bx1");
        let strip = label_strip_px(64);
        assert_eq!(sheet.dimensions(), (3 * 64 + 4, 2 * (64 + strip) + 2));
        // The tile under the first label is the front silhouette, unchanged by the label.
        let front = silhouette(&m, 0.0, 0.0, 64);
        for (x, y, p) in front.enumerate_pixels() {
            assert_eq!(sheet.get_pixel(x, y + strip), p);
        }
    }

    #[test]
    fn labels_are_drawn_inside_their_strip() {
        let mut img = GrayImage::from_pixel(300, 40, Luma([255]));
        let w = draw_text(&mut img, "C172 front (az 0°, el 0°)", [4, 0], 40, 290);
        assert!(w > 100.0 && w <= 290.5, "{w}");
        let ink = |x0: u32, x1: u32| {
            (x0..x1).flat_map(|x| (0..40).map(move |y| (x, y))).filter(|&(x, y)| img.get_pixel(x, y)[0] < 128).count()
        };
        // Ink where the text is, none beyond its width or left of the margin.
        assert!(ink(4, 4 + w as u32) > 200, "{}", ink(4, 4 + w as u32));
        assert_eq!(ink(5 + w.ceil() as u32, 300) + ink(0, 3), 0);
        // A long text shrinks to the width.
        let mut img2 = GrayImage::from_pixel(100, 40, Luma([255]));
        let w2 = draw_text(&mut img2, "A VERY LONG LABEL THAT DOES NOT FIT", [0, 0], 40, 100);
        assert!(w2 <= 100.5, "{w2}");
        assert!(FontRef::try_from_slice(FONT_TTF).is_ok());
    }
}
