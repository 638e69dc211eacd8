//! Exact silhouette area: the union of the projected triangles by polygon overlay.
//!
//! Uses the **integer** engine of i_overlay (i32): coordinates are scaled so the largest
//! |coordinate| maps to 2^28 (inside the engine's ±2^30 range) and rounded. Integer
//! arithmetic makes the union topologically robust (no epsilon tuning, no dropped slivers);
//! the only error is the rounding of vertices and intersection points to the lattice, at
//! most about perimeter × (max |coordinate| / 2^28) — for a 120 ft airliner with a 2000 ft
//! silhouette boundary that is ≈ 1e-3 ft² on ≈ 3000 ft², i.e. ≲ 1e-6 relative. The float API
//! of i_overlay would convert to the same integer lattice internally, so nothing is gained by
//! it.
//!
//! Speed: triangles are unioned in mesh-order chunks, then the partial unions are merged
//! pairwise (a balanced tree), which removes interior edges early; a single overlay of all
//! triangles spends most of its time on the intersections of overlapping interior edges.

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay::{Overlay, ShapeType};
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::i_float::int::point::IntPoint;
use i_overlay::i_shape::int::shape::IntShapes;

use super::AreaEstimate;

/// Lattice half-width: the largest |coordinate| maps to this.
const LATTICE: f64 = (1u32 << 28) as f64;
/// Triangles per leaf overlay.
const CHUNK: usize = 96;

/// Area of the union of triangles `tris` over 2-D points `pts` (ft → ft²). Orientation of
/// the input triangles does not matter; degenerate ones contribute nothing.
pub fn union_area(pts: &[[f64; 2]], tris: &[[u32; 3]]) -> AreaEstimate {
    let m = pts.iter().flat_map(|p| [p[0].abs(), p[1].abs()]).fold(0.0, f64::max);
    if m.is_nan() || m <= 0.0 || tris.is_empty() {
        return AreaEstimate { a_ft2: 0.0, bound_ft2: 0.0 };
    }
    let scale = LATTICE / m;
    let q: Vec<IntPoint<i32>> =
        pts.iter().map(|p| IntPoint::new((p[0] * scale).round() as i32, (p[1] * scale).round() as i32)).collect();
    let shapes = union_shapes(&q, tris);
    let twice = shapes.iter().flatten().map(|c| twice_signed_area(c)).sum::<i128>();
    let a_ft2 = (twice as f64).abs() / 2.0 / (scale * scale);
    // Rounding each lattice point moves the boundary by ≤ 1/√2 lattice units.
    let perimeter: f64 = shapes.iter().flatten().map(|c| contour_length(c)).sum();
    AreaEstimate { a_ft2, bound_ft2: perimeter * std::f64::consts::FRAC_1_SQRT_2 / (scale * scale) }
}

/// Union of lattice triangles as i_overlay shapes (outer contours CCW, holes CW).
pub fn union_shapes(q: &[IntPoint<i32>], tris: &[[u32; 3]]) -> IntShapes<i32> {
    let mut level: Vec<IntShapes<i32>> = tris
        .chunks(CHUNK)
        .map(|chunk| {
            let mut ov = Overlay::new(3 * chunk.len());
            for t in chunk {
                let [a, b, c] = t.map(|i| q[i as usize]);
                let cross = i64::from(b.x - a.x) * i64::from(c.y - a.y) - i64::from(b.y - a.y) * i64::from(c.x - a.x);
                if cross > 0 {
                    ov.add_contour(&[a, b, c], ShapeType::Subject);
                } else if cross < 0 {
                    ov.add_contour(&[a, c, b], ShapeType::Subject);
                }
            }
            ov.overlay(OverlayRule::Subject, FillRule::NonZero)
        })
        .collect();
    while level.len() > 1 {
        level = level
            .chunks(2)
            .map(|pair| {
                if pair.len() == 1 {
                    return pair[0].clone();
                }
                let n = pair.iter().flatten().flatten().map(Vec::len).sum();
                let mut ov = Overlay::new(n);
                ov.add_source(&pair[0], ShapeType::Subject);
                ov.add_source(&pair[1], ShapeType::Subject);
                ov.overlay(OverlayRule::Subject, FillRule::NonZero)
            })
            .collect();
    }
    level.pop().unwrap_or_default()
}

fn twice_signed_area(c: &[IntPoint<i32>]) -> i128 {
    let n = c.len();
    (0..n)
        .map(|i| {
            let (p, r) = (c[i], c[(i + 1) % n]);
            i128::from(p.x) * i128::from(r.y) - i128::from(r.x) * i128::from(p.y)
        })
        .sum()
}

fn contour_length(c: &[IntPoint<i32>]) -> f64 {
    let n = c.len();
    (0..n).map(|i| f64::from(c[i].x - c[(i + 1) % n].x).hypot(f64::from(c[i].y - c[(i + 1) % n].y))).sum()
}

#[cfg(test)]
mod tests {
    use super::super::testmesh::{cuboid, cylinder, sphere};
    use super::super::{Method, Prepared, projected_area, projected_area_all};
    use super::*;

    /// Exact area with culling, checked against the unculled union.
    fn exact(m: &crate::mesh::Mesh, az: f64, el: f64) -> f64 {
        let a = projected_area(&Prepared::new(m.clone()), az, el, Method::Exact).a_ft2;
        let all = projected_area_all(m, az, el, Method::Exact).a_ft2;
        assert!((a - all).abs() <= 1e-6 * all.max(1.0), "culled {a} vs all {all}");
        a
    }

