//! Closed-surface primitives: lofts through rings, lifting-surface panels, bodies of
//! revolution, beams and blades. All lengths in ft, body frame (x nose, y right, z down).

use nalgebra::{Point3, Vector3};

use crate::mesh::Mesh;

/// A point in the body frame, ft.
pub type P3 = Point3<f64>;
/// A vector in the body frame, ft.
pub type V3 = Vector3<f64>;

/// Closed surface through `rings` (same point count, consistently ordered). Each end is closed
/// by a fan to `apex` when given (a pointed nose or tail), else to the ring centroid.
pub fn loft(rings: &[Vec<P3>], start_apex: Option<P3>, end_apex: Option<P3>) -> Mesh {
    let mut mesh = Mesh::default();
    let Some(n) = rings.first().map(Vec::len) else { return mesh };
    if n < 3 || rings.iter().any(|r| r.len() != n) {
        return mesh;
    }
    for ring in rings {
        mesh.vertices_ft.extend_from_slice(ring);
    }
    let idx = |r: usize, k: usize| (r * n + k % n) as u32;
    for r in 0..rings.len() - 1 {
        for k in 0..n {
            let (a, b, c, d) = (idx(r, k), idx(r, k + 1), idx(r + 1, k + 1), idx(r + 1, k));
            mesh.triangles.push([a, b, c]);
            mesh.triangles.push([a, c, d]);
        }
    }
    let last = rings.len() - 1;
    for (r, apex, flip) in [(0, start_apex, true), (last, end_apex, false)] {
        let centre = apex.unwrap_or_else(|| centroid(&rings[r]));
        let c = mesh.vertices_ft.len() as u32;
        mesh.vertices_ft.push(centre);
        for k in 0..n {
            let (a, b) = (idx(r, k), idx(r, k + 1));
            mesh.triangles.push(if flip { [c, b, a] } else { [c, a, b] });
        }
    }
    mesh
}

fn centroid(ring: &[P3]) -> P3 {
    let sum = ring.iter().fold(V3::zeros(), |s, p| s + p.coords);
    P3::from(sum / ring.len() as f64)
}

/// Superellipse ring in the plane x = `x_ft`: centre (y, z), half-axes `a_ft` (y) and `b_ft` (z),
/// exponent `p` (2 = ellipse, larger = boxier), `n` points.
pub fn superellipse_ring(x_ft: f64, centre_yz: (f64, f64), a_ft: f64, b_ft: f64, p: f64, n: usize) -> Vec<P3> {
    (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            let (s, c) = t.sin_cos();
            let e = 2.0 / p;
            P3::new(
                x_ft,
                centre_yz.0 + a_ft * c.signum() * c.abs().powf(e),
                centre_yz.1 + b_ft * s.signum() * s.abs().powf(e),
            )
        })
        .collect()
}

/// Chordwise stations (x/c) with cosine spacing, `m` + 1 values from 0 (LE) to 1 (TE).
fn chord_stations(m: usize) -> Vec<f64> {
    (0..=m).map(|i| 0.5 * (1.0 - (std::f64::consts::PI * i as f64 / m as f64).cos())).collect()
}

/// NACA four-digit symmetric half-thickness (closed trailing edge) at x/c, per unit chord, for
/// thickness ratio `t`.
fn naca_half_thickness(x: f64, t: f64) -> f64 {
    5.0 * t * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3) - 0.1036 * x.powi(4))
}

/// One section of a lifting surface.
#[derive(Debug, Clone, Copy)]
pub struct Section {
    /// Leading-edge point, ft.
    pub le: P3,
    /// Chord, ft.
    pub chord_ft: f64,
    /// Thickness ratio t/c.
    pub t_c: f64,
}

/// Closed lifting surface through `sections` (NACA 00xx profile, `m` chordwise intervals per
/// side). `chord_dir` points from LE to TE (unit), `thick_dir` is the unit thickness direction
/// (toward the upper side). Adjacent sections are joined by straight lines, so the LE and TE
/// outlines are exactly piecewise linear.
pub fn panel(sections: &[Section], chord_dir: V3, thick_dir: V3, m: usize) -> Mesh {
    let xs = chord_stations(m);
    let rings: Vec<Vec<P3>> = sections
        .iter()
        .map(|s| {
            let at = |x: f64, side: f64| {
                s.le + chord_dir * (x * s.chord_ft) + thick_dir * (side * naca_half_thickness(x, s.t_c) * s.chord_ft)
            };
            let mut ring: Vec<P3> = xs.iter().rev().map(|&x| at(x, 1.0)).collect();
            ring.extend(xs[1..m].iter().map(|&x| at(x, -1.0)));
            ring
        })
        .collect();
    loft(&rings, None, None)
}

/// Two unit vectors perpendicular to `axis` and to each other.
fn basis(axis: V3) -> (V3, V3) {
    let a = axis.normalize();
    let helper = if a.z.abs() < 0.9 { V3::z() } else { V3::y() };
    let u = a.cross(&helper).normalize();
    (u, a.cross(&u))
}

