//! Wavefront OBJ input: a located pre-scan (vertex coordinates, face indices, with line
//! numbers) followed by tobj for the actual parse; n-gons are fan-triangulated by tobj.

use std::path::Path;

use nalgebra::Point3;
use seebeseen::io::{Located, Location};

use super::{Mesh, MeshError};

/// Parses OBJ text into a mesh in file coordinates and file units (no conversion).
pub fn parse_obj(text: &str, path: &Path) -> Result<Mesh, Located<MeshError>> {
    prescan(text, path)?;
    let options = tobj::LoadOptions { triangulate: true, single_index: false, ..Default::default() };
    let mut reader = std::io::BufReader::new(text.as_bytes());
    // Materials are irrelevant to silhouettes: ignore any mtllib.
    let (models, _materials) = tobj::load_obj_buf(&mut reader, &options, |_| Err(tobj::LoadError::GenericFailure))
        .map_err(|e| Located::new(Location::file(path), MeshError::Obj(e)))?;
    let mut mesh = Mesh::default();
    for m in &models {
        let part = Mesh {
            vertices_ft: m
                .mesh
                .positions
                .chunks_exact(3)
                .map(|c| Point3::new(f64::from(c[0]), f64::from(c[1]), f64::from(c[2])))
                .collect(),
            triangles: m.mesh.indices.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
        };
        mesh.append(&part);
    }
    Ok(mesh)
}

/// Checks `v` and `f` records line by line so every error names its line.
fn prescan(text: &str, path: &Path) -> Result<(), Located<MeshError>> {
    let total = text.lines().filter(|l| l.trim_start().starts_with("v ")).count();
    let mut count = 0usize;
    // Texture-coordinate and normal records so far / in total (tobj overflows on bad indices).
    let mut seen = [0usize; 2];
    let totals = ["vt", "vn"].map(|k| text.lines().filter(|l| l.split_whitespace().next() == Some(k)).count());
    for (n, line) in text.lines().enumerate() {
        let at = |kind| Located::new(Location::file(path).at_line(n + 1), kind);
        let mut tok = line.split_whitespace();
        match tok.next() {
            Some("v") => {
                let c: Vec<f64> = tok
                    .take(3)
                    .map(str::parse::<f64>)
                    .collect::<Result<_, _>>()
                    .map_err(|_| at(malformed(line, "\"v x y z\" with three numbers")))?;
                if c.len() != 3 {
                    return Err(at(malformed(line, "\"v x y z\" with three numbers")));
                }
                if c.iter().any(|v| !v.is_finite()) {
                    return Err(at(MeshError::NonFiniteVertex { index: count, x: c[0], y: c[1], z: c[2] }));
                }
                count += 1;
            }
            Some("vt") => seen[0] += 1,
            Some("vn") => seen[1] += 1,
            Some("f") => {
                let mut k = 0;
                for t in tok {
                    for (j, part) in t.split('/').enumerate().skip(1) {
                        let bad =
                            || at(malformed(line, "vt/vn indices of records defined in the file (1..=n or -1..=-n)"));
                        if j > 2 || (part.is_empty() && j == 1 && t.split('/').count() == 2) {
                            return Err(bad());
                        }
                        if part.is_empty() {
                            continue;
                        }
                        let i: i64 = part.parse().map_err(|_| bad())?;
                        let ok = (i >= 1 && i as usize <= totals[j - 1])
                            || (i < 0 && i.unsigned_abs() as usize <= seen[j - 1]);
                        if !ok {
                            return Err(bad());
                        }
                    }
                    let first = t.split('/').next().unwrap_or("");
                    let i: i64 = first
                        .parse()
                        .map_err(|_| at(malformed(line, "\"f i j k ...\" with integer vertex indices")))?;
                    let ok = (i >= 1 && i as usize <= total) || (i < 0 && i.unsigned_abs() as usize <= count);
                    if !ok {
                        return Err(at(MeshError::IndexOutOfRange {
                            index: i,
                            count: if i < 0 { count } else { total },
                        }));
                    }
                    k += 1;
                }
                if k < 3 {
                    return Err(at(malformed(line, "a face with at least 3 vertices")));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn malformed(line: &str, expected: &'static str) -> MeshError {
    MeshError::Malformed { text: line.chars().take(80).collect(), expected }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Mesh, String> {
        parse_obj(text, Path::new("m.obj")).map_err(|e| e.to_string())
    }

    #[test]
    fn quads_and_ngons_are_triangulated() {
        let m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3 4\nf -3 -2 -1\no b\nf 1 2 3 5 4\n")
            .unwrap();
        assert_eq!(m.triangles.len(), 2 + 1 + 3);
        assert!(m.triangles.iter().all(|t| t.iter().all(|&i| (i as usize) < m.vertices_ft.len())));
    }

    #[test]
    fn errors_name_the_line() {
        assert_eq!(
            parse("v 0 0 0\nv 1 0 0\nv 1 nan 0\nf 1 2 3\n").unwrap_err(),
            "m.obj: line 3: vertex 2 has a non-finite coordinate (1, NaN, 0) (expected finite numbers)"
        );
        assert_eq!(
            parse("v 0 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 4\n").unwrap_err(),
            "m.obj: line 5: face refers to vertex 4 but the file has 3 vertices (expected 1..=3, or -1..=-3)"
        );
        assert!(parse("v 0 0\n").unwrap_err().starts_with("m.obj: line 1: malformed record"));
        assert!(parse("v 0 0 0\nv 1 0 0\nf 1 2\n").unwrap_err().contains("line 3"));
        assert!(parse("v 0 0 0\nf a b c\n").unwrap_err().contains("integer vertex indices"));
    }

    #[test]
    fn bad_texture_and_normal_indices_are_errors_not_panics() {
        // fuzz/regressions/obj/tobj-normal-index-overflow.obj: tobj overflowed on `1/1/-6`.
        let ok = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/-1/1 3//-1\n";
        assert_eq!(parse(ok).unwrap().triangles.len(), 1);
        for f in ["1/1/-6 2/1/1 3/1/1", "1/2 2/1 3/1", "1/1/1/1 2 3", "1/x 2 3", "1/ 2 3"] {
            let e = parse(&format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf {f}\n")).unwrap_err();
            assert!(e.starts_with("m.obj: line 6: malformed record") && e.contains("vt/vn indices"), "{f}: {e}");
        }
    }
}