    #[test]
    fn cube_principal_and_diagonal_views() {
        let c = cuboid([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]);
        for (az, el) in [(0.0, 0.0), (90.0, 0.0), (180.0, 0.0), (0.0, 90.0), (0.0, -90.0)] {
            assert!((exact(&c, az, el) - 4.0).abs() < 1e-6, "{az} {el}");
        }
        // Edge-on diagonal (az 45): width 2√2 × height 2.
        assert!((exact(&c, 45.0, 0.0) - 4.0 * 2f64.sqrt()).abs() < 1e-6);
        // Body diagonal: regular hexagon, area = 4·√3 for a cube of side 2.
        let el = (1.0 / 3f64.sqrt()).asin().to_degrees();
        assert!((exact(&c, 45.0, el) - 4.0 * 3f64.sqrt()).abs() < 1e-6);
        // Box 10 × 4 × 2: general view a = |d_x|·A_yz + |d_y|·A_xz + |d_z|·A_xy.
        let b = cuboid([0.0, 0.0, 0.0], [10.0, 4.0, 2.0]);
        let d = super::super::view_direction_body(30.0, 20.0);
        let want = d.x.abs() * 8.0 + d.y.abs() * 20.0 + d.z.abs() * 40.0;
        assert!((exact(&b, 30.0, 20.0) - want).abs() < 1e-5 * want);
    }

    #[test]
    fn sphere_and_cylinder() {
        let r = 3.0;
        let s = sphere(r, 96, 192);
        // Inscribed polygonal mesh: silhouette between the equatorial 192-gon area and πr².
        let polygon = 0.5 * 192.0 * r * r * (2.0 * std::f64::consts::PI / 192.0).sin();
        for (az, el) in [(0.0, 0.0), (37.0, 51.0), (0.0, 90.0)] {
            let a = exact(&s, az, el);
            let disc = std::f64::consts::PI * r * r;
            assert!(a <= disc * (1.0 + 1e-6) && a >= polygon * 0.998, "{az} {el}: {a} vs {disc}");
        }
        let c = cylinder(1.0, 10.0, 256);
        let ngon = 0.5 * 256.0 * (2.0 * std::f64::consts::PI / 256.0).sin();
        assert!((exact(&c, 0.0, 0.0) - ngon).abs() < 1e-6);
        // Side view: 2r × len (a 256-gon has full width 2 along a vertex axis).
        assert!((exact(&c, 90.0, 0.0) - 20.0).abs() < 1e-5);
        let el = 30.0_f64;
        let want = el.to_radians().cos() * ngon + el.to_radians().sin() * 20.0;
        assert!((exact(&c, 0.0, el) - want).abs() < 2e-3 * want);
    }

    #[test]
    fn union_of_overlapping_boxes_is_not_the_sum() {
        let mut m = cuboid([0.0, 0.0, 0.0], [4.0, 4.0, 1.0]);
        m.append(&cuboid([2.0, 2.0, 0.0], [6.0, 6.0, 1.0]));
        // Top view: two 16 ft² squares overlapping by 4 ft².
        assert!((exact(&m, 0.0, 90.0) - 28.0).abs() < 1e-6);
        // A ring (square with a hole) from four boxes: area 16 − 4.
        let mut ring = cuboid([0.0, 0.0, 0.0], [4.0, 1.0, 1.0]);
        ring.append(&cuboid([0.0, 3.0, 0.0], [4.0, 4.0, 1.0]));
        ring.append(&cuboid([0.0, 0.0, 0.0], [1.0, 4.0, 1.0]));
        ring.append(&cuboid([3.0, 0.0, 0.0], [4.0, 4.0, 1.0]));
        assert!((exact(&ring, 0.0, 90.0) - 12.0).abs() < 1e-6);
    }

    #[test]
    fn cauchy_mean_projected_area_is_a_quarter_of_the_surface() {
        // Midpoint quadrature over the sphere, 5° cells, cos(el) weights.
        let mean = |m: &crate::mesh::Mesh| {
            let p = Prepared::new(m.clone());
            let (mut s, mut w) = (0.0, 0.0);
            for j in 0..36 {
                let el = -87.5 + 5.0 * j as f64;
                for i in 0..72 {
                    s += el.to_radians().cos() * projected_area(&p, 2.5 + 5.0 * i as f64, el, Method::Exact).a_ft2;
                    w += el.to_radians().cos();
                }
            }
            s / w
        };
        let b = cuboid([0.0, 0.0, 0.0], [10.0, 4.0, 2.0]);
        assert!((mean(&b) / 34.0 - 1.0).abs() < 5e-3, "{}", mean(&b));
        let s = sphere(2.0, 24, 48);
        let area: f64 = s
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| s.vertices_ft[i as usize]);
                0.5 * (b - a).cross(&(c - a)).norm()
            })
            .sum();
        assert!((mean(&s) / (area / 4.0) - 1.0).abs() < 5e-3);
    }

    #[test]
    fn degenerate_input() {
        assert_eq!(union_area(&[], &[]).a_ft2, 0.0);
        let pts = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]];
        assert_eq!(union_area(&pts, &[[0, 1, 2]]).a_ft2, 0.0);
    }
}