/// Body of revolution along `axis` (unit) from `origin`: `profile` lists (distance along the
/// axis ft, radius ft); a zero radius at either end becomes a pointed apex.
pub fn revolve(origin: P3, axis: V3, profile: &[(f64, f64)], n: usize) -> Mesh {
    let a = axis.normalize();
    let (u, v) = basis(a);
    let ring = |d: f64, r: f64| -> Vec<P3> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                origin + a * d + (u * t.cos() + v * t.sin()) * r
            })
            .collect()
    };
    let mut body: Vec<(f64, f64)> = profile.to_vec();
    let mut start_apex = None;
    let mut end_apex = None;
    if body.first().is_some_and(|p| p.1 <= 0.0) {
        start_apex = Some(origin + a * body[0].0);
        body.remove(0);
    }
    if body.last().is_some_and(|p| p.1 <= 0.0) {
        end_apex = body.last().map(|p| origin + a * p.0);
        body.pop();
    }
    let rings: Vec<Vec<P3>> = body.iter().map(|&(d, r)| ring(d, r)).collect();
    loft(&rings, start_apex, end_apex)
}

/// Cylinder of radius `r_ft` from `a` to `b`.
pub fn cylinder(a: P3, b: P3, r_ft: f64, n: usize) -> Mesh {
    let d = b - a;
    revolve(a, d.normalize(), &[(0.0, r_ft), (d.norm(), r_ft)], n)
}

/// Rectangular beam from `a` to `b`: width `w_ft` along `side` (projected perpendicular to the
/// beam), thickness `t_ft` along the third direction.
pub fn beam(a: P3, b: P3, w_ft: f64, t_ft: f64, side: V3) -> Mesh {
    let d = (b - a).normalize();
    let mut s = side - d * side.dot(&d);
    if s.norm() < 1e-9 {
        s = basis(d).0;
    }
    let s = s.normalize();
    let n = d.cross(&s);
    let rect = |c: P3, w: f64, t: f64| -> Vec<P3> {
        vec![
            c + s * w / 2.0 + n * t / 2.0,
            c - s * w / 2.0 + n * t / 2.0,
            c - s * w / 2.0 - n * t / 2.0,
            c + s * w / 2.0 - n * t / 2.0,
        ]
    };
    loft(&[rect(a, w_ft, t_ft), rect(b, w_ft, t_ft)], None, None)
}

/// A blade from radius `r0_ft` to `r1_ft` along `radial` (unit) from `hub`: chord from
/// `c0_ft` (root) to `c1_ft` (tip) along `chord_dir`, thickness ratio `t_c` along the third axis.
pub fn blade(hub: P3, radial: V3, chord_dir: V3, radii_ft: (f64, f64), chords_ft: (f64, f64), t_c: f64) -> Mesh {
    let r = radial.normalize();
    let c = (chord_dir - r * chord_dir.dot(&r)).normalize();
    let n = r.cross(&c);
    let rect = |rad: f64, ch: f64| -> Vec<P3> {
        let o = hub + r * rad;
        let t = ch * t_c;
        vec![
            o + c * ch / 2.0 + n * t / 2.0,
            o - c * ch / 2.0 + n * t / 2.0,
            o - c * ch / 2.0 - n * t / 2.0,
            o + c * ch / 2.0 - n * t / 2.0,
        ]
    };
    loft(&[rect(radii_ft.0, chords_ft.0), rect(radii_ft.1, chords_ft.1)], None, None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// Every undirected edge is shared by exactly two triangles (closed 2-manifold surface).
    pub(crate) fn is_closed(m: &Mesh) -> bool {
        let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
        for t in &m.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                *edges.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        !edges.is_empty() && edges.values().all(|&c| c == 2)
    }

    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.vertices_ft[i as usize].coords);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum::<f64>()
    }

    #[test]
    fn primitives_are_closed() {
        let o = P3::origin();
        for m in [
            cylinder(o, P3::new(1.0, 0.0, 0.0), 0.5, 12),
            beam(o, P3::new(0.0, 0.0, 2.0), 0.3, 0.1, V3::x()),
            blade(o, V3::y(), V3::x(), (0.2, 3.0), (0.4, 0.2), 0.1),
            revolve(o, V3::x(), &[(0.0, 0.0), (1.0, 0.5), (2.0, 0.5), (3.0, 0.0)], 10),
            panel(
                &[
                    Section { le: P3::new(0.0, 0.0, 0.0), chord_ft: 2.0, t_c: 0.12 },
                    Section { le: P3::new(-0.5, 5.0, 0.0), chord_ft: 1.0, t_c: 0.12 },
                ],
                -V3::x(),
                -V3::z(),
                8,
            ),
        ] {
            assert!(is_closed(&m));
        }
    }

    #[test]
    fn cylinder_volume_matches_closed_form() {
        // Regular 64-gon prism: V = (n/2) r² sin(2π/n) h.
        let m = cylinder(P3::origin(), P3::new(0.0, 0.0, 2.0), 1.0, 64);
        let exact = 32.0 * (std::f64::consts::TAU / 64.0).sin() * 2.0;
        assert!((volume(&m).abs() - exact).abs() < 1e-9);
    }

    #[test]
    fn naca_thickness_peaks_near_30_percent() {
        let t = naca_half_thickness(0.3, 0.12);
        assert!((2.0 * t - 0.12).abs() < 0.002, "{t}");
        assert!(naca_half_thickness(1.0, 0.12).abs() < 1e-12);
    }
}
