//! The library's module map (style §2): each top-level module may import only the modules
//! listed for it, so dependencies follow the dataflow and cycles cannot creep in. Inside a
//! module the files must not import each other in a circle either: the file-level import
//! graph (`util::import_graph`, which says what counts as an edge) of the library, the binary
//! and the tools crate has no strongly connected component of more than one file.

use std::collections::BTreeSet;
use std::path::Path;

use crate::util::import_graph::CrateGraph;

/// (module, modules it may import). Keep in dataflow order; README "Architecture" mirrors it.
const MAP: &[(&str, &[&str])] = &[
    ("units", &[]),
    ("math", &["units"]),
    ("rng", &[]),
    ("io", &[]),
    ("tables", &["units", "io"]),
    ("look", &["tables", "math", "units"]),
    ("acquisition", &["look", "tables", "math", "units", "rng", "io"]),
    ("dynamics", &["math", "units", "io"]),
    ("encounter", &["dynamics", "math", "units", "rng", "io"]),
    ("daa", &["math", "units", "io"]),
    ("pilot", &["daa", "dynamics", "math", "units", "rng", "io"]),
    ("sim", &["encounter", "dynamics", "acquisition", "look", "tables", "daa", "pilot", "math", "units", "rng", "io"]),
    ("metrics", &["sim", "encounter", "dynamics", "math", "units", "rng", "io"]),
    (
        "sweep",
        &[
            "sim",
            "metrics",
            "encounter",
            "acquisition",
            "look",
            "tables",
            "daa",
            "pilot",
            "dynamics",
            "math",
            "units",
            "rng",
            "io",
        ],
    ),
    (
        "study",
        &[
            "sweep",
            "sim",
            "metrics",
            "encounter",
            "acquisition",
            "look",
            "tables",
            "daa",
            "pilot",
            "dynamics",
            "math",
            "units",
            "rng",
            "io",
        ],
    ),
    ("report", &["study", "sweep", "metrics", "io", "units"]),
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn library_modules_follow_the_module_map() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let known: BTreeSet<&str> = MAP.iter().map(|(m, _)| *m).collect();
    let mut violations = Vec::new();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    for f in files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel.components().next().unwrap().as_os_str().to_string_lossy().into_owned();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "cli" || module == "main" || module == "lib" {
            continue;
        }
        assert!(known.contains(module.as_str()), "module `{module}` ({}) is not in the module map", rel.display());
        let allowed: BTreeSet<&str> = MAP.iter().find(|(m, _)| *m == module).unwrap().1.iter().copied().collect();
        let text = std::fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(pos) = rest.find("crate::") {
                let tail = &rest[pos + 7..];
                let dep: String = tail.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if dep != module && known.contains(dep.as_str()) && !allowed.contains(dep.as_str()) {
                    violations.push(format!("{}:{}: `{module}` imports `{dep}`", rel.display(), n + 1));
                }
                rest = tail;
            }
        }
    }
    assert!(violations.is_empty(), "module-map violations:\n{}", violations.join("\n"));
}

#[test]
fn cli_is_not_reachable_from_the_library() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).unwrap();
    assert!(!lib.contains("mod cli"), "src/lib.rs must not declare the cli module");
}

#[test]
fn no_file_level_import_circles() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut circles = Vec::new();
    for crate_root in ["src/lib.rs", "src/main.rs", "tools/src/lib.rs", "tools/src/main.rs"] {
        let graph = CrateGraph::read(&root.join(crate_root));
        let (files, edges) = graph.size();
        assert!(
            (files > 1 && edges > 0) || crate_root.ends_with("main.rs"),
            "{crate_root}: {files} files, {edges} edges"
        );
        circles.extend(graph.cycles().into_iter().map(|c| format!("{crate_root}: {c}")));
    }
    assert!(
        circles.is_empty(),
        "file-level import circles (move the shared item to its own file):\n{}",
        circles.join("\n")
    );
}

/// The circles of a fake crate made of `files` (path under `src/`, text).
fn circles_of(files: &[(&str, &str)]) -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    for (path, text) in files {
        let p = dir.path().join("src").join(path);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
    }
    CrateGraph::read(&dir.path().join("src/lib.rs")).cycles()
}

const LIB: (&str, &str) = ("lib.rs", "pub mod a;\n");
const A_MOD: (&str, &str) = ("a/mod.rs", "mod x;\nmod y;\npub use x::X;\npub use y::*;\n");
const X_USES_Y: (&str, &str) = ("a/x.rs", "use super::y::Y;\n/// Doc.\npub struct X(pub Y);\n");

#[test]
fn a_file_level_circle_is_rejected_and_its_absence_accepted() {
    let circle = ("a/y.rs", "use super::x::X;\npub struct Y;\npub fn f(_: &X) {}\n");
    let found = circles_of(&[LIB, A_MOD, X_USES_Y, circle]);
    assert_eq!(found, ["a/x.rs ↔ a/y.rs (a/x.rs:1 → a/y.rs; a/y.rs:1 → a/x.rs)"]);
    let no_circle = ("a/y.rs", "pub struct Y;\n");
    assert_eq!(circles_of(&[LIB, A_MOD, X_USES_Y, no_circle]), Vec::<String>::new());
}

#[test]
fn circles_are_found_through_paths_groups_and_re_exports() {
    // A grouped, multi-line `use` through the module's re-export of `X`.
    let grouped = ("a/y.rs", "use super::{\n    X,\n};\npub struct Y;\nfn f(_: X) {}\n");
    assert_eq!(circles_of(&[LIB, A_MOD, X_USES_Y, grouped]).len(), 1);
    // A qualified path in code, no `use`.
    let path = ("a/y.rs", "pub struct Y;\nfn f() -> usize { std::mem::size_of::<crate::a::x::X>() }\n");
    assert_eq!(circles_of(&[LIB, A_MOD, X_USES_Y, path]).len(), 1);
    // `X_USES_Y` through the glob re-export `pub use y::*` (`super::Y`).
    let x_glob = ("a/x.rs", "use super::Y;\npub struct X(pub Y);\n");
    let y = ("a/y.rs", "pub struct Y;\nfn f(_: super::x::X) {}\n");
    assert_eq!(circles_of(&[LIB, A_MOD, x_glob, y]).len(), 1);
}

#[test]
fn module_roots_tests_and_comments_make_no_circle() {
    // The root defines what its files share and calls them; a test module and comments may
    // name anything.
    let a_mod = ("a/mod.rs", "mod x;\nmod y;\npub struct Shared;\npub fn run() { x::go(); y::go(); }\n");
    let x = ("a/x.rs", "use super::Shared;\nuse super::y::Y;\npub fn go() { let _ = (Shared, Y); }\n");
    let y = (
        "a/y.rs",
        "// use super::x::go;\n/// [`super::x::go`]\npub struct Y;\npub fn go() { let _ = \"super::x::go\"; }\n\
         #[cfg(test)]\nmod tests {\n    use super::super::x::go;\n}\n",
    );
    assert_eq!(circles_of(&[LIB, a_mod, x, y]), Vec::<String>::new());
}
