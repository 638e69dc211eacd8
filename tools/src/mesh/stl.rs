//! STL input (ASCII and binary). Facets become independent triangles (no vertex merging:
//! silhouettes do not need connectivity).

use std::path::Path;

use nalgebra::Point3;
use seebeseen::io::{Located, Location};

use super::{Mesh, MeshError};

/// Parses STL bytes (binary if the size matches the binary layout, else ASCII) into a mesh
/// in file coordinates and units.
pub fn parse_stl(bytes: &[u8], path: &Path) -> Result<Mesh, Located<MeshError>> {
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if bytes.len() == 84 + 50 * n && (n > 0 || !bytes.starts_with(b"solid")) {
            return parse_binary(bytes, n, path);
        }
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        Located::new(
            Location::file(path),
            MeshError::Malformed {
                text: "<binary data>".into(),
                expected: "ASCII STL, or binary STL of 84 + 50·n bytes",
            },
        )
    })?;
    parse_ascii(text, path)
}

fn parse_binary(bytes: &[u8], n: usize, path: &Path) -> Result<Mesh, Located<MeshError>> {
    let mut mesh = Mesh { vertices_ft: Vec::with_capacity(3 * n), triangles: Vec::with_capacity(n) };
    for t in 0..n {
        let rec = &bytes[84 + 50 * t..84 + 50 * t + 50];
        for v in 0..3 {
            let f = |k: usize| {
                let o = 12 + 12 * v + 4 * k;
                f64::from(f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]))
            };
            let p = [f(0), f(1), f(2)];
            if p.iter().any(|c| !c.is_finite()) {
                let loc = Location::file(path).with_field(format!("facet {t}"));
                return Err(Located::new(
                    loc,
                    MeshError::NonFiniteVertex { index: 3 * t + v, x: p[0], y: p[1], z: p[2] },
                ));
            }
            mesh.vertices_ft.push(Point3::new(p[0], p[1], p[2]));
        }
        let b = 3 * t as u32;
        mesh.triangles.push([b, b + 1, b + 2]);
    }
    Ok(mesh)
}

fn parse_ascii(text: &str, path: &Path) -> Result<Mesh, Located<MeshError>> {
    let mut mesh = Mesh::default();
    let mut in_facet = 0usize;
    for (n, line) in text.lines().enumerate() {
        let at = |kind| Located::new(Location::file(path).at_line(n + 1), kind);
        let mut tok = line.split_whitespace();
        match tok.next() {
            Some("vertex") => {
                let c: Vec<f64> = tok.map(str::parse::<f64>).collect::<Result<_, _>>().map_err(|_| {
                    at(MeshError::Malformed {
                        text: line.trim().into(),
                        expected: "\"vertex x y z\" with three numbers",
                    })
                })?;
                if c.len() != 3 {
                    return Err(at(MeshError::Malformed {
                        text: line.trim().into(),
                        expected: "\"vertex x y z\" with three numbers",
                    }));
                }
                if c.iter().any(|v| !v.is_finite()) {
                    let index = mesh.vertices_ft.len();
                    return Err(at(MeshError::NonFiniteVertex { index, x: c[0], y: c[1], z: c[2] }));
                }
                mesh.vertices_ft.push(Point3::new(c[0], c[1], c[2]));
                in_facet += 1;
            }
            Some("endfacet") => {
                if in_facet != 3 {
                    return Err(at(MeshError::Malformed {
                        text: format!("facet with {in_facet} vertices"),
                        expected: "exactly 3 vertices per facet",
                    }));
                }
                let b = (mesh.vertices_ft.len() - 3) as u32;
                mesh.triangles.push([b, b + 1, b + 2]);
                in_facet = 0;
            }
            _ => {}
        }
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &str = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";

    #[test]
    fn ascii_and_binary_agree() {
        let a = parse_stl(ASCII.as_bytes(), Path::new("a.stl")).unwrap();
        let mut bin = vec![0u8; 80];
        bin.extend_from_slice(&1u32.to_le_bytes());
        bin.extend_from_slice(&[0u8; 12]);
        for p in [[0f32, 0., 0.], [1., 0., 0.], [0., 1., 0.]] {
            for c in p {
                bin.extend_from_slice(&c.to_le_bytes());
            }
        }
        bin.extend_from_slice(&[0, 0]);
        let b = parse_stl(&bin, Path::new("b.stl")).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.triangles, vec![[0, 1, 2]]);
    }

    #[test]
    fn ascii_errors_are_located() {
        let bad = ASCII.replace("vertex 1 0 0", "vertex 1 inf 0");
        let e = parse_stl(bad.as_bytes(), Path::new("a.stl")).unwrap_err().to_string();
        assert!(e.starts_with("a.stl: line 5: vertex 1 has a non-finite coordinate"), "{e}");
        let bad = ASCII.replace("vertex 0 1 0\n", "");
        let e = parse_stl(bad.as_bytes(), Path::new("a.stl")).unwrap_err().to_string();
        assert!(e.contains("line 7") && e.contains("exactly 3 vertices"), "{e}");
    }
}
