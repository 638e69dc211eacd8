//! Bad-input catalogue for the tools crate (docs/hardening.md, "Bad-input catalogue"): meshes (OBJ,
//! STL, sidecar) and the airframe catalogue. Each case asserts the exact error text naming the file
//! and line/field. Also replays every fuzz corpus and regression file of the tools targets
//! (fuzz/corpus/{obj, stl,catalog}, fuzz/regressions/...) through the parsers: no input may panic.

use std::fmt::Display;
use std::path::{Path, PathBuf};

use seebeseen_tools::airframe::catalog;
use seebeseen_tools::mesh::{LoadOptions, load, parse_bytes};

struct Case {
    class: &'static str,
    entry: &'static str,
    expected: &'static str,
    run: fn(&Path) -> String,
}

fn err<T, E: Display>(r: Result<T, E>) -> String {
    match r {
        Ok(_) => "<accepted: no error>".into(),
        Err(e) => e.to_string(),
    }
}

fn mesh(d: &Path, name: &str, bytes: impl AsRef<[u8]>) -> String {
    let p = d.join(name);
    std::fs::write(&p, bytes).unwrap();
    err(load(&p, &LoadOptions::default()))
}

const BOX: &str = "v 0 0 0\nv 10 0 0\nv 10 4 0\nv 0 4 0\nv 0 0 2\nf 1 2 3 4\nf 1 2 5\n";

fn stl_binary(n_declared: u32, n_written: usize) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&n_declared.to_le_bytes());
    for _ in 0..n_written {
        b.extend_from_slice(&[0u8; 12]);
        for v in [[0.0f32, 0.0, 0.0], [20.0, 0.0, 0.0], [0.0, 30.0, 0.0]] {
            for x in v {
                b.extend_from_slice(&x.to_le_bytes());
            }
        }
        b.extend_from_slice(&[0, 0]);
    }
    b
}

/// The head of a valid catalogue entry (fixed-wing); the cases append or replace keys.
const ENTRY: &str = "schema_version = 1\n\n[[aircraft]]\nicao = \"c172\"\nclass = \"fwse\"\nmanufacturer = \"CESSNA\"\n\
model = \"172\"\nconfidence = \"high\"\nengine_type = { value = \"piston\", source = \"t\" }\n\
num_engines = { value = 1, source = \"t\" }\nwingspan_ft = { value = 36.1, source = \"t\" }\n\
length_ft = { value = 27.2, source = \"t\" }\nheight_ft = { value = 8.9, source = \"t\" }\n\
wing_area_ft2 = { value = 174.0, source = \"t\" }\nfuselage_width_ft = { value = 3.6, source = \"t\" }\n\
fuselage_height_ft = { value = 4.2, source = \"t\" }\nwing_sweep_deg = { value = 0.0, source = \"t\" }\n\
wing_position = { value = \"high\", source = \"t\" }\ntail_type = { value = \"conventional\", source = \"t\" }\n\
engine_placement = { value = \"nose\", source = \"t\" }\nlanding_gear = { value = \"fixed\", source = \"t\" }\n";

/// A valid multirotor entry (class uas-rotor, DJI Mavic 3 figures in ft).
const DRONE: &str = "schema_version = 1\n\n[[aircraft]]\nicao = \"mavic3\"\nclass = \"uas-rotor\"\nmanufacturer = \"DJI\"\n\
model = \"Mavic 3\"\nconfidence = \"high\"\nengine_type = { value = \"electric\", source = \"t\" }\n\
num_engines = { value = 4, source = \"t\" }\nlength_ft = { value = 1.1401, source = \"t\" }\n\
overall_span_ft = { value = 0.9285, source = \"t\" }\nheight_ft = { value = 0.3533, source = \"t\" }\n\
diagonal_wheelbase_ft = { value = 1.247, source = \"t\" }\nrotor_diameter_ft = { value = 0.7833, source = \"t\" }\n\
main_rotor_blades = { value = 2, source = \"t\" }\nfuselage_length_ft = { value = 0.7251, source = \"t\" }\n\
fuselage_width_ft = { value = 0.2369, source = \"t\" }\nfuselage_height_ft = { value = 0.2222, source = \"t\" }\n\
tail_type = { value = \"none\", source = \"t\" }\nengine_placement = { value = \"arms\", source = \"t\" }\n\
landing_gear = { value = \"fixed\", source = \"t\" }\n";

fn cat(d: &Path, text: &str) -> String {
    let p = d.join("catalog.toml");
    std::fs::write(&p, text).unwrap();
    err(catalog::read(&p))
}

