//! Deterministic Wavefront OBJ writer.
//!
//! One `o <part>` object per part, vertices `v x y z` in ft with three decimals (−0 written as
//! 0), faces `f a b c` with global 1-based indices. The same airframe always gives the same bytes.

use std::fmt::Write as _;

use super::Airframe;

fn fmt3(out: &mut String, v: f64) {
    let s = format!("{v:.3}");
    out.push_str(if s == "-0.000" { "0.000" } else { &s });
}

/// OBJ text of an airframe, with a comment header naming the type and the frame.
pub fn write_obj(af: &Airframe) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# seebeseen parametric airframe {} (areagen models; models/catalog.toml)", af.icao);
    out.push_str("# units ft; body frame x toward the nose, y toward the right wing, z down; origin at the nose on the fuselage axis\n");
    let mut base = 1usize;
    for p in &af.parts {
        let _ = writeln!(out, "o {}", p.name);
        for v in &p.mesh.vertices_ft {
            out.push_str("v ");
            fmt3(&mut out, v.x);
            out.push(' ');
            fmt3(&mut out, v.y);
            out.push(' ');
            fmt3(&mut out, v.z);
            out.push('\n');
        }
        for t in &p.mesh.triangles {
            let _ = writeln!(out, "f {} {} {}", t[0] as usize + base, t[1] as usize + base, t[2] as usize + base);
        }
        base += p.mesh.vertices_ft.len();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airframe::Role;
    use crate::mesh::Mesh;
    use nalgebra::Point3;

    #[test]
    fn format_is_fixed_and_indices_global() {
        let tri = Mesh {
            vertices_ft: vec![Point3::new(-0.0001, 1.0, 2.5), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
            triangles: vec![[0, 1, 2]],
        };
        let mut af = Airframe { icao: "t".into(), ..Default::default() };
        af.push("a", Role::Other, tri.clone());
        af.push("b", Role::Other, tri);
        let s = write_obj(&af);
        assert!(s.contains("o a\nv 0.000 1.000 2.500\n"), "{s}");
        assert!(s.contains("o b\n") && s.contains("f 4 5 6\n"), "{s}");
        assert_eq!(s, write_obj(&af));
    }
}
