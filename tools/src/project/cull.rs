//! Back-face culling that is safe for silhouettes.
//!
//! For a **closed, consistently oriented** surface, every line of sight through the interior
//! of its silhouette enters the solid through a front-facing triangle (outward normal n with
//! n·d > 0, d toward the viewer), so the union of the front-facing triangles' projections
//! equals the silhouette up to a set of measure zero. Culling the rest halves the triangle
//! count and removes almost all overlap (the front faces of a convex part tile its
//! silhouette), which makes the exact union several times faster and the raster cheaper.
//!
//! Each connected component (triangles sharing an edge, vertices welded by exact position)
//! is classified on its own: closed and consistently oriented (every directed edge's reverse
//! occurs exactly once) with positive signed volume → outward (+1); negative → inward (−1);
//! anything else (open, non-manifold, inconsistent, flat) → 0, never culled.

use std::collections::HashMap;

use seebeseen::math::Vec3;

use crate::mesh::Mesh;

/// A mesh prepared for repeated projection: per-triangle normals and orientation classes.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The mesh (body frame, ft).
    pub mesh: Mesh,
    /// Unnormalised normal (b − a) × (c − a) per triangle.
    normals: Vec<Vec3>,
    /// +1 outward-closed, −1 inward-closed, 0 unknown (never culled), per triangle.
    class: Vec<i8>,
}

impl Prepared {
    /// Classifies the triangles of `mesh`.
    pub fn new(mesh: Mesh) -> Self {
        let v = &mesh.vertices_ft;
        let normals: Vec<Vec3> = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| v[i as usize].coords);
                (b - a).cross(&(c - a))
            })
            .collect();
        let class = classify(&mesh);
        Self { mesh, normals, class }
    }

    /// Share of triangles in closed, oriented components (culled when facing away).
    pub fn closed_fraction(&self) -> f64 {
        self.class.iter().filter(|&&c| c != 0).count() as f64 / self.class.len().max(1) as f64
    }

    /// Triangles that can contribute to the silhouette seen from direction `d` (toward the
    /// viewer): all unknown-class triangles plus the front-facing closed ones.
    pub fn visible_triangles(&self, d: &Vec3) -> Vec<[u32; 3]> {
        self.mesh
            .triangles
            .iter()
            .zip(&self.normals)
            .zip(&self.class)
            .filter(|((_, n), c)| **c == 0 || f64::from(**c) * n.dot(d) > 0.0)
            .map(|((t, _), _)| *t)
            .collect()
    }
}

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        parent[x as usize] = parent[parent[x as usize] as usize];
        x = parent[x as usize];
    }
    x
}

fn classify(mesh: &Mesh) -> Vec<i8> {
    // Weld vertices by exact position.
    let mut weld: HashMap<[u64; 3], u32> = HashMap::with_capacity(mesh.vertices_ft.len());
    let canon: Vec<u32> = mesh
        .vertices_ft
        .iter()
        .enumerate()
        .map(|(i, p)| {
            // + 0.0 maps −0.0 to +0.0 so both signs of zero weld.
            let key = [(p.x + 0.0).to_bits(), (p.y + 0.0).to_bits(), (p.z + 0.0).to_bits()];
            *weld.entry(key).or_insert(i as u32)
        })
        .collect();
    let tris: Vec<[u32; 3]> = mesh.triangles.iter().map(|t| t.map(|i| canon[i as usize])).collect();
    // Directed edge → (count, first triangle).
    let mut edges: HashMap<(u32, u32), (u32, u32)> = HashMap::with_capacity(3 * tris.len());
    let degenerate = |t: &[u32; 3]| t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    for (k, t) in tris.iter().enumerate().filter(|(_, t)| !degenerate(t)) {
        for e in 0..3 {
            let entry = edges.entry((t[e], t[(e + 1) % 3])).or_insert((0, k as u32));
            entry.0 += 1;
        }
    }
    let mut parent: Vec<u32> = (0..tris.len() as u32).collect();
    let mut bad = vec![false; tris.len()];
    for (k, t) in tris.iter().enumerate() {
        if degenerate(t) {
            // Zero area: kept (class 0) and kept out of its neighbours' topology.
            bad[k] = true;
            continue;
        }
        for e in 0..3 {
            let (a, b) = (t[e], t[(e + 1) % 3]);
            let fwd = edges.get(&(a, b)).map_or(0, |x| x.0);
            match edges.get(&(b, a)) {
                Some(&(1, other)) if fwd == 1 => {
                    let (ra, rb) = (find(&mut parent, k as u32), find(&mut parent, other));
                    parent[ra as usize] = rb;
                }
                _ => bad[k] = true,
            }
        }
    }
    let mut volume: HashMap<u32, f64> = HashMap::new();
    let mut comp_bad: HashMap<u32, bool> = HashMap::new();
    let v = &mesh.vertices_ft;
    let roots: Vec<u32> = (0..tris.len() as u32).map(|k| find(&mut parent, k)).collect();
    for (k, t) in mesh.triangles.iter().enumerate() {
        let [a, b, c] = t.map(|i| v[i as usize].coords);
        *volume.entry(roots[k]).or_insert(0.0) += a.dot(&b.cross(&c)) / 6.0;
        *comp_bad.entry(roots[k]).or_insert(false) |= bad[k];
    }
    roots
        .iter()
        .map(|r| {
            let vol = volume[r];
            if comp_bad[r] || vol == 0.0 {
                0
            } else if vol > 0.0 {
                1
            } else {
                -1
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::testmesh::{cuboid, sphere};
    use super::*;

    #[test]
    fn closed_parts_are_culled_open_parts_kept() {
        let mut m = cuboid([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
        let p = Prepared::new(m.clone());
        assert_eq!(p.closed_fraction(), 1.0);
        // Outward box: two triangles face +x.
        assert_eq!(p.visible_triangles(&Vec3::x()).len(), 2);
        // Inverted box: culls the other way (the +x face now points inward; the −x face is
        // seen from inside, which is what faces the viewer).
        let mut inv = m.clone();
        for t in &mut inv.triangles {
            t.swap(1, 2);
        }
        let q = Prepared::new(inv);
        assert_eq!(q.visible_triangles(&Vec3::x()).len(), 2);
        // An open part (one triangle) is never culled.
        m.append(&Mesh { vertices_ft: m.vertices_ft[..3].to_vec(), triangles: vec![[0, 1, 2]] });
        let r = Prepared::new(m);
        assert!(r.closed_fraction() < 1.0);
        let s = Prepared::new(sphere(1.0, 12, 24));
        // All but the 2 × 24 zero-area pole triangles (of 2 × 12 × 24) are closed.
        assert!((s.closed_fraction() - (1.0 - 48.0 / 576.0)).abs() < 1e-12, "{}", s.closed_fraction());
    }
}