#[rustfmt::skip]
fn cases() -> Vec<Case> {
    vec![
        Case { class: "empty file", entry: "mesh (OBJ)",
            expected: "{d}/m.obj: empty mesh: 0 vertices, 0 triangles (expected at least one triangle)",
            run: |d| mesh(d, "m.obj", "") },
        Case { class: "face index out of range", entry: "mesh (OBJ)",
            expected: "{d}/m.obj: line 6: face refers to vertex 9 but the file has 5 vertices (expected 1..=5, or -1..=-5)",
            run: |d| mesh(d, "m.obj", BOX.replace("f 1 2 3 4", "f 1 2 9")) },
        Case { class: "NaN coordinate", entry: "mesh (OBJ)",
            expected: "{d}/m.obj: line 2: vertex 1 has a non-finite coordinate (NaN, 0, 0) (expected finite numbers)",
            run: |d| mesh(d, "m.obj", BOX.replace("v 10 0 0", "v NaN 0 0")) },
        Case { class: "truncated vertex record", entry: "mesh (OBJ)",
            expected: "{d}/m.obj: line 3: malformed record \"v 10 4\" (expected \"v x y z\" with three numbers)",
            run: |d| mesh(d, "m.obj", BOX.replace("v 10 4 0", "v 10 4")) },
        Case { class: "not UTF-8", entry: "mesh (OBJ)",
            expected: "{d}/m.obj: malformed record \"<non-UTF-8 data>\" (expected a text OBJ file)",
            run: |d| mesh(d, "m.obj", b"v 0 0 0\xff\xfe\n") },
        Case { class: "wrong unit (inches declared for a ft-sized model)", entry: "mesh (OBJ) + sidecar",
            expected: "{d}/m.obj: implausible size: largest extent 0.8333 ft after reading the file in in (expected 1..1500 ft for an aircraft; wrong --unit?)",
            run: |d| { std::fs::write(d.join("m.toml"), "unit = \"in\"\n").unwrap(); mesh(d, "m.obj", BOX) } },
        Case { class: "unknown sidecar key", entry: "mesh sidecar (TOML)",
            expected: "{d}/m.toml: sidecar: unknown field `units`, expected one of `unit`, `axes`, `span_ft`, `length_ft`",
            run: |d| { std::fs::write(d.join("m.toml"), "units = \"m\"\n").unwrap(); mesh(d, "m.obj", BOX) } },
        Case { class: "contradictory sidecar (span and length)", entry: "mesh sidecar (TOML)",
            expected: "{d}/m.toml: sidecar: give span_ft or length_ft, not both",
            run: |d| { std::fs::write(d.join("m.toml"), "span_ft = 30.0\nlength_ft = 20.0\n").unwrap(); mesh(d, "m.obj", BOX) } },
        Case { class: "bad axis mapping", entry: "mesh sidecar (TOML)",
            expected: "{d}/m.toml: field axes: bad axis mapping \"+x,+x,-z\": an axis is used twice (expected three signed axes such as \"+x,-y,-z\", each of x, y, z once)",
            run: |d| { std::fs::write(d.join("m.toml"), "axes = \"+x,+x,-z\"\n").unwrap(); mesh(d, "m.obj", BOX) } },
        Case { class: "truncated binary STL", entry: "mesh (STL)",
            expected: "{d}/m.stl: malformed record \"<binary data>\" (expected ASCII STL, or binary STL of 84 + 50·n bytes)",
            run: |d| { let mut b = stl_binary(2, 2); b.truncate(150); b[0] = 0xff; mesh(d, "m.stl", b) } },
        Case { class: "huge facet count in the header", entry: "mesh (STL)",
            expected: "{d}/m.stl: malformed record \"<binary data>\" (expected ASCII STL, or binary STL of 84 + 50·n bytes)",
            run: |d| { let mut b = stl_binary(u32::MAX, 1); b[0] = 0xff; mesh(d, "m.stl", b) } },
        Case { class: "ASCII STL facet with two vertices", entry: "mesh (STL)",
            expected: "{d}/m.stl: line 7: malformed record \"facet with 2 vertices\" (expected exactly 3 vertices per facet)",
            run: |d| mesh(d, "m.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 20 0 0\nendloop\nendfacet\nendsolid t\n") },
        Case { class: "unsupported format", entry: "mesh",
            expected: "{d}/m.ply: unsupported mesh format \"ply\" (expected .obj or .stl)",
            run: |d| mesh(d, "m.ply", "ply\n") },
        Case { class: "wrong schema version", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 1: field schema_version: schema_version 2 is not supported; expected 1",
            run: |d| cat(d, &ENTRY.replace("schema_version = 1", "schema_version = 2")) },
        Case { class: "unknown key", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 22: field wingspan_m: entry 1 (c172): unknown field `wingspan_m`, expected one of `icao`, ",
            run: |d| cat(d, &format!("{ENTRY}wingspan_m = {{ value = 11.0, source = \"t\" }}\n")) },
        Case { class: "negative length", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 12: field length_ft: entry 1 (c172): value -27.2 is out of range; expected a finite length > 0 and < 2000 ft",
            run: |d| cat(d, &ENTRY.replace("value = 27.2", "value = -27.2")) },
        Case { class: "missing aircraft field (wing span of a fixed-wing type)", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 3: field wingspan_ft: entry 1 (c172): missing; expected a wing span for fixed-wing types",
            run: |d| cat(d, &ENTRY.replace("wingspan_ft = { value = 36.1, source = \"t\" }\n", "")) },
        Case { class: "unknown enum value", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 19: field tail_type: entry 1 (c172): unknown variant `v-shaped`, expected one of `conventional`, `T`, `cruciform`, `V`, `twin`, `none`",
            run: |d| cat(d, &ENTRY.replace("\"conventional\"", "\"v-shaped\"")) },
        Case { class: "multirotor wheelbase that does not fit its box", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 14: field diagonal_wheelbase_ft: entry 1 (mavic3): wheelbase 1.6 ft does not fit the 1.1401 x 0.9285 ft unfolded box; expected a wheelbase between 0.8199 and 1.4704 ft (motor pods inside the box)",
            run: |d| cat(d, &DRONE.replace("value = 1.247,", "value = 1.6,")) },
        Case { class: "duplicate type", entry: "airframe catalogue",
            expected: "{d}/catalog.toml: line 24: field icao: entry 2 (c172): designator c172 appears twice; expected each type once",
            run: |d| cat(d, &format!("{ENTRY}{}", &ENTRY["schema_version = 1\n".len()..])) },
    ]
}

#[test]
fn every_bad_input_gives_the_catalogued_message() {
    let mut failures = Vec::new();
    let mut rows = Vec::new();
    for c in cases() {
        let d = tempfile::tempdir().unwrap();
        let got = (c.run)(d.path());
        let want = c.expected.replace("{d}", &d.path().display().to_string());
        if !got.starts_with(&want) {
            failures.push(format!("[{} / {}]\n  want: {want}\n  got:  {got}", c.entry, c.class));
        }
        let shown = got.replace(&d.path().display().to_string(), "DIR").replace('|', "\\|");
        rows.push(format!("| {} | {} | `{shown}` |", c.class, c.entry));
    }
    if let Ok(p) = std::env::var("SEEBESEEN_HARDENING_TABLE") {
        std::fs::write(p, rows.join("\n") + "\n").unwrap();
    }
    assert!(failures.is_empty(), "{} of {} cases differ:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

fn fuzz_files(target: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz");
    let mut out = Vec::new();
    for kind in ["corpus", "regressions"] {
        if let Ok(rd) = std::fs::read_dir(root.join(kind).join(target)) {
            out.extend(rd.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()));
        }
    }
    out.sort();
    out
}

#[test]
fn fuzz_corpora_replay_without_panics() {
    let mut n = 0;
    for (target, ext) in [("obj", "obj"), ("stl", "stl")] {
        for p in fuzz_files(target) {
            let bytes = std::fs::read(&p).unwrap();
            let _ = parse_bytes(&bytes, Path::new(&format!("fuzz.{ext}")), &LoadOptions::default());
            n += 1;
        }
    }
    for p in fuzz_files("catalog") {
        let text = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
        let _ = catalog::parse(&text, Path::new("fuzz.toml"));
        n += 1;
    }
    assert!(n >= 3, "only {n} corpus files found under fuzz/ (expected the committed seeds)");
}

/// `areagen build` into a full tmpfs: one clear error naming the output, previous pack intact,
/// no temporary files. Skipped (with the reason) where mounting a tmpfs is not allowed.
#[test]
fn areagen_on_a_full_disk_keeps_the_previous_pack() {
    use std::process::Command;
    let src = tempfile::tempdir().unwrap();
    let obj = src.path().join("box.obj");
    let cube = "v 0 0 0\nv 20 0 0\nv 20 20 0\nv 0 20 0\nv 0 0 20\nv 20 0 20\nv 20 20 20\nv 0 20 20\n\
                f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    std::fs::write(&obj, cube).unwrap();
    let full = tempfile::tempdir().unwrap();
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=4k", "tmpfs"]).arg(full.path()).output();
    match mounted {
        Ok(o) if o.status.success() => {}
        Ok(o) => return println!("skipped: mount -t tmpfs failed: {}", String::from_utf8_lossy(&o.stderr).trim()),
        Err(e) => return println!("skipped: cannot run mount: {e}"),
    }
    let pack = full.path().join("areas.bin");
    std::fs::write(&pack, b"previous pack").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_areagen"))
        .args(["build", "--mesh", obj.to_str().unwrap(), "--name", "box", "--step-deg", "5", "--method", "raster"])
        .args(["--resolution-px", "32", "--quiet", "--out", full.path().to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    let left: Vec<_> = std::fs::read_dir(full.path()).unwrap().filter_map(|e| e.ok()).map(|e| e.file_name()).collect();
    let previous = std::fs::read(&pack).unwrap();
    let _ = Command::new("umount").arg(full.path()).status();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(full.path().to_str().unwrap()) && err.contains("No space left on device"), "{err}");
    assert!(!err.contains(".tmp."), "the message names a temporary file: {err}");
    assert_eq!(previous, b"previous pack");
    assert!(left.iter().all(|n| !n.to_string_lossy().contains(".tmp.")), "temporary files left: {left:?}");
}
